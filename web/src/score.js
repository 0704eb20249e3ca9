// The run's score (the scenario's `score:` section), shown once the run has ended:
// the status event then carries [{name, unit, what, value}]; while running it is null.

export class ScorePanel {
  constructor(section, table) {
    this.section = section;
    this.table = table;
    this.shown = false;
  }

  update(s) {
    if (this.shown || !Array.isArray(s.score) || !s.score.length) return;
    this.table.replaceChildren(
      ...s.score.map((f) => {
        const tr = document.createElement('tr');
        tr.dataset.score = f.name;
        tr.title = f.what;
        tr.innerHTML = '<th></th><td></td>';
        tr.children[0].textContent = f.name;
        const value = f.value == null ? '–' : Number(f.value).toPrecision(4);
        tr.children[1].textContent = f.unit ? `${value} ${f.unit}` : value;
        return tr;
      }),
    );
    this.section.hidden = false;
    this.shown = true;
  }
}

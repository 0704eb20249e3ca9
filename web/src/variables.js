// The table of the run's record columns: the newest value of each, whether and on which
// plot it is drawn, and its colour. Changes are remembered (settings.js). The search box
// above the table (#variable-filter) shows only the rows whose name holds what is typed.

export class VariableTable {
  constructor(tbody, columns, settings, onChange) {
    this.tbody = tbody;
    this.columns = columns;
    this.settings = settings;
    this.onChange = onChange;
    this.valueCells = [];
    this.filter = document.getElementById('variable-filter');
    this.filter?.addEventListener('input', () => this.applyFilter());
    this.build();
  }

  // Case-insensitive substring of the name; an empty box shows every row.
  applyFilter() {
    const wanted = (this.filter?.value ?? '').trim().toLowerCase();
    for (const tr of this.tbody.rows) tr.hidden = wanted !== '' && !tr.dataset.column.toLowerCase().includes(wanted);
  }

  build() {
    this.valueCells = [];
    this.tbody.replaceChildren(
      ...this.columns.map((c) => {
        const v = this.settings.vars[c.name];
        const tr = document.createElement('tr');
        tr.dataset.column = c.name;
        tr.title = `${c.kind}, ${c.type}`;
        const shown = document.createElement('input');
        shown.type = 'checkbox';
        shown.checked = v.plot >= 0;
        const plot = document.createElement('select');
        for (let k = 0; k < this.settings.plots; k++) plot.append(new Option(String(k + 1), String(k)));
        plot.value = String(Math.max(0, Math.min(v.plot, this.settings.plots - 1)));
        plot.disabled = !shown.checked;
        const color = document.createElement('input');
        color.type = 'color';
        color.value = v.color;
        const name = document.createElement('td');
        name.textContent = c.unit ? `${c.name} [${c.unit}]` : c.name;
        const value = document.createElement('td');
        value.className = 'value';
        value.dataset.column = c.name;
        this.valueCells.push(value);
        const update = () => {
          v.plot = shown.checked ? Number(plot.value) : -1;
          plot.disabled = !shown.checked;
          v.color = color.value;
          this.onChange();
        };
        shown.addEventListener('change', update);
        plot.addEventListener('change', update);
        color.addEventListener('change', update);
        const cells = [shown, name, value, plot, color].map((e) => (e.tagName === 'TD' ? e : wrap(e)));
        tr.append(...cells);
        return tr;
      }),
    );
    this.applyFilter();
  }

  // The newest value of every column, four significant digits.
  showValues(latest) {
    this.columns.forEach((c, i) => {
      const v = latest(i);
      this.valueCells[i].textContent = v == null ? '–' : formatValue(v);
    });
  }
}

function wrap(element) {
  const td = document.createElement('td');
  td.append(element);
  return td;
}

export function formatValue(v) {
  if (v === 0) return '0';
  const a = Math.abs(v);
  return a >= 1e5 || a < 1e-3 ? v.toExponential(3) : v.toPrecision(4);
}

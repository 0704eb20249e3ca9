// The trigger's controls and state line (the "Scope" section of the page). It looks at
// the frames a few times a second; a complete capture sets every plot's x range to
// [t - pre, t + post] and holds it there (single shot) or until the next capture (normal).
import { formatValue } from '../variables.js';
import { Trigger } from './trigger.js';

const $ = (id) => document.getElementById(id);
const edgeWords = { rising: 'rise', falling: 'fall', either: 'cross' };

export class TriggerPanel {
  // clock: { now() — the newest time looked at, armFrom() — where arming starts looking }.
  constructor(panel, columns, store, settings, clock) {
    this.panel = panel;
    this.columns = columns;
    this.store = store;
    this.settings = settings;
    this.clock = clock;
    this.trigger = new Trigger();
    this.select = $('trigger-variable');
    this.state = $('trigger-state');
    this.listChoices();
    $('btn-arm').addEventListener('click', () => this.arm());
    $('btn-disarm').addEventListener('click', () => {
      this.trigger.disarm();
      this.show();
    });
    setInterval(() => this.poll(), 100);
    panel.overlays.push((u, plot) => this.draw(u, plot));
    this.show();
  }

  // Over the plot that holds the trigger's variable: the level (dashed) while armed or
  // holding, and a "T" line at the capture's trigger time.
  draw(u, plot) {
    const tr = this.trigger;
    const entry = plot.entries.find((e) => e.column === tr.column);
    if (tr.state === 'off' || !entry) return;
    const ctx = u.ctx;
    const { left, top, width, height } = u.bbox;
    const scaleKey = u.series[entry.series]?.scale ?? 'y';
    ctx.save();
    ctx.strokeStyle = '#c05000';
    ctx.fillStyle = '#c05000';
    ctx.lineWidth = devicePixelRatio;
    ctx.font = `${11 * devicePixelRatio}px system-ui, sans-serif`;
    const y = Math.round(u.valToPos(tr.level, scaleKey, true));
    if (y >= top && y <= top + height) {
      ctx.setLineDash([4, 4]);
      ctx.beginPath();
      ctx.moveTo(left, y);
      ctx.lineTo(left + width, y);
      ctx.stroke();
      ctx.textAlign = 'right';
      ctx.fillText('trigger level', left + width - 3 * devicePixelRatio, y - 3 * devicePixelRatio);
      ctx.textAlign = 'left';
    }
    const capture = tr.pending ?? tr.capture;
    if (capture) {
      const x = Math.round(u.valToPos(capture.t, 'x', true));
      if (x >= left && x <= left + width) {
        ctx.setLineDash([2, 3]);
        ctx.beginPath();
        ctx.moveTo(x, top);
        ctx.lineTo(x, top + height);
        ctx.stroke();
        ctx.fillText('T', x + 3 * devicePixelRatio, top + height - 4 * devicePixelRatio);
      }
    }
    ctx.restore();
  }

  // The plotted variables, kept in step with the variable table.
  listChoices() {
    const chosen = this.select.value;
    const plotted = this.columns.filter((c) => this.settings.vars[c.name]?.plot >= 0);
    this.select.replaceChildren(...plotted.map((c) => new Option(c.unit ? `${c.name} [${c.unit}]` : c.name, c.name)));
    if (plotted.some((c) => c.name === chosen)) this.select.value = chosen;
  }

  // Reads the controls; an unreadable number is named in the state line, nothing armed.
  readOptions() {
    const number = (id) => Number($(id).value);
    const column = this.columns.findIndex((c) => c.name === this.select.value);
    const options = {
      column,
      level: number('trigger-level'),
      edge: $('trigger-edge').value,
      preS: number('trigger-pre'),
      postS: number('trigger-post'),
      mode: $('trigger-mode').value,
    };
    if (column < 0) return { error: 'plot a variable to trigger on' };
    if ($('trigger-level').value.trim() === '' || !Number.isFinite(options.level)) return { error: 'the level is not a number' };
    for (const [key, word] of [['preS', 'pre-trigger'], ['postS', 'post-trigger']]) {
      if (!(options[key] >= 0)) return { error: `the ${word} time must be a number ≥ 0` };
    }
    return options;
  }

  arm(from) {
    const options = this.readOptions();
    if (options.error) {
      this.state.textContent = `not armed: ${options.error}`;
      this.state.dataset.state = 'error';
      return false;
    }
    this.trigger.configure(options);
    this.trigger.arm(from ?? this.clock.armFrom());
    this.panel.live();
    this.show();
    return true;
  }

  poll() {
    const capture = this.trigger.update(this.store, this.clock.now());
    if (capture) this.panel.showRange(capture.range);
    this.show();
  }

  describe() {
    const tr = this.trigger;
    const c = this.columns[tr.column];
    const what = c ? `${c.name} to ${edgeWords[tr.edge]} through ${formatValue(tr.level)}${c.unit ? ` ${c.unit}` : ''}` : '';
    const at = (cap) => `triggered at t = ${cap.t.toFixed(3)} s`;
    switch (tr.state) {
      case 'off': return 'off';
      case 'capturing': {
        const left = Math.max(0, tr.pending.range[1] - (this.clock.now() ?? tr.pending.t));
        return `${at(tr.pending)}; capturing, ${left.toFixed(1)} s to go`;
      }
      case 'held': return `${at(tr.capture)}; held (single shot): ${tr.preS} s before, ${tr.postS} s after`;
      default:
        if (tr.mode === 'normal' && tr.capture) return `${at(tr.capture)} (capture ${tr.captures}); waiting for the next: ${what}`;
        return tr.mode === 'normal' ? `waiting: ${what}` : `armed: waiting for ${what}`;
    }
  }

  show() {
    const text = this.describe();
    if (this.state.textContent !== text) this.state.textContent = text;
    this.state.dataset.state = this.trigger.state;
  }
}

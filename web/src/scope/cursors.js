// Two time cursors, A and B, shared by all plots: a click on a plot places A, then B,
// then moves the nearer one; a cursor's line can be dragged. Each snaps to the nearest
// frame, so the time shown is the time of the values shown. The readout gives both times,
// Δt and 1/Δt, and every plotted variable's value at A, at B, and B − A.
import { formatValue } from '../variables.js';
import { firstAfter } from './trigger.js';

const colors = { a: '#e6007e', b: '#0a7d32' };
const grab = 6; // px either side of a line that picks it up

// The index of the point of `time` nearest t.
export function nearestIndex(time, t) {
  if (!time.length) return -1;
  const i = firstAfter(time, t);
  if (i === 0) return 0;
  if (i >= time.length) return time.length - 1;
  return t - time[i - 1] <= time[i] - t ? i - 1 : i;
}

export class Cursors {
  // panel: the PlotPanel (its plots and their drawn data); table: the readout's <table>.
  constructor(panel, table) {
    this.panel = panel;
    this.table = table;
    this.a = null;
    this.b = null;
    this.listeners = [];
  }

  // Snaps t to the nearest drawn frame.
  snap(t) {
    const time = this.panel.plots[0]?.uplot.data[0] ?? [];
    const i = nearestIndex(time, t);
    return i < 0 ? t : time[i];
  }

  set(which, t) {
    this[which] = t == null ? null : this.snap(t);
    this.changed();
  }

  // A click at time t: A first, then B, then whichever is nearer moves.
  place(t) {
    if (this.a == null) return this.set('a', t);
    if (this.b == null) return this.set('b', t);
    return this.set(Math.abs(t - this.a) <= Math.abs(t - this.b) ? 'a' : 'b', t);
  }

  clear() {
    this.a = null;
    this.b = null;
    this.changed();
  }

  changed() {
    for (const p of this.panel.plots) p.uplot.redraw(false, false);
    this.render();
  }

  // Which cursor's line is within reach of the pointer's x (CSS px in the plot area), if any.
  near(u, x) {
    for (const which of ['a', 'b']) {
      const t = this[which];
      if (t != null && Math.abs(u.valToPos(t, 'x') - x) <= grab) return which;
    }
    return null;
  }

  // A mousedown on a cursor's line drags it; returns true when it took the gesture.
  startDrag(u, e) {
    const which = this.near(u, e.offsetX);
    if (!which) return false;
    const left = u.over.getBoundingClientRect().left;
    const move = (m) => this.set(which, u.posToVal(m.clientX - left, 'x'));
    const up = () => {
      document.removeEventListener('mousemove', move);
      document.removeEventListener('mouseup', up);
    };
    document.addEventListener('mousemove', move);
    document.addEventListener('mouseup', up);
    return true;
  }

  // uPlot's draw hook: both lines over the plot area, with their letters.
  draw(u) {
    const ctx = u.ctx;
    const { top, height, left, width } = u.bbox;
    ctx.save();
    ctx.lineWidth = 1.5 * devicePixelRatio;
    ctx.font = `${11 * devicePixelRatio}px system-ui, sans-serif`;
    for (const which of ['a', 'b']) {
      const t = this[which];
      if (t == null) continue;
      const x = Math.round(u.valToPos(t, 'x', true));
      if (x < left || x > left + width) continue;
      ctx.strokeStyle = colors[which];
      ctx.fillStyle = colors[which];
      ctx.setLineDash(which === 'a' ? [] : [6, 3]);
      ctx.beginPath();
      ctx.moveTo(x, top);
      ctx.lineTo(x, top + height);
      ctx.stroke();
      ctx.fillText(which.toUpperCase(), x + 3 * devicePixelRatio, top + 11 * devicePixelRatio);
    }
    ctx.restore();
  }

  // The value of every plotted variable at time t: [{ name, unit, value }], from the
  // data the plots draw (a frozen or held view reads what it shows).
  valuesAt(t) {
    const out = [];
    for (const p of this.panel.plots) {
      const data = p.uplot.data;
      const i = t == null ? -1 : nearestIndex(data[0], t);
      p.entries.forEach((e) => out.push({ name: e.name, unit: e.unit, value: i < 0 ? null : data[e.series][i] }));
    }
    return out;
  }

  readout() {
    const dt = this.a != null && this.b != null ? this.b - this.a : null;
    const atA = this.valuesAt(this.a);
    const atB = this.valuesAt(this.b);
    return {
      a: this.a,
      b: this.b,
      dt,
      frequency: dt ? 1 / dt : null,
      values: atA.map((v, k) => ({
        name: v.name,
        unit: v.unit,
        a: v.value,
        b: atB[k].value,
        diff: v.value != null && atB[k].value != null ? atB[k].value - v.value : null,
      })),
    };
  }

  render() {
    if (!this.table) return;
    const r = this.readout();
    const f = (v, unit = '') => (v == null ? '–' : `${formatValue(v)}${unit ? ` ${unit}` : ''}`);
    const row = (cells, cls) => {
      const tr = document.createElement('tr');
      if (cls) tr.className = cls;
      cells.forEach((c, k) => {
        const td = document.createElement(k === 0 ? 'th' : 'td');
        td.textContent = c;
        tr.append(td);
      });
      return tr;
    };
    const head = row(['', 'A', 'B', 'B − A'], 'cursor-head');
    const time = row(['t [s]', f(r.a), f(r.b), f(r.dt)], 'cursor-time');
    time.dataset.key = 'time';
    const freq = row(['1/Δt', '', '', f(r.frequency, 'Hz')], 'cursor-freq');
    freq.dataset.key = 'frequency';
    const values = r.values.map((v) => {
      const tr = row([v.unit ? `${v.name} [${v.unit}]` : v.name, f(v.a), f(v.b), f(v.diff)]);
      tr.dataset.column = v.name;
      return tr;
    });
    this.table.tBodies[0].replaceChildren(head, time, freq, ...values);
  }
}

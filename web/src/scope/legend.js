// A plot's legend, beside the plot: each variable's colour, name and unit, and its value
// at the hovered time while the pointer is over any plot (the plots' hover is shared),
// else its last drawn value. The same text is drawn into the PNG export (export.js).
import { formatValue } from '../variables.js';

// The text, shortened with an ellipsis until it fits `width` (as the page's legend does).
function fit(ctx, text, width) {
  if (ctx.measureText(text).width <= width) return text;
  let n = text.length;
  while (n > 1 && ctx.measureText(`${text.slice(0, n)}…`).width > width) n -= 1;
  return `${text.slice(0, n)}…`;
}

// The index of the last time at or before t (the first when t is before them all).
function atOrBefore(time, t) {
  let lo = 0;
  let hi = time.length - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (time[mid] <= t) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

export class Legend {
  // entries: [{ name, unit, color, series }], series being the uPlot series index.
  constructor(element, entries) {
    this.element = element;
    this.entries = entries;
    this.element.className = 'legend';
    const head = document.createElement('div');
    head.className = 'legend-time';
    this.timeCell = head;
    this.valueCells = entries.map((e) => {
      const row = document.createElement('div');
      row.className = 'legend-row';
      row.dataset.column = e.name;
      const swatch = document.createElement('span');
      swatch.className = 'swatch';
      swatch.style.background = e.color;
      const name = document.createElement('span');
      name.className = 'legend-name';
      name.textContent = e.unit ? `${e.name} [${e.unit}]` : e.name;
      name.title = name.textContent;
      const value = document.createElement('span');
      value.className = 'legend-value';
      row.append(swatch, name, value);
      this.element.append(row);
      return value;
    });
    this.element.prepend(head);
    this.lines = { time: '', values: entries.map(() => '') };
  }

  // idx: the hovered data index, or null when no plot is hovered: then the point at or
  // before `restAt` (a replay's cursor time), or without one the last point.
  show(u, idx, restAt = null) {
    const time = u.data[0];
    if (!time || !time.length) return this.set('no data yet', this.entries.map(() => '–'));
    const hovering = idx != null && idx < time.length;
    let i = hovering ? idx : time.length - 1;
    let label = hovering ? 'at' : 'last,';
    if (!hovering && restAt != null) {
      i = atOrBefore(time, restAt);
      label = 'at the cursor,';
    }
    const values = this.entries.map((e) => {
      const v = u.data[e.series]?.[i];
      return v == null ? '–' : formatValue(v);
    });
    this.set(`${label} t = ${time[i].toFixed(3)} s`, values);
    this.element.classList.toggle('hovering', hovering);
  }

  set(time, values) {
    if (time !== this.lines.time) this.timeCell.textContent = time;
    values.forEach((v, k) => {
      if (v !== this.lines.values[k]) this.valueCells[k].textContent = v;
    });
    this.lines = { time, values };
  }

  // Draws the legend as shown into a 2D context at (x, y), `width` wide: for the PNG.
  paint(ctx, x, y, width, scale) {
    const line = 18 * scale;
    ctx.save();
    ctx.font = `${12 * scale}px system-ui, sans-serif`;
    ctx.textBaseline = 'middle';
    ctx.fillStyle = '#556';
    ctx.fillText(this.lines.time, x + 4 * scale, y + line / 2, width - 8 * scale);
    this.entries.forEach((e, k) => {
      const cy = y + line * (k + 1.5);
      ctx.fillStyle = e.color;
      ctx.fillRect(x + 4 * scale, cy - 5 * scale, 10 * scale, 10 * scale);
      ctx.fillStyle = '#222';
      const label = e.unit ? `${e.name} [${e.unit}]` : e.name;
      const valueWidth = ctx.measureText(this.lines.values[k]).width;
      ctx.fillText(fit(ctx, label, width - 32 * scale - valueWidth), x + 20 * scale, cy);
      ctx.textAlign = 'right';
      ctx.fillText(this.lines.values[k], x + width - 4 * scale, cy);
      ctx.textAlign = 'left';
    });
    ctx.restore();
  }
}

// Live plots with uPlot: one or several plots stacked, each showing the variables the
// user put on it. The x range either follows the newest data (a window of N seconds) or
// stays where the user zoomed or panned; "freeze" holds the drawn data still while the
// run and the stream go on.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { niceTicks, tickLabels } from './ticks.js';

function withAlpha(hex, alpha) {
  const n = parseInt(hex.slice(1), 16);
  return `rgba(${(n >> 16) & 255}, ${(n >> 8) & 255}, ${n & 255}, ${alpha})`;
}

export class PlotPanel {
  // columns: the layout's record columns; store: a FrameStore; settings: see settings.js.
  constructor(container, columns, store, settings, onSettingsChanged) {
    this.container = container;
    this.columns = columns;
    this.store = store;
    this.settings = settings;
    this.onSettingsChanged = onSettingsChanged;
    this.plots = []; // { uplot, columns: [column index] }
    this.following = true;
    this.frozen = false;
    this.range = null; // [min, max] while not following
    this.drawnVersion = -1;
    new ResizeObserver(() => this.resize()).observe(container);
    this.rebuild();
    const tick = () => {
      this.draw();
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }

  // After a change of the plot count or of which variable goes where.
  rebuild() {
    for (const p of this.plots) p.uplot.destroy();
    this.container.replaceChildren();
    this.plots = [];
    for (let k = 0; k < this.settings.plots; k++) {
      const members = this.columns.map((c, i) => i).filter((i) => this.settings.vars[this.columns[i].name]?.plot === k);
      const element = document.createElement('div');
      element.className = 'plot';
      element.dataset.plot = String(k);
      this.container.append(element);
      this.plots.push({ uplot: new uPlot(this.options(members), this.data(members), element), columns: members });
    }
    this.drawnVersion = -1;
    this.resize();
    if (this.frozen) this.freeze(true);
  }

  options(members) {
    const series = [{ label: 't [s]', value: (u, v) => (v == null ? '' : v.toFixed(3)) }];
    const bands = [];
    for (const i of members) {
      const c = this.columns[i];
      const color = this.settings.vars[c.name].color;
      series.push({ label: c.unit ? `${c.name} [${c.unit}]` : c.name, stroke: color, width: 1.5, points: { show: false } });
      if (this.settings.envelope) {
        const hi = series.length;
        series.push({ label: `${c.name} max`, stroke: withAlpha(color, 0.35), width: 0.5, points: { show: false } });
        series.push({ label: `${c.name} min`, stroke: withAlpha(color, 0.35), width: 0.5, points: { show: false } });
        bands.push({ series: [hi, hi + 1], fill: withAlpha(color, 0.15) });
      }
    }
    const units = [...new Set(members.map((i) => this.columns[i].unit).filter(Boolean))].join(', ');
    return {
      width: 400,
      height: 200,
      scales: { x: { time: false } },
      series,
      bands,
      axes: [
        { label: 't [s]' },
        // Readable at any size: 1-2-5 ticks, at least three, labels with SI prefixes.
        // About one tick per 40 px of plot height, so that a short plot's labels do not crowd.
        {
          label: units,
          size: 70,
          splits: (u, axis, min, max) => niceTicks(min, max, Math.max(3, Math.floor(u.bbox.height / uPlot.pxRatio / 40))),
          values: (u, ticks) => tickLabels(ticks),
        },
      ],
      legend: { live: true },
      cursor: {
        // A drag selects; the selection becomes the range here (not by uPlot itself), so
        // that only the user's gestures, never a resize, stop the view following.
        drag: { x: true, y: false, setScale: false },
        bind: {
          mousedown: (u, target, handler) => (e) => (e.shiftKey || e.button === 1 ? this.startPan(u, e) : handler(e)),
          dblclick: () => () => this.live(),
        },
      },
      hooks: {
        setSelect: [(u) => this.selected(u)],
        ready: [(u) => u.over.addEventListener('wheel', (e) => this.wheel(u, e), { passive: false })],
      },
    };
  }

  data(members) {
    const s = this.store;
    const out = [s.time];
    for (const i of members) {
      out.push(s.last[i]);
      if (this.settings.envelope) out.push(s.hi[i], s.lo[i]);
    }
    return out;
  }

  resize() {
    const n = Math.max(1, this.plots.length);
    const width = Math.max(200, this.container.clientWidth - 8);
    const height = Math.max(160, Math.floor(this.container.clientHeight / n) - 50);
    for (const p of this.plots) p.uplot.setSize({ width, height });
  }

  // The user zoomed (a drag) or panned: every plot shows that range, and stops following.
  userRange(min, max) {
    if (min == null || max == null || !(max > min)) return;
    this.following = false;
    this.range = [min, max];
    this.applyRange();
  }

  selected(u) {
    const { left, width } = u.select;
    if (width < 2) return;
    const range = [u.posToVal(left, 'x'), u.posToVal(left + width, 'x')];
    u.setSelect({ left: 0, top: 0, width: 0, height: 0 }, false);
    this.userRange(...range);
  }

  live() {
    this.following = true;
    this.range = null;
    this.drawnVersion = -1;
  }

  // Frozen, each plot draws copies of the data as they were, so that zooming and panning
  // a frozen view show that moment and nothing newer.
  freeze(on) {
    this.frozen = on;
    if (on) {
      for (const p of this.plots) p.uplot.setData(this.data(p.columns).map((a) => a.slice()), false);
      this.applyRange();
    }
    this.drawnVersion = -1;
  }

  applyRange() {
    if (!this.range) return;
    for (const p of this.plots) p.uplot.setScale('x', { min: this.range[0], max: this.range[1] });
  }

  wheel(u, e) {
    e.preventDefault();
    const { min, max } = u.scales.x;
    if (min == null || max == null) return;
    const at = u.posToVal(e.offsetX, 'x');
    const factor = e.deltaY < 0 ? 0.8 : 1.25;
    this.userRange(at - (at - min) * factor, at + (max - at) * factor);
  }

  startPan(u, e) {
    const { min, max } = u.scales.x;
    if (min == null || max == null) return null;
    const startX = e.clientX;
    const perPixel = (max - min) / u.over.getBoundingClientRect().width;
    const move = (m) => {
      const shift = (startX - m.clientX) * perPixel;
      this.userRange(min + shift, max + shift);
    };
    const up = () => {
      document.removeEventListener('mousemove', move);
      document.removeEventListener('mouseup', up);
    };
    document.addEventListener('mousemove', move);
    document.addEventListener('mouseup', up);
    return null;
  }

  draw() {
    if (this.frozen || this.drawnVersion === this.store.version) return;
    this.drawnVersion = this.store.version;
    for (const p of this.plots) p.uplot.setData(this.data(p.columns), this.following);
    const t = this.store.latestTime();
    if (this.following && t !== undefined) {
      this.range = [Math.max(this.store.time[0], t - this.settings.windowS), t];
      if (!(this.range[1] > this.range[0])) this.range = [t - this.settings.windowS, t];
      this.applyRange();
      this.range = null;
    } else {
      this.applyRange();
    }
  }

  // The number of points plot k holds: what a test or a curious user can read.
  points(k = 0) {
    return this.plots[k]?.uplot.data[0].length ?? 0;
  }
}

// Live plots with uPlot: one or several plots stacked, each showing the variables the
// user put on it, with its legend beside it (scope/legend.js). The x range, shared by all
// plots, either follows the newest data (a window of N seconds) or stays where the user
// zoomed or panned or where a trigger put it; "freeze" holds the drawn data still while
// the run and the stream go on. The scope's cursors (scope/cursors.js) draw on every plot.
//
// Sizes: the plots share the height the main column leaves beside the 3D panel, each at
// least minPlotHeight tall (the column scrolls beyond that), so that a plot never paints
// over the 3D view or the side panels whatever the window's size.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { Legend } from './scope/legend.js';
import { niceTicks, tickLabels } from './ticks.js';

const legendWidth = 190; // px beside each plot
const minPlotHeight = 150; // px, axes included: at least three ticks at 40 px apart
const clickSlop = 3; // px a click may move and still be a click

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
    this.plots = []; // { uplot, columns: [column index], entries: legend entries, legend }
    this.following = true;
    this.frozen = false;
    this.range = null; // [min, max] while not following
    this.drawnVersion = -1;
    this.cursors = null; // set by the scope
    this.overlays = []; // (uplot, plot) => void: what the scope draws over the plots
    // The time the legends show while no plot is hovered (a replay's cursor); null: the
    // newest point.
    this.restTime = null;
    this.onRebuild = [];
    // The main column and the 3D panel beside the plots give the room: watch them, not the
    // plots' own box, whose height follows the plots.
    const observer = new ResizeObserver(() => this.resize());
    for (const e of [container.parentElement, ...container.parentElement.children]) if (e !== container) observer.observe(e);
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
      const chart = document.createElement('div');
      chart.className = 'plot-chart';
      const legendBox = document.createElement('div');
      legendBox.dataset.plot = String(k);
      element.append(chart, legendBox);
      this.container.append(element);
      const entries = this.entries(members);
      const legend = new Legend(legendBox, entries);
      const plot = { columns: members, entries, legend, uplot: null };
      plot.uplot = new uPlot(this.options(members, plot), this.data(members), chart);
      this.plots.push(plot);
    }
    this.drawnVersion = -1;
    this.resize();
    if (this.frozen) this.freeze(true);
    for (const f of this.onRebuild) f();
  }

  // What the legend, the cursors and the CSV name: each variable and its uPlot series
  // (with the min/max band, its max and min series follow its line).
  entries(members) {
    const stride = this.settings.envelope ? 3 : 1;
    return members.map((i, j) => {
      const c = this.columns[i];
      const series = 1 + j * stride;
      return { name: c.name, unit: c.unit, color: this.settings.vars[c.name].color, column: i, series,
        max: this.settings.envelope ? series + 1 : null, min: this.settings.envelope ? series + 2 : null };
    });
  }

  options(members, plot) {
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
      // The legend is our own, beside the plot (scope/legend.js).
      legend: { show: false },
      cursor: {
        // The hover is shared by all plots, so every legend reads the same time.
        sync: { key: 'cadmus-plots', setSeries: false },
        // A drag selects; the selection becomes the range here (not by uPlot itself), so
        // that only the user's gestures, never a resize, stop the view following.
        drag: { x: true, y: false, setScale: false },
        bind: {
          mousedown: (u, target, handler) => (e) => this.mousedown(u, e, handler),
          mouseup: (u, target, handler) => (e) => this.mouseup(u, e, handler),
          dblclick: () => () => this.dblclick(),
        },
      },
      hooks: {
        setSelect: [(u) => this.selected(u)],
        setCursor: [(u) => plot.legend.show(u, u.cursor.idx, this.restTime?.())],
        setData: [(u) => (u.cursor.idx == null ? plot.legend.show(u, null, this.restTime?.()) : null)],
        draw: [(u) => {
          for (const f of this.overlays) f(u, plot);
          this.cursors?.draw(u);
        }],
        ready: [(u) => u.over.addEventListener('wheel', (e) => this.wheel(u, e), { passive: false })],
      },
    };
  }

  // Shift or the middle button pans; a press on a cursor's line drags the cursor; any
  // other press may be a click (a cursor placed) or the start of a zoom drag.
  mousedown(u, e, handler) {
    if (e.shiftKey || e.button === 1) return this.startPan(u, e);
    if (this.cursors?.startDrag(u, e)) return null;
    this.pressedAt = { x: e.clientX, y: e.clientY };
    return handler(e);
  }

  mouseup(u, e, handler) {
    const p = this.pressedAt;
    this.pressedAt = null;
    const click = p && Math.abs(e.clientX - p.x) <= clickSlop && Math.abs(e.clientY - p.y) <= clickSlop;
    if (click && this.cursors && e.button === 0) {
      // Wait for a possible second click: a double-click goes back to live, places nothing.
      const t = u.posToVal(e.clientX - u.over.getBoundingClientRect().left, 'x');
      clearTimeout(this.clickTimer);
      this.clickTimer = setTimeout(() => this.cursors.place(t), 250);
    }
    return handler(e);
  }

  dblclick() {
    clearTimeout(this.clickTimer);
    this.live();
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

  // Each plot's share of the height the main column leaves beside its other panels (the
  // 3D view), never less than minPlotHeight; its width less the legend's.
  resize() {
    const n = Math.max(1, this.plots.length);
    const main = this.container.parentElement;
    const style = getComputedStyle(main);
    const gap = parseFloat(style.rowGap) || 0;
    let room = main.clientHeight - parseFloat(style.paddingTop) - parseFloat(style.paddingBottom);
    // Only what is stacked above or below the plots takes from their height, not what
    // stands beside them (the 3D view in a wide window).
    const own = this.container.getBoundingClientRect();
    for (const e of main.children) {
      const box = e.getBoundingClientRect();
      const stacked = box.left < own.right && box.right > own.left;
      if (e !== this.container && !e.hidden && stacked) room -= box.height + gap;
    }
    const plotGap = 6;
    const height = Math.max(minPlotHeight, Math.floor(room / n) - plotGap);
    const width = Math.max(200, this.container.clientWidth - legendWidth - 8);
    for (const p of this.plots) {
      if (p.uplot.width !== width || p.uplot.height !== height) p.uplot.setSize({ width, height });
      p.legend.element.style.height = `${height}px`;
    }
  }

  // A trigger's capture (or any script) shows [min, max] on every plot, and holds it.
  showRange(range) {
    if (this.frozen) this.freeze(true);
    this.userRange(range[0], range[1]);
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
    if (width <= clickSlop) return; // a click (a cursor), not a zoom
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

  // The legends again, where they rest (after restTime moved).
  showLegends() {
    for (const p of this.plots) if (p.uplot.cursor.idx == null) p.legend.show(p.uplot, null, this.restTime?.());
  }

  // The number of points plot k holds: what a test or a curious user can read.
  points(k = 0) {
    return this.plots[k]?.uplot.data[0].length ?? 0;
  }
}

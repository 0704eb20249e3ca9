// The page on a finished recording (`cadmus view RECORDING`, docs/monitor.md "Replay"):
// the whole run on open, zoom and pan (the plots' own drag, wheel and shift-drag) fetching
// the records of the visible range from api/data within a point budget, a cursor to scrub
// and play at a chosen speed, the events marked on the plots' time axis, and the variable
// table and the 3D view showing the record at the cursor (api/record). The run controls,
// the editors and the fault injection act on nothing here: they are hidden.
import { getJSON } from './api.js';

const speeds = [0.1, 0.25, 0.5, 1, 2, 5, 10, 25, 50, 100];
const $ = (id) => document.getElementById(id);
// The page's styles may lay an element out with `display`, which `hidden` alone loses to.
function hide(element) {
  if (!element) return;
  element.hidden = true;
  element.style.display = 'none';
}

function seconds(t) {
  return t == null ? '–' : `${Number(t).toFixed(3)} s`;
}

export class Replay {
  // layout: GET api/layout (with its `replay` part); the page's store, plots, event list
  // and controls, which the replay fills and drives instead of the live stream.
  constructor(layout, { store, plots, events, controls }) {
    Object.assign(this, { layout, store, plots, events });
    this.span = [layout.replay.from, layout.replay.to];
    this.stepS = layout.replay.record_step_s || layout.step_s;
    this.columnIndex = new Map(layout.columns.map((c, i) => [c.name, i]));
    this.cursor = this.span[0];
    this.record = null; // api/record at the cursor: { t, step, index, v }
    this.fetched = null; // the range and columns of the data in the store
    this.data = null; // what api/data said about it: { from, to, records, bucket, full }
    this.requests = 0;
    this.playing = false;
    this.speed = 1;
    this.hooked = new WeakSet();
    // The values "now" are the values at the cursor, for the table, the editors' hints
    // and the 3D view, which all ask the store for its latest.
    store.latest = (column) => this.record?.v[column] ?? undefined;
    store.latestTime = () => this.record?.t;
    this.hideLiveControls(controls);
    this.buildBar();
    events.clear();
    layout.replay.events.forEach((e) => events.add(e));
    // Double-click and the "Whole run" button show the whole run; there is nothing live.
    plots.live = () => this.showAll();
    plots.restTime = () => this.cursor; // the legends show the values at the cursor
    this.showAll();
    this.loadStatus();
    this.seek(this.cursor);
    const watch = () => {
      this.watch();
      requestAnimationFrame(watch);
    };
    requestAnimationFrame(watch);
    window.cadmusReplay = this; // for the browser test and the curious
  }

  hideLiveControls(controls) {
    controls.disable();
    hide($('run-controls'));
    hide($('command-reply'));
    for (const id of ['btn-set', 'btn-scale', 'hist-compute']) hide($(id)?.closest('section'));
    hide($('btn-freeze'));
    hide($('window-s')?.closest('label'));
    const whole = $('btn-live');
    if (whole) {
      whole.textContent = 'Whole run';
      whole.title = 'Show the whole run (also: double-click a plot)';
    }
    const hint = document.querySelector('#left .hint');
    if (hint) hint.textContent = hint.textContent.replace('Double-click: live', 'Double-click: whole run');
  }

  buildBar() {
    $('replay-bar').hidden = false;
    const speed = $('replay-speed');
    speed.replaceChildren(...speeds.map((s) => new Option(`${s}x`, String(s))));
    speed.value = '1';
    speed.addEventListener('change', () => {
      this.speed = Number(speed.value);
    });
    const slider = $('replay-slider');
    Object.assign(slider, { min: String(this.span[0]), max: String(this.span[1]), step: String(this.stepS) });
    slider.addEventListener('input', () => this.seek(Number(slider.value)));
    $('replay-play').addEventListener('click', () => (this.playing ? this.pause() : this.play()));
    // Space plays and pauses; the arrows step the cursor one record (with shift, one second).
    document.addEventListener('keydown', (e) => {
      if (['INPUT', 'SELECT', 'BUTTON'].includes(e.target.tagName)) return;
      if (e.key === ' ') {
        e.preventDefault();
        this.playing ? this.pause() : this.play();
      } else if (e.key === 'ArrowLeft' || e.key === 'ArrowRight') {
        e.preventDefault();
        const sign = e.key === 'ArrowLeft' ? -1 : 1;
        // Past the middle between two records, so that rounding in their times never
        // lands the cursor back on the record it left.
        const from = this.record?.t ?? this.cursor;
        this.seek(e.shiftKey ? this.cursor + sign : from + (sign > 0 ? 1.5 : -0.5) * this.stepS);
      }
    });
  }

  // How the recording ends, in the header's pill and above the plots.
  async loadStatus() {
    this.status = await getJSON('api/status');
    const pill = $('run-state');
    pill.textContent = this.status.complete ? 'replay: recording complete' : `replay: ${this.status.status}`;
    pill.className = `pill replay${this.status.complete ? '' : ' warn'}`;
    const message = $('replay-message');
    message.textContent = `Recording ${this.layout.replay.file}: ${this.status.message}`;
    message.className = this.status.complete ? 'hint' : 'hint warn';
  }

  showAll() {
    this.plots.userRange(this.span[0], this.span[1] > this.span[0] ? this.span[1] : this.span[0] + this.stepS);
  }

  // The columns on the plots now: what api/data is asked for.
  plottedColumns() {
    const s = this.plots.settings;
    const names = this.layout.columns.map((c) => c.name).filter((n) => s.vars[n] && s.vars[n].plot >= 0 && s.vars[n].plot < s.plots);
    return names.length ? names : this.layout.columns.slice(0, 1).map((c) => c.name);
  }

  // Each animation frame: new plots get the event and cursor marks; a changed range or
  // set of plotted columns is fetched once the user has stopped moving for a moment.
  watch() {
    for (const p of this.plots.plots) this.hook(p.uplot);
    const range = this.plots.range;
    if (!range) return;
    const key = `${range[0]}:${range[1]}:${this.plottedColumns().join(',')}`;
    if (key !== this.wanted) {
      this.wanted = key;
      this.wantedAt = performance.now();
    }
    if (this.wanted !== this.fetchedKey && performance.now() - this.wantedAt > 80 && !this.loading) this.fetch(range, key);
    if (this.playing) this.advance();
  }

  async fetch(range, key) {
    const columns = this.plottedColumns();
    const width = this.plots.container.clientWidth || 1000;
    const points = Math.min(4000, Math.max(200, Math.round(width * 2)));
    const query = `from=${range[0]}&to=${range[1]}&points=${points}&columns=${columns.map(encodeURIComponent).join(',')}`;
    this.loading = true;
    try {
      const d = await getJSON(`api/data?${query}`);
      this.fill(d, columns);
      this.fetchedKey = key;
      this.data = { from: d.from, to: d.to, records: d.records, bucket: d.bucket, full: d.full, frames: d.frames.length };
      this.requests += 1;
    } catch (error) {
      $('replay-message').textContent = `Could not read the recording's data: ${error.message}`;
      this.fetchedKey = key; // not again until the range changes
    } finally {
      this.loading = false;
    }
  }

  // The frames into the store the plots draw from, every other column empty.
  fill(d, columns) {
    const count = this.layout.columns.length;
    const at = columns.map((name) => this.columnIndex.get(name));
    this.store.clear();
    for (const f of d.frames) {
      const v = new Array(count).fill(null);
      const lo = new Array(count).fill(null);
      const hi = new Array(count).fill(null);
      at.forEach((c, k) => {
        v[c] = f.v[k];
        lo[c] = f.lo[k];
        hi[c] = f.hi[k];
      });
      this.store.add({ t: f.t, t0: f.t0, n: f.n, v, lo, hi });
    }
  }

  // The cursor to time t: the slider, the marks, and the record at t (one request at a
  // time; the newest position wins).
  seek(t) {
    this.cursor = Math.min(this.span[1], Math.max(this.span[0], t));
    $('replay-slider').value = String(this.cursor);
    this.redraw();
    this.plots.showLegends();
    if (this.recordLoading) {
      this.recordPending = true;
      return;
    }
    this.loadRecord();
  }

  async loadRecord() {
    this.recordLoading = true;
    try {
      do {
        this.recordPending = false;
        const at = this.cursor;
        this.record = await getJSON(`api/record?t=${at}`);
        this.recordFor = at;
        $('replay-time').textContent = `t = ${seconds(this.record.t)}, step ${this.record.step} of ${seconds(this.span[1])}`;
      } while (this.recordPending);
    } catch (error) {
      $('replay-time').textContent = `no record: ${error.message}`;
    } finally {
      this.recordLoading = false;
    }
  }

  play() {
    if (this.cursor >= this.span[1]) this.seek(this.span[0]);
    this.playing = true;
    this.lastTick = performance.now();
    $('replay-play').textContent = 'Pause';
    $('replay-play').classList.add('active');
  }

  pause() {
    this.playing = false;
    $('replay-play').textContent = 'Play';
    $('replay-play').classList.remove('active');
  }

  // Simulated time moves at `speed` times the wall clock; a cursor leaving the visible
  // range turns the page: the range moves on by its width.
  advance() {
    const now = performance.now();
    const dt = ((now - this.lastTick) / 1000) * this.speed;
    this.lastTick = now;
    this.seek(this.cursor + dt);
    const range = this.plots.range;
    if (range && this.cursor > range[1]) {
      const width = range[1] - range[0];
      const from = Math.min(this.cursor, this.span[1] - width);
      this.plots.userRange(Math.max(this.span[0], from), Math.max(this.span[0], from) + width);
    }
    if (this.cursor >= this.span[1]) this.pause();
  }

  // Every plot marks the events (dashed, orange, numbered as in Events) and the cursor
  // (solid) on its time axis.
  hook(u) {
    if (this.hooked.has(u)) return;
    this.hooked.add(u);
    // Added to the plot's own hooks, so that a plot made by a rebuild gets it too; a click
    // on a plot stays the plots' own (the scope's cursors), the slider moves this cursor.
    u.hooks.draw = [...(u.hooks.draw || []), (plot) => this.mark(plot)];
    u.redraw(false);
  }

  mark(u) {
    const { ctx } = u;
    const { left, top, width, height } = u.bbox;
    const x = (t) => u.valToPos(t, 'x', true);
    ctx.save();
    ctx.beginPath();
    ctx.rect(left, top, width, height);
    ctx.clip();
    ctx.lineWidth = Math.max(1, devicePixelRatio);
    ctx.strokeStyle = 'rgba(230, 120, 0, 0.85)';
    ctx.fillStyle = 'rgba(230, 120, 0, 0.85)';
    ctx.setLineDash([4 * devicePixelRatio, 3 * devicePixelRatio]);
    ctx.font = `${10 * devicePixelRatio}px sans-serif`;
    this.layout.replay.events.forEach((e, i) => {
      if (e.t == null) return;
      const px = x(e.t);
      ctx.beginPath();
      ctx.moveTo(px, top);
      ctx.lineTo(px, top + height);
      ctx.stroke();
      ctx.beginPath(); // a small flag at the top, where the eye looks for it
      ctx.moveTo(px, top);
      ctx.lineTo(px + 6 * devicePixelRatio, top + 4 * devicePixelRatio);
      ctx.lineTo(px, top + 8 * devicePixelRatio);
      ctx.fill();
      ctx.fillText(String(i + 1), px + 8 * devicePixelRatio, top + 9 * devicePixelRatio); // its number in Events
    });
    ctx.setLineDash([]);
    ctx.strokeStyle = 'rgba(20, 20, 20, 0.8)';
    ctx.beginPath();
    ctx.moveTo(x(this.cursor), top);
    ctx.lineTo(x(this.cursor), top + height);
    ctx.stroke();
    ctx.restore();
  }

  redraw() {
    for (const p of this.plots.plots) p.uplot.redraw(false);
  }
}

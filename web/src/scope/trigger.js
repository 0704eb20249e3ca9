// An oscilloscope's trigger on the decimated stream (store.js): a level, an edge
// (rising, falling, either) on one column, a pre- and a post-trigger time, single shot
// or normal. Pure logic, no DOM: trigger_panel.js shows it, tests/web/trigger.test.mjs
// checks it.
//
// A frame holds the last value, the minimum and the maximum of the records in its window,
// so a crossing is found from the envelope as well as from the last values: a spike that
// rose through the level and fell back between two frames is still caught. The crossing
// lies between the previous frame's last record (time t of frame i-1) and this frame's
// last record (time t of frame i): the trigger time is known to one frame period.

// Whether the records from the previous frame's last value `before` through a frame
// (its minimum `lo`, maximum `hi`, last value `last`) certainly crossed `level` upward:
// a record below the level followed by one at or above it. Returns false when the
// envelope cannot tell (a frame that starts above, dips below and ends below may or may
// not have come back up in between).
export function risesThrough(before, lo, hi, last, level) {
  if (before == null || lo == null || hi == null || last == null) return false;
  return (before < level && hi >= level) || (lo < level && last >= level);
}

export function fallsThrough(before, lo, hi, last, level) {
  if (before == null || lo == null || hi == null || last == null) return false;
  return (before > level && lo <= level) || (hi > level && last <= level);
}

function crosses(edge, before, lo, hi, last, level) {
  if (edge === 'rising') return risesThrough(before, lo, hi, last, level);
  if (edge === 'falling') return fallsThrough(before, lo, hi, last, level);
  return risesThrough(before, lo, hi, last, level) || fallsThrough(before, lo, hi, last, level);
}

// The time within (tBefore, tAfter] at which the level was crossed: interpolated on the
// last values when they lie on either side of the level (a signal slow against the
// frame), else the middle of the window (a spike known only from the envelope).
export function crossingTime(tBefore, before, tAfter, after, level) {
  const bracketed = (before - level) * (after - level) <= 0 && after !== before;
  if (bracketed) return tBefore + ((level - before) / (after - before)) * (tAfter - tBefore);
  return (tBefore + tAfter) / 2;
}

// The first index i >= from with time[i] > t (time ascending).
export function firstAfter(time, t, from = 0) {
  let lo = from;
  let hi = time.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (time[mid] > t) hi = mid;
    else lo = mid + 1;
  }
  return lo;
}

// The first crossing in store's frames with time in (after, until]; null if none.
// Returns { t, index, bracket: [t of the frame before, t of the frame] }.
export function findCrossing(store, column, level, edge, after, until) {
  const time = store.time;
  const last = store.last[column];
  const lo = store.lo[column];
  const hi = store.hi[column];
  for (let i = Math.max(1, firstAfter(time, after)); i < time.length && time[i] <= until; i++) {
    if (!crosses(edge, last[i - 1], lo[i], hi[i], last[i], level)) continue;
    const t = crossingTime(time[i - 1], last[i - 1], time[i], last[i], level);
    return { t: Math.min(time[i], Math.max(time[i - 1], t)), index: i, bracket: [time[i - 1], time[i]] };
  }
  return null;
}

// The trigger's states: 'off'; 'armed' (waiting for a crossing); 'capturing' (crossed,
// the post-trigger time still to come); 'held' (single shot: the capture is shown and
// kept); in normal mode after a capture it is 'armed' again with `capture` the latest.
export class Trigger {
  constructor() {
    this.column = 0;
    this.level = 0;
    this.edge = 'rising';
    this.preS = 1;
    this.postS = 1;
    this.mode = 'single';
    this.state = 'off';
    this.capture = null; // { t, bracket, range: [t - pre, t + post], complete }
    this.pending = null;
    this.scanned = -Infinity; // frames up to this time have been looked at
    this.captures = 0;
  }

  configure(options) {
    Object.assign(this, options);
  }

  // Looks for crossings after `from` (the present, live; a replay may start earlier).
  arm(from) {
    this.state = 'armed';
    this.pending = null;
    if (this.mode === 'single') this.capture = null;
    this.scanned = from ?? -Infinity;
  }

  disarm() {
    this.state = 'off';
    this.pending = null;
  }

  // Looks at the frames up to `now` (live: the newest frame; replay: the playhead).
  // Returns the capture once it is complete (the post-trigger time has passed), else null.
  update(store, now) {
    if (this.state === 'off' || this.state === 'held' || now == null) return null;
    if (this.state === 'armed') {
      const hit = findCrossing(store, this.column, this.level, this.edge, this.scanned, now);
      this.scanned = hit ? hit.t : Math.max(this.scanned, now);
      if (!hit) return null;
      this.pending = { t: hit.t, bracket: hit.bracket, range: [hit.t - this.preS, hit.t + this.postS] };
      this.state = 'capturing';
    }
    if (now < this.pending.range[1]) return null;
    this.capture = this.pending;
    this.pending = null;
    this.captures += 1;
    if (this.mode === 'single') {
      this.state = 'held';
    } else {
      // Normal: look again from the end of this capture, as a scope re-arms after its sweep.
      this.state = 'armed';
      this.scanned = this.capture.range[1];
    }
    return this.capture;
  }
}

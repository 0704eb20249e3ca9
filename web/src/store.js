// The frames received so far, column by column, in arrays uPlot can draw: time, the last
// value of every window, and its minimum and maximum. Bounded: the oldest are dropped.

export class FrameStore {
  constructor(columnCount, capacity = 30000) {
    this.columnCount = columnCount;
    this.capacity = capacity;
    this.clear();
  }

  clear() {
    this.time = [];
    this.last = Array.from({ length: this.columnCount }, () => []);
    this.lo = Array.from({ length: this.columnCount }, () => []);
    this.hi = Array.from({ length: this.columnCount }, () => []);
    this.received = 0; // frames since the page opened, kept across trimming
    this.version = 0; // changes whenever the arrays do
  }

  // A frame from the stream: { t, t0, n, v: [...], lo: [...], hi: [...] }.
  add(frame) {
    this.time.push(frame.t);
    for (let c = 0; c < this.columnCount; c++) {
      this.last[c].push(frame.v[c]);
      this.lo[c].push(frame.lo[c]);
      this.hi[c].push(frame.hi[c]);
    }
    this.received += 1;
    this.version += 1;
    // Trimming a tenth at a time keeps the cost of splice rare.
    if (this.time.length > this.capacity * 1.1) this.trim(this.time.length - this.capacity);
  }

  trim(count) {
    this.time.splice(0, count);
    for (const arrays of [this.last, this.lo, this.hi]) arrays.forEach((a) => a.splice(0, count));
  }

  get length() {
    return this.time.length;
  }

  latest(column) {
    const a = this.last[column];
    return a.length ? a[a.length - 1] : undefined;
  }

  latestTime() {
    return this.time.length ? this.time[this.time.length - 1] : undefined;
  }
}

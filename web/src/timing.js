// The run's timing and recording state from the status events: steps, simulated and wall
// time, real-time factor, steps per second, overruns, lost records, and the coarse
// compute and latency histograms (bin b holds [2^b, 2^(b+1)) ns).

function duration(ns) {
  if (ns < 1e3) return `${ns.toFixed(0)} ns`;
  if (ns < 1e6) return `${(ns / 1e3).toPrecision(3)} µs`;
  if (ns < 1e9) return `${(ns / 1e6).toPrecision(3)} ms`;
  return `${(ns / 1e9).toPrecision(3)} s`;
}

function number(v, digits = 3) {
  return v == null ? '–' : Number(v).toPrecision(digits);
}

// Bars for the non-empty bins, heights by log(1 + count) so a rare long step still shows.
export function drawHistogram(canvas, counts) {
  const g = canvas.getContext('2d');
  const { width, height } = canvas;
  g.clearRect(0, 0, width, height);
  const used = counts.map((c, b) => (c > 0 ? b : -1)).filter((b) => b >= 0);
  g.fillStyle = '#555';
  g.font = '10px sans-serif';
  if (!used.length) {
    g.fillText('no steps yet', 4, height / 2);
    return;
  }
  const first = used[0], last = used[used.length - 1];
  const bins = last - first + 1;
  const barWidth = (width - 8) / bins;
  const top = Math.log1p(Math.max(...counts));
  for (let b = first; b <= last; b++) {
    const h = (Math.log1p(counts[b]) / top) * (height - 24);
    g.fillStyle = '#1f77b4';
    g.fillRect(4 + (b - first) * barWidth, height - 14 - h, Math.max(1, barWidth - 1), h);
  }
  g.fillStyle = '#333';
  g.fillText(duration(2 ** first), 4, height - 2);
  const right = duration(2 ** (last + 1));
  g.fillText(right, width - 4 - g.measureText(right).width, height - 2);
}

export class TimingPanel {
  constructor(table, computeCanvas, latencyCanvas, latencyTitle) {
    this.table = table;
    this.computeCanvas = computeCanvas;
    this.latencyCanvas = latencyCanvas;
    this.latencyTitle = latencyTitle;
    this.previous = null; // the last status, for the steps per second between two of them
  }

  update(s) {
    const now = performance.now();
    let recent = null;
    if (this.previous && now > this.previous.at && s.steps >= this.previous.steps) {
      recent = ((s.steps - this.previous.steps) * 1000) / (now - this.previous.at);
    }
    this.previous = { at: now, steps: s.steps };
    const lost = s.lost_records;
    const rows = [
      ['steps', s.steps, 'steps'],
      ['simulated time', `${number(s.simulated_s, 6)} s`, 'simulated'],
      ['wall time', `${number(s.wall_s, 6)} s`, 'wall'],
      ['real-time factor', number(s.real_time_factor), 'rtf'],
      ['steps per second (now)', recent == null ? '–' : number(recent), 'steps-per-s'],
      ['steps per second (mean)', number(s.steps_per_s), 'steps-per-s-mean'],
      ['overruns', s.overruns, 'overruns', s.overruns > 0],
      ['missed periods', s.missed_periods, 'missed', s.missed_periods > 0],
      ['lost records', lost, 'lost', lost > 0],
      ['monitor frames', s.monitor.frames, 'frames'],
      ['records seen by monitor', s.monitor.records, 'records'],
    ];
    this.table.replaceChildren(
      ...rows.map(([label, value, key, warn]) => {
        const tr = document.createElement('tr');
        tr.dataset.key = key;
        if (warn) tr.className = 'warn';
        tr.innerHTML = `<th></th><td></td>`;
        tr.children[0].textContent = label;
        tr.children[1].textContent = String(value);
        return tr;
      }),
    );
    drawHistogram(this.computeCanvas, s.compute.counts);
    // A lockstep run waits for its controller, not for a deadline: its cycle is what there is to see.
    const lockstep = s.cycle && s.cycle.counts.some((c) => c > 0);
    this.latencyTitle.textContent = lockstep ? "Controller's cycle (one step's start to the next)" : 'Wake-up latency';
    drawHistogram(this.latencyCanvas, lockstep ? s.cycle.counts : s.latency.counts);
  }
}

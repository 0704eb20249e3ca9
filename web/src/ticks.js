// Value-axis ticks a person can read whatever the signal's size: steps of 1, 2 or 5
// times a power of ten, at least three ticks over any range (a flat or tiny signal
// included), and labels in engineering notation with SI prefixes (120 µ, 2.5 k), so a
// pointing error of 1e-4 rad shows its size instead of a single "0".

const prefixes = { '-24': 'y', '-21': 'z', '-18': 'a', '-15': 'f', '-12': 'p', '-9': 'n', '-6': 'µ', '-3': 'm',
  0: '', 3: 'k', 6: 'M', 9: 'G', 12: 'T', 15: 'P', 18: 'E' };

// Tick values over [min, max]: at least three, at a 1-2-5 step.
export function niceTicks(min, max, target = 5) {
  if (!Number.isFinite(min) || !Number.isFinite(max)) return [];
  if (max < min) [min, max] = [max, min];
  if (max === min) {  // a flat signal: a small band around it
    const pad = Math.abs(min) * 0.05 || 1;
    min -= pad;
    max += pad;
  }
  // The finest 1-2-5 step that gives no more than 2 x target - 1 ticks, and at least 3.
  // A small target (a short plot) may fall between two steps, one giving too many and the
  // next fewer than 3 (-20..96 for 3: 20 gives six, 50 gives two): then the coarsest step
  // that still gives 3, so that the ticks stay at a 1-2-5 step.
  const magnitude = 10 ** Math.floor(Math.log10((max - min) / target));
  let coarsest = null;
  for (const m of [0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50]) {
    const step = m * magnitude;
    const ticks = [];
    for (let k = Math.ceil(min / step - 1e-9); k * step <= max + step * 1e-9; k++) ticks.push(k === 0 ? 0 : k * step);
    if (ticks.length >= 3 && ticks.length <= 2 * target - 1) return ticks;
    if (ticks.length >= 3) coarsest = ticks;
  }
  return coarsest ?? [min, (min + max) / 2, max];
}

// Labels for the ticks, all with one SI prefix (from the largest magnitude) and as many
// decimals as the step needs to tell neighbours apart.
export function tickLabels(ticks) {
  if (!ticks.length) return [];
  const largest = Math.max(...ticks.map(Math.abs));
  if (largest === 0) return ticks.map(() => '0');
  const exponent = Math.min(18, Math.max(-24, 3 * Math.floor(Math.log10(largest) / 3)));
  const scale = 10 ** exponent;
  const step = ticks.length > 1 ? Math.abs(ticks[1] - ticks[0]) / scale : largest / scale;
  const decimals = Math.min(12, Math.max(0, -Math.floor(Math.log10(step) + 1e-9)));
  return ticks.map((v) => {
    const text = (v / scale).toFixed(decimals);
    return `${Number(text) === 0 ? (0).toFixed(decimals) : text}${v === 0 && exponent !== 0 ? '' : prefixes[exponent]}`;
  });
}

// The monitor's value-axis ticks (web/src/ticks.js): at least three readable ticks
// whatever the signal's size, and labels that show that size (engineering notation
// with SI prefixes), never a single "0".
import assert from 'node:assert/strict';
import test from 'node:test';
import { niceTicks, tickLabels } from '../../web/src/ticks.js';

const cases = [
  [-1.3e-4, 2.2e-4], // an antenna's pointing error in rad
  [0, 1], [-35, 35], [59.2, 60.6], [0.999999, 1.000001], [1.2e6, 1.9e6], [3, 3], [0, 0], [-2e-9, -1e-9],
];

test('at least three ticks, at one 1-2-5 step, inside the range', () => {
  for (const [min, max] of cases) {
    const ticks = niceTicks(min, max);
    assert.ok(ticks.length >= 3 && ticks.length <= 9, `${min}..${max}: ${ticks}`);
    const step = ticks[1] - ticks[0];
    const mantissa = step / 10 ** Math.floor(Math.log10(step) + 1e-9);
    assert.ok([1, 2, 5].some((m) => Math.abs(mantissa - m) < 1e-6), `${min}..${max}: step ${step}`);
    for (let i = 2; i < ticks.length; i++) assert.ok(Math.abs(ticks[i] - ticks[i - 1] - step) < step * 1e-6);
    if (min !== max) for (const t of ticks) assert.ok(t >= min - step * 1e-6 && t <= max + step * 1e-6, `${t} outside ${min}..${max}`);
  }
});

test('a short plot (few ticks wanted) still gets a 1-2-5 step, never a bare min, middle, max', () => {
  for (const target of [2, 3, 4]) {
    for (const [min, max] of [...cases, [-20, 96], [-4.1, 1.3], [119.8, 125.7]]) {
      if (min === max) continue;
      const ticks = niceTicks(min, max, target);
      assert.ok(ticks.length >= 3, `${min}..${max} for ${target}: ${ticks}`);
      const step = ticks[1] - ticks[0];
      const mantissa = step / 10 ** Math.floor(Math.log10(step) + 1e-9);
      assert.ok([1, 2, 5].some((m) => Math.abs(mantissa - m) < 1e-6), `${min}..${max} for ${target}: step ${step}`);
    }
  }
  assert.deepEqual(niceTicks(-20, 96, 3), [-20, 0, 20, 40, 60, 80]);
});

test('labels tell neighbouring ticks apart and carry the size as an SI prefix', () => {
  for (const [min, max] of cases) {
    const labels = tickLabels(niceTicks(min, max));
    assert.equal(new Set(labels).size, labels.length, `${min}..${max}: ${labels}`);
  }
  assert.deepEqual(tickLabels(niceTicks(-1.3e-4, 2.2e-4)), ['-100µ', '-50µ', '0', '50µ', '100µ', '150µ', '200µ']);
  assert.deepEqual(tickLabels([0, 0.5, 1]), ['0.0', '0.5', '1.0']);
  assert.deepEqual(tickLabels([1.2e6, 1.4e6, 1.6e6, 1.8e6]), ['1.2M', '1.4M', '1.6M', '1.8M']);
  assert.deepEqual(tickLabels([-20, 0, 20]), ['-20', '0', '20']);
});

// The scope's trigger (web/src/scope/trigger.js) on frames decimated as the monitor's
// sink does (docs/monitor.md "The stream": the last value, the minimum and the maximum of
// each window), fed into the page's own FrameStore: the crossing is found within one
// frame period of where the full-rate signal crossed, a spike between two frames is
// caught, single shot holds, normal re-arms.
import assert from 'node:assert/strict';
import test from 'node:test';
import { FrameStore } from '../../web/src/store.js';
import { Trigger, findCrossing, risesThrough, fallsThrough } from '../../web/src/scope/trigger.js';

const step = 0.001;
const perFrame = 33; // 1 kHz records in 30 Hz frames

// Frames of signal(t) sampled every `step` from 0 to `seconds`, `perFrame` records a window.
function framesOf(signal, seconds) {
  const store = new FrameStore(1);
  const records = Math.round(seconds / step);
  for (let k = 1; k <= records; k += perFrame) {
    const ts = [];
    for (let j = k; j < Math.min(records + 1, k + perFrame); j++) ts.push(j * step);
    const vs = ts.map(signal);
    store.add({ t: ts.at(-1), t0: ts[0], n: ts.length, v: [vs.at(-1)], lo: [Math.min(...vs)], hi: [Math.max(...vs)] });
  }
  return store;
}

// The first full-rate record at which the signal is past the level in the edge's sense.
function trueCrossing(signal, level, edge, after, seconds) {
  for (let k = Math.ceil(after / step) + 1; k * step <= seconds; k++) {
    const a = signal((k - 1) * step);
    const b = signal(k * step);
    if ((edge !== 'falling' && a < level && b >= level) || (edge !== 'rising' && a > level && b <= level)) return k * step;
  }
  return null;
}

const framePeriod = perFrame * step;

test('a slow ramp: the trigger time within one frame period of the true crossing', () => {
  const ramp = (t) => 3 * t - 2;
  for (const level of [0.1234, 1.5, 4.321]) {
    const store = framesOf(ramp, 3);
    const hit = findCrossing(store, 0, level, 'rising', -Infinity, Infinity);
    const truth = trueCrossing(ramp, level, 'rising', 0, 3);
    assert.ok(hit, `level ${level}`);
    assert.ok(Math.abs(hit.t - truth) <= framePeriod, `level ${level}: ${hit.t} against ${truth}`);
    assert.ok(hit.bracket[0] < truth && truth <= hit.bracket[1]);
    assert.equal(findCrossing(store, 0, level, 'falling', -Infinity, Infinity), null, 'a ramp up never falls');
  }
});

test('a spike of three records between two frames is caught from the envelope', () => {
  const spike = (t) => (t > 1.2005 && t < 1.2035 ? 5 : 0);
  const store = framesOf(spike, 2);
  // The last values never show it.
  assert.ok(store.last[0].every((v) => v === 0));
  const up = findCrossing(store, 0, 2.5, 'rising', -Infinity, Infinity);
  const down = findCrossing(store, 0, 2.5, 'falling', -Infinity, Infinity);
  for (const hit of [up, down]) {
    assert.ok(hit);
    assert.ok(Math.abs(hit.t - 1.202) <= framePeriod, `${hit.t}`);
  }
  assert.equal(findCrossing(store, 0, 6, 'either', -Infinity, Infinity), null, 'above the spike: nothing');
});

test('what the envelope cannot tell is not taken for a crossing', () => {
  // Starts above, dips below, ends below: it may never have risen again.
  assert.equal(risesThrough(3, 0, 3, 0, 1), false);
  assert.equal(fallsThrough(3, 0, 3, 0, 1), true);
  // Starts below, ends below, went above in between: both edges happened.
  assert.equal(risesThrough(0, 0, 3, 0, 1), true);
  assert.equal(fallsThrough(0, 0, 3, 0, 1), true);
  assert.equal(risesThrough(null, 0, 3, 3, 1), false, 'a gap (null) is no crossing');
});

test('single shot: caught once, complete after the post time, then held', () => {
  const square = (t) => (Math.floor(t / 0.5) % 2 === 0 ? 0 : 1); // rises at 0.5, 1.5, 2.5
  const store = framesOf(square, 3);
  const trigger = new Trigger();
  trigger.configure({ column: 0, level: 0.5, edge: 'rising', preS: 0.2, postS: 0.3, mode: 'single' });
  trigger.arm(0.6); // after the first rise
  assert.equal(trigger.update(store, 1.6), null, 'the post time has not passed yet');
  assert.equal(trigger.state, 'capturing');
  const capture = trigger.update(store, 1.9);
  assert.ok(capture);
  assert.ok(Math.abs(capture.t - 1.5) <= framePeriod, `${capture.t}`);
  assert.deepEqual(capture.range, [capture.t - 0.2, capture.t + 0.3]);
  assert.equal(trigger.state, 'held');
  assert.equal(trigger.update(store, 3), null, 'held: the rise at 2.5 s is not taken');
  assert.equal(trigger.capture, capture);
});

test('normal: re-armed after each capture, the latest capture kept', () => {
  const square = (t) => (Math.floor(t / 0.5) % 2 === 0 ? 0 : 1);
  const store = framesOf(square, 3);
  const trigger = new Trigger();
  trigger.configure({ column: 0, level: 0.5, edge: 'either', preS: 0.1, postS: 0.1, mode: 'normal' });
  trigger.arm(0);
  const times = [];
  for (let now = 0.05; now <= 3; now += framePeriod) {
    const c = trigger.update(store, now);
    if (c) times.push(c.t);
  }
  const expected = [0.5, 1, 1.5, 2, 2.5];
  assert.equal(times.length, expected.length, `${times}`);
  times.forEach((t, i) => assert.ok(Math.abs(t - expected[i]) <= framePeriod, `${times}`));
  assert.equal(trigger.state, 'armed');
  assert.equal(trigger.captures, 5);
});

test('a flat signal never triggers', () => {
  const store = framesOf(() => 1, 2);
  const trigger = new Trigger();
  trigger.configure({ column: 0, level: 1, edge: 'either', mode: 'single' });
  trigger.arm(-Infinity);
  assert.equal(trigger.update(store, 2), null);
  assert.equal(trigger.state, 'armed');
});

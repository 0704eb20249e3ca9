// The trigger catching a fault injected mid-run, as a user would do it: `cadmus run` on
// the spindle speed loop (tests/scenarios/spindle_scope_fault.yaml: PI reference
// controller over a pty, lockstep, paced at real time, recorded at every step). Once the
// speed has settled at its 1200 rpm reference, the page arms a single-shot trigger on the
// speed (falling through a level below it), then applies a +5 rad/s bias to the speed
// sensor from its fault controls. The controller, reading the speed high, slows the
// spindle: the trigger must catch the speed falling through the level, at the time the
// full-rate recording says it did (within the frame that held the crossing, one frame
// period of the stream), and the view must hold the capture with the pre- and
// post-trigger time asked while the run goes on. Screenshots at both window sizes.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';

import { exitWithin, openMonitor, setting, startCadmus } from './browser_support.mjs';
import { resizeTo, screenshotDir, screenshotPath, settle, sizes } from './scope_support.mjs';

const level = 123; // rad/s, below the 125.66 rad/s reference, above where the bias leaves it
const bias = 5; // rad/s on the speed sensor: the speed settles near 120.66 rad/s
const preS = 0.5;
const postS = 1.5;

// The recording at full rate: { time: [...], omega: [...] } from `cadmus export`.
function recorded(log) {
  const csv = path.join(screenshotDir(), 'scope_fault.csv');
  execFileSync(setting('CADMUS_EXE'), ['export', log, '--format', 'csv', '--out', csv, '--variables', 'omega']);
  const lines = readFileSync(csv, 'utf8').trimEnd().split('\n');
  const header = lines[0].split(',');
  const ti = header.indexOf('time_s');
  const wi = header.indexOf('omega');
  assert.ok(ti >= 0 && wi >= 0, `columns in ${header}`);
  const rows = lines.slice(1).map((l) => l.split(','));
  return { time: rows.map((r) => Number(r[ti])), omega: rows.map((r) => Number(r[wi])) };
}

test('a single-shot trigger catches a sensor bias injected from the page', { timeout: 280_000 }, async (t) => {
  const out = setting('CADMUS_BROWSER_OUT');
  const log = path.join(out, 'scope_fault.cadlog');
  const run = startCadmus(['run', setting('CADMUS_SCOPE_FAULT_SCENARIO'), '--monitor', '--pace', '1', '--record', log]);
  const { page, problems } = await openMonitor(t, run);
  await resizeTo(page, sizes[0]);
  assert.equal(await page.inputValue('tr[data-column="omega"] select'), '0', 'the speed is on the first plot');
  // The speed settles at the reference (the ramp reaches it at 1.257 s).
  await page.waitForFunction(() => {
    const m = window.cadmusMonitor;
    return m.store.latestTime() > 3 && Math.abs(m.latest('omega') - 125.66) < 0.5;
  }, null, { timeout: 60_000 });

  // Arm: the speed, falling through the level, 0.5 s before and 1.5 s after, single shot.
  await page.selectOption('#trigger-variable', 'omega');
  await page.fill('#trigger-level', String(level));
  await page.selectOption('#trigger-edge', 'falling');
  await page.fill('#trigger-pre', String(preS));
  await page.fill('#trigger-post', String(postS));
  await page.selectOption('#trigger-mode', 'single');
  await page.click('#btn-arm');
  assert.equal(await page.getAttribute('#trigger-state', 'data-state'), 'armed');
  assert.equal(await page.textContent('#trigger-state'), 'armed: waiting for omega to fall through 123.0 rad/s');
  // Nothing crosses while the speed holds: still armed a second later.
  const armedAt = await page.evaluate(() => window.cadmusMonitor.store.latestTime());
  await page.waitForFunction((t0) => window.cadmusMonitor.store.latestTime() > t0 + 1, armedAt, { timeout: 20_000 });
  assert.equal(await page.getAttribute('#trigger-state', 'data-state'), 'armed');

  // The fault, from the page's fault controls: the speed sensor reads 5 rad/s high.
  await page.selectOption('#fault-register', '1');
  await page.selectOption('#fault-kind', 'bias');
  await page.fill('#fault-value', String(bias));
  await page.click('#btn-fault');
  await page.waitForFunction(() => document.querySelector('#command-reply').className === 'reply ok', null, { timeout: 5_000 });
  await page.waitForFunction(() => window.cadmusMonitor.scope.trigger.state === 'held', null, { timeout: 30_000 });
  const capture = await page.evaluate(() => window.cadmusMonitor.scope.trigger.capture);
  const faultEvent = await page.evaluate((text) => [...document.querySelectorAll('#event-list li')]
    .map((li) => li.textContent).find((s) => s.includes(text)), `sensor register 1: bias ${bias}`);
  assert.ok(faultEvent, 'the fault is in the event list');
  const faultT = Number(faultEvent.match(/t = ([\d.]+) s/)[1]);
  assert.ok(capture.t > faultT, `triggered at ${capture.t} s, before the fault at ${faultT} s`);
  assert.equal(await page.textContent('#trigger-state'),
    `triggered at t = ${capture.t.toFixed(3)} s; held (single shot): ${preS} s before, ${postS} s after`);

  // The view holds the capture, [t - pre, t + post], while frames keep arriving.
  const shown = () => page.evaluate(() => window.cadmusMonitor.plots.plots.map((p) => [p.uplot.scales.x.min, p.uplot.scales.x.max]));
  for (const [min, max] of await shown()) {
    assert.ok(Math.abs(min - (capture.t - preS)) < 1e-9 && Math.abs(max - (capture.t + postS)) < 1e-9, `${min}..${max}`);
  }
  const frames = await page.evaluate(() => window.cadmusMonitor.frames);
  await page.waitForFunction((f) => window.cadmusMonitor.frames > f + 30, frames, { timeout: 20_000 });
  assert.deepEqual(await shown(), (await shown()).map(() => [capture.t - preS, capture.t + postS]));
  assert.equal(await page.evaluate(() => window.cadmusMonitor.plots.following), false);
  // The capture is drawn: the speed's line inside the view goes from above to below the level.
  const inView = await page.evaluate(() => {
    const u = window.cadmusMonitor.plots.plots[0].uplot;
    const e = window.cadmusMonitor.plots.plots[0].entries.find((x) => x.name === 'omega');
    const v = u.data[e.series].filter((_, i) => u.data[0][i] >= u.scales.x.min && u.data[0][i] <= u.scales.x.max);
    return [Math.max(...v), Math.min(...v)];
  });
  assert.ok(inView[0] > level && inView[1] < level, `${inView}`);
  for (const size of sizes) {
    await resizeTo(page, size);
    await settle(page);
    assert.deepEqual(await shown(), (await shown()).map(() => [capture.t - preS, capture.t + postS]), 'a resize keeps the capture');
    await page.screenshot({ path: screenshotPath('scope_fault', 'none', size) });
  }

  // Stop the run from the page; the recording then says where the speed really crossed.
  await page.click('#btn-stop');
  const code = await exitWithin(run, 60_000);
  assert.equal(code, 0, run.output());
  assert.deepEqual(problems, [], 'no script errors on the page');
  const { time, omega } = recorded(log);
  const k = time.findIndex((tk, i) => i > 0 && tk > faultT && omega[i - 1] > level && omega[i] <= level);
  assert.ok(k > 0, 'the recording shows the speed falling through the level after the fault');
  const crossed = time[k];
  // Between the frames the trigger bracketed it with, and so within one frame period.
  const framePeriod = capture.bracket[1] - capture.bracket[0];
  assert.ok(capture.bracket[0] < crossed && crossed <= capture.bracket[1] + 1e-9,
    `crossed at ${crossed} s, outside the frame ${capture.bracket}`);
  assert.ok(Math.abs(capture.t - crossed) <= framePeriod, `triggered at ${capture.t} s, crossed at ${crossed} s`);
  // And the stream's frame period is what the docs say: about 1/30 s of a run paced at real time.
  assert.ok(framePeriod < 0.1, `a frame of ${framePeriod} s`);
  console.log(`fault at ${faultT} s; crossed ${level} rad/s at ${crossed} s (recording); triggered at ` +
    `${capture.t.toFixed(4)} s, frame ${capture.bracket.map((x) => x.toFixed(3)).join('..')} s`);
});

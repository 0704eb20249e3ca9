// The antenna demo as `make run` shows it, in headless Chromium: `cadmus run` on the
// antenna scenario with its reference controller over a pty, paced, serving the monitor.
// The page must open on the antenna's 3D view with every value it binds present in the
// run, label its azimuth and elevation with their angles and mark north where the
// plant's frame has it, plot the signal strength as the controller locks on, and the
// run must finish by itself (the satellite sets), after which the page shows the run's
// score and says how it ended in the run's own words. Screenshots land in
// CADMUS_BROWSER_OUT (and its screenshots folder, at 1280x720 and 1920x1080). Every wait
// is bounded. Run by ctest (tests/integration/monitor.cmake).
import assert from 'node:assert/strict';
import path from 'node:path';
import { test } from 'node:test';

import { exitWithin, openMonitor, setting, startCadmus } from './browser_support.mjs';
import { screenshotsAt } from './views_support.mjs';

// The smallest difference of two angles, in (-pi, pi].
const angleBetween = (a, b) => Math.atan2(Math.sin(a - b), Math.cos(a - b));
// The labels' text for angles in radians: an azimuth within a half turn of east, an
// elevation as it is.
const azimuthDegrees = (rad) => `${((angleBetween(rad, 0) * 180) / Math.PI).toFixed(1)}°`;
const elevationDegrees = (rad) => `${((rad * 180) / Math.PI).toFixed(1)}°`;

// The view's labels show the bound angles, and its geometry puts the dish where the
// plant's frame has it: its horizontal look from east towards north (the compass's N
// and E marks) by the azimuth, and up by the elevation. Within 1e-6 rad: the scene's
// single-precision matrices. The view draws, and is read, in one task of the page, so
// that no frame arrives in between.
async function checkLabelsAndNorth(page, where) {
  const shown = await page.evaluate(() => {
    const view = window.cadmusView3D;
    view.dirty = true;
    view.render();
    const text = (name) => document.querySelector(`.view3d-label[data-label="${name}"]`)?.textContent;
    const plain = (v) => [v.x, v.y, v.z];
    const m = window.cadmusMonitor;
    const found = view.active.model.inspect();
    return { azimuth: text('azimuth'), elevation: text('elevation'), north: text('north'), east: text('east'),
      psi: m.latest('psi'), theta: m.latest('theta'),
      northDir: plain(found.north), eastDir: plain(found.east), boresight: plain(found.boresight) };
  });
  assert.equal(shown.azimuth, `azimuth ${azimuthDegrees(shown.psi)} from east`, where);
  assert.equal(shown.elevation, `elevation ${elevationDegrees(shown.theta)}`, where);
  assert.equal(shown.north, 'N', where);
  assert.equal(shown.east, 'E', where);
  const { northDir: north, eastDir: east, boresight } = shown;
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  assert.ok(Math.abs(dot(north, east)) < 1e-6, `north and east at right angles ${where}`);
  const azimuth = Math.atan2(dot(boresight, north), dot(boresight, east));
  assert.ok(Math.abs(angleBetween(azimuth, shown.psi)) < 1e-6, `the dish looks at ${azimuth} rad, psi is ${shown.psi} ${where}`);
  assert.ok(Math.abs(Math.asin(boresight[1]) - shown.theta) < 1e-6, `the dish's elevation ${where}`);
  // The labels are on the canvas, where a reader sees them.
  const boxes = await page.evaluate(() => {
    const view = document.querySelector('#view3d canvas').getBoundingClientRect();
    const inside = (name) => {
      const r = document.querySelector(`.view3d-label[data-label="${name}"]`).getBoundingClientRect();
      return r.width > 0 && r.left >= view.left && r.right <= view.right && r.top >= view.top && r.bottom <= view.bottom;
    };
    return Object.fromEntries(['azimuth', 'elevation', 'north'].map((n) => [n, inside(n)]));
  });
  assert.deepEqual(boxes, { azimuth: true, elevation: true, north: true }, `labels off the view ${where}`);
}

test('the antenna demo: the monitor shows the pass, the run finishes on the set', { timeout: 280_000 }, async (t) => {
  const out = setting('CADMUS_BROWSER_OUT');
  // Pace 6: the 155 s pass takes about 26 s of wall time, long enough to look at.
  const run = startCadmus(['run', setting('CADMUS_ANTENNA_SCENARIO'), '--monitor', '--pace', '6',
    '--record', path.join(out, 'antenna.csv')]);
  const { page, problems } = await openMonitor(t, run);
  assert.ok((await page.textContent('#plant-name')).startsWith('antenna'));
  // The view is chosen from the run's variables, and every binding is there.
  assert.equal(await page.inputValue('#view3d-kind'), 'antenna');
  assert.equal((await page.textContent('#view3d-missing')).trim(), '');
  // The scenario's first plots: the signal, the two pointing errors, the torques.
  assert.equal(await page.inputValue('#plot-count'), '3');
  assert.equal(await page.inputValue('tr[data-column="signal"] select'), '0');
  assert.equal(await page.inputValue('tr[data-column="error_el"] select'), '1');
  assert.equal(await page.isChecked('tr[data-column="psi_m"] input[type=checkbox]'), false);
  assert.equal(await page.isChecked('tr[data-column="signal"] input[type=checkbox]'), true);
  // The controller locks on: the signal strength climbs to 10 V.
  await page.waitForFunction(() => window.cadmusMonitor.latest('signal') > 9.5, null, { timeout: 60_000 });
  // The wind blows and the satellite climbs while we watch.
  await page.waitForFunction(() => window.cadmusMonitor.latest('theta_ref') > 0.3, null, { timeout: 60_000 });
  await page.screenshot({ path: path.join(out, 'monitor-antenna.png'), fullPage: true });
  await screenshotsAt(page, 'antenna', 'running', (size) => checkLabelsAndNorth(page, `while running at ${size.width}x${size.height}`));
  // At the set the run ends and the page shows its score while the monitor lingers.
  await page.waitForSelector('#score-panel:not([hidden]) tr[data-score="mean_signal"]', { timeout: 120_000 });
  const shown = await page.textContent('#score-table tr[data-score="mean_signal"] td');
  assert.match(shown, /^9\.9\d* V$/);
  // The run has ended: the page says how, keeps its score, and its run controls are disabled.
  await page.waitForFunction(() => document.querySelector('#run-state').textContent.startsWith('ended: finished'),
    null, { timeout: 30_000 });
  const pill = await page.textContent('#run-state');
  for (const id of ['#btn-pause', '#btn-resume', '#btn-step', '#btn-stop', '#btn-set', '#btn-fault']) {
    assert.equal(await page.isDisabled(id), true, `${id} still enabled after the end`);
  }
  // A lockstep run waits for its controller: the page shows the controller's cycle time.
  assert.match(await page.textContent('#hist-latency-title'), /Controller's cycle/);
  await page.screenshot({ path: path.join(out, 'monitor-antenna-score.png'), fullPage: true });
  await screenshotsAt(page, 'antenna', 'ended', (size) => checkLabelsAndNorth(page, `after the end at ${size.width}x${size.height}`));
  assert.deepEqual(problems, [], 'no script errors on the page');

  const code = await exitWithin(run, 120_000);
  assert.equal(code, 0, run.output());
  assert.match(run.output(), /run finished: finish condition 'satellite_set > 0' holds/);
  const said = run.output().match(/^run finished: (.*)$/m);
  assert.equal(pill, `ended: finished (${said[1]})`, 'the page gives the reason the run prints');
  assert.match(run.output(), /monitor: serving the ended run for 15 s more/);
  assert.match(run.output(), /mean_signal +9\.\d+ V/);
});

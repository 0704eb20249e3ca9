// The antenna demo as `make run` shows it, in headless Chromium: `cadmus run` on the
// antenna scenario with its reference controller over a pty, paced, serving the monitor.
// The page must open on the antenna's 3D view with every value it binds present in the
// run, plot the signal strength as the controller locks on, and the run must finish by
// itself (the satellite sets), after which the page shows the run's score. Screenshots
// land in CADMUS_BROWSER_OUT. Every wait is
// bounded. Run by ctest (tests/integration/monitor.cmake).
import assert from 'node:assert/strict';
import path from 'node:path';
import { test } from 'node:test';

import { exitWithin, openMonitor, setting, startCadmus } from './browser_support.mjs';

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
  // At the set the run ends and the page shows its score while the monitor lingers.
  await page.waitForSelector('#score-panel:not([hidden]) tr[data-score="mean_signal"]', { timeout: 120_000 });
  const shown = await page.textContent('#score-table tr[data-score="mean_signal"] td');
  assert.match(shown, /^9\.9\d* V$/);
  // The run has ended: the page says how, keeps its score, and its run controls are disabled.
  await page.waitForFunction(() => document.querySelector('#run-state').textContent.startsWith('ended: finished'),
    null, { timeout: 30_000 });
  for (const id of ['#btn-pause', '#btn-resume', '#btn-step', '#btn-stop', '#btn-set', '#btn-fault']) {
    assert.equal(await page.isDisabled(id), true, `${id} still enabled after the end`);
  }
  // A lockstep run waits for its controller: the page shows the controller's cycle time.
  assert.match(await page.textContent('#hist-latency-title'), /Controller's cycle/);
  await page.screenshot({ path: path.join(out, 'monitor-antenna-score.png'), fullPage: true });
  assert.deepEqual(problems, [], 'no script errors on the page');

  const code = await exitWithin(run, 120_000);
  assert.equal(code, 0, run.output());
  assert.match(run.output(), /run finished: finish condition 'satellite_set > 0' holds/);
  assert.match(run.output(), /monitor: serving the ended run for 15 s more/);
  assert.match(run.output(), /mean_signal +9\.\d+ V/);
});

// The CNC scenario watched in headless Chromium: `cadmus run` on the sample part
// under the heavy load with its controller over a pty, paced, serving the monitor
// (the scenario and its cutting forces are the build-tree copies of
// tests/integration/cnc.cmake). The page must open on the machine's 3D view with the
// three axes bound, see the table move along the part, and the run must finish.
// A screenshot lands in CADMUS_BROWSER_OUT. Run by ctest (tests/integration/monitor.cmake).
import assert from 'node:assert/strict';
import path from 'node:path';
import { test } from 'node:test';

import { exitWithin, openMonitor, setting, startCadmus } from './browser_support.mjs';

test('the CNC part: the monitor opens on the machine and follows the tool path', { timeout: 280_000 }, async (t) => {
  const out = setting('CADMUS_BROWSER_OUT');
  // Pace 1.5: the 13.5 s part takes 9 s of wall time.
  const run = startCadmus(['run', 'scenario_part_heavy.yaml', '--monitor', '--pace', '1.5',
    '--record', path.join(out, 'cnc.csv')], setting('CADMUS_CNC_DIR'));
  const { page, problems } = await openMonitor(t, run);
  assert.equal(await page.inputValue('#view3d-kind'), 'cnc');
  assert.equal((await page.textContent('#view3d-missing')).trim(), '');
  // The scenario's first plots: path and position, the errors, the torques.
  assert.equal(await page.inputValue('#plot-count'), '3');
  assert.equal(await page.inputValue('tr[data-column="error_y"] select'), '1');
  // The table leaves its start and comes round the part (x and y both move).
  const start = await page.evaluate(() => [window.cadmusMonitor.latest('pos_x'), window.cadmusMonitor.latest('pos_y')]);
  await page.waitForFunction(([x, y]) => Math.abs(window.cadmusMonitor.latest('pos_x') - x) > 0.005
    && Math.abs(window.cadmusMonitor.latest('pos_y') - y) > 0.005, start, { timeout: 30_000 });
  await page.screenshot({ path: path.join(out, 'monitor-cnc-part.png'), fullPage: true });
  assert.deepEqual(problems, [], 'no script errors on the page');

  const code = await exitWithin(run, 60_000);
  assert.equal(code, 0, run.output());
  assert.match(run.output(), /run finished/);
});

// The monitor's UI in headless Chromium against a real running plant: the fixture
// (monitor_fixture.cpp) steps the spindle in real time with a MonitorServer; this test
// opens the printed URL with playwright-core, sees plotted data arrive, changes the
// torque command from the UI, sees the speed respond in both directions, pauses and
// resumes, saves a screenshot, and stops the run from the UI. Every wait is bounded.
// Run by ctest (tests/integration/monitor.cmake), which sets the CADMUS_* variables.
import assert from 'node:assert/strict';
import path from 'node:path';
import { test } from 'node:test';

import { openMonitor, setting, startFixture } from './browser_support.mjs';
import { screenshotsAt } from './views_support.mjs';


test('the monitor plots a running plant, and the plant answers the UI', { timeout: 280_000 }, async (t) => {
  const fixture = startFixture(150);
  const { page, problems } = await openMonitor(t, fixture);

  // Data arrives and is plotted: the first plot's points grow.
  const before = await page.evaluate(() => window.cadmusMonitor.plots.points(0));
  await page.waitForFunction((n) => window.cadmusMonitor.plots.points(0) > n + 10, before, { timeout: 20_000 });
  assert.equal(await page.textContent('#plant-name').then((s) => s.startsWith('spindle_ode')), true);
  const omegaCell = page.locator('td.value[data-column="omega"]');
  await page.waitForFunction(() => document.querySelector('td.value[data-column="omega"]').textContent !== '', null,
    { timeout: 5_000 });

  // An input changed from the UI: the spindle speeds up.
  await page.selectOption('#edit-variable', 'torque_command');
  await page.fill('#edit-value', '30');
  await page.click('#btn-set');
  await page.waitForFunction(() => document.querySelector('#command-reply').textContent.includes('set torque_command = 30'),
    null, { timeout: 5_000 });
  await page.waitForFunction(() => window.cadmusMonitor.latest('omega') > 100, null, { timeout: 30_000 });
  await page.waitForFunction(() => Number(document.querySelector('td.value[data-column="omega"]').textContent) > 100, null,
    { timeout: 5_000 });
  await page.waitForFunction(() => [...document.querySelectorAll('#event-list li')]
    .some((li) => li.textContent.includes('set torque_command = 30')), null, { timeout: 5_000 });

  // A value the input cannot take is refused, with the reason shown.
  await page.fill('#edit-value', '100');
  await page.click('#btn-set');
  await page.waitForFunction(() => document.querySelector('#command-reply').textContent.includes('outside'), null,
    { timeout: 5_000 });

  // Reversed: the speed turns round and falls.
  await page.fill('#edit-value', '-30');
  await page.click('#btn-set');
  const high = await page.evaluate(() => window.cadmusMonitor.latest('omega'));
  await page.waitForFunction((w) => window.cadmusMonitor.latest('omega') < w - 50, high, { timeout: 30_000 });

  // Pause holds the run still; resume lets it go on.
  await page.click('#btn-pause');
  await page.waitForFunction(() => document.querySelector('#run-state').textContent === 'paused', null,
    { timeout: 10_000 });
  await page.click('#btn-resume');
  await page.waitForFunction(() => document.querySelector('#run-state').textContent === 'running', null,
    { timeout: 10_000 });

  // The timing panel shows the live status.
  await page.waitForFunction(() => Number(document.querySelector('#timing-table tr[data-key="steps"] td')?.textContent) > 0,
    null, { timeout: 5_000 });
  await page.screenshot({ path: path.join(setting('CADMUS_BROWSER_OUT'), 'monitor.png'), fullPage: true });
  console.log(`omega now ${await omegaCell.textContent()} rad/s; screenshot in ${setting('CADMUS_BROWSER_OUT')}`);

  // Freeze holds the drawn data still while frames keep arriving; unfreezing catches up.
  await page.click('#btn-freeze');
  const held = await page.evaluate(() => window.cadmusMonitor.plots.points(0));
  const frames = await page.evaluate(() => window.cadmusMonitor.frames);
  await page.waitForFunction((f) => window.cadmusMonitor.frames > f + 10, frames, { timeout: 10_000 });
  assert.equal(await page.evaluate(() => window.cadmusMonitor.plots.points(0)), held, 'a frozen plot took data');
  await page.click('#btn-freeze');
  await page.waitForFunction((n) => window.cadmusMonitor.plots.points(0) > n, held, { timeout: 10_000 });

  // A wheel over a plot zooms and stops following; a double-click goes back to live.
  const box = await page.locator('.plot .u-over').first().boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, -300);
  await page.waitForFunction(() => window.cadmusMonitor.plots.following === false, null, { timeout: 5_000 });
  await page.mouse.dblclick(box.x + box.width / 2, box.y + box.height / 2);
  await page.waitForFunction(() => window.cadmusMonitor.plots.following === true, null, { timeout: 5_000 });

  // Two plots, omega on the second: remembered across a reload.
  await page.selectOption('#plot-count', '2');
  await page.selectOption('tr[data-column="omega"] select', { value: '1' }); // plot 2
  await page.waitForFunction(() => document.querySelectorAll('#plots .plot').length === 2, null, { timeout: 5_000 });
  await page.reload();
  await page.waitForFunction(() => window.cadmusMonitor?.frames > 0, null, { timeout: 20_000 });
  assert.equal(await page.inputValue('#plot-count'), '2');
  assert.equal(await page.inputValue('tr[data-column="omega"] select'), '1');
  assert.equal(await page.locator('#plots .plot').count(), 2);

  // The page opens on the view the run names (the fixture names the antenna's); the
  // CNC view, chosen by hand, names the axes this plant does not have, and draws anyway.
  assert.equal(await page.inputValue('#view3d-kind'), 'antenna');
  await page.selectOption('#view3d-kind', 'cnc');
  await page.waitForFunction(() => document.querySelector('#view3d-missing').textContent.includes('pos_x'), null,
    { timeout: 5_000 });
  await page.screenshot({ path: path.join(setting('CADMUS_BROWSER_OUT'), 'monitor-cnc.png'), fullPage: true });
  await page.selectOption('#view3d-kind', 'antenna');

  // Stop from the UI ends the fixture's run cleanly.
  await page.click('#btn-stop');
  // The page says how the run ended, in the words the run gives (the fixture's are the
  // executive's), and its run controls are disabled.
  await page.waitForFunction(() => document.querySelector('#run-state').textContent.startsWith('ended: stopped ('),
    null, { timeout: 10_000 });
  assert.match(await page.textContent('#run-state'), /^ended: stopped \(stopped from the monitor\)/);
  for (const id of ['#btn-pause', '#btn-resume', '#btn-step', '#btn-stop', '#btn-set']) {
    assert.equal(await page.isDisabled(id), true, `${id} still enabled after the end`);
  }
  await screenshotsAt(page, 'monitor', 'ended');
  const code = await Promise.race([fixture.exited, new Promise((r) => setTimeout(() => r('timeout'), 20_000))]);
  assert.equal(code, 0, fixture.output());
  assert.match(fixture.output(), /fixture: stopped/);
  assert.deepEqual(problems, [], 'no script errors on the page');
});

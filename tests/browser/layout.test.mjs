// The monitor's layout at 1280x720 and at 1920x1080 with 1 to 4 plots, the 3D panel
// open and both side panels: the bounding boxes of every plot, every legend, the 3D
// view and the side panels and header must not overlap one another, each legend must
// stand beside its plot (to its right, level with it), and nothing may stick out of its
// column or the window's width; no side panel's content is wider than the panel. Against
// the real-time spindle fixture (scope_support.mjs) with 1 to 4 plots, and against the
// antenna demo (`cadmus run`, paced) with its three. Screenshots per size land in
// CADMUS_BROWSER_OUT/screenshots.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { openMonitor, setting, startCadmus } from './browser_support.mjs';
import { plotsOf, resizeTo, screenshotPath, sizes, startFixture } from './scope_support.mjs';

// Every box the page draws side by side, by name: what must not overlap.
function boxes() {
  const box = (e) => {
    const r = e.getBoundingClientRect();
    return { left: r.left, top: r.top, right: r.right, bottom: r.bottom };
  };
  const out = {
    header: box(document.getElementById('top')),
    left: box(document.getElementById('left')),
    right: box(document.getElementById('right')),
    main: box(document.getElementById('main')),
    view3d: box(document.getElementById('view3d-panel')),
  };
  document.querySelectorAll('#plots .plot').forEach((p, k) => {
    out[`plot${k + 1}`] = box(p.querySelector('.uplot'));
    const legend = p.querySelector('.legend');
    if (legend) out[`legend${k + 1}`] = box(legend);
  });
  // A side panel whose content is wider than itself hides part of it (a scroll bar).
  out.sideOverflow = ['left', 'right'].filter((id) => {
    const e = document.getElementById(id);
    return e.scrollWidth > e.clientWidth + 1;
  });
  out.scrollWidth = document.documentElement.scrollWidth;
  out.innerWidth = innerWidth;
  return out;
}

const overlap = (a, b) => Math.min(a.right, b.right) - Math.max(a.left, b.left) > 0.5
  && Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top) > 0.5;

// Asserts that nothing overlaps with `count` plots drawn; `where` names the case.
async function checkLayout(page, where, count) {
  const b = await page.evaluate(boxes);
  const names = ['header', 'left', 'right', 'view3d'];
  for (let k = 1; k <= count; k++) {
    assert.ok(b[`plot${k}`], `${where}: plot ${k} is drawn`);
    assert.ok(b[`legend${k}`], `${where}: plot ${k} has its legend`);
    names.push(`plot${k}`, `legend${k}`);
    // Beside: to the plot's right, its top level with the plot's.
    const plot = b[`plot${k}`];
    const legend = b[`legend${k}`];
    assert.ok(legend.left >= plot.right - 0.5, `${where}: legend ${k} not right of its plot`);
    assert.ok(Math.abs(legend.top - plot.top) <= 2 && legend.bottom <= plot.bottom + 2,
      `${where}: legend ${k} not level with its plot: ${JSON.stringify([plot, legend])}`);
    // Inside the main column's width: nothing cut off or under a side panel.
    for (const e of [plot, legend]) {
      assert.ok(e.left >= b.main.left - 0.5 && e.right <= b.main.right + 0.5, `${where}: outside the main column`);
    }
  }
  for (let i = 0; i < names.length; i++) {
    for (let j = i + 1; j < names.length; j++) {
      assert.ok(!overlap(b[names[i]], b[names[j]]),
        `${where}: ${names[i]} overlaps ${names[j]}: ${JSON.stringify([b[names[i]], b[names[j]]])}`);
    }
  }
  assert.ok(b.scrollWidth <= b.innerWidth, `${where}: the page is wider than the window`);
  assert.deepEqual(b.sideOverflow, [], `${where}: a side panel's content is wider than the panel`);
}

test('no overlap at 1280x720 and 1920x1080 with up to four plots and the 3D view', { timeout: 280_000 }, async (t) => {
  const fixture = startFixture(200);
  const { page, problems } = await openMonitor(t, fixture);
  assert.equal(await page.isVisible('#view3d canvas'), true, 'the 3D view is open');
  // Something moving on the plots for the screenshots: the spindle speeding up.
  await page.selectOption('#edit-variable', 'torque_command');
  await page.fill('#edit-value', '1');
  await page.click('#btn-set');
  for (const size of sizes) {
    await resizeTo(page, size);
    for (let count = 1; count <= 4; count++) {
      await plotsOf(page, count, ['omega', 'theta', 'torque_command', 'motor_torque'].slice(0, count));
      await resizeTo(page, size);
      await checkLayout(page, `${size.width}x${size.height}, ${count} plot(s)`, count);
    }
    await page.screenshot({ path: screenshotPath('layout', 'antenna', size) });
  }
  assert.deepEqual(problems, [], 'no script errors on the page');
});

// The case the layout was reported on: the antenna demo's own three plots at 1280x720
// (the third covered the 3D view), with its long variable list and small values.
test('the antenna demo: its three plots, the 3D view and the panels apart at both sizes', { timeout: 280_000 }, async (t) => {
  const run = startCadmus(['run', setting('CADMUS_ANTENNA_SCENARIO'), '--monitor', '--pace', '3']);
  const { page, problems } = await openMonitor(t, run);
  assert.equal(await page.inputValue('#plot-count'), '3');
  await page.waitForFunction(() => window.cadmusMonitor.latest('signal') > 9.5, null, { timeout: 60_000 });
  for (const size of sizes) {
    await resizeTo(page, size);
    await checkLayout(page, `antenna, ${size.width}x${size.height}`, 3);
    await page.screenshot({ path: screenshotPath('layout-demo', 'antenna', size) });
  }
  assert.deepEqual(problems, [], 'no script errors on the page');
});

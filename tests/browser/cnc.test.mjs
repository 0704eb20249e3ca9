// The CNC scenario watched in headless Chromium: `cadmus run` on the sample part
// under the heavy load with its controller over a pty, paced, serving the monitor
// (the scenario and its cutting forces are the build-tree copies of
// tests/integration/cnc.cmake). The page must open on the machine's 3D view with the
// three axes bound; draw the programmed path, whose points are the program's (its end
// points read here from the G-code file, every reference the plant was given on it);
// frame it at both window sizes; trace the axes' path as the frames arrive, ending where
// the axes stand and never farther from the programmed path than the run's largest
// position error; and once the run has ended say how, in the run's own words.
// Screenshots land in CADMUS_BROWSER_OUT/screenshots. Run by ctest (tests/integration/monitor.cmake).
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';

import { exitWithin, openMonitor, setting, startCadmus } from './browser_support.mjs';
import { inspectView, screenshotsAt } from './views_support.mjs';

// The end point of every block that names an axis, in metres, read as the program is
// written (millimetres, absolute, modal coordinates), from the origin on.
function programmedEnds(file) {
  const ends = [[0, 0, 0]];
  const at = [0, 0, 0];
  for (const raw of readFileSync(file, 'utf8').split('\n')) {
    const line = raw.replace(/\(.*?\)/g, '').replace(/;.*/, '');
    let named = false;
    for (const [, axis, number] of line.matchAll(/([XYZ])\s*([-+]?[0-9.]+)/gi)) {
      at['XYZ'.indexOf(axis.toUpperCase())] = Number(number) / 1000;
      named = true;
    }
    if (named) ends.push([...at]);
  }
  return ends;
}

const sub = (a, b) => a.map((v, i) => v - b[i]);
const dot = (a, b) => a.reduce((s, v, i) => s + v * b[i], 0);
const norm = (a) => Math.sqrt(dot(a, a));

// The distance from p to the polyline through `points`.
function distanceToPath(p, points) {
  let best = Infinity;
  for (let i = 1; i < points.length; i++) {
    const d = sub(points[i], points[i - 1]);
    const len2 = dot(d, d);
    const t = len2 > 0 ? Math.max(0, Math.min(1, dot(sub(p, points[i - 1]), d) / len2)) : 0;
    best = Math.min(best, norm(sub(p, points[i - 1].map((v, k) => v + t * d[k]))));
  }
  return best;
}

// The recording's rows as objects of numbers, by header name.
function readCsv(file) {
  const [header, ...rows] = readFileSync(file, 'utf8').trim().split('\n');
  const names = header.split(',');
  return rows.map((r) => Object.fromEntries(r.split(',').map((v, i) => [names[i], Number(v)])));
}

test('the CNC part: the monitor frames the part and draws the programmed and traced paths', { timeout: 280_000 }, async (t) => {
  const out = setting('CADMUS_BROWSER_OUT');
  const csv = path.join(out, 'cnc.csv');
  // Pace 0.5: the 13.5 s part takes 27 s of wall time, so that the page, which takes
  // some seconds to open on a loaded machine, sees the table move.
  const run = startCadmus(['run', 'scenario_part_heavy.yaml', '--monitor', '--pace', '0.5', '--record', csv],
    setting('CADMUS_CNC_DIR'));
  const { page, problems } = await openMonitor(t, run);
  assert.equal(await page.inputValue('#view3d-kind'), 'cnc');
  assert.equal((await page.textContent('#view3d-missing')).trim(), '');
  // The scenario's first plots: path and position, the errors, the torques.
  assert.equal(await page.inputValue('#plot-count'), '3');
  assert.equal(await page.inputValue('tr[data-column="error_y"] select'), '1');

  // The programmed path: the program the references name, through every end point it
  // programs, in order, and drawn as the layout gives it.
  const layoutPath = await page.evaluate(() => window.cadmusMonitor.layout.programmed_path);
  assert.equal(layoutPath.file, 'sample_part.ngc');
  assert.deepEqual(layoutPath.variables, { x: 'x_ref', y: 'y_ref', z: 'z_ref' });
  let from = 0;
  for (const end of programmedEnds(path.join(setting('CADMUS_CNC_DIR'), layoutPath.file))) {
    const found = layoutPath.points.findIndex((p, i) => i >= from && norm(sub(p, end)) < 1e-12);
    assert.ok(found >= 0, `the programmed end ${end} is not on the page's path after point ${from}`);
    from = found + 1;
  }
  assert.equal(from, layoutPath.points.length, 'the path ends at the program\'s last end point');
  const drawn = await inspectView(page);
  assert.deepEqual(drawn.programmed, layoutPath.points, 'the view draws the layout\'s points');
  assert.notEqual(drawn.colours.programmed, drawn.colours.traced, 'two colours');
  // The legend names both lines in their colours.
  const legend = await page.$$eval('.view3d-legend li', (items) => items.map((li) => [li.dataset.legend, li.textContent,
    getComputedStyle(li.querySelector('.swatch')).backgroundColor]));
  const rgb = (hex) => `rgb(${hex >> 16}, ${(hex >> 8) & 255}, ${hex & 255})`;
  assert.deepEqual(legend.map((l) => l[0]), ['programmed', 'traced']);
  assert.match(legend[0][1], /programmed path \(sample_part\.ngc\)/);
  assert.match(legend[1][1], /traced path/);
  assert.equal(legend[0][2], rgb(drawn.colours.programmed));
  assert.equal(legend[1][2], rgb(drawn.colours.traced));

  // The traced path grows as the table comes round the part.
  const before = (await inspectView(page)).traced.length;
  await page.waitForFunction((n) => window.cadmusView3D.active.model.inspect().traced.length > n + 20, before,
    { timeout: 30_000 });

  // Framed at both sizes: the whole programmed path on the canvas, spanning at least
  // half of it one way or the other.
  const framing = async (size) => {
    const box = await page.evaluate(() => {
      const view = window.cadmusView3D;
      const model = view.active.model.inspect();
      const points = view.project(model.world(model.programmed));
      const canvas = view.renderer.domElement;
      const xs = points.map((p) => p.x), ys = points.map((p) => p.y);
      return { x0: Math.min(...xs), x1: Math.max(...xs), y0: Math.min(...ys), y1: Math.max(...ys),
        width: canvas.clientWidth, height: canvas.clientHeight };
    });
    const where = `at ${size.width}x${size.height}: ${JSON.stringify(box)}`;
    assert.ok(box.x0 >= 0 && box.y0 >= 0 && box.x1 <= box.width && box.y1 <= box.height, `the path leaves the view ${where}`);
    assert.ok((box.x1 - box.x0) / box.width >= 0.5 || (box.y1 - box.y0) / box.height >= 0.5, `the path is small ${where}`);
  };
  await screenshotsAt(page, 'cnc', 'running', framing);

  // The end: the pill says how it ended, the last values and the traced path stay.
  await page.waitForFunction(() => document.querySelector('#run-state').textContent.startsWith('ended: finished'),
    null, { timeout: 60_000 });
  const pill = await page.textContent('#run-state');
  for (const id of ['#btn-pause', '#btn-resume', '#btn-step', '#btn-stop', '#btn-set', '#btn-fault']) {
    assert.equal(await page.isDisabled(id), true, `${id} still enabled after the end`);
  }
  await screenshotsAt(page, 'cnc', 'ended', framing);
  const ended = await inspectView(page);
  const last = await page.evaluate(() => ['pos_x', 'pos_y', 'pos_z'].map((n) => window.cadmusMonitor.latest(n)));
  assert.deepEqual(ended.traced.at(-1), last, 'the traced path ends where the axes stand');
  assert.ok(ended.traced.length > before + 20);
  assert.deepEqual(problems, [], 'no script errors on the page');

  const code = await exitWithin(run, 60_000);
  assert.equal(code, 0, run.output());
  const said = run.output().match(/^run finished: (.*)$/m);
  assert.ok(said, run.output());
  // The monitor closes with the run (this scenario does not linger): the page says so too.
  assert.ok(pill.startsWith(`ended: finished (${said[1]})`), `the page gives the reason the run prints: ${pill}`);

  // Against the recording: every reference the plant was given lies on the programmed
  // path (within its chords' error), and every traced point is no farther from it than
  // the run's largest position error (the reference at that instant is on the path).
  const rows = readCsv(csv);
  const rounding = 1e-12; // the CSV's shortest round-trip digits, and the distance's own sums
  let largest = 0;
  for (const r of rows) {
    const off = distanceToPath([r.x_ref, r.y_ref, r.z_ref], layoutPath.points);
    assert.ok(off <= layoutPath.chord_error_m + rounding, `reference at t = ${r.time_s} s is ${off} m off the path`);
    largest = Math.max(largest, Math.hypot(r.error_x, r.error_y, r.error_z));
  }
  for (const p of ended.traced) {
    const off = distanceToPath(p, layoutPath.points);
    assert.ok(off <= largest + layoutPath.chord_error_m + rounding, `traced point ${p} is ${off} m off (largest error ${largest} m)`);
  }
});

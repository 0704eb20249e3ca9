// The replay of recordings (`cadmus view RECORDING`, docs/monitor.md "Replay") in
// headless Chromium: an antenna pass with three scripted events and the CNC part, each
// recorded by a real `cadmus run` with its controller over a pty, then opened on the
// page: the whole run at once, scrubbing (the values and the 3D view at the cursor,
// checked against the log exported to CSV), playing at a chosen speed, zooming to full
// resolution with a drag on a plot, the events marked on the time axis; then a log cut
// short, whose end the page must name. Screenshots at 1280x720 and 1920x1080 land in
// CADMUS_BROWSER_OUT/screenshots. Run by ctest (tests/integration/monitor.cmake).
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, truncateSync, statSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { test } from 'node:test';

import { exitWithin, openMonitor, setting, startCadmus } from './browser_support.mjs';

const sizes = [[1280, 720], [1920, 1080]];

// `cadmus ARGS...` in `cwd` to its end; rejects with its output unless it exits 0.
function cadmus(args, cwd) {
  return new Promise((resolve, reject) => {
    const child = spawn(setting('CADMUS_EXE'), args, { cwd, stdio: ['ignore', 'pipe', 'pipe'] });
    let output = '';
    child.stdout.on('data', (c) => { output += c; });
    child.stderr.on('data', (c) => { output += c; });
    child.on('exit', (code) => (code === 0 ? resolve(output) : reject(new Error(`cadmus ${args.join(' ')}: ${code}\n${output}`))));
  });
}

// The log as CSV (`cadmus export`): { names, rows } with every value a number.
async function exported(log) {
  const csv = `${log}.csv`;
  await cadmus(['export', log, '--format', 'csv', '--out', csv], path.dirname(log));
  const lines = readFileSync(csv, 'utf8').trim().split('\n');
  const names = lines[0].split(',');
  const rows = lines.slice(1).map((l) => l.split(',').map((x) => (x === '' ? null : Number(x))));
  return { names, rows, column: (name) => names.indexOf(name) };
}

// The CSV writes time to 15 digits (docs/recording.md), the values exactly.
const sameTime = (a, b) => Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(a));

// `cadmus view` on the log, in `cwd`, and a Chromium page on it; both closed with `t`.
async function openReplay(t, log, cwd, scratch) {
  const view = startCadmus(['view', log], cwd);
  const { page, problems } = await openMonitor(t, view, {
    ready: () => window.cadmusReplay?.data && window.cadmusReplay.record,
    viewport: { width: 1280, height: 720 },
  });
  return { page, problems, view, scratch };
}

const replayState = (page) => page.evaluate(() => {
  const r = window.cadmusReplay;
  const x = r.plots.plots[0].uplot.scales.x;
  return { cursor: r.cursor, record: r.record, data: r.data, span: r.span, range: r.plots.range, scale: [x.min, x.max],
    requests: r.requests, stored: r.store.length };
});

// Moves the cursor with the slider as a user drags it, and waits for the record there.
async function scrub(page, t) {
  await page.evaluate((at) => {
    const slider = document.getElementById('replay-slider');
    slider.value = String(at);
    slider.dispatchEvent(new Event('input', { bubbles: true }));
  }, t);
  await page.waitForFunction((at) => window.cadmusReplay.recordFor === at || Math.abs(window.cadmusReplay.recordFor - at) < 1e-9,
    Number((await page.inputValue('#replay-slider'))), { timeout: 10_000 });
}

// The variable table's value cell and the page's value "now" (what the 3D view reads)
// agree with the log at the cursor.
async function expectValuesAt(page, log, names) {
  const state = await replayState(page);
  const row = log.rows[state.record.index];
  const next = log.rows[state.record.index + 1];
  assert.ok(sameTime(state.record.t, row[0]), `record ${state.record.index} at ${state.record.t}, the log's at ${row[0]}`);
  assert.ok(state.record.t <= state.cursor + 1e-9 && (!next || next[0] > state.cursor + 1e-9),
    `the record shown (t = ${state.record.t}) is the last at or before the cursor (${state.cursor})`);
  for (const name of names) {
    const expected = row[log.column(name)];
    const now = await page.evaluate((n) => window.cadmusMonitor.latest(n), name);
    assert.equal(now, expected, `${name} at t = ${row[0]}`);
    // The table refreshes a few times a second: wait for it to show the cursor's record.
    const cellOf = (n) => Number(document.querySelector(`td.value[data-column="${n}"]`).textContent.trim());
    await page.waitForFunction(([n, x]) => Math.abs(Number(document.querySelector(`td.value[data-column="${n}"]`)
      .textContent.trim()) - x) <= 5e-4 * Math.abs(x), [name, expected], { timeout: 5_000 }).catch(() => {});
    const cell = await page.evaluate(cellOf, name);
    // Four significant digits: within half a unit of the fourth.
    assert.ok(Math.abs(cell - expected) <= 5e-4 * Math.abs(expected) + 1e-300, `${name}: table ${cell}, log ${expected}`);
  }
}

// Drags across the first plot from fraction a to b of its width: the plots' own zoom.
async function dragZoom(page, a, b) {
  const box = await page.locator('.plot').first().locator('.u-over').boundingBox();
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + box.width * a, y);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * (a + b) / 2, y, { steps: 4 });
  await page.mouse.move(box.x + box.width * b, y, { steps: 4 });
  await page.mouse.up();
}

// Waits until the data shown is for the range the plots show.
async function settled(page) {
  await page.waitForFunction(() => {
    const r = window.cadmusReplay;
    return r.data && r.plots.range && r.data.from === r.plots.range[0] && r.data.to === r.plots.range[1] && !r.loading;
  }, null, { timeout: 15_000 });
  return replayState(page);
}

// With no plot hovered, each legend shows the point of its plot at or before the cursor
// (the frame the plot draws there, a bucket's last value in a zoomed-out view): its time
// no later than the cursor and the next frame's later, and the values that frame holds.
async function expectLegendsAtCursor(page, at) {
  await page.mouse.move(1, 1);
  const legends = await page.evaluate(() => window.cadmusMonitor.plots.plots.map((p) => {
    const time = p.uplot.data[0];
    const shown = p.legend.element.querySelector('.legend-time').textContent;
    const t = Number(shown.match(/t = (\S+) s/)?.[1]);
    const i = time.findIndex((x) => Math.abs(x - t) < 5e-4);
    return { shown, t, next: time[i + 1], values: p.entries.map((e) => [
      p.uplot.data[e.series][i], p.legend.element.querySelector(`[data-column="${e.name}"] .legend-value`).textContent]) };
  }));
  assert.ok(legends.length > 0, 'plots with legends');
  for (const l of legends) {
    assert.ok(l.shown.startsWith('at the cursor, t = '), `legend: ${l.shown}`);
    assert.ok(l.t <= at + 5e-4 && !(l.next <= at), `legend at ${l.t} s, next frame ${l.next} s, cursor ${at} s`);
    for (const [value, text] of l.values) {
      if (value == null) continue;
      assert.ok(Math.abs(Number(text) - value) <= 1e-3 * Math.max(1e-12, Math.abs(value)) + 1e-15, `legend ${text} for ${value}`);
    }
  }
}

// The replay bar, the plots and the 3D view side by side or stacked, none over another,
// the plots at least 40 % of the main column wide, the 3D view (when the layout has one)
// starting inside the window.
async function expectLaidOut(page, where) {
  const g = await page.evaluate(() => {
    const box = (selector) => {
      const e = document.querySelector(selector);
      if (!e || e.hidden || e.offsetParent === null) return null;
      const r = e.getBoundingClientRect();
      return { left: r.left, right: r.right, top: r.top, bottom: r.bottom, width: r.width };
    };
    return { bar: box('#replay-bar'), plots: box('#plots'), view: box('#view3d-panel'), main: box('#main'),
      height: window.innerHeight };
  });
  const overlap = (a, b) => Math.min(a.right, b.right) - Math.max(a.left, b.left) > 0.5
    && Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top) > 0.5;
  assert.ok(!overlap(g.bar, g.plots), `${where}: the replay bar overlaps the plots`);
  assert.ok(g.plots.width >= 0.4 * g.main.width, `${where}: plots ${g.plots.width} px wide in a ${g.main.width} px column`);
  if (g.view) {
    assert.ok(!overlap(g.bar, g.view) && !overlap(g.plots, g.view), `${where}: the 3D view overlaps the bar or the plots`);
    assert.ok(g.view.top < g.height, `${where}: the 3D view starts below the window (${g.view.top} px)`);
  }
}

async function screenshots(page, name) {
  const dir = path.join(setting('CADMUS_BROWSER_OUT'), 'screenshots');
  mkdirSync(dir, { recursive: true });
  for (const [width, height] of sizes) {
    await page.setViewportSize({ width, height });
    await page.waitForTimeout(400); // the plots and the 3D view follow the resize
    await page.screenshot({ path: path.join(dir, `replay-${name}-${width}x${height}.png`) });
    await expectLaidOut(page, `${name} at ${width}x${height}`);
  }
  await page.setViewportSize({ width: 1280, height: 720 });
}

// Whole run, scrub, zoom, play: what both recordings are put through.
async function exercise(page, log, names, at) {
  const whole = await replayState(page);
  const first = log.rows[0][0];
  const last = log.rows[log.rows.length - 1][0];
  assert.ok(sameTime(whole.span[0], first) && sameTime(whole.span[1], last), 'the run as the log holds it');
  assert.deepEqual(whole.range, whole.span, 'the whole run on open');
  assert.equal(whole.data.records, log.rows.length);
  assert.equal(whole.data.full, false, 'a long run comes in buckets');
  assert.ok(whole.data.frames <= 4002, `${whole.data.frames} frames, within the budget`);

  await scrub(page, at);
  await expectValuesAt(page, log, names);
  await expectLegendsAtCursor(page, at);
  // The arrow keys: one record on, then back.
  const here = (await replayState(page)).record.index;
  await page.locator('.plot').first().locator('.u-over').hover();
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction((i) => window.cadmusReplay.record?.index === i + 1 && !window.cadmusReplay.recordLoading, here, { timeout: 10_000 });
  await expectValuesAt(page, log, names);
  await page.keyboard.press('ArrowLeft');
  await page.waitForFunction((i) => window.cadmusReplay.record?.index === i && !window.cadmusReplay.recordLoading, here, { timeout: 10_000 });

  // A drag over a thirtieth of the run: the records there at full resolution.
  await dragZoom(page, 0.45, 0.48);
  const zoomed = await settled(page);
  assert.ok(zoomed.range[1] - zoomed.range[0] < (last - first) / 20, `zoomed to ${zoomed.range}`);
  assert.equal(zoomed.data.full, true, 'a zoom shows every record');
  const inside = log.rows.filter((r) => r[0] >= zoomed.range[0] && r[0] <= zoomed.range[1]).length;
  assert.ok(Math.abs(zoomed.data.records - inside) <= 1, `${zoomed.data.records} records in the zoom, ${inside} in the CSV`);
  assert.equal(zoomed.stored, zoomed.data.records + 2, 'and one on either side, so the lines reach the edges');
  // Double-click: the whole run again.
  await page.locator('.plot').first().locator('.u-over').dblclick();
  const again = await settled(page);
  assert.deepEqual(again.range, whole.span);

  // Play for a while: the cursor moves on, the values follow it. At 10x for a long run;
  // at 1x for a short one, so that the cursor cannot reach the end (where play stops by
  // itself) before the test, on a loaded machine, clicks Pause.
  await page.selectOption('#replay-speed', last - first > 60 ? '10' : '1');
  await scrub(page, first + 0.1 * (last - first));
  const before = (await replayState(page)).cursor;
  await page.click('#replay-play');
  await page.waitForFunction((c) => window.cadmusReplay.cursor > c + 2, before, { timeout: 15_000 });
  await page.click('#replay-play');
  const played = await replayState(page);
  assert.equal(await page.textContent('#replay-play'), 'Play');
  await page.waitForFunction(() => window.cadmusReplay.recordFor === window.cadmusReplay.cursor && !window.cadmusReplay.recordLoading,
    null, { timeout: 10_000 });
  await expectValuesAt(page, log, names);
  assert.ok(played.cursor > before + 2);
}

test('replay of an antenna pass: whole run, scrub, zoom, play, events on the time axis', { timeout: 280_000 }, async (t) => {
  const scratch = mkdtempSync(path.join(os.tmpdir(), 'cadmus-replay-'));
  t.after(() => rmSync(scratch, { recursive: true, force: true }));
  // The course's pass with three events in it, from the scenario as shipped.
  const source = setting('CADMUS_ANTENNA_SCENARIO');
  const text = readFileSync(source, 'utf8').replace(/^plant: (.*)$/m, (m, p) => `plant: ${path.resolve(path.dirname(source), p.trim())}`)
    + '\nevents:\n'
    + '  - {at: 40, set: {wind_strength: 10}, note: "the wind drops to 10 m/s"}\n'
    + '  - {at: 80, fault: {register: 0, kind: bias, value: 0.01}, note: "azimuth encoder offset"}\n'
    + '  - {at: 100, fault: {register: 0, kind: none}, note: "encoder fault cleared"}\n';
  writeFileSync(path.join(scratch, 'antenna_pass.yaml'), text);
  const file = path.join(scratch, 'antenna_pass.cadlog');
  await cadmus(['run', 'antenna_pass.yaml', '--record', file, '--quiet'], scratch);
  const log = await exported(file);

  const { page, problems, view } = await openReplay(t, file, scratch);
  // The scenario's monitor section, read from the file the log names.
  assert.equal(await page.inputValue('#plot-count'), '3');
  assert.equal(await page.inputValue('#view3d-kind'), 'antenna');
  assert.equal(await page.isVisible('#run-controls'), false, 'no run controls on a recording');
  assert.equal(await page.isVisible('#btn-set'), false);
  assert.equal(await page.isVisible('#btn-fault'), false);
  assert.match(await page.textContent('#run-state'), /^replay/);
  assert.match(await page.textContent('#replay-message'), /closed cleanly at step \d+, t = [\d.]+ s/);
  const events = await page.$$eval('#event-list li', (items) => items.map((i) => i.textContent));
  assert.equal(events.length, 3);
  assert.match(events.join('\n'), /t = 40\.000 s: .*the wind drops/);

  await exercise(page, log, ['psi', 'theta', 'signal', 'error_az', 'wind_speed'], 85.0);

  // The event flags on the time axis: orange where the events are, on every plot.
  await scrub(page, 90);
  const flags = await page.evaluate(() => window.cadmusReplay.plots.plots.map(({ uplot: u }) => {
    const r = u.ctx.getImageData(Math.round(u.valToPos(40, 'x', true)) + 2, Math.round(u.bbox.top) + 4, 1, 1).data;
    return [r[0], r[1], r[2]];
  }));
  for (const [r, g, b] of flags) assert.ok(r > 200 && g > 80 && g < 170 && b < 80, `flag colour ${[r, g, b]}`);
  await page.waitForTimeout(300);
  await screenshots(page, 'antenna');
  assert.deepEqual(problems, [], 'no script errors on the page');

  view.child.kill('SIGTERM');
  assert.equal(await exitWithin(view, 10_000), 0, 'SIGTERM ends the replay cleanly');
  assert.match(view.output(), /replay closed/);

  // The same log cut short: opened up to its last whole chunk, the page says where it ends.
  const cut = path.join(scratch, 'cut.cadlog');
  writeFileSync(cut, readFileSync(file));
  truncateSync(cut, Math.floor(statSync(cut).size * 0.6));
  const short = await openReplay(t, cut, scratch);
  const message = await short.page.textContent('#replay-message');
  assert.match(message, /ends at step \d+, t = [\d.]+ s: the file stops after step \d+/);
  assert.match(await short.page.textContent('#run-state'), /replay: cut short/);
  const state = await replayState(short.page);
  assert.ok(state.span[1] < log.rows[log.rows.length - 1][0] * 0.7);
  await screenshots(short.page, 'antenna-cut-short');

  // A records chunk in the middle damaged: skipped, named, and a gap in the plots.
  const bytes = readFileSync(file);
  const chunks = [];
  for (let at = bytes.indexOf('CHNK'); at >= 0; at = bytes.indexOf('CHNK', at + 1)) {
    if (bytes[at + 8] === 1 && bytes[at + 9] === 0) chunks.push(at); // type 1: records
  }
  assert.ok(chunks.length >= 4, `${chunks.length} chunks of records`);
  const bad = chunks[Math.floor(chunks.length / 2)];
  bytes[bad + 40] ^= 0x10; // inside its payload: the checksum no longer holds
  const damaged = path.join(scratch, 'damaged.cadlog');
  writeFileSync(damaged, bytes);
  const hurt = await openReplay(t, damaged, scratch);
  assert.match(await hurt.page.textContent('#replay-message'),
    /ends at step \d+, t = [\d.]+ s: the file has a damaged chunk after step \d+, t = [\d.]+ s \(offset \d+: \d+ bytes skipped .*steps \d+ to \d+ lost\)/);
  assert.match(await hurt.page.textContent('#run-state'), /replay: damaged/);
  const gap = await hurt.page.evaluate(() => {
    const r = window.cadmusReplay;
    const c = r.columnIndex.get('signal');
    return r.store.last[c].some((v, i) => v === null && i > 0 && i < r.store.length - 1);
  });
  assert.ok(gap, 'the plots break where the records are missing');
  await screenshots(hurt.page, 'antenna-damaged');
  assert.deepEqual([...short.problems, ...hurt.problems], [], 'no script errors on the page');
});

test('replay of the CNC part: the machine follows the cursor', { timeout: 280_000 }, async (t) => {
  const scratch = mkdtempSync(path.join(os.tmpdir(), 'cadmus-replay-'));
  t.after(() => rmSync(scratch, { recursive: true, force: true }));
  const dir = setting('CADMUS_CNC_DIR');
  const file = path.join(scratch, 'cnc_part.cadlog');
  await cadmus(['run', 'scenario_part_heavy.yaml', '--record', file, '--quiet'], dir);
  const log = await exported(file);
  // Viewed from the scenario's folder, where the name the log holds is found.
  const { page, problems, view } = await openReplay(t, file, dir, scratch);
  assert.equal(await page.inputValue('#view3d-kind'), 'cnc');
  assert.equal((await page.textContent('#view3d-missing')).trim(), '');
  assert.equal(await page.inputValue('#plot-count'), '3');
  assert.equal(await page.inputValue('tr[data-column="error_y"] select'), '1');
  await exercise(page, log, ['pos_x', 'pos_y', 'pos_z', 'error_x', 'torque_y'], 6.0);
  await scrub(page, 6.0);
  await page.waitForTimeout(300);
  await screenshots(page, 'cnc');
  assert.deepEqual(problems, [], 'no script errors on the page');
  view.child.kill('SIGINT');
  assert.equal(await exitWithin(view, 10_000), 0, 'SIGINT ends the replay cleanly');
});

// The scope tools in headless Chromium against the real-time spindle fixture, at
// 1280x720 and at 1920x1080: two cursors placed by clicks and moved by a drag, with
// times, Δt, 1/Δt and values read back against the data the page holds and drawn on
// every plot; the legends beside the plots reading the hovered time, else the last
// frame; the PNG and CSV exports of the view; the variable filter; a normal-mode
// trigger re-arming on each change of the torque command set from the page.
// Screenshots and the exported files land in CADMUS_BROWSER_OUT/screenshots.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';

import { openMonitor } from './browser_support.mjs';
import { plotsOf, resizeTo, screenshotDir, screenshotPath, settle, sizes, startFixture } from './scope_support.mjs';

const formatValue = (v) => {
  if (v === 0) return '0';
  const a = Math.abs(v);
  return a >= 1e5 || a < 1e-3 ? v.toExponential(3) : v.toPrecision(4);
};

// Page coordinates of fraction f across plot k's drawing area, half way down, on whole
// pixels (as a mouse event's clientX is).
async function at(page, k, f) {
  const box = await page.locator('.plot .u-over').nth(k).boundingBox();
  return { x: Math.round(box.x + box.width * f), y: Math.round(box.y + box.height / 2) };
}

// The time plot k's x scale gives to page x.
function timeAt(page, k, x) {
  return page.evaluate(([k, x]) => {
    const u = window.cadmusMonitor.plots.plots[k].uplot;
    return u.posToVal(x - u.over.getBoundingClientRect().left, 'x');
  }, [k, x]);
}

// What the store holds at the frame nearest t: its time and the last value of `name`.
function storeAt(page, t, name) {
  return page.evaluate(([t, name]) => {
    const m = window.cadmusMonitor;
    const time = m.store.time;
    let best = 0;
    for (let i = 1; i < time.length; i++) if (Math.abs(time[i] - t) < Math.abs(time[best] - t)) best = i;
    const c = m.layout.columns.findIndex((x) => x.name === name);
    return { t: time[best], v: m.store.last[c][best] };
  }, [t, name]);
}

async function setTorque(page, value) {
  await page.selectOption('#edit-variable', 'torque_command');
  await page.fill('#edit-value', String(value));
  await page.click('#btn-set');
  await page.waitForFunction((v) => document.querySelector('#command-reply').textContent.includes(`= ${v}`), value,
    { timeout: 5_000 });
}

async function cursorsAndReadout(page, size) {
  const where = `${size.width}x${size.height}`;
  await page.click('#btn-cursors-clear');
  const scaleMin = await page.evaluate(() => window.cadmusMonitor.plots.plots[0].uplot.scales.x.min);
  const p1 = await at(page, 0, 0.3);
  const p2 = await at(page, 0, 0.7);
  const t1 = await timeAt(page, 0, p1.x);
  const t2 = await timeAt(page, 0, p2.x);
  await page.mouse.click(p1.x, p1.y);
  await page.waitForFunction(() => window.cadmusMonitor.scope.cursors.a != null, null, { timeout: 5_000 });
  await page.mouse.click(p2.x, p2.y);
  await page.waitForFunction(() => window.cadmusMonitor.scope.cursors.b != null, null, { timeout: 5_000 });
  const r = await page.evaluate(() => window.cadmusMonitor.scope.cursors.readout());
  // Each cursor sits on the frame nearest the click, with that frame's values.
  const a = await storeAt(page, t1, 'omega');
  const b = await storeAt(page, t2, 'omega');
  assert.equal(r.a, a.t, `${where}: A`);
  assert.equal(r.b, b.t, `${where}: B`);
  assert.equal(r.dt, b.t - a.t);
  assert.ok(Math.abs(r.frequency - 1 / (b.t - a.t)) < 1e-9 / (b.t - a.t));
  const omega = r.values.find((v) => v.name === 'omega');
  assert.equal(omega.a, a.v);
  assert.equal(omega.b, b.v);
  assert.equal(omega.diff, b.v - a.v);
  assert.ok(omega.diff > 0, `${where}: the spindle is speeding up, B − A > 0: ${JSON.stringify([r, a, b])}`);
  // The table shows the same numbers.
  await settle(page);
  const row = (await page.locator('#cursor-table tr[data-column="omega"] td').allTextContents());
  assert.deepEqual(row, [formatValue(a.v), formatValue(b.v), formatValue(b.v - a.v)]);
  const timeRow = await page.locator('#cursor-table tr[data-key="time"] td').allTextContents();
  assert.deepEqual(timeRow, [formatValue(a.t), formatValue(b.t), formatValue(b.t - a.t)]);
  assert.equal(await page.textContent('#cursor-table tr[data-key="frequency"] td:last-child'),
    `${formatValue(1 / (b.t - a.t))} Hz`);
  // Both lines are drawn on every plot: the cursor colours in each plot's canvas at A and B.
  const drawn = await page.evaluate(([ta, tb]) => window.cadmusMonitor.plots.plots.map((p) => {
    const u = p.uplot;
    const ctx = u.ctx;
    const hit = (t, rgb) => {
      const x = Math.round(u.valToPos(t, 'x', true));
      const y = Math.round(u.bbox.top + u.bbox.height / 2);
      const d = ctx.getImageData(x - 2, y - 8, 5, 16).data;
      for (let i = 0; i < d.length; i += 4) {
        if (Math.abs(d[i] - rgb[0]) < 40 && Math.abs(d[i + 1] - rgb[1]) < 40 && Math.abs(d[i + 2] - rgb[2]) < 40) return true;
      }
      return false;
    };
    return [hit(ta, [0xe6, 0x00, 0x7e]), hit(tb, [0x0a, 0x7d, 0x32])];
  }), [r.a, r.b]);
  for (const [k, pair] of drawn.entries()) assert.deepEqual(pair, [true, true], `${where}: cursor lines on plot ${k + 1}`);
  // A drag of A's line moves A (and only A) to where it was let go.
  const xa = await page.evaluate((t) => {
    const u = window.cadmusMonitor.plots.plots[1].uplot;
    return Math.round(u.over.getBoundingClientRect().left + u.valToPos(t, 'x'));
  }, r.a);
  const p3 = await at(page, 1, 0.5);
  await page.mouse.move(xa, p3.y);
  await page.mouse.down();
  await page.mouse.move((xa + p3.x) / 2, p3.y, { steps: 3 });
  await page.mouse.move(p3.x, p3.y, { steps: 3 });
  await page.mouse.up();
  const moved = await page.evaluate(() => window.cadmusMonitor.scope.cursors.readout());
  const expected = await storeAt(page, await timeAt(page, 1, p3.x), 'omega');
  assert.equal(moved.a, expected.t, `${where}: A dragged`);
  assert.equal(moved.b, r.b, `${where}: B stayed`);
  // A drag on a cursor moves the cursor, it does not zoom.
  assert.deepEqual(await page.evaluate(() => window.cadmusMonitor.plots.plots[0].uplot.scales.x.min), scaleMin);
}

async function legends(page, size) {
  const where = `${size.width}x${size.height}`;
  const p = await at(page, 0, 0.4);
  await page.mouse.move(p.x, p.y);
  await settle(page);
  // Every plot's legend reads the hovered time (the hover is shared) and its values there.
  const shown = await page.evaluate(() => window.cadmusMonitor.plots.plots.map((q) => {
    const u = q.uplot;
    return { idx: u.cursor.idx, t: u.data[0][u.cursor.idx], time: q.legend.element.querySelector('.legend-time').textContent,
      values: q.entries.map((e) => [e.name, u.data[e.series][u.cursor.idx],
        q.legend.element.querySelector(`[data-column="${e.name}"] .legend-value`).textContent]) };
  }));
  const hovered = await storeAt(page, await timeAt(page, 0, p.x), 'omega');
  for (const [k, s] of shown.entries()) {
    assert.equal(s.t, hovered.t, `${where}: plot ${k + 1} hover`);
    assert.equal(s.time, `at t = ${hovered.t.toFixed(3)} s`);
    for (const [name, v, text] of s.values) assert.equal(text, formatValue(v), `${where}: ${name} at the hover`);
  }
  await page.screenshot({ path: screenshotPath('scope', 'antenna', size) });
  // Away from the plots: the last frame drawn.
  await page.mouse.move(5, 300);
  await settle(page);
  const last = await page.evaluate(() => window.cadmusMonitor.plots.plots.map((q) => ({
    time: q.legend.element.querySelector('.legend-time').textContent,
    t: q.uplot.data[0].at(-1),
    values: q.entries.map((e) => [q.uplot.data[e.series].at(-1),
      q.legend.element.querySelector(`[data-column="${e.name}"] .legend-value`).textContent]),
  })));
  for (const s of last) {
    assert.equal(s.time, `last, t = ${s.t.toFixed(3)} s`);
    for (const [v, text] of s.values) assert.equal(text, formatValue(v));
  }
}

async function exports(page, size) {
  const where = `${size.width}x${size.height}`;
  // Zoom in (the wheel) so that the visible range is a part of what the page holds.
  const p = await at(page, 0, 0.5);
  await page.mouse.move(p.x, p.y);
  await page.mouse.wheel(0, -200);
  await settle(page);
  const view = await page.evaluate(() => {
    const m = window.cadmusMonitor;
    const x = m.plots.plots[0].uplot.scales.x;
    const names = m.plots.plots.flatMap((q) => q.entries.map((e) => e.name));
    const cols = names.map((n) => m.layout.columns.findIndex((c) => c.name === n));
    const rows = [];
    m.store.time.forEach((t, i) => { if (t >= x.min && t <= x.max) rows.push([t, ...cols.map((c) => m.store.last[c][i])]); });
    return { min: x.min, max: x.max, rows, header: ['t [s]', ...names.map((n, j) => {
      const u = m.layout.columns[cols[j]].unit;
      return u ? `${n} [${u}]` : n;
    })] };
  });
  assert.ok(view.rows.length > 10 && view.rows.length < (await page.evaluate(() => window.cadmusMonitor.store.length)));
  const [csvDownload] = await Promise.all([page.waitForEvent('download'), page.click('#btn-export-csv')]);
  const csvFile = path.join(screenshotDir(), `scope-view-${size.width}x${size.height}.csv`);
  await csvDownload.saveAs(csvFile);
  assert.match(csvDownload.suggestedFilename(), /^cadmus-spindle_ode-t[\d.]+-[\d.]+\.csv$/);
  const lines = readFileSync(csvFile, 'utf8').trimEnd().split('\n');
  assert.deepEqual(lines[0].split(','), view.header, `${where}: the CSV header`);
  const rows = lines.slice(1).map((l) => l.split(',').map(Number));
  assert.deepEqual(rows, view.rows, `${where}: the CSV holds the frames shown, every plotted variable`);

  const [pngDownload] = await Promise.all([page.waitForEvent('download'), page.click('#btn-export-png')]);
  const pngFile = path.join(screenshotDir(), `scope-export-antenna-${size.width}x${size.height}.png`);
  await pngDownload.saveAs(pngFile);
  const png = readFileSync(pngFile);
  assert.equal(png.subarray(1, 4).toString(), 'PNG');
  const width = png.readUInt32BE(16);
  const height = png.readUInt32BE(20);
  // As wide as a plot and its legend, as tall as all plots: the plots as drawn.
  const expect = await page.evaluate(() => window.cadmusMonitor.plots.plots.map((q) => ({
    w: q.uplot.ctx.canvas.width, h: q.uplot.ctx.canvas.height, legend: q.legend.element.getBoundingClientRect().width,
    colors: q.entries.map((e) => e.color),
  })));
  assert.ok(width >= expect[0].w + expect[0].legend && width <= expect[0].w + expect[0].legend + 40, `${where}: ${width}`);
  assert.ok(height >= expect.reduce((s, q) => s + q.h, 0), `${where}: ${height}`);
  // Drawn back in the page: every series' colour is there, in its plot's line and swatch.
  const found = await page.evaluate(async ([data, colors]) => {
    const img = new Image();
    img.src = `data:image/png;base64,${data}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    return colors.map((hex) => {
      const n = parseInt(hex.slice(1), 16);
      const rgb = [(n >> 16) & 255, (n >> 8) & 255, n & 255];
      let count = 0;
      for (let i = 0; i < d.length; i += 4) {
        if (Math.abs(d[i] - rgb[0]) < 8 && Math.abs(d[i + 1] - rgb[1]) < 8 && Math.abs(d[i + 2] - rgb[2]) < 8) count++;
      }
      return count;
    });
  }, [png.toString('base64'), expect.flatMap((q) => q.colors)]);
  for (const count of found) assert.ok(count > 100, `${where}: a series colour missing from the PNG: ${found}`);
  await page.dblclick('.plot .u-over'); // back to live
}

// With the min/max band drawn, the CSV has each variable's min and max after it, and
// every value is the store's for the frame of that row's time.
async function bandCSV(page, size) {
  await page.check('#envelope');
  await page.click('#btn-freeze');
  await settle(page);
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#btn-export-csv')]);
  const file = path.join(screenshotDir(), `scope-view-band-${size.width}x${size.height}.csv`);
  await download.saveAs(file);
  await page.click('#btn-freeze');
  await page.uncheck('#envelope');
  const text = readFileSync(file, 'utf8');
  const header = text.split('\n')[0].split(',');
  const i = header.indexOf('omega [rad/s]');
  assert.deepEqual(header.slice(i, i + 3), ['omega [rad/s]', 'omega min [rad/s]', 'omega max [rad/s]']);
  const problems = await page.evaluate((csv) => {
    const m = window.cadmusMonitor;
    const [head, ...lines] = csv.trimEnd().split('\n');
    const titles = head.split(',');
    const index = new Map(m.store.time.map((t, k) => [t, k]));
    const out = [];
    if (lines.length < 10) out.push(`only ${lines.length} rows`);
    for (const line of lines) {
      const cells = line.split(',').map(Number);
      const k = index.get(cells[0]);
      if (k === undefined) { out.push(`no frame at ${cells[0]}`); continue; }
      titles.slice(1).forEach((title, j) => {
        const [, name, kind] = title.match(/^(\S+)(?: (min|max))?(?: \[.*\])?$/);
        const c = m.layout.columns.findIndex((x) => x.name === name);
        const want = (kind === 'min' ? m.store.lo : kind === 'max' ? m.store.hi : m.store.last)[c][k];
        if (cells[j + 1] !== want) out.push(`${title} at ${cells[0]}: ${cells[j + 1]} against ${want}`);
      });
    }
    return out;
  }, text);
  assert.deepEqual(problems, [], `${size.width}x${size.height}: the band's CSV`);
}

async function filter(page) {
  const visible = () => page.$$eval('#variable-table tbody tr', (rows) => rows.filter((r) => !r.hidden).map((r) => r.dataset.column));
  const all = await visible();
  await page.fill('#variable-filter', 'omeg');
  assert.deepEqual(await visible(), ['omega']);
  await page.fill('#variable-filter', 'TORQUE');
  assert.deepEqual(await visible(), ['torque_command', 'load_torque', 'motor_torque']);
  await page.fill('#variable-filter', 'no such name');
  assert.deepEqual(await visible(), []);
  await page.fill('#variable-filter', '');
  assert.deepEqual(await visible(), all);
  assert.equal(all.length, 6);
}

test('scope tools: cursors, legends, export and the filter at both sizes', { timeout: 280_000 }, async (t) => {
  const fixture = startFixture(200);
  const { page, problems } = await openMonitor(t, fixture);
  await plotsOf(page, 3, ['omega', 'motor_torque', 'torque_command']);
  // 1 N m: the speed rises all through the test (J / b = 8.75 s), far below the drive's limits.
  // A 2 s window, all of it after the set.
  await setTorque(page, 1);
  await page.fill('#window-s', '2');
  await page.press('#window-s', 'Enter');
  await page.waitForFunction(() => window.cadmusMonitor.latest('omega') > 30, null, { timeout: 20_000 });
  for (const size of sizes) {
    await resizeTo(page, size);
    await filter(page);
    await page.click('#btn-freeze');
    await settle(page);
    await cursorsAndReadout(page, size);
    await legends(page, size);
    await exports(page, size);
    await page.click('#btn-freeze');
    await bandCSV(page, size);
  }
  assert.deepEqual(problems, [], 'no script errors on the page');
});

test('a normal-mode trigger re-arms and shows each torque change as it comes', { timeout: 280_000 }, async (t) => {
  const fixture = startFixture(200);
  const { page, problems } = await openMonitor(t, fixture);
  await plotsOf(page, 2, ['torque_command', 'omega']);
  await page.selectOption('#trigger-variable', 'torque_command');
  await page.fill('#trigger-level', '0');
  await page.selectOption('#trigger-edge', 'either');
  await page.fill('#trigger-pre', '0.5');
  await page.fill('#trigger-post', '0.5');
  await page.selectOption('#trigger-mode', 'normal');
  await setTorque(page, -5);
  await page.click('#btn-arm');
  assert.match(await page.textContent('#trigger-state'), /^waiting: torque_command to cross through 0 N m$/);
  for (const [k, value] of [10, -10, 10].entries()) {
    const size = sizes[k % 2];
    await resizeTo(page, size);
    await setTorque(page, value);
    await page.waitForFunction((n) => window.cadmusMonitor.scope.trigger.captures === n, k + 1, { timeout: 20_000 });
    // The capture sits where the set took effect (the event's time), within its frame.
    const { capture, event } = await page.evaluate(() => {
      const m = window.cadmusMonitor;
      return { capture: m.scope.trigger.capture, event: [...document.querySelectorAll('#event-list li')][0].textContent };
    });
    const eventT = Number(event.match(/t = ([\d.]+) s/)[1]);
    const width = capture.bracket[1] - capture.bracket[0];
    assert.ok(capture.bracket[0] <= eventT + 1e-9 && eventT <= capture.bracket[1] + 1e-9,
      `capture ${k + 1}: the set at ${eventT} s not in ${capture.bracket}`);
    assert.ok(Math.abs(capture.t - eventT) <= width, `capture ${k + 1}: ${capture.t} against ${eventT}`);
    // The view shows the latest capture: [t − pre, t + post].
    const x = await page.evaluate(() => window.cadmusMonitor.plots.plots[0].uplot.scales.x);
    assert.ok(Math.abs(x.min - (capture.t - 0.5)) < 1e-9 && Math.abs(x.max - (capture.t + 0.5)) < 1e-9);
    assert.match(await page.textContent('#trigger-state'),
      new RegExp(`^triggered at t = ${capture.t.toFixed(3)} s \\(capture ${k + 1}\\); waiting for the next`));
    await page.screenshot({ path: screenshotPath('scope-normal', 'antenna', size) });
  }
  assert.deepEqual(problems, [], 'no script errors on the page');
});

// What the scope and layout browser tests share: the real-time spindle fixture
// (monitor_fixture.cpp), the two window sizes every test looks at, screenshots named
// <test>-<view>-<width>x<height>.png, and small readers of the page's geometry.
import { mkdirSync } from 'node:fs';
import path from 'node:path';

import { setting, startFixture } from './browser_support.mjs';

export { startFixture };

export const sizes = [{ width: 1280, height: 720 }, { width: 1920, height: 1080 }];

export function screenshotDir() {
  const dir = path.join(setting('CADMUS_BROWSER_OUT'), 'screenshots');
  mkdirSync(dir, { recursive: true });
  return dir;
}

export function screenshotPath(test, view, size) {
  return path.join(screenshotDir(), `${test}-${view}-${size.width}x${size.height}.png`);
}

// Two animation frames: the plots have been resized and drawn after a change.
export function settle(page) {
  return page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
}

// Resizes the window and waits until every plot has taken its new size.
export async function resizeTo(page, size) {
  await page.setViewportSize(size);
  await page.waitForFunction(() => {
    const p = window.cadmusMonitor.plots;
    const w = document.getElementById('plots').clientWidth;
    return p.plots.every((q) => Math.abs(q.uplot.width + 190 + 8 - w) <= 2 || q.uplot.width === 200);
  }, null, { timeout: 5_000 });
  await settle(page);
}

// Puts `names` one per plot (plot k gets names[k]) with `count` plots, through the page's
// own controls.
export async function plotsOf(page, count, names) {
  await page.selectOption('#plot-count', { value: String(count) });
  for (let k = 0; k < names.length; k++) {
    const row = `tr[data-column="${names[k]}"]`;
    if (!(await page.isChecked(`${row} input[type=checkbox]`))) await page.check(`${row} input[type=checkbox]`);
    await page.selectOption(`${row} select`, { value: String(Math.min(k, count - 1)) });
  }
  await page.waitForFunction((n) => document.querySelectorAll('#plots .plot').length === n, count, { timeout: 5_000 });
  await settle(page);
}

// What the 3D views' browser tests share: screenshots at the two window sizes the
// monitor is read at, kept as artefacts in CADMUS_BROWSER_OUT/screenshots as
// <test>-<view>-<width>x<height>.png, and a look at what the 3D view draws.
import { mkdirSync } from 'node:fs';
import path from 'node:path';

import { setting } from './browser_support.mjs';

export const windowSizes = [{ width: 1280, height: 720 }, { width: 1920, height: 1080 }];

// Until the page has drawn twice more: the 3D view resizes on a ResizeObserver and
// draws on the next animation frame.
export function settled(page) {
  return page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
}

// At each window size: a full-page screenshot and one of the 3D panel
// (<test>-<view>-view3d-<width>x<height>.png), then `check(size)` (may be omitted).
// Resolves with the files written.
export async function screenshotsAt(page, test, view, check) {
  const folder = path.join(setting('CADMUS_BROWSER_OUT'), 'screenshots');
  mkdirSync(folder, { recursive: true });
  const files = [];
  for (const size of windowSizes) {
    await page.setViewportSize(size);
    await settled(page);
    await settled(page);
    const file = path.join(folder, `${test}-${view}-${size.width}x${size.height}.png`);
    await page.screenshot({ path: file, fullPage: true }); // first, so that a failed check has its picture
    files.push(file);
    // The 3D panel by itself, scrolled into view (the page's middle column scrolls).
    const panel = page.locator('#view3d-panel');
    if (await panel.isVisible()) {
      const close = path.join(folder, `${test}-${view}-view3d-${size.width}x${size.height}.png`);
      await panel.screenshot({ path: close });
      files.push(close);
    }
    if (check) await check(size);
  }
  return files;
}

// The active 3D model's inspect() (its paths, directions), with Vector3s as plain arrays.
export function inspectView(page) {
  return page.evaluate(() => {
    const plain = (v) => (v && typeof v === 'object' && 'x' in v && 'y' in v && 'z' in v ? [v.x, v.y, v.z] : v);
    const found = window.cadmusView3D.active.model.inspect();
    return Object.fromEntries(Object.entries(found).filter(([, v]) => typeof v !== 'function').map(([k, v]) => [k, plain(v)]));
  });
}

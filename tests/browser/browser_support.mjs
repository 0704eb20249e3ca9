// What the browser tests share: their settings from ctest's environment, and
// Debian's Chromium driven by playwright-core with the flags this machine needs.
import { createRequire } from 'node:module';
import path from 'node:path';

export function setting(name) {
  const value = process.env[name];
  if (!value) throw new Error(`${name} is not set: run this test through ctest`);
  return value;
}

const require = createRequire(path.join(setting('CADMUS_NODE_MODULES'), 'index.js'));
const { chromium } = require('playwright-core');

// No sandbox as root, no GPU, and nothing that reaches for the network on its own.
const chromiumFlags = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--enable-unsafe-swiftshader'];

// A headless Chromium with its profile in `profile`; resolves with the context.
export function launchChromium(profile) {
  return chromium.launchPersistentContext(profile, {
    executablePath: setting('CADMUS_CHROMIUM'),
    headless: true,
    args: chromiumFlags,
    viewport: { width: 1500, height: 950 },
  });
}

// What the browser tests share: their settings from ctest's environment, and
// Debian's Chromium driven by playwright-core with the flags this machine needs.
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import os from 'node:os';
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

// Starts `cadmus ARGS...` (a run with --monitor) in `cwd`; resolves `url` once it
// prints the monitor's address. `exited` resolves with the exit code, `output()` is
// everything it printed.
export function startCadmus(args, cwd) {
  const child = spawn(setting('CADMUS_EXE'), args, { cwd, stdio: ['ignore', 'pipe', 'pipe'] });
  let output = '';
  child.stdout.on('data', (c) => { output += c; });
  child.stderr.on('data', (c) => { output += c; });
  const exited = new Promise((resolve) => child.on('exit', (code) => resolve(code)));
  const url = new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`no monitor URL in 150 s:\n${output}`)), 150_000);
    const poll = setInterval(() => {
      const m = output.match(/monitor: (http:\/\/\S+)/);
      if (m) {
        clearTimeout(timer);
        clearInterval(poll);
        resolve(m[1]);
      }
    }, 50);
    exited.then((code) => {
      clearTimeout(timer);
      clearInterval(poll);
      reject(new Error(`cadmus exited (${code}) before its URL:\n${output}`));
    });
  });
  return { child, url, exited, output: () => output };
}

// Resolves with the exit code, or 'timeout' after `ms`; leaves no timer behind
// (node would wait for it before it exits).
export async function exitWithin(run, ms) {
  let timer;
  const code = await Promise.race([run.exited, new Promise((r) => { timer = setTimeout(() => r('timeout'), ms); })]);
  clearTimeout(timer);
  return code;
}

// Opens the monitor of `run` ({child, url}: startCadmus's, or a fixture's) in a fresh
// headless Chromium, cleaned up (browser, profile, the run if still going) when test
// `t` ends; confirmation dialogs are accepted. Resolves with the page and the list of
// script errors it raises, once `ready` (a page function) holds: by default, frames
// have arrived. `viewport`: the window size to open at, else Chromium's own.
export async function openMonitor(t, run, { ready = () => window.cadmusMonitor?.frames > 5, viewport } = {}) {
  const profile = mkdtempSync(path.join(os.tmpdir(), 'cadmus-chromium-'));
  let context;
  t.after(async () => {
    await context?.close().catch(() => {});
    if (run.child.exitCode === null) run.child.kill('SIGTERM');
    rmSync(profile, { recursive: true, force: true });
  });
  const url = await run.url;
  context = await launchChromium(profile);
  const page = context.pages()[0] || (await context.newPage());
  const problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  page.on('dialog', (d) => d.accept()); // "End the run now?"
  if (viewport) await page.setViewportSize(viewport);
  await page.goto(url);
  await page.waitForFunction(ready, null, { timeout: 20_000 });
  return { page, problems };
}

// The fixture (monitor_fixture.cpp): the spindle stepped in real time with a monitor
// naming the antenna view (so the 3D panel is open beside the plots). Resolves `url` once
// it has printed it (it compiles the plant first, which takes a while on a cold cache).
export function startFixture(seconds) {
  const child = spawn(setting('CADMUS_FIXTURE'),
    [setting('CADMUS_PLANT_YAML'), setting('CADMUS_PLANT_CACHE'), setting('CADMUS_WEB_ROOT'), String(seconds)],
    { stdio: ['ignore', 'pipe', 'pipe'] });
  let output = '';
  const exited = new Promise((resolve) => child.on('exit', (code) => resolve(code)));
  const url = new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`no URL from the fixture in 150 s:\n${output}`)), 150_000);
    const take = (chunk) => {
      output += chunk;
      const m = output.match(/monitor: (http:\/\/\S+)/);
      if (m) {
        clearTimeout(timer);
        resolve(m[1]);
      }
    };
    child.stdout.on('data', take);
    child.stderr.on('data', take);
    exited.then((code) => {
      clearTimeout(timer);
      reject(new Error(`the fixture exited (${code}) before its URL:\n${output}`));
    });
  });
  return { child, url, exited, output: () => output };
}

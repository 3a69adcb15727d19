// Shared by every browser test and benchmark: starts the real `shaderx3d serve` on a free
// loopback port, launches Debian's chromium headless through playwright-core, and stops both.
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

export const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const cli = process.env.SHADERX3D_CLI || path.join(repoRoot, 'build/native/shaderx3d');
export const siteRoot = process.env.SHADERX3D_SITE || path.join(repoRoot, 'build/wasm/site');
// The real test files (tests/data; SOURCES.md there says where each came from).
export const dataDir = path.join(repoRoot, 'tests/data');

// Chromium flags for this machine: no GPU, a closed network, root without a sandbox.
export const chromiumArgs = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
];

// Starts `shaderx3d serve --port 0` and resolves with {url, stop()} once it prints its address.
export async function startServer({ root = siteRoot, extraArgs = [] } = {}) {
  if (!existsSync(cli)) throw new Error(`${cli} is missing: build the native tree first`);
  const child = spawn(cli, ['serve', '--host', '127.0.0.1', '--port', '0', '--root', root, ...extraArgs],
                      { stdio: ['ignore', 'pipe', 'pipe'] });
  let stderr = '';
  child.stderr.on('data', (d) => { stderr += d; });
  const url = await new Promise((resolve, reject) => {
    let out = '';
    const timer = setTimeout(() => reject(new Error(`server did not start: ${stderr}`)), 10000);
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/at (http:\/\/127\.0\.0\.1:\d+)\//);
      if (m) { clearTimeout(timer); resolve(m[1]); }
    });
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`server exited ${code}: ${stderr}`)); });
  });
  const stop = () => new Promise((resolve) => {
    if (child.exitCode !== null) return resolve(child.exitCode);
    child.once('exit', (code, signal) => resolve(code ?? signal));
    child.kill('SIGTERM');
  });
  return { url, child, stop };
}

// Launches chromium with a fresh profile; close() also removes the profile.
export async function launchBrowser() {
  const profile = mkdtempSync(path.join(tmpdir(), 'sx3d-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: chromiumArgs,
    viewport: { width: 1024, height: 768 },
  });
  const close = async () => { await context.close(); rmSync(profile, { recursive: true, force: true }); };
  return { context, close };
}

// Opens a page and collects its console errors and uncaught exceptions.
export async function openPage(context, url) {
  const page = await context.newPage();
  const errors = [];
  page.on('console', (msg) => { if (msg.type() === 'error') errors.push(msg.text()); });
  page.on('pageerror', (err) => errors.push(String(err)));
  await page.goto(url);
  return { page, errors };
}

// RGBA of canvas pixels at CSS-pixel positions, read back from the WebGL drawing buffer.
export async function readCanvasPixels(page, selector, points) {
  return page.evaluate(({ selector, points }) => {
    const canvas = document.querySelector(selector);
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    const ctx = copy.getContext('2d');
    ctx.drawImage(canvas, 0, 0);
    const sx = canvas.width / canvas.clientWidth, sy = canvas.height / canvas.clientHeight;
    return points.map(([x, y]) =>
      Array.from(ctx.getImageData(Math.floor(x * sx), Math.floor(y * sy), 1, 1).data));
  }, { selector, points });
}

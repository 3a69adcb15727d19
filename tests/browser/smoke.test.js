// The foundation's end-to-end check: the real server serves the page, the page loads the
// wasm module, gets WebGL2, and the core draws pixels that differ from the background.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startServer, launchBrowser, openPage, readCanvasPixels } from './harness.js';

let server, browser;
before(async () => { server = await startServer(); browser = await launchBrowser(); });
after(async () => { await browser?.close(); await server?.stop(); });

test('server answers with the wasm MIME type', async () => {
  const res = await fetch(`${server.url}/shaderx3d.wasm`);
  assert.equal(res.status, 200);
  assert.equal(res.headers.get('content-type'), 'application/wasm');
  const magic = new Uint8Array(await res.arrayBuffer()).slice(0, 4);
  assert.deepEqual(Array.from(magic), [0x00, 0x61, 0x73, 0x6d]);
});

test('page loads the wasm core and draws with WebGL2', async () => {
  const { page, errors } = await openPage(browser.context, `${server.url}/`);
  await page.waitForFunction(() => window.shaderx3d !== undefined, null, { timeout: 30000 });
  const state = await page.evaluate(() => ({ ready: window.shaderx3d.ready, error: window.shaderx3d.error }));
  assert.equal(state.ready, true, `core failed: ${state.error}`);
  const hasWebGL2 = await page.evaluate(() => !!document.createElement('canvas').getContext('webgl2'));
  assert.equal(hasWebGL2, true);
  const box = await page.locator('#view').boundingBox();
  const [center, corner] = await readCanvasPixels(page, '#view', [[box.width / 2, box.height / 2], [2, 2]]);
  const difference = center.slice(0, 3).reduce((sum, v, i) => sum + Math.abs(v - corner[i]), 0);
  assert.ok(difference > 60, `scene pixel ${center} vs background ${corner}`);
  assert.deepEqual(errors, []);
});

// The end-to-end check: the real server serves the page, the page loads the wasm core, gets
// WebGL2, opens its embedded molecule (1CRN) with no file dropped, and the core draws it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startServer, launchBrowser, readCanvasPixels } from './harness.js';
import { openViewer, cameraProjector } from './lib/page.js';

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

test('page loads the wasm core and draws the embedded molecule with WebGL2', async () => {
  const { page, errors } = await openViewer(browser.context, `${server.url}/`);
  const state = await page.evaluate(() => ({ ready: window.shaderx3d.ready, error: window.shaderx3d.error }));
  assert.equal(state.ready, true, `core failed: ${state.error}`);
  const hasWebGL2 = await page.evaluate(() => !!document.createElement('canvas').getContext('webgl2'));
  assert.equal(hasWebGL2, true);
  const stats = await page.evaluate(() => window.viewer.stats());
  assert.equal(stats.file, '1crn.pdb');
  assert.equal(stats.atoms, 327);  // crambin, as the file's ATOM records count
  assert.ok(stats.frames >= 1 && stats.firstFrameMs > 0);
  // The centre of the first atom (N of THR 1) is drawn, not background.
  const atom = await page.evaluate(() => window.viewer.atom(0));
  const project = await cameraProjector(page);
  const p = project([atom.x, atom.y, atom.z]);
  const [onAtom, corner] = await readCanvasPixels(page, '#view', [[p.x, p.y], [2, 2]]);
  const difference = onAtom.slice(0, 3).reduce((sum, v, i) => sum + Math.abs(v - corner[i]), 0);
  assert.ok(difference > 60, `atom pixel ${onAtom} vs background ${corner}`);
  assert.deepEqual(errors, []);
});

// An X3D scene in the page: the molecule's controls (style, element shaders, shader styles,
// selections) are off over it and on again for the next molecule, and a picked shape is
// described as a shape (type, geometry, DEF, line), not as an atom.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { startServer, launchBrowser, dataDir } from './harness.js';
import { openViewer, dropFile, clickAndPick } from './lib/page.js';

let server, browser, page, errors;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  ({ page, errors } = await openViewer(browser.context, `${server.url}/`));
});
after(async () => { await browser?.close(); await server?.stop(); });

const off = () => page.evaluate(() => ['style', 'shaders', 'shader-panel', 'selection-panel']
  .map((id) => document.getElementById(id).hasAttribute('inert')));

test('molecule controls are off over a scene, and a shape is picked as a shape', { timeout: 120000 }, async () => {
  assert.deepEqual(await off(), [false, false, false, false]);
  const scene = await dropFile(page, path.join(dataDir, 'x3d/general/xj3d_IndexedFaceSetExample.x3d'));
  assert.equal(scene.event, 'load', scene.error);
  assert.deepEqual(await off(), [true, true, true, true]);
  // A click at the middle of the view hits the face set.
  const box = await page.locator('#view').boundingBox();
  const hit = await clickAndPick(page, box.x + box.width / 2, box.y + box.height / 2);
  assert.equal(hit?.kind, 'shape', JSON.stringify(hit));
  const rows = await page.$$eval('#info-fields dt', (dts) => dts.filter((d) => !d.hidden).map((d) => d.textContent));
  assert.deepEqual(rows, ['Type', 'Geometry', 'DEF', 'Prototype', 'Line', 'x y z']);
  assert.equal(await page.textContent('[data-field="name"]'), hit.geometry);
  const molecule = await dropFile(page, path.join(dataDir, 'pdb/1CRN.pdb'));
  assert.equal(molecule.event, 'load', molecule.error);
  assert.deepEqual(await off(), [false, false, false, false]);
  assert.deepEqual(errors, []);
});

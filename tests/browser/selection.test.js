// Selections in the page, read back from the canvas: a query's atoms glow and only they, hide
// takes them out of the picture and out of picking, show brings back the same picture, a bad
// query names its column, and the panel and ?select= do the same.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { startServer, launchBrowser, dataDir } from './harness.js';
import { openViewer, dropFile, pixels, colourDistance, nextFrame, ownedPixels } from './lib/page.js';

let server, browser, page, errors;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  ({ page, errors } = await openViewer(browser.context, `${server.url}/`));
  const loaded = await dropFile(page, path.join(dataDir, 'pdb/1CRN.pdb'));
  assert.equal(loaded.event, 'load', loaded.error);
  await page.evaluate(() => window.viewer.setStyle('spacefill'));
});
after(async () => { await browser?.close(); await server?.stop(); });

const shown = async (points) => { await nextFrame(page); return pixels(page, points); };

test('a selection glows on exactly its atoms, and a bad query names its column', { timeout: 120000 }, async () => {
  const grid = await ownedPixels(page, 64, 48);
  const before = await shown(grid);
  const r = await page.evaluate(() => window.viewer.select('resname CYS'));
  assert.deepEqual(r, { ok: true, count: 36 });
  const after = await shown(grid);
  let cys = 0, magenta = 0;
  grid.forEach((p, k) => {
    if (p.residue === 'CYS') {
      cys++;
      if (colourDistance(before[k], after[k]) > 20) magenta++;
      // A glow, not an element colour: more red and blue than green.
      assert.ok(after[k][0] > after[k][1] && after[k][2] > after[k][1], `CYS pixel ${after[k]}`);
    } else {
      assert.ok(colourDistance(before[k], after[k]) <= 3, `${p.residue} pixel changed: ${before[k]} -> ${after[k]}`);
    }
  });
  assert.ok(cys > 20 && magenta === cys, `${magenta} of ${cys} CYS pixels glow`);
  const bad = await page.evaluate(() => window.viewer.select('resname CYS or (chain'));
  assert.equal(bad.ok, false);
  assert.equal(bad.column, 22, bad.error);
  await page.evaluate(() => window.viewer.clearSelection());
  const cleared = await shown(grid);
  grid.forEach((p, k) => assert.ok(colourDistance(before[k], cleared[k]) <= 3, 'cleared'));
  assert.deepEqual(errors, []);
});

test('hidden atoms are not drawn, not picked, and show brings the picture back', { timeout: 120000 }, async () => {
  const grid = await ownedPixels(page, 64, 48);
  const before = await shown(grid);
  const hidden = await page.evaluate(() => window.viewer.hide('resname CYS'));
  assert.deepEqual(hidden, { ok: true, count: 36 });
  const after = await shown(grid);
  const picks = await page.evaluate((pts) => {
    const v = window.viewer;
    const out = pts.map((p) => { const a = v.native.pick(p.bx, p.by); return a < 0 ? null : v.atom(a).residue; });
    v.native.setHighlight(-1);  // a pick highlights what it hits
    return out;
  }, grid);
  let gone = 0;
  grid.forEach((p, k) => {
    assert.notEqual(picks[k], 'CYS', `a hidden CYS atom was picked at ${p.x},${p.y}`);
    if (p.residue === 'CYS') { if (colourDistance(before[k], after[k]) > 20) gone++; }
    else assert.ok(colourDistance(before[k], after[k]) <= 3, `${p.residue} pixel changed`);
  });
  assert.ok(gone > 20, `${gone} CYS pixels now show what was behind them`);
  assert.equal(await page.evaluate(() => window.viewer.native.countAtomFlag('hidden')), 36);
  await page.evaluate(() => window.viewer.show());
  const back = await shown(grid);
  grid.forEach((p, k) => assert.ok(colourDistance(before[k], back[k]) <= 3, 'shown again'));
});

test('the selection panel and ?select= highlight a query', { timeout: 120000 }, async () => {
  await page.fill('#select-query', 'resname THR and name OG1');
  await page.press('#select-query', 'Enter');
  assert.equal(await page.textContent('#select-message'), '6 atoms highlighted');  // crambin's threonines
  assert.equal(await page.evaluate(() => window.viewer.native.countAtomFlag('marked')), 6);
  await page.fill('#select-query', 'resname THR and');
  await page.click('#select-hide');
  assert.match(await page.textContent('#select-message'), /^column 16: .*⟨here⟩/);
  await page.click('#select-clear');
  assert.equal(await page.evaluate(() => window.viewer.native.countAtomFlag('marked')), 0);
  const second = await openViewer(browser.context, `${server.url}/?select=${encodeURIComponent('resname CYS')}`);
  await second.page.waitForFunction(() => /atoms highlighted/.test(document.getElementById('select-message').textContent));
  assert.equal(await second.page.textContent('#select-message'), '36 atoms highlighted');
  assert.deepEqual(second.errors, []);
  await second.page.close();
});

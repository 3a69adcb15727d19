// Colour schemes, a selection's own colour, labels, measurements drawn in the view, isolate,
// fit and the undo of colour and style changes, read back from the canvas and the overlay.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { startServer, launchBrowser, dataDir, openPage } from './harness.js';
import { openViewer, dropFile, pixels, colourDistance, nextFrame, ownedPixels } from './lib/page.js';

let server, browser, page, errors;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  ({ page, errors } = await openViewer(browser.context, `${server.url}/`));
  const loaded = await dropFile(page, path.join(dataDir, 'pdb/4HHB.pdb'));
  assert.equal(loaded.event, 'load', loaded.error);
  await page.evaluate(() => window.viewer.setStyle('spacefill'));
});
after(async () => { await browser?.close(); await server?.stop(); });

const shown = async (points) => { await nextFrame(page); return pixels(page, points); };
const chainsOf = (grid) => page.evaluate((g) => g.map((p) => window.viewer.atom(p.atom).chain), grid);

test('colour by chain gives each chain its own colour, and element brings the elements back', { timeout: 120000 }, async () => {
  const grid = await ownedPixels(page, 64, 48);
  const chains = await chainsOf(grid);
  const elements = await shown(grid);
  assert.deepEqual(await page.evaluate(() => window.viewer.color('all', 'chain')), { ok: true, count: 4779 });
  const byChain = await shown(grid);
  // Pixels of one chain share a hue: the brightest channel is the same for (nearly) all.
  const top = (c) => c.indexOf(Math.max(...c.slice(0, 3)));
  const hues = {};
  grid.forEach((p, k) => { (hues[chains[k]] ||= []).push(top(byChain[k])); });
  const mainHue = {};
  for (const [chain, list] of Object.entries(hues)) {
    const counts = [0, 1, 2].map((h) => list.filter((x) => x === h).length);
    mainHue[chain] = counts.indexOf(Math.max(...counts));
    assert.ok(Math.max(...counts) >= 0.9 * list.length, `chain ${chain}: hues ${counts}`);
  }
  assert.ok(Object.keys(hues).length >= 3, `chains seen: ${Object.keys(hues)}`);
  assert.equal(new Set(Object.values(mainHue)).size >= 2, true, JSON.stringify(mainHue));
  await page.evaluate(() => window.viewer.color('all', 'element'));
  const back = await shown(grid);
  grid.forEach((p, k) => assert.ok(colourDistance(elements[k], back[k]) <= 3, 'element colours again'));
  assert.deepEqual(errors, []);
});

test('a selection takes its own colour; undo and redo take it back and forth', { timeout: 120000 }, async () => {
  const grid = await ownedPixels(page, 64, 48);
  const residues = grid.map((p) => p.residue);
  const before = await shown(grid);
  const r = await page.evaluate(() => window.viewer.color('resname HEM', '#ff8000'));
  assert.deepEqual(r, { ok: true, count: 172 });
  const orange = await shown(grid);
  let hem = 0;
  grid.forEach((p, k) => {
    if (residues[k] === 'HEM') {
      hem++;
      assert.ok(orange[k][0] > orange[k][1] && orange[k][1] > orange[k][2], `HEM pixel ${orange[k]}`);
    } else {
      assert.ok(colourDistance(before[k], orange[k]) <= 3, `${residues[k]} changed`);
    }
  });
  assert.ok(hem > 10, `${hem} HEM pixels`);
  assert.deepEqual(await page.evaluate(() => window.viewer.undo()), { ok: true, kind: 'color' });
  const undone = await shown(grid);
  grid.forEach((p, k) => assert.ok(colourDistance(before[k], undone[k]) <= 3, 'undone'));
  await page.evaluate(() => window.viewer.redo());
  const redone = await shown(grid);
  grid.forEach((p, k) => assert.ok(colourDistance(orange[k], redone[k]) <= 3, 'redone'));
  // A style change is a step too; a bad colour says what a colour is.
  await page.evaluate(() => window.viewer.setStyle('sticks'));
  assert.equal((await page.evaluate(() => window.viewer.undo())).kind, 'style');
  assert.equal(await page.evaluate(() => window.viewer.style), 'spacefill');
  const bad = await page.evaluate(() => window.viewer.color('all', 'plaid'));
  assert.equal(bad.ok, false);
  assert.match(bad.error, /unknown colour 'plaid'.*chain.*#rrggbb/);
  await page.evaluate(() => window.viewer.color('all', 'element'));
});

test('labels and measurements are drawn over the view and can be removed', { timeout: 120000 }, async () => {
  const overlayPixels = () => page.evaluate(() => {
    const c = document.querySelector('canvas.shaderx3d-annotations');
    if (!c) return 0;
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 3; i < d.length; i += 4) n += d[i] > 0;
    return n;
  });
  const labelled = await page.evaluate(() => window.viewer.label('name CA and resi 1-3 and chain A'));
  assert.equal(labelled.ok, true);
  assert.equal(labelled.count, 3);
  await nextFrame(page);
  const withLabels = await overlayPixels();
  assert.ok(withLabels > 200, `${withLabels} label pixels`);
  const m = await page.evaluate(() => {
    const v = window.viewer;
    const a = v.atom(0), b = v.atom(10);
    return { r: v.addMeasurement(0, 10), d: Math.hypot(a.x - b.x, a.y - b.y, a.z - b.z) };
  });
  assert.equal(m.r.ok, true);
  assert.ok(Math.abs(m.r.value - m.d) < 1e-3, `${m.r.value} vs ${m.d}`);
  await nextFrame(page);
  assert.ok(await overlayPixels() > withLabels, 'the measurement adds its line and value');
  assert.equal(await page.locator('#measure-list li').count(), 1);
  await page.click('#measure-list li button');
  await nextFrame(page);
  assert.equal(await page.locator('#measure-list li').count(), 0);
  assert.equal(await overlayPixels(), withLabels);
  await page.evaluate(() => window.viewer.clearAnnotations());
  await nextFrame(page);
  assert.equal(await overlayPixels(), 0);
  const bad = await page.evaluate(() => window.viewer.label('name CA and'));
  assert.equal(bad.ok, false);
  assert.ok(bad.column > 0, bad.error);
});

test('isolate shows only a selection, fit turns the view to it', { timeout: 120000 }, async () => {
  const counts = await page.evaluate(() => {
    const v = window.viewer;
    const r = v.isolate('chain A');
    return { r, hidden: v.native.countAtomFlag('hidden'), atoms: v.stats().atoms };
  });
  assert.equal(counts.r.ok, true);
  assert.equal(counts.hidden, counts.atoms - counts.r.count);
  const fit = await page.evaluate(() => {
    const v = window.viewer;
    const r = v.fitTo('resname HEM and chain A');
    const c = v.camera();
    return { r, c };
  });
  assert.equal(fit.r.ok, true);
  assert.equal(fit.r.count, 43);
  await page.evaluate(() => window.viewer.show());
  // The selection panel does the same with its buttons.
  await page.locator('#select-query').scrollIntoViewIfNeeded();
  await page.fill('#select-query', 'chain B');
  await page.click('#select-isolate');
  assert.match(await page.textContent('#select-message'), /only these \d+ atoms shown/);
  await page.selectOption('#select-color', 'rainbow');
  await page.click('#select-paint');
  assert.match(await page.textContent('#select-message'), /atoms coloured rainbow/);
  await page.evaluate(() => { window.viewer.show(); window.viewer.color('all', 'element'); });
});

test('?color= colours the molecule on load, and a wrong one is said', { timeout: 180000 }, async () => {
  const open = async (query) => {
    const { page: p } = await openPage(browser.context, `${server.url}/${query}`);
    await p.waitForFunction(() => window.shaderx3d && (window.shaderx3d.ready === false ||
      document.body.dataset.loaded || !document.getElementById('error').hidden), null, { timeout: 90000 });
    return p;
  };
  const good = await open('?color=bfactor');
  assert.deepEqual(await good.evaluate(() => window.viewer.native.colorSteps()), [['all', 'bfactor']]);
  assert.equal(await good.inputValue('#color'), 'bfactor');
  await good.close();
  const bad = await open('?color=plaid');
  await bad.waitForFunction(() => !document.getElementById('error').hidden, null, { timeout: 60000 });
  assert.match(await bad.textContent('#error-text'), /\?color=plaid: unknown colour/);
  await bad.close();
});

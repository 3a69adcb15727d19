// Cartoon and surface in the page, read back from the canvas: a protein opens as a cartoon
// coloured by chain with its waters hidden, a click on it picks a residue, hiding and
// highlighting act on residues, nucleic acids draw, and the surface shades, picks and fades.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { startServer, launchBrowser, dataDir } from './harness.js';
import { openViewer, dropFile, pixels, colourDistance, nextFrame } from './lib/page.js';

let server, browser, page, errors;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  ({ page, errors } = await openViewer(browser.context, `${server.url}/`));
});
after(async () => { await browser?.close(); await server?.stop(); });

// Pixels on a grid whose pick hits the same atom at all four corners, with that atom's name,
// residue and chain.
const picked = (columns = 48, rows = 36) => page.evaluate(({ columns, rows }) => {
  const v = window.viewer, w = v.canvas.width, h = v.canvas.height, out = [];
  const scale = w / v.canvas.clientWidth;
  for (let j = 0; j < rows; j++)
    for (let i = 0; i < columns; i++) {
      const x = Math.floor(((i + 0.5) * w) / columns), y = Math.floor(((j + 0.5) * h) / rows);
      const atom = v.native.pick(x + 0.5, y + 0.5);
      if (atom < 0) continue;
      if ([[0, 0], [1, 0], [0, 1], [1, 1]].some(([dx, dy]) => v.native.pick(x + dx, y + dy) !== atom)) continue;
      const a = v.atom(atom);
      out.push({ x: (x + 0.5) / scale, y: (y + 0.5) / scale, atom, name: a.name, residue: a.residue,
                 seq: a.seq, chain: a.chain });
    }
  v.native.setHighlight(-1);
  return out;
}, { columns, rows });

const shown = async (points) => { await nextFrame(page); return pixels(page, points); };

test('a protein opens as a cartoon by chain, its waters hidden; a click picks a residue', { timeout: 180000 }, async () => {
  const loaded = await dropFile(page, path.join(dataDir, 'pdb/4HHB.pdb'));
  assert.equal(loaded.event, 'load', loaded.error);
  const state = await page.evaluate(() => ({
    style: window.viewer.style, mesh: window.viewer.native.meshInfo(),
    hidden: window.viewer.native.countAtomFlag('hidden'), select: document.getElementById('style').value }));
  assert.equal(state.style, 'cartoon');
  assert.equal(state.select, 'cartoon');
  assert.equal(state.mesh.kind, 'cartoon');
  assert.deepEqual(state.mesh.skipped, []);
  assert.equal(state.hidden, 221);  // 4HHB's waters (HOH), hidden as Mol* hides them
  assert.equal(await page.locator('#mesh-opacity').isVisible(), true);  // the cartoon's opacity
  const grid = await picked();
  const onCartoon = grid.filter((p) => p.name === 'CA');
  assert.ok(onCartoon.length > 200, `${onCartoon.length} cartoon pixels`);
  // Every cartoon pixel picks a residue's CA; hemes stay atoms and pick their own atoms.
  assert.ok(grid.some((p) => p.residue === 'HEM' && p.name !== 'CA'), 'heme atoms are drawn');
  assert.ok(!grid.some((p) => p.residue === 'HOH'), 'no water is drawn');
  // By chain: the pixels of one chain share a hue, and chains differ.
  const colours = await shown(onCartoon);
  const top = (c) => c.indexOf(Math.max(...c.slice(0, 3)));
  const hues = {};
  onCartoon.forEach((p, k) => { (hues[p.chain] ||= []).push(top(colours[k])); });
  const main = {};
  for (const [chain, list] of Object.entries(hues)) {
    const counts = [0, 1, 2].map((h) => list.filter((x) => x === h).length);
    main[chain] = counts.indexOf(Math.max(...counts));
    assert.ok(Math.max(...counts) >= 0.85 * list.length, `chain ${chain}: hues ${counts}`);
  }
  assert.ok(new Set(Object.values(main)).size >= 2, JSON.stringify(main));
  // A real click on the cartoon reports the residue.
  const target = onCartoon[Math.floor(onCartoon.length / 2)];
  const box = await page.locator('#view').boundingBox();
  await page.mouse.click(box.x + target.x, box.y + target.y);
  const clicked = await page.evaluate(() => window.viewer.picked);
  assert.equal(clicked?.name, 'CA', JSON.stringify(clicked));
  assert.equal(`${clicked.chain}${clicked.seq}`, `${target.chain}${target.seq}`);
  assert.match(await page.textContent('#info-fields'), new RegExp(`${target.residue}`));
  assert.deepEqual(errors, []);
});

test('hide and highlight act on the cartoon residue by residue', { timeout: 180000 }, async () => {
  await page.evaluate(() => window.viewer.clearPick());
  const grid = (await picked()).filter((p) => p.name === 'CA');
  const before = await shown(grid);
  assert.equal((await page.evaluate(() => window.viewer.select('chain B'))).ok, true);
  const glowing = await shown(grid);
  let b = 0, lit = 0;
  grid.forEach((p, k) => {
    if (p.chain === 'B') { b++; if (colourDistance(before[k], glowing[k]) > 20) lit++; }
    else assert.ok(colourDistance(before[k], glowing[k]) <= 3, `chain ${p.chain} changed`);
  });
  assert.ok(b > 20 && lit >= 0.95 * b, `${lit} of ${b} chain B pixels glow`);
  await page.evaluate(() => { window.viewer.clearSelection(); window.viewer.hide('chain A'); });
  const after = await shown(grid);
  const repicked = await page.evaluate((pts) => pts.map((p) => {
    const v = window.viewer, s = v.canvas.width / v.canvas.clientWidth;
    const a = v.native.pick(p.x * s, p.y * s);
    return a < 0 ? null : v.atom(a).chain;
  }), grid);
  let gone = 0, a = 0;
  grid.forEach((p, k) => {
    assert.notEqual(repicked[k] === 'A' && p.chain === 'A' ? 'A' : null, 'A', 'a hidden residue was picked');
    if (p.chain === 'A') { a++; if (colourDistance(before[k], after[k]) > 20) gone++; }
  });
  assert.ok(a > 20 && gone >= 0.9 * a, `${gone} of ${a} chain A pixels gone`);
  await page.evaluate(() => window.viewer.show());
  await page.evaluate(() => window.viewer.native.setHighlight(-1));
});

test('nucleic acids draw as a backbone tube with base slabs', { timeout: 180000 }, async () => {
  for (const file of ['pdb/1D66.pdb', 'pdb/304D.pdb']) {
    const loaded = await dropFile(page, path.join(dataDir, file));
    assert.equal(loaded.event, 'load', loaded.error);
    const style = await page.evaluate(() => window.viewer.style);
    if (style !== 'cartoon') await page.evaluate(() => window.viewer.setStyle('cartoon'));
    await nextFrame(page);
    const grid = await picked(64, 48);
    const nucleic = grid.filter((p) => ['DA', 'DC', 'DG', 'DT', 'A', 'C', 'G', 'U'].includes(p.residue));
    assert.ok(nucleic.length > 30, `${file}: ${nucleic.length} nucleic-acid cartoon pixels`);
    assert.ok(nucleic.every((p) => ["P", "C4'", "C3'"].includes(p.name)), `${file}: ${[...new Set(nucleic.map((p) => p.name))]}`);
  }
});

test('the surface shades, picks its atoms and fades with its opacity', { timeout: 180000 }, async () => {
  const loaded = await dropFile(page, path.join(dataDir, 'pdb/1CRN.pdb'));
  assert.equal(loaded.event, 'load', loaded.error);
  await page.evaluate(() => window.viewer.setStyle('surface'));
  const info = await page.evaluate(() => window.viewer.native.meshInfo());
  assert.equal(info.kind, 'surface');
  assert.equal(info.atoms, 327);
  assert.ok(info.triangles > 10000, `${info.triangles} triangles`);
  const grid = await picked();
  assert.ok(grid.length > 200, `${grid.length} surface pixels`);
  const opaque = await shown(grid);
  // Shaded per pixel: a surface is not one flat colour.
  const lum = opaque.map((c) => c[0] + c[1] + c[2]);
  assert.ok(Math.max(...lum) - Math.min(...lum) > 120, 'lit and shadowed parts');
  await page.locator('#mesh-opacity').fill('0.4');  // the top bar's slider
  const faded = await shown(grid);
  let changed = 0;
  grid.forEach((p, k) => { if (colourDistance(opaque[k], faded[k]) > 15) changed++; });
  assert.ok(changed > 0.8 * grid.length, `${changed} of ${grid.length} pixels blend with what is behind`);
  assert.equal(await page.evaluate(() => window.viewer.meshOpacity), 0.4);
  await page.evaluate(() => { window.viewer.setMeshOpacity(1); window.viewer.setStyle('ball-and-stick'); });
  assert.equal(await page.locator('#mesh-opacity').isVisible(), false);
  const atoms = await page.evaluate(() => window.viewer.native.meshInfo());
  assert.equal(atoms.kind, 'none');
  assert.deepEqual(errors, []);
});

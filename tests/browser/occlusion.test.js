// Occlusion culling in the page: in spacefill most of a protein's atoms are left out of the
// draw (stats().drawnAtoms, drawnBonds), and the picture is still the one every atom makes. Over a grid of
// pixels, with pure-ambient shaders, each pixel shows the class colour of the atom that the
// CPU pick (which tests every atom) finds first there, or the background where it finds none.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { startServer, launchBrowser, dataDir } from './harness.js';
import { openViewer, dropFile, pixels, colourDistance, nextFrame } from './lib/page.js';

const CLASSES = ['Carbon', 'Nitrogen', 'Oxygen', 'Hydrogen', 'Phosphorus', 'Sulphur', 'Other'];

let server, browser, page, errors;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  ({ page, errors } = await openViewer(browser.context, `${server.url}/`));
});
after(async () => { await browser?.close(); await server?.stop(); });

// Pixels (drawing-buffer coordinates) where one atom owns the whole pixel, with that atom's
// class, or no atom at all: a silhouette grazing a pixel may go either way on CPU and GPU.
async function ownedGrid(columns, rows) {
  return page.evaluate(({ columns, rows }) => {
    const v = window.viewer, w = v.canvas.width, h = v.canvas.height, out = [];
    for (let j = 0; j < rows; j++)
      for (let i = 0; i < columns; i++) {
        const x = Math.floor(((i + 0.5) * w) / columns), y = Math.floor(((j + 0.5) * h) / rows);
        const atom = v.native.pick(x + 0.5, y + 0.5);
        let whole = true;
        for (const [dx, dy] of [[0, 0], [1, 0], [0, 1], [1, 1]])
          if (v.native.pick(x + dx, y + dy) !== atom) whole = false;
        if (whole) out.push({ x, y, atom, cls: atom >= 0 ? v.atom(atom).elementClass : null });
      }
    return { scale: v.canvas.width / v.canvas.clientWidth, owned: out };
  }, { columns, rows });
}

test('spacefill draws a fraction of 4HHB and the picture every atom makes', { timeout: 120000 }, async () => {
  const file = path.join(dataDir, 'pdb/4HHB.pdb');
  const loaded = await dropFile(page, file);
  assert.equal(loaded.event, 'load', loaded.error);
  await page.evaluate((classes) => {
    const v = window.viewer;
    v.setStyle('spacefill');
    for (const c of classes) {
      v.setShaderParam(c, 'Ka', 1); v.setShaderParam(c, 'Kd', 0); v.setShaderParam(c, 'Ks', 0);
    }
  }, CLASSES);
  const colours = await page.evaluate((classes) => Object.fromEntries(classes.map((c) =>
    [c, window.viewer.getShaderParam(c, 'baseColor').map((x) => Math.round(x * 255))])), CLASSES);
  for (const turn of [0, 1, 2]) {
    if (turn) await page.evaluate(() => window.viewer.orbit(140, 90));
    await nextFrame(page);
    const stats = await page.evaluate(() => window.viewer.stats());
    assert.ok(stats.drawnAtoms > stats.atoms / 10 && stats.drawnAtoms < stats.atoms / 2,
      `turn ${turn}: ${stats.drawnAtoms} of ${stats.atoms} atoms drawn`);
    const { scale, owned } = await ownedGrid(64, 48);
    const shown = await pixels(page, owned.map((p) => ({ x: (p.x + 0.5) / scale, y: (p.y + 0.5) / scale })));
    const [background] = await pixels(page, [{ x: 1, y: 1 }]);
    let onAtoms = 0;
    for (let k = 0; k < owned.length; k++) {
      const p = owned[k];
      const expected = p.atom >= 0 ? colours[p.cls] : background;
      assert.ok(colourDistance(shown[k], expected) <= 9,
        `turn ${turn}: pixel ${p.x},${p.y} shows ${shown[k].slice(0, 3)}, expected ${expected.slice(0, 3)} (atom ${p.atom}, ${p.cls})`);
      if (p.atom >= 0) onAtoms++;
    }
    assert.ok(onAtoms > owned.length / 4, `turn ${turn}: only ${onAtoms} of ${owned.length} pixels on atoms`);
  }
  // Ball-and-stick: 4HHB's atoms are a few pixels wide, and a few are left out; every bond
  // count is bounded by the molecule's (the native tests check the bonds kept by ray casting).
  await page.evaluate(() => window.viewer.setStyle('ball-and-stick'));
  await nextFrame(page);
  const stats = await page.evaluate(() => window.viewer.stats());
  assert.ok(stats.drawnAtoms > stats.atoms / 2 && stats.drawnAtoms <= stats.atoms,
    `${stats.drawnAtoms} of ${stats.atoms} atoms drawn`);
  assert.ok(stats.drawnBonds > stats.bonds / 2 && stats.drawnBonds <= stats.bonds,
    `${stats.drawnBonds} of ${stats.bonds} bonds drawn`);
  assert.deepEqual(errors, []);
});

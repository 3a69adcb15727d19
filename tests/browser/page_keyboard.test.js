// The page by keyboard and for screen readers: Tab reaches every control in document order,
// each with an accessible name and a visible focus ring; "Open..." opens the file chooser from
// the keyboard; the focused view turns, pans, zooms, resets, fits and clears the pick by key;
// Spin toggles by Space; the live region says what is shown and what was picked.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { startServer, launchBrowser, dataDir } from './harness.js';
import { openViewer, dropFile, clickAndPick, cameraProjector, nextFrame } from './lib/page.js';

let server, browser, page, errors;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  ({ page, errors } = await openViewer(browser.context, `${server.url}/`));
  // Playwright starts intercepting file choosers when the first 'filechooser' listener comes,
  // asynchronously: one in place from the start, so that a chooser opened by a key press right
  // after waitForEvent is not missed (it was, about one run in four, under load).
  page.on('filechooser', () => {});
});
after(async () => { await browser?.close(); await server?.stop(); });

// A name for each control that can take the focus, visible and enabled, in document order.
const focusable = () => page.evaluate(() => {
  const key = (el) => el.id || (el.dataset.download && `download-${el.dataset.download}`) ||
    (el.dataset.class && `${el.dataset.class}-${el.dataset.param}`) || `${el.tagName}:${el.textContent.trim()}`;
  window.__controlKey = key;
  return [...document.querySelectorAll('a[href], button, input, select, textarea, [tabindex]')]
    .filter((el) => el.tabIndex >= 0 && !el.disabled && el.getClientRects().length &&
      getComputedStyle(el).visibility !== 'hidden')
    .map(key);
});
const active = async () => {
  await focusable();  // defines window.__controlKey
  return page.evaluate(() => window.__controlKey(document.activeElement));
};
// The next Tab goes to the first control: the focus is put on the heading before them all
// (a blur alone leaves Chromium's starting point of Tab where the focus was).
const toStart = () => page.evaluate(() => {
  const h = document.querySelector('h1');
  h.tabIndex = -1;
  h.focus();
  h.removeAttribute('tabindex');
});

test('Tab reaches every control in order, each named, with a visible focus ring', { timeout: 120000 }, async () => {
  const controls = await focusable();
  for (const id of ['open', 'style', 'reset', 'fit', 'spin', 'fullscreen', 'screenshot', 'png-scale',
    'download-x3d', 'view', 'move-atoms', 'add-element', 'Carbon-baseColor', 'Oxygen-phongN']) {
    assert.ok(controls.includes(id), `${id} is focusable: ${controls}`);
  }
  assert.ok(controls.indexOf('open') < controls.indexOf('view') && controls.indexOf('view') < controls.indexOf('move-atoms'));
  await toStart();
  const reached = [];
  for (let i = 0; i < controls.length; i++) {
    await page.keyboard.press('Tab');
    reached.push(await active());
  }
  assert.deepEqual(reached, controls);
  await page.keyboard.press('Shift+Tab');
  assert.equal(await active(), controls[controls.length - 2], 'Shift+Tab goes back');

  // Every control has an accessible name (the name Chromium's accessibility tree gives it).
  for (const key of controls) {
    const snapshot = await page.evaluate((k) => {
      const el = [...document.querySelectorAll('*')].find((e) => e.tabIndex >= 0 && window.__controlKey(e) === k);
      el.dataset.probe = k;
      return k;
    }, key);
    const aria = await page.locator(`[data-probe="${snapshot}"]`).ariaSnapshot();
    assert.match(aria.split('\n')[0], /^- ['"]?[\w-]+ "[^"]+"/, `${key} has no accessible name: ${aria}`);
  }
  // A keyboard focus ring: on a button, a select and the view.
  for (const id of ['open', 'style', 'view']) {
    await toStart();
    const stops = controls.indexOf(id) + 1;
    for (let i = 0; i < stops; i++) await page.keyboard.press('Tab');
    const ring = await page.evaluate(() => {
      const s = getComputedStyle(document.activeElement);
      return { id: document.activeElement.id, style: s.outlineStyle, width: parseFloat(s.outlineWidth) };
    });
    assert.equal(ring.id, id);
    assert.equal(ring.style, 'solid', `${id} focus ring`);
    assert.ok(ring.width >= 2, `${id} focus ring ${ring.width}px`);
  }
  assert.deepEqual(errors, []);
});

test('Open... opens the file chooser from the keyboard and the file loads', async () => {
  await toStart();
  await page.keyboard.press('Tab');
  assert.equal(await active(), 'open');
  const chooser = page.waitForEvent('filechooser');
  await page.keyboard.press('Enter');
  const loaded = page.evaluate(() => new Promise((resolve) =>
    window.viewer.addEventListener('load', (e) => resolve(e.detail.file), { once: true })));
  await (await chooser).setFiles(path.join(dataDir, 'cml/caffeine.cml'));
  assert.equal(await loaded, 'caffeine.cml');
  assert.match(await page.locator('#summary-shown').textContent(), /^caffeine\.cml: 24 atoms, 25 bonds;/);
  // Space works too, and the same file chosen again loads again.
  await page.focus('#open');
  const again = page.waitForEvent('filechooser');
  await page.keyboard.press(' ');
  const reloaded = page.evaluate(() => new Promise((resolve) =>
    window.viewer.addEventListener('load', (e) => resolve(e.detail.file), { once: true })));
  await (await again).setFiles(path.join(dataDir, 'pdb/1CRN.pdb'));
  assert.equal(await reloaded, '1CRN.pdb');
});

const camera = () => page.evaluate(() => window.viewer.camera());
const near = (a, b, eps = 1e-5) => a.every((v, i) => Math.abs(v - b[i]) < eps);

test('the focused view: arrows turn, Shift+arrows pan, +/- zoom, Home resets, F fits, Esc clears', { timeout: 120000 }, async () => {
  const controls = await focusable();
  await toStart();
  for (let i = 0; i <= controls.indexOf('view'); i++) await page.keyboard.press('Tab');
  assert.equal(await active(), 'view');
  const c0 = await camera();

  await page.keyboard.press('ArrowRight');
  const turned = await camera();
  assert.ok(!near(turned.orientation, c0.orientation), 'ArrowRight turns');
  assert.ok(near(turned.center, c0.center) && Math.abs(turned.distance - c0.distance) < 1e-4, 'about the centre');
  await page.keyboard.press('ArrowLeft');
  assert.ok(near((await camera()).orientation, c0.orientation), 'ArrowLeft turns back');
  await page.keyboard.press('ArrowUp');
  const up = await camera();
  assert.ok(!near(up.orientation, c0.orientation), 'ArrowUp turns');
  await page.keyboard.press('ArrowDown');
  assert.ok(near((await camera()).orientation, c0.orientation), 'ArrowDown turns back');

  // Shift+ArrowRight: the view slides sideways, the old centre moves 20 CSS pixels on screen.
  const project = await cameraProjector(page);
  const before = project(c0.center);
  await page.keyboard.press('Shift+ArrowRight');
  const panned = await camera();
  assert.ok(near(panned.orientation, c0.orientation), 'a pan does not turn');
  const after = (await cameraProjector(page))(c0.center);
  assert.ok(Math.abs(Math.abs(after.x - before.x) - 20) < 0.5 && Math.abs(after.y - before.y) < 0.5,
    `moved ${after.x - before.x}, ${after.y - before.y}`);
  await page.keyboard.press('Shift+ArrowLeft');
  assert.ok(near((await camera()).center, c0.center, 1e-3), 'Shift+ArrowLeft pans back');

  // + zooms in (the atoms grow on screen), - zooms out again.
  const radius = () => page.evaluate(() => window.viewer.atomScreenPosition(0).radius);
  const r0 = await radius();
  await page.keyboard.press('+');
  assert.ok((await camera()).distance < c0.distance && await radius() > r0 * 1.05, '+ zooms in');
  await page.keyboard.press('-');
  assert.ok(Math.abs((await camera()).distance - c0.distance) < 1e-3, '- zooms back out');

  // Home: the view as loaded, after turns, pans and zooms.
  for (const key of ['ArrowRight', 'ArrowUp', 'Shift+ArrowDown', '+', '+']) await page.keyboard.press(key);
  await page.keyboard.press('Home');
  const home = await camera();
  assert.ok(near(home.orientation, c0.orientation) && near(home.center, c0.center, 1e-3) &&
    Math.abs(home.distance - c0.distance) < 1e-3, 'Home resets');

  // F: zoomed far in, every atom is back inside the view.
  for (let i = 0; i < 12; i++) await page.keyboard.press('+');
  const outside = () => page.evaluate(() => {
    const v = window.viewer, w = v.canvas.clientWidth, h = v.canvas.clientHeight;
    let n = 0;
    for (let i = 0; i < v.stats().atoms; i++) {
      const p = v.atomScreenPosition(i);
      if (!p || p.x < 0 || p.y < 0 || p.x > w || p.y > h) n++;
    }
    return n;
  });
  assert.ok(await outside() > 100, 'zoomed in, most atoms are off screen');
  await page.keyboard.press('f');
  assert.equal(await outside(), 0, 'F fits');

  // Esc clears the picked atom: highlight, panel and live region.
  await nextFrame(page);
  const box = await page.locator('#view').boundingBox();
  const p = await page.evaluate(() => window.viewer.atomScreenPosition(0));
  const hit = await clickAndPick(page, box.x + p.x, box.y + p.y);
  assert.ok(hit, 'a click picks');
  assert.equal(await active(), 'view', 'a click on the view gives it the keyboard');
  assert.ok(await page.locator('#info-fields').isVisible());
  await page.keyboard.press('Escape');
  assert.equal(await page.evaluate(() => window.viewer.picked), null);
  assert.equal(await page.evaluate(() => window.viewer.native.highlight()), -1);
  assert.equal(await page.locator('#info-fields').isVisible(), false);
  assert.equal(await page.locator('#summary-pick').textContent(), 'No atom picked.');
  assert.deepEqual(errors, []);
});

test('Spin toggles by keyboard: the view turns frame after frame, then stops', async () => {
  await page.focus('#spin');
  await page.keyboard.press(' ');
  assert.equal(await page.getAttribute('#spin', 'aria-pressed'), 'true');
  const a = await camera();
  await nextFrame(page);
  await nextFrame(page);
  assert.ok(!near((await camera()).orientation, a.orientation), 'spinning');
  await page.keyboard.press(' ');
  assert.equal(await page.getAttribute('#spin', 'aria-pressed'), 'false');
  const b = await camera();
  await nextFrame(page);
  await nextFrame(page);
  assert.ok(near((await camera()).orientation, b.orientation), 'stopped');
});

// HETATM residues of a PDB file, read from its columns: chains in order, ligands (not HOH)
// with how many, waters.
function hetResidues(file) {
  const chains = [], ligands = new Map(), seen = new Set();
  let waters = 0;
  for (const l of readFileSync(file, 'latin1').split('\n')) {
    if (/^ENDMDL/.test(l)) break;
    if (!/^(ATOM  |HETATM)/.test(l)) continue;
    const chain = l[21];
    if (!chains.includes(chain)) chains.push(chain);
    const key = l.slice(17, 27);
    if (!l.startsWith('HETATM') || seen.has(key)) continue;
    seen.add(key);
    const name = l.slice(17, 20).trim();
    if (name === 'HOH') waters++;
    else ligands.set(name, (ligands.get(name) || 0) + 1);
  }
  return { chains, ligands: [...ligands], waters };
}

test('the live region says the file, counts, chains, ligands and the picked atom', async () => {
  assert.equal(await page.getAttribute('#summary', 'aria-live'), 'polite');
  const file = path.join(dataDir, 'pdb/4HHB.pdb');
  const loaded = await dropFile(page, file);
  assert.equal(loaded.event, 'load');
  const het = hetResidues(file);
  const ligands = het.ligands.map(([n, k]) => (k > 1 ? `${n} ×${k}` : n)).join(', ');
  assert.equal(await page.locator('#summary-shown').textContent(),
    `4HHB.pdb: ${loaded.atoms} atoms, ${loaded.bonds} bonds; ${het.chains.length} chains (${het.chains.join(', ')}); ` +
    `ligands: ${ligands}; ${het.waters} waters (${het.waters} atoms hidden).`);  // opened as a cartoon
  assert.ok(het.waters > 0 && het.ligands.length >= 2, 'the case is real');
  // The atom nearest the viewer: a click at its centre hits it (in an atom style: the protein
  // opened as a cartoon, which draws its residues, not its atoms, and hid its waters).
  await page.evaluate(() => { window.viewer.setStyle('ball-and-stick'); window.viewer.show(); });
  await nextFrame(page);
  const front = await page.evaluate(() => {
    const v = window.viewer;
    let best = null;
    for (let i = 0; i < v.stats().atoms; i++) {
      const p = v.atomScreenPosition(i);
      if (!best || p.depth < best.depth) best = { index: i, ...p };
    }
    return best;
  });
  const box = await page.locator('#view').boundingBox();
  await page.waitForTimeout(350);
  const hit = await clickAndPick(page, box.x + front.x, box.y + front.y);
  assert.equal(hit?.index, front.index);
  assert.match(await page.locator('#summary-pick').textContent(),
    new RegExp(`^Picked atom ${hit.name} \\(${hit.elementName}\\) of ${hit.residue} ${hit.seq}${hit.icode} chain ${hit.chain}, serial ${hit.serial}, B-factor `));
});

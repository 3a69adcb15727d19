// Undoable editing in the real page: a mouse drag is one step that Ctrl+Z takes back to the
// exact coordinates and Ctrl+Shift+Z brings again; deletions and fragments undo and redo; an
// unedited PDB saves byte for byte; saved PDB, mmCIF, SDF and CML read back as the edited
// molecule; a measurement equals the coordinates' own distance.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { startServer, launchBrowser, dataDir } from './harness.js';
import { openViewer, dropFile, clickAndPick, nextFrame, frontAtom } from './lib/page.js';

let server, browser, page, errors;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  ({ page, errors } = await openViewer(browser.context, `${server.url}/`));
  const loaded = await dropFile(page, path.join(dataDir, 'pdb/1CRN.pdb'));
  assert.equal(loaded.event, 'load', loaded.error);
});
after(async () => { await browser?.close(); await server?.stop(); });

const where = (i) => page.evaluate((i) => { const a = window.viewer.atom(i); return [a.x, a.y, a.z]; }, i);

test('a drag is one undoable step: Ctrl+Z gives back the exact coordinates', { timeout: 120000 }, async () => {
  const atom = await frontAtom(page);
  const start = await where(atom.index);
  const box = await page.locator('#view').boundingBox();
  await page.check('#move-atoms');
  await page.mouse.move(box.x + atom.x, box.y + atom.y);
  await page.mouse.down();
  for (let k = 1; k <= 8; k++) await page.mouse.move(box.x + atom.x + 5 * k, box.y + atom.y);
  await page.mouse.up();
  await page.uncheck('#move-atoms');
  const moved = await where(atom.index);
  assert.notDeepEqual(moved, start);
  await page.locator('#view').focus();
  await page.keyboard.press('Control+z');
  assert.deepEqual(await where(atom.index), start, 'undo: exactly where it was');
  await page.keyboard.press('Control+Shift+z');
  assert.deepEqual(await where(atom.index), moved, 'redo: where the drag left it');
  await page.click('#undo');
  assert.deepEqual(await where(atom.index), start);
  const nothing = await page.evaluate(() => window.viewer.undo());
  assert.deepEqual(nothing, { ok: false, error: 'nothing to undo' });
});

test('deletions and fragments undo and redo; an unedited PDB saves byte for byte', { timeout: 120000 }, async () => {
  const original = readFileSync(path.join(dataDir, 'pdb/1CRN.pdb'), 'utf8');
  assert.equal(await page.evaluate(() => window.viewer.save('pdb')), original);
  const first = await page.evaluate(() => window.viewer.atom(0));
  const thr = original.split('\n').filter((l) => /^ATOM  .{11}THR/.test(l)).length;  // the file's own count
  const r = await page.evaluate(() => window.viewer.deleteAtoms('resname THR'));
  assert.deepEqual(r, { ok: true, count: thr });
  assert.equal(await page.evaluate(() => window.viewer.stats().atoms), 327 - thr);
  const f = await page.evaluate(() => window.viewer.addFragment('methyl', { bondTo: 0 }));
  assert.equal(f.ok, true, f.error);
  assert.equal(await page.evaluate(() => window.viewer.stats().atoms), 327 - thr + f.count);
  assert.equal((await page.evaluate(() => window.viewer.undo())).kind, 'fragment');
  assert.equal((await page.evaluate(() => window.viewer.undo())).kind, 'delete');
  assert.equal(await page.evaluate(() => window.viewer.stats().atoms), 327);
  assert.equal(await page.evaluate(() => window.viewer.save('pdb')), original, 'undone: the file as read');
  assert.equal((await page.evaluate(() => window.viewer.redo())).kind, 'delete');
  assert.equal(await page.evaluate(() => window.viewer.stats().atoms), 327 - thr);
  assert.equal((await page.evaluate(() => window.viewer.redo())).kind, 'fragment');
  const edited = await page.evaluate(() => ({ atoms: window.viewer.stats().atoms,
    pdb: window.viewer.save('pdb'), cif: window.viewer.save('cif'), sdf: window.viewer.save('sdf'), cml: window.viewer.exportText('cml') }));
  assert.equal(edited.atoms, 327 - thr + f.count);
  await page.evaluate(() => { window.viewer.undo(); window.viewer.undo(); });
  assert.deepEqual(await page.evaluate(() => window.viewer.atom(0)), first);
  // Each saved format, read back by the page, is the edited molecule (the last of these
  // loads replaces crambin, so the history ends here).
  for (const [format, name] of [['pdb', 'e.pdb'], ['cif', 'e.cif'], ['sdf', 'e.sdf'], ['cml', 'e.cml']]) {
    const back = await page.evaluate(async ({ text, name }) => {
      const r = await window.viewer.load(new TextEncoder().encode(text), { name });
      return { ok: r.ok, error: r.error, atoms: window.viewer.stats().atoms };
    }, { text: edited[format], name });
    assert.equal(back.ok, true, `${format}: ${back.error}`);
    assert.equal(back.atoms, edited.atoms, format);
  }
  const again = await dropFile(page, path.join(dataDir, 'pdb/1CRN.pdb'));
  assert.equal(again.event, 'load', again.error);
});

test('Measure gives the distance of the last two picked atoms', { timeout: 120000 }, async () => {
  const box = await page.locator('#view').boundingBox();
  const atom = await frontAtom(page);
  const second = await page.evaluate((skip) => {
    const v = window.viewer, w = v.canvas.clientWidth, h = v.canvas.clientHeight;
    let best = null;
    for (let i = 0; i < v.stats().atoms; i++) {
      if (i === skip) continue;
      const p = v.atomScreenPosition(i);
      if (p.x < w * 0.2 || p.x > w * 0.8 || p.y < h * 0.2 || p.y > h * 0.8) continue;
      if (v.native.pick(p.x * v.canvas.width / w, p.y * v.canvas.height / h) !== i) continue;
      if (!best || p.depth < best.depth) best = { index: i, ...p };
    }
    v.native.setHighlight(-1);
    return best;
  }, atom.index);
  await nextFrame(page);
  await clickAndPick(page, box.x + 2, box.y + 2);  // nothing there: the picks start again
  const a = await clickAndPick(page, box.x + atom.x, box.y + atom.y);
  const b = await clickAndPick(page, box.x + second.x, box.y + second.y);
  assert.equal(a.index, atom.index);
  assert.equal(b.index, second.index);
  await page.click('#measure');
  const text = await page.textContent('#measure-text');
  const d = Math.hypot(a.x - b.x, a.y - b.y, a.z - b.z);
  assert.match(text, new RegExp(`: ${d.toFixed(3).replace('.', '\\.')} Å$`));
  assert.deepEqual(errors, []);
});

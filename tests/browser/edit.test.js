// Editing in the real page: with "Drag moves atoms" on, a mouse drag carries an atom to where
// the pointer goes (in the plane facing the viewer) and the view stays; "Add" puts an atom of
// the chosen element a bond length from the picked one; the drawn picture, picking, the
// counts and the downloads all follow; a bad edit is an error that changes nothing.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startServer, launchBrowser } from './harness.js';
import { openViewer, pixels, nextFrame, clickAndPick, frontAtom } from './lib/page.js';

let server, browser;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
});
after(async () => { await browser?.close(); await server?.stop(); });


test('drag moves an atom, Add adds one bonded to the picked atom, downloads carry both', { timeout: 120000 }, async () => {
  const { page, errors } = await openViewer(browser.context, `${server.url}/`);
  const before = await page.evaluate(() => ({ stats: window.viewer.stats(), camera: window.viewer.camera(),
    cml: window.viewer.exportText('cml') }));
  assert.equal(before.stats.atoms, 327);
  const atom = await frontAtom(page);
  const box = await page.locator('#view').boundingBox();
  const info = await page.evaluate((i) => window.viewer.atom(i), atom.index);

  // Drag it 60 px right and 40 px up.
  await page.check('#move-atoms');
  const from = { x: box.x + atom.x, y: box.y + atom.y };
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(from.x + 6 * k, from.y - 4 * k);
  await page.mouse.up();
  const moved = await page.evaluate((i) => ({ p: window.viewer.atomScreenPosition(i), info: window.viewer.atom(i),
    camera: window.viewer.camera(), status: document.getElementById('status').textContent }), atom.index);
  assert.ok(Math.abs(moved.p.x - (atom.x + 60)) < 0.75 && Math.abs(moved.p.y - (atom.y - 40)) < 0.75,
    `the atom went to ${moved.p.x.toFixed(2)},${moved.p.y.toFixed(2)}, the pointer to ${atom.x + 60},${atom.y - 40}`);
  assert.ok(Math.abs(moved.p.depth - atom.depth) < 1e-3 * atom.depth, 'it stays in its plane');
  assert.deepEqual(moved.camera.orientation, before.camera.orientation, 'dragging an atom does not turn the view');
  assert.notEqual(moved.info.x, info.x);
  assert.match(moved.status, /edited: moved/);

  // With the checkbox off, a click where it now is picks it.
  await page.uncheck('#move-atoms');
  await nextFrame(page);
  const hit = await clickAndPick(page, box.x + moved.p.x, box.y + moved.p.y);
  assert.equal(hit.index, atom.index);

  // Add an oxygen bonded to it: counts, name, residue, bond length.
  await page.selectOption('#add-element', 'O');
  await page.click('#add-atom');
  const added = await page.evaluate(() => ({ stats: window.viewer.stats(), picked: window.viewer.picked }));
  assert.equal(added.stats.atoms, 328);
  assert.equal(added.stats.bonds, before.stats.bonds + 1);
  assert.equal(added.picked.index, 327);
  assert.equal(added.picked.element, 'O');
  assert.equal(added.picked.residue, 'UNL');
  assert.equal(added.picked.het, true);
  const d = Math.hypot(added.picked.x - moved.info.x, added.picked.y - moved.info.y, added.picked.z - moved.info.z);
  assert.ok(d > 1.0 && d < 2.2, `bond length ${d}`);

  // An atom added in front of everything is drawn in its class colour and picks.
  const front = await page.evaluate((i) => {
    const v = window.viewer, c = v.camera(), a = v.atom(i);
    const toEye = [c.eye[0] - a.x, c.eye[1] - a.y, c.eye[2] - a.z];
    const n = Math.hypot(...toEye);
    const at = toEye.map((t, k) => [a.x, a.y, a.z][k] + t / n * 4);
    const r = v.addAtom('S', { bondTo: i, x: at[0], y: at[1], z: at[2] });
    return { ...r, p: v.atomScreenPosition(r.atom) };
  }, atom.index);
  await nextFrame(page);
  const [px] = await pixels(page, [front.p]);
  assert.ok(px[0] > 150 && px[1] > 130 && px[2] < Math.min(px[0], px[1]) - 60, `a sulphur is yellow: ${px}`);
  await page.waitForTimeout(400);  // two clicks at one place within 300 ms are a double click (fit)
  assert.equal((await clickAndPick(page, box.x + front.p.x, box.y + front.p.y)).index, front.atom);

  // The downloads hold the edited molecule.
  const cml = await page.evaluate(() => window.viewer.exportText('cml'));
  const count = (text, re) => (text.match(re) || []).length;
  assert.equal(count(cml, /<atom /g), 329);
  assert.equal(count(cml, /<bond /g), count(before.cml, /<bond /g) + 2);
  const x3d = await page.evaluate(() => window.viewer.exportText('x3d'));
  assert.match(x3d, /Sulphur/);

  // Bad edits: an error, nothing changed.
  const bad = await page.evaluate(() => {
    const v = window.viewer, out = [];
    for (const f of [() => v.addAtom('Xx', { bondTo: 0 }), () => v.moveAtom(5000, 0, 0, 0), () => v.addAtom('C')]) {
      try { f(); out.push('no error'); } catch (e) { out.push(e.message); }
    }
    return { out, atoms: v.stats().atoms };
  });
  assert.match(bad.out[0], /not an element symbol/);
  assert.match(bad.out[1], /atom 5000 does not exist/);
  assert.match(bad.out[2], /give a position or an atom/);
  assert.equal(bad.atoms, 329);

  // The compressed download (gzip by CompressionStream) opens again as the same scene.
  const reopened = await page.evaluate(async () => {
    const v = window.viewer;
    const bytes = new Uint8Array(await (await v.exportBlob('x3dz')).arrayBuffer());
    const text = v.exportText('x3d');
    await v.load(bytes, { name: 'edited.x3dz' });
    return { magic: [bytes[0], bytes[1]], size: bytes.length, plain: text.length,
             same: v.exportText('x3d') === text, file: v.stats().file };
  });
  assert.deepEqual(reopened.magic, [0x1f, 0x8b]);
  assert.ok(reopened.size < reopened.plain / 2, `${reopened.size} of ${reopened.plain} bytes`);
  assert.ok(reopened.same, 'the reopened scene writes the same X3D');
  assert.equal(reopened.file, 'edited.x3dz');
  assert.deepEqual(errors, []);
});

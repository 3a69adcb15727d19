// MUSE in the real page: two pages of `shaderx3d serve` in one room (?room=NAME) see the same
// molecule, style, shader values and highlight, whoever changed them; a third page joining
// later gets all of it; another room gets none of it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { startServer, launchBrowser, dataDir } from './harness.js';
import { openViewer, dropFile, pixels, nextFrame, clickAndPick } from './lib/page.js';

let server, browser;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
});
after(async () => { await browser?.close(); await server?.stop(); });

async function joinPage(room) {
  const opened = await openViewer(browser.context, `${server.url}/?room=${room}`);
  await opened.page.waitForFunction(() => window.room && window.room.members > 0);
  return opened;
}

// Waits until the page has applied what the room sent and fn(page state) holds.
async function until(page, fn, arg) {
  await page.waitForFunction(async ({ fn, arg }) => {
    await window.room.settled();
    return new Function('arg', `return (${fn})(arg)`)(arg);
  }, { fn: String(fn), arg }, { timeout: 20000 });
}

test('two pages in a room share molecule, style, shader values and highlight', { timeout: 120000 }, async () => {
  const a = await joinPage('lab1');
  const b = await joinPage('lab1');
  const loner = await joinPage('elsewhere');
  await until(a.page, () => window.room.members === 2);

  const loaded = await dropFile(a.page, path.join(dataDir, 'cml/caffeine.cml'));
  assert.equal(loaded.event, 'load');
  await until(b.page, (n) => window.viewer.stats().file === 'caffeine.cml' && window.viewer.stats().atoms === n, loaded.atoms);

  await a.page.evaluate(() => window.viewer.setStyle('spacefill'));
  await until(b.page, () => window.viewer.style === 'spacefill');
  await b.page.evaluate(() => window.viewer.setShaderParam('Oxygen', 'baseColor', [0, 1, 0]));
  await until(a.page, () => window.viewer.getShaderParam('Oxygen', 'baseColor')[1] === 1);
  // The controls follow: A's colour picker and style selector show what B and A's room chose.
  assert.equal(await a.page.locator('input[data-class="Oxygen"][data-param="baseColor"]').inputValue(), '#00ff00');
  assert.equal(await b.page.locator('#style').inputValue(), 'spacefill');

  // Same molecule, camera and shading: the same picture, pixel for pixel, on both canvases.
  await nextFrame(a.page); await nextFrame(b.page);
  const grid = [];
  for (let y = 100; y <= 600; y += 50) for (let x = 100; x <= 600; x += 50) grid.push({ x, y });
  const [pa, pb] = [await pixels(a.page, grid), await pixels(b.page, grid)];
  assert.deepEqual(pb, pa);
  assert.ok(pa.some((p) => p[1] > 200 && p[0] < 60), 'the green oxygens are on the canvas');

  // A click on an atom in B highlights the same atom in A.
  const target = await b.page.evaluate(() => window.viewer.atomScreenPosition(0));
  const box = await b.page.locator('#view').boundingBox();
  const hit = await clickAndPick(b.page, box.x + target.x, box.y + target.y);
  assert.ok(hit && hit.index >= 0);
  await until(a.page, (i) => window.viewer.native.highlight() === i, hit.index);

  // A newcomer gets the room's state; the other room got nothing.
  const c = await joinPage('lab1');
  await until(c.page, (i) => window.viewer.stats().file === 'caffeine.cml' && window.viewer.style === 'spacefill' &&
    window.viewer.getShaderParam('Oxygen', 'baseColor')[1] === 1 && window.viewer.native.highlight() === i, hit.index);
  assert.equal(await loner.page.evaluate(() => window.viewer.stats().file), '1crn.pdb');
  for (const p of [a, b, c, loner]) assert.deepEqual(p.errors, []);
});

test('edits made in one page reach the others in the room, and a newcomer replays them', { timeout: 120000 }, async () => {
  const a = await joinPage('edits');
  const b = await joinPage('edits');
  await until(a.page, () => window.room.members === 2);
  const edits = await a.page.evaluate(() => {
    const v = window.viewer, first = v.atom(10);
    const moved = v.moveAtom(10, first.x + 2.5, first.y - 1, first.z);
    const added = v.addAtom('N', { bondTo: 10 });
    v.select(added.atom);
    return { moved, added };
  });
  assert.equal(edits.added.atom, 327);
  await until(b.page, () => window.viewer.stats().atoms === 328 && window.viewer.native.highlight() === 327);
  const state = (page) => page.evaluate(() => ({
    moved: window.viewer.atom(10), added: window.viewer.atom(327), bonds: window.viewer.stats().bonds }));
  const [sa, sb] = [await state(a.page), await state(b.page)];
  assert.deepEqual(sb, sa);
  assert.equal(sb.added.element, 'N');
  assert.equal(sb.moved.x, edits.moved.x);

  // A drag in B, then a newcomer: it gets the molecule, both edits of A and B's drag, in order.
  await b.page.evaluate(() => window.viewer.moveAtom(327, 1, 2, 3));
  await until(a.page, () => window.viewer.atom(327).x === 1);
  const c = await joinPage('edits');
  await until(c.page, () => window.viewer.stats().atoms === 328 && window.viewer.atom(327).z === 3);
  assert.deepEqual(await state(c.page), await state(a.page));
  await nextFrame(a.page); await nextFrame(c.page);
  const grid = [];
  for (let y = 100; y <= 600; y += 50) for (let x = 100; x <= 600; x += 50) grid.push({ x, y });
  assert.deepEqual(await pixels(c.page, grid), await pixels(a.page, grid));
  for (const p of [a, b, c]) assert.deepEqual(p.errors, []);
});

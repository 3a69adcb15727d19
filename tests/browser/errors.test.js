// A bad file: the page shows an error naming the line and what was wrong, and keeps the
// molecule shown before (same file, same pixels).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { startServer, launchBrowser, dataDir, readCanvasPixels } from './harness.js';
import { openViewer, dropFile } from './lib/page.js';

let server, browser, page, errors, dir;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  ({ page, errors } = await openViewer(browser.context, `${server.url}/`));
  dir = mkdtempSync(path.join(tmpdir(), 'sx3d-bad-'));
});
after(async () => { await browser?.close(); await server?.stop(); rmSync(dir, { recursive: true, force: true }); });

const grid = () => Array.from({ length: 64 }, (_, i) => [40 + (i % 8) * 70, 40 + Math.floor(i / 8) * 60]);

async function expectUnchanged(before, pixelsBefore) {
  const after = await page.evaluate(() => window.viewer.stats());
  assert.equal(after.file, before.file);
  assert.equal(after.atoms, before.atoms);
  const pixelsAfter = await readCanvasPixels(page, '#view', grid());
  assert.deepEqual(pixelsAfter, pixelsBefore);
}

test('a PDB file with a bad coordinate: error with line and column, molecule kept', async () => {
  const lines = readFileSync(path.join(dataDir, 'pdb/1CRN.pdb'), 'utf8').split('\n');
  // Corrupt x of the 50th ATOM record (columns 31-38).
  const atomLines = lines.map((l, i) => (l.startsWith('ATOM') ? i : -1)).filter((i) => i >= 0);
  const bad = atomLines[49];
  lines[bad] = lines[bad].slice(0, 30) + '  1x.047' + lines[bad].slice(38);
  const file = path.join(dir, 'broken.pdb');
  writeFileSync(file, lines.join('\n'));
  const before = await page.evaluate(() => window.viewer.stats());
  const pixelsBefore = await readCanvasPixels(page, '#view', grid());
  const result = await dropFile(page, file);
  assert.equal(result.event, 'error');
  assert.equal(result.line, bad + 1);
  assert.equal(result.column, 31);
  const shown = await page.locator('#error').textContent();
  assert.ok(await page.locator('#error').isVisible());
  assert.match(shown, new RegExp(`broken\\.pdb:${bad + 1}:31`));
  assert.match(shown, /1x\.047/);
  await expectUnchanged(before, pixelsBefore);
  assert.deepEqual(errors, []);
});

test('an X3D file with a bad field value: error with line, molecule kept', async () => {
  const file = path.join(dir, 'broken.x3d');
  writeFileSync(file, "<?xml version='1.0'?>\n<X3D version='3.3'>\n<Scene>\n" +
    "<Shape><Box size='1 x 2'/></Shape>\n</Scene>\n</X3D>\n");
  const before = await page.evaluate(() => window.viewer.stats());
  const pixelsBefore = await readCanvasPixels(page, '#view', grid());
  const result = await dropFile(page, file);
  assert.equal(result.event, 'error');
  assert.equal(result.line, 4);
  assert.match(await page.locator('#error').textContent(), /broken\.x3d:4:\d+: .*size/);
  await expectUnchanged(before, pixelsBefore);
});

test('a file that is not a molecule is refused by name, molecule kept', async () => {
  const file = path.join(dir, 'notes.txt');
  writeFileSync(file, 'hello');
  const before = await page.evaluate(() => window.viewer.stats());
  await page.evaluate(async (text) => {
    const t = new DataTransfer();
    t.items.add(new File([text], 'notes.txt'));
    document.body.dispatchEvent(new DragEvent('drop', { bubbles: true, cancelable: true, dataTransfer: t }));
  }, 'hello');
  await page.waitForFunction(() => !document.getElementById('error').hidden);
  assert.match(await page.locator('#error').textContent(), /notes\.txt.*not a molecule/);
  assert.equal((await page.evaluate(() => window.viewer.stats())).file, before.file);
});

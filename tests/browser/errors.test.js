// A bad file: the page shows one error naming the line and what was wrong (escaped when the
// file is not text, "truncated" for a gzip that ends early), the status line and progress end
// naming the file that failed, and the molecule shown before stays (same file, same pixels).
// The "Picked atom" panel shows the file's values and clears on empty space and a new molecule.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { startServer, launchBrowser, dataDir, readCanvasPixels } from './harness.js';
import { openViewer, dropFile, clickAndPick } from './lib/page.js';

let server, browser, page, errors, dir;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  ({ page, errors } = await openViewer(browser.context, `${server.url}/`));
  dir = mkdtempSync(path.join(tmpdir(), 'sx3d-bad-'));
});
after(async () => { await browser?.close(); await server?.stop(); rmSync(dir, { recursive: true, force: true }); });

const grid = () => Array.from({ length: 64 }, (_, i) => [40 + (i % 8) * 70, 40 + Math.floor(i / 8) * 60]);

// After a failed load of `file`: the status says so and names what is still shown, the
// progress bar is gone, the one error box is visible and holds the message once.
async function expectEnded(file, message = null) {
  const s = await page.evaluate(() => ({
    status: document.getElementById('status').textContent,
    progressHidden: document.getElementById('progress').hidden,
    error: document.getElementById('error-text').textContent,
    boxes: document.querySelectorAll('[role=alert]:not([hidden])').length,
  }));
  const name = file.replace(/[.]/g, '\\.');
  assert.match(s.status, new RegExp(`^Could not load ${name}; still showing 1crn\\.pdb\\.$`), s.status);
  assert.equal(s.progressHidden, true, 'the progress bar ends');
  assert.equal(s.boxes, 1);
  assert.match(s.error, new RegExp(`^Could not load ${name}`));
  if (message) assert.equal(s.error.split(message).length - 1, 1, `the message once: ${s.error}`);
  return s.error;
}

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
  await expectEnded('broken.pdb', result.message);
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
  await expectEnded('notes.txt');
});

test('a truncated gzip says it is truncated, a corrupt one corrupt; molecule kept', async () => {
  const whole = readFileSync(path.join(dataDir, 'pdb/1AON.pdb.gz'));
  const cut = path.join(dir, 'cut.pdb.gz');
  writeFileSync(cut, whole.subarray(0, 3000));
  const before = await page.evaluate(() => window.viewer.stats());
  const pixelsBefore = await readCanvasPixels(page, '#view', grid());
  const result = await dropFile(page, cut);
  assert.equal(result.event, 'error');
  const text = await expectEnded('cut.pdb.gz');
  assert.match(text, /the gzip data is truncated: it ends after 3000 bytes/);
  assert.doesNotMatch(text, /Failed to fetch/);
  // The same header with its deflate data overwritten: not truncated, corrupt.
  const bad = Buffer.from(whole.subarray(0, 3000));
  bad.fill(0xff, 20, 60);
  const corrupt = path.join(dir, 'corrupt.pdb.gz');
  writeFileSync(corrupt, bad);
  assert.equal((await dropFile(page, corrupt)).event, 'error');
  assert.match(await expectEnded('corrupt.pdb.gz'), /the gzip data is corrupt/);
  await expectUnchanged(before, pixelsBefore);
});

test('binary input is shown as a short escaped quote, never raw', async () => {
  // The same bytes every run (a linear congruential sequence), every value 0-255 among them.
  let x = 12345;
  const bytes = Buffer.alloc(4000, 0).map(() => { x = (x * 1103515245 + 12345) % 2 ** 31; return x >> 23; });
  for (const name of ['junk.cif', 'junk.sdf']) {
    const file = path.join(dir, name);
    writeFileSync(file, bytes);
    const result = await dropFile(page, file);
    assert.equal(result.event, 'error');
    // The core quotes what it found: control characters and bytes that are not UTF-8.
    assert.match(result.error, /[\x00-\x08\x0b-\x1f\ufffd]/, 'the case is real: the raw message holds binary');
    const text = await expectEnded(name);
    assert.doesNotMatch(text, /[\x00-\x08\x0b-\x1f\x7f-\x9f\ufffd]/, JSON.stringify(text));
    assert.match(text, /'[^']*\\(x[0-9a-f]{2}|ufffd)[^']*' \(\d+ characters, not text\)/, text);
    assert.ok(text.length < 400, `${text.length} characters`);
  }
});

test('an XML error keeps its line and column; the error is dismissed by mouse or keyboard', async () => {
  const file = path.join(dir, 'bad.cml');
  writeFileSync(file, '<?xml version="1.0"?>\n<cml>\n  <molecule id="m">\n    <atomArray>\n' +
    '      <atom id="a1" elementType="C" x3="0" y3="0" z3="0"\n    </atomArray>\n</cml>\n');
  const result = await dropFile(page, file);
  assert.equal(result.event, 'error');
  assert.equal(result.line, 5);
  assert.equal(result.column, 7);
  const text = await expectEnded('bad.cml', result.message);
  assert.match(text, /^Could not load bad\.cml:5:7: /);
  await page.click('#error-close');
  assert.equal(await page.locator('#error').isVisible(), false);
  assert.equal((await dropFile(page, file)).event, 'error');
  assert.equal(await page.locator('#error').isVisible(), true);
  await page.focus('#error-close');
  await page.keyboard.press('Enter');
  assert.equal(await page.locator('#error').isVisible(), false);
});

// serial -> [occupancy, B-factor, altloc] from the file's columns (55-60, 61-66, 17).
function pdbColumns(file) {
  const out = new Map();
  for (const l of readFileSync(file, 'latin1').split('\n')) {
    if (!/^(ATOM  |HETATM)/.test(l)) continue;
    out.set(Number(l.slice(6, 11)), { occupancy: l.slice(54, 60).trim(), b: l.slice(60, 66).trim(), altloc: l[16].trim(),
      atom: l.slice(12, 16) + l.slice(17, 27) });
  }
  return out;
}

const field = (name) => page.locator(`[data-field="${name}"]`).textContent();

async function clickAtom(index) {
  const box = await page.locator('#view').boundingBox();
  const p = await page.evaluate((i) => window.viewer.atomScreenPosition(i), index);
  await page.waitForTimeout(350);  // two clicks at one place within 300 ms are a double click
  return clickAndPick(page, box.x + p.x, box.y + p.y);
}

test('the picked atom panel: B-factor, occupancy, altloc; clears on empty space and a new molecule', { timeout: 120000 }, async () => {
  assert.equal((await dropFile(page, path.join(dataDir, 'pdb/1CRN.pdb'))).event, 'load');
  const columns = pdbColumns(path.join(dataDir, 'pdb/1CRN.pdb'));
  const hit = await clickAtom(0);
  assert.ok(hit, 'the first atom picks');
  const expected = columns.get(hit.serial);
  assert.equal(await field('serial'), String(hit.serial));
  assert.equal(await field('occupancy'), expected.occupancy);
  assert.equal(await field('bIso'), expected.b);
  assert.equal(await field('altloc'), '–');
  assert.ok(await page.locator('#info-fields').isVisible());
  assert.match(await page.locator('#summary-pick').textContent(), new RegExp(`serial ${hit.serial}, B-factor ${expected.b}`));
  // A click on empty space (the canvas's corner) clears the panel.
  const box = await page.locator('#view').boundingBox();
  await page.waitForTimeout(350);
  assert.equal(await clickAndPick(page, box.x + 3, box.y + 3), null);
  assert.equal(await page.locator('#info-fields').isVisible(), false);
  assert.ok(await page.locator('#info-empty').isVisible());
  assert.equal(await page.locator('#summary-pick').textContent(), 'No atom picked.');

  // 1ORC has atoms at two alternative locations: the panel says which one was picked.
  assert.equal((await dropFile(page, path.join(dataDir, 'pdb/1ORC.pdb'))).event, 'load');
  const orc = pdbColumns(path.join(dataDir, 'pdb/1ORC.pdb'));
  const alternatives = await page.evaluate(() => {
    const v = window.viewer, out = [];
    for (let i = 0; i < v.stats().atoms; i++) if (v.atom(i).altloc) out.push(i);
    return out;
  });
  // One location of each such atom is shown (the file has 6 atoms at A and at B).
  assert.equal(alternatives.length, new Set([...orc.values()].filter((a) => a.altloc).map((a) => a.atom)).size);
  let picked = null;
  for (const i of alternatives) {
    const a = await clickAtom(i);
    if (a && a.altloc) { picked = a; break; }
  }
  assert.ok(picked, 'one of the alternative atoms is in front where it is drawn');
  assert.equal(await field('altloc'), orc.get(picked.serial).altloc);
  assert.equal(await field('occupancy'), orc.get(picked.serial).occupancy);
  // A new molecule clears it.
  assert.equal((await dropFile(page, path.join(dataDir, 'cml/caffeine.cml'))).event, 'load');
  assert.equal(await page.locator('#info-fields').isVisible(), false);
  assert.equal(await page.locator('#summary-pick').textContent(), 'No atom picked.');
});

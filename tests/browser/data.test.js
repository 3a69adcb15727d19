// Every molecule and chemistry X3D file of tests/data, dropped on the page through a real
// drop event, renders: atom centres (projected here from the camera state with our own math)
// are not background; with the element shaders set to pure ambient, front atoms show exactly
// their class colour; a real mouse click on the front-most atom reports it; a slider changes
// the pixels. Atom counts of PDB/mmCIF files are checked against gemmi.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { readdirSync, readFileSync } from 'node:fs';
import { gunzipSync } from 'node:zlib';
import path from 'node:path';
import { startServer, launchBrowser, dataDir, repoRoot } from './harness.js';
import { openViewer, dropFile, cameraProjector, pixels, colourDistance, nextFrame, clickAndPick } from './lib/page.js';

const data = dataDir;
const list = (dir, re) => readdirSync(path.join(data, dir)).filter((f) => re.test(f)).sort()
  .map((f) => path.join(data, dir, f));
const molecules = [
  ...list('pdb', /\.(pdb|ent)(\.gz)?$/), ...list('mmcif', /\.cif(\.gz)?$/),
  ...list('cml', /\.cml$/), ...list('cml/web3d-examples', /\.xml$/), ...list('sdf', /\.(sdf|mol)(\.gz)?$/),
];
const scenes = list('x3d/chemistry', /\.x3d$/);

// gemmi (Debian's python3-gemmi): atoms of the first model, one per alternative location.
function gemmiCount(file) {
  const script = 'import gemmi,sys\nst=gemmi.read_structure(sys.argv[1])\n' +
    'st.remove_alternative_conformations()\nprint(sum(1 for c in st[0] for r in c for a in r))';
  return Number(execFileSync('/usr/bin/python3', ['-c', script, file]).toString().trim());
}

// Open Babel: atoms of the first record of an SD file.
function obabelCount(file) {
  const out = execFileSync('obabel', [file, '-l', '1', '-otxt', '--append', 'atoms'], { stdio: ['ignore', 'pipe', 'ignore'] });
  return Number(out.toString().trim().split(/\s+/).pop());
}

let server, browser, page, errors;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  ({ page, errors } = await openViewer(browser.context, `${server.url}/`));
  defaults = await page.evaluate((classes) => Object.fromEntries(classes.map((c) =>
    [c, window.viewer.getShaderParam(c, 'baseColor')])), CLASSES);
  // Every atom's pixels are checked: an atom style, not the cartoon a protein opens with
  // (cartoon.test.js checks that one residue by residue).
  await page.evaluate(() => window.viewer.setStyle('ball-and-stick'));
});
let defaults;
after(async () => { await browser?.close(); await server?.stop(); });

const CLASSES = ['Carbon', 'Nitrogen', 'Oxygen', 'Hydrogen', 'Phosphorus', 'Sulphur', 'Other'];

async function setAll(param, value) {
  await page.evaluate(({ classes, param, value }) => {
    for (const c of classes) window.viewer.setShaderParam(c, param, value);
  }, { classes: CLASSES, param, value });
}

for (const file of molecules) {
  const name = path.relative(data, file);
  test(`drop ${name}: renders, element colours, click picks, slider changes pixels`, { timeout: 120000 }, async () => {
    const loaded = await dropFile(page, file);
    assert.equal(loaded.event, 'load', `load failed: ${loaded.error}`);
    assert.ok(loaded.atoms > 0);
    if (/\.(pdb|ent|cif)(\.gz)?$/.test(file)) assert.equal(loaded.atoms, gemmiCount(file));
    if (/\.(sdf|mol)$/.test(file)) assert.equal(loaded.atoms, obabelCount(file));
    // More models (NMR ensembles) or SD records than the first one shown: the page says so.
    const raw = readFileSync(file);
    const text = (file.endsWith('.gz') ? gunzipSync(raw) : raw).toString('latin1');
    const models = /\.(sdf|mol)$/.test(file) ? (text.match(/^\$\$\$\$/gm) || []).length
      : /\.(pdb|ent)(\.gz)?$/.test(file) ? (text.match(/^MODEL /gm) || []).length : 0;
    const status = await page.locator('#status').textContent();
    if (models > 1) assert.match(status, new RegExp(`\\(model 1 of ${models} shown\\)`), status);
    else assert.doesNotMatch(status, /shown\)/, status);
    // Pure ambient (Ka 1, Kd 0, Ks 0): every drawn pixel is its atom's (or half bond's) class
    // colour, so coverage does not depend on where the light is.
    await setAll('Ka', 1); await setAll('Kd', 0); await setAll('Ks', 0);
    await nextFrame(page);
    // A sample of atoms spread over the file; their centres must be covered.
    // 200 atoms: in spacefill only the few on the surface are in front.
    const n = loaded.atoms, k = Math.min(n, 200);
    const sample = Array.from({ length: k }, (_, i) => Math.floor((i * n) / k));
    const atoms = await page.evaluate((ids) => ids.map((i) => window.viewer.atom(i)), sample);
    const project = await cameraProjector(page);
    const points = atoms.map((a) => project([a.x, a.y, a.z]));
    const [background] = await pixels(page, [{ x: 1, y: 1 }]);
    const onAtoms = await pixels(page, points);
    for (let i = 0; i < points.length; i++)
      assert.ok(colourDistance(onAtoms[i], background) > 30,
        `${name}: atom ${atoms[i].serial} at ${points[i].x.toFixed(1)},${points[i].y.toFixed(1)} is background ${onAtoms[i]}`);

    // In spacefill (no bonds in front), a front atom's centre pixel is its class's baseColor.
    // Front atoms: the CPU pick at the projected centre returns the atom itself.
    await page.evaluate(() => window.viewer.setStyle('spacefill'));
    await nextFrame(page);
    // Picked at the centre of the pixel that is read back, not at the exact projected point,
    // and at that pixel's corners: a front atom must own the whole pixel. Where another sphere's
    // silhouette grazes the pixel, the CPU's and the GPU's ray-sphere tests (both exact, in
    // different float orders) may pick different atoms (304D: O3 and C17 of the ligand).
    const front = await page.evaluate((pts) => pts.map((p) => {
      const s = window.viewer._scale();
      const x = Math.floor(p.x * s), y = Math.floor(p.y * s);
      const centre = window.viewer.native.pick(x + 0.5, y + 0.5);
      for (const [dx, dy] of [[0, 0], [1, 0], [0, 1], [1, 1]])
        if (window.viewer.native.pick(x + dx, y + dy) !== centre) return -1;
      return centre;
    }), points);
    await page.evaluate(() => window.viewer.clearPick());
    await nextFrame(page);
    const flat = await pixels(page, points);
    let checked = 0;
    for (let i = 0; i < points.length; i++) {
      if (front[i] !== sample[i]) continue;
      const base = await page.evaluate((c) => window.viewer.getShaderParam(c, 'baseColor'), atoms[i].elementClass);
      const expected = base.map((v) => Math.round(v * 255));
      assert.ok(colourDistance(flat[i], expected) <= 9,
        `${name}: ${atoms[i].element} atom ${atoms[i].serial} shows ${flat[i].slice(0, 3)}, class ${atoms[i].elementClass} is ${expected}`);
      checked++;
    }
    assert.ok(checked >= Math.min(3, points.length), `${name}: only ${checked} front atoms`);
    await setAll('Ka', 0.2); await setAll('Kd', 0.7); await setAll('Ks', 0.5);

    // A real click on the front-most sampled atom reports it in the info panel.
    const order = points.map((p, i) => i).filter((i) => front[i] === sample[i])
      .sort((a, b) => points[a].depth - points[b].depth);
    const target = order[0];
    const box = await page.locator('#view').boundingBox();
    const atom = await clickAndPick(page, box.x + points[target].x, box.y + points[target].y);
    assert.ok(atom, `${name}: click hit nothing`);
    assert.equal(atom.serial, atoms[target].serial);
    assert.equal(await page.locator('[data-field="serial"]').textContent(), String(atoms[target].serial));
    assert.equal(await page.locator('[data-field="name"]').textContent(), atoms[target].name);

    // The colour slider of that atom's class changes its pixels.
    await page.evaluate(() => window.viewer.clearPick());
    await nextFrame(page);
    const [before] = await pixels(page, [points[target]]);
    const cls = atoms[target].elementClass;
    await page.locator(`input[data-class="${cls}"][data-param="baseColor"]`).fill('#00ff00');
    await nextFrame(page);
    const [afterColour] = await pixels(page, [points[target]]);
    assert.ok(colourDistance(before, afterColour) > 40, `${name}: colour slider left ${before} as ${afterColour}`);
    assert.ok(afterColour[1] > afterColour[0] && afterColour[1] > afterColour[2], `not green: ${afterColour}`);
    // Back to the defaults for the next file.
    await page.evaluate(({ c, rgb }) => window.viewer.setShaderParam(c, 'baseColor', rgb), { c: cls, rgb: defaults[cls] });
    await page.evaluate(() => window.viewer.setStyle('ball-and-stick'));
    assert.deepEqual(errors, []);
  });
}

for (const file of scenes) {
  const name = path.relative(data, file);
  test(`drop ${name}: X3D atoms render, element colour, click, slider`, { timeout: 120000 }, async () => {
    const loaded = await dropFile(page, file);
    assert.equal(loaded.event, 'load', `load failed: ${loaded.error}`);
    assert.equal(loaded.kind, 'scene');
    // Atom positions and prototypes from the file's text (the files wrap each ProtoInstance
    // in a Transform without fields).
    const text = readFileSync(file, 'utf8');
    const atoms = [...text.matchAll(/<ProtoInstance DEF='([^']+)' name='([A-Za-z]+)'>\s*<fieldValue name='position' value='([^']+)'/g)]
      .map((m) => ({ def: m[1], proto: m[2], position: m[3].trim().split(/\s+/).map(Number) }));
    assert.ok(atoms.length > 5);
    // The file's own Viewpoint may leave some atoms off the canvas: check those on it.
    const project = await cameraProjector(page);
    const canvas = await page.locator('#view').boundingBox();
    const onCanvas = atoms.map((a) => ({ ...a, point: project(a.position) }))
      .filter(({ point: p }) => p.x >= 0 && p.y >= 0 && p.x < canvas.width && p.y < canvas.height);
    assert.ok(onCanvas.length > 5, `${name}: only ${onCanvas.length} atoms in view`);
    const points = onCanvas.map((a) => a.point);
    const [background] = await pixels(page, [{ x: 1, y: 1 }]);
    const on = await pixels(page, points);
    for (let i = 0; i < onCanvas.length; i++)
      assert.ok(colourDistance(on[i], background) > 6, `${name}: ${onCanvas[i].def} is background ${on[i]}`);
    // The front-most atom: a click reports its ProtoInstance.
    const order = points.map((p, i) => i).sort((a, b) => points[a].depth - points[b].depth);
    const target = order[0];
    const box = await page.locator('#view').boundingBox();
    const hit = await clickAndPick(page, box.x + points[target].x, box.y + points[target].y);
    assert.ok(hit, `${name}: click hit nothing`);
    assert.equal(hit.def, onCanvas[target].def);
    assert.equal(hit.prototype, onCanvas[target].proto);
    // Element colour: the slider for the atom's class paints it green (Material diffuse).
    const cls = onCanvas[target].proto === 'Sulfur' ? 'Sulphur' : onCanvas[target].proto;
    const [before] = await pixels(page, [points[target]]);
    await page.locator(`input[data-class="${cls}"][data-param="baseColor"]`).fill('#00ff00');
    await nextFrame(page);
    const [after] = await pixels(page, [points[target]]);
    assert.ok(colourDistance(before, after) > 20, `${name}: slider left ${before} as ${after}`);
    assert.ok(after[1] > after[0] && after[1] > after[2], `${name}: ${cls} not green: ${after}`);
    await page.evaluate(({ c, rgb }) => window.viewer.setShaderParam(c, 'baseColor', rgb), { c: cls, rgb: defaults[cls] });
    assert.deepEqual(errors, []);
  });
}

// What PyMOL, Jmol, VTK, ASE and MeshLab export (tests/x3d/data/exported/SOURCES.md): each
// opens as a scene and draws over a good part of the canvas (a grid of samples not the
// background), without console errors.
const exported = readdirSync(path.join(repoRoot, 'tests/x3d/data/exported'))
  .filter((f) => /\.(x3d|wrl)$/.test(f)).sort()
  .map((f) => path.join(repoRoot, 'tests/x3d/data/exported', f));
test('the exported files of molecular programs are there', () => assert.equal(exported.length, 6));
for (const file of exported) {
  test(`drop exported ${path.basename(file)}: renders`, { timeout: 120000 }, async () => {
    const loaded = await dropFile(page, file);
    assert.equal(loaded.event, 'load', `load failed: ${loaded.error}`);
    assert.equal(loaded.kind, 'scene');
    await nextFrame(page);
    const canvas = await page.locator('#view').boundingBox();
    const grid = [];
    for (let y = 0.5; y < 30; y++)
      for (let x = 0.5; x < 40; x++) grid.push({ x: (x * canvas.width) / 40, y: (y * canvas.height) / 30 });
    const [background] = await pixels(page, [{ x: 1, y: 1 }]);
    const drawn = (await pixels(page, grid)).filter((p) => colourDistance(p, background) > 6).length;
    assert.ok(drawn > grid.length * 0.03, `${path.basename(file)}: ${drawn} of ${grid.length} samples drawn`);
    assert.deepEqual(errors, []);
  });
}

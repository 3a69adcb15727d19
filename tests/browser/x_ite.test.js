// Our X3D in X_ITE (npm x_ite, a second X3D browser nobody here wrote), and X_ITE against our
// renderer on the same files: our X3D, shaders included, loads and renders in X_ITE without
// console errors and shows the atoms in their element colours, and for small molecules our
// renderer and X_ITE draw alike from the same viewpoint.
//
// Files: `shaderx3d convert` of real molecules, in the classic profile (a ProtoInstance per atom,
// each with the atom ComposedShader) and the instanced profile (InstancedShape per class). X_ITE
// compiles one program per ProtoInstance, so the classic profile stays small here (caffeine,
// ferrocene: seconds; 1CRN's 327 atoms take X_ITE 156 s); 1CRN goes in the instanced profile.
//
// Both canvases have the same CSS size (the page's, taller than wide), and both renderers use the
// file's Viewpoint, so the test projects the atoms itself from that Viewpoint (X3D: the field of
// view spans the smaller side, here the width).
// Pixels: X_ITE's from a screenshot of its canvas, ours from our canvas's drawing buffer.
//
// Checks and tolerances:
//   - X_ITE prints no console error and no exception;
//   - with the shader set to pure ambient (Ka 1, Kd 0, Ks 0, written into the file), each atom
//     centre shows a class colour of the file within COLOUR_TOLERANCE (sum of |dRGB| over 0-255
//     channels), the atom's own class for at least MIN_OWN_COLOUR of the atoms
//     (the rest lie behind others); at least MIN_AGREE of the centres show a class colour in
//     each renderer and the same colour in both (a centre may fall on the edge between two
//     atoms);
//   - instanced ball-and-stick caffeine, pure ambient: a point on each half of the single bonds,
//     near the middle and clear of atoms and other bonds, shows its own atom's class colour (the
//     bond shader's two colours) for at least MIN_BOND_HALVES of them in each renderer (1CRN's
//     bonds are 3 px wide at its view: too thin to sample);
//   - with the file's own shading, the covered pixels (differing from the renderer's own
//     background by more than FOREGROUND levels) overlap: at least MIN_OVERLAP of the covered
//     pixels of each picture are covered in the other within one pixel (edges differ by sphere
//     tessellation and rasterisation), and inside what both cover (pixels whose neighbours are
//     all covered too: edge pixels mix colours), at least MIN_CLOSE of the pixels differ by at
//     most CLOSE (sum over the channels): the same GLSL runs in both, but the normals are
//     interpolated over two different sphere tessellations, which moves the small, sharp
//     highlights (phongN 32) by a pixel or two; and the centroids of the covered pixels lie at
//     most MAX_SHIFT pixels apart (the same camera).
// Measured (Debian chromium, SwiftShader, Dec 2026): overlap 0.998-1.000, 99.6-99.9% of the
// inner pixels within CLOSE, centroids 0.1-0.4 px apart; 97-100% of the atom centres alike.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { gunzipSync } from 'node:zlib';
import path from 'node:path';
import { startServer, launchBrowser, openPage, cli, siteRoot, dataDir, repoRoot } from './harness.js';
import { openViewer, dropFile, projector, colourDistance } from './lib/page.js';

const COLOUR_TOLERANCE = 12;
const MIN_OWN_COLOUR = 0.6;
const MIN_AGREE = 0.97;
const FOREGROUND = 30;
const MIN_OVERLAP = 0.97;
const CLOSE = 48;
const MAX_SHIFT = 1;
const MIN_CLOSE = 0.98;
const MIN_BOND_HALVES = 0.9;

const data = dataDir;
const CASES = [
  { input: 'cml/caffeine.cml', profile: 'classic', style: 'ball-and-stick' },
  // bondHalves: the bond cylinders are wide enough here (about 15 px) to look at both halves.
  { input: 'cml/caffeine.cml', profile: 'instanced', style: 'ball-and-stick', bondHalves: true },
  { input: 'cml/ferrocene.cml', profile: 'classic', style: 'ball-and-stick' },
  // The classic encoding (x3d2vrml --x3dv of the X3D file) and the levels of quality (LOD).
  // Not VRML97: X_ITE reads a .wrl in the VRML97 profile, which has no ComposedShader.
  { input: 'cml/caffeine.cml', profile: 'classic', style: 'sticks', encoding: '.x3dv' },
  { input: 'cml/caffeine.cml', profile: 'classic', style: 'ball-and-stick', options: ['--loq'] },
  // Compressed (.x3dz, gzip), as a large instanced scene would be shipped.
  { input: 'pdb/1CRN.pdb', profile: 'instanced', style: 'ball-and-stick', encoding: '.x3dz' },
  // Spacefill buries about half of a protein's atoms behind their neighbours.
  { input: 'pdb/1CRN.pdb', profile: 'instanced', style: 'spacefill', minOwnColour: 0.4 },
];

const X_ITE_PAGE = `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>X_ITE</title><link rel="icon" href="data:,">
<script src="x_ite/x_ite.min.js"></script>
<style>body { margin: 0; } x3d-canvas { display: block; }</style></head>
<body><x3d-canvas id="x3d" splashScreen="false" contextMenu="false" notifications="false"
  timings="false" antialiased="false"></x3d-canvas>
<script>
  window.loadScene = async (url, width, height) => {
    const canvas = document.querySelector('#x3d');
    canvas.style.width = width + 'px';
    canvas.style.height = height + 'px';
    await customElements.whenDefined('x3d-canvas');
    const browser = X3D.getBrowser('#x3d');
    await browser.loadURL(new X3D.MFString(url));
    for (let i = 0; i < 3; i++) await browser.nextFrame();
  };
</script></body></html>`;

let server, browser, ours, ourErrors, xite, xiteErrors, site, scratch;
before(async () => {
  scratch = mkdtempSync(path.join(tmpdir(), 'sx3d-xite-'));
  site = path.join(scratch, 'site');
  cpSync(siteRoot, site, { recursive: true });
  cpSync(path.join(repoRoot, 'tests/browser/node_modules/x_ite/dist'), path.join(site, 'x_ite'),
    { recursive: true, filter: (src) => !src.endsWith('.map') && !src.endsWith('.d.ts') });
  writeFileSync(path.join(site, 'x_ite.html'), X_ITE_PAGE);
  server = await startServer({ root: site });
  browser = await launchBrowser();
  ({ page: ours, errors: ourErrors } = await openViewer(browser.context, `${server.url}/`));
  ({ page: xite, errors: xiteErrors } = await openPage(browser.context, `${server.url}/x_ite.html`));
});
after(async () => {
  await browser?.close();
  await server?.stop();
  if (scratch) rmSync(scratch, { recursive: true, force: true });
});

// The atoms of the input with their X3D class, and its bonds (pairs of atom indices), from our
// CML of it (independent of the X3D).
function moleculeOf(input) {
  const cml = path.join(scratch, path.basename(input) + '.cml');
  execFileSync(cli, ['convert', path.join(data, input), '-o', cml]);
  const classOf = { C: 'Carbon', N: 'Nitrogen', O: 'Oxygen', H: 'Hydrogen', P: 'Phosphorus', S: 'Sulphur' };
  const text = readFileSync(cml, 'utf8');
  const index = {};
  const atoms = [...text.matchAll(/<atom\b[^>]*>/g)].map(([tag], i) => {
    const attr = (name) => tag.match(new RegExp(`\\b${name}="([^"]*)"`))?.[1];
    index[attr('id')] = i;
    return { element: attr('elementType'), cls: classOf[attr('elementType')] ?? 'Other',
             position: ['x3', 'y3', 'z3'].map((a) => Number(attr(a))) };
  });
  const bonds = [...text.matchAll(/<bond\b[^>]*atomRefs2="([^"]*)"[^>]*>/g)].map(([tag, refs]) => {
    const [a, b] = refs.trim().split(/\s+/).map((id) => index[id]);
    return { a, b, single: !/order="(2|3|A|D|T)"/.test(tag) };
  });
  return { atoms, bonds };
}
const atomsOf = (input) => moleculeOf(input).atoms;

// The bond colours in the pure-ambient pictures (instanced profile: one cylinder per bond, whose
// shader colours each half in its atom's class colour, baseColorA / baseColorB). Samples a
// point on each half of single bonds near the middle, only where no atom's disc and no other
// bond reaching nearer the eye lies over it; returns [checked, alike in X_ITE, alike in ours, first odd one].
function bondHalves({ atoms, bonds }, colours, radii, project, flat, pxPerUnit) {
  const proj = atoms.map((a) => project(a.position));
  const segDistance = (p, q, r) => {
    const dx = r.x - q.x, dy = r.y - q.y, l2 = dx * dx + dy * dy;
    const t = l2 ? Math.max(0, Math.min(1, ((p.x - q.x) * dx + (p.y - q.y) * dy) / l2)) : 0;
    return Math.hypot(p.x - q.x - t * dx, p.y - q.y - t * dy);
  };
  let checked = 0, x = 0, o = 0, odd = '';
  for (const [k, bond] of bonds.entries()) {
    const A = atoms[bond.a], B = atoms[bond.b];
    if (!bond.single || !(A.cls in radii) || !(B.cls in radii)) continue;
    const d = B.position.map((v, i) => v - A.position[i]);
    const len = Math.hypot(...d);
    for (const [atom, t] of [[A, 0.5 - 0.1 / len], [B, 0.5 + 0.1 / len]]) {
      const p = project(A.position.map((v, i) => v + t * d[i]));
      const scale = pxPerUnit / p.depth;
      // Clear: no atom disc and no other bond over it, of those that reach nearer the eye.
      const clear = atoms.every((c, i) => proj[i].depth - (radii[c.cls] ?? 2) > p.depth + 0.2 ||
          Math.hypot(p.x - proj[i].x, p.y - proj[i].y) > (radii[c.cls] ?? 2) * pxPerUnit / proj[i].depth + 3) &&
        bonds.every((other, j) => j === k ||
          Math.min(proj[other.a].depth, proj[other.b].depth) - 0.2 > p.depth + 0.2 ||
          segDistance(p, proj[other.a], proj[other.b]) > 0.12 * scale + 3);
      if (!clear || p.x < 2 || p.y < 2 || p.x > flat.ours.width - 2 || p.y > flat.ours.height - 2) continue;
      checked++;
      const want = colours[atom.cls];
      const cx = at(flat.xite, p.x, p.y), co = at(flat.ours, p.x, p.y);
      if (colourDistance(cx, want) <= COLOUR_TOLERANCE) x++;
      if (colourDistance(co, want) <= COLOUR_TOLERANCE) o++;
      else odd ||= `${A.element}-${B.element} ${atom.element} half: ours ${co}, want ${want}`;
      if (colourDistance(cx, want) > COLOUR_TOLERANCE) odd ||= `${A.element}-${B.element} ${atom.element} half: X_ITE ${cx}, want ${want}`;
    }
  }
  return [checked, x, o, odd];
}

// The class colours of a scene: the baseColor of each atom class's shader (a ProtoDeclare's
// interface in the classic profile, the ComposedShader's field in the instanced one, whose
// InstancedShape DEF names the class).
function classColours(text) {
  const colours = {};
  const re = /<(?:ProtoDeclare name|InstancedShape DEF)='(Carbon|Nitrogen|Oxygen|Hydrogen|Phosphorus|Sulphur|Other)[^']*'[\s\S]*?name='baseColor' type='SFColor' value='([^']+)'/g;
  for (const [, cls, value] of text.matchAll(re))
    colours[cls] ??= value.trim().split(/\s+/).map((c) => Math.round(Number(c) * 255));
  return colours;
}

function pureAmbient(text) {
  return text.replace(/(name='Ka' type='SFFloat' value=')[^']*'/g, "$11'")
    .replace(/(name='(?:Kd|Ks)' type='SFFloat' value=')[^']*'/g, "$10'");
}

// RGBA pixels of an element's screenshot, decoded by the page itself.
// RGBA pixels of a picture, read in the page: X_ITE's canvas from a screenshot (given as PNG
// bytes), ours from the canvas's drawing buffer (its box on the page starts at a fractional y,
// which would shift a screenshot by a pixel). XITE_DUMP=dir keeps every picture there as PNG.
async function pixelsOf(page, { selector, png = null }, name) {
  const p = await page.evaluate(async ({ selector, png, dump }) => {
    const base64 = (bytes) => {
      let binary = '';
      for (let i = 0; i < bytes.length; i += 8192) binary += String.fromCharCode(...bytes.subarray(i, i + 8192));
      return btoa(binary);
    };
    const source = png
      ? await createImageBitmap(new Blob([Uint8Array.from(atob(png), (c) => c.charCodeAt(0))], { type: 'image/png' }))
      : document.querySelector(selector);
    const canvas = new OffscreenCanvas(source.width, source.height);
    const ctx = canvas.getContext('2d');
    ctx.drawImage(source, 0, 0);
    const rgba = ctx.getImageData(0, 0, source.width, source.height).data;
    const picture = dump && !png ? base64(new Uint8Array(await (await canvas.convertToBlob()).arrayBuffer())) : png;
    return { width: source.width, height: source.height, rgba: base64(rgba), png: picture };
  }, { selector, png, dump: !!process.env.XITE_DUMP });
  if (process.env.XITE_DUMP) writeFileSync(path.join(process.env.XITE_DUMP, `${name}.png`), Buffer.from(p.png, 'base64'));
  return { width: p.width, height: p.height, rgba: Buffer.from(p.rgba, 'base64') };
}

const at = (img, x, y) => {
  const i = 4 * (Math.min(img.height - 1, Math.max(0, Math.round(y))) * img.width +
                 Math.min(img.width - 1, Math.max(0, Math.round(x))));
  return [img.rgba[i], img.rgba[i + 1], img.rgba[i + 2]];
};

// Both renderers draw one file; returns their pictures.
async function drawBoth(file, width, height) {
  const name = path.basename(file);
  const loaded = await dropFile(ours, file, name);
  assert.equal(loaded.event, 'load', `our page: ${loaded.error}`);
  await xite.evaluate(({ url, width, height }) => window.loadScene(url, width, height),
    { url: `${server.url}/${path.relative(site, file)}`, width, height });
  const shot = (await xite.locator('#x3d').screenshot()).toString('base64');
  return { ours: await pixelsOf(ours, { selector: '#view' }, `${name}.ours`),
           xite: await pixelsOf(xite, { png: shot }, `${name}.x_ite`) };
}

for (const c of CASES) {
  test(`X_ITE: ${c.input} ${c.profile} ${c.style}${c.encoding ?? ''}${(c.options ?? []).join(' ')}: no errors, element colours, alike with ours`,
       { timeout: 240000 }, async (t) => {
    const base = `${path.basename(c.input)}.${c.profile}.${c.style}${(c.options ?? []).join('')}`;
    const x3dFile = path.join(site, `${base}.x3d`);
    execFileSync(cli, ['convert', path.join(data, c.input), '-o', x3dFile, '--profile', c.profile,
                       '--style', c.style, ...(c.options ?? [])]);
    const text = readFileSync(x3dFile, 'utf8');
    const ambientFile = path.join(site, `${base}.ambient.x3d`);
    writeFileSync(ambientFile, pureAmbient(text));
    // The pictures come from the file in the case's encoding (the X3D text above gives the
    // colours, the viewpoint and the pure-ambient edit).
    const encoded = (file) => {
      if (!c.encoding) return file;
      const out = file.replace(/\.x3d$/, c.encoding);
      if (c.encoding === '.x3dz') {
        execFileSync(cli, ['convert', file, '-o', out]);
        assert.equal(gunzipSync(readFileSync(out)).toString('utf8'), readFileSync(file, 'utf8'));
        return out;
      }
      execFileSync(cli, ['x3d2vrml', file, '-o', out, ...(c.encoding === '.x3dv' ? ['--x3dv'] : [])]);
      assert.match(readFileSync(out, 'utf8'), c.encoding === '.x3dv' ? /^#X3D V/ : /^#VRML V2\.0/);
      return out;
    };
    const x3d = encoded(x3dFile), ambient = encoded(ambientFile);
    const colours = classColours(text);
    const molecule = moleculeOf(c.input);
    const atoms = molecule.atoms;
    assert.ok(atoms.length > 5 && Object.keys(colours).length >= 2, `${Object.keys(colours)}`);

    const box = await ours.locator('#view').boundingBox();
    const width = Math.round(box.width), height = Math.round(box.height);
    const vp = text.match(/<Viewpoint [^>]*position='([^']+)'/)[1].trim().split(/\s+/).map(Number);
    assert.doesNotMatch(text, /<Viewpoint [^>]*(orientation|fieldOfView)=/, 'the projection below assumes the defaults');
    // X3D's fieldOfView (0.7854 by default) spans the smaller side of the canvas.
    const fov = width >= height ? Math.PI / 4 : 2 * Math.atan(Math.tan(Math.PI / 8) * height / width);
    const project = projector({ eye: vp, orientation: [0, 0, 0, 1], verticalFieldOfView: fov, width, height }, 1);
    const centres = atoms.map((a) => ({ ...a, p: project(a.position) }))
      .filter(({ p }) => p.x > 2 && p.y > 2 && p.x < width - 2 && p.y < height - 2);
    assert.ok(centres.length >= Math.min(atoms.length, 20), `only ${centres.length} atoms on the canvas`);

    // Pure ambient: atom centres show class colours, the same in both renderers.
    const flat = await drawBoth(ambient, width, height);
    assert.deepEqual(xiteErrors, [], 'X_ITE console errors');
    assert.equal(flat.xite.width, flat.ours.width);
    const palette = Object.values(colours);
    const nearest = (rgb) => Math.min(...palette.map((p) => colourDistance(p, rgb)));
    let own = 0, agree = 0, classX = 0, classO = 0;
    const odd = { x: '', o: '', pair: '' };
    for (const a of centres) {
      const x = at(flat.xite, a.p.x, a.p.y), o = at(flat.ours, a.p.x, a.p.y);
      const where = `${a.element} ${a.position}`;
      if (nearest(x) <= COLOUR_TOLERANCE) classX++; else odd.x ||= `${where}: ${x}`;
      if (nearest(o) <= COLOUR_TOLERANCE) classO++; else odd.o ||= `${where}: ${o}`;
      if (colourDistance(x, o) <= COLOUR_TOLERANCE) agree++; else odd.pair ||= `${where}: X_ITE ${x}, ours ${o}`;
      if (colourDistance(x, colours[a.cls]) <= COLOUR_TOLERANCE) own++;
    }
    const n = centres.length;
    t.diagnostic(`${base}: ${n} atom centres: class colour ${classX} X_ITE, ${classO} ours; ` +
                 `${own} own colour; ${agree} alike`);
    assert.ok(classX >= MIN_AGREE * n, `X_ITE: ${classX} of ${n} atom centres in a class colour; ${odd.x}`);
    assert.ok(classO >= MIN_AGREE * n, `ours: ${classO} of ${n} atom centres in a class colour; ${odd.o}`);
    assert.ok(agree >= MIN_AGREE * n, `${agree} of ${n} alike; ${odd.pair}`);
    assert.ok(own >= (c.minOwnColour ?? MIN_OWN_COLOUR) * centres.length, `${own} of ${centres.length} atoms in their own colour`);
    if (c.bondHalves) {
      // Each half of a bond cylinder in its atom's colour, in both renderers.
      const radii = {};
      for (const [, cls, r] of text.matchAll(/<InstancedShape DEF='(\w+)Atoms'(?![^>]*scales=)[\s\S]*?<Sphere radius='([^']+)'/g))
        radii[cls] = Number(r);
      const [checked, x, o, odd] = bondHalves(molecule, colours, radii, project, flat, height / 2 / Math.tan(fov / 2));
      t.diagnostic(`${base}: ${checked} bond halves clear of atoms: ${x} X_ITE, ${o} ours in their atom's colour`);
      assert.ok(checked >= 8, `only ${checked} bond halves to look at`);
      assert.ok(x >= MIN_BOND_HALVES * checked && o >= MIN_BOND_HALVES * checked,
                `bond halves in their atom's colour: X_ITE ${x}, ours ${o} of ${checked}; ${odd}`);
    }

    // The file's own shading: same coverage, similar colours.
    const shaded = await drawBoth(x3d, width, height);
    assert.deepEqual(xiteErrors, [], 'X_ITE console errors');
    const bgX = at(shaded.xite, 0, 0), bgO = at(shaded.ours, 0, 0);
    const mask = (img, bg) => {
      const m = new Uint8Array(width * height);
      for (let y = 0; y < height; y++)
        for (let x = 0; x < width; x++) m[y * width + x] = colourDistance(at(img, x, y), bg) > FOREGROUND ? 1 : 0;
      return m;
    };
    const mx = mask(shaded.xite, bgX), mo = mask(shaded.ours, bgO);
    // A covered pixel counts as matched when the other picture covers it or a neighbour of it
    // (edges of one-pixel-wide bonds land a pixel apart in two rasterisers).
    const near = (m, x, y) => {
      for (let dy = -1; dy <= 1; dy++)
        for (let dx = -1; dx <= 1; dx++) {
          const u = x + dx, v = y + dy;
          if (u >= 0 && v >= 0 && u < width && v < height && m[v * width + u]) return true;
        }
      return false;
    };
    const interior = (m, x, y) => {
      for (let dy = -1; dy <= 1; dy++)
        for (let dx = -1; dx <= 1; dx++) if (!m[(y + dy) * width + x + dx]) return false;
      return true;
    };
    let covered = 0, matched = 0, both = 0, close = 0;
    for (let y = 1; y < height - 1; y++) {
      for (let x = 1; x < width - 1; x++) {
        const i = y * width + x;
        if (mx[i]) { covered++; if (near(mo, x, y)) matched++; }
        if (mo[i]) { covered++; if (near(mx, x, y)) matched++; }
        if (interior(mx, x, y) && interior(mo, x, y)) {
          both++;
          if (colourDistance(at(shaded.xite, x, y), at(shaded.ours, x, y)) <= CLOSE) close++;
        }
      }
    }
    const overlap = matched / covered, alike = close / both;
    const centroid = (m) => {
      let n = 0, sx = 0, sy = 0;
      for (let i = 0; i < m.length; i++) if (m[i]) { n++; sx += i % width; sy += Math.floor(i / width); }
      return [sx / n, sy / n];
    };
    const [cxX, cyX] = centroid(mx), [cxO, cyO] = centroid(mo);
    const shift = Math.hypot(cxX - cxO, cyX - cyO);
    assert.ok(shift <= MAX_SHIFT, `the pictures' centroids lie ${shift.toFixed(2)} px apart`);
    assert.ok(covered > 0.02 * width * height, `almost nothing drawn (${covered / 2} pixels)`);
    assert.ok(overlap >= MIN_OVERLAP, `coverage overlap ${overlap.toFixed(3)} < ${MIN_OVERLAP}`);
    assert.ok(alike >= MIN_CLOSE, `${(100 * alike).toFixed(1)}% of the inner pixels within ${CLOSE} (want ${100 * MIN_CLOSE}%)`);
    t.diagnostic(`${base}: overlap ${overlap.toFixed(3)}, ${(100 * alike).toFixed(1)}% of ${both} inner pixels within ${CLOSE}, centroids ${shift.toFixed(2)} px apart`);
    assert.deepEqual(ourErrors, []);
  });
}

// Wireframe: one unlit IndexedLineSet whose segments are bond halves, each in its atom's class
// colour (a Color per segment). Both renderers draw each half in the colour the other styles
// give that class, without console errors. Lines are a pixel wide: a half counts when a pixel
// of its colour lies within 2 px of a point a quarter of the bond in from its atom, and only
// halves no other bond passes near are looked at.
test('X_ITE: caffeine.cml wireframe: no errors, each bond half in its atom\'s class colour in both',
     { timeout: 240000 }, async (t) => {
  const input = path.join(data, 'cml/caffeine.cml');
  const file = path.join(site, 'caffeine.wireframe.x3d');
  execFileSync(cli, ['convert', input, '-o', file, '--style', 'wireframe']);
  const text = readFileSync(file, 'utf8');
  assert.match(text, /<IndexedLineSet /);
  const classic = path.join(scratch, 'caffeine.classic.x3d');
  execFileSync(cli, ['convert', input, '-o', classic, '--profile', 'classic']);
  const colours = classColours(readFileSync(classic, 'utf8'));
  const { atoms, bonds } = moleculeOf('cml/caffeine.cml');

  const box = await ours.locator('#view').boundingBox();
  const width = Math.round(box.width), height = Math.round(box.height);
  const vp = text.match(/<Viewpoint [^>]*position='([^']+)'/)[1].trim().split(/\s+/).map(Number);
  const fov = width >= height ? Math.PI / 4 : 2 * Math.atan(Math.tan(Math.PI / 8) * height / width);
  const project = projector({ eye: vp, orientation: [0, 0, 0, 1], verticalFieldOfView: fov, width, height }, 1);
  const pictures = await drawBoth(file, width, height);
  assert.deepEqual(xiteErrors, [], 'X_ITE console errors');
  assert.deepEqual(ourErrors, []);

  const proj = atoms.map((a) => project(a.position));
  const segDistance = (p, q, r) => {
    const dx = r.x - q.x, dy = r.y - q.y, l2 = dx * dx + dy * dy;
    const s = l2 ? Math.max(0, Math.min(1, ((p.x - q.x) * dx + (p.y - q.y) * dy) / l2)) : 0;
    return Math.hypot(p.x - q.x - s * dx, p.y - q.y - s * dy);
  };
  const shows = (img, p, want) => {
    for (let dy = -2; dy <= 2; dy++)
      for (let dx = -2; dx <= 2; dx++)
        if (colourDistance(at(img, p.x + dx, p.y + dy), want) <= COLOUR_TOLERANCE) return true;
    return false;
  };
  let checked = 0, x = 0, o = 0, odd = '';
  for (const [k, bond] of bonds.entries()) {
    const A = atoms[bond.a], B = atoms[bond.b];
    for (const [atom, s] of [[A, 0.25], [B, 0.75]]) {
      const p = project(A.position.map((v, i) => v + s * (B.position[i] - v)));
      const clear = bonds.every((other, j) => j === k || segDistance(p, proj[other.a], proj[other.b]) > 4);
      if (!clear || p.x < 3 || p.y < 3 || p.x > width - 3 || p.y > height - 3) continue;
      checked++;
      const want = colours[atom.cls];
      if (shows(pictures.xite, p, want)) x++; else odd ||= `X_ITE: ${A.element}-${B.element}, ${atom.element} half: ${at(pictures.xite, p.x, p.y)}, want ${want}`;
      if (shows(pictures.ours, p, want)) o++; else odd ||= `ours: ${A.element}-${B.element}, ${atom.element} half: ${at(pictures.ours, p.x, p.y)}, want ${want}`;
    }
  }
  t.diagnostic(`caffeine wireframe: ${checked} clear bond halves: ${x} X_ITE, ${o} ours in their atom's colour`);
  assert.ok(checked >= 20, `only ${checked} bond halves to look at`);
  assert.ok(x >= MIN_BOND_HALVES * checked && o >= MIN_BOND_HALVES * checked,
            `bond halves in their atom's colour: X_ITE ${x}, ours ${o} of ${checked}; ${odd}`);
});

// The cartoon export (an IndexedFaceSet with per-vertex normals and colours beside the
// ligands' InstancedShapes): X_ITE draws it without errors, covering what our renderer covers
// from the file's Viewpoint, in the chains' several colours.
test('X_ITE: 4HHB cartoon: no errors, the same cartoon as ours, by chain', { timeout: 240000 }, async (t) => {
  const x3dFile = path.join(site, '4HHB.cartoon.x3d');
  execFileSync(cli, ['convert', path.join(data, 'pdb/4HHB.pdb'), '-o', x3dFile, '--profile', 'instanced',
                     '--style', 'cartoon']);
  assert.match(readFileSync(x3dFile, 'utf8'), /<Shape DEF='Cartoon'>/);
  const box = await ours.locator('#view').boundingBox();
  const width = Math.round(box.width), height = Math.round(box.height);
  const pictures = await drawBoth(x3dFile, width, height);
  assert.deepEqual(xiteErrors, [], 'X_ITE console errors');
  const covered = (img) => {
    const bg = at(img, 1, 1), out = new Set();
    for (let y = 2; y < height - 2; y += 3)
      for (let x = 2; x < width - 2; x += 3)
        if (colourDistance(at(img, x, y), bg) > FOREGROUND) out.add(`${x},${y}`);
    return out;
  };
  const x = covered(pictures.xite), o = covered(pictures.ours);
  const both = [...x].filter((k) => o.has(k)).length;
  t.diagnostic(`4HHB cartoon: ${x.size} covered samples in X_ITE, ${o.size} in ours, ${both} in both`);
  assert.ok(o.size > 500, `ours covers ${o.size} samples`);
  assert.ok(both >= 0.9 * Math.max(x.size, o.size), `${both} of ${x.size} / ${o.size} covered in both`);
  // Chains in their own colours: the covered pixels' brightest channel is not all one.
  const hues = new Set([...x].map((k) => { const [px, py] = k.split(',').map(Number); const c = at(pictures.xite, px, py); return c.indexOf(Math.max(...c)); }));
  assert.ok(hues.size >= 2, `X_ITE's cartoon hues: ${[...hues]}`);
});

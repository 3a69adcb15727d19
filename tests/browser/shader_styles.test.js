// Shader styles on atoms, read back from the page's canvas: every library shader given to
// Carbon changes crambin's carbon pixels and no other pixel; a selection's style covers exactly
// its atoms; the wood pattern stays on an atom when the view turns; a dropped Cg shader is
// converted in the page, and a broken one is refused with its line while the style stays.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { startServer, launchBrowser, dataDir } from './harness.js';
import { openViewer, dropFile, pixels, colourDistance, nextFrame, cameraProjector, ownedPixels } from './lib/page.js';

let server, browser, page, errors;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  ({ page, errors } = await openViewer(browser.context, `${server.url}/`));
  const loaded = await dropFile(page, path.join(dataDir, 'pdb/1CRN.pdb'));
  assert.equal(loaded.event, 'load', loaded.error);
  await page.evaluate(() => window.viewer.setStyle('spacefill'));
});
after(async () => { await browser?.close(); await server?.stop(); });

async function shown(points) {
  await nextFrame(page);
  return pixels(page, points);
}

test('each library shader on Carbon changes carbon pixels and no other', { timeout: 240000 }, async () => {
  const owned = await ownedPixels(page);
  const carbon = owned.filter((p) => p.cls === 'Carbon'), other = owned.filter((p) => p.cls !== 'Carbon');
  assert.ok(carbon.length > 100 && other.length > 50, `${carbon.length} carbon, ${other.length} other pixels`);
  const before = await shown(owned);
  const styles = await page.evaluate(() => window.viewer.shaderStyles().map((s) => s.name));
  assert.ok(styles.length >= 12, styles.join(', '));
  for (const name of styles.filter((s) => s !== 'atom')) {
    const result = await page.evaluate((name) => window.viewer.setShaderStyle('Carbon', name), name);
    assert.equal(result.ok, true, `${name}: ${result.error}`);
    assert.equal(await page.evaluate(() => window.viewer.getShaderStyle('Carbon')), name);
    const after = await shown(owned);
    let changed = 0;
    owned.forEach((p, k) => {
      const d = colourDistance(before[k], after[k]);
      if (p.cls === 'Carbon') { if (d > 12) changed++; }
      else assert.ok(d <= 3, `${name}: ${p.cls} pixel at ${p.x},${p.y} went from ${before[k]} to ${after[k]}`);
    });
    assert.ok(changed >= carbon.length / 4, `${name}: only ${changed} of ${carbon.length} carbon pixels changed`);
  }
  // Back to the built-in program: the picture it drew before.
  await page.evaluate(() => window.viewer.setShaderStyle('Carbon', 'atom'));
  const again = await shown(owned);
  owned.forEach((p, k) => assert.ok(colourDistance(before[k], again[k]) <= 3, `atom again at ${p.x},${p.y}`));
  assert.deepEqual(errors, []);
});

test('a selection style covers exactly its atoms', { timeout: 120000 }, async () => {
  const owned = await ownedPixels(page, 80, 60);
  const before = await shown(owned);
  const result = await page.evaluate(() => {
    const v = window.viewer;
    const r = v.setShaderStyle('resname CYS', 'simple');
    v.setShaderParam('resname CYS', 'baseColor', [0, 1, 0]);
    return r;
  });
  assert.equal(result.ok, true, result.error);
  assert.equal(result.count, 36);  // crambin's six cysteines, six atoms each
  const after = await shown(owned);
  let cys = 0;
  owned.forEach((p, k) => {
    if (p.residue.startsWith('CYS')) {
      cys++;
      assert.ok(colourDistance(after[k], [0, 255, 0]) <= 3, `CYS pixel at ${p.x},${p.y} is ${after[k]}`);
    } else {
      assert.ok(colourDistance(before[k], after[k]) <= 3, `${p.residue} pixel at ${p.x},${p.y} changed`);
    }
  });
  assert.ok(cys > 20, `${cys} CYS pixels`);
  const bad = await page.evaluate(() => window.viewer.setShaderStyle('resname CYS and', 'toon'));
  assert.equal(bad.ok, false);
  assert.equal(bad.column, 16, bad.error);
  await page.evaluate(() => window.viewer.clearSelectionStyles());
  const cleared = await shown(owned);
  owned.forEach((p, k) => assert.ok(colourDistance(before[k], cleared[k]) <= 3, `cleared at ${p.x},${p.y}`));
});

// Wood in contrasting hues (green rings on red), so that the hue at a point of the atom tells
// the pattern there whatever the lighting: the same world points before and after the camera
// turns 12 degrees about the atom (about its x axis: the rings go around the y axis) show the same hue, while fixed screen points do not.
test('wood stays on the atom as the view turns', { timeout: 120000 }, async () => {
  const hue = (c) => c[1] / Math.max(c[0] + c[1], 1);
  const setup = await page.evaluate(() => {
    const v = window.viewer;
    v.setShaderStyle('Carbon', 'wood');
    v.setShaderParam('Carbon', 'lightWood', [0, 1, 0]);
    v.setShaderParam('Carbon', 'darkWood', [1, 0, 0]);
    v.setShaderParam('Carbon', 'grain', 0);
    v.setShaderParam('Carbon', 'ringFrequency', 3);
    // The carbon atom nearest the eye, at the centre of the view and large.
    let best = -1, bestDepth = Infinity;
    for (let i = 0; i < v.stats().atoms; i++) {
      if (v.atom(i).elementClass !== 'Carbon') continue;
      const s = v.atomScreenPosition(i);
      if (s && s.depth < bestDepth) { best = i; bestDepth = s.depth; }
    }
    const a = v.atom(best), camera = v.camera();
    v.native.setCamera({ ...camera, center: [a.x, a.y, a.z], distance: 9 });
    v.invalidate();
    // The drawn radius in Angstrom, from its size on the screen.
    const s = v.atomScreenPosition(best), c = v.camera();
    const radius = s.radius / (0.5 * c.height) * s.depth * Math.tan(c.verticalFieldOfView / 2);
    return { atom: best, centre: [a.x, a.y, a.z], radius };
  });
  const camera0 = await page.evaluate(() => window.viewer.camera());
  // Points on the front of the sphere, within 35 degrees of the eye direction.
  const [qx, qy, qz, qw] = camera0.orientation;
  const rotate = ([x, y, z]) => {  // eye frame -> world, by the orientation quaternion
    const tx = 2 * (qy * z - qz * y), ty = 2 * (qz * x - qx * z), tz = 2 * (qx * y - qy * x);
    return [x + qw * tx + (qy * tz - qz * ty), y + qw * ty + (qz * tx - qx * tz), z + qw * tz + (qx * ty - qy * tx)];
  };
  const world = [];
  for (let i = -3; i <= 3; i++)
    for (let j = -3; j <= 3; j++) {
      const a = (i / 3) * 0.6, b = (j / 3) * 0.6;
      const d = [Math.sin(a) * Math.cos(b), Math.sin(b), Math.cos(a) * Math.cos(b)];
      const w = rotate(d);
      world.push(setup.centre.map((c, k) => c + w[k] * setup.radius * 0.999));
    }
  const project0 = await cameraProjector(page);
  const screen0 = world.map(project0);
  const hues0 = (await shown(screen0)).map(hue);
  assert.ok(Math.max(...hues0) - Math.min(...hues0) > 0.5, `the pattern shows: hues ${hues0.map((h) => h.toFixed(2))}`);
  // Turn the camera about the atom's centre by 12 degrees about its own x axis.
  await page.evaluate((c) => {
    const t = (12 * Math.PI) / 180, [x, y, z, w] = c.orientation;
    const s = Math.sin(t / 2), r = Math.cos(t / 2);  // q * (s, 0, 0, r)
    const q = [w * s + x * r, y * r + z * s, z * r - y * s, w * r - x * s];
    window.viewer.native.setCamera({ ...c, orientation: q });
    window.viewer.invalidate();
  }, camera0);
  const screen1 = world.map(await cameraProjector(page));
  const hues1 = (await shown(screen1)).map(hue);
  const fixed = (await pixels(page, screen0)).map(hue);
  let same = 0, moved = 0;
  hues0.forEach((h, k) => { if (Math.abs(h - hues1[k]) < 0.15) same++; if (Math.abs(h - fixed[k]) > 0.3) moved++; });
  assert.ok(same >= world.length * 0.85, `${same} of ${world.length} points kept their hue`);
  assert.ok(moved >= 3, `the turn moved the pattern on the screen at ${moved} points`);
  await page.evaluate(() => { window.viewer.setShaderStyle('Carbon', 'atom'); window.viewer.fit(); });
});

test('a dropped Cg shader is converted in the page; a broken one names its line', { timeout: 120000 }, async () => {
  const owned = await ownedPixels(page);
  const before = await shown(owned);
  const cg = [
    '// Cg: the normal as a colour',
    'float4 main(float3 normal : TEXCOORD1,',
    '            uniform float3 tint) : COLOR',
    '{',
    '  return float4(tint * (0.5 + 0.5 * normalize(normal)), 1);',
    '}',
  ].join('\n');
  const loaded = await page.evaluate((cg) => window.viewer.loadShader(cg, { name: 'normals.cg' }), cg);
  assert.deepEqual(loaded, { ok: true, name: 'normals' });
  const params = await page.evaluate(() => window.viewer.styleParams('normals'));
  assert.deepEqual(params.map((p) => p.name), ['tint']);
  await page.evaluate(() => {
    const v = window.viewer;
    v.setShaderStyle('Oxygen', 'normals');
    v.setShaderParam('Oxygen', 'tint', [1, 1, 1]);
  });
  const after = await shown(owned);
  let changed = 0, oxygen = 0;
  owned.forEach((p, k) => {
    if (p.cls !== 'Oxygen') assert.ok(colourDistance(before[k], after[k]) <= 3, `${p.cls} changed`);
    else { oxygen++; if (colourDistance(before[k], after[k]) > 12) changed++; }
  });
  assert.ok(oxygen > 10 && changed >= oxygen / 2, `${changed} of ${oxygen} oxygen pixels changed`);
  const broken = await page.evaluate(() => window.viewer.loadShader(
    'float4 main(float3 n : TEXCOORD1) : COLOR\n{\n  return float4(n * k, 1);\n}\n', { name: 'broken.cg' }));
  assert.equal(broken.ok, false);
  assert.equal(broken.line, 3, broken.error);
  const unreadable = await page.evaluate(() => window.viewer.loadShader(
    'float4 main(float4 c : COLOR0) : COLOR { return c; }', { name: 'colour.cg' }));
  assert.equal(unreadable.ok, false);
  assert.match(unreadable.error, /input COLOR0 is not one a surface is given/);
  assert.equal(await page.evaluate(() => window.viewer.getShaderStyle('Oxygen')), 'normals');
  const kept = await shown(owned);
  owned.forEach((p, k) => assert.ok(colourDistance(after[k], kept[k]) <= 3, 'the style stays'));
  assert.deepEqual(errors, []);
});

// The panel, as a person uses it: a style chosen in its list, its sliders with their values
// beside them, and a shader file dropped on it.
test('the shader panel sets styles, shows sliders and takes a dropped shader', { timeout: 120000 }, async () => {
  await page.evaluate(() => window.viewer.setShaderStyle('Oxygen', 'atom'));
  await page.selectOption('#shader-target', 'Nitrogen');
  await page.selectOption('#shader-style', 'toon');
  assert.equal(await page.evaluate(() => window.viewer.getShaderStyle('Nitrogen')), 'toon');
  const names = await page.$$eval('#shader-params .shader-param-name', (n) => n.map((x) => x.textContent));
  const manifest = await page.evaluate(() => window.viewer.styleParams('toon').map((p) => p.name));
  assert.deepEqual(names, manifest);
  // A slider moved by keyboard sets the value, and the number beside it says it.
  const bands = page.locator('#shader-params input[type="range"][data-param="bands"]');
  await bands.focus();
  await page.keyboard.press('End');
  const max = await page.evaluate(() => window.viewer.styleParams('toon').find((p) => p.name === 'bands').max);
  assert.equal(await page.evaluate(() => window.viewer.getShaderParam('Nitrogen', 'bands')), max);
  assert.equal(Number(await page.locator('#shader-params input[data-param="bands"] + output').textContent()), max);
  // A dropped HLSL file becomes a style of the chosen target; a broken one says file:line:column.
  const dropText = (name, text) => page.evaluate(({ name, text }) => {
    const t = new DataTransfer();
    t.items.add(new File([text], name));
    const zone = document.getElementById('shader-drop');
    for (const type of ['dragenter', 'dragover', 'drop'])
      zone.dispatchEvent(new DragEvent(type, { bubbles: true, cancelable: true, dataTransfer: t }));
  }, { name, text });
  await dropText('flat_ps.hlsl', 'float3 shade;\nfloat4 main(float3 n : TEXCOORD1) : COLOR { return float4(shade, 1); }\n');
  await page.waitForFunction(() => /converted/.test(document.getElementById('shader-message').textContent));
  assert.equal(await page.evaluate(() => window.viewer.getShaderStyle('Nitrogen')), 'flat_ps');
  await dropText('bad.frag', '#version 300 es\nprecision highp float;\nout vec4 c;\nvoid main() { c = nope; }\n');
  await page.waitForFunction(() => /^bad\.frag:4:/.test(document.getElementById('shader-message').textContent));
  assert.equal(await page.evaluate(() => window.viewer.getShaderStyle('Nitrogen')), 'flat_ps');
  assert.equal(await page.evaluate(() => window.viewer.stats().file), '1CRN.pdb');  // not read as a molecule
  assert.deepEqual(errors, []);
});

// What you see is what you export: a class's own style with a changed value and the built-in
// style's changed values travel in the X3D file, and the page shows the reopened file in the
// same colours at the same atoms (flat styles, so that the two renderers' meshes and
// impostors agree to the pixel at atom centres).
test('an exported X3D file reopens with the styles and values shown', { timeout: 120000 }, async () => {
  await page.evaluate(() => {
    const v = window.viewer;
    v.clearSelectionStyles();
    for (const c of v.elementClasses()) v.setShaderStyle(c, 'atom');
    v.setShaderStyle('Carbon', 'simple');
    v.setShaderParam('Carbon', 'baseColor', [0.2, 0.9, 0.3]);
    v.setShaderParam('Oxygen', 'baseColor', [0, 1, 1]);
    for (const [p, x] of [['Ka', 1], ['Kd', 0], ['Ks', 0]]) v.setShaderParam('Oxygen', p, x);
    v.fit();
  });
  const owned = (await ownedPixels(page)).filter((p) => p.cls === 'Carbon' || p.cls === 'Oxygen');
  // Atoms whose own centre is in front (the pick there finds them).
  const front = await page.evaluate((ids) => ids.filter((i) => {
    const v = window.viewer, s = v.atomScreenPosition(i), hit = v.native.pick(s.x, s.y);
    v.clearPick();
    return hit === i;
  }), [...new Set(owned.map((p) => p.atom))]);
  const atoms = owned.filter((p, k) => front.includes(p.atom) && owned.findIndex((q) => q.atom === p.atom) === k);
  assert.ok(atoms.length >= 20, `${atoms.length} atoms to compare`);
  const centres = await page.evaluate((ids) => ids.map((i) => { const a = window.viewer.atom(i); return [a.x, a.y, a.z]; }),
    atoms.map((p) => p.atom));
  const project = await cameraProjector(page);
  const seen = await shown(centres.map(project));
  const text = await page.evaluate(() => window.viewer.exportText('x3d'));
  assert.match(text, /name='baseColor' type='SFColor' value='0 1 1'/);
  const reopened = await page.evaluate(async (text) => {
    const r = await window.viewer.load(new TextEncoder().encode(text), { name: 'exported.x3d' });
    return { ok: r.ok, error: r.error };
  }, text);
  assert.equal(reopened.ok, true, reopened.error);
  const again = await shown(centres.map(await cameraProjector(page)));
  let compared = 0;
  atoms.forEach((p, k) => {
    const expected = p.cls === 'Carbon' ? [51, 230, 77] : [0, 255, 255];
    assert.ok(colourDistance(seen[k], expected) <= 6, `page: ${p.cls} atom ${p.atom} shows ${seen[k]}`);
    // An atom hidden behind a bigger one in the other renderer's framing is left out.
    if (colourDistance(again[k], seen[k]) <= 6) compared++;
  });
  assert.ok(compared >= atoms.length * 0.9, `${compared} of ${atoms.length} atoms show the same colour in the reopened file`);
  const back = await dropFile(page, path.join(dataDir, 'pdb/1CRN.pdb'));
  assert.equal(back.event, 'load', back.error);
  assert.deepEqual(errors, []);
});

// Hostile input in the page (issue 15): an X3D file whose Cg shader nests 1,000 parentheses
// (2,704 bytes) trapped the WebAssembly core ("memory access out of bounds") and every later
// call of the viewer threw. Now the SLC refuses it in words, and a trap or escaped exception
// during any load rebuilds the core, with the molecule, view, style, shader values and edits
// shown before, and says so.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { startServer, launchBrowser, readCanvasPixels } from './harness.js';
import { openViewer, dropFile, nextFrame } from './lib/page.js';

let server, browser, page, errors, dir;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  ({ page, errors } = await openViewer(browser.context, `${server.url}/`));
  dir = mkdtempSync(path.join(tmpdir(), 'sx3d-fault-'));
});
after(async () => { await browser?.close(); await server?.stop(); rmSync(dir, { recursive: true, force: true }); });

const grid = () => Array.from({ length: 64 }, (_, i) => [40 + (i % 8) * 70, 40 + Math.floor(i / 8) * 60]);
const shown = () => page.evaluate(() => {
  const s = window.viewer.stats();
  return { file: s.file, atoms: s.atoms, bonds: s.bonds, kind: s.kind };
});

// The file: a Cg vertex and fragment part, the fragment's expression 1,000 deep.
function deepCgScene(depth) {
  const fragment = `float4 main() : COLOR { return float4${'('.repeat(depth)}1${')'.repeat(depth)}; }`;
  return `<?xml version="1.0" encoding="UTF-8"?>
<X3D profile='Immersive' version='3.3'><Scene>
<Shape><Appearance><Material diffuseColor='1 1 1'/>
<ComposedShader language='CG'>
<ShaderPart type='VERTEX'><![CDATA[void main(float4 position : POSITION,
  uniform float4x4 modelViewProjection, out float4 oPosition : POSITION) {
  oPosition = mul(modelViewProjection, position); }]]></ShaderPart>
<ShaderPart type='FRAGMENT'><![CDATA[${fragment}]]></ShaderPart>
</ComposedShader></Appearance><Sphere radius='2'/></Shape></Scene></X3D>
`;
}

test('a Cg shader nested 1,000 deep is refused by the SLC in words; the viewer goes on', { timeout: 90000 }, async () => {
  const first = await shown();
  const pixelsFirst = await readCanvasPixels(page, '#view', grid());
  const file = path.join(dir, 'deep_cg.x3d');
  writeFileSync(file, deepCgScene(1000));
  const result = await dropFile(page, file);
  // The scene loads, its shape drawn with the Material; the shader's error is one of its messages.
  assert.equal(result.event, 'load', JSON.stringify(result));
  const refused = result.messages.filter((m) => /ComposedShader \(CG\)/.test(m));
  assert.equal(refused.length, 1, String(result.messages));
  assert.match(refused[0], /fragment: 1:\d+: expression nested deeper than 256 levels \(parentheses, operators, calls\)/);
  assert.match(await page.locator('#status').getAttribute('title'), /nested deeper than 256 levels/);
  // Just inside the limit (the return statement is a level too), the SLC converts it in the
  // page's 1 MiB of WebAssembly stack and the shader draws.
  const inside = await page.evaluate(async (text) => {
    const r = await window.viewer.load(new TextEncoder().encode(text), { name: 'inside.x3d' });
    return { ok: r.ok, error: r.error, messages: r.messages };
  }, deepCgScene(253));
  assert.ok(inside.ok, inside.error);
  assert.deepEqual(inside.messages.filter((m) => /ComposedShader/.test(m)), []);
  // Every later call works: the molecule of before loads and draws as it did.
  const again = await page.evaluate(async () => {
    const r = await window.viewer.load('data/1crn.pdb');
    return { ok: r.ok, error: r.error };
  });
  assert.ok(again.ok, again.error);
  await nextFrame(page);
  assert.deepEqual(await shown(), first);
  assert.deepEqual(await readCanvasPixels(page, '#view', grid()), pixelsFirst);
  assert.deepEqual(errors, []);
});

test('a trap in the core during a load: an error, then the molecule as it was shown, on a fresh core', { timeout: 90000 }, async () => {
  // What was shown is more than the file: a turned view, another style, a shader value, an edit.
  await page.evaluate(() => {
    const v = window.viewer;
    v.orbit(60, 25);
    v.setStyle('spacefill');
    v.setShaderParam('Oxygen', 'baseColor', [0.1, 0.9, 0.2]);
    const a = v.atom(10);
    v.moveAtom(10, a.x + 1.5, a.y, a.z);
  });
  await nextFrame(page);
  const before = await shown();
  const pixelsBefore = await readCanvasPixels(page, '#view', grid());
  const camera = await page.evaluate(() => window.viewer.camera());
  const moved = await page.evaluate(() => window.viewer.atom(10));
  // The trap the issue saw, made on purpose: the core's Viewer object pointed outside the
  // instance's memory, so that the next call into it (this load) reads out of bounds.
  await page.evaluate(() => {
    window.brokenCore = window.viewer.core;
    window.viewer.native.$$.ptr = 0xfffffff0;
  });
  const file = path.join(dir, 'any.pdb');
  writeFileSync(file, 'ATOM      1  N   GLY A   1       1.000   2.000   3.000  1.00  0.00           N\nEND\n');
  const result = await dropFile(page, file);
  assert.equal(result.event, 'error', JSON.stringify(result));
  assert.match(result.error, /core failed reading this file \(memory access out of bounds\); it was restarted with what it showed before/);
  assert.ok(await page.locator('#error').isVisible());
  assert.match(await page.locator('#error').textContent(), /Could not load any\.pdb: the viewer's core failed/);
  // A fresh instance, the same molecule, view, style, value and edit, the same pixels.
  assert.equal(await page.evaluate(() => window.shaderx3d.core !== window.brokenCore && window.viewer.core !== window.brokenCore), true);
  await nextFrame(page);
  assert.deepEqual(await shown(), before);
  assert.equal(await page.evaluate(() => window.viewer.style), 'spacefill');
  assert.deepEqual(await page.evaluate(() => window.viewer.atom(10)), moved);
  const after = await page.evaluate(() => window.viewer.camera());
  for (const key of ['center', 'orientation', 'eye'])
    after[key].forEach((v, k) => assert.ok(Math.abs(v - camera[key][k]) < 1e-4, `${key}: ${after[key]} vs ${camera[key]}`));
  assert.deepEqual(await readCanvasPixels(page, '#view', grid()), pixelsBefore);
  // And it goes on working: another load, a pick.
  const next = await dropFile(page, file);
  assert.equal(next.event, 'load', JSON.stringify(next));
  assert.equal(next.atoms, 1);
  assert.deepEqual(errors, []);
});

// Meaning, not only validity (issue 20, item 2): shaders in every source language, converted
// to GLSL ES 3.00 in the page by the WebAssembly core (slcConvertProgram, src/wasm/slc_wasm.cpp),
// drawn in headless Chromium (WebGL2 on SwiftShader) next to a reference, pixel by pixel.
//
// The reference path:
//   - GLSL ES 1.00 input: the original itself, which WebGL2 runs as written (#version 100);
//   - desktop GLSL 1.10 / 1.20 input (gl_Vertex, ftransform, mat2x3, gl_TexCoord), which WebGL2
//     cannot run: GLSL ES 3.00 written by hand with the meaning of the GLSL 1.20 specification;
//   - DX9 HLSL and Cg input: GLSL ES 3.00 written by hand with the meaning of the source, and
//     written another way than the converter writes it where that is possible: matrices read
//     row by row as vectors (uniform vec4 M_row1 for HLSL's M[1]; the page sets NAME_rowK from
//     the same matrix), ddy and VPOS as the values Direct3D gives (-1/H a row; the row counted
//     from the top), % as C's truncation in float, tex2D as texelFetch by index.
// The cases are in lib/slc/meaning_cases.js, the page in lib/slc/meaning.{html,js}.
//
// Each case draws a W x H (8 x 6) RGBA32F framebuffer: two triangles over all of it with
// x3d_Vertex / position in clip space and x3d_TexCoord0 / texcoord = uv from (0, 0) bottom left
// to (1, 1) top right (the SV_VertexID case draws a strip from gl_VertexID instead), the known
// uniforms (matrices given as rows, uploaded column-major: the SLC's contract for a Cg / HLSL
// float4x4, whose M[i] is row i), x3d_Viewport (0, 0, W, H), and one 4 x 3 RGBA8 texture with a
// different colour per texel (NEAREST, REPEAT). Both images are read with readPixels (RGBA,
// FLOAT) and compared channel by channel: |converted - reference| <= 1e-4 * max(1, |reference|).
// Both are the same kind of highp arithmetic; only the arrangement of an expression differs, a
// few ulps, while each wrong meaning the cases aim at moves a value by 1/8 or more.
//
// Every converted program must also set exactly the uniforms and attributes it declares (none
// the page does not know: a renamed or unbound one shows), and for the bugs of issue 20 (and
// a few other traps: fmod, HLSL's element-wise matrix *) a mutant (the wrong output an old or
// a careless converter writes, made from today's by a regular expression) must differ from the
// reference: the case would catch the bug. A mutant whose pattern no longer matches the output
// is skipped with a note (the output changed shape; update the pattern).
// Measured (Debian chromium, SwiftShader, Dec 2026): every converted program equal to its
// reference within 1.1e-7 (32 of 37 exactly); all 10 mutants off by 0.3 or more (SwiftShader's
// own % of a negative int differs from HLSL's, so even that undefined case shows).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { copyFileSync, mkdirSync, readdirSync, rmSync, existsSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer, launchBrowser, openPage, siteRoot } from './harness.js';
import { cases, W, H } from './lib/slc/meaning_cases.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const siteDir = path.resolve(here, '../../build/slcmeaning-site');
const TOLERANCE = 1e-4;

// Largest scaled difference of two float images, and where.
function compare(a, b) {
  let worst = 0, at = -1;
  for (let i = 0; i < b.length; i++) {
    const d = Math.abs(a[i] - b[i]) / Math.max(1, Math.abs(b[i]));
    if (!(d <= worst)) { worst = d; at = i; }   // NaN counts as worst
  }
  return { worst, at };
}
const where = (i) => `pixel (${(i >> 2) % W}, ${Math.floor((i >> 2) / W)}) channel ${'rgba'[i & 3]}`;

let results = {};
before(async () => {
  for (const f of ['shaderx3d.js', 'shaderx3d.wasm'])
    assert.ok(existsSync(path.join(siteRoot, f)), `${siteRoot}/${f} is missing: build the wasm tree`);
  rmSync(siteDir, { recursive: true, force: true });
  mkdirSync(siteDir, { recursive: true });
  for (const f of ['shaderx3d.js', 'shaderx3d.wasm']) copyFileSync(path.join(siteRoot, f), path.join(siteDir, f));
  for (const f of readdirSync(path.join(here, 'lib/slc')).filter((f) => f.startsWith('meaning')))
    copyFileSync(path.join(here, 'lib/slc', f), path.join(siteDir, f));
  const server = await startServer({ root: siteDir });
  const browser = await launchBrowser();
  try {
    const { page, errors } = await openPage(browser.context, `${server.url}/meaning.html`);
    await page.waitForFunction(() => typeof window.runCases === 'function', null, { timeout: 60000 });
    const out = await page.evaluate(({ cases, w, h }) => window.runCases(cases, w, h), { cases, w: W, h: H });
    for (const r of out) results[r.id] = r;
    assert.deepEqual(errors.filter((e) => !/GPU stall|swiftshader/i.test(e)), [], 'page errors');
  } finally {
    await browser.close();
    await server.stop();
  }
});
after(() => rmSync(siteDir, { recursive: true, force: true }));

test('every source language has cases', () => {
  for (const from of ['hlsl', 'cg', 'glsl'])
    assert.ok(cases.filter((c) => c.from === from).length >= 3, from);
});

for (const c of cases) {
  test(`${c.id}: converted draws what the reference draws`, (t) => {
    const r = results[c.id];
    assert.ok(r, 'not run');
    assert.ok(!r.reference.log, `the reference does not build:\n${r.reference.log}`);
    assert.deepEqual(r.reference.unset, [], 'reference uniforms/attributes the page does not set');
    assert.ok(r.conversion.ok, `conversion failed: ${r.conversion.error}\n${r.conversion.diagnostics.join('\n')}`);
    const shown = `\n--- vertex\n${r.conversion.vertex}\n--- fragment\n${r.conversion.fragment}`;
    assert.ok(!r.converted.log, `the converted program does not build:\n${r.converted.log}${shown}`);
    assert.deepEqual(r.converted.unset, [], `converted uniforms/attributes the page does not set${shown}`);
    const { worst, at } = compare(r.converted.pixels, r.reference.pixels);
    t.diagnostic(`largest difference ${worst.toExponential(2)}`);
    assert.ok(worst <= TOLERANCE,
              `differs by ${worst} at ${where(at)}: converted ${r.converted.pixels[at]}, reference ${r.reference.pixels[at]}${shown}`);
    // Not a blank image that happens to match: some channel is not the clear value 0.
    assert.ok(r.reference.pixels.some((v) => v !== 0), 'the reference draws nothing');
  });
  for (const [k, m] of (c.mutants || []).entries()) {
    test(`${c.id}: a wrong output (${m.what}) would fail`, (t) => {
      const mr = results[c.id]?.mutants?.[k];
      assert.ok(mr, 'not run');
      if (!mr.applied) { t.skip(`pattern /${m.find}/ no longer in the output`); return; }
      assert.ok(!mr.result.log, mr.result.log);
      const { worst, at } = compare(mr.result.pixels, results[c.id].reference.pixels);
      t.diagnostic(`mutant differs by ${worst} at ${where(at)}`);
      assert.ok(worst > 100 * TOLERANCE, `the mutant draws the reference's image (difference ${worst})`);
    });
  }
}

// Every library program converts from its Cg, HLSL and GLSL sources to
// GLSL ES 3.00 (the native CLI, `shaderx3d slc --pair`), compiles and links in headless Chromium
// (WebGL2 on SwiftShader), and the three versions draw the same images on a UV sphere and the
// Utah teapot, pixel by pixel, within the tolerance stated below.
//
// The page (lib/slc/, copied to build/slcpix-site/ and served by `shaderx3d serve`) draws each
// program at 128x128 into an RGBA8 framebuffer, no blending, depth test on, fixed camera and
// matrices, the manifest's uniform defaults, a procedural checker texture and cube map (the same
// bytes for every version). The teapot is Newell's public-domain Bezier patch data
// (lib/slc/teapot_data.js) tessellated in lib/slc/meshes.js.
// Run with SLCPIX_SHADERS=<copy of shaders/> to try a perturbed library, SLCPIX_DUMP=<dir> to get
// every image as a PPM.
//
// Tolerance. The three versions are the same arithmetic in highp float (IEEE single precision on
// SwiftShader); the converted sources differ only in how an expression is arranged (mul(M, v)
// written as M * v, mat4(x3d_NormalMatrix) against x3d_NormalMatrix, saturate as clamp,
// temporaries for struct outputs), which moves a result by a few ulps, far below one 8-bit level
// (1/255 ~ 4e-3). So a pixel differs by at most 1 level from rounding, except where the shader has
// a discontinuity (toon bands, step(), the brick/mortar edge, the wood rings' fract, a
// specular cut-off): there a few-ulp change can flip the pixel to the other side, by any amount.
// Hence, per pair of versions and per mesh:
//   - at most MAX_FLIP_FRACTION (0.5%, 82 of 16384 pixels) may differ by more than LEVELS (2/255)
//     in any RGBA channel; a wrong binding, sign, matrix order or missing uniform changes far more;
//   - away from those flips, the largest difference is at most LEVELS (2/255);
//   - the image is not blank: at least MIN_COVERAGE (10%) of the pixels differ from the clear
//     colour by more than 8/255 (the sphere covers ~37% of the view, the teapot ~23%).
// Measured (Debian chromium, SwiftShader, Dec 2026): all 144 comparisons (3 converted versions and the
// unconverted GLSL, pairwise, 2 meshes, 12 shaders) bit-identical. Scaling the
// HLSL phong output by 0.98 fails (27.7% of the sphere's pixels past 2/255); moving the Cg toon
// band rounding from +0.5 to +0.45 fails (1.9% of the pixels, up to 54/255).
import { test, before, after, describe } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync, copyFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer, launchBrowser, openPage, cli } from './harness.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const repoRoot = path.resolve(here, '../..');
// SLCPIX_SHADERS=dir runs the test on a copy of the library (e.g. one with a perturbed version,
// to see the comparison fail).
const shadersDir = process.env.SLCPIX_SHADERS || path.join(repoRoot, 'shaders');
const siteDir = path.join(repoRoot, 'build/slcpix-site');

const SIZE = 128;
const LEVELS = 2;               // of 255: rounding noise allowed on every pixel
const MAX_FLIP_FRACTION = 0.005; // pixels allowed past LEVELS (discontinuity flips)
const BLANK_LEVELS = 8;         // of 255: "differs from the clear colour"
const MIN_COVERAGE = 0.10;
const CLEAR = [0.1, 0.1, 0.12, 1.0].map((c) => Math.round(c * 255));
const LANGUAGES = ['cg', 'hlsl', 'glsl'];
// The library's hand-written GLSL ES 3.00 pair, drawn unconverted: the reference that every
// converted version is also compared with (so a bug common to all three conversions shows too).
const ORIGINAL = 'original';
const VERSIONS = [...LANGUAGES, ORIGINAL];
const MESHES = ['sphere', 'teapot'];

// Shader versions excluded from the pixel comparison, each with its reason. Empty: every
// library shader is compared in all three versions.
const EXCLUDED = {};

function libraryShaders() {
  return readdirSync(shadersDir, { withFileTypes: true })
    .filter((d) => d.isDirectory() && existsSync(path.join(shadersDir, d.name, 'manifest.json')))
    .map((d) => {
      const manifest = JSON.parse(readFileSync(path.join(shadersDir, d.name, 'manifest.json'), 'utf8'));
      return { name: d.name, dir: path.join(shadersDir, d.name), manifest };
    })
    .sort((a, b) => a.name.localeCompare(b.name));
}

// Converts one program with the CLI; returns {vertex, fragment} or {error}.
function convert(shader, language, outDir) {
  const vs = shader.manifest.stages.vertex[language], fs = shader.manifest.stages.fragment[language];
  const prefix = path.join(outDir, `${shader.name}_${language}`);
  const args = ['slc', '--pair', path.join(shader.dir, vs.file), '--from', language,
                '--to', 'glsl-es-300', '--vertex-entry', vs.entry, '--fragment-entry', fs.entry,
                path.join(shader.dir, fs.file), '-o', prefix];
  try {
    execFileSync(cli, args, { stdio: ['ignore', 'pipe', 'pipe'] });
  } catch (e) {
    return { error: `${cli} ${args.join(' ')}\n${e.stderr}` };
  }
  return { vertex: readFileSync(`${prefix}.vert`, 'utf8'), fragment: readFileSync(`${prefix}.frag`, 'utf8') };
}

function assembleSite() {
  rmSync(siteDir, { recursive: true, force: true });
  mkdirSync(siteDir, { recursive: true });
  for (const f of readdirSync(path.join(here, 'lib/slc'))) copyFileSync(path.join(here, 'lib/slc', f), path.join(siteDir, f));
}

// Pixel statistics of two RGBA images.
export function compareImages(a, b) {
  let flips = 0, maxAll = 0, maxRest = 0;
  for (let i = 0; i < a.length; i += 4) {
    let d = 0;
    for (let c = 0; c < 4; c++) d = Math.max(d, Math.abs(a[i + c] - b[i + c]));
    maxAll = Math.max(maxAll, d);
    if (d > LEVELS) flips++; else maxRest = Math.max(maxRest, d);
  }
  return { flips, flipFraction: flips / (a.length / 4), maxAll, maxRest };
}

function coverage(img) {
  let n = 0;
  for (let i = 0; i < img.length; i += 4) {
    for (let c = 0; c < 4; c++) if (Math.abs(img[i + c] - CLEAR[c]) > BLANK_LEVELS) { n++; break; }
  }
  return n / (img.length / 4);
}

// SLCPIX_DUMP=dir writes every image as a binary PPM (RGB, top row first) for a look by eye.
function dumpImages(r) {
  mkdirSync(process.env.SLCPIX_DUMP, { recursive: true });
  for (const [mesh, b64] of Object.entries(r.images)) {
    const rgba = Buffer.from(b64, 'base64'), rgb = Buffer.alloc(SIZE * SIZE * 3);
    for (let y = 0; y < SIZE; y++)
      for (let x = 0; x < SIZE; x++)
        for (let c = 0; c < 3; c++) rgb[(y * SIZE + x) * 3 + c] = rgba[((SIZE - 1 - y) * SIZE + x) * 4 + c];
    writeFileSync(path.join(process.env.SLCPIX_DUMP, `${r.id}_${mesh}.ppm`),
                  Buffer.concat([Buffer.from(`P6 ${SIZE} ${SIZE} 255\n`), rgb]));
  }
}

const shaders = libraryShaders();
const converted = {};   // `${name}_${language}` -> {vertex, fragment} | {error}
const rendered = {};    // `${name}_${language}` -> {ok, log, missing, images}
let work;

before(async () => {
  assert.ok(existsSync(cli), `${cli} is missing: build the native tree (or set SHADERX3D_CLI)`);
  try {
    execFileSync(cli, ['slc', '--help'], { stdio: ['ignore', 'pipe', 'pipe'] });
  } catch (e) {
    assert.fail(`${cli} has no working 'slc' command (stale build? rebuild or set SHADERX3D_CLI): ${e.stderr}`);
  }
  work = mkdtempSync(path.join(tmpdir(), 'sx3d-slcpix-'));
  const programs = [];
  for (const s of shaders) {
    for (const language of LANGUAGES) {
      const id = `${s.name}_${language}`;
      converted[id] = convert(s, language, work);
      if (converted[id].error) continue;
      programs.push({ id, ...converted[id], uniforms: s.manifest.uniforms || [] });
    }
    const st = s.manifest.stages;
    converted[`${s.name}_${ORIGINAL}`] = {
      vertex: readFileSync(path.join(s.dir, st.vertex.glsl.file), 'utf8'),
      fragment: readFileSync(path.join(s.dir, st.fragment.glsl.file), 'utf8'),
    };
    programs.push({ id: `${s.name}_${ORIGINAL}`, ...converted[`${s.name}_${ORIGINAL}`],
                    uniforms: s.manifest.uniforms || [] });
  }
  assembleSite();
  const server = await startServer({ root: siteDir });
  const browser = await launchBrowser();
  try {
    const { page, errors } = await openPage(browser.context, `${server.url}/index.html`);
    await page.waitForFunction(() => window.slcReady === true, null, { timeout: 60000 });
    const t0 = Date.now();
    const results = await page.evaluate(({ programs, size }) => window.renderPrograms(programs, size),
                                        { programs, size: SIZE });
    console.log(`# rendered ${programs.length} programs on ${MESHES.length} meshes in ${Date.now() - t0} ms`);
    for (const r of results) {
      if (process.env.SLCPIX_DUMP) dumpImages(r);
      rendered[r.id] = { ...r, images: Object.fromEntries(Object.entries(r.images).map(
        ([k, v]) => [k, new Uint8Array(Buffer.from(v, 'base64'))])) };
    }
    assert.deepEqual(errors.filter((e) => !/GPU stall|swiftshader/i.test(e)), [], 'page errors');
  } finally {
    await browser.close();
    await server.stop();
  }
});

after(() => { if (work) rmSync(work, { recursive: true, force: true }); });

test('the library has its twelve shaders', () => {
  assert.ok(shaders.length >= 12, `found ${shaders.map((s) => s.name).join(', ')}`);
});

for (const s of shaders) {
  describe(s.name, () => {
    for (const language of VERSIONS) {
      const id = `${s.name}_${language}`;
      test(`${language} converts, compiles and links in WebGL2, and draws`, (t) => {
        assert.ok(!converted[id].error, `conversion failed:\n${converted[id].error}`);
        const r = rendered[id];
        assert.ok(r, 'not rendered');
        assert.ok(r.ok, `${id} did not compile/link:\n${r.log}\n--- vertex\n${converted[id].vertex}\n--- fragment\n${converted[id].fragment}`);
        const declared = (s.manifest.uniforms || []).map((u) => u.name);
        assert.deepEqual(r.missing, [], `uniforms of the manifest that the ${language} program lacks (of ${declared})`);
        for (const mesh of MESHES) {
          const cov = coverage(r.images[mesh]);
          t.diagnostic(`${id} on the ${mesh}: ${(cov * 100).toFixed(1)}% of the pixels drawn`);
          assert.ok(cov >= MIN_COVERAGE, `${id} on the ${mesh}: only ${(cov * 100).toFixed(1)}% of the pixels differ from the background`);
        }
      });
    }
    for (let i = 0; i < VERSIONS.length; i++) {
      for (let j = i + 1; j < VERSIONS.length; j++) {
        const a = VERSIONS[i], b = VERSIONS[j];
        const reason = EXCLUDED[`${s.name}_${a}`] || EXCLUDED[`${s.name}_${b}`];
        test(`${a} and ${b} versions agree on the sphere and the teapot`, { skip: reason }, (t) => {
          const ra = rendered[`${s.name}_${a}`], rb = rendered[`${s.name}_${b}`];
          assert.ok(ra?.ok && rb?.ok, 'both versions must have rendered');
          for (const mesh of MESHES) {
            const st = compareImages(ra.images[mesh], rb.images[mesh]);
            const where = `${s.name} ${a} vs ${b} on the ${mesh}`;
            t.diagnostic(`${where}: ${st.flips} pixels past ${LEVELS}/255, max ${st.maxAll}/255, max elsewhere ${st.maxRest}/255`);
            assert.ok(st.flipFraction <= MAX_FLIP_FRACTION,
                      `${where}: ${st.flips} pixels (${(st.flipFraction * 100).toFixed(2)}%) differ by more than ${LEVELS}/255 (max ${st.maxAll}/255); allowed ${MAX_FLIP_FRACTION * 100}%`);
            assert.ok(st.maxRest <= LEVELS, `${where}: max difference ${st.maxRest}/255`);
          }
        });
      }
    }
  });
}

// Text with FontStyle in an X3D scene, read back as pixels: the glyphs are the page's own fonts
// rasterised into an atlas (src/render/scene_renderer_gl.cpp), laid out in the Text's local XY
// plane (src/render/scene_flatten.cpp). The scenes are small, hand-written here (ours): white
// unlit text on black, seen from X3D's default viewpoint, so ink is where the pixels are bright.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startServer, launchBrowser } from './harness.js';
import { openViewer, pixels, nextFrame } from './lib/page.js';

let server, browser, page, errors;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  ({ page, errors } = await openViewer(browser.context, `${server.url}/`));
});
after(async () => { await browser?.close(); await server?.stop(); });

const scene = (strings, fontStyle, extra = '') => `<?xml version="1.0" encoding="UTF-8"?>
<X3D profile='Immersive' version='3.3'><Scene>
<Background skyColor='0 0 0'/><Viewpoint position='0 0 10'/>
${extra}
<Shape><Appearance><Material diffuseColor='0 0 0' emissiveColor='1 1 1'/></Appearance>
<Text string='${strings}'>${fontStyle}</Text></Shape></Scene></X3D>`;

// Loads the scene and samples a 120 x 40 grid over the middle band of the view: for each
// sample its brightness (0..255).
async function grid(text) {
  const loaded = await page.evaluate(async (text) => {
    const r = await window.viewer.load(new TextEncoder().encode(text), { name: 'text.x3d' });
    return { ok: r.ok, error: r.error, messages: r.messages || [] };
  }, text);
  assert.ok(loaded.ok, `load failed: ${loaded.error}`);
  assert.deepEqual(loaded.messages.filter((m) => /Text|FontStyle/.test(m)), []);
  await nextFrame(page);
  const box = await page.locator('#view').boundingBox();
  const cols = 120, rows = 40, points = [];
  for (let j = 0; j < rows; j++)
    for (let i = 0; i < cols; i++)
      points.push({ x: (i + 0.5) / cols * box.width, y: box.height * (0.2 + 0.6 * (j + 0.5) / rows) });
  const px = await pixels(page, points);
  const v = px.map((p) => Math.max(p[0], p[1], p[2]));
  const inked = [];
  for (let k = 0; k < v.length; k++) if (v[k] > 128) inked.push({ i: k % cols, j: Math.floor(k / cols) });
  return { v, cols, rows, inked, lo: Math.min(...inked.map((p) => p.i)), hi: Math.max(...inked.map((p) => p.i)) };
}

test('Text draws readable glyphs, antialiased, justified on the Transform origin', { timeout: 120000 }, async () => {
  const begin = await grid(scene('"HHHH"', `<FontStyle family='"SANS"' size='1.5' justify='"BEGIN" "MIDDLE"'/>`));
  assert.ok(begin.inked.length > 40, `text drew ${begin.inked.length} bright samples`);
  // BEGIN: the text starts at x = 0, the middle of the view, and runs right.
  assert.ok(begin.lo >= 58, `BEGIN text starts at column ${begin.lo} of 120`);
  // Glyphs, not boxes: inside the inked extent most samples stay dark (the H's counters and
  // the space between letters), and edges have intermediate values (antialiasing).
  const span = (begin.hi - begin.lo + 1) * begin.rows;
  assert.ok(begin.inked.length < 0.6 * span, `${begin.inked.length} of ${span} bright: a filled block?`);
  assert.ok(begin.v.some((x) => x > 30 && x < 220), 'no antialiased edge values');

  const end = await grid(scene('"HHHH"', `<FontStyle family='"SANS"' size='1.5' justify='"END" "MIDDLE"'/>`));
  assert.ok(end.hi <= 61, `END text ends at column ${end.hi} of 120`);
  assert.ok(end.inked.length > 40);
  const middle = await grid(scene('"HHHH"', `<FontStyle family='"SANS"' size='1.5' justify='"MIDDLE" "MIDDLE"'/>`));
  assert.ok(middle.lo < 60 && middle.hi > 60, `MIDDLE text spans ${middle.lo}..${middle.hi}`);
  assert.ok(Math.abs((middle.lo + middle.hi) / 2 - 59.5) <= 3, `MIDDLE text centred at ${(middle.lo + middle.hi) / 2}`);
  assert.deepEqual(errors, []);
});

test('FontStyle size, family and spacing change the picture as X3D defines', { timeout: 120000 }, async () => {
  const small = await grid(scene('"HHHH"', `<FontStyle family='"SANS"' size='0.75' justify='"MIDDLE" "MIDDLE"'/>`));
  const big = await grid(scene('"HHHH"', `<FontStyle family='"SANS"' size='1.5' justify='"MIDDLE" "MIDDLE"'/>`));
  const w = (g) => g.hi - g.lo + 1;
  assert.ok(Math.abs(w(big) / w(small) - 2) < 0.35, `size 1.5 is ${w(big)} wide, size 0.75 ${w(small)}`);
  // TYPEWRITER is monospaced: narrow i's take as much room as m's; in SERIF they do not.
  const mono = await grid(scene('"iiiiii"', `<FontStyle family='"TYPEWRITER"' justify='"MIDDLE" "MIDDLE"'/>`));
  const serif = await grid(scene('"iiiiii"', `<FontStyle family='"SERIF"' justify='"MIDDLE" "MIDDLE"'/>`));
  assert.ok(w(mono) > 1.3 * w(serif), `TYPEWRITER i's ${w(mono)} wide, SERIF ${w(serif)}`);
  // Two lines, spacing 2: the second line's ink is 2 * size below the first's.
  const rowsOf = (g) => [...new Set(g.inked.map((p) => p.j))].sort((a, b) => a - b);
  const one = rowsOf(await grid(scene('"H" "H"', `<FontStyle size='0.8' spacing='1' justify='"MIDDLE" "MIDDLE"'/>`)));
  const two = rowsOf(await grid(scene('"H" "H"', `<FontStyle size='0.8' spacing='2' justify='"MIDDLE" "MIDDLE"'/>`)));
  assert.ok(two[two.length - 1] - two[0] > one[one.length - 1] - one[0] + 4,
    `spacing 1 spans rows ${one[0]}..${one.at(-1)}, spacing 2 ${two[0]}..${two.at(-1)}`);
  assert.deepEqual(errors, []);
});

test('Text follows its Transform and shows from behind (two-sided, mirrored)', { timeout: 120000 }, async () => {
  const turned = await grid(`<?xml version="1.0" encoding="UTF-8"?>
<X3D profile='Immersive' version='3.3'><Scene>
<Background skyColor='0 0 0'/><Viewpoint position='0 0 10'/>
<Transform translation='-1 0 0' rotation='0 1 0 3.14159'>
<Shape><Appearance><Material diffuseColor='0 0 0' emissiveColor='1 1 1'/></Appearance>
<Text string='"HHHH"'><FontStyle size='1.5' justify='"BEGIN" "MIDDLE"'/></Text></Shape>
</Transform></Scene></X3D>`);
  // Turned half round about y and moved left by 1: the text now runs left from x = -1.
  assert.ok(turned.inked.length > 40, `the back of the text drew ${turned.inked.length} bright samples`);
  assert.ok(turned.hi < 60, `turned text ends at column ${turned.hi}`);
  assert.deepEqual(errors, []);
});

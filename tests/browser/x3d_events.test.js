// X3D scenes that move and react in the page: TimeSensor-driven files turn (the clock held
// at given X3D times with viewer.setTime, so the pictures are exact moments, not timings),
// and the pointer sensors take real mouse events from playwright. Pixels are read back from
// the canvas.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { startServer, launchBrowser, dataDir } from './harness.js';
import { openViewer, cameraProjector, pixels } from './lib/page.js';

let server, browser, page, errors;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  ({ page, errors } = await openViewer(browser.context, `${server.url}/`));
});
after(async () => { await browser?.close(); await server?.stop(); });

// Loads text or a tests/data file into the page's viewer; resolves with the load result.
async function load(source, name) {
  const text = source ?? readFileSync(path.join(dataDir, name), 'utf8');
  const result = await page.evaluate(async ({ text, name }) => {
    const r = await window.viewer.load(new TextEncoder().encode(text), { name });
    return { ok: r.ok, error: r.error, messages: r.messages };
  }, { text, name: path.basename(name) });
  assert.ok(result.ok, `${name}: ${result.error}`);
  return result;
}

// Keeps the canvas's picture, drawn at X3D time `seconds` (null: as drawn now), in the page
// under `name`; pictures stay there and are compared there (they are megabytes).
async function snap(name, seconds) {
  await page.evaluate(({ name, seconds }) => {
    if (seconds !== null) window.viewer.setTime(seconds);
    const canvas = window.viewer.canvas;
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    const ctx = copy.getContext('2d');
    ctx.drawImage(canvas, 0, 0);
    window.snaps = window.snaps || {};
    window.snaps[name] = ctx.getImageData(0, 0, copy.width, copy.height).data;
  }, { name, seconds });
}

// How many pixels of two kept pictures differ by more than a rounding.
const differing = (a, b) => page.evaluate(({ a, b }) => {
  const p = window.snaps[a], q = window.snaps[b];
  let n = 0;
  for (let i = 0; i < p.length; i += 4)
    if (Math.abs(p[i] - q[i]) + Math.abs(p[i + 1] - q[i + 1]) + Math.abs(p[i + 2] - q[i + 2]) > 24) ++n;
  return n;
}, { a, b });

test('the spinning box turns with the clock, the same picture at the same time', { timeout: 60000 }, async () => {
  await load(null, 'vrml/xj3d_events_spinning_box.wrl');
  await snap('start', 1000);      // 1000 s is 100 cycles of 10 s: fraction 0, no turn
  await snap('eighth', 1001.25);  // fraction 0.125: a turn of 45 degrees
  await snap('again', 1000);
  const turned = await differing('start', 'eighth');
  assert.ok(turned > 500, `only ${turned} pixels changed at 45 degrees`);
  assert.equal(await differing('start', 'again'), 0, 'the same time must give the same picture');
  // Given back to the page's clock, the box keeps turning on its own (frames are drawn).
  await page.evaluate(() => window.viewer.setTime(null));
  await snap('free', null);
  for (let tries = 0; ; ++tries) {
    await page.waitForTimeout(500);
    await snap('later', null);
    if (await differing('free', 'later') > 100) break;
    assert.ok(tries < 40, 'the box did not turn by itself');
  }
  assert.deepEqual(errors, []);
});

test('a still scene asks for no frames', { timeout: 60000 }, async () => {
  await load(`<?xml version="1.0"?><X3D profile='Immersive' version='3.3'><Scene>
<Transform DEF='T'><Shape><Appearance><Material/></Appearance><Box/></Shape></Transform>
<TimeSensor cycleInterval='2'/></Scene></X3D>`, 'still.x3d');
  const frames = await page.evaluate(async () => {
    const n = window.viewer.stats().frames;
    for (let i = 0; i < 30; ++i) await new Promise(requestAnimationFrame);
    return window.viewer.stats().frames - n;
  });
  assert.equal(frames, 0);
});

test('the Rotor prototype turns its bar by the ROUTEs inside its body', { timeout: 60000 }, async () => {
  const r = await load(null, 'x3d/general/xj3d_Rotor.x3d');
  assert.ok(!(r.messages || []).some((m) => /ROUTE|IS /.test(m)), r.messages.join('\n'));
  await snap('a', 2000);        // rate 1 s: fraction 0
  await snap('b', 2000.125);    // 0.125: 0.785 rad
  const changed = await differing('a', 'b');
  assert.ok(changed > 300, `only ${changed} pixels changed`);
});

test('touching the box starts its fade (real mouse events)', { timeout: 60000 }, async () => {
  await load(null, 'vrml/xj3d_events_touchable.wrl');
  await page.evaluate(() => window.viewer.setTime(5000));
  const project = await cameraProjector(page);
  const box = await page.evaluate(() => {
    const r = window.viewer.canvas.getBoundingClientRect();
    return { left: r.left, top: r.top };
  });
  const centre = project([0, 0, 1]);  // the middle of the box's front face
  const [before] = await pixels(page, [centre]);
  assert.ok(before[0] > 100 && before[1] < 40, `the box is red: ${before}`);
  const camera = await page.evaluate(() => window.viewer.camera().orientation);
  await page.mouse.move(box.left + centre.x, box.top + centre.y);
  assert.equal(await page.evaluate(() => window.viewer.canvas.style.cursor), 'pointer');
  await page.mouse.down();
  await page.mouse.move(box.left + centre.x + 8, box.top + centre.y);  // a sensor's press does not turn the view
  await page.mouse.up();  // touchTime 5000 (the clock is held): the 3 s TimeSensor starts
  assert.deepEqual(await page.evaluate(() => window.viewer.camera().orientation), camera);
  await snap('half', 5001.5);  // fraction 0.5: transparency 0.5 over the black background
  const [half] = await pixels(page, [centre]);
  assert.ok(Math.abs(half[0] - before[0] / 2) < 20, `half transparent: ${half} (was ${before})`);
  await snap('gone', 5004);  // past the cycle: transparency 1, the box is gone
  const [gone] = await pixels(page, [centre]);
  assert.ok(gone[0] < 20, `fully transparent: ${gone}`);
});

test('dragging the PlaneSensor box moves it, not the view (real mouse events)', { timeout: 60000 }, async () => {
  await load(null, 'vrml/xj3d_sensors_planesensor.wrl');
  const box = await page.evaluate(() => {
    const r = window.viewer.canvas.getBoundingClientRect();
    return { left: r.left, top: r.top, width: r.width, height: r.height };
  });
  // The box is under the middle of the fitted view.
  const x = box.left + box.width / 2, y = box.top + box.height / 2;
  const hit = await page.evaluate(({ x, y }) => {
    const r = window.viewer.canvas.getBoundingClientRect();
    return window.viewer.pick(x - r.left, y - r.top);
  }, { x, y });
  assert.ok(hit && hit.kind === 'shape', 'the box is under the middle of the view');
  const camera = await page.evaluate(() => window.viewer.camera());
  await snap('start', null);
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let k = 1; k <= 5; ++k) await page.mouse.move(x + 8 * k, y);
  await page.mouse.up();
  const after = await page.evaluate(() => window.viewer.camera());
  assert.deepEqual(after.orientation, camera.orientation);
  assert.deepEqual(after.center, camera.center);
  await page.evaluate(() => new Promise(requestAnimationFrame));
  await snap('moved', null);
  const moved = await differing('start', 'moved');
  assert.ok(moved > 200, `the box did not move: ${moved} pixels`);
  // Dragging beside the box turns the view as ever.
  await page.mouse.move(box.left + 10, box.top + 10);
  await page.mouse.down();
  await page.mouse.move(box.left + 60, box.top + 10);
  await page.mouse.up();
  const turned = await page.evaluate(() => window.viewer.camera().orientation);
  assert.notDeepEqual(turned, camera.orientation);
});

test('a scene without a Background does not keep the one before', { timeout: 60000 }, async () => {
  const scene = (background) => `<?xml version="1.0"?><X3D profile='Immersive' version='3.3'><Scene>
${background}<Shape><Appearance><Material/></Appearance><Sphere/></Shape></Scene></X3D>`;
  await load(scene("<Background skyColor='0 0 1'/>"), 'blue.x3d');
  const [blue] = await pixels(page, [{ x: 2, y: 2 }]);
  assert.ok(blue[2] > 240 && blue[0] < 10, `the sky is blue: ${blue}`);
  await load(scene(''), 'plain.x3d');
  const [plain] = await pixels(page, [{ x: 2, y: 2 }]);
  assert.deepEqual(plain.slice(0, 3), [0, 0, 0], "X3D's default background is black");
  // Picking a shape says what it is.
  const project = await cameraProjector(page);
  const at = project([0, 0, 1]);
  const hit = await page.evaluate(({ x, y }) => window.viewer.pick(x, y), at);
  assert.equal(hit.kind, 'shape');
  assert.equal(hit.type, 'Shape');
  assert.equal(hit.geometry, 'Sphere');
});

// The centre pixel, once the render loop has drawn (scripts answer from their worker).
async function waitForCentre(test, what) {
  await page.waitForFunction((test) => {
    const canvas = window.viewer.canvas;
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    const ctx = copy.getContext('2d');
    ctx.drawImage(canvas, 0, 0);
    const [r, g, b] = ctx.getImageData(canvas.width >> 1, canvas.height >> 1, 1, 1).data;
    return new Function('r', 'g', 'b', `return ${test}`)(r, g, b);
  }, test, { timeout: 20000, polling: 100 }).catch(() => { throw new Error(`the centre never became ${what}`); });
}

test("switch-dynamic's Script toggles the Switch every cycle", { timeout: 60000 }, async () => {
  // xj3d_groups_switch-dynamic.wrl: each cycleTime of a 1 s TimeSensor runs the Script's
  // cycleTime(), which flips its choice output (1, 0, 1, ...) into the Switch: the red box
  // (choice 0) and the blue one (choice 1) take turns in the middle of the view.
  await page.evaluate(() => window.viewer.setTime(7000));  // held from the load on
  await load(null, 'vrml/xj3d_groups_switch-dynamic.wrl');
  await waitForCentre('b > 100 && r < 40', 'blue (the sensor starts: choice 1)');
  await page.evaluate(() => window.viewer.setTime(7001));  // the next cycle: choice 0
  await waitForCentre('r > 100 && b < 40', 'red');
  await page.evaluate(() => window.viewer.setTime(7002.5));
  await waitForCentre('b > 100 && r < 40', 'blue again');
  assert.deepEqual(await page.evaluate(() => window.viewer.scriptMessages), []);
});

test('a Script cannot reach the network or the page, and one that never returns is stopped', { timeout: 60000 }, async () => {
  await load(`#VRML V2.0 utf8
Viewpoint { }
DEF T TimeSensor { cycleInterval 10 loop TRUE }
DEF X Transform { children Shape { appearance Appearance { material Material { diffuseColor 1 0 0 } }
  geometry Box { size 4 1 1 } } }
DEF O OrientationInterpolator { key [0 1] keyValue [0 0 1 0, 0 0 1 3.14] }
ROUTE T.fraction_changed TO O.set_fraction
ROUTE O.value_changed TO X.rotation
DEF NET Script { eventIn SFTime tick url "javascript:
  function tick(t) { fetch('http://127.0.0.1/'); }" }
DEF PAGE Script { eventIn SFTime tick url "javascript:
  function tick(t) { document.title = 'x'; }" }
DEF LOOP Script { eventIn SFTime tick url "javascript:
  function tick(t) { for (;;) {} }" }
ROUTE T.cycleTime TO NET.tick
ROUTE T.cycleTime TO PAGE.tick
ROUTE T.cycleTime TO LOOP.tick
`, 'sandbox.wrl');
  await page.evaluate(() => window.viewer.setTime(8000));
  await page.waitForFunction(() => window.viewer.scriptMessages.some((m) => /longer than/.test(m)), null, { timeout: 20000 });
  const messages = await page.evaluate(() => window.viewer.scriptMessages);
  assert.ok(messages.some((m) => /'NET'.*tick\(\).*fetch is not a function.*line 2/.test(m)), messages.join('\n'));
  assert.ok(messages.some((m) => /'PAGE'.*document is not defined/.test(m)), messages.join('\n'));
  assert.ok(messages.some((m) => /'LOOP'.*tick\(\) ran longer than 500 ms/.test(m)), messages.join('\n'));
  // The rest of the scene runs: the bar still turns with the clock.
  await snap('s1', 8001);
  await snap('s2', 8002.5);
  assert.ok(await differing('s1', 's2') > 300);
});

test("ecmascript_eventout: a click runs one Script, whose colour reaches the Material and another Script", { timeout: 60000 }, async () => {
  // xj3d_ecmascript_eventout.wrl: the TouchSensor's isActive goes to sc, which sends
  // SFColor(0, 1, 0) to the box's Material and to sc_out, which prints it.
  await load(null, 'vrml/xj3d_ecmascript_eventout.wrl');
  await page.waitForFunction(() => window.viewer.scriptMessages.some((m) => /initialize called/.test(m)), null, { timeout: 20000 });
  const project = await cameraProjector(page);
  const box = await page.evaluate(() => {
    const r = window.viewer.canvas.getBoundingClientRect();
    return { left: r.left, top: r.top };
  });
  const centre = project([0, 0, 1]);
  await waitForCentre('r > 100 && g < 40', 'red (as the file starts)');
  await page.mouse.move(box.left + centre.x, box.top + centre.y);
  await page.mouse.down();
  await waitForCentre('g > 100 && r < 40', 'green');
  await page.mouse.up();
  await page.waitForFunction(() => window.viewer.scriptMessages.some((m) => /'sc_out'.*new colour is 0 1 0/.test(m)), null, { timeout: 20000 });
});

test('a routed ComposedShader field recolours the shape at the next frame', { timeout: 60000 }, async () => {
  // A 4 s TimeSensor through a ColorInterpolator (red to blue, in HSV: the short way round
  // passes magenta) into the shader's tint, which the fragment stage writes as it is.
  await page.evaluate(() => window.viewer.setTime(9000));
  await load(`<?xml version="1.0" encoding="UTF-8"?>
<X3D profile='Immersive' version='3.3'><Scene>
<Viewpoint position='0 0 8'/>
<TimeSensor DEF='T' cycleInterval='4' loop='true'/>
<ColorInterpolator DEF='C' key='0 1' keyValue='1 0 0 0 0 1'/>
<Shape><Appearance><Material/>
<ComposedShader DEF='S' language='GLSL'>
<field name='tint' type='SFColor' accessType='inputOutput' value='1 1 1'/>
<ShaderPart type='VERTEX'><![CDATA[#version 300 es
in vec4 x3d_Vertex;
uniform mat4 x3d_ModelViewMatrix, x3d_ProjectionMatrix;
void main() { gl_Position = x3d_ProjectionMatrix * x3d_ModelViewMatrix * x3d_Vertex; }]]></ShaderPart>
<ShaderPart type='FRAGMENT'><![CDATA[#version 300 es
precision highp float;
uniform vec3 tint;
out vec4 colour;
void main() { colour = vec4(tint, 1.0); }]]></ShaderPart>
</ComposedShader></Appearance><Sphere radius='2'/></Shape>
<ROUTE fromNode='T' fromField='fraction_changed' toNode='C' toField='set_fraction'/>
<ROUTE fromNode='C' fromField='value_changed' toNode='S' toField='tint'/>
</Scene></X3D>`, 'tint.x3d');
  const centre = { x: await page.evaluate(() => window.viewer.canvas.clientWidth / 2),
                   y: await page.evaluate(() => window.viewer.canvas.clientHeight / 2) };
  await snap('unused', 9000);  // 9000 s is 2250 cycles: fraction 0, red
  const [red] = await pixels(page, [centre]);
  assert.deepEqual(red.slice(0, 3), [255, 0, 0]);
  await snap('unused', 9002);  // fraction 0.5: hue 300, magenta
  const [magenta] = await pixels(page, [centre]);
  assert.deepEqual(magenta.slice(0, 3), [255, 0, 255]);
});

test('a routed Coordinate moves the face drawn (its mesh is rebuilt on the GPU)', { timeout: 60000 }, async () => {
  // A CoordinateInterpolator moves the square's right edge from x = 1 to x = 3 over a 2 s
  // cycle; at fraction 0.5 it is at x = 2, so a point at x = 1.5 is covered then, not before.
  await page.evaluate(() => window.viewer.setTime(4000));
  await load(`#VRML V2.0 utf8
Viewpoint { position 0 0 10 }
Background { skyColor 0 0 0 }
DEF T TimeSensor { cycleInterval 2 loop TRUE }
DEF CI CoordinateInterpolator { key [0 1] keyValue [-1 -1 0, 1 -1 0, 1 1 0, -1 1 0,
                                                    -1 -1 0, 3 -1 0, 3 1 0, -1 1 0] }
Shape { appearance Appearance { material Material { emissiveColor 0 1 0 diffuseColor 0 0 0 } }
  geometry IndexedFaceSet { solid FALSE coordIndex [0 1 2 3 -1] coord DEF K Coordinate { point [-1 -1 0, 1 -1 0, 1 1 0, -1 1 0] } } }
ROUTE T.fraction_changed TO CI.set_fraction
ROUTE CI.value_changed TO K.point
`, 'moving_face.wrl');
  const project = await cameraProjector(page);
  const probe = project([1.5, 0, 0]);
  await snap('unused', 4000);  // fraction 0: the edge at x = 1
  const [before] = await pixels(page, [probe]);
  assert.ok(before[1] < 40, `not covered yet: ${before}`);
  await snap('unused', 4001);  // fraction 0.5: the edge at x = 2
  const [after] = await pixels(page, [probe]);
  assert.ok(after[1] > 200, `covered: ${after}`);
});

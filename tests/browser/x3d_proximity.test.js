// ProximitySensor against the page's camera: the sensor's isActive, through a BooleanFilter
// and two IntegerTriggers, picks a Switch's red box while the viewer is inside the sensor's
// box and its green box once the view is zoomed out past it; coming back shows red again. The scene is small and
// hand-written here (ours).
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

const scene = `<?xml version="1.0" encoding="UTF-8"?>
<X3D profile='Immersive' version='3.3'><Scene>
<Background skyColor='0 0 0.4'/><Viewpoint position='0 0 10'/>
<ProximitySensor DEF='P' size='30 30 30'/>
<BooleanFilter DEF='F'/>
<IntegerTrigger DEF='RED' integerKey='0'/><IntegerTrigger DEF='GREEN' integerKey='1'/>
<Switch DEF='S' whichChoice='1'>
<Shape><Appearance><Material diffuseColor='1 0 0' emissiveColor='0.5 0 0'/></Appearance><Box size='3 3 3'/></Shape>
<Shape><Appearance><Material diffuseColor='0 1 0' emissiveColor='0 0.5 0'/></Appearance><Box size='3 3 3'/></Shape>
</Switch>
<ROUTE fromNode='P' fromField='isActive' toNode='F' toField='set_boolean'/>
<ROUTE fromNode='F' fromField='inputTrue' toNode='RED' toField='set_boolean'/>
<ROUTE fromNode='F' fromField='inputNegate' toNode='GREEN' toField='set_boolean'/>
<ROUTE fromNode='RED' fromField='triggerValue' toNode='S' toField='whichChoice'/>
<ROUTE fromNode='GREEN' fromField='triggerValue' toNode='S' toField='whichChoice'/>
</Scene></X3D>`;

async function centre() {
  // A few frames of the page's own loop: it ticks the scene (the sensor reads the camera).
  for (let i = 0; i < 3; i++) await nextFrame(page);
  const box = await page.locator('#view').boundingBox();
  const [c] = await pixels(page, [{ x: box.width / 2, y: box.height / 2 }]);
  return c;
}

test('a ProximitySensor follows the camera: red inside, green outside', { timeout: 120000 }, async () => {
  const loaded = await page.evaluate(async (text) => {
    const r = await window.viewer.load(new TextEncoder().encode(text), { name: 'proximity.x3d' });
    return { ok: r.ok, error: r.error, messages: r.messages || [] };
  }, scene);
  assert.ok(loaded.ok, loaded.error);
  assert.deepEqual(loaded.messages.filter((m) => /Proximity/.test(m)), []);
  const inside = await centre();
  assert.ok(inside[0] > 150 && inside[1] < 60, `inside the sensor the box is ${inside.slice(0, 3)}`);
  // Zoomed out until the eye is past z = 15, the sensor's face.
  for (let i = 0; i < 20; i++) {
    const eye = await page.evaluate(() => window.viewer.camera().eye);
    if (Math.hypot(...eye) > 20) break;
    await page.evaluate(() => window.viewer.zoom(1.25));
  }
  const eye = await page.evaluate(() => window.viewer.camera().eye);
  assert.ok(Math.abs(eye[2]) > 15 || Math.hypot(...eye) > 20, `the eye did not leave: ${eye}`);
  const outside = await centre();
  assert.ok(outside[1] > 150 && outside[0] < 60, `outside the sensor the box is ${outside.slice(0, 3)}`);
  await page.evaluate(() => window.viewer.resetView());
  const back = await centre();
  assert.ok(back[0] > 150, `back inside the box is ${back.slice(0, 3)}`);
  assert.deepEqual(errors, []);
});

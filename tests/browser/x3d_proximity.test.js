// ProximitySensor against the page's camera: the sensor's isActive, through a BooleanFilter
// and two IntegerTriggers, picks a Switch's red box while the viewer is inside the sensor's
// box and its green box once the view is zoomed out past it; coming back shows red again. The scene is small and
// hand-written here (ours).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startServer, launchBrowser } from './harness.js';
import { sensorSwitchScene } from './lib/sensor_scene.js';
import { openViewer, pixels, nextFrame, cameraProjector } from './lib/page.js';

let server, browser, page, errors;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  ({ page, errors } = await openViewer(browser.context, `${server.url}/`));
});
after(async () => { await browser?.close(); await server?.stop(); });

const scene = sensorSwitchScene("<ProximitySensor DEF='P' size='30 30 30'/>", 'P');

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

// VisibilitySensor: a small sensor box at x = 7, out of the first view (which sees about
// x -4..4 at z = 0), routed as above: the box is green; panned so that both the sensor and the
// box are in view it turns red; panned back, green again.
const visibility = sensorSwitchScene(
  "<Transform translation='7 0 0'><VisibilitySensor DEF='P' size='1 1 1'/></Transform>", 'P');

async function boxColour() {
  for (let i = 0; i < 3; i++) await nextFrame(page);
  const project = await cameraProjector(page);
  const [c] = await pixels(page, [project([0, 0, 1.5])]);
  return c;
}

test('a VisibilitySensor is active while its box is in view', { timeout: 120000 }, async () => {
  const loaded = await page.evaluate(async (text) => {
    const r = await window.viewer.load(new TextEncoder().encode(text), { name: 'visibility.x3d' });
    return { ok: r.ok, error: r.error, messages: r.messages || [] };
  }, visibility);
  assert.ok(loaded.ok, loaded.error);
  assert.deepEqual(loaded.messages.filter((m) => /Visibility/.test(m)), []);
  const unseen = await boxColour();
  assert.ok(unseen[1] > 150 && unseen[0] < 60, `with the sensor out of view the box is ${unseen.slice(0, 3)}`);
  // Pan (either way the page's pan goes) until the sensor at x = 7 and the box are both in view.
  const box = await page.locator('#view').boundingBox();
  let inView = false, panned = 0;
  const tried = [];
  const step = box.width * 0.05;
  let before = (await cameraProjector(page))([7, 0, 0]).x;
  for (let i = 0; i < 30 && !inView; i++) {
    const dx = panned === 0 ? -step : Math.sign(panned) * step;
    await page.evaluate((dx) => window.viewer.pan(dx, 0), dx);
    panned += dx;
    const project = await cameraProjector(page);
    const s = project([7, 0, 0]), b = project([0, 0, 1.5]);
    tried.push([Math.round(s.x), Math.round(b.x)]);
    if (i === 0 && s.x > before) { await page.evaluate((dx) => window.viewer.pan(-2 * dx, 0), dx); panned = -panned; }
    inView = s.x > 0 && s.x < box.width && b.x > 5 && b.x < box.width;
    before = s.x;
  }
  assert.ok(inView, `could not pan the sensor into view: ${JSON.stringify(tried)} of ${box.width}`);
  const seen = await boxColour();
  assert.ok(seen[0] > 150 && seen[1] < 60, `with the sensor in view the box is ${seen.slice(0, 3)}`);
  await page.evaluate((dx) => window.viewer.pan(dx, 0), -panned);
  const away = await boxColour();
  assert.ok(away[1] > 150 && away[0] < 60, `panned back, the box is ${away.slice(0, 3)}`);
  assert.deepEqual(errors, []);
});

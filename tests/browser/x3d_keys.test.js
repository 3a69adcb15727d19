// KeySensor in the page's core: Viewer.key (the binding the page's keyboard handler calls,
// keys.js) drives the sensor, whose isActive, through a
// BooleanFilter and two IntegerTriggers, picks a Switch's red box while a key is held and its
// green box after the release. The scene is small and hand-written here (ours).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startServer, launchBrowser } from './harness.js';
import { sensorSwitchScene } from './lib/sensor_scene.js';
import { openViewer, pixels, nextFrame } from './lib/page.js';

let server, browser, page, errors;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  ({ page, errors } = await openViewer(browser.context, `${server.url}/`));
});
after(async () => { await browser?.close(); await server?.stop(); });

const scene = sensorSwitchScene("<KeySensor DEF='K'/>", 'K');

async function centre() {
  await nextFrame(page);
  const box = await page.locator('#view').boundingBox();
  const [c] = await pixels(page, [{ x: box.width / 2, y: box.height / 2 }]);
  return c;
}

test('a KeySensor sees a key held and released', { timeout: 120000 }, async () => {
  const loaded = await page.evaluate(async (text) => {
    const r = await window.viewer.load(new TextEncoder().encode(text), { name: 'keys.x3d' });
    return { ok: r.ok, error: r.error, messages: r.messages || [] };
  }, scene);
  assert.ok(loaded.ok, loaded.error);
  assert.deepEqual(loaded.messages.filter((m) => /KeySensor/.test(m)), []);
  const first = await centre();
  assert.ok(first[1] > 150 && first[0] < 60, `before any key the box is ${first.slice(0, 3)}`);
  const down = await page.evaluate(() => window.viewer.native.key('down', 'a', Date.now() / 1000));
  assert.ok(down.used && down.redraw, JSON.stringify(down));
  const held = await centre();
  assert.ok(held[0] > 150 && held[1] < 60, `with the key held the box is ${held.slice(0, 3)}`);
  await page.evaluate(() => window.viewer.native.key('up', 'a', Date.now() / 1000));
  const released = await centre();
  assert.ok(released[1] > 150 && released[0] < 60, `released, the box is ${released.slice(0, 3)}`);
  // A key X3D has no output for changes nothing.
  const caps = await page.evaluate(() => window.viewer.native.key('down', 'CapsLock', Date.now() / 1000));
  assert.equal(caps.redraw, false);
  // A real key on the focused view reaches the sensor, and the view does not take it.
  const camera = await page.evaluate(() => JSON.stringify(window.viewer.camera().orientation));
  await page.focus('#view');
  await page.keyboard.down('ArrowLeft');
  const pressed = await centre();
  assert.ok(pressed[0] > 150 && pressed[1] < 60, `with ArrowLeft held the box is ${pressed.slice(0, 3)}`);
  await page.keyboard.up('ArrowLeft');
  const let_go = await centre();
  assert.ok(let_go[1] > 150 && let_go[0] < 60, `released, the box is ${let_go.slice(0, 3)}`);
  assert.equal(await page.evaluate(() => JSON.stringify(window.viewer.camera().orientation)), camera);
  assert.deepEqual(errors, []);
});

// The page on a phone (390x844 CSS pixels, touch, device pixel ratio 2): the view is the full
// width, the panel a drawer opened by its button; one finger turns, two pinch to zoom, a tap
// picks. Touches are real: Chromium's touch emulation, fed through the DevTools protocol (the
// page sees touch and pointer events of pointerType "touch").
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { chromium } from 'playwright-core';
import { startServer, chromiumArgs } from './harness.js';
import { openViewer, nextFrame } from './lib/page.js';

const PHONE = { width: 390, height: 844 };
let server, browser, page, errors, cdp;
before(async () => {
  server = await startServer();
  browser = await chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium', headless: true, args: chromiumArgs });
  const context = await browser.newContext({ viewport: PHONE, hasTouch: true, isMobile: true, deviceScaleFactor: 2 });
  ({ page, errors } = await openViewer(context, `${server.url}/`));
  cdp = await context.newCDPSession(page);
});
after(async () => { await browser?.close(); await server?.stop(); });

// One touch gesture: `tracks` is one list of page points per finger, all of the same length;
// the fingers go down at their first points, move through the rest together and lift.
async function gesture(tracks) {
  const at = (k) => tracks.map((t, id) => ({ x: t[k].x, y: t[k].y, id }));
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(0) });
  for (let k = 1; k < tracks[0].length; k++) {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(k) });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await nextFrame(page);
}
const line = (from, to, steps) => Array.from({ length: steps + 1 },
  (_, k) => ({ x: from.x + (to.x - from.x) * k / steps, y: from.y + (to.y - from.y) * k / steps }));
const camera = () => page.evaluate(() => window.viewer.camera());
const near = (a, b, eps = 1e-4) => a.every((v, i) => Math.abs(v - b[i]) < eps);

test('phone layout: the view is full width, the panel a drawer toggled by its button', async () => {
  const view = await page.locator('#view').boundingBox();
  assert.ok(view.width >= 0.9 * PHONE.width, `view ${view.width} of ${PHONE.width} px wide`);
  assert.ok(view.height >= 0.5 * PHONE.height, `view ${view.height} of ${PHONE.height} px high`);
  // The drawing buffer is the view's size in device pixels.
  const buffer = await page.evaluate(() => {
    const c = window.viewer.canvas;
    return { size: [c.width, c.height], css: [c.clientWidth * 2, c.clientHeight * 2] };
  });
  assert.deepEqual(buffer.size, buffer.css);
  const toggle = page.locator('#panel-toggle');
  assert.ok(await toggle.isVisible());
  assert.equal(await toggle.getAttribute('aria-expanded'), 'false');
  assert.equal(await page.locator('#panel').isVisible(), false, 'the drawer starts closed');
  assert.equal(await page.locator('#move-atoms').isVisible(), false);

  await toggle.tap();
  assert.equal(await toggle.getAttribute('aria-expanded'), 'true');
  assert.ok(await page.locator('#panel').isVisible());
  const panel = await page.locator('#panel').boundingBox();
  assert.ok(panel.x >= 0 && panel.x + panel.width <= PHONE.width + 0.5, `drawer at ${panel.x}+${panel.width}`);
  // Every control in it is on the screen (the shader table once ran past its edge).
  const offscreen = await page.evaluate((w) => [...document.querySelectorAll('#panel input, #panel select, #panel button')]
    .filter((el) => el.getBoundingClientRect().right > w + 0.5).map((el) => el.id || el.title), PHONE.width);
  assert.deepEqual(offscreen, []);
  // Its controls work by touch, and the button to close it is not covered by it.
  await page.locator('#move-atoms').tap();
  assert.equal(await page.locator('#move-atoms').isChecked(), true);
  await page.locator('#move-atoms').tap();
  const button = await toggle.boundingBox();
  assert.ok(button.x + button.width <= panel.x, 'the close button is beside the drawer');
  await toggle.tap();
  assert.equal(await toggle.getAttribute('aria-expanded'), 'false');
  assert.equal(await page.locator('#panel').isVisible(), false);
  assert.deepEqual(errors, []);
});

test('one finger turns, two fingers pinch to zoom about the same centre', async () => {
  const box = await page.locator('#view').boundingBox();
  const mid = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  const c0 = await camera();
  await gesture([line(mid, { x: mid.x + 80, y: mid.y }, 8)]);
  const turned = await camera();
  assert.ok(!near(turned.orientation, c0.orientation), 'one finger turns');
  assert.ok(Math.abs(turned.distance - c0.distance) < 1e-3 && near(turned.center, c0.center), 'and does not zoom or pan');
  // Fingers 80 px apart move to 240 px apart about a still midpoint: the view is 3 times closer.
  await gesture([line({ x: mid.x - 40, y: mid.y }, { x: mid.x - 120, y: mid.y }, 8),
                 line({ x: mid.x + 40, y: mid.y }, { x: mid.x + 120, y: mid.y }, 8)]);
  const pinched = await camera();
  assert.ok(Math.abs(pinched.distance / turned.distance - 1 / 3) < 0.01, `zoom ${turned.distance / pinched.distance}`);
  assert.ok(near(pinched.orientation, turned.orientation), 'a pinch does not turn');
  const drift = Math.hypot(...pinched.center.map((v, i) => v - turned.center[i]));
  assert.ok(near(pinched.center, turned.center, 1e-3), `nor pan: the centre moved ${drift} Å`);
  assert.deepEqual(errors, []);
});

test('a tap picks the atom under the finger; a tap on empty space clears it', async () => {
  await page.evaluate(() => window.viewer.resetView());
  await nextFrame(page);
  const box = await page.locator('#view').boundingBox();
  const front = await page.evaluate(() => {
    const v = window.viewer;
    let best = null;
    for (let i = 0; i < v.stats().atoms; i++) {
      const p = v.atomScreenPosition(i);
      if (!best || p.depth < best.depth) best = { index: i, ...p };
    }
    return best;
  });
  const tapAndPick = async (x, y) => {
    await page.evaluate(() => {
      window.__nextPick = new Promise((resolve) =>
        window.viewer.addEventListener('pick', (e) => resolve(e.detail), { once: true }));
    });
    await page.touchscreen.tap(x, y);
    return page.evaluate(() => window.__nextPick);
  };
  const hit = await tapAndPick(box.x + front.x, box.y + front.y);
  assert.equal(hit?.index, front.index);
  assert.equal(await page.locator('[data-field="serial"]').textContent(), String(hit.serial));
  assert.match(await page.locator('#summary-pick').textContent(), new RegExp(`^Picked atom ${hit.name} `));
  await page.waitForTimeout(350);  // two taps at one place within 300 ms are a double tap (fit)
  assert.equal(await tapAndPick(box.x + 3, box.y + 3), null);
  assert.equal(await page.locator('#summary-pick').textContent(), 'No atom picked.');
});

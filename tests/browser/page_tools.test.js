// The page's tools: the drop hint shows until the first file of one's own and becomes the drop
// overlay while a file is dragged over; Full screen puts the view alone on the screen with its
// drawing buffer at that size and a way back; PNG at 1x is the view's own pixels, at 2x and 4x
// a picture of that many times the pixels showing the same molecule.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { startServer, launchBrowser, dataDir, readCanvasPixels } from './harness.js';
import { openViewer, dropFile, nextFrame, colourDistance } from './lib/page.js';

let server, browser, page, errors;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  ({ page, errors } = await openViewer(browser.context, `${server.url}/`));
});
after(async () => { await browser?.close(); await server?.stop(); });

const drag = (type) => page.evaluate((type) => {
  const t = new DataTransfer();
  t.items.add(new File(['x'], 'x.pdb'));
  document.body.dispatchEvent(new DragEvent(type, { bubbles: true, cancelable: true, dataTransfer: t }));
}, type);

test('the drop hint: visible until the first file, the overlay while dragging', async () => {
  const hint = page.locator('#drop-hint');
  assert.ok(await hint.isVisible(), 'shown on the default molecule');
  assert.equal(await page.locator('#drop-hint-idle').textContent(), 'Drop a molecule or X3D file here, or use Open…');
  await drag('dragenter');
  assert.equal(await hint.getAttribute('data-state'), 'drag');
  const [over, stage] = [await hint.boundingBox(), await page.locator('#stage').boundingBox()];
  assert.deepEqual(over, stage, 'the overlay covers the view');
  assert.match(await page.locator('#drop-hint-drag').textContent(), /^Drop a molecule or X3D file \(\.pdb .*\.gz/);
  await drag('dragleave');
  assert.equal(await hint.getAttribute('data-state'), 'idle');
  assert.ok(await hint.isVisible());
  assert.equal((await dropFile(page, path.join(dataDir, 'cml/caffeine.cml'))).event, 'load');
  assert.equal(await hint.isVisible(), false, 'gone after the first file');
  await drag('dragenter');
  assert.ok(await hint.isVisible(), 'the overlay still comes while dragging');
  await drag('dragleave');
  assert.equal(await hint.isVisible(), false);
  assert.equal((await dropFile(page, path.join(dataDir, 'pdb/1CRN.pdb'))).event, 'load');
});

test('Full screen: the view fills the screen, its drawing buffer follows, and it comes back', async () => {
  const before = await page.evaluate(() => [window.viewer.canvas.width, window.viewer.canvas.height]);
  await page.click('#fullscreen');
  // The button follows the fullscreenchange event, which comes after the state changes.
  await page.waitForFunction(() => document.fullscreenElement?.id === 'stage' &&
    document.getElementById('fullscreen').getAttribute('aria-pressed') === 'true');
  await nextFrame(page);
  const full = await page.evaluate(async () => {
    const c = window.viewer.canvas;
    for (let i = 0; i < 50 && c.width !== c.clientWidth; i++) await new Promise(requestAnimationFrame);
    return { buffer: [c.width, c.height], css: [c.clientWidth, c.clientHeight], screen: [innerWidth, innerHeight] };
  });
  assert.deepEqual(full.css, full.screen);
  assert.deepEqual(full.buffer, full.css);
  assert.ok(await page.locator('#exit-fullscreen').isVisible());
  await page.click('#exit-fullscreen');
  await page.waitForFunction(() => !document.fullscreenElement &&
    document.getElementById('fullscreen').getAttribute('aria-pressed') === 'false');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'fullscreen');
  const back = await page.evaluate(async () => {
    const c = window.viewer.canvas;
    for (let i = 0; i < 50 && c.width !== c.clientWidth; i++) await new Promise(requestAnimationFrame);
    return [c.width, c.height];
  });
  assert.deepEqual(back, before);
});

// Width, height and the RGBA of some pixels of a PNG, decoded by the browser.
async function decodePng(file, points) {
  const base64 = readFileSync(file).toString('base64');
  return page.evaluate(async ({ base64, points }) => {
    const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
    const image = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
    const c = new OffscreenCanvas(image.width, image.height);
    const ctx = c.getContext('2d');
    ctx.drawImage(image, 0, 0);
    return { width: image.width, height: image.height,
             pixels: points.map(([x, y]) => Array.from(ctx.getImageData(x, y, 1, 1).data)) };
  }, { base64, points });
}

async function savePng(scale) {
  await page.selectOption('#png-scale', String(scale));
  const download = page.waitForEvent('download');
  await page.click('#screenshot');
  const d = await download;
  return { name: d.suggestedFilename(), file: await d.path() };
}

test('PNG at 1x, 2x and 4x: that many times the pixels, the same molecule', { timeout: 120000 }, async () => {
  await nextFrame(page);
  const view = await page.evaluate(() => {
    const v = window.viewer, p = v.atomScreenPosition(0);
    return { width: v.canvas.width, height: v.canvas.height, scale: v.canvas.width / v.canvas.clientWidth, atom: p,
             base: v.stats().file.replace(/\.[^.]*$/, '') };
  });
  // The atom's centre (drawn) and a corner (background), in drawing-buffer pixels.
  const atom = [Math.floor(view.atom.x * view.scale), Math.floor(view.atom.y * view.scale)];
  const shown = await readCanvasPixels(page, '#view', [[view.atom.x, view.atom.y], [2, 2]]);
  assert.ok(colourDistance(shown[0], shown[1]) > 60, 'the case is real: the atom is drawn');
  for (const scale of [1, 2, 4]) {
    const { name, file } = await savePng(scale);
    assert.equal(name, scale === 1 ? `${view.base}.png` : `${view.base}@${scale}x.png`);
    const png = readFileSync(file);
    assert.equal(png.toString('latin1', 1, 4), 'PNG');
    // IHDR: width and height, big-endian, at bytes 16 and 20.
    assert.deepEqual([png.readUInt32BE(16), png.readUInt32BE(20)], [view.width * scale, view.height * scale]);
    const decoded = await decodePng(file, [[atom[0] * scale, atom[1] * scale], [2, 2]]);
    if (scale === 1) assert.deepEqual(decoded.pixels, shown, `at 1x the PNG is the view: ${decoded.pixels} against ${shown}`);
    else assert.ok(colourDistance(decoded.pixels[0], shown[0]) < 40 && colourDistance(decoded.pixels[1], shown[1]) < 10,
      `at ${scale}x: ${decoded.pixels} against ${shown}`);
  }
  // The view is back at its own size and draws as before.
  await nextFrame(page);
  assert.deepEqual(await page.evaluate(() => [window.viewer.canvas.width, window.viewer.canvas.height]), [view.width, view.height]);
  assert.deepEqual(await readCanvasPixels(page, '#view', [[view.atom.x, view.atom.y], [2, 2]]), shown);
  assert.deepEqual(errors, []);
});

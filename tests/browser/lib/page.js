// Helpers for the page's browser tests: drop a file through a real drop event, wait for the
// viewer, project world points with the camera state (an implementation independent of the
// core's), and read pixels.
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { openPage, readCanvasPixels } from '../harness.js';

export async function openViewer(context, url) {
  const opened = await openPage(context, url);
  await opened.page.waitForFunction(() => window.shaderx3d && (window.shaderx3d.ready === false ||
    (window.viewer && window.viewer.stats().frames > 0 && document.body.dataset.loaded)), null, { timeout: 90000 });
  return opened;
}

// Dispatches dragenter/dragover/drop with a DataTransfer holding the file on the drop zone,
// as a person dropping it would; resolves with the viewer's 'load' or 'error' detail.
export async function dropFile(page, file, name = path.basename(file)) {
  const base64 = readFileSync(file).toString('base64');
  return page.evaluate(async ({ base64, name }) => {
    const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
    const transfer = new DataTransfer();
    transfer.items.add(new File([bytes], name));
    const zone = document.querySelector('[data-dropzone]') || document.body;
    const done = new Promise((resolve) => {
      const onLoad = (e) => { off(); resolve({ event: 'load', ...e.detail }); };
      const onError = (e) => { off(); resolve({ event: 'error', ...e.detail }); };
      const off = () => { window.viewer.removeEventListener('load', onLoad); window.viewer.removeEventListener('error', onError); };
      window.viewer.addEventListener('load', onLoad);
      window.viewer.addEventListener('error', onError);
    });
    for (const type of ['dragenter', 'dragover', 'drop'])
      zone.dispatchEvent(new DragEvent(type, { bubbles: true, cancelable: true, dataTransfer: transfer }));
    const detail = await done;
    await new Promise(requestAnimationFrame);
    return detail;
  }, { base64, name });
}

// World point -> CSS pixel on the canvas, from viewer.camera() (eye, orientation quaternion
// [x, y, z, w], field of view across the height, drawing-buffer size).
export function projector(camera, cssScale) {
  const [qx, qy, qz, qw] = camera.orientation;
  const [ex, ey, ez] = camera.eye;
  const t = Math.tan(camera.verticalFieldOfView / 2);
  const aspect = camera.width / camera.height;
  return ([x, y, z]) => {
    // Rotate by the conjugate quaternion: world -> eye frame.
    const vx = x - ex, vy = y - ey, vz = z - ez;
    const cx = -qx, cy = -qy, cz = -qz;
    const tx = 2 * (cy * vz - cz * vy), ty = 2 * (cz * vx - cx * vz), tz = 2 * (cx * vy - cy * vx);
    const px = vx + qw * tx + (cy * tz - cz * ty);
    const py = vy + qw * ty + (cz * tx - cx * tz);
    const pz = vz + qw * tz + (cx * ty - cy * tx);
    const ndcX = px / -pz / (t * aspect), ndcY = py / -pz / t;
    return { x: (ndcX + 1) / 2 * camera.width / cssScale, y: (1 - ndcY) / 2 * camera.height / cssScale, depth: -pz };
  };
}

export async function cameraProjector(page) {
  const { camera, scale } = await page.evaluate(() => ({
    camera: window.viewer.camera(),
    scale: window.viewer.canvas.width / window.viewer.canvas.clientWidth,
  }));
  return projector(camera, scale);
}

export const pixels = (page, points) => readCanvasPixels(page, '#view', points.map((p) => [p.x, p.y]));

export function colourDistance(a, b) {
  return Math.abs(a[0] - b[0]) + Math.abs(a[1] - b[1]) + Math.abs(a[2] - b[2]);
}

// Asks for a redraw and waits until the render loop has drawn it (so pixels show every change
// made before the call).
export async function nextFrame(page) {
  await page.evaluate(async () => {
    const n = window.viewer.stats().frames;
    window.viewer.invalidate();
    while (window.viewer.stats().frames <= n) await new Promise(requestAnimationFrame);
  });
}

// A real mouse click at page point (x, y); resolves with the detail of the 'pick' event that
// `target` (a CSS selector, or the page's viewer) fires for it. The listener is in place
// before the click is sent: a listener added in the same round trip as the click can miss it.
export async function clickAndPick(page, x, y, target = null) {
  await page.evaluate((selector) => {
    const source = selector ? document.querySelector(selector) : window.viewer;
    window.__nextPick = new Promise((resolve) =>
      source.addEventListener('pick', (e) => resolve(e.detail), { once: true }));
  }, target);
  await page.mouse.click(x, y);
  const detail = await page.evaluate(() => Promise.race([window.__nextPick,
    new Promise((resolve) => setTimeout(() => resolve('no pick event'), 10000))]));
  if (detail === 'no pick event') throw new Error(`a click at ${x.toFixed(1)},${y.toFixed(1)} fired no 'pick' event`);
  return detail;
}

// Pixels of a columns x rows grid wholly owned by one atom (the CPU pick finds it at the four
// corners of the drawing-buffer pixel): {x, y} in CSS pixels, {bx, by} in drawing-buffer
// pixels, the atom, its element class and residue name. Picking highlights, so the highlight
// is cleared after.
export async function ownedPixels(page, columns = 48, rows = 36) {
  return page.evaluate(({ columns, rows }) => {
    const v = window.viewer, w = v.canvas.width, h = v.canvas.height, out = [];
    const scale = w / v.canvas.clientWidth;
    for (let j = 0; j < rows; j++)
      for (let i = 0; i < columns; i++) {
        const x = Math.floor(((i + 0.5) * w) / columns), y = Math.floor(((j + 0.5) * h) / rows);
        const atom = v.native.pick(x + 0.5, y + 0.5);
        if (atom < 0) continue;
        let whole = true;
        for (const [dx, dy] of [[0, 0], [1, 0], [0, 1], [1, 1]])
          if (v.native.pick(x + dx, y + dy) !== atom) whole = false;
        if (!whole) continue;
        const info = v.atom(atom);
        out.push({ x: (x + 0.5) / scale, y: (y + 0.5) / scale, bx: x + 0.5, by: y + 0.5, atom,
                   cls: info.elementClass, residue: info.residue });
      }
    v.native.setHighlight(-1);
    return out;
  }, { columns, rows });
}

// The atom nearest the viewer among those well inside the canvas: a click at its centre hits it.
export async function frontAtom(page) {
  return page.evaluate(() => {
    const v = window.viewer, w = v.canvas.clientWidth, h = v.canvas.clientHeight;
    let best = null;
    for (let i = 0; i < v.stats().atoms; i++) {
      const p = v.atomScreenPosition(i);
      if (p.x < w * 0.3 || p.x > w * 0.7 || p.y < h * 0.3 || p.y > h * 0.7) continue;
      if (!best || p.depth < best.depth) best = { index: i, ...p };
    }
    return best;
  });
}

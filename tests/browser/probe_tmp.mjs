// temporary: frame-time probe (not committed)
import { startServer, launchBrowser, openPage } from './harness.js';
import { readFileSync } from 'node:fs';
const style = process.argv[2] || 'spacefill';
const file = process.argv[3] || '/work/shared/data/pdb/1CRN.pdb';
const server = await startServer();
const b = await launchBrowser();
try {
  const { page, errors } = await openPage(b.context, `${server.url}/index.html`);
  await page.setViewportSize({ width: 1200, height: 800 });
  await page.waitForFunction(() => window.viewer);
  const bytes = [...readFileSync(file)];
  const r = await page.evaluate(async ({ bytes, style, name }) => {
    const v = window.viewer;
    const c = v.canvas; 
    v.setStyle(style);
    const out = { loads: [] };
    for (let k = 0; k < 4; k++) {
      const t0 = performance.now();
      const s = await v.loadBytes(new Uint8Array(bytes), { name });
      out.loads.push(Math.round(performance.now() - t0));
    }
    out.canvas = [c.width, c.height];
    const gl = v.gl, px = new Uint8Array(4);
    const times = [];
    for (let i = 0; i < 40; i++) {
      const t0 = performance.now();
      v.orbit(3, 0); v.renderNow(); gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
      times.push(performance.now() - t0);
    }
    times.sort((a, b) => a - b);
    out.frameMedian = times[20].toFixed(1); out.frameMin = times[0].toFixed(1);
    return out;
  }, { bytes, style, name: file.split('/').pop() });
  console.log(style, JSON.stringify(r), errors.slice(0, 3));
} finally { await b.close(); await server.stop(); }

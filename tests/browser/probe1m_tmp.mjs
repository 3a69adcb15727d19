import { startServer, launchBrowser, openPage } from './harness.js';
const style = process.argv[2] || 'spacefill';
const server = await startServer({ root: process.env.SITE || '/tmp/site1m' });
const b = await launchBrowser();
try {
  const { page, errors } = await openPage(b.context, `${server.url}/index.html`);
  await page.setViewportSize({ width: 1200, height: 800 });
  await page.waitForFunction(() => window.viewer);
  const r = await page.evaluate(async ({ style }) => { const process_twice = true;
    const v = window.viewer;
    v.setStyle(style);
    const bytes = new Uint8Array(await (await fetch('data/1AON_x17.cif')).arrayBuffer());
    const out = {};
    const t0 = performance.now();
    let s = await v.loadBytes(bytes.slice(), { name: "1AON_x17.cif" }); out.first = JSON.stringify(s).slice(150, 260); if (process_twice) s = await v.loadBytes(bytes, { name: "1AON_x17.cif" });
    out.total = Math.round(performance.now() - t0);
    out.stats = JSON.stringify(s).slice(0, 900);
    const gl = v.gl, px = new Uint8Array(4);
    const t1 = performance.now();
    v.orbit(3, 0); v.renderNow(); gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    out.frame2 = Math.round(performance.now() - t1);
    return out;
  }, { style });
  console.log(style, JSON.stringify(r, null, 1), errors.slice(0, 3));
} finally { await b.close(); await server.stop(); }

// The embeddable element on the example lab page: three <shader-x3d> elements load and draw
// their molecules through one shared WebGL context, and picking fires the element's event.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startServer, launchBrowser, openPage } from './harness.js';
import { clickAndPick } from './lib/page.js';

let server, browser;
before(async () => { server = await startServer(); browser = await launchBrowser(); });
after(async () => { await browser?.close(); await server?.stop(); });

test('lab page: three elements, one WebGL context, molecules drawn, pick event', async () => {
  const { page, errors } = await openPage(browser.context, `${server.url}/lab.html`);
  await page.waitForFunction(() => [...document.querySelectorAll('shader-x3d')]
    .every((el) => el.stats() && el.stats().atoms > 0 && el.stats().frames > 0), null, { timeout: 120000 });
  const info = await page.evaluate(() => {
    const els = [...document.querySelectorAll('shader-x3d')];
    const webglCanvases = [...document.querySelectorAll('canvas')].filter((c) => c.getContext('2d') === null);
    return {
      atoms: els.map((el) => el.stats().atoms),
      styles: els.map((el) => el.viewer.style),
      webgl: webglCanvases.length,
      // Non-background pixels in each element's own 2D canvas.
      drawn: els.map((el) => {
        const c = el.shadowRoot.querySelector('canvas');
        const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        let n = 0;
        for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - d[0]) + Math.abs(d[i + 1] - d[1]) + Math.abs(d[i + 2] - d[2]) > 40) n++;
        return n / (d.length / 4);
      }),
    };
  });
  assert.deepEqual(info.atoms, [327, 327, 24]);
  assert.deepEqual(info.styles, ['ball-and-stick', 'spacefill', 'sticks']);
  assert.equal(info.webgl, 1, 'all elements share one WebGL canvas');
  for (const share of info.drawn) assert.ok(share > 0.02, `element draws too little: ${info.drawn}`);
  // Spacefill covers more of its view than ball-and-stick of the same molecule.
  assert.ok(info.drawn[1] > info.drawn[0] * 1.5, `spacefill ${info.drawn[1]} vs ball-and-stick ${info.drawn[0]}`);
  // Clicking the centre of the first atom of crambin fires 'pick' on the element.
  const target = await page.evaluate(() => {
    const el = document.getElementById('crambin');
    const p = el.viewer.atomScreenPosition(0);
    const r = el.getBoundingClientRect();
    return { x: r.left + p.x, y: r.top + p.y, serial: el.viewer.atom(0).serial };
  });
  const atom = await clickAndPick(page, target.x, target.y, '#crambin');
  assert.ok(atom);
  assert.match(await page.locator('#picked').textContent(), new RegExp(`serial ${atom.serial}`));
  assert.deepEqual(errors, []);
});

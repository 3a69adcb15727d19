// The embeddable element on the example lab page: three <shader-x3d> elements load and draw
// their molecules through one shared WebGL context, and picking fires the element's event. Each
// has an accessible name and takes the keyboard; resized, its drawing buffer follows its size
// and a sphere stays round.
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

test('element: named, turned by keys, its drawing buffer follows its size and spheres stay round', { timeout: 120000 }, async () => {
  const { page, errors } = await openPage(browser.context, `${server.url}/lab.html`);
  await page.waitForFunction(() => [...document.querySelectorAll('shader-x3d')]
    .every((el) => el.stats() && el.stats().frames > 0), null, { timeout: 120000 });
  const names = await page.evaluate(() => [...document.querySelectorAll('shader-x3d')].map((el) =>
    [el.getAttribute('role'), el.getAttribute('aria-label'), el.shadowRoot.querySelector('canvas').getAttribute('aria-label')]));
  assert.deepEqual(names, [['group', 'Crambin, ball and stick', 'Crambin, ball and stick'],
    ['group', 'Molecule view: 1crn.pdb', 'Molecule view: 1crn.pdb'],
    ['group', 'Molecule view: caffeine.cml', 'Molecule view: caffeine.cml']]);
  assert.match((await page.locator('#crambin').ariaSnapshot()).split('\n')[0], /group "Crambin, ball and stick"/);

  // Tab: the first element's view has the focus; ArrowRight turns it, ArrowLeft back.
  await page.keyboard.press('Tab');
  assert.deepEqual(await page.evaluate(() => [document.activeElement.id, document.activeElement.shadowRoot?.activeElement?.tagName]),
    ['crambin', 'CANVAS']);
  const orientation = () => page.evaluate(() => document.getElementById('crambin').viewer.camera().orientation);
  const q0 = await orientation();
  await page.keyboard.press('ArrowRight');
  const q1 = await orientation();
  // A turn about the vertical axis: the quaternion's x and z stay 0.
  assert.ok(Math.abs(q1[1]) > 1e-3 && Math.abs(q1[0]) < 1e-6 && Math.abs(q1[2]) < 1e-6, `turned to ${q1}`);
  await page.keyboard.press('ArrowLeft');
  assert.ok((await orientation()).every((v, i) => Math.abs(v - q0[i]) < 1e-6));

  // One zinc atom, spacefill, in an element made 300x300 then 500x200 and 160x400.
  await page.evaluate(async () => {
    const el = document.createElement('shader-x3d');
    el.id = 'one';
    el.setAttribute('display', 'spacefill');
    el.style.cssText = 'width:300px;height:300px';
    document.body.prepend(el);
    await el.ready;
    await el.load(new TextEncoder().encode(
      'HETATM    1 ZN    ZN A   1       0.000   0.000   0.000  1.00  0.00          ZN\nEND\n'), { name: 'zn.pdb' });
  });
  const measure = () => page.evaluate(async () => {
    const el = document.getElementById('one');
    const c = el.shadowRoot.querySelector('canvas');
    // Until the observer's resize has been drawn.
    for (let i = 0; i < 100 && (c.width !== Math.round(c.clientWidth * devicePixelRatio) || el.viewer._dirty); i++) {
      await new Promise(requestAnimationFrame);
    }
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let x0 = Infinity, x1 = -1, y0 = Infinity, y1 = -1;
    for (let y = 0; y < c.height; y++) {
      for (let x = 0; x < c.width; x++) {
        const i = (y * c.width + x) * 4;
        if (Math.abs(d[i] - d[0]) + Math.abs(d[i + 1] - d[1]) + Math.abs(d[i + 2] - d[2]) > 40) {
          x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
        }
      }
    }
    return { buffer: [c.width, c.height], css: [c.clientWidth, c.clientHeight], dpr: devicePixelRatio,
             wide: x1 - x0 + 1, high: y1 - y0 + 1 };
  });
  for (const [w, h] of [[300, 300], [500, 200], [160, 400]]) {
    await page.evaluate(([w, h]) => { document.getElementById('one').style.cssText = `width:${w}px;height:${h}px`; }, [w, h]);
    const m = await measure();
    assert.deepEqual(m.css, [w, h]);
    assert.deepEqual(m.buffer, [w * m.dpr, h * m.dpr], `the drawing buffer follows ${w}x${h}`);
    assert.ok(m.wide > 20, `the atom is drawn (${m.wide}x${m.high})`);
    assert.ok(Math.abs(m.wide - m.high) <= 2, `round at ${w}x${h}: ${m.wide}x${m.high} pixels`);
  }
  // Binary input: the element's error box quotes it escaped, never raw.
  const shown = await page.evaluate(async () => {
    const el = document.getElementById('one');
    const bytes = Uint8Array.from({ length: 64 }, (_, i) => (i * 37 + 1) % 256);
    const r = await el.load(bytes, { name: 'junk.cif' });
    return { raw: r.error, box: el.shadowRoot.querySelector('.error').textContent };
  });
  assert.match(shown.raw, /[\x00-\x08\x0b-\x1f\ufffd]/, 'the case is real');
  assert.doesNotMatch(shown.box, /[\x00-\x08\x0b-\x1f\x7f-\x9f\ufffd]/, JSON.stringify(shown.box));
  assert.match(shown.box, /\(\d+ characters, not text\)/);
  assert.deepEqual(errors, []);
});

// Shader styles in a MUSE room: a shader dropped in one page is converted in every page of the
// room (its text travels once), style choices per element class and per selection and their
// values reach the others, and a page joining later gets all of it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startServer, launchBrowser } from './harness.js';
import { openViewer } from './lib/page.js';

let server, browser;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
});
after(async () => { await browser?.close(); await server?.stop(); });

async function joinPage(room, invite = null) {
  const opened = await openViewer(browser.context, `${server.url}/?room=${room}${invite ? `#invite=${invite}` : ''}`);
  await opened.page.waitForFunction(() => window.room && window.room.state === 'connected' && window.room.members > 0);
  return opened;
}

// Polls fn(arg) in the page until it holds (the room's frames arrive and apply in their time).
async function until(page, fn, arg, timeout = 20000) {
  for (const end = Date.now() + timeout; ;) {
    if (await page.evaluate(fn, arg)) return;
    if (Date.now() > end) throw new Error(`timed out waiting for ${fn.name || 'the room'}: ${JSON.stringify(arg)}`);
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
}

const CG = 'float4 main(float3 n : TEXCOORD1, uniform float3 tint) : COLOR { return float4(tint * abs(n), 1); }';

test('styles, values and dropped shaders are shared, and a late joiner gets them', { timeout: 120000 }, async () => {
  const a = await joinPage('styles1');
  const invite = await a.page.evaluate(() => window.room.invite);
  const b = await joinPage('styles1', invite);
  const loaded = await a.page.evaluate(async (cg) => {
    const v = window.viewer;
    const r = await v.loadShader(cg, { name: 'tinted.cg' });
    v.setShaderStyle('Oxygen', 'tinted');
    v.setShaderParam('Oxygen', 'tint', [0.25, 0.5, 1]);
    v.setShaderStyle('resname CYS and name SG', 'metal');
    v.setShaderParam('resname CYS and name SG', 'roughness', 0.75);
    v.setShaderStyle('Carbon', 'wood');
    return r;
  }, CG);
  assert.equal(loaded.ok, true, loaded.error);
  const expected = { oxygen: 'tinted', tint: [0.25, 0.5, 1], sg: 'metal', roughness: 0.75, carbon: 'wood' };
  // What a page shows of it, in the page.
  const read = () => {
    const v = window.viewer;
    return {
      oxygen: v.getShaderStyle('Oxygen'), tint: v.getShaderParam('Oxygen', 'tint'),
      sg: v.getShaderStyle('resname CYS and name SG'),
      roughness: v.getShaderParam('resname CYS and name SG', 'roughness'), carbon: v.getShaderStyle('Carbon'),
    };
  };
  const state = (page) => page.evaluate(read);
  const arrived = (expected) => {
    const v = window.viewer, s = {
      oxygen: v.getShaderStyle('Oxygen'), sg: v.getShaderStyle('resname CYS and name SG'),
      carbon: v.getShaderStyle('Carbon'), roughness: v.getShaderParam('resname CYS and name SG', 'roughness'),
    };
    return s.oxygen === expected.oxygen && s.sg === expected.sg && s.carbon === expected.carbon &&
      Math.abs((s.roughness ?? -1) - expected.roughness) < 1e-6;
  };
  await until(b.page, arrived, expected);
  assert.deepEqual(await state(b.page), expected);
  const c = await joinPage('styles1', invite);
  await until(c.page, arrived, expected);
  assert.deepEqual(await state(c.page), expected);
  for (const p of [a, b, c]) assert.deepEqual(p.errors, []);
});

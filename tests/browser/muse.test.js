// MUSE in the real page: two pages of `shaderx3d serve` in one room (?room=NAME) see the same
// molecule, style, shader values and highlight, whoever changed them; a third page joining
// later gets all of it; another room gets none of it. Rooms are private: the first page gets
// the invite link, the others join on it, a page without it (or from another origin) does not
// get in. A page that loses its connection reconnects and resumes, and after a server is
// killed and restarted it reconnects and says the room was reset.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { spawn } from 'node:child_process';
import { startServer, launchBrowser, dataDir, cli, siteRoot } from './harness.js';
import { openViewer, dropFile, pixels, nextFrame, clickAndPick } from './lib/page.js';

let server, browser;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
});
after(async () => { await browser?.close(); await server?.stop(); });

// A page in `room`; the first of a room opens it (and gets its invite), the others bring it.
async function joinPage(room, invite = null, base = server.url) {
  const opened = await openViewer(browser.context, `${base}/?room=${room}${invite ? `#invite=${invite}` : ''}`);
  await opened.page.waitForFunction(() => window.room && window.room.state === 'connected' && window.room.members > 0);
  return opened;
}
const inviteOf = (p) => p.page.evaluate(() => window.room.invite);

// Waits until the page has applied what the room sent and fn(page state) holds.
async function until(page, fn, arg) {
  await page.waitForFunction(async ({ fn, arg }) => {
    await window.room.settled();
    return new Function('arg', `return (${fn})(arg)`)(arg);
  }, { fn: String(fn), arg }, { timeout: 20000 });
}

test('two pages in a room share molecule, style, shader values and highlight', { timeout: 120000 }, async () => {
  const a = await joinPage('lab1');
  const invite = await inviteOf(a);
  assert.match(invite, /^[0-9a-f]{32}$/);
  // The page keeps it in its address, and shows the link to share.
  assert.ok(a.page.url().endsWith(`#invite=${invite}`), a.page.url());
  assert.equal(await a.page.locator('#muse-invite').getAttribute('href'), a.page.url());
  assert.equal(await a.page.locator('#muse-state').getAttribute('data-state'), 'connected');
  const b = await joinPage('lab1', invite);
  const loner = await joinPage('elsewhere');
  assert.notEqual(await inviteOf(loner), invite);
  await until(a.page, () => window.room.members === 2);

  const loaded = await dropFile(a.page, path.join(dataDir, 'cml/caffeine.cml'));
  assert.equal(loaded.event, 'load');
  await until(b.page, (n) => window.viewer.stats().file === 'caffeine.cml' && window.viewer.stats().atoms === n, loaded.atoms);

  await a.page.evaluate(() => window.viewer.setStyle('spacefill'));
  await until(b.page, () => window.viewer.style === 'spacefill');
  await b.page.evaluate(() => window.viewer.setShaderParam('Oxygen', 'baseColor', [0, 1, 0]));
  await until(a.page, () => window.viewer.getShaderParam('Oxygen', 'baseColor')[1] === 1);
  // The controls follow: A's colour picker and style selector show what B and A's room chose.
  assert.equal(await a.page.locator('input[data-class="Oxygen"][data-param="baseColor"]').inputValue(), '#00ff00');
  assert.equal(await b.page.locator('#style').inputValue(), 'spacefill');

  // Same molecule, camera and shading: the same picture, pixel for pixel, on both canvases.
  await nextFrame(a.page); await nextFrame(b.page);
  const grid = [];
  for (let y = 100; y <= 600; y += 50) for (let x = 100; x <= 600; x += 50) grid.push({ x, y });
  const [pa, pb] = [await pixels(a.page, grid), await pixels(b.page, grid)];
  assert.deepEqual(pb, pa);
  assert.ok(pa.some((p) => p[1] > 200 && p[0] < 60), 'the green oxygens are on the canvas');

  // A click on an atom in B highlights the same atom in A.
  const target = await b.page.evaluate(() => window.viewer.atomScreenPosition(0));
  const box = await b.page.locator('#view').boundingBox();
  const hit = await clickAndPick(b.page, box.x + target.x, box.y + target.y);
  assert.ok(hit && hit.index >= 0);
  await until(a.page, (i) => window.viewer.native.highlight() === i, hit.index);

  // A newcomer gets the room's state; the other room got nothing.
  const c = await joinPage('lab1', invite);
  await until(c.page, (i) => window.viewer.stats().file === 'caffeine.cml' && window.viewer.style === 'spacefill' &&
    window.viewer.getShaderParam('Oxygen', 'baseColor')[1] === 1 && window.viewer.native.highlight() === i, hit.index);
  assert.equal(await loner.page.evaluate(() => window.viewer.stats().file), '1crn.pdb');
  for (const p of [a, b, c, loner]) assert.deepEqual(p.errors, []);
});

test('edits made in one page reach the others in the room, and a newcomer replays them', { timeout: 120000 }, async () => {
  const a = await joinPage('edits');
  const invite = await inviteOf(a);
  const b = await joinPage('edits', invite);
  await until(a.page, () => window.room.members === 2);
  const edits = await a.page.evaluate(() => {
    const v = window.viewer, first = v.atom(10);
    const moved = v.moveAtom(10, first.x + 2.5, first.y - 1, first.z);
    const added = v.addAtom('N', { bondTo: 10 });
    v.select(added.atom);
    return { moved, added };
  });
  assert.equal(edits.added.atom, 327);
  await until(b.page, () => window.viewer.stats().atoms === 328 && window.viewer.native.highlight() === 327);
  const state = (page) => page.evaluate(() => ({
    moved: window.viewer.atom(10), added: window.viewer.atom(327), bonds: window.viewer.stats().bonds }));
  const [sa, sb] = [await state(a.page), await state(b.page)];
  assert.deepEqual(sb, sa);
  assert.equal(sb.added.element, 'N');
  assert.equal(sb.moved.x, edits.moved.x);

  // A drag in B, then a newcomer: it gets the molecule, both edits of A and B's drag, in order.
  await b.page.evaluate(() => window.viewer.moveAtom(327, 1, 2, 3));
  await until(a.page, () => window.viewer.atom(327).x === 1);
  const c = await joinPage('edits', invite);
  await until(c.page, () => window.viewer.stats().atoms === 328 && window.viewer.atom(327).z === 3);
  assert.deepEqual(await state(c.page), await state(a.page));
  await nextFrame(a.page); await nextFrame(c.page);
  const grid = [];
  for (let y = 100; y <= 600; y += 50) for (let x = 100; x <= 600; x += 50) grid.push({ x, y });
  assert.deepEqual(await pixels(c.page, grid), await pixels(a.page, grid));
  for (const p of [a, b, c]) assert.deepEqual(p.errors, []);
});

test('a private room keeps out pages without its invite and pages from other origins', { timeout: 120000 }, async () => {
  const a = await joinPage('private');
  const invite = await inviteOf(a);
  for (const hash of ['', `#invite=${'0'.repeat(32)}`]) {
    const stranger = await openViewer(browser.context, `${server.url}/?room=private${hash}`);
    await stranger.page.waitForFunction(() => window.room && window.room.state === 'offline', null, { timeout: 20000 });
    const seen = await stranger.page.evaluate(() => ({ members: window.room.members, error: window.room.lastError,
      shown: document.getElementById('muse-state').textContent }));
    assert.equal(seen.members, 0);
    assert.match(seen.error, /invite/);
    assert.match(seen.shown, /offline/);
    await stranger.page.close();
  }
  // A page of another origin (here one the browser is handed for http://elsewhere.example)
  // may not open the room's WebSocket, even with the invite; a page of this server may.
  const port = new URL(server.url).port;
  const tryFrom = async (url) => {
    const page = await browser.context.newPage();
    await page.route('http://elsewhere.example/**', (route) =>
      route.fulfill({ status: 200, contentType: 'text/html', body: '<p>a page elsewhere</p>' }));
    await page.goto(url);
    const outcome = await page.evaluate(({ port, invite }) => new Promise((resolve) => {
      const ws = new WebSocket(`ws://127.0.0.1:${port}/muse/private?invite=${invite}`);
      ws.onopen = () => { ws.close(); resolve('open'); };
      ws.onclose = () => resolve('refused');
    }), { port, invite });
    await page.close();
    return outcome;
  };
  assert.equal(await tryFrom('http://elsewhere.example/'), 'refused');
  assert.equal(await tryFrom(`${server.url}/style.css`), 'open');
  await until(a.page, () => window.room.members === 1);
});

test('a page that loses its connection resumes, and sends what it changed while away', { timeout: 120000 }, async () => {
  const a = await joinPage('resume');
  const invite = await inviteOf(a);
  const b = await joinPage('resume', invite);
  await until(a.page, () => window.room.members === 2);
  await a.page.evaluate(() => {
    window.states = [];
    window.room.addEventListener('state', (e) => window.states.push(e.detail));
    window.room.dropConnection();
    window.viewer.setStyle('spacefill');  // while away
  });
  await b.page.evaluate(() => window.viewer.setShaderParam('Carbon', 'phongN', 77));
  await a.page.waitForFunction(() => window.room.state === 'connected' && window.states.includes('reconnecting'));
  await until(a.page, () => window.viewer.getShaderParam('Carbon', 'phongN') === 77);
  await until(b.page, () => window.viewer.style === 'spacefill');
  for (const p of [a, b]) assert.deepEqual(p.errors, []);
});

// Starts `shaderx3d serve` on a given port (the harness's takes any free one).
function serveOn(port) {
  const child = spawn(cli, ['serve', '--host', '127.0.0.1', '--port', String(port), '--root', siteRoot],
                      { stdio: ['ignore', 'pipe', 'inherit'] });
  return new Promise((resolve, reject) => {
    let out = '';
    child.stdout.on('data', (d) => { out += d; if (/serving/.test(out)) resolve(child); });
    child.on('exit', (code) => reject(new Error(`server exited ${code}`)));
  });
}

test('after the server is killed and restarted, pages reconnect and say the room was reset', { timeout: 120000 }, async () => {
  const port = 20000 + Math.floor(Math.random() * 20000);
  let child = await serveOn(port);
  const base = `http://127.0.0.1:${port}`;
  try {
    const a = await joinPage('restart', null, base);
    const invite = await inviteOf(a);
    const b = await joinPage('restart', invite, base);
    for (const p of [a, b]) {
      await p.page.evaluate(() => {
        window.resets = [];
        window.room.addEventListener('reset', (e) => window.resets.push(e.detail));
      });
    }
    child.kill('SIGKILL');
    await new Promise((resolve) => child.once('exit', resolve));
    await a.page.waitForFunction(() => window.room.state !== 'connected');
    child = await serveOn(port);
    for (const p of [a, b]) {
      await p.page.waitForFunction(() => window.room.state === 'connected' && window.resets.length === 1, null, { timeout: 30000 });
      assert.match(await p.page.locator('#muse-state').textContent(), /reset/);
    }
    // The room is back under the same invite, and shares again.
    assert.equal(await inviteOf(a), invite);
    await a.page.waitForFunction(() => window.room.members === 2);
    await a.page.evaluate(() => window.viewer.setStyle('sticks'));
    await until(b.page, () => window.viewer.style === 'sticks');
  } finally {
    child.kill('SIGKILL');
  }
});

test('members have names and colours, and pointers and cameras reach the others unkept', { timeout: 120000 }, async () => {
  // Pages without ?room= join by the API, saying who they are.
  const openWithName = async (name, color, invite = null) => {
    const opened = await openViewer(browser.context, `${server.url}/`);
    await opened.page.evaluate(async ({ name, color, invite }) => {
      const { joinRoom } = await import('./muse.js');
      window.presences = [];
      window.shared = joinRoom(window.viewer, 'presence', { name, color, invite, ui: false });
      window.shared.onPresence((p) => window.presences.push(p));
      await new Promise((resolve) => window.shared.addEventListener('state', (e) => e.detail === 'connected' && resolve()));
    }, { name, color, invite });
    return opened;
  };
  const a = await openWithName('Ann', '#E6194B');
  const invite = await a.page.evaluate(() => window.shared.invite);
  const b = await openWithName('Bob', '#3cb44b', invite);
  const you = (p) => p.page.evaluate(() => window.shared.you);
  const [ann, bob] = [await you(a), await you(b)];
  await a.page.waitForFunction(() => window.shared.roster.length === 2);
  assert.deepEqual(await a.page.evaluate(() => window.shared.roster), [
    { id: ann, name: 'Ann', color: '#e6194b' }, { id: bob, name: 'Bob', color: '#3cb44b' }]);

  assert.equal(await a.page.evaluate(() => window.shared.sendPointer({ atom: 3 })), true);
  await b.page.evaluate(() => window.shared.sendCamera({ eye: [0, 0, 9] }));
  await b.page.waitForFunction(() => window.presences.length === 1);
  await a.page.waitForFunction(() => window.presences.length === 1);
  assert.deepEqual(await b.page.evaluate(() => window.presences[0]),
    { kind: 'pointer', from: ann, member: { id: ann, name: 'Ann', color: '#e6194b' }, value: { atom: 3 } });
  assert.deepEqual(await a.page.evaluate(() => window.presences[0].value), { eye: [0, 0, 9] });
  // Neither was numbered nor kept: the room has no change, and a too-large value is refused here.
  assert.equal(await b.page.evaluate(() => window.shared.seq), 0);
  await assert.rejects(a.page.evaluate(() => window.shared.sendPointer('x'.repeat(2000))), /at most 1024 bytes/);
  for (const p of [a, b]) assert.deepEqual(p.errors, []);
});

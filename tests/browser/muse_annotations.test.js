// Colours, hidden atoms, the selection, labels and measurements in a MUSE room: what one page
// does reaches the other (its core's colour steps and counts are the same, its pixels change),
// undo of a colour goes out as the steps it restores and is not echoed back, another page's
// undo of an edit takes back that edit even under a style change, a new molecule or an edit
// empties what named the old atoms, and a page joining later gets the end state of all of it.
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
  await opened.page.waitForFunction(() => window.room && window.room.state === 'connected' && window.room.members > 0, null, { timeout: 90000 });
  return opened;
}

// Polls fn(arg) in the page (after what the room sent is applied) until it holds.
async function until(page, fn, arg, timeout = 20000) {
  for (const end = Date.now() + timeout; ;) {
    if (await page.evaluate(async ({ fn, arg }) => {
      await window.room.settled();
      return new Function('arg', `return (${fn})(arg)`)(arg);
    }, { fn: String(fn), arg })) return;
    if (Date.now() > end) throw new Error(`timed out waiting for ${fn}: ${JSON.stringify(arg)}`);
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
}

// What a page's core shows: colour steps, flag counts, annotations (without their ids), atoms,
// and a hash of the frame's pixels.
const read = (page) => page.evaluate(() => {
  const v = window.viewer;
  v.renderNow();
  const gl = v.gl, w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
  const px = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  let hash = 0;
  for (let i = 0; i < px.length; i += 4) hash = (Math.imul(hash, 31) + px[i] * 65536 + px[i + 1] * 256 + px[i + 2]) >>> 0;
  return {
    steps: v.native.colorSteps(), hidden: v.native.countAtomFlag('hidden'), marked: v.native.countAtomFlag('marked'),
    annotations: v.annotations().map(({ kind, atoms, text }) => ({ kind, atoms, text })),
    atoms: v.stats().atoms, style: v.style, hash,
  };
});
const same = (page, want) => until(page, (w) => {
  const v = window.viewer;
  return JSON.stringify(v.native.colorSteps()) === JSON.stringify(w.steps) &&
    v.native.countAtomFlag('hidden') === w.hidden && v.native.countAtomFlag('marked') === w.marked &&
    JSON.stringify(v.annotations().map(({ kind, atoms, text }) => ({ kind, atoms, text }))) === JSON.stringify(w.annotations) &&
    v.stats().atoms === w.atoms && v.style === w.style;
}, want);
const core = ({ hash, ...rest }) => rest;
// No frame comes back after a change (an echo would be numbered: seq would move on).
async function quiet(pages) {
  const before = await Promise.all(pages.map((p) => p.page.evaluate(() => window.room.seq)));
  await new Promise((resolve) => setTimeout(resolve, 1000));
  const later = await Promise.all(pages.map((p) => p.page.evaluate(() => window.room.seq)));
  assert.deepEqual(later, before, 'frames kept coming after the change: an echo');
}

test('colours, hidden atoms, selection, labels and measurements are shared; a late joiner gets them', { timeout: 180000 }, async () => {
  const a = await joinPage('marks1');
  const invite = await a.page.evaluate(() => window.room.invite);
  const b = await joinPage('marks1', invite);
  const plain = await read(b.page);

  const done = await a.page.evaluate(() => {
    const v = window.viewer;
    return [
      v.color('all', 'chain'), v.color('resi 1-10', '#ff0000'), v.color('element S', 'orange'),
      v.hide('resi 40-46'), v.isolate('resi 1-30'), v.show('resi 25-30'),
      v.select('element S'), v.label('name CA and resi 1-3'), v.addMeasurement(0, 10), v.addMeasurement(0, 10, 20),
    ].map((r) => r.ok);
  });
  assert.ok(done.every(Boolean), JSON.stringify(done));
  const want = await read(a.page);
  assert.equal(want.steps.length, 3);
  assert.ok(want.hidden > 0 && want.marked > 0 && want.annotations.length === 5, JSON.stringify(core(want)));
  await same(b.page, core(want));
  const got = await read(b.page);
  assert.deepEqual(core(got), core(want));
  assert.notEqual(got.hash, plain.hash, "B's pixels did not change");
  await quiet([a, b]);

  // Undo of a colour (A) goes out as the steps it brings back; B's own label removal comes to A.
  await a.page.evaluate(() => window.viewer.undo());
  assert.equal((await read(a.page)).steps.length, 2);
  await same(b.page, core(await read(a.page)));
  await b.page.evaluate(() => window.viewer.removeAnnotation(window.viewer.annotations()[0].id));
  const want2 = await read(b.page);
  assert.equal(want2.annotations.length, 4);
  await same(a.page, core(want2));
  await quiet([a, b]);

  // A late joiner gets the end state.
  const c = await joinPage('marks1', invite);
  await same(c.page, core(want2));
  const late = await read(c.page);
  assert.deepEqual(core(late), core(want2));
  assert.equal(late.hash, want2.hash, "the late joiner's frame is not A's");

  // A's undo of an edit takes back that edit on every page, though a style change came after
  // it (undone first) and B's history has its own colour change on top.
  await b.page.evaluate(() => window.viewer.color('resi 5', 'blue'));
  await same(a.page, core(await read(b.page)));
  const atoms = want2.atoms;
  await a.page.evaluate(() => {
    const v = window.viewer;
    v.deleteAtoms('resi 46');
    v.setStyle('spacefill');
    v.undo();
    v.undo();
  });
  const want3 = await read(a.page);
  assert.equal(want3.atoms, atoms);
  assert.deepEqual(want3.annotations, [], 'an edit clears the labels and measurements');
  for (const p of [b, c]) await same(p.page, core(want3));
  await quiet([a, b, c]);

  // A new molecule (loaded in C) empties the colours, hidden atoms, selection and annotations
  // of the old one everywhere, and for a page that joins after it.
  await a.page.evaluate(() => { window.viewer.label('resi 1'); window.viewer.hide('resi 2'); });
  await same(c.page, core(await read(a.page)));
  await c.page.evaluate(async () => {
    const bytes = new Uint8Array(await (await fetch('data/1crn.pdb')).arrayBuffer());
    await window.viewer.loadBytes(bytes, { name: 'again.pdb' });
  });
  const fresh = await read(c.page);
  assert.deepEqual([fresh.steps, fresh.hidden, fresh.marked, fresh.annotations], [[], 0, 0, []]);
  for (const p of [a, b]) await same(p.page, core(fresh));
  const d = await joinPage('marks1', invite);
  await until(d.page, () => window.viewer.stats().file === 'again.pdb');
  await same(d.page, core(fresh));
  for (const p of [a, b, c, d]) assert.deepEqual(p.errors, []);
});

test('what a room sends is bounded: bad colour, visibility and annotation values change nothing', { timeout: 120000 }, async () => {
  const a = await joinPage('marks2');
  const invite = await a.page.evaluate(() => window.room.invite);
  const b = await joinPage('marks2', invite);
  const before = await read(b.page);
  // Frames as a hostile member would send them, straight on A's socket.
  await b.page.evaluate(() => {
    const seen = [];
    window.room.addEventListener('error', (e) => seen.push(e.detail));
    window.__seen = seen;
  });
  await a.page.evaluate(() => {
    const n = window.viewer.stats().atoms;
    const bad = [
      ['colors', Array.from({ length: 300 }, () => ['all', 'chain'])],
      ['colors', [['x'.repeat(5000), 'red']]],
      ['colors', 'chain'],
      ['hidden', [['all', 'yes']]],
      ['selection', { query: 'all' }],
      ['annotations', { labels: [[n, 'past the end']], measures: [] }],
      ['annotations', { labels: [], measures: [[0, 1.5]] }],
      ['annotations', { labels: [[0, 'x'.repeat(500)]], measures: [] }],
      ['highlight', 'all'],
    ];
    // The room's socket is private to muse.js: open a second member of the room instead.
    const ws = new WebSocket(`${location.origin.replace('http', 'ws')}/muse/marks2?invite=${window.room.invite}`);
    return new Promise((resolve) => ws.addEventListener('message', (e) => {
      if (!String(e.data).startsWith('welcome')) return;
      for (const [key, value] of bad) ws.send(`${key}\n${JSON.stringify(value)}`);
      resolve();
    }));
  });
  await until(b.page, () => window.__seen.length >= 9);
  const after = await read(b.page);
  assert.deepEqual(core(after), core(before));
  const seen = await b.page.evaluate(() => window.__seen);
  assert.ok(seen.some((m) => /colors: not a list/.test(m)) && seen.some((m) => /annotations:/.test(m)), seen.join('\n'));
});

// The browser benchmark (not a test: nothing here passes or fails on speed).
// Assembles build/bench/site/ (the built page, web/bench/, the peers' dist files, the data),
// serves it with the real `shaderx3d serve`, and for every (size, style, viewer) opens that
// viewer's page in a fresh headless Chromium (SwiftShader) and measures, on the same files:
//   firstFrameMs  from the file's bytes in memory to the first finished frame that shows them
//   fps           frames the viewer draws per second while the camera rotates (>= 5 s)
//   memory        JS heap and ArrayBuffers (after a GC), the browser's resident memory and,
//                 for our viewer, the bytes it reports, each as a difference over the load
// Prints a table with each peer's ratio to the fastest peer and writes build/bench/results.json.
//
// Usage: node tests/browser/bench/run.js [--sizes 1crn,100k,1m,x3d10k,x3d100k]
//          [--viewers ours,molstar,ngl,3dmol,x_ite] [--styles ball-and-stick,spacefill,cartoon,surface]
//          [--shaders toon,noisebump]   (ours also with that library shader on every atom)
//          [--x3d-forms protos,shapes]
//          [--rotate-ms 5000] [--out build/bench/results.json] [--no-lines-fallback]
//          [--site build/bench/site]   (where to assemble the served folder; one per parallel run)
// Figures move 2-3x with the machine's load: compare only within one run.
import { cpSync, mkdirSync, rmSync, readdirSync, readFileSync, writeFileSync, linkSync,
         copyFileSync, existsSync, statSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer, launchBrowser, openPage, repoRoot, siteRoot as builtSite } from '../harness.js';
import { makeData } from './make_data.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const nodeModules = path.resolve(here, '../node_modules');
const benchDir = path.join(repoRoot, 'build/bench');

export const SIZES = {
  '1crn': { data: '1crn', label: '1CRN', styles: 'molecule', loadTimeoutMs: 60000 },
  '100k': { data: '100k', label: '1AON x2', styles: 'molecule', loadTimeoutMs: 120000 },
  '1m': { data: '1m', label: '1AON x17', styles: 'molecule', loadTimeoutMs: 150000 },
  'x3d10k': { data: 'x3d10k', label: 'X3D 10k', styles: 'x3d', loadTimeoutMs: 120000 },
  'x3d100k': { data: 'x3d100k', label: 'X3D 100k', styles: 'x3d', loadTimeoutMs: 120000 },
};
export const VIEWERS = {
  ours: { page: 'ours.html', kinds: ['molecule', 'x3d'] },
  molstar: { page: 'molstar.html', kinds: ['molecule'] },
  ngl: { page: 'ngl.html', kinds: ['molecule'] },
  '3dmol': { page: '3dmol.html', kinds: ['molecule'], without: ['surface'] },  // its surface is another API
  x_ite: { page: 'x_ite.html', kinds: ['x3d'] },
};
const PEERS = ['molstar', 'ngl', '3dmol', 'x_ite'];

function parseArgs(argv) {
  const opts = { sizes: Object.keys(SIZES), viewers: Object.keys(VIEWERS),
                 styles: ['ball-and-stick', 'spacefill'], x3dForms: ['protos', 'shapes'], rotateMs: 5000,
                 out: path.join(benchDir, 'results.json'), linesFallback: true };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i], next = () => argv[++i];
    if (a === '--sizes') opts.sizes = next().split(',');
    else if (a === '--viewers') opts.viewers = next().split(',');
    else if (a === '--styles') opts.styles = next().split(',');
    else if (a === '--x3d-forms') opts.x3dForms = next().split(',');
    else if (a === '--shaders') opts.shaders = next().split(',');
    else if (a === '--rotate-ms') opts.rotateMs = Number(next());
    else if (a === '--out') opts.out = path.resolve(next());
    else if (a === '--no-lines-fallback') opts.linesFallback = false;
    else if (a === '--site') opts.site = path.resolve(next());
    else throw new Error(`unknown option ${a}`);
  }
  for (const s of opts.sizes) if (!SIZES[s]) throw new Error(`unknown size ${s}`);
  for (const v of opts.viewers) if (!VIEWERS[v]) throw new Error(`unknown viewer ${v}`);
  return opts;
}

function copyTree(from, to, skip = () => false) {
  cpSync(from, to, { recursive: true, filter: (src) => !skip(src) });
}

// build/bench/site/: the server refuses symlinks out of its root, so everything is copied in
// (the data hard-linked where the file system allows, to spare 100 MB of copying).
export function assembleSite(manifest, { site = path.join(benchDir, 'site'),
                                         dataDir = path.join(benchDir, 'data') } = {}) {
  rmSync(site, { recursive: true, force: true });
  mkdirSync(site, { recursive: true });
  if (existsSync(builtSite)) copyTree(builtSite, site);
  const bench = path.join(site, 'bench');
  copyTree(path.join(repoRoot, 'web/bench'), bench);
  const noMaps = (src) => src.endsWith('.map') || src.endsWith('.zip');
  const lib = path.join(bench, 'lib');
  mkdirSync(lib, { recursive: true });
  copyTree(path.join(nodeModules, 'molstar/build/viewer'), path.join(lib, 'molstar'), noMaps);
  mkdirSync(path.join(lib, 'ngl'));
  copyFileSync(path.join(nodeModules, 'ngl/dist/ngl.js'), path.join(lib, 'ngl/ngl.js'));
  mkdirSync(path.join(lib, '3dmol'));
  copyFileSync(path.join(nodeModules, '3dmol/build/3Dmol-min.js'), path.join(lib, '3dmol/3Dmol-min.js'));
  copyTree(path.join(nodeModules, 'x_ite/dist'), path.join(lib, 'x_ite'),
           (src) => noMaps(src) || src.endsWith('.d.ts'));
  const data = path.join(bench, 'data');
  mkdirSync(data);
  for (const f of Object.values(manifest.files)) {
    const src = path.join(dataDir, f.file), dst = path.join(data, f.file);
    try { linkSync(src, dst); } catch { copyFileSync(src, dst); }
  }
  const version = (name) => JSON.parse(readFileSync(path.join(nodeModules, name, 'package.json'), 'utf8')).version;
  return { site, versions: { molstar: version('molstar'), ngl: version('ngl'), '3dmol': version('3dmol'),
                             x_ite: version('x_ite') } };
}

// Resident memory of this process's descendants (chromium's browser, GPU and renderer
// processes; SwiftShader keeps the "GPU" buffers in the GPU process's memory).
function descendantsRss() {
  const parent = new Map();
  for (const name of readdirSync('/proc')) {
    if (!/^\d+$/.test(name)) continue;
    try {
      const stat = readFileSync(`/proc/${name}/stat`, 'utf8');
      parent.set(Number(name), Number(stat.slice(stat.lastIndexOf(')') + 2).split(' ')[1]));
    } catch { /* gone */ }
  }
  const mine = new Set([process.pid]);
  let grew = true;
  while (grew) {
    grew = false;
    for (const [pid, ppid] of parent) if (!mine.has(pid) && mine.has(ppid)) { mine.add(pid); grew = true; }
  }
  mine.delete(process.pid);
  let bytes = 0;
  for (const pid of mine) {
    try {
      const m = readFileSync(`/proc/${pid}/status`, 'utf8').match(/VmRSS:\s+(\d+) kB/);
      if (m) bytes += Number(m[1]) * 1024;
    } catch { /* gone */ }
  }
  return bytes;
}

// Memory after a full GC: V8 heap, ArrayBuffer backing stores (typed arrays, wasm memory).
async function memorySnapshot(page, cdp) {
  const snapshot = { rss: null, heapUsed: null, backing: null, viewerBytes: null, jsHeapUsed: null };
  try {
    await cdp.send('HeapProfiler.collectGarbage');
    const usage = await cdp.send('Runtime.getHeapUsage');
    snapshot.heapUsed = usage.usedSize;
    snapshot.backing = usage.backingStorageSize ?? null;
  } catch { /* the renderer may be gone */ }
  try { Object.assign(snapshot, await withTimeout(page.evaluate(() => window.bench.memory()), 10000, 'memory')); } catch { /* ignore */ }
  snapshot.rss = descendantsRss();
  return snapshot;
}

function withTimeout(promise, ms, what) {
  let timer;
  return Promise.race([promise.finally(() => clearTimeout(timer)),
                       new Promise((_, reject) => { timer = setTimeout(() => reject(new TimeoutError(`${what}: over ${ms / 1000} s`)), ms); })]);
}
class TimeoutError extends Error {}

// Fraction of the canvas's composited pixels that differ from the background (the pixel 4 px in
// from the bottom left corner, clear of borders and of the peers' buttons), from a real
// screenshot, so it checks what a person would see.
async function litFraction(page) {
  const clip = await page.evaluate(() => window.bench.canvasRect());
  const png = await page.screenshot({ clip, timeout: 60000 });
  return page.evaluate(async (b64) => {
    // Decoded here, not fetched as a data: URL, which the server's CSP (connect-src) refuses.
    const blob = new Blob([Uint8Array.from(atob(b64), (ch) => ch.charCodeAt(0))], { type: 'image/png' });
    const image = await createImageBitmap(blob);
    const c = new OffscreenCanvas(image.width, image.height), g = c.getContext('2d');
    g.drawImage(image, 0, 0);
    const d = g.getImageData(0, 0, image.width, image.height).data;
    const b = 4 * ((image.height - 5) * image.width + 4);
    let lit = 0;
    for (let i = 0; i < d.length; i += 4)
      if (Math.abs(d[i] - d[b]) + Math.abs(d[i + 1] - d[b + 1]) + Math.abs(d[i + 2] - d[b + 2]) > 30) lit++;
    return lit / (d.length / 4);
  }, png.toString('base64'));
}

export async function runCase({ url, viewer, size, style, manifest, rotateMs, log = () => {} }) {
  const file = manifest.files[SIZES[size].styles === 'x3d' ? `${SIZES[size].data}-${style}` : SIZES[size].data];
  const result = { size, viewer, style, file: file.file, atoms: file.atoms, status: 'ok' };
  const browser = await launchBrowser();
  const started = Date.now();
  try {
    const { page, errors } = await openPage(browser.context, `${url}/bench/${VIEWERS[viewer].page}`);
    result.consoleErrors = errors;
    const cdp = await page.context().newCDPSession(page);
    result.load1Before = os.loadavg()[0];
    const state = await withTimeout(page.evaluate(async () => {
      while (!window.bench) await new Promise((r) => setTimeout(r, 50));
      return window.bench.ready;
    }), 90000, 'page ready');
    result.version = state.version;
    if (state.error) { result.status = 'unavailable'; result.error = state.error; return result; }
    const phases = result.phaseMs = {};
    let mark = Date.now();
    const phase = (name) => { const now = Date.now(); phases[name] = now - mark; mark = now; };
    phase('open');
    await page.evaluate((u) => window.bench.fetchFile(u), `data/${file.file}`);
    phase('fetch');
    const before = await memorySnapshot(page, cdp);
    phase('memoryBefore');
    const format = file.format;
    let loadStyle = style;
    if (viewer === '3dmol' && size === '1m' && style === 'ball-and-stick' && runCase.linesFallback)
      loadStyle = 'lines';  // 3Dmol.js's 1M figures are compared for lines
    log(`  loading ${file.file} in ${viewer} (${loadStyle})`);
    try {
      Object.assign(result, await withTimeout(
        page.evaluate((o) => window.bench.load(o), { name: file.file, format, style: loadStyle }),
        SIZES[size].loadTimeoutMs, 'load'));
    } catch (error) {
      result.status = error instanceof TimeoutError ? 'did not load' : 'error';
      result.error = String(error.message || error).split('\n')[0];
      result.loadLimitMs = SIZES[size].loadTimeoutMs;
      return result;
    }
    phase('load');
    const after = await memorySnapshot(page, cdp);
    phase('memoryAfter');
    const per = (a, b) => (a != null && b != null ? (a - b) / file.atoms : null);
    result.memory = { before, after,
                      heapPerAtom: per(after.heapUsed + (after.backing ?? 0), before.heapUsed + (before.backing ?? 0)),
                      rssPerAtom: per(after.rss, before.rss),
                      viewerPerAtom: after.viewerBytes != null ? after.viewerBytes / file.atoms : null };
    log(`  rotating`);
    try {
      const rot = await withTimeout(page.evaluate((o) => window.bench.rotate(o), { minMs: rotateMs, minFrames: 3, maxMs: Math.max(rotateMs * 4, 20000) }),
                                    Math.max(rotateMs * 4, 20000) + 60000, 'rotate');
      Object.assign(result, { fps: rot.fps, frames: rot.frames, rotateMs: rot.ms, fpsCapped: rot.capped });
    } catch (error) {
      result.fps = null;
      result.rotateError = String(error.message || error).split('\n')[0];
    }
    phase('rotate');
    // After the rotation (the view still shows the molecule): is there a molecule on screen?
    try { result.litFraction = await litFraction(page); } catch (e) { result.litFraction = null; result.litError = String(e.message).split('\n')[0]; }
    phase('screenshot');
    if (viewer === 'ours') result.viewerStats = await page.evaluate(() => window.bench.viewerStats?.()).catch(() => null);
    result.consoleErrors = errors.slice(0, 5);
    return result;
  } catch (error) {
    result.status = result.status === 'ok' ? 'error' : result.status;
    result.error = String(error.message || error).split('\n')[0];
    return result;
  } finally {
    result.caseMs = Date.now() - started;
    await withTimeout(browser.close(), 30000, 'close').catch(() => {});
  }
}
runCase.linesFallback = true;

export function planCases(opts) {
  const cases = [];
  for (const size of opts.sizes) {
    const kind = SIZES[size].styles;
    const styles = kind === 'x3d' ? opts.x3dForms : opts.styles;
    for (const style of styles) {
      for (const viewer of opts.viewers)
        if (VIEWERS[viewer].kinds.includes(kind) && !(VIEWERS[viewer].without || []).includes(style))
          cases.push({ size, style, viewer });
      // Ours with a library shader style on every atom ("spacefill+toon"), beside the built-in.
      if (kind === 'molecule' && opts.viewers.includes('ours'))
        for (const shader of opts.shaders || []) cases.push({ size, style: `${style}+${shader}`, viewer: 'ours' });
    }
  }
  return cases;
}

const fmt = (v, digits = 0) => (v == null || Number.isNaN(v) ? '-' : v.toFixed(digits));
const fmtFps = (v) => (v == null ? '-' : v >= 10 ? v.toFixed(1) : v.toFixed(2));

// For each (size, style): the fastest peer's first frame and fps, and every viewer's ratio.
export function summarize(results) {
  const groups = new Map();
  for (const r of results) {
    const key = `${r.size}|${r.style}`;
    if (!groups.has(key)) groups.set(key, []);
    groups.get(key).push(r);
  }
  const rows = [];
  for (const [, group] of groups) {
    const ok = group.filter((r) => r.status === 'ok' && PEERS.includes(r.viewer));
    const bestLoad = ok.length ? Math.min(...ok.map((r) => r.firstFrameMs)) : null;
    const fpsPeers = ok.filter((r) => r.fps != null);
    const bestFps = fpsPeers.length ? Math.max(...fpsPeers.map((r) => r.fps)) : null;
    for (const r of group) {
      const fine = r.status === 'ok';
      rows.push({ ...r,
                  fastestPeerLoadMs: bestLoad, fastestPeerFps: bestFps,
                  loadRatio: fine && bestLoad ? r.firstFrameMs / bestLoad : null,
                  fpsRatio: fine && bestFps && r.fps != null ? r.fps / bestFps : null });
    }
  }
  return rows;
}

export function table(rows) {
  const head = ['size', 'style', 'viewer', 'atoms', 'first frame ms', 'x fastest peer', 'fps',
                'x fastest peer', 'B/atom heap', 'B/atom RSS', 'B/atom own', 'lit %', 'status'];
  const lines = [head];
  for (const r of rows) {
    const style = r.styleUsed ? `${r.style} (${r.styleUsed})` : r.style;
    lines.push([SIZES[r.size]?.label ?? r.size, style, r.viewer, String(r.atoms),
                r.status === 'ok' ? fmt(r.firstFrameMs) : r.status,
                fmt(r.loadRatio, 2), `${r.fpsCapped ? '*' : ''}${fmtFps(r.fps)}`, fmt(r.fpsRatio, 2),
                ...(r.atoms >= 10000 ? [fmt(r.memory?.heapPerAtom), fmt(r.memory?.rssPerAtom)] : ['-', '-']),
                fmt(r.memory?.viewerPerAtom),
                r.litFraction != null ? fmt(100 * r.litFraction, 1) : '-',
                r.status === 'ok' ? (r.rotateError ? `rotate: ${r.rotateError}` : 'ok') : (r.error || r.status).slice(0, 60)]);
  }
  const widths = head.map((_, i) => Math.max(...lines.map((l) => l[i].length)));
  return lines.map((l, n) => {
    const s = l.map((c, i) => (i < 3 || i === 12 ? c.padEnd(widths[i]) : c.padStart(widths[i]))).join('  ');
    return n === 0 ? `${s}\n${widths.map((w) => '-'.repeat(w)).join('  ')}` : s;
  }).join('\n');
}

// The speed targets, each judged on this run's figures (a missing figure is "not measured").
export function targets(rows) {
  const groups = [...new Set(rows.map((r) => `${r.size}|${r.style}`))].map((k) => k.split('|'));
  const ours = (size, style) => rows.find((r) => r.viewer === 'ours' && r.size === size && r.style === style);
  const peer = (size, style) => rows.find((r) => r.viewer !== 'ours' && r.size === size && r.style === style);
  const out = [];
  const judge = (target, r, ok, detail) => out.push({ target, detail: r && r.status === 'ok' ? detail() : '',
    status: !r ? 'not measured (not run)' : r.status !== 'ok' ? `not measured (${r.error || r.status})` : ok() ? 'met' : 'not met' });
  const against = (r) => (r.fastestPeerLoadMs != null ? `, fastest peer ${fmt(r.fastestPeerLoadMs)} ms` : ', no peer loaded it');
  for (const [size, style] of groups) {
    const r = ours(size, style), label = `${SIZES[size].label} ${style}`;
    if (size === '1crn')
      judge(`${label}: first frame < 100 ms and before the fastest peer`, r,
            () => r.firstFrameMs < 100 && r.loadRatio < 1, () => `${fmt(r.firstFrameMs)} ms${against(r)}`);
    if (size === '1m')
      judge(`${label}: loaded (first frame) < 3 s and before the fastest peer`, r,
            () => r.firstFrameMs < 3000 && (r.loadRatio == null || r.loadRatio < 1), () => `${fmt(r.firstFrameMs)} ms${against(r)}`);
    if (size === 'x3d100k' && style === 'protos')
      judge(`${label}: 100,000 per-atom ProtoInstances loaded < 3 s`, r, () => r.firstFrameMs < 3000,
            () => `${fmt(r.firstFrameMs)} ms; X_ITE: ${peer(size, style)?.status ?? 'not run'}`);
    if (r && r.status === 'ok' && r.fastestPeerFps == null)
      out.push({ target: `${label}: rotation fps at least the fastest peer's`, status: 'not measured (no peer fps in this run)',
                 detail: `${fmtFps(r.fps)} fps` });
    else judge(`${label}: rotation fps at least the fastest peer's`, r,
          () => r.fpsRatio >= 1,
          () => `${fmtFps(r.fps)} fps, fastest peer ${fmtFps(r.fastestPeerFps)} fps, ratio ${fmt(r.fpsRatio, 2)}`);
  }
  const mem = rows.filter((r) => r.viewer === 'ours' && r.memory?.viewerPerAtom != null && r.atoms >= 10000);
  out.push({ target: 'bytes of memory per atom reported', status: mem.length ? 'met' : 'not measured',
             detail: mem.map((r) => `${SIZES[r.size].label} ${r.style}: ${fmt(r.memory.viewerPerAtom)} B/atom`).join('; ') });
  return out;
}

async function main() {
  const opts = parseArgs(process.argv.slice(2));
  runCase.linesFallback = opts.linesFallback;
  const t0 = Date.now();
  const manifest = makeData();
  const { site, versions } = assembleSite(manifest, opts.site ? { site: opts.site } : {});
  const server = await startServer({ root: site });
  const cases = planCases(opts);
  const results = [];
  console.error(`benchmark: ${cases.length} cases, site ${site}, ${server.url}`);
  try {
    for (const [i, c] of cases.entries()) {
      console.error(`[${i + 1}/${cases.length}] ${c.size} ${c.style} ${c.viewer}`);
      // X_ITE: 100,000 atoms are ten times the work of 10,000; when those were already over the
      // limit, say so instead of spending another limit to learn it again.
      const smaller = c.size === 'x3d100k' &&
        results.find((r) => r.size === 'x3d10k' && r.style === c.style && r.viewer === c.viewer);
      if (smaller && smaller.status === 'did not load') {
        const file = manifest.files[`x3d100k-${c.style}`];
        results.push({ ...c, file: file.file, atoms: file.atoms, status: 'did not load',
                       error: `not run: 10,000 already over ${smaller.loadLimitMs / 1000} s`, caseMs: 0 });
        console.error('  -> did not load (not run: 10,000 were already over the limit)');
        continue;
      }
      const broken = results.find((r) => r.viewer === c.viewer && r.status === 'unavailable');
      if (broken) {  // the page itself is missing something: it will not appear mid-run
        const file = manifest.files[SIZES[c.size].styles === 'x3d' ? `${c.size}-${c.style}` : c.size];
        results.push({ ...c, file: file.file, atoms: file.atoms, status: 'unavailable', error: broken.error, caseMs: 0 });
        console.error(`  -> unavailable (${broken.error})`);
        continue;
      }
      const r = await runCase({ url: server.url, ...c, manifest, rotateMs: opts.rotateMs,
                                log: (m) => console.error(m) });
      console.error(`  -> ${r.status} first frame ${fmt(r.firstFrameMs)} ms, ${fmtFps(r.fps)} fps` +
                    `${r.error ? `, ${r.error}` : ''} (${(r.caseMs / 1000).toFixed(1)} s)`);
      results.push(r);
      // Kept after every case, so an interrupted run still leaves its figures.
      mkdirSync(path.dirname(opts.out), { recursive: true });
      writeFileSync(`${opts.out}.partial`, JSON.stringify({ versions, files: manifest.files, results }, null, 1));
    }
  } finally {
    await server.stop();
  }
  const rows = summarize(results);
  const report = { date: new Date().toISOString(), durationMs: Date.now() - t0,
                   machine: 'headless Chromium, SwiftShader WebGL, 800x600 view',
                   versions, options: { ...opts, out: undefined }, files: manifest.files, results: rows };
  mkdirSync(path.dirname(opts.out), { recursive: true });
  writeFileSync(opts.out, JSON.stringify(report, null, 1));
  report.targets = targets(rows);
  writeFileSync(opts.out, JSON.stringify(report, null, 1));
  console.log(table(rows));
  if (rows.some((r) => r.fpsCapped))
    console.log('* fewer than 3 frames in the rotation window: frames over the whole window (a frame can take longer than the window)');
  console.log('\nTargets, judged on this run:');
  for (const t of report.targets) console.log(`  ${t.status.padEnd(10)} ${t.target}${t.detail ? `: ${t.detail}` : ''}`);
  rmSync(`${opts.out}.partial`, { force: true });
  console.log(`\n${rows.length} cases in ${((Date.now() - t0) / 60000).toFixed(1)} min; JSON: ${path.relative(process.cwd(), opts.out)}`);
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  main().catch((error) => { console.error(error); process.exit(1); });
}

// The benchmark pages work (not how fast: speed goes only into tests/browser/bench/run.js's
// output). Opens the benchmark for 1CRN with our viewer and with NGL, through the same code the
// benchmark runs, and checks that each produces well-formed figures for the right molecule.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { startServer, repoRoot, dataDir } from './harness.js';
import { makeData } from './bench/make_data.js';
import { assembleSite, runCase } from './bench/run.js';

const benchData = path.join(repoRoot, 'build/bench/test-data');
const site = path.join(repoRoot, 'build/bench/test-site');
// Atoms of 1CRN counted from the file itself, not from any viewer.
const crnAtoms = readFileSync(path.join(dataDir, 'pdb/1CRN.pdb'), 'latin1').split('\n')
  .filter((line) => /^(ATOM  |HETATM)/.test(line)).length;

let server, manifest;
before(async () => {
  manifest = makeData({ out: benchData, only: ['1crn'] });
  assembleSite(manifest, { site, dataDir: benchData });
  server = await startServer({ root: site });
});
after(async () => { await server?.stop(); });

function assertWellFormed(r) {
  assert.equal(r.status, 'ok', `${r.viewer}: ${r.status} ${r.error ?? ''}`);
  assert.equal(r.atoms, crnAtoms);
  assert.equal(r.viewerAtoms, crnAtoms, `${r.viewer} counted ${r.viewerAtoms} atoms`);
  assert.ok(Number.isFinite(r.firstFrameMs) && r.firstFrameMs > 0, `firstFrameMs ${r.firstFrameMs}`);
  assert.equal(r.finished, true, 'the first frame was read back from the GPU');
  assert.ok(Number.isInteger(r.frames) && r.frames >= 1, `frames ${r.frames}`);
  assert.ok(Number.isFinite(r.fps) && r.fps > 0, `fps ${r.fps}`);
  assert.ok(Math.abs(r.fps - r.frames / (r.rotateMs / 1000)) < 1e-6 * r.fps, 'fps is frames over time');
  assert.ok(r.rotateMs > 0 && r.rotateMs <= r.phaseMs.rotate, `rotation window ${r.rotateMs} ms`);
  assert.ok(r.litFraction > 0.001 && r.litFraction < 0.999, `lit fraction ${r.litFraction}`);
  assert.ok(Number.isFinite(r.memory.before.rss) && r.memory.before.rss > 0);
  assert.ok(Number.isFinite(r.memory.after.heapUsed) && r.memory.after.heapUsed > 0);
}

const run = (viewer) => runCase({ url: server.url, viewer, size: '1crn', style: 'ball-and-stick',
                                  manifest, rotateMs: 1000 });

test('NGL benchmark page gives well-formed figures for 1CRN', { timeout: 180000 }, async () => {
  assertWellFormed(await run('ngl'));
});

test('our benchmark page gives well-formed figures for 1CRN', { timeout: 180000 }, async (t) => {
  const r = await run('ours');
  if (r.status === 'unavailable' && /not built yet/.test(r.error)) {
    t.skip(`our viewer is not on the page yet: ${r.error}`);
    return;
  }
  assertWellFormed(r);
  assert.ok(Number.isFinite(r.viewerFirstFrameMs) && r.viewerFirstFrameMs > 0,
            `stats().firstFrameMs ${r.viewerFirstFrameMs}`);
  assert.ok(r.viewerFirstFrameMs <= r.firstFrameMs, 'the viewer\'s own first frame is inside the measured one');
  assert.equal(r.viewerStats.file, '1CRN.pdb');
});

// The page's URL parameters: ?src=FILE beside the page, ?pdb=ID from the RCSB (this machine is
// offline: the page must say it could not reach it), ?style=NAME. Every one ends, in success or
// failure, with the status and progress said and nothing left "loading".
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startServer, launchBrowser, openPage } from './harness.js';

let server, browser;
before(async () => { server = await startServer(); browser = await launchBrowser(); });
after(async () => { await browser?.close(); await server?.stop(); });

// Opens the page at `query` and waits until its first load has ended, either way.
async function open(query) {
  const { page, errors } = await openPage(browser.context, `${server.url}/${query}`);
  await page.waitForFunction(() => window.shaderx3d && (window.shaderx3d.ready === false ||
    document.body.dataset.loaded || !document.getElementById('error').hidden), null, { timeout: 90000 });
  const state = await page.evaluate(() => ({
    status: document.getElementById('status').textContent,
    error: document.getElementById('error').hidden ? null : document.getElementById('error-text').textContent,
    progressHidden: document.getElementById('progress').hidden,
    file: window.viewer?.stats().file,
    hint: document.getElementById('drop-hint').dataset.state,
  }));
  return { page, errors, state };
}

test('?src=MISSING ends with a clear message, not "loading" forever', async () => {
  const { page, state } = await open('?src=MISSING.pdb');
  assert.equal(state.status, 'Could not load MISSING.pdb; nothing is shown.');
  assert.match(state.error, /^Could not load MISSING\.pdb: HTTP 404 Not Found$/);
  assert.equal(state.progressHidden, true);
  assert.equal(state.file, '');
  assert.equal(state.hint, 'idle', 'the drop hint stays until a file loads');
  assert.ok(await page.locator('#drop-hint').isVisible());
  await page.close();
});

test('?src=FILE loads that file and the drop hint goes', async () => {
  const { page, state, errors } = await open('?src=data/caffeine.cml');
  assert.equal(state.file, 'caffeine.cml');
  assert.match(state.status, /^caffeine\.cml: 24 atoms, 25 bonds/);
  assert.equal(state.error, null);
  assert.equal(state.hint, 'off');
  assert.equal(await page.locator('#drop-hint').isVisible(), false);
  assert.deepEqual(errors, []);
  await page.close();
});

test('?pdb=ID offline: the page says it could not reach the RCSB', async () => {
  const { page, state } = await open('?pdb=4hhb');
  assert.match(state.error, /^Could not load 4HHB\.cif: could not reach the RCSB \(https:\/\/files\.rcsb\.org\/download\/4HHB\.cif\)/);
  assert.equal(state.status, 'Could not load 4HHB.cif; nothing is shown.');
  assert.equal(state.progressHidden, true);
  await page.close();
  const bad = await open('?pdb=hemoglobin');
  assert.match(bad.state.error, /"hemoglobin" is not a PDB ID/);
  await bad.page.close();
});

test('?style=NAME sets the style; a wrong name lists the styles', async () => {
  const { page, state, errors } = await open('?style=spacefill');
  assert.equal(state.file, '1crn.pdb');
  assert.equal(await page.evaluate(() => window.viewer.style), 'spacefill');
  assert.equal(await page.locator('#style').inputValue(), 'spacefill');
  assert.deepEqual(errors, []);
  await page.close();
  const bad = await open('?style=plaid');
  const styles = await bad.page.evaluate(() => window.viewer.styles());
  await bad.page.waitForFunction(() => document.body.dataset.loaded && !document.getElementById('error').hidden);
  const error = await bad.page.locator('#error-text').textContent();
  assert.equal(error, `?style=plaid: not a style; the styles are ${styles.join(', ')}`);
  assert.equal(await bad.page.evaluate(() => window.viewer.style), 'ball-and-stick');
  await bad.page.close();
});

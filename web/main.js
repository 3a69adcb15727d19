// The page: one Viewer on #view (window.viewer), the drop zone, file picker, ?src=URL, the
// style selector, per-element shader sliders, picking info, screenshot and downloads; ?room=NAME joins a MUSE room.
import { Viewer } from './viewer.js';
import { joinRoom } from './muse.js';

const $ = (id) => document.getElementById(id);
const status = $('status');
const errorBox = $('error');
const DEFAULT_MOLECULE = 'data/1crn.pdb';

function showError(detail) {
  // "file:line:column: what was wrong"; the molecule shown before stays on screen.
  errorBox.textContent = `Could not load ${detail.file || 'the file'}: ${detail.error}` +
    (detail.line ? `\n(line ${detail.line}${detail.column ? `, column ${detail.column}` : ''}: ${detail.message})` : '');
  errorBox.hidden = false;
  errorBox.dataset.line = detail.line || '';
  errorBox.dataset.column = detail.column || '';
}

function toHex(rgb) {
  return '#' + rgb.map((v) => Math.round(Math.min(1, Math.max(0, v)) * 255).toString(16).padStart(2, '0')).join('');
}
function fromHex(hex) {
  return [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255);
}

function buildShaderRows(viewer) {
  const rows = $('shader-rows');
  rows.textContent = '';
  // Ranges and steps are the manifest's (shaders/atom/manifest.json, through the core).
  const param = Object.fromEntries(viewer.shaderParams().map((p) => [p.name, p]));
  const slider = (cls, name) => Object.assign(document.createElement('input'), {
    type: 'range', min: param[name].min, max: param[name].max, step: param[name].step || 'any',
    value: viewer.getShaderParam(cls, name),
  });
  for (const cls of viewer.elementClasses()) {
    const tr = document.createElement('tr');
    const colour = Object.assign(document.createElement('input'), { type: 'color', value: toHex(viewer.getShaderParam(cls, 'baseColor')) });
    const phong = slider(cls, 'phongN');
    const transparency = slider(cls, 'transparency');
    for (const [input, param] of [[colour, 'baseColor'], [phong, 'phongN'], [transparency, 'transparency']]) {
      input.dataset.class = cls;
      input.dataset.param = param;
      input.title = `${cls} ${param}`;
      input.setAttribute('aria-label', `${cls} ${param}`);
      input.addEventListener('input', () => {
        viewer.setShaderParam(cls, param, param === 'baseColor' ? fromHex(input.value) : Number(input.value));
      });
    }
    const name = document.createElement('td');
    name.textContent = cls;
    tr.append(name);
    for (const input of [colour, phong, transparency]) {
      const td = document.createElement('td');
      td.append(input);
      tr.append(td);
    }
    rows.append(tr);
  }
  // Changes made elsewhere (a MUSE room, a script) move the sliders too.
  viewer.addEventListener('shaderparam', ({ detail: { elementClass, name, value } }) => {
    const input = document.querySelector(`input[data-class="${elementClass}"][data-param="${name}"]`);
    if (input) input.value = name === 'baseColor' ? toHex(value) : value;
  });
}

function showAtom(atom) {
  $('info-empty').hidden = !!atom;
  $('info-fields').hidden = !atom;
  if (!atom) return;
  const set = (field, text) => { document.querySelector(`[data-field="${field}"]`).textContent = text; };
  if (atom.kind === 'shape') {  // an X3D scene: the shape instance that was hit
    set('element', atom.elementClass || '–');
    set('name', atom.def || '–');
    set('residue', atom.prototype || '–');
    set('chain', '–');
    set('serial', atom.line ? `line ${atom.line}` : '–');
    set('coords', `${atom.x.toFixed(3)} ${atom.y.toFixed(3)} ${atom.z.toFixed(3)}`);
    return;
  }
  set('element', `${atom.element} (${atom.elementName})`);
  set('name', atom.name);
  set('residue', `${atom.residue} ${atom.seq}${atom.icode}`);
  set('chain', atom.chain);
  set('serial', String(atom.serial));
  set('coords', `${atom.x.toFixed(3)} ${atom.y.toFixed(3)} ${atom.z.toFixed(3)}`);
}

function save(blob, name) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}

// Moving and adding atoms; the molecule's counts in the status line follow.
function bindEditing(viewer) {
  const moveAtoms = $('move-atoms'), addButton = $('add-atom'), element = $('add-element');
  moveAtoms.addEventListener('change', () => { viewer.moveAtoms = moveAtoms.checked; });
  viewer.addEventListener('pick', (e) => { addButton.disabled = !e.detail || e.detail.kind === 'shape'; });
  viewer.addEventListener('load', () => { addButton.disabled = true; });
  addButton.addEventListener('click', () => {
    const anchor = viewer.picked;
    if (!anchor || anchor.kind === 'shape') return;
    try {
      const added = viewer.addAtom(element.value, { bondTo: anchor.index });
      viewer.select(added.atom);
    } catch (error) {
      status.textContent = `Could not add the atom: ${error.message}`;
    }
  });
  viewer.addEventListener('edit', (e) => {
    const s = viewer.stats();
    const what = e.detail.op === 'add' ? `added ${viewer.atom(e.detail.atom).name}` : `moved ${viewer.atom(e.detail.atom).name}`;
    status.textContent = `${s.file}: ${s.atoms} atoms, ${s.bonds} bonds (edited: ${what})`;
    if (viewer.picked && viewer.picked.index === e.detail.atom) showAtom(viewer.picked);
  });
}

// What the core reads (base/file_kinds.h): a plain extension, its .gz, or X3D's compressed ones.
function acceptedNames(viewer) {
  const { plain, compressed } = viewer.fileExtensions();
  const test = (name) => {
    const n = name.toLowerCase().replace(/\.gz$/, '');
    return [...plain, ...compressed].some((e) => n.endsWith(e));
  };
  const words = `${plain.join(' ')}, or ${compressed.join(' ')}`;
  return { test, words, accept: [...plain, ...compressed].join(',') };
}

async function start() {
  const canvas = $('view');
  const viewer = await Viewer.create(canvas);
  window.viewer = viewer;
  // viewer.core changes when a failed core is replaced (viewer.js, replaceCore).
  window.shaderx3d = { get core() { return viewer.core; }, ready: true, version: viewer.version };

  viewer.addEventListener('load', (e) => {
    const s = e.detail;
    errorBox.hidden = true;
    status.textContent = s.kind === 'scene'
      ? `${s.file}: ${s.shapes} shapes in ${s.batches} draws, first frame ${s.firstFrameMs.toFixed(0)} ms`
      : `${s.file}: ${s.atoms} atoms, ${s.bonds} bonds, first frame ${s.firstFrameMs.toFixed(0)} ms`;
    if (s.messages?.length) status.title = s.messages.join('\n');
    // Models or records not shown are said, not dropped silently.
    if (s.modelsInFile > 1) status.textContent += ` (model 1 of ${s.modelsInFile} shown)`;
    showAtom(null);
    document.body.dataset.loaded = s.file;
  });
  viewer.addEventListener('error', (e) => showError(e.detail));
  viewer.addEventListener('pick', (e) => showAtom(e.detail));
  const progress = $('progress');
  viewer.addEventListener('progress', (e) => {
    const { phase, loaded, total, name } = e.detail;
    progress.hidden = phase === 'done';
    $('progress-bar').value = total ? loaded / total : 0;
    $('progress-text').textContent = phase === 'download'
      ? `${name}: ${(loaded / 1e6).toFixed(1)}${total ? ` of ${(total / 1e6).toFixed(1)}` : ''} MB`
      : `${name}: reading…`;
  });

  buildShaderRows(viewer);
  bindEditing(viewer);
  const styleSelect = $('style');
  styleSelect.replaceChildren(...viewer.styles().map((s) => new Option(s, s)));
  styleSelect.addEventListener('change', () => viewer.setStyle(styleSelect.value));
  viewer.addEventListener('style', (e) => { styleSelect.value = e.detail; });
  $('reset').addEventListener('click', () => viewer.resetView());
  $('fit').addEventListener('click', () => viewer.fit());
  $('screenshot').addEventListener('click', async () => {
    save(await viewer.screenshot(), `${(viewer.stats().file || 'view').replace(/\.[^.]*$/, '')}.png`);
  });
  for (const button of document.querySelectorAll('[data-download]')) {
    button.addEventListener('click', async () => {
      const format = button.dataset.download;
      try {
        const base = (viewer.stats().file || 'scene').replace(/(\.gz)?$/i, '').replace(/\.[^.]*$/, '');
        save(await viewer.exportBlob(format), `${base}.${format}`);
      } catch (error) {
        showError({ error: error.message, file: viewer.stats().file });
      }
    });
  }

  const accepted = acceptedNames(viewer);
  $('file').accept = accepted.accept;
  $('drop-hint').textContent = `Drop a molecule or X3D file (${accepted.words})`;
  const openFile = async (file) => {
    if (!accepted.test(file.name)) {
      showError({ file: file.name, error: `not a molecule or X3D file (${accepted.words})` });
      return;
    }
    status.textContent = `Reading ${file.name}…`;
    await new Promise(requestAnimationFrame);  // let the status paint before parsing
    await viewer.load(file, { name: file.name });
  };
  $('file').addEventListener('change', (e) => { if (e.target.files[0]) openFile(e.target.files[0]); });

  // The whole page (or the element marked data-dropzone) accepts a dropped file.
  const zone = document.querySelector('[data-dropzone]') || document.body;
  let depth = 0;
  zone.addEventListener('dragenter', (e) => { e.preventDefault(); depth++; $('drop-hint').hidden = false; });
  zone.addEventListener('dragover', (e) => { e.preventDefault(); if (e.dataTransfer) e.dataTransfer.dropEffect = 'copy'; });
  zone.addEventListener('dragleave', () => { if (--depth <= 0) { depth = 0; $('drop-hint').hidden = true; } });
  zone.addEventListener('drop', (e) => {
    e.preventDefault();
    depth = 0;
    $('drop-hint').hidden = true;
    const file = e.dataTransfer?.files?.[0];
    if (file) openFile(file);
  });

  const params = new URLSearchParams(location.search);
  const src = params.get('src');
  status.textContent = `Core ${viewer.version}: loading ${src || DEFAULT_MOLECULE}…`;
  await viewer.load(src || DEFAULT_MOLECULE);
  // ?room=NAME: share this view with everyone else on the same page and room (MUSE).
  const roomName = params.get('room');
  if (roomName) {
    const room = joinRoom(viewer, roomName);
    window.room = room;
    const roomStatus = document.createElement('span');
    roomStatus.id = 'room-status';
    status.after(roomStatus);
    room.addEventListener('members', (e) => { roomStatus.textContent = ` Room ${roomName}: ${e.detail} here.`; });
    room.addEventListener('error', (e) => { roomStatus.textContent = ` Room ${roomName}: ${e.detail}`; });
    room.addEventListener('close', () => { roomStatus.textContent = ` Room ${roomName}: disconnected.`; });
  }
}

start().catch((error) => {
  status.textContent = `Error: ${error.message}`;
  window.shaderx3d = { ready: false, error: String(error.message || error) };
  console.error(error);
});

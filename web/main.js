// The page: one Viewer on #view (window.viewer), the drop zone, file picker, the style
// selector, per-element shader sliders, picking info, spin, full screen, PNG and downloads, the
// keyboard (keys.js), a live text summary for screen readers (summary.js), a phone drawer;
// URL parameters ?src=FILE (beside the page), ?pdb=ID (from the RCSB), ?style=NAME, ?color=SCHEME,
// ?select=QUERY highlights a selection, ?room=NAME joins a MUSE room, and ?empty opens on no
// molecule (the benchmark's cold viewer).
import { Viewer } from './viewer.js';
import { joinRoom } from './muse.js';
import { bindViewKeys, KEYS_HELP } from './keys.js';
import { safeMessage } from './messages.js';
import { describeShown, describePick } from './summary.js';
import { mountShaderPanel } from './shader_panel.js';
import { mountSelectionPanel } from './selection_panel.js';

const $ = (id) => document.getElementById(id);
const status = $('status');
const DEFAULT_MOLECULE = 'data/1crn.pdb';


// One error at a time, in #error, until dismissed or the next file loads.
function showError(text) {
  $('error-text').textContent = text;
  $('error').hidden = false;
}
function hideError() { $('error').hidden = true; }

// A load that failed: "file:line:column: what was wrong" once (the core's message already
// starts with the file), escaped (messages.js); the molecule shown before stays, and the status
// line says which file failed and what is still shown.
function loadFailed(viewer, detail) {
  const file = detail.file || 'the file';
  const error = safeMessage(detail.error);
  showError(`Could not load ${error.startsWith(`${file}:`) ? error : `${file}: ${error}`}`);
  $('error').dataset.line = detail.line || '';
  $('error').dataset.column = detail.column || '';
  $('progress').hidden = true;
  const shown = viewer.stats().file;
  status.textContent = shown ? `Could not load ${file}; still showing ${shown}.` : `Could not load ${file}; nothing is shown.`;
  status.title = '';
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

// The "Picked atom" panel and the live region's last sentence; null clears both.
function showAtom(atom) {
  $('info-empty').hidden = !!atom;
  $('info-fields').hidden = !atom;
  $('summary-pick').textContent = describePick(atom);
  if (!atom) return;
  const set = (field, text) => { document.querySelector(`[data-field="${field}"]`).textContent = text; };
  set('coords', `${atom.x.toFixed(3)} ${atom.y.toFixed(3)} ${atom.z.toFixed(3)}`);
  // The list's labels are an atom's, or a shape's when an X3D scene's shape was hit.
  const shape = atom.kind === 'shape';
  for (const [field, atomLabel, shapeLabel] of PICK_LABELS) {
    const dd = document.querySelector(`[data-field="${field}"]`);
    dd.previousElementSibling.textContent = shape ? shapeLabel : atomLabel;
    dd.hidden = dd.previousElementSibling.hidden = shape && !shapeLabel;
  }
  if (shape) {  // the shape instance that was hit: what it draws, its DEF, its line
    set('element', atom.type || 'Shape');
    set('name', atom.geometry || '–');
    set('residue', atom.def || '–');
    set('chain', atom.prototype ? `${atom.prototype}${atom.elementClass ? ` (${atom.elementClass})` : ''}` : '–');
    set('serial', atom.line ? String(atom.line) : '–');
    return;
  }
  set('element', `${atom.element} (${atom.elementName})`);
  set('name', atom.name);
  set('residue', `${atom.residue} ${atom.seq}${atom.icode}`);
  set('chain', atom.chain);
  set('serial', String(atom.serial));
  set('bIso', atom.bIso.toFixed(2));
  set('occupancy', atom.occupancy.toFixed(2));
  set('altloc', atom.altloc || '–');
}

// [data-field, label for an atom, label for an X3D shape ('' hides the row)].
const PICK_LABELS = [
  ['element', 'Element', 'Type'], ['name', 'Atom', 'Geometry'], ['residue', 'Residue', 'DEF'],
  ['chain', 'Chain', 'Prototype'], ['serial', 'Serial', 'Line'], ['coords', 'x y z (Å)', 'x y z'],
  ['bIso', 'B-factor (Å²)', ''], ['occupancy', 'Occupancy', ''], ['altloc', 'Altloc', ''],
];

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
    const d = e.detail, s = viewer.stats();
    const name = (i) => viewer.atom(i)?.name ?? `atom ${i}`;
    const what = d.op === 'add' ? `added ${name(d.atom)}`
      : d.op === 'move' ? `moved ${name(d.atom)}`
      : d.op === 'delete' ? `deleted ${d.count} atoms (${d.query})`
      : d.op === 'fragment' ? `added ${d.name}, ${d.count} atoms`
      : `${d.op} of a ${d.kind}`;
    status.textContent = `${s.file}: ${s.atoms} atoms, ${s.bonds} bonds (edited: ${what})`;
    if (viewer.picked && viewer.picked.index === d.atom) showAtom(viewer.picked);
    if (d.op !== 'move') $('summary-shown').textContent = describeShown(viewer);
  });

  // Fragments bonded to the picked atom, delete, undo and redo (buttons and Ctrl+Z,
  // Ctrl+Shift+Z or Ctrl+Y anywhere but in a text field), and measurements of the last picks.
  const fragment = $('add-fragment-name'), addFragment = $('add-fragment'), remove = $('delete-picked');
  fragment.replaceChildren(...viewer.fragmentNames().map((n) => new Option(n, n)));
  const picks = [];
  const measure = $('measure'), measured = $('measure-text');
  viewer.addEventListener('pick', (e) => {
    const atom = e.detail && e.detail.kind !== 'shape' ? e.detail : null;
    addFragment.disabled = remove.disabled = !atom;
    // The atoms picked since the last click on nothing (or edit that moved indices), at most 4.
    if (atom) { picks.push(atom.index); if (picks.length > 4) picks.shift(); } else picks.length = 0;
    measure.disabled = picks.length < 2;
  });
  viewer.addEventListener('edit', (e) => { if (e.detail.op !== 'move') { picks.length = 0; measure.disabled = true; } });
  viewer.addEventListener('load', () => { picks.length = 0; measure.disabled = true; });
  const report = (r, what) => { if (!r.ok) status.textContent = `Could not ${what}: ${r.error}`; };
  addFragment.addEventListener('click', () => {
    if (viewer.picked) report(viewer.addFragment(fragment.value, { bondTo: viewer.picked.index }), `add ${fragment.value}`);
  });
  remove.addEventListener('click', () => {
    const a = viewer.picked;
    if (a) report(viewer.deleteAtoms(`serial ${a.serial} and model ${a.model}`), 'delete the atom');
  });
  const undo = () => report(viewer.undo(), 'undo'), redo = () => report(viewer.redo(), 'redo');
  $('undo').addEventListener('click', undo);
  $('redo').addEventListener('click', redo);
  document.addEventListener('keydown', (e) => {
    if (!(e.ctrlKey || e.metaKey) || e.target.closest?.('input[type="text"], textarea')) return;
    const key = e.key.toLowerCase();
    if (key === 'z' && !e.shiftKey) { e.preventDefault(); undo(); }
    else if ((key === 'z' && e.shiftKey) || key === 'y') { e.preventDefault(); redo(); }
  });
  // A measurement is drawn in the view with its value and listed here, each removable.
  const list = $('measure-list');
  const listMeasurements = () => {
    list.replaceChildren(...viewer.annotations().filter((m) => m.kind === 'measure').map((m) => {
      const names = m.atoms.map((i) => { const a = viewer.atom(i); return a ? `${a.residue}${a.seq} ${a.name}` : `#${i}`; }).join(' – ');
      const item = document.createElement('li');
      const drop = Object.assign(document.createElement('button'), { type: 'button', textContent: '×' });
      drop.setAttribute('aria-label', `Remove the measurement ${names}`);
      drop.addEventListener('click', () => viewer.removeAnnotation(m.id));
      item.append(`${names}: ${m.text} `, drop);
      return item;
    }));
  };
  viewer.addEventListener('annotation', listMeasurements);
  viewer.addEventListener('edit', listMeasurements);
  viewer.addEventListener('load', listMeasurements);
  measure.addEventListener('click', () => {
    const atoms = picks.slice(-Math.min(picks.length, 4));
    const r = viewer.addMeasurement(...atoms);
    const names = atoms.map((i) => { const a = viewer.atom(i); return `${a.residue}${a.seq} ${a.name}`; }).join(' – ');
    measured.textContent = r.ok ? `${names}: ${r.value.toFixed(r.unit === 'Å' ? 3 : 1)} ${r.unit}` : r.error;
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

// Spin, full screen, PNG at 1x/2x/4x and the downloads.
function bindTools(viewer) {
  const spin = $('spin');
  spin.addEventListener('click', () => {
    const on = spin.getAttribute('aria-pressed') !== 'true';
    spin.setAttribute('aria-pressed', String(on));
    viewer.spin(on ? 1 : 0);
  });
  const full = $('fullscreen'), stage = $('stage');
  full.addEventListener('click', async () => {
    try {
      if (document.fullscreenElement) await document.exitFullscreen();
      else await stage.requestFullscreen();
    } catch (error) {
      showError(`Full screen is not available here: ${error.message}`);
    }
  });
  $('exit-fullscreen').addEventListener('click', () => document.exitFullscreen().catch(() => {}));
  document.addEventListener('fullscreenchange', () => {
    full.setAttribute('aria-pressed', String(document.fullscreenElement === stage));
    if (!document.fullscreenElement) full.focus({ preventScroll: true });
  });
  const base = () => (viewer.stats().file || 'view').replace(/(\.gz)?$/i, '').replace(/\.[^.]*$/, '');
  $('screenshot').addEventListener('click', async () => {
    const scale = Number($('png-scale').value);
    try {
      save(await viewer.screenshot({ scale }), `${base()}${scale > 1 ? `@${scale}x` : ''}.png`);
    } catch (error) {
      showError(`Could not make the PNG: ${error.message}`);
    }
  });
  for (const button of document.querySelectorAll('[data-download]')) {
    button.addEventListener('click', async () => {
      const format = button.dataset.download;
      try {
        save(await viewer.exportBlob(format), `${base()}.${format}`);
      } catch (error) {
        showError(`Could not write ${format.toUpperCase()}: ${safeMessage(error.message)}`);
      }
    });
  }
}

// The phone drawer: the Panel button opens and closes it; Esc in it closes it.
function bindDrawer() {
  const toggle = $('panel-toggle');
  const set = (open) => {
    document.body.classList.toggle('panel-open', open);
    toggle.setAttribute('aria-expanded', String(open));
  };
  toggle.addEventListener('click', () => set(toggle.getAttribute('aria-expanded') !== 'true'));
  $('panel').addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && toggle.getAttribute('aria-expanded') === 'true') { set(false); toggle.focus(); }
  });
}

// ?pdb=ID: the entry's mmCIF from the RCSB. A fetch that fails never got an answer: offline, or
// refused by this server's Content-Security-Policy (which a 'securitypolicyviolation' says).
async function fetchFromRcsb(viewer, id) {
  if (!/^[0-9][A-Za-z0-9]{3}$/.test(id)) {
    throw new Error(`"${id}" is not a PDB ID (four characters, the first a digit, such as 4HHB)`);
  }
  // Where ?pdb=ID comes from: the RCSB's mmCIF download of an entry (base/remote_sources.h).
  const url = `${viewer.core.rcsbDownload()}${id.toUpperCase()}.cif`;
  let blocked = false;
  const onViolation = (e) => { if (String(e.blockedURI).startsWith(new URL(RCSB_DOWNLOAD).origin)) blocked = true; };
  document.addEventListener('securitypolicyviolation', onViolation);
  let response;
  try {
    response = await fetch(url);
  } catch {
    await new Promise((resolve) => setTimeout(resolve, 0));  // the violation event comes after
    throw new Error(`could not reach the RCSB (${url}): ${blocked
      ? "this server's Content-Security-Policy does not allow it"
      : 'the network is offline or the site is blocked'}`);
  } finally {
    document.removeEventListener('securitypolicyviolation', onViolation);
  }
  if (response.status === 404) throw new Error(`the RCSB has no entry ${id.toUpperCase()} (${url}: HTTP 404)`);
  if (!response.ok) throw new Error(`the RCSB answered HTTP ${response.status} for ${url}`);
  return new Uint8Array(await response.arrayBuffer());
}

async function start() {
  const canvas = $('view');
  const viewer = await Viewer.create(canvas);
  window.viewer = viewer;
  // viewer.core changes when a failed core is replaced (viewer.js, replaceCore).
  window.shaderx3d = { get core() { return viewer.core; }, ready: true, version: viewer.version };

  const hint = $('drop-hint');
  let hintAfterDrag = 'idle';  // 'off' once a file of the user's has loaded
  let defaultLoading = false;
  viewer.addEventListener('load', (e) => {
    const s = e.detail;
    hideError();
    $('progress').hidden = true;
    status.textContent = s.kind === 'scene'
      ? `${s.file}: ${s.shapes} shapes in ${s.batches} draws, first frame ${s.firstFrameMs.toFixed(0)} ms`
      : `${s.file}: ${s.atoms} atoms, ${s.bonds} bonds, first frame ${s.firstFrameMs.toFixed(0)} ms`;
    status.title = s.messages?.length ? s.messages.join('\n') : '';
    // Models or records not shown are said, not dropped silently.
    if (s.modelsInFile > 1) status.textContent += ` (model 1 of ${s.modelsInFile} shown)`;
    showAtom(null);
    $('summary-shown').textContent = describeShown(viewer);
    canvas.setAttribute('aria-label', `Molecule view: ${s.file}`);
    if (!defaultLoading) hint.dataset.state = hintAfterDrag = 'off';
    document.body.dataset.loaded = s.file;
  });
  viewer.addEventListener('error', (e) => loadFailed(viewer, e.detail));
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
  $('error-close').addEventListener('click', () => { hideError(); canvas.focus(); });

  buildShaderRows(viewer);
  mountShaderPanel(viewer, $('shader-panel'));
  const selection = mountSelectionPanel(viewer, $('selection-panel'));
  bindEditing(viewer);
  bindTools(viewer);
  bindDrawer();
  bindViewKeys(viewer, canvas);
  // A click or touch on the view gives it the keyboard too (the viewer cancels pointerdown,
  // which would otherwise keep the focus where it was).
  canvas.addEventListener('pointerdown', () => canvas.focus({ preventScroll: true }));
  $('view-keys').textContent = `With the view focused: ${KEYS_HELP}`;
  const styleSelect = $('style');
  styleSelect.replaceChildren(...viewer.styles().map((s) => new Option(s, s)));
  styleSelect.addEventListener('change', () => viewer.setStyle(styleSelect.value));
  viewer.addEventListener('style', (e) => { styleSelect.value = e.detail; });
  viewer.addEventListener('load', () => { styleSelect.value = viewer.style; });  // a file's default
  viewer.addEventListener('visibility', () => { $('summary-shown').textContent = describeShown(viewer); });
  // The cartoon's and surface's opacity, shown while one of them is the style.
  const opacity = $('mesh-opacity'), opacityLabel = $('mesh-opacity-label');
  const meshStyle = () => { opacityLabel.hidden = !['cartoon', 'surface'].includes(viewer.style); };
  opacity.addEventListener('input', () => viewer.setMeshOpacity(Number(opacity.value)));
  viewer.addEventListener('style', meshStyle);
  viewer.addEventListener('load', meshStyle);
  // Colour schemes over the whole molecule (a selection's own colour: the selection panel).
  const colorSelect = $('color');
  colorSelect.replaceChildren(...viewer.colorSchemes().map((c) => new Option(c.label, c.name)));
  colorSelect.addEventListener('change', () => viewer.color('all', colorSelect.value));
  viewer.addEventListener('color', (e) => {
    const steps = e.detail.steps || [[e.detail.query, e.detail.what]];
    const whole = [...steps].reverse().find(([q]) => q === 'all');
    colorSelect.value = whole && viewer.colorSchemes().some((c) => c.name === whole[1]) ? whole[1] : 'element';
  });
  viewer.addEventListener('load', () => { colorSelect.value = 'element'; });
  // Styles, element shaders and selections are a molecule's: over an X3D scene (whose own
  // shapes and shaders draw it) they are off, and say why.
  viewer.addEventListener('load', (e) => {
    const scene = e.detail.kind === 'scene';
    for (const id of ['style', 'color', 'shaders', 'shader-panel', 'selection-panel']) {
      const node = $(id);
      node.toggleAttribute('inert', scene);
      node.classList.toggle('off', scene);
      node.title = scene ? 'An X3D scene draws itself: styles and shaders apply to molecules' : '';
    }
  });
  $('reset').addEventListener('click', () => viewer.resetView());
  $('fit').addEventListener('click', () => viewer.fit());

  const accepted = acceptedNames(viewer);
  $('file').accept = accepted.accept;
  $('drop-hint-drag').textContent = `Drop a molecule or X3D file (${accepted.words})`;
  const openFile = async (file) => {
    if (!accepted.test(file.name)) {
      loadFailed(viewer, { file: file.name, error: `not a molecule or X3D file (${accepted.words})` });
      return;
    }
    status.textContent = `Reading ${file.name}…`;
    await new Promise(requestAnimationFrame);  // let the status paint before parsing
    await viewer.load(file, { name: file.name });
  };
  $('open').addEventListener('click', () => $('file').click());
  $('file').addEventListener('change', (e) => {
    const file = e.target.files[0];
    e.target.value = '';  // the same file chosen again is a change too
    if (file) openFile(file);
  });

  // The whole page (or the element marked data-dropzone) accepts a dropped file.
  const zone = document.querySelector('[data-dropzone]') || document.body;
  let depth = 0;
  zone.addEventListener('dragenter', (e) => { e.preventDefault(); depth++; hint.dataset.state = 'drag'; });
  zone.addEventListener('dragover', (e) => { e.preventDefault(); if (e.dataTransfer) e.dataTransfer.dropEffect = 'copy'; });
  zone.addEventListener('dragleave', () => { if (--depth <= 0) { depth = 0; hint.dataset.state = hintAfterDrag; } });
  zone.addEventListener('drop', (e) => {
    e.preventDefault();
    depth = 0;
    hint.dataset.state = hintAfterDrag;
    const file = e.dataTransfer?.files?.[0];
    if (file) openFile(file);
  });

  const params = new URLSearchParams(location.search);
  // The style is set before the first load (its first frame has it); a wrong name is said
  // after it, which would hide an error shown before.
  const style = params.get('style');
  let styleError = null;
  if (style) {
    try {
      viewer.setStyle(style);
    } catch {
      styleError = `?style=${safeMessage(style)}: not a style; the styles are ${viewer.styles().join(', ')}`;
    }
  }
  const src = params.get('src'), pdb = params.get('pdb');
  if (pdb) {
    const name = `${pdb.toUpperCase()}.cif`;
    status.textContent = `Core ${viewer.version}: fetching ${name} from the RCSB…`;
    try {
      await viewer.load(await fetchFromRcsb(viewer, pdb), { name });
    } catch (error) {
      loadFailed(viewer, { file: name, error: error.message });
    }
  } else if (params.has('empty') && !src) {
    status.textContent = `Core ${viewer.version}: drop a file to begin.`;
  } else {
    status.textContent = `Core ${viewer.version}: loading ${src || DEFAULT_MOLECULE}…`;
    defaultLoading = !src;
    await viewer.load(src || DEFAULT_MOLECULE);
    defaultLoading = false;
  }
  if (styleError) showError(styleError);
  // ?color=SCHEME or a colour, over the whole molecule; a wrong one is said.
  const color = params.get('color');
  if (color) {
    const r = viewer.color('all', color);
    if (!r.ok) showError(`?color=${safeMessage(color)}: ${safeMessage(r.error)}`);
  }
  // ?select=QUERY: those atoms highlighted, as the selection panel does (its message says
  // the count, or the column where the query is wrong).
  if (params.get('select')) selection.run(params.get('select'));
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

// The JS API of Shader-X3D: one Viewer per canvas, a thin layer over the WebAssembly core
// (src/wasm/viewer.h). The page (main.js), the embeddable element (shader-x3d.js), the tests
// and the benchmarks all use this, and only this.
//
//   const viewer = await Viewer.create(canvas);
//   await viewer.load('data/1crn.pdb');                 // URL, File/Blob, ArrayBuffer, Uint8Array
//   await viewer.load(bytes, { name: '1abc.cif.gz' });   // gzip is inflated here
//   viewer.stats()       -> { file, atoms, bonds, firstFrameMs, frames, ... }
//   viewer.setStyle('spacefill')                         // ball-and-stick, spacefill, sticks, wireframe,
//                                                        //   cartoon, surface; 'auto': the file's default
//   viewer.setMeshOpacity(0.5)                           // the cartoon's or surface's opacity
//   viewer.setShaderParam('Oxygen', 'phongN', 80)        // baseColor, Ka, Kd, Ks, phongN, transparency
//   viewer.getShaderParam('Oxygen', 'phongN')
//   viewer.shaderStyles() -> [{ name, title, library }]  // the library's shaders, then loaded ones
//   viewer.setShaderStyle('Carbon', 'wood')              // target: an element class or a selection
//   viewer.setShaderStyle('resname HEM', 'metal')        //   query -> { ok, count } or { ok: false, error, column }
//   viewer.getShaderStyle('Carbon') -> 'wood'            // 'atom' is the built-in Blinn-Phong
//   viewer.setShaderParam('resname HEM', 'roughness', 0.2)  // the style's own parameters
//   viewer.styleParams('wood') -> [{ name, type, count, default, min, max, step, widget }]
//   await viewer.loadShader(text, { name, language, entry })  // Cg, HLSL or GLSL fragment stage,
//                                                        //   converted by the SLC -> { ok, name } or
//                                                        //   { ok: false, error, line, column }
//   viewer.styles(), viewer.elementClasses()             // the core's lists
//   viewer.shaderParams() -> [{ name, type, count, default, min, max, step, widget }]  // the manifest
//   viewer.fileExtensions() -> { plain: ['.pdb', ...], compressed: ['.gz', '.x3dz', ...] }
//   viewer.pick(x, y)    -> atom info or null (CSS pixels from the canvas's top left)
//   viewer.select('chain A and resi 10-20') -> { ok, count } or { ok: false, error, column }
//                                                        // highlights those atoms; clearSelection()
//   viewer.hide('water'), viewer.show('water'), viewer.show()  // show() shows every atom
//   viewer.highlight(query)                              // the same as select(query)
//   viewer.isolate('chain A'), viewer.fitTo('resname HEM')  // only those shown; the view fits them
//   viewer.color('chain A', 'bfactor'), viewer.color('all', 'chain'), viewer.color('resi 10', '#ff8000')
//   viewer.colorSchemes() -> [{ name, label }]           // element, chain, residue, bfactor, ...
//   viewer.label('name CA and resi 1-10') -> { ok, count, id }  // 3D labels; removeAnnotation(id)
//   viewer.addMeasurement(a, b[, c[, d]]) -> { ok, value, unit, id }  // drawn with its value
//   viewer.annotations() -> [{ id, kind, atoms, text }], viewer.clearAnnotations()
//   viewer.moveAtom(i, x, y, z), viewer.addAtom('O', { bondTo: i })   // edits
//   viewer.deleteAtoms('water'), viewer.addFragment('methyl', { bondTo: i }), viewer.fragmentNames()
//   viewer.undo(), viewer.redo()                         // every edit -> { ok, kind } or { ok: false, error }
//   viewer.save('pdb' | 'cif' | 'cml' | 'sdf') -> text   // a saved PDB keeps untouched records
//   viewer.measure(a, b[, c[, d]]) -> { ok, value, unit }  // distance, angle, dihedral
//   viewer.moveAtoms = true                              // dragging an atom moves it
//   viewer.setTime(seconds)                              // an X3D scene's clock held (null: the page's)
//   viewer.addEventListener('load' | 'pick' | 'error' | 'progress' | 'style' | 'shaderparam' |
//                           'shaderstyle' | 'shaderload' | 'selection' | 'visibility' | 'edit',
//                           e => e.detail)
import createShaderX3D from './shaderx3d.js';
import { ScriptHost } from './x3d_scripts.js';
import { Annotations, MAX_LABELS } from './annotations.js';

let corePromise = null;
// The WebAssembly module, instantiated once per page and shared by every viewer.
export function loadCore() {
  if (!corePromise) corePromise = createShaderX3D();
  return corePromise;
}

// Every viewer not destroyed: when the core fails, each one on it moves to a fresh instance.
const liveViewers = new Set();

// A trap in the core (WebAssembly.RuntimeError: "memory access out of bounds", "unreachable")
// or a C++ exception that escaped it leaves that instance's memory and stack pointer in no
// known state: every later call could fail or, worse, draw nonsense. The instance is given up
// and a fresh one made (once, however many viewers noticed); every viewer on the broken one
// moves to it with what it showed (Viewer._reattach).
const replacements = new WeakMap();  // broken instance -> promise of the one replacing it
function replaceCore(broken) {
  if (!replacements.has(broken)) {
    corePromise = createShaderX3D();
    replacements.set(broken, corePromise);
  }
  return replacements.get(broken);
}

const faultText = (fault) => String(fault?.message || fault || 'unknown fault');


const isGzip = (b) => b.length >= 2 && b[0] === 0x1f && b[1] === 0x8b;

// A gzip stream that ends early is said to be truncated, one that cannot be inflated corrupt
// (the browser's own words follow): a whole input written without error whose end fails is
// the truncated case. Read through a Response, both are only "Failed to fetch".
async function gunzip(bytes) {
  const inflate = new DecompressionStream('gzip');
  const writer = inflate.writable.getWriter();
  let ended = false;
  writer.write(bytes).then(() => { ended = true; return writer.close(); }).catch(() => {});
  const reader = inflate.readable.getReader();
  const chunks = [];
  let size = 0;
  try {
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      chunks.push(value);
      size += value.length;
    }
  } catch (error) {
    throw new Error(ended
      ? `the gzip data is truncated: it ends after ${bytes.length} bytes, before its compressed stream does`
      : `the gzip data is corrupt after ${size} inflated bytes (${error.message})`);
  }
  const out = new Uint8Array(size);
  let at = 0;
  for (const c of chunks) { out.set(c, at); at += c.length; }
  return out;
}

function baseName(url) {
  try {
    const u = new URL(url, location.href);
    return decodeURIComponent(u.pathname.split('/').pop() || 'download');
  } catch {
    return String(url).split('/').pop();
  }
}

let viewerCount = 0;

export class Viewer extends EventTarget {
  // options.interactive (default true): mouse/touch navigation and click picking on the canvas.
  // options.selector: a canvas selector the core uses (given the canvas an id when missing).
  static async create(canvas, options = {}) {
    const core = await loadCore();
    if (options.view && !options.view.id) options.view.id = `shaderx3d-view-${++viewerCount}`;
    if (!canvas.id) canvas.id = `shaderx3d-canvas-${++viewerCount}`;
    const v = new Viewer(core, canvas, options);
    return v;
  }

  // view: a 2D canvas to show the frames in, when `canvas` is a WebGL canvas shared by several
  // viewers (the embeddable element: one WebGL context for all elements of a page).
  constructor(core, canvas, { interactive = true, autoResize = true, view = null } = {}) {
    super();
    this.core = core;
    this.glCanvas = canvas;
    this.canvas = view || canvas;
    this._view2d = view ? view.getContext('2d') : null;
    this.version = core.version();
    this.native = new core.Viewer(`#${canvas.id}`);
    if (!this.native.ok()) throw new Error(this.native.error());
    this.gl = canvas.getContext('webgl2');  // the context the core created (same object)
    this._dirty = true;
    this._firstFrameMs = null;
    this._loadStart = null;
    this._lastPick = null;
    this.moveAtoms = false;  // true: dragging an atom moves it instead of turning the view
    this._raf = 0;
    this._spin = 0;
    // An X3D scene's events: the clock runs (one tick per frame) only while the core says a
    // TimeSensor runs or will start, so a still scene costs no frames.
    this._scene = false;
    this._animating = false;
    this._clock = null;  // seconds the clock is held at (setTime), or null: the page's time
    this._scripts = null;  // the scene's Scripts (x3d_scripts.js)
    this.scriptMessages = [];  // what they said and why they stopped, newest last
    this._destroyed = false;
    // What this viewer shows, kept in JS so that it outlives a core that fails: the last file
    // loaded (its bytes, inflated), the edits since, the style and the shader values set.
    this._shown = null;
    this._edits = [];
    this._styleSet = null;
    this._paramsSet = new Map();
    this._shaderStylesSet = new Map();  // target -> style, replayed on a fresh core
    this._shadersLoaded = new Map();    // name -> { text, language, entry }
    this._atomFlags = [];               // [query, flag, on] of select/hide/show, in order
    this._colorSteps = [];              // [query, scheme or colour] of color(), in order
    this._undo = [];                    // what undo() takes back: { kind: 'edit' | 'color' | ... }
    this._redo = [];
    this._replaying = false;
    this._annotations = new Annotations(this);
    this._recovering = null;
    this._lastView = null;
    liveViewers.add(this);
    if (autoResize) {
      this._resizeObserver = new ResizeObserver(() => this.resize());
      this._resizeObserver.observe(canvas);
    }
    this.resize();
    if (interactive) this._bindNavigation();
    this._loop = this._loop.bind(this);
    this._raf = requestAnimationFrame(this._loop);
  }

  destroy() {
    this._destroyed = true;
    this._scripts?.destroy();
    liveViewers.delete(this);
    cancelAnimationFrame(this._raf);
    this._resizeObserver?.disconnect();
    this._unbind?.();
    try { this.native.delete(); } catch { /* a core that failed */ }
  }

  // After a fault in the core (see replaceCore): a fresh instance for every viewer on the
  // broken one, and this viewer's content put back on it. `view`: the camera and highlight
  // read before the call that failed (read from the broken instance otherwise, if it still
  // answers). Resolves when done; the viewer draws again.
  _recoverFrom(fault, view = null) {
    if (this._recovering) return this._recovering;
    const broken = this.core;
    console.warn(`Shader-X3D: the WebAssembly core failed (${faultText(fault)}); restarting it`);
    // Synchronously up to here, so that viewers failing at once share one replacement.
    const replacement = replaceCore(broken);
    for (const v of liveViewers) {
      if (v.core !== broken || v._recovering) continue;
      v._recovering = replacement.then((core) => v._reattach(core, v === this ? view : null))
        .finally(() => { v._recovering = null; });
    }
    return this._recovering;
  }

  // The camera and highlight now, or as of the last frame drawn when the core fails to say.
  _view() {
    try {
      return { camera: this.native.camera(), highlight: this.native.highlight() };
    } catch {
      return this._lastView;
    }
  }

  async _reattach(core, view) {
    view = view || this._view();
    this.core = core;
    this.native = new core.Viewer(`#${this.glCanvas.id}`);
    if (!this.native.ok()) throw new Error(this.native.error());
    this.version = core.version();
    this._fitShared();
    this.native.resize(this.canvas.width, this.canvas.height);
    if (this._styleSet) this.native.setStyle(this._styleSet);
    if (this._meshOpacity !== undefined) this.native.setMeshOpacity(this._meshOpacity);
    for (const [name, s] of this._shadersLoaded) this.native.loadShader(s.text, name, s.language, s.entry);
    if (this._shown) {
      const { bytes, name } = this._shown;
      this.native.input(bytes.length).set(bytes);
      const result = this.native.load(name);
      if (!result.ok) this._shown = null;
      this._scene = this._animating = !!result.ok && result.kind === 'scene';
      this._startScripts();
      for (const e of result.ok ? this._edits : []) {
        if (e.op === 'add') this.native.addAtom(e.element, e.bondTo, e.x, e.y, e.z);
        else if (e.op === 'move') this.native.moveAtom(e.atom, e.x, e.y, e.z);
        else if (e.op === 'commit') this.native.commitMove(e.atom, e.x, e.y, e.z);
        else if (e.op === 'delete') this.native.deleteAtoms(e.query);
        else if (e.op === 'fragment') this.native.addFragment(e.name, e.bondTo);
        else if (e.op === 'undo') this.native.undo();
        else if (e.op === 'redo') this.native.redo();
      }
    }
    // Styles after the molecule (selection styles are its queries), values after their styles.
    for (const [target, name] of this._shaderStylesSet) this.native.setShaderStyle(target, name);
    for (const [query, flag, on] of this._atomFlags) this.native.setAtomFlag(query, flag, on);
    for (const [query, what] of this._colorSteps) this.native.color(query, what);
    for (const [key, value] of this._paramsSet) {
      const [elementClass, name] = key.split('\n');
      this.native.setShaderParam(elementClass, name, value);
    }
    if (view) {
      this.native.setCamera(view.camera);
      this.native.setHighlight(view.highlight);
    }
    this.invalidate();
  }

  // Drawing-buffer size follows the canvas's CSS size times devicePixelRatio.
  resize() {
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(this.canvas.clientWidth * dpr)) || this.canvas.width;
    const h = Math.max(1, Math.round(this.canvas.clientHeight * dpr)) || this.canvas.height;
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    this._fitShared();
    this.native.resize(this.canvas.width, this.canvas.height);
    this.invalidate();
  }

  invalidate() { this._dirty = true; }

  // A shared WebGL canvas must be at least as large as every view drawn through it.
  _fitShared() {
    if (!this._view2d) return;
    const g = this.glCanvas;
    if (g.width < this.canvas.width || g.height < this.canvas.height) {
      g.width = Math.max(g.width, this.canvas.width);
      g.height = Math.max(g.height, this.canvas.height);
    }
  }

  _loop() {
    if (this._destroyed) return;
    if (this._recovering) { this._raf = requestAnimationFrame(this._loop); return; }
    try {
      if (this._spin) { this.native.orbit(this._spin, 0); this._dirty = true; }
      if (this._animating) this._tick();
      this._scripts?.pump();
      if (this._dirty) this.renderNow();
    } catch (fault) {
      // A frame that failed in the core: restart it rather than fail every frame after.
      this._recoverFrom(fault).catch((e) => console.error(e));
    }
    this._raf = requestAnimationFrame(this._loop);
  }

  // Draws a frame now (the render loop calls this when something changed).
  renderNow() {
    this._dirty = false;
    if (this._view2d) {
      this._fitShared();
      this.native.resize(this.canvas.width, this.canvas.height);
    }
    this.native.draw();
    this._lastView = { camera: this.native.camera(), highlight: this.native.highlight() };
    this._annotations.draw();
    if (this._view2d) {
      // The frame is the bottom-left corner of the shared drawing buffer.
      const { width: w, height: h } = this.canvas;
      this._view2d.clearRect(0, 0, w, h);
      this._view2d.drawImage(this.glCanvas, 0, this.glCanvas.height - h, w, h, 0, 0, w, h);
    }
    this.dispatchEvent(new CustomEvent('frame'));
  }

  // X3D time: seconds since 1970, from the page's clock unless setTime holds it.
  _now() { return this._clock ?? (performance.timeOrigin + performance.now()) / 1000; }

  _tick() {
    const r = this.native.tick(this._now());
    if (r.redraw) this._dirty = true;
    this._animating = r.active;
  }

  _startScripts() {
    this._scripts?.destroy();
    this._scripts = !this._scene ? null : ScriptHost.start(this.native, this._now(), {
      changed: (r) => { if (r.redraw) this.invalidate(); if (r.active) this._animating = true; },
      say: (m) => { this.scriptMessages.push(m); console.warn(`Shader-X3D: ${m}`); },
    });
  }

  // A key for an X3D scene's KeySensors ('down' or 'up', KeyboardEvent.key): { used } says the
  // scene has one, which then takes the key instead of the view.
  sceneKey(action, key) {
    if (!this._scene) return { used: false };
    const r = this.native.key(action, key, this._now());
    if (r.redraw) this.invalidate();
    if (r.active) this._animating = true;
    return r;
  }

  // Holds an X3D scene's clock at `seconds` (X3D time, since 1970) and draws that moment;
  // null gives the clock back to the page. For tests and recordings.
  setTime(seconds) {
    this._clock = seconds;
    if (!this._scene) return;
    this._tick();
    if (seconds === null) this._animating = true;
    this.renderNow();
  }

  // The pointer into an X3D scene's sensors (CSS pixels of a pointer event); the answer says
  // whether a sensor holds it.
  _pointer(action, e) {
    const r = this.canvas.getBoundingClientRect(), s = this._scale();
    const x = e ? (e.clientX - r.left) * s : 0, y = e ? (e.clientY - r.top) * s : 0;
    const answer = this.native.pointer(action, x, y, this._now());
    if (answer.redraw) this.invalidate();
    if (answer.active) this._animating = true;
    this.canvas.style.cursor = answer.over || answer.captured ? 'pointer' : '';
    return answer;
  }

  // Turns the view continuously (pixels per frame; 0 stops).
  spin(pixelsPerFrame = 2) { this._spin = pixelsPerFrame; this.invalidate(); }

  // source: URL string, File/Blob, ArrayBuffer or a typed array. Resolves with stats() plus
  // {ok: true}, or {ok: false, error, line, column, message} (also an 'error' event); on failure
  // the molecule shown before stays.
  async load(source, { name } = {}) {
    try {
      let bytes;
      if (typeof source === 'string' || source instanceof URL) {
        const url = String(source);
        name = name || baseName(url);
        bytes = await this._fetch(url);
      } else if (source instanceof Blob) {
        name = name || source.name || 'file';
        bytes = new Uint8Array(await source.arrayBuffer());
      } else if (source instanceof ArrayBuffer || ArrayBuffer.isView(source)) {
        bytes = source instanceof ArrayBuffer ? new Uint8Array(source)
          : new Uint8Array(source.buffer, source.byteOffset, source.byteLength);
      } else if (source && typeof source.byteLength === 'number') {  // a typed array of another realm
        bytes = new Uint8Array(source);
      } else {
        throw new Error('load() takes a URL, a File/Blob, an ArrayBuffer or a Uint8Array');
      }
      return await this.loadBytes(bytes, { name: name || 'molecule.pdb' });
    } catch (error) {
      return this._fail({ ok: false, error: String(error.message || error), message: String(error.message || error), file: name || '' });
    }
  }

  // The timed path: from bytes in memory to the first frame drawn with them.
  async loadBytes(bytes, { name }) {
    const t0 = performance.now();
    this._progress({ phase: 'parse', name, loaded: bytes.length, total: bytes.length });
    if (isGzip(bytes)) {
      bytes = await gunzip(bytes);
      if (name.toLowerCase().endsWith('.gz')) name = name.slice(0, -3);
    }
    if (this._recovering) await this._recovering;
    const view = this._view();
    let result;
    try {
      const input = this.native.input(bytes.length);
      input.set(bytes);  // one copy, into wasm memory; the core parses it in place
      result = this.native.load(name);
      if (result.ok) {
        this._lastPick = null;
        this._scene = result.kind === 'scene';
        this._animating = false;
        if (this._scene) this._tick();
        this._startScripts();
        this.resize();
        this.renderNow();
        this._finish();
      }
    } catch (fault) {
      // The core failed reading this file (a trap, or an exception it did not catch): what
      // was shown before comes back on a fresh core, and the load is an error.
      await this._recoverFrom(fault, view);
      this._progress({ phase: 'done', name, loaded: bytes.length, total: bytes.length });
      const error = `the viewer's core failed reading this file (${faultText(fault)}); it was restarted with what it showed before`;
      return this._fail({ ok: false, error, message: error, file: name });
    }
    if (!result.ok) return this._fail(result);
    this._shown = { bytes, name };  // only once its first frame is drawn
    this._forgetSelectionStyles();
    this._atomFlags = [];  // the core's records are the new molecule's
    this._edits = [];
    this._colorSteps = [];  // and so are the colours' queries, the labels' atoms, the history
    this._annotations.clear();
    this._undo = [];
    this._redo = [];
    this._firstFrameMs = performance.now() - t0;
    const stats = { ...this.stats(), ok: true, messages: result.messages };
    this._progress({ phase: 'done', name, loaded: bytes.length, total: bytes.length });
    this.dispatchEvent(new CustomEvent('load', { detail: stats }));
    return stats;
  }

  _finish() {
    // Reading one pixel waits for the GPU to finish the frame, so the time is honest.
    const px = new Uint8Array(4);
    this.gl?.readPixels(0, 0, 1, 1, this.gl.RGBA, this.gl.UNSIGNED_BYTE, px);
  }

  async _fetch(url) {
    const response = await fetch(url);
    if (!response.ok) throw new Error(`${url}: HTTP ${response.status}${response.statusText ? ` ${response.statusText}` : ''}`);
    const total = Number(response.headers.get('content-length')) || 0;
    if (!response.body) return new Uint8Array(await response.arrayBuffer());
    const reader = response.body.getReader();
    const chunks = [];
    let loaded = 0;
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      chunks.push(value);
      loaded += value.length;
      this._progress({ phase: 'download', name: baseName(url), loaded, total });
    }
    const bytes = new Uint8Array(loaded);
    let at = 0;
    for (const c of chunks) { bytes.set(c, at); at += c.length; }
    return bytes;
  }

  _progress(detail) { this.dispatchEvent(new CustomEvent('progress', { detail })); }

  _fail(result) {
    const detail = { ok: false, error: result.error, message: result.message ?? result.error,
                     file: result.file ?? '', line: result.line ?? 0, column: result.column ?? 0 };
    this.dispatchEvent(new CustomEvent('error', { detail }));
    return detail;
  }

  stats() {
    const s = this.native.stats();
    s.firstFrameMs = this._firstFrameMs;
    s.memoryBytes = s.wasmHeapBytes + s.gpuBytes;
    s.canvas = [this.canvas.width, this.canvas.height];
    return s;
  }

  setStyle(name) {
    const before = this.native.style();
    const r = this.native.setStyle(name);
    if (!r.ok) throw new Error(r.error);
    if (before !== this.native.style()) this._remember({ kind: 'style', before, after: this.native.style() });
    this._styleSet = name;
    this.invalidate();
    this.dispatchEvent(new CustomEvent('style', { detail: name }));
    return this.native.style();
  }
  get style() { return this.native.style(); }
  // The cartoon's or surface's opacity, 0.05 to 1 (a surface over the atoms it wraps).
  setMeshOpacity(opacity) {
    this.native.setMeshOpacity(Number(opacity));
    this._meshOpacity = Number(opacity);
    this.invalidate();
    this.dispatchEvent(new CustomEvent('meshopacity', { detail: Number(opacity) }));
  }
  get meshOpacity() { return this._meshOpacity ?? 1; }

  setShaderParam(elementClass, name, value) {
    const before = this.native.getShaderParam(elementClass, name);
    const r = this.native.setShaderParam(elementClass, name, value);
    if (!r.ok) throw new Error(r.error);
    this._remember({ kind: 'param', key: `${elementClass}\n${name}`, target: elementClass, name,
                     before: Array.isArray(before) ? [...before] : before,
                     after: Array.isArray(value) ? [...value] : value });
    this._paramsSet.set(`${elementClass}\n${name}`, Array.isArray(value) ? [...value] : value);
    this.invalidate();
    this.dispatchEvent(new CustomEvent('shaderparam', { detail: { elementClass, name, value } }));
  }
  getShaderParam(elementClass, name) { return this.native.getShaderParam(elementClass, name); }

  // Shader styles (src/render/shader_styles.h): the library's shaders and loaded ones, per
  // element class or per selection query.
  shaderStyles() { return this.native.shaderStyles(); }
  getShaderStyle(target) { return this.native.getShaderStyle(target); }
  styleParams(name) { return this.native.styleParams(name); }
  setShaderStyle(target, name) {
    const before = this.native.getShaderStyle(String(target));
    const values = [...this._paramsSet].filter(([key]) => key.startsWith(`${target}\n`))
      .map(([key, value]) => [key.split('\n')[1], value]);
    const result = this.native.setShaderStyle(String(target), String(name));
    if (result.ok) {
      if (before !== String(name)) this._remember({ kind: 'shaderstyle', target: String(target), before, after: String(name), values });
      this._shaderStylesSet.set(String(target), String(name));
      // A new style starts from its defaults: the values set for the old one are gone.
      for (const key of [...this._paramsSet.keys()])
        if (key.startsWith(`${target}\n`)) this._paramsSet.delete(key);
      this.invalidate();
      this.dispatchEvent(new CustomEvent('shaderstyle', { detail: { target, name } }));
    }
    return result;
  }
  clearSelectionStyles() {
    this.native.clearSelectionStyles();
    this._forgetSelectionStyles();
    this.invalidate();
  }
  // Selection styles belong to the molecule shown (the core drops them with it).
  _forgetSelectionStyles() {
    const classes = new Set(this.elementClasses());
    for (const target of [...this._shaderStylesSet.keys()])
      if (!classes.has(target)) this._shaderStylesSet.delete(target);
  }

  // A fragment stage in Cg, HLSL or GLSL, converted by the SLC in the page into a style named
  // `name` (the file name without its extension, by default). The language comes from the
  // name's extension when not given (.cg; .hlsl, .fx; .frag, .glsl, .fs).
  async loadShader(text, { name = 'shader', language = '', stage = 'fragment', entry = '' } = {}) {
    const ext = (name.match(/\.([a-z]+)$/i) || [])[1]?.toLowerCase() || '';
    const byExt = { cg: 'cg', hlsl: 'hlsl', fx: 'hlsl', frag: 'glsl', glsl: 'glsl', fs: 'glsl',
                    vert: 'vertex', vs: 'vertex' };
    if (byExt[ext] === 'vertex' || /^v/i.test(stage)) {
      return { ok: false, error: `${name}: a vertex stage cannot shade atoms; give the fragment (pixel) stage`,
               line: 0, column: 0 };
    }
    const lang = language || byExt[ext] || (/#version|gl_FragColor|\bvoid\s+main\s*\(/.test(text) ? 'glsl' : 'cg');
    const styleName = ext ? name.slice(0, -ext.length - 1) : name;
    const result = this.native.loadShader(String(text), styleName, lang, String(entry));
    if (result.ok) {
      this._shadersLoaded.set(styleName, { text: String(text), language: lang, entry: String(entry) });
      this.invalidate();
      this.dispatchEvent(new CustomEvent('shaderload', {
        detail: { name: styleName, text: String(text), language: lang, entry: String(entry) } }));
    }
    return result;
  }
  // Lists defined once in the core (chem/style.h, chem/elements.h, shaders/atom/manifest.json,
  // base/file_kinds.h), for the page's controls.
  styles() { return this.core.styles(); }
  elementClasses() { return this.core.elementClasses(); }
  shaderParams() { return this.core.shaderParams(); }
  fileExtensions() { return this.core.fileExtensions(); }

  // Camera controls; pixel amounts are CSS pixels.
  orbit(dx, dy) { const s = this._scale(); this.native.orbit(dx * s, dy * s); this.invalidate(); }
  zoom(factor) { this.native.zoom(factor); this.invalidate(); }
  pan(dx, dy) { const s = this._scale(); this.native.pan(dx * s, dy * s); this.invalidate(); }
  resetView() { this.native.reset(); this.invalidate(); }
  fit() { this.native.fit(); this.invalidate(); }
  camera() { return this.native.camera(); }
  _scale() { return this.canvas.width / Math.max(1, this.canvas.clientWidth); }

  // Picks the atom under (x, y) in CSS pixels relative to the canvas; highlights it and fires
  // 'pick' (detail: the atom or null).
  pick(x, y) {
    const s = this._scale();
    const atom = this.native.pickInfo(x * s, y * s);
    this._lastPick = atom;
    this.invalidate();
    this.dispatchEvent(new CustomEvent('pick', { detail: atom }));
    return atom;
  }
  // Highlights atom `index` as if it had been clicked (fires 'pick').
  // select(query): highlights the atoms of a selection query (src/chem/selection.h), and no
  // others -> { ok, count } or { ok: false, error, column }; select(index) picks one atom.
  select(index) {
    if (typeof index === 'string') {
      this.native.setAtomFlag('all', 'marked', false);
      this._atomFlags = this._atomFlags.filter(([, flag]) => flag !== 'marked');
      const result = index.trim() ? this.native.setAtomFlag(index, 'marked', true) : { ok: true, count: 0 };
      if (result.ok && index.trim()) this._atomFlags.push([index, 'marked', true]);
      this.invalidate();
      if (result.ok) this.dispatchEvent(new CustomEvent('selection', { detail: { query: index, count: result.count } }));
      return result;
    }
    this.native.setHighlight(index);
    this._lastPick = this.atom(index);
    this.invalidate();
    this.dispatchEvent(new CustomEvent('pick', { detail: this._lastPick }));
    return this._lastPick;
  }
  clearSelection() { return this.select(''); }
  highlight(query) { return this.select(String(query)); }
  // Shows a selection's atoms and hides every other: { ok, count } or { ok: false, error, column }.
  isolate(query) {
    const q = String(query);
    const r = this.native.setAtomFlag(q, 'hidden', false);
    if (!r.ok) return r;
    this.native.setAtomFlag(`not (${q})`, 'hidden', true);
    this._atomFlags.push([q, 'hidden', false], [`not (${q})`, 'hidden', true]);
    this.invalidate();
    this.dispatchEvent(new CustomEvent('visibility', { detail: { query: q, isolated: true, count: r.count } }));
    return r;
  }
  // Turns and zooms the view onto a selection's atoms: { ok, count } or { ok: false, error }.
  fitTo(query) {
    const r = this.native.fitAtoms(String(query));
    if (r.ok) this.invalidate();
    return r;
  }
  // Colours a selection (every representation follows): a scheme of colorSchemes() or a
  // colour ('#ff8000', 'orange'); a step over 'all' starts again. { ok, count } or { ok: false, error }.
  color(query, what) {
    const before = this._colorSteps.slice();
    const r = this.native.color(String(query), String(what));
    if (!r.ok) return r;
    if (String(query) === 'all' || !String(query)) this._colorSteps = [];
    this._colorSteps.push([String(query) || 'all', String(what)]);
    this._remember({ kind: 'color', before, after: this._colorSteps.slice() });
    this.invalidate();
    this.dispatchEvent(new CustomEvent('color', { detail: { query, what, count: r.count } }));
    return r;
  }
  colorSchemes() { return this.core.colorSchemes(); }
  _setColorSteps(steps) {
    this.native.clearColors();
    for (const [q, w] of steps) this.native.color(q, w);
    this._colorSteps = steps.slice();
    this.invalidate();
    this.dispatchEvent(new CustomEvent('color', { detail: { steps } }));
  }
  // Labels a selection's atoms (atom name, residue, number, chain; at most MAX_LABELS):
  // { ok, count, id } or { ok: false, error, column }.
  label(query) {
    const q = String(query);
    const check = this.native.labels(q, MAX_LABELS);
    if (!check) {
      // A bad query: the selection language's words and column (nothing is changed).
      const r = this.native.setAtomFlag(q, 'marked', false);
      return r.ok ? { ok: false, error: `'${q}' is not a selection` } : r;
    }
    const ids = check.map((l) => this._annotations.add('label', [l.index], l.text).id);
    this.dispatchEvent(new CustomEvent('annotation', { detail: { kind: 'label', query: q, count: ids.length } }));
    return { ok: true, count: ids.length, id: ids[0] ?? null, ids };
  }
  // A distance (2 atoms), angle (3) or dihedral (4) drawn between the atoms with its value.
  addMeasurement(...atoms) {
    const r = this.native.measure(atoms);
    if (!r.ok) return r;
    const unit = atoms.length === 2 ? 'Å' : '°';
    const item = this._annotations.add('measure', atoms, `${r.value.toFixed(atoms.length === 2 ? 2 : 1)} ${unit}`);
    this.dispatchEvent(new CustomEvent('annotation', { detail: { kind: 'measure', atoms, value: r.value } }));
    return { ...r, unit, id: item.id };
  }
  annotations() { return this._annotations.items.map((i) => ({ ...i, atoms: [...i.atoms] })); }
  removeAnnotation(id) {
    const removed = this._annotations.remove(id);
    if (removed) this.dispatchEvent(new CustomEvent('annotation', { detail: { removed: id } }));
    return removed;
  }
  clearAnnotations(kind = null) {
    this._annotations.clear(kind);
    this.dispatchEvent(new CustomEvent('annotation', { detail: { cleared: kind || 'all' } }));
  }
  // Hides a selection's atoms (not drawn, not picked) or shows them again ('all': everything).
  hide(query) { return this._flag(query, 'hidden', true); }
  show(query = 'all') { return this._flag(query, 'hidden', false); }
  _flag(query, flag, on) {
    const result = this.native.setAtomFlag(String(query), flag, on);
    if (result.ok) {
      this._atomFlags.push([String(query), flag, on]);
      this.invalidate();
      this.dispatchEvent(new CustomEvent('visibility', { detail: { query, hidden: on, count: result.count } }));
    }
    return result;
  }
  // Clears the highlight; fires 'pick' with null, as a click on empty space does.
  clearPick() {
    this.native.setHighlight(-1);
    this._lastPick = null;
    this.invalidate();
    this.dispatchEvent(new CustomEvent('pick', { detail: null }));
  }
  get picked() { return this._lastPick; }
  atom(index) { return this.native.atomInfo(index); }
  // CSS-pixel position of an atom's centre on the canvas (tests click there).
  atomScreenPosition(index) {
    const p = this.native.atomScreenPosition(index);
    if (!p) return null;
    const s = this._scale();
    return { x: p.x / s, y: p.y / s, depth: p.depth, radius: p.radius / s };
  }

  // Edits of the molecule (chem/edit.h). Each fires 'edit' with {op, atom, x, y, z} (and
  // element and bondTo for 'add'), returns that detail, and throws, changing nothing, on a
  // bad edit. Downloads and MUSE rooms carry the edited molecule.
  moveAtom(atom, x, y, z) {
    const from = this.atom(atom);
    const detail = this._edited({ op: 'move' }, this.native.moveAtom(atom, x, y, z));
    this._commitMove(atom, from);  // one undoable step
    return detail;
  }
  // A drag's moves become one undoable edit when it ends (from: where the atom was).
  _commitMove(atom, from) {
    if (!from) return;
    this.native.commitMove(atom, from.x, from.y, from.z);
    this._remember({ kind: 'edit' });
    this._edits.push({ op: 'commit', atom, x: from.x, y: from.y, z: from.z });
  }
  // Deletes a selection's atoms (their bonds go): { ok, count } or { ok: false, error, column }.
  deleteAtoms(query) { return this._changed({ op: 'delete', query: String(query) }, this.native.deleteAtoms(String(query))); }
  // Adds a fragment ('methyl', 'hydroxyl', 'phenyl', 'water', or an amino acid 'ALA' ...)
  // bonded to atom bondTo: { ok, first, count } (its atoms' indices) or { ok: false, error }.
  addFragment(name, { bondTo } = {}) {
    return this._changed({ op: 'fragment', name: String(name), bondTo }, this.native.addFragment(String(name), bondTo ?? -1));
  }
  fragmentNames() { return this.native.fragmentNames(); }
  // Undo and redo every edit (moves, adds, fragments, deletions) and every style, colour,
  // shader style and shader value change, in the order made: { ok, kind } or { ok: false, error }.
  undo() { return this._step(this._undo, this._redo, 'before', 'undo'); }
  redo() { return this._step(this._redo, this._undo, 'after', 'redo'); }
  _remember(entry) {
    if (this._replaying) return;
    // A room member's style, colour or shader change is theirs to undo, not this page's.
    // (Edits stay: the core keeps one edit history, which undo() walks in order.)
    if (this._remote && entry.kind !== 'edit') return;
    const last = this._undo[this._undo.length - 1];
    // A slider's drag is one step: values of the same parameter in a row merge.
    if (entry.kind === 'param' && last?.kind === 'param' && last.key === entry.key) last.after = entry.after;
    else this._undo.push(entry);
    this._redo = [];
  }
  _step(from, to, side, op) {
    const e = from.pop();
    if (!e) return { ok: false, error: `nothing to ${op}` };
    to.push(e);
    if (e.kind === 'edit') return this._changed({ op }, op === 'undo' ? this.native.undo() : this.native.redo());
    this._replaying = true;
    try {
      if (e.kind === 'color') this._setColorSteps(e[side]);
      else if (e.kind === 'style') this.setStyle(e[side]);
      else if (e.kind === 'shaderstyle') {
        this.setShaderStyle(e.target, e[side]);
        if (side === 'before') for (const [name, value] of e.values) this.setShaderParam(e.target, name, value);
      } else if (e.kind === 'param') this.setShaderParam(e.target, e.name, e[side]);
    } finally {
      this._replaying = false;
    }
    return { ok: true, kind: e.kind };
  }
  // The molecule shown, edits included, as 'pdb' (untouched records byte for byte), 'cif',
  // 'cml' or 'sdf' text.
  save(format) {
    const r = this.native.save(format);
    if (!r.ok) throw new Error(r.error);
    return r.text;
  }
  // Distance (2 atoms, Å), angle (3) or dihedral (4, degrees): { ok, value, unit } or { ok: false, error }.
  measure(...atoms) { return this.native.measure(atoms); }
  _changed(detail, result) {
    if (!result.ok) return result;
    // A deletion renumbers the atoms and the core drops every mark and hidden bit: so do the
    // steps replayed on a fresh core.
    if (detail.op === 'delete' || ['delete', 'fragment'].includes(result.kind)) this._atomFlags = [];
    if (detail.op !== 'undo' && detail.op !== 'redo') this._remember({ kind: 'edit' });
    this._edits.push(detail);
    this._annotations.clear();  // atom indices may have moved
    this._lastPick = null;
    this.invalidate();
    this.dispatchEvent(new CustomEvent('edit', { detail: { ...detail, ...result } }));
    this.dispatchEvent(new CustomEvent('pick', { detail: null }));
    return result;
  }
  // Moves the atom under (x, y), CSS pixels of the canvas, in the plane through it facing the
  // viewer: what dragging it does while moveAtoms is on.
  dragAtom(atom, x, y) {
    const s = this._scale();
    return this._edited({ op: 'move' }, this.native.dragAtom(atom, x * s, y * s));
  }
  // Adds an atom of `element` ("C", "O", ...) bonded to atom bondTo (-1: none), at x, y, z or,
  // with no position, a bond length from bondTo away from its other bonds.
  addAtom(element, { bondTo = -1, x = NaN, y = NaN, z = NaN } = {}) {
    return this._edited({ op: 'add', element, bondTo },
                        this.native.addAtom(element, bondTo, x, y, z));
  }
  _edited(detail, result) {
    if (!result.ok) throw new Error(result.error);
    Object.assign(detail, { atom: result.atom, x: result.x, y: result.y, z: result.z });
    this._edits.push({ ...detail });  // replayed, at the positions reached, after a core fault
    if (detail.op === 'add') this._remember({ kind: 'edit' });
    if (this._lastPick && this._lastPick.index === detail.atom) this._lastPick = this.atom(detail.atom);
    this.invalidate();
    this.dispatchEvent(new CustomEvent('edit', { detail }));
    return detail;
  }

  // 'x3d', 'x3dv', 'wrl', 'cml', or save()'s 'pdb', 'cif', 'sdf': the scene or molecule as text.
  exportText(format) {
    if (['pdb', 'cif', 'sdf'].includes(format)) return this.save(format);
    const r = this.native.exportText(format);
    if (!r.ok) throw new Error(r.error);
    return r.text;
  }

  // A download: exportText's formats, or 'x3dz', 'x3dvz', 'wrz' for the same gzip-compressed
  // (X3D's standard compressed files, a third of the size).
  async exportBlob(format) {
    const compressed = /^(x3d|x3dv|wr)z$/.test(format);
    const plain = compressed ? (format === 'wrz' ? 'wrl' : format.slice(0, -1)) : format;
    const blob = new Blob([this.exportText(plain)], { type: 'text/plain' });
    if (!compressed) return blob;
    const stream = blob.stream().pipeThrough(new CompressionStream('gzip'));
    return new Blob([await new Response(stream).arrayBuffer()], { type: 'application/gzip' });
  }

  // A PNG of the view; scale 2 or 4 draws it at that many times the drawing buffer's pixels
  // (then the canvas goes back to its size). Rejects when WebGL cannot draw that large.
  screenshot({ scale = 1 } = {}) {
    const { width, height } = this.canvas;
    const w = Math.round(width * scale), h = Math.round(height * scale);
    const sized = (cw, ch) => {
      this.canvas.width = cw;
      this.canvas.height = ch;
      this._fitShared();
      this.native.resize(cw, ch);
    };
    if (scale !== 1) sized(w, h);
    const fits = !this.gl || (this.gl.drawingBufferWidth >= w && this.gl.drawingBufferHeight >= h);
    if (fits) this.renderNow();
    // toBlob copies the bitmap now, so the canvas can go back at once.
    const png = fits ? new Promise((resolve) => this.canvas.toBlob(resolve, 'image/png')) : null;
    if (scale !== 1) { sized(width, height); this.invalidate(); }
    if (!png) return Promise.reject(new Error(`${w}x${h} pixels is more than WebGL draws here (${this.gl.drawingBufferWidth}x${this.gl.drawingBufferHeight})`));
    return png;
  }

  _bindNavigation() {
    const c = this.canvas;
    const pointers = new Map();
    let moved = 0, pinch = null, lastTap = 0, lastTapX = 0, lastTapY = 0;
    c.style.touchAction = 'none';
    const down = (e) => {
      const p = { x: e.clientX, y: e.clientY, button: e.button, shift: e.shiftKey, dragging: -1 };
      pointers.set(e.pointerId, p);
      moved = 0;
      // A sensor's geometry under the pointer takes the press (and the drag) from the view.
      if (this._scene && pointers.size === 1 && e.button === 0) p.sensor = this._pointer('down', e).captured;
      if (this.moveAtoms && pointers.size === 1 && e.button === 0 && !e.shiftKey) {
        const r = c.getBoundingClientRect();
        const hit = this.pick(e.clientX - r.left, e.clientY - r.top);
        if (hit && hit.kind !== 'shape') { p.dragging = hit.index; p.from = this.atom(hit.index); }
      }
      try { c.setPointerCapture(e.pointerId); } catch { /* synthetic events have no capture */ }
      if (pointers.size === 2) {
        const [a, b] = [...pointers.values()];
        pinch = { d: Math.hypot(a.x - b.x, a.y - b.y), x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 };
      }
      e.preventDefault();
    };
    const move = (e) => {
      const p = pointers.get(e.pointerId);
      if (this._scene && (!p || p.sensor)) this._pointer('move', e);  // isOver, hitPoint, drags
      if (!p) return;
      const dx = e.clientX - p.x, dy = e.clientY - p.y;
      p.x = e.clientX; p.y = e.clientY;
      moved += Math.abs(dx) + Math.abs(dy);
      if (p.sensor) return;
      if (pointers.size >= 2 && pinch) {
        // The fingers of one touch event move one pointer event at a time: the pinch is taken
        // once a frame, where both then are, or a still midpoint would pan away and back at
        // two zooms (0.14 Å off for a 3x pinch of 1CRN).
        pinch.frame ||= requestAnimationFrame(() => {
          if (!pinch || pointers.size < 2) return;
          const [a, b] = [...pointers.values()];
          const d = Math.hypot(a.x - b.x, a.y - b.y), mx = (a.x + b.x) / 2, my = (a.y + b.y) / 2;
          if (d > 0 && pinch.d > 0) this.zoom(pinch.d / d);
          this.pan(mx - pinch.x, my - pinch.y);
          pinch = { d, x: mx, y: my, frame: 0 };
        });
      } else if (p.dragging >= 0) {
        const r = c.getBoundingClientRect();
        this.dragAtom(p.dragging, e.clientX - r.left, e.clientY - r.top);
      } else if (p.button === 2 || p.button === 1 || p.shift || e.shiftKey) {
        this.pan(dx, dy);
      } else {
        this.orbit(dx, dy);
      }
    };
    const up = (e) => {
      const p = pointers.get(e.pointerId);
      pointers.delete(e.pointerId);
      if (pointers.size < 2) pinch = null;
      if (p?.sensor) { this._pointer('up', e); return; }
      if (p && p.dragging >= 0 && moved >= 4) this._commitMove(p.dragging, p.from);
      if (p && moved < 4 && p.button === 0 && p.dragging < 0) {
        const r = c.getBoundingClientRect();
        const now = performance.now();
        // A double tap is two taps at one place: quick clicks on two atoms are two picks.
        const near = Math.abs(e.clientX - lastTapX) + Math.abs(e.clientY - lastTapY) < 10;
        if (now - lastTap < 300 && near) { this.fit(); lastTap = 0; return; }
        lastTap = now; lastTapX = e.clientX; lastTapY = e.clientY;
        this.pick(e.clientX - r.left, e.clientY - r.top);
      }
    };
    const wheel = (e) => {
      e.preventDefault();
      this.zoom(Math.exp(Math.sign(e.deltaY) * Math.min(Math.abs(e.deltaY), 200) * 0.002));
    };
    const menu = (e) => e.preventDefault();
    const leave = () => { if (this._scene && !pointers.size) this._pointer('leave', null); };
    c.addEventListener('pointerdown', down);
    c.addEventListener('pointermove', move);
    c.addEventListener('pointerup', up);
    c.addEventListener('pointercancel', up);
    c.addEventListener('wheel', wheel, { passive: false });
    c.addEventListener('contextmenu', menu);
    c.addEventListener('pointerleave', leave);
    this._unbind = () => {
      c.removeEventListener('pointerdown', down);
      c.removeEventListener('pointermove', move);
      c.removeEventListener('pointerup', up);
      c.removeEventListener('pointercancel', up);
      c.removeEventListener('wheel', wheel);
      c.removeEventListener('contextmenu', menu);
      c.removeEventListener('pointerleave', leave);
    };
  }
}

// X3D Script nodes in ECMAScript, for an X3D scene in the viewer (web/viewer.js): the core
// queues the events that reach a Script (Viewer::takeScriptEvents), a Worker runs the code,
// its outputs go back into the core's cascade (Viewer::scriptOutput).
//
// The sandbox: a Worker has no page (no DOM, no window), and before any script runs the
// network and messaging functions are taken from its global scope and their prototypes
// (fetch, XMLHttpRequest, WebSocket, importScripts, ...). A script sees its own fields as
// variables, the X3D field types (SFVec3f, SFRotation, SFColor, ... and MF values as arrays
// of them) and a Browser object (print, println, getCurrentTime). Each Script has a worker of
// its own, and each batch of its events kEventMs to answer: one that runs longer, or never
// returns, is stopped with a message naming it; the rest of the scene keeps running.
export const kEventMs = 500;

const workerSource = String.raw`
'use strict';
const post = self.postMessage.bind(self);
self.addEventListener('message', (e) => receive(e.data));
for (const name of ['fetch', 'XMLHttpRequest', 'WebSocket', 'WebTransport', 'EventSource',
                    'importScripts', 'indexedDB', 'caches', 'BroadcastChannel', 'Worker',
                    'SharedWorker', 'RTCPeerConnection', 'postMessage', 'addEventListener',
                    'removeEventListener', 'onmessage', 'close', 'navigator', 'location']) {
  for (let o = self; o; o = Object.getPrototypeOf(o)) {
    try { delete o[name]; } catch { /* not configurable */ }
  }
  try { Object.defineProperty(self, name, { value: undefined, writable: false, configurable: false }); } catch { /* kept */ }
}

class X3DArrayField {
  constructor(n, values) { this._v = Array.from({ length: n }, (_, i) => Number(values[i] ?? 0)); }
  get length() { return this._v.length; }
  toString() { return this._v.join(' '); }
}
const axis = (cls, names) => names.forEach((name, i) => Object.defineProperty(cls.prototype, name, {
  get() { return this._v[i]; }, set(x) { this._v[i] = Number(x); } }));
const indexed = (cls, n) => { for (let i = 0; i < n; ++i) Object.defineProperty(cls.prototype, i, {
  get() { return this._v[i]; }, set(x) { this._v[i] = Number(x); } }); };
class SFVec2f extends X3DArrayField {
  constructor(...v) { super(2, v); }
  add(o) { return new this.constructor(...this._v.map((x, i) => x + o._v[i])); }
  subtract(o) { return new this.constructor(...this._v.map((x, i) => x - o._v[i])); }
  multiply(s) { return new this.constructor(...this._v.map((x) => x * s)); }
  divide(s) { return new this.constructor(...this._v.map((x) => x / s)); }
  dot(o) { return this._v.reduce((a, x, i) => a + x * o._v[i], 0); }
  length() { return Math.sqrt(this.dot(this)); }
  normalize() { const l = this.length(); return l > 0 ? this.divide(l) : new this.constructor(...this._v); }
  negate() { return this.multiply(-1); }
}
class SFVec3f extends SFVec2f {
  constructor(...v) { super(); this._v = [0, 1, 2].map((i) => Number(v[i] ?? 0)); }
  cross(o) {
    const [a, b, c] = this._v, [x, y, z] = o._v;
    return new this.constructor(b * z - c * y, c * x - a * z, a * y - b * x);
  }
}
class SFVec4f extends SFVec2f { constructor(...v) { super(); this._v = [0, 1, 2, 3].map((i) => Number(v[i] ?? 0)); } }
class SFColor extends X3DArrayField { constructor(...v) { super(3, v); } }
class SFColorRGBA extends X3DArrayField { constructor(...v) { super(4, v); } }
class SFRotation extends X3DArrayField {
  constructor(...v) { super(4, v.length ? v : [0, 0, 1, 0]); }
  getAxis() { return new SFVec3f(this._v[0], this._v[1], this._v[2]); }
}
axis(SFVec2f, ['x', 'y']); axis(SFVec3f, ['x', 'y', 'z']); axis(SFVec4f, ['x', 'y', 'z', 'w']);
axis(SFColor, ['r', 'g', 'b']); axis(SFColorRGBA, ['r', 'g', 'b', 'a']);
axis(SFRotation, ['x', 'y', 'z', 'angle']);
indexed(SFVec2f, 2); indexed(SFVec3f, 3); indexed(SFVec4f, 4); indexed(SFColor, 3);
indexed(SFColorRGBA, 4); indexed(SFRotation, 4);
const classes = { Vec2: SFVec2f, Vec3: SFVec3f, Vec4: SFVec4f, ColorRGBA: SFColorRGBA, Color: SFColor, Rotation: SFRotation };
const classOf = (type) => {
  for (const [key, cls] of Object.entries(classes)) if (type.slice(2).startsWith(key)) return cls;
  return null;
};

// The core's {type, components, data} as a script sees it, and back.
function wrap({ type, components, data }) {
  const cls = classOf(type);
  if (type.startsWith('SF')) return cls ? new cls(...data) : data[0];
  if (!cls) return data.slice();
  const out = [];
  for (let i = 0; i + components <= data.length; i += components) out.push(new cls(...data.slice(i, i + components)));
  return out;
}
function unwrap(type, value) {
  const flat = (v) => (v instanceof X3DArrayField ? v._v : Array.isArray(v) ? v.flatMap(flat) : [v]);
  const data = flat(value);
  if (/Bool/.test(type)) return data.map(Boolean);
  if (/String/.test(type)) return data.map(String);
  if (/Int32/.test(type)) return data.map((x) => Math.trunc(Number(x)) | 0);
  return data.map(Number);
}

const scripts = new Map();
let now = 0, printed = [], current = null;
const say = (...a) => { printed.push((current ? current.name + ': ' : '') + a.join(' ')); };
const Browser = {
  print: say,
  println: say,
  getCurrentTime: () => now,
  getName: () => 'Shader-X3D',
  getVersion: () => '',
  get currentTime() { return now; },
};
const globals = { Browser, SFVec2f, SFVec3f, SFVec4f, SFColor, SFColorRGBA, SFRotation,
                  SFVec2d: SFVec2f, SFVec3d: SFVec3f, SFVec4d: SFVec4f, X3DConstants: {}, TRUE: true, FALSE: false };
const identifier = /^[A-Za-z_$][\w$]*$/;
post({ ready: true });  // the time limit counts from here, not from the worker's start

// Where in the script's code an error is: new Function puts two lines before the body, and
// the body starts with one of ours.
function codeLine(error) {
  const m = /<anonymous>:(\d+):\d+/.exec(String(error && error.stack));
  return m ? Number(m[1]) - 3 : 0;
}

function compile(s) {
  const values = Object.create(null), types = Object.create(null), readable = new Set(), outputs = new Set();
  const inputs = [];
  for (const f of s.fields) {
    types[f.name] = f.value.type;
    if (f.access !== 'inputOnly') { readable.add(f.name); values[f.name] = wrap(f.value); }
    if (f.access === 'outputOnly' || f.access === 'inputOutput') outputs.add(f.name);
    if (f.access === 'inputOnly' || f.access === 'inputOutput') inputs.push(f.name);
  }
  const state = { values, types, outputs, pending: [], fns: {}, name: s.name };
  const scope = new Proxy(Object.create(null), {
    has: (t, k) => typeof k === 'string' && (readable.has(k) || k in globals),
    get: (t, k) => (k === Symbol.unscopables ? undefined : readable.has(k) ? values[k] : globals[k]),
    set: (t, k, v) => {
      if (!readable.has(k)) return false;
      values[k] = v;
      if (outputs.has(k)) state.pending.push(k);
      return true;
    },
  });
  const names = ['initialize', 'shutdown', 'eventsProcessed',
                 ...inputs.flatMap((n) => [n, 'set_' + n])].filter((n) => identifier.test(n));
  const body = 'with (__scope) {\n' + s.source + '\n}\nreturn {' +
    names.map((n) => JSON.stringify(n) + ': typeof ' + n + " === 'function' ? " + n + ' : undefined').join(', ') + '};';
  state.fns = new Function('__scope', body)(scope);
  return state;
}

// Runs fn and collects the outputs it set, at time t.
function run(state, fn, args, t, results) {
  now = t;
  current = state;
  state.pending = [];
  fn(...args);
  const seen = new Set(), outputs = [];
  for (const k of state.pending) {
    if (seen.has(k)) continue;
    seen.add(k);
    outputs.push([k, unwrap(state.types[k], state.values[k])]);
  }
  if (outputs.length) results.push({ script: state.id, time: t, outputs });
}

function receive(m) {
  const results = [], messages = [];
  const fail = (state, what, error) => {
    const line = codeLine(error);
    messages.push(state.name + ': ' + what + ': ' + String(error && error.message || error) +
                  (line > 0 ? ' (line ' + line + ' of its code)' : '') + '; this Script stops');
    scripts.delete(state.id);
  };
  if (m.op === 'load') {
    for (const s of m.scripts) {
      let state;
      try {
        state = compile(s);
      } catch (error) {
        fail({ id: s.id, name: s.name }, 'its code does not compile', error);
        continue;
      }
      state.id = s.id;
      scripts.set(s.id, state);
      try {
        if (state.fns.initialize) run(state, state.fns.initialize, [], m.time, results);
      } catch (error) { fail(state, 'initialize()', error); }
    }
  } else if (m.op === 'events') {
    const touched = new Map();
    for (const e of m.events) {
      const state = scripts.get(e.script);
      if (!state) continue;
      const fn = state.fns[e.field] || state.fns['set_' + e.field];
      if (!fn) continue;
      const value = wrap(e.value);
      if (e.field in state.values) state.values[e.field] = value;
      try {
        run(state, fn, [value, e.time], e.time, results);
        touched.set(state, e.time);
      } catch (error) { fail(state, e.field + '()', error); }
    }
    for (const [state, t] of touched) {
      try {
        if (state.fns.eventsProcessed && scripts.has(state.id)) run(state, state.fns.eventsProcessed, [], t, results);
      } catch (error) { fail(state, 'eventsProcessed()', error); }
    }
  }
  for (const p of printed) messages.push(p);
  printed = [];
  post({ results, messages });
}
`;

// One Script in its own worker, so that one that never returns stops only itself.
class ScriptWorker {
  constructor(host, script, now) {
    this.host = host;
    this.script = script;
    this.queue = [];
    this.waiting = true;  // until the worker is up
    const url = URL.createObjectURL(new Blob([workerSource], { type: 'text/javascript' }));
    this.worker = new Worker(url);
    URL.revokeObjectURL(url);
    this.worker.onmessage = (e) => (e.data.ready ? this._post({ op: 'load', scripts: [script], time: now }, 'initialize()')
                                                 : this._answered(e.data));
    this.worker.onerror = (e) => { e.preventDefault(); this._stop(`its worker failed: ${e.message}`); };
  }

  // Events for this Script: sent at once, or when its answer to the last batch comes.
  send(events) {
    this.queue.push(...events);
    if (!this.waiting && this.worker && this.queue.length) {
      const batch = this.queue;
      this.queue = [];
      this._post({ op: 'events', events: batch }, [...new Set(batch.map((e) => `${e.field}()`))].join(', '));
    }
  }

  destroy() {
    clearTimeout(this.timer);
    this.worker?.terminate();
    this.worker = null;
  }

  _post(message, what) {
    this.waiting = true;
    this.timer = setTimeout(() => this._stop(`${what} ran longer than ${kEventMs} ms; this Script stops, the rest of the scene runs`), kEventMs);
    this.worker.postMessage(message);
  }

  _stop(why) {
    this.host.say(`${this.script.name}: ${why}`);
    this.destroy();
  }

  _answered({ results, messages }) {
    clearTimeout(this.timer);
    this.waiting = false;
    for (const m of messages) this.host.say(m);
    this.host.output(this.script, results);
    this.send([]);
  }
}

export class ScriptHost {
  // The scene's Scripts, started at X3D time `now`; null when it has none. changed(answer)
  // gets scriptOutput's answers (redraw, active); say(message) the messages.
  static start(native, now, { changed, say }) {
    const list = native.scripts();
    if (!list.length) return null;
    return new ScriptHost(native, list, now, { changed, say });
  }

  constructor(native, list, now, { changed, say }) {
    this.native = native;
    this.changed = changed;
    this.say = say;
    this.workers = new Map();
    for (const s of list) {
      const name = `Script ${s.def ? `'${s.def}' ` : ''}(line ${s.line})`;
      if (s.source === null) { say(`${name}: its code is only in external files, which are not fetched; it does not run`); continue; }
      this.workers.set(s.id, new ScriptWorker(this, { id: s.id, name, source: s.source, fields: s.fields }, now));
    }
  }

  // Hands the events that reached the Scripts since the last call to their workers.
  pump() {
    const events = this.native.takeScriptEvents();
    if (!events.length) return;
    const by = new Map();
    for (const e of events) {
      if (!by.has(e.script)) by.set(e.script, []);
      by.get(e.script).push(e);
    }
    for (const [id, list] of by) this.workers.get(id)?.send(list);
  }

  output(script, results) {
    for (const r of results) {
      const answer = this.native.scriptOutput(r.script, r.outputs, r.time);
      for (const e of answer.errors) this.say(`${script.name}: ${e}`);
      this.changed(answer);
    }
    this.pump();  // outputs may have reached Scripts again
  }

  destroy() {
    for (const w of this.workers.values()) w.destroy();
    this.workers.clear();
  }
}

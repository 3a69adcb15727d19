// MUSE, the page's side: joins a room of `shaderx3d serve` (ws://<host>/muse/<room>) and keeps
// one viewer in step with everyone else in it: the molecule loaded, the style, every shader
// parameter and shader style, the highlighted atom, every edit (moves, adds, deletions,
// fragments, undo and redo), the colours, the hidden atoms, the selection, and the labels and
// measurements. The frames are those
// of src/muse/README.md: a molecule is a binary frame "name\n<file bytes>", a setting a text
// frame "key\n<JSON value>".
//
// Rooms are private unless the server runs with --public: the first page in a room gets its
// invite token, which this keeps in the page's address (#invite=...) and shows as a link to
// share; a page opened on that link joins. A lost connection is retried with backoff and
// resumed from the last change this page has (the server replays what it missed, or sends a
// fresh snapshot); what was changed meanwhile is sent once it is back.
//
//   const room = joinRoom(viewer, 'lab');   // room.members, room.state, room.invite, room.close()
//   room.addEventListener('members' | 'error' | 'state' | 'invite' | 'reset' | 'open' | 'close',
//                         e => e.detail)
// `state` is 'connecting', 'connected', 'reconnecting' or 'offline'.
//
// Presence: joinRoom(viewer, 'lab', { name: 'Ann', color: '#e6194b' }) says who this page's
// person is; room.roster is then everyone in the room ({ id, name, color }; room.you is this
// page's id), with a 'roster' event when it changes. room.sendPointer(value) and
// room.sendCamera(value) pass a pointer or this page's camera (JSON, at most 1 KiB) to the
// others at once, never kept in the room; room.onPresence(f) calls f({ kind: 'pointer' |
// 'camera', from, member, value }) for the others' (returns a function that stops it). The
// page draws them; following a presenter is applying its 'camera' values, by choice.
// joinRoom(viewer, 'lab', { password }) opens a room with a password, or joins one.

const MAX_BACKOFF_MS = 10000;
const OFFLINE_AFTER = 5;  // failed tries in a row before the page says it is offline

const MAX_EPHEMERAL_BYTES = 1024;  // the server's bound on a pointer or camera value

// What a page takes from a room (anyone in it may send anything): colour and visibility steps
// at most MAX_STEPS, queries at most MAX_QUERY characters, colours or schemes MAX_WHAT, label
// texts MAX_TEXT, labels MAX_ANNOTATIONS, measurements 2-4 atoms of the molecule shown.
const MAX_STEPS = 256;
const MAX_QUERY = 2048;
const MAX_WHAT = 64;
const MAX_TEXT = 128;
const MAX_ANNOTATIONS = 2000;
const MAX_SETTING_CHARS = 60000;  // under the server's 64 KiB for one setting frame
const MOLECULAR = new Set(['colors', 'hidden', 'selection', 'annotations']);

const isEmpty = (value) => (typeof value === 'string' ? !value.trim()
  : Array.isArray(value) ? !value.length
    : !value || (!value.labels?.length && !value.measures?.length));
// The oldest steps go until the list fits one setting frame (what a page would not type).
function fitted(steps) {
  while (steps.length && JSON.stringify(steps).length > MAX_SETTING_CHARS) steps = steps.slice(1);
  return steps;
}
const isQuery = (q) => typeof q === 'string' && q.length <= MAX_QUERY;
const isAtom = (viewer, i) => Number.isInteger(i) && i >= 0 && i < viewer.stats().atoms;

export function joinRoom(viewer, name, {
  url = roomUrl(name), invite = inviteInAddress(), ui = true, name: person = null, color = null,
  password = null,
} = {}) {
  const room = new EventTarget();
  Object.assign(room, {
    members: 0, state: 'connecting', invite, epoch: null, seq: 0, name, roster: [], you: null,
  });
  const client = randomHex(16);
  let socket = null;
  let welcomed = false;     // the room's state has come: changes are counted and sent
  let closed = false;       // room.close() was called
  let failures = 0, retryTimer = null;
  let applying = false;     // a change that came from the room is not sent back to it
  let pending = Promise.resolve();  // room frames are applied one after another, in order
  // Frames sent and not yet answered (each is answered, in order, by an ack or an error), and
  // changes made while not connected (a setting's last value, edits and molecules in order).
  let unacked = [], offline = [];
  let errorAnswers = 0;     // an error answers the oldest unacked frame unless a close follows

  const emit = (type, detail) => room.dispatchEvent(new CustomEvent(type, { detail }));
  const setState = (state) => {
    if (room.state === state) return;
    room.state = state;
    emit('state', state);
  };

  const send = (frame, key) => {
    if (applying) return;
    if (welcomed && socket.readyState === WebSocket.OPEN) {
      socket.send(frame);
      unacked.push({ frame, key });
      return;
    }
    // Away: keep it for when the room is back.
    if (key === '') offline = offline.filter((c) => c.key !== 'edit' && c.key !== 'highlight');
    else if (key !== 'edit') offline = offline.filter((c) => c.key !== key);
    offline.push({ frame, key });
  };
  const setting = (key, value) => send(`${key}\n${JSON.stringify(value)}`, key);

  // Local changes go out: wrap the viewer's own calls, so the page's controls, the element and
  // scripts all share through the one path.
  const { loadBytes, setStyle, setShaderParam } = viewer;
  viewer.loadBytes = async function (bytes, options) {
    if (!applying) {
      const head = new TextEncoder().encode(`${options.name}\n`);
      const frame = new Uint8Array(head.length + bytes.length);
      frame.set(head);
      frame.set(bytes, head.length);
      send(frame, '');
    }
    return loadBytes.call(this, bytes, options);
  };
  viewer.setStyle = function (style) {
    const result = setStyle.call(this, style);
    setting('style', style);
    return result;
  };
  viewer.setShaderParam = function (target, param, value) {
    setShaderParam.call(this, target, param, value);
    // An element class is its own key; a selection query (spaces, quotes) travels in the value.
    if (/^[A-Za-z]+$/.test(target)) setting(`shader/${target}/${param}`, value);
    else setting(`shader/${queryKey(target)}/${param}`, { target, value });
  };
  // Shader styles and loaded shaders are settings too: a style per target, and a shader's text
  // once per name (the room keeps the latest of each key, so a late joiner gets both).
  const onShaderStyle = ({ detail: { target, name } }) =>
    setting(`shaderstyle/${/^[A-Za-z]+$/.test(target) ? target : queryKey(target)}`, { target, name });
  const onShaderLoad = ({ detail: { name, text, language, entry } }) =>
    setting(`shaderload/${name.replace(/[^A-Za-z0-9_-]/g, '_').slice(0, 100)}`, { name, text, language, entry });
  viewer.addEventListener('shaderstyle', onShaderStyle);
  viewer.addEventListener('shaderload', onShaderLoad);
  const onPick = (e) => setting('highlight', e.detail && e.detail.kind !== 'shape' ? e.detail.index : -1);
  viewer.addEventListener('pick', onPick);
  // Edits go out with absolute positions, so replaying them in order gives every member the
  // same molecule (the room keeps them for newcomers, after the molecule).
  // Deletions, fragments, undo and redo replay by what they did (a query, a name and anchor),
  // so every member's molecule goes through the same steps.
  const onEdit = ({ detail: { op, atom, element, bondTo, x, y, z, query, name } }) => {
    if (op === 'add') setting('edit', { op, atom, element, bondTo, x, y, z });
    else if (op === 'move') setting('edit', { op, atom, x, y, z });
    else if (op === 'delete') setting('edit', { op, query });
    else if (op === 'fragment') setting('edit', { op, name, bondTo });
    else if (op === 'undo' || op === 'redo') setting('edit', { op });
  };
  viewer.addEventListener('edit', onEdit);

  // Colours, hidden atoms, the selection and the labels and measurements are settings too,
  // each the whole of it (the room keeps the latest, so a late joiner gets the end state, and
  // applying one twice changes nothing): `colors` the viewer's step list, `hidden` the steps
  // of hide/show/isolate since the last show of everything, `selection` the highlighted query,
  // `annotations` the labels (atom, text) and measurements (atoms). Undoing a colour fires
  // 'color' with the steps it restores, so it goes out the same way. What came from the room
  // is applied with `applying` set, so its events send nothing back.
  const molecular = new Map();  // key -> whether the room's last value of it is not empty
  const share = (key, value, empty) => {
    molecular.set(key, !empty);
    setting(key, value);
  };
  // The hide/show/isolate steps since everything was last shown (or the molecule's atoms were
  // renumbered, which the core clears its hidden bits for), as this page's core has them.
  let hiddenSteps = [];
  const onVisibility = ({ detail: { query, hidden, isolated } }) => {
    const q = String(query);
    if (isolated) hiddenSteps.push([q, false], [`not (${q})`, true]);
    else if (q === 'all' && !hidden) hiddenSteps = [];
    else hiddenSteps.push([q, !!hidden]);
    if (!applying) share('hidden', fitted(hiddenSteps.slice(-MAX_STEPS)), !hiddenSteps.length);
  };
  const annotationValue = () => {
    const items = viewer.annotations();
    return {
      labels: items.filter((i) => i.kind === 'label').map((i) => [i.atoms[0], i.text]),
      measures: items.filter((i) => i.kind === 'measure').map((i) => i.atoms),
    };
  };
  const shareColors = () => { if (!applying) share('colors', fitted(viewer._colorSteps.slice(-MAX_STEPS)), !viewer._colorSteps.length); };
  const shareSelection = ({ detail: { query } }) => { if (!applying) share('selection', String(query).slice(0, MAX_QUERY), !String(query).trim()); };
  const shareAnnotations = () => {
    if (applying) return;
    const value = annotationValue();
    while (JSON.stringify(value).length > MAX_SETTING_CHARS && value.labels.length) value.labels.pop();
    share('annotations', value, !value.labels.length && !value.measures.length);
  };
  // An edit that renumbers atoms clears the labels and measurements (the viewer does), the
  // hidden and highlighted bits (the core does) without an event: the room's copies go too,
  // or a late joiner would get them back on other atoms.
  const afterEdit = () => {
    if (hiddenSteps.length && !viewer.native.countAtomFlag('hidden')) {
      hiddenSteps = [];
      if (!applying) share('hidden', [], true);
    }
    if (applying) return;
    if (molecular.get('selection') && !viewer.native.countAtomFlag('marked')) share('selection', '', true);
    if (molecular.get('annotations') && !viewer.annotations().length) shareAnnotations();
  };
  viewer.addEventListener('color', shareColors);
  viewer.addEventListener('visibility', onVisibility);
  viewer.addEventListener('selection', shareSelection);
  viewer.addEventListener('annotation', shareAnnotations);
  viewer.addEventListener('edit', afterEdit);
  // A new molecule drops its colours, hidden atoms, selection and annotations here; the
  // room's, which name the old one's atoms, are emptied after it.
  const afterLoad = () => {
    hiddenSteps = [];
    if (applying) return;
    const empty = { colors: [], hidden: [], selection: '', annotations: { labels: [], measures: [] } };
    for (const [key, value] of Object.entries(empty)) if (molecular.get(key)) share(key, value, true);
  };
  viewer.addEventListener('load', afterLoad);

  const apply = async (action) => {
    applying = true;
    viewer._remote = true;  // not this page's to undo (viewer.js _remember)
    try { await action(); } finally { applying = false; viewer._remote = false; }
  };
  const applyText = (key, body) => {
    pending = pending.then(() => apply(() => {
      const value = JSON.parse(body);
      if (MOLECULAR.has(key)) molecular.set(key, !isEmpty(value));
      return applySetting(viewer, key, value);
    }))
      .catch((error) => emit('error', String(error.message || error)));
  };
  const answered = () => { unacked.shift(); };

  const onMessage = (e) => {
    if (errorAnswers > 0) {  // no close came after that error: it answered a frame
      errorAnswers = 0;
      answered();
    }
    if (e.data instanceof ArrayBuffer) {
      const bytes = new Uint8Array(e.data);
      const newline = bytes.indexOf(10);
      const fileName = new TextDecoder().decode(bytes.subarray(0, newline));
      if (welcomed) room.seq += 1;
      // Settings that follow wait for the molecule, whose load replaces the scene.
      pending = pending.then(() => apply(() => {
        for (const key of molecular.keys()) molecular.set(key, false);
        return viewer.loadBytes(bytes.slice(newline + 1), { name: fileName });
      }));
      return;
    }
    const text = String(e.data);
    const newline = text.indexOf('\n');
    const key = text.slice(0, newline), body = text.slice(newline + 1);
    if (key === 'members') {
      room.members = Number(body);
      emit('members', room.members);
    } else if (key === 'roster') {
      room.roster = JSON.parse(body);
      emit('roster', room.roster);
    } else if (key === 'pointer' || key === 'camera') {
      // Ephemeral: "KEY\nID\nVALUE", neither numbered nor kept.
      const at = body.indexOf('\n');
      const from = body.slice(0, at);
      const detail = { kind: key, from, member: room.roster.find((m) => m.id === from) || null,
                       value: JSON.parse(body.slice(at + 1)) };
      emit('presence', detail);
    } else if (key === 'error') {
      errorAnswers = 1;
      room.lastError = body;
      emit('error', body);
    } else if (key === 'ack') {
      room.seq = Number(body);
      answered();
    } else if (key === 'state') {
      // The room's edits and settings in one frame (a snapshot), each as it was sent.
      for (const frame of JSON.parse(body)) {
        const at = frame.indexOf('\n');
        applyText(frame.slice(0, at), frame.slice(at + 1));
      }
    } else if (key === 'welcome') {
      welcome(JSON.parse(body));
    } else {
      if (welcomed) room.seq += 1;
      applyText(key, body);
    }
  };

  const welcome = (w) => {
    const reset = room.epoch !== null && w.epoch !== room.epoch;
    Object.assign(room, { epoch: w.epoch, seq: w.seq, you: w.you ?? null });
    if (w.invite && w.invite !== room.invite) {
      room.invite = w.invite;
      keepInviteInAddress(w.invite);
      emit('invite', room.invite);
    }
    welcomed = true;
    failures = 0;
    room.lastError = null;
    setState('connected');
    if (reset) emit('reset', 'the room was reset (its server restarted or forgot it): what it held is gone');
    // What was sent and not answered, then what changed while away, goes (again) now. An edit
    // that adds an atom is not sent twice: after a snapshot it may be in it already.
    const again = unacked.filter((c) => w.resumed || !c.frame.startsWith?.('edit\n{"op":"add"'));
    const out = [...again, ...offline];
    unacked = [];
    offline = [];
    for (const c of out) send(c.frame, c.key);
  };

  const connect = () => {
    retryTimer = null;
    const target = new URL(url, typeof location === 'undefined' ? undefined : location.href);
    if (room.invite) target.searchParams.set('invite', room.invite);
    target.searchParams.set('client', client);
    if (person) target.searchParams.set('name', person);
    if (color) target.searchParams.set('color', color);
    if (password) target.searchParams.set('password', password);
    if (room.epoch) {
      target.searchParams.set('epoch', room.epoch);
      target.searchParams.set('since', String(room.seq));
    }
    const ws = new WebSocket(target);
    socket = ws;
    ws.binaryType = 'arraybuffer';
    welcomed = false;
    errorAnswers = 0;
    ws.addEventListener('open', () => emit('open', url));
    ws.addEventListener('message', onMessage);
    ws.addEventListener('close', () => {
      if (socket !== ws) return;
      welcomed = false;
      errorAnswers = 0;  // an error before a close is the connection's, not a frame's
      if (closed) return;
      // A room that will not have this page (it is private and the invite is wrong) is not
      // tried again: the page is offline until it is opened with the room's invite link.
      if (/invite/.test(room.lastError || '')) {
        setState('offline');
        return;
      }
      failures += 1;
      setState(failures > OFFLINE_AFTER ? 'offline' : 'reconnecting');
      const backoff = Math.min(MAX_BACKOFF_MS, 250 * 2 ** Math.min(failures, 10));
      retryTimer = setTimeout(connect, backoff / 2 + Math.random() * backoff / 2);
    });
  };

  room.close = () => {
    closed = true;
    clearTimeout(retryTimer);
    socket.close();
    viewer.removeEventListener('pick', onPick);
    viewer.removeEventListener('edit', onEdit);
    viewer.removeEventListener('shaderstyle', onShaderStyle);
    viewer.removeEventListener('shaderload', onShaderLoad);
    viewer.removeEventListener('color', shareColors);
    viewer.removeEventListener('visibility', onVisibility);
    viewer.removeEventListener('selection', shareSelection);
    viewer.removeEventListener('annotation', shareAnnotations);
    viewer.removeEventListener('edit', afterEdit);
    viewer.removeEventListener('load', afterLoad);
    Object.assign(viewer, { loadBytes, setStyle, setShaderParam });
    setState('offline');
    emit('close', url);
  };
  // Ephemeral frames go only while connected (one missed is superseded by the next); the
  // server answers none of them, so they are not counted among the frames awaiting answers.
  const ephemeral = (kind, value) => {
    const frame = `${kind}\n${JSON.stringify(value)}`;
    if (new TextEncoder().encode(frame).length - kind.length - 1 > MAX_EPHEMERAL_BYTES)
      throw new Error(`${kind}: at most ${MAX_EPHEMERAL_BYTES} bytes of JSON`);
    if (!welcomed || socket.readyState !== WebSocket.OPEN) return false;
    socket.send(frame);
    return true;
  };
  room.sendPointer = (value) => ephemeral('pointer', value);
  room.sendCamera = (value) => ephemeral('camera', value);
  room.onPresence = (f) => {
    const listener = (e) => f(e.detail);
    room.addEventListener('presence', listener);
    return () => room.removeEventListener('presence', listener);
  };
  // Loses the connection as a network would (tests): the page reconnects and resumes.
  room.dropConnection = () => socket.close();
  // Resolves once every frame received so far has been applied (tests wait on it).
  room.settled = () => pending;
  // The link that lets someone else in: this page, the room, the invite (in the fragment, which
  // browsers never send to a server or in a Referer).
  room.inviteLink = () => {
    if (typeof location === 'undefined') return null;
    const link = new URL(location.href);
    link.hash = room.invite ? `invite=${room.invite}` : '';
    return link.href;
  };
  if (ui && typeof document !== 'undefined') showRoom(room);
  connect();
  return room;
}

function roomUrl(name) {
  const scheme = location.protocol === 'https:' ? 'wss:' : 'ws:';
  return `${scheme}//${location.host}/muse/${encodeURIComponent(name)}`;
}

function inviteInAddress() {
  if (typeof location === 'undefined') return null;
  const fromHash = new URLSearchParams(location.hash.slice(1)).get('invite');
  return fromHash || new URLSearchParams(location.search).get('invite');
}

function keepInviteInAddress(invite) {
  if (typeof location === 'undefined' || typeof history === 'undefined') return;
  const here = new URL(location.href);
  here.searchParams.delete('invite');
  const hash = new URLSearchParams(here.hash.slice(1));
  hash.set('invite', invite);
  here.hash = hash.toString();
  history.replaceState(history.state, '', here.href);
}

function randomHex(bytes) {
  const a = new Uint8Array(bytes);
  crypto.getRandomValues(a);
  return Array.from(a, (b) => b.toString(16).padStart(2, '0')).join('');
}

// The room's line in the page: its state and, in a private room, the invite link to share.
function showRoom(room) {
  const status = document.getElementById('status');
  if (!status) return;
  const line = document.createElement('span');
  line.id = 'muse';
  const state = document.createElement('span');
  state.id = 'muse-state';
  const link = document.createElement('a');
  link.id = 'muse-invite';
  link.textContent = 'invite link';
  link.hidden = true;
  const copy = document.createElement('button');
  copy.type = 'button';
  copy.id = 'muse-copy';
  copy.textContent = 'Copy';
  copy.hidden = true;
  copy.addEventListener('click', () => navigator.clipboard?.writeText(room.inviteLink()));
  line.append(' ', state, ' ', link, ' ', copy);
  status.after(line);
  const words = { connecting: 'connecting…', connected: 'connected', reconnecting: 'reconnecting…', offline: 'offline' };
  let note = '';  // the last reset, said until the connection is lost again
  const update = () => {
    if (room.state !== 'connected') note = '';
    state.textContent = `Room ${room.name}: ${words[room.state]}${note ? `; ${note}` : ''}`;
    state.dataset.state = room.state;
    const href = room.invite ? room.inviteLink() : null;
    link.hidden = copy.hidden = !href;
    if (href) {
      link.href = href;
      link.title = 'Anyone with this link can join the room';
    }
  };
  for (const type of ['state', 'invite', 'members']) room.addEventListener(type, update);
  room.addEventListener('reset', (e) => { note = e.detail; update(); });
  update();
}

// A key for a selection query: letters and digits (the room's key alphabet), the same on every page.
function queryKey(query) {
  let h = 0x811c9dc5;  // FNV-1a, 32 bits
  for (const c of new TextEncoder().encode(query)) h = Math.imul(h ^ c, 0x01000193) >>> 0;
  return `q${h.toString(16)}`;
}

const waiting = new WeakMap();  // viewer -> Map(target -> style) waiting for their shader
function waitingStyles(viewer) {
  if (!waiting.has(viewer)) waiting.set(viewer, new Map());
  return waiting.get(viewer);
}
function retryStyles(viewer) {
  const styles = waitingStyles(viewer);
  for (const [target, name] of [...styles]) if (viewer.setShaderStyle(target, name).ok) styles.delete(target);
}

// Another page's undo of an edit takes back the last edit here, even where this page's own
// history has a style or colour change after it (viewer.undo() would take that back instead).
function undoEdit(viewer, op) {
  const [from, to] = op === 'undo' ? [viewer._undo, viewer._redo] : [viewer._redo, viewer._undo];
  const at = from.map((e) => e.kind).lastIndexOf('edit');
  if (at >= 0) to.push(...from.splice(at, 1));
  // (What viewer.undo() does for an edit on top; the core has its own history of the edits.)
  return viewer._changed({ op }, op === 'undo' ? viewer.native.undo() : viewer.native.redo());
}

function applySetting(viewer, key, value) {
  if (key === 'style') return viewer.setStyle(value);
  if (key === 'highlight') {
    if (!Number.isInteger(value)) throw new Error('highlight: not an atom index');
    return value < 0 || !isAtom(viewer, value) ? viewer.clearPick() : viewer.select(value);
  }
  if (key === 'colors') {
    if (!Array.isArray(value) || value.length > MAX_STEPS ||
        !value.every((s) => Array.isArray(s) && s.length === 2 && isQuery(s[0]) &&
                            typeof s[1] === 'string' && s[1].length <= MAX_WHAT))
      throw new Error(`colors: not a list of at most ${MAX_STEPS} [query, colour] steps`);
    if (JSON.stringify(value) === JSON.stringify(viewer._colorSteps)) return;
    return viewer._setColorSteps(value);
  }
  if (key === 'hidden') {
    if (!Array.isArray(value) || value.length > MAX_STEPS ||
        !value.every((s) => Array.isArray(s) && s.length === 2 && isQuery(s[0]) && typeof s[1] === 'boolean'))
      throw new Error(`hidden: not a list of at most ${MAX_STEPS} [query, hidden] steps`);
    // Everything shown, then the steps: the same atoms hidden as on the page that sent them.
    // (This page's older hide and show steps are dropped: the show of everything ends them.)
    viewer._atomFlags = viewer._atomFlags.filter(([, flag]) => flag !== 'hidden');
    viewer.show('all');
    for (const [query, hidden] of value) if (hidden) viewer.hide(query); else viewer.show(query);
    return;
  }
  if (key === 'selection') {
    if (!isQuery(value)) throw new Error('selection: not a query');
    return viewer.select(value);
  }
  if (key === 'annotations') {
    const { labels, measures } = value || {};
    if (!Array.isArray(labels) || !Array.isArray(measures) || labels.length + measures.length > MAX_ANNOTATIONS ||
        !labels.every((l) => Array.isArray(l) && l.length === 2 && isAtom(viewer, l[0]) &&
                             typeof l[1] === 'string' && l[1].length <= MAX_TEXT) ||
        !measures.every((m) => Array.isArray(m) && m.length >= 2 && m.length <= 4 && m.every((i) => isAtom(viewer, i))))
      throw new Error(`annotations: not labels and measurements of this molecule's atoms (at most ${MAX_ANNOTATIONS})`);
    viewer.clearAnnotations();
    // A label is the atom and its text, drawn as text (never markup).
    for (const [atom, text] of labels) viewer._annotations.add('label', [atom], text);
    for (const atoms of measures) viewer.addMeasurement(...atoms);
    if (labels.length) viewer.dispatchEvent(new CustomEvent('annotation', { detail: { kind: 'label', query: null, count: labels.length } }));
    return;
  }
  if (key === 'edit') {
    if (value.op === 'move') return viewer.moveAtom(value.atom, value.x, value.y, value.z);
    if (value.op === 'add') {
      const added = viewer.addAtom(value.element, { bondTo: value.bondTo, x: value.x, y: value.y, z: value.z });
      if (added.atom !== value.atom) throw new Error(`edit: the room added atom ${value.atom}, this page ${added.atom}`);
    }
    if (value.op === 'delete') return viewer.deleteAtoms(value.query);
    if (value.op === 'fragment') return viewer.addFragment(value.name, { bondTo: value.bondTo });
    if (value.op === 'undo' || value.op === 'redo') return undoEdit(viewer, value.op);
    return;
  }
  if (key.startsWith('shaderload/')) {
    return viewer.loadShader(value.text, { name: value.name, language: value.language, entry: value.entry })
      .then(() => retryStyles(viewer));
  }
  if (key.startsWith('shaderstyle/')) {
    const r = viewer.setShaderStyle(value.target, value.name);
    // A style whose shader has not come yet (its text may follow in the room's order) waits.
    if (!r.ok) waitingStyles(viewer).set(value.target, value.name);
    return;
  }
  const shader = key.match(/^shader\/([A-Za-z0-9]+)\/([A-Za-z0-9_]+)$/);
  if (shader && value && typeof value === 'object' && !Array.isArray(value))
    return viewer.setShaderParam(value.target, shader[2], value.value);
  if (shader) return viewer.setShaderParam(shader[1], shader[2], value);
  // A key this page does not know (a newer page's) is left alone.
}

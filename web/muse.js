// MUSE, the page's side: joins a room of `shaderx3d serve` (ws://<host>/muse/<room>) and keeps
// one viewer in step with everyone else in it: the molecule loaded, the style, every shader
// parameter, the highlighted atom and every edit (atoms moved and added). The frames are those of src/muse/README.md: a molecule is
// a binary frame "name\n<file bytes>", a setting a text frame "key\n<JSON value>".
//
//   const room = joinRoom(viewer, 'lab');   // room.members, room.close(); events on room:
//   room.addEventListener('members' | 'error' | 'open' | 'close', e => e.detail)

export function joinRoom(viewer, name, { url = roomUrl(name) } = {}) {
  const room = new EventTarget();
  room.members = 0;
  const socket = new WebSocket(url);
  socket.binaryType = 'arraybuffer';
  let applying = false;  // a change that came from the room is not sent back to it
  let pending = Promise.resolve();  // room frames are applied one after another, in order
  const send = (frame) => { if (!applying && socket.readyState === WebSocket.OPEN) socket.send(frame); };
  const setting = (key, value) => send(`${key}\n${JSON.stringify(value)}`);

  // Local changes go out: wrap the viewer's own calls, so the page's controls, the element and
  // scripts all share through the one path.
  const { loadBytes, setStyle, setShaderParam } = viewer;
  viewer.loadBytes = async function (bytes, options) {
    if (!applying) {
      const head = new TextEncoder().encode(`${options.name}\n`);
      const frame = new Uint8Array(head.length + bytes.length);
      frame.set(head);
      frame.set(bytes, head.length);
      send(frame);
    }
    return loadBytes.call(this, bytes, options);
  };
  viewer.setStyle = function (style) {
    const result = setStyle.call(this, style);
    setting('style', style);
    return result;
  };
  viewer.setShaderParam = function (elementClass, param, value) {
    setShaderParam.call(this, elementClass, param, value);
    setting(`shader/${elementClass}/${param}`, value);
  };
  const onPick = (e) => setting('highlight', e.detail && e.detail.kind !== 'shape' ? e.detail.index : -1);
  viewer.addEventListener('pick', onPick);
  // Edits go out with absolute positions, so replaying them in order gives every member the
  // same molecule (the room keeps them for newcomers, after the molecule).
  const onEdit = ({ detail: { op, atom, element, bondTo, x, y, z } }) =>
    setting('edit', op === 'add' ? { op, atom, element, bondTo, x, y, z } : { op, atom, x, y, z });
  viewer.addEventListener('edit', onEdit);

  const apply = async (action) => {
    applying = true;
    try { await action(); } finally { applying = false; }
  };
  socket.addEventListener('open', () => room.dispatchEvent(new CustomEvent('open', { detail: url })));
  socket.addEventListener('message', (e) => {
    if (e.data instanceof ArrayBuffer) {
      const bytes = new Uint8Array(e.data);
      const newline = bytes.indexOf(10);
      const fileName = new TextDecoder().decode(bytes.subarray(0, newline));
      // Settings that follow wait for the molecule, whose load replaces the scene.
      pending = pending.then(() => apply(() => viewer.loadBytes(bytes.slice(newline + 1), { name: fileName })));
      return;
    }
    const text = String(e.data);
    const newline = text.indexOf('\n');
    const key = text.slice(0, newline), body = text.slice(newline + 1);
    if (key === 'members') {
      room.members = Number(body);
      room.dispatchEvent(new CustomEvent('members', { detail: room.members }));
      return;
    }
    if (key === 'error') {
      room.dispatchEvent(new CustomEvent('error', { detail: body }));
      return;
    }
    pending = pending.then(() => apply(() => applySetting(viewer, key, JSON.parse(body))))
      .catch((error) => room.dispatchEvent(new CustomEvent('error', { detail: String(error.message || error) })));
  });
  socket.addEventListener('close', () => room.dispatchEvent(new CustomEvent('close', { detail: url })));

  room.close = () => {
    socket.close();
    viewer.removeEventListener('pick', onPick);
    viewer.removeEventListener('edit', onEdit);
    Object.assign(viewer, { loadBytes, setStyle, setShaderParam });
  };
  // Resolves once every frame received so far has been applied (tests wait on it).
  room.settled = () => pending;
  return room;
}

function roomUrl(name) {
  const scheme = location.protocol === 'https:' ? 'wss:' : 'ws:';
  return `${scheme}//${location.host}/muse/${encodeURIComponent(name)}`;
}

function applySetting(viewer, key, value) {
  if (key === 'style') return viewer.setStyle(value);
  if (key === 'highlight') {
    return value < 0 ? viewer.clearPick() : viewer.select(value);
  }
  if (key === 'edit') {
    if (value.op === 'move') return viewer.moveAtom(value.atom, value.x, value.y, value.z);
    if (value.op === 'add') {
      const added = viewer.addAtom(value.element, { bondTo: value.bondTo, x: value.x, y: value.y, z: value.z });
      if (added.atom !== value.atom) throw new Error(`edit: the room added atom ${value.atom}, this page ${added.atom}`);
    }
    return;
  }
  const shader = key.match(/^shader\/([A-Za-z]+)\/([A-Za-z]+)$/);
  if (shader) return viewer.setShaderParam(shader[1], shader[2], value);
  // A key this page does not know (a newer page's) is left alone.
}

// The page's shader panel: pick a target (an element class or a selection query), give it a
// shader style, tune the style's parameters (each a slider with its value beside it, or a
// colour), and drop a Cg, HLSL or GLSL fragment shader to add a style of one's own. Every
// list and range comes from the viewer (the shader manifests through the core); nothing here
// repeats them.
const SHADER_FILES = '.cg,.hlsl,.fx,.frag,.glsl,.fs';

const el = (tag, props = {}, ...children) => {
  const node = Object.assign(document.createElement(tag), props);
  node.append(...children);
  return node;
};
const hex = (rgb) => '#' + rgb.map((v) => Math.round(Math.min(1, Math.max(0, v)) * 255).toString(16).padStart(2, '0')).join('');
const unhex = (h) => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16) / 255);
const shown = (x) => (Math.abs(x) >= 100 ? x.toFixed(0) : Math.abs(x) >= 10 ? x.toFixed(1) : x.toFixed(2));

export function mountShaderPanel(viewer, container) {
  container.textContent = '';
  container.setAttribute('aria-labelledby', 'shader-panel-title');
  const target = el('select', { id: 'shader-target' });
  const query = el('input', { id: 'shader-query', type: 'text', placeholder: 'resname HEM, chain A and name CA', hidden: true });
  const style = el('select', { id: 'shader-style' });
  const params = el('div', { id: 'shader-params' });
  const message = el('p', { id: 'shader-message', className: 'shader-message' });
  message.setAttribute('role', 'status');
  const file = el('input', { type: 'file', accept: SHADER_FILES, id: 'shader-file', hidden: true });
  const load = el('button', { type: 'button', id: 'shader-load', textContent: 'Load shader…' });
  const drop = el('div', { className: 'shader-drop', id: 'shader-drop' },
    'Drop a Cg, HLSL or GLSL fragment shader here (', SHADER_FILES.replaceAll(',', ' '), ') or ', load);
  container.append(
    el('h2', { id: 'shader-panel-title', textContent: 'Shader style' }),
    el('label', {}, 'Atoms ', target), query,
    el('label', {}, 'Style ', style),
    params, drop, file, message);

  for (const cls of viewer.elementClasses()) target.append(el('option', { value: cls, textContent: cls }));
  target.append(el('option', { value: '', textContent: 'Selection…' }));

  const current = () => (target.value || query.value.trim());
  const say = (text, isError = false) => { message.textContent = text; message.classList.toggle('error', isError); };

  function fillStyles() {
    const chosen = style.value;
    style.textContent = '';
    for (const s of viewer.shaderStyles())
      style.append(el('option', { value: s.name, textContent: s.library ? s.title : `${s.title} (loaded)` }));
    if (chosen) style.value = chosen;
  }

  // The parameters of the target's style, from the manifest (or the loaded shader's uniforms).
  function fillParams() {
    params.textContent = '';
    const t = current();
    if (!t) return;
    const name = viewer.getShaderStyle(t);
    if (name === null) { style.value = ''; return; }  // a selection with no style of its own yet
    style.value = name;
    const isClass = !!target.value;
    const defs = name === 'atom' && isClass ? viewer.shaderParams() : viewer.styleParams(name);
    for (const p of defs || []) {
      const value = viewer.getShaderParam(t, p.name);
      const row = el('div', { className: 'shader-param' });
      const label = el('span', { className: 'shader-param-name', textContent: p.name });
      row.append(label);
      if (p.widget === 'color') {
        const input = el('input', { type: 'color', value: hex(value.slice(0, 3)) });
        input.setAttribute('aria-label', `${t} ${p.name}`);
        input.dataset.param = p.name;
        input.addEventListener('input', () => viewer.setShaderParam(t, p.name, p.count === 4 ? [...unhex(input.value), value[3]] : unhex(input.value)));
        row.append(input);
      } else {
        const values = Array.isArray(value) ? [...value] : [value];
        values.forEach((v, k) => {
          const input = el('input', { type: 'range', min: p.min, max: p.max, step: p.step || 'any', value: v });
          const out = el('output', { textContent: shown(v) });
          input.setAttribute('aria-label', `${t} ${p.name}${values.length > 1 ? ` ${'xyzw'[k]}` : ''}`);
          input.dataset.param = p.name;
          input.addEventListener('input', () => {
            values[k] = Number(input.value);
            out.textContent = shown(values[k]);
            viewer.setShaderParam(t, p.name, values.length > 1 ? [...values] : values[0]);
          });
          row.append(input, out);
        });
      }
      params.append(row);
    }
  }

  target.addEventListener('change', () => { query.hidden = !!target.value; say(''); fillParams(); });
  query.addEventListener('change', () => { say(''); fillParams(); });
  style.addEventListener('change', () => {
    const t = current();
    if (!t) { say('type a selection first (e.g. resname HEM)', true); return; }
    const r = viewer.setShaderStyle(t, style.value);
    if (!r.ok) { say(r.column ? `${r.error}` : r.error, true); fillParams(); return; }
    say(r.count !== undefined ? `${style.value} on ${r.count} atoms (${t})` : `${style.value} on ${t}`);
    fillParams();
  });

  async function loadFile(f) {
    const text = await f.text();
    const r = await viewer.loadShader(text, { name: f.name });
    if (!r.ok) {
      // file:line:column: what, and the style shown stays as it was.
      say(`${f.name}:${r.line || 0}:${r.column || 0}: ${r.message || r.error}`, true);
      return;
    }
    fillStyles();
    const t = current();
    if (t) {
      const applied = viewer.setShaderStyle(t, r.name);
      if (!applied.ok) { say(applied.error, true); return; }
    }
    say(`${f.name} converted: style "${r.name}"${t ? ` on ${t}` : ''}`);
    fillParams();
  }
  load.addEventListener('click', () => file.click());
  file.addEventListener('change', () => { if (file.files[0]) loadFile(file.files[0]); file.value = ''; });
  for (const type of ['dragenter', 'dragover']) {
    drop.addEventListener(type, (e) => { e.preventDefault(); e.stopPropagation(); drop.classList.add('over'); });
  }
  drop.addEventListener('dragleave', () => drop.classList.remove('over'));
  drop.addEventListener('drop', (e) => {
    e.preventDefault();
    e.stopPropagation();  // not a molecule for the page's own drop zone
    drop.classList.remove('over');
    const f = e.dataTransfer?.files?.[0];
    if (f) loadFile(f);
  });

  // Changes made elsewhere (the JS API, a MUSE room) show here too.
  viewer.addEventListener('shaderstyle', () => fillParams());
  viewer.addEventListener('shaderload', () => fillStyles());
  viewer.addEventListener('load', () => fillParams());
  fillStyles();
  fillParams();
}

// The page's selection panel: a query in the selection language (src/chem/selection.h; the
// same language as `shaderx3d info --select`), and what to do with its atoms: highlight them,
// hide them, show them again, show only them, fit the view to them, colour them (a scheme or
// a colour), label them. An error names the column where the query went wrong.
const EXAMPLES = ['water', 'chain A', 'resname HEM', 'within 5 of resname HEM', 'element N', 'not protein'];

const el = (tag, props = {}, ...children) => {
  const node = Object.assign(document.createElement(tag), props);
  node.append(...children);
  return node;
};

export function mountSelectionPanel(viewer, container) {
  const paint = el('select', { id: 'select-color' },
    ...viewer.colorSchemes().map((c) => el('option', { value: c.name, textContent: c.label })),
    ...['red', 'orange', 'yellow', 'green', 'cyan', 'blue', 'white'].map((c) => el('option', { value: c, textContent: c })));
  paint.setAttribute('aria-label', 'Colour for the selection');
  container.textContent = '';
  container.setAttribute('aria-labelledby', 'selection-title');
  const query = el('input', { id: 'select-query', type: 'text', placeholder: EXAMPLES.join(', '),
                              spellcheck: false, autocomplete: 'off' });
  const list = el('datalist', { id: 'select-examples' }, ...EXAMPLES.map((e) => el('option', { value: e })));
  query.setAttribute('list', 'select-examples');
  const message = el('p', { id: 'select-message', className: 'select-message' });
  message.setAttribute('role', 'status');
  const button = (id, text, action) => {
    const b = el('button', { type: 'button', id, textContent: text });
    b.addEventListener('click', action);
    return b;
  };
  const say = (r, what) => {
    if (r.ok) {
      message.textContent = what(r.count);
      message.classList.remove('error');
      return;
    }
    const q = query.value;
    message.textContent = r.column ? `${r.error}: ${q.slice(0, r.column - 1)}⟨here⟩${q.slice(r.column - 1)}` : r.error;
    message.classList.add('error');
  };
  const run = () => say(viewer.select(query.value), (n) => `${n} atoms highlighted`);
  query.addEventListener('keydown', (e) => { if (e.key === 'Enter') run(); });
  container.append(
    el('h2', { id: 'selection-title', textContent: 'Selection' }),
    el('label', {}, 'Atoms ', query), list,
    el('div', { className: 'select-buttons' },
      button('select-highlight', 'Highlight', run),
      button('select-hide', 'Hide', () => say(viewer.hide(query.value), (n) => `${n} atoms hidden`)),
      button('select-show', 'Show', () => say(viewer.show(query.value || 'all'), (n) => `${n} atoms shown`)),
      button('select-isolate', 'Isolate', () => say(viewer.isolate(query.value || 'all'), (n) => `only these ${n} atoms shown`)),
      button('select-fit', 'Fit', () => say(viewer.fitTo(query.value || 'all'), (n) => `view fitted to ${n} atoms`)),
      button('select-label', 'Label', () => say(viewer.label(query.value || 'all'), (n) => `${n} atoms labelled`)),
      button('select-clear', 'Clear', () => {
        viewer.clearSelection(); viewer.show(); viewer.clearAnnotations('label'); message.textContent = '';
      })),
    el('div', { className: 'select-buttons' },
      el('label', {}, 'Colour ', paint),
      button('select-paint', 'Apply', () => say(viewer.color(query.value || 'all', paint.value), (n) => `${n} atoms coloured ${paint.value}`))),
    message);
  return { run: (q) => { query.value = q; run(); } };
}

// Labels and measurements over the view: text and dashed lines drawn on a 2D canvas laid over
// the WebGL one and re-projected every frame, so they stay upright and readable at any zoom
// (as Mol*'s and NGL's labels do) and cost nothing when there are none. They name atom
// indices, so an edit that renumbers atoms clears them (the viewer does).
export const MAX_LABELS = 500;  // per label() call: more text than that is not readable

export class Annotations {
  constructor(viewer) {
    this.viewer = viewer;
    this.items = [];  // { id, kind: 'label' | 'measure', atoms, text }
    this.nextId = 1;
    this.canvas = null;
  }

  add(kind, atoms, text) {
    const item = { id: this.nextId++, kind, atoms, text };
    this.items.push(item);
    this.viewer.invalidate();
    return item;
  }
  remove(id) {
    const before = this.items.length;
    this.items = this.items.filter((i) => i.id !== id);
    this.viewer.invalidate();
    return this.items.length !== before;
  }
  clear(kind = null) {
    this.items = kind ? this.items.filter((i) => i.kind !== kind) : [];
    this.viewer.invalidate();
  }

  // The overlay: a sibling of the view canvas, the same box, never taking the pointer.
  _overlay() {
    const view = this.viewer.canvas;
    if (!this.canvas) {
      const c = document.createElement('canvas');
      c.className = 'shaderx3d-annotations';
      c.setAttribute('aria-hidden', 'true');  // the panel lists the same text for screen readers
      Object.assign(c.style, { position: 'absolute', pointerEvents: 'none', left: '0', top: '0' });
      view.insertAdjacentElement('afterend', c);
      if (getComputedStyle(view.parentElement).position === 'static') view.parentElement.style.position = 'relative';
      this.canvas = c;
    }
    const c = this.canvas;
    Object.assign(c.style, { left: `${view.offsetLeft}px`, top: `${view.offsetTop}px`,
                             width: `${view.clientWidth}px`, height: `${view.clientHeight}px` });
    if (c.width !== view.width || c.height !== view.height) { c.width = view.width; c.height = view.height; }
    return c;
  }

  draw() {
    if (!this.items.length) {
      if (this.canvas) this.canvas.getContext('2d').clearRect(0, 0, this.canvas.width, this.canvas.height);
      return;
    }
    const c = this._overlay();
    const g = c.getContext('2d');
    g.clearRect(0, 0, c.width, c.height);
    const scale = c.width / Math.max(1, c.clientWidth);
    const at = (i) => {
      const p = this.viewer.atomScreenPosition(i);
      return p && p.depth > 0 ? { x: p.x * scale, y: p.y * scale } : null;
    };
    g.font = `${Math.round(12 * scale)}px system-ui, sans-serif`;
    g.textBaseline = 'middle';
    g.lineWidth = Math.max(1, 1.5 * scale);
    const text = (s, x, y) => {
      g.strokeStyle = 'rgba(0, 0, 0, 0.85)';
      g.lineWidth = 3 * scale;
      g.strokeText(s, x, y);
      g.fillStyle = '#fff';
      g.fillText(s, x, y);
    };
    for (const item of this.items) {
      const points = item.atoms.map(at);
      if (points.some((p) => !p)) continue;  // behind the eye
      if (item.kind === 'label') {
        text(item.text, points[0].x + 6 * scale, points[0].y);
        continue;
      }
      g.setLineDash([5 * scale, 4 * scale]);
      g.strokeStyle = '#ffd54a';
      g.lineWidth = Math.max(1, 1.5 * scale);
      g.beginPath();
      points.forEach((p, k) => (k ? g.lineTo(p.x, p.y) : g.moveTo(p.x, p.y)));
      g.stroke();
      g.setLineDash([]);
      const mid = points.length === 2
        ? { x: (points[0].x + points[1].x) / 2, y: (points[0].y + points[1].y) / 2 }
        : points[1];
      text(item.text, mid.x + 6 * scale, mid.y - 8 * scale);
    }
  }
}

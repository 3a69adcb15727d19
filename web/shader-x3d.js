// <shader-x3d src="x.pdb" display="ball-and-stick"></shader-x3d>: the embeddable element.
//
//   <script type="module" src="shader-x3d.js"></script>
//   <shader-x3d src="data/1crn.pdb" display="spacefill" style="width:400px;height:300px"></shader-x3d>
//
// Attributes: src (a URL beside the page), display (ball-and-stick, spacefill, sticks,
// wireframe), spin (pixels per frame). JS: el.load(urlOrBytes, {name}), el.setStyle(name),
// el.setShaderParam(elementClass, name, value), el.getShaderParam(...), el.viewer (the full
// Viewer API); events: 'pick' (detail: the atom or null), 'load', 'error' (they bubble).
//
// Its drawing buffer follows its own size (a ResizeObserver on the element), so a page can
// resize it at will. Its view takes the focus (Tab) and then the keys of keys.js turn, pan and
// zoom it; its accessible name is the label attribute or "Molecule view: FILE".
//
// WebGL contexts: browsers allow about 16 per page. Every element draws through ONE shared
// WebGL2 context (a hidden canvas) and copies its frame into its own 2D canvas, so a page can
// hold any number of elements; the cost is one copy per frame drawn, and only elements whose
// view changed are drawn.
import { Viewer } from './viewer.js';
import { bindViewKeys, KEYS_HELP } from './keys.js';
import { safeMessage } from './messages.js';

let shared = null;
function sharedCanvas() {
  if (!shared) {
    shared = document.createElement('canvas');
    shared.id = 'shaderx3d-shared-gl';
    shared.width = 1;
    shared.height = 1;
    shared.style.cssText = 'position:fixed;left:-10000px;top:0;width:1px;height:1px;pointer-events:none';
    shared.setAttribute('aria-hidden', 'true');
    document.body.append(shared);
  }
  return shared;
}

const template = document.createElement('template');
template.innerHTML = `<style>
  :host { display: inline-block; position: relative; width: 400px; height: 300px; background: #14161c; }
  canvas { width: 100%; height: 100%; display: block; }
  canvas:focus-visible { outline: 2px solid #6fb1ff; outline-offset: -3px; }
  .error { position: absolute; inset: auto 0 0 0; background: #5a1d1dee; color: #fff; font: 12px monospace;
    padding: 4px 6px; white-space: pre-wrap; }
</style><canvas part="canvas" tabindex="0" role="application" aria-roledescription="3D view"></canvas><div class="error" part="error" role="alert" hidden></div>`;

export class ShaderX3DElement extends HTMLElement {
  static get observedAttributes() { return ['src', 'display', 'spin', 'label']; }

  constructor() {
    super();
    this.attachShadow({ mode: 'open' }).append(template.content.cloneNode(true));
    this._canvas = this.shadowRoot.querySelector('canvas');
    this._error = this.shadowRoot.querySelector('.error');
    this.viewer = null;
    this.ready = new Promise((resolve) => { this._resolveReady = resolve; });
  }

  async connectedCallback() {
    if (this.viewer) return;
    if (!this.hasAttribute('role')) this.setAttribute('role', 'group');
    this._label(this.getAttribute('src'));
    this._canvas.setAttribute('aria-description', KEYS_HELP);
    this.viewer = await Viewer.create(sharedCanvas(), { view: this._canvas, autoResize: false });
    // The view's own size, not the shared canvas's, decides the drawing buffer.
    this._resizeObserver = new ResizeObserver(() => this.viewer?.resize());
    this._resizeObserver.observe(this._canvas);
    this._unbindKeys = bindViewKeys(this.viewer, this._canvas);
    for (const type of ['pick', 'load', 'error']) {
      this.viewer.addEventListener(type, (e) => {
        if (type === 'error') {
          this._error.textContent = safeMessage(e.detail.error);
          this._error.hidden = false;
        } else if (type === 'load') {
          this._error.hidden = true;
          this._label(e.detail.file);
        }
        this.dispatchEvent(new CustomEvent(type, { detail: e.detail, bubbles: true, composed: true }));
      });
    }
    this._applyStyle();
    if (this.hasAttribute('spin')) this.viewer.spin(Number(this.getAttribute('spin')) || 1);
    this._resolveReady(this);
    if (this.getAttribute('src')) await this.load(this.getAttribute('src'));
  }

  disconnectedCallback() {
    this._resizeObserver?.disconnect();
    this._unbindKeys?.();
    this.viewer?.destroy();
    this.viewer = null;
  }

  attributeChangedCallback(name, old, value) {
    if (name === 'label') this._label(this.viewer?.stats().file || this.getAttribute('src'));
    if (!this.viewer || old === value) return;
    if (name === 'src' && value) this.load(value);
    if (name === 'display') this._applyStyle();
    if (name === 'spin') this.viewer.spin(value === null ? 0 : Number(value) || 1);
  }

  // The element's and its view's accessible name: the label attribute, else the file shown.
  _label(file) {
    const name = this.getAttribute('label') || (file ? `Molecule view: ${String(file).split('/').pop()}` : 'Molecule view');
    this.setAttribute('aria-label', name);
    this._canvas.setAttribute('aria-label', name);
  }

  _applyStyle() {
    const style = this.getAttribute('display');
    if (!style) return;
    try { this.viewer.setStyle(style); } catch (error) {
      this._error.textContent = safeMessage(error.message);
      this._error.hidden = false;
    }
  }

  async load(source, options) { await this.ready; return this.viewer.load(source, options); }
  setStyle(name) { this.setAttribute('display', name); return this.viewer?.style; }
  setShaderParam(elementClass, name, value) { this.viewer.setShaderParam(elementClass, name, value); }
  getShaderParam(elementClass, name) { return this.viewer.getShaderParam(elementClass, name); }
  stats() { return this.viewer?.stats(); }
}

if (!customElements.get('shader-x3d')) customElements.define('shader-x3d', ShaderX3DElement);

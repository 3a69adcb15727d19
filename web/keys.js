// Keyboard navigation of a viewer whose view has the focus: the page's canvas and the
// <shader-x3d> element's both use this.
//
//   arrows turn, Shift+arrows pan, + and - zoom, Home resets, F fits, Esc clears the pick.
//
// A key press turns by TURN_PIXELS and pans by PAN_PIXELS, as a drag of that many CSS pixels
// does; ZOOM_FACTOR per press is about half the zoom of a wheel notch (exp(100 * 0.002) = 1.22
// in viewer.js).
export const TURN_PIXELS = 20;
export const PAN_PIXELS = 20;
export const ZOOM_FACTOR = 1.1;

// The words for the keys, for the page's help text and the element's label.
export const KEYS_HELP = 'Arrow keys turn, Shift+arrow keys pan, + and - zoom, Home resets the view, ' +
  'F fits the molecule, Esc clears the picked atom.';

// Binds the keys on `target` (a focusable element). Returns unbind().
export function bindViewKeys(viewer, target) {
  const arrows = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };
  const handler = (e) => {
    // An X3D scene with a KeySensor takes the keys (X3D 4.0, 21.4.1), the view does not.
    if (viewer.sceneKey?.('down', e.key).used) { e.preventDefault(); return; }
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const arrow = arrows[e.key];
    if (arrow) {
      if (e.shiftKey) viewer.pan(arrow[0] * PAN_PIXELS, arrow[1] * PAN_PIXELS);
      else viewer.orbit(arrow[0] * TURN_PIXELS, arrow[1] * TURN_PIXELS);
    } else if (e.key === '+' || e.key === '=') {
      viewer.zoom(1 / ZOOM_FACTOR);
    } else if (e.key === '-' || e.key === '_') {
      viewer.zoom(ZOOM_FACTOR);
    } else if (e.key === 'Home') {
      viewer.resetView();
    } else if (e.key === 'f' || e.key === 'F') {
      viewer.fit();
    } else if (e.key === 'Escape') {
      viewer.clearPick();
    } else {
      return;
    }
    e.preventDefault();  // arrows and Home would scroll the page
  };
  const up = (e) => { if (viewer.sceneKey?.('up', e.key).used) e.preventDefault(); };
  target.addEventListener('keydown', handler);
  target.addEventListener('keyup', up);
  return () => { target.removeEventListener('keydown', handler); target.removeEventListener('keyup', up); };
}

// The page's viewer: one molecule (or X3D scene) in one WebGL2 context, with the camera,
// the style, the shading table, the picked atom and the pick grid. web/viewer.js wraps it
// as the JS API (window.viewer); bindings_wasm.cpp lists what JS can call.
#pragma once

#include <emscripten/html5.h>
#include <emscripten/val.h>

#include <memory>
#include <string>

#include "chem/edit_history.h"
#include "chem/molecule.h"
#include "chem/secondary.h"
#include "render/camera.h"
#include "render/element_shading.h"
#include "render/molecule_geometry.h"
#include "render/molecule_renderer.h"
#include "render/occlusion.h"
#include "render/pick_grid.h"
#include "render/representation.h"
#include "render/scene_renderer.h"
#include "render/shader_styles.h"
#include "x3d/molecule_scene.h"
#include "x3d/scene.h"

namespace sx3d::wasm {

class Viewer {
 public:
  // canvas_selector: a CSS selector such as "#view". Viewers given the same selector share
  // one WebGL context (the embeddable element draws many views through one context).
  explicit Viewer(std::string canvas_selector);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  bool ok() const { return error_.empty(); }
  std::string error() const { return error_; }

  // A Uint8Array of n bytes inside wasm memory: JS copies a file's bytes into it once, then
  // calls load(), which reads them in place.
  emscripten::val input(size_t n);
  // Parses the input as `name` (the extension picks PDB, mmCIF, CML, X3D, VRML; else the
  // content). On success the new content replaces the old and the camera fits it; on failure
  // the old content stays. Returns {ok, kind, atoms, bonds, ...} or {ok:false, error, file,
  // line, column, message}.
  emscripten::val load(std::string name);

  // A style by name; "auto" (and every load until a style is set) picks the file's default
  // (render::default_style: cartoon for proteins, waters hidden).
  emscripten::val setStyle(std::string style);
  // The cartoon's or surface's opacity (0.05 to 1).
  void setMeshOpacity(float opacity);
  // What the mesh of the style shows: {kind, vertices, triangles, atoms, skipped: [...]}.
  emscripten::val meshInfo() const;
  std::string style() const { return render::style_name(style_); }
  // value: a number or an array of numbers. Returns {ok} or {ok:false, error}.
  emscripten::val setShaderParam(std::string element_class, std::string name,
                                 emscripten::val value);
  emscripten::val getShaderParam(std::string element_class, std::string name);

  // Shader styles (render/shader_styles.h; viewer_styles_wasm.cpp). target: an element
  // class ("Carbon", "O") or a selection query ("resname HEM"). setShaderParam and
  // getShaderParam take the same targets and the style's own parameter names.
  emscripten::val shaderStyles();
  emscripten::val setShaderStyle(std::string target, std::string name);
  emscripten::val getShaderStyle(std::string target);
  // The style's parameters (name, type, count, default, min, max, step, widget) in order.
  emscripten::val styleParams(std::string name);
  // Converts a dropped shader with the SLC: {ok, name} or {ok: false, error, line, column}.
  emscripten::val loadShader(std::string text, std::string name, std::string language,
                             std::string entry);
  // Drops every selection's own style (classes keep theirs).
  void clearSelectionStyles();
  // Marks (flag "marked": the highlight glow) or hides (flag "hidden": not drawn, not picked,
  // hides nothing) the atoms of a selection query, or clears that on them (on = false):
  // {ok, count} or {ok: false, error, column}. viewer_selection_wasm.cpp.
  emscripten::val setAtomFlag(std::string query, std::string flag, bool on);
  // The number of atoms with the flag.
  int countAtomFlag(std::string flag) const;
  // Fits the view to a selection's atoms: {ok, count} or {ok: false, error[, column]}.
  emscripten::val fitAtoms(std::string query);
  // Up to `limit` of a selection's atoms as [{index, text: "CA ALA 10 A"}]; null for a bad
  // query (select() says where it is wrong).
  emscripten::val labels(std::string query, int limit) const;
  // Colours a selection's atoms with a scheme ("chain", render/color_schemes.h) or a colour
  // ("#ff8000"), over what earlier calls gave (a query of "all" starts again): {ok, count} or
  // {ok: false, error[, column]}. Every representation follows. viewer_color_wasm.cpp.
  emscripten::val color(std::string query, std::string what);
  // The steps so far, [[query, what], ...]; clearColors() goes back to the element colours.
  emscripten::val colorSteps() const;
  void clearColors() {
    color_ops_.clear();
    if (kind_ == Kind::kMolecule) apply_colors();
  }

  void resize(int width, int height);
  void orbit(float dx, float dy);
  void zoom(float factor);
  void pan(float dx, float dy);
  void reset();
  void fit();
  // Draws one frame into the canvas; returns the number of draw calls.
  int draw();

  // Pick at drawing-buffer pixel (x, y): atom index or -1; sets the highlight.
  int pick(float x, float y);
  void setHighlight(int atom) { highlight_ = atom; }
  int highlight() const { return highlight_; }
  emscripten::val atomInfo(int atom) const;
  // pick() and then what was hit: atomInfo() for a molecule; for an X3D scene the shape
  // instance ({kind: "shape", type (Shape or the prototype), geometry (Box, ...), elementClass,
  // prototype, def, x, y, z, line}); null for nothing.
  emscripten::val pickInfo(float x, float y);
  // Pixel position (x, y, depth) of an atom's centre: for tests that click on atoms.
  emscripten::val atomScreenPosition(int atom) const;

  // An X3D scene's events (scene_events_wasm.cpp), at the page's time in seconds (X3D's
  // clock: since 1970). tick: TimeSensors; pointer: "move", "down", "up" or "leave" at
  // drawing-buffer pixel (x, y). Both return {redraw, active (call tick again next frame),
  // captured (a sensor holds the pointer: the view must not turn), over (a sensor's geometry
  // is under it)}.
  emscripten::val tick(double seconds);
  emscripten::val pointer(std::string action, float x, float y, double seconds);
  // A key for the scene's KeySensors: action "down" or "up", key as KeyboardEvent.key.
  // Answered as tick's, with {used: the scene has a KeySensor (the page may keep the key)}.
  emscripten::val key(std::string action, std::string key, double seconds);
  // The scene's Scripts for the page to run: [{id, def, line, source (null: external only),
  // fields: [{name, access, value: {type, data}}]}]; the events that reached them since the
  // last call: [{script, field, value, time}]; and their outputs back: outputs is
  // [[field, data], ...], answered as tick's, with {errors}.
  emscripten::val scripts();
  emscripten::val takeScriptEvents();
  emscripten::val scriptOutput(int script, emscripten::val outputs, double seconds);

  // Edits of the molecule shown (chem/edit.h), for the page and for MUSE to replay.
  // Each returns {ok, atom, x, y, z} or {ok:false, error} and changes nothing on error.
  emscripten::val moveAtom(int atom, float x, float y, float z);
  // Moves the atom, in the plane through it that faces the viewer, under drawing-buffer
  // pixel (x, y): what dragging it does.
  emscripten::val dragAtom(int atom, float x, float y);
  // Adds an atom of element `symbol` bonded to atom bond_to (-1: to none) at (x, y, z), or,
  // when x is NaN, where chem::place_bonded_atom puts it.
  emscripten::val addAtom(std::string symbol, int bond_to, float x, float y, float z);

  // Undoable edits (chem/edit_history.h; viewer_edit_wasm.cpp). A drag moves an atom many
  // times and becomes one edit when it ends: commitMove(atom, x, y, z), (x, y, z) where it was.
  emscripten::val commitMove(int atom, float x, float y, float z);
  emscripten::val deleteAtoms(std::string query);
  emscripten::val addFragment(std::string name, int anchor);
  emscripten::val fragmentNames() const;
  // {ok, kind} of the edit undone or redone, or {ok: false, error} when there is none.
  emscripten::val undo();
  emscripten::val redo();
  // The molecule as "pdb", "cif", "cml" or "sdf" text: {ok, text} or {ok: false, error}.
  emscripten::val save(std::string format) const;
  // Distance (2 atoms, A), angle (3) or dihedral (4, degrees): {ok, value} or {ok: false, error}.
  emscripten::val measure(emscripten::val atoms) const;

  emscripten::val stats() const;
  emscripten::val camera() const;
  // Puts back a view that camera() returned (center, distance, orientation, fieldOfView): the
  // page restores it after rebuilding a core that failed.
  void setCamera(emscripten::val camera);
  // The molecule as text: "x3d", "x3dv", "wrl" (scene) or "cml". {ok, text} or {ok:false, error}.
  // The export carries the shader styles and values shown (render::export_looks).
  emscripten::val exportText(std::string format);

 private:
  void make_current() const;
  void fit_camera(bool reset_orientation);
  void rebuild_molecule_geometry();
  emscripten::val history_step(bool back);  // undo (back) or redo
  // Compiles what the styles need on the GPU; a shader the GPU refuses is dropped with its
  // looks back on the built-in style, and the refusal returned ("" when all compiled).
  std::string prepare_styles();
  // Builds the style's mesh (cartoon, surface) when the style or the molecule changed since,
  // uploads it and marks the atoms it stands for; nothing for atom styles. True when it also
  // applied the colours (a cartoon's default is its own).
  bool refresh_representation(bool molecule_changed);
  // Recomputes colors_ from color_ops_ and uploads them.
  void apply_colors();
  // Per residue, computed when first asked for after a load or an edit.
  const std::vector<chem::Secondary>& secondary();
  render::DrawPlan plan_;
  render::PickGrid& pick_grid();

  EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context_ = 0;
  std::string selector_;
  std::string error_;
  std::string input_;
  std::string file_;
  enum class Kind { kNone, kMolecule, kScene } kind_ = Kind::kNone;

  chem::Molecule molecule_;
  render::MoleculeGeometry geometry_;
  render::PickGrid grid_;
  render::OcclusionCuller culler_;
  uint32_t drawn_atoms_ = 0, drawn_bonds_ = 0;  // in the last frame, after occlusion culling
  bool grid_stale_ = false;  // atoms moved since the grid was built: rebuilt on the next pick
  std::unique_ptr<render::MoleculeRenderer> molecule_renderer_;
  x3d::Scene scene_;
  std::unique_ptr<render::SceneRenderer> scene_renderer_;

  render::Camera camera_;
  render::Style style_ = render::Style::kBallAndStick;
  bool auto_style_ = true;  // no style set yet: each load takes its file's default
  render::Representation representation_;
  double mesh_ms_ = 0;
  render::ShadingTable shading_ = render::ShadingTable::defaults();
  render::ShaderStyles styles_;
  chem::EditHistory history_;
  std::vector<std::pair<std::string, std::string>> color_ops_;  // (query, scheme or colour)
  std::vector<uint32_t> colors_;                                // per atom; empty: elements
  std::vector<chem::Secondary> secondary_;
  uint8_t touched_[chem::kElementClassCount] = {};  // parameters set by the page, per class
  int highlight_ = -1;
  float background_[3] = {0.08f, 0.09f, 0.12f};
  uint64_t frames_ = 0;
  double parse_ms_ = 0, build_ms_ = 0, upload_ms_ = 0, grid_ms_ = 0;
  double cull_ms_ = 0;  // the last frame's occlusion culling
  size_t input_bytes_ = 0;
  size_t models_in_file_ = 0;  // of the molecule shown (chem::Molecule::models_in_file)
};

}  // namespace sx3d::wasm

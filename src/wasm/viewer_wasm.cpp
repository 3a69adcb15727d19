#include <GLES3/gl3.h>
#include <emscripten/emscripten.h>
#include <emscripten/heap.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>

#include "base/error.h"
#include "base/file_kinds.h"
#include "base/io.h"
#include "chem/edit.h"
#include "chem/edit_history.h"
#include "chem/selection.h"
#include "wasm/js_result.h"
#include "wasm/viewer.h"
#include "x3d/vrml.h"
#include "x3d/x3d_xml.h"

namespace sx3d::wasm {
namespace {

using emscripten::val;

// The pick grid's cell: two of the largest atoms drawn, 1.15 times for the highlight.
float pick_cell(const render::MoleculeGeometry& g) {
  return std::max(2.0f * g.bounds.max_vdw * 1.15f, 2.0f);
}

double now_ms() {
  return emscripten_get_now();
}

// One WebGL context per canvas, shared by every Viewer drawing into it.
struct SharedContext {
  EMSCRIPTEN_WEBGL_CONTEXT_HANDLE handle = 0;
  int users = 0;
};
std::map<std::string, SharedContext>& contexts() {
  static std::map<std::string, SharedContext> map;
  return map;
}

enum class InputKind { kMolecule, kX3dXml, kClassic };

InputKind input_kind(std::string_view bytes, const std::string& name) {
  FileKind kind = file_kind(name);  // "a.x3dz" and "a.x3d.gz" as "a.x3d"
  if (kind == FileKind::kX3d) return InputKind::kX3dXml;
  if (kind == FileKind::kX3dClassic) return InputKind::kClassic;
  if (is_molecule(kind)) return InputKind::kMolecule;
  if (x3d::looks_like_classic(bytes)) return InputKind::kClassic;
  std::string_view head = bytes.substr(0, 4096);
  if (head.find("<X3D") != std::string_view::npos) return InputKind::kX3dXml;
  return InputKind::kMolecule;
}

val error_object(const std::string& what, const SourceLocation* where, const std::string& message) {
  val out = val::object();
  out.set("ok", false);
  out.set("error", what);
  out.set("message", message);
  if (where) {
    out.set("file", where->file);
    out.set("line", where->line);
    out.set("column", where->column);
  }
  return out;
}

val float_array(const std::vector<float>& v) {
  val a = val::array();
  for (size_t i = 0; i < v.size(); ++i) a.set(i, v[i]);
  return a;
}

}  // namespace

Viewer::Viewer(std::string canvas_selector) : selector_(std::move(canvas_selector)) {
  SharedContext& shared = contexts()[selector_];
  if (shared.handle <= 0) {
    EmscriptenWebGLContextAttributes attributes;
    emscripten_webgl_init_context_attributes(&attributes);
    attributes.majorVersion = 2;
    attributes.minorVersion = 0;
    attributes.antialias = false;
    attributes.alpha = false;
    attributes.preserveDrawingBuffer = true;  // screenshots and tests read pixels back
    shared.handle = emscripten_webgl_create_context(selector_.c_str(), &attributes);
    if (shared.handle <= 0) {
      contexts().erase(selector_);
      error_ = "WebGL2 is not available for " + selector_;
      return;
    }
    // Where the browser has it, programs compile on the driver's threads while the page goes
    // on (render/gl_program.h); the renderers ask about them only once all are queued.
    emscripten_webgl_enable_extension(shared.handle, "KHR_parallel_shader_compile");
  }
  ++shared.users;
  context_ = shared.handle;
  make_current();
  molecule_renderer_ = std::make_unique<render::MoleculeRenderer>();
  scene_renderer_ = std::make_unique<render::SceneRenderer>();
  std::string error;
  if (!molecule_renderer_->init(error) || !scene_renderer_->init(error))
    error_ = "renderer shaders failed: " + error;
  int w = 0, h = 0;
  emscripten_webgl_get_drawing_buffer_size(context_, &w, &h);
  camera_.width = std::max(w, 1);
  camera_.height = std::max(h, 1);
}

Viewer::~Viewer() {
  if (context_ <= 0) return;
  make_current();
  molecule_renderer_.reset();
  scene_renderer_.reset();
  auto it = contexts().find(selector_);
  if (it != contexts().end() && --it->second.users == 0) {
    emscripten_webgl_destroy_context(it->second.handle);
    contexts().erase(it);
  }
}

void Viewer::make_current() const {
  if (context_ > 0 && emscripten_webgl_get_current_context() != context_)
    emscripten_webgl_make_context_current(context_);
}

val Viewer::input(size_t n) {
  input_.resize(n);
  return val(emscripten::typed_memory_view(n, reinterpret_cast<uint8_t*>(input_.data())));
}

void Viewer::fit_camera(bool reset_orientation) {
  glm::vec3 c(0.0f);
  float r = 1.0f;
  if (kind_ == Kind::kMolecule) {
    render::StyleParams p = render::style_params(style_);
    c = geometry_.bounds.center();
    r = geometry_.bounds.radius(p);
  } else if (kind_ == Kind::kScene) {
    c = scene_renderer_->flat().center();
    r = std::max(scene_renderer_->flat().radius(), 1e-3f);
  }
  if (reset_orientation)
    camera_.reset(c, r);
  else
    camera_.fit(c, r);
}

val Viewer::load(std::string name) {
  if (!ok()) return error_object(error_, nullptr, error_);
  make_current();
  std::string_view bytes(input_);
  double t0 = now_ms();
  try {
    InputKind kind = input_kind(bytes, name);
    if (kind == InputKind::kMolecule) {
      chem::ReadOptions read;
      read.keep_source = true;  // a saved PDB keeps every untouched record (chem/write.h)
      chem::Molecule mol = chem::load_molecule(bytes, name, read);
      if (mol.atoms.empty()) throw ParseError({name, 0, 0}, "no atoms found");
      double t1 = now_ms();
      render::MoleculeGeometry geometry = render::build_geometry(mol);
      styles_.selections.clear();  // queries of the molecule before
      history_ = chem::EditHistory();
      grid_ms_ = now_ms();
      render::PickGrid grid;
      grid.build(geometry.atoms, pick_cell(geometry));
      double t2 = now_ms();
      grid_ms_ = t2 - grid_ms_;
      std::string too_big;
      if (!molecule_renderer_->upload(geometry, too_big)) throw Error(too_big);
      double t3 = now_ms();
      molecule_ = std::move(mol);
      geometry_ = std::move(geometry);
      grid_ = std::move(grid);
      grid_stale_ = false;
      color_ops_.clear();  // queries of the molecule before
      colors_.clear();
      secondary_.clear();
      molecule_renderer_->upload_colors({});
      if (auto_style_) {
        style_ = render::default_style(molecule_);
        // As Mol* and NGL open a protein: its waters hidden under the cartoon.
        if (style_ == render::Style::kCartoon)
          for (uint32_t i : chem::select_atoms(molecule_, "water"))
            geometry_.atoms[i].set_flag(render::AtomRecord::kHidden, true);
      }
      representation_ = render::Representation();
      refresh_representation(true);
      scene_ = x3d::Scene();
      kind_ = Kind::kMolecule;
      parse_ms_ = t1 - t0;
      build_ms_ = t2 - t1;
      upload_ms_ = t3 - t2;
    } else {
      x3d::ReadOptions options;
      options.name = name;
      x3d::Scene scene = kind == InputKind::kX3dXml ? x3d::read_x3d_xml(bytes, options)
                                                    : x3d::read_vrml(bytes, options);
      double t1 = now_ms();
      std::vector<std::string> messages = scene.warnings;
      scene_ = std::move(scene);
      scene_renderer_->load(scene_, messages);
      double t2 = now_ms();
      molecule_ = chem::Molecule();
      geometry_ = render::MoleculeGeometry();
      grid_ = render::PickGrid();
      molecule_renderer_->clear();
      representation_ = render::Representation();
      std::fill(std::begin(touched_), std::end(touched_), uint8_t(0));
      kind_ = Kind::kScene;
      parse_ms_ = t1 - t0;
      build_ms_ = t2 - t1;
      upload_ms_ = 0;
      const render::FlatScene& flat = scene_renderer_->flat();
      // Without a Background, X3D's default (black): nothing of the file before stays.
      glm::vec3 background = flat.background.value_or(glm::vec3(0.0f));
      for (int k = 0; k < 3; ++k) background_[k] = background[k];
      val msgs = val::array();
      for (size_t i = 0; i < messages.size(); ++i) msgs.set(i, messages[i]);
      file_ = name;
      input_bytes_ = input_.size();
      highlight_ = -1;
      fit_camera(true);
      if (flat.viewpoint) {
        const render::ViewpointDesc& v = *flat.viewpoint;
        glm::vec3 axis(v.orientation.x, v.orientation.y, v.orientation.z);
        camera_.orientation = glm::length(axis) > 0
                                  ? glm::angleAxis(v.orientation.w, glm::normalize(axis))
                                  : glm::quat(1, 0, 0, 0);
        camera_.field_of_view = std::clamp(v.field_of_view, 0.05f, 3.0f);
        // Examine about the centre of rotation, at the Viewpoint's distance.
        glm::vec3 forward = camera_.orientation * glm::vec3(0, 0, -1);
        float d = glm::dot(v.center_of_rotation - v.position, forward);
        if (d <= 1e-3f) d = glm::length(v.center_of_rotation - v.position);
        if (d <= 1e-3f) d = camera_.distance;
        camera_.center = v.position + forward * d;
        camera_.distance = d;
      }
      input_.clear();
      input_.shrink_to_fit();
      val out = stats();
      out.set("ok", true);
      out.set("messages", msgs);
      return out;
    }
  } catch (const ParseError& e) {
    return error_object(e.what(), &e.where(), e.message());
  } catch (const std::exception& e) {
    return error_object(e.what(), nullptr, e.what());
  }
  file_ = name;
  input_bytes_ = input_.size();
  val msgs = val::array();
  models_in_file_ = molecule_.models_in_file;
  if (models_in_file_ > 1)
    msgs.set(0, name + ": " + std::to_string(models_in_file_) +
                    (molecule_.format == chem::Format::Sdf ? " records" : " models") +
                    "; showing the first (shaderx3d info --model all reads them all)");
  input_.clear();
  input_.shrink_to_fit();
  highlight_ = -1;
  background_[0] = 0.08f, background_[1] = 0.09f, background_[2] = 0.12f;
  camera_.field_of_view = glm::radians(40.0f);
  fit_camera(true);
  val out = stats();
  out.set("ok", true);
  out.set("messages", msgs);
  return out;
}

val Viewer::setStyle(std::string style) {
  val out = val::object();
  try {
    auto_style_ = style == "auto";
    style_ = auto_style_ ? (kind_ == Kind::kMolecule ? render::default_style(molecule_)
                                                     : render::Style::kBallAndStick)
                         : render::parse_style(style);
    if (kind_ == Kind::kMolecule) refresh_representation(false);
    // The view stays, but the depth range must hold the new radii: spacefill atoms are several
    // times the ball-and-stick ones, and surfaces in front of the near plane all clamp to
    // depth 0, where draw order, not distance, picks the atom shown.
    if (kind_ == Kind::kMolecule) {
      camera_.scene_center = geometry_.bounds.center();
      camera_.scene_radius = geometry_.bounds.radius(render::style_params(style_));
    }
    out.set("ok", true);
  } catch (const std::exception& e) {
    out.set("ok", false);
    out.set("error", std::string(e.what()));
  }
  return out;
}

val Viewer::setShaderParam(std::string element_class, std::string name, val value) {
  val out = val::object();
  try {
    std::vector<float> v;
    if (value.isArray()) {
      unsigned n = value["length"].as<unsigned>();
      for (unsigned i = 0; i < n; ++i) v.push_back(value[i].as<float>());
    } else {
      v.push_back(value.as<float>());
    }
    render::Look& look = render::look_of(styles_, element_class, false);
    if (&look - styles_.classes.data() >= chem::kElementClassCount ||
        look.shader != render::kBuiltinStyle) {
      render::set_look_value(styles_, look, name, v);
      out.set("ok", true);
      return out;
    }
    chem::ElementClass c = render::parse_element_class(element_class);
    render::set_shader_param(shading_, c, name, v);
    const std::vector<std::string>& names = render::shader_param_names();
    for (size_t k = 0; k < names.size(); ++k)
      if (names[k] == name) touched_[size_t(c)] |= uint8_t(1u << k);
    out.set("ok", true);
  } catch (const std::exception& e) {
    out.set("ok", false);
    out.set("error", std::string(e.what()));
  }
  return out;
}

val Viewer::getShaderParam(std::string element_class, std::string name) {
  try {
    render::Look& look = render::look_of(styles_, element_class, false);
    bool builtin_class = &look - styles_.classes.data() < chem::kElementClassCount &&
                         look.shader == render::kBuiltinStyle;
    std::vector<float> v =
        builtin_class
            ? render::get_shader_param(shading_, render::parse_element_class(element_class), name)
            : render::look_value(styles_, look, name);
    if (v.size() == 1) return val(v[0]);
    return float_array(v);
  } catch (const std::exception& e) {
    return val::null();
  }
}

void Viewer::resize(int width, int height) {
  camera_.width = std::max(width, 1);
  camera_.height = std::max(height, 1);
}
void Viewer::orbit(float dx, float dy) {
  camera_.orbit(dx, dy);
}
void Viewer::zoom(float factor) {
  camera_.zoom(factor);
}
void Viewer::pan(float dx, float dy) {
  camera_.pan(dx, dy);
}
void Viewer::reset() {
  fit_camera(true);
}
void Viewer::fit() {
  fit_camera(false);
}

int Viewer::draw() {
  if (!ok()) return 0;
  make_current();
  glViewport(0, 0, camera_.width, camera_.height);
  glClearColor(background_[0], background_[1], background_[2], 1.0f);
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  int calls = 0;
  if (kind_ == Kind::kMolecule) {
    render::StyleParams params = render::style_params(style_);
    std::span<const uint32_t> atoms, bonds;  // null: all of them
    drawn_atoms_ = uint32_t(geometry_.atoms.size());
    drawn_bonds_ = uint32_t(geometry_.bonds.size());
    plan_ = render::plan_draws(styles_, shading_);
    if (!params.lines && plan_.may_cull) {
      double start = now_ms();
      drawn_atoms_ =
          culler_.cull(geometry_.atoms, camera_, params, plan_.occluder_classes, highlight_);
      atoms = std::span<const uint32_t>(culler_.visible.data(), drawn_atoms_);
      if (params.bond_radius > 0.0f) {
        drawn_bonds_ = culler_.cull_bonds(geometry_.bonds, geometry_.atoms, params.bond_radius);
        bonds = std::span<const uint32_t>(culler_.visible_bonds.data(), drawn_bonds_);
      }
      cull_ms_ = now_ms() - start;
    }
    calls = int(molecule_renderer_
                    ->draw(camera_, shading_, params, highlight_, atoms, bonds, {},
                           plan_.builtin_classes, plan_.surfaces)
                    .draw_calls);
  } else if (kind_ == Kind::kScene) {
    calls = scene_renderer_->draw(camera_, &shading_, touched_);
  }
  ++frames_;
  return calls;
}

int Viewer::pick(float x, float y) {
  if (kind_ != Kind::kMolecule) return -1;
  render::StyleParams p = render::style_params(style_);
  render::PickHit hit = pick_grid().pick(geometry_.atoms, camera_.ray(x, y),
                                         [&p](float vdw) { return render::atom_radius(p, vdw); });
  if (molecule_renderer_->has_mesh()) {
    // The mesh's nearest triangle under the pixel, against the nearest atom: the nearer wins.
    make_current();
    float distance = 0;
    int32_t on_mesh = molecule_renderer_->pick_mesh(camera_, x, y, distance);
    if (on_mesh >= 0 && (hit.atom < 0 || distance < hit.t)) hit.atom = on_mesh;
  }
  highlight_ = hit.atom;
  return hit.atom;
}

val Viewer::atomInfo(int index) const {
  if (kind_ != Kind::kMolecule || index < 0 || size_t(index) >= molecule_.atoms.size())
    return val::null();
  const chem::Atom& a = molecule_.atoms[size_t(index)];
  const chem::Residue& r = molecule_.residue_of(a);
  const chem::Chain& c = molecule_.chain_of(a);
  val out = val::object();
  out.set("index", index);
  out.set("element", std::string(chem::element_info(a.element).symbol));
  out.set("elementName", std::string(chem::element_info(a.element).name));
  out.set("elementClass",
          std::string(chem::element_class_info(chem::element_class(a.element)).name));
  out.set("name", std::string(a.name));
  out.set("residue", std::string(r.name));
  out.set("seq", r.seqnum);
  out.set("icode", r.icode ? std::string(1, r.icode) : std::string());
  out.set("chain", std::string(c.name));
  out.set("model", molecule_.model_of(a).number);
  out.set("serial", a.serial);
  out.set("x", a.x);
  out.set("y", a.y);
  out.set("z", a.z);
  out.set("altloc", a.altloc ? std::string(1, a.altloc) : std::string());
  out.set("occupancy", a.occupancy);
  out.set("bIso", a.b_iso);
  out.set("het", a.is_het());
  return out;
}

val Viewer::pickInfo(float x, float y) {
  if (kind_ == Kind::kMolecule) return atomInfo(pick(x, y));
  if (kind_ != Kind::kScene) return val::null();
  render::Ray ray = camera_.ray(x, y);
  render::ScenePick hit = render::pick_scene(scene_renderer_->flat(), ray.origin, ray.direction);
  if (hit.batch < 0) return val::null();
  val out = val::object();
  out.set("kind", std::string("shape"));
  out.set("index", hit.instance);
  out.set("batch", hit.batch);
  out.set("elementClass",
          hit.element_class >= 0
              ? std::string(chem::element_class_info(chem::ElementClass(hit.element_class)).name)
              : std::string());
  if (hit.source != x3d::kNoNode) {
    const x3d::Node& n = scene_.node(hit.source);
    out.set("type", n.type);  // the Shape, or the outermost prototype instance it is in
    out.set("prototype", n.kind == x3d::NodeKind::kProtoInstance ? n.type : std::string());
    out.set("def", n.def);
    out.set("line", n.line);
    // What a Shape draws (Box, IndexedFaceSet, ...): an unnamed Shape's best name.
    const x3d::Field* g = n.kind == x3d::NodeKind::kBuiltin ? n.find("geometry") : nullptr;
    if (g && x3d::scalar_kind(g->value.type) == x3d::ScalarKind::kNode &&
        !g->value.nodes().empty() && g->value.nodes()[0] != x3d::kNoNode)
      out.set("geometry", scene_.node(g->value.nodes()[0]).type);
  }
  out.set("x", hit.center.x);
  out.set("y", hit.center.y);
  out.set("z", hit.center.z);
  return out;
}

val Viewer::atomScreenPosition(int index) const {
  if (kind_ != Kind::kMolecule || index < 0 || size_t(index) >= geometry_.atoms.size())
    return val::null();
  const render::AtomRecord& a = geometry_.atoms[size_t(index)];
  glm::vec3 p = camera_.project({a.x, a.y, a.z});
  val out = val::object();
  out.set("x", p.x);
  out.set("y", p.y);
  out.set("depth", p.z);
  out.set("radius", render::atom_radius(render::style_params(style_), a.vdw_radius()) /
                        (p.z * std::tan(camera_.vertical_field_of_view() * 0.5f)) * 0.5f *
                        camera_.height);
  return out;
}

render::PickGrid& Viewer::pick_grid() {
  if (grid_stale_) {
    grid_.build(geometry_.atoms, pick_cell(geometry_));
    grid_stale_ = false;
  }
  return grid_;
}

void Viewer::rebuild_molecule_geometry() {
  render::MoleculeGeometry geometry = render::build_geometry(molecule_);
  render::apply_looks(styles_, molecule_, geometry.atoms);
  // Marked and hidden atoms stay so (an edit only adds atoms at the end).
  for (size_t i = 0; i < geometry.atoms.size() && i < geometry_.atoms.size(); ++i)
    for (uint32_t flag : {render::AtomRecord::kMarked, render::AtomRecord::kHidden})
      geometry.atoms[i].set_flag(flag, geometry_.atoms[i].class_and_radius & flag);
  std::string too_big;
  if (!molecule_renderer_->upload(geometry, too_big)) throw Error(too_big);
  geometry_ = std::move(geometry);
  grid_stale_ = true;
  secondary_.clear();  // the backbone may have moved
  if (!refresh_representation(true) && !color_ops_.empty()) apply_colors();
  camera_.scene_radius =
      std::max(camera_.scene_radius, geometry_.bounds.radius(render::style_params(style_)));
}

namespace {

val edited(int atom, const chem::Atom& a) {
  val out = val::object();
  out.set("ok", true);
  out.set("atom", atom);
  out.set("x", a.x);
  out.set("y", a.y);
  out.set("z", a.z);
  return out;
}

constexpr const char* kNotAMolecule =
    "edits work on a molecule (PDB, mmCIF, CML), not on an X3D or VRML scene";

}  // namespace

val Viewer::moveAtom(int atom, float x, float y, float z) {
  if (kind_ != Kind::kMolecule) return failure(kNotAMolecule);
  try {
    chem::move_atom(molecule_, uint32_t(std::max(atom, -1)), {x, y, z});
  } catch (const std::exception& e) {
    return failure(e.what());
  }
  render::AtomRecord& r = geometry_.atoms[size_t(atom)];
  r.x = x, r.y = y, r.z = z;
  make_current();
  molecule_renderer_->update_atom(uint32_t(atom), r);
  grid_stale_ = true;
  return edited(atom, molecule_.atoms[size_t(atom)]);
}

val Viewer::dragAtom(int atom, float x, float y) {
  if (kind_ != Kind::kMolecule) return failure(kNotAMolecule);
  if (atom < 0 || size_t(atom) >= molecule_.atoms.size())
    return failure("drag: atom " + std::to_string(atom) + " does not exist");
  const chem::Atom& a = molecule_.atoms[size_t(atom)];
  glm::vec3 p(a.x, a.y, a.z);
  render::Ray ray = camera_.ray(x, y);
  glm::vec3 forward = camera_.orientation * glm::vec3(0, 0, -1);
  float along = glm::dot(ray.direction, forward);
  if (std::abs(along) < 1e-6f) return failure("drag: the pointer's ray misses the atom's plane");
  glm::vec3 to = ray.origin + ray.direction * (glm::dot(p - ray.origin, forward) / along);
  return moveAtom(atom, to.x, to.y, to.z);
}

val Viewer::addAtom(std::string symbol, int bond_to, float x, float y, float z) {
  if (kind_ != Kind::kMolecule) return failure(kNotAMolecule);
  chem::ElementId element = chem::element_from_symbol(symbol);
  if (element == chem::kUnknownElement)
    return failure("add: '" + symbol + "' is not an element symbol");
  chem::Molecule before = molecule_;  // a failed upload must leave the molecule as it was
  try {
    std::optional<uint32_t> anchor;
    if (bond_to >= 0) anchor = uint32_t(bond_to);
    chem::Position at{x, y, z};
    if (std::isnan(x)) {
      if (!anchor) return failure("add: give a position or an atom to bond the new one to");
      at = chem::place_bonded_atom(molecule_, *anchor, element);
    }
    uint32_t index =
        chem::apply(molecule_, history_, chem::add_atom_edit(element, at, anchor)).first_added;
    make_current();
    rebuild_molecule_geometry();
    return edited(int(index), molecule_.atoms[index]);
  } catch (const std::exception& e) {
    molecule_ = std::move(before);
    return failure(e.what());
  }
}

val Viewer::stats() const {
  val out = val::object();
  out.set("file", file_);
  out.set("kind", std::string(kind_ == Kind::kMolecule ? "molecule"
                              : kind_ == Kind::kScene  ? "scene"
                                                       : "none"));
  out.set("atoms", double(molecule_.atoms.size()));
  out.set("modelsInFile", double(models_in_file_));
  out.set("bonds", double(molecule_.bonds.size()));
  out.set("residues", double(molecule_.residues.size()));
  out.set("chains", double(molecule_.chains.size()));
  out.set("models", double(molecule_.models.size()));
  out.set("frames", double(frames_));
  out.set("drawnAtoms", double(drawn_atoms_));
  out.set("drawnBonds", double(drawn_bonds_));
  out.set("cullMs", cull_ms_);
  out.set("style", std::string(render::style_name(style_)));
  out.set("parseMs", parse_ms_);
  out.set("buildMs", build_ms_);
  out.set("uploadMs", upload_ms_);
  out.set("gridMs", grid_ms_);
  out.set("inputBytes", double(input_bytes_));
  size_t cpu = molecule_.atoms.capacity() * sizeof(chem::Atom) +
               molecule_.bonds.capacity() * sizeof(chem::Bond) +
               molecule_.residues.capacity() * sizeof(chem::Residue) +
               geometry_.atoms.capacity() * sizeof(render::AtomRecord) +
               geometry_.bonds.capacity() * sizeof(render::BondRecord) + grid_.memory_bytes() +
               culler_.memory_bytes();
  size_t gpu =
      kind_ == Kind::kScene ? scene_renderer_->gpu_bytes() : molecule_renderer_->gpu_bytes();
  out.set("cpuBytes", double(cpu));
  out.set("gpuBytes", double(gpu));
  out.set("bytesPerAtom",
          molecule_.atoms.empty() ? 0.0 : double(cpu + gpu) / double(molecule_.atoms.size()));
  out.set("wasmHeapBytes", double(emscripten_get_heap_size()));
  if (kind_ == Kind::kScene) {
    const render::FlatScene& f = scene_renderer_->flat();
    out.set("shapes", double(f.shapes));
    out.set("meshes", double(f.meshes.size()));
    out.set("batches", double(f.batches.size()));
    out.set("nodes", double(scene_.nodes.size()));
    out.set("lights", double(f.lights.size()));
  }
  return out;
}

val Viewer::camera() const {
  val out = val::object();
  out.set("center", float_array({camera_.center.x, camera_.center.y, camera_.center.z}));
  out.set("distance", camera_.distance);
  out.set("orientation", float_array({camera_.orientation.x, camera_.orientation.y,
                                      camera_.orientation.z, camera_.orientation.w}));
  out.set("fieldOfView", camera_.field_of_view);  // across the smaller side, as in X3D
  out.set("verticalFieldOfView", camera_.vertical_field_of_view());
  out.set("near", camera_.near_plane());
  out.set("far", camera_.far_plane());
  glm::vec3 e = camera_.eye();
  out.set("eye", float_array({e.x, e.y, e.z}));
  out.set("width", camera_.width);
  out.set("height", camera_.height);
  return out;
}

void Viewer::setCamera(val c) {
  auto number = [&](val v, float fallback) { return v.isNumber() ? v.as<float>() : fallback; };
  val center = c["center"], orientation = c["orientation"];
  if (center.isArray() && center["length"].as<unsigned>() == 3) {
    for (int k = 0; k < 3; ++k) camera_.center[k] = number(center[k], camera_.center[k]);
  }
  if (orientation.isArray() && orientation["length"].as<unsigned>() == 4) {
    glm::quat q(number(orientation[3], 1), number(orientation[0], 0), number(orientation[1], 0),
                number(orientation[2], 0));
    if (glm::length(q) > 0) camera_.orientation = glm::normalize(q);
  }
  float distance = number(c["distance"], camera_.distance);
  if (std::isfinite(distance) && distance > 0) camera_.distance = distance;
  float fov = number(c["fieldOfView"], camera_.field_of_view);
  if (std::isfinite(fov)) camera_.field_of_view = std::clamp(fov, 0.05f, 3.0f);
}

val Viewer::exportText(std::string format) {
  val out = val::object();
  try {
    std::string text;
    if (format == "cml") {
      if (kind_ != Kind::kMolecule) throw Error("CML needs a molecule (this is an X3D scene)");
      text = chem::write_cml(molecule_);
    } else if (format == "x3d" || format == "x3dv" || format == "wrl") {
      const x3d::Scene* scene = &scene_;
      x3d::Scene made;
      if (kind_ == Kind::kMolecule) {
        x3d::MoleculeSceneOptions options;
        options.style =
            x3d::parse_style(render::style_name(style_)).value_or(x3d::Style::kBallAndStick);
        options.class_looks = render::export_looks(styles_, shading_);
        made = render::representation_scene(molecule_, options, colors_, shading_,
                                            molecule_renderer_->mesh_opacity(), &representation_);
        scene = &made;
      }
      text = format == "x3d"    ? x3d::write_x3d_xml(*scene)
             : format == "x3dv" ? x3d::write_x3dv(*scene)
                                : x3d::write_vrml97(*scene);
    } else {
      throw Error("unknown format '" + format + "' (x3d, x3dv, wrl, cml)");
    }
    out.set("ok", true);
    out.set("text", text);
  } catch (const std::exception& e) {
    out.set("ok", false);
    out.set("error", std::string(e.what()));
  }
  return out;
}

}  // namespace sx3d::wasm

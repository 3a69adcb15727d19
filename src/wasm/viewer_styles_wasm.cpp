// The Viewer's shader styles (render/shader_styles.h) as the JS API sees them.
#include <emscripten/val.h>

#include "base/error.h"
#include "chem/selection.h"
#include "render/surface_program.h"
#include "wasm/js_result.h"
#include "wasm/viewer.h"

namespace sx3d::wasm {
namespace {

using emscripten::val;

val numbers(const float* v, size_t n) {
  val a = val::array();
  for (size_t i = 0; i < n; ++i) a.set(i, v[i]);
  return a;
}

}  // namespace

val Viewer::shaderStyles() {
  val out = val::array();
  std::vector<render::StyleName> names = render::style_names(styles_);
  for (size_t i = 0; i < names.size(); ++i) {
    val s = val::object();
    s.set("name", names[i].name);
    s.set("title", names[i].title);
    s.set("library", names[i].library);
    out.set(i, s);
  }
  return out;
}

val Viewer::styleParams(std::string name) {
  val out = val::array();
  try {
    const render::SurfaceShader& s = render::surface_shader(styles_, name);
    size_t i = 0;
    for (const render::ParamDef& p : s.params) {
      if (p.count == 0) continue;  // a sampler: the host's texture, no slider
      val d = val::object();
      d.set("name", p.name);
      d.set("type", p.type);
      d.set("count", p.count);
      d.set("default", p.count == 1 ? val(p.default_value[0]) : numbers(p.default_value, p.count));
      d.set("min", p.min);
      d.set("max", p.max);
      d.set("step", p.step);
      d.set("widget", p.widget);
      out.set(i++, d);
    }
  } catch (const std::exception&) {
    return val::null();
  }
  return out;
}

val Viewer::setShaderStyle(std::string target, std::string name) {
  try {
    render::surface_shader(styles_, name);  // an unknown name fails before anything changes
    bool is_class = true;
    chem::ElementClass c = chem::ElementClass::Other;
    try {
      c = render::parse_element_class(target);
    } catch (const Error&) {
      is_class = false;
    }
    // A class's style holds for every molecule shown; a selection's needs the molecule.
    if (!is_class && kind_ != Kind::kMolecule)
      return failure("a selection's shader style needs a molecule, and this is " +
                     std::string(kind_ == Kind::kScene ? "an X3D scene" : "nothing yet"));
    size_t before = styles_.selections.size();
    render::Look& look = render::look_of(styles_, target, true);
    std::vector<uint32_t> atoms;  // a selection's, which also give its colour
    if (is_class) {
      look =
          name == render::kBuiltinStyle ? render::Look{} : render::default_look(styles_, name, c);
    } else {
      atoms = chem::select_atoms(molecule_, target);
      if (!atoms.empty()) c = chem::element_class(molecule_.atoms[atoms.front()].element);
      look = render::default_look(styles_, name, c);
    }
    std::string refused = prepare_styles();
    if (!refused.empty()) return failure(refused);
    val out = val::object();
    out.set("ok", true);
    if (!is_class) {
      if (styles_.selections.size() != before) {
        make_current();
        rebuild_molecule_geometry();
      }
      out.set("count", atoms.size());
    }
    return out;
  } catch (const chem::SelectionError& e) {
    val out = failure(e.what());
    out.set("column", e.column());
    return out;
  } catch (const std::exception& e) {
    return failure(e.what());
  }
}

val Viewer::getShaderStyle(std::string target) {
  try {
    return val(render::look_of(styles_, target, false).shader);
  } catch (const std::exception&) {
    return val::null();
  }
}

val Viewer::loadShader(std::string text, std::string name, std::string language,
                       std::string entry) {
  std::optional<slc::Language> from = slc::parse_language(language);
  if (!from) return failure("unknown shader language '" + language + "' (cg, hlsl, glsl)");
  if (name.empty()) return failure("a loaded shader needs a name");
  slc::SurfaceResult r = render::load_shader(styles_, name, text, *from, entry);
  if (!r.ok) {
    val out = failure(r.first_error());
    for (const slc::Diagnostic& d : r.diagnostics) {
      if (d.severity != slc::Diagnostic::Severity::kError) continue;
      out.set("line", d.line);
      out.set("column", d.column);
      out.set("message", d.message);
      break;
    }
    return out;
  }
  // The GPU sees it now, so that a driver's refusal is this call's answer, not a later frame's.
  make_current();
  const render::SurfaceShader& s = render::surface_shader(styles_, name);
  std::string log;
  molecule_renderer_->forget_surface(name);
  if (!molecule_renderer_->add_surface(name, s.code, s.uniforms, log)) {
    styles_.shaders.erase(name);
    return failure(name + ": the GPU refused the converted shader: " + log);
  }
  val out = val::object();
  out.set("ok", true);
  out.set("name", name);
  return out;
}

void Viewer::clearSelectionStyles() {
  if (styles_.selections.empty()) return;
  styles_.selections.clear();
  if (kind_ != Kind::kMolecule) return;
  make_current();
  rebuild_molecule_geometry();
}

std::string Viewer::prepare_styles() {
  make_current();
  std::string refused;
  auto ensure = [&](render::Look& look) {
    if (look.shader == render::kBuiltinStyle && &look >= styles_.classes.data() &&
        &look < styles_.classes.data() + styles_.classes.size())
      return;  // the built-in program
    if (molecule_renderer_->has_surface(look.shader)) return;
    const render::SurfaceShader& s = render::surface_shader(styles_, look.shader);
    std::string log;
    if (molecule_renderer_->add_surface(s.name, s.code, s.uniforms, log)) return;
    refused = s.name + ": the GPU refused the converted shader: " + log;
    look = render::Look{};
  };
  for (render::Look& look : styles_.classes) ensure(look);
  for (render::SelectionLook& s : styles_.selections) ensure(s.look);
  return refused;
}

}  // namespace sx3d::wasm

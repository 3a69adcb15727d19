// JS bindings of the core (embind). web/viewer.js is the only caller; everything it can do is
// listed here.
#include <emscripten/bind.h>

#include <emscripten/val.h>

#include <string>

#include "base/file_kinds.h"
#include "base/remote_sources.h"
#include "chem/elements.h"
#include "chem/style.h"
#include "render/color_schemes.h"
#include "render/element_shading.h"
#include "wasm/viewer.h"

namespace {
using emscripten::val;

std::string core_version() {
  return SHADERX3D_VERSION_STRING;
}

// The facts the page shows in its controls, from the one place each is defined.
val styles() {
  val out = val::array();
  for (sx3d::chem::Style s : sx3d::chem::kStyles)
    out.call<void>("push", std::string(style_name(s)));
  return out;
}
val element_classes() {
  val out = val::array();
  for (int c = 0; c < sx3d::chem::kElementClassCount; ++c)
    out.call<void>(
        "push",
        std::string(sx3d::chem::element_class_info(static_cast<sx3d::chem::ElementClass>(c)).name));
  return out;
}
// shaders/atom/manifest.json's uniforms: [{name, type, count, default, min, max, step, widget}].
val shader_params() {
  val out = val::array();
  for (const sx3d::render::ManifestUniform& u : sx3d::render::shader_params()) {
    val p = val::object();
    p.set("name", std::string(u.name));
    p.set("type", std::string(u.type));
    p.set("count", u.count);
    val def = val::array();
    for (size_t k = 0; k < u.count; ++k) def.call<void>("push", u.default_value[k]);
    p.set("default", u.count == 1 ? def[0] : def);
    p.set("min", u.min);
    p.set("max", u.max);
    p.set("step", u.step);
    p.set("widget", std::string(u.widget));
    out.call<void>("push", p);
  }
  return out;
}
// [{name, label}] of render/color_schemes.h, in menu order.
val color_schemes() {
  val out = val::array();
  for (const sx3d::render::ColorSchemeInfo& s : sx3d::render::kColorSchemes) {
    val e = val::object();
    e.set("name", std::string(s.name));
    e.set("label", std::string(s.label));
    out.call<void>("push", e);
  }
  return out;
}
// {plain: ['.pdb', ...], compressed: ['.gz', '.x3dz', ...]}
val file_extensions() {
  val out = val::object(), plain = val::array(), compressed = val::array();
  for (const sx3d::FileExtension& e : sx3d::file_extensions())
    plain.call<void>("push", std::string(e.extension));
  for (const char* c : sx3d::compressed_extensions()) compressed.call<void>("push", std::string(c));
  out.set("plain", plain);
  out.set("compressed", compressed);
  return out;
}
}  // namespace

EMSCRIPTEN_BINDINGS(shaderx3d) {
  using sx3d::wasm::Viewer;
  emscripten::function("version", &core_version);
  emscripten::function("styles", &styles);
  emscripten::function("elementClasses", &element_classes);
  emscripten::function("shaderParams", &shader_params);
  emscripten::function("fileExtensions", &file_extensions);
  emscripten::function("colorSchemes", &color_schemes);
  emscripten::function(
      "rcsbDownload", +[] { return std::string(sx3d::kRcsbDownload); });
  emscripten::class_<Viewer>("Viewer")
      .constructor<std::string>()
      .function("ok", &Viewer::ok)
      .function("error", &Viewer::error)
      .function("input", &Viewer::input)
      .function("load", &Viewer::load)
      .function("setStyle", &Viewer::setStyle)
      .function("style", &Viewer::style)
      .function("setMeshOpacity", &Viewer::setMeshOpacity)
      .function("meshInfo", &Viewer::meshInfo)
      .function("setShaderParam", &Viewer::setShaderParam)
      .function("getShaderParam", &Viewer::getShaderParam)
      .function("shaderStyles", &Viewer::shaderStyles)
      .function("setShaderStyle", &Viewer::setShaderStyle)
      .function("getShaderStyle", &Viewer::getShaderStyle)
      .function("styleParams", &Viewer::styleParams)
      .function("loadShader", &Viewer::loadShader)
      .function("clearSelectionStyles", &Viewer::clearSelectionStyles)
      .function("setAtomFlag", &Viewer::setAtomFlag)
      .function("countAtomFlag", &Viewer::countAtomFlag)
      .function("fitAtoms", &Viewer::fitAtoms)
      .function("labels", &Viewer::labels)
      .function("color", &Viewer::color)
      .function("colorSteps", &Viewer::colorSteps)
      .function("clearColors", &Viewer::clearColors)
      .function("resize", &Viewer::resize)
      .function("orbit", &Viewer::orbit)
      .function("zoom", &Viewer::zoom)
      .function("pan", &Viewer::pan)
      .function("reset", &Viewer::reset)
      .function("fit", &Viewer::fit)
      .function("draw", &Viewer::draw)
      .function("pick", &Viewer::pick)
      .function("setHighlight", &Viewer::setHighlight)
      .function("highlight", &Viewer::highlight)
      .function("atomInfo", &Viewer::atomInfo)
      .function("pickInfo", &Viewer::pickInfo)
      .function("atomScreenPosition", &Viewer::atomScreenPosition)
      .function("tick", &Viewer::tick)
      .function("pointer", &Viewer::pointer)
      .function("key", &Viewer::key)
      .function("scripts", &Viewer::scripts)
      .function("takeScriptEvents", &Viewer::takeScriptEvents)
      .function("scriptOutput", &Viewer::scriptOutput)
      .function("moveAtom", &Viewer::moveAtom)
      .function("dragAtom", &Viewer::dragAtom)
      .function("addAtom", &Viewer::addAtom)
      .function("commitMove", &Viewer::commitMove)
      .function("deleteAtoms", &Viewer::deleteAtoms)
      .function("addFragment", &Viewer::addFragment)
      .function("fragmentNames", &Viewer::fragmentNames)
      .function("undo", &Viewer::undo)
      .function("redo", &Viewer::redo)
      .function("save", &Viewer::save)
      .function("measure", &Viewer::measure)
      .function("stats", &Viewer::stats)
      .function("camera", &Viewer::camera)
      .function("setCamera", &Viewer::setCamera)
      .function("exportText", &Viewer::exportText);
}

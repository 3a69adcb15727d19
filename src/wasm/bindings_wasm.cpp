// JS bindings of the core (embind). web/viewer.js is the only caller; everything it can do is
// listed here.
#include <emscripten/bind.h>

#include <string>

#include "wasm/viewer.h"

namespace {
std::string core_version() {
  return SHADERX3D_VERSION_STRING;
}
}  // namespace

EMSCRIPTEN_BINDINGS(shaderx3d) {
  using sx3d::wasm::Viewer;
  emscripten::function("version", &core_version);
  emscripten::class_<Viewer>("Viewer")
      .constructor<std::string>()
      .function("ok", &Viewer::ok)
      .function("error", &Viewer::error)
      .function("input", &Viewer::input)
      .function("load", &Viewer::load)
      .function("setStyle", &Viewer::setStyle)
      .function("style", &Viewer::style)
      .function("setShaderParam", &Viewer::setShaderParam)
      .function("getShaderParam", &Viewer::getShaderParam)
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
      .function("moveAtom", &Viewer::moveAtom)
      .function("dragAtom", &Viewer::dragAtom)
      .function("addAtom", &Viewer::addAtom)
      .function("stats", &Viewer::stats)
      .function("camera", &Viewer::camera)
      .function("setCamera", &Viewer::setCamera)
      .function("exportText", &Viewer::exportText);
}

// JS bindings of the core (embind). The page's glue (web/viewer.js) is the only caller;
// everything it can do is listed here.
#include <emscripten/bind.h>

#include <string>

#include "wasm/preview_gl.h"

namespace {
std::string core_version() {
  return SHADERX3D_VERSION_STRING;
}
}  // namespace

EMSCRIPTEN_BINDINGS(shaderx3d) {
  emscripten::function("version", &core_version);
  emscripten::class_<sx3d::wasm::Preview>("Preview")
      .constructor<std::string>()
      .function("ok", &sx3d::wasm::Preview::ok)
      .function("error", &sx3d::wasm::Preview::error)
      .function("draw", &sx3d::wasm::Preview::draw);
}

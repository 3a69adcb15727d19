// The shape of the JS API's answers, in one place: {ok: true, ...} or {ok: false, error}.
#pragma once

#include <emscripten/val.h>

#include <string>

namespace sx3d::wasm {

inline emscripten::val ok_result() {
  emscripten::val out = emscripten::val::object();
  out.set("ok", true);
  return out;
}

inline emscripten::val failure(const std::string& why) {
  emscripten::val out = emscripten::val::object();
  out.set("ok", false);
  out.set("error", why);
  return out;
}

}  // namespace sx3d::wasm

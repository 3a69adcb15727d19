// The foundation's proof that the wasm core owns a WebGL2 context and draws with it: one
// ray-cast, Blinn-Phong-lit sphere. The molecule renderer (src/render/) replaces it.
#pragma once

#include <emscripten/html5.h>

#include <string>

namespace sx3d::wasm {

class Preview {
 public:
  // canvas_selector: a CSS selector such as "#view".
  explicit Preview(std::string canvas_selector);
  ~Preview();
  Preview(const Preview&) = delete;
  Preview& operator=(const Preview&) = delete;

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  // Draws one frame; angle turns the light around the sphere (radians).
  void draw(float angle);

 private:
  EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context_ = 0;
  unsigned program_ = 0;
  unsigned vao_ = 0;
  int angle_location_ = -1;
  int aspect_location_ = -1;
  std::string error_;
};

}  // namespace sx3d::wasm

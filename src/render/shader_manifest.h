// A library shader's uniforms as its manifest.json declares them (shaders/NAME/): the one
// source of their ranges, steps, defaults and widgets. Generated tables of this type come
// from src/render/embed_library.cmake at build time.
#pragma once

#include <cstddef>
#include <span>

namespace sx3d::render {

struct ManifestUniform {
  const char* name;  // "phongN"
  const char* type;  // "float", "vec3"
  size_t count;      // numbers in the value: 1, or 3 for a vec3 or colour
  double default_value[3];
  double min, max;
  double step;         // 0: the manifest gives none
  const char* widget;  // "slider" (the manifest's default), "color", or "texture" (a sampler,
                       // count 0)
};

// One language's fragment stage of a library shader, as its manifest names it.
struct LibrarySource {
  const char* language;  // "glsl", "cg", "hlsl"
  const char* entry;
  const char* text;
};

// A shader of the library (shaders/NAME/), its manifest embedded.
struct LibraryShader {
  const char* name;  // "wood"
  const char* title;
  const char* description;
  LibrarySource fragment[3];  // glsl, cg, hlsl
  std::span<const ManifestUniform> uniforms;
};

}  // namespace sx3d::render

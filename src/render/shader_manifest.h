// A library shader's uniforms as its manifest.json declares them (shaders/NAME/): the one
// source of their ranges, steps, defaults and widgets. Generated tables of this type come
// from src/render/embed_manifest.cmake at build time.
#pragma once

#include <cstddef>

namespace sx3d::render {

struct ManifestUniform {
  const char* name;  // "phongN"
  const char* type;  // "float", "vec3"
  size_t count;      // numbers in the value: 1, or 3 for a vec3 or colour
  double default_value[3];
  double min, max;
  double step;         // 0: the manifest gives none
  const char* widget;  // "slider" (the manifest's default) or "color"
};

}  // namespace sx3d::render

// The parameters of the per-element atom shader (shaders/atom/manifest.json): one set per
// element class (chem::ElementClass), changed live by the page's sliders and uploaded as
// uniform arrays indexed by class.
#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "chem/elements.h"
#include "render/shader_manifest.h"

namespace sx3d::render {

// Values only: their defaults and ranges are the manifest's (ShadingTable::defaults).
struct ElementShading {
  float base_color[3] = {};
  float ka = 0, kd = 0, ks = 0;
  float phong_n = 0;
  float transparency = 0;
};

struct ShadingTable {
  std::array<ElementShading, chem::kElementClassCount> classes;
  float light_position[3] = {};  // eye space, shared by all classes

  // The manifest's defaults (shaders/atom/manifest.json, embedded at build time), baseColor
  // the dissertation's Table 4-1 per class (chem::element_class_info).
  static ShadingTable defaults();
  bool any_transparent() const;
  // Bit c set when class c is opaque (transparency 0).
  uint32_t opaque_classes() const;
};

// "Carbon" ... "Other" (also the shader ids "Cs".."Xs" and element symbols "C", "N", ...).
// Throws sx3d::Error naming the valid classes.
chem::ElementClass parse_element_class(std::string_view name);

// name: baseColor (3 values), Ka, Kd, Ks, phongN, transparency (1 value), lightPosition
// (3 values, shared). Values are clamped to the manifest's ranges. Throws sx3d::Error for an
// unknown name or a wrong number of values.
void set_shader_param(ShadingTable& table, chem::ElementClass c, std::string_view name,
                      const std::vector<float>& value);
std::vector<float> get_shader_param(const ShadingTable& table, chem::ElementClass c,
                                    std::string_view name);
// The parameter names, in manifest order.
const std::vector<std::string>& shader_param_names();
// The manifest's declarations of them (range, step, default, widget), in the same order.
std::span<const ManifestUniform> shader_params();

}  // namespace sx3d::render

#include "render/element_shading.h"

#include <algorithm>
#include <cctype>
#include <span>

#include "base/error.h"
#include "base/text.h"
#include "render/shader_library_table.h"

namespace sx3d::render {
namespace {

// The atom shader's uniforms, from shaders/atom/manifest.json at build time.
constexpr std::span<const ManifestUniform> kUniforms = library::kAtomUniforms;

const ManifestUniform& uniform_of(std::string_view name) {
  for (const ManifestUniform& u : kUniforms)
    if (name == u.name) return u;
  std::string names;
  for (const ManifestUniform& u : kUniforms)
    names += std::string(names.empty() ? "" : ", ") + u.name;
  throw Error("unknown shader parameter '" + std::string(name) + "' (" + names + ")");
}

float* slot(ShadingTable& t, chem::ElementClass c, std::string_view name) {
  ElementShading& s = t.classes[static_cast<size_t>(c)];
  if (name == "baseColor") return s.base_color;
  if (name == "Ka") return &s.ka;
  if (name == "Kd") return &s.kd;
  if (name == "Ks") return &s.ks;
  if (name == "phongN") return &s.phong_n;
  if (name == "transparency") return &s.transparency;
  return t.light_position;
}

}  // namespace

ShadingTable ShadingTable::defaults() {
  ShadingTable t;
  for (int i = 0; i < chem::kElementClassCount; ++i) {
    auto c = static_cast<chem::ElementClass>(i);
    for (const ManifestUniform& u : kUniforms) {
      float* dst = slot(t, c, u.name);
      for (size_t k = 0; k < u.count; ++k) dst[k] = static_cast<float>(u.default_value[k]);
    }
    // baseColor's default is per class: the dissertation's Table 4-1.
    const chem::Rgb& rgb = chem::element_class_info(c).colour;
    float* base = slot(t, c, "baseColor");
    base[0] = rgb.r;
    base[1] = rgb.g;
    base[2] = rgb.b;
  }
  return t;
}

bool ShadingTable::any_transparent() const {
  return std::any_of(classes.begin(), classes.end(),
                     [](const ElementShading& s) { return s.transparency > 0.0f; });
}

uint32_t ShadingTable::opaque_classes() const {
  uint32_t bits = 0;
  for (size_t c = 0; c < classes.size(); ++c)
    if (classes[c].transparency <= 0.0f) bits |= 1u << c;
  return bits;
}

chem::ElementClass parse_element_class(std::string_view name) {
  for (int i = 0; i < chem::kElementClassCount; ++i) {
    auto c = static_cast<chem::ElementClass>(i);
    const chem::ElementClassInfo& info = chem::element_class_info(c);
    if (equal_nocase(name, info.name) || equal_nocase(name, info.shader_id)) return c;
  }
  if (equal_nocase(name, "Sulfur")) return chem::ElementClass::Sulphur;
  chem::ElementId id = chem::element_from_symbol(name);
  if (id != chem::kUnknownElement) return chem::element_class(id);
  throw Error("unknown element class '" + std::string(name) +
              "' (Carbon, Nitrogen, Oxygen, Hydrogen, Phosphorus, Sulphur, Other)");
}

void set_shader_param(ShadingTable& table, chem::ElementClass c, std::string_view name,
                      const std::vector<float>& value) {
  const ManifestUniform& u = uniform_of(name);
  if (value.size() != u.count)
    throw Error(std::string(u.name) + " takes " + std::to_string(u.count) + " value(s), got " +
                std::to_string(value.size()));
  float* dst = slot(table, c, name);
  for (size_t i = 0; i < u.count; ++i)
    dst[i] = std::clamp(value[i], static_cast<float>(u.min), static_cast<float>(u.max));
}

std::vector<float> get_shader_param(const ShadingTable& table, chem::ElementClass c,
                                    std::string_view name) {
  const ManifestUniform& u = uniform_of(name);
  const float* src = slot(const_cast<ShadingTable&>(table), c, name);
  return std::vector<float>(src, src + u.count);
}

const std::vector<std::string>& shader_param_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const ManifestUniform& u : kUniforms) v.emplace_back(u.name);
    return v;
  }();
  return names;
}

std::span<const ManifestUniform> shader_params() {
  return kUniforms;
}

}  // namespace sx3d::render

#include "render/element_shading.h"

#include <algorithm>
#include <cctype>

#include "base/error.h"

namespace sx3d::render {
namespace {

struct Range {
  const char* name;
  size_t count;
  float lo, hi;
};
// shaders/atom/manifest.json "uniforms".
constexpr Range kRanges[] = {
    {"baseColor", 3, 0.0f, 1.0f},
    {"Ka", 1, 0.0f, 1.0f},
    {"Kd", 1, 0.0f, 1.0f},
    {"Ks", 1, 0.0f, 1.0f},
    {"phongN", 1, 1.0f, 256.0f},
    {"transparency", 1, 0.0f, 1.0f},
    {"lightPosition", 3, -20.0f, 20.0f},
};

const Range& range_of(std::string_view name) {
  for (const Range& r : kRanges)
    if (name == r.name) return r;
  throw Error("unknown shader parameter '" + std::string(name) +
              "' (baseColor, Ka, Kd, Ks, phongN, transparency, lightPosition)");
}

bool equal_nocase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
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
    const chem::Rgb& c = chem::element_class_info(static_cast<chem::ElementClass>(i)).colour;
    t.classes[i].base_color[0] = c.r;
    t.classes[i].base_color[1] = c.g;
    t.classes[i].base_color[2] = c.b;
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
  const Range& r = range_of(name);
  if (value.size() != r.count)
    throw Error(std::string(r.name) + " takes " + std::to_string(r.count) + " value(s), got " +
                std::to_string(value.size()));
  float* dst = slot(table, c, name);
  for (size_t i = 0; i < r.count; ++i) dst[i] = std::clamp(value[i], r.lo, r.hi);
}

std::vector<float> get_shader_param(const ShadingTable& table, chem::ElementClass c,
                                    std::string_view name) {
  const Range& r = range_of(name);
  const float* src = slot(const_cast<ShadingTable&>(table), c, name);
  return std::vector<float>(src, src + r.count);
}

const std::vector<std::string>& shader_param_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const Range& r : kRanges) v.emplace_back(r.name);
    return v;
  }();
  return names;
}

}  // namespace sx3d::render

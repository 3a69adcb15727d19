#include "x3d/node_types.h"

#include <algorithm>
#include <array>

namespace sx3d::x3d {

std::span<const FieldSpec> NodeSpec::fields() const {
  return field_specs().subspan(first_field, field_count);
}

int find_node_spec_index(std::string_view name) {
  auto specs = node_specs();
  auto it = std::lower_bound(specs.begin(), specs.end(), name,
                             [](const NodeSpec& s, std::string_view n) { return s.name < n; });
  if (it == specs.end() || it->name != name) return -1;
  return static_cast<int>(it - specs.begin());
}

const NodeSpec* find_node_spec(std::string_view name) {
  int i = find_node_spec_index(name);
  return i < 0 ? nullptr : &node_specs()[static_cast<size_t>(i)];
}

const FieldSpec* find_field_spec(const NodeSpec& node, std::string_view field) {
  for (const FieldSpec& f : node.fields())
    if (f.name == field) return &f;
  return nullptr;
}

namespace {
constexpr std::array<std::string_view, 43> kTypeNames = {
    "unknown",     "SFBool",     "MFBool",     "SFColor",    "MFColor",    "SFColorRGBA",
    "MFColorRGBA", "SFDouble",   "MFDouble",   "SFFloat",    "MFFloat",    "SFImage",
    "MFImage",     "SFInt32",    "MFInt32",    "SFNode",     "MFNode",     "SFRotation",
    "MFRotation",  "SFString",   "MFString",   "SFTime",     "MFTime",     "SFVec2d",
    "MFVec2d",     "SFVec2f",    "MFVec2f",    "SFVec3d",    "MFVec3d",    "SFVec3f",
    "MFVec3f",     "SFVec4d",    "MFVec4d",    "SFVec4f",    "MFVec4f",    "SFMatrix3d",
    "MFMatrix3d",  "SFMatrix3f", "MFMatrix3f", "SFMatrix4d", "MFMatrix4d", "SFMatrix4f",
    "MFMatrix4f"};
}  // namespace

std::string_view type_name(FieldType type) {
  return kTypeNames[static_cast<size_t>(type)];
}

std::optional<FieldType> parse_type_name(std::string_view name) {
  for (size_t i = 1; i < kTypeNames.size(); ++i)
    if (kTypeNames[i] == name) return static_cast<FieldType>(i);
  return std::nullopt;
}

std::string_view access_name(AccessType access) {
  switch (access) {
    case AccessType::kInitializeOnly:
      return "initializeOnly";
    case AccessType::kInputOnly:
      return "inputOnly";
    case AccessType::kOutputOnly:
      return "outputOnly";
    case AccessType::kInputOutput:
      return "inputOutput";
  }
  return "";
}

std::string_view vrml97_access_name(AccessType access) {
  switch (access) {
    case AccessType::kInitializeOnly:
      return "field";
    case AccessType::kInputOnly:
      return "eventIn";
    case AccessType::kOutputOnly:
      return "eventOut";
    case AccessType::kInputOutput:
      return "exposedField";
  }
  return "";
}

std::optional<AccessType> parse_access_name(std::string_view n) {
  if (n == "initializeOnly" || n == "field") return AccessType::kInitializeOnly;
  if (n == "inputOnly" || n == "eventIn") return AccessType::kInputOnly;
  if (n == "outputOnly" || n == "eventOut") return AccessType::kOutputOnly;
  if (n == "inputOutput" || n == "exposedField") return AccessType::kInputOutput;
  return std::nullopt;
}

}  // namespace sx3d::x3d

// The X3D node types we know: every concrete node of X3D 4.0 (generated from the X3D Unified
// Object Model into node_types_table.cpp) plus X_ITE's InstancedShape and the BS Contact
// shader nodes used by VRML97 files. Readers use it to type attribute text and to find the
// default containerField; the renderer uses it for field defaults.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace sx3d::x3d {

// Every X3D field type. kUnknown holds the raw text of a field no table knows (kept so that
// writing the scene back loses nothing).
enum class FieldType : uint8_t {
  kUnknown,
  SFBool,
  MFBool,
  SFColor,
  MFColor,
  SFColorRGBA,
  MFColorRGBA,
  SFDouble,
  MFDouble,
  SFFloat,
  MFFloat,
  SFImage,
  MFImage,
  SFInt32,
  MFInt32,
  SFNode,
  MFNode,
  SFRotation,
  MFRotation,
  SFString,
  MFString,
  SFTime,
  MFTime,
  SFVec2d,
  MFVec2d,
  SFVec2f,
  MFVec2f,
  SFVec3d,
  MFVec3d,
  SFVec3f,
  MFVec3f,
  SFVec4d,
  MFVec4d,
  SFVec4f,
  MFVec4f,
  SFMatrix3d,
  MFMatrix3d,
  SFMatrix3f,
  MFMatrix3f,
  SFMatrix4d,
  MFMatrix4d,
  SFMatrix4f,
  MFMatrix4f,
};

enum class AccessType : uint8_t { kInitializeOnly, kInputOnly, kOutputOnly, kInputOutput };

struct FieldSpec {
  const char* name;
  FieldType type;
  AccessType access;
  const char* default_value;  // X3D XML attribute syntax; "" when none (events, MF empty)
};

struct NodeSpec {
  const char* name;             // "Transform"
  const char* container_field;  // default containerField in the XML encoding: "children"
  const char* component;        // "Grouping"; "X_ITE" / "BSContact" for the extensions
  uint32_t first_field;         // index into field_specs()
  uint32_t field_count;
  std::span<const FieldSpec> fields() const;
};

// Sorted by name.
std::span<const NodeSpec> node_specs();
std::span<const FieldSpec> field_specs();

// Lookups; nullptr / nullopt when not known.
const NodeSpec* find_node_spec(std::string_view name);
int find_node_spec_index(std::string_view name);  // -1 when not known
const FieldSpec* find_field_spec(const NodeSpec& node, std::string_view field);

// "SFVec3f" <-> FieldType::SFVec3f.
std::string_view type_name(FieldType type);
std::optional<FieldType> parse_type_name(std::string_view name);
// X3D XML names ("inputOutput") and VRML names ("exposedField", "eventIn", ...).
std::string_view access_name(AccessType access);
std::string_view vrml97_access_name(AccessType access);
std::optional<AccessType> parse_access_name(std::string_view name);

}  // namespace sx3d::x3d

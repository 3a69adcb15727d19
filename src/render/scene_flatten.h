// The general X3D path, GL-free so it is tested natively: a scene is walked once (Transform
// stack, Group-like nodes, Switch, LOD, Billboard, ProtoInstances expanded, DEF/USE shared)
// into flat lists the GL side draws: meshes (triangulated geometry), appearances (Material or
// ComposedShader), and batches of instance matrices. Shapes with the same geometry content
// and the same appearance content (the per-atom ProtoInstances of the dissertation, an
// InstancedShape) become one batch, drawn with one instanced call.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "x3d/scene.h"

namespace sx3d::render {

struct Mesh {
  enum Primitive : uint8_t { kTriangles, kLines, kPoints };
  Primitive primitive = kTriangles;
  std::vector<float> positions;  // xyz per vertex
  std::vector<float> normals;    // xyz per vertex (triangles only)
  std::vector<float> colors;     // rgba per vertex, or empty
  std::vector<float> texcoords;  // uv per vertex, or empty
  bool solid = true;             // back faces culled
  float sphere_radius = 0.0f;    // > 0: a Sphere node's mesh (the GL side may ray-cast it)
  int8_t text_font = -1;         // >= 0: a Text node's glyph quads, textured from that font's
                                 // atlas (text_font_index; texcoords are atlas coordinates)
  glm::vec3 lo{0.0f}, hi{0.0f};  // object-space bounds
  size_t vertex_count() const { return positions.size() / 3; }
};

// Material (or UnlitMaterial) fields, X3D defaults.
struct MaterialDesc {
  glm::vec3 diffuse{0.8f}, emissive{0.0f}, specular{0.0f};
  float ambient_intensity = 0.2f, shininess = 0.2f, transparency = 0.0f;
  bool lit = true;  // false: no Material node, the shape is drawn in its emissive colour (white)
};

// A shader uniform from a ComposedShader <field>: value as floats or ints.
struct UniformValue {
  std::string name;
  x3d::FieldType type = x3d::FieldType::SFFloat;
  std::vector<float> floats;
  std::vector<int32_t> ints;
};

struct ShaderDesc {
  std::string language;  // as written: "GLSL", "CG", "HLSL"
  std::string vertex, fragment;
  std::vector<UniformValue> uniforms;
  int line = 0;  // of the ComposedShader, for messages
};

struct AppearanceDesc {
  MaterialDesc material;
  int32_t shader = -1;   // index into FlatScene::shaders, -1: the built-in Phong program
  bool gouraud = false;  // the built-in Gouraud program (per-vertex lighting)
};

struct LodDesc {
  glm::mat4 matrix{1.0f};  // the LOD's world matrix
  glm::vec3 center{0.0f};
  std::vector<float> range;
  int32_t parent = -1, parent_level = 0;  // enclosing LOD, which level of it this LOD is in
  int32_t billboard = -1;                 // ignored for LOD centres under Billboards
  int32_t children = 0;
};

struct BillboardDesc {
  glm::mat4 matrix{1.0f};            // the Billboard's world matrix
  glm::vec3 axis{0.0f, 1.0f, 0.0f};  // axisOfRotation; 0 0 0: screen aligned
};

struct Batch {
  int32_t mesh = -1, appearance = -1;
  int32_t lod = -1, lod_level = 0;  // drawn only when lods[lod] picks lod_level
  int32_t billboard = -1;           // matrices are relative to the Billboard
  // Drawn only when switches[switch_index] (and the Switches around it) picks switch_choice.
  int32_t switch_index = -1, switch_choice = 0;
  int32_t sensors = -1;  // sensor_groups: the pointer sensors its geometry serves
  bool dynamic = false;  // events move some of its instances (so it is never ray-cast)
  // The element class of the atom prototype (ProtoDeclare named Carbon ... Other, as the
  // dissertation's and our converter's scenes name them) the shapes came from, or -1: the
  // page's per-element sliders act on these batches.
  int32_t element_class = -1;
  std::vector<glm::mat4> matrices;   // one per instance
  std::vector<x3d::NodeId> sources;  // per instance: the outermost ProtoInstance, or the Shape
};

struct LightDesc {
  enum Kind : uint8_t { kDirectional, kPoint, kSpot };
  Kind kind = kDirectional;
  glm::vec3 color{1.0f};
  float intensity = 1.0f, ambient_intensity = 0.0f;
  glm::vec3 position{0.0f}, direction{0.0f, 0.0f, -1.0f};  // world space
  glm::vec3 attenuation{1.0f, 0.0f, 0.0f};
  float radius = 100.0f;
};

struct ViewpointDesc {
  glm::vec3 position{0.0f, 0.0f, 10.0f};
  glm::vec4 orientation{0.0f, 0.0f, 1.0f, 0.0f};  // axis, angle
  glm::vec3 center_of_rotation{0.0f};
  float field_of_view = 0.785398f;
  std::string description;
};

// What events change after flattening (render/scene_events.h keeps these current). Only the
// targets of ROUTEs (by DEF name) and the copies of a routed prototype instance get records,
// so a still scene carries none.
struct DynamicTransform {
  x3d::NodeId node = x3d::kNoNode;
  int32_t parent = -1;    // the enclosing dynamic Transform, -1: none
  glm::mat4 above{1.0f};  // from the parent's frame (or the world) to this one's parent
  glm::mat4 world{1.0f};  // this Transform's frame: parent world * above * its own matrix
};
struct DynamicInstance {
  int32_t batch = -1, instance = -1, transform = -1;
  glm::mat4 below{1.0f};  // from the Transform's frame to the instance
};
// A Switch events may turn: every child is flattened, each batch drawn only when chosen.
struct SwitchDesc {
  x3d::NodeId node = x3d::kNoNode;
  int32_t which = -1;
  int32_t parent = -1, parent_choice = 0;  // the enclosing such Switch and the child this is in
};
// An appearance, shader or mesh built from `node` whose subtree holds routed nodes
// (`inputs`): rebuilt when one of them changes.
struct DynamicSource {
  x3d::NodeId node = x3d::kNoNode;
  int32_t index = -1;
  std::vector<x3d::NodeId> inputs;
};
// The pointer sensors of one grouping node: they serve the geometry below it.
struct SensorGroup {
  std::vector<x3d::NodeId> sensors;
  int32_t parent = -1;     // the sensors of an enclosing group, which this one hides
  int32_t transform = -1;  // their frame: transforms[transform].world * below (or below)
  glm::mat4 below{1.0f};
};
// A ProximitySensor or VisibilitySensor and its frame: transforms[transform].world * below
// (or below).
struct ProximityDesc {
  x3d::NodeId node = x3d::kNoNode;
  int32_t transform = -1;
  glm::mat4 below{1.0f};
};
// A ProtoInstance expanded while flattening: its copied body nodes are first_copy, ...
struct ExpandedInstance {
  x3d::NodeId instance = x3d::kNoNode, first_copy = x3d::kNoNode;
  int32_t copies = 0;
};

struct FlatScene {
  std::vector<Mesh> meshes;
  std::vector<AppearanceDesc> appearances;
  std::vector<ShaderDesc> shaders;
  std::vector<Batch> batches;
  std::vector<LodDesc> lods;
  std::vector<BillboardDesc> billboards;
  std::vector<LightDesc> lights;
  std::optional<ViewpointDesc> viewpoint;
  bool headlight = true;
  std::optional<glm::vec3> background;
  glm::vec3 lo{0.0f}, hi{0.0f};       // world bounds of everything drawn (LOD level 0)
  size_t shapes = 0;                  // Shape nodes met (instances counted)
  std::vector<std::string> messages;  // "line 12: Extrusion is not drawn"
  // For events (see DynamicTransform).
  std::vector<DynamicTransform> transforms;
  std::vector<DynamicInstance> dynamic_instances;
  std::vector<SwitchDesc> switches;
  std::vector<DynamicSource> dynamic_appearances, dynamic_shaders, dynamic_meshes;
  std::vector<SensorGroup> sensor_groups;
  std::vector<ProximityDesc> proximity_sensors, visibility_sensors;
  std::vector<x3d::NodeId> key_sensors;  // KeySensor and StringSensor nodes
  std::vector<ExpandedInstance> expanded;
  glm::vec3 center() const { return (lo + hi) * 0.5f; }
  float radius() const { return glm::length(hi - lo) * 0.5f; }
};

// Text (X3D 4.0 15.4.1, FontStyle 15.4.2). The glyphs are rasterised by the page's own fonts
// (a 2D canvas, scene_renderer_gl.cpp) into one atlas texture per font, and a Text is a mesh
// of one textured quad per glyph in its local XY plane, facing +z: the browser's fonts are
// antialiased, have serif, sans and typewriter families and every Latin-1 glyph, which a
// built-in font in the core would not give for less code. Layout is here, GL-free: a glyph's
// quad is its advance wide (so neighbours never overlap and need no sorting) and
// kGlyphCellEm tall, baseline kGlyphBaselineEm above the cell's bottom.
inline constexpr int kGlyphFirst = 32, kGlyphLast = 255;   // Latin-1; others draw as '?'
inline constexpr int kGlyphColumns = 16, kGlyphRows = 14;  // cells in an atlas
inline constexpr int kGlyphCellPixels = 64, kGlyphEmPixels = 40;
inline constexpr float kGlyphCellEm = float(kGlyphCellPixels) / kGlyphEmPixels;  // 1.6
inline constexpr float kGlyphBaselineEm = 0.4f;                        // cell bottom to baseline
inline constexpr float kGlyphAscentEm = 0.8f, kGlyphDescentEm = 0.2f;  // for minor justify
// family: 0 SERIF, 1 SANS, 2 TYPEWRITER; style: 0 PLAIN, 1 BOLD, 2 ITALIC, 3 BOLDITALIC.
inline int text_font_index(int family, int style) {
  return family * 4 + style;
}
// A glyph's advance in ems for a font: the page measures its fonts (set_text_metrics);
// without it (natively) 0.6 for every glyph, a typewriter font's advance.
using TextMetrics = float (*)(int font, uint32_t codepoint);
void set_text_metrics(TextMetrics metrics);
float glyph_advance(int font, uint32_t codepoint);
// A Text node's mesh (exposed for the tests).
Mesh text_mesh(const x3d::Scene& scene, const x3d::Node& text);

// Walks the scene's root statements. ProtoInstances are expanded in place
// (x3d::instantiate), which is why the scene is taken by reference.
FlatScene flatten_scene(x3d::Scene& scene);

// Geometry nodes as meshes (exposed for the tests). Returns nullopt for a node that is not
// geometry we draw.
std::optional<Mesh> build_mesh(const x3d::Scene& scene, x3d::NodeId geometry, std::string& message);

// A Transform node's own matrix from its fields.
glm::mat4 node_matrix(const x3d::Scene& scene, const x3d::Node& transform);
// An Appearance's Material (or UnlitMaterial) fields; kNoNode: unlit white.
MaterialDesc material_desc(const x3d::Scene& scene, x3d::NodeId appearance);
// A ComposedShader's field values as uniforms (numbers and booleans; the rest are not set).
std::vector<UniformValue> shader_uniforms(const x3d::Node& shader);
// Whether the dynamic Switches around a batch pick it.
bool switch_visible(const FlatScene& flat, const Batch& batch);
// The LOD levels for a viewer at `eye` (parents before children), and whether each LOD is
// drawn at all (its enclosing LOD picks the level it is in).
void choose_lod_levels(const FlatScene& flat, glm::vec3 eye, std::vector<int>& levels,
                       std::vector<uint8_t>& visible);
// The pointer-sensor node types.
bool is_pointer_sensor(std::string_view type);

// X3D transform: T * C * R * SR * S * -SR * -C.
glm::mat4 transform_matrix(glm::vec3 translation, glm::vec4 rotation, glm::vec3 scale,
                           glm::vec4 scale_orientation, glm::vec3 center);

// The LOD level for a viewer at eye distance d from its centre: the first i with d < range[i],
// else range.size() (X3D 4.0 LOD semantics), clamped to the number of children.
int lod_level(float distance, const std::vector<float>& range, int children);

// The rotation that turns a Billboard's local +z towards the viewer about `axis`
// (both in the Billboard's frame); a zero axis aligns it with the screen (up: view_up).
glm::mat4 billboard_rotation(glm::vec3 to_viewer, glm::vec3 axis, glm::vec3 view_up);

}  // namespace sx3d::render

namespace sx3d::render {

// Makes a ComposedShader's vertex stage instanced: its x3d_ModelViewMatrix and
// x3d_NormalMatrix uniforms become expressions over a per-instance matrix attribute
// (sx3d_InstanceMatrix) and a per-draw uniform (sx3d_ViewMatrix), so shapes sharing the
// shader still draw with one call. GLSL ES 1.00 (attribute) and 3.00 (in) both work.
// A shader written for X_ITE's InstancedShape applies the instance transform itself, from the
// attributes x3d_InstanceMatrix and x3d_InstanceNormalMatrix; our x3d_ModelViewMatrix already
// holds it, so those become identities.
std::string instance_vertex_shader(std::string_view source);

}  // namespace sx3d::render

namespace sx3d::render {

// Picking in a general scene: the nearest drawn shape instance whose bounding sphere the ray
// enters (atoms are spheres, so for atom scenes this is exact).
struct ScenePick {
  int32_t batch = -1, instance = -1;
  int32_t element_class = -1;
  x3d::NodeId source = x3d::kNoNode;
  glm::vec3 center{0.0f};
};
ScenePick pick_scene(const FlatScene& flat, glm::vec3 origin, glm::vec3 direction);

}  // namespace sx3d::render

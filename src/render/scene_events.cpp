#include "render/scene_events.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>

#include <glm/gtc/quaternion.hpp>

namespace sx3d::render {
namespace {

using x3d::FieldType;
using x3d::NodeId;
using x3d::Value;

// Möller-Trumbore: the ray parameter where it meets triangle abc, or a negative number.
float triangle_hit(glm::vec3 o, glm::vec3 d, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  glm::vec3 e1 = b - a, e2 = c - a, p = glm::cross(d, e2);
  float det = glm::dot(e1, p);
  if (std::abs(det) < 1e-12f) return -1.0f;
  float inv = 1.0f / det;
  glm::vec3 s = o - a;
  float u = glm::dot(s, p) * inv;
  if (u < 0.0f || u > 1.0f) return -1.0f;
  glm::vec3 q = glm::cross(s, e1);
  float v = glm::dot(d, q) * inv;
  if (v < 0.0f || u + v > 1.0f) return -1.0f;
  return glm::dot(e2, q) * inv;
}

// The nearer ray parameter where o + t d meets the sphere |p| = r, or a negative number.
float sphere_hit(glm::vec3 o, glm::vec3 d, float r) {
  float a = glm::dot(d, d), b = glm::dot(o, d), c = glm::dot(o, o) - r * r;
  float disc = b * b - a * c;
  if (disc < 0.0f || a <= 0.0f) return -1.0f;
  float t = (-b - std::sqrt(disc)) / a;
  if (t < 0.0f) t = (-b + std::sqrt(disc)) / a;
  return t;
}

bool enabled(const x3d::Scene& scene, NodeId id) {
  const x3d::Field* f = scene.node(id).find("enabled");
  return !f || x3d::scalar_kind(f->value.type) != x3d::ScalarKind::kBool ||
         f->value.as<uint8_t>().empty() || f->value.as<uint8_t>()[0];
}

std::vector<float> field_floats(const x3d::Scene& scene, NodeId id, std::string_view name) {
  const x3d::Node& n = scene.node(id);
  const x3d::Field* f = n.find(name);
  const Value& v = f ? f->value : x3d::default_field_value(scene, n, name);
  return x3d::scalar_kind(v.type) == x3d::ScalarKind::kFloat ? v.as<float>() : std::vector<float>();
}

bool field_bool(const x3d::Scene& scene, NodeId id, std::string_view name) {
  const x3d::Node& n = scene.node(id);
  const x3d::Field* f = n.find(name);
  const Value& v = f ? f->value : x3d::default_field_value(scene, n, name);
  return x3d::scalar_kind(v.type) == x3d::ScalarKind::kBool && !v.as<uint8_t>().empty() &&
         v.as<uint8_t>()[0];
}

Value vec3_value(glm::vec3 v) {
  return x3d::make_floats(FieldType::SFVec3f, {v.x, v.y, v.z});
}

glm::quat rotation_quat(const std::vector<float>& r) {
  if (r.size() < 4) return glm::quat(1, 0, 0, 0);
  glm::vec3 axis(r[0], r[1], r[2]);
  if (glm::length(axis) <= 0.0f) return glm::quat(1, 0, 0, 0);
  return glm::angleAxis(r[3], glm::normalize(axis));
}

std::vector<float> rotation_floats(glm::quat q) {
  q = glm::normalize(q);
  float angle = 2.0f * std::acos(std::clamp(q.w, -1.0f, 1.0f));
  float s = std::sqrt(std::max(0.0f, 1.0f - q.w * q.w));
  if (s < 1e-6f) return {0, 0, 1, 0};
  return {q.x / s, q.y / s, q.z / s, angle};
}

}  // namespace

SceneHit ray_hit(const FlatScene& flat, glm::vec3 origin, glm::vec3 direction) {
  SceneHit best;
  std::vector<int> levels;
  std::vector<uint8_t> lod_visible;
  choose_lod_levels(flat, origin, levels, lod_visible);
  for (size_t bi = 0; bi < flat.batches.size(); ++bi) {
    const Batch& b = flat.batches[bi];
    const Mesh& m = flat.meshes[size_t(b.mesh)];
    if (m.primitive != Mesh::kTriangles || b.billboard >= 0 || !switch_visible(flat, b)) continue;
    if (b.lod >= 0 && (!lod_visible[size_t(b.lod)] || levels[size_t(b.lod)] != b.lod_level))
      continue;
    glm::vec3 c = (m.lo + m.hi) * 0.5f;
    float r = glm::length(m.hi - m.lo) * 0.5f;
    for (size_t i = 0; i < b.matrices.size(); ++i) {
      const glm::mat4& M = b.matrices[i];
      // The bounding sphere first: most instances are missed there.
      glm::vec3 wc = glm::vec3(M * glm::vec4(c, 1.0f));
      float scale = std::max({glm::length(glm::vec3(M[0])), glm::length(glm::vec3(M[1])),
                              glm::length(glm::vec3(M[2]))});
      glm::vec3 oc = wc - origin;
      float tb = glm::dot(oc, direction);
      float wr = r * scale * 1.001f + 1e-6f;
      if (tb * tb - (glm::dot(oc, oc) - wr * wr) < 0.0f) continue;
      if (glm::determinant(M) == 0.0f) continue;
      // In the instance's own frame the ray parameter is the world one (d is not renormalised).
      glm::mat4 inv = glm::inverse(M);
      glm::vec3 o = glm::vec3(inv * glm::vec4(origin, 1.0f));
      glm::vec3 d = glm::vec3(inv * glm::vec4(direction, 0.0f));
      float t_best = best.distance;
      glm::vec3 n_obj(0.0f);
      if (m.sphere_radius > 0.0f) {
        float t = sphere_hit(o, d, m.sphere_radius);
        if (t >= 0.0f && t < t_best) t_best = t, n_obj = o + d * t;
      } else {
        const std::vector<float>& p = m.positions;
        for (size_t v = 0; v + 9 <= p.size(); v += 9) {
          glm::vec3 a(p[v], p[v + 1], p[v + 2]), bb(p[v + 3], p[v + 4], p[v + 5]),
              cc(p[v + 6], p[v + 7], p[v + 8]);
          float t = triangle_hit(o, d, a, bb, cc);
          if (t >= 0.0f && t < t_best) t_best = t, n_obj = glm::cross(bb - a, cc - a);
        }
      }
      if (t_best >= best.distance) continue;
      best.distance = t_best;
      best.batch = int32_t(bi);
      best.instance = int32_t(i);
      best.point = origin + direction * t_best;
      glm::vec3 n = glm::transpose(glm::mat3(inv)) * n_obj;
      best.normal = glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0, 0, 1);
      if (glm::dot(best.normal, direction) > 0.0f) best.normal = -best.normal;
    }
  }
  return best;
}

SceneEvents::SceneEvents(x3d::Scene& scene, FlatScene& flat)
    : scene_(scene), flat_(flat), graph_(scene) {
  for (const ExpandedInstance& e : flat.expanded)
    graph_.add_instance(e.instance, e.first_copy, size_t(e.copies));
  for (size_t i = 0; i < flat.transforms.size(); ++i)
    uses_[flat.transforms[i].node].push_back({Use::kTransform, int32_t(i)});
  for (size_t i = 0; i < flat.switches.size(); ++i)
    uses_[flat.switches[i].node].push_back({Use::kSwitch, int32_t(i)});
  auto sources = [&](const std::vector<DynamicSource>& list, Use::Kind kind) {
    for (size_t i = 0; i < list.size(); ++i)
      for (NodeId input : list[i].inputs) uses_[input].push_back({kind, int32_t(i)});
  };
  sources(flat.dynamic_appearances, Use::kAppearance);
  sources(flat.dynamic_shaders, Use::kShader);
  sources(flat.dynamic_meshes, Use::kMesh);
  dirty_.assign(flat.transforms.size(), 0);
}

SceneUpdate SceneEvents::tick(double now) {
  graph_.tick(now);
  return apply();
}

SceneUpdate SceneEvents::emit(NodeId node,
                              const std::vector<std::pair<std::string, Value>>& outputs,
                              double now) {
  graph_.emit(node, outputs, now);
  return apply();
}

namespace {

// Whether the box (center, size, in the frame `world`) meets the frustum of `view_projection`:
// not when all eight corners are outside one of its six planes (conservative near the edges).
bool box_in_view(const glm::mat4& view_projection, const glm::mat4& world, glm::vec3 center,
                 glm::vec3 size) {
  glm::vec4 corners[8];
  for (int k = 0; k < 8; ++k) {
    glm::vec3 c = center + 0.5f * size * glm::vec3(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
    corners[k] = view_projection * world * glm::vec4(c, 1.0f);
  }
  for (int axis = 0; axis < 3; ++axis)
    for (float side : {-1.0f, 1.0f}) {
      bool all_out = true;
      for (const glm::vec4& c : corners)
        if (side * c[axis] <= c.w) all_out = false;
      if (all_out) return false;
    }
  return true;
}

}  // namespace

SceneUpdate SceneEvents::viewer(glm::vec3 eye, glm::quat orientation, double now,
                                const glm::mat4* view_projection) {
  if (view_projection) {
    visible_.resize(flat_.visibility_sensors.size(), 0);
    for (size_t i = 0; i < flat_.visibility_sensors.size(); ++i) {
      const ProximityDesc& p = flat_.visibility_sensors[i];
      glm::mat4 world =
          (p.transform >= 0 ? flat_.transforms[size_t(p.transform)].world : glm::mat4(1.0f)) *
          p.below;
      std::vector<float> c = field_floats(scene_, p.node, "center");
      std::vector<float> z = field_floats(scene_, p.node, "size");
      glm::vec3 center = c.size() >= 3 ? glm::vec3(c[0], c[1], c[2]) : glm::vec3(0.0f);
      glm::vec3 size = z.size() >= 3 ? glm::vec3(z[0], z[1], z[2]) : glm::vec3(0.0f);
      bool in = enabled(scene_, p.node) && box_in_view(*view_projection, world, center, size);
      if (in == bool(visible_[i])) continue;
      visible_[i] = in;
      graph_.emit(p.node,
                  {{"isActive", x3d::make_bool(in)},
                   {in ? "enterTime" : "exitTime", x3d::make_double(x3d::FieldType::SFTime, now)}},
                  now);
    }
  }
  proximity_.resize(flat_.proximity_sensors.size());
  for (size_t i = 0; i < flat_.proximity_sensors.size(); ++i) {
    const ProximityDesc& p = flat_.proximity_sensors[i];
    Proximity& state = proximity_[i];
    glm::mat4 world =
        (p.transform >= 0 ? flat_.transforms[size_t(p.transform)].world : glm::mat4(1.0f)) *
        p.below;
    glm::mat4 to_local = glm::inverse(world);
    glm::vec3 local = glm::vec3(to_local * glm::vec4(eye, 1.0f));
    std::vector<float> c = field_floats(scene_, p.node, "center");
    std::vector<float> z = field_floats(scene_, p.node, "size");
    glm::vec3 center = c.size() >= 3 ? glm::vec3(c[0], c[1], c[2]) : glm::vec3(0.0f);
    glm::vec3 size = z.size() >= 3 ? glm::vec3(z[0], z[1], z[2]) : glm::vec3(0.0f);
    glm::vec3 d = glm::abs(local - center);
    // A box of size 0 on any axis holds nothing (X3D: such a sensor is never active).
    bool in = enabled(scene_, p.node) && size.x > 0.0f && size.y > 0.0f && size.z > 0.0f &&
              d.x <= size.x * 0.5f && d.y <= size.y * 0.5f && d.z <= size.z * 0.5f;
    std::vector<std::pair<std::string, Value>> out;
    if (in) {
      if (!state.inside) {
        out.emplace_back("isActive", x3d::make_bool(true));
        out.emplace_back("enterTime", x3d::make_double(x3d::FieldType::SFTime, now));
      }
      std::vector<float> position = {local.x, local.y, local.z};
      // The eye frame's rotation in the sensor's frame (scale taken out of the columns).
      glm::mat3 r(to_local);
      for (int k = 0; k < 3; ++k) r[k] = glm::normalize(r[k]);
      std::vector<float> rotation =
          rotation_floats(glm::normalize(glm::quat_cast(r) * orientation));
      if (!state.inside || position != state.position)
        out.emplace_back("position_changed", x3d::make_floats(x3d::FieldType::SFVec3f, position));
      if (!state.inside || rotation != state.orientation)
        out.emplace_back("orientation_changed",
                         x3d::make_floats(x3d::FieldType::SFRotation, rotation));
      state.position = position;
      state.orientation = rotation;
    } else if (state.inside) {
      out.emplace_back("isActive", x3d::make_bool(false));
      out.emplace_back("exitTime", x3d::make_double(x3d::FieldType::SFTime, now));
    }
    state.inside = in;
    if (!out.empty()) graph_.emit(p.node, out, now);
  }
  return apply();
}

namespace {

// X3D's action key numbers (21.4.1) for KeyboardEvent.key names; 0: not an action key.
int32_t action_key(const std::string& key) {
  if (key.size() >= 2 && key.size() <= 3 && key[0] == 'F' && std::isdigit(uint8_t(key[1]))) {
    int n = std::atoi(key.c_str() + 1);
    if (n >= 1 && n <= 12) return n;
  }
  static const std::pair<const char*, int32_t> named[] = {
      {"Home", 13},    {"End", 14},       {"PageUp", 15},    {"PageDown", 16},
      {"ArrowUp", 17}, {"ArrowDown", 18}, {"ArrowLeft", 19}, {"ArrowRight", 20}};
  for (const auto& [name, code] : named)
    if (key == name) return code;
  return 0;
}

}  // namespace

SceneUpdate SceneEvents::key(bool down, const std::string& key, double now) {
  std::vector<std::pair<std::string, Value>> out;
  out.emplace_back("isActive", x3d::make_bool(down));
  if (key == "Shift" || key == "Control" || key == "Alt") {
    std::string field = key == "Shift" ? "shiftKey" : key == "Control" ? "controlKey" : "altKey";
    out.emplace_back(field, x3d::make_bool(down));
  } else if (int32_t code = action_key(key)) {
    out.emplace_back(down ? "actionKeyPress" : "actionKeyRelease", x3d::make_int(code));
  } else if (!key.empty() && (key.size() == 1 || uint8_t(key[0]) >= 0x80)) {
    // One character (UTF-8); named keys (Enter, Tab, Escape) as their control characters.
    out.emplace_back(down ? "keyPress" : "keyRelease", x3d::make_string(key));
  } else if (key == "Enter" || key == "Tab" || key == "Escape" || key == "Backspace") {
    std::string c(1, key == "Enter" ? '\r' : key == "Tab" ? '\t' : key == "Escape" ? 27 : 8);
    out.emplace_back(down ? "keyPress" : "keyRelease", x3d::make_string(c));
  } else {
    return {};  // a key X3D has no output for (CapsLock, Meta ...)
  }
  for (NodeId k : flat_.key_sensors)
    if (enabled(scene_, k)) graph_.emit(k, out, now);
  return apply();
}

SceneUpdate SceneEvents::apply() {
  SceneUpdate u;
  bool any_transform = false;
  for (NodeId id : graph_.take_changed()) {
    auto it = uses_.find(id);
    if (it == uses_.end()) continue;
    for (const Use& use : it->second) {
      u.redraw = true;
      switch (use.kind) {
        case Use::kTransform:
          dirty_[size_t(use.index)] = 1;
          any_transform = true;
          break;
        case Use::kSwitch: {
          const x3d::Node& n = scene_.node(id);
          const x3d::Field* f = n.find("whichChoice");
          const Value& v = f ? f->value : x3d::default_field_value(scene_, n, "whichChoice");
          if (x3d::scalar_kind(v.type) == x3d::ScalarKind::kInt32 && !v.as<int32_t>().empty())
            flat_.switches[size_t(use.index)].which = v.as<int32_t>()[0];
          break;
        }
        case Use::kAppearance: {
          const DynamicSource& d = flat_.dynamic_appearances[size_t(use.index)];
          flat_.appearances[size_t(d.index)].material = material_desc(scene_, d.node);
          break;
        }
        case Use::kShader: {
          const DynamicSource& d = flat_.dynamic_shaders[size_t(use.index)];
          flat_.shaders[size_t(d.index)].uniforms = shader_uniforms(scene_.node(d.node));
          break;
        }
        case Use::kMesh: {
          const DynamicSource& d = flat_.dynamic_meshes[size_t(use.index)];
          std::string message;
          std::optional<Mesh> m = build_mesh(scene_, d.node, message);
          if (m) {
            flat_.meshes[size_t(d.index)] = std::move(*m);
            if (std::find(u.meshes.begin(), u.meshes.end(), d.index) == u.meshes.end())
              u.meshes.push_back(d.index);
          }
          break;
        }
      }
    }
  }
  if (!any_transform) return u;
  // Parents come before their children: a moved parent moves every Transform below it.
  for (size_t i = 0; i < flat_.transforms.size(); ++i) {
    DynamicTransform& t = flat_.transforms[i];
    if (t.parent >= 0 && dirty_[size_t(t.parent)]) dirty_[i] = 1;
    if (!dirty_[i]) continue;
    glm::mat4 parent = t.parent >= 0 ? flat_.transforms[size_t(t.parent)].world : glm::mat4(1.0f);
    t.world = parent * t.above * node_matrix(scene_, scene_.node(t.node));
  }
  std::vector<uint8_t> batch_dirty(flat_.batches.size(), 0);
  for (const DynamicInstance& d : flat_.dynamic_instances) {
    if (!dirty_[size_t(d.transform)]) continue;
    flat_.batches[size_t(d.batch)].matrices[size_t(d.instance)] =
        flat_.transforms[size_t(d.transform)].world * d.below;
    if (!batch_dirty[size_t(d.batch)]) {
      batch_dirty[size_t(d.batch)] = 1;
      u.batches.push_back(d.batch);
    }
  }
  std::fill(dirty_.begin(), dirty_.end(), uint8_t(0));
  return u;
}

glm::mat4 SceneEvents::sensor_world(int32_t group) const {
  const SensorGroup& g = flat_.sensor_groups[size_t(group)];
  glm::mat4 above =
      g.transform >= 0 ? flat_.transforms[size_t(g.transform)].world : glm::mat4(1.0f);
  return above * g.below;
}

int32_t SceneEvents::group_under(const SceneHit& hit) const {
  if (hit.batch < 0) return -1;
  for (int32_t g = flat_.batches[size_t(hit.batch)].sensors; g >= 0;
       g = flat_.sensor_groups[size_t(g)].parent)
    for (NodeId s : flat_.sensor_groups[size_t(g)].sensors)
      if (enabled(scene_, s)) return g;
  return -1;
}

void SceneEvents::set_over(int32_t group, double now) {
  if (group == over_) return;
  for (int32_t g : {over_, group}) {
    if (g < 0) continue;
    for (NodeId s : flat_.sensor_groups[size_t(g)].sensors)
      if (enabled(scene_, s)) graph_.emit(s, {{"isOver", x3d::make_bool(g == group)}}, now);
  }
  over_ = group;
}

void SceneEvents::touch_hit(int32_t group, const SceneHit& hit, double now) {
  glm::mat4 to_local = glm::inverse(sensor_world(group));
  glm::vec3 p = glm::vec3(to_local * glm::vec4(hit.point, 1.0f));
  glm::vec3 n = glm::transpose(glm::inverse(glm::mat3(to_local))) * hit.normal;
  if (glm::length(n) > 0.0f) n = glm::normalize(n);
  for (NodeId s : flat_.sensor_groups[size_t(group)].sensors)
    if (scene_.node(s).type == "TouchSensor" && enabled(scene_, s))
      graph_.emit(s, {{"hitPoint_changed", vec3_value(p)}, {"hitNormal_changed", vec3_value(n)}},
                  now);
}

void SceneEvents::activate(int32_t group, const SceneHit& hit, double now) {
  active_ = group;
  drags_.clear();
  glm::mat4 to_local = glm::inverse(sensor_world(group));
  glm::vec3 p = glm::vec3(to_local * glm::vec4(hit.point, 1.0f));
  for (NodeId s : flat_.sensor_groups[size_t(group)].sensors) {
    if (!enabled(scene_, s)) continue;
    const std::string& type = scene_.node(s).type;
    bool dragged = type == "PlaneSensor" || type == "SphereSensor" || type == "CylinderSensor";
    if (dragged) {
      Drag d;
      d.sensor = s;
      d.to_local = to_local;
      d.start = p;
      d.radius = glm::length(p);
      if (type == "CylinderSensor") {
        // A bearing within diskAngle of the axis (local y) turns a disk in the plane of
        // the hit; otherwise the cylinder through the hit about the axis is dragged round.
        glm::vec3 bearing = glm::normalize(glm::vec3(to_local * glm::vec4(direction_, 0.0f)));
        std::vector<float> disk = field_floats(scene_, s, "diskAngle");
        float disk_angle = disk.empty() ? 0.262f : disk[0];
        d.disk = std::acos(std::min(std::abs(bearing.y), 1.0f)) < disk_angle;
        d.radius = glm::length(glm::vec2(p.x, p.z));
      }
      drags_.push_back(d);
    }
    std::vector<std::pair<std::string, Value>> out = {{"isActive", x3d::make_bool(true)}};
    if (dragged) out.push_back({"trackPoint_changed", vec3_value(p)});
    graph_.emit(s, out, now);
  }
}

void SceneEvents::drag(glm::vec3 origin, glm::vec3 direction, double now) {
  for (Drag& d : drags_) {
    glm::vec3 o = glm::vec3(d.to_local * glm::vec4(origin, 1.0f));
    glm::vec3 dir = glm::vec3(d.to_local * glm::vec4(direction, 0.0f));
    if (scene_.node(d.sensor).type == "PlaneSensor") {
      // The tracking plane: parallel to the sensor's z = 0, through the first hit.
      if (std::abs(dir.z) < 1e-9f) continue;
      float t = (d.start.z - o.z) / dir.z;
      if (t < 0.0f) continue;
      glm::vec3 track = o + dir * t;
      std::vector<float> offset = field_floats(scene_, d.sensor, "offset");
      glm::vec3 off =
          offset.size() >= 3 ? glm::vec3(offset[0], offset[1], offset[2]) : glm::vec3(0);
      glm::vec3 tr = track - d.start + off;
      std::vector<float> lo = field_floats(scene_, d.sensor, "minPosition"),
                         hi = field_floats(scene_, d.sensor, "maxPosition");
      // A component is clamped where min <= max (min == max holds it there).
      for (int k = 0; k < 2 && lo.size() >= 2 && hi.size() >= 2; ++k)
        if (lo[size_t(k)] <= hi[size_t(k)]) tr[k] = std::clamp(tr[k], lo[size_t(k)], hi[size_t(k)]);
      d.last = {tr.x, tr.y, tr.z};
      graph_.emit(
          d.sensor,
          {{"trackPoint_changed", vec3_value(track)}, {"translation_changed", vec3_value(tr)}},
          now);
    } else if (scene_.node(d.sensor).type == "CylinderSensor") {
      glm::vec3 on;
      if (d.disk) {
        if (std::abs(dir.y) < 1e-9f) continue;
        on = o + dir * ((d.start.y - o.y) / dir.y);
      } else {
        // The ray against the cylinder x^2 + z^2 = r^2; a miss takes the ray's point nearest
        // to the axis.
        float a = dir.x * dir.x + dir.z * dir.z, b = o.x * dir.x + o.z * dir.z,
              c = o.x * o.x + o.z * o.z - d.radius * d.radius;
        float disc = b * b - a * c;
        float t = a > 0.0f ? (disc >= 0.0f ? (-b - std::sqrt(disc)) / a : -b / a) : 0.0f;
        on = o + dir * t;
      }
      if (glm::length(glm::vec2(on.x, on.z)) <= 0.0f) continue;
      float angle = std::atan2(on.x, on.z) - std::atan2(d.start.x, d.start.z);
      std::vector<float> offset = field_floats(scene_, d.sensor, "offset");
      angle += offset.empty() ? 0.0f : offset[0];
      std::vector<float> lo = field_floats(scene_, d.sensor, "minAngle"),
                         hi = field_floats(scene_, d.sensor, "maxAngle");
      if (!lo.empty() && !hi.empty() && lo[0] <= hi[0]) angle = std::clamp(angle, lo[0], hi[0]);
      d.last = {0, 1, 0, angle};
      graph_.emit(d.sensor,
                  {{"trackPoint_changed", vec3_value(on)},
                   {"rotation_changed", x3d::make_floats(FieldType::SFRotation, d.last)}},
                  now);
    } else {
      // SphereSensor: the ray against the sphere through the first hit, about the origin;
      // a ray that misses takes the sphere's point nearest to it.
      float t = sphere_hit(o, dir, d.radius);
      glm::vec3 on = t >= 0.0f ? o + dir * t : o + dir * (-glm::dot(o, dir) / glm::dot(dir, dir));
      if (glm::length(on) <= 0.0f || glm::length(d.start) <= 0.0f) continue;
      glm::quat turn(glm::normalize(d.start), glm::normalize(on));  // the shortest turn
      glm::quat total = turn * rotation_quat(field_floats(scene_, d.sensor, "offset"));
      d.last = rotation_floats(total);
      graph_.emit(d.sensor,
                  {{"trackPoint_changed", vec3_value(on)},
                   {"rotation_changed", x3d::make_floats(FieldType::SFRotation, d.last)}},
                  now);
    }
  }
}

void SceneEvents::release(bool over_same, double now) {
  if (active_ < 0) return;
  for (NodeId s : flat_.sensor_groups[size_t(active_)].sensors) {
    if (!enabled(scene_, s)) continue;
    std::vector<std::pair<std::string, Value>> out = {{"isActive", x3d::make_bool(false)}};
    const std::string& type = scene_.node(s).type;
    if (type == "TouchSensor" && over_same)
      out.push_back({"touchTime", x3d::make_double(FieldType::SFTime, now)});
    for (const Drag& d : drags_) {
      if (d.sensor != s || d.last.empty() || !field_bool(scene_, s, "autoOffset")) continue;
      if (type == "PlaneSensor")
        out.push_back({"offset", x3d::make_floats(FieldType::SFVec3f, d.last)});
      else if (type == "SphereSensor")
        out.push_back({"offset", x3d::make_floats(FieldType::SFRotation, d.last)});
      else
        out.push_back({"offset", x3d::make_float(d.last[3])});  // CylinderSensor: the angle
    }
    graph_.emit(s, out, now);
  }
  active_ = -1;
  drags_.clear();
}

SceneUpdate SceneEvents::pointer(PointerAction action, glm::vec3 origin, glm::vec3 direction,
                                 double now) {
  if (!has_sensors()) return {};
  if (action == PointerAction::kLeave) {
    if (active_ < 0) set_over(-1, now);
    return apply();
  }
  SceneHit hit = ray_hit(flat_, origin, direction);
  int32_t group = group_under(hit);
  direction_ = direction;
  switch (action) {
    case PointerAction::kMove:
      // While a sensor holds the pointer, only its own isOver changes.
      if (active_ < 0 || group == active_ || over_ == active_)
        set_over(active_ < 0 || group == active_ ? group : -1, now);
      if (active_ >= 0) drag(origin, direction, now);
      if (group >= 0 && (active_ < 0 || group == active_)) touch_hit(group, hit, now);
      break;
    case PointerAction::kDown:
      set_over(group, now);
      if (group >= 0) {
        touch_hit(group, hit, now);
        activate(group, hit, now);
      }
      break;
    case PointerAction::kUp:
      release(group >= 0 && group == active_, now);
      set_over(group, now);
      break;
    case PointerAction::kLeave:
      break;
  }
  return apply();
}

}  // namespace sx3d::render

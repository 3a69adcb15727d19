#include "render/scene_flatten.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>
#include <unordered_set>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "render/element_shading.h"
#include "x3d/events.h"
#include "x3d/prototypes.h"
#include "x3d/source_code.h"

namespace sx3d::render {
namespace {

using x3d::FieldType;
using x3d::Node;
using x3d::NodeId;
using x3d::Scene;
using x3d::Value;

// A field's value, set or default, as floats (doubles and ints converted).
std::vector<float> floats(const Scene& s, const Node& n, std::string_view name) {
  const x3d::Field* f = n.find(name);
  const Value* v = f ? &f->value : &x3d::default_field_value(s, n, name);
  std::vector<float> out;
  switch (x3d::scalar_kind(v->type)) {
    case x3d::ScalarKind::kFloat:
      out = v->as<float>();
      break;
    case x3d::ScalarKind::kDouble:
      for (double d : v->as<double>()) out.push_back(float(d));
      break;
    case x3d::ScalarKind::kInt32:
      for (int32_t i : v->as<int32_t>()) out.push_back(float(i));
      break;
    case x3d::ScalarKind::kBool:
      for (uint8_t b : v->as<uint8_t>()) out.push_back(float(b));
      break;
    default:
      break;
  }
  return out;
}

float number(const Scene& s, const Node& n, std::string_view name, float fallback) {
  std::vector<float> v = floats(s, n, name);
  return v.empty() ? fallback : v[0];
}

glm::vec3 vec3(const Scene& s, const Node& n, std::string_view name, glm::vec3 fallback) {
  std::vector<float> v = floats(s, n, name);
  return v.size() >= 3 ? glm::vec3(v[0], v[1], v[2]) : fallback;
}

glm::vec4 vec4(const Scene& s, const Node& n, std::string_view name, glm::vec4 fallback) {
  std::vector<float> v = floats(s, n, name);
  return v.size() >= 4 ? glm::vec4(v[0], v[1], v[2], v[3]) : fallback;
}

std::vector<int32_t> ints(const Scene& s, const Node& n, std::string_view name) {
  const x3d::Field* f = n.find(name);
  const Value& v = f ? f->value : x3d::default_field_value(s, n, name);
  if (x3d::scalar_kind(v.type) == x3d::ScalarKind::kInt32) return v.as<int32_t>();
  return {};
}

bool boolean(const Scene& s, const Node& n, std::string_view name, bool fallback) {
  const x3d::Field* f = n.find(name);
  const Value& v = f ? f->value : x3d::default_field_value(s, n, name);
  if (x3d::scalar_kind(v.type) == x3d::ScalarKind::kBool && !v.as<uint8_t>().empty())
    return v.as<uint8_t>()[0] != 0;
  return fallback;
}

std::vector<std::string> strings(const Scene& s, const Node& n, std::string_view name) {
  const x3d::Field* f = n.find(name);
  const Value& v = f ? f->value : x3d::default_field_value(s, n, name);
  if (x3d::scalar_kind(v.type) == x3d::ScalarKind::kString) return v.as<std::string>();
  return {};
}

std::vector<NodeId> children(const Node& n, std::string_view name) {
  const x3d::Field* f = n.find(name);
  if (!f || x3d::scalar_kind(f->value.type) != x3d::ScalarKind::kNode) return {};
  std::vector<NodeId> out;
  for (NodeId id : f->value.nodes())
    if (id != x3d::kNoNode) out.push_back(id);
  return out;
}

NodeId child(const Node& n, std::string_view name) {
  std::vector<NodeId> c = children(n, name);
  return c.empty() ? x3d::kNoNode : c[0];
}

std::string where(const Node& n) {
  return n.line > 0 ? "line " + std::to_string(n.line) + ": " : std::string();
}

// FNV-1a over a node's type and field contents (children by content too), so identical
// geometry copied by prototype expansion is recognised as one mesh.
// A routed node (dynamic) hashes as itself, so what holds it is never shared with a copy
// that events do not change; `tainted` says which nodes hold one.
struct Hasher {
  const Scene& scene;
  const std::vector<uint8_t>& dynamic;
  std::unordered_map<NodeId, uint64_t> memo;
  std::unordered_map<NodeId, bool> tainted;
  static uint64_t mix(uint64_t h, const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
  }
  uint64_t operator()(NodeId id) {
    if (id == x3d::kNoNode) return 7;
    if (auto it = memo.find(id); it != memo.end()) return it->second;
    const Node& n = scene.node(id);
    uint64_t h = mix(14695981039346656037ull, n.type.data(), n.type.size());
    bool taint = size_t(id) < dynamic.size() && dynamic[size_t(id)];
    if (taint) h = mix(h, &id, sizeof id);
    for (const x3d::Field& f : n.fields) {
      h = mix(h, f.name.data(), f.name.size());
      std::visit(
          [&](const auto& vec) {
            using T = typename std::decay_t<decltype(vec)>::value_type;
            if constexpr (std::is_same_v<T, std::string>) {
              for (const std::string& str : vec) h = mix(h, str.data(), str.size() + 1);
            } else if constexpr (std::is_same_v<T, NodeId>) {
              (void)vec;
            } else {
              if (!vec.empty()) h = mix(h, vec.data(), vec.size() * sizeof(T));
            }
          },
          f.value.data);
      if (x3d::scalar_kind(f.value.type) == x3d::ScalarKind::kNode)
        for (NodeId c : f.value.nodes()) {
          uint64_t ch = (*this)(c);
          h = mix(h, &ch, sizeof ch);
          if (c != x3d::kNoNode && tainted[c]) taint = true;
        }
    }
    for (const x3d::FieldDecl& d : n.decls) {
      h = mix(h, d.name.data(), d.name.size());
      std::visit(
          [&](const auto& vec) {
            using T = typename std::decay_t<decltype(vec)>::value_type;
            if constexpr (std::is_same_v<T, std::string>) {
              for (const std::string& str : vec) h = mix(h, str.data(), str.size() + 1);
            } else if constexpr (!std::is_same_v<T, NodeId>) {
              if (!vec.empty()) h = mix(h, vec.data(), vec.size() * sizeof(T));
            }
          },
          d.value.data);
    }
    memo.emplace(id, h);
    tainted[id] = taint;
    return h;
  }
};

void grow(Mesh& m, glm::vec3 p) {
  if (m.positions.empty()) m.lo = m.hi = p;
  m.lo = glm::min(m.lo, p);
  m.hi = glm::max(m.hi, p);
}

void add_vertex(Mesh& m, glm::vec3 p, glm::vec3 n) {
  grow(m, p);
  m.positions.insert(m.positions.end(), {p.x, p.y, p.z});
  m.normals.insert(m.normals.end(), {n.x, n.y, n.z});
}

// A quad strip over (u, v) in [0,1]^2 with position/normal functions: spheres, cones, tubes.
template <class F>
void add_grid(Mesh& m, int nu, int nv, F f) {
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      glm::vec3 p[4], n[4];
      float u0 = float(i) / nu, u1 = float(i + 1) / nu, v0 = float(j) / nv, v1 = float(j + 1) / nv;
      f(u0, v0, p[0], n[0]);
      f(u1, v0, p[1], n[1]);
      f(u1, v1, p[2], n[2]);
      f(u0, v1, p[3], n[3]);
      for (int k : {0, 1, 2, 0, 2, 3}) add_vertex(m, p[k], n[k]);
    }
}

void add_disc(Mesh& m, float radius, float y, bool up, int segments) {
  glm::vec3 n(0, up ? 1 : -1, 0);
  for (int i = 0; i < segments; ++i) {
    float a0 = glm::two_pi<float>() * i / segments, a1 = glm::two_pi<float>() * (i + 1) / segments;
    glm::vec3 p0(radius * std::sin(a0), y, radius * std::cos(a0));
    glm::vec3 p1(radius * std::sin(a1), y, radius * std::cos(a1));
    glm::vec3 c(0, y, 0);
    if (up) {
      add_vertex(m, c, n), add_vertex(m, p0, n), add_vertex(m, p1, n);
    } else {
      add_vertex(m, c, n), add_vertex(m, p1, n), add_vertex(m, p0, n);
    }
  }
}

constexpr int kSegments = 32;

Mesh sphere_mesh(float r) {
  Mesh m;
  add_grid(m, kSegments, kSegments / 2, [r](float u, float v, glm::vec3& p, glm::vec3& n) {
    float theta = u * glm::two_pi<float>(), phi = (1.0f - v) * glm::pi<float>();
    n = glm::vec3(std::sin(phi) * std::sin(theta), std::cos(phi), std::sin(phi) * std::cos(theta));
    p = n * r;
  });
  return m;
}

Mesh box_mesh(glm::vec3 size) {
  Mesh m;
  glm::vec3 h = size * 0.5f;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      glm::vec3 n(0.0f);
      n[axis] = float(sign);
      int a = (axis + 1) % 3, b = (axis + 2) % 3;
      glm::vec3 corners[4];
      float us[4] = {-1, 1, 1, -1}, vs[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        glm::vec3 p(0.0f);
        p[axis] = sign * h[axis];
        p[a] = us[k] * h[a];
        p[b] = vs[k] * h[b] * float(sign);
        corners[k] = p;
      }
      for (int k : {0, 1, 2, 0, 2, 3}) add_vertex(m, corners[k], n);
    }
  return m;
}

Mesh cone_mesh(float bottom_radius, float height, bool side, bool bottom) {
  Mesh m;
  float slope = bottom_radius / height;
  if (side)
    add_grid(m, kSegments, 1, [&](float u, float v, glm::vec3& p, glm::vec3& n) {
      float a = u * glm::two_pi<float>();
      float r = bottom_radius * (1.0f - v);
      p = glm::vec3(r * std::sin(a), -height * 0.5f + v * height, r * std::cos(a));
      n = glm::normalize(glm::vec3(std::sin(a), slope, std::cos(a)));
    });
  if (bottom) add_disc(m, bottom_radius, -height * 0.5f, false, kSegments);
  return m;
}

Mesh cylinder_mesh(float radius, float height, bool side, bool top, bool bottom) {
  Mesh m;
  if (side)
    add_grid(m, kSegments, 1, [&](float u, float v, glm::vec3& p, glm::vec3& n) {
      float a = u * glm::two_pi<float>();
      n = glm::vec3(std::sin(a), 0.0f, std::cos(a));
      p = glm::vec3(radius * n.x, -height * 0.5f + v * height, radius * n.z);
    });
  if (top) add_disc(m, radius, height * 0.5f, true, kSegments);
  if (bottom) add_disc(m, radius, -height * 0.5f, false, kSegments);
  return m;
}

// Per-vertex colours of Color / ColorRGBA, as rgba.
std::vector<glm::vec4> colors_of(const Scene& s, NodeId color) {
  std::vector<glm::vec4> out;
  if (color == x3d::kNoNode) return out;
  const Node& c = s.node(color);
  std::vector<float> v = floats(s, c, "color");
  bool rgba = c.type == "ColorRGBA";
  size_t k = rgba ? 4 : 3;
  for (size_t i = 0; i + k <= v.size(); i += k)
    out.emplace_back(v[i], v[i + 1], v[i + 2], rgba ? v[i + 3] : 1.0f);
  return out;
}

std::vector<glm::vec3> points_of(const Scene& s, NodeId coord) {
  std::vector<glm::vec3> out;
  if (coord == x3d::kNoNode) return out;
  std::vector<float> v = floats(s, s.node(coord), "point");
  for (size_t i = 0; i + 3 <= v.size(); i += 3) out.emplace_back(v[i], v[i + 1], v[i + 2]);
  return out;
}

Mesh indexed_face_set(const Scene& s, const Node& n, std::string& message) {
  Mesh m;
  std::vector<glm::vec3> points = points_of(s, child(n, "coord"));
  std::vector<int32_t> index = ints(s, n, "coordIndex");
  std::vector<glm::vec4> colors = colors_of(s, child(n, "color"));
  std::vector<int32_t> color_index = ints(s, n, "colorIndex");
  bool color_per_vertex = boolean(s, n, "colorPerVertex", true);
  std::vector<glm::vec3> normals = points_of(s, x3d::kNoNode);
  if (NodeId nn = child(n, "normal"); nn != x3d::kNoNode) {
    std::vector<float> v = floats(s, s.node(nn), "vector");
    for (size_t i = 0; i + 3 <= v.size(); i += 3) normals.emplace_back(v[i], v[i + 1], v[i + 2]);
  }
  std::vector<int32_t> normal_index = ints(s, n, "normalIndex");
  bool normal_per_vertex = boolean(s, n, "normalPerVertex", true);
  bool ccw = boolean(s, n, "ccw", true);
  float crease = number(s, n, "creaseAngle", 0.0f);
  m.solid = boolean(s, n, "solid", true);
  std::vector<glm::vec2> tex;
  if (NodeId t = child(n, "texCoord"); t != x3d::kNoNode) {
    std::vector<float> v = floats(s, s.node(t), "point");
    for (size_t i = 0; i + 2 <= v.size(); i += 2) tex.emplace_back(v[i], v[i + 1]);
  }
  std::vector<int32_t> tex_index = ints(s, n, "texCoordIndex");

  // Faces as ranges of corners in `index`.
  struct Face {
    size_t begin, end;
    glm::vec3 normal;
  };
  std::vector<Face> faces;
  size_t start = 0;
  bool bad_index = false;
  for (size_t i = 0; i <= index.size(); ++i) {
    if (i == index.size() || index[i] < 0) {
      if (i - start >= 3) {
        glm::vec3 nrm(0.0f);
        // Newell's method: robust for non-planar and concave polygons.
        for (size_t k = start; k < i; ++k) {
          int32_t a = index[k], b = index[k + 1 < i ? k + 1 : start];
          if (a >= int32_t(points.size()) || b >= int32_t(points.size())) {
            bad_index = true;
            continue;
          }
          glm::vec3 p = points[size_t(a)], q = points[size_t(b)];
          nrm += glm::vec3((p.y - q.y) * (p.z + q.z), (p.z - q.z) * (p.x + q.x),
                           (p.x - q.x) * (p.y + q.y));
        }
        float len = glm::length(nrm);
        nrm = len > 0 ? nrm / len : glm::vec3(0, 0, 1);
        if (!ccw) nrm = -nrm;
        faces.push_back({start, i, nrm});
      }
      start = i + 1;
    }
  }
  if (bad_index) message = "IndexedFaceSet coordIndex past the end of coord: faces skipped";
  // Smooth normals: average of adjacent face normals within creaseAngle.
  std::vector<std::vector<uint32_t>> faces_of;
  if (normals.empty() && crease > 0.0f) {
    faces_of.resize(points.size());
    for (uint32_t f = 0; f < faces.size(); ++f)
      for (size_t k = faces[f].begin; k < faces[f].end; ++k)
        if (index[k] < int32_t(points.size())) faces_of[size_t(index[k])].push_back(f);
  }
  float cos_crease = std::cos(std::min(crease, 3.14159f));
  bool have_colors = !colors.empty();
  for (uint32_t f = 0; f < faces.size(); ++f) {
    const Face& face = faces[f];
    size_t count = face.end - face.begin;
    bool valid = true;
    for (size_t k = face.begin; k < face.end; ++k)
      if (index[k] >= int32_t(points.size())) valid = false;
    if (!valid) continue;
    auto corner = [&](size_t k, glm::vec3& p, glm::vec3& nrm, glm::vec4& col, glm::vec2& uv) {
      int32_t ci = index[k];
      p = points[size_t(ci)];
      nrm = face.normal;
      if (!normals.empty()) {
        size_t ni = normal_per_vertex
                        ? (normal_index.empty() ? size_t(ci) : size_t(normal_index[k]))
                        : (normal_index.empty() ? f : size_t(normal_index[f]));
        if (ni < normals.size()) nrm = glm::normalize(normals[ni]) * (ccw ? 1.0f : -1.0f);
      } else if (!faces_of.empty()) {
        glm::vec3 sum(0.0f);
        for (uint32_t g : faces_of[size_t(ci)])
          if (glm::dot(faces[g].normal, face.normal) >= cos_crease) sum += faces[g].normal;
        if (glm::length(sum) > 0) nrm = glm::normalize(sum);
      }
      col = glm::vec4(1.0f);
      if (have_colors) {
        size_t idx = color_per_vertex ? (color_index.empty() ? size_t(ci) : size_t(color_index[k]))
                                      : (color_index.empty() ? f : size_t(color_index[f]));
        if (idx < colors.size()) col = colors[idx];
      }
      uv = glm::vec2(0.0f);
      if (!tex.empty()) {
        size_t ti = tex_index.empty() ? size_t(ci) : size_t(tex_index[k]);
        if (ti < tex.size()) uv = tex[ti];
      }
    };
    // Triangle fan (convex polygons; X3D's default convex TRUE).
    for (size_t t = 1; t + 1 < count; ++t) {
      size_t ks[3] = {face.begin, face.begin + t, face.begin + t + 1};
      if (!ccw) std::swap(ks[1], ks[2]);
      for (size_t k : ks) {
        glm::vec3 p, nrm;
        glm::vec4 col;
        glm::vec2 uv;
        corner(k, p, nrm, col, uv);
        add_vertex(m, p, nrm);
        if (have_colors) m.colors.insert(m.colors.end(), {col.r, col.g, col.b, col.a});
        if (!tex.empty()) m.texcoords.insert(m.texcoords.end(), {uv.x, uv.y});
      }
    }
  }
  return m;
}

void add_line_vertex(Mesh& m, glm::vec3 p, const glm::vec4* col) {
  grow(m, p);
  m.positions.insert(m.positions.end(), {p.x, p.y, p.z});
  if (col) m.colors.insert(m.colors.end(), {col->r, col->g, col->b, col->a});
}

Mesh indexed_line_set(const Scene& s, const Node& n) {
  Mesh m;
  m.primitive = Mesh::kLines;
  std::vector<glm::vec3> points = points_of(s, child(n, "coord"));
  std::vector<int32_t> index = ints(s, n, "coordIndex");
  std::vector<glm::vec4> colors = colors_of(s, child(n, "color"));
  std::vector<int32_t> color_index = ints(s, n, "colorIndex");
  bool per_vertex = boolean(s, n, "colorPerVertex", true);
  size_t polyline = 0;
  for (size_t i = 0; i + 1 < index.size(); ++i) {
    if (index[i] < 0) {
      ++polyline;
      continue;
    }
    if (index[i + 1] < 0) continue;
    size_t a = size_t(index[i]), b = size_t(index[i + 1]);
    if (a >= points.size() || b >= points.size()) continue;
    for (size_t k : {i, i + 1}) {
      const glm::vec4* col = nullptr;
      if (!colors.empty()) {
        size_t ci = per_vertex ? (color_index.empty() ? size_t(index[k]) : size_t(color_index[k]))
                               : (color_index.empty() ? polyline : size_t(color_index[polyline]));
        col = ci < colors.size() ? &colors[ci] : &colors[0];
      }
      add_line_vertex(m, points[size_t(index[k])], col);
    }
  }
  return m;
}

Mesh line_set(const Scene& s, const Node& n) {
  Mesh m;
  m.primitive = Mesh::kLines;
  std::vector<glm::vec3> points = points_of(s, child(n, "coord"));
  std::vector<glm::vec4> colors = colors_of(s, child(n, "color"));
  size_t first = 0;
  for (int32_t count : ints(s, n, "vertexCount")) {
    for (int32_t k = 0; k + 1 < count; ++k) {
      size_t a = first + size_t(k), b = a + 1;
      if (b >= points.size()) break;
      add_line_vertex(m, points[a], a < colors.size() ? &colors[a] : nullptr);
      add_line_vertex(m, points[b], b < colors.size() ? &colors[b] : nullptr);
    }
    first += size_t(std::max(count, 0));
  }
  if (!colors.empty() && m.colors.size() / 4 != m.vertex_count()) m.colors.clear();
  return m;
}

Mesh point_set(const Scene& s, const Node& n) {
  Mesh m;
  m.primitive = Mesh::kPoints;
  std::vector<glm::vec3> points = points_of(s, child(n, "coord"));
  std::vector<glm::vec4> colors = colors_of(s, child(n, "color"));
  for (size_t i = 0; i < points.size(); ++i)
    add_line_vertex(m, points[i], colors.size() == points.size() ? &colors[i] : nullptr);
  return m;
}

}  // namespace

MaterialDesc material_desc(const Scene& s, NodeId appearance) {
  MaterialDesc d;
  if (appearance == x3d::kNoNode) {
    d.lit = false;
    d.emissive = glm::vec3(1.0f);
    d.diffuse = glm::vec3(0.0f);
    return d;
  }
  NodeId mat = child(s.node(appearance), "material");
  if (mat == x3d::kNoNode) {
    d.lit = false;
    d.emissive = glm::vec3(1.0f);
    d.diffuse = glm::vec3(0.0f);
    return d;
  }
  const Node& m = s.node(mat);
  if (m.type == "UnlitMaterial") {
    d.lit = false;
    d.emissive = vec3(s, m, "emissiveColor", glm::vec3(1.0f));
    d.diffuse = glm::vec3(0.0f);
    d.transparency = number(s, m, "transparency", 0.0f);
    return d;
  }
  d.diffuse = vec3(s, m, "diffuseColor", d.diffuse);
  d.emissive = vec3(s, m, "emissiveColor", d.emissive);
  d.specular = vec3(s, m, "specularColor", d.specular);
  d.ambient_intensity = number(s, m, "ambientIntensity", d.ambient_intensity);
  d.shininess = number(s, m, "shininess", d.shininess);
  d.transparency = number(s, m, "transparency", d.transparency);
  return d;
}

std::vector<UniformValue> shader_uniforms(const Node& node) {
  std::vector<UniformValue> out;
  for (const x3d::FieldDecl& f : node.decls) {
    UniformValue u;
    u.name = f.name;
    u.type = f.value.type;
    x3d::ScalarKind k = x3d::scalar_kind(f.value.type);
    const x3d::Field* set = node.find(f.name);
    // One uniform per declaration, in order: the GL side keeps their locations by position.
    const Value& v = set && x3d::scalar_kind(set->value.type) == k ? set->value : f.value;
    if (k == x3d::ScalarKind::kFloat) {
      u.floats = v.as<float>();
    } else if (k == x3d::ScalarKind::kDouble) {
      for (double x : v.as<double>()) u.floats.push_back(float(x));
    } else if (k == x3d::ScalarKind::kInt32) {
      u.ints = v.as<int32_t>();
    } else if (k == x3d::ScalarKind::kBool) {
      for (uint8_t b : v.as<uint8_t>()) u.ints.push_back(b);
    } else {
      continue;  // textures and strings are not uniforms we set
    }
    out.push_back(std::move(u));
  }
  return out;
}

namespace {

// ShaderPart source: a data: URL or bare text, in the CDATA (which the X3D reader keeps in
// sourceCode, as X_ITE does) or in url; external files are not fetched by the page.
std::string part_source(const Scene& s, const Node& part, std::string& message) {
  for (const char* field : {"sourceCode", "url"})
    for (const std::string& text : strings(s, part, field))
      if (std::optional<std::string> source = x3d::inline_source(text)) return *source;
  message = where(part) + "ShaderPart source not inline (external shader files are not fetched)";
  return {};
}

struct Context {
  glm::mat4 matrix{1.0f};
  int32_t lod = -1, lod_level = 0, billboard = -1;
  int32_t element_class = -1;
  NodeId source = x3d::kNoNode;  // outermost ProtoInstance
  // The nearest dynamic Transform and the static matrices since it (matrix = its world * since).
  int32_t transform = -1;
  glm::mat4 since{1.0f};
  int32_t switch_index = -1, switch_choice = 0;
  int32_t sensors = -1;
};

int32_t class_of_proto(const std::string& name) {
  static const char* names[] = {"Carbon",     "Nitrogen", "Oxygen", "Hydrogen",
                                "Phosphorus", "Sulphur",  "Other",  "Sulfur"};
  for (int i = 0; i < 8; ++i)
    if (name == names[i]) return i == 7 ? int32_t(chem::ElementClass::Sulphur) : i;
  return -1;
}

struct Walker {
  Walker(Scene& s, FlatScene& o) : scene(s), out(o), hasher{s, dynamic, {}, {}} {}
  Scene& scene;
  FlatScene& out;
  std::vector<uint8_t> dynamic;            // per node: events may change it
  std::unordered_set<std::string> routed;  // DEF names ROUTEs send to
  Hasher hasher;
  std::unordered_map<NodeId, std::vector<NodeId>> roots_of_instance;  // a USEd instance is one
  std::unordered_map<uint64_t, int32_t> mesh_of_hash, appearance_of_hash;
  std::unordered_map<NodeId, int32_t> shader_of_node;
  using Key = std::array<int32_t, 9>;
  struct KeyHash {
    size_t operator()(const Key& k) const {
      uint64_t h = 1469598103934665603ull;
      for (int32_t v : k) h = (h ^ uint32_t(v)) * 1099511628211ull;
      return size_t(h);
    }
  };
  std::unordered_map<Key, int32_t, KeyHash> batch_of_key;
  std::unordered_map<std::string, int> warned;
  bool have_bounds = false;
  int depth = 0;

  void warn(const Node& n, const std::string& what) {
    if (warned[what]++ == 0) out.messages.push_back(where(n) + what);
  }

  bool is_dynamic(NodeId id) const { return size_t(id) < dynamic.size() && dynamic[size_t(id)]; }
  // Marks the nodes from `first` on whose DEF a ROUTE names (all of them when `all`).
  void mark(size_t first, bool all) {
    dynamic.resize(scene.nodes.size(), 0);
    for (size_t i = first; i < scene.nodes.size(); ++i)
      if (all || (!scene.nodes[i].def.empty() && routed.count(scene.nodes[i].def))) dynamic[i] = 1;
  }
  // The routed nodes in a subtree (what a rebuilt mesh or appearance depends on).
  void inputs_of(NodeId id, std::vector<NodeId>& acc, int level = 0) {
    if (id == x3d::kNoNode || level > 256) return;
    if (is_dynamic(id) && std::find(acc.begin(), acc.end(), id) == acc.end()) acc.push_back(id);
    for (const x3d::Field& f : scene.node(id).fields)
      if (x3d::scalar_kind(f.value.type) == x3d::ScalarKind::kNode)
        for (NodeId c : f.value.nodes()) inputs_of(c, acc, level + 1);
  }
  bool tainted(NodeId id) {
    hasher(id);
    return id != x3d::kNoNode && hasher.tainted[id];
  }

  // The pointer sensors among a group's children: a new group for the context, if any.
  void sensors_of(const std::vector<NodeId>& kids, Context& c) {
    SensorGroup g;
    for (NodeId k : kids)
      if (is_pointer_sensor(scene.node(k).type)) g.sensors.push_back(k);
    if (g.sensors.empty()) return;
    g.parent = c.sensors;
    g.transform = c.transform;
    g.below = c.since;
    c.sensors = int32_t(out.sensor_groups.size());
    out.sensor_groups.push_back(std::move(g));
  }

  int32_t shader_of(NodeId appearance) {
    if (appearance == x3d::kNoNode) return -1;
    for (NodeId sh : children(scene.node(appearance), "shaders")) {
      if (auto it = shader_of_node.find(sh); it != shader_of_node.end()) return it->second;
      const Node& node = scene.node(sh);
      if (node.type != "ComposedShader") {
        warn(node, node.type + " is not supported (ComposedShader is)");
        continue;
      }
      ShaderDesc d;
      d.line = node.line;
      std::vector<std::string> lang = strings(scene, node, "language");
      d.language = lang.empty() ? "" : lang[0];
      std::string msg;
      for (NodeId p : children(node, "parts")) {
        const Node& part = scene.node(p);
        std::vector<std::string> type = strings(scene, part, "type");
        std::string src = part_source(scene, part, msg);
        if (!type.empty() && type[0] == "FRAGMENT")
          d.fragment = src;
        else
          d.vertex = src;
      }
      if (!msg.empty()) out.messages.push_back(msg);
      d.uniforms = shader_uniforms(node);
      if (d.vertex.empty() || d.fragment.empty()) {
        out.messages.push_back(where(node) + "ComposedShader needs a VERTEX and a FRAGMENT part");
        shader_of_node[sh] = -1;
        continue;
      }
      int32_t idx = int32_t(out.shaders.size());
      out.shaders.push_back(std::move(d));
      shader_of_node[sh] = idx;
      if (is_dynamic(sh)) out.dynamic_shaders.push_back({sh, idx, {sh}});
      return idx;
    }
    return -1;
  }

  int32_t appearance_index(NodeId appearance) {
    uint64_t h = hasher(appearance);
    if (auto it = appearance_of_hash.find(h); it != appearance_of_hash.end()) return it->second;
    AppearanceDesc a;
    a.material = material_desc(scene, appearance);
    a.shader = shader_of(appearance);
    if (appearance != x3d::kNoNode) {
      // Textures are not drawn yet: the shape keeps its Material, and the page says so.
      NodeId texture = child(scene.node(appearance), "texture");
      if (texture != x3d::kNoNode && a.shader < 0)
        warn(scene.node(texture), scene.node(texture).type + " is not drawn (untextured)");
    }
    int32_t idx = int32_t(out.appearances.size());
    out.appearances.push_back(a);
    appearance_of_hash.emplace(h, idx);
    if (tainted(appearance)) {
      DynamicSource d{appearance, idx, {}};
      inputs_of(appearance, d.inputs);
      out.dynamic_appearances.push_back(std::move(d));
    }
    return idx;
  }

  int32_t mesh_index(NodeId geometry) {
    uint64_t h = hasher(geometry);
    if (auto it = mesh_of_hash.find(h); it != mesh_of_hash.end()) return it->second;
    std::string message;
    std::optional<Mesh> m = build_mesh(scene, geometry, message);
    if (!message.empty()) warn(scene.node(geometry), message);
    int32_t idx = -1;
    if (m && m->vertex_count() > 0) {
      idx = int32_t(out.meshes.size());
      out.meshes.push_back(std::move(*m));
      if (tainted(geometry)) {
        DynamicSource d{geometry, idx, {}};
        inputs_of(geometry, d.inputs);
        out.dynamic_meshes.push_back(std::move(d));
      }
    }
    mesh_of_hash.emplace(h, idx);
    return idx;
  }

  // below: the instance's matrix within its context (InstancedShape's per-instance one).
  void add_instance(int32_t mesh, int32_t appearance, const Context& ctx, const glm::mat4& below) {
    Key key{mesh,          appearance,        ctx.lod,          ctx.lod_level,
            ctx.billboard, ctx.element_class, ctx.switch_index, ctx.switch_choice,
            ctx.sensors};
    auto [it, fresh] = batch_of_key.emplace(key, int32_t(out.batches.size()));
    if (fresh) {
      Batch b;
      b.mesh = mesh;
      b.appearance = appearance;
      b.lod = ctx.lod;
      b.lod_level = ctx.lod_level;
      b.billboard = ctx.billboard;
      b.element_class = ctx.element_class;
      b.switch_index = ctx.switch_index;
      b.switch_choice = ctx.switch_choice;
      b.sensors = ctx.sensors;
      out.batches.push_back(std::move(b));
    }
    glm::mat4 m = ctx.matrix * below;
    Batch& batch = out.batches[size_t(it->second)];
    if (ctx.transform >= 0) {
      batch.dynamic = true;
      out.dynamic_instances.push_back(
          {it->second, int32_t(batch.matrices.size()), ctx.transform, ctx.since * below});
    }
    batch.matrices.push_back(m);
    batch.sources.push_back(ctx.source);
    // World bounds from the mesh box corners (billboards: their origin).
    const Mesh& mesh_ref = out.meshes[size_t(mesh)];
    glm::mat4 world = ctx.billboard >= 0 ? out.billboards[size_t(ctx.billboard)].matrix * m : m;
    if (ctx.lod >= 0 && ctx.lod_level != 0) return;
    for (int c = 0; c < 8; ++c) {
      glm::vec3 p((c & 1) ? mesh_ref.hi.x : mesh_ref.lo.x, (c & 2) ? mesh_ref.hi.y : mesh_ref.lo.y,
                  (c & 4) ? mesh_ref.hi.z : mesh_ref.lo.z);
      glm::vec3 w = glm::vec3(world * glm::vec4(p, 1.0f));
      if (!have_bounds) out.lo = out.hi = w, have_bounds = true;
      out.lo = glm::min(out.lo, w);
      out.hi = glm::max(out.hi, w);
    }
  }

  void shape(NodeId id, const Context& ctx) {
    const Node& n = scene.node(id);
    NodeId geometry = child(n, "geometry");
    NodeId appearance = child(n, "appearance");
    ++out.shapes;
    if (geometry == x3d::kNoNode) return;
    int32_t mesh = mesh_index(geometry);
    if (mesh < 0) return;
    int32_t app = appearance_index(appearance);
    Context c = ctx;
    if (c.source == x3d::kNoNode) c.source = id;
    add_instance(mesh, app, c, glm::mat4(1.0f));
  }

  void instanced_shape(NodeId id, const Context& ctx) {
    const Node& n = scene.node(id);
    NodeId geometry = child(n, "geometry");
    NodeId appearance = child(n, "appearance");
    if (geometry == x3d::kNoNode) return;
    int32_t mesh = mesh_index(geometry);
    if (mesh < 0) return;
    int32_t app = appearance_index(appearance);
    std::vector<float> t = floats(scene, n, "translations"), r = floats(scene, n, "rotations"),
                       s = floats(scene, n, "scales");
    size_t count = std::max({t.size() / 3, r.size() / 4, s.size() / 3});
    Context ictx = ctx;
    if (ictx.source == x3d::kNoNode) ictx.source = id;
    out.shapes += count;
    for (size_t i = 0; i < count; ++i) {
      glm::vec3 ti = t.size() >= 3 ? glm::vec3(t[std::min(i, t.size() / 3 - 1) * 3],
                                               t[std::min(i, t.size() / 3 - 1) * 3 + 1],
                                               t[std::min(i, t.size() / 3 - 1) * 3 + 2])
                                   : glm::vec3(0.0f);
      glm::vec4 ri(0, 0, 1, 0);
      if (r.size() >= 4) {
        size_t k = std::min(i, r.size() / 4 - 1) * 4;
        ri = glm::vec4(r[k], r[k + 1], r[k + 2], r[k + 3]);
      }
      glm::vec3 si(1.0f);
      if (s.size() >= 3) {
        size_t k = std::min(i, s.size() / 3 - 1) * 3;
        si = glm::vec3(s[k], s[k + 1], s[k + 2]);
      }
      add_instance(mesh, app, ictx,
                   transform_matrix(ti, ri, si, glm::vec4(0, 0, 1, 0), glm::vec3(0)));
    }
  }

  void walk_children(const std::vector<NodeId>& ids, const Context& ctx) {
    for (NodeId c : ids) walk(c, ctx);
  }

  void walk(NodeId id, const Context& ctx) {
    if (id == x3d::kNoNode || depth > 256) return;
    ++depth;
    walk_node(id, ctx);
    --depth;
  }

  void walk_node(NodeId id, const Context& ctx) {
    // Copies only: instantiate() below may grow scene.nodes and move every Node.
    const std::string type = scene.node(id).type;
    const x3d::NodeKind kind = scene.node(id).kind;
    if (kind == x3d::NodeKind::kProtoInstance) {
      auto known = roots_of_instance.find(id);
      if (known == roots_of_instance.end()) {
        size_t before = scene.nodes.size();
        std::vector<NodeId> made = x3d::instantiate(scene, id);
        // A routed instance's copies all follow its interface; otherwise, those routed to.
        mark(before, is_dynamic(id));
        if (!made.empty())
          out.expanded.push_back({id, NodeId(before), int32_t(scene.nodes.size() - before)});
        known = roots_of_instance.emplace(id, std::move(made)).first;
      }
      const std::vector<NodeId> roots = known->second;
      if (roots.empty()) {
        warn(scene.node(id), "ProtoInstance of unknown prototype " + type + " not drawn");
        return;
      }
      Context c = ctx;
      if (c.source == x3d::kNoNode) c.source = id;
      if (c.element_class < 0) c.element_class = class_of_proto(type);
      walk(roots[0], c);
      return;
    }
    const Node& n = scene.node(id);
    if (type == "Transform") {
      Context c = ctx;
      glm::mat4 local = node_matrix(scene, n);
      if (is_dynamic(id)) {
        DynamicTransform d{id, ctx.transform, ctx.since, ctx.matrix * local};
        c.transform = int32_t(out.transforms.size());
        c.since = glm::mat4(1.0f);
        c.matrix = d.world;
        out.transforms.push_back(d);
      } else {
        c.matrix = ctx.matrix * local;
        c.since = ctx.since * local;
      }
      std::vector<NodeId> kids = children(scene.node(id), "children");
      sensors_of(kids, c);
      walk_children(kids, c);
    } else if (type == "Group" || type == "StaticGroup" || type == "Anchor" ||
               type == "Collision" || type == "CADAssembly" || type == "CADLayer" ||
               type == "CADPart" || type == "CADFace" || type == "LayerSet" || type == "Layer") {
      std::vector<NodeId> kids = children(n, "children");
      if (type == "CADFace") kids = children(n, "shape");
      if (type == "LayerSet") kids = children(n, "layers");
      Context c = ctx;
      sensors_of(kids, c);
      walk_children(kids, c);
    } else if (type == "Switch") {
      std::vector<NodeId> kids = children(n, "children");
      if (kids.empty()) kids = children(n, "choice");
      int which = int(number(scene, n, "whichChoice", -1));
      if (is_dynamic(id)) {
        int32_t idx = int32_t(out.switches.size());
        out.switches.push_back({id, which, ctx.switch_index, ctx.switch_choice});
        for (size_t i = 0; i < kids.size(); ++i) {
          Context c = ctx;
          c.switch_index = idx;
          c.switch_choice = int32_t(i);
          walk(kids[i], c);
        }
      } else if (which >= 0 && size_t(which) < kids.size()) {
        walk(kids[size_t(which)], ctx);
      }
    } else if (type == "LOD") {
      std::vector<NodeId> kids = children(n, "children");
      if (kids.empty()) kids = children(n, "level");
      LodDesc d;
      d.matrix = ctx.matrix;
      d.center = vec3(scene, n, "center", glm::vec3(0));
      d.range = floats(scene, n, "range");
      d.parent = ctx.lod;
      d.parent_level = ctx.lod_level;
      d.billboard = ctx.billboard;
      d.children = int32_t(kids.size());
      int32_t idx = int32_t(out.lods.size());
      out.lods.push_back(std::move(d));
      for (size_t i = 0; i < kids.size(); ++i) {
        Context c = ctx;
        c.lod = idx;
        c.lod_level = int32_t(i);
        walk(kids[i], c);
      }
    } else if (type == "Billboard") {
      if (ctx.billboard >= 0) {
        warn(n, "nested Billboard drawn as a Group");
        walk_children(children(n, "children"), ctx);
        return;
      }
      BillboardDesc d;
      d.matrix = ctx.matrix;
      d.axis = vec3(scene, n, "axisOfRotation", glm::vec3(0, 1, 0));
      int32_t idx = int32_t(out.billboards.size());
      out.billboards.push_back(d);
      Context c = ctx;
      c.billboard = idx;
      c.matrix = glm::mat4(1.0f);
      c.transform = -1;
      c.since = glm::mat4(1.0f);
      std::vector<NodeId> kids = children(n, "children");
      sensors_of(kids, c);
      walk_children(kids, c);
    } else if (type == "Shape") {
      shape(id, ctx);
    } else if (type == "InstancedShape") {
      instanced_shape(id, ctx);
    } else if (type == "DirectionalLight" || type == "PointLight" || type == "SpotLight") {
      if (!boolean(scene, n, "on", true)) return;
      LightDesc l;
      l.kind = type == "DirectionalLight" ? LightDesc::kDirectional
               : type == "PointLight"     ? LightDesc::kPoint
                                          : LightDesc::kSpot;
      l.color = vec3(scene, n, "color", glm::vec3(1));
      l.intensity = number(scene, n, "intensity", 1.0f);
      l.ambient_intensity = number(scene, n, "ambientIntensity", 0.0f);
      glm::mat4 world = ctx.billboard >= 0
                            ? out.billboards[size_t(ctx.billboard)].matrix * ctx.matrix
                            : ctx.matrix;
      l.position = glm::vec3(world * glm::vec4(vec3(scene, n, "location", glm::vec3(0)), 1.0f));
      l.direction =
          glm::normalize(glm::mat3(world) * vec3(scene, n, "direction", glm::vec3(0, 0, -1)));
      l.attenuation = vec3(scene, n, "attenuation", glm::vec3(1, 0, 0));
      l.radius = number(scene, n, "radius", 100.0f);
      if (out.lights.size() < 8)
        out.lights.push_back(l);
      else
        warn(n, "more than 8 lights: the rest are off");
    } else if (type == "Viewpoint" || type == "OrthoViewpoint") {
      if (out.viewpoint) return;
      ViewpointDesc v;
      glm::vec3 pos = vec3(scene, n, "position", glm::vec3(0, 0, 10));
      v.position = glm::vec3(ctx.matrix * glm::vec4(pos, 1.0f));
      v.orientation = vec4(scene, n, "orientation", glm::vec4(0, 0, 1, 0));
      v.center_of_rotation =
          glm::vec3(ctx.matrix * glm::vec4(vec3(scene, n, "centerOfRotation", glm::vec3(0)), 1.0f));
      v.field_of_view = number(scene, n, "fieldOfView", 0.785398f);
      std::vector<std::string> d = strings(scene, n, "description");
      if (!d.empty()) v.description = d[0];
      out.viewpoint = v;
    } else if (type == "NavigationInfo") {
      out.headlight = boolean(scene, n, "headlight", true);
    } else if (type == "Background" || type == "TextureBackground") {
      if (out.background) return;
      std::vector<float> sky = floats(scene, n, "skyColor");
      if (sky.size() >= 3) out.background = glm::vec3(sky[0], sky[1], sky[2]);
    } else if (type == "ProximitySensor") {
      out.proximity_sensors.push_back({id, ctx.transform, ctx.since});
    } else if (type == "KeySensor") {
      out.key_sensors.push_back(id);
    } else if (type == "VisibilitySensor") {
      out.visibility_sensors.push_back({id, ctx.transform, ctx.since});
    } else if (type == "Inline") {
      warn(n, "Inline is not loaded by the page");
    } else if (kind == x3d::NodeKind::kUnknown) {
      warn(n, "unknown node " + type + " not drawn");
    }
    // Everything else (WorldInfo, sensors, interpolators, Script, ROUTE targets, metadata)
    // has nothing to draw.
  }
};

}  // namespace

glm::mat4 node_matrix(const Scene& scene, const Node& n) {
  return transform_matrix(vec3(scene, n, "translation", glm::vec3(0)),
                          vec4(scene, n, "rotation", glm::vec4(0, 0, 1, 0)),
                          vec3(scene, n, "scale", glm::vec3(1)),
                          vec4(scene, n, "scaleOrientation", glm::vec4(0, 0, 1, 0)),
                          vec3(scene, n, "center", glm::vec3(0)));
}

bool switch_visible(const FlatScene& flat, const Batch& batch) {
  int32_t s = batch.switch_index, choice = batch.switch_choice;
  while (s >= 0) {
    const SwitchDesc& d = flat.switches[size_t(s)];
    if (d.which != choice) return false;
    choice = d.parent_choice;
    s = d.parent;
  }
  return true;
}

void choose_lod_levels(const FlatScene& f, glm::vec3 eye, std::vector<int>& levels,
                       std::vector<uint8_t>& visible) {
  levels.assign(f.lods.size(), 0);
  visible.assign(f.lods.size(), 1);
  for (size_t i = 0; i < f.lods.size(); ++i) {
    const LodDesc& l = f.lods[i];
    glm::vec3 c = glm::vec3(l.matrix * glm::vec4(l.center, 1.0f));
    levels[i] = lod_level(glm::length(eye - c), l.range, std::max(l.children, 1));
    visible[i] =
        l.parent < 0 || (visible[size_t(l.parent)] && levels[size_t(l.parent)] == l.parent_level);
  }
}

bool is_pointer_sensor(std::string_view type) {
  return type == "TouchSensor" || type == "PlaneSensor" || type == "SphereSensor" ||
         type == "CylinderSensor";
}

glm::mat4 transform_matrix(glm::vec3 translation, glm::vec4 rotation, glm::vec3 scale,
                           glm::vec4 scale_orientation, glm::vec3 center) {
  auto rot = [](glm::vec4 r) {
    glm::vec3 axis(r.x, r.y, r.z);
    float len = glm::length(axis);
    if (len <= 0.0f || r.w == 0.0f) return glm::mat4(1.0f);
    return glm::rotate(glm::mat4(1.0f), r.w, axis / len);
  };
  glm::mat4 I(1.0f);
  glm::mat4 sr = rot(scale_orientation);
  return glm::translate(I, translation) * glm::translate(I, center) * rot(rotation) * sr *
         glm::scale(I, scale) * glm::transpose(sr) * glm::translate(I, -center);
}

int lod_level(float distance, const std::vector<float>& range, int children) {
  if (children <= 0) return -1;
  int level = int(range.size());
  for (size_t i = 0; i < range.size(); ++i)
    if (distance < range[i]) {
      level = int(i);
      break;
    }
  if (range.empty()) level = 0;
  return std::min(level, children - 1);
}

glm::mat4 billboard_rotation(glm::vec3 to_viewer, glm::vec3 axis, glm::vec3 view_up) {
  if (glm::length(to_viewer) <= 0.0f) return glm::mat4(1.0f);
  glm::vec3 z = glm::normalize(to_viewer);
  if (glm::length(axis) <= 0.0f) {
    glm::vec3 x = glm::cross(view_up, z);
    if (glm::length(x) <= 1e-6f) return glm::mat4(1.0f);
    x = glm::normalize(x);
    glm::vec3 y = glm::cross(z, x);
    return glm::mat4(glm::vec4(x, 0), glm::vec4(y, 0), glm::vec4(z, 0), glm::vec4(0, 0, 0, 1));
  }
  glm::vec3 a = glm::normalize(axis);
  glm::vec3 p = z - a * glm::dot(z, a);  // viewer direction in the plane normal to the axis
  if (glm::length(p) <= 1e-6f) return glm::mat4(1.0f);
  p = glm::normalize(p);
  glm::vec3 x = glm::normalize(glm::cross(a, p));
  return glm::mat4(glm::vec4(x, 0), glm::vec4(a, 0), glm::vec4(p, 0), glm::vec4(0, 0, 0, 1));
}

namespace {

TextMetrics text_metrics = nullptr;

// The next code point of UTF-8 text (a bad byte is taken as Latin-1, as files of the 1990s
// are written).
uint32_t next_code_point(const std::string& str, size_t& i) {
  auto byte = [&](size_t k) { return uint32_t(uint8_t(str[k])); };
  uint32_t c = byte(i);
  int more = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0;
  if (more == 0) {
    ++i;
    return c;
  }
  uint32_t cp = c & (0x3Fu >> more);
  for (int k = 1; k <= more; ++k) {
    if (i + size_t(k) >= str.size() || (byte(i + size_t(k)) & 0xC0) != 0x80) {
      ++i;
      return c;
    }
    cp = (cp << 6) | (byte(i + size_t(k)) & 0x3F);
  }
  i += size_t(more) + 1;
  return cp;
}

}  // namespace

void set_text_metrics(TextMetrics metrics) {
  text_metrics = metrics;
}

float glyph_advance(int font, uint32_t codepoint) {
  float a = text_metrics ? text_metrics(font, codepoint) : 0.6f;
  return std::clamp(a, 0.0f, kGlyphCellEm);
}

Mesh text_mesh(const Scene& s, const Node& text) {
  Mesh m;
  m.solid = boolean(s, text, "solid", false);
  int family = 0, style = 0;
  float size = 1.0f, spacing = 1.0f;
  std::string major = "BEGIN", minor = "FIRST";
  if (NodeId fs = child(text, "fontStyle"); fs != x3d::kNoNode) {
    const Node& f = s.node(fs);
    // The first family we know wins; a named font we do not have falls to the next, then SERIF.
    for (const std::string& name : strings(s, f, "family")) {
      if (name == "SERIF" || name == "SANS" || name == "TYPEWRITER") {
        family = name == "SERIF" ? 0 : name == "SANS" ? 1 : 2;
        break;
      }
    }
    std::vector<std::string> st = strings(s, f, "style");
    if (!st.empty())
      style = st[0] == "BOLD" ? 1 : st[0] == "ITALIC" ? 2 : st[0] == "BOLDITALIC" ? 3 : 0;
    size = number(s, f, "size", 1.0f);
    spacing = number(s, f, "spacing", 1.0f);
    std::vector<std::string> j = strings(s, f, "justify");
    if (!j.empty() && !j[0].empty()) major = j[0];
    if (j.size() > 1 && !j[1].empty()) minor = j[1];
  }
  int font = text_font_index(family, style);
  m.text_font = int8_t(font);
  std::vector<std::string> lines = strings(s, text, "string");
  std::vector<float> lengths = floats(s, text, "length");
  float max_extent = number(s, text, "maxExtent", 0.0f);
  // Each line's code points and natural width (ems times size).
  std::vector<std::vector<uint32_t>> cps(lines.size());
  std::vector<float> widths(lines.size(), 0.0f);
  float widest = 0.0f;
  for (size_t l = 0; l < lines.size(); ++l) {
    for (size_t i = 0; i < lines[l].size();) {
      uint32_t c = next_code_point(lines[l], i);
      if (c < uint32_t(kGlyphFirst) || c > uint32_t(kGlyphLast)) c = '?';
      cps[l].push_back(c);
      widths[l] += glyph_advance(font, c) * size;
    }
  }
  // length[i] > 0 stretches or squeezes line i to that length; maxExtent squeezes every line
  // by the same factor when the longest is past it (X3D 15.4.1).
  std::vector<float> scale(lines.size(), 1.0f);
  for (size_t l = 0; l < lines.size(); ++l) {
    if (l < lengths.size() && lengths[l] > 0.0f && widths[l] > 0.0f)
      scale[l] = lengths[l] / widths[l];
    widest = std::max(widest, widths[l] * scale[l]);
  }
  if (max_extent > 0.0f && widest > max_extent)
    for (float& k : scale) k *= max_extent / widest;
  float step = size * spacing;
  float n = float(lines.size());
  // Minor justification: where the first line's baseline is.
  float first = 0.0f;
  if (minor == "BEGIN")
    first = -kGlyphAscentEm * size;
  else if (minor == "MIDDLE")
    first = (-kGlyphAscentEm * size + (n - 1.0f) * step + kGlyphDescentEm * size) * 0.5f;
  else if (minor == "END")
    first = (n - 1.0f) * step + kGlyphDescentEm * size;
  const float atlas_w = float(kGlyphColumns * kGlyphCellPixels);
  const float atlas_h = float(kGlyphRows * kGlyphCellPixels);
  glm::vec3 normal(0.0f, 0.0f, 1.0f);
  for (size_t l = 0; l < lines.size(); ++l) {
    float width = widths[l] * scale[l];
    float x = major == "MIDDLE" ? -width * 0.5f : major == "END" ? -width : 0.0f;
    float baseline = first - float(l) * step;
    float y0 = baseline - kGlyphBaselineEm * size, y1 = y0 + kGlyphCellEm * size;
    for (uint32_t c : cps[l]) {
      float advance = glyph_advance(font, c);
      float x1 = x + advance * size * scale[l];
      if (c != ' ' && advance > 0.0f) {
        int cell = int(c) - kGlyphFirst;
        float u0 = float((cell % kGlyphColumns) * kGlyphCellPixels) / atlas_w;
        float u1 = u0 + advance * kGlyphEmPixels / atlas_w;
        float v_top = float((cell / kGlyphColumns) * kGlyphCellPixels) / atlas_h;
        float v_bottom = v_top + float(kGlyphCellPixels) / atlas_h;
        glm::vec3 p[4] = {{x, y0, 0.0f}, {x1, y0, 0.0f}, {x1, y1, 0.0f}, {x, y1, 0.0f}};
        glm::vec2 uv[4] = {{u0, v_bottom}, {u1, v_bottom}, {u1, v_top}, {u0, v_top}};
        for (int k : {0, 1, 2, 0, 2, 3}) {
          add_vertex(m, p[k], normal);
          m.texcoords.insert(m.texcoords.end(), {uv[k].x, uv[k].y});
        }
      }
      x = x1;
    }
  }
  return m;
}

std::optional<Mesh> build_mesh(const Scene& s, NodeId geometry, std::string& message) {
  const Node& n = s.node(geometry);
  const std::string& t = n.type;
  if (t == "Sphere") {
    float radius = number(s, n, "radius", 1.0f);
    Mesh m = sphere_mesh(radius);
    m.sphere_radius = radius;
    return m;
  }
  if (t == "Box") return box_mesh(vec3(s, n, "size", glm::vec3(2)));
  if (t == "Cone")
    return cone_mesh(number(s, n, "bottomRadius", 1.0f), number(s, n, "height", 2.0f),
                     boolean(s, n, "side", true), boolean(s, n, "bottom", true));
  if (t == "Cylinder")
    return cylinder_mesh(number(s, n, "radius", 1.0f), number(s, n, "height", 2.0f),
                         boolean(s, n, "side", true), boolean(s, n, "top", true),
                         boolean(s, n, "bottom", true));
  if (t == "IndexedFaceSet") return indexed_face_set(s, n, message);
  if (t == "IndexedLineSet") return indexed_line_set(s, n);
  if (t == "LineSet") return line_set(s, n);
  if (t == "PointSet") return point_set(s, n);
  if (t == "Text") return text_mesh(s, n);
  message = t + " is not drawn";
  return std::nullopt;
}

FlatScene flatten_scene(Scene& scene) {
  FlatScene out;
  Walker w(scene, out);
  for (const x3d::Route& r : scene.routes) w.routed.insert(r.to_node);
  w.mark(0, false);
  // Copy: walking may append nodes (prototype expansion), never statements.
  std::vector<x3d::Statement> root = scene.root;
  for (const x3d::Statement& st : root)
    if (st.kind == x3d::Statement::kNode) w.walk(st.index, Context{});
  return out;
}

}  // namespace sx3d::render

namespace sx3d::render {

std::string instance_vertex_shader(std::string_view source) {
  bool es3 = source.find("#version 300") != std::string_view::npos;
  std::string out;
  std::string header;
  header += es3 ? "in mat4 sx3d_InstanceMatrix;\n" : "attribute mat4 sx3d_InstanceMatrix;\n";
  header += "uniform mat4 sx3d_ViewMatrix;\n";
  header += "#define x3d_ModelViewMatrix (sx3d_ViewMatrix * sx3d_InstanceMatrix)\n";
  header += "#define x3d_ModelMatrix (sx3d_InstanceMatrix)\n";
  if (es3)
    header += "#define x3d_NormalMatrix (transpose(inverse(mat3(x3d_ModelViewMatrix))))\n";
  else  // GLSL ES 1.00 has no inverse(): the upper 3x3 is right for rigid and uniform scale
    header += "#define x3d_NormalMatrix (mat3(x3d_ModelViewMatrix))\n";
  header += "#define x3d_InstanceMatrix mat4(1.0)\n#define x3d_InstanceNormalMatrix mat3(1.0)\n";
  auto declares = [](std::string_view line, std::string_view name) {
    size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos) return false;
    std::string_view t = line.substr(first);
    return (t.substr(0, 3) == "in " || t.substr(0, 10) == "attribute ") &&
           t.find(name) != std::string_view::npos;
  };
  size_t pos = 0;
  bool inserted = false;
  while (pos < source.size()) {
    size_t end = source.find('\n', pos);
    if (end == std::string_view::npos) end = source.size();
    std::string_view line = source.substr(pos, end - pos);
    bool drop = line.find("uniform") != std::string_view::npos &&
                (line.find("x3d_ModelViewMatrix") != std::string_view::npos ||
                 line.find("x3d_NormalMatrix") != std::string_view::npos ||
                 line.find("x3d_ModelMatrix") != std::string_view::npos);
    drop =
        drop || declares(line, "x3d_InstanceMatrix") || declares(line, "x3d_InstanceNormalMatrix");
    if (!drop) {
      out.append(line);
      out += '\n';
    }
    if (!inserted && line.find("#version") != std::string_view::npos) {
      out += header;
      inserted = true;
    }
    pos = end + 1;
  }
  if (!inserted) out = header + out;
  return out;
}

}  // namespace sx3d::render

namespace sx3d::render {

ScenePick pick_scene(const FlatScene& flat, glm::vec3 origin, glm::vec3 direction) {
  ScenePick best;
  float best_t = INFINITY;
  for (size_t bi = 0; bi < flat.batches.size(); ++bi) {
    const Batch& b = flat.batches[bi];
    const Mesh& m = flat.meshes[size_t(b.mesh)];
    if (m.primitive != Mesh::kTriangles || b.lod >= 0 || b.billboard >= 0) continue;
    if (!switch_visible(flat, b)) continue;
    glm::vec3 c = (m.lo + m.hi) * 0.5f;
    float r = glm::length(m.hi - m.lo) * 0.5f;
    for (size_t i = 0; i < b.matrices.size(); ++i) {
      const glm::mat4& M = b.matrices[i];
      glm::vec3 wc = glm::vec3(M * glm::vec4(c, 1.0f));
      float scale = std::max({glm::length(glm::vec3(M[0])), glm::length(glm::vec3(M[1])),
                              glm::length(glm::vec3(M[2]))});
      float wr = r * scale;
      glm::vec3 oc = wc - origin;
      float tb = glm::dot(oc, direction);
      float disc = tb * tb - (glm::dot(oc, oc) - wr * wr);
      if (disc < 0.0f) continue;
      float t = tb - std::sqrt(disc);
      if (t < 0.0f || t >= best_t) continue;
      best_t = t;
      best.batch = int32_t(bi);
      best.instance = int32_t(i);
      best.center = wc;
      best.source = i < b.sources.size() ? b.sources[i] : x3d::kNoNode;
      best.element_class = b.element_class;
    }
  }
  return best;
}

}  // namespace sx3d::render

// A triangle mesh that a representation other than atoms and bonds draws (the cartoon, the
// molecular surface): positions in the molecule's frame, a normal, a texture coordinate, and
// the atom each vertex stands for. Vertices carry no colour: the renderer takes the atom's
// (its element class, its colour scheme, its look, its marked and hidden bits) from the same
// per-atom record the impostors read, so a selection, a colour scheme or a shader style
// applies to a cartoon or a surface exactly as it does to the atoms, and picking a vertex is
// picking its atom (a cartoon's residue is its CA's or P's).
//
// 24 bytes a vertex, laid out as the GPU reads it (one interleaved vertex buffer, one index
// buffer of uint32): a cartoon of a million atoms at coarse detail is about 125k residues x
// ~40 vertices = 5M vertices = 120 MB at 24 bytes, where a plain float layout (3+3+2 floats
// and the atom) would take 180 MB.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace sx3d::render {

struct MeshVertex {
  float x, y, z;
  uint32_t normal;  // octahedral encoding, two snorm16 (pack_normal / unpack_normal)
  uint32_t atom;    // index into Molecule::atoms
  uint16_t u, v;    // texture coordinate, unorm16 (0..65535 is 0..1)
};
static_assert(sizeof(MeshVertex) == 24);

struct TriangleMesh {
  std::vector<MeshVertex> vertices;
  std::vector<uint32_t> indices;  // three per triangle, counter-clockwise seen from outside
  // What the builder could not draw and why, one line each ("chain B: residues 5-9: no CA"),
  // for the page's status and the CLI; empty when it drew everything.
  std::vector<std::string> skipped;
};

// Octahedral normal encoding (Meyer et al., "On floating-point normal vectors", 2010): a unit
// vector in two snorm16, error under 0.01 degree. The GLSL decoder is in the mesh shader.
inline uint32_t pack_normal(glm::vec3 n) {
  float l1 = std::abs(n.x) + std::abs(n.y) + std::abs(n.z);
  if (!(l1 > 0.0f)) return 0;
  n /= l1;
  glm::vec2 e(n.x, n.y);
  if (n.z < 0.0f) {
    e = glm::vec2((1.0f - std::abs(n.y)) * (n.x >= 0.0f ? 1.0f : -1.0f),
                  (1.0f - std::abs(n.x)) * (n.y >= 0.0f ? 1.0f : -1.0f));
  }
  // Half away from zero by truncation: two lroundf calls here were an eighth of the cartoon's
  // build (tests/bench/cartoon.cpp).
  auto snorm = [](float f) {
    f = std::clamp(f, -1.0f, 1.0f) * 32767.0f;
    return uint32_t(uint16_t(int16_t(int32_t(f + (f >= 0.0f ? 0.5f : -0.5f)))));
  };
  return snorm(e.x) | snorm(e.y) << 16;
}

inline glm::vec3 unpack_normal(uint32_t packed) {
  glm::vec2 e(float(int16_t(packed & 0xffffu)) / 32767.0f, float(int16_t(packed >> 16)) / 32767.0f);
  glm::vec3 n(e.x, e.y, 1.0f - std::abs(e.x) - std::abs(e.y));
  if (n.z < 0.0f) {
    n.x = (1.0f - std::abs(e.y)) * (e.x >= 0.0f ? 1.0f : -1.0f);
    n.y = (1.0f - std::abs(e.x)) * (e.y >= 0.0f ? 1.0f : -1.0f);
  }
  float len = glm::length(n);
  return len > 0.0f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
}

inline uint16_t pack_unorm16(float f) {
  return uint16_t(std::lround(std::clamp(f, 0.0f, 1.0f) * 65535.0f));
}

inline MeshVertex mesh_vertex(glm::vec3 p, glm::vec3 n, uint32_t atom, float u = 0.0f,
                              float v = 0.0f) {
  return MeshVertex{p.x, p.y, p.z, pack_normal(n), atom, pack_unorm16(u), pack_unorm16(v)};
}

}  // namespace sx3d::render

// Occlusion culling of atoms on the CPU, once per frame: which atoms can show a pixel at all.
//
// Why: an impostor writes its own depth (gl_FragDepth), so the GPU runs the whole fragment
// stage for every covered pixel, hidden or not, and SwiftShader (WebGL without a GPU) also
// pays per triangle. In spacefill most atoms of a protein lie behind the first two layers:
// a million-atom assembly drew a million triangles for a picture made by a few percent of
// them. Atoms hidden by nearer atoms or outside the viewport are left out of the draw.
//
// The test is conservative, never approximate: an atom is left out only when every pixel its
// sphere could cover is already covered by a nearer opaque atom that is itself drawn.
// Occluders write, per cell of a coarse depth buffer, the depth of the disc through their
// centre facing the eye (every ray through that disc meets the sphere nearer than the
// disc), for cells wholly inside the disc's projection. An atom is hidden when the nearest
// point of its sphere lies behind the buffer in every cell its projected bounding box
// touches. The cell that hides an atom holds the value of the atom that wrote it last, and
// that atom cannot be hidden itself (its own value is not nearer than its own front), so what
// hides is always drawn.
#pragma once

#include <cstdint>
#include <vector>

#include "render/camera.h"
#include "render/molecule_geometry.h"

namespace sx3d::render {

struct OcclusionCuller {
  // At most this many depth cells: a large canvas gets cells of several pixels, so a frame's
  // buffer stays a few MiB and its clearing cheap.
  static constexpr int kMaxCells = 1 << 20;

  // Indices of the atoms that may show, in their order; the first `visible_count` are valid.
  std::vector<uint32_t> visible;
  uint32_t visible_count = 0;

  // occluder_classes: bit c set when element class c is opaque (transparent atoms hide
  // nothing). always_drawn: an atom index drawn regardless (the highlight, drawn larger), or -1.
  // Returns visible_count. Allocates only when the molecule or the canvas grows.
  uint32_t cull(const std::vector<AtomRecord>& atoms, const Camera& camera,
                const StyleParams& style, uint32_t occluder_classes, int32_t always_drawn);

  // Bonds (cylinders of `radius` between their atoms) that may show, tested after cull() for
  // the same frame against its atoms (bonds, thin, hide nothing). Returns visible_bond_count.
  std::vector<uint32_t> visible_bonds;
  uint32_t visible_bond_count = 0;
  uint32_t cull_bonds(const std::vector<BondRecord>& bonds, const std::vector<AtomRecord>& atoms,
                      float radius);

  size_t memory_bytes() const;

 private:
  // Level 0: the nearest occluder depth per cell, row by row; level k + 1: the farthest of
  // each 2 x 2 cells of level k, so one read answers for a whole block.
  struct Level {
    int columns = 0, rows = 0;
    std::vector<float> depth;
  };
  // The frame's mapping from eye space to cells: cell x = ax * (x / depth) + bx, likewise y;
  // depth = -z (positive in front).
  struct Frame {
    glm::mat4 view{1.0f};
    float ax = 0, bx = 0, ay = 0, by = 0, radius_scale = 0, near = 0;
    float inset = 0;  // from a cell's edge to its outermost pixel centres, in cells
    int columns = 1, rows = 1;
    glm::vec3 eye(const AtomRecord& a) const {
      return glm::vec3(view * glm::vec4(a.x, a.y, a.z, 1.0f));
    }
  };
  void build_max_levels(int columns, int rows);
  bool hidden(int i0, int i1, int j0, int j1, float front) const;
  // True when nothing inside the eye-space box [x0, x1] x [y0, y1] x [d0, d1] (depths, d0
  // past the near plane) can show: no pixel centre under its projection, or all behind atoms.
  bool box_hidden(float x0, float x1, float y0, float y1, float d0, float d1) const;

  Frame frame_;
  std::vector<Level> levels_;
};

}  // namespace sx3d::render

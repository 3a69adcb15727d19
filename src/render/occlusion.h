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

// Culling pays when atoms are drawn near their van der Waals size. Ball-and-stick atoms (a
// quarter of it) hide nothing: measured on 1CRN, 4HHB, 1AON and a 1M-atom tiling, over
// 99.8% of them stay, for 45 ms a frame at a million.
inline bool occlusion_pays(const StyleParams& style) {
  return !style.lines && style.atom_scale >= 0.5f;
}

struct OcclusionCuller {
  // At most this many depth cells: a large canvas gets cells of several pixels, so a frame's
  // buffer stays a few MiB and its clearing cheap.
  static constexpr int kMaxCells = 1 << 20;

  // Indices of the atoms that may show, in their order; the first `visible_count` are valid.
  std::vector<uint32_t> visible;
  uint32_t visible_count = 0;

  // occluder_classes: bit c set when element class c is opaque (transparent atoms hide
  // nothing). always_drawn: an atom index drawn regardless (the highlight, drawn larger), or -1.
  // Returns visible_count. Allocates only when the molecule or the canvas grows. The previous
  // call's list serves as the occluders (see cull()), so one culler serves one view.
  uint32_t cull(const std::vector<AtomRecord>& atoms, const Camera& camera,
                const StyleParams& style, uint32_t occluder_classes, int32_t always_drawn);

  size_t memory_bytes() const;

 private:
  // Level 0: the nearest occluder depth per cell, row by row; level k + 1: the farthest of
  // each 2 x 2 cells of level k, so one read answers for a whole block.
  struct Level {
    int columns = 0, rows = 0;
    std::vector<float> depth;
  };
  void build_max_levels(int columns, int rows);
  bool hidden(int i0, int i1, int j0, int j1, float front) const;

  std::vector<Level> levels_;
  size_t previous_atom_count_ = 0;  // of the frame that made `visible`
};

}  // namespace sx3d::render

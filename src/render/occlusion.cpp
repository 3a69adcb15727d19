#include "render/occlusion.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/in_ranges.h"

namespace sx3d::render {
namespace {

// Lowest and highest of x / depth over the eye-space box [x0, x1] x [d0, d1] (0 < d0 <= d1): a
// box holds the primitive, so its projection holds the primitive's.
// near = 1 / d0, far = 1 / d1.
void projected_range(float x0, float x1, float near, float far, float& lo, float& hi) {
  lo = std::min(x0 * near, x0 * far);
  hi = std::max(x1 * near, x1 * far);
}

// A cell coordinate clamped to [0, n - 1] before it becomes an int (callers check first that
// the range meets the canvas): an atom just past the near plane projects far outside the
// canvas, and a float beyond int's range has no int value.
int to_cell(float c, int n) {
  return int(std::clamp(c, 0.0f, float(n - 1)));
}

}  // namespace

uint32_t OcclusionCuller::cull(const std::vector<AtomRecord>& atoms, const Camera& camera,
                               const StyleParams& style, uint32_t occluder_classes,
                               int32_t always_drawn) {
  int cell = 1;
  while (int64_t((camera.width + cell - 1) / cell) * ((camera.height + cell - 1) / cell) >
         kMaxCells)
    ++cell;
  Frame& f = frame_;
  f.view = camera.view();
  glm::mat4 projection = camera.projection();
  f.columns = std::max((camera.width + cell - 1) / cell, 1);
  f.rows = std::max((camera.height + cell - 1) / cell, 1);
  f.ax = projection[0][0] * 0.5f * float(camera.width) / float(cell);
  f.bx = 0.5f * float(camera.width) / float(cell);
  f.ay = projection[1][1] * 0.5f * float(camera.height) / float(cell);
  f.by = 0.5f * float(camera.height) / float(cell);
  f.radius_scale = std::min(f.ax, f.ay);  // the disc's projection holds this circle
  f.near = camera.near_plane();
  f.inset = 0.5f / float(cell);

  if (levels_.empty()) levels_.emplace_back();
  levels_[0].columns = f.columns;
  levels_[0].rows = f.rows;
  if (visible.size() < atoms.size()) visible.resize(atoms.size());

  auto occlude = [&](const AtomRecord& a) {
    if (!(occluder_classes >> a.element_class() & 1u) || a.no_impostor()) return;
    float r = atom_radius(style, a.vdw_radius());
    glm::vec3 e = f.eye(a);
    float d = -e.z;
    if (r <= 0.0f || d - r <= f.near) return;
    // A hair inside the disc: at its rim a ray grazes the sphere, and the GPU's float test may
    // miss it there.
    float X = f.ax * e.x / d + f.bx, Y = f.ay * e.y / d + f.by,
          R = f.radius_scale * r / d * 0.999f - 0.002f;
    if (R <= 0.0f) return;
    // Cells whose every pixel centre lies inside the projected centre disc get its depth.
    float top = std::ceil(Y - R - f.inset), bottom = std::floor(Y + R - 1.0f + f.inset);
    if (bottom < 0.0f || top > float(f.rows - 1)) return;  // off the canvas
    int j0 = to_cell(top, f.rows), j1 = to_cell(bottom, f.rows);
    for (int j = j0; j <= j1; ++j) {
      // The disc's narrowest width over the row's centres is at the one farther from its centre.
      float off = std::max(std::abs(float(j) + f.inset - Y), std::abs(float(j + 1) - f.inset - Y));
      if (off >= R) continue;
      float w = std::sqrt(R * R - off * off);
      float left = std::ceil(X - w - f.inset), right = std::floor(X + w - 1.0f + f.inset);
      if (right < 0.0f || left > float(f.columns - 1)) continue;
      int i0 = to_cell(left, f.columns), i1 = to_cell(right, f.columns);
      float* row = levels_[0].depth.data() + size_t(j) * size_t(f.columns);
      for (int i = i0; i <= i1; ++i) row[i] = std::min(row[i], d);
    }
  };
  uint32_t count = 0;
  // Every atom: drawn unless its bounding box's cells all hold something nearer than its front.
  auto keep_unhidden = [&](size_t begin, size_t end) __attribute__((noinline)) {
    for (size_t index = begin; index < end; ++index) {
      const AtomRecord& a = atoms[index];
      float r = atom_radius(style, a.vdw_radius());
      if (r <= 0.0f || a.no_impostor()) continue;  // the shader draws nothing for it either
      glm::vec3 e = f.eye(a);
      float d = -e.z;
      if (int64_t(index) == always_drawn || d - r <= f.near) {
        visible[count++] = uint32_t(index);
        continue;
      }
      if (!box_hidden(e.x - r, e.x + r, e.y - r, e.y + r, d - r, d + r))
        visible[count++] = uint32_t(index);
    }
  };

  // Every opaque atom occludes. The previous frame's atoms alone would be a fifth as many at
  // a million, and correct too, but the buffer they leave has gaps deeper down that send more
  // tests to finer levels: measured, frames took 35-65% longer than with every atom.
  levels_[0].depth.assign(size_t(f.columns) * size_t(f.rows),
                          std::numeric_limits<float>::infinity());
  in_ranges(
      atoms.size(), [&](size_t begin, size_t end) __attribute__((noinline)) {
        for (size_t k = begin; k < end; ++k) occlude(atoms[k]);
      });
  build_max_levels(f.columns, f.rows);
  in_ranges(atoms.size(), keep_unhidden);
  visible_count = count;
  return count;
}

uint32_t OcclusionCuller::cull_bonds(const std::vector<BondRecord>& bonds,
                                     const std::vector<AtomRecord>& atoms, float radius) {
  const Frame& f = frame_;
  if (visible_bonds.size() < bonds.size()) visible_bonds.resize(bonds.size());
  uint32_t count = 0;
  in_ranges(
      bonds.size(), [&](size_t begin, size_t end) __attribute__((noinline)) {
        for (size_t index = begin; index < end; ++index) {
          const BondRecord& b = bonds[index];
          if (atoms[b.a].no_impostor() || atoms[b.b].no_impostor()) continue;  // not drawn either
          // The cylinder lies in the box around its axis grown by its radius.
          glm::vec3 p = f.eye(atoms[b.a]), q = f.eye(atoms[b.b]);
          glm::vec3 lo = glm::min(p, q) - radius, hi = glm::max(p, q) + radius;
          float d0 = -hi.z, d1 = -lo.z;
          if (d0 <= f.near || !box_hidden(lo.x, hi.x, lo.y, hi.y, d0, d1))
            visible_bonds[count++] = uint32_t(index);
        }
      });
  visible_bond_count = count;
  return count;
}

bool OcclusionCuller::box_hidden(float x0, float x1, float y0, float y1, float d0, float d1) const {
  const Frame& f = frame_;
  float xlo, xhi, ylo, yhi;
  float near = 1.0f / d0, far = 1.0f / d1;
  projected_range(x0, x1, near, far, xlo, xhi);
  projected_range(y0, y1, near, far, ylo, yhi);
  // The cells with a pixel centre in the box's projection (widened by a hair for the GPU's
  // float error): the only pixels where the impostor can draw.
  float cx0 = std::ceil(f.ax * xlo + f.bx - 1.01f + f.inset);
  float cx1 = std::floor(f.ax * xhi + f.bx + 0.01f - f.inset);
  float cy0 = std::ceil(f.ay * ylo + f.by - 1.01f + f.inset);
  float cy1 = std::floor(f.ay * yhi + f.by + 0.01f - f.inset);
  if (cx0 > cx1 || cy0 > cy1) return true;  // between pixel centres: nothing to draw
  if (cx1 < 0.0f || cy1 < 0.0f || cx0 > float(f.columns - 1) || cy0 > float(f.rows - 1))
    return true;  // outside the viewport
  int i0 = to_cell(cx0, f.columns), i1 = to_cell(cx1, f.columns);
  int j0 = to_cell(cy0, f.rows), j1 = to_cell(cy1, f.rows);
  // A margin for the GPU's depth precision: hidden means clearly behind.
  return hidden(i0, i1, j0, j1, d0 - (1e-3f + 1e-4f * d0));
}

size_t OcclusionCuller::memory_bytes() const {
  size_t bytes = (visible.capacity() + visible_bonds.capacity()) * sizeof(uint32_t);
  for (const Level& l : levels_) bytes += l.depth.capacity() * sizeof(float);
  return bytes;
}

void OcclusionCuller::build_max_levels(int columns, int rows) {
  size_t n = 1;
  while (columns > 1 || rows > 1) {
    columns = (columns + 1) / 2;
    rows = (rows + 1) / 2;
    if (levels_.size() <= n) levels_.emplace_back();
    Level& coarse = levels_[n];
    const Level& fine = levels_[n - 1];
    coarse.columns = columns;
    coarse.rows = rows;
    coarse.depth.resize(size_t(columns) * size_t(rows));
    for (int j = 0; j < rows; ++j) {
      const float* a = fine.depth.data() + size_t(2 * j) * size_t(fine.columns);
      const float* b = 2 * j + 1 < fine.rows ? a + fine.columns : a;
      float* out = coarse.depth.data() + size_t(j) * size_t(columns);
      for (int i = 0; i < columns; ++i) {
        int i2 = std::min(2 * i + 1, fine.columns - 1);
        out[i] = std::max(std::max(a[2 * i], a[i2]), std::max(b[2 * i], b[i2]));
      }
    }
    ++n;
  }
  levels_.resize(n);
}

bool OcclusionCuller::hidden(int i0, int i1, int j0, int j1, float front) const {
  // From the level where the box spans at most 2 x 2 cells (a cell there holds the farthest
  // depth of the cells under it) down to finer ones while they stay small: hidden at a coarse
  // level is hidden; a miss there may still be hidden at a finer one.
  size_t level = 0;
  while ((i1 >> level) - (i0 >> level) > 1 || (j1 >> level) - (j0 >> level) > 1) ++level;
  for (;; --level) {
    const Level& l = levels_[level];
    bool all = true;
    for (int j = j0 >> level; j <= j1 >> level && all; ++j) {
      const float* row = l.depth.data() + size_t(j) * size_t(l.columns);
      for (int i = i0 >> level; i <= i1 >> level; ++i)
        if (!(row[i] < front)) {
          all = false;
          break;
        }
    }
    if (all) return true;
    if (level == 0) return false;
    // The next finer level reads about four times the cells: stop past 8 x 8.
    if (((i1 >> (level - 1)) - (i0 >> (level - 1)) + 1) *
            ((j1 >> (level - 1)) - (j0 >> (level - 1)) + 1) >
        64)
      return false;
  }
}

}  // namespace sx3d::render

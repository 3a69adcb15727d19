#include "render/occlusion.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sx3d::render {
namespace {

// Eye-space centre and the mapping from eye space to cell coordinates of one frame:
// cell x = ax * (x / depth) + bx, likewise y; depth = -z (positive in front).
struct Frame {
  glm::mat4 view;
  float ax, bx, ay, by, radius_scale, near;
  int columns, rows;

  glm::vec3 eye(const AtomRecord& a) const {
    return glm::vec3(view * glm::vec4(a.x, a.y, a.z, 1.0f));
  }
};

// Lowest and highest of x / z over the box [x - r, x + r] x [d - r, d + r] (d > r): the box
// holds the sphere, so its projection holds the sphere's.
void projected_range(float x, float d, float r, float& lo, float& hi) {
  float near = 1.0f / (d - r), far = 1.0f / (d + r);
  lo = std::min((x - r) * near, (x - r) * far);
  hi = std::max((x + r) * near, (x + r) * far);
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
  Frame f;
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

  if (levels_.empty()) levels_.emplace_back();
  levels_[0].columns = f.columns;
  levels_[0].rows = f.rows;
  if (visible.size() < atoms.size()) visible.resize(atoms.size());

  auto occlude = [&](const AtomRecord& a) {
    if (!(occluder_classes >> a.element_class() & 1u)) return;
    float r = atom_radius(style, a.vdw_radius());
    glm::vec3 e = f.eye(a);
    float d = -e.z;
    if (r <= 0.0f || d - r <= f.near) return;
    float X = f.ax * e.x / d + f.bx, Y = f.ay * e.y / d + f.by, R = f.radius_scale * r / d;
    if (R < 0.7072f) return;  // too small to hold a whole cell
    // The cells wholly inside the projected centre disc get the disc's depth.
    float top = std::ceil(Y - R), bottom = std::floor(Y + R) - 1.0f;
    if (bottom < 0.0f || top > float(f.rows - 1)) return;  // off the canvas
    int j0 = to_cell(top, f.rows), j1 = to_cell(bottom, f.rows);
    for (int j = j0; j <= j1; ++j) {
      // The disc's narrowest width within the row is at the row edge farther from its centre.
      float off = std::max(std::abs(float(j) - Y), std::abs(float(j + 1) - Y));
      if (off >= R) continue;
      float w = std::sqrt(R * R - off * off);
      float left = std::ceil(X - w), right = std::floor(X + w) - 1.0f;
      if (right < 0.0f || left > float(f.columns - 1)) continue;
      int i0 = to_cell(left, f.columns), i1 = to_cell(right, f.columns);
      float* row = levels_[0].depth.data() + size_t(j) * size_t(f.columns);
      for (int i = i0; i <= i1; ++i) row[i] = std::min(row[i], d);
    }
  };
  uint32_t count = 0;
  auto keep_unhidden = [&] {
    // Every atom: drawn unless its bounding box's cells all hold something nearer than its front.
    for (size_t index = 0; index < atoms.size(); ++index) {
      const AtomRecord& a = atoms[index];
      float r = atom_radius(style, a.vdw_radius());
      if (r <= 0.0f) continue;  // the shader draws nothing for it either
      glm::vec3 e = f.eye(a);
      float d = -e.z;
      if (int64_t(index) == always_drawn || d - r <= f.near) {
        visible[count++] = uint32_t(index);
        continue;
      }
      float xlo, xhi, ylo, yhi;
      projected_range(e.x, d, r, xlo, xhi);
      projected_range(e.y, d, r, ylo, yhi);
      float cx0 = std::floor(f.ax * xlo + f.bx), cx1 = std::floor(f.ax * xhi + f.bx);
      float cy0 = std::floor(f.ay * ylo + f.by), cy1 = std::floor(f.ay * yhi + f.by);
      if (cx1 < 0.0f || cy1 < 0.0f || cx0 >= float(f.columns) || cy0 >= float(f.rows))
        continue;  // outside the viewport
      int i0 = to_cell(cx0, f.columns), i1 = to_cell(cx1, f.columns);
      int j0 = to_cell(cy0, f.rows), j1 = to_cell(cy1, f.rows);
      // A margin for the GPU's depth precision: hidden means clearly behind.
      float front = d - r - (1e-3f + 1e-4f * d);
      if (!hidden(i0, i1, j0, j1, front)) visible[count++] = uint32_t(index);
    }
  };

  // Occluders: the atoms drawn in the previous frame, when there was one of a molecule this
  // size, else every atom. Any set of opaque atoms gives a correct answer; the front moves
  // little from one frame to the next, and at a million atoms this set is a fifth of them.
  // When the camera jumped, the old front hides little: then again with every atom.
  uint32_t previous = previous_atom_count_ == atoms.size() ? visible_count : 0;
  previous_atom_count_ = atoms.size();
  for (bool from_previous : {true, false}) {
    if (from_previous && previous == 0) continue;
    levels_[0].depth.assign(size_t(f.columns) * size_t(f.rows),
                            std::numeric_limits<float>::infinity());
    if (from_previous)
      for (uint32_t k = 0; k < previous; ++k) occlude(atoms[visible[k]]);
    else
      for (const AtomRecord& a : atoms) occlude(a);
    build_max_levels(f.columns, f.rows);
    count = 0;
    keep_unhidden();
    if (!from_previous || count <= previous + previous / 4) break;
  }
  visible_count = count;
  return count;
}

size_t OcclusionCuller::memory_bytes() const {
  size_t bytes = visible.capacity() * sizeof(uint32_t);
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

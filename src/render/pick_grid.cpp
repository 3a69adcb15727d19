#include "render/pick_grid.h"

#include <algorithm>
#include <cmath>

namespace sx3d::render {

float intersect_sphere(const Ray& ray, glm::vec3 center, float radius) {
  glm::vec3 oc = center - ray.origin;
  float b = glm::dot(oc, ray.direction);
  float c = glm::dot(oc, oc) - radius * radius;
  float disc = b * b - c;
  if (disc < 0.0f) return -1.0f;
  float s = std::sqrt(disc);
  float t = b - s;
  if (t < 0.0f) t = b + s;  // the eye is inside the sphere
  return t;
}

glm::ivec3 PickGrid::cell_of(glm::vec3 p) const {
  glm::ivec3 c = glm::ivec3(glm::floor((p - origin_) / cell_));
  return glm::clamp(c, glm::ivec3(0), dims_ - 1);
}

void PickGrid::build(const std::vector<AtomRecord>& atoms, float cell) {
  cell_ = std::max(cell, 1e-3f);
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const AtomRecord& a : atoms) {
    lo = glm::min(lo, glm::vec3(a.x, a.y, a.z));
    hi = glm::max(hi, glm::vec3(a.x, a.y, a.z));
  }
  if (atoms.empty()) lo = hi = glm::vec3(0.0f);
  // Keep the cell count near the atom count: a sparse structure (a virus shell) would
  // otherwise spend more on empty cells than on atoms.
  glm::vec3 extent = hi - lo;
  for (;;) {
    dims_ = glm::max(glm::ivec3(glm::floor(extent / cell_)) + 1, glm::ivec3(1));
    double cells = double(dims_.x) * dims_.y * dims_.z;
    if (cells <= 4.0 * double(atoms.size()) + 64.0) break;
    cell_ *= 1.25f;
  }
  origin_ = lo;
  size_t n = size_t(dims_.x) * dims_.y * dims_.z;
  cell_start_.assign(n + 1, 0);
  std::vector<uint32_t> cell_index(atoms.size());
  for (size_t i = 0; i < atoms.size(); ++i) {
    cell_index[i] = uint32_t(index(cell_of({atoms[i].x, atoms[i].y, atoms[i].z})));
    ++cell_start_[cell_index[i] + 1];
  }
  for (size_t c = 0; c < n; ++c) cell_start_[c + 1] += cell_start_[c];
  items_.resize(atoms.size());
  std::vector<uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (size_t i = 0; i < atoms.size(); ++i) items_[fill[cell_index[i]]++] = uint32_t(i);
}

PickHit PickGrid::pick(const std::vector<AtomRecord>& atoms, const Ray& ray,
                       const std::function<float(float)>& radius_of) const {
  PickHit best;
  if (atoms.empty() || cell_start_.empty()) return best;
  // Clip the ray to the grid box grown by one cell (spheres reach one cell out).
  glm::vec3 lo = origin_ - cell_, hi = origin_ + glm::vec3(dims_) * cell_ + cell_;
  float t0 = 0.0f, t1 = INFINITY;
  for (int k = 0; k < 3; ++k) {
    float d = ray.direction[k];
    if (std::abs(d) < 1e-12f) {
      if (ray.origin[k] < lo[k] || ray.origin[k] > hi[k]) return best;
      continue;
    }
    float a = (lo[k] - ray.origin[k]) / d, b = (hi[k] - ray.origin[k]) / d;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (t0 > t1) return best;
  // March in steps of half a cell and test the 3x3x3 block around each visited cell; a
  // cell is tested once per distinct visit (last_cell), which keeps the walk simple.
  float step = cell_ * 0.5f;
  glm::ivec3 last(-2);
  float best_t = INFINITY;
  for (float t = t0; t <= t1 + step; t += step) {
    if (t - 4.0f * cell_ > best_t) break;  // nothing further along can be nearer
    glm::vec3 p = ray.origin + ray.direction * t;
    glm::ivec3 c = glm::ivec3(glm::floor((p - origin_) / cell_));
    if (c == last) continue;
    last = c;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          glm::ivec3 q = c + glm::ivec3(dx, dy, dz);
          if (glm::any(glm::lessThan(q, glm::ivec3(0))) ||
              glm::any(glm::greaterThanEqual(q, dims_)))
            continue;
          size_t k = index(q);
          for (uint32_t j = cell_start_[k]; j < cell_start_[k + 1]; ++j) {
            const AtomRecord& a = atoms[items_[j]];
            if (a.no_impostor()) continue;
            float hit = intersect_sphere(ray, {a.x, a.y, a.z}, radius_of(a.vdw_radius()));
            if (hit >= 0.0f && hit < best_t) {
              best_t = hit;
              best.atom = int32_t(items_[j]);
            }
          }
        }
  }
  best.t = best.atom >= 0 ? best_t : 0.0f;
  return best;
}

PickHit pick_brute_force(const std::vector<AtomRecord>& atoms, const Ray& ray,
                         const std::function<float(float)>& radius_of) {
  PickHit best;
  float best_t = INFINITY;
  for (size_t i = 0; i < atoms.size(); ++i) {
    const AtomRecord& a = atoms[i];
    if (a.no_impostor()) continue;
    float hit = intersect_sphere(ray, {a.x, a.y, a.z}, radius_of(a.vdw_radius()));
    if (hit >= 0.0f && hit < best_t) {
      best_t = hit;
      best.atom = int32_t(i);
    }
  }
  best.t = best.atom >= 0 ? best_t : 0.0f;
  return best;
}

}  // namespace sx3d::render

// Picking on the CPU: a uniform grid over the atom centres (built once per molecule, counting
// sort, two flat arrays) and a ray walk through its cells. A click costs the atoms near the
// ray, not all atoms, so picking stays instant at a million atoms.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "render/camera.h"
#include "render/molecule_geometry.h"

namespace sx3d::render {

struct PickHit {
  int32_t atom = -1;  // index, -1 when the ray hits nothing
  float t = 0.0f;     // distance along the ray to the surface
};

class PickGrid {
 public:
  // cell: the cell edge in Angstrom; at least twice the largest radius picked with, so a
  // sphere reaches only the cells next to its centre's cell.
  void build(const std::vector<AtomRecord>& atoms, float cell);
  // The nearest sphere along the ray; radius_of(vdw) gives the radius for the current style.
  // radius_of must not exceed cell/2.
  PickHit pick(const std::vector<AtomRecord>& atoms, const Ray& ray,
               const std::function<float(float)>& radius_of) const;
  float cell() const { return cell_; }
  size_t memory_bytes() const {
    return cell_start_.capacity() * sizeof(uint32_t) + items_.capacity() * sizeof(uint32_t);
  }

 private:
  glm::vec3 origin_{0.0f};
  float cell_ = 1.0f;
  glm::ivec3 dims_{0};
  std::vector<uint32_t> cell_start_;  // dims.x*dims.y*dims.z + 1 offsets into items_
  std::vector<uint32_t> items_;       // atom indices grouped by cell
  glm::ivec3 cell_of(glm::vec3 p) const;
  size_t index(glm::ivec3 c) const {
    return (size_t(c.z) * size_t(dims_.y) + size_t(c.y)) * size_t(dims_.x) + size_t(c.x);
  }
};

// The nearest sphere hit by testing every atom: the reference the grid is tested against.
PickHit pick_brute_force(const std::vector<AtomRecord>& atoms, const Ray& ray,
                         const std::function<float(float)>& radius_of);

// Distance along the ray to the front of the sphere, or a negative value when missed.
float intersect_sphere(const Ray& ray, glm::vec3 center, float radius);

}  // namespace sx3d::render

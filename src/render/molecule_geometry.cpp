#include "render/molecule_geometry.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "base/error.h"

namespace sx3d::render {

float Bounds::radius(const StyleParams& p) const {
  float r = atom_radius(p, max_vdw);
  return center_radius + std::max(r, p.bond_radius);
}

MoleculeGeometry build_geometry(const chem::Molecule& mol) {
  MoleculeGeometry g;
  g.atoms.resize(mol.atoms.size());
  // Element class and radius by element id, so the atom loop does no table walks.
  uint8_t class_of[chem::kElementCount];
  float vdw_of[chem::kElementCount];
  for (int e = 0; e < chem::kElementCount; ++e) {
    class_of[e] = static_cast<uint8_t>(chem::element_class(static_cast<chem::ElementId>(e)));
    vdw_of[e] = chem::element_info(static_cast<chem::ElementId>(e)).vdw_radius;
  }
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  float max_vdw = 0.0f;
  for (size_t i = 0; i < mol.atoms.size(); ++i) {
    const chem::Atom& a = mol.atoms[i];
    unsigned e = a.element < chem::kElementCount ? a.element : 0;
    g.atoms[i] = AtomRecord{a.x, a.y, a.z, AtomRecord::pack(class_of[e], vdw_of[e])};
    glm::vec3 p(a.x, a.y, a.z);
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
    max_vdw = std::max(max_vdw, vdw_of[e]);
  }
  if (mol.atoms.empty()) lo = hi = glm::vec3(0.0f);
  g.bounds = Bounds{lo, hi, max_vdw, 0.0f};
  glm::vec3 c = g.bounds.center();
  float r2 = 0.0f;
  for (const AtomRecord& a : g.atoms) {
    glm::vec3 d(a.x - c.x, a.y - c.y, a.z - c.z);
    r2 = std::max(r2, glm::dot(d, d));
  }
  g.bounds.center_radius = std::sqrt(r2);
  g.bonds.resize(mol.bonds.size());
  for (size_t i = 0; i < mol.bonds.size(); ++i) g.bonds[i] = {mol.bonds[i].a, mol.bonds[i].b};
  return g;
}

Quality quality_for(float projected_radius_pixels, const QualityThresholds& t) {
  if (projected_radius_pixels >= t.full_pixels) return Quality::kFull;
  if (projected_radius_pixels >= t.diffuse_pixels) return Quality::kDiffuse;
  return Quality::kFlat;
}

float projected_radius(float radius, float depth, float fov_y, int height_pixels) {
  if (depth <= radius) return INFINITY;
  return radius / (depth * std::tan(fov_y * 0.5f)) * 0.5f * float(height_pixels);
}

}  // namespace sx3d::render

// What the GPU draws for a molecule, built in one pass over atoms and bonds: one instance
// record per atom (a ray-cast sphere impostor) and per bond (a ray-cast cylinder impostor,
// or two line segments in wireframe). The records do not depend on the style: a style only
// changes the radii, which the shaders compute from uniforms (atom radius = fixed +
// scale * van der Waals radius), so switching style rebuilds nothing.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "chem/molecule.h"

namespace sx3d::render {

// 20 bytes: the vertex shader reads it as vec4 (centre, vdW radius) + uint class.
struct AtomInstance {
  float x, y, z;
  float vdw_radius;
  uint8_t element_class;  // chem::ElementClass
  uint8_t pad[3];
};
static_assert(sizeof(AtomInstance) == 20);

// 28 bytes: the two atom centres and their classes (each half takes its atom's colour).
struct BondInstance {
  float a[3];
  float b[3];
  uint8_t class_a, class_b;
  uint8_t order;  // chem::BondOrder
  uint8_t pad;
};
static_assert(sizeof(BondInstance) == 28);

enum class Style : uint8_t { kBallAndStick, kSpacefill, kSticks, kWireframe };

struct StyleParams {
  float atom_fixed = 0.0f;   // Angstrom
  float atom_scale = 0.0f;   // times the van der Waals radius
  float bond_radius = 0.0f;  // Angstrom; 0: no cylinders
  bool lines = false;        // bonds as lines, atoms as points
};

// "ball-and-stick" (also "ballandstick", "balls"), "spacefill" ("cpk", "spheres"), "sticks"
// ("licorice"), "wireframe" ("lines"). Throws sx3d::Error for anything else.
Style parse_style(std::string_view name);
const char* style_name(Style style);
StyleParams style_params(Style style);
// The radius an atom is drawn (and picked) with.
inline float atom_radius(const StyleParams& p, float vdw) {
  return p.lines ? 0.3f : p.atom_fixed + p.atom_scale * vdw;
}

struct Bounds {
  glm::vec3 lo{0.0f}, hi{0.0f};
  float max_vdw = 0.0f;
  float center_radius = 0.0f;  // largest distance of an atom centre from center()
  glm::vec3 center() const { return (lo + hi) * 0.5f; }
  // Radius of the sphere around center() that holds every atom drawn with `p`.
  float radius(const StyleParams& p) const;
};

struct MoleculeGeometry {
  std::vector<AtomInstance> atoms;  // same order as Molecule::atoms
  std::vector<BondInstance> bonds;  // same order as Molecule::bonds
  Bounds bounds;
};

MoleculeGeometry build_geometry(const chem::Molecule& mol);

// Level of quality (the dissertation's LOQ), chosen per atom on the GPU from its size on
// screen, which is its distance scaled by the projection: the shaders get these thresholds
// as uniforms and this function is their reference.
//   kFull: per-pixel Blinn-Phong with the element's parameters (near atoms)
//   kDiffuse: ray-cast, ambient + diffuse only (no specular power)
//   kFlat: not ray-cast, a flat disc in the element's colour (atoms a few pixels wide)
enum class Quality : uint8_t { kFull = 0, kDiffuse = 1, kFlat = 2 };
struct QualityThresholds {
  float full_pixels = 6.0f;     // projected radius >= this: kFull
  float diffuse_pixels = 1.5f;  // >= this: kDiffuse, below: kFlat
};
Quality quality_for(float projected_radius_pixels, const QualityThresholds& t = {});
// Projected radius in pixels of a sphere of `radius` at eye distance `depth`, for a viewport
// `height_pixels` high with vertical field of view `fov_y` (radians).
float projected_radius(float radius, float depth, float fov_y, int height_pixels);

}  // namespace sx3d::render

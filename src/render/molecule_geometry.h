// What the GPU draws for a molecule, built in one pass over atoms and bonds: one record per
// atom (a ray-cast sphere impostor) and per bond (a ray-cast cylinder impostor, or two line
// segments in wireframe). The records go to the GPU as they are, as the texels of two integer
// textures that the vertex stage reads by gl_VertexID (molecule_renderer_gl.cpp says why not
// instancing). They do not depend on the style: a style only changes the radii, which the
// shaders compute from uniforms (atom radius = fixed + scale * van der Waals radius), so
// switching style rebuilds nothing, and a bond names its atoms, so moving an atom moves its
// bonds.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "chem/molecule.h"
#include "chem/style.h"

namespace sx3d::render {

// 16 bytes, one RGBA32UI texel: the centre's float bits, then the element class (bits 0-6),
// the in-mesh bit (7: the style's cartoon or surface stands for the atom, so its impostor is
// not drawn, picked or counted as an occluder), the look (bits 8-13: 0 draws the atom as its
// element class, 1-63 a selection's own shader style, shader_styles.h), the marked bit (14:
// highlighted, a glow no element colour has), the hidden bit (15: not drawn, not picked,
// hides nothing, and its part of a mesh goes too) and the van der Waals radius in 1/4096
// Angstrom (bits 16-31, so under 16 A).
struct AtomRecord {
  float x, y, z;
  uint32_t class_and_radius;

  static constexpr float kRadiusUnit = 1.0f / 4096.0f;
  static constexpr int kLooks = 64;
  static constexpr uint32_t kInMesh = 1u << 7, kMarked = 1u << 14, kHidden = 1u << 15;
  static uint32_t pack(uint8_t element_class, float vdw_radius, uint8_t look = 0) {
    return uint32_t(element_class) | uint32_t(look & (kLooks - 1)) << 8 |
           uint32_t(vdw_radius / kRadiusUnit + 0.5f) << 16;
  }
  uint8_t element_class() const { return uint8_t(class_and_radius & 0x7fu); }
  uint8_t look() const { return uint8_t(class_and_radius >> 8 & (kLooks - 1)); }
  void set_look(uint8_t look) {
    class_and_radius =
        (class_and_radius & ~(uint32_t(kLooks - 1) << 8)) | uint32_t(look & (kLooks - 1)) << 8;
  }
  bool marked() const { return class_and_radius & kMarked; }
  bool hidden() const { return class_and_radius & kHidden; }
  bool in_mesh() const { return class_and_radius & kInMesh; }
  // No impostor is drawn for the atom: hidden, or drawn by the mesh.
  bool no_impostor() const { return class_and_radius & (kHidden | kInMesh); }
  void set_flag(uint32_t flag, bool on) {
    class_and_radius = on ? class_and_radius | flag : class_and_radius & ~flag;
  }
  float vdw_radius() const { return float(class_and_radius >> 16) * kRadiusUnit; }
};
static_assert(sizeof(AtomRecord) == 16);

// 8 bytes, one RG32UI texel: the indices of the bond's two atoms (each half of the drawn bond
// takes its atom's colour).
struct BondRecord {
  uint32_t a, b;
};
static_assert(sizeof(BondRecord) == 8);

// The styles and their radii: chem/style.h, shared with the X3D export.
using chem::atom_radius;
using chem::parse_style;
using chem::Style;
using chem::style_name;
using chem::style_params;
using chem::StyleParams;

struct Bounds {
  glm::vec3 lo{0.0f}, hi{0.0f};
  float max_vdw = 0.0f;
  float center_radius = 0.0f;  // largest distance of an atom centre from center()
  glm::vec3 center() const { return (lo + hi) * 0.5f; }
  // Radius of the sphere around center() that holds every atom drawn with `p`.
  float radius(const StyleParams& p) const;
};

struct MoleculeGeometry {
  std::vector<AtomRecord> atoms;  // same order as Molecule::atoms
  std::vector<BondRecord> bonds;  // same order as Molecule::bonds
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

// Occlusion culling: every atom that owns a pixel when every pixel's ray is cast against every
// atom (the picture the GPU makes) is among the atoms the culler keeps, for real structures,
// styles, turned and zoomed-in cameras and transparent classes; and the culler does leave out
// the atoms a protein hides.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <tuple>

#include "base/io.h"
#include "chem/molecule.h"
#include "render/camera.h"
#include "render/molecule_geometry.h"
#include "render/occlusion.h"

namespace sx3d::render {
namespace {

constexpr uint32_t kAllOpaque = 0x7f;

MoleculeGeometry load(const std::string& name) {
  std::string path = std::string(SHADERX3D_DATA_DIR) + "/pdb/" + name;
  return build_geometry(chem::load_molecule(read_input(path), name));
}

struct Owners {
  std::set<uint32_t> atoms, bonds;
};

// What each pixel centre's ray meets first, as the impostors draw it: a sphere, or an open
// tube between two atom centres.
Owners pixel_owners(const std::vector<AtomRecord>& atoms, const std::vector<BondRecord>& bonds,
                    const Camera& cam, const StyleParams& style) {
  glm::mat4 view = cam.view(), projection = cam.projection();
  float near = cam.near_plane();
  std::vector<glm::vec3> centres;
  std::vector<float> radii;
  for (const AtomRecord& a : atoms) {
    centres.push_back(glm::vec3(view * glm::vec4(a.x, a.y, a.z, 1.0f)));
    radii.push_back(atom_radius(style, a.vdw_radius()));
  }
  Owners owners;
  for (int py = 0; py < cam.height; ++py)
    for (int px = 0; px < cam.width; ++px) {
      float nx = (float(px) + 0.5f) / float(cam.width) * 2.0f - 1.0f;
      float ny = (float(py) + 0.5f) / float(cam.height) * 2.0f - 1.0f;
      glm::vec3 rd = glm::normalize(glm::vec3(nx / projection[0][0], ny / projection[1][1], -1.0f));
      float best = std::numeric_limits<float>::infinity();
      int atom = -1, bond = -1;
      for (size_t i = 0; i < centres.size(); ++i) {
        float b = glm::dot(rd, centres[i]);
        float disc = b * b - (glm::dot(centres[i], centres[i]) - radii[i] * radii[i]);
        if (disc < 0.0f || radii[i] <= 0.0f) continue;
        float t = b - std::sqrt(disc);
        if (t * -rd.z < near) continue;  // clipped by the near plane
        if (t < best) best = t, atom = int(i), bond = -1;
      }
      for (size_t i = 0; i < bonds.size() && style.bond_radius > 0.0f; ++i) {
        glm::vec3 a = centres[bonds[i].a], axis = centres[bonds[i].b] - a;
        float len = glm::length(axis);
        if (len <= 0.0f) continue;
        glm::vec3 A = axis / len, dp = rd - A * glm::dot(rd, A), op = -a - A * glm::dot(-a, A);
        float qa = glm::dot(dp, dp), qb = glm::dot(op, dp);
        float qc = glm::dot(op, op) - style.bond_radius * style.bond_radius;
        float disc = qb * qb - qa * qc;
        if (disc < 0.0f || qa <= 0.0f) continue;
        float t = (-qb - std::sqrt(disc)) / qa;
        float along = glm::dot(rd * t - a, A);
        if (t * -rd.z < near || along < 0.0f || along > len) continue;
        if (t < best) best = t, bond = int(i), atom = -1;
      }
      if (atom >= 0) owners.atoms.insert(uint32_t(atom));
      if (bond >= 0) owners.bonds.insert(uint32_t(bond));
    }
  return owners;
}

// One culler per view, as the viewer has.
void expect_keeps_every_owner(OcclusionCuller& culler, const MoleculeGeometry& g, const Camera& cam,
                              const StyleParams& style, const std::string& what) {
  uint32_t kept = culler.cull(g.atoms, cam, style, kAllOpaque, -1);
  uint32_t kept_bonds = culler.cull_bonds(g.bonds, g.atoms, style.bond_radius);
  std::set<uint32_t> atoms(culler.visible.begin(), culler.visible.begin() + kept);
  std::set<uint32_t> bonds(culler.visible_bonds.begin(), culler.visible_bonds.begin() + kept_bonds);
  Owners owners = pixel_owners(g.atoms, g.bonds, cam, style);
  ASSERT_FALSE(owners.atoms.empty()) << what;
  for (uint32_t o : owners.atoms)
    EXPECT_TRUE(atoms.count(o)) << what << ": atom " << o << " culled";
  for (uint32_t o : owners.bonds)
    EXPECT_TRUE(bonds.count(o)) << what << ": bond " << o << " culled";
}

TEST(Occlusion, KeepsEveryAtomThatShowsOnCrambin) {
  MoleculeGeometry g = load("1CRN.pdb");
  for (Style style : {Style::kSpacefill, Style::kBallAndStick, Style::kSticks}) {
    StyleParams p = style_params(style);
    Camera cam;
    cam.width = 160;
    cam.height = 120;
    cam.reset(g.bounds.center(), g.bounds.radius(p));
    OcclusionCuller culler;
    for (int turn = 0; turn < 4; ++turn) {
      expect_keeps_every_owner(culler, g, cam, p,
                               std::string(style_name(style)) + " turn " + std::to_string(turn));
      cam.orbit(53.0f, 29.0f);
    }
    // Zoomed in: atoms off the canvas, atoms large enough to span many cells.
    cam.zoom(0.3f);
    expect_keeps_every_owner(culler, g, cam, p, std::string(style_name(style)) + " zoomed");
    cam.zoom(3.0f);
    expect_keeps_every_owner(culler, g, cam, p, std::string(style_name(style)) + " out");
  }
}

TEST(Occlusion, KeepsEveryAtomThatShowsOnALargeCanvasOfAnAssembly) {
  // 4HHB (haemoglobin, 4 chains): atoms a few pixels wide in spacefill, and ball-and-stick
  // atoms and bonds about a pixel wide, many between pixel centres.
  MoleculeGeometry g = load("4HHB.pdb");
  for (auto [style, width, height] :
       {std::tuple{Style::kSpacefill, 320, 200}, std::tuple{Style::kBallAndStick, 200, 150}}) {
    StyleParams p = style_params(style);
    Camera cam;
    cam.width = width;
    cam.height = height;
    cam.reset(g.bounds.center(), g.bounds.radius(p));
    OcclusionCuller culler;
    for (int turn = 0; turn < 3; ++turn) {
      cam.orbit(-70.0f, 40.0f);
      expect_keeps_every_owner(culler, g, cam, p,
                               std::string(style_name(style)) + " " + std::to_string(turn));
    }
  }
}

TEST(Occlusion, LeavesOutWhatAProteinHides) {
  MoleculeGeometry g = load("4HHB.pdb");
  StyleParams p = style_params(Style::kSpacefill);
  Camera cam;
  cam.width = 852;
  cam.height = 728;
  cam.reset(g.bounds.center(), g.bounds.radius(p));
  OcclusionCuller culler;
  uint32_t kept = culler.cull(g.atoms, cam, p, kAllOpaque, -1);
  // Measured: about a third of the atoms can show; the rest lie behind them.
  EXPECT_LT(kept, g.atoms.size() / 2) << kept << " of " << g.atoms.size();
  EXPECT_GT(kept, g.atoms.size() / 10) << kept << " of " << g.atoms.size();
}

TEST(Occlusion, LeavesOutWhatCannotShowInALargeBallAndStickModel) {
  // 1AON (GroEL-GroES, 58,870 atoms) on a page-sized canvas: atoms and bonds of a pixel or
  // less, many of them between pixel centres or behind nearer ones.
  MoleculeGeometry g = load("1AON.pdb.gz");
  StyleParams p = style_params(Style::kBallAndStick);
  Camera cam;
  cam.width = 852;
  cam.height = 728;
  cam.reset(g.bounds.center(), g.bounds.radius(p));
  OcclusionCuller culler;
  uint32_t atoms = culler.cull(g.atoms, cam, p, kAllOpaque, -1);
  uint32_t bonds = culler.cull_bonds(g.bonds, g.atoms, p.bond_radius);
  EXPECT_LT(atoms, g.atoms.size() * 9 / 10) << atoms << " of " << g.atoms.size();
  EXPECT_LT(bonds, g.bonds.size() * 9 / 10) << bonds << " of " << g.bonds.size();
  EXPECT_GT(bonds, g.bonds.size() / 10) << bonds << " of " << g.bonds.size();
}

TEST(Occlusion, TransparentAtomsHideNothingAndTheHighlightIsKept) {
  // A large sphere in front of a small one on the same line of sight.
  std::vector<AtomRecord> atoms = {{0, 0, 0, AtomRecord::pack(0, 2.0f)},
                                   {0, 0, -6, AtomRecord::pack(1, 1.0f)},
                                   {40, 0, -6, AtomRecord::pack(1, 1.0f)}};
  StyleParams p = style_params(Style::kSpacefill);
  Camera cam;
  cam.width = 200;
  cam.height = 200;
  cam.reset({0, 0, -3}, 6.0f);
  OcclusionCuller culler;
  ASSERT_EQ(culler.cull(atoms, cam, p, kAllOpaque, -1), 1u);  // the third is off the canvas
  EXPECT_EQ(culler.visible[0], 0u);
  ASSERT_EQ(culler.cull(atoms, cam, p, kAllOpaque & ~1u, -1), 2u);  // class 0 transparent
  EXPECT_EQ(culler.visible[1], 1u);
  ASSERT_EQ(culler.cull(atoms, cam, p, kAllOpaque, 1), 2u);  // atom 1 highlighted
  // Moved out from behind, it shows again.
  atoms[1].x = 4.0f;
  EXPECT_EQ(culler.cull(atoms, cam, p, kAllOpaque, -1), 2u);
}

TEST(Occlusion, AnAtomOffTheCanvasHidesNothingOnIt) {
  // A large atom just past the left edge, nearer than a small one that shows in column 0.
  Camera cam;
  cam.width = 100;
  cam.height = 100;
  cam.reset({0, 0, 0}, 10.0f);
  auto at = [&cam](float x, float y, float t) {
    Ray ray = cam.ray(x, y);
    return ray.origin + ray.direction * t;
  };
  // Within the scene sphere, so both lie between the near and far planes.
  float near_t = cam.distance - 4.0f, far_t = cam.distance + 4.0f;
  float pixel = cam.pixel_size_at_center() / cam.distance;  // world units per pixel per unit t
  glm::vec3 front = at(-14.0f, 50.0f, near_t), back = at(0.5f, 50.5f, far_t);
  MoleculeGeometry g;
  g.atoms = {{front.x, front.y, front.z, AtomRecord::pack(0, 10.0f * pixel * near_t)},
             {back.x, back.y, back.z, AtomRecord::pack(0, 0.3f * pixel * far_t)}};
  StyleParams p = style_params(Style::kSpacefill);
  OcclusionCuller culler;
  expect_keeps_every_owner(culler, g, cam, p, "left edge");
}

}  // namespace
}  // namespace sx3d::render

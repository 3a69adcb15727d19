// Picking: the grid walk finds the same atom as testing every sphere, on random clouds and on
// a real structure read by the chemistry core; projected atom centres pick their own atom
// when nothing is in front.
#include <gtest/gtest.h>

#include <random>

#include "base/io.h"
#include "chem/molecule.h"
#include "render/camera.h"
#include "render/molecule_geometry.h"
#include "render/pick_grid.h"

namespace sx3d::render {
namespace {

std::vector<AtomRecord> random_cloud(size_t n, float extent, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-extent, extent);
  std::uniform_real_distribution<float> r(1.1f, 2.0f);
  std::vector<AtomRecord> atoms(n);
  for (AtomRecord& a : atoms) a = {u(rng), u(rng), u(rng), AtomRecord::pack(0, r(rng))};
  return atoms;
}

TEST(PickGrid, AgreesWithBruteForceOnRandomRays) {
  for (Style style : {Style::kBallAndStick, Style::kSpacefill, Style::kSticks}) {
    std::vector<AtomRecord> atoms = random_cloud(3000, 15.0f, 11);
    PickGrid grid;
    grid.build(atoms, 4.6f);
    StyleParams p = style_params(style);
    auto radius = [&p](float vdw) { return atom_radius(p, vdw); };
    Camera cam;
    cam.width = 400;
    cam.height = 300;
    cam.reset({0, 0, 0}, 28.0f);
    cam.orbit(37, 11);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> px(0.0f, 400.0f), py(0.0f, 300.0f);
    int hits = 0;
    for (int i = 0; i < 400; ++i) {
      Ray ray = cam.ray(px(rng), py(rng));
      PickHit a = grid.pick(atoms, ray, radius);
      PickHit b = pick_brute_force(atoms, ray, radius);
      ASSERT_EQ(a.atom, b.atom) << "ray " << i << " style " << style_name(style);
      if (a.atom >= 0) {
        ++hits;
        EXPECT_NEAR(a.t, b.t, 1e-3f);
      }
    }
    EXPECT_GT(hits, 10);  // the test would be empty if the rays missed everything
  }
}

TEST(PickGrid, RaysFromInsideTheGridAndAxisAligned) {
  std::vector<AtomRecord> atoms = random_cloud(500, 10.0f, 3);
  PickGrid grid;
  grid.build(atoms, 4.0f);
  auto radius = [](float vdw) { return vdw; };
  for (glm::vec3 dir : {glm::vec3(1, 0, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, 1),
                        glm::normalize(glm::vec3(1, 1, 1))}) {
    Ray ray{{0.1f, 0.2f, 0.3f}, dir};
    EXPECT_EQ(grid.pick(atoms, ray, radius).atom, pick_brute_force(atoms, ray, radius).atom);
  }
}

TEST(PickGrid, EmptyMoleculePicksNothing) {
  PickGrid grid;
  std::vector<AtomRecord> none;
  grid.build(none, 4.0f);
  EXPECT_EQ(grid.pick(none, Ray{}, [](float) { return 1.0f; }).atom, -1);
}

TEST(PickGrid, FrontAtomOfCrambinPicksItself) {
  std::string path = std::string(SHADERX3D_DATA_DIR) + "/pdb/1CRN.pdb";
  std::string bytes = read_input(path);
  chem::Molecule mol = chem::load_molecule(bytes, "1CRN.pdb");
  MoleculeGeometry g = build_geometry(mol);
  ASSERT_EQ(g.atoms.size(), mol.atoms.size());
  PickGrid grid;
  grid.build(g.atoms, 4.6f);
  StyleParams p = style_params(Style::kBallAndStick);
  auto radius = [&p](float vdw) { return atom_radius(p, vdw); };
  Camera cam;
  cam.reset(g.bounds.center(), g.bounds.radius(p));
  // Every atom whose centre ray reaches it first picks itself; most atoms of a ball-and-stick
  // model are visible at their centre.
  int self = 0;
  for (size_t i = 0; i < g.atoms.size(); ++i) {
    glm::vec3 s = cam.project({g.atoms[i].x, g.atoms[i].y, g.atoms[i].z});
    PickHit h = grid.pick(g.atoms, cam.ray(s.x, s.y), radius);
    ASSERT_GE(h.atom, 0);
    if (h.atom == int32_t(i)) ++self;
    EXPECT_EQ(h.atom, pick_brute_force(g.atoms, cam.ray(s.x, s.y), radius).atom);
  }
  EXPECT_GT(self, int(g.atoms.size() / 2));
}

}  // namespace
}  // namespace sx3d::render

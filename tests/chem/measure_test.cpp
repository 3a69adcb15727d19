// Distance, angle and dihedral (chem/measure.h) against values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "base/error.h"
#include "chem/edit.h"
#include "chem/measure.h"
#include "chem_test_util.h"

namespace sx3d::chem::test {
namespace {

Molecule points(std::initializer_list<Position> at) {
  Molecule mol;
  for (Position p : at) add_atom(mol, kCarbon, p);
  return mol;
}

TEST(Measure, DistanceAngleAndDihedralOfKnownPoints) {
  // 3-4-5 triangle; a right angle; a straight line.
  Molecule mol = points({{0, 0, 0}, {3, 4, 0}, {1, 0, 0}, {0, 1, 0}, {-2, 0, 0}});
  EXPECT_DOUBLE_EQ(distance(mol, 0, 1), 5.0);
  EXPECT_NEAR(angle(mol, 2, 0, 3), 90.0, 1e-12);
  EXPECT_NEAR(angle(mol, 2, 0, 4), 180.0, 1e-12);
  // cos(angle 1-0-2) = 3/5: 53.130102354 degrees.
  EXPECT_NEAR(angle(mol, 1, 0, 2), 53.13010235415598, 1e-9);
}

TEST(Measure, DihedralSignFollowsIupac) {
  // a = (1,0,0), b = origin, c = (0,0,1), d = c + (cos t, sin t, 0): the dihedral is t.
  // Seen along b->c (+z), x right, y down: a at +x turns clockwise onto d at +y: +90.
  for (double t : {90.0, -90.0, 180.0, 0.0, 60.0, -150.0}) {
    double r = t * 3.14159265358979323846 / 180;
    Molecule mol =
        points({{1, 0, 0}, {0, 0, 0}, {0, 0, 1}, {float(std::cos(r)), float(std::sin(r)), 1}});
    EXPECT_NEAR(dihedral(mol, 0, 1, 2, 3), t == -180.0 ? 180.0 : t, 1e-5) << t;
  }
}

TEST(Measure, CrambinFirstResidueByHand) {
  Molecule mol = load_file(data_dir("pdb") + "/1CRN.pdb");
  // N (17.047, 14.099, 3.625), CA (16.967, 12.784, 4.338): sqrt(0.08^2 + 1.315^2 + 0.713^2).
  EXPECT_NEAR(distance(mol, 0, 1), std::sqrt(0.0064 + 1.729225 + 0.508369), 1e-6);
}

TEST(Measure, UndefinedMeasurementsAreErrors) {
  Molecule mol = points({{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
  EXPECT_THROW(distance(mol, 0, 5), Error);
  EXPECT_THROW(angle(mol, 0, 1, 2), Error);        // 0 and 1 coincide
  EXPECT_THROW(dihedral(mol, 1, 2, 3, 4), Error);  // all on the x axis
  try {
    dihedral(mol, 0, 2, 3, 9);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "dihedral: atom 9 does not exist (the molecule has 5 atoms)");
  }
}

}  // namespace
}  // namespace sx3d::chem::test

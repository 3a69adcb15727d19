// shaderx3d edit and measure, run as a user would: the saved files read back, the measured
// values against gemmi, and every bad argument a clear error.
#include <gtest/gtest.h>

#include <cmath>

#include "chem/selection.h"
#include "chem_test_util.h"

namespace sx3d::chem::test {
namespace {

std::string cli() {
  return SHADERX3D_CLI;
}

std::string crambin() {
  return data_dir("pdb") + "/1CRN.pdb";
}

// 'path' for the shell (appended, not concatenated: GCC 12 warns wrongly on "'" + s).
std::string quoted(const std::string& path) {
  std::string s(1, '\'');
  s += path;
  s += '\'';
  return s;
}

TEST(EditCli, NoEditsSavesTheInputByteForByte) {
  for (const std::string& f : {crambin(), data_dir("pdb") + "/4HHB.pdb"}) {
    std::string out = temp_dir() + "/same.pdb";
    int status = -1;
    run(cli() + " edit '" + f + "' -o " + out, &status);
    ASSERT_EQ(status, 0);
    EXPECT_TRUE(read_input(out) == read_input(f)) << f;
  }
}

TEST(EditCli, DeleteAddMoveAndSaveInEveryFormat) {
  Molecule original = load_file(data_dir("pdb") + "/4HHB.pdb");
  size_t waters = select_atoms(original, "water").size();
  for (const char* ext : {"pdb", "cif", "cml", "sdf"}) {
    SCOPED_TRACE(ext);
    std::string out = temp_dir() + "/edited." + ext;
    int status = -1;
    std::string err = run(cli() + " edit '" + data_dir("pdb") + "/4HHB.pdb' --out " + out +
                              " --delete water --add-fragment 'methyl:chain A and resi 2 and "
                              "name CB' --add-fragment 'GLY:chain D and resi 146 and name C' "
                              "--move 'serial 1:1.5,-2.25,3' 2>&1",
                          &status);
    ASSERT_EQ(status, 0) << err;
    EXPECT_NE(err.find("deleted " + std::to_string(waters) + " atoms: water"), std::string::npos)
        << err;
    EXPECT_NE(err.find("added methyl (4 atoms) to CB LEU 2 A (serial 12)"), std::string::npos)
        << err;
    Molecule back = load_file(out);
    EXPECT_EQ(back.atoms.size(), original.atoms.size() - waters + 4 + 4);
    EXPECT_EQ(back.atoms[0].x, 1.5f);
    EXPECT_EQ(back.atoms[0].y, -2.25f);
    EXPECT_EQ(back.atoms[0].z, 3.0f);
    EXPECT_TRUE(select_atoms(back, "water").empty());
  }
  // --format when the name does not say.
  int status = -1;
  std::string sdf = run(cli() + " edit '" + crambin() + "' -o - --format sdf", &status);
  ASSERT_EQ(status, 0);
  EXPECT_NE(sdf.find(" V2000\n"), std::string::npos);
}

TEST(EditCli, BadArgumentsAreClearErrors) {
  struct Case {
    std::string args;
    int status;
    std::string message;
  };
  const std::string in = quoted(crambin());
  const std::string out = " -o " + temp_dir() + "/bad.pdb";
  const Case cases[] = {
      {in, 2, "edit: -o OUT (or --out OUT) is required"},
      {in + " -o " + temp_dir() + "/x.txt", 2, "cannot tell the format from"},
      {in + out + " --add-fragment ethyl:'serial 1'", 2,
       "--add-fragment: unknown fragment 'ethyl' (known: methyl, hydroxyl, phenyl, water, ALA"},
      {in + out + " --add-fragment methyl", 2, "--add-fragment expects NAME:ATOM"},
      {in + out + " --add-fragment 'methyl:name CA'", 1,
       "--add-fragment methyl: 'name CA' selects 46 atoms"},
      {in + out + " --delete 'chain A and'", 2, "--delete: 'chain A and': column 12"},
      {in + out + " --move 'serial 1:1,2'", 2, "--move expects ATOM:X,Y,Z"},
      {in + out + " --move 'serial 1:1,2,z'", 2, "--move: expected a number, got 'z'"},
      {in + out + " --format xyz", 2, "--format must be one of: pdb, cif, cml, sdf"},
      {in + " 'serial 1'", 2, "missing input argument"},  // measure with one atom
  };
  for (size_t i = 0; i < std::size(cases); ++i) {
    const Case& c = cases[i];
    SCOPED_TRACE(c.args);
    int status = -1;
    std::string command = i + 1 == std::size(cases) ? " measure " : " edit ";
    std::string err = run(cli() + command + c.args + " 2>&1", &status);
    EXPECT_EQ(status, c.status) << err;
    EXPECT_NE(err.find(c.message), std::string::npos) << err;
  }
}

TEST(MeasureCli, DistanceAngleAndDihedralEqualGemmi) {
  // Residue 2 of 1CRN: C of THR 1 (serial 3), N (8), CA (9), C (10).
  int status = -1;
  std::string gemmi = run(std::string(kGemmiPython) +
                          " -c \"import gemmi,math,sys; st=gemmi.read_structure(sys.argv[1]); "
                          "a=[x for r in st[0]['A'] for x in r]; p=lambda s: a[s-1].pos; "
                          "print('%.3f %.2f %.2f' % (p(8).dist(p(9)), "
                          "math.degrees(gemmi.calculate_angle(p(8),p(9),p(10))), "
                          "math.degrees(gemmi.calculate_dihedral(p(3),p(8),p(9),p(10)))))\" '" +
                          crambin() + "'");
  double d = 0, a = 0, phi = 0;
  ASSERT_EQ(std::sscanf(gemmi.c_str(), "%lf %lf %lf", &d, &a, &phi), 3) << gemmi;
  char want[64];
  std::string got = run(cli() + " measure '" + crambin() + "' 'serial 8' 'serial 9'", &status);
  ASSERT_EQ(status, 0);
  std::snprintf(want, sizeof want, "distance %.3f A\n", d);
  EXPECT_EQ(got.substr(0, got.find('\n') + 1), want);
  EXPECT_NE(got.find("  N THR 2 A (serial 8)\n"), std::string::npos) << got;
  got = run(cli() + " measure '" + crambin() + "' 'serial 8' 'serial 9' 'serial 10'");
  std::snprintf(want, sizeof want, "angle %.2f degrees\n", a);
  EXPECT_EQ(got.substr(0, got.find('\n') + 1), want);
  got = run(cli() + " measure --json '" + crambin() +
            "' 'serial 3' 'serial 8' 'resi 2 and name CA' 'resi 2 and name C'");
  std::snprintf(want, sizeof want, "{\"dihedral\": %.2f, \"atoms\": [2, 7, 8, 9]}\n", phi);
  EXPECT_EQ(got, want);
  std::string err = run(cli() + " measure '" + crambin() + "' 'name CA' 'serial 2' 2>&1", &status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(err.find("atom A: 'name CA' selects 46 atoms"), std::string::npos) << err;
}

}  // namespace
}  // namespace sx3d::chem::test

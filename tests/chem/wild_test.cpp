// PDB as written in the wild: Open Babel's six-digit serials and the CONECT records that run
// together after them, and CONECT bonds too long to be bonds. Inputs are built here.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "chem_test_util.h"

namespace sx3d::chem::test {
namespace {

std::string cli() {
  return SHADERX3D_CLI;
}

float length(const Molecule& mol, const Bond& b) {
  const Atom& x = mol.atoms[b.a];
  const Atom& y = mol.atoms[b.b];
  return std::sqrt((x.x - y.x) * (x.x - y.x) + (x.y - y.y) * (x.y - y.y) +
                   (x.z - y.z) * (x.z - y.z));
}

std::set<std::pair<uint32_t, uint32_t>> pairs(const Molecule& mol) {
  std::set<std::pair<uint32_t, uint32_t>> out;
  for (const Bond& b : mol.bonds) out.insert({b.a, b.b});
  return out;
}

// 1AON twice (the copy 250 A along x, its chains renamed), written as Open Babel's PDB
// writer writes: serials 1, 2, ... with "%5d" (so from 100000 on every later column moves one
// to the right), no TER, and a CONECT record per bonded atom, its neighbours with "%5d" (a
// double bond twice), four to a line.
struct SixDigit {
  Molecule one;      // 1AON read and perceived
  Molecule plain;    // the six-digit file without its CONECT records, read and perceived
  std::string text;  // with them
};

const SixDigit& six_digit() {
  static const SixDigit s = [] {
    SixDigit s;
    // Without 1AON's own CONECT and LINK records, so that `one` and `plain` find bonds the
    // same way.
    std::string original = read_input(data_dir("pdb") + "/1AON.pdb.gz"), kept;
    for (size_t pos = 0, end; pos < original.size(); pos = end + 1) {
      end = std::min(original.find('\n', pos), original.size());
      if (original.compare(pos, 6, "CONECT") != 0 && original.compare(pos, 6, "LINK  ") != 0)
        kept.append(original, pos, end + 1 - pos);
    }
    s.one = read_pdb(kept, "1AON.pdb");
    perceive_bonds(s.one);
    std::string atoms;
    char line[128];
    int serial = 0;
    for (int copy = 0; copy < 2; ++copy) {
      for (const Atom& a : s.one.atoms) {
        const Residue& r = s.one.residue_of(a);
        char chain = s.one.chain_of(a).name[0];
        if (copy == 1) chain = static_cast<char>(std::tolower(chain));
        char name[8];
        std::snprintf(name, sizeof name, (a.flags & kNameColumn13) ? "%-4s" : " %-3s", a.name);
        std::snprintf(line, sizeof line,
                      "%-6s%5d %-4s%c%3s %c%4d%c   %8.3f%8.3f%8.3f%6.2f%6.2f          %2s  \n",
                      a.is_het() ? "HETATM" : "ATOM", ++serial, name, a.altloc ? a.altloc : ' ',
                      r.name, chain, r.seqnum, r.icode ? r.icode : ' ',
                      static_cast<double>(a.x + (copy ? 250.0f : 0.0f)), static_cast<double>(a.y),
                      static_cast<double>(a.z), static_cast<double>(a.occupancy),
                      static_cast<double>(a.b_iso), element_info(a.element).symbol);
        atoms += line;
      }
    }
    s.plain = read_pdb(atoms, "plain.pdb");
    perceive_bonds(s.plain);
    std::vector<std::vector<int>> neighbours(s.plain.atoms.size());
    for (const Bond& b : s.plain.bonds) {
      int times = b.order == BondOrder::Double ? 2 : 1;
      for (int t = 0; t < times; ++t) {
        neighbours[b.a].push_back(static_cast<int>(b.b) + 1);
        neighbours[b.b].push_back(static_cast<int>(b.a) + 1);
      }
    }
    std::string conect;
    for (size_t i = 0; i < neighbours.size(); ++i) {
      for (size_t k = 0; k < neighbours[i].size(); k += 4) {
        std::string l = "CONECT";
        std::snprintf(line, sizeof line, "%5d", static_cast<int>(i) + 1);
        l += line;
        for (size_t j = k; j < k + 4 && j < neighbours[i].size(); ++j) {
          std::snprintf(line, sizeof line, "%5d", neighbours[i][j]);
          l += line;
        }
        l.resize(std::max<size_t>(l.size(), 72), ' ');
        conect += l + "\n";
      }
    }
    s.text = atoms + conect +
             "MASTER        0    0    0    0    0    0    0    0117740    0117768    0\nEND\n";
    return s;
  }();
  return s;
}

TEST(Wild, OpenBabelSixDigitSerialsAndRunTogetherConect) {
  const SixDigit& s = six_digit();
  ASSERT_EQ(s.plain.atoms.size(), 2 * s.one.atoms.size());
  ASSERT_GT(s.plain.atoms.size(), 100000u);
  // The file is what Open Babel writes: a shifted line and a run-together CONECT.
  EXPECT_NE(s.text.find("\nATOM  100000 "), std::string::npos);
  EXPECT_NE(s.text.find("\nCONECT100000"), std::string::npos);
  // Without CONECT: two copies 250 A apart have twice the bonds of one (118,580, as the
  // issue found on its file).
  EXPECT_EQ(s.plain.bonds.size(), 2 * s.one.bonds.size());
  EXPECT_EQ(s.plain.bonds.size(), 118580u);
  Molecule wide = read_pdb(s.text, "obabel.pdb");
  EXPECT_EQ(wide.warnings, std::vector<std::string>());
  size_t conect = wide.bonds.size();
  perceive_bonds(wide);
  EXPECT_GT(conect, 200000u);
  // Every CONECT bond read right: the same bonds as the file they were written from.
  EXPECT_EQ(wide.bonds.size(), s.plain.bonds.size());
  EXPECT_TRUE(pairs(wide) == pairs(s.plain));
  float longest = 0;
  for (const Bond& b : wide.bonds) {
    uint8_t ka = wide.residue_of(wide.atoms[b.a]).kind, kb = wide.residue_of(wide.atoms[b.b]).kind;
    if (ka == uint8_t(ResidueKind::AminoAcid) && kb == uint8_t(ResidueKind::AminoAcid))
      longest = std::max(longest, length(wide, b));
  }
  EXPECT_LT(longest, 2.6f);
  EXPECT_GT(longest, 1.3f);

  // The command line says the same, without a warning.
  std::string path = temp_dir() + "/obabel_six_digit.pdb";
  write_file(path, s.text);
  int status = -1;
  std::string out = run(cli() + " info --json '" + path + "' 2>&1", &status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("\"bonds\": " + std::to_string(2 * s.one.bonds.size()) + ","),
            std::string::npos)
      << out;
  EXPECT_EQ(out.find("warning"), std::string::npos) << out;
}

TEST(Wild, RunTogetherConectThatNamesNoAtomsIsReadPastWithAWarning) {
  const SixDigit& s = six_digit();
  // 17 digits: 100000|100001|99999 in the file above; here serials no atom has.
  std::string text = s.text + "CONECT99999989999999999\n";
  text = text.substr(0, text.find("MASTER")) + "CONECT99999989999999999\nEND\n";
  int line = 0;
  for (char c : text.substr(0, text.find("CONECT99999989999999999"))) line += c == '\n';
  Molecule wide = read_pdb(text, "obabel.pdb");
  ASSERT_EQ(wide.warnings.size(), 1u);
  EXPECT_EQ(wide.warnings[0],
            "obabel.pdb:" + std::to_string(line + 1) +
                ": CONECT record with serials run together (six-digit serials written as %5d) "
                "names atoms this file does not have; its bonds are not made");
}

TEST(Wild, ConectBondLongerThanABondIsNotMadeAndSaid) {
  std::string pdb =
      "HETATM    1  C1  LIG A   1       0.000   0.000   0.000  1.00  0.00           C\n"
      "HETATM    2  O1  LIG A   1       1.200   0.000   0.000  1.00  0.00           O\n"
      "HETATM    3  O2  LIG A   1      10.000   0.000   0.000  1.00  0.00           O\n"
      "CONECT    1    2    3\n"
      "END\n";
  Molecule mol = read_pdb(pdb, "long.pdb");
  ASSERT_EQ(mol.warnings.size(), 1u);
  EXPECT_EQ(mol.warnings[0],
            "long.pdb:4: CONECT bond 1-3 (C-O) is 10.00 A long, over the 2.42 A a bond can "
            "have; not made");
  ASSERT_EQ(mol.bonds.size(), 1u);
  EXPECT_EQ(mol.bonds[0].b, 1u);
  // The command line prints it and still reads the file.
  std::string path = temp_dir() + "/long.pdb";
  write_file(path, pdb);
  int status = -1;
  std::string out = run(cli() + " info '" + path + "' 2>&1 >/dev/null", &status);
  EXPECT_EQ(status, 0);
  EXPECT_EQ(out, "warning: " + path +
                     ":4: CONECT bond 1-3 (C-O) is 10.00 A long, over the 2.42 A a bond can "
                     "have; not made\n");
}

}  // namespace
}  // namespace sx3d::chem::test

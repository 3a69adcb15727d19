// PDB segID (columns 73-76): gemmi writes residue segments into a real file, and our reader
// finds the same segment on every residue (and the same residues, since a new segID starts
// a new residue in both); CML keeps it through a round trip.
#include <gtest/gtest.h>

#include <sstream>

#include "base/error.h"
#include "chem_test_util.h"

namespace sx3d::chem::test {
namespace {

struct SegmentFile {
  std::string pdb;
  std::vector<std::string> gemmi_segments;  // per residue of model 1, gemmi's reading
};

// 1D66 (protein + DNA, ligands, waters) with segments of 1 to 4 characters and blank ones,
// written and read back by gemmi.
const SegmentFile& segment_file() {
  static const SegmentFile s = [] {
    SegmentFile s;
    std::string dir = temp_dir();
    s.pdb = dir + "/segments.pdb";
    std::string script =
        "import sys, gemmi\n"
        "st = gemmi.read_structure(sys.argv[1])\n"
        "names = ['P1', 'SEGB', '', 'x', 'DNA']\n"
        "k = 0\n"
        "for ch in st[0]:\n"
        "    for res in ch:\n"
        "        res.segment = names[k % len(names)]\n"
        "        k += 1\n"
        "st.write_pdb(sys.argv[2])\n"
        "st2 = gemmi.read_structure(sys.argv[2])\n"
        "for ch in st2[0]:\n"
        "    for res in ch:\n"
        "        print('[' + res.segment + ']')\n";
    write_file(dir + "/segments.py", script);
    std::istringstream out(run(std::string(kGemmiPython) + " " + dir + "/segments.py '" +
                               data_dir("pdb") + "/1D66.pdb' " + s.pdb));
    std::string line;
    while (std::getline(out, line))
      if (line.size() >= 2) s.gemmi_segments.push_back(line.substr(1, line.size() - 2));
    return s;
  }();
  return s;
}

TEST(SegmentId, EveryResidueHasGemmisSegment) {
  const SegmentFile& s = segment_file();
  ASSERT_GT(s.gemmi_segments.size(), 100u) << "gemmi did not run";
  Molecule mol = load_file(s.pdb);
  ASSERT_EQ(mol.residues.size(), s.gemmi_segments.size());
  size_t non_empty = 0;
  for (size_t r = 0; r < mol.residues.size(); ++r) {
    ASSERT_EQ(mol.residues[r].segment_id(), s.gemmi_segments[r]) << "residue " << r;
    non_empty += !s.gemmi_segments[r].empty();
  }
  EXPECT_GT(non_empty, s.gemmi_segments.size() / 2);
}

TEST(SegmentId, ANewSegmentStartsANewResidue) {
  std::string pdb =
      "ATOM      1  N   GLY A   1      11.000  12.000  13.000  1.00 10.00      S1   N\n"
      "ATOM      2  CA  GLY A   1      12.000  12.000  13.000  1.00 10.00      S1   C\n"
      "ATOM      3  C   GLY A   1      13.000  12.000  13.000  1.00 10.00      S2   C\n"
      "ATOM      4  O   GLY A   1      14.000  12.000  13.000  1.00 10.00      ABCD O\n";
  Molecule mol = read_pdb(pdb, "seg.pdb");
  ASSERT_EQ(mol.residues.size(), 3u);
  EXPECT_EQ(mol.residues[0].segment_id(), "S1");
  EXPECT_EQ(mol.residues[0].atom_count(), 2u);
  EXPECT_EQ(mol.residues[1].segment_id(), "S2");
  EXPECT_EQ(mol.residues[2].segment_id(), "ABCD");
}

TEST(SegmentId, CmlKeepsIt) {
  const SegmentFile& s = segment_file();
  ASSERT_GT(s.gemmi_segments.size(), 100u) << "gemmi did not run";
  Molecule mol = load_file(s.pdb);
  std::string cml = write_cml(mol);
  EXPECT_NE(cml.find("sx:segId=\"SEGB\""), std::string::npos);
  Molecule back = read_cml(cml, "segments.cml");
  ASSERT_EQ(back.residues.size(), mol.residues.size());
  for (size_t r = 0; r < mol.residues.size(); ++r)
    ASSERT_EQ(back.residues[r].segment_id(), mol.residues[r].segment_id()) << "residue " << r;
}

TEST(SegmentId, CmlRefusesATooLongSegment) {
  std::string cml =
      "<molecule xmlns=\"http://www.xml-cml.org/schema\" xmlns:sx=\"http://shaderx3d.org/ns/pdb\">"
      "<atomArray><atom id=\"a1\" elementType=\"C\" x3=\"0\" y3=\"0\" z3=\"0\" sx:serial=\"1\" "
      "sx:name=\"CA\" sx:resName=\"GLY\" sx:resSeq=\"1\" sx:chain=\"A\" sx:segId=\"TOOLONG\"/>"
      "</atomArray></molecule>";
  try {
    read_cml(cml, "long.cml");
    FAIL() << "a 7-character segId was accepted";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("segId"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sx3d::chem::test

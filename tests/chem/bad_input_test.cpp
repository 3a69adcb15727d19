// Bad input: a ParseError naming file, line and column and what was expected; never a
// crash. Truncations of real files must either read or throw ParseError.
#include <gtest/gtest.h>

#include "base/error.h"
#include "chem_test_util.h"

namespace sx3d::chem::test {
namespace {

// Reads `bytes` as `name` and returns the error text ("" when it read).
std::string error_of(const std::string& bytes, const std::string& name) {
  try {
    Molecule mol = read_molecule(bytes, name);
    perceive_bonds(mol);
    write_cml(mol);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(BadInput, PdbNumberNamesColumnAndField) {
  std::string pdb =
      "HEADER    TEST\n"
      "ATOM      1  N   THR A   1      17.047  14.099   3.625  1.00 13.79           N\n"
      "ATOM      2  CA  THR A   1      16.967  1x.784   4.338  1.00 10.80           C\n";
  EXPECT_EQ(error_of(pdb, "bad.pdb"),
            "bad.pdb:3:39: expected a number for y in columns 39-46, found '1x.784'");
}

TEST(BadInput, PdbCoordinatePastTheFloatRange) {
  // Found by fuzz_pdb: it used to become an infinity and then undefined behaviour in the grid.
  std::string pdb =
      "ATOM      1  N   THR A   1      17.e47  14.099   3.625  1.00 13.79           N\n";
  EXPECT_EQ(error_of(pdb, "far.pdb"),
            "far.pdb:1:31: expected a number for x in columns 31-38, found '17.e47'");
}

TEST(BadInput, PdbShortLineWithoutCoordinates) {
  std::string pdb = "ATOM      1  N   THR A   1      17.047\r\n";
  EXPECT_EQ(error_of(pdb, "short.pdb"),
            "short.pdb:1:39: expected a number for y in columns 39-46, found ''");
  EXPECT_EQ(error_of("ATOM      1  N   THR\n", "s.pdb"),
            "s.pdb:1:21: expected x, y, z in columns 31-54 of this ATOM/HETATM record, the "
            "line ends at column 20");
}

TEST(BadInput, PdbSerialAndCharge) {
  EXPECT_EQ(error_of("ATOM    1x1  N   THR A   1      17.047  14.099   3.625  1.00 13.79"
                     "           N\n",
                     "s.pdb"),
            "s.pdb:1:7: expected an atom serial number (decimal or hybrid-36) in columns 7-11, "
            "found '1x1'");
  EXPECT_EQ(error_of("HETATM    1 ZN    ZN A   1      17.047  14.099   3.625  1.00 13.79"
                     "          ZNxy\n",
                     "c.pdb"),
            "c.pdb:1:79: expected a charge like '2+' or '1-' in columns 79-80, found 'xy'");
}

TEST(BadInput, PdbShortLinesAndCrlfRead) {
  // Lines that stop after z, CRLF, no element columns: all fine.
  std::string pdb =
      "ATOM      1  N   THR A   1      17.047  14.099   3.625\r\n"
      "ATOM      2 FE   HEM A   2      16.967  12.784   4.338\r\n"
      "HETATM    3 FE   HEM A   2      16.967  12.784   5.338\r\n";
  Molecule mol = read_pdb(pdb, "ok.pdb");
  ASSERT_EQ(mol.atoms.size(), 3u);
  EXPECT_EQ(mol.atoms[0].element, kNitrogen);
  EXPECT_EQ(mol.atoms[0].occupancy, 1.0f);
  EXPECT_EQ(element_info(mol.atoms[2].element).atomic_number, 26);
}

TEST(BadInput, MmcifTokenizerErrors) {
  std::string head =
      "data_x\nloop_\n_atom_site.id\n_atom_site.type_symbol\n_atom_site.label_atom_id\n"
      "_atom_site.label_comp_id\n_atom_site.Cartn_x\n_atom_site.Cartn_y\n_atom_site.Cartn_z\n";
  EXPECT_EQ(error_of(head + "1 N N ALA 1.0 2.0 3.0\n2 C CA ALA 1.5 2.x 3.0\n", "a.cif"),
            "a.cif:11:16: expected a number for _atom_site.Cartn_y, found '2.x'");
  EXPECT_EQ(error_of(head + "1 N 'N ALA 1.0 2.0 3.0\n", "q.cif"),
            "q.cif:10:5: expected a closing ' on the same line");
  EXPECT_EQ(error_of(head + "1 N\n;text\nN ALA 1.0 2.0 3.0\n", "t.cif"),
            "t.cif:11:1: expected a line starting with ';' to close this text field");
  EXPECT_EQ(error_of(head + "1 N N ALA 1.0 2.0\n", "n.cif"),
            "n.cif:11:1: expected 7 values per row in this loop of _atom_site, the last row has "
            "6");
  EXPECT_EQ(error_of("data_x\nloop_\n_atom_site.id\n_atom_site.Cartn_x\n1 2\n", "m.cif"),
            "m.cif:2:1: expected _atom_site.Cartn_y in the _atom_site loop");
  EXPECT_EQ(error_of("loop_\n_a.b\n1\n", "d.cif"),
            "d.cif:1:1: expected a data_ block header, found 'loop_'");
}

TEST(BadInput, MmcifQuotesAndTextFieldsRead) {
  std::string cif =
      "data_x\n_struct.title\n;A multi-line\ntitle\n;\n"
      "loop_\n_atom_site.id\n_atom_site.type_symbol\n_atom_site.label_atom_id\n"
      "_atom_site.label_comp_id\n_atom_site.label_alt_id\n_atom_site.Cartn_x\n"
      "_atom_site.Cartn_y\n_atom_site.Cartn_z\n"
      "1 O \"O5'\" DA . 1.0 2.0 3.0 # comment\n2 C 'C5'' DA ? 2.0 2.0 3.0\n";
  Molecule mol = read_mmcif(cif, "ok.cif");
  ASSERT_EQ(mol.atoms.size(), 2u);
  EXPECT_STREQ(mol.atoms[0].name, "O5'");
  EXPECT_STREQ(mol.atoms[1].name, "C5'");
  EXPECT_EQ(mol.atoms[1].altloc, '\0');
  EXPECT_EQ(mol.title, "A multi-line\ntitle");
}

TEST(BadInput, CmlErrors) {
  EXPECT_EQ(error_of("<cml>\n<molecule>\n<atomArray>\n  <atom id=\"a1\" x3=\"1\" y3=\"2\" "
                     "z3=\"3\"/>\n</atomArray></molecule></cml>\n",
                     "e.cml"),
            "e.cml:4:3: expected an elementType for this atom");
  EXPECT_EQ(error_of("<cml><molecule><atomArray>\n<atom id=\"a1\" elementType=\"C\" x3=\"1\" "
                     "y3=\"2q\" z3=\"3\"/>\n</atomArray></molecule></cml>\n",
                     "n.cml"),
            "n.cml:2:38: expected a number for y3, found '2q'");
  EXPECT_EQ(error_of("<molecule><atomArray><atom id=\"a1\" elementType=\"C\" x3=\"1\" y3=\"2\" "
                     "z3=\"3\"/></atomArray>\n<bondArray><bond atomRefs2=\"a1 a9\"/>"
                     "</bondArray></molecule>\n",
                     "r.cml"),
            "r.cml:2:18: expected the id of an atom of this molecule, found 'a9'");
  // Our kept PDB records name the atom count before them; past the atoms is refused (a fuzz
  // find: it read out of bounds).
  EXPECT_EQ(error_of("<cml xmlns:sx='http://shaderx3d.org/ns/pdb'><molecule>\n<sx:records>"
                     "<sx:r at='5'>END</sx:r></sx:records><atomArray><atom id='a1' "
                     "elementType='C' x3='1' y3='2' z3='3'/></atomArray></molecule></cml>\n",
                     "k.cml"),
            "k.cml:2:19: a record after atom 5, but only 1 atoms precede it");
  std::string broken = error_of("<cml>\n<molecule>\n<atomArray>\n</molecule>\n", "x.cml");
  EXPECT_EQ(broken.rfind("x.cml:", 0), 0u) << broken;
  EXPECT_NE(broken.find("expected well-formed XML"), std::string::npos) << broken;
}

TEST(BadInput, UnknownFormatAndEmpty) {
  EXPECT_EQ(error_of("hello", "what.txt"),
            "what.txt:1:1: expected a PDB, mmCIF, CML or SDF file (by its extension .pdb .ent "
            ".cif .mmcif .cml .xml .sdf .sd .mol, or by its content)");
  EXPECT_EQ(error_of("", "empty.cif"),
            "empty.cif:1:1: expected a data_ block, found the end of input");
}

// Every prefix length of small real files (in steps) reads or fails cleanly.
TEST(BadInput, TruncatedRealFilesNeverCrash) {
  for (const char* f : {"pdb/1CRN.pdb", "mmcif/1CRN.cif", "cml/caffeine.cml",
                        "cml/web3d-examples/Caffeine.xml", "cml/cs2a.cml"}) {
    std::string path = data_root() + "/" + f;
    std::string bytes = read_input(path);
    size_t step = std::max<size_t>(1, bytes.size() / 400);
    for (size_t n = 0; n < bytes.size(); n += step) {
      std::string cut = bytes.substr(0, n);
      try {
        Molecule mol = read_molecule(cut, path);
        perceive_bonds(mol);
        write_cml(mol);
      } catch (const ParseError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path + ":", 0), 0u) << e.what();
      }
    }
  }
}

}  // namespace
}  // namespace sx3d::chem::test

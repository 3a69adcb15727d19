// Hostile and odd input (issue 15): nothing is not a molecule, only exact decimals are
// coordinates, text is UTF-8 in and out, XML errors in words, odd real layouts read right.
// Every input is built here; messages and exit codes are asserted exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "base/error.h"
#include "chem/builder.h"
#include "chem_test_util.h"

namespace sx3d::chem::test {
namespace {

std::string cli() {
  return SHADERX3D_CLI;
}

// The error text of reading `bytes` as `name` ("" when it read).
std::string error_of(const std::string& bytes, const std::string& name,
                     const ReadOptions& options = {}) {
  try {
    Molecule mol = read_molecule(bytes, name, options);
    perceive_bonds(mol);
    write_cml(mol);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

std::string random_bytes(size_t n) {
  std::string out(n, '\0');
  uint32_t x = 12345;
  for (char& c : out) {
    x = x * 1664525u + 1013904223u;
    c = static_cast<char>(x >> 24);
  }
  return out;
}

const char* kCifHead =
    "data_x\nloop_\n_atom_site.id\n_atom_site.type_symbol\n_atom_site.label_atom_id\n"
    "_atom_site.label_comp_id\n_atom_site.Cartn_x\n_atom_site.Cartn_y\n_atom_site.Cartn_z\n";

std::string pdb_atom(const char* x) {
  return std::string("ATOM      1  N   THR A   1    ") + x +
         "  14.099   3.625  1.00 13.79           N\n";
}

std::string cml_atom(const char* x3) {
  return std::string("<cml><molecule><atomArray><atom id=\"a1\" elementType=\"C\" x3=\"") + x3 +
         "\" y3=\"0\" z3=\"0\"/></atomArray></molecule></cml>\n";
}

TEST(Hostile, NothingIsNotAMolecule) {
  EXPECT_EQ(error_of(random_bytes(20000), "random.pdb"),
            "random.pdb:1:1: expected ATOM or HETATM records, found none (the file is not text)");
  EXPECT_EQ(error_of("HEADER    HYDROLASE\nREMARK   1 NOTHING\nEND\n", "header.pdb"),
            "header.pdb:1:1: expected ATOM or HETATM records, found none");
  std::string sf = "data_r1abcsf\nloop_\n_refln.index_h\n_refln.index_k\n_refln.index_l\n1 2 3\n";
  EXPECT_EQ(error_of(sf, "r1abcsf.ent"),
            "r1abcsf.ent:1:1: expected ATOM or HETATM records, found none (it looks like a CIF "
            "file: it starts with a data_ block)");
  EXPECT_EQ(error_of(sf, "r1abcsf.cif"),
            "r1abcsf.cif:1:1: expected an _atom_site loop in the first data block, found none (a "
            "structure-factor file: its _refln loop lists reflections, not atoms)");
  EXPECT_EQ(error_of(kCifHead, "rows.cif"),
            "rows.cif:1:1: expected rows in the _atom_site loop, found none");
  EXPECT_EQ(error_of("<cml><molecule><atomArray/></molecule></cml>", "e.cml"),
            "e.cml:1:1: expected atoms in the <atomArray>, found none");
  EXPECT_EQ(error_of("x\n  prog\n\n  0  0  0  0  0  0  0  0  0  0999 V2000\nM  END\n", "z.mol"),
            "z.mol:1:1: expected atoms in the molfile's atom block, found none (its counts line "
            "says 0)");
  ReadOptions third;
  third.model = 3;
  EXPECT_EQ(error_of(pdb_atom("  17.047"), "one.pdb", third),
            "one.pdb:1:1: expected model 3, found no model of that number (1 model in the file)");

  // The command line: exit 1, the reason, and no output (pdb2cml wrote ill-formed XML).
  std::string path = temp_dir() + "/random.pdb";
  write_file(path, random_bytes(20000));
  int status = -1;
  std::string out = run(cli() + " pdb2cml '" + path + "' 2>/dev/null", &status);
  EXPECT_EQ(status, 1);
  EXPECT_EQ(out, "");
  std::string err = run(cli() + " info '" + path + "' 2>&1", &status);
  EXPECT_EQ(status, 1);
  EXPECT_EQ(err, "shaderx3d info: " + path +
                     ":1:1: expected ATOM or HETATM records, found none (the file is not text)\n");
}

TEST(Hostile, OnlyExactDecimalsAreCoordinates) {
  for (const char* x : {"  0x1p10", "     inf", "     nan", "    -inf", "  0x10.0", "infinity"})
    EXPECT_EQ(error_of(pdb_atom(x), "x.pdb"),
              std::string("x.pdb:1:31: expected a number for x in columns 31-38, found '") +
                  detail::trim(x).data() + "'")
        << x;
  EXPECT_EQ(error_of(pdb_atom("  3.4e38"), "x.pdb"),
            "x.pdb:1:31: expected x within 1e6 A of the origin, found '3.4e38'");
  EXPECT_EQ(error_of(pdb_atom("  1.5e+2"), "x.pdb"), "");  // an exponent is a decimal
  EXPECT_EQ(error_of(std::string(kCifHead) + "1 N N ALA nan 2.0 3.0\n", "n.cif"),
            "n.cif:10:11: expected a number for _atom_site.Cartn_x, found 'nan'");
  EXPECT_EQ(error_of(std::string(kCifHead) + "1 N N ALA 0x1p3 2.0 3.0\n", "n.cif"),
            "n.cif:10:11: expected a number for _atom_site.Cartn_x, found '0x1p3'");
  EXPECT_EQ(error_of(std::string(kCifHead) + "1 N N ALA 1.0 2.0 -3.4e38\n", "n.cif"),
            "n.cif:10:19: expected _atom_site.Cartn_z within 1e6 A of the origin, found "
            "'-3.4e38'");
  EXPECT_EQ(error_of(cml_atom("0x1p3"), "h.cml"),
            "h.cml:1:57: expected a number for x3, found "
            "'0x1p3'");
  EXPECT_EQ(error_of(cml_atom("inf"), "h.cml"),
            "h.cml:1:57: expected a number for x3, found 'inf'");
  EXPECT_EQ(error_of(cml_atom("1e30"), "h.cml"),
            "h.cml:1:57: expected x3 within 1e6 A of the origin, found '1e30'");
  EXPECT_EQ(error_of("x\n  prog\n\n  1  0  0  0  0  0  0  0  0  0999 V2000\n"
                     "    3.4e38    0.0000    0.0000 C   0  0  0  0  0  0  0  0  0  0  0  0\n"
                     "M  END\n",
                     "big.mol"),
            "big.mol:5:1: expected x coordinate within 1e6 A of the origin, found '3.4e38'");
  for (const char* s : {"1", "-1.5", "+.5", "2.", "1e-3", "1E+30", "007"})
    EXPECT_TRUE(detail::is_decimal(s)) << s;
  for (const char* s : {"", ".", "-", "e3", "1e", "0x1p3", "inf", "nan", "1.2.3", "1e3.5", "1 "})
    EXPECT_FALSE(detail::is_decimal(s)) << s;
}

// xmllint's verdict on a file: "" when well-formed.
std::string xmllint(const std::string& path) {
  int status = -1;
  std::string out = run("xmllint --noout '" + path + "' 2>&1", &status);
  return status == 0 ? "" : out;
}

TEST(Hostile, BytesThatAreNotUtf8AreLatin1AndCmlIsUtf8) {
  // 0xC5 is Latin-1 "Å" (old files write Angstrom so); 0x01 is no character XML can hold.
  std::string pdb =
      "TITLE     STRUCTURE AT 1.8 \xC5 RESOLUTION\n"
      "REMARK   2 RESOLUTION. 1.80 \xC5NGSTROMS.\n"
      "REMARK   3 A CONTROL \x01 BYTE\n"
      "REMARK   4 ALREADY UTF-8: \xC3\x85\n"
      "HETATM    1 C\xE9   LIG A   1      17.047  14.099   3.625  1.00 13.79           C\n";
  Molecule mol = read_pdb(pdb, "latin1.pdb");
  EXPECT_EQ(mol.warnings,
            (std::vector<std::string>{
                "latin1.pdb:1: a byte that is not UTF-8 (0xC5 at column 28) and any like it read "
                "as Latin-1 characters",
                "latin1.pdb:2: a byte that is not UTF-8 (0xC5 at column 29) and any like it read "
                "as Latin-1 characters",
                "latin1.pdb:3: a control character (0x01 at column 22) and any like it replaced "
                "by U+FFFD: XML cannot hold them"}));
  EXPECT_EQ(mol.title, "STRUCTURE AT 1.8 \xC3\x85 RESOLUTION");
  EXPECT_EQ(mol.kept_line(mol.kept[1]), "REMARK   2 RESOLUTION. 1.80 \xC3\x85NGSTROMS.");
  EXPECT_EQ(mol.kept_line(mol.kept[2]), "REMARK   3 A CONTROL \xEF\xBF\xBD BYTE");
  EXPECT_EQ(mol.kept_line(mol.kept[3]), "REMARK   4 ALREADY UTF-8: \xC3\x85");
  std::string cml = write_cml(mol);
  EXPECT_NE(cml.find("sx:name=\"C\xC3\xA9\""), std::string::npos);  // the name's é
  std::string path = temp_dir() + "/latin1.cml";
  write_file(path, cml);
  EXPECT_EQ(xmllint(path), "");
  // Through the command line: the same, the warnings on stderr.
  std::string in = temp_dir() + "/latin1.pdb";
  write_file(in, pdb);
  int status = -1;
  std::string err = run(cli() + " pdb2cml '" + in + "' -o '" + path + "' 2>&1", &status);
  EXPECT_EQ(status, 0) << err;
  EXPECT_EQ(xmllint(path), "");
  EXPECT_NE(err.find("warning: " + in + ":1: a byte that is not UTF-8"), std::string::npos) << err;
  // mmCIF: the title likewise.
  std::string cif = std::string("data_x\n_struct.title 'Caf\xE9 structure'\n") +
                    std::string(kCifHead).substr(7) + "1 N N ALA 1.0 2.0 3.0\n";
  Molecule m2 = read_mmcif(cif, "latin1.cif");
  EXPECT_EQ(m2.title, "Caf\xC3\xA9 structure");
  EXPECT_EQ(m2.warnings, std::vector<std::string>{"latin1.cif:2: a byte that is not UTF-8 (0xE9 "
                                                  "at column 4) and any like it read as Latin-1 "
                                                  "characters"});
}

TEST(Hostile, CmlXmlErrorsInWordsWithLineAndColumn) {
  EXPECT_EQ(error_of("<cml>\n<molecule>\n<atomArray>\n</molecule>\n", "x.cml"),
            "x.cml:4:1: expected well-formed XML: </molecule> where </atomArray> was expected "
            "(<atomArray> opened at line 3, column 1)");
  EXPECT_EQ(error_of("<cml>\n <molecule>\n", "cut.cml"),
            "cut.cml:3:1: expected well-formed XML: the text ends inside <molecule> (opened at "
            "line 2, column 2): the file is cut short, or an end tag is missing");
  EXPECT_EQ(error_of("<cml><!-- open\n", "c.cml"),
            "c.cml:1:6: expected well-formed XML: a comment (<!--) not closed by '-->'");
  // Depth: refused at the 101st level, in words, with no recursion to overflow.
  std::string deep;
  for (int i = 0; i < 100000; ++i) deep += "<a>";
  EXPECT_EQ(error_of(deep, "deep.cml"),
            "deep.cml:1:301: expected well-formed XML: elements nested deeper than 100 levels (a "
            "CML file needs four)");
}

TEST(Hostile, OneAtomPerNameAfterAltlocSelection) {
  // Biopython's disordered.pdb: ARG 27 has CZ without altloc and CZ B; B is chosen.
  std::string pdb =
      "ATOM      1  NE BARG A  27      11.500  10.000  10.000  0.50 10.00           N\n"
      "ATOM      2  NE AARG A  27      11.000  10.000  10.000  0.40 10.00           N\n"
      "ATOM      3  CZ  ARG A  27      12.800  10.000  10.000  1.00 10.00           C\n"
      "ATOM      4  CZ BARG A  27      12.700  10.300  10.000  0.50 10.00           C\n"
      "ATOM      5  O   HOH A  28       1.000   1.000   1.000  1.00 10.00           O\n";
  Molecule mol = read_pdb(pdb, "disordered.pdb");
  ASSERT_EQ(mol.atoms.size(), 3u);
  EXPECT_STREQ(mol.atoms[0].name, "NE");
  EXPECT_EQ(mol.atoms[0].altloc, 'B');
  EXPECT_STREQ(mol.atoms[1].name, "CZ");
  EXPECT_EQ(mol.atoms[1].serial, 3);  // the first of the two, as gemmi keeps
  ReadOptions all;
  all.all_altlocs = true;
  EXPECT_EQ(read_pdb(pdb, "disordered.pdb", all).atoms.size(), 5u);
}

TEST(Hostile, OldStyleIdInColumns73To80IsIgnored) {
  std::string pdb =
      "HEADER    HYDROLASE                               01-JAN-92   1GDR      1GDR   2\n"
      "ATOM      1  N   ALA     1      11.104   6.134  -6.504  1.00  0.00      1GDR   3\n"
      "ATOM      2  CA  ALA     1      11.639   6.071  -5.147  1.00  0.00      1GDR   4\n"
      "ATOM      3  C   ALA     1      10.500   5.500  -4.300  1.00  0.00      1GDR  10\n";
  Molecule mol = read_pdb(pdb, "pdb1gdr.ent");
  ASSERT_EQ(mol.atoms.size(), 3u);
  EXPECT_EQ(mol.residues.size(), 1u);
  EXPECT_EQ(mol.residues[0].segment_id(), "");
  EXPECT_EQ(mol.atoms[1].element, kCarbon);
  EXPECT_EQ(mol.atoms[2].charge, 0);
  EXPECT_EQ(mol.warnings,
            std::vector<std::string>{"pdb1gdr.ent:2: columns 73-80 hold '1GDR   3', an old-style "
                                     "ID and line number, not a segID, element and charge: they "
                                     "are ignored in this file"});
  // Letters there are still a bad charge.
  EXPECT_EQ(error_of("HETATM    1 ZN    ZN A   1      17.047  14.099   3.625  1.00 13.79"
                     "          ZNxy\n",
                     "c.pdb"),
            "c.pdb:1:79: expected a charge like '2+' or '1-' in columns 79-80, found 'xy'");
}

TEST(Hostile, InfoCountsChainsByIdAndSegmentsApart) {
  // 1A8O's layout: one chain ID, its polymer and then its waters after a TER.
  std::string pdb =
      "ATOM      1  N   ALA A   1      11.104   6.134  -6.504  1.00  0.00           N\n"
      "ATOM      2  CA  ALA A   1      11.639   6.071  -5.147  1.00  0.00           C\n"
      "TER       3      ALA A   1\n"
      "HETATM    4  O   HOH A 101      20.000   6.000  -6.000  1.00  0.00           O\n";
  std::string path = temp_dir() + "/one_chain.pdb";
  write_file(path, pdb);
  int status = -1;
  std::string json = run(cli() + " info --json '" + path + "'", &status);
  EXPECT_EQ(status, 0);
  EXPECT_NE(json.find("\"chains\": 1, \"segments\": 2,"), std::string::npos) << json;
  std::string text = run(cli() + " info '" + path + "'", &status);
  EXPECT_NE(text.find("chains      1 by chain ID (2 segments: a chain's polymer, ligands and "
                      "waters may be separate)\n"),
            std::string::npos)
      << text;
}

TEST(Hostile, SmallMoleculeCifIsReadAsAMolecule) {
  // Urea as the COD writes it: DDL1 names, standard uncertainties, fractional coordinates.
  std::string cif =
      "data_urea\n_chemical_name_systematic urea\n_symmetry_space_group_name_H-M 'P -4 21 m'\n"
      "_cell_length_a 5.565(1)\n_cell_length_b 5.565(1)\n_cell_length_c 4.684(1)\n"
      "_cell_angle_alpha 90\n_cell_angle_beta 90\n_cell_angle_gamma 90\n"
      "loop_\n_symmetry_equiv_pos_as_xyz\nx,y,z\n-x,-y,z\ny,-x,-z\n-y,x,-z\n1/2-x,1/2+y,-z\n"
      "1/2+x,1/2-y,-z\n1/2-y,1/2-x,z\n1/2+y,1/2+x,z\n"
      "loop_\n_atom_site_label\n_atom_site_type_symbol\n_atom_site_fract_x\n"
      "_atom_site_fract_y\n_atom_site_fract_z\n_atom_site_U_iso_or_equiv\n"
      "C1 C 0.0000 0.5000 0.3260(3) 0.0150\nO1 O 0.0000 0.5000 0.5953(2) 0.0200\n"
      "N1 N 0.1459(2) 0.6459(2) 0.1766(2) 0.0230\n"
      "loop_\n_geom_bond_atom_site_label_1\n_geom_bond_atom_site_label_2\n"
      "_geom_bond_distance\nC1 O1 1.261(3)\n";
  Molecule mol = load_molecule(cif, "urea.cif");
  ASSERT_EQ(mol.atoms.size(), 3u);
  EXPECT_EQ(mol.title, "urea");
  EXPECT_STREQ(mol.cell.space_group, "P -4 21 m");
  EXPECT_EQ(mol.atoms[1].element, kOxygen);
  EXPECT_NEAR(mol.atoms[1].z - mol.atoms[0].z, 1.261f, 0.002f);  // C=O along c
  EXPECT_NEAR(mol.atoms[2].x, 0.1459f * 5.565f, 1e-4f);
  EXPECT_NEAR(mol.atoms[0].b_iso, 0.0150f * 78.9568f, 1e-3f);
  EXPECT_EQ(mol.bonds.size(), 2u);  // C-O, C-N
  EXPECT_EQ(mol.warnings, std::vector<std::string>{"urea.cif: a small-molecule CIF: its "
                                                   "asymmetric unit is read, the 8 symmetry "
                                                   "operations of P -4 21 m are not applied"});
}

// Metal links: 1AON's Mg-O links are CONECT records in the PDB file and metalc rows of
// _struct_conn in the mmCIF file; both give the same bonds.
TEST(Hostile, MetalLinksAreTheSameFromPdbAndMmcif) {
  auto metal_bonds = [](const Molecule& mol) {
    std::set<std::string> out;
    for (const Bond& b : mol.bonds) {
      const Atom* x = &mol.atoms[b.a];
      const Atom* y = &mol.atoms[b.b];
      if (y->element == 12) std::swap(x, y);  // Mg first
      if (x->element != 12) continue;
      auto label = [&](const Atom& a) {
        const Residue& r = mol.residue_of(a);
        return std::string(mol.chain_of(a).name) + "/" + r.name + std::to_string(r.seqnum) + "/" +
               a.name;
      };
      out.insert(label(*x) + "-" + label(*y));
    }
    return out;
  };
  Molecule from_pdb = load_file(data_dir("pdb") + "/1AON.pdb.gz");
  EXPECT_EQ(from_pdb.warnings, std::vector<std::string>());  // Mg-O CONECT up to 3.11 A: bonds
  std::set<std::string> pdb = metal_bonds(from_pdb);
  std::set<std::string> cif = metal_bonds(load_file(data_dir("mmcif") + "/1AON.cif.gz"));
  EXPECT_GT(pdb.size(), 0u);
  EXPECT_EQ(pdb, cif);
}

}  // namespace
}  // namespace sx3d::chem::test

// SD files and molfiles (chem/sdf.cpp): every SD file of tests/data read with Open Babel's
// atom and bond counts record by record; orders and M  CHG charges as the files state them;
// V3000, as Open Babel writes it, reads as the V2000 it came from; bad input is an error with
// line and column.
#include <gtest/gtest.h>

#include <sstream>

#include "base/error.h"
#include "chem_test_util.h"

namespace sx3d::chem::test {
namespace {

ReadOptions all_records() {
  ReadOptions o;
  o.model = kAllModels;
  return o;
}

size_t atoms_of_model(const Molecule& mol, size_t m) {
  const Model& model = mol.models[m];
  return mol.residues[mol.chains[model.chain_end - 1].residue_end - 1].atom_end -
         mol.residues[mol.chains[model.chain_begin].residue_begin].atom_begin;
}

TEST(Sdf, EveryRecordHasOpenBabelsAtomsAndBonds) {
  std::vector<std::string> files = data_files("sdf");
  ASSERT_FALSE(files.empty());
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    Molecule mol = load_file(f, all_records());
    EXPECT_EQ(mol.format, Format::Sdf);
    std::istringstream ob(run("obabel -isdf '" + f + "' -otxt --append 'atoms bonds' 2>/dev/null"));
    std::string title;
    size_t atoms = 0, bonds = 0, records = 0, total_bonds = 0;
    while (ob >> title >> atoms >> bonds) {
      ASSERT_LT(records, mol.models.size());
      EXPECT_EQ(atoms_of_model(mol, records), atoms) << "record " << records + 1;
      total_bonds += bonds;
      ++records;
    }
    EXPECT_EQ(records, mol.models.size());
    EXPECT_EQ(mol.bonds.size(), total_bonds);
    for (const Bond& b : mol.bonds) EXPECT_EQ(b.source, BondSource::File);
    // The first record alone by default, as the first model of a PDB file.
    EXPECT_EQ(load_file(f).models.size(), 1u);
  }
}

TEST(Sdf, OrdersAndChargesAsTheFileStatesThem) {
  Molecule caffeine = load_file(data_dir("sdf") + "/caffeine.sdf");
  size_t doubles = 0;
  for (const Bond& b : caffeine.bonds) doubles += b.order == BondOrder::Double;
  EXPECT_EQ(doubles, 4u);  // two C=O, C=N and C=C of the Kekule structure PubChem gives
  EXPECT_STREQ(caffeine.atoms[0].name, "O1");
  EXPECT_STREQ(caffeine.atoms[2].name, "N1");
  EXPECT_STREQ(caffeine.residues[0].name, "UNL");
  EXPECT_EQ(caffeine.title, "2519");
  // pubchem3.sdf record 1: "M  CHG  2   2  -1   5   1".
  Molecule first = load_file(data_dir("sdf") + "/pubchem3.sdf");
  for (size_t i = 0; i < first.atoms.size(); ++i)
    EXPECT_EQ(first.atoms[i].charge, i == 1 ? -1 : i == 4 ? 1 : 0) << i;
}

TEST(Sdf, V3000FromOpenBabelReadsAsTheV2000ItCameFrom) {
  std::string path = temp_dir() + "/caffeine_v3000.mol";
  write_file(path,
             run("obabel -isdf '" + data_dir("sdf") + "/caffeine.sdf' -omol -x3 2>/dev/null"));
  ASSERT_NE(read_input(path).find("V3000"), std::string::npos);
  Molecule v2 = load_file(data_dir("sdf") + "/caffeine.sdf");
  Molecule v3 = load_file(path);
  ASSERT_EQ(v3.atoms.size(), v2.atoms.size());
  ASSERT_EQ(v3.bonds.size(), v2.bonds.size());
  for (size_t i = 0; i < v2.atoms.size(); ++i) {
    EXPECT_EQ(v3.atoms[i].element, v2.atoms[i].element);
    EXPECT_NEAR(v3.atoms[i].x, v2.atoms[i].x, 1e-4);
    EXPECT_NEAR(v3.atoms[i].y, v2.atoms[i].y, 1e-4);
    EXPECT_EQ(v3.atoms[i].charge, v2.atoms[i].charge);
  }
  for (size_t i = 0; i < v2.bonds.size(); ++i) {
    EXPECT_EQ(v3.bonds[i].a, v2.bonds[i].a);
    EXPECT_EQ(v3.bonds[i].b, v2.bonds[i].b);
    EXPECT_EQ(v3.bonds[i].order, v2.bonds[i].order);
  }
}

TEST(Sdf, V3000ContinuationLinesChargesAndOtherBlocks) {
  const std::string text =
      "acetate\n  hand-written\n\n  0  0  0     0  0            999 V3000\n"
      "M  V30 BEGIN CTAB\nM  V30 COUNTS 4 3 0 0 0\nM  V30 BEGIN ATOM\n"
      "M  V30 1 C 0 0 0 0\nM  V30 2 C 1.5 0 0 0\nM  V30 3 O 2.2 1.1 0 0\n"
      "M  V30 4 O 2.2 -1.1 -\nM  V30 0 0 CHG=-1\n"  // a line continued with '-'
      "M  V30 END ATOM\nM  V30 BEGIN BOND\nM  V30 1 1 1 2\nM  V30 2 2 2 3\nM  V30 3 1 2 4\n"
      "M  V30 END BOND\nM  V30 BEGIN SGROUP\nM  V30 1 SUP 0 ATOMS=(1 1)\nM  V30 END SGROUP\n"
      "M  V30 END CTAB\nM  END\n$$$$\n";
  Molecule mol = read_sdf(text, "acetate.mol");
  ASSERT_EQ(mol.atoms.size(), 4u);
  ASSERT_EQ(mol.bonds.size(), 3u);
  EXPECT_EQ(mol.atoms[3].charge, -1);
  EXPECT_EQ(mol.atoms[3].z, 0.0f);
  EXPECT_EQ(mol.bonds[1].order, BondOrder::Double);
  EXPECT_EQ(mol.title, "acetate");
}

TEST(Sdf, ThroughCmlNothingIsLost) {
  Molecule mol = load_file(data_dir("sdf") + "/pubchem3.sdf", all_records());
  Molecule back = read_cml(write_cml(mol), "back.cml", all_records());
  ASSERT_EQ(back.atoms.size(), mol.atoms.size());
  EXPECT_EQ(back.bonds.size(), mol.bonds.size());
  EXPECT_EQ(back.models.size(), mol.models.size());
  for (size_t i = 0; i < mol.atoms.size(); ++i)
    EXPECT_EQ(back.atoms[i].charge, mol.atoms[i].charge);
}

// The error of reading `text`: "line:column" and whether the message holds `says`.
void expect_error(const std::string& text, int line, int column, const std::string& says) {
  try {
    read_sdf(text, "bad.sdf");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const sx3d::ParseError& e) {
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_EQ(e.where().column, column) << e.what();
    EXPECT_NE(e.message().find(says), std::string::npos) << e.what();
  }
}

TEST(Sdf, BadInputIsAnErrorWithLineAndColumn) {
  const std::string head = "water\n  test\n\n";
  const std::string counts = "  3  2  0  0  0  0  0  0  0  0999 V2000\n";
  const std::string atoms =
      "    0.0000    0.0000    0.0000 O   0  0  0  0  0  0  0  0  0  0  0  0\n"
      "    0.9572    0.0000    0.0000 H   0  0  0  0  0  0  0  0  0  0  0  0\n"
      "   -0.2400    0.9266    0.0000 H   0  0  0  0  0  0  0  0  0  0  0  0\n";
  const std::string bonds = "  1  2  1  0\n  1  3  1  0\n";
  Molecule ok = read_sdf(head + counts + atoms + bonds + "M  END\n", "water.mol");
  EXPECT_EQ(ok.atoms.size(), 3u);
  EXPECT_EQ(ok.bonds.size(), 2u);
  expect_error(head + " 3\n", 4, 1, "counts line");
  expect_error(head + counts + atoms.substr(0, 70), 6, 1, "ends before the last atom");
  std::string bad_x = atoms;
  bad_x[6] = 'x';
  expect_error(head + counts + bad_x + bonds, 5, 1, "x coordinate");
  expect_error(head + counts + atoms + "  1  9  1  0\n", 8, 1, "atoms 1 to 3");
  expect_error(head + counts + atoms + bonds + "M  CHG  1   7   1\nM  END\n", 10, 10,
               "M  CHG names atom 7");
  expect_error("", 1, 1, "expected a molfile");
}

}  // namespace
}  // namespace sx3d::chem::test

namespace sx3d::chem::test {
namespace {

TEST(ModelsInFile, EveryReaderCountsWhatItDidNotRead) {
  // Counted from the text here: MODEL records, $$$$ lines of a file whose every record ends so.
  std::string nmr = read_input(data_dir("pdb") + "/1LVZ.pdb");
  size_t models = 0;
  for (size_t at = nmr.find("\nMODEL "); at != std::string::npos; at = nmr.find("\nMODEL ", at + 1))
    ++models;
  ASSERT_GT(models, 1u);
  EXPECT_EQ(load_file(data_dir("pdb") + "/1LVZ.pdb").models_in_file, models);
  std::string sd = read_input(data_dir("sdf") + "/pubchem3.sdf");
  size_t records = 0;
  for (size_t at = sd.find("$$$$"); at != std::string::npos; at = sd.find("$$$$", at + 1))
    ++records;
  EXPECT_EQ(load_file(data_dir("sdf") + "/pubchem3.sdf").models_in_file, records);
  EXPECT_EQ(load_file(data_dir("pdb") + "/1CRN.pdb").models_in_file, 0u);  // no MODEL records
  // The last record without its $$$$ still counts.
  std::string cut = sd.substr(0, sd.rfind("$$$$"));
  EXPECT_EQ(read_sdf(cut, "cut.sdf").models_in_file, records);
}

}  // namespace
}  // namespace sx3d::chem::test

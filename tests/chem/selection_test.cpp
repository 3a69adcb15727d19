// The selection language (chem/selection.h): counts against gemmi's on every PDB and mmCIF
// file of tests/data, the grammar's classes and operators on 1CRN and 4HHB, and errors that
// name their column.
#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "chem/chem_test_util.h"
#include "chem/selection.h"

namespace sx3d::chem {
namespace {

using test::data_dir;
using test::data_files;
using test::kGemmiPython;
using test::load_file;
using test::run;
using test::temp_dir;
using test::write_file;

// gemmi's counts for the same queries, written with gemmi's own model (first model,
// alternative conformations removed, as our reader keeps one) and, for "within", gemmi's
// NeighborSearch without a unit cell (no symmetry mates: a selection is of the file's atoms).
const char* kGemmiQueries = R"(
import sys, gemmi
st = gemmi.read_structure(sys.argv[1])
st.remove_alternative_conformations()
model = st[0]
atoms = [(ch, res, at) for ch in model for res in ch for at in res]
def count(f): return sum(1 for ch, res, at in atoms if f(ch, res, at))
out = {
  'element C': count(lambda c, r, a: a.element.name == 'C'),
  'element N O S': count(lambda c, r, a: a.element.name in ('N', 'O', 'S')),
  'name CA': count(lambda c, r, a: a.name == 'CA'),
  'resname HOH': count(lambda c, r, a: r.name == 'HOH'),
  'water': count(lambda c, r, a: r.is_water()),
  'chain A': count(lambda c, r, a: c.name == 'A'),
  'resi 10-20': count(lambda c, r, a: 10 <= r.seqid.num <= 20),
  'hydrogen': count(lambda c, r, a: a.is_hydrogen()),
  'not water and not hydrogen': count(lambda c, r, a: not r.is_water() and not a.is_hydrogen()),
  'chain A and resi 1-50 or element S': count(
      lambda c, r, a: (c.name == 'A' and 1 <= r.seqid.num <= 50) or a.element.name == 'S'),
}
ns = gemmi.NeighborSearch(model, gemmi.UnitCell(), 5).populate()
near = set()
for ci, ch in enumerate(model):
  for ri, res in enumerate(ch):
    if res.name != 'HEM': continue
    for ai, at in enumerate(res):
      near.add((ci, ri, ai))
      for m in ns.find_atoms(at.pos, '\0', radius=5):
        if m.to_cra(model).atom.pos.dist(at.pos) <= 5:
          near.add((m.chain_idx, m.residue_idx, m.atom_idx))
out['within 5 of resname HEM'] = len(near)
for k, v in out.items(): print(k + '\t' + str(v))
)";

std::map<std::string, size_t> gemmi_counts(const std::string& path) {
  std::string script = temp_dir() + "/gemmi_select.py";
  write_file(script, kGemmiQueries);
  int status = -1;
  std::string out = run(std::string(kGemmiPython) + " " + script + " '" + path + "'", &status);
  EXPECT_EQ(status, 0) << out;
  std::map<std::string, size_t> counts;
  std::istringstream lines(out);
  std::string line;
  while (std::getline(lines, line)) {
    size_t tab = line.find('\t');
    if (tab != std::string::npos) counts[line.substr(0, tab)] = std::stoul(line.substr(tab + 1));
  }
  return counts;
}

TEST(Selection, CountsEqualGemmisOnEveryPdbAndMmcifFile) {
  std::vector<std::string> files = data_files("pdb");
  for (const std::string& f : data_files("mmcif")) files.push_back(f);
  ASSERT_GE(files.size(), 10u);
  for (const std::string& path : files) {
    SCOPED_TRACE(path);
    std::map<std::string, size_t> expected = gemmi_counts(path);
    ASSERT_EQ(expected.size(), 11u);
    Molecule mol = load_file(path);
    for (const auto& [query, count] : expected)
      EXPECT_EQ(select_atoms(mol, query).size(), count) << query;
  }
}

class OnCrambin : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { mol_ = new Molecule(load_file(data_dir("pdb") + "/1CRN.pdb")); }
  static void TearDownTestSuite() { delete mol_; }
  static size_t count(const std::string& q) { return select_atoms(*mol_, q).size(); }
  static Molecule* mol_;
};
Molecule* OnCrambin::mol_ = nullptr;

TEST_F(OnCrambin, ClassesAndOperators) {
  size_t all = mol_->atoms.size();
  EXPECT_EQ(count("all"), all);
  EXPECT_EQ(count("none"), 0u);
  EXPECT_EQ(count("protein"), all);  // crambin has no waters or ligands in this file
  EXPECT_EQ(count("water or ligand or nucleic"), 0u);
  // 46 residues: N CA C O each, and the C-terminal OXT.
  EXPECT_EQ(count("backbone"), 46u * 4 + count("name OXT"));
  EXPECT_EQ(count("sidechain"), all - count("backbone"));
  EXPECT_EQ(count("not protein"), 0u);
  EXPECT_EQ(count("NOT Protein OR Name CA"), 46u);  // words are case-insensitive
  EXPECT_EQ(count("name CA and resi 1-10"), 10u);
  EXPECT_EQ(count("name CA and (resi 1-10 or resi 20:22)"), 13u);
  EXPECT_EQ(count("name CA and not resi 2-46"), 1u);
  EXPECT_EQ(count("resname CYS and name SG"), 6u);
  EXPECT_EQ(count("serial 1-10 20"), 11u);
  EXPECT_EQ(count("model 1"), all);
  EXPECT_EQ(count("model 2"), 0u);
  EXPECT_EQ(count("element s"), 6u);
  // The three disulfides: each SG is bonded to the other SG and its CB.
  EXPECT_EQ(count("bonded to (resname CYS and name SG)"), 12u);
  EXPECT_EQ(count("name SG and bonded to name SG"), 6u);
  EXPECT_EQ(count("same residue as name SG"), 6u * 6);  // CYS has 6 heavy atoms
  EXPECT_EQ(count("within 0 of name SG"), 6u);
}

TEST_F(OnCrambin, WithinIsADistanceAndIncludesTheCentre) {
  // Brute force over the molecule, against the grid.
  std::vector<uint32_t> centre = select_atoms(*mol_, "resi 10");
  for (float d : {0.5f, 1.6f, 3.0f, 7.5f}) {
    size_t expected = 0;
    for (const Atom& a : mol_->atoms) {
      bool near = false;
      for (uint32_t i : centre) {
        const Atom& b = mol_->atoms[i];
        float dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
        near |= dx * dx + dy * dy + dz * dz <= d * d;
      }
      expected += near;
    }
    EXPECT_EQ(count("within " + std::to_string(d) + " of resi 10"), expected) << d;
  }
}

TEST(Selection, InsertionCodesAndNegativeNumbers) {
  // 1ORC numbers its insertion 56A-56E; resi 56 takes them all, 56A only its own.
  Molecule mol = load_file(data_dir("pdb") + "/1ORC.pdb");
  size_t all56 = 0, a56 = 0;
  for (const Residue& r : mol.residues) {
    if (r.seqnum != 56) continue;
    all56 += r.atom_count();
    if (r.icode == 'A') a56 += r.atom_count();
  }
  ASSERT_GT(a56, 0u);
  EXPECT_EQ(select_atoms(mol, "resi 56").size(), all56);
  EXPECT_EQ(select_atoms(mol, "resi 56A").size(), a56);
  EXPECT_EQ(select_atoms(mol, "resi 56a").size(), 0u);  // insertion codes as written
  EXPECT_EQ(select_atoms(mol, "resi -5:0").size(), 0u);
}

std::string error_of(const std::string& query) {
  try {
    parse_selection(query);
  } catch (const SelectionError& e) {
    return e.what();
  }
  return "parsed";
}

TEST(Selection, ErrorsNameTheColumnAndWhatWasExpected) {
  EXPECT_EQ(error_of(""), "column 1: expected a selection, found nothing (try 'all')");
  EXPECT_EQ(error_of("chain"), "column 6: expected a value after 'chain', found the end");
  EXPECT_EQ(error_of("protein and"),
            "column 12: expected a selection (a keyword such as 'protein', 'chain A', or '('), "
            "found the end");
  EXPECT_EQ(error_of("(protein or water"),
            "column 18: expected ')' to close the '(' at column 1, found the end");
  EXPECT_EQ(error_of("protein water"), "column 9: expected 'and', 'or' or the end, found 'water'");
  EXPECT_EQ(error_of("elephant"),
            "column 1: expected a selection keyword (all, protein, water, element, name, "
            "resname, resi, chain, ...), found 'elephant'");
  EXPECT_EQ(error_of("element C Qq"), "column 11: expected an element symbol, found 'Qq'");
  EXPECT_EQ(error_of("resi 20-10"),
            "column 6: expected a residue number (52, 52A) or a range such as 10-20, found "
            "'20-10'");
  EXPECT_EQ(error_of("serial x"),
            "column 8: expected a number or a range such as 100-200, found 'x'");
  EXPECT_EQ(error_of("within five of water"),
            "column 8: expected a distance in Angstrom (0 to 50) after 'within', found 'five'");
  EXPECT_EQ(error_of("within 5 water"), "column 10: expected 'of' after 'within D', found 'water'");
  EXPECT_EQ(error_of("bonded name CA"), "column 8: expected 'to' after 'bonded', found 'name'");
  EXPECT_EQ(error_of("same residue name CA"),
            "column 14: expected 'as' after 'same residue', found 'name'");
  EXPECT_EQ(error_of(std::string(65, '(') + "all" + std::string(65, ')')),
            "column 65: selection nested deeper than 64 levels");
  EXPECT_EQ(error_of(std::string(64, '(') + "not all" + std::string(64, ')')),
            "column 65: selection nested deeper than 64 levels");
  EXPECT_EQ(error_of(std::string(64, '(') + "all" + std::string(64, ')')), "parsed");
  EXPECT_EQ(error_of(std::string(4097, ' ')),
            "column 4097: a selection of at most 4096 characters was expected");
  // Bytes that are no word's end stay in the word (fuzz_selection: a NUL looped forever).
  EXPECT_EQ(error_of(std::string("protei\0n", 8)),
            "column 1: expected a selection keyword (all, protein, water, element, name, "
            "resname, resi, chain, ...), found 'protei?n'");
  // Long but flat: an or-chain of 300 terms is one node, not 300 levels.
  std::string chain = "name CA";
  for (int i = 0; i < 300; ++i) chain += " or name CB";
  EXPECT_EQ(error_of(chain), "parsed");
}

TEST(Selection, ErrorCarriesItsColumn) {
  try {
    parse_selection("chain A and fish");
    FAIL();
  } catch (const SelectionError& e) {
    EXPECT_EQ(e.column(), 13);
    EXPECT_NE(e.message().find("found 'fish'"), std::string::npos);
  }
}

}  // namespace
}  // namespace sx3d::chem

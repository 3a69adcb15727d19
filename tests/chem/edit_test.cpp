// Moving, adding and deleting atoms (chem/edit.h) keeps the molecule whole: index ranges
// contiguous, bonds sorted, and the edit survives CML. A deletion gives the molecule read
// from the file without those atoms' lines.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "base/error.h"
#include "chem/edit.h"
#include "chem/selection.h"
#include "chem_test_util.h"

namespace sx3d::chem::test {
namespace {

// Every level covers the level below it, in order, without gaps.
void expect_whole(const Molecule& mol) {
  uint32_t chain = 0, residue = 0, atom = 0;
  for (const Model& m : mol.models) {
    ASSERT_EQ(m.chain_begin, chain);
    for (uint32_t c = m.chain_begin; c < m.chain_end; ++c) {
      ASSERT_EQ(mol.chains[c].residue_begin, residue);
      for (uint32_t r = mol.chains[c].residue_begin; r < mol.chains[c].residue_end; ++r) {
        ASSERT_EQ(mol.residues[r].chain, c);
        ASSERT_EQ(mol.residues[r].atom_begin, atom);
        for (uint32_t a = mol.residues[r].atom_begin; a < mol.residues[r].atom_end; ++a)
          ASSERT_EQ(mol.atoms[a].residue, r);
        atom = mol.residues[r].atom_end;
      }
      residue = mol.chains[c].residue_end;
    }
    chain = m.chain_end;
  }
  EXPECT_EQ(chain, mol.chains.size());
  EXPECT_EQ(residue, mol.residues.size());
  EXPECT_EQ(atom, mol.atoms.size());
  for (size_t i = 1; i < mol.bonds.size(); ++i) {
    const Bond &p = mol.bonds[i - 1], &q = mol.bonds[i];
    ASSERT_TRUE(p.a < q.a || (p.a == q.a && p.b < q.b)) << "bonds unsorted at " << i;
  }
}

float distance(const Atom& a, Position p) {
  return std::sqrt((a.x - p.x) * (a.x - p.x) + (a.y - p.y) * (a.y - p.y) +
                   (a.z - p.z) * (a.z - p.z));
}

Molecule crambin() {
  return load_molecule(sx3d::read_input(data_dir("pdb") + "/1CRN.pdb"), "1CRN.pdb");
}

TEST(Edit, AddedAtomsFormOneLigandResidueBondedWhereAsked) {
  Molecule mol = crambin();
  ASSERT_EQ(mol.atoms.size(), 327u);
  const size_t bonds = mol.bonds.size();
  const Atom& anchor = mol.atoms[0];  // THR 1 N, bonded to CA only
  ASSERT_STREQ(anchor.name, "N");
  Position at = place_bonded_atom(mol, 0, kOxygen);
  EXPECT_NEAR(distance(anchor, at),
              element_info(kNitrogen).covalent_radius + element_info(kOxygen).covalent_radius,
              1e-4);
  const Atom& ca = mol.atoms[1];  // opposite the N-CA bond
  EXPECT_GT(distance(ca, at), distance(ca, {anchor.x, anchor.y, anchor.z}));

  uint32_t o1 = add_atom(mol, kOxygen, at, 0u);
  uint32_t c1 = add_atom(mol, kCarbon, place_bonded_atom(mol, o1, kCarbon), o1);
  uint32_t o2 = add_atom(mol, kOxygen, {1, 2, 3});
  EXPECT_EQ(o1, 327u);
  EXPECT_EQ(c1, 328u);
  EXPECT_EQ(o2, 329u);
  expect_whole(mol);
  EXPECT_EQ(mol.bonds.size(), bonds + 2);
  EXPECT_STREQ(mol.atoms[o1].name, "O1");
  EXPECT_STREQ(mol.atoms[c1].name, "C1");
  EXPECT_STREQ(mol.atoms[o2].name, "O2");
  EXPECT_EQ(mol.atoms[o1].serial, 328);
  EXPECT_EQ(mol.atoms[o2].serial, 330);
  EXPECT_TRUE(mol.atoms[o2].is_het());
  const Residue& unl = mol.residues.back();
  EXPECT_STREQ(unl.name, "UNL");
  EXPECT_EQ(unl.atom_count(), 3u);
  EXPECT_EQ(unl.seqnum, mol.residues[mol.residues.size() - 2].seqnum + 1);
  EXPECT_EQ(mol.residue_of(mol.atoms[o1]).chain, mol.residues[0].chain);  // chain A of 1CRN
  auto has_bond = [&](uint32_t a, uint32_t b) {
    return std::any_of(mol.bonds.begin(), mol.bonds.end(),
                       [&](const Bond& x) { return x.a == a && x.b == b; });
  };
  EXPECT_TRUE(has_bond(0, o1));
  EXPECT_TRUE(has_bond(o1, c1));
}

TEST(Edit, EditsSurviveCml) {
  Molecule mol = crambin();
  move_atom(mol, 5, {10.5f, -3.25f, 7.125f});
  uint32_t added = add_atom(mol, kSulfur, place_bonded_atom(mol, 5, kSulfur), 5u);
  Molecule back = read_cml(write_cml(mol), "edited.cml");
  ASSERT_EQ(back.atoms.size(), mol.atoms.size());
  EXPECT_EQ(back.atoms[5].x, 10.5f);
  EXPECT_EQ(back.atoms[5].y, -3.25f);
  EXPECT_EQ(back.atoms[5].z, 7.125f);
  EXPECT_EQ(back.atoms[added].element, kSulfur);
  EXPECT_STREQ(back.residue_of(back.atoms[added]).name, "UNL");
  EXPECT_TRUE(std::any_of(back.bonds.begin(), back.bonds.end(),
                          [&](const Bond& b) { return b.a == 5 && b.b == added; }));
  EXPECT_EQ(back.bonds.size(), mol.bonds.size());
}

TEST(Edit, BadEditsAreErrorsAndChangeNothing) {
  Molecule mol = crambin();
  const Atom before = mol.atoms[3];
  const size_t atoms = mol.atoms.size(), residues = mol.residues.size();
  EXPECT_THROW(move_atom(mol, 327, {0, 0, 0}), Error);
  EXPECT_THROW(move_atom(mol, 3, {NAN, 0, 0}), Error);
  EXPECT_THROW(add_atom(mol, kCarbon, {0, 0, 0}, 400u), Error);
  EXPECT_THROW(add_atom(mol, kUnknownElement, {0, 0, 0}), Error);
  EXPECT_THROW(add_atom(mol, kCarbon, {0, INFINITY, 0}), Error);
  EXPECT_THROW(place_bonded_atom(mol, 1000, kCarbon), Error);
  EXPECT_EQ(mol.atoms.size(), atoms);
  EXPECT_EQ(mol.residues.size(), residues);
  EXPECT_EQ(mol.atoms[3].x, before.x);
  EXPECT_EQ(mol.atoms[3].y, before.y);
}

TEST(Edit, AnEmptyMoleculeGetsAModelAndAChain) {
  Molecule mol;
  uint32_t a = add_atom(mol, kCarbon, {0, 0, 0});
  uint32_t b = add_atom(mol, kHydrogen, place_bonded_atom(mol, a, kHydrogen), a);
  expect_whole(mol);
  ASSERT_EQ(mol.models.size(), 1u);
  ASSERT_EQ(mol.chains.size(), 1u);
  EXPECT_STREQ(mol.chains[0].name, "A");
  EXPECT_EQ(mol.atoms[b].x,
            element_info(kCarbon).covalent_radius + element_info(kHydrogen).covalent_radius);
  EXPECT_EQ(mol.bonds.size(), 1u);
}

// The text of `path` without the ATOM/HETATM lines `drop` says no to.
template <class Drop>
std::string without_lines(const std::string& path, Drop drop) {
  std::string text = sx3d::read_input(path), out;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = std::min(text.find('\n', pos), text.size() - 1) + 1;
    std::string_view line(text.data() + pos, end - pos);
    bool atom = line.substr(0, 6) == "ATOM  " || line.substr(0, 6) == "HETATM";
    if (!atom || !drop(line)) out.append(line);
    pos = end;
  }
  return out;
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expect_same_model(const Molecule& got, const Molecule& want) {
  EXPECT_TRUE(same_bytes(got.atoms, want.atoms));
  EXPECT_TRUE(same_bytes(got.residues, want.residues));
  EXPECT_TRUE(same_bytes(got.chains, want.chains));
  EXPECT_TRUE(same_bytes(got.models, want.models));
  ASSERT_EQ(got.bonds.size(), want.bonds.size());
  for (size_t i = 0; i < got.bonds.size(); ++i) {
    EXPECT_EQ(got.bonds[i].a, want.bonds[i].a) << i;
    EXPECT_EQ(got.bonds[i].b, want.bonds[i].b) << i;
    EXPECT_EQ(got.bonds[i].order, want.bonds[i].order) << i;
  }
  ASSERT_EQ(got.kept.size(), want.kept.size());
  for (size_t i = 0; i < got.kept.size(); ++i)
    EXPECT_EQ(got.kept[i].atoms_before, want.kept[i].atoms_before) << got.kept_line(got.kept[i]);
}

TEST(Edit, DeletingWatersGivesTheFileWithoutThem) {
  const std::string path = data_dir("pdb") + "/4HHB.pdb";
  Molecule mol = load_file(path);
  const size_t atoms = mol.atoms.size();
  Deletion d = delete_selected(mol, "water");
  expect_whole(mol);
  EXPECT_GT(d.atoms.size(), 200u);
  EXPECT_EQ(mol.atoms.size(), atoms - d.atoms.size());
  EXPECT_TRUE(select_atoms(mol, "water").empty());
  std::string text =
      without_lines(path, [](std::string_view l) { return l.substr(17, 3) == "HOH"; });
  Molecule want = load_molecule(text, path);
  expect_same_model(mol, want);
}

TEST(Edit, DeletingAResidueInAChainGivesTheFileWithoutIt) {
  const std::string path = data_dir("pdb") + "/1CRN.pdb";
  Molecule mol = load_file(path);
  delete_atoms(mol, select_atoms(mol, "resi 10"));
  expect_whole(mol);
  std::string text =
      without_lines(path, [](std::string_view l) { return l.substr(22, 4) == "  10"; });
  expect_same_model(mol, load_molecule(text, path));
  // Scattered atoms in any order, repeated: the same as the sorted list once.
  Molecule a = load_file(path), b = load_file(path);
  delete_atoms(a, {300, 5, 17, 5, 0, 326});
  delete_atoms(b, {0, 5, 17, 300, 326});
  expect_same_model(a, b);
  EXPECT_EQ(a.atoms.size(), 322u);
  EXPECT_STREQ(a.atoms[0].name, "CA");  // THR 1's N went first
}

TEST(Edit, DeletingEverythingLeavesAnEmptyMolecule) {
  Molecule mol = load_file(data_dir("pdb") + "/1CRN.pdb");
  delete_selected(mol, "all");
  EXPECT_TRUE(mol.atoms.empty());
  EXPECT_TRUE(mol.bonds.empty());
  EXPECT_TRUE(mol.residues.empty());
  EXPECT_TRUE(mol.chains.empty());
  EXPECT_TRUE(mol.models.empty());
  for (const KeptRecord& k : mol.kept) EXPECT_EQ(k.atoms_before, 0u);
}

TEST(Edit, UndeleteGivesBackEveryByte) {
  Molecule mol = load_file(data_dir("pdb") + "/4HHB.pdb");
  const Molecule before = mol;
  Deletion d = delete_selected(mol, "chain B or resname HEM or (chain A and resi 5-9)");
  undelete(mol, d);
  expect_same_model(mol, before);
  EXPECT_TRUE(same_bytes(mol.bonds, before.bonds));
}

TEST(Edit, BadDeletionsChangeNothing) {
  Molecule mol = crambin();
  const Molecule before = mol;
  EXPECT_THROW(delete_atoms(mol, {3, 327}), Error);
  EXPECT_THROW(delete_selected(mol, "resi 1 and"), SelectionError);
  expect_same_model(mol, before);
  delete_selected(mol, "none");
  expect_same_model(mol, before);
}

}  // namespace
}  // namespace sx3d::chem::test

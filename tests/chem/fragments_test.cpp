// Fragments (chem/fragments.h) against the chemistry: bond lengths and angles of each
// amino acid against the same residues in real structures (1CRN, 1ORC, 1AQ5, 1D66 and 4YVS
// hold all 20; 4HHB is left out: refined in 1984 without restraints, its ARG NE-CZ average
// 1.77 A against 1.33 elsewhere), the
// small groups against textbook values, the angle at the picked atom, and the bonds
// perceive_bonds finds afterwards equal to the ones the fragment states.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "base/error.h"
#include "chem/edit.h"
#include "chem/fragments.h"
#include "chem/measure.h"
#include "chem/selection.h"
#include "chem/templates.h"
#include "chem/write.h"
#include "chem_test_util.h"

namespace sx3d::chem::test {
namespace {

Molecule crambin() {
  return load_file(data_dir("pdb") + "/1CRN.pdb");
}

uint32_t one(const Molecule& mol, const std::string& query) {
  std::vector<uint32_t> a = select_atoms(mol, query);
  EXPECT_EQ(a.size(), 1u) << query;
  return a.empty() ? 0 : a[0];
}

// Crambin without its C-terminal OXT: ASN 46's C is then a carbonyl C with two neighbours,
// ready for a peptide bond.
Molecule crambin_open_end() {
  Molecule mol = crambin();
  delete_selected(mol, "resi 46 and name OXT");
  return mol;
}

std::set<std::pair<uint32_t, uint32_t>> bonds_touching(const Molecule& mol, uint32_t from) {
  std::set<std::pair<uint32_t, uint32_t>> out;
  for (const Bond& b : mol.bonds)
    if (b.b >= from) out.insert({b.a, b.b});
  return out;
}

// Mean bond length and angle per atom-name pair/triple over every residue of a name in the
// real files (heavy atoms, first altloc).
struct Reference {
  std::map<std::string, std::vector<double>> lengths, angles;
};
const Reference& reference(const std::string& residue) {
  static std::map<std::string, Reference> cache;
  if (cache.count(residue)) return cache[residue];
  Reference& ref = cache[residue];
  for (const char* file :
       {"pdb/1CRN.pdb", "pdb/1ORC.pdb", "pdb/1AQ5.pdb.gz", "pdb/1D66.pdb", "mmcif/4YVS.cif"}) {
    Molecule mol = load_file(data_root() + "/" + file);
    for (const Residue& r : mol.residues) {
      if (std::string_view(r.name) != residue) continue;
      std::map<std::string, uint32_t> index;
      for (uint32_t i = r.atom_begin; i < r.atom_end; ++i) index[mol.atoms[i].name] = i;
      for (const Bond& b : mol.bonds) {
        if (b.a < r.atom_begin || b.a >= r.atom_end || b.b < r.atom_begin || b.b >= r.atom_end)
          continue;
        std::string x = mol.atoms[b.a].name, y = mol.atoms[b.b].name;
        ref.lengths[std::min(x, y) + "-" + std::max(x, y)].push_back(distance(mol, b.a, b.b));
      }
      for (uint32_t c = r.atom_begin; c < r.atom_end; ++c) {
        std::vector<uint32_t> n;
        for (const Bond& b : mol.bonds) {
          if (b.a == c && b.b >= r.atom_begin && b.b < r.atom_end) n.push_back(b.b);
          if (b.b == c && b.a >= r.atom_begin && b.a < r.atom_end) n.push_back(b.a);
        }
        for (size_t i = 0; i < n.size(); ++i)
          for (size_t j = i + 1; j < n.size(); ++j) {
            std::string x = mol.atoms[n[i]].name, y = mol.atoms[n[j]].name;
            ref.angles[std::min(x, y) + "-" + mol.atoms[c].name + "-" + std::max(x, y)].push_back(
                angle(mol, n[i], c, n[j]));
          }
      }
    }
  }
  return ref;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / double(v.size());
}

TEST(Fragments, AminoAcidsHaveTheBondsAndAnglesOfRealResidues) {
  // Tolerances: 0.06 A and 5 degrees (the table's ideal angles against real residues).
  for (std::string_view name : fragment_names()) {
    const ResidueTemplate* t = find_template(name);
    if (!t) continue;
    SCOPED_TRACE(std::string(name));
    Molecule mol = crambin_open_end();
    uint32_t c = one(mol, "resi 46 and name C");
    uint32_t first = add_fragment(mol, name, c);
    const Reference& ref = reference(std::string(name));
    ASSERT_FALSE(ref.lengths.empty()) << "no " << name << " in the reference files";
    std::map<std::string, uint32_t> index;
    for (uint32_t i = first; i < mol.atoms.size(); ++i) index[mol.atoms[i].name] = i;
    size_t checked = 0;
    for (const auto& [pair, values] : ref.lengths) {
      size_t dash = pair.find('-');
      std::string x = pair.substr(0, dash), y = pair.substr(dash + 1);
      if (!index.count(x) || !index.count(y)) continue;  // OXT
      EXPECT_NEAR(distance(mol, index[x], index[y]), mean(values), 0.06) << pair;
      ++checked;
    }
    EXPECT_EQ(checked, t->bonds.size() - 1) << "every bond but C-OXT";
    for (const auto& [triple, values] : ref.angles) {
      size_t d1 = triple.find('-'), d2 = triple.rfind('-');
      std::string x = triple.substr(0, d1), m = triple.substr(d1 + 1, d2 - d1 - 1),
                  y = triple.substr(d2 + 1);
      if (!index.count(x) || !index.count(y)) continue;
      EXPECT_NEAR(angle(mol, index[x], index[m], index[y]), mean(values), 5.0) << triple;
    }
    // The peptide bond: C-N 1.33 A in proteins (Engh & Huber 1991), O=C-N 123, C-N-CA 122.
    uint32_t n = index["N"];
    EXPECT_NEAR(distance(mol, c, n), 1.33, 0.06);
    EXPECT_NEAR(angle(mol, one(mol, "resi 46 and name O"), c, n), 123.0, 5.0);
    EXPECT_NEAR(angle(mol, c, n, index["CA"]), 121.7, 5.0);
    // L amino acids: the CA's chirality as in the real residues (improper N-C-CA-CB).
    if (index.count("CB")) {
      EXPECT_GT(dihedral(mol, index["N"], index["C"], index["CA"], index["CB"]), 0.0);
    }
  }
}

TEST(Fragments, PerceivedBondsAreTheStatedOnes) {
  for (std::string_view name : fragment_names()) {
    SCOPED_TRACE(std::string(name));
    bool amino = find_template(name) && name != "water";
    Molecule mol = amino ? crambin_open_end() : crambin();
    uint32_t anchor = amino             ? one(mol, "resi 46 and name C")
                      : name == "water" ? one(mol, "resi 46 and name OD1")
                                        : one(mol, "resi 11 and name OG");
    uint32_t first = add_fragment(mol, name, anchor);
    FragmentTopology topo = fragment_topology(name);
    ASSERT_EQ(mol.atoms.size() - first, topo.atoms.size());
    auto stated = bonds_touching(mol, first);
    EXPECT_EQ(stated.size(), topo.bonds.size() + (topo.attach.empty() ? 0 : 1));
    if (topo.attach.empty())
      EXPECT_FALSE(stated.count({anchor, first}));
    else
      EXPECT_TRUE(stated.count({anchor, first}));
    // Perceived from the coordinates alone (for UNL and HOH by distance; amino acids by
    // their template and the peptide link): the same bonds, no clash with anything else.
    Molecule again = mol;
    again.bonds.clear();
    for (Residue& r : again.residues) r.kind = 0;
    perceive_bonds(again);
    EXPECT_EQ(bonds_touching(again, first), stated);
  }
}

// Textbook values for the small groups (Allen et al. 1987, neutron C-H): C-H 1.09,
// C(sp3)-O 1.43, O-H 0.96, C:C 1.39, C(ar)-C(sp3) 1.51; angles tetrahedral and trigonal.
TEST(Fragments, SmallGroupsHaveTextbookGeometry) {
  Molecule mol = crambin();
  uint32_t og = one(mol, "resi 11 and name OG");  // SER OG: one neighbour, CB
  uint32_t cb = one(mol, "resi 11 and name CB");
  uint32_t me = add_fragment(mol, "methyl", og);
  EXPECT_NEAR(distance(mol, og, me), 1.43, 0.05);
  for (uint32_t h = me + 1; h < me + 4; ++h) {
    EXPECT_EQ(mol.atoms[h].element, kHydrogen);
    EXPECT_NEAR(distance(mol, me, h), 1.09, 0.05);
    EXPECT_NEAR(angle(mol, og, me, h), 109.5, 5.0);
    for (uint32_t k = h + 1; k < me + 4; ++k) EXPECT_NEAR(angle(mol, h, me, k), 109.5, 5.0);
  }
  // At the picked atom: tetrahedral to its one neighbour, anti to CA.
  EXPECT_NEAR(angle(mol, cb, og, me), 109.5, 5.0);
  EXPECT_NEAR(std::fabs(dihedral(mol, one(mol, "resi 11 and name CA"), cb, og, me)), 180.0, 5.0);

  uint32_t ca = one(mol, "resi 9 and name CA"), cb9 = one(mol, "resi 9 and name CB");  // ALA
  uint32_t oh = add_fragment(mol, "hydroxyl", cb9);
  EXPECT_NEAR(distance(mol, cb9, oh), 1.43, 0.05);
  EXPECT_NEAR(distance(mol, oh, oh + 1), 0.96, 0.05);
  EXPECT_NEAR(angle(mol, cb9, oh, oh + 1), 109.5, 5.0);
  EXPECT_NEAR(angle(mol, ca, cb9, oh), 109.5, 5.0);

  // A carbon with three neighbours at tetrahedral angles (within 3 degrees): the new bond
  // is then tetrahedral to each of them.
  auto neighbours_of = [&](uint32_t a) {
    std::vector<uint32_t> n;
    for (const Bond& b : mol.bonds) {
      if (b.a == a) n.push_back(b.b);
      if (b.b == a) n.push_back(b.a);
    }
    return n;
  };
  uint32_t cb1 = UINT32_MAX;
  for (uint32_t i = 0; i < 327 && cb1 == UINT32_MAX; ++i) {
    std::vector<uint32_t> n = neighbours_of(i);
    if (mol.atoms[i].element != kCarbon || n.size() != 3) continue;
    bool tetrahedral = true;
    for (size_t p = 0; p < 3; ++p)
      for (size_t q = p + 1; q < 3; ++q)
        tetrahedral = tetrahedral && std::fabs(angle(mol, n[p], i, n[q]) - 109.5) < 3;
    if (tetrahedral) cb1 = i;
  }
  ASSERT_NE(cb1, UINT32_MAX);
  const std::vector<uint32_t> around = neighbours_of(cb1);
  uint32_t ph = add_fragment(mol, "phenyl", cb1);
  EXPECT_NEAR(distance(mol, cb1, ph), 1.51, 0.05);
  FragmentTopology topo = fragment_topology("phenyl");
  for (const FragmentBond& b : topo.bonds) {
    uint32_t x = ph, y = ph;
    for (size_t i = 0; i < topo.atoms.size(); ++i) {
      if (topo.atoms[i] == b.a) x = ph + uint32_t(i);
      if (topo.atoms[i] == b.b) y = ph + uint32_t(i);
    }
    EXPECT_NEAR(distance(mol, x, y), b.order == BondOrder::Aromatic ? 1.39 : 1.09, 0.05)
        << b.a << "-" << b.b;
  }
  // Ring angles 120, the ring planar, and tetrahedral at the THR CB.
  for (int i = 0; i < 6; ++i) {
    uint32_t a = ph + uint32_t(i);
    std::vector<uint32_t> n;
    for (const Bond& b : mol.bonds) {
      if (b.a == a) n.push_back(b.b);
      if (b.b == a) n.push_back(b.a);
    }
    ASSERT_EQ(n.size(), 3u);
    for (size_t p = 0; p < 3; ++p)
      for (size_t q = p + 1; q < 3; ++q) EXPECT_NEAR(angle(mol, n[p], a, n[q]), 120.0, 5.0);
  }
  for (uint32_t other : around) EXPECT_NEAR(angle(mol, other, cb1, ph), 109.5, 5.0);

  // Water: hydrogen-bonded (2.8 A), H-O-H 104.5, both hydrogens away from the anchor.
  uint32_t od1 = one(mol, "resi 46 and name OD1");
  uint32_t w = add_fragment(mol, "water", od1);
  EXPECT_NEAR(distance(mol, od1, w), 2.8, 1e-4);
  EXPECT_NEAR(angle(mol, w + 1, w, w + 2), 104.5, 1.0);
  EXPECT_GT(distance(mol, od1, w + 1), 2.8);
  EXPECT_GT(distance(mol, od1, w + 2), 2.8);
  EXPECT_STREQ(mol.residues.back().name, "HOH");
  EXPECT_TRUE(mol.atoms[w].is_het());
}

TEST(Fragments, NoAtomLandsOnThePickedAtomsNeighbours) {
  // Every fragment on a sp3 carbon with three neighbours (THR CB) and on a carbonyl C.
  for (std::string_view name : fragment_names()) {
    for (const char* anchor_query : {"resi 1 and name CB", "resi 46 and name C"}) {
      SCOPED_TRACE(std::string(name) + " on " + anchor_query);
      Molecule mol = crambin_open_end();
      uint32_t anchor = one(mol, anchor_query);
      std::vector<uint32_t> neighbours;
      for (const Bond& b : mol.bonds) {
        if (b.a == anchor) neighbours.push_back(b.b);
        if (b.b == anchor) neighbours.push_back(b.a);
      }
      uint32_t first = add_fragment(mol, name, anchor);
      for (uint32_t i = first; i < mol.atoms.size(); ++i)
        for (uint32_t n : neighbours) EXPECT_GT(distance(mol, i, n), 2.0) << mol.atoms[i].name;
    }
  }
}

TEST(Fragments, AminoAcidsJoinTheChainAsResidues) {
  Molecule mol = crambin_open_end();
  add_fragment(mol, "trp", one(mol, "resi 46 and name C"));  // names are case-insensitive
  const Residue& r = mol.residues.back();
  EXPECT_STREQ(r.name, "TRP");
  EXPECT_EQ(r.seqnum, 47);
  EXPECT_EQ(r.kind, uint8_t(ResidueKind::AminoAcid));
  EXPECT_EQ(r.chain, mol.residues[0].chain);
  EXPECT_EQ(r.atom_count(), 14u);  // TRP's heavy atoms without OXT
  EXPECT_FALSE(mol.atoms[r.atom_begin].is_het());
  // After 326: the deleted OXT's 327 is free again, no kept source names it.
  EXPECT_EQ(mol.atoms[r.atom_begin].serial, 327);
  EXPECT_EQ(select_atoms(mol, "protein and resi 47").size(), 14u);
}

TEST(Fragments, AnAminoAcidFollowsItsAnchorsResidueInItsChain) {
  // 4HHB: chain A's polymer, then other chains, then each chain's HEM and waters.
  Molecule mol = load_file(data_dir("pdb") + "/4HHB.pdb");
  const size_t atoms = mol.atoms.size();
  uint32_t c = one(mol, "chain A and resi 141 and name C");  // ARG 141, chain A's last
  const uint32_t next_before = mol.residues[mol.atoms[c].residue].atom_end;
  const Atom moved_before = mol.atoms[next_before];  // VAL 1 of chain B
  uint32_t first = add_fragment(mol, "ALA", c);
  EXPECT_EQ(first, next_before);
  const Residue& ala = mol.residue_of(mol.atoms[first]);
  EXPECT_STREQ(ala.name, "ALA");
  EXPECT_EQ(ala.seqnum, 142);
  EXPECT_STREQ(mol.chain_of(mol.atoms[first]).name, "A");
  EXPECT_EQ(mol.atoms[first + 5].x, moved_before.x);  // VAL 1 of B moved up by five atoms
  EXPECT_EQ(mol.atoms.size(), atoms + 5);
  // In the middle of chain A: 51 follows 50, so the new residue is 50A.
  uint32_t c50 = one(mol, "chain A and resi 50 and name C");
  uint32_t g = add_fragment(mol, "GLY", c50);
  const Residue& gly = mol.residue_of(mol.atoms[g]);
  EXPECT_EQ(gly.seqnum, 50);
  EXPECT_EQ(gly.icode, 'A');
  EXPECT_EQ(select_atoms(mol, "chain A and resi 50A").size(), 4u);
  // Saved and read again: in place in chain A, bonded to their anchors by the peptide link.
  Molecule back = load_molecule(write_pdb(mol), "inserted.pdb");
  ASSERT_EQ(back.atoms.size(), mol.atoms.size());
  for (size_t i = 0; i < mol.atoms.size(); ++i) ASSERT_STREQ(back.atoms[i].name, mol.atoms[i].name);
  auto bonded = [&](uint32_t a, uint32_t b) {
    for (const Bond& x : back.bonds)
      if (x.a == std::min(a, b) && x.b == std::max(a, b)) return true;
    return false;
  };
  // (The GLY went in before ARG 141: indices from the queries.)
  EXPECT_TRUE(bonded(one(back, "chain A and resi 141 and name C"),
                     one(back, "chain A and resi 142 and name N")));
  EXPECT_TRUE(bonded(c50, g));
}

TEST(Fragments, UnknownNamesAndAtomsAreErrorsThatChangeNothing) {
  Molecule mol = crambin();
  size_t atoms = mol.atoms.size(), bonds = mol.bonds.size();
  try {
    add_fragment(mol, "ethyl", 0);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown fragment 'ethyl' (known: methyl, hydroxyl"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(add_fragment(mol, "methyl", 327), Error);
  EXPECT_EQ(mol.atoms.size(), atoms);
  EXPECT_EQ(mol.bonds.size(), bonds);
  EXPECT_EQ(fragment_names().size(), 24u);  // 4 groups and the 20 amino acids
}

TEST(Fragments, SeveralModelsTakeFragmentsInTheLastOnly) {
  // Added atoms join the last model; a bond to model 1 would join two models.
  ReadOptions all;
  all.model = kAllModels;
  Molecule nmr = load_file(data_dir("pdb") + "/1LVZ.pdb", all);
  ASSERT_EQ(nmr.models.size(), 20u);
  const size_t atoms = nmr.atoms.size();
  try {
    add_fragment(nmr, "methyl", 5);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("atom 5 is in model 1, but added atoms join the last "
                                         "model (20)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(add_atom(nmr, kCarbon, {0, 0, 0}, 5u), Error);
  EXPECT_EQ(nmr.atoms.size(), atoms);
  uint32_t last = uint32_t(atoms - 3);
  uint32_t first = add_fragment(nmr, "methyl", last);
  EXPECT_EQ(nmr.model_of(nmr.atoms[first]).number, 20);
}

}  // namespace
}  // namespace sx3d::chem::test

// Bonds of standard residues against the template connectivity, residue by residue; the
// template data itself against real high-resolution geometry; disulfides and links.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "chem/templates.h"
#include "chem_test_util.h"

namespace sx3d::chem::test {
namespace {

float distance(const Atom& a, const Atom& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

std::vector<std::string> structure_files() {
  std::vector<std::string> files = data_files("pdb");
  for (const std::string& f : data_files("mmcif")) files.push_back(f);
  return files;
}

// Within each standard residue, the heavy-atom bonds are exactly the template's bonds
// between the atoms present (nothing added by distance, nothing missing).
TEST(Templates, StandardResidueBondsEqualTemplateConnectivity) {
  size_t residues_checked = 0;
  for (const std::string& f : structure_files()) {
    SCOPED_TRACE(f);
    ReadOptions options;
    options.all_altlocs = true;  // altlocs must not bond to each other either
    Molecule mol = load_file(f, options);
    std::set<std::pair<uint32_t, uint32_t>> bonds;
    for (const Bond& b : mol.bonds) bonds.insert({b.a, b.b});
    for (const Residue& r : mol.residues) {
      const ResidueTemplate* t = find_template(r.name);
      if (!t || (t->kind != ResidueKind::AminoAcid && t->kind != ResidueKind::Nucleotide)) continue;
      std::set<std::pair<uint32_t, uint32_t>> expected, actual;
      for (uint32_t i = r.atom_begin; i < r.atom_end; ++i) {
        for (uint32_t j = i + 1; j < r.atom_end; ++j) {
          const Atom& a = mol.atoms[i];
          const Atom& b = mol.atoms[j];
          if (is_hydrogen(a.element) || is_hydrogen(b.element)) continue;
          if (bonds.count({i, j})) actual.insert({i, j});
          if (a.altloc && b.altloc && a.altloc != b.altloc) continue;
          int ta = t->find(normalize_atom_name(*t, a.name));
          int tb = t->find(normalize_atom_name(*t, b.name));
          if (ta < 0 || tb < 0) continue;
          for (const TemplateBond& tbond : t->bonds)
            if ((tbond.a == ta && tbond.b == tb) || (tbond.a == tb && tbond.b == ta))
              expected.insert({i, j});
        }
      }
      EXPECT_EQ(actual, expected) << r.name << " " << r.seqnum << " chain "
                                  << mol.chains[r.chain].name;
      ++residues_checked;
    }
  }
  EXPECT_GT(residues_checked, 10000u);
}

// The hand-written templates against the geometry of real structures: every template
// bond present in 1CRN (0.945 A), 1AON and the nucleic acids is within -0.40..+0.30 A of
// the sum of covalent radii (C-C 1.12-1.82 A), and no
// two heavy atoms of a residue that the template leaves unbonded are closer than 1.80 A
// (a missing template bond would show up here).
TEST(Templates, TemplateBondsMatchRealGeometry) {
  size_t bonds_checked = 0;
  for (const char* name :
       {"pdb/1CRN.pdb", "mmcif/1AON.cif.gz", "pdb/1D66.pdb", "mmcif/1RNA.cif", "pdb/304D.pdb"}) {
    std::string f = data_root() + "/" + name;
    SCOPED_TRACE(f);
    Molecule mol = load_file(f);
    std::set<std::pair<uint32_t, uint32_t>> bonds;
    for (const Bond& b : mol.bonds) bonds.insert({b.a, b.b});
    for (const Residue& r : mol.residues) {
      const ResidueTemplate* t = find_template(r.name);
      if (!t || t->bonds.empty()) continue;
      for (uint32_t i = r.atom_begin; i < r.atom_end; ++i)
        for (uint32_t j = i + 1; j < r.atom_end; ++j) {
          const Atom& a = mol.atoms[i];
          const Atom& b = mol.atoms[j];
          if (is_hydrogen(a.element) || is_hydrogen(b.element)) continue;
          float d = distance(a, b);
          float sum =
              element_info(a.element).covalent_radius + element_info(b.element).covalent_radius;
          if (bonds.count({i, j})) {
            EXPECT_TRUE(d > sum - 0.40f && d < sum + 0.30f)
                << r.name << r.seqnum << " " << a.name << "-" << b.name << " " << d;
            ++bonds_checked;
          } else {
            EXPECT_GT(d, 1.80f) << r.name << r.seqnum << " " << a.name << "-" << b.name
                                << " unbonded but close";
          }
        }
    }
  }
  EXPECT_GT(bonds_checked, 50000u);
}

TEST(Templates, EveryAminoAcidAndNucleotideIsThere) {
  for (const char* n : {"ALA", "ARG", "ASN", "ASP", "CYS", "GLN", "GLU", "GLY", "HIS", "ILE",
                        "LEU", "LYS", "MET", "PHE", "PRO", "SER", "THR", "TRP", "TYR", "VAL",
                        "HID", "HIE", "HIP", "CYX", "ASH", "GLH", "LYN", "A",   "C",   "G",
                        "U",   "DA",  "DC",  "DG",  "DT",  "DI",  "HOH", "NA",  "ZN",  "CL"}) {
    EXPECT_NE(find_template(n), nullptr) << n;
  }
  EXPECT_EQ(find_template("HEM"), nullptr);
  // Counts from the CCD definitions (heavy-atom bonds incl. OXT / OP3).
  EXPECT_EQ(find_template("TRP")->bonds.size(), 16u);  // 15 heavy atoms, two rings
  EXPECT_EQ(find_template("PHE")->bonds.size(), 12u);
  EXPECT_EQ(find_template("GLY")->bonds.size(), 4u);
}

TEST(Perception, CrambinDisulfidesAndPeptideLinks) {
  // 1CRN: three disulfides (CONECT also states them), 45 peptide bonds in one chain of 46.
  ReadOptions options;
  Molecule mol = read_pdb(read_input(data_dir("pdb") + "/1CRN.pdb"), "1crn.pdb", options);
  mol.bonds.clear();  // without the CONECT records: perception alone must find them
  perceive_bonds(mol);
  size_t ss = 0, peptide = 0;
  for (const Bond& b : mol.bonds) {
    std::string_view na = mol.atoms[b.a].name, nb = mol.atoms[b.b].name;
    if (na == "SG" && nb == "SG") {
      ++ss;
      EXPECT_EQ(b.source, BondSource::Link);
    }
    if ((na == "C" && nb == "N") || (na == "N" && nb == "C"))
      if (mol.atoms[b.a].residue != mol.atoms[b.b].residue) ++peptide;
  }
  EXPECT_EQ(ss, 3u);
  EXPECT_EQ(peptide, 45u);
}

TEST(Perception, HydrogensHaveExactlyOneBond) {
  Molecule mol = load_file(data_dir("pdb") + "/1LVZ.pdb");
  std::vector<int> degree(mol.atoms.size(), 0);
  for (const Bond& b : mol.bonds) ++degree[b.a], ++degree[b.b];
  size_t h = 0;
  for (size_t i = 0; i < mol.atoms.size(); ++i)
    if (is_hydrogen(mol.atoms[i].element)) {
      EXPECT_EQ(degree[i], 1) << mol.atoms[i].name;
      ++h;
    }
  EXPECT_GT(h, 50u);
}

TEST(Perception, NoBondsAcrossAltlocsOrModels) {
  ReadOptions options;
  options.all_altlocs = true;
  Molecule mol = load_file(data_dir("pdb") + "/1ORC.pdb", options);
  for (const Bond& b : mol.bonds) {
    char x = mol.atoms[b.a].altloc, y = mol.atoms[b.b].altloc;
    EXPECT_TRUE(!x || !y || x == y);
  }
  ReadOptions all;
  all.model = kAllModels;
  Molecule nmr = load_file(data_dir("pdb") + "/1LVZ.pdb", all);
  ASSERT_EQ(nmr.models.size(), 20u);
  for (const Bond& b : nmr.bonds)
    EXPECT_EQ(&nmr.model_of(nmr.atoms[b.a]), &nmr.model_of(nmr.atoms[b.b]));
}

TEST(Perception, LigandBondOrdersGuessedFromLengths) {
  // 304D's distamycin (DMY) has amide C=O groups: without its CONECT records the heuristic
  // must find double bonds.
  Molecule mol = read_pdb(read_input(data_dir("pdb") + "/304D.pdb"), "304d.pdb");
  mol.bonds.clear();
  perceive_bonds(mol);
  size_t doubles = 0;
  for (const Bond& b : mol.bonds)
    if (std::string_view(mol.residue_of(mol.atoms[b.a]).name) == "DMY" &&
        b.order == BondOrder::Double)
      ++doubles;
  EXPECT_GE(doubles, 3u);
}

}  // namespace
}  // namespace sx3d::chem::test

// Secondary structure (chem/secondary.h): DSSP computed from the backbone against the HELIX
// and SHEET records of every PDB file of tests/data that has them (records ignored by DSSP),
// residue by residue in three states (helix, strand, other).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "chem/chem_test_util.h"
#include "chem/secondary.h"

namespace sx3d::chem {
namespace {

using test::data_dir;
using test::data_files;
using test::load_file;

int state(Secondary s) {
  return is_helix(s) ? 1 : is_strand(s) ? 2 : 0;
}

TEST(Secondary, DsspAgreesWithTheFilesHelixAndSheetRecords) {
  size_t files = 0, total = 0, same = 0;
  for (const std::string& path : data_files("pdb")) {
    SCOPED_TRACE(path);
    Molecule mol = load_file(path);
    std::vector<Secondary> records = secondary_from_records(mol);
    if (records.empty()) continue;
    ++files;
    std::vector<Secondary> dssp = compute_dssp(mol);
    ASSERT_EQ(dssp.size(), mol.residues.size());
    size_t n = 0, agree = 0, helix = 0, strand = 0;
    const Model& first = mol.models[0];
    for (uint32_t c = first.chain_begin; c < first.chain_end; ++c)
      for (uint32_t r = mol.chains[c].residue_begin; r < mol.chains[c].residue_end; ++r) {
        if (static_cast<ResidueKind>(mol.residues[r].kind) != ResidueKind::AminoAcid) continue;
        ++n;
        agree += state(dssp[r]) == state(records[r]);
        helix += is_helix(dssp[r]);
        strand += is_strand(dssp[r]);
      }
    std::printf("%s: %zu residues, DSSP %zu helix %zu strand, %.1f%% as the records\n",
                path.c_str(), n, helix, strand, 100.0 * double(agree) / double(n));
    EXPECT_GT(helix + strand, 0u);
    total += n;
    same += agree;
  }
  EXPECT_GE(files, 3u);
  double overall = double(same) / double(total);
  std::printf("all: %.1f%% of %zu residues\n", 100.0 * overall, total);
  EXPECT_GE(overall, 0.85);
}

TEST(Secondary, RecordsOfCrambinAsTheFileStatesThem) {
  // 1CRN: HELIX 1 ILE 7 - PRO 19, HELIX 2 GLU 23 - THR 30, SHEET THR 1 - CYS 4 and
  // CYS 32 - ILE 35.
  Molecule mol = load_file(data_dir("pdb") + "/1CRN.pdb");
  std::vector<Secondary> s = secondary_from_records(mol);
  ASSERT_EQ(s.size(), mol.residues.size());
  auto at = [&](int seq) {
    for (size_t r = 0; r < mol.residues.size(); ++r)
      if (mol.residues[r].seqnum == seq) return s[r];
    return Secondary::Coil;
  };
  EXPECT_EQ(at(7), Secondary::Helix);
  EXPECT_EQ(at(19), Secondary::Helix);
  EXPECT_EQ(at(21), Secondary::Coil);
  EXPECT_EQ(at(1), Secondary::Strand);
  EXPECT_EQ(at(33), Secondary::Strand);
  EXPECT_EQ(at(40), Secondary::Coil);
  EXPECT_EQ(secondary_structure(mol), s);  // records first
}

TEST(Secondary, FilesWithoutRecordsAndOddInput) {
  // mmCIF keeps no PDB records: DSSP.
  Molecule cif = load_file(data_dir("mmcif") + "/1CRN.cif");
  EXPECT_TRUE(secondary_from_records(cif).empty());
  std::vector<Secondary> s = secondary_structure(cif);
  size_t helix = 0;
  for (Secondary x : s) helix += is_helix(x);
  EXPECT_GE(helix, 15u);  // crambin's two helices
  // CA-only, a single residue, no protein: coil, no crash.
  Molecule ca = read_pdb(
      "ATOM      1  CA  ALA A   1       0.000   0.000   0.000  1.00  0.00           C\n"
      "ATOM      2  CA  ALA A   2       3.800   0.000   0.000  1.00  0.00           C\n",
      "ca.pdb");
  EXPECT_EQ(compute_dssp(ca), std::vector<Secondary>(2, Secondary::Coil));
  Molecule dna = load_file(data_dir("pdb") + "/304D.pdb");
  for (Secondary x : compute_dssp(dna)) EXPECT_EQ(x, Secondary::Coil);
}

}  // namespace
}  // namespace sx3d::chem

// Saving (chem/write.h): an unedited PDB read with keep_source comes back byte for byte; an
// edited one keeps every untouched record byte for byte; each format read back with our
// readers gives the edited molecule (atoms, elements, coordinates to the format's precision,
// bonds), and gemmi and Open Babel read what we write.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>

#include "base/error.h"
#include "base/heap.h"
#include "chem/edit_history.h"
#include "chem/selection.h"
#include "chem/write.h"
#include "chem_test_util.h"

namespace sx3d::chem::test {
namespace {

ReadOptions keeping() {
  ReadOptions o;
  o.keep_source = true;
  return o;
}

uint32_t one(const Molecule& mol, const std::string& query) {
  std::vector<uint32_t> a = select_atoms(mol, query);
  EXPECT_EQ(a.size(), 1u) << query;
  return a.empty() ? 0 : a[0];
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t nl = text.find('\n', pos);
    size_t end = nl == std::string::npos ? text.size() : nl + 1;
    out.push_back(text.substr(pos, end - pos));
    pos = end;
  }
  return out;
}

std::set<std::pair<uint32_t, uint32_t>> bond_pairs(const Molecule& mol) {
  std::set<std::pair<uint32_t, uint32_t>> out;
  for (const Bond& b : mol.bonds) out.insert({b.a, b.b});
  return out;
}

// 4HHB edited every way: a moved atom, the HEM of chain A deleted (its CONECT records
// name its atoms), waters of chain B deleted, one atom of chain B's HEM deleted (its FE's
// CONECT record then loses it), a methyl, an alanine and a water added.
struct Edited {
  std::string input;
  Molecule mol;
  uint32_t moved;
};
Edited edited_4hhb() {
  Edited e;
  e.input = read_input(data_dir("pdb") + "/4HHB.pdb");
  e.mol = load_molecule(e.input, "4HHB.pdb", keeping());
  EditHistory h;
  e.moved = one(e.mol, "chain A and resi 10 and name CA");
  apply(e.mol, h, move_edit({e.moved}, {{1.25f, -2.5f, 3.125f}}));
  apply(e.mol, h, delete_edit(select_atoms(e.mol, "chain A and resname HEM")));
  apply(e.mol, h, delete_edit(select_atoms(e.mol, "chain B and water")));
  apply(e.mol, h, delete_edit(select_atoms(e.mol, "chain B and resname HEM and name NA")));
  apply(e.mol, h, fragment_edit("methyl", one(e.mol, "chain B and resi 2 and name CB")));
  apply(e.mol, h, fragment_edit("ALA", one(e.mol, "chain D and resi 146 and name C")));
  apply(e.mol, h, fragment_edit("water", one(e.mol, "chain C and resi 3 and name O")));
  e.moved = one(e.mol, "chain A and resi 10 and name CA");
  return e;
}

// Atoms, elements, names and coordinates within `tolerance`; the same bonds.
void expect_same_molecule(const Molecule& got, const Molecule& want, double tolerance,
                          bool names = true) {
  ASSERT_EQ(got.atoms.size(), want.atoms.size());
  for (size_t i = 0; i < got.atoms.size(); ++i) {
    const Atom &a = got.atoms[i], &b = want.atoms[i];
    ASSERT_EQ(a.element, b.element) << i;
    if (names) {
      ASSERT_STREQ(a.name, b.name) << i;
    }
    ASSERT_NEAR(a.x, b.x, tolerance) << i;
    ASSERT_NEAR(a.y, b.y, tolerance) << i;
    ASSERT_NEAR(a.z, b.z, tolerance) << i;
  }
  EXPECT_EQ(bond_pairs(got), bond_pairs(want));
}

TEST(Write, UneditedPdbComesBackByteForByte) {
  for (const std::string& f : data_files("pdb")) {
    SCOPED_TRACE(f);
    std::string input = read_input(f);
    Molecule mol = load_molecule(input, f, keeping());
    EXPECT_TRUE(write_pdb(mol) == input);
  }
}

TEST(Write, AtomsNoModelKeepsStayInTheFile) {
  // An atom after ENDMDL outside any MODEL is not read; its line is still written back, and
  // the atoms read keep their own lines (found by the PDB save fuzz target).
  const std::string text =
      "MODEL        1\n"
      "ATOM      1  N   THR A   1      17.047  14.099   3.625  1.00 13.79           N\n"
      "ENDMDL\n"
      "ATOM      2  CA  THR A   1      16.967  12.784   4.338  1.00 10.80           C\n"
      "ATOM      3  C   THR A   1      15.685  12.755   5.133  1.00  9.19           C\n"
      "END\n";
  Molecule mol = load_molecule(text, "stray.pdb", keeping());
  ASSERT_EQ(mol.atoms.size(), 1u);
  ASSERT_EQ(mol.atom_lines.size(), 1u);
  EXPECT_EQ(write_pdb(mol), text);
  move_atom(mol, 0, {1, 2, 3});
  std::string out = write_pdb(mol);
  EXPECT_NE(out.find("ATOM      1  N   THR A   1       1.000   2.000   3.000"), std::string::npos);
  EXPECT_NE(out.find("ATOM      3  C "), std::string::npos);
}

TEST(Write, EditedPdbKeepsEveryUntouchedRecord) {
  Edited e = edited_4hhb();
  std::string out = write_pdb(e.mol);
  std::vector<std::string> in = lines(e.input), got = lines(out);
  // The serials deleted: their ATOM/HETATM lines, ANISOU and CONECT mentions go.
  std::set<std::string> deleted;
  for (uint32_t at : e.mol.deleted_lines) deleted.insert(e.input.substr(at + 6, 5));
  const size_t moved_at = e.mol.atom_lines[e.moved];
  const std::string moved_line =
      e.input.substr(moved_at, e.input.find('\n', moved_at) + 1 - moved_at);
  size_t g = 0, untouched = 0, conect_rewritten = 0;
  for (const std::string& line : in) {
    bool atom = line.rfind("ATOM  ", 0) == 0 || line.rfind("HETATM", 0) == 0;
    if (atom && deleted.count(line.substr(6, 5))) continue;
    bool conect = line.rfind("CONECT", 0) == 0;
    if (conect) {
      bool names_deleted = false;
      for (size_t c = 6; c + 5 <= 31 && c + 5 <= line.size(); c += 5)
        names_deleted = names_deleted || deleted.count(line.substr(c, 5));
      if (names_deleted) {
        // Rewritten without the deleted atoms; left out when it was about one or named
        // only deleted ones.
        bool any_left = false;
        for (size_t c = 11; c + 5 <= 31 && c + 5 <= line.size(); c += 5)
          any_left =
              any_left || (line.substr(c, 5) != "     " && !deleted.count(line.substr(c, 5)));
        if (deleted.count(line.substr(6, 5)) || !any_left) continue;
        while (g < got.size() && got[g].rfind("CONECT" + line.substr(6, 5), 0) != 0) ++g;
        ASSERT_LT(g, got.size()) << line;
        for (const std::string& s : deleted) EXPECT_EQ(got[g].find(s, 11), std::string::npos);
        ++g, ++conect_rewritten;
        continue;
      }
    }
    // Everything else in order: byte for byte, the moved atom's line but columns 31-54.
    while (g < got.size() && got[g].substr(0, 30) != line.substr(0, 30)) ++g;
    ASSERT_LT(g, got.size()) << "missing: " << line;
    if (line == moved_line) {
      EXPECT_EQ(got[g].substr(54), line.substr(54));
      EXPECT_EQ(got[g].substr(30, 24), "   1.250  -2.500   3.125");
    } else {
      EXPECT_EQ(got[g], line);
      ++untouched;
    }
    ++g;
  }
  EXPECT_GT(untouched, 4000u);
  EXPECT_GT(conect_rewritten, 0u);
  // Read back: the edited molecule.
  Molecule back = load_molecule(out, "saved.pdb");
  expect_same_molecule(back, e.mol, 0.0005);
  EXPECT_EQ(std::string(back.residues.back().name), "HOH");
}

TEST(Write, EveryFormatReadsBackAsTheEditedMolecule) {
  Edited e = edited_4hhb();
  Molecule cif = load_molecule(write_mmcif(e.mol), "saved.cif");
  expect_same_molecule(cif, e.mol, 0);  // shortest decimals that give the same float
  Molecule cml = load_molecule(write_cml(e.mol), "saved.cml");
  expect_same_molecule(cml, e.mol, 0);
  // SDF: names are the reader's own (element and count), coordinates to 0.0001 A, and the
  // bond block is the molecule's: exactly its bonds with their orders.
  Molecule sdf = read_sdf(write_sdf(e.mol), "saved.sdf");
  expect_same_molecule(sdf, e.mol, 0.00005, false);
  ASSERT_EQ(sdf.bonds.size(), e.mol.bonds.size());
  for (size_t i = 0; i < sdf.bonds.size(); ++i) EXPECT_EQ(sdf.bonds[i].order, e.mol.bonds[i].order);
}

TEST(Write, EveryDataFileSurvivesMmcifAndSdf) {
  // Nucleic acids (O5' needs quotes in CIF), NMR, ligands, insertion codes, 1AON's 58,870
  // atoms (V3000).
  std::vector<std::string> files = data_files("pdb");
  for (const std::string& f : data_files("mmcif")) files.push_back(f);
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    Molecule mol = load_file(f);
    std::string cif = write_mmcif(mol);
    expect_same_molecule(load_molecule(cif, "back.cif"), mol, 0);
    Molecule sdf = read_sdf(write_sdf(mol), "back.sdf");
    expect_same_molecule(sdf, mol, 0.00005, false);
  }
}

TEST(Write, SmallMoleculesAsV2000WithCharges) {
  Molecule mol = load_file(data_dir("sdf") + "/caffeine.sdf");
  mol.atoms[0].charge = 1;
  mol.atoms[3].charge = -2;
  std::string sdf = write_sdf(mol);
  EXPECT_NE(sdf.find(" V2000\n"), std::string::npos);
  EXPECT_NE(sdf.find("M  CHG  2   1   1   4  -2\n"), std::string::npos);
  Molecule back = read_sdf(sdf, "back.sdf");
  expect_same_molecule(back, mol, 0.00005);
  EXPECT_EQ(back.atoms[0].charge, 1);
  EXPECT_EQ(back.atoms[3].charge, -2);
  EXPECT_EQ(back.title, mol.title);
  EXPECT_EQ(back.kept_text, mol.kept_text);  // SD data items and properties
  // From PDB: 1CRN's 327 atoms fit V2000; 4HHB's 4779 need V3000.
  EXPECT_NE(write_sdf(load_file(data_dir("pdb") + "/1CRN.pdb")).find(" V2000\n"),
            std::string::npos);
  EXPECT_NE(write_sdf(load_file(data_dir("pdb") + "/4HHB.pdb")).find(" V3000\n"),
            std::string::npos);
}

TEST(Write, CrlfInputKeepsItsLineEnds) {
  std::string input = read_input(data_dir("pdb") + "/1CRN.pdb"), crlf;
  for (char c : input) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  Molecule mol = load_molecule(crlf, "crlf.pdb", keeping());
  EXPECT_EQ(write_pdb(mol), crlf);
  EditHistory h;
  apply(mol, h, move_edit({0}, {{1, 2, 3}}));
  apply(mol, h, fragment_edit("hydroxyl", 4));
  std::string out = write_pdb(mol);
  size_t lf = 0, crlf_count = 0;
  for (size_t i = 0; i < out.size(); ++i)
    if (out[i] == '\n') ++lf, crlf_count += i > 0 && out[i - 1] == '\r';
  EXPECT_EQ(lf, crlf_count);
  expect_same_molecule(load_molecule(out, "back.pdb"), mol, 0.0005);
}

TEST(Write, WithoutTheSourceEveryRecordComesFromTheModel) {
  // mmCIF to PDB: no source; CRYST1 from the cell, CONECT for the stated bonds.
  Molecule mol = load_file(data_dir("mmcif") + "/1CRN.cif");
  std::string pdb = write_pdb(mol);
  EXPECT_EQ(pdb.rfind("CRYST1   40.960   18.650   22.520  90.00  90.77  90.00 P 1 21 1", 0), 0u)
      << pdb.substr(0, 80);
  expect_same_molecule(load_molecule(pdb, "from_cif.pdb"), mol, 0.0005);
  // A PDB read without keep_source: the kept records where they were.
  Molecule crn = load_file(data_dir("pdb") + "/4HHB.pdb");
  Molecule back = load_molecule(write_pdb(crn), "again.pdb");
  expect_same_molecule(back, crn, 0.0005);
  EXPECT_EQ(back.kept_text, crn.kept_text);
  // NMR models: MODEL/ENDMDL.
  ReadOptions all;
  all.model = kAllModels;
  Molecule nmr = load_file(data_dir("pdb") + "/1LVZ.pdb", all);
  Molecule nmr_back = load_molecule(write_pdb(nmr), "nmr.pdb", all);
  EXPECT_EQ(nmr_back.models.size(), nmr.models.size());
  expect_same_molecule(nmr_back, nmr, 0.0005);
}

TEST(Write, AnisouGoesWithItsAtom) {
  const std::string text =
      "ATOM      1  N   THR A   1      17.047  14.099   3.625  1.00 13.79           N\n"
      "ANISOU    1  N   THR A   1     2406   1892   1614    198    519   -328       N\n"
      "ATOM      2  CA  THR A   1      16.967  12.784   4.338  1.00 10.80           C\n"
      "ANISOU    2  CA  THR A   1     1614   1892   2406   -198   -519    328       C\n"
      "ATOM      3  C   THR A   1      15.685  12.755   5.133  1.00  9.19           C\n"
      "ANISOU    3  C   THR A   1     1000   1000   1000      0      0      0       C\n"
      "END\n";
  for (bool source : {true, false}) {
    SCOPED_TRACE(source ? "over the source" : "from the model");
    ReadOptions options;
    options.keep_source = source;
    Molecule mol = load_molecule(text, "anisou.pdb", options);
    delete_atoms(mol, {1});
    std::string out = write_pdb(mol);
    EXPECT_EQ(out.find("ANISOU    2"), std::string::npos) << out;
    EXPECT_NE(out.find("ANISOU    1"), std::string::npos) << out;
    EXPECT_NE(out.find("ANISOU    3"), std::string::npos) << out;
    EXPECT_LT(out.find("ATOM      3"), out.find("ANISOU    3"));
  }
}

TEST(Write, ADeletedAtomTakesItsOtherAltlocsAlong) {
  // CA has altlocs A (0.6, read) and B (0.4, in the file only); deleting CA leaves out both
  // lines, else B would stand in for it when the file is read again. Model 2's CA stays.
  const std::string text =
      "MODEL        1\n"
      "ATOM      1  N   THR A   1      17.047  14.099   3.625  1.00 13.79           N\n"
      "ATOM      2  CA ATHR A   1      16.967  12.784   4.338  0.60 10.80           C\n"
      "ATOM      3  CA BTHR A   1      16.900  12.700   4.300  0.40 10.80           C\n"
      "ATOM      4  C   THR A   1      15.685  12.755   5.133  1.00  9.19           C\n"
      "ENDMDL\n"
      "MODEL        2\n"
      "ATOM      1  N   THR A   1      17.047  14.099   3.625  1.00 13.79           N\n"
      "ATOM      2  CA ATHR A   1      16.967  12.784   4.338  0.60 10.80           C\n"
      "ATOM      3  CA BTHR A   1      16.900  12.700   4.300  0.40 10.80           C\n"
      "ENDMDL\n"
      "END\n";
  Molecule mol = load_molecule(text, "altloc.pdb", keeping());
  ASSERT_EQ(mol.atoms.size(), 3u);
  delete_selected(mol, "name CA");
  std::string out = write_pdb(mol);
  EXPECT_EQ(out.find("ATOM      2  CA ATHR A   1"), out.rfind("ATOM      2  CA ATHR A   1"));
  EXPECT_EQ(out.find("ATOM      3  CA BTHR A   1"), out.rfind("ATOM      3  CA BTHR A   1"));
  EXPECT_GT(out.find("ATOM      3  CA BTHR A   1"), out.find("MODEL        2"));
  Molecule back = load_molecule(out, "back.pdb");
  EXPECT_TRUE(select_atoms(back, "name CA").empty());
  EXPECT_EQ(back.atoms.size(), 2u);
}

TEST(Write, ModelsOfOneNumberShareNoBonds) {
  // MODEL 1 twice (found by the PDB save fuzz target): a LINK resolved by the model's number
  // bonded the first model's MG to the second's CZ, a bond no SD record can hold.
  const std::string model =
      "MODEL        1\n"
      "ATOM      1  CZ  ARG A  27      12.800  10.000  10.000  1.00 10.00           C\n"
      "HETATM    2 MG    MG A 550      14.000  10.000  10.000  1.00 10.00          MG\n"
      "ENDMDL\n";
  const std::string text =
      model + model +
      "LINK         CZ  ARG A  27                MG    MG A 550     1555   1555  2.17\n";
  ReadOptions all;
  all.model = kAllModels;
  Molecule mol = load_molecule(text, "twice.pdb", all);
  ASSERT_EQ(mol.models.size(), 2u);
  ASSERT_EQ(mol.bonds.size(), 2u);
  for (const Bond& b : mol.bonds) EXPECT_EQ(b.b, b.a + 1);  // CZ-MG within each model
  Molecule back = read_sdf(write_sdf(mol), "twice.sdf", all);
  EXPECT_EQ(back.atoms.size(), 4u);
  EXPECT_EQ(back.bonds.size(), 2u);
}

TEST(Write, WhatPdbCannotHoldIsAnError) {
  Molecule mol = load_file(data_dir("pdb") + "/1CRN.pdb");
  mol.atoms[3].x = 12345.5f;
  try {
    write_pdb(mol);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("atom 3 (O of THR 1 chain A): x = 12345.5"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(write_mmcif(mol));
  mol.atoms[3].x = 1;
  set_name(mol.chains[0].name, "AB");
  EXPECT_THROW(write_pdb(mol), Error);
  EXPECT_THROW(write_molecule(mol, Format::Unknown), Error);
}

// The cost of keep_source, in heap bytes per atom of 1AON (58,674 atoms): the input text
// and a 4-byte line offset per atom.
TEST(Write, KeptSourceCostsTheTextAndFourBytesPerAtom) {
  std::string input = read_input(data_dir("pdb") + "/1AON.pdb.gz");
  size_t before = sx3d::test::heap_in_use();
  Molecule plain = load_molecule(input, "1AON.pdb");
  size_t without = sx3d::test::heap_in_use() - before;
  before = sx3d::test::heap_in_use();
  Molecule kept = load_molecule(input, "1AON.pdb", keeping());
  size_t with = sx3d::test::heap_in_use() - before;
  double per_atom = double(with - without) / double(kept.atoms.size());
  double text_per_atom = double(input.size()) / double(kept.atoms.size());
  std::printf(
      "1AON: %zu atoms, model %.1f bytes/atom, kept source %.1f bytes/atom more "
      "(text %.1f)\n",
      kept.atoms.size(), double(without) / double(kept.atoms.size()), per_atom, text_per_atom);
  EXPECT_LE(per_atom, text_per_atom + 4 + 1);  // 1: vector slack and the string's end
  EXPECT_GE(per_atom, text_per_atom + 4 - 0.01);
}

// gemmi (Debian's python3-gemmi) and Open Babel read what we write: the same atoms at the
// same coordinates.
TEST(Write, GemmiAndOpenBabelReadOurFiles) {
  Edited e = edited_4hhb();
  const std::string dir = temp_dir();
  write_file(dir + "/saved.cif", write_mmcif(e.mol));
  write_file(dir + "/saved.pdb", write_pdb(e.mol));
  write_file(dir + "/saved.sdf", write_sdf(e.mol));
  double sx = 0;
  for (const Atom& a : e.mol.atoms) sx += a.x;
  for (const char* f : {"/saved.cif", "/saved.pdb"}) {
    SCOPED_TRACE(f);
    int status = -1;
    std::string got = run(std::string(kGemmiPython) +
                              " -c \"import gemmi,sys; st=gemmi.read_structure(sys.argv[1]); "
                              "m=st[0]; a=[x for c in m for r in c for x in r]; "
                              "print(len(a), '%.3f' % sum(x.pos.x for x in a))\" '" +
                              dir + f + "'",
                          &status);
    ASSERT_EQ(status, 0) << got;
    size_t n = 0;
    double gx = 0;
    ASSERT_EQ(std::sscanf(got.c_str(), "%zu %lf", &n, &gx), 2) << got;
    EXPECT_EQ(n, e.mol.atoms.size());
    EXPECT_NEAR(gx, sx, 0.0005 * double(n));
  }
  // -otxt prints the title, then the properties appended: the last numbers of line 1.
  auto last_numbers = [](const std::string& out, size_t n) {
    std::string first = out.substr(0, out.find('\n'));
    std::vector<size_t> v;
    size_t end = first.size();
    while (v.size() < n && end > 0) {
      size_t start = first.find_last_of(' ', end - 1);
      start = start == std::string::npos ? 0 : start + 1;
      v.insert(v.begin(), size_t(std::atol(first.substr(start, end - start).c_str())));
      if (start == 0) break;
      end = start - 1;
    }
    return v;
  };
  int status = -1;
  std::string ob =
      run("obabel -isdf '" + dir + "/saved.sdf' -otxt --append 'atoms bonds' 2>/dev/null");
  std::vector<size_t> counts = last_numbers(ob, 2);
  ASSERT_EQ(counts.size(), 2u) << ob;
  EXPECT_EQ(counts[0], e.mol.atoms.size()) << ob;
  EXPECT_EQ(counts[1], e.mol.bonds.size()) << ob;
  ob = run("obabel -ipdb '" + dir + "/saved.pdb' -otxt --append atoms 2>/dev/null", &status);
  ASSERT_EQ(status, 0) << ob;
  counts = last_numbers(ob, 1);
  ASSERT_EQ(counts.size(), 1u) << ob;
  EXPECT_EQ(counts[0], e.mol.atoms.size()) << ob;
}

}  // namespace
}  // namespace sx3d::chem::test

// PDB/mmCIF -> CML -> Molecule loses no field; hybrid-36 (gemmi) and Open Babel's shifted
// six-digit serials read right on files tiled from a real structure past 99,999 atoms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "chem_test_util.h"

namespace sx3d::chem::test {
namespace {

void expect_same(const Molecule& a, const Molecule& b) {
  ASSERT_EQ(a.atoms.size(), b.atoms.size());
  for (size_t i = 0; i < a.atoms.size(); ++i) {
    const Atom& x = a.atoms[i];
    const Atom& y = b.atoms[i];
    SCOPED_TRACE("atom " + std::to_string(i) + " " + x.name);
    ASSERT_EQ(x.x, y.x);
    ASSERT_EQ(x.y, y.y);
    ASSERT_EQ(x.z, y.z);
    ASSERT_EQ(x.occupancy, y.occupancy);
    ASSERT_EQ(x.b_iso, y.b_iso);
    ASSERT_EQ(x.serial, y.serial);
    ASSERT_STREQ(x.name, y.name);
    ASSERT_EQ(x.altloc, y.altloc);
    ASSERT_EQ(x.element, y.element);
    ASSERT_EQ(x.charge, y.charge);
    ASSERT_EQ(x.flags, y.flags);
    ASSERT_EQ(x.residue, y.residue);
  }
  ASSERT_EQ(a.residues.size(), b.residues.size());
  for (size_t i = 0; i < a.residues.size(); ++i) {
    ASSERT_STREQ(a.residues[i].name, b.residues[i].name);
    ASSERT_EQ(a.residues[i].seqnum, b.residues[i].seqnum);
    ASSERT_EQ(a.residues[i].icode, b.residues[i].icode);
    ASSERT_EQ(a.residues[i].segment_id(), b.residues[i].segment_id());
    ASSERT_EQ(a.residues[i].chain, b.residues[i].chain);
    ASSERT_EQ(a.residues[i].atom_begin, b.residues[i].atom_begin);
    ASSERT_EQ(a.residues[i].atom_end, b.residues[i].atom_end);
  }
  ASSERT_EQ(a.chains.size(), b.chains.size());
  for (size_t i = 0; i < a.chains.size(); ++i) {
    ASSERT_STREQ(a.chains[i].name, b.chains[i].name);
    ASSERT_EQ(a.chains[i].model, b.chains[i].model);
    ASSERT_EQ(a.chains[i].residue_begin, b.chains[i].residue_begin);
    ASSERT_EQ(a.chains[i].residue_end, b.chains[i].residue_end);
  }
  ASSERT_EQ(a.models.size(), b.models.size());
  for (size_t i = 0; i < a.models.size(); ++i) {
    ASSERT_EQ(a.models[i].number, b.models[i].number);
    ASSERT_EQ(a.models[i].chain_begin, b.models[i].chain_begin);
    ASSERT_EQ(a.models[i].chain_end, b.models[i].chain_end);
  }
  ASSERT_EQ(a.bonds.size(), b.bonds.size());
  for (size_t i = 0; i < a.bonds.size(); ++i) {
    ASSERT_EQ(a.bonds[i].a, b.bonds[i].a);
    ASSERT_EQ(a.bonds[i].b, b.bonds[i].b);
    ASSERT_EQ(a.bonds[i].order, b.bonds[i].order);
    ASSERT_EQ(a.bonds[i].source, b.bonds[i].source);
  }
  EXPECT_EQ(a.cell.present, b.cell.present);
  EXPECT_EQ(a.cell.a, b.cell.a);
  EXPECT_EQ(a.cell.beta, b.cell.beta);
  EXPECT_STREQ(a.cell.space_group, b.cell.space_group);
  EXPECT_EQ(a.title, b.title);
  EXPECT_EQ(a.id_code, b.id_code);
  ASSERT_EQ(a.kept.size(), b.kept.size());
  for (size_t i = 0; i < a.kept.size(); ++i) {
    ASSERT_EQ(a.kept_line(a.kept[i]), b.kept_line(b.kept[i]));
    ASSERT_EQ(a.kept[i].atoms_before, b.kept[i].atoms_before);
  }
}

TEST(RoundTrip, StructureToCmlToMoleculeLosesNoField) {
  std::vector<std::string> files = data_files("pdb");
  for (const std::string& f : data_files("mmcif")) files.push_back(f);
  ReadOptions everything;
  everything.model = kAllModels;
  everything.all_altlocs = true;
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    Molecule mol = load_file(f, everything);
    std::string cml = write_cml(mol);
    Molecule back = read_cml(cml, "roundtrip.cml", everything);
    perceive_bonds(back);  // must add nothing: the CML holds every bond
    expect_same(mol, back);
  }
}

TEST(RoundTrip, CmlIsValidAgainstTheCmlSchema) {
  std::string schema = data_root() + "/schemas/cml-schema.xsd";
  for (const char* f : {"pdb/1CRN.pdb", "pdb/1ORC.pdb", "pdb/4HHB.pdb", "mmcif/1RNA.cif"}) {
    SCOPED_TRACE(f);
    Molecule mol = load_file(data_root() + "/" + f);
    std::string path = temp_dir() + "/schema_check.cml";
    write_file(path, write_cml(mol));
    int status = -1;
    std::string out =
        run("xmllint --nonet --noout --schema '" + schema + "' '" + path + "' 2>&1", &status);
    EXPECT_EQ(status, 0) << out;
  }
}

// Tiles 1AON twice (117,740 atoms) with gemmi, residue numbers past 9,999 in the copy, and
// writes it as PDB (gemmi: hybrid-36 serials and resSeq) and mmCIF (the reference).
struct Tiled {
  std::string pdb, cif, obabel_pdb;
};

const Tiled& tiled() {
  static const Tiled t = [] {
    Tiled t;
    std::string dir = temp_dir();
    t.pdb = dir + "/tiled_gemmi.pdb";
    t.cif = dir + "/tiled_gemmi.cif";
    t.obabel_pdb = dir + "/tiled_obabel.pdb";
    std::string script =
        "import sys, gemmi\n"
        "st = gemmi.read_structure(sys.argv[1])\n"
        "st.setup_entities()\n"
        "model = st[0]\n"
        "names = [ch.name for ch in model]\n"
        "free = [c for c in 'abcdefghijklmnopqrstuvwxyz0123456789' if c not in names]\n"
        "for i, name in enumerate(names):\n"
        "    model.add_chain(model[i])\n"
        "    ch = model[len(model) - 1]\n"
        "    ch.name = free[i]\n"
        "    for res in ch:\n"
        "        res.seqid = gemmi.SeqId(res.seqid.num + 10000, res.seqid.icode)\n"
        "        for a in res:\n"
        "            a.pos = gemmi.Position(a.pos.x + 250, a.pos.y, a.pos.z)\n"
        "st.setup_entities()\n"
        "st.write_pdb(sys.argv[2])\n"
        "st.make_mmcif_document().write_file(sys.argv[3])\n";
    write_file(dir + "/tile.py", script);
    run(std::string(kGemmiPython) + " " + dir + "/tile.py '" + data_dir("pdb") + "/1AON.pdb.gz' " +
        t.pdb + " " + t.cif);
    // Open Babel without bond perception (-ab): it writes serials past 99,999 with "%5d".
    run("obabel -ipdb " + t.pdb + " -ab -opdb -O " + t.obabel_pdb + " 2>/dev/null");
    return t;
  }();
  return t;
}

TEST(LargeFiles, GemmiHybrid36ReadsLikeTheMmcifReference) {
  const Tiled& t = tiled();
  Molecule pdb = load_file(t.pdb, {}, false);
  Molecule cif = load_file(t.cif, {}, false);
  ASSERT_GT(pdb.atoms.size(), 100000u);
  // gemmi reads its own hybrid-36 right: atom count and the last serial.
  std::string gemmi = run(std::string(kGemmiPython) +
                          " -c \"import gemmi,sys; m=gemmi.read_structure(sys.argv[1])[0]; "
                          "print(m.count_atom_sites(), [r for r in m.all()][-1].atom.serial)\" " +
                          t.pdb);
  size_t gemmi_atoms = 0;
  int gemmi_last_serial = 0;
  std::sscanf(gemmi.c_str(), "%zu %d", &gemmi_atoms, &gemmi_last_serial);
  EXPECT_EQ(pdb.atoms.size(), gemmi_atoms);
  EXPECT_EQ(pdb.atoms.back().serial, gemmi_last_serial);
  ASSERT_EQ(pdb.atoms.size(), cif.atoms.size());
  bool saw_hybrid_serial = false, saw_hybrid_resseq = false;
  std::string text = read_input(t.pdb);
  saw_hybrid_serial = text.find("ATOM  A0000") != std::string::npos;
  saw_hybrid_resseq =
      text.find(" A000 ") != std::string::npos || text.find("A000") != std::string::npos;
  EXPECT_TRUE(saw_hybrid_serial);
  EXPECT_TRUE(saw_hybrid_resseq);
  for (size_t i = 0; i < pdb.atoms.size(); ++i) {
    const Atom& a = pdb.atoms[i];
    const Atom& b = cif.atoms[i];
    if (i > 0) {
      ASSERT_GT(a.serial, pdb.atoms[i - 1].serial) << i;  // TER takes serials too
    }
    ASSERT_EQ(a.x, b.x) << i;
    ASSERT_EQ(a.y, b.y) << i;
    ASSERT_EQ(a.z, b.z) << i;
    ASSERT_STREQ(a.name, b.name) << i;
    ASSERT_EQ(pdb.residue_of(a).seqnum, cif.residue_of(b).seqnum) << i;
  }
  EXPECT_GT(pdb.atoms.back().serial, 99999);
  EXPECT_GT(pdb.residue_of(pdb.atoms.back()).seqnum, 9999);
}

TEST(LargeFiles, OpenBabelShiftedSerialsAreDetectedAndReadRight) {
  const Tiled& t = tiled();
  std::string text = read_input(t.obabel_pdb);
  // Open Babel's file really has lines shifted by a six-digit serial.
  size_t shifted = text.find("\nATOM  100000");
  if (shifted == std::string::npos) shifted = text.find("\nHETATM100000");
  ASSERT_NE(shifted, std::string::npos) << "Open Babel wrote no six-digit serial";
  Molecule ob = load_file(t.obabel_pdb, {}, false);
  Molecule ref = load_file(t.cif, {}, false);
  ASSERT_EQ(ob.atoms.size(), ref.atoms.size());
  for (size_t i = 0; i < ob.atoms.size(); ++i) {
    const Atom& a = ob.atoms[i];
    const Atom& b = ref.atoms[i];
    ASSERT_EQ(a.x, b.x) << i;
    ASSERT_EQ(a.y, b.y) << i;
    ASSERT_EQ(a.z, b.z) << i;
    ASSERT_EQ(a.element, b.element) << i;
    ASSERT_STREQ(a.name, b.name) << i;
    ASSERT_EQ(a.occupancy, b.occupancy) << i;
  }
  EXPECT_EQ(ob.atoms.back().serial, static_cast<int>(ob.atoms.size()));
  // Open Babel wrote every resSeq past 9999 as 0, so neighbours of one name run together into
  // one residue: the template still bonds no atom of one to an atom of the other.
  perceive_bonds(ob);
  float longest = 0;
  for (const Bond& bond : ob.bonds) {
    const Atom& x = ob.atoms[bond.a];
    const Atom& y = ob.atoms[bond.b];
    if (ob.residue_of(x).kind != uint8_t(ResidueKind::AminoAcid) ||
        ob.residue_of(y).kind != uint8_t(ResidueKind::AminoAcid))
      continue;
    longest = std::max(longest, std::sqrt((x.x - y.x) * (x.x - y.x) + (x.y - y.y) * (x.y - y.y) +
                                          (x.z - y.z) * (x.z - y.z)));
  }
  EXPECT_LT(longest, 2.6f);
  // For the record: gemmi's reading of the same file, compared to the reference.
  std::string gemmi_x = run(std::string(kGemmiPython) +
                            " -c \"import gemmi,sys; st=gemmi.read_structure(sys.argv[1]); "
                            "a=[a for r in st[0].all() for a in [r.atom]][-1]; "
                            "print(a.pos.x)\" " +
                            t.obabel_pdb + " 2>&1");
  std::printf("last atom x: reference %.3f, ours %.3f, gemmi %s", ref.atoms.back().x,
              ob.atoms.back().x, gemmi_x.c_str());
}

}  // namespace
}  // namespace sx3d::chem::test

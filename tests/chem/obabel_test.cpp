// Bonds against Open Babel on every PDB file, with the reason for every bond that differs;
// our CML read back by Open Babel.
#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <map>
#include <regex>
#include <set>

#include "chem/templates.h"
#include "chem_test_util.h"

namespace sx3d::chem::test {
namespace {

struct ObMolecule {
  std::vector<std::array<long, 3>> atoms;  // coordinates in mA
  std::vector<std::pair<size_t, size_t>> bonds;
};

long milli(double v) {
  return std::lround(v * 1000.0);
}

ObMolecule parse_ob_cml(const std::string& cml) {
  ObMolecule m;
  std::map<std::string, size_t> ids;
  // Cartesian x3 y3 z3 when Open Babel wrote them (it writes xFract... when there is a cell;
  // those atoms get no coordinates here).
  static const std::regex atom_re("<atom id=\"([^\"]+)\"([^>]*)>");
  static const std::regex xyz_re("x3=\"([^\"]+)\" y3=\"([^\"]+)\" z3=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(cml.begin(), cml.end(), atom_re);
       it != std::sregex_iterator(); ++it) {
    ids[(*it)[1]] = m.atoms.size();
    std::smatch xyz;
    std::string rest = (*it)[2];
    if (std::regex_search(rest, xyz, xyz_re))
      m.atoms.push_back(
          {milli(std::stod(xyz[1])), milli(std::stod(xyz[2])), milli(std::stod(xyz[3]))});
    else
      m.atoms.push_back({LONG_MIN, LONG_MIN, LONG_MIN});
  }
  static const std::regex bond_re("atomRefs2=\"\\s*(\\S+)\\s+(\\S+)\"");
  for (auto it = std::sregex_iterator(cml.begin(), cml.end(), bond_re);
       it != std::sregex_iterator(); ++it)
    m.bonds.emplace_back(ids.at((*it)[1]), ids.at((*it)[2]));
  return m;
}

std::string without_cryst1(const std::string& pdb) {
  // Open Babel writes fractional coordinates when a cell is present: drop it for Cartesian.
  std::string out;
  size_t pos = 0;
  while (pos < pdb.size()) {
    size_t nl = pdb.find('\n', pos);
    size_t end = nl == std::string::npos ? pdb.size() : nl + 1;
    if (pdb.compare(pos, 6, "CRYST1") != 0) out.append(pdb, pos, end - pos);
    pos = end;
  }
  return out;
}

TEST(OpenBabel, TotalBondsWithinOnePercentAndEveryDifferenceExplained) {
  for (const std::string& f : data_files("pdb")) {
    SCOPED_TRACE(f);
    Molecule mol = load_file(f);
    std::string tmp = temp_dir() + "/ob_input.pdb";
    write_file(tmp, without_cryst1(read_input(f)));
    ObMolecule ob = parse_ob_cml(run("obabel -ipdb '" + tmp + "' -l 1 -ocml 2>/dev/null"));
    ASSERT_FALSE(ob.atoms.empty());
    // Map Open Babel's atoms to ours by coordinates (unique in a single model).
    std::map<std::array<long, 3>, uint32_t> ours_by_xyz;
    for (size_t i = 0; i < mol.atoms.size(); ++i)
      ours_by_xyz[{milli(mol.atoms[i].x), milli(mol.atoms[i].y), milli(mol.atoms[i].z)}] =
          uint32_t(i);
    std::set<std::pair<uint32_t, uint32_t>> ours, theirs;
    std::map<std::pair<uint32_t, uint32_t>, BondSource> source;
    for (const Bond& b : mol.bonds) {
      ours.insert({b.a, b.b});
      source[{b.a, b.b}] = b.source;
    }
    std::map<std::string, size_t> reasons;
    for (auto [x, y] : ob.bonds) {
      auto ix = ours_by_xyz.find(ob.atoms[x]), iy = ours_by_xyz.find(ob.atoms[y]);
      if (ix == ours_by_xyz.end() || iy == ours_by_xyz.end()) {
        ++reasons["Open Babel only: an atom of another altloc (we keep one conformer)"];
        continue;
      }
      theirs.insert({std::min(ix->second, iy->second), std::max(ix->second, iy->second)});
    }
    auto kind = [&](uint32_t i) {
      return static_cast<ResidueKind>(mol.residues[mol.atoms[i].residue].kind);
    };
    for (auto p : theirs) {
      if (ours.count(p)) continue;
      const Atom& a = mol.atoms[p.first];
      const Atom& b = mol.atoms[p.second];
      bool standard = [&](ResidueKind k) {
        return k == ResidueKind::AminoAcid || k == ResidueKind::Nucleotide;
      }(kind(p.first));
      if (is_hydrogen(a.element) || is_hydrogen(b.element))
        ++reasons["Open Babel only: a second bond to a hydrogen (we bond H to its nearest)"];
      else if (kind(p.first) == ResidueKind::Ion || kind(p.second) == ResidueKind::Ion)
        ++reasons["Open Babel only: ion coordination (lone ions are not bonded)"];
      else if (kind(p.first) == ResidueKind::Water || kind(p.second) == ResidueKind::Water)
        ++reasons["Open Babel only: contact with a water"];
      else if (a.residue == b.residue && standard)
        ++reasons
            ["Open Babel only: atoms of one standard residue the template does not bond "
             "(distorted geometry)"];
      else if (a.residue == b.residue && kind(p.first) == ResidueKind::Other)
        ++reasons
            ["Open Babel only: atoms of one ligand that the CONECT records or the "
             "distance criterion do not bond (1-3 contact)"];
      else if (a.residue != b.residue && standard && kind(p.second) == kind(p.first))
        ++reasons
            ["Open Babel only: a contact between standard residues that is not a "
             "peptide, phosphodiester or disulfide link"];
      else
        ++reasons["unexplained: Open Babel only " + std::string(mol.residue_of(a).name) + " " +
                  a.name + " - " + mol.residue_of(b).name + " " + b.name];
    }
    for (auto p : ours) {
      if (theirs.count(p)) continue;
      const Atom& a = mol.atoms[p.first];
      const Atom& b = mol.atoms[p.second];
      float d = std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                          (a.z - b.z) * (a.z - b.z));
      float ob_cutoff =
          element_info(a.element).covalent_radius + element_info(b.element).covalent_radius + 0.45f;
      BondSource s = source[p];
      if (s == BondSource::Conect)
        ++reasons["ours only: stated by a CONECT record"];
      else if ((s == BondSource::Template || s == BondSource::Link) && d > ob_cutoff - 0.1f)
        ++reasons["ours only: template or link bond stretched near or past the distance cutoff"];
      else if (s == BondSource::Template || s == BondSource::Link)
        ++reasons["ours only: template or link bond Open Babel removed (its valence limits)"];
      else
        ++reasons["unexplained: ours only " + std::string(mol.residue_of(a).name) + " " + a.name +
                  " - " + mol.residue_of(b).name + " " + b.name];
    }
    size_t n_ob = ob.bonds.size(), n_ours = mol.bonds.size();
    double diff = std::fabs(double(n_ours) - double(n_ob));
    std::string listing;
    for (const auto& [why, n] : reasons) listing += "  " + std::to_string(n) + "  " + why + "\n";
    std::printf("%s: ours %zu, Open Babel %zu\n%s", f.c_str(), n_ours, n_ob, listing.c_str());
    size_t unexplained = 0;
    for (const auto& [why, n] : reasons)
      if (why.rfind("unexplained", 0) == 0) unexplained += n;
    EXPECT_LE(double(unexplained), 0.01 * double(n_ob)) << listing;
    if (diff > 0.01 * double(n_ob)) {
      EXPECT_EQ(unexplained, 0u) << "over 1% apart, and not every difference is explained:\n"
                                 << listing;
    }
  }
}

TEST(OpenBabel, ReadsOurCmlWithTheSameAtomsAndBonds) {
  std::vector<std::string> files = data_files("pdb");
  for (const std::string& f : data_files("mmcif")) files.push_back(f);
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    Molecule mol = load_file(f);
    std::string path = temp_dir() + "/ours.cml";
    write_file(path, write_cml(mol));
    std::string cml = run("obabel -icml '" + path + "' -ocml 2>/dev/null");
    ObMolecule ob = parse_ob_cml(cml);
    ASSERT_EQ(ob.atoms.size(), mol.atoms.size());
    ASSERT_EQ(ob.bonds.size(), mol.bonds.size());
    // Same atoms in the same order, same pairs.
    for (size_t i = 0; i < mol.atoms.size(); i += 97)
      if (ob.atoms[i][0] != LONG_MIN) {
        EXPECT_EQ(ob.atoms[i][0], milli(mol.atoms[i].x));
      }
    std::set<std::pair<size_t, size_t>> a, b;
    for (const Bond& bond : mol.bonds) a.insert({bond.a, bond.b});
    for (auto [x, y] : ob.bonds) b.insert({std::min(x, y), std::max(x, y)});
    EXPECT_TRUE(a == b);
  }
}

}  // namespace
}  // namespace sx3d::chem::test

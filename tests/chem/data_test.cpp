// Atom counts over every real PDB and mmCIF file against gemmi, computed at test time, and
// CML/SDF counts against Open Babel and the SDF counts lines.
#include <gtest/gtest.h>

#include <map>
#include <sstream>

#include "chem_test_util.h"

namespace sx3d::chem::test {
namespace {

struct GemmiCounts {
  size_t model0 = 0, model0_one_altloc = 0, all_models = 0, models = 0, residues0 = 0;
};

// One python run for all files: gemmi 0.5.7 from Debian.
const std::map<std::string, GemmiCounts>& gemmi_counts() {
  static const std::map<std::string, GemmiCounts> counts = [] {
    std::map<std::string, GemmiCounts> out;
    std::string files;
    for (const char* sub : {"pdb", "mmcif"})
      for (const std::string& f : data_files(sub)) files += " '" + f + "'";
    std::string script =
        "import sys, gemmi\n"
        "for f in sys.argv[1:]:\n"
        "    st = gemmi.read_structure(f)\n"
        "    m0 = st[0].count_atom_sites()\n"
        "    r0 = sum(len(ch) for ch in st[0])\n"
        "    total = sum(m.count_atom_sites() for m in st)\n"
        "    st.remove_alternative_conformations()\n"
        "    print(f, m0, st[0].count_atom_sites(), total, len(st), r0)\n";
    write_file(temp_dir() + "/gemmi_counts.py", script);
    std::string text =
        run(std::string(kGemmiPython) + " " + temp_dir() + "/gemmi_counts.py" + files);
    std::istringstream in(text);
    std::string path;
    GemmiCounts c;
    while (in >> path >> c.model0 >> c.model0_one_altloc >> c.all_models >> c.models >> c.residues0)
      out[path] = c;
    return out;
  }();
  return counts;
}

TEST(GemmiCounts, EveryPdbAndMmcifFile) {
  const auto& counts = gemmi_counts();
  size_t files = 0;
  for (const char* sub : {"pdb", "mmcif"}) {
    for (const std::string& f : data_files(sub)) {
      SCOPED_TRACE(f);
      auto it = counts.find(f);
      ASSERT_NE(it, counts.end()) << "gemmi did not report on " << f;
      const GemmiCounts& g = it->second;
      ReadOptions all_alt;
      all_alt.all_altlocs = true;
      Molecule first = load_file(f, all_alt, false);
      EXPECT_EQ(first.atoms.size(), g.model0);
      EXPECT_EQ(first.residues.size(), g.residues0);
      Molecule chosen = load_file(f, {}, false);
      EXPECT_EQ(chosen.atoms.size(), g.model0_one_altloc);
      ReadOptions every;
      every.model = kAllModels;
      every.all_altlocs = true;
      Molecule all = load_file(f, every, false);
      EXPECT_EQ(all.atoms.size(), g.all_models);
      EXPECT_EQ(all.models.size(), g.models);
      ++files;
    }
  }
  EXPECT_GE(files, 10u);
}

// Counts the <atom and <bond elements Open Babel writes when it reads `path` as `format`.
std::pair<size_t, size_t> obabel_counts(const std::string& path, const std::string& format) {
  std::string cml = run("obabel -i" + format + " '" + path + "' -l 1 -ocml 2>/dev/null");
  auto count = [&](const char* tag) {
    size_t n = 0, pos = 0;
    while ((pos = cml.find(tag, pos)) != std::string::npos) {
      ++n;
      pos += 1;
    }
    return n;
  };
  return {count("<atom "), count("<bond ")};
}

TEST(CmlFiles, AtomsAndBondsEqualOpenBabel) {
  std::vector<std::string> files = data_files("cml", true);
  ASSERT_FALSE(files.empty());
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    Molecule mol = load_file(f);
    auto [atoms, bonds] = obabel_counts(f, "cml");
    if (atoms == 0) {
      // Open Babel reads no CML 1 with <float builtin=...> children: check by the file's
      // own element count instead.
      std::string bytes = read_input(f);
      size_t n = 0, pos = 0;
      while ((pos = bytes.find("<atom ", pos)) != std::string::npos) ++n, ++pos;
      EXPECT_EQ(mol.atoms.size(), n) << "Open Babel read nothing; counted <atom elements";
      continue;
    }
    EXPECT_EQ(mol.atoms.size(), atoms);
    std::string bytes = read_input(f);
    if (bonds == 0 && bytes.find("atomsRefs2=") != std::string::npos) {
      // Listed difference: EBI's files misspell atomRefs2 as atomsRefs2; Open Babel then
      // drops every bond, we read them. Compare with the file's <bond elements.
      size_t n = 0, pos = 0;
      while ((pos = bytes.find("<bond ", pos)) != std::string::npos) ++n, ++pos;
      EXPECT_EQ(mol.bonds.size(), n);
      continue;
    }
    EXPECT_EQ(mol.bonds.size(), bonds);
  }
}

// SDF as the reference: Open Babel converts each SDF to CML; our reader must give the
// atom and bond counts of the SDF's own counts line.
TEST(SdfReference, CmlFromSdfHasTheCountsOfTheCountsLine) {
  std::vector<std::string> files = data_files("sdf");
  ASSERT_FALSE(files.empty());
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    std::string sdf = read_input(f);
    // The first record's counts line is line 4: "aaabbb...".
    std::istringstream in(sdf);
    std::string line;
    for (int i = 0; i < 4; ++i) std::getline(in, line);
    size_t atoms = std::stoul(line.substr(0, 3)), bonds = std::stoul(line.substr(3, 3));
    std::string cml = run("obabel -isdf '" + f + "' -l 1 -ocml 2>/dev/null");
    ASSERT_FALSE(cml.empty());
    Molecule mol = read_cml(cml, f + ".cml");
    perceive_bonds(mol);
    EXPECT_EQ(mol.atoms.size(), atoms);
    EXPECT_EQ(mol.bonds.size(), bonds);
  }
}

}  // namespace
}  // namespace sx3d::chem::test

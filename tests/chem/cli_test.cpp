// shaderx3d pdb2cml and info, run as a user would.
#include <gtest/gtest.h>

#include <regex>

#include "chem/secondary.h"
#include "chem/selection.h"
#include "chem_test_util.h"

namespace sx3d::chem::test {
namespace {

std::string cli() {
  return SHADERX3D_CLI;
}

size_t json_number(const std::string& json, const std::string& key) {
  std::smatch m;
  std::regex re("\"" + key + "\": ([0-9]+)");
  if (!std::regex_search(json, m, re)) return SIZE_MAX;
  return std::stoul(m[1]);
}

TEST(Cli, InfoJsonCountsEqualGemmi) {
  for (const std::string& f : {data_dir("pdb") + "/1AON.pdb.gz", data_dir("mmcif") + "/1RNA.cif",
                               data_dir("pdb") + "/1LVZ.pdb"}) {
    SCOPED_TRACE(f);
    int status = -1;
    std::string json = run(cli() + " info --json '" + f + "'", &status);
    ASSERT_EQ(status, 0) << json;
    std::string gemmi = run(std::string(kGemmiPython) +
                            " -c \"import gemmi,sys; st=gemmi.read_structure(sys.argv[1]); "
                            "st.remove_alternative_conformations(); m=st[0]; "
                            "print(m.count_atom_sites(), sum(len(c) for c in m))\" '" +
                            f + "'");
    size_t atoms = 0, residues = 0;
    std::sscanf(gemmi.c_str(), "%zu %zu", &atoms, &residues);
    EXPECT_EQ(json_number(json, "atoms"), atoms);
    EXPECT_EQ(json_number(json, "residues"), residues);
    EXPECT_EQ(json_number(json, "models"), 1u);
    EXPECT_NE(json_number(json, "bonds"), SIZE_MAX);
    EXPECT_NE(json_number(json, "chains"), SIZE_MAX);
    EXPECT_NE(json.find("\"elements\": {"), std::string::npos);
  }
  std::string all = run(cli() + " info --json --model all '" + data_dir("pdb") + "/1LVZ.pdb'");
  EXPECT_EQ(json_number(all, "models"), 20u);
}

TEST(Cli, Pdb2CmlFromFileAndStdin) {
  std::string out = temp_dir() + "/cli.cml";
  int status = -1;
  run(cli() + " pdb2cml '" + data_dir("pdb") + "/4HHB.pdb' -o " + out, &status);
  ASSERT_EQ(status, 0);
  Molecule mol = read_cml(read_input(out), out);
  Molecule direct = load_file(data_dir("pdb") + "/4HHB.pdb");
  EXPECT_EQ(mol.atoms.size(), direct.atoms.size());
  EXPECT_EQ(mol.bonds.size(), direct.bonds.size());
  std::string from_stdin =
      run(cli() + " pdb2cml - < '" + data_dir("mmcif") + "/1CRN.cif'", &status);
  ASSERT_EQ(status, 0);
  EXPECT_EQ(read_cml(from_stdin, "stdin.cml").atoms.size(),
            load_file(data_dir("mmcif") + "/1CRN.cif").atoms.size());
}

TEST(Cli, ErrorsNameFileLineColumnAndExitCodes) {
  std::string bad = temp_dir() + "/bad.pdb";
  write_file(bad, "ATOM      1  N   THR A   1      17.047  14.099   3.6z5\n");
  int status = -1;
  std::string err = run(cli() + " info '" + bad + "' 2>&1", &status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(err.find(bad + ":1:47: expected a number for z in columns 47-54, found '3.6z5'"),
            std::string::npos)
      << err;
  run(cli() + " pdb2cml 2>/dev/null", &status);
  EXPECT_EQ(status, 2);
  run(cli() + " info --model x '" + bad + "' 2>/dev/null", &status);
  EXPECT_EQ(status, 2);
}

TEST(Cli, InfoSelectCountsAndListsTheSelection) {
  std::string path = data_dir("pdb") + "/4HHB.pdb";
  Molecule mol = load_file(path);
  std::vector<uint32_t> expected = select_atoms(mol, "within 5 of resname HEM and not water");
  int status = -1;
  std::string json =
      run(cli() + " info --json --select 'within 5 of resname HEM and not water' '" + path + "'",
          &status);
  ASSERT_EQ(status, 0) << json;
  EXPECT_EQ(json_number(json, "count"), expected.size());
  std::string list;
  for (size_t i = 0; i < expected.size(); ++i)
    list += (i ? ", " : "") + std::to_string(expected[i]);
  EXPECT_NE(json.find("\"atoms\": [" + list + "]"), std::string::npos);
  // The file's HELIX records: 4HHB's globins are all helix.
  size_t helix = 0;
  for (Secondary x : secondary_from_records(mol)) helix += is_helix(x);
  EXPECT_NE(json.find("\"secondary\": {\"source\": \"records\", \"helix_residues\": " +
                      std::to_string(helix) + ", \"strand_residues\": 0}"),
            std::string::npos)
      << json;
  std::string text = run(cli() + " info --select 'element FE' '" + path + "'", &status);
  EXPECT_NE(text.find("selected    4 atoms\n"), std::string::npos) << text;
  // A query that does not parse: bad usage (2), with its column, before the file is read.
  std::string bad = run(cli() + " info --select 'chain A and' /nonexistent.pdb 2>&1", &status);
  EXPECT_EQ(status, 2);
  EXPECT_NE(bad.find("--select: column 12: expected a selection"), std::string::npos) << bad;
}

}  // namespace
}  // namespace sx3d::chem::test

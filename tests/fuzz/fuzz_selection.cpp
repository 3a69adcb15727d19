// libFuzzer target: the selection language (chem/selection.h) on arbitrary queries, evaluated
// on a small molecule with protein, water, a ligand, an insertion code and two models.
// SelectionError is the expected answer to a bad query; anything else is a bug. Every
// selected index must be an atom of the molecule.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "chem/molecule.h"
#include "chem/selection.h"

namespace {

const char* kPdb =
    "MODEL        1\n"
    "ATOM      1  N   GLY A   1      -0.966   3.396   2.822  1.00 10.00           N\n"
    "ATOM      2  CA  GLY A   1       0.157   2.608   2.332  1.00 10.00           C\n"
    "ATOM      3  C   GLY A   1       1.487   3.179   2.819  1.00 10.00           C\n"
    "ATOM      4  O   GLY A   1       1.580   4.315   3.290  1.00 10.00           O\n"
    "ATOM      5  N   ALA A   2A      2.522   2.377   2.681  1.00 10.00           N\n"
    "ATOM      6  CA  ALA A   2A      3.847   2.785   3.118  1.00 10.00           C\n"
    "ATOM      7  CB  ALA A   2A      4.900   1.800   2.600  1.00 10.00           C\n"
    "HETATM    8 FE   HEM B   1       6.000   0.000   0.000  1.00 10.00          FE\n"
    "HETATM    9  O   HOH W   1       8.000   1.000   1.000  1.00 10.00           O\n"
    "ENDMDL\n"
    "MODEL        2\n"
    "ATOM      1  N   GLY A   1      -0.900   3.300   2.800  1.00 10.00           N\n"
    "ENDMDL\n";

const sx3d::chem::Molecule& molecule() {
  static const sx3d::chem::Molecule mol = [] {
    sx3d::chem::ReadOptions o;
    o.model = sx3d::chem::kAllModels;
    return sx3d::chem::load_molecule(kPdb, "fuzz.pdb", o);
  }();
  return mol;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view query(reinterpret_cast<const char*>(data), size);
  const sx3d::chem::Molecule& mol = molecule();
  try {
    for (uint32_t i : sx3d::chem::select_atoms(mol, query))
      if (i >= mol.atoms.size()) std::abort();
  } catch (const sx3d::chem::SelectionError&) {
  }
  return 0;
}

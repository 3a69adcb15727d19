// libFuzzer target: the PDB save round trip on arbitrary bytes. For any input read_pdb
// accepts with keep_source, write_pdb gives back the input byte for byte; so it does after
// edits chosen by the input's bytes (a move, a deletion, a fragment) are undone; the edited
// molecule's mmCIF and SDF read back (with the same model, every altloc) with as many
// atoms, its PDB reads back or is refused with a ParseError. ParseError and Error are the
// expected answers to bad input; a difference traps.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "base/error.h"
#include "chem/edit_history.h"
#include "chem/fragments.h"
#include "chem/molecule.h"
#include "chem/write.h"

namespace {

void check(bool ok) {
  if (!ok) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sx3d::chem;
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  Molecule mol;
  ReadOptions options;
  options.keep_source = true;
  options.all_altlocs = size % 2 == 1;
  options.model = size % 3 == 0 ? kAllModels : kFirstModel;
  try {
    mol = read_pdb(bytes, "fuzz.pdb", options);
    perceive_bonds(mol);
  } catch (const sx3d::ParseError&) {
    return 0;
  } catch (const sx3d::Error&) {
    return 0;
  }
  check(write_pdb(mol) == bytes);
  if (mol.atoms.empty()) return 0;
  // Edits picked by the bytes: atom indices from the first bytes, a fragment by the size.
  const uint32_t n = uint32_t(mol.atoms.size());
  const uint32_t a = data[0] % n, b = (size > 1 ? data[1] : 0) % n;
  const std::vector<std::string_view> names = fragment_names();
  EditHistory history;
  try {
    apply(mol, history, move_edit({a}, {{1.5f, -2.25f, 3.125f}}));
    apply(mol, history, fragment_edit(std::string(names[size % names.size()]), b));
    apply(mol, history, delete_edit({a}));
  } catch (const sx3d::Error&) {
  }
  const size_t atoms = mol.atoms.size();
  // Read back keeping every altloc: mmCIF has no segID, so two residues that differed only
  // in it become one, and the one-atom-per-name altloc rule would then drop atoms.
  ReadOptions back_options = options;
  back_options.all_altlocs = true;
  for (Format f : {Format::Pdb, Format::Mmcif, Format::Sdf}) {
    std::string text;
    try {
      text = write_molecule(mol, f);
    } catch (const sx3d::Error&) {
      continue;  // what the format cannot hold (a coordinate past PDB's columns)
    }
    try {
      Molecule back = read_molecule(text,
                                    f == Format::Pdb     ? "back.pdb"
                                    : f == Format::Mmcif ? "back.cif"
                                                         : "back.sdf",
                                    back_options);
      check(f == Format::Pdb || back.atoms.size() == atoms);
    } catch (const sx3d::ParseError&) {
      check(f == Format::Pdb);  // a PDB input may hold records that fail once atoms go
    } catch (const sx3d::Error&) {
      check(f == Format::Pdb);
    }
  }
  while (undo(mol, history)) {
  }
  check(write_pdb(mol) == bytes);
  return 0;
}

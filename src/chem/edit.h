// The edits a person makes on the page, and MUSE replays in every member's page: move an
// atom, add one bonded to another. Free functions on the Molecule that keep its invariants
// (contiguous index ranges, bonds sorted by (a, b)), so the writers and the renderer need
// nothing special for an edited molecule. Each throws sx3d::Error on an atom index or element
// that does not exist, and changes nothing then.
#pragma once

#include <cstdint>
#include <optional>

#include "chem/molecule.h"

namespace sx3d::chem {

struct Position {
  float x = 0, y = 0, z = 0;
};

void move_atom(Molecule& mol, uint32_t atom, Position to);

// Appends an atom of `element` at `at`, bonded (single, source File: the person stated it) to
// `bond_to` when given. Added atoms are HETATM records of one residue UNL ("unknown ligand"
// in the wwPDB's Chemical Component Dictionary) at the end of the last chain, named by
// element and count ("C1", "O2"), with serials after the largest in the molecule. An empty
// molecule gets model 1, chain A. Returns the new atom's index.
uint32_t add_atom(Molecule& mol, ElementId element, Position at,
                  std::optional<uint32_t> bond_to = std::nullopt);

// Where a new atom of `element` bonded to `anchor` goes: the sum of the two covalent radii
// away, opposite the mean direction of the anchor's other bonds (along +x when it has none).
Position place_bonded_atom(const Molecule& mol, uint32_t anchor, ElementId element);

}  // namespace sx3d::chem

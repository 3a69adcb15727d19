// Fragments a person adds to a picked atom: methyl, hydroxyl, phenyl, water and the 20
// amino acids. One table (fragments.cpp) holds each fragment as internal coordinates (a
// Z-matrix: every atom placed from three placed before it by a bond, an angle and a
// dihedral), so that its geometry follows the picked atom wherever it is:
//   - bond lengths from the covalent radii (Cordero) by Pauling's bond order-length
//     relation, with order 1.5 for aromatic and conjugated bonds (amides, carboxylates,
//     guanidinium): C-C 1.52, C-H 1.07, C:C 1.395, C=O 1.206, amide C-N 1.345 A;
//   - tetrahedral (109.5) angles at sp3 atoms, trigonal (120) at sp2 atoms, the regular
//     pentagon's 108 in five-membered aromatic rings, a residue's own angle where it differs
//     by more than 5 degrees (LEU CA-CB-CG 116.3, MET CG-SD-CE 100.2, HIS CB-CG-CD2 131);
//   - the fragment's first atom bonded to the picked atom along place_bonded_atom's
//     direction (edit.h: tetrahedral or trigonal to the picked atom's neighbours, away from
//     them), its first dihedral anti to one of those neighbours.
// Bonds: the small groups list theirs in the table; the amino acids take theirs from the
// residue templates (templates.h), so a residue's topology is written once. Amino acids are
// heavy atoms only (as crystal structures are) without OXT: the residue joins a chain, its
// N bonded to the picked atom (a carbonyl C makes a peptide bond).
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "chem/molecule.h"

namespace sx3d::chem {

// "methyl", "hydroxyl", "phenyl", "water", then the amino acids by residue name ("ALA",
// ..., "VAL"), in the table's order.
std::vector<std::string_view> fragment_names();

// Adds fragment `name` (one of fragment_names(), case-insensitive) bonded to atom `anchor`
// and returns the index of its first atom; its atoms follow it, as many as the fragment has.
// methyl, hydroxyl and phenyl join the residue UNL that add_atom (edit.h) uses, at the end,
// named by element and count; water is a residue HOH at the end of the last chain whose O
// sits at hydrogen-bond distance (2.8 A) from the anchor, not bonded; an amino acid is a new
// residue of its name in the anchor's chain right after the anchor's residue (ATOM records,
// its CCD atom names, numbered one past the anchor's residue, or with the next insertion
// code when the next residue has that number): every later atom index moves up. The bonds
// made have source File (stated by the person) and the table's orders; the amino acids'
// own bonds source Template. Throws sx3d::Error for an unknown name (listing the known
// ones), an anchor that does not exist or, for the groups and water, is not in the last
// model (where they go), changing nothing.
uint32_t add_fragment(Molecule& mol, std::string_view name, uint32_t anchor);

// The table, for the tests: the fragment's atom names in placement order and its bonds as
// pairs of those names with their orders.
struct FragmentBond {
  std::string_view a, b;
  BondOrder order;
};
struct FragmentTopology {
  std::vector<std::string_view> atoms;
  std::vector<FragmentBond> bonds;
  std::string_view attach;  // the atom bonded to the anchor ("" for water: not bonded)
};
FragmentTopology fragment_topology(std::string_view name);

}  // namespace sx3d::chem

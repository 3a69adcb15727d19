// Residue templates: the heavy-atom bonds of the standard residues with their orders, as the
// wwPDB Chemical Component Dictionary defines them (written here by hand from the CCD
// definitions; aromatic rings are marked Aromatic, carboxylates and amides have one C=O).
// Hydrogens are not listed: perceive_bonds bonds each hydrogen to its nearest heavy atom,
// which works with every naming convention (PDB v3, v2 "1HB", Amber, CHARMM).
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "chem/molecule.h"

namespace sx3d::chem {

// Names packed into 8 bytes so that matching is one integer compare.
using PackedName = uint64_t;
PackedName pack_name(std::string_view name);

struct TemplateBond {
  uint8_t a, b;  // indices into ResidueTemplate::atoms
  BondOrder order;
};

struct ResidueTemplate {
  std::string_view name;  // the main residue name ("HIS"; variants map to it)
  ResidueKind kind;
  std::vector<PackedName> atoms;  // heavy atoms the template knows
  std::vector<TemplateBond> bonds;
  // Index of the atoms that take part in inter-residue links, or -1.
  int8_t link_n = -1, link_c = -1, link_p = -1, link_o3 = -1, link_sg = -1;

  int find(PackedName name) const {
    for (size_t i = 0; i < atoms.size(); ++i)
      if (atoms[i] == name) return static_cast<int>(i);
    return -1;
  }
};

// nullptr when the residue name has no template. Aliased atom names of older files (O1P,
// C5M, OT1, "C1*") are normalised by normalize_atom_name before find().
const ResidueTemplate* find_template(std::string_view residue_name);
PackedName normalize_atom_name(const ResidueTemplate& t, std::string_view atom_name);

}  // namespace sx3d::chem

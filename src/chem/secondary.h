// Secondary structure per residue: from the file's HELIX and SHEET records when it has them,
// or computed from the backbone with DSSP (Kabsch and Sander, Biopolymers 22:2577, 1983),
// written from the paper: hydrogen bonds by the electrostatic energy of C=O and N-H, n-turns,
// minimal helices from two consecutive turns, bridges, ladders and bulges for strands.
#pragma once

#include <cstdint>
#include <vector>

#include "chem/molecule.h"

namespace sx3d::chem {

// DSSP's classes (H E B G I T, and coil); for drawing, helix means H G I and strand E B.
enum class Secondary : uint8_t { Coil, Helix, Strand, Turn, Helix310, HelixPi, Bridge };

inline bool is_helix(Secondary s) {
  return s == Secondary::Helix || s == Secondary::Helix310 || s == Secondary::HelixPi;
}
inline bool is_strand(Secondary s) {
  return s == Secondary::Strand || s == Secondary::Bridge;
}

// DSSP on the amino acids of every chain and model (a residue needs N, CA, C and O; a gap in
// the chain, C(i-1)-N(i) farther than 2.5 Angstrom, starts a new segment). One entry per
// residue of mol; residues that are not amino acids are Coil. Linear in the residues (a hashed
// grid for the hydrogen-bond search).
std::vector<Secondary> compute_dssp(const Molecule& mol);

// The PDB file's HELIX (Helix, or Helix310 / HelixPi for classes 5 and 3) and SHEET (Strand)
// records, kept verbatim by the reader, per residue; empty when the file has none of them.
std::vector<Secondary> secondary_from_records(const Molecule& mol);

// The records when there are any, otherwise DSSP: what a cartoon draws.
std::vector<Secondary> secondary_structure(const Molecule& mol);

}  // namespace sx3d::chem

// Secondary structure per residue: from the helices and strands the file states (PDB HELIX and
// SHEET records, mmCIF _struct_conf and _struct_sheet_range, our CML's list) when it has them,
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
// grid for the hydrogen-bond search): 1,000,790 atoms (1AON x 17) in 107 ms on one core
// (bench_chem ours_dssp).
std::vector<Secondary> compute_dssp(const Molecule& mol);

// The helices and strands the file states: Molecule::secondary_ranges when the reader filled
// them (mmCIF, CML), else the PDB HELIX and SHEET records among the kept records (a PDB file,
// or a CML file that carries them as sx:records). In the file's order.
std::vector<SecondaryRange> stated_secondary(const Molecule& mol);

// The stated ranges per residue of the first model: helices (Helix, or Helix310 / HelixPi for
// classes 5 and 3), then strands (Strand), so that a residue in both is a strand. Empty when
// the file states none (or none names residues it has).
std::vector<Secondary> secondary_from_records(const Molecule& mol);

// The records when there are any, otherwise DSSP: what a cartoon draws.
std::vector<Secondary> secondary_structure(const Molecule& mol);

}  // namespace sx3d::chem

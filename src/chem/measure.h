// Measurements between atoms: distance, angle and dihedral of atom indices, as the page
// draws them between picked atoms and `shaderx3d measure` prints them. Computed in double
// from the float coordinates. Each throws sx3d::Error on an index that does not exist or
// on atoms that coincide (no angle is defined there).
#pragma once

#include <cstdint>

#include "chem/molecule.h"

namespace sx3d::chem {

// Angstrom.
double distance(const Molecule& mol, uint32_t a, uint32_t b);
// The angle a-b-c at b, degrees in [0, 180].
double angle(const Molecule& mol, uint32_t a, uint32_t b, uint32_t c);
// The dihedral (torsion) a-b-c-d, degrees in (-180, 180], IUPAC sign: positive when, seen
// along b->c, a turns clockwise onto d. Throws when a-b-c or b-c-d is a straight line.
double dihedral(const Molecule& mol, uint32_t a, uint32_t b, uint32_t c, uint32_t d);

}  // namespace sx3d::chem

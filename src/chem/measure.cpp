#include "chem/measure.h"

#include <cmath>
#include <string>

#include "base/error.h"

namespace sx3d::chem {
namespace {

struct V {
  double x, y, z;
};
V operator-(V a, V b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
double dot(V a, V b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
V cross(V a, V b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double norm(V a) {
  return std::sqrt(dot(a, a));
}

constexpr double kDegrees = 180.0 / 3.14159265358979323846;
// Below this (Angstrom, or Angstrom^2 for a cross product) the direction is not defined.
constexpr double kTiny = 1e-6;

V at(const Molecule& mol, uint32_t i, const char* what) {
  if (i >= mol.atoms.size())
    throw Error(std::string(what) + ": atom " + std::to_string(i) + " does not exist (the " +
                "molecule has " + std::to_string(mol.atoms.size()) + " atoms)");
  const Atom& a = mol.atoms[i];
  return {a.x, a.y, a.z};
}

}  // namespace

double distance(const Molecule& mol, uint32_t a, uint32_t b) {
  return norm(at(mol, a, "distance") - at(mol, b, "distance"));
}

double angle(const Molecule& mol, uint32_t a, uint32_t b, uint32_t c) {
  V u = at(mol, a, "angle") - at(mol, b, "angle");
  V v = at(mol, c, "angle") - at(mol, b, "angle");
  if (norm(u) < kTiny || norm(v) < kTiny)
    throw Error("angle: atom " + std::to_string(b) + " is where atom " +
                std::to_string(norm(u) < kTiny ? a : c) + " is; no angle is defined");
  // atan2 of |u x v| and u.v: accurate near 0 and 180 degrees, where acos is not.
  return std::atan2(norm(cross(u, v)), dot(u, v)) * kDegrees;
}

double dihedral(const Molecule& mol, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  V p0 = at(mol, a, "dihedral"), p1 = at(mol, b, "dihedral");
  V p2 = at(mol, c, "dihedral"), p3 = at(mol, d, "dihedral");
  V b0 = p1 - p0, b1 = p2 - p1, b2 = p3 - p2;
  V n1 = cross(b0, b1), n2 = cross(b1, b2);
  if (norm(n1) < kTiny || norm(n2) < kTiny)
    throw Error("dihedral: atoms " + std::to_string(norm(n1) < kTiny ? a : b) + ", " +
                std::to_string(norm(n1) < kTiny ? b : c) + ", " +
                std::to_string(norm(n1) < kTiny ? c : d) +
                " lie on one line; no dihedral is defined");
  // IUPAC: the angle from the plane (a, b, c) to (b, c, d), seen along b->c.
  double y = dot(cross(n1, n2), b1) / norm(b1);
  double x = dot(n1, n2);
  double deg = std::atan2(y, x) * kDegrees;
  return deg <= -180.0 ? 180.0 : deg;
}

}  // namespace sx3d::chem

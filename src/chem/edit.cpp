#include "chem/edit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "base/error.h"

namespace sx3d::chem {
namespace {

constexpr const char* kEditResidue = "UNL";

void check_atom(const Molecule& mol, uint32_t atom, const char* what) {
  if (atom >= mol.atoms.size())
    throw Error(std::string(what) + ": atom " + std::to_string(atom) + " does not exist (the " +
                "molecule has " + std::to_string(mol.atoms.size()) + " atoms)");
}

bool finite(Position p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// The residue added atoms go to: the last residue if it is one made by an earlier edit,
// else a new one at the end of the last chain.
uint32_t edit_residue(Molecule& mol) {
  if (!mol.residues.empty()) {
    const Residue& last = mol.residues.back();
    bool made_by_edit = std::string_view(last.name) == kEditResidue && last.atom_count() > 0 &&
                        mol.atoms[last.atom_begin].is_het() && last.atom_end == mol.atoms.size();
    if (made_by_edit) return uint32_t(mol.residues.size() - 1);
  }
  if (mol.models.empty()) mol.models.push_back(Model{1, 0, 0});
  if (mol.chains.empty() || mol.models.back().chain_end != mol.chains.size()) {
    Chain chain;
    set_name(chain.name, "A");
    chain.model = uint32_t(mol.models.size() - 1);
    chain.residue_begin = chain.residue_end = uint32_t(mol.residues.size());
    mol.chains.push_back(chain);
    mol.models.back().chain_end = uint32_t(mol.chains.size());
  }
  Residue residue;
  set_name(residue.name, kEditResidue);
  residue.seqnum = mol.residues.empty() ? 1 : mol.residues.back().seqnum + 1;
  residue.kind = static_cast<uint8_t>(ResidueKind::Other);
  residue.chain = uint32_t(mol.chains.size() - 1);
  residue.atom_begin = residue.atom_end = uint32_t(mol.atoms.size());
  mol.residues.push_back(residue);
  mol.chains.back().residue_end = uint32_t(mol.residues.size());
  return uint32_t(mol.residues.size() - 1);
}

}  // namespace

void move_atom(Molecule& mol, uint32_t atom, Position to) {
  check_atom(mol, atom, "move");
  if (!finite(to)) throw Error("move: the new position is not a finite number");
  Atom& a = mol.atoms[atom];
  a.x = to.x;
  a.y = to.y;
  a.z = to.z;
}

uint32_t add_atom(Molecule& mol, ElementId element, Position at, std::optional<uint32_t> bond_to) {
  if (element == kUnknownElement || element >= kElementCount) throw Error("add: unknown element");
  if (bond_to) check_atom(mol, *bond_to, "add");
  if (!finite(at)) throw Error("add: the position is not a finite number");
  uint32_t residue = edit_residue(mol);
  Atom atom;
  atom.x = at.x;
  atom.y = at.y;
  atom.z = at.z;
  atom.element = element;
  atom.flags = kHetatm;
  atom.residue = residue;
  int32_t serial = 0;
  for (const Atom& a : mol.atoms) serial = std::max(serial, a.serial);
  atom.serial = serial + 1;
  size_t same = 1;
  for (uint32_t i = mol.residues[residue].atom_begin; i < mol.atoms.size(); ++i)
    same += mol.atoms[i].element == element;
  char name[16];
  std::snprintf(name, sizeof name, "%s%zu", element_info(element).symbol, same);
  set_name(atom.name, name);
  uint32_t index = uint32_t(mol.atoms.size());
  mol.atoms.push_back(atom);
  mol.residues[residue].atom_end = index + 1;
  if (bond_to) {
    Bond bond{*bond_to, index, BondOrder::Single, BondSource::File, 0};
    auto before = [](const Bond& x, const Bond& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; };
    mol.bonds.insert(std::upper_bound(mol.bonds.begin(), mol.bonds.end(), bond, before), bond);
  }
  return index;
}

Position place_bonded_atom(const Molecule& mol, uint32_t anchor, ElementId element) {
  check_atom(mol, anchor, "add");
  const Atom& a = mol.atoms[anchor];
  float mx = 0, my = 0, mz = 0;
  for (const Bond& b : mol.bonds) {
    if (b.a != anchor && b.b != anchor) continue;
    const Atom& other = mol.atoms[b.a == anchor ? b.b : b.a];
    float dx = other.x - a.x, dy = other.y - a.y, dz = other.z - a.z;
    float length = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (length > 1e-6f) mx += dx / length, my += dy / length, mz += dz / length;
  }
  float length = std::sqrt(mx * mx + my * my + mz * mz);
  float ux = 1, uy = 0, uz = 0;
  if (length > 1e-3f) ux = -mx / length, uy = -my / length, uz = -mz / length;
  float d = element_info(a.element).covalent_radius + element_info(element).covalent_radius;
  return {a.x + ux * d, a.y + uy * d, a.z + uz * d};
}

}  // namespace sx3d::chem

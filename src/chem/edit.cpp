#include "chem/edit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "base/error.h"
#include "chem/builder.h"
#include "chem/selection.h"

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

int32_t next_serial(const Molecule& mol) {
  int32_t serial = 0;
  for (const Atom& a : mol.atoms) serial = std::max(serial, a.serial);
  for (uint32_t at : mol.deleted_lines) {
    int s = 0;
    if (at + 11 <= mol.source.size() &&
        detail::decode_hybrid36(std::string_view(mol.source).substr(at + 6, 5), 5, s))
      serial = std::max(serial, int32_t(s));
  }
  return serial + 1;
}

void move_atom(Molecule& mol, uint32_t atom, Position to) {
  check_atom(mol, atom, "move");
  if (!finite(to)) throw Error("move: the new position is not a finite number");
  Atom& a = mol.atoms[atom];
  a.x = to.x;
  a.y = to.y;
  a.z = to.z;
  a.flags |= kMoved;
}

void check_in_last_model(const Molecule& mol, uint32_t atom, const char* what) {
  const uint32_t model = mol.chains[mol.residues[mol.atoms[atom].residue].chain].model;
  if (model + 1 != mol.models.size())
    throw Error(std::string(what) + ": atom " + std::to_string(atom) + " is in model " +
                std::to_string(mol.models[model].number) +
                ", but added atoms join the last model (" +
                std::to_string(mol.models.back().number) + "): pick an atom of that model");
}

uint32_t add_atom(Molecule& mol, ElementId element, Position at, std::optional<uint32_t> bond_to) {
  if (element == kUnknownElement || element >= kElementCount) throw Error("add: unknown element");
  if (bond_to) check_atom(mol, *bond_to, "add");
  if (bond_to) check_in_last_model(mol, *bond_to, "add");
  if (!finite(at)) throw Error("add: the position is not a finite number");
  uint32_t residue = edit_residue(mol);
  Atom atom;
  atom.x = at.x;
  atom.y = at.y;
  atom.z = at.z;
  atom.element = element;
  atom.flags = kHetatm;
  atom.residue = residue;
  atom.serial = next_serial(mol);
  size_t same = 1;
  for (uint32_t i = mol.residues[residue].atom_begin; i < mol.atoms.size(); ++i)
    same += mol.atoms[i].element == element;
  char name[16];
  std::snprintf(name, sizeof name, "%s%zu", element_info(element).symbol, same);
  set_name(atom.name, name);
  uint32_t index = uint32_t(mol.atoms.size());
  mol.atoms.push_back(atom);
  if (!mol.source.empty()) mol.atom_lines.push_back(kNoLine);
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
  // Unit vectors to the anchor's neighbours, and for the first one a neighbour of its own
  // (for an anti placement).
  struct U {
    double x, y, z;
  };
  auto sub = [](const Atom& p, const Atom& q) { return U{p.x - q.x, p.y - q.y, p.z - q.z}; };
  auto dot = [](U p, U q) { return p.x * q.x + p.y * q.y + p.z * q.z; };
  auto cross = [](U p, U q) {
    return U{p.y * q.z - p.z * q.y, p.z * q.x - p.x * q.z, p.x * q.y - p.y * q.x};
  };
  auto unit = [&](U p) {
    double n = std::sqrt(dot(p, p));
    return n > 1e-9 ? U{p.x / n, p.y / n, p.z / n} : U{0, 0, 0};
  };
  auto axpy = [](U p, double s, U q) { return U{p.x + s * q.x, p.y + s * q.y, p.z + s * q.z}; };
  std::vector<U> u;
  std::vector<uint32_t> neighbour;
  for (const Bond& b : mol.bonds) {
    if (b.a != anchor && b.b != anchor) continue;
    uint32_t o = b.a == anchor ? b.b : b.a;
    U v = unit(sub(mol.atoms[o], a));
    if (dot(v, v) == 0) continue;
    u.push_back(v);
    neighbour.push_back(o);
  }
  auto perpendicular = [&](U v) {
    U t = std::fabs(v.x) < 0.9 ? U{1, 0, 0} : U{0, 1, 0};
    return unit(cross(v, t));
  };
  // cos and sin of the tetrahedral angle, and of half of it.
  const double kTetrahedral = std::acos(-1.0 / 3.0);
  U d{1, 0, 0};
  if (u.size() == 1) {
    // Tetrahedral to the one neighbour, anti to a neighbour of that neighbour.
    U p{0, 0, 0};
    for (const Bond& b : mol.bonds) {
      if ((b.a != neighbour[0] && b.b != neighbour[0]) || b.a == anchor || b.b == anchor) continue;
      U w = sub(mol.atoms[b.a == neighbour[0] ? b.b : b.a], mol.atoms[neighbour[0]]);
      p = unit(axpy(w, -dot(w, u[0]), u[0]));
      if (dot(p, p) > 0) {
        p = U{-p.x, -p.y, -p.z};
        break;
      }
    }
    if (dot(p, p) == 0) p = perpendicular(u[0]);
    d = axpy(U{u[0].x * std::cos(kTetrahedral), u[0].y * std::cos(kTetrahedral),
               u[0].z * std::cos(kTetrahedral)},
             std::sin(kTetrahedral), p);
  } else if (u.size() == 2) {
    U m = unit(axpy(u[0], 1, u[1]));
    U n = unit(cross(u[0], u[1]));
    if (dot(m, m) == 0) {
      d = perpendicular(u[0]);  // opposite neighbours: any side
    } else if (dot(u[0], u[1]) < std::cos(115 * 3.14159265358979323846 / 180) || dot(n, n) == 0) {
      d = U{-m.x, -m.y, -m.z};  // trigonal (an angle near 120): in the plane, 120 to both
    } else {
      // Tetrahedral: one of the two free corners, out of the neighbours' plane.
      double h = kTetrahedral / 2;
      d = axpy(U{-m.x * std::cos(h), -m.y * std::cos(h), -m.z * std::cos(h)}, std::sin(h), n);
    }
  } else if (u.size() >= 3) {
    U m{0, 0, 0};
    for (U v : u) m = axpy(m, 1, v);
    if (std::sqrt(dot(m, m)) < 0.5) {
      // Nearly planar (a trigonal atom with three neighbours): along the plane's normal.
      U n = unit(cross(axpy(u[1], -1, u[0]), axpy(u[2], -1, u[0])));
      if (dot(n, m) > 0) n = U{-n.x, -n.y, -n.z};
      d = dot(n, n) > 0 ? n : perpendicular(u[0]);
    } else {
      d = unit(U{-m.x, -m.y, -m.z});
    }
  }
  d = unit(d);
  double r = element_info(a.element).covalent_radius + element_info(element).covalent_radius;
  return {float(a.x + d.x * r), float(a.y + d.y * r), float(a.z + d.z * r)};
}

Deletion delete_atoms(Molecule& mol, std::vector<uint32_t> atoms) {
  for (uint32_t a : atoms) check_atom(mol, a, "delete");
  std::sort(atoms.begin(), atoms.end());
  atoms.erase(std::unique(atoms.begin(), atoms.end()), atoms.end());
  Deletion d;
  d.models = mol.models;
  d.chains = mol.chains;
  d.residues = mol.residues;
  for (const KeptRecord& k : mol.kept) d.kept_atoms_before.push_back(k.atoms_before);
  d.deleted_lines = mol.deleted_lines;
  const bool lines = !mol.atom_lines.empty();

  // Atoms: new index of each old one (UINT32_MAX: deleted); survivors keep their order.
  const size_t n = mol.atoms.size();
  std::vector<uint32_t> new_index(n, UINT32_MAX);
  std::vector<uint32_t> survivors_before(n + 1, 0);  // survivors with a smaller index
  size_t w = 0, next = 0;
  for (size_t i = 0; i < n; ++i) {
    survivors_before[i] = uint32_t(w);
    if (next < atoms.size() && atoms[next] == i) {
      ++next;
      d.atom_data.push_back(mol.atoms[i]);
      if (lines) {
        d.atom_lines.push_back(mol.atom_lines[i]);
        if (mol.atom_lines[i] != kNoLine) mol.deleted_lines.push_back(mol.atom_lines[i]);
      }
      continue;
    }
    new_index[i] = uint32_t(w);
    mol.atoms[w] = mol.atoms[i];
    if (lines) mol.atom_lines[w] = mol.atom_lines[i];
    ++w;
  }
  survivors_before[n] = uint32_t(w);
  d.atoms = std::move(atoms);
  mol.atoms.resize(w);
  if (lines) mol.atom_lines.resize(w);
  std::sort(mol.deleted_lines.begin(), mol.deleted_lines.end());

  // Bonds: a monotonic renumbering keeps them sorted.
  size_t b = 0;
  for (size_t i = 0; i < mol.bonds.size(); ++i) {
    Bond bond = mol.bonds[i];
    if (new_index[bond.a] == UINT32_MAX || new_index[bond.b] == UINT32_MAX) {
      d.bond_positions.push_back(uint32_t(i));
      d.bond_data.push_back(bond);
      continue;
    }
    bond.a = new_index[bond.a];
    bond.b = new_index[bond.b];
    mol.bonds[b++] = bond;
  }
  mol.bonds.resize(b);

  for (KeptRecord& k : mol.kept)
    k.atoms_before = survivors_before[std::min<size_t>(k.atoms_before, n)];

  // Residues, chains, models: ranges from the survivors, empty ones dropped.
  std::vector<uint32_t> residue_map(mol.residues.size(), UINT32_MAX);
  size_t r = 0;
  for (size_t i = 0; i < mol.residues.size(); ++i) {
    Residue res = mol.residues[i];
    res.atom_begin = survivors_before[res.atom_begin];
    res.atom_end = survivors_before[res.atom_end];
    if (res.atom_begin == res.atom_end) continue;
    residue_map[i] = uint32_t(r);
    mol.residues[r++] = res;
  }
  mol.residues.resize(r);
  for (Atom& a : mol.atoms) a.residue = residue_map[a.residue];
  std::vector<uint32_t> chain_map(mol.chains.size(), UINT32_MAX);
  size_t c = 0;
  for (size_t i = 0; i < mol.chains.size(); ++i) {
    Chain ch = mol.chains[i];
    uint32_t begin = UINT32_MAX, end = 0;
    for (uint32_t k = ch.residue_begin; k < ch.residue_end; ++k)
      if (residue_map[k] != UINT32_MAX) {
        begin = std::min(begin, residue_map[k]);
        end = residue_map[k] + 1;
      }
    if (begin == UINT32_MAX) continue;
    ch.residue_begin = begin;
    ch.residue_end = end;
    chain_map[i] = uint32_t(c);
    mol.chains[c++] = ch;
  }
  mol.chains.resize(c);
  for (Residue& res : mol.residues) res.chain = chain_map[res.chain];
  size_t m = 0;
  for (size_t i = 0; i < mol.models.size(); ++i) {
    Model model = mol.models[i];
    uint32_t begin = UINT32_MAX, end = 0;
    for (uint32_t k = model.chain_begin; k < model.chain_end; ++k)
      if (chain_map[k] != UINT32_MAX) {
        begin = std::min(begin, chain_map[k]);
        end = chain_map[k] + 1;
      }
    if (begin == UINT32_MAX) continue;
    model.chain_begin = begin;
    model.chain_end = end;
    for (uint32_t k = begin; k < end; ++k) mol.chains[k].model = uint32_t(m);
    mol.models[m++] = model;
  }
  mol.models.resize(m);
  return d;
}

Deletion delete_selected(Molecule& mol, std::string_view query) {
  return delete_atoms(mol, select_atoms(mol, query));
}

void undelete(Molecule& mol, const Deletion& d) {
  const size_t n = mol.atoms.size() + d.atoms.size();
  const bool lines = !mol.atom_lines.empty() || !d.atom_lines.empty();
  std::vector<Atom> atoms(n);
  std::vector<uint32_t> atom_lines(lines ? n : 0);
  std::vector<uint32_t> old_index(mol.atoms.size());  // survivor -> index before
  size_t from = 0, k = 0;
  for (size_t i = 0; i < n; ++i) {
    if (k < d.atoms.size() && d.atoms[k] == i) {
      atoms[i] = d.atom_data[k];
      if (lines) atom_lines[i] = d.atom_lines[k];
      ++k;
      continue;
    }
    old_index[from] = uint32_t(i);
    atoms[i] = mol.atoms[from];
    if (lines) atom_lines[i] = mol.atom_lines[from];
    ++from;
  }
  std::vector<Bond> bonds(mol.bonds.size() + d.bond_data.size());
  from = k = 0;
  for (size_t i = 0; i < bonds.size(); ++i) {
    if (k < d.bond_positions.size() && d.bond_positions[k] == i) {
      bonds[i] = d.bond_data[k++];
      continue;
    }
    Bond b = mol.bonds[from++];
    b.a = old_index[b.a];
    b.b = old_index[b.b];
    bonds[i] = b;
  }
  mol.atoms = std::move(atoms);
  mol.atom_lines = std::move(atom_lines);
  mol.bonds = std::move(bonds);
  mol.models = d.models;
  mol.chains = d.chains;
  mol.residues = d.residues;
  for (uint32_t r = 0; r < mol.residues.size(); ++r)
    for (uint32_t i = mol.residues[r].atom_begin; i < mol.residues[r].atom_end; ++i)
      mol.atoms[i].residue = r;
  for (size_t i = 0; i < mol.kept.size() && i < d.kept_atoms_before.size(); ++i)
    mol.kept[i].atoms_before = d.kept_atoms_before[i];
  mol.deleted_lines = d.deleted_lines;
}

AppendMark append_mark(const Molecule& mol) {
  AppendMark m;
  m.models = mol.models.size();
  m.chains = mol.chains.size();
  m.residues = mol.residues.size();
  m.atoms = mol.atoms.size();
  m.bonds = mol.bonds.size();
  if (!mol.models.empty()) m.last_model = mol.models.back();
  if (!mol.chains.empty()) m.last_chain = mol.chains.back();
  if (!mol.residues.empty()) m.last_residue = mol.residues.back();
  return m;
}

void truncate_to(Molecule& mol, const AppendMark& m) {
  // Appended bonds are the ones with an appended atom (b is the larger index).
  mol.bonds.erase(std::remove_if(mol.bonds.begin(), mol.bonds.end(),
                                 [&](const Bond& b) { return b.b >= m.atoms; }),
                  mol.bonds.end());
  mol.atoms.resize(m.atoms);
  if (mol.atom_lines.size() > m.atoms) mol.atom_lines.resize(m.atoms);
  mol.residues.resize(m.residues);
  mol.chains.resize(m.chains);
  mol.models.resize(m.models);
  if (m.residues) mol.residues.back() = m.last_residue;
  if (m.chains) mol.chains.back() = m.last_chain;
  if (m.models) mol.models.back() = m.last_model;
}

}  // namespace sx3d::chem

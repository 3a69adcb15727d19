// Bond perception: templates, links, the distance criterion on a hashed uniform grid,
// hydrogens to their nearest heavy atom, and the ligand bond-order heuristic.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "base/in_ranges.h"
#include "chem/molecule.h"
#include "chem/templates.h"

namespace sx3d::chem {
namespace {

// What the distance pass may do with an atom.
enum AtomRole : uint8_t {
  kFree = 0,     // ligand, unknown residue, or atom a template does not know: distance
  kCovered = 1,  // a template placed its bonds; other atoms may still bond to it
  kCysSG = 2,    // CYS SG: covered, and may form a disulfide with another SG
  kWaterO = 3,   // takes hydrogens only
  kIon = 4,      // never bonded by perception
  kHydrogenAtom = 5,
};

bool compatible(const Atom& a, const Atom& b) {
  return a.altloc == '\0' || b.altloc == '\0' || a.altloc == b.altloc;
}

float dist2(const Atom& a, const Atom& b) {
  float dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return dx * dx + dy * dy + dz * dz;
}

// The dissertation's D(A-B) = rA + rB - 0.08 |xA - xB| (x: Pauling electronegativity).
float ideal_length(ElementId a, ElementId b) {
  const ElementInfo& ea = element_info(a);
  const ElementInfo& eb = element_info(b);
  float d = ea.covalent_radius + eb.covalent_radius;
  if (ea.electronegativity > 0 && eb.electronegativity > 0)
    d -= 0.08f * std::fabs(ea.electronegativity - eb.electronegativity);
  return d;
}

void add(std::vector<Bond>& bonds, uint32_t a, uint32_t b, BondOrder order, BondSource source) {
  Bond bond;
  bond.a = a < b ? a : b;
  bond.b = a < b ? b : a;
  bond.order = order;
  bond.source = source;
  bonds.push_back(bond);
}

// A spatial hash of a uniform grid: cells of `cell` Angstrom hashed into a table of about
// two slots per atom, so memory is linear in atoms whatever the extent.
class Grid {
 public:
  Grid(const std::vector<Atom>& atoms, const std::vector<uint32_t>& members, float cell)
      : inv_(1.0f / cell) {
    size_t size = 1;
    while (size < members.size() * 2) size <<= 1;
    mask_ = size - 1;
    start_.assign(size + 1, 0);
    for (uint32_t i : members) ++start_[slot(atoms[i]) + 1];
    for (size_t s = 0; s < size; ++s) start_[s + 1] += start_[s];
    items_.resize(members.size());
    std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
    for (uint32_t i : members) items_[fill[slot(atoms[i])]++] = i;
  }

  // Calls f(j) for every member within `reach` cells of p (hash collisions give extra
  // candidates; callers check the distance).
  template <typename F>
  void near(const Atom& p, int reach, F&& f) const {
    int cx = coord(p.x), cy = coord(p.y), cz = coord(p.z);
    for (int dx = -reach; dx <= reach; ++dx)
      for (int dy = -reach; dy <= reach; ++dy)
        for (int dz = -reach; dz <= reach; ++dz) {
          size_t s = hash(cx + dx, cy + dy, cz + dz);
          for (uint32_t k = start_[s]; k < start_[s + 1]; ++k) f(items_[k]);
        }
  }

 private:
  // Clamped: a far-off atom (a typo, a fuzzed 1e30) lands in an edge cell instead of
  // overflowing the int.
  int coord(float v) const {
    return static_cast<int>(std::clamp(std::floor(v * inv_), -1e9f, 1e9f));
  }
  size_t hash(int x, int y, int z) const {
    uint32_t h = static_cast<uint32_t>(x) * 73856093u ^ static_cast<uint32_t>(y) * 19349663u ^
                 static_cast<uint32_t>(z) * 83492791u;
    return h & mask_;
  }
  size_t slot(const Atom& a) const { return hash(coord(a.x), coord(a.y), coord(a.z)); }

  float inv_;
  size_t mask_ = 0;
  std::vector<uint32_t> start_;
  std::vector<uint32_t> items_;
};

int bond_rank(BondSource s) {
  switch (s) {
    case BondSource::Conect:
    case BondSource::File:
      return 0;
    case BondSource::Template:
      return 1;
    case BondSource::Link:
      return 2;
    default:
      return 3;
  }
}

// Sorts by (a, b), merges duplicates: the most trusted source wins, a template's order
// replaces CONECT's implied single.
void sort_and_merge(std::vector<Bond>& bonds) {
  std::sort(bonds.begin(), bonds.end(), [](const Bond& x, const Bond& y) {
    if (x.a != y.a) return x.a < y.a;
    if (x.b != y.b) return x.b < y.b;
    return bond_rank(x.source) < bond_rank(y.source);
  });
  size_t w = 0;
  for (size_t i = 0; i < bonds.size(); ++i) {
    if (w > 0 && bonds[w - 1].a == bonds[i].a && bonds[w - 1].b == bonds[i].b) {
      if (bonds[i].source == BondSource::Template && bonds[w - 1].source == BondSource::Conect)
        bonds[w - 1].order = bonds[i].order;
      continue;
    }
    bonds[w++] = bonds[i];
  }
  bonds.resize(w);
}

// Templates made from the file's _chem_comp_bond for components without a built-in one.
std::unordered_map<PackedName, ResidueTemplate> file_templates(const Molecule& mol) {
  std::unordered_map<PackedName, ResidueTemplate> out;
  for (const ComponentBond& cb : mol.component_bonds) {
    PackedName key = pack_name(cb.component);
    if (find_template(cb.component)) continue;
    ResidueTemplate& t = out[key];
    t.kind = ResidueKind::Other;
    auto atom = [&](const char* n) {
      PackedName p = pack_name(n);
      int i = t.find(p);
      if (i >= 0) return static_cast<uint8_t>(i);
      t.atoms.push_back(p);
      return static_cast<uint8_t>(t.atoms.size() - 1);
    };
    if (t.atoms.size() >= 250) continue;
    TemplateBond b;
    b.a = atom(cb.atom1);
    b.b = atom(cb.atom2);
    b.order = cb.order;
    t.bonds.push_back(b);
  }
  return out;
}

void guess_ligand_orders(Molecule& mol, size_t first_new) {
  // Heuristic (documented in README): a distance bond between C, N, O, S or P inside one
  // ligand that is shorter than the single-bond length D(A-B) by more than 0.11 A (half the
  // dissertation's 0.21 A double-bond shortening) is double; by more than 0.26 A (C and N
  // only) triple. Shortest first, at most one multiple bond per atom (two for S and P).
  struct Candidate {
    size_t bond;
    float shortening;
  };
  std::vector<Candidate> candidates;
  auto organic = [](ElementId e) {
    return e == kCarbon || e == kNitrogen || e == kOxygen || e == kSulfur || e == kPhosphorus;
  };
  for (size_t i = first_new; i < mol.bonds.size(); ++i) {
    const Bond& b = mol.bonds[i];
    if (b.source != BondSource::Distance) continue;
    const Atom& x = mol.atoms[b.a];
    const Atom& y = mol.atoms[b.b];
    if (x.residue != y.residue || !organic(x.element) || !organic(y.element)) continue;
    if (mol.residues[x.residue].kind != static_cast<uint8_t>(ResidueKind::Other)) continue;
    float s = ideal_length(x.element, y.element) - std::sqrt(dist2(x, y));
    if (s > 0.11f) candidates.push_back({i, s});
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& p, const Candidate& q) { return p.shortening > q.shortening; });
  std::unordered_map<uint32_t, int> multiple;
  for (const Candidate& c : candidates) {
    Bond& b = mol.bonds[c.bond];
    auto limit = [&](uint32_t i) {
      ElementId e = mol.atoms[i].element;
      return e == kSulfur || e == kPhosphorus ? 2 : 1;
    };
    if (multiple[b.a] >= limit(b.a) || multiple[b.b] >= limit(b.b)) continue;
    ElementId ea = mol.atoms[b.a].element, eb = mol.atoms[b.b].element;
    bool triple_ok = (ea == kCarbon || ea == kNitrogen) && (eb == kCarbon || eb == kNitrogen);
    b.order = triple_ok && c.shortening > 0.26f ? BondOrder::Triple : BondOrder::Double;
    ++multiple[b.a];
    ++multiple[b.b];
  }
}

}  // namespace

void perceive_bonds(Molecule& mol, const PerceiveOptions& options) {
  std::vector<Atom>& atoms = mol.atoms;
  std::vector<Bond>& bonds = mol.bonds;
  sort_and_merge(bonds);
  for (Residue& r : mol.residues) r.kind = static_cast<uint8_t>(ResidueKind::Other);
  // A CML bondArray or a molfile's bond block is complete: add nothing to it.
  if ((mol.format == Format::Cml || mol.format == Format::Sdf) && !bonds.empty()) return;

  std::vector<uint8_t> has_bond(atoms.size(), 0);
  for (const Bond& b : bonds) has_bond[b.a] = has_bond[b.b] = 1;
  const size_t first_new = bonds.size();
  const float tol = options.tolerance;
  const float min2 = options.min_distance * options.min_distance;

  std::vector<uint8_t> role(atoms.size(), kFree);
  std::vector<int16_t> tidx(atoms.size(), -1);
  std::vector<const ResidueTemplate*> res_template(mol.residues.size(), nullptr);
  auto from_file = file_templates(mol);

  // Each pass runs over ranges of a few thousand residues or atoms (base/in_ranges.h says why).

  // 1. Templates, residue by residue.
  auto templates = [&](size_t r_begin, size_t r_end) __attribute__((noinline)) {
    for (size_t r = r_begin; r < r_end; ++r) {
      Residue& res = mol.residues[r];
      const ResidueTemplate* t = find_template(res.name);
      if (!t && !from_file.empty()) {
        auto it = from_file.find(pack_name(res.name));
        if (it != from_file.end()) t = &it->second;
      }
      size_t heavy = 0;
      for (uint32_t i = res.atom_begin; i < res.atom_end; ++i) {
        if (is_hydrogen(atoms[i].element))
          role[i] = kHydrogenAtom;
        else
          ++heavy;
      }
      if (!t) {
        // A ligand whose every heavy atom has a CONECT or file bond is taken as the file
        // states it (its geometry may be poor: 4HHB's hemes would gain ring-crossing bonds).
        bool stated = heavy > 0;
        for (uint32_t i = res.atom_begin; i < res.atom_end && stated; ++i)
          stated = role[i] == kHydrogenAtom || has_bond[i];
        if (stated)
          for (uint32_t i = res.atom_begin; i < res.atom_end; ++i)
            if (role[i] != kHydrogenAtom) role[i] = kCovered;
        continue;
      }
      ResidueKind kind = t->kind;
      if (kind == ResidueKind::Ion && heavy != 1) continue;  // not a lone ion: distance
      res.kind = static_cast<uint8_t>(kind);
      res_template[r] = t;
      bool duplicates = false;
      int16_t first[256];
      std::fill(first, first + t->atoms.size(), int16_t(-1));
      for (uint32_t i = res.atom_begin; i < res.atom_end; ++i) {
        if (role[i] == kHydrogenAtom) continue;
        int k = t->find(normalize_atom_name(*t, atoms[i].name));
        if (k < 0) continue;  // an atom the template does not know: distance criterion
        tidx[i] = static_cast<int16_t>(k);
        role[i] = kind == ResidueKind::Water ? kWaterO
                  : kind == ResidueKind::Ion ? kIon
                  : k == t->link_sg          ? kCysSG
                                             : kCovered;
        if (first[k] >= 0)
          duplicates = true;
        else
          first[k] = static_cast<int16_t>(i - res.atom_begin);
      }
      for (const TemplateBond& tb : t->bonds) {
        if (!duplicates) {
          if (first[tb.a] >= 0 && first[tb.b] >= 0)
            add(bonds, res.atom_begin + first[tb.a], res.atom_begin + first[tb.b], tb.order,
                BondSource::Template);
          continue;
        }
        // Names given twice: altlocs, or two residues run together (Open Babel writes every
        // resSeq past 9999 as 0): only pairs near enough to be bonded (covalent radii + 1 A,
        // as a CONECT bond may be) are, never one copy's atom to the other's.
        for (uint32_t i = res.atom_begin; i < res.atom_end; ++i) {
          if (tidx[i] != tb.a) continue;
          for (uint32_t j = res.atom_begin; j < res.atom_end; ++j) {
            if (tidx[j] != tb.b || !compatible(atoms[i], atoms[j])) continue;
            float limit = element_info(atoms[i].element).covalent_radius +
                          element_info(atoms[j].element).covalent_radius + 1.0f;
            if (dist2(atoms[i], atoms[j]) <= limit * limit)
              add(bonds, i, j, tb.order, BondSource::Template);
          }
        }
      }
    }
  };
  in_ranges(mol.residues.size(), templates);

  // 2. Peptide C(i)-N(i+1) and phosphodiester O3'(i)-P(i+1) links by distance.
  auto links = [&](size_t c_begin, size_t c_end) __attribute__((noinline)) {
    for (size_t c = c_begin; c < c_end; ++c) {
      const Chain& chain = mol.chains[c];
      for (uint32_t r = chain.residue_begin; r + 1 < chain.residue_end; ++r) {
        const ResidueTemplate* t1 = res_template[r];
        const ResidueTemplate* t2 = res_template[r + 1];
        if (!t1 || !t2) continue;
        int from = -1, to = -1;
        if (t1->link_c >= 0 && t2->link_n >= 0) {
          from = t1->link_c;
          to = t2->link_n;
        } else if (t1->link_o3 >= 0 && t2->link_p >= 0) {
          from = t1->link_o3;
          to = t2->link_p;
        } else {
          continue;
        }
        const Residue& a = mol.residues[r];
        const Residue& b = mol.residues[r + 1];
        for (uint32_t i = a.atom_begin; i < a.atom_end; ++i) {
          if (tidx[i] != from) continue;
          for (uint32_t j = b.atom_begin; j < b.atom_end; ++j) {
            if (tidx[j] != to || !compatible(atoms[i], atoms[j])) continue;
            float limit = ideal_length(atoms[i].element, atoms[j].element) + tol;
            if (dist2(atoms[i], atoms[j]) <= limit * limit)
              add(bonds, i, j, BondOrder::Single, BondSource::Link);
          }
        }
      }
    }
  };
  in_ranges(mol.chains.size(), links);

  // 3. The distance criterion and 4. hydrogens, model by model on a hashed grid.
  std::vector<uint32_t> members, queries, hydrogens;
  for (const Model& model : mol.models) {
    if (model.chain_begin == model.chain_end) continue;
    uint32_t begin = mol.residues[mol.chains[model.chain_begin].residue_begin].atom_begin;
    uint32_t end = mol.residues[mol.chains[model.chain_end - 1].residue_end - 1].atom_end;
    members.clear();
    queries.clear();
    hydrogens.clear();
    float rmax = 0;
    for (uint32_t i = begin; i < end; ++i) {
      switch (role[i]) {
        case kIon:
          break;
        case kHydrogenAtom:
          if (!has_bond[i]) hydrogens.push_back(i);
          break;
        case kFree:
        case kCysSG:
          queries.push_back(i);
          [[fallthrough]];
        default:
          members.push_back(i);
          rmax = std::max(rmax, element_info(atoms[i].element).covalent_radius);
      }
    }
    if (members.empty()) continue;
    const float cell = std::max(0.76f + rmax + tol, 1.5f);
    Grid grid(atoms, members, cell);
    auto distance_bonds = [&](size_t q_begin, size_t q_end) __attribute__((noinline)) {
      for (size_t q = q_begin; q < q_end; ++q) {
        const uint32_t i = queries[q];
        const Atom& ai = atoms[i];
        float ri = element_info(ai.element).covalent_radius;
        int reach = static_cast<int>(std::ceil((ri + rmax + tol) / cell));
        grid.near(ai, reach, [&](uint32_t j) {
          if (j == i) return;
          uint8_t rj = role[j];
          if (rj == kWaterO) return;
          if (role[i] == kCysSG) {
            // Disulfide: SG-SG only from this side; SG-ligand pairs come from the ligand.
            if (rj != kCysSG || j < i) return;
          } else if (rj == kFree && j < i) {
            return;  // the pair is seen from both sides
          }
          const Atom& aj = atoms[j];
          if (!compatible(ai, aj)) return;
          if (ai.residue == aj.residue && tidx[i] >= 0 && tidx[j] >= 0) return;
          float limit = ideal_length(ai.element, aj.element) + tol;
          float d2 = dist2(ai, aj);
          if (d2 > limit * limit || d2 < min2) return;
          add(bonds, i, j, BondOrder::Single,
              role[i] == kCysSG ? BondSource::Link : BondSource::Distance);
        });
      }
    };
    in_ranges(queries.size(), distance_bonds);
    const float rh = element_info(kHydrogen).covalent_radius;
    const int reach_h = static_cast<int>(std::ceil((rh + rmax + tol) / cell));
    auto hydrogen_bonds = [&](size_t h_begin, size_t h_end) __attribute__((noinline)) {
      for (size_t k = h_begin; k < h_end; ++k) {
        const uint32_t i = hydrogens[k];
        const Atom& h = atoms[i];
        int64_t best = -1;
        float best_d2 = 0;
        grid.near(h, reach_h, [&](uint32_t j) {
          const Atom& aj = atoms[j];
          if (!compatible(h, aj)) return;
          float limit = rh + element_info(aj.element).covalent_radius + tol;
          float d2 = dist2(h, aj);
          if (d2 > limit * limit || d2 < min2 * 0.25f) return;
          if (best < 0 || d2 < best_d2 || (d2 == best_d2 && j < best)) {
            best = j;
            best_d2 = d2;
          }
        });
        if (best >= 0)
          add(bonds, i, static_cast<uint32_t>(best), BondOrder::Single, BondSource::Distance);
      }
    };
    in_ranges(hydrogens.size(), hydrogen_bonds);
  }

  if (options.guess_ligand_orders) guess_ligand_orders(mol, first_new);
  sort_and_merge(bonds);
}

}  // namespace sx3d::chem

#include "chem/secondary.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <unordered_map>

namespace sx3d::chem {
namespace {

using Vec = std::array<float, 3>;

Vec sub(const Vec& a, const Vec& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
float dist(const Vec& a, const Vec& b) {
  Vec d = sub(a, b);
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

// A residue with the four backbone atoms, in file order.
struct Backbone {
  uint32_t residue;  // index into Molecule::residues
  uint32_t chain;    // index into Molecule::chains
  Vec n, ca, c, o, h;
  bool has_h = false;
  bool follows = false;  // bonded to the previous entry (same chain, C-N under 2.5 A)
  // The two strongest hydrogen bonds with this residue's N-H as donor: acceptor index
  // (into the backbone list) and energy in kcal/mol.
  int32_t acceptor[2] = {-1, -1};
  float energy[2] = {0, 0};
};

std::vector<Backbone> backbone_of(const Molecule& mol) {
  std::vector<Backbone> out;
  for (uint32_t r = 0; r < mol.residues.size(); ++r) {
    const Residue& res = mol.residues[r];
    if (static_cast<ResidueKind>(res.kind) == ResidueKind::Water) continue;
    const Atom *n = nullptr, *ca = nullptr, *c = nullptr, *o = nullptr;
    for (uint32_t i = res.atom_begin; i < res.atom_end; ++i) {
      const Atom& a = mol.atoms[i];
      if (std::strcmp(a.name, "N") == 0 && !n) n = &a;
      if (std::strcmp(a.name, "CA") == 0 && !ca) ca = &a;
      if (std::strcmp(a.name, "C") == 0 && !c) c = &a;
      if (std::strcmp(a.name, "O") == 0 && !o) o = &a;
    }
    if (!n || !ca || !c || !o) continue;
    Backbone b;
    b.residue = r;
    b.chain = res.chain;
    b.n = {n->x, n->y, n->z};
    b.ca = {ca->x, ca->y, ca->z};
    b.c = {c->x, c->y, c->z};
    b.o = {o->x, o->y, o->z};
    if (!out.empty() && out.back().chain == b.chain && dist(out.back().c, b.n) < 2.5f) {
      b.follows = true;
      // The amide H lies on the N, opposite the previous C=O (the paper's construction);
      // proline has none.
      if (std::strcmp(res.name, "PRO") != 0) {
        Vec co = sub(out.back().c, out.back().o);
        float len = std::sqrt(co[0] * co[0] + co[1] * co[1] + co[2] * co[2]);
        if (len > 0) {
          b.h = {b.n[0] + co[0] / len, b.n[1] + co[1] / len, b.n[2] + co[2] / len};
          b.has_h = true;
        }
      }
    }
    out.push_back(b);
  }
  return out;
}

// E = q1 q2 f (1/rON + 1/rCH - 1/rOH - 1/rCN), q1 = 0.42 e, q2 = 0.20 e, f = 332: kcal/mol.
float hbond_energy(const Backbone& donor, const Backbone& acceptor) {
  constexpr float kQ = 0.42f * 0.20f * 332.0f;
  float on = dist(acceptor.o, donor.n), ch = dist(acceptor.c, donor.h);
  float oh = dist(acceptor.o, donor.h), cn = dist(acceptor.c, donor.n);
  if (on < 0.5f || ch < 0.5f || oh < 0.5f || cn < 0.5f) return -9.9f;  // DSSP's floor
  return std::max(-9.9f, kQ * (1 / on + 1 / ch - 1 / oh - 1 / cn));
}

constexpr float kHBond = -0.5f;  // kcal/mol
constexpr float kMaxCa = 9.0f;   // Angstrom: CA pairs farther apart form no backbone H-bond

// Every donor's two strongest bonds, over CA pairs under kMaxCa (a uniform grid).
void find_hbonds(std::vector<Backbone>& bb, const Molecule& mol) {
  auto cell = [](float v) { return static_cast<int64_t>(std::floor(v / kMaxCa)); };
  auto key = [](int64_t x, int64_t y, int64_t z, uint32_t model) {
    return ((x & 0xFFFFF) << 44) ^ ((y & 0xFFFFF) << 24) ^ ((z & 0xFFFFF) << 4) ^
           (int64_t(model) * 0x9E3779B97F4A7C15LL);
  };
  std::unordered_map<int64_t, std::vector<uint32_t>> grid;
  for (uint32_t i = 0; i < bb.size(); ++i)
    grid[key(cell(bb[i].ca[0]), cell(bb[i].ca[1]), cell(bb[i].ca[2]),
             mol.chains[bb[i].chain].model)]
        .push_back(i);
  for (uint32_t d = 0; d < bb.size(); ++d) {
    Backbone& donor = bb[d];
    if (!donor.has_h) continue;
    uint32_t model = mol.chains[donor.chain].model;
    int64_t cx = cell(donor.ca[0]), cy = cell(donor.ca[1]), cz = cell(donor.ca[2]);
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy)
        for (int64_t dz = -1; dz <= 1; ++dz) {
          auto it = grid.find(key(cx + dx, cy + dy, cz + dz, model));
          if (it == grid.end()) continue;
          for (uint32_t a : it->second) {
            if (a == d || (a + 1 == d && donor.follows)) continue;
            if (dist(bb[a].ca, donor.ca) >= kMaxCa) continue;
            float e = hbond_energy(donor, bb[a]);
            if (e < donor.energy[0]) {
              donor.energy[1] = donor.energy[0];
              donor.acceptor[1] = donor.acceptor[0];
              donor.energy[0] = e;
              donor.acceptor[0] = static_cast<int32_t>(a);
            } else if (e < donor.energy[1]) {
              donor.energy[1] = e;
              donor.acceptor[1] = static_cast<int32_t>(a);
            }
          }
        }
  }
}

}  // namespace

std::vector<Secondary> compute_dssp(const Molecule& mol) {
  std::vector<Secondary> out(mol.residues.size(), Secondary::Coil);
  std::vector<Backbone> bb = backbone_of(mol);
  size_t n = bb.size();
  if (n == 0) return out;
  find_hbonds(bb, mol);
  // hb(a, d): the C=O of a bonds the N-H of d.
  auto hb = [&](int64_t a, int64_t d) {
    if (a < 0 || d < 0 || a >= int64_t(n) || d >= int64_t(n)) return false;
    const Backbone& donor = bb[size_t(d)];
    for (int k = 0; k < 2; ++k)
      if (donor.acceptor[k] == a && donor.energy[k] < kHBond) return true;
    return false;
  };
  // No chain break from i to j (i <= j) along the list.
  std::vector<uint32_t> segment(n);
  for (size_t i = 1; i < n; ++i) segment[i] = segment[i - 1] + (bb[i].follows ? 0 : 1);
  auto joined = [&](int64_t i, int64_t j) {
    return i >= 0 && j < int64_t(n) && i <= j && segment[size_t(i)] == segment[size_t(j)];
  };
  std::vector<Secondary> ss(n, Secondary::Coil);
  auto mark = [&](size_t from, size_t to, Secondary s) {
    for (size_t k = from; k <= to && k < n; ++k) ss[k] = s;
  };
  // n-turns: the C=O of i bonds the N-H of i + n, with no break between.
  std::array<std::vector<uint8_t>, 6> turn;
  for (int t = 3; t <= 5; ++t) {
    turn[size_t(t)].assign(n, 0);
    for (size_t i = 0; i + size_t(t) < n; ++i)
      turn[size_t(t)][i] = joined(int64_t(i), int64_t(i) + t) && hb(int64_t(i), int64_t(i) + t);
  }
  // Turns (T), lowest priority: residues inside a turn.
  for (int t = 3; t <= 5; ++t)
    for (size_t i = 0; i < n; ++i)
      if (turn[size_t(t)][i]) mark(i + 1, i + size_t(t) - 1, Secondary::Turn);
  // Helices: two consecutive n-turns at i-1 and i make i..i+n-1 a helix.
  auto helices = [&](int t, Secondary s) {
    for (size_t i = 1; i + size_t(t) <= n; ++i)
      if (turn[size_t(t)][i - 1] && turn[size_t(t)][i]) mark(i, i + size_t(t) - 1, s);
  };
  helices(5, Secondary::HelixPi);
  helices(3, Secondary::Helix310);
  // Bridges and ladders.
  struct Bridge {
    size_t i, j;  // i < j
    bool parallel;
  };
  // Candidates come from the bonds themselves (each pattern names its pair by a bond's
  // acceptor a and donor d), so this is linear in the residues.
  std::vector<std::pair<size_t, size_t>> candidates;
  for (size_t d = 0; d < n; ++d)
    for (int k = 0; k < 2; ++k) {
      int64_t a = bb[d].acceptor[k];
      if (a < 0 || bb[d].energy[k] >= kHBond) continue;
      int64_t di = int64_t(d);
      for (auto [x, y] : {std::pair{a + 1, di}, {di, a + 1}, {a, di}, {a + 1, di - 1}}) {
        if (x < 0 || y < 0 || x >= int64_t(n) || y >= int64_t(n)) continue;
        if (x > y) std::swap(x, y);
        if (y - x >= 3) candidates.push_back({size_t(x), size_t(y)});
      }
    }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  std::vector<Bridge> bridges;
  for (auto [i, j] : candidates) {
    if (i == 0 || j + 1 >= n) continue;
    if (!joined(int64_t(i) - 1, int64_t(i) + 1) || !joined(int64_t(j) - 1, int64_t(j) + 1))
      continue;
    int64_t a = int64_t(i), b = int64_t(j);
    bool parallel = (hb(a - 1, b) && hb(b, a + 1)) || (hb(b - 1, a) && hb(a, b + 1));
    bool anti = (hb(a, b) && hb(b, a)) || (hb(a - 1, b + 1) && hb(b - 1, a + 1));
    if (parallel || anti) bridges.push_back({i, j, parallel});
  }
  // Ladders: bridges of one kind that follow each other ((i, j) then (i+1, j+1) parallel,
  // (i+1, j-1) antiparallel).
  struct Ladder {
    size_t i0, i1, j0, j1;
    bool parallel;
  };
  std::vector<Ladder> ladders;
  std::vector<uint8_t> used(bridges.size(), 0);
  std::map<std::tuple<size_t, size_t, bool>, size_t> index;
  for (size_t k = 0; k < bridges.size(); ++k)
    index[{bridges[k].i, bridges[k].j, bridges[k].parallel}] = k;
  for (size_t k = 0; k < bridges.size(); ++k) {
    if (used[k]) continue;
    used[k] = 1;
    Ladder l{bridges[k].i, bridges[k].i, bridges[k].j, bridges[k].j, bridges[k].parallel};
    size_t i = l.i1, j = l.parallel ? l.j1 : l.j0;
    for (;;) {
      size_t ni = i + 1, nj = l.parallel ? j + 1 : j - 1;
      auto it = index.find({ni, nj, l.parallel});
      if (it == index.end() || used[it->second]) break;
      used[it->second] = 1;
      i = ni;
      j = nj;
      l.i1 = i;
      if (l.parallel)
        l.j1 = j;
      else
        l.j0 = j;
    }
    ladders.push_back(l);
  }
  std::vector<uint8_t> in_ladder(n, 0);
  for (const Ladder& l : ladders) {
    bool single = l.i0 == l.i1;
    for (size_t k = l.i0; k <= l.i1; ++k) in_ladder[k] = single ? 1 : 2;
    for (size_t k = l.j0; k <= l.j1; ++k)
      in_ladder[k] = std::max<uint8_t>(in_ladder[k], single ? 1 : 2);
  }
  // Bulges: two ladders of one kind whose ends are at most 1 apart on one strand and 4 on the
  // other are one strand, gap included.
  for (size_t a = 0; a < ladders.size(); ++a)
    for (size_t b = 0; b < ladders.size(); ++b) {
      const Ladder& x = ladders[a];
      const Ladder& y = ladders[b];
      if (a == b || x.parallel != y.parallel || y.i0 <= x.i1) continue;
      int64_t gi = int64_t(y.i0) - int64_t(x.i1) - 1;
      int64_t gj =
          x.parallel ? int64_t(y.j0) - int64_t(x.j1) - 1 : int64_t(x.j0) - int64_t(y.j1) - 1;
      if (gi < 0 || gj < 0 || !((gi <= 1 && gj <= 4) || (gi <= 4 && gj <= 1))) continue;
      for (size_t k = x.i0; k <= y.i1; ++k) in_ladder[k] = 2;
      size_t j0 = std::min(x.j0, y.j0), j1 = std::max(x.j1, y.j1);
      for (size_t k = j0; k <= j1; ++k) in_ladder[k] = 2;
    }
  for (size_t k = 0; k < n; ++k)
    if (in_ladder[k]) ss[k] = in_ladder[k] == 2 ? Secondary::Strand : Secondary::Bridge;
  // Alpha helices last: H outranks every other class.
  helices(4, Secondary::Helix);
  for (size_t k = 0; k < n; ++k) out[bb[k].residue] = ss[k];
  return out;
}

std::vector<Secondary> secondary_from_records(const Molecule& mol) {
  std::vector<Secondary> out;
  if (mol.format != Format::Pdb || mol.models.empty()) return out;
  // (chain, seqnum, icode) -> residue, in the first model.
  std::map<std::tuple<std::string, int32_t, char>, uint32_t> at;
  const Model& first = mol.models[0];
  for (uint32_t c = first.chain_begin; c < first.chain_end; ++c)
    for (uint32_t r = mol.chains[c].residue_begin; r < mol.chains[c].residue_end; ++r) {
      const Residue& res = mol.residues[r];
      at.emplace(
          std::make_tuple(std::string(mol.chains[c].name), res.seqnum, res.icode ? res.icode : ' '),
          r);
    }
  auto field = [](std::string_view line, size_t col, size_t len) {
    // 1-based columns, as the PDB format gives them.
    if (line.size() < col) return std::string_view();
    return line.substr(col - 1, std::min(len, line.size() - (col - 1)));
  };
  auto number = [](std::string_view s) {
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    int32_t v = 0;
    bool neg = !s.empty() && s.front() == '-';
    if (neg) s.remove_prefix(1);
    if (s.empty()) return std::optional<int32_t>();
    for (char c : s) {
      if (c == ' ') break;
      if (c < '0' || c > '9') return std::optional<int32_t>();
      v = v * 10 + (c - '0');
    }
    return std::optional<int32_t>(neg ? -v : v);
  };
  bool any = false;
  std::vector<Secondary> ss(mol.residues.size(), Secondary::Coil);
  for (const KeptRecord& k : mol.kept) {
    std::string_view line = mol.kept_line(k);
    bool helix = line.rfind("HELIX ", 0) == 0, sheet = line.rfind("SHEET ", 0) == 0;
    if (!helix && !sheet) continue;
    // HELIX: chain 20, seq 22-25, icode 26 .. chain 32, seq 34-37, icode 38, class 39-40.
    // SHEET: chain 22, seq 23-26, icode 27 .. chain 33, seq 34-37, icode 38.
    std::string_view c0 = field(line, helix ? 20 : 22, 1), c1 = field(line, helix ? 32 : 33, 1);
    auto s0 = number(field(line, helix ? 22 : 23, 4)), s1 = number(field(line, 34, 4));
    std::string_view i0 = field(line, helix ? 26 : 27, 1), i1 = field(line, 38, 1);
    if (c0.empty() || c1.empty() || !s0 || !s1) continue;
    auto a = at.find({std::string(c0), *s0, i0.empty() ? ' ' : i0[0]});
    auto b = at.find({std::string(c1), *s1, i1.empty() ? ' ' : i1[0]});
    if (a == at.end() || b == at.end() || a->second > b->second) continue;
    Secondary s = Secondary::Strand;
    if (helix) {
      auto cls = number(field(line, 39, 2));
      s = cls && *cls == 5   ? Secondary::Helix310
          : cls && *cls == 3 ? Secondary::HelixPi
                             : Secondary::Helix;
    }
    for (uint32_t r = a->second; r <= b->second; ++r) ss[r] = s;
    any = true;
  }
  if (any) out = std::move(ss);
  return out;
}

std::vector<Secondary> secondary_structure(const Molecule& mol) {
  std::vector<Secondary> records = secondary_from_records(mol);
  return records.empty() ? compute_dssp(mol) : records;
}

}  // namespace sx3d::chem

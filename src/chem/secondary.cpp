// DSSP (Kabsch and Sander 1983) and the file's own helices and strands. The DSSP steps follow
// the paper's order and priorities: hydrogen bonds; n-turns; bridges, ladders and bulge-linked
// ladders (E, B); minimal helices (H over everything, then G and I only where nothing of a
// higher class is); turns (T) on what is left.
#include "chem/secondary.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <tuple>

namespace sx3d::chem {
namespace {

struct Vec {
  float x = 0, y = 0, z = 0;
};

Vec sub(const Vec& a, const Vec& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
float dist2(const Vec& a, const Vec& b) {
  float dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return dx * dx + dy * dy + dz * dz;
}
float dist(const Vec& a, const Vec& b) {
  return std::sqrt(dist2(a, b));
}

constexpr float kHBond = -0.5f;       // kcal/mol: a bond is a pair with E below this
constexpr float kMinEnergy = -9.9f;   // the paper's floor, for atoms that (nearly) coincide
constexpr float kMaxCa = 9.0f;        // Angstrom: CA pairs farther apart form no backbone bond
constexpr float kPeptideBond = 2.5f;  // Angstrom: a longer C(i-1)-N(i) is a chain break
constexpr float kFarAway = 1e7f;      // Angstrom: coordinates beyond are not a residue's
constexpr uint32_t kMaxPerCell = 64;  // residues per 9 A cell (a protein packs under ~10)

// The backbone of the residues DSSP uses, in file order.
struct Backbone {
  std::vector<uint32_t> residue;  // index into Molecule::residues
  std::vector<Vec> n, ca, c, o, h;
  std::vector<uint8_t> has_h;     // proline and residues after a break have no amide H
  std::vector<uint32_t> segment;  // equal for residues joined by peptide bonds
  std::vector<uint32_t> model;
  // Per donor (its N-H), the two strongest bonds: acceptor index (into these arrays) and
  // energy in kcal/mol; -1 and 0 when none.
  std::vector<std::array<int32_t, 2>> acceptor;
  std::vector<std::array<float, 2>> energy;
  size_t size() const { return residue.size(); }
};

bool finite_near(const Atom& a) {
  return std::fabs(a.x) < kFarAway && std::fabs(a.y) < kFarAway && std::fabs(a.z) < kFarAway;
}

Backbone backbone_of(const Molecule& mol) {
  Backbone bb;
  for (auto* v : {&bb.n, &bb.ca, &bb.c, &bb.o, &bb.h}) v->reserve(mol.residues.size());
  for (auto* v : {&bb.residue, &bb.segment, &bb.model}) v->reserve(mol.residues.size());
  bb.has_h.reserve(mol.residues.size());
  uint32_t segment = 0;
  uint32_t last_chain = UINT32_MAX;
  for (uint32_t r = 0; r < mol.residues.size(); ++r) {
    const Residue& res = mol.residues[r];
    if (static_cast<ResidueKind>(res.kind) == ResidueKind::Water) continue;
    const Atom *n = nullptr, *ca = nullptr, *c = nullptr, *o = nullptr;
    for (uint32_t i = res.atom_begin; i < res.atom_end; ++i) {
      const Atom& a = mol.atoms[i];
      if (a.name[0] == 'N' && a.name[1] == 0 && !n) n = &a;
      if (a.name[0] == 'C' && a.name[1] == 'A' && a.name[2] == 0 && !ca) ca = &a;
      if (a.name[0] == 'C' && a.name[1] == 0 && !c) c = &a;
      if (a.name[0] == 'O' && a.name[1] == 0 && !o) o = &a;
    }
    if (!n || !ca || !c || !o) continue;
    if (!finite_near(*n) || !finite_near(*ca) || !finite_near(*c) || !finite_near(*o)) continue;
    Vec vn{n->x, n->y, n->z}, vc{c->x, c->y, c->z};
    bool follows =
        !bb.residue.empty() && last_chain == res.chain && dist(bb.c.back(), vn) < kPeptideBond;
    Vec h = vn;
    bool has_h = false;
    // The amide H lies 1 A from N, opposite the previous residue's C=O (the paper's
    // construction); proline has none.
    if (follows && std::strcmp(res.name, "PRO") != 0) {
      Vec co = sub(bb.c.back(), bb.o.back());
      float len = std::sqrt(co.x * co.x + co.y * co.y + co.z * co.z);
      if (len > 0) {
        h = {vn.x + co.x / len, vn.y + co.y / len, vn.z + co.z / len};
        has_h = true;
      }
    }
    if (!follows && !bb.residue.empty()) ++segment;
    last_chain = res.chain;
    bb.residue.push_back(r);
    bb.n.push_back(vn);
    bb.ca.push_back({ca->x, ca->y, ca->z});
    bb.c.push_back(vc);
    bb.o.push_back({o->x, o->y, o->z});
    bb.h.push_back(h);
    bb.has_h.push_back(has_h);
    bb.segment.push_back(segment);
    bb.model.push_back(mol.chains[res.chain].model);
  }
  bb.acceptor.assign(bb.size(), {-1, -1});
  bb.energy.assign(bb.size(), {0.f, 0.f});
  return bb;
}

// E = q1 q2 f (1/rON + 1/rCH - 1/rOH - 1/rCN), q1 = 0.42 e, q2 = 0.20 e, f = 332: kcal/mol.
float hbond_energy(const Vec& n, const Vec& h, const Vec& c, const Vec& o) {
  constexpr float kQ = 0.42f * 0.20f * 332.0f;
  float on = dist2(o, n), ch = dist2(c, h), oh = dist2(o, h), cn = dist2(c, n);
  if (on < 0.25f || ch < 0.25f || oh < 0.25f || cn < 0.25f) return kMinEnergy;  // under 0.5 A
  float e = kQ * (1 / std::sqrt(on) + 1 / std::sqrt(ch) - 1 / std::sqrt(oh) - 1 / std::sqrt(cn));
  return std::max(kMinEnergy, e);
}

// A bound that spares most energies and changes none. E = k (f(O) - f(C)) with
// f(P) = 1/|P-N| - 1/|P-H|, so |E| <= k |CO| sup |grad f| over the segment CO, and
// grad f = g(N) - g(H) with g(X) = (X-P)/|X-P|^3, whose derivative in X has norm 2/r^3: over
// the segment NH (1 A), |grad f| <= 2/d^3, d the least distance between the two segments,
// at least rON - |CO| - 1. So |E| <= 0.5 kcal/mol, no bond, once
// rON >= |CO| + 1 + cbrt(4 k |CO|): 7.6 A for a C=O of 1.3 A (and a bond is found only
// among the two strongest, which a pair of |E| <= 0.5 never displaces). It grows with |CO|,
// so a C=O up to 1.3 A long (any real one, 1.23 A) takes the reach of 1.3 A; the squares.
float reach_of(float co) {
  constexpr float kQ = 0.42f * 0.20f * 332.0f;
  return co + 1 + std::cbrt(2 * kQ * co / -kHBond) + 0.01f;  // 0.01 A for rounding
}
float reach2_of(const Vec& c, const Vec& o, float usual2) {
  float co2 = dist2(c, o);
  if (co2 <= 1.3f * 1.3f) return usual2;
  float r = reach_of(std::sqrt(co2));
  return r * r;
}

// Every donor's two strongest bonds, over CA pairs within kMaxCa: a hashed grid of 9 A cells
// (counting sort, one open-addressing table), each cell visiting its 27 neighbours once.
// Cells are per model. A cell holds at most kMaxPerCell residues: more is not a protein
// (coincident atoms), and the rest are no acceptor, so the search stays linear.
void find_hbonds(Backbone& bb) {
  const size_t n = bb.size();
  struct Key {
    int32_t x, y, z;
    uint32_t model;
    bool operator==(const Key&) const = default;
  };
  auto key_of = [&](size_t i) {
    return Key{static_cast<int32_t>(std::floor(bb.ca[i].x / kMaxCa)),
               static_cast<int32_t>(std::floor(bb.ca[i].y / kMaxCa)),
               static_cast<int32_t>(std::floor(bb.ca[i].z / kMaxCa)), bb.model[i]};
  };
  auto hash = [](const Key& k) {
    uint64_t h = uint64_t(uint32_t(k.x)) * 0x9E3779B97F4A7C15ull;
    h ^= uint64_t(uint32_t(k.y)) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= uint64_t(uint32_t(k.z)) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    h ^= uint64_t(k.model) * 0x27D4EB2F165667C5ull + (h << 6) + (h >> 2);
    return h ^ (h >> 29);
  };
  size_t slots = 16;
  while (slots < 2 * n) slots <<= 1;
  std::vector<Key> slot_key(slots);
  std::vector<int32_t> slot_cell(slots, -1);
  std::vector<Key> cell_key;
  std::vector<uint32_t> cell_of(n);
  auto find = [&](const Key& k) -> size_t {
    size_t s = hash(k) & (slots - 1);
    while (slot_cell[s] >= 0 && !(slot_key[s] == k)) s = (s + 1) & (slots - 1);
    return s;
  };
  for (size_t i = 0; i < n; ++i) {
    Key k = key_of(i);
    size_t s = find(k);
    if (slot_cell[s] < 0) {
      slot_cell[s] = static_cast<int32_t>(cell_key.size());
      slot_key[s] = k;
      cell_key.push_back(k);
    }
    cell_of[i] = static_cast<uint32_t>(slot_cell[s]);
  }
  // Counting sort of the residues by cell, capped at kMaxPerCell per cell.
  const size_t cells = cell_key.size();
  std::vector<uint32_t> start(cells + 1, 0);
  for (size_t i = 0; i < n; ++i) ++start[cell_of[i] + 1];
  std::vector<uint32_t> all_start(cells + 1, 0);
  for (size_t c = 0; c < cells; ++c) all_start[c + 1] = all_start[c] + start[c + 1];
  std::vector<uint32_t> members(n);
  {
    std::vector<uint32_t> fill(all_start.begin(), all_start.end() - 1);
    for (size_t i = 0; i < n; ++i) members[fill[cell_of[i]]++] = static_cast<uint32_t>(i);
  }
  // Acceptor data packed by cell (C, O, CA), the first kMaxPerCell of each cell.
  // reach2: the squared O-N distance past which this C=O bonds no N-H (see below).
  struct Acceptor {
    Vec ca, c, o;
    float reach2;
    uint32_t index;
  };
  std::vector<Acceptor> packed;
  packed.reserve(n);
  std::vector<uint32_t> packed_start(cells + 1, 0);
  const float usual2 = reach_of(1.3f) * reach_of(1.3f);
  for (size_t c = 0; c < cells; ++c) {
    uint32_t count = std::min(all_start[c + 1] - all_start[c], kMaxPerCell);
    for (uint32_t k = 0; k < count; ++k) {
      uint32_t i = members[all_start[c] + k];
      packed.push_back({bb.ca[i], bb.c[i], bb.o[i], reach2_of(bb.c[i], bb.o[i], usual2), i});
    }
    packed_start[c + 1] = static_cast<uint32_t>(packed.size());
  }
  const float max2 = kMaxCa * kMaxCa;
  std::array<uint32_t, 27> near;
  for (size_t c = 0; c < cells; ++c) {
    size_t found = 0;
    const Key& k = cell_key[c];
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          size_t s = find(Key{k.x + dx, k.y + dy, k.z + dz, k.model});
          if (slot_cell[s] >= 0) near[found++] = static_cast<uint32_t>(slot_cell[s]);
        }
    for (uint32_t m = all_start[c]; m < all_start[c + 1]; ++m) {
      const uint32_t d = members[m];
      if (!bb.has_h[d]) continue;
      const Vec dn = bb.n[d], dh = bb.h[d], dca = bb.ca[d];
      std::array<int32_t, 2>& acc = bb.acceptor[d];
      std::array<float, 2>& en = bb.energy[d];
      for (size_t f = 0; f < found; ++f) {
        for (uint32_t p = packed_start[near[f]]; p < packed_start[near[f] + 1]; ++p) {
          const Acceptor& a = packed[p];
          // Not itself, nor the residue it is bonded to: C=O(i-1) and N-H(i) are one peptide.
          if (a.index == d || a.index + 1 == d) continue;
          if (dist2(a.ca, dca) > max2 || dist2(a.o, dn) > a.reach2) continue;
          float e = hbond_energy(dn, dh, a.c, a.o);
          if (e < en[0]) {
            en[1] = en[0];
            acc[1] = acc[0];
            en[0] = e;
            acc[0] = static_cast<int32_t>(a.index);
          } else if (e < en[1]) {
            en[1] = e;
            acc[1] = static_cast<int32_t>(a.index);
          }
        }
      }
    }
  }
}

}  // namespace

std::vector<Secondary> compute_dssp(const Molecule& mol) {
  std::vector<Secondary> out(mol.residues.size(), Secondary::Coil);
  Backbone bb = backbone_of(mol);
  const int64_t n = static_cast<int64_t>(bb.size());
  if (n == 0) return out;
  find_hbonds(bb);
  // hb(a, d): the C=O of a bonds the N-H of d (the paper's Hbond(a, d)).
  auto hb = [&](int64_t a, int64_t d) {
    if (a < 0 || d < 0 || a >= n || d >= n) return false;
    const auto& acc = bb.acceptor[size_t(d)];
    const auto& en = bb.energy[size_t(d)];
    return (acc[0] == a && en[0] < kHBond) || (acc[1] == a && en[1] < kHBond);
  };
  // No chain break from i to j (i <= j): one segment.
  auto joined = [&](int64_t i, int64_t j) {
    return i >= 0 && j < n && i <= j && bb.segment[size_t(i)] == bb.segment[size_t(j)];
  };
  std::vector<Secondary> ss(size_t(n), Secondary::Coil);

  // n-turns (n = 3, 4, 5) at i: Hbond(i, i + n), no break between. Bit n of turn[i].
  std::vector<uint8_t> turn(size_t(n), 0);
  for (int t = 3; t <= 5; ++t)
    for (int64_t i = 0; i + t < n; ++i)
      if (joined(i, i + t) && hb(i, i + t)) turn[size_t(i)] |= uint8_t(1u << t);
  auto is_turn = [&](int64_t i, int t) { return i >= 0 && i < n && (turn[size_t(i)] >> t) & 1; };

  // Bridges (i, j), j - i >= 3 (two non-overlapping stretches i-1..i+1 and j-1..j+1):
  //   parallel      [Hbond(i-1, j) and Hbond(j, i+1)] or [Hbond(j-1, i) and Hbond(i, j+1)]
  //   antiparallel  [Hbond(i, j) and Hbond(j, i)] or [Hbond(i-1, j+1) and Hbond(j-1, i+1)]
  // Every pattern has a bond whose donor is i or i+1, so the partners j of i are among the
  // acceptors a of the N-H of i and i+1, and a + 1: at most 8 candidates per residue.
  struct Bridge {
    int64_t i, j;
    bool parallel;
  };
  std::vector<Bridge> bridges;
  for (int64_t i = 1; i + 1 < n; ++i) {
    if (!joined(i - 1, i + 1)) continue;
    std::array<int64_t, 8> cand;
    size_t nc = 0;
    for (int64_t donor : {i, i + 1})
      for (int k = 0; k < 2; ++k) {
        int64_t a = bb.acceptor[size_t(donor)][size_t(k)];
        if (a < 0 || bb.energy[size_t(donor)][size_t(k)] >= kHBond) continue;
        cand[nc++] = a;
        cand[nc++] = a + 1;
      }
    std::sort(cand.begin(), cand.begin() + nc);
    nc = size_t(std::unique(cand.begin(), cand.begin() + nc) - cand.begin());
    for (size_t q = 0; q < nc; ++q) {
      int64_t j = cand[q];
      if (j < i + 3 || j + 1 >= n || !joined(j - 1, j + 1)) continue;
      bool parallel = (hb(i - 1, j) && hb(j, i + 1)) || (hb(j - 1, i) && hb(i, j + 1));
      bool anti = (hb(i, j) && hb(j, i)) || (hb(i - 1, j + 1) && hb(j - 1, i + 1));
      if (parallel || anti) bridges.push_back({i, j, parallel});
    }
  }
  // Ladders: runs of bridges of one kind, (i, j) then (i+1, j+1) parallel or (i+1, j-1)
  // antiparallel. Bridges come in order of i, so a ladder can grow only from the ladders that
  // reached i - 1.
  struct Ladder {
    int64_t i0, i1, j0, j1;  // residue ranges of the two strands, j0 <= j1
    int64_t last_j;          // partner of i1
    bool parallel;
    uint32_t bridges;
    bool merged = false;  // joined into another by a bulge
  };
  std::vector<Ladder> ladders;
  {
    std::vector<uint32_t> reached_prev, reached_now;
    int64_t at = -1;
    for (const Bridge& b : bridges) {
      if (b.i != at) {
        reached_prev = b.i == at + 1 ? reached_now : std::vector<uint32_t>();
        reached_now.clear();
        at = b.i;
      }
      bool grown = false;
      for (uint32_t l : reached_prev) {
        Ladder& x = ladders[l];
        if (x.parallel != b.parallel || x.i1 + 1 != b.i) continue;
        if (b.j != (x.parallel ? x.last_j + 1 : x.last_j - 1)) continue;
        x.i1 = b.i;
        x.last_j = b.j;
        x.j0 = std::min(x.j0, b.j);
        x.j1 = std::max(x.j1, b.j);
        ++x.bridges;
        reached_now.push_back(l);
        grown = true;
        break;
      }
      if (!grown) {
        ladders.push_back({b.i, b.i, b.j, b.j, b.j, b.parallel, 1});
        reached_now.push_back(uint32_t(ladders.size() - 1));
      }
    }
  }
  // Bulge-linked ladders: two ladders (or bridges) of one kind, the second starting after the
  // first on strand i, connected by at most one extra residue on one strand and at most four
  // on the other (the partner strand's ends may also meet on one residue), with no break
  // inside either strand, are one ladder: a strand E with the gap residues in it. Ladders are
  // in order of i0, so the second is among those that start within 5 residues of the first's
  // end.
  for (size_t a = 0; a < ladders.size(); ++a) {
    if (ladders[a].merged) continue;
    for (size_t b = a + 1; b < ladders.size() && ladders[b].i0 <= ladders[a].i1 + 5; ++b) {
      Ladder& x = ladders[a];
      const Ladder& y = ladders[b];
      if (y.merged || x.parallel != y.parallel || y.i0 <= x.i1) continue;
      if (!joined(std::min(x.i0, y.i0), std::max(x.i1, y.i1)) ||
          !joined(std::min(x.j0, y.j0), std::max(x.j1, y.j1)))
        continue;
      int64_t gap_i = y.i0 - x.i1 - 1;                                 // 0..4
      int64_t gap_j = x.parallel ? y.j0 - x.j1 - 1 : x.j0 - y.j1 - 1;  // -1 when ends meet
      if (gap_j < -1) continue;
      if (!((gap_i <= 1 && gap_j <= 4) || gap_j <= 1)) continue;
      x.i1 = y.i1;
      x.j0 = std::min(x.j0, y.j0);
      x.j1 = std::max(x.j1, y.j1);
      x.bridges += y.bridges;
      ladders[b].merged = true;
    }
  }
  // E: every residue of a ladder of two or more bridges (bulges included); B: a lone bridge's
  // two residues. E is never turned back into B.
  for (const Ladder& l : ladders) {
    if (l.merged) continue;
    Secondary s = l.bridges > 1 ? Secondary::Strand : Secondary::Bridge;
    for (auto [from, to] : {std::pair{l.i0, l.i1}, {l.j0, l.j1}})
      for (int64_t r = from; r <= to; ++r)
        if (ss[size_t(r)] != Secondary::Strand) ss[size_t(r)] = s;
  }
  // Minimal helices: n-turns at i-1 and i make i..i+n-1 a helix. H (n = 4) outranks every
  // class; G (n = 3) and I (n = 5) are given only where every residue of the minimal helix is
  // still coil or already of that class (the paper's priority H > B > E > G > I > T).
  for (int64_t i = 1; i + 4 < n; ++i)
    if (is_turn(i - 1, 4) && is_turn(i, 4))
      for (int64_t r = i; r <= i + 3; ++r) ss[size_t(r)] = Secondary::Helix;
  auto minimal = [&](int t, Secondary s) {
    for (int64_t i = 1; i + t < n; ++i) {
      if (!is_turn(i - 1, t) || !is_turn(i, t)) continue;
      bool empty = true;
      for (int64_t r = i; r < i + t && empty; ++r)
        empty = ss[size_t(r)] == Secondary::Coil || ss[size_t(r)] == s;
      if (empty)
        for (int64_t r = i; r < i + t; ++r) ss[size_t(r)] = s;
    }
  };
  minimal(3, Secondary::Helix310);
  minimal(5, Secondary::HelixPi);
  // T: a residue still coil that lies inside an n-turn (i+1..i+n-1 of a turn at i).
  for (int64_t r = 1; r < n; ++r) {
    if (ss[size_t(r)] != Secondary::Coil) continue;
    bool inside = false;
    for (int t = 3; t <= 5 && !inside; ++t)
      for (int k = 1; k < t && !inside; ++k) inside = is_turn(r - k, t);
    if (inside) ss[size_t(r)] = Secondary::Turn;
  }
  for (int64_t k = 0; k < n; ++k) out[bb.residue[size_t(k)]] = ss[size_t(k)];
  return out;
}

namespace {

// 1-based columns, as the PDB format gives them.
std::string_view field(std::string_view line, size_t col, size_t len) {
  if (line.size() < col) return std::string_view();
  return line.substr(col - 1, std::min(len, line.size() - (col - 1)));
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

std::optional<int32_t> number(std::string_view s) {
  s = trimmed(s);
  bool neg = !s.empty() && s.front() == '-';
  if (neg) s.remove_prefix(1);
  if (s.empty() || s.size() > 9) return std::nullopt;
  int32_t v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return std::nullopt;
    v = v * 10 + (c - '0');
  }
  return neg ? -v : v;
}

// A PDB HELIX or SHEET record as a range; nothing when its residue fields do not read.
std::optional<SecondaryRange> range_of_record(std::string_view line) {
  bool helix = line.rfind("HELIX ", 0) == 0, sheet = line.rfind("SHEET ", 0) == 0;
  if (!helix && !sheet) return std::nullopt;
  // HELIX: chain 20, seq 22-25, icode 26 .. chain 32, seq 34-37, icode 38, class 39-40.
  // SHEET: chain 22, seq 23-26, icode 27 .. chain 33, seq 34-37, icode 38.
  std::string_view c0 = field(line, helix ? 20 : 22, 1), c1 = field(line, helix ? 32 : 33, 1);
  auto s0 = number(field(line, helix ? 22 : 23, 4)), s1 = number(field(line, 34, 4));
  std::string_view i0 = field(line, helix ? 26 : 27, 1), i1 = field(line, 38, 1);
  if (c0.empty() || c1.empty() || !s0 || !s1) return std::nullopt;
  SecondaryRange r;
  set_name(r.chain, trimmed(c0));
  set_name(r.end_chain, trimmed(c1));
  r.seqnum = *s0;
  r.end_seqnum = *s1;
  r.icode = i0.empty() || i0[0] == ' ' ? '\0' : i0[0];
  r.end_icode = i1.empty() || i1[0] == ' ' ? '\0' : i1[0];
  r.strand = sheet;
  if (helix) {
    auto cls = number(field(line, 39, 2));
    r.helix_class = cls && *cls >= 1 && *cls <= 10 ? uint8_t(*cls) : 0;
  }
  return r;
}

}  // namespace

std::vector<SecondaryRange> stated_secondary(const Molecule& mol) {
  if (!mol.secondary_ranges.empty()) return mol.secondary_ranges;
  std::vector<SecondaryRange> out;
  for (const KeptRecord& k : mol.kept)
    if (auto r = range_of_record(mol.kept_line(k))) out.push_back(*r);
  return out;
}

std::vector<Secondary> secondary_from_records(const Molecule& mol) {
  std::vector<Secondary> out;
  if (mol.models.empty()) return out;
  std::vector<SecondaryRange> ranges = stated_secondary(mol);
  if (ranges.empty()) return out;
  // (chain, seqnum, icode) -> residue, in the first model; the first of a repeated name.
  std::map<std::tuple<std::string, int32_t, char>, uint32_t> at;
  const Model& first = mol.models[0];
  for (uint32_t c = first.chain_begin; c < first.chain_end; ++c)
    for (uint32_t r = mol.chains[c].residue_begin; r < mol.chains[c].residue_end; ++r) {
      const Residue& res = mol.residues[r];
      at.emplace(std::make_tuple(std::string(mol.chains[c].name), res.seqnum, res.icode), r);
    }
  bool any = false;
  std::vector<Secondary> ss(mol.residues.size(), Secondary::Coil);
  for (bool strands : {false, true})
    for (const SecondaryRange& g : ranges) {
      if (g.strand != strands) continue;
      auto a = at.find({std::string(g.chain), g.seqnum, g.icode});
      auto b = at.find({std::string(g.end_chain), g.end_seqnum, g.end_icode});
      if (a == at.end() || b == at.end() || a->second > b->second) continue;
      Secondary s = g.strand             ? Secondary::Strand
                    : g.helix_class == 5 ? Secondary::Helix310
                    : g.helix_class == 3 ? Secondary::HelixPi
                                         : Secondary::Helix;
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

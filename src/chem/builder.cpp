#include "chem/builder.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace sx3d::chem::detail {

bool parse_float(std::string_view s, float& out) {
  s = trim(s);
  if (s.empty()) return false;
  size_t i = 0;
  bool negative = false;
  if (s[0] == '-' || s[0] == '+') {
    negative = s[0] == '-';
    i = 1;
  }
  // Up to 18 digits fit in a uint64 exactly; PDB and mmCIF numbers have far fewer.
  uint64_t mantissa = 0;
  int digits = 0, frac_digits = 0;
  bool dot = false;
  for (; i < s.size(); ++i) {
    char c = s[i];
    if (c >= '0' && c <= '9') {
      if (digits < 18) {
        mantissa = mantissa * 10 + static_cast<uint64_t>(c - '0');
        ++digits;
        if (dot) ++frac_digits;
      } else if (!dot) {
        return false;  // too long for the fast path; rare enough to refuse below
      }
    } else if (c == '.' && !dot) {
      dot = true;
    } else {
      break;
    }
  }
  if (i == s.size()) {
    if (digits == 0) return false;
    static const double kPow10[] = {1,    1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8, 1e9,
                                    1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18};
    double v = static_cast<double>(mantissa) / kPow10[frac_digits];
    out = static_cast<float>(negative ? -v : v);
    return true;
  }
  // Exponents and anything unusual: strtod on a NUL-terminated copy.
  char buf[64];
  if (s.size() >= sizeof buf) return false;
  std::memcpy(buf, s.data(), s.size());
  buf[s.size()] = '\0';
  char* end = nullptr;
  double v = std::strtod(buf, &end);
  // A value a float cannot hold is not a number here (it would become an infinity).
  if (end != buf + s.size() || !(std::abs(v) <= double(std::numeric_limits<float>::max())))
    return false;
  out = static_cast<float>(v);
  return true;
}

bool parse_int(std::string_view s, int& out) {
  s = trim(s);
  if (s.empty()) return false;
  if (s[0] == '+') s.remove_prefix(1);
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

SourceLocation locate(std::string_view bytes, size_t offset, const std::string& name) {
  SourceLocation where{name, 1, 1};
  if (offset > bytes.size()) offset = bytes.size();
  size_t line_start = 0;
  for (size_t i = 0; i < offset; ++i) {
    if (bytes[i] == '\n') {
      ++where.line;
      line_start = i + 1;
    }
  }
  where.column = static_cast<int>(offset - line_start) + 1;
  return where;
}

bool Builder::begin_model(int number) {
  if (have_model_) end_model();
  ++models_seen_;
  bool wanted = options_.model == kAllModels || options_.model == number ||
                (options_.model == kFirstModel && models_seen_ == 1);
  in_wanted_model_ = wanted && !done_;
  if (in_wanted_model_) {
    Model m;
    m.number = number;
    m.chain_begin = m.chain_end = static_cast<uint32_t>(mol_.chains.size());
    mol_.models.push_back(m);
    have_model_ = true;
  }
  force_new_chain_ = true;
  return in_wanted_model_;
}

void Builder::end_model() {
  if (!have_model_) return;
  have_model_ = false;
  if (in_wanted_model_ && options_.model != kAllModels) done_ = true;
  in_wanted_model_ = false;
}

// Names are compared as their fixed, NUL-padded arrays (set_name pads), one 8-byte compare
// instead of strlen + memcmp per atom.
template <size_t N>
bool same_name(const char (&stored)[N], const char (&key)[N]) {
  return std::memcmp(stored, key, N) == 0;
}

void Builder::add_atom(const Atom& atom, std::string_view chain, std::string_view resname,
                       int seqnum, char icode, std::string_view chain_key, std::string_view segid) {
  if (!have_model_) {
    // Atoms before any MODEL record: an implicit model 1.
    if (done_ || models_seen_ > 0) return;
    begin_model(1);
    if (!in_wanted_model_) return;
  }
  char chain_name[sizeof(Chain::name)];
  set_name(chain_name, chain);
  char residue_name[sizeof(Residue::name)];
  set_name(residue_name, resname);
  char segment[sizeof(Residue::segment)] = {};
  for (size_t i = 0; i < segid.size() && i < sizeof segment; ++i) segment[i] = segid[i];

  uint32_t model_index = static_cast<uint32_t>(mol_.models.size() - 1);
  bool new_chain = force_new_chain_ || mol_.chains.empty() ||
                   mol_.chains.back().model != model_index ||
                   !same_name(mol_.chains.back().name, chain_name) || chain_key != last_chain_key_;
  if (new_chain) {
    Chain c;
    std::memcpy(c.name, chain_name, sizeof c.name);
    c.model = model_index;
    c.residue_begin = c.residue_end = static_cast<uint32_t>(mol_.residues.size());
    mol_.chains.push_back(c);
    force_new_chain_ = false;
    if (chain_key != last_chain_key_) last_chain_key_.assign(chain_key);
  }
  uint32_t chain_index = static_cast<uint32_t>(mol_.chains.size() - 1);
  bool new_residue = new_chain || mol_.residues.empty();
  if (!new_residue) {
    const Residue& r = mol_.residues.back();
    new_residue = r.seqnum != seqnum || r.icode != icode || !same_name(r.name, residue_name) ||
                  !same_name(r.segment, segment);
  }
  if (new_residue) {
    Residue& r = mol_.residues.emplace_back();
    std::memcpy(r.name, residue_name, sizeof r.name);
    std::memcpy(r.segment, segment, sizeof r.segment);
    r.seqnum = seqnum;
    r.icode = icode;
    r.chain = chain_index;
    r.atom_begin = r.atom_end = static_cast<uint32_t>(mol_.atoms.size());
  }
  Atom& a = mol_.atoms.emplace_back(atom);
  a.residue = static_cast<uint32_t>(mol_.residues.size() - 1);
}

void Builder::select_altlocs() {
  std::vector<Atom>& atoms = mol_.atoms;
  std::vector<Residue>& residues = mol_.residues;
  bool any = false;
  for (const Atom& a : atoms) {
    if (a.altloc) {
      any = true;
      break;
    }
  }
  if (!any) return;
  // Per group of residues with one chain and number (microheterogeneity lists two residue
  // names under one number), keep the altloc with the highest summed occupancy.
  std::vector<char> keep(atoms.size(), 1);
  // Residue atom ranges are not final yet: recompute them from atom.residue.
  for (size_t i = 0; i < atoms.size(); ++i) residues[atoms[i].residue].atom_end = uint32_t(i + 1);
  size_t r = 0;
  while (r < residues.size()) {
    size_t end = r + 1;
    while (end < residues.size() && residues[end].chain == residues[r].chain &&
           residues[end].seqnum == residues[r].seqnum && residues[end].icode == residues[r].icode)
      ++end;
    float occupancy[128] = {};
    char order[128];
    int n = 0;
    for (size_t q = r; q < end; ++q) {
      for (uint32_t i = residues[q].atom_begin; i < residues[q].atom_end; ++i) {
        unsigned char c = static_cast<unsigned char>(atoms[i].altloc) & 127;
        if (!c) continue;
        bool seen = false;
        for (int k = 0; k < n; ++k) seen = seen || order[k] == static_cast<char>(c);
        if (!seen) order[n++] = static_cast<char>(c);
        occupancy[c] += atoms[i].occupancy;
      }
    }
    if (n > 1) {
      char best = order[0];
      for (int k = 1; k < n; ++k)
        if (occupancy[static_cast<int>(order[k])] > occupancy[static_cast<int>(best)] + 1e-4f)
          best = order[k];
      for (size_t q = r; q < end; ++q)
        for (uint32_t i = residues[q].atom_begin; i < residues[q].atom_end; ++i)
          if (atoms[i].altloc && (atoms[i].altloc & 127) != best) keep[i] = 0;
    }
    r = end;
  }
  // Compact atoms, then residues and chains left empty.
  std::vector<uint32_t> kept_before(atoms.size() + 1, 0);
  size_t w = 0;
  for (size_t i = 0; i < atoms.size(); ++i) {
    kept_before[i] = static_cast<uint32_t>(w);
    if (keep[i]) atoms[w++] = atoms[i];
  }
  kept_before[atoms.size()] = static_cast<uint32_t>(w);
  atoms.resize(w);
  for (KeptRecord& k : mol_.kept)
    k.atoms_before = kept_before[std::min<size_t>(k.atoms_before, atoms.size())];
}

void Builder::finish(const std::vector<PendingBond>& pending) {
  if (have_model_) end_model();
  if (!options_.all_altlocs) select_altlocs();

  // Drop residues without atoms (all their atoms were another altloc), then chains and
  // models without residues, and set every range.
  std::vector<Atom>& atoms = mol_.atoms;
  std::vector<uint32_t> residue_map(mol_.residues.size(), UINT32_MAX);
  std::vector<char> residue_used(mol_.residues.size(), 0);
  for (const Atom& a : atoms) residue_used[a.residue] = 1;
  size_t w = 0;
  for (size_t r = 0; r < mol_.residues.size(); ++r) {
    if (!residue_used[r]) continue;
    residue_map[r] = static_cast<uint32_t>(w);
    mol_.residues[w++] = mol_.residues[r];
  }
  mol_.residues.resize(w);
  for (size_t i = 0; i < atoms.size(); ++i) {
    uint32_t r = residue_map[atoms[i].residue];
    atoms[i].residue = r;
    if (i == 0 || atoms[i - 1].residue != r) mol_.residues[r].atom_begin = uint32_t(i);
    mol_.residues[r].atom_end = uint32_t(i + 1);
  }
  std::vector<uint32_t> chain_map(mol_.chains.size(), UINT32_MAX);
  std::vector<char> chain_used(mol_.chains.size(), 0);
  for (const Residue& r : mol_.residues) chain_used[r.chain] = 1;
  w = 0;
  for (size_t c = 0; c < mol_.chains.size(); ++c) {
    if (!chain_used[c]) continue;
    chain_map[c] = static_cast<uint32_t>(w);
    mol_.chains[w++] = mol_.chains[c];
  }
  mol_.chains.resize(w);
  for (size_t r = 0; r < mol_.residues.size(); ++r) {
    uint32_t c = chain_map[mol_.residues[r].chain];
    mol_.residues[r].chain = c;
    if (r == 0 || mol_.residues[r - 1].chain != c) mol_.chains[c].residue_begin = uint32_t(r);
    mol_.chains[c].residue_end = uint32_t(r + 1);
  }
  std::vector<uint32_t> model_map(mol_.models.size(), UINT32_MAX);
  std::vector<char> model_used(mol_.models.size(), 0);
  for (const Chain& c : mol_.chains) model_used[c.model] = 1;
  w = 0;
  for (size_t m = 0; m < mol_.models.size(); ++m) {
    if (!model_used[m]) continue;
    model_map[m] = static_cast<uint32_t>(w);
    mol_.models[w++] = mol_.models[m];
  }
  mol_.models.resize(w);
  for (size_t c = 0; c < mol_.chains.size(); ++c) {
    uint32_t m = model_map[mol_.chains[c].model];
    mol_.chains[c].model = m;
    if (c == 0 || mol_.chains[c - 1].model != m) mol_.models[m].chain_begin = uint32_t(c);
    mol_.models[m].chain_end = uint32_t(c + 1);
  }

  if (pending.empty()) return;
  // Serials to indices, model by model (NMR files restart serials in every model).
  std::vector<std::pair<int32_t, uint32_t>> by_serial;
  for (const Model& m : mol_.models) {
    if (m.chain_begin == m.chain_end) continue;
    uint32_t begin = mol_.residues[mol_.chains[m.chain_begin].residue_begin].atom_begin;
    uint32_t end = mol_.residues[mol_.chains[m.chain_end - 1].residue_end - 1].atom_end;
    by_serial.clear();
    for (uint32_t i = begin; i < end; ++i) by_serial.emplace_back(atoms[i].serial, i);
    // Serials usually ascend already: checking is cheaper than sorting.
    if (!std::is_sorted(by_serial.begin(), by_serial.end()))
      std::sort(by_serial.begin(), by_serial.end());
    auto find = [&](int32_t serial) -> int64_t {
      auto it =
          std::lower_bound(by_serial.begin(), by_serial.end(), std::make_pair(serial, uint32_t(0)));
      if (it == by_serial.end() || it->first != serial) return -1;
      return it->second;
    };
    for (const PendingBond& p : pending) {
      int64_t a = find(p.serial_a), b = find(p.serial_b);
      if (a < 0 || b < 0 || a == b) continue;
      Bond bond;
      bond.a = static_cast<uint32_t>(std::min(a, b));
      bond.b = static_cast<uint32_t>(std::max(a, b));
      bond.source = p.source;
      bond.order = p.order;
      mol_.bonds.push_back(bond);
    }
  }
}

}  // namespace sx3d::chem::detail

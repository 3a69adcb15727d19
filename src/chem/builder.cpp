#include "chem/builder.h"

#include "base/utf8.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

namespace sx3d::chem::detail {

void append_int(std::string& out, int64_t v) {
  char buf[24];
  char* p = buf + sizeof buf;
  bool neg = v < 0;
  uint64_t u = neg ? static_cast<uint64_t>(-(v + 1)) + 1 : static_cast<uint64_t>(v);
  do {
    *--p = static_cast<char>('0' + u % 10);
    u /= 10;
  } while (u);
  if (neg) *--p = '-';
  out.append(p, static_cast<size_t>(buf + sizeof buf - p));
}

void append_float(std::string& out, float v, int min_decimals) {
  static const double kPow10[] = {1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
  if (!std::isfinite(v)) {
    out += '0';
    return;
  }
  if (std::fabs(v) < 1e9f) {
    for (int d = min_decimals; d <= 9; ++d) {
      double scaled = std::nearbyint(static_cast<double>(v) * kPow10[d]);
      if (std::fabs(scaled) > 9e17) break;
      if (static_cast<float>(scaled / kPow10[d]) != v) continue;
      int64_t n = static_cast<int64_t>(scaled);
      if (n < 0) out += '-';
      uint64_t u = n < 0 ? static_cast<uint64_t>(-n) : static_cast<uint64_t>(n);
      append_int(out, static_cast<int64_t>(u / static_cast<uint64_t>(kPow10[d])));
      if (d > 0) {
        out += '.';
        char frac[10];
        uint64_t f = u % static_cast<uint64_t>(kPow10[d]);
        for (int i = d - 1; i >= 0; --i) {
          frac[i] = static_cast<char>('0' + f % 10);
          f /= 10;
        }
        out.append(frac, static_cast<size_t>(d));
      }
      return;
    }
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
  out += buf;
}

bool is_decimal(std::string_view s) {
  size_t i = 0, n = s.size();
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  size_t digits = 0;
  while (i < n && is_digit(s[i])) ++i, ++digits;
  if (i < n && s[i] == '.') {
    ++i;
    while (i < n && is_digit(s[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    size_t exponent = 0;
    while (i < n && is_digit(s[i])) ++i, ++exponent;
    if (exponent == 0) return false;
  }
  return i == n;
}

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
  // Exponents and anything unusual: strtod on a NUL-terminated copy, of an exact decimal
  // only ([+-] digits [. digits] [e [+-] digits]): strtod also takes hex floats ("0x1p10"),
  // "inf" and "nan", which are no coordinates.
  char buf[64];
  if (s.size() >= sizeof buf || !is_decimal(s)) return false;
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

bool decode_hybrid36(std::string_view field, int width, int& out) {
  std::string_view s = trim(field);
  if (s.empty()) return false;
  char c = s[0];
  if ((c >= '0' && c <= '9') || c == '-' || c == '+') return parse_int(s, out);
  if (static_cast<int>(s.size()) != width) return false;
  bool upper = c >= 'A' && c <= 'Z';
  bool lower = c >= 'a' && c <= 'z';
  if (!upper && !lower) return false;
  int64_t value = 0;
  for (char d : s) {
    int v;
    if (d >= '0' && d <= '9')
      v = d - '0';
    else if (upper && d >= 'A' && d <= 'Z')
      v = d - 'A' + 10;
    else if (lower && d >= 'a' && d <= 'z')
      v = d - 'a' + 10;
    else
      return false;
    value = value * 36 + v;
  }
  int64_t pow36 = 1, pow10 = 1;
  for (int i = 0; i < width - 1; ++i) pow36 *= 36;
  for (int i = 0; i < width; ++i) pow10 *= 10;
  value = value - 10 * pow36 + pow10;
  if (lower) value += 26 * pow36;
  if (value > INT32_MAX) return false;
  out = static_cast<int>(value);
  return true;
}

bool encode_hybrid36(int value, int width, std::string& out) {
  int64_t pow36 = 1, pow10 = 1;
  for (int i = 0; i < width - 1; ++i) pow36 *= 36;
  for (int i = 0; i < width; ++i) pow10 *= 10;
  int64_t v = value;
  char buf[16];
  if (v > -pow10 / 10 && v < pow10) {
    std::snprintf(buf, sizeof buf, "%*lld", width, static_cast<long long>(v));
    out.assign(buf);
    return true;
  }
  if (v < 0) return false;
  v -= pow10;
  const char* digits = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ";
  if (v >= 26 * pow36) {
    v -= 26 * pow36;
    digits = "0123456789abcdefghijklmnopqrstuvwxyz";
  }
  if (v >= 26 * pow36) return false;
  v += 10 * pow36;
  out.assign(static_cast<size_t>(width), ' ');
  for (int i = width - 1; i >= 0; --i, v /= 36) out[static_cast<size_t>(i)] = digits[v % 36];
  return true;
}

bool parse_int(std::string_view s, int& out) {
  s = trim(s);
  if (s.empty()) return false;
  if (s[0] == '+') s.remove_prefix(1);
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

namespace {
// Metals (and the unknown element): everything but H, D, the noble gases, B C N O F, Si P S
// Cl, As Se Br, Te I, At.
bool is_metal(ElementId e) {
  static constexpr ElementId kNonmetals[] = {1,  2,  5,  6,  7,  8,  9,  10, 14, 15, 16,        17,
                                             18, 33, 34, 35, 36, 52, 53, 54, 85, 86, kDeuterium};
  if (e == kUnknownElement) return false;
  for (ElementId n : kNonmetals)
    if (n == e) return false;
  return true;
}
}  // namespace

float conect_limit(ElementId a, ElementId b) {
  float slack = is_metal(a) || is_metal(b) ? 1.5f : 1.0f;
  return element_info(a).covalent_radius + element_info(b).covalent_radius + slack;
}

std::string far_coordinate(const char* what, std::string_view text) {
  return std::string("expected ") + what + " within 1e6 A of the origin, found '" +
         std::string(trim(text)) + "'";
}

void no_atoms(const std::string& name, const std::string& what, const std::string& hint) {
  throw ParseError(SourceLocation{name, 1, 1},
                   "expected " + what + ", found none" + (hint.empty() ? "" : " (" + hint + ")"));
}

std::string what_it_looks_like(std::string_view bytes) {
  size_t control = 0, n = std::min<size_t>(bytes.size(), 4096);
  for (size_t i = 0; i < n; ++i) {
    unsigned char c = static_cast<unsigned char>(bytes[i]);
    control += c == 0 || (c < 0x20 && c != '\n' && c != '\r' && c != '\t');
  }
  if (n == 0) return "the file is empty";
  if (control * 100 > n) return "the file is not text";
  std::string_view head = trim(bytes.substr(0, 256));
  if (head.substr(0, 5) == "data_" || head.substr(0, 1) == "#")
    return "it looks like a CIF file: it starts with " +
           std::string(head.substr(0, 1) == "#" ? "a # comment" : "a data_ block");
  if (head.substr(0, 1) == "<") return "it looks like XML";
  return "";
}

std::string not_utf8_warning(std::string_view text) {
  for (size_t i = 0; i < text.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x80) continue;
    size_t n = utf8_sequence(text, i);
    char where[64];
    if (n == 0) {
      std::snprintf(where, sizeof where, "0x%02X at column %zu", c, i + 1);
      return std::string("a byte that is not UTF-8 (") + where +
             ") and any like it read as Latin-1 characters";
    }
    if (n == 1 && c != '\t') {
      std::snprintf(where, sizeof where, "0x%02X at column %zu", c, i + 1);
      return std::string("a control character (") + where +
             ") and any like it replaced by U+FFFD: XML cannot hold them";
    }
    i += n - 1;
  }
  return "a character XML cannot hold (U+FFFE or U+FFFF) replaced by U+FFFD";
}

void warn(Molecule& mol, int line, const std::string& message) {
  if (mol.warnings.size() > kMaxWarnings) return;
  if (mol.warnings.size() == kMaxWarnings) {
    mol.warnings.push_back(mol.name + ": more warnings, not shown");
    return;
  }
  mol.warnings.push_back(format_location(SourceLocation{mol.name, line, 0}) + message);
}

void resolve_links(Molecule& mol, const std::vector<StatedLink>& links) {
  if (links.empty()) return;
  // The residues the links name, sorted, looked up once per residue of the molecule (no
  // allocation per residue: a file has tens of links and thousands of residues).
  struct Key {
    uint64_t chain;  // the NUL-padded name's bytes
    int32_t seq;
    char icode;
    bool operator<(const Key& o) const {
      return chain != o.chain ? chain < o.chain : seq != o.seq ? seq < o.seq : icode < o.icode;
    }
  };
  static_assert(sizeof(Chain::name) == sizeof(uint64_t));
  struct Wanted {
    Key key;
    uint32_t link;
    int partner;
  };
  std::vector<Wanted> wanted;
  for (uint32_t l = 0; l < links.size(); ++l)
    for (int k = 0; k < 2; ++k) {
      Wanted w{};
      char name[sizeof(Chain::name)];
      set_name(name, links[l].chain[k].substr(0, sizeof name - 1));
      std::memcpy(&w.key.chain, name, sizeof name);
      w.key.seq = links[l].seq[k];
      w.key.icode = links[l].icode[k].empty() ? '\0' : links[l].icode[k][0];
      w.link = l;
      w.partner = k;
      wanted.push_back(w);
    }
  std::sort(wanted.begin(), wanted.end(),
            [](const Wanted& x, const Wanted& y) { return x.key < y.key; });
  std::vector<std::vector<uint32_t>> found(links.size() * 2);
  for (const Residue& res : mol.residues) {
    Key key{};
    std::memcpy(&key.chain, mol.chains[res.chain].name, sizeof key.chain);
    key.seq = res.seqnum;
    key.icode = res.icode;
    auto it = std::lower_bound(wanted.begin(), wanted.end(), key,
                               [](const Wanted& w, const Key& k) { return w.key < k; });
    for (; it != wanted.end() && !(key < it->key); ++it) {
      const StatedLink& c = links[it->link];
      int k = it->partner;
      for (uint32_t i = res.atom_begin; i < res.atom_end; ++i) {
        const Atom& a = mol.atoms[i];
        if (std::string_view(a.name) != c.atom[k]) continue;
        if (!c.alt[k].empty() && a.altloc && a.altloc != c.alt[k][0]) continue;
        found[it->link * 2 + k].push_back(i);
      }
    }
  }
  for (uint32_t l = 0; l < links.size(); ++l)
    for (uint32_t i : found[l * 2])
      for (uint32_t j : found[l * 2 + 1]) {
        const Atom& x = mol.atoms[i];
        const Atom& y = mol.atoms[j];
        if (i == j || (x.altloc && y.altloc && x.altloc != y.altloc)) continue;
        // The same model entry: a file may repeat a MODEL number.
        if (mol.chains[mol.residues[x.residue].chain].model !=
            mol.chains[mol.residues[y.residue].chain].model)
          continue;
        Bond b;
        b.a = std::min(i, j);
        b.b = std::max(i, j);
        b.source = BondSource::File;
        mol.bonds.push_back(b);
      }
}

void fractional_to_cartesian(const Cell& c, float& x, float& y, float& z) {
  const double d2r = 3.14159265358979323846 / 180.0;
  double ca = std::cos(c.alpha * d2r), cb = std::cos(c.beta * d2r);
  double cg = std::cos(c.gamma * d2r), sg = std::sin(c.gamma * d2r);
  double v = std::sqrt(std::max(0.0, 1 - ca * ca - cb * cb - cg * cg + 2 * ca * cb * cg));
  double fx = x, fy = y, fz = z;
  x = static_cast<float>(c.a * fx + c.b * cg * fy + c.c * cb * fz);
  y = static_cast<float>(c.b * sg * fy + c.c * (ca - cb * cg) / sg * fz);
  z = static_cast<float>(c.c * v / sg * fz);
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
  std::vector<std::pair<uint64_t, uint32_t>> named;  // (name, atom) of one residue
  static_assert(sizeof(Atom::name) == sizeof(uint64_t));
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
    // One atom per name: an atom without altloc and the chosen altloc's atom of the same
    // name (Biopython's disordered.pdb: CZ and CZ B) keep the first in the file, as gemmi.
    if (n > 0) {
      for (size_t q = r; q < end; ++q) {
        named.clear();
        for (uint32_t i = residues[q].atom_begin; i < residues[q].atom_end; ++i)
          if (keep[i]) {
            uint64_t key;
            std::memcpy(&key, atoms[i].name, sizeof key);
            named.emplace_back(key, i);
          }
        std::sort(named.begin(), named.end());
        for (size_t k = 1; k < named.size(); ++k) {
          if (named[k].first != named[k - 1].first) continue;
          uint32_t first = named[k - 1].second, later = named[k].second;
          // Only a blank altloc beside an altloc: two blank atoms of one name stay as read.
          if ((atoms[first].altloc == '\0') != (atoms[later].altloc == '\0')) {
            keep[later] = 0;
            named[k] = named[k - 1];
          }
        }
      }
    }
    r = end;
  }
  // Compact atoms, then residues and chains left empty.
  std::vector<uint32_t> kept_before(atoms.size() + 1, 0);
  size_t w = 0;
  std::vector<uint32_t>& lines = mol_.atom_lines;  // parallel to atoms when kept
  for (size_t i = 0; i < atoms.size(); ++i) {
    kept_before[i] = static_cast<uint32_t>(w);
    if (keep[i]) {
      if (!lines.empty()) lines[w] = lines[i];
      atoms[w++] = atoms[i];
    }
  }
  kept_before[atoms.size()] = static_cast<uint32_t>(w);
  atoms.resize(w);
  if (!lines.empty()) lines.resize(w);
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

  if (atoms.empty() && options_.model > 0)
    throw ParseError(SourceLocation{mol_.name, 1, 1},
                     "expected model " + std::to_string(options_.model) +
                         ", found no model of that number (" + std::to_string(models_seen_) +
                         (models_seen_ == 1 ? " model" : " models") + " in the file)");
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
      if (p.line > 0) {
        const Atom& x = atoms[a];
        const Atom& y = atoms[b];
        float dx = x.x - y.x, dy = x.y - y.y, dz = x.z - y.z;
        float d = std::sqrt(dx * dx + dy * dy + dz * dz);
        float limit = conect_limit(x.element, y.element);
        if (!(d <= limit)) {
          char text[160];
          std::snprintf(text, sizeof text,
                        "CONECT bond %d-%d (%s-%s) is %.2f A long, over the %.2f A a bond "
                        "can have; not made",
                        p.serial_a, p.serial_b, element_info(x.element).symbol,
                        element_info(y.element).symbol, static_cast<double>(d),
                        static_cast<double>(limit));
          warn(mol_, p.line, text);
          continue;
        }
      }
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

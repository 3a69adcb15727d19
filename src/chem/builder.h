// Internal to src/chem: what every reader shares. The Builder turns a stream of atoms (with
// their residue and chain keys) into the Molecule hierarchy, picks the model and the
// altloc, and resolves bonds that were stated by serial or by name; the number helpers
// parse fixed-column and free-format numbers without allocating.
#pragma once

#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "base/error.h"
#include "chem/molecule.h"

namespace sx3d::chem::detail {

inline bool is_blank(char c) {
  // One compare for the usual non-blank character.
  return static_cast<unsigned char>(c) <= ' ' && (c == ' ' || c == '\t' || c == '\r' || c == '\n');
}

// The line at pos (without its "\n" or "\r\n"), and pos moved past it; false at the end.
inline bool next_line(std::string_view bytes, size_t& pos, std::string_view& line) {
  if (pos >= bytes.size()) return false;
  const char* start = bytes.data() + pos;
  const void* nl = std::memchr(start, '\n', bytes.size() - pos);
  size_t len = nl ? static_cast<size_t>(static_cast<const char*>(nl) - start) : bytes.size() - pos;
  pos += len + 1;
  line = std::string_view(start, len);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return true;
}

// The words of s between runs of spaces.
inline std::vector<std::string_view> split_words(std::string_view s) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && s[i] == ' ') ++i;
    size_t j = i;
    while (j < s.size() && s[j] != ' ') ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

// Parses a decimal number ("-12.345", "1e-3", "+7."). Returns false when s is not one.
// The fast path handles what PDB and mmCIF files hold (no exponent); the rest goes to
// strtod on a small copy.
bool parse_float(std::string_view s, float& out);
bool parse_int(std::string_view s, int& out);

// Decimal text for the writers, without locale or allocation: an integer, and the shortest
// fixed-point text with at least `min_decimals` decimals that reads back as the same float
// (PDB's 3-decimal coordinates come out as they went in).
void append_int(std::string& out, int64_t v);
void append_float(std::string& out, float v, int min_decimals);

// Hybrid-36 (wwPDB): a field of width w holds decimal up to 10^w - 1, then "A000".."ZZZZ"
// (upper-case base 36 starting at 10^w), then "a000".."zzzz". decode: false when the field
// is none of these. encode: right-justified in `width` characters; false when the value
// does not fit (below -10^(w-1) + 1 or past the lower-case range).
bool decode_hybrid36(std::string_view field, int width, int& out);
bool encode_hybrid36(int value, int width, std::string& out);

inline bool is_digit(char c) {
  return static_cast<unsigned char>(c - '0') < 10;
}

// [+-] digits [. digits] [e|E [+-] digits], at least one mantissa digit: what parse_float
// accepts (no hex floats, inf, nan).
bool is_decimal(std::string_view s);

// The largest coordinate magnitude a reader takes (Angstrom): a structure is at most some
// thousands of Angstrom across (PDB's columns hold -999.999 to 9999.999); 3.4e38 is a float
// but no position, and would break the bond grid's arithmetic.
inline constexpr float kMaxCoordinate = 1e6f;
inline bool is_coordinate(float v) {
  return v >= -kMaxCoordinate && v <= kMaxCoordinate;
}
// "expected x within 1e6 A of the origin, found '3.4e38'" (`what`: "x", "Cartn_x", ...).
std::string far_coordinate(const char* what, std::string_view text);

// A fixed-column PDB number as printf("%W.Df") writes it (x, y, z are %8.3f, occupancy and
// tempFactor %6.2f): right-justified, blanks, an optional '-', digits, '.', exactly D
// digits, filling the field. Read as an integer mantissa over 10^D: both are exact doubles,
// so the quotient is the correctly rounded double, the same value strtod gives, and the
// float from it equals float(strtod(field)). Anything else (short fields, '+', exponents,
// other widths) goes to parse_float, which accepts the same texts as before.
template <size_t W, size_t D>
inline bool parse_fixed(std::string_view s, float& out) {
  static_assert(W > D + 1 && D >= 1 && D <= 4 && W <= 10);  // W - 1 digits fit in uint32
  constexpr size_t dot = W - D - 1;
  if (s.size() != W || s[dot] != '.') return parse_float(s, out);
  const char* p = s.data();
  size_t i = 0;
  while (i < dot && p[i] == ' ') ++i;
  bool negative = i < dot && p[i] == '-';
  i += negative;
  if (i == dot) return parse_float(s, out);  // no integer digit ("  -.500")
  // Digits are checked all at once: any byte outside '0'..'9' sets a bit of `bad`.
  uint32_t mantissa = 0, bad = 0;
  for (; i < dot; ++i) {
    uint32_t d = static_cast<unsigned char>(p[i]) - uint32_t{'0'};
    bad |= d > 9;
    mantissa = mantissa * 10 + d;
  }
  for (size_t j = dot + 1; j < W; ++j) {
    uint32_t d = static_cast<unsigned char>(p[j]) - uint32_t{'0'};
    bad |= d > 9;
    mantissa = mantissa * 10 + d;
  }
  if (bad) return parse_float(s, out);
  constexpr double kScale = D == 1 ? 1e1 : D == 2 ? 1e2 : D == 3 ? 1e3 : 1e4;
  double v = static_cast<double>(mantissa) / kScale;
  out = static_cast<float>(negative ? -v : v);
  return true;
}

// A right-justified decimal integer field (PDB serial, resSeq): blanks, optional '-',
// digits, blanks. Returns false for anything else (hybrid-36, '+'), which the caller then
// decodes the general way; an all-blank field is false too.
inline bool parse_fixed_int(std::string_view s, int& out) {
  const char* p = s.data();
  size_t i = 0, n = s.size();
  while (i < n && p[i] == ' ') ++i;
  while (n > i && p[n - 1] == ' ') --n;
  bool negative = i < n && p[i] == '-';
  i += negative;
  if (i == n || n - i > 9) return false;
  uint32_t v = 0, bad = 0;
  for (; i < n; ++i) {
    uint32_t d = static_cast<unsigned char>(p[i]) - uint32_t{'0'};
    bad |= d > 9;
    v = v * 10 + d;
  }
  if (bad) return false;
  out = negative ? -static_cast<int>(v) : static_cast<int>(v);
  return true;
}

// Accepts 1..N characters; longer names are an error so that nothing is cut silently.
template <size_t N>
bool fits(std::string_view s) {
  return s.size() < N;
}

// A bond stated by file serials (PDB CONECT); resolved in every kept model where both
// serials exist, after altloc selection.
struct PendingBond {
  int32_t serial_a, serial_b;
  BondSource source;
  BondOrder order = BondOrder::Single;
  int32_t line = 0;  // PDB CONECT: the record's line; its length is checked (conect_limit)
};

// The longest bond a CONECT record may state between two elements: the covalent radii
// (Cordero) plus 1 A, 1.5 A where one is a metal (wwPDB's metal links reach 3.1 A for Mg-O,
// allowed 3.57 A), so that a misread serial (46.8 A) is caught. C-C 2.52 A, C-O 2.42 A.
float conect_limit(ElementId a, ElementId b);

// Adds "file:line: message" (line 0: "file: message") to mol.warnings; past kMaxWarnings
// one last "more warnings, not shown".
void warn(Molecule& mol, int line, const std::string& message);
// "bytes that are not UTF-8 (0xC5 at column 30) read as Latin-1", or about controls: the
// warning for text that is not is_xml_text (base/utf8.h).
std::string not_utf8_warning(std::string_view text);

class Builder {
 public:
  Builder(Molecule& mol, const ReadOptions& options) : mol_(mol), options_(options) {}

  // Returns false when atoms of this model are to be skipped.
  bool begin_model(int number);
  void end_model();
  // True when the reader should stop (the first model is complete and only it is wanted).
  bool done() const { return done_; }
  bool wanted() const { return in_wanted_model_; }
  // A TER record: the next atom starts a new chain entry even with the same chain name.
  void chain_break() { force_new_chain_ = true; }

  // Adds an atom; the atom's residue field is set here. chain_key (mmCIF label_asym_id)
  // starts a new chain entry when it changes; segid (PDB columns 73-76, up to 4 characters,
  // longer is cut) is part of the residue's identity.
  void add_atom(const Atom& atom, std::string_view chain, std::string_view resname, int seqnum,
                char icode, std::string_view chain_key = {}, std::string_view segid = {});

  // Finishes: altloc selection, hierarchy ranges, remaps kept records and pending bonds.
  void finish(const std::vector<PendingBond>& pending = {});

 private:
  void select_altlocs();

  Molecule& mol_;
  ReadOptions options_;
  bool in_wanted_model_ = true;
  bool done_ = false;
  bool have_model_ = false;
  bool force_new_chain_ = true;
  int models_seen_ = 0;
  std::string last_chain_key_;
};

// Every reader's answer to a file without atoms: throws ParseError "expected WHAT, found
// none" at line 1 of `name`, with `hint` (what the file seems to be instead) when not empty.
[[noreturn]] void no_atoms(const std::string& name, const std::string& what,
                           const std::string& hint = {});
// What the bytes look like when they are not the format named: "" or a short phrase
// ("a CIF file (data_ block)", "not text").
std::string what_it_looks_like(std::string_view bytes);

// A bond stated between named atoms of residues (PDB LINK, mmCIF _struct_conn); views into
// the input, which must outlive resolve_links.
struct StatedLink {
  std::string_view chain[2], icode[2], atom[2], alt[2];
  int seq[2] = {0, 0};
};
// Adds each link as a bond (source File) in every model that has both atoms, never between
// two different altlocs. Call after Builder::finish.
void resolve_links(Molecule& mol, const std::vector<StatedLink>& links);

// Fractional to Cartesian coordinates in place, by the PDB convention (a along x, b in the
// xy plane).
void fractional_to_cartesian(const Cell& cell, float& x, float& y, float& z);

// Maps (line offset) to line and column for messages: only computed on error.
SourceLocation locate(std::string_view bytes, size_t offset, const std::string& name);

}  // namespace sx3d::chem::detail

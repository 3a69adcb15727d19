// Internal to src/chem: what every reader shares. The Builder turns a stream of atoms (with
// their residue and chain keys) into the Molecule hierarchy, picks the model and the
// altloc, and resolves bonds that were stated by serial or by name; the number helpers
// parse fixed-column and free-format numbers without allocating.
#pragma once

#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "base/error.h"
#include "chem/molecule.h"

namespace sx3d::chem::detail {

inline bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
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
};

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

  // Adds an atom; the atom's residue field is set here.
  void add_atom(const Atom& atom, std::string_view chain, std::string_view resname, int seqnum,
                char icode, std::string_view segment = {});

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
  std::string last_segment_;
};

// Maps (line offset) to line and column for messages: only computed on error.
SourceLocation locate(std::string_view bytes, size_t offset, const std::string& name);

}  // namespace sx3d::chem::detail

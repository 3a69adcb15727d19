// MDL molfiles and SD files (BIOVIA CTfile formats): V2000 and V3000 connection tables.
// Each SD record (ended by $$$$) is a model, numbered from 1, of one residue UNL in chain A,
// its atoms named by element and count (C1, C2, O1) as Open Babel names them. The file's
// bonds are its bonds (source File, orders 1-3 and aromatic 4; the query types 5-8 read as
// single). Charges from the atom block, superseded by M  CHG lines as the format says. Lines
// the model has no place for (SD data items, M  ISO/RAD and other properties) are kept
// records, written back by the CML writer; V3000 blocks other than atoms and bonds (SGROUP,
// COLLECTION) and the atom block's stereo and mass columns are read past.
#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "chem/builder.h"

namespace sx3d::chem {
namespace {

using detail::trim;

class SdfReader {
 public:
  SdfReader(std::string_view bytes, const std::string& name, Molecule& mol,
            const ReadOptions& options)
      : bytes_(bytes), name_(name), mol_(mol), builder_(mol, options) {}

  void run() {
    int record = 0;
    while (!builder_.done() && skip_blank_records()) {
      ++record;
      bool wanted = builder_.begin_model(record);
      read_record(record, wanted);
      builder_.end_model();
    }
    if (record == 0) line_no_ = 1;
    if (record == 0)
      fail(1, "expected a molfile: a name line, two header lines, then the counts line");
    if (atoms_read_ == 0)
      detail::no_atoms(
          name_, "atoms in the molfile's atom block",
          record == 1 ? "its counts line says 0" : "every record's counts line says 0");
    builder_.finish(pending_);
    mol_.format = Format::Sdf;
    mol_.models_in_file = size_t(record) + records_after(pos_);
  }

  // Records left unread once the wanted ones are in: each ends with a $$$$ line, the last
  // one may lack it.
  size_t records_after(size_t from) const {
    std::string_view rest = bytes_.substr(std::min(from, bytes_.size()));
    size_t n = 0, at = 0;
    for (size_t k = rest.find("$$$$"); k != std::string_view::npos; k = rest.find("$$$$", at)) {
      if (rest.substr(at, k - at).find_first_not_of(" \t\r\n") != std::string_view::npos) ++n;
      at = k + 4;
    }
    if (rest.substr(std::min(at, rest.size())).find_first_not_of(" \t\r\n") !=
        std::string_view::npos)
      ++n;
    return n;
  }

 private:
  [[noreturn]] void fail(int column, const std::string& message) {
    throw ParseError(SourceLocation{name_, line_no_, column}, message);
  }

  // The next line without its line break; false at the end of the input.
  bool next_line(std::string_view& line) {
    if (!detail::next_line(bytes_, pos_, line)) return false;
    ++line_no_;
    return true;
  }
  std::string_view require_line(const char* what) {
    std::string_view line;
    if (!next_line(line)) {
      ++line_no_;  // the line that is missing
      fail(1, std::string("the file ends before ") + what);
    }
    return line;
  }

  // True when another record follows (trailing blank lines end the file).
  bool skip_blank_records() {
    size_t p = pos_;
    while (p < bytes_.size() && detail::is_blank(bytes_[p])) ++p;
    return p < bytes_.size();
  }

  float number(std::string_view line, size_t begin, size_t end, const char* what) {
    std::string_view f =
        line.size() > begin ? trim(line.substr(begin, end - begin)) : std::string_view();
    float v = 0;
    if (!detail::parse_float(f, v))
      fail(int(begin) + 1, std::string("expected the ") + what + " (columns " +
                               std::to_string(begin + 1) + "-" + std::to_string(end) +
                               "), found '" + std::string(f) + "'");
    if (!detail::is_coordinate(v)) fail(int(begin) + 1, detail::far_coordinate(what, f));
    return v;
  }
  int integer(std::string_view field, int column, const char* what) {
    int v = 0;
    std::string_view f = trim(field);
    if (!detail::parse_int(f, v))
      fail(column, std::string("expected ") + what + ", found '" + std::string(f) + "'");
    return v;
  }

  void read_record(int record, bool wanted) {
    std::string_view title = require_line("the molecule's name line");
    if (record == 1 && mol_.title.empty()) mol_.title = std::string(trim(title));
    require_line("the program line");
    require_line("the comment line");
    std::string_view counts = require_line("the counts line");
    if (counts.find("V3000") != std::string_view::npos) {
      read_v3000(wanted);
    } else {
      if (counts.size() < 6)
        fail(1, "expected the counts line: atoms in columns 1-3, bonds in 4-6, V2000 or V3000");
      int atoms = integer(counts.substr(0, 3), 1, "the atom count (columns 1-3)");
      int bonds = integer(counts.substr(3, 3), 4, "the bond count (columns 4-6)");
      if (atoms < 0 || bonds < 0) fail(1, "the counts line has a negative count");
      read_v2000(atoms, bonds, wanted);
    }
    // Properties past the table and the SD data items, up to the record's end.
    std::string_view line;
    while (next_line(line)) {
      if (line.substr(0, 4) == "$$$$") return;
      if (wanted) keep(line);
    }
  }

  // A line the model does not interpret (an SD data item, a property such as M  ISO), kept
  // verbatim with the atoms read before it, so that CML carries it (sx:records).
  void keep(std::string_view line) {
    KeptRecord k;
    k.offset = static_cast<uint32_t>(mol_.kept_text.size());
    k.length = static_cast<uint32_t>(line.size());
    k.atoms_before = static_cast<uint32_t>(mol_.atoms.size());
    mol_.kept_text.append(line);
    mol_.kept.push_back(k);
  }

  // Serials run on across records: bonds are resolved by serial within every model that has
  // both, so each record's atoms must have serials of their own.
  void begin_atoms() {
    std::memset(element_counts_, 0, sizeof element_counts_);
    first_atom_ = mol_.atoms.size();
    first_serial_ = next_serial_;
  }

  void add(float x, float y, float z, std::string_view symbol, int charge, int serial,
           bool wanted) {
    ++atoms_read_;
    if (!wanted) return;
    Atom a;
    a.x = x, a.y = y, a.z = z;
    a.element = element_from_symbol(symbol);
    a.charge = static_cast<int8_t>(charge);
    a.serial = first_serial_ + serial - 1;
    next_serial_ = std::max(next_serial_, a.serial + 1);
    a.flags = kHetatm;
    std::string label(element_info(a.element).symbol);
    if (a.element == kUnknownElement) label = std::string(symbol.substr(0, 3));
    label += std::to_string(++element_counts_[a.element]);
    set_name(a.name, label.substr(0, sizeof a.name - 1));
    builder_.add_atom(a, "A", "UNL", 1, '\0');
  }

  void bond(int a, int b, int type, int atoms, int column, bool wanted) {
    if (a < 1 || a > atoms || b < 1 || b > atoms)
      fail(column, "the bond joins atom " + std::to_string(a) + " and atom " + std::to_string(b) +
                       ", but the table has atoms 1 to " + std::to_string(atoms));
    if (a == b) fail(column, "the bond joins atom " + std::to_string(a) + " to itself");
    if (!wanted) return;
    BondOrder order = type == 2   ? BondOrder::Double
                      : type == 3 ? BondOrder::Triple
                      : type == 4 ? BondOrder::Aromatic
                                  : BondOrder::Single;
    pending_.push_back({first_serial_ + a - 1, first_serial_ + b - 1, BondSource::File, order});
  }

  void read_v2000(int atoms, int bonds, bool wanted) {
    begin_atoms();
    for (int i = 1; i <= atoms; ++i) {
      std::string_view line = require_line("the last atom of the atom block");
      if (line.size() < 34)
        fail(int(line.size()) + 1,
             "expected an atom line: x, y, z in columns 1-30, the symbol in 32-34");
      float x = number(line, 0, 10, "x coordinate");
      float y = number(line, 10, 20, "y coordinate");
      float z = number(line, 20, 30, "z coordinate");
      std::string_view symbol = trim(line.substr(31, 3));
      // Charge codes of columns 37-39: 1..3 are +3..+1, 5..7 are -1..-3 (4: a radical).
      int code =
          line.size() >= 39 ? integer(line.substr(36, 3), 37, "a charge code (columns 37-39)") : 0;
      int charge = code >= 1 && code <= 3 ? 4 - code : code >= 5 && code <= 7 ? 4 - code : 0;
      add(x, y, z, symbol, charge, i, wanted);
    }
    for (int i = 0; i < bonds; ++i) {
      std::string_view line = require_line("the last bond of the bond block");
      if (line.size() < 9)
        fail(int(line.size()) + 1, "expected a bond line: two atoms and a type in columns 1-9");
      int a = integer(line.substr(0, 3), 1, "the first atom of the bond (columns 1-3)");
      int b = integer(line.substr(3, 3), 4, "the second atom of the bond (columns 4-6)");
      int type = integer(line.substr(6, 3), 7, "the bond type (columns 7-9)");
      bond(a, b, type, atoms, 1, wanted);
    }
    // Properties: M  CHG supersedes every charge of the atom block; M  END ends them.
    bool charges_reset = false;
    for (;;) {
      size_t before = pos_;
      int line_before = line_no_;
      std::string_view line;
      if (!next_line(line)) return;
      if (line.substr(0, 6) == "M  END") return;
      if (line.substr(0, 4) == "$$$$" || line.substr(0, 1) == ">") {  // no M  END: data or next
        pos_ = before;
        line_no_ = line_before;
        return;
      }
      if (line.substr(0, 6) != "M  CHG") {
        if (wanted) keep(line);
        continue;
      }
      if (wanted) {
        if (!charges_reset)
          for (size_t k = first_atom_; k < mol_.atoms.size(); ++k) mol_.atoms[k].charge = 0;
        charges_reset = true;
        int n = integer(line.substr(6, 3), 7, "the number of charges (columns 7-9)");
        for (int k = 0; k < n; ++k) {
          size_t at = 9 + size_t(k) * 8;
          int atom =
              integer(line.substr(std::min(at, line.size()), 4), int(at) + 1, "an atom number");
          int charge =
              integer(line.substr(std::min(at + 4, line.size()), 4), int(at) + 5, "a charge");
          if (atom < 1 || atom > atoms)
            fail(int(at) + 1, "M  CHG names atom " + std::to_string(atom) +
                                  ", but the table has atoms 1 to " + std::to_string(atoms));
          mol_.atoms[first_atom_ + size_t(atom) - 1].charge = static_cast<int8_t>(charge);
        }
      }
    }
  }

  // One logical "M  V30" line: continuation lines (ending in '-') joined.
  std::string v30_line(const char* what) {
    std::string out;
    for (;;) {
      std::string_view line = require_line(what);
      if (line.substr(0, 7) != "M  V30 ")
        fail(1, std::string("expected an 'M  V30 ' line in ") + what);
      line.remove_prefix(7);
      if (!line.empty() && line.back() == '-') {
        line.remove_suffix(1);
        out.append(line);
        continue;
      }
      out.append(line);
      return out;
    }
  }

  void read_v3000(bool wanted) {
    begin_atoms();
    std::vector<int> index_of_id;  // V3000 atom index -> position in the table, 1-based
    int atoms = 0;
    for (;;) {
      std::string line = v30_line("the V3000 connection table");
      std::vector<std::string_view> w = detail::split_words(line);
      if (w.empty()) continue;
      if (w[0] == "END" && w.size() > 1 && w[1] == "CTAB") break;
      if (w[0] == "BEGIN" && w.size() > 1 && w[1] == "CTAB") continue;
      if (w[0] == "BEGIN" && w.size() > 1 && w[1] == "ATOM") {
        for (;;) {
          std::string a = v30_line("the V3000 atom block");
          std::vector<std::string_view> f = detail::split_words(a);
          if (f.size() >= 2 && f[0] == "END" && f[1] == "ATOM") break;
          if (f.size() < 5) fail(8, "expected a V3000 atom: index, type, x, y, z");
          int id = integer(f[0], 8, "an atom index");
          float x = 0, y = 0, z = 0;
          if (!detail::parse_float(f[2], x) || !detail::parse_float(f[3], y) ||
              !detail::parse_float(f[4], z))
            fail(8, "expected the atom's x, y and z after its type");
          if (!detail::is_coordinate(x) || !detail::is_coordinate(y) || !detail::is_coordinate(z))
            fail(8, detail::far_coordinate("the atom's x, y and z", a));
          int charge = 0;
          for (size_t k = 5; k < f.size(); ++k)
            if (f[k].substr(0, 4) == "CHG=")
              charge = integer(f[k].substr(4), 8, "a charge after CHG=");
          // The index sizes a table: no more than the file's bytes (an atom line is longer).
          if (id < 1 || id > 10000000 || size_t(id) > bytes_.size())
            fail(8, "atom index " + std::to_string(id) + " is out of range");
          if (size_t(id) >= index_of_id.size()) index_of_id.resize(size_t(id) + 1, 0);
          index_of_id[size_t(id)] = ++atoms;
          add(x, y, z, f[1], charge, atoms, wanted);
        }
      } else if (w[0] == "BEGIN" && w.size() > 1 && w[1] == "BOND") {
        for (;;) {
          std::string b = v30_line("the V3000 bond block");
          std::vector<std::string_view> f = detail::split_words(b);
          if (f.size() >= 2 && f[0] == "END" && f[1] == "BOND") break;
          if (f.size() < 4) fail(8, "expected a V3000 bond: index, type, atom, atom");
          int type = integer(f[1], 8, "a bond type");
          int a = integer(f[2], 8, "the bond's first atom");
          int c = integer(f[3], 8, "the bond's second atom");
          auto table = [&](int id) {
            return id > 0 && size_t(id) < index_of_id.size() ? index_of_id[size_t(id)] : 0;
          };
          bond(table(a) ? table(a) : -a, table(c) ? table(c) : -c, type, atoms, 8, wanted);
        }
      } else if (w[0] == "BEGIN") {  // SGROUP, COLLECTION, 3D, ...: read past
        std::string block(w.size() > 1 ? w[1] : std::string_view());
        for (;;) {
          std::string inner = v30_line("a V3000 block");  // the words point into it
          std::vector<std::string_view> f = detail::split_words(inner);
          if (f.size() >= 2 && f[0] == "END" && f[1] == block) break;
        }
      }
    }
  }

  std::string_view bytes_;
  const std::string& name_;
  Molecule& mol_;
  detail::Builder builder_;
  std::vector<detail::PendingBond> pending_;
  size_t pos_ = 0;
  int line_no_ = 0;
  size_t first_atom_ = 0;
  int first_serial_ = 1, next_serial_ = 1;
  int element_counts_[kElementCount] = {};
  size_t atoms_read_ = 0;
};

}  // namespace

Molecule read_sdf(std::string_view bytes, const std::string& name, const ReadOptions& options) {
  Molecule mol;
  mol.name = name;
  SdfReader(bytes, name, mol, options).run();
  return mol;
}

}  // namespace sx3d::chem

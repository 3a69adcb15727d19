// PDB reader by the wwPDB format 3.3 column layout.
//
// Columns (1-based) of ATOM/HETATM: serial 7-11 (hybrid-36 past 99,999), name 13-16,
// altLoc 17, resName 18-20 (21 too: some programs write 4-letter names), chainID 22,
// resSeq 23-26 (hybrid-36 past 9,999), iCode 27, x 31-38, y 39-46, z 47-54, occupancy 55-60,
// tempFactor 61-66, element 77-78, charge 79-80. Lines may stop after z.
//
// Open Babel writes serials past 99,999 as six plain digits with "%5d", which pushes every
// later column one to the right (gemmi and Open Babel then read wrong coordinates). Such a
// line is recognised by its digits running into column 12 and its decimal points sitting
// one (or two) columns late; it is read with that shift. Its CONECT records run together
// ("CONECT10000010000199999": 100000 bonded to 100001 and 99999): in such a file they are
// split into fields of 5 to 7 digits (or a blank-padded 5), and the one split whose serials
// all exist and whose bonds all have a bond's length is taken; a record with none or several
// is read past with a warning naming its line. Every CONECT bond longer than conect_limit
// (covalent radii + 1 A) is not made, with a warning.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "base/utf8.h"
#include "chem/builder.h"
#include "chem/molecule.h"

namespace sx3d::chem {
namespace {

using detail::trim;

using detail::decode_hybrid36;

bool is_letter(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}
using detail::is_digit;

// A serial or resSeq field: plain decimal fast, hybrid-36 and the rest the general way.
inline bool decode_serial(std::string_view field, int width, int& out) {
  return detail::parse_fixed_int(field, out) || decode_hybrid36(field, width, out);
}

// The element when columns 77-78 are blank, from the 4-column name field as the format
// describes: the symbol is right-justified in columns 13-14, so a name starting in column
// 14 (or with a digit in 13, old "1HB2" style) is a one-letter element.
ElementId element_from_name(std::string_view name4, bool hetatm) {
  char c13 = name4.size() > 0 ? name4[0] : ' ';
  char c14 = name4.size() > 1 ? name4[1] : ' ';
  if (c13 == ' ' || is_digit(c13)) {
    if (is_digit(c13) && (c14 == 'H' || c14 == 'D')) return c14 == 'H' ? kHydrogen : kDeuterium;
    return element_from_symbol(std::string_view(&c14, 1));
  }
  // Four-character names of standard residues starting with H are hydrogens (HG21, HD11):
  // mercury and hafnium do not occur in ATOM records.
  if (!hetatm && (c13 == 'H' || c13 == 'D')) return c13 == 'H' ? kHydrogen : kDeuterium;
  if (is_letter(c14)) {
    char two[2] = {c13, c14};
    ElementId id = element_from_symbol(std::string_view(two, 2));
    if (id != kUnknownElement) return id;
  }
  return element_from_symbol(std::string_view(&c13, 1));
}

// "2+", "+2", "1-", "-", "+", "0" (columns 79-80); false for anything else.
bool parse_charge(std::string_view charge, int8_t& out) {
  char d = 0, sign = 0;
  if (charge.size() == 2 && is_digit(charge[0]) && (charge[1] == '+' || charge[1] == '-')) {
    d = charge[0];
    sign = charge[1];
  } else if (charge.size() == 2 && is_digit(charge[1]) && (charge[0] == '+' || charge[0] == '-')) {
    d = charge[1];
    sign = charge[0];
  } else if (charge.size() == 1 && (charge[0] == '+' || charge[0] == '-')) {
    d = '1';
    sign = charge[0];
  } else if (charge.size() == 1 && charge[0] == '0') {
    d = '0';
    sign = '+';
  } else {
    return false;
  }
  out = static_cast<int8_t>(sign == '-' ? -(d - '0') : (d - '0'));
  return true;
}

constexpr size_t kReserveAtoms = size_t{1} << 20;

class PdbReader {
 public:
  PdbReader(std::string_view bytes, const std::string& name, const ReadOptions& options,
            Molecule& mol)
      : bytes_(bytes),
        name_(name),
        mol_(mol),
        builder_(mol, options),
        keep_source_(options.keep_source) {}

  void run() {
    size_t pos = 0;
    while (pos < bytes_.size()) pos = lines(pos);
    if (atom_records_ == 0)
      detail::no_atoms(name_, "ATOM or HETATM records", detail::what_it_looks_like(bytes_));
    resolve_wide_conects();
    builder_.finish(pending_);
    detail::resolve_links(mol_, links_);
  }

 private:
  // Up to 64k lines from pos; returns where it stopped. In chunks: a WebAssembly engine runs
  // a call in its baseline tier until it returns (see mmcif.cpp).
  [[gnu::noinline]] size_t lines(size_t pos) {
    std::string_view line;
    for (int n = 0; n < (1 << 16) && detail::next_line(bytes_, pos, line); ++n) {
      ++line_no_;
      if (line.empty()) continue;
      record(line);
    }
    return pos;
  }

  [[noreturn]] void fail(int column, const std::string& message) {
    throw ParseError(SourceLocation{name_, line_no_, column}, message);
  }

  template <size_t M>
  static bool is_record(std::string_view line, const char (&tag)[M]) {
    constexpr size_t n = M - 1;
    if (line.size() < n || std::memcmp(line.data(), tag, n) != 0) return false;
    for (size_t i = n; i < 6 && i < line.size(); ++i)
      if (line[i] != ' ') return false;
    return true;
  }

  void keep(std::string_view line) {
    if (!builder_.wanted() && in_model_) return;  // records of a model we skip
    std::string fixed;
    if (!is_xml_text(line)) [[unlikely]] {
      fixed = text(line);
      line = fixed;
    }
    KeptRecord k;
    k.offset = static_cast<uint32_t>(mol_.kept_text.size());
    k.length = static_cast<uint32_t>(line.size());
    k.atoms_before = static_cast<uint32_t>(mol_.atoms.size());
    mol_.kept_text.append(line);
    mol_.kept.push_back(k);
  }

  // A line that is not UTF-8 text: its other bytes as Latin-1, controls as U+FFFD (warned).
  // Binary bytes and no atom yet after kMaxBinaryLines such lines: not a PDB file, refused
  // before more is read (and kept).
  [[gnu::noinline]] std::string text(std::string_view line) {
    if (mol_.warnings.size() <= kMaxWarnings)
      detail::warn(mol_, line_no_, detail::not_utf8_warning(line));
    bool binary = false;
    for (char c : line)
      binary = binary || c == '\0' || (static_cast<unsigned char>(c) < 0x20 && c != '\t');
    if (binary && ++binary_lines_ > kMaxBinaryLines && atom_records_ == 0)
      throw ParseError(SourceLocation{name_, 1, 1},
                       "expected ATOM or HETATM records, found none in the first " +
                           std::to_string(line_no_) + " lines (the file is not text)");
    return to_xml_text(line);
  }
  static constexpr size_t kMaxBinaryLines = 1000;

  [[gnu::always_inline]] void record(std::string_view line) {
    char c0 = line[0];
    if (c0 == 'A' && is_record(line, "ATOM")) return atom(line, false);
    if (c0 == 'H' && is_record(line, "HETATM")) return atom(line, true);
    if (c0 == 'C' && is_record(line, "CONECT")) return conect(line);
    if (c0 == 'M' && is_record(line, "MODEL")) return model(line);
    if (c0 == 'L' && is_record(line, "LINK")) link(line);  // and kept
    if (c0 == 'E' && is_record(line, "ENDMDL")) {
      builder_.end_model();
      in_model_ = false;
      return;
    }
    if (c0 == 'T' && is_record(line, "TER")) {
      builder_.chain_break();
    } else if (c0 == 'H' && is_record(line, "HEADER")) {
      if (line.size() > 62) mol_.id_code = std::string(trim(line.substr(62, 4)));
    } else if (c0 == 'T' && is_record(line, "TITLE")) {
      std::string_view t = line.size() > 10 ? trim(line.substr(10)) : std::string_view();
      if (!mol_.title.empty() && !t.empty()) mol_.title += ' ';
      mol_.title += is_xml_text(t) ? std::string(t) : to_xml_text(t);  // warned by keep()
    } else if (c0 == 'C' && is_record(line, "CRYST1")) {
      cryst1(line);
    }
    keep(line);
  }

  std::string_view field(std::string_view line, size_t begin, size_t end) const {
    if (begin >= line.size()) return {};
    return line.substr(begin, end - begin);
  }

  // W, D: the field's printf format (%W.Df), for the exact fast path (builder.h).
  template <size_t W = 0, size_t D = 0>
  float number(std::string_view line, size_t begin, size_t end, const char* what, bool required,
               float fallback) {
    std::string_view f = field(line, begin, end);
    float v;
    if constexpr (W > 0) {
      if (detail::parse_fixed<W, D>(f, v)) [[likely]]
        return v;
    } else {
      if (detail::parse_float(f, v)) return v;
    }
    return not_a_number(f, begin, end, what, required, fallback);
  }

  // Blank optional fields and errors: out of line, so that number() stays small.
  [[gnu::noinline]] float not_a_number(std::string_view f, size_t begin, size_t end,
                                       const char* what, bool required, float fallback) {
    if (trim(f).empty() && !required) return fallback;
    fail(static_cast<int>(begin) + 1,
         std::string("expected a number for ") + what + " in columns " + std::to_string(begin + 1) +
             "-" + std::to_string(end) + ", found '" + std::string(trim(f)) + "'");
  }

  // How far Open Babel's six- or seven-digit serial pushed the columns (0 when it did not).
  static size_t serial_shift(std::string_view line) {
    if (line.size() > 34 && line[34] == '.') return 0;
    for (size_t k = 1; k <= 2; ++k) {
      if (line.size() <= 50 + k || line[34 + k] != '.' || line[42 + k] != '.' ||
          line[50 + k] != '.' || line[11 + k] != ' ')
        continue;
      bool digits = true;
      for (size_t i = 6; i < 11 + k; ++i) digits = digits && (is_digit(line[i]) || line[i] == ' ');
      if (digits && is_digit(line[10 + k])) return k;
    }
    return 0;
  }

  void atom(std::string_view line, bool hetatm) {
    if (++atom_records_ == 1) [[unlikely]] {
      // ATOM lines are 81 bytes with their newline: one allocation for typical files, up to
      // a million atoms (40 MB), once the first atom is seen: past that the vectors grow as
      // atoms come, and a large file of anything else takes no memory for atoms it lacks.
      size_t atoms = std::min<size_t>(bytes_.size() / 81, kReserveAtoms);
      mol_.atoms.reserve(atoms + 16);
      mol_.residues.reserve(atoms / 8 + 16);
    }
    if (!builder_.wanted() && in_model_) return;
    if (builder_.done()) return;  // past the one model wanted; CONECT may still follow
    if (line.size() < 54) {
      if (line.size() < 27 || trim(line.substr(30 < line.size() ? 30 : line.size())).empty())
        fail(static_cast<int>(line.size()) + 1,
             "expected x, y, z in columns 31-54 of this ATOM/HETATM record, the line ends at "
             "column " +
                 std::to_string(line.size()));
    }
    size_t k = serial_shift(line);
    if (k) [[unlikely]]
      wide_ = true;
    Atom a;
    int serial = 0;
    std::string_view serial_field = field(line, 6, 11 + k);
    if (!decode_serial(serial_field, 5, serial) && !trim(serial_field).empty())
      fail(7, "expected an atom serial number (decimal or hybrid-36) in columns 7-11, found '" +
                  std::string(trim(serial_field)) + "'");
    a.serial = serial;
    std::string_view name4 = field(line, 12 + k, 16 + k);
    std::string_view name = trim(name4);
    if (!name.empty() && name4[0] != ' ') a.flags |= kNameColumn13;
    set_name(a.name, name);
    char alt = line.size() > 16 + k ? line[16 + k] : ' ';
    a.altloc = alt == ' ' ? '\0' : alt;
    std::string_view resname = trim(field(line, 17 + k, 21 + k));
    char chain = line.size() > 21 + k ? line[21 + k] : ' ';
    int seqnum = 0;
    std::string_view seq_field = field(line, 22 + k, 26 + k);
    if (!decode_serial(seq_field, 4, seqnum) && !trim(seq_field).empty())
      fail(static_cast<int>(23 + k),
           "expected a residue number (decimal or hybrid-36) in columns 23-26, found '" +
               std::string(trim(seq_field)) + "'");
    char icode = line.size() > 26 + k ? line[26 + k] : ' ';
    a.x = number<8, 3>(line, 30 + k, 38 + k, "x", true, 0);
    a.y = number<8, 3>(line, 38 + k, 46 + k, "y", true, 0);
    a.z = number<8, 3>(line, 46 + k, 54 + k, "z", true, 0);
    // One test for the three (the fixed columns cannot exceed it; only the general parser can).
    if (std::max(std::max(std::fabs(a.x), std::fabs(a.y)), std::fabs(a.z)) > detail::kMaxCoordinate)
        [[unlikely]]
      far(line, k, a);
    a.occupancy = number<6, 2>(line, 54 + k, 60 + k, "occupancy", false, 1.0f);
    a.b_iso = number<6, 2>(line, 60 + k, 66 + k, "tempFactor", false, 0.0f);
    std::string_view segid = trim(field(line, 72 + k, 76 + k));
    std::string_view element = trim(field(line, 76 + k, 78 + k));
    std::string_view charge = trim(field(line, 78 + k, 80 + k));
    int8_t q = 0;
    if (!old_style_ && !charge.empty() && !parse_charge(charge, q)) [[unlikely]] {
      // Old-style files carry their ID and a line number in columns 73-80 ("1GDR  80"),
      // which the format lets programs ignore: digits there are no charge.
      std::string_view tail = field(line, 76 + k, 80 + k);
      bool line_number = true;
      for (char c : tail) line_number = line_number && (c == ' ' || is_digit(c));
      if (!line_number)
        fail(static_cast<int>(79 + k),
             "expected a charge like '2+' or '1-' in columns 79-80, found '" + std::string(charge) +
                 "'");
      old_style_ = true;
      detail::warn(mol_, line_no_,
                   "columns 73-80 hold '" + std::string(trim(field(line, 72 + k, 80 + k))) +
                       "', an old-style ID and line number, not a segID, element and charge: "
                       "they are ignored in this file");
    }
    if (old_style_) {
      segid = element = {};
      q = 0;
    }
    if (element.empty()) {
      a.element = kUnknownElement;
    } else if (element == std::string_view(last_symbol_, last_symbol_size_)) {
      a.element = last_element_;  // runs of one element: skip the table lookup
    } else {
      a.element = element_from_symbol(element);
      last_symbol_size_ = element.size();
      std::memcpy(last_symbol_, element.data(), element.size());
      last_element_ = a.element;
    }
    if (a.element == kUnknownElement) a.element = element_from_name(name4, hetatm);
    a.charge = q;
    if (hetatm) a.flags |= kHetatm;
    const size_t before = mol_.atoms.size();
    builder_.add_atom(a, std::string_view(&chain, chain == ' ' ? 0 : 1), resname, seqnum,
                      icode == ' ' ? '\0' : icode, {}, segid);
    // The builder passes over atoms outside any model it keeps (after an ENDMDL).
    if (keep_source_ && mol_.atoms.size() > before)
      mol_.atom_lines.push_back(static_cast<uint32_t>(line.data() - bytes_.data()));
  }

  [[gnu::noinline, noreturn]] void far(std::string_view line, size_t k, const Atom& a) {
    size_t c = !detail::is_coordinate(a.x) ? 0 : !detail::is_coordinate(a.y) ? 1 : 2;
    const char* what[] = {"x", "y", "z"};
    fail(static_cast<int>(31 + k + 8 * c),
         detail::far_coordinate(what[c], field(line, 30 + k + 8 * c, 38 + k + 8 * c)));
  }

  void conect(std::string_view line) {
    if (wide_) {
      wide_conects_.push_back({line_no_, line});
      return;
    }
    int from = 0;
    std::string_view f0 = field(line, 6, 11);
    bool fixed = decode_hybrid36(f0, 5, from);
    std::vector<int> to;
    if (fixed) {
      for (size_t c = 11; c < 31 && c < line.size(); c += 5) {
        std::string_view f = field(line, c, c + 5);
        if (trim(f).empty()) continue;
        int v;
        if (!decode_hybrid36(f, 5, v)) {
          fixed = false;
          break;
        }
        to.push_back(v);
      }
    }
    if (!fixed) {
      // Open Babel's wide serials: whitespace-separated numbers.
      to.clear();
      std::vector<int> values;
      size_t i = 6;
      while (i < line.size()) {
        while (i < line.size() && line[i] == ' ') ++i;
        size_t j = i;
        while (j < line.size() && line[j] != ' ') ++j;
        if (j > i) {
          int v;
          if (!detail::parse_int(line.substr(i, j - i), v))
            fail(static_cast<int>(i) + 1,
                 "expected atom serial numbers in this CONECT record, "
                 "found '" +
                     std::string(line.substr(i, j - i)) + "'");
          values.push_back(v);
        }
        i = j;
      }
      if (values.empty()) fail(7, "expected an atom serial number in columns 7-11 of CONECT");
      from = values[0];
      to.assign(values.begin() + 1, values.end());
    }
    for (int t : to) pending_.push_back({from, t, BondSource::Conect, BondOrder::Single, line_no_});
  }

  // The ways a CONECT record of a file with six-digit serials splits into "%5d" fields: a
  // blank-padded field of 5, or 5, 6 or 7 digits not starting with 0 (a 5-digit one is
  // 10000 or more: less would be padded). At most kMaxSplits.
  static constexpr size_t kMaxSplits = 256;
  static void splits(std::string_view s, size_t p, std::vector<int>& fields,
                     std::vector<std::vector<int>>& out) {
    if (out.size() >= kMaxSplits) return;
    if (p == s.size()) {
      if (fields.size() >= 2) out.push_back(fields);
      return;
    }
    if (fields.size() >= 8) return;
    if (s[p] == ' ') {
      if (p + 5 > s.size()) return;
      int v;
      if (!detail::parse_fixed_int(s.substr(p, 5), v) || s[p + 4] == ' ') return;
      fields.push_back(v);
      splits(s, p + 5, fields, out);
      fields.pop_back();
      return;
    }
    if (s[p] == '0') return;
    for (size_t w = 5; w <= 7 && p + w <= s.size(); ++w) {
      bool digits = true;
      int v = 0;
      for (size_t i = p; i < p + w; ++i) {
        digits = digits && is_digit(s[i]);
        v = v * 10 + (s[i] - '0');
      }
      if (!digits) break;
      fields.push_back(v);
      splits(s, p + w, fields, out);
      fields.pop_back();
    }
  }

  // The CONECT records of a file with six-digit serials, now that every atom is read.
  void resolve_wide_conects() {
    if (wide_conects_.empty()) return;
    std::vector<std::pair<int32_t, uint32_t>> by_serial;
    by_serial.reserve(mol_.atoms.size());
    for (uint32_t i = 0; i < mol_.atoms.size(); ++i)
      by_serial.emplace_back(mol_.atoms[i].serial, i);
    std::sort(by_serial.begin(), by_serial.end());
    auto find = [&](int32_t serial) -> const Atom* {
      auto it =
          std::lower_bound(by_serial.begin(), by_serial.end(), std::make_pair(serial, uint32_t(0)));
      return it == by_serial.end() || it->first != serial ? nullptr : &mol_.atoms[it->second];
    };
    std::vector<std::vector<int>> found;
    std::vector<int> fields;
    for (const auto& [line_no, line] : wide_conects_) {
      std::string_view rest = line.substr(6);
      while (!rest.empty() && detail::is_blank(rest.back())) rest.remove_suffix(1);
      found.clear();
      splits(rest, 0, fields, found);
      const std::vector<int>* valid = nullptr;
      const std::vector<int>* good = nullptr;
      size_t n_valid = 0, n_good = 0;
      for (const std::vector<int>& f : found) {
        const Atom* from = find(f[0]);
        bool exist = from != nullptr, near = true;
        for (size_t i = 1; i < f.size() && exist; ++i) {
          const Atom* to = find(f[i]);
          exist = to && to != from;
          if (!exist) break;
          float dx = from->x - to->x, dy = from->y - to->y, dz = from->z - to->z;
          near = near && std::sqrt(dx * dx + dy * dy + dz * dz) <=
                             detail::conect_limit(from->element, to->element);
        }
        if (!exist) continue;
        if (!valid || *valid != f) ++n_valid, valid = &f;
        if (near && (!good || *good != f)) ++n_good, good = &f;
      }
      const std::vector<int>* take = n_good == 1                   ? good
                                     : n_good == 0 && n_valid == 1 ? valid
                                                                   : nullptr;
      if (!take) {
        detail::warn(
            mol_, line_no,
            std::string("CONECT record with serials run together (six-digit serials "
                        "written as %5d) ") +
                (n_valid == 0 ? "names atoms this file does not have"
                              : "can be read in " + std::to_string(n_good > 1 ? n_good : n_valid) +
                                    " ways") +
                "; its bonds are not made");
        continue;
      }
      for (size_t i = 1; i < take->size(); ++i)
        pending_.push_back(
            {(*take)[0], (*take)[i], BondSource::Conect, BondOrder::Single, line_no});
    }
  }

  // LINK: a bond between named atoms (metal coordination, covalent links), as mmCIF's
  // _struct_conn; only within the asymmetric unit (both symmetry operators 1555 or blank).
  [[gnu::noinline]] void link(std::string_view line) {
    if (line.size() < 57) return;
    std::string_view sym1 = trim(field(line, 59, 65)), sym2 = trim(field(line, 66, 72));
    if ((!sym1.empty() && sym1 != "1555") || (!sym2.empty() && sym2 != "1555")) return;
    detail::StatedLink l;
    for (int k = 0; k < 2; ++k) {
      size_t o = k == 0 ? 0 : 30;
      l.atom[k] = trim(field(line, 12 + o, 16 + o));
      l.alt[k] = trim(field(line, 16 + o, 17 + o));
      l.chain[k] = trim(field(line, 21 + o, 22 + o));
      if (!decode_serial(field(line, 22 + o, 26 + o), 4, l.seq[k])) return;
      l.icode[k] = trim(field(line, 26 + o, 27 + o));
    }
    links_.push_back(l);
  }

  void model(std::string_view line) {
    int number = 0;
    std::string_view f = line.size() > 6 ? trim(line.substr(6)) : std::string_view();
    if (!detail::parse_int(f, number))
      fail(11, "expected a model serial number after MODEL, found '" + std::string(f) + "'");
    in_model_ = true;
    ++mol_.models_in_file;
    builder_.begin_model(number);
  }

  void cryst1(std::string_view line) {
    Cell& c = mol_.cell;
    c.a = number(line, 6, 15, "a", false, 0);
    c.b = number(line, 15, 24, "b", false, 0);
    c.c = number(line, 24, 33, "c", false, 0);
    c.alpha = number(line, 33, 40, "alpha", false, 90);
    c.beta = number(line, 40, 47, "beta", false, 90);
    c.gamma = number(line, 47, 54, "gamma", false, 90);
    set_name(c.space_group, trim(field(line, 55, 66)));
    c.present = c.a > 0 && c.b > 0 && c.c > 0;
  }

  std::string_view bytes_;
  const std::string& name_;
  Molecule& mol_;
  detail::Builder builder_;
  bool keep_source_;
  std::vector<detail::PendingBond> pending_;
  std::vector<std::pair<int, std::string_view>> wide_conects_;
  std::vector<detail::StatedLink> links_;  // line number, record
  int line_no_ = 0;
  bool in_model_ = false;
  bool wide_ = false;
  bool old_style_ = false;  // columns 73-80 hold an ID and line number: ignored
  size_t atom_records_ = 0;
  size_t binary_lines_ = 0;   // kept lines with control bytes   // an ATOM/HETATM record had Open
                              // Babel's six-digit serial
  char last_symbol_[2] = {};  // columns 77-78 of the previous atom, trimmed
  size_t last_symbol_size_ = 0;
  ElementId last_element_ = kUnknownElement;
};

}  // namespace

Molecule read_pdb(std::string_view bytes, const std::string& name, const ReadOptions& options) {
  Molecule mol;
  mol.name = name;
  mol.format = Format::Pdb;
  PdbReader(bytes, name, options, mol).run();
  if (options.keep_source) mol.source.assign(bytes);
  return mol;
}

}  // namespace sx3d::chem

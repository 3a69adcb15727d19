// mmCIF reader: a CIF 1.1 tokenizer (loops, 'single' and "double" quoted values,
// ;-delimited text fields, '.' and '?', # comments) and the categories the model uses:
// _atom_site, _cell, _symmetry, _entry, _struct, _struct_conn (covalent links and
// disulfides become bonds), _chem_comp_bond (component templates), _struct_conf (helices)
// and _struct_sheet_range (strands). Only the first data block is read. Nothing is copied:
// values are views into the input.
#include <algorithm>
#include <cstring>
#include <map>
#include <unordered_map>

#include "base/utf8.h"
#include "chem/builder.h"
#include "chem/molecule.h"

namespace sx3d::chem {
namespace {

enum class Tok { End, Tag, Value, Loop, Data, Save, Reserved };

struct Token {
  Tok kind = Tok::End;
  std::string_view text;  // for values: the content without quotes or semicolons
  size_t offset = 0;      // where the token starts in the input
  bool null = false;      // unquoted '.' or '?'
};

bool space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

bool iequals_prefix(std::string_view s, const char* prefix) {
  size_t n = std::strlen(prefix);
  if (s.size() < n) return false;
  for (size_t i = 0; i < n; ++i) {
    char c = s[i];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c + 32);
    if (c != prefix[i]) return false;
  }
  return true;
}

class Lexer {
 public:
  Lexer(std::string_view s, const std::string& name) : s_(s), name_(name) {}

  [[noreturn]] void fail(size_t offset, const std::string& message) const {
    throw ParseError(detail::locate(s_, offset, name_), message);
  }

  Token next() {
    const char* d = s_.data();
    const size_t n = s_.size();
    for (;;) {
      while (p_ < n && space(d[p_])) ++p_;
      if (p_ < n && d[p_] == '#') {
        const void* nl = std::memchr(d + p_, '\n', n - p_);
        p_ = nl ? static_cast<size_t>(static_cast<const char*>(nl) - d) : n;
        continue;
      }
      break;
    }
    Token t;
    t.offset = p_;
    if (p_ >= n) return t;
    char c = d[p_];
    if (c == ';' && (p_ == 0 || d[p_ - 1] == '\n' || d[p_ - 1] == '\r')) {
      // Text field: up to a line that starts with ';'.
      size_t q = p_ + 1;
      for (;;) {
        const void* nl = std::memchr(d + q, '\n', n - q);
        if (!nl) fail(t.offset, "expected a line starting with ';' to close this text field");
        q = static_cast<size_t>(static_cast<const char*>(nl) - d) + 1;
        if (q < n && d[q] == ';') break;
      }
      size_t end = q - 1;  // the '\n' before the closing ';'
      if (end > p_ + 1 && d[end - 1] == '\r') --end;
      t.kind = Tok::Value;
      t.text = s_.substr(p_ + 1, end - (p_ + 1));
      p_ = q + 1;
      return t;
    }
    if (c == '\'' || c == '"') {
      // A quote closes only when whitespace (or the end) follows it.
      size_t q = p_ + 1;
      for (;;) {
        if (q >= n || d[q] == '\n' || d[q] == '\r')
          fail(t.offset, std::string("expected a closing ") + c + " on the same line");
        if (d[q] == c && (q + 1 >= n || space(d[q + 1]))) break;
        ++q;
      }
      t.kind = Tok::Value;
      t.text = s_.substr(p_ + 1, q - p_ - 1);
      p_ = q + 1;
      return t;
    }
    size_t q = p_;
    while (q < n && !space(d[q])) ++q;
    t.text = s_.substr(p_, q - p_);
    p_ = q;
    if (c == '_') {
      t.kind = Tok::Tag;
    } else if ((c == 'l' || c == 'L') && iequals_prefix(t.text, "loop_") && t.text.size() == 5) {
      t.kind = Tok::Loop;
    } else if ((c == 'd' || c == 'D') && iequals_prefix(t.text, "data_")) {
      t.kind = Tok::Data;
    } else if ((c == 's' || c == 'S') && iequals_prefix(t.text, "save_")) {
      t.kind = Tok::Save;
    } else if ((c == 'g' || c == 'G') && iequals_prefix(t.text, "global_")) {
      t.kind = Tok::Reserved;
    } else if ((c == 's' || c == 'S') && iequals_prefix(t.text, "stop_")) {
      t.kind = Tok::Reserved;
    } else {
      t.kind = Tok::Value;
      t.null = t.text.size() == 1 && (c == '.' || c == '?');
    }
    return t;
  }

 private:
  std::string_view s_;
  const std::string& name_;
  size_t p_ = 0;
};

std::string_view category_of(std::string_view tag) {
  size_t dot = tag.find('.');
  return dot == std::string_view::npos ? tag : tag.substr(0, dot);
}

bool iequal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x + 32);
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y + 32);
    if (x != y) return false;
  }
  return true;
}

class MmcifReader {
 public:
  MmcifReader(std::string_view bytes, const std::string& name, const ReadOptions& options,
              Molecule& mol)
      : lex_(bytes, name),
        mol_(mol),
        builder_(mol, options),
        bytes_size_(bytes.size()),
        lex_name_(name),
        bytes_(bytes) {}

  void run() {
    // Rows are 80-130 bytes: reserve for the longer kind so that capacity stays near size.
    // At most a million atoms before any is read (see pdb.cpp).
    mol_.atoms.reserve(std::min<size_t>(bytes_size_ / 130, size_t{1} << 20) + 16);
    Token t = lex_.next();
    while (t.kind != Tok::End && t.kind != Tok::Data) {
      if (t.kind != Tok::Reserved)
        lex_.fail(t.offset, "expected a data_ block header, found '" + std::string(t.text) + "'");
      t = lex_.next();
    }
    if (t.kind == Tok::End) lex_.fail(t.offset, "expected a data_ block, found the end of input");
    t = lex_.next();
    while (t.kind != Tok::End && t.kind != Tok::Data) {
      switch (t.kind) {
        case Tok::Tag: {
          Token v = lex_.next();
          if (v.kind != Tok::Value)
            lex_.fail(v.offset, "expected a value for " + std::string(t.text));
          item(t.text, v);
          t = lex_.next();
          break;
        }
        case Tok::Loop:
          t = loop(t);
          break;
        case Tok::Save:
        case Tok::Reserved:
          t = lex_.next();
          break;
        default:
          lex_.fail(t.offset,
                    "expected a tag or loop_, found the value '" + std::string(t.text) + "'");
      }
    }
    if (!saw_atoms_) {
      // What kind of CIF it is instead, from the categories it has.
      std::string hint = saw_refln_            ? "a structure-factor file: its _refln loop lists "
                                                 "reflections, not atoms"
                         : saw_chem_comp_atom_ ? "a chemical component file: its atoms are "
                                                 "_chem_comp_atom, ideal coordinates not read"
                                               : "";
      detail::no_atoms(lex_name_, "an _atom_site loop in the first data block", hint);
    }
    if (atom_rows_ == 0) detail::no_atoms(lex_name_, "rows in the _atom_site loop");
    builder_.finish();
    if (small_fractional_) {
      const Cell& c = mol_.cell;
      if (!c.present)
        lex_.fail(0, "expected the cell (_cell_length_a, _b, _c) for the fractional coordinates");
      for (Atom& a : mol_.atoms) detail::fractional_to_cartesian(c, a.x, a.y, a.z);
    }
    if (symops_ > 1)
      detail::warn(mol_, 0,
                   "a small-molecule CIF: its asymmetric unit is read, the " +
                       std::to_string(symops_) + " symmetry operations of " +
                       std::string(mol_.cell.space_group[0] ? mol_.cell.space_group : "its group") +
                       " are not applied");
    resolve_conns();
    resolve_secondary();
  }

 private:
  void item(std::string_view tag, const Token& v) {
    if (v.null) return;
    Cell& c = mol_.cell;
    float f;
    auto number = [&](float& out) {
      if (!detail::parse_float(v.text, f))
        lex_.fail(v.offset, "expected a number for " + std::string(tag));
      out = f;
    };
    auto small = [&](float& out) {
      if (!detail::parse_float(without_su(v.text), f))
        lex_.fail(v.offset, "expected a number for " + std::string(tag));
      out = f;
    };
    if (iequal(tag, "_cell.length_a")) {
      number(c.a);
    } else if (iequal(tag, "_cell.length_b")) {
      number(c.b);
    } else if (iequal(tag, "_cell.length_c")) {
      number(c.c);
    } else if (iequal(tag, "_cell.angle_alpha")) {
      number(c.alpha);
    } else if (iequal(tag, "_cell.angle_beta")) {
      number(c.beta);
    } else if (iequal(tag, "_cell.angle_gamma")) {
      number(c.gamma);
    } else if (iequal(tag, "_cell_length_a")) {
      small(c.a);
    } else if (iequal(tag, "_cell_length_b")) {
      small(c.b);
    } else if (iequal(tag, "_cell_length_c")) {
      small(c.c);
    } else if (iequal(tag, "_cell_angle_alpha")) {
      small(c.alpha);
    } else if (iequal(tag, "_cell_angle_beta")) {
      small(c.beta);
    } else if (iequal(tag, "_cell_angle_gamma")) {
      small(c.gamma);
    } else if (iequal(tag, "_symmetry_space_group_name_H-M") ||
               iequal(tag, "_space_group_name_H-M_alt")) {
      set_name(c.space_group, detail::trim(v.text));
    } else if (iequal(tag, "_chemical_name_systematic") ||
               (iequal(tag, "_chemical_name_common") && mol_.title.empty())) {
      mol_.title = text(v, detail::trim(v.text));
    } else if (iequal(tag, "_symmetry.space_group_name_H-M")) {
      set_name(c.space_group, detail::trim(v.text));
    } else if (iequal(tag, "_entry.id")) {
      mol_.id_code = text(v, v.text);
    } else if (iequal(tag, "_struct.title")) {
      mol_.title = text(v, detail::trim(v.text));
    } else if (iequal(category_of(tag), "_atom_site")) {
      lex_.fail(v.offset, "expected _atom_site as a loop_, found a single item");
    } else if (iequal(category_of(tag), "_struct_conf")) {
      single_conf_.emplace_back(tag.substr(tag.find('.') + 1), v.text);
    } else if (iequal(category_of(tag), "_struct_sheet_range")) {
      single_sheet_.emplace_back(tag.substr(tag.find('.') + 1), v.text);
    }
    c.present = c.a > 0 && c.b > 0 && c.c > 0;
  }

  // A value as UTF-8: bytes that are not are Latin-1 characters, with a warning.
  std::string text(const Token& v, std::string_view s) {
    if (is_xml_text(s)) return std::string(s);
    detail::warn(mol_, detail::locate(bytes_, v.offset, lex_name_).line,
                 detail::not_utf8_warning(s));
    return to_xml_text(s);
  }

  enum LoopKind { kSkip, kAtoms, kConn, kCompBond, kConf, kSheetRange };

  // Up to kValuesPerCall values of a loop's rows, from t on; returns the token after them.
  // In chunks, not in one call for the whole loop: a WebAssembly engine (V8) runs a call in
  // its baseline tier until the call returns, even once the optimized code is ready, and the
  // _atom_site loop of a million atoms is one call of a second or more. Measured under node:
  // the first read of a 1M-atom file took as long as with --liftoff-only.
  [[gnu::noinline]] Token rows(Token t, const std::vector<std::string_view>& tags, LoopKind what,
                               size_t& column) {
    constexpr size_t kValuesPerCall = 1 << 16;
    for (size_t n = 0; n < kValuesPerCall && t.kind == Tok::Value; ++n) {
      if (what != kSkip) row_[column] = t;
      if (++column == tags.size()) {
        column = 0;
        if (what == kAtoms) atom_row();
        if (what == kConn) conn_row(tags);
        if (what == kCompBond) comp_bond_row(tags);
        if (what == kConf || what == kSheetRange) range_row(tags, what == kSheetRange);
      }
      t = lex_.next();
    }
    return t;
  }

  // Reads one loop; returns the token after it.
  Token loop(const Token& loop_token) {
    std::vector<std::string_view> tags;
    Token t = lex_.next();
    while (t.kind == Tok::Tag) {
      tags.push_back(t.text);
      t = lex_.next();
    }
    if (tags.empty()) lex_.fail(t.offset, "expected tags after loop_");
    std::string_view cat = category_of(tags[0]);
    // DDL1 (CIF 1.1 core, small-molecule files): tags without a '.', whose loops need not
    // keep to one category.
    const bool ddl1 = tags[0].find('.') == std::string_view::npos;
    for (std::string_view tag : tags)
      if (!ddl1 && !iequal(category_of(tag), cat))
        lex_.fail(loop_token.offset, "expected every tag of this loop in category " +
                                         std::string(cat) + ", found " + std::string(tag));
    if (ddl1) return small_loop(t, tags, loop_token.offset);
    LoopKind what = kSkip;
    if (iequal(cat, "_atom_site")) what = kAtoms;
    if (iequal(cat, "_struct_conn")) what = kConn;
    if (iequal(cat, "_chem_comp_bond")) what = kCompBond;
    if (iequal(cat, "_struct_conf")) what = kConf;
    if (iequal(cat, "_struct_sheet_range")) what = kSheetRange;
    saw_refln_ = saw_refln_ || iequal(cat, "_refln");
    saw_chem_comp_atom_ = saw_chem_comp_atom_ || iequal(cat, "_chem_comp_atom");
    if (what == kAtoms) {
      if (saw_atoms_) lex_.fail(loop_token.offset, "expected one _atom_site loop, found two");
      saw_atoms_ = true;
      setup_atom_columns(tags, loop_token.offset);
    }
    row_.assign(tags.size(), Token());
    size_t column = 0;
    while (t.kind == Tok::Value) t = rows(t, tags, what, column);
    if (column != 0)
      lex_.fail(t.offset, "expected " + std::to_string(tags.size()) +
                              " values per row in this loop of " + std::string(cat) +
                              ", the last row has " + std::to_string(column));
    return t;
  }

  // A loop of a small-molecule CIF (DDL1 names, as the COD writes them): the atom sites
  // (fractional or Cartesian), the symmetry operations (counted: the asymmetric unit is
  // read, with a warning that they were not applied); others are read past.
  Token small_loop(Token t, const std::vector<std::string_view>& tags, size_t offset) {
    auto find = [&](const char* name) {
      for (size_t i = 0; i < tags.size(); ++i)
        if (iequal(tags[i], name)) return static_cast<int>(i);
      return -1;
    };
    int fx = find("_atom_site_fract_x"), fy = find("_atom_site_fract_y"),
        fz = find("_atom_site_fract_z");
    int cx = find("_atom_site_Cartn_x"), cy = find("_atom_site_Cartn_y"),
        cz = find("_atom_site_Cartn_z");
    bool symops =
        find("_symmetry_equiv_pos_as_xyz") >= 0 || find("_space_group_symop_operation_xyz") >= 0;
    for (std::string_view tag : tags) saw_refln_ = saw_refln_ || iequals_prefix(tag, "_refln_");
    bool fractional = fx >= 0 && fy >= 0 && fz >= 0;
    bool atoms = fractional || (cx >= 0 && cy >= 0 && cz >= 0);
    if (atoms) {
      if (saw_atoms_) lex_.fail(offset, "expected one atom site loop, found two");
      saw_atoms_ = true;
      small_fractional_ = fractional;
    }
    int label = find("_atom_site_label"), type = find("_atom_site_type_symbol"),
        occ = find("_atom_site_occupancy"), u = find("_atom_site_U_iso_or_equiv"),
        b = find("_atom_site_B_iso_or_equiv");
    std::vector<Token> row(tags.size());
    size_t column = 0, rows = 0;
    int serial = 0;
    for (; t.kind == Tok::Value; t = lex_.next()) {
      row[column] = t;
      if (++column < tags.size()) continue;
      column = 0;
      ++rows;
      if (!atoms) continue;
      ++atom_rows_;
      if (!model_started_) {
        builder_.begin_model(1);
        model_started_ = true;
      }
      Atom a;
      a.serial = ++serial;
      a.flags = kHetatm;
      std::string_view name = label >= 0 && !row[label].null ? row[label].text : "";
      if (name.size() > 7)
        lex_.fail(row[label].offset,
                  "expected an _atom_site_label of at most 7 characters, found '" +
                      std::string(name) + "'");
      set_name(a.name, name);
      // "O2-", "Cu2+": the element is the letters before the charge; no type: the label's.
      std::string_view symbol = type >= 0 && !row[type].null ? row[type].text : name;
      size_t letters = 0;
      while (letters < symbol.size() && letters < 2 &&
             ((symbol[letters] | 32) >= 'a' && (symbol[letters] | 32) <= 'z'))
        ++letters;
      a.element = element_from_symbol(symbol.substr(0, letters));
      if (a.element == kUnknownElement && letters == 2)
        a.element = element_from_symbol(symbol.substr(0, 1));
      auto value = [&](int c, const char* what, bool required, float fallback) {
        if (c < 0 || row[c].null) {
          if (required)
            lex_.fail(row[c < 0 ? 0 : c].offset, std::string("expected a number for ") + what);
          return fallback;
        }
        float v;
        if (!detail::parse_float(without_su(row[c].text), v))
          lex_.fail(row[c].offset, std::string("expected a number for ") + what + ", found '" +
                                       std::string(row[c].text) + "'");
        return v;
      };
      a.x = value(fractional ? fx : cx, fractional ? "_atom_site_fract_x" : "_atom_site_Cartn_x",
                  true, 0);
      a.y = value(fractional ? fy : cy, fractional ? "_atom_site_fract_y" : "_atom_site_Cartn_y",
                  true, 0);
      a.z = value(fractional ? fz : cz, fractional ? "_atom_site_fract_z" : "_atom_site_Cartn_z",
                  true, 0);
      if (!detail::is_coordinate(a.x) || !detail::is_coordinate(a.y) || !detail::is_coordinate(a.z))
        lex_.fail(row[fractional ? fx : cx].offset,
                  detail::far_coordinate("the atom site", row[fractional ? fx : cx].text));
      a.occupancy = value(occ, "_atom_site_occupancy", false, 1);
      constexpr float k8pi2 = 78.9568352f;  // B = 8 pi^2 U
      a.b_iso = u >= 0 ? value(u, "_atom_site_U_iso_or_equiv", false, 0) * k8pi2
                       : value(b, "_atom_site_B_iso_or_equiv", false, 0);
      builder_.add_atom(a, "A", "UNL", 1, '\0');
    }
    if (column != 0)
      lex_.fail(t.offset, "expected " + std::to_string(tags.size()) +
                              " values per row in this loop, the last row has " +
                              std::to_string(column));
    if (symops) symops_ = rows;
    return t;
  }

  // "0.2345(3)": the value without its standard uncertainty.
  static std::string_view without_su(std::string_view v) {
    if (!v.empty() && v.back() == ')') {
      size_t open = v.rfind('(');
      if (open != std::string_view::npos && open > 0) return v.substr(0, open);
    }
    return v;
  }

  int col(const std::vector<std::string_view>& tags, const char* name) {
    for (size_t i = 0; i < tags.size(); ++i) {
      std::string_view field = tags[i].substr(tags[i].find('.') + 1);
      if (iequal(field, name)) return static_cast<int>(i);
    }
    return -1;
  }

  void setup_atom_columns(const std::vector<std::string_view>& tags, size_t offset) {
    c_group_ = col(tags, "group_PDB");
    c_id_ = col(tags, "id");
    c_type_ = col(tags, "type_symbol");
    c_name_ = col(tags, "auth_atom_id");
    if (c_name_ < 0) c_name_ = col(tags, "label_atom_id");
    c_alt_ = col(tags, "label_alt_id");
    c_comp_ = col(tags, "auth_comp_id");
    if (c_comp_ < 0) c_comp_ = col(tags, "label_comp_id");
    c_label_asym_ = col(tags, "label_asym_id");
    c_chain_ = col(tags, "auth_asym_id");
    chain_is_auth_ = c_chain_ >= 0;
    if (c_chain_ < 0) c_chain_ = c_label_asym_;
    c_seq_ = col(tags, "auth_seq_id");
    seq_is_auth_ = c_seq_ >= 0;
    if (c_seq_ < 0) c_seq_ = col(tags, "label_seq_id");
    c_icode_ = col(tags, "pdbx_PDB_ins_code");
    c_x_ = col(tags, "Cartn_x");
    c_y_ = col(tags, "Cartn_y");
    c_z_ = col(tags, "Cartn_z");
    c_occ_ = col(tags, "occupancy");
    c_b_ = col(tags, "B_iso_or_equiv");
    c_charge_ = col(tags, "pdbx_formal_charge");
    c_model_ = col(tags, "pdbx_PDB_model_num");
    const char* missing = c_x_ < 0      ? "Cartn_x"
                          : c_y_ < 0    ? "Cartn_y"
                          : c_z_ < 0    ? "Cartn_z"
                          : c_name_ < 0 ? "label_atom_id"
                                        : nullptr;
    if (missing)
      lex_.fail(offset, std::string("expected _atom_site.") + missing + " in the _atom_site loop");
  }

  std::string_view value(int c) const {
    if (c < 0 || row_[c].null) return {};
    return row_[c].text;
  }

  float number(int c, const char* what, bool required, float fallback) {
    if (c < 0 || row_[c].null) {
      if (required)
        lex_.fail(row_[c < 0 ? 0 : c].offset, std::string("expected a number for ") + what);
      return fallback;
    }
    float v;
    if (!detail::parse_float(row_[c].text, v))
      lex_.fail(row_[c].offset, std::string("expected a number for _atom_site.") + what +
                                    ", found '" + std::string(row_[c].text) + "'");
    return v;
  }

  template <size_t N>
  std::string_view checked_name(int c, const char* what) {
    std::string_view v = value(c);
    if (!detail::fits<N>(v))
      lex_.fail(row_[c].offset, std::string("expected ") + what + " of at most " +
                                    std::to_string(N - 1) + " characters, found '" +
                                    std::string(v) + "'");
    return v;
  }

  void atom_row() {
    ++atom_rows_;
    int model = 1;
    if (c_model_ >= 0 && !row_[c_model_].null && !detail::parse_int(row_[c_model_].text, model))
      lex_.fail(row_[c_model_].offset, "expected an integer model number, found '" +
                                           std::string(row_[c_model_].text) + "'");
    if (!model_started_ || model != current_model_) {
      builder_.begin_model(model);
      model_started_ = true;
      current_model_ = model;
    }
    if (!builder_.wanted()) return;
    Atom a;
    int serial = 0;
    if (c_id_ >= 0 && !row_[c_id_].null) detail::parse_int(row_[c_id_].text, serial);
    a.serial = serial;
    set_name(a.name, checked_name<8>(c_name_, "an atom name"));
    std::string_view alt = value(c_alt_);
    if (alt.size() > 1)
      lex_.fail(row_[c_alt_].offset,
                "expected a one-character label_alt_id, found '" + std::string(alt) + "'");
    a.altloc = alt.empty() ? '\0' : alt[0];
    a.x = number(c_x_, "Cartn_x", true, 0);
    a.y = number(c_y_, "Cartn_y", true, 0);
    a.z = number(c_z_, "Cartn_z", true, 0);
    if (!detail::is_coordinate(a.x) || !detail::is_coordinate(a.y) || !detail::is_coordinate(a.z))
        [[unlikely]] {
      int c = !detail::is_coordinate(a.x) ? c_x_ : !detail::is_coordinate(a.y) ? c_y_ : c_z_;
      const char* what = c == c_x_   ? "_atom_site.Cartn_x"
                         : c == c_y_ ? "_atom_site.Cartn_y"
                                     : "_atom_site.Cartn_z";
      lex_.fail(row_[c].offset, detail::far_coordinate(what, row_[c].text));
    }
    a.occupancy = number(c_occ_, "occupancy", false, 1);
    a.b_iso = number(c_b_, "B_iso_or_equiv", false, 0);
    std::string_view type = value(c_type_);
    a.element = element_from_symbol(type);
    if (a.element == kUnknownElement && type.empty()) {
      std::string_view n = a.name;
      a.element = element_from_symbol(n.substr(0, 1));
    }
    std::string_view charge = value(c_charge_);
    if (!charge.empty()) {
      int q;
      if (!detail::parse_int(charge, q) || q < -127 || q > 127)
        lex_.fail(row_[c_charge_].offset,
                  "expected an integer pdbx_formal_charge, found '" + std::string(charge) + "'");
      a.charge = static_cast<int8_t>(q);
    }
    std::string_view group = value(c_group_);
    if (group == "HETATM") a.flags |= kHetatm;
    int seq = 0;
    std::string_view seq_text = value(c_seq_);
    if (!seq_text.empty() && !detail::parse_int(seq_text, seq))
      lex_.fail(row_[c_seq_].offset,
                "expected an integer residue number, found '" + std::string(seq_text) + "'");
    std::string_view icode = value(c_icode_);
    builder_.add_atom(a, checked_name<8>(c_chain_, "a chain id"),
                      checked_name<8>(c_comp_, "a residue name"), seq,
                      icode.empty() ? '\0' : icode[0], value(c_label_asym_));
  }

  void conn_row(const std::vector<std::string_view>& tags) {
    auto get = [&](const char* name) -> std::string_view {
      int c = col(tags, name);
      return c < 0 || row_[c].null ? std::string_view() : row_[c].text;
    };
    std::string_view type = get("conn_type_id");
    // Metal coordination too: wwPDB writes CONECT records for metalc links in the PDB
    // format, so both formats of one entry give the same bonds (1LCD's Na-O).
    bool covalent =
        iequal(type, "disulf") || iequals_prefix(type, "covale") || iequal(type, "metalc");
    if (!covalent) return;
    std::string_view sym1 = get("ptnr1_symmetry"), sym2 = get("ptnr2_symmetry");
    if ((!sym1.empty() && sym1 != "1_555") || (!sym2.empty() && sym2 != "1_555")) return;
    detail::StatedLink c;
    const char* chain[2] = {"ptnr1_auth_asym_id", "ptnr2_auth_asym_id"};
    const char* seq[2] = {"ptnr1_auth_seq_id", "ptnr2_auth_seq_id"};
    const char* icode[2] = {"pdbx_ptnr1_PDB_ins_code", "pdbx_ptnr2_PDB_ins_code"};
    const char* atom[2] = {"ptnr1_label_atom_id", "ptnr2_label_atom_id"};
    const char* alt[2] = {"pdbx_ptnr1_label_alt_id", "pdbx_ptnr2_label_alt_id"};
    for (int k = 0; k < 2; ++k) {
      c.chain[k] = get(chain[k]);
      detail::parse_int(get(seq[k]), c.seq[k]);
      c.icode[k] = get(icode[k]);
      c.atom[k] = get(atom[k]);
      c.alt[k] = get(alt[k]);
    }
    conns_.push_back(c);
  }

  void comp_bond_row(const std::vector<std::string_view>& tags) {
    auto get = [&](const char* name) -> std::string_view {
      int c = col(tags, name);
      return c < 0 || row_[c].null ? std::string_view() : row_[c].text;
    };
    ComponentBond b;
    std::string_view comp = get("comp_id"), a1 = get("atom_id_1"), a2 = get("atom_id_2");
    if (comp.empty() || a1.empty() || a2.empty() || comp.size() > 7 || a1.size() > 7 ||
        a2.size() > 7)
      return;
    set_name(b.component, comp);
    set_name(b.atom1, a1);
    set_name(b.atom2, a2);
    std::string_view order = get("value_order");
    if (iequal(order, "doub")) b.order = BondOrder::Double;
    if (iequal(order, "trip")) b.order = BondOrder::Triple;
    if (iequal(order, "arom") || get("pdbx_aromatic_flag") == "Y") b.order = BondOrder::Aromatic;
    mol_.component_bonds.push_back(b);
  }

  // A helix (_struct_conf, conf_type_id HELX*: HELX_P as wwPDB writes it, HELX_RH_AL_P and
  // the like as DSSP's mmCIF output does; TURN_P, STRN, BEND are not helices) or a strand
  // (_struct_sheet_range), with both its auth_ and label_ residue names: which ones name our
  // residues is known once _atom_site has been read (it may come after).
  struct RangeRow {
    std::string_view auth_asym[2], auth_seq[2], label_asym[2], label_seq[2], icode[2];
    std::string_view helix_class, type;
    bool strand = false;
  };

  template <typename Get>
  void add_range(Get get, bool strand) {
    RangeRow r;
    r.strand = strand;
    if (!strand) {
      r.type = get("conf_type_id");
      if (!iequals_prefix(r.type, "helx")) return;
      r.helix_class = get("pdbx_PDB_helix_class");
    }
    const char* end[2] = {"beg", "end"};
    for (int k = 0; k < 2; ++k) {
      std::string e = end[k];
      r.auth_asym[k] = get((e + "_auth_asym_id").c_str());
      r.auth_seq[k] = get((e + "_auth_seq_id").c_str());
      r.label_asym[k] = get((e + "_label_asym_id").c_str());
      r.label_seq[k] = get((e + "_label_seq_id").c_str());
      r.icode[k] = get(("pdbx_" + e + "_PDB_ins_code").c_str());
    }
    ranges_.push_back(r);
  }

  void range_row(const std::vector<std::string_view>& tags, bool strand) {
    add_range(
        [&](const char* name) -> std::string_view {
          int c = col(tags, name);
          return c < 0 || row_[c].null ? std::string_view() : row_[c].text;
        },
        strand);
  }

  // The ranges as Molecule::secondary_ranges, named as the residues are: auth_asym_id and
  // auth_seq_id when _atom_site has them (label_ ids otherwise), with the insertion code.
  // A range whose residue names do not read is left out (the records are a description).
  void resolve_secondary() {
    using Single = std::vector<std::pair<std::string_view, std::string_view>>;
    for (auto [items, strand] : {std::pair<const Single*, bool>{&single_conf_, false},
                                 std::pair<const Single*, bool>{&single_sheet_, true}}) {
      if (items->empty()) continue;
      const Single* list = items;  // clang (the wasm build) captures no structured binding
      add_range(
          [&](const char* name) -> std::string_view {
            for (const auto& [field, value] : *list)
              if (iequal(field, name)) return value;
            return {};
          },
          strand);
    }
    for (const RangeRow& r : ranges_) {
      SecondaryRange g;
      g.strand = r.strand;
      bool ok = true;
      for (int k = 0; k < 2 && ok; ++k) {
        std::string_view chain = chain_is_auth_ ? r.auth_asym[k] : r.label_asym[k];
        if (chain.empty()) chain = chain_is_auth_ ? r.label_asym[k] : r.auth_asym[k];
        std::string_view seq = seq_is_auth_ ? r.auth_seq[k] : r.label_seq[k];
        if (seq.empty()) seq = seq_is_auth_ ? r.label_seq[k] : r.auth_seq[k];
        int n = 0;
        if (chain.empty() || !detail::fits<8>(chain) || !detail::parse_int(seq, n)) ok = false;
        std::string_view icode = c_icode_ >= 0 ? r.icode[k] : std::string_view();
        if (icode.size() > 1) ok = false;
        if (!ok) break;
        set_name(k == 0 ? g.chain : g.end_chain, chain);
        (k == 0 ? g.seqnum : g.end_seqnum) = n;
        (k == 0 ? g.icode : g.end_icode) = icode.empty() ? '\0' : icode[0];
      }
      if (!ok) continue;
      if (!r.strand) {
        int cls = 0;
        if (detail::parse_int(r.helix_class, cls) && cls >= 1 && cls <= 10)
          g.helix_class = static_cast<uint8_t>(cls);
        else if (iequal(r.type, "HELX_RH_AL_P"))
          g.helix_class = 1;
        else if (iequal(r.type, "HELX_RH_PI_P"))
          g.helix_class = 3;
        else if (iequal(r.type, "HELX_RH_3T_P"))
          g.helix_class = 5;
      }
      mol_.secondary_ranges.push_back(g);
    }
  }

  // _struct_conn partners to atom indices, in every kept model.
  void resolve_conns() { detail::resolve_links(mol_, conns_); }

  Lexer lex_;
  Molecule& mol_;
  detail::Builder builder_;
  size_t bytes_size_;
  std::vector<Token> row_;
  std::vector<detail::StatedLink> conns_;
  std::vector<RangeRow> ranges_;
  // _struct_conf / _struct_sheet_range written as single items (one row, no loop_).
  std::vector<std::pair<std::string_view, std::string_view>> single_conf_, single_sheet_;
  bool chain_is_auth_ = false, seq_is_auth_ = false;
  bool saw_atoms_ = false;
  bool saw_refln_ = false, saw_chem_comp_atom_ = false;
  size_t atom_rows_ = 0;
  size_t symops_ = 0;
  bool small_fractional_ = false;
  std::string lex_name_;
  std::string_view bytes_;
  bool model_started_ = false;
  int current_model_ = 0;
  int c_group_ = -1, c_id_ = -1, c_type_ = -1, c_name_ = -1, c_alt_ = -1, c_comp_ = -1,
      c_label_asym_ = -1, c_chain_ = -1, c_seq_ = -1, c_icode_ = -1, c_x_ = -1, c_y_ = -1,
      c_z_ = -1, c_occ_ = -1, c_b_ = -1, c_charge_ = -1, c_model_ = -1;
};

}  // namespace

Molecule read_mmcif(std::string_view bytes, const std::string& name, const ReadOptions& options) {
  Molecule mol;
  mol.name = name;
  mol.format = Format::Mmcif;
  MmcifReader(bytes, name, options, mol).run();
  return mol;
}

}  // namespace sx3d::chem

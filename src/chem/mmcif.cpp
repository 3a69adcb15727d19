// mmCIF reader: a CIF 1.1 tokenizer (loops, 'single' and "double" quoted values,
// ;-delimited text fields, '.' and '?', # comments) and the categories the model uses:
// _atom_site, _cell, _symmetry, _entry, _struct, _struct_conn (covalent links and
// disulfides become bonds) and _chem_comp_bond (component templates). Only the first data
// block is read. Nothing is copied: values are views into the input.
#include <algorithm>
#include <cstring>
#include <map>
#include <unordered_map>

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

struct Conn {
  std::string_view chain[2], seq[2], icode[2], atom[2], alt[2], comp[2];
};

class MmcifReader {
 public:
  MmcifReader(std::string_view bytes, const std::string& name, const ReadOptions& options,
              Molecule& mol)
      : lex_(bytes, name), mol_(mol), builder_(mol, options), bytes_size_(bytes.size()) {}

  void run() {
    // Rows are 80-130 bytes: reserve for the longer kind so that capacity stays near size.
    mol_.atoms.reserve(bytes_size_ / 130 + 16);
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
    if (!saw_atoms_)
      lex_.fail(0, "expected an _atom_site loop in the first data block, found none");
    builder_.finish();
    resolve_conns();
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
    } else if (iequal(tag, "_symmetry.space_group_name_H-M")) {
      set_name(c.space_group, detail::trim(v.text));
    } else if (iequal(tag, "_entry.id")) {
      mol_.id_code = std::string(v.text);
    } else if (iequal(tag, "_struct.title")) {
      mol_.title = std::string(detail::trim(v.text));
    } else if (iequal(category_of(tag), "_atom_site")) {
      lex_.fail(v.offset, "expected _atom_site as a loop_, found a single item");
    }
    c.present = c.a > 0 && c.b > 0 && c.c > 0;
  }

  enum LoopKind { kSkip, kAtoms, kConn, kCompBond };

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
    for (std::string_view tag : tags)
      if (!iequal(category_of(tag), cat))
        lex_.fail(loop_token.offset, "expected every tag of this loop in category " +
                                         std::string(cat) + ", found " + std::string(tag));
    LoopKind what = kSkip;
    if (iequal(cat, "_atom_site")) what = kAtoms;
    if (iequal(cat, "_struct_conn")) what = kConn;
    if (iequal(cat, "_chem_comp_bond")) what = kCompBond;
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
    if (c_chain_ < 0) c_chain_ = c_label_asym_;
    c_seq_ = col(tags, "auth_seq_id");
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
    bool covalent = iequal(type, "disulf") || iequals_prefix(type, "covale");
    if (!covalent) return;
    std::string_view sym1 = get("ptnr1_symmetry"), sym2 = get("ptnr2_symmetry");
    if ((!sym1.empty() && sym1 != "1_555") || (!sym2.empty() && sym2 != "1_555")) return;
    Conn c;
    const char* chain[2] = {"ptnr1_auth_asym_id", "ptnr2_auth_asym_id"};
    const char* seq[2] = {"ptnr1_auth_seq_id", "ptnr2_auth_seq_id"};
    const char* icode[2] = {"pdbx_ptnr1_PDB_ins_code", "pdbx_ptnr2_PDB_ins_code"};
    const char* atom[2] = {"ptnr1_label_atom_id", "ptnr2_label_atom_id"};
    const char* alt[2] = {"pdbx_ptnr1_label_alt_id", "pdbx_ptnr2_label_alt_id"};
    const char* comp[2] = {"ptnr1_auth_comp_id", "ptnr2_auth_comp_id"};
    for (int k = 0; k < 2; ++k) {
      c.chain[k] = get(chain[k]);
      c.seq[k] = get(seq[k]);
      c.icode[k] = get(icode[k]);
      c.atom[k] = get(atom[k]);
      c.alt[k] = get(alt[k]);
      c.comp[k] = get(comp[k]);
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

  // _struct_conn partners to atom indices, in every kept model.
  void resolve_conns() {
    if (conns_.empty()) return;
    std::unordered_map<std::string, std::vector<uint32_t>> residues;
    auto key = [](std::string_view chain, int seq, std::string_view icode) {
      std::string k(chain);
      k += '|';
      k += std::to_string(seq);
      k += '|';
      k += icode;
      return k;
    };
    for (size_t r = 0; r < mol_.residues.size(); ++r) {
      const Residue& res = mol_.residues[r];
      char ic[2] = {res.icode, 0};
      residues[key(mol_.chains[res.chain].name, res.seqnum, ic)].push_back(uint32_t(r));
    }
    for (const Conn& c : conns_) {
      std::vector<uint32_t> found[2];
      for (int k = 0; k < 2; ++k) {
        int seq = 0;
        detail::parse_int(c.seq[k], seq);
        auto it = residues.find(key(c.chain[k], seq, c.icode[k]));
        if (it == residues.end()) continue;
        for (uint32_t r : it->second) {
          const Residue& res = mol_.residues[r];
          for (uint32_t i = res.atom_begin; i < res.atom_end; ++i) {
            const Atom& a = mol_.atoms[i];
            if (std::string_view(a.name) != c.atom[k]) continue;
            if (!c.alt[k].empty() && a.altloc && a.altloc != c.alt[k][0]) continue;
            found[k].push_back(i);
          }
        }
      }
      for (uint32_t i : found[0])
        for (uint32_t j : found[1]) {
          if (i == j) continue;
          if (mol_.model_of(mol_.atoms[i]).number != mol_.model_of(mol_.atoms[j]).number) continue;
          Bond b;
          b.a = std::min(i, j);
          b.b = std::max(i, j);
          b.source = BondSource::File;
          mol_.bonds.push_back(b);
        }
    }
  }

  Lexer lex_;
  Molecule& mol_;
  detail::Builder builder_;
  size_t bytes_size_;
  std::vector<Token> row_;
  std::vector<Conn> conns_;
  bool saw_atoms_ = false;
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

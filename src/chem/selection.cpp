#include "chem/selection.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <unordered_map>

#include "base/text.h"

namespace sx3d::chem {

// ---------------------------------------------------------------- the parsed query

enum class Op : uint8_t {
  kAll,
  kNone,
  kProtein,
  kNucleic,
  kWater,
  kIon,
  kLigand,
  kHetero,
  kHydrogen,
  kBackbone,
  kSidechain,
  kElement,
  kName,
  kResname,
  kChain,
  kModel,
  kSerial,
  kResi,
  kNot,
  kAnd,
  kOr,
  kWithin,
  kBondedTo,
  kSameResidue,
};

struct IntRange {
  int32_t lo, hi;
};

struct ResiRange {
  int32_t lo, hi;
  char icode;      // with lo == hi: this insertion code only
  bool any_icode;  // a bare number or a range: every insertion code
};

struct SelectionNode {
  Op op = Op::kAll;
  std::vector<std::string> words;                        // name, resname, chain
  std::vector<ElementId> elements;                       // element
  std::vector<IntRange> ints;                            // model, serial
  std::vector<ResiRange> resi;                           // resi
  float distance = 0;                                    // within
  std::vector<std::unique_ptr<SelectionNode>> children;  // not, within...: 1; and, or: 2+
};

Selection::Selection() : root_(std::make_unique<SelectionNode>()) {}
Selection::Selection(Selection&&) noexcept = default;
Selection& Selection::operator=(Selection&&) noexcept = default;
Selection::~Selection() = default;

namespace {

// ---------------------------------------------------------------- words

struct Token {
  std::string_view text;
  int column;  // 1-based
};

// White space and parentheses end a word; every other byte (a NUL too) is part of one.
bool is_break(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '(' || c == ')';
}

std::vector<Token> tokenize(std::string_view q) {
  std::vector<Token> out;
  size_t i = 0;
  while (i < q.size()) {
    char c = q[i];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      ++i;
    } else if (c == '(' || c == ')') {
      out.push_back({q.substr(i, 1), static_cast<int>(i) + 1});
      ++i;
    } else {
      size_t j = i;
      while (j < q.size() && !is_break(q[j])) ++j;
      out.push_back({q.substr(i, j - i), static_cast<int>(i) + 1});
      i = j;
    }
  }
  return out;
}

struct Keyword {
  const char* word;
  Op op;
  bool takes_values;
};
constexpr Keyword kKeywords[] = {
    {"all", Op::kAll, false},
    {"none", Op::kNone, false},
    {"protein", Op::kProtein, false},
    {"nucleic", Op::kNucleic, false},
    {"water", Op::kWater, false},
    {"ion", Op::kIon, false},
    {"ligand", Op::kLigand, false},
    {"hetero", Op::kHetero, false},
    {"hydrogen", Op::kHydrogen, false},
    {"backbone", Op::kBackbone, false},
    {"sidechain", Op::kSidechain, false},
    {"element", Op::kElement, true},
    {"name", Op::kName, true},
    {"resname", Op::kResname, true},
    {"chain", Op::kChain, true},
    {"model", Op::kModel, true},
    {"serial", Op::kSerial, true},
    {"resi", Op::kResi, true},
};

const Keyword* keyword(std::string_view w) {
  for (const Keyword& k : kKeywords)
    if (equal_nocase(w, k.word)) return &k;
  return nullptr;
}

// Words that end a keyword's list of values.
bool ends_values(std::string_view w) {
  return w == "(" || w == ")" || equal_nocase(w, "and") || equal_nocase(w, "or") ||
         equal_nocase(w, "not") || equal_nocase(w, "within") || equal_nocase(w, "bonded") ||
         equal_nocase(w, "same") || keyword(w);
}

std::optional<int32_t> to_int(std::string_view s) {
  int32_t v = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

// A plain decimal distance: digits with at most one '.' (no sign, exponent or hex). Parsed by
// hand: Emscripten 3.1.6's libc++ has no floating-point from_chars.
std::optional<float> distance(std::string_view s) {
  double v = 0, scale = 0;
  bool digits = false;
  for (char c : s) {
    if (c == '.' && scale == 0) {
      scale = 1;
    } else if (c >= '0' && c <= '9') {
      digits = true;
      if (scale == 0) {
        v = v * 10 + (c - '0');
      } else {
        scale /= 10;
        v += (c - '0') * scale;
      }
    } else {
      return std::nullopt;
    }
    if (v > 1e6) return std::nullopt;
  }
  if (!digits) return std::nullopt;
  return static_cast<float>(v);
}

// "10-20", "-3:5", "100": the two ends of a range (one number: both ends).
std::optional<std::pair<std::string_view, std::string_view>> split_range(std::string_view s) {
  size_t sep = s.find(':');
  if (sep == std::string_view::npos) sep = s.find('-', 1);
  if (sep == std::string_view::npos) return std::make_pair(s, s);
  if (sep == 0 || sep + 1 >= s.size()) return std::nullopt;
  return std::make_pair(s.substr(0, sep), s.substr(sep + 1));
}

// ---------------------------------------------------------------- parser

class Parser {
 public:
  Parser(std::string_view query) : query_(query), tokens_(tokenize(query)) {}

  std::unique_ptr<SelectionNode> parse() {
    if (tokens_.empty()) fail(1, "expected a selection, found nothing (try 'all')");
    auto root = or_expr(0);
    if (pos_ < tokens_.size())
      fail(here(), "expected 'and', 'or' or the end, found '" + std::string(peek()) + "'");
    return root;
  }

 private:
  // Control bytes of the query (a NUL, an escape) are shown as '?' in the message.
  [[noreturn]] void fail(int column, std::string what) const {
    for (char& c : what)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
    throw SelectionError(column, what);
  }
  int here() const {
    return pos_ < tokens_.size() ? tokens_[pos_].column : static_cast<int>(query_.size()) + 1;
  }
  std::string_view peek() const { return pos_ < tokens_.size() ? tokens_[pos_].text : ""; }
  bool at(const char* w) const { return pos_ < tokens_.size() && equal_nocase(peek(), w); }
  std::string found() const {
    if (pos_ >= tokens_.size()) return "the end";
    std::string out = "'";
    out.append(peek());
    out += '\'';
    return out;
  }
  void expect(const char* w, const char* after) {
    if (!at(w))
      fail(here(), std::string("expected '") + w + "' after " + after + ", found " + found());
    ++pos_;
  }
  // depth: the constructs that enclose the one starting at `column` ('(', not, within,
  // bonded to, same residue as), each one level.
  void deeper(int depth, int column) const {
    if (depth > kMaxSelectionDepth)
      fail(column,
           "selection nested deeper than " + std::to_string(kMaxSelectionDepth) + " levels");
  }

  static std::unique_ptr<SelectionNode> node(Op op) {
    auto n = std::make_unique<SelectionNode>();
    n->op = op;
    return n;
  }

  // "a or b or c" is one node of three children, so a long chain costs no depth.
  std::unique_ptr<SelectionNode> or_expr(int depth) {
    auto first = and_expr(depth);
    if (!at("or")) return first;
    auto n = node(Op::kOr);
    n->children.push_back(std::move(first));
    while (at("or")) {
      ++pos_;
      n->children.push_back(and_expr(depth));
    }
    return n;
  }

  std::unique_ptr<SelectionNode> and_expr(int depth) {
    auto first = unary(depth);
    if (!at("and")) return first;
    auto n = node(Op::kAnd);
    n->children.push_back(std::move(first));
    while (at("and")) {
      ++pos_;
      n->children.push_back(unary(depth));
    }
    return n;
  }

  std::unique_ptr<SelectionNode> unary(int depth) {
    if (at("not")) {
      deeper(depth + 1, here());
      ++pos_;
      auto n = node(Op::kNot);
      n->children.push_back(unary(depth + 1));
      return n;
    }
    return primary(depth);
  }

  std::unique_ptr<SelectionNode> primary(int depth) {
    if (pos_ >= tokens_.size())
      fail(here(),
           "expected a selection (a keyword such as 'protein', 'chain A', or '('), "
           "found the end");
    Token t = tokens_[pos_];
    bool nests = t.text == "(" || equal_nocase(t.text, "within") ||
                 equal_nocase(t.text, "bonded") || equal_nocase(t.text, "same");
    if (nests) deeper(++depth, t.column);
    if (t.text == "(") {
      ++pos_;
      auto inner = or_expr(depth);
      if (peek() != ")")
        fail(here(), "expected ')' to close the '(' at column " + std::to_string(t.column) +
                         ", found " + found());
      ++pos_;
      return inner;
    }
    if (equal_nocase(t.text, "within")) {
      ++pos_;
      auto n = node(Op::kWithin);
      int col = here();
      std::optional<float> v = distance(peek());
      if (pos_ >= tokens_.size() || !v || *v > 50)
        fail(col, "expected a distance in Angstrom (0 to 50) after 'within', found " + found());
      ++pos_;
      n->distance = *v;
      expect("of", "'within D'");
      n->children.push_back(unary(depth));
      return n;
    }
    if (equal_nocase(t.text, "bonded")) {
      ++pos_;
      expect("to", "'bonded'");
      auto n = node(Op::kBondedTo);
      n->children.push_back(unary(depth));
      return n;
    }
    if (equal_nocase(t.text, "same")) {
      ++pos_;
      expect("residue", "'same'");
      expect("as", "'same residue'");
      auto n = node(Op::kSameResidue);
      n->children.push_back(unary(depth));
      return n;
    }
    const Keyword* k = keyword(t.text);
    if (!k)
      fail(t.column,
           "expected a selection keyword (all, protein, water, element, name, "
           "resname, resi, chain, ...), found '" +
               std::string(t.text) + "'");
    ++pos_;
    auto n = node(k->op);
    if (!k->takes_values) return n;
    size_t first = pos_;
    while (pos_ < tokens_.size() && !ends_values(peek())) value(*n, tokens_[pos_++]);
    if (pos_ == first)
      fail(here(), std::string("expected a value after '") + k->word + "', found " + found());
    return n;
  }

  void value(SelectionNode& n, const Token& t) {
    switch (n.op) {
      case Op::kElement: {
        ElementId e = element_from_symbol(t.text);
        if (e == kUnknownElement && !equal_nocase(t.text, "X"))
          fail(t.column, "expected an element symbol, found '" + std::string(t.text) + "'");
        n.elements.push_back(e);
        return;
      }
      case Op::kName:
      case Op::kResname:
      case Op::kChain:
        n.words.emplace_back(t.text);
        return;
      case Op::kModel:
      case Op::kSerial: {
        auto r = split_range(t.text);
        std::optional<int32_t> lo = r ? to_int(r->first) : std::nullopt;
        std::optional<int32_t> hi = r ? to_int(r->second) : std::nullopt;
        if (!lo || !hi || *lo > *hi)
          fail(t.column,
               "expected a number or a range such as 100-200, found '" + std::string(t.text) + "'");
        n.ints.push_back({*lo, *hi});
        return;
      }
      case Op::kResi: {
        auto r = split_range(t.text);
        auto resi = [](std::string_view s) -> std::optional<std::pair<int32_t, char>> {
          char icode = 0;
          if (!s.empty() && std::isalpha(static_cast<unsigned char>(s.back()))) {
            icode = s.back();
            s.remove_suffix(1);
          }
          std::optional<int32_t> v = to_int(s);
          if (!v) return std::nullopt;
          return std::make_pair(*v, icode);
        };
        auto lo = r ? resi(r->first) : std::nullopt;
        auto hi = r ? resi(r->second) : std::nullopt;
        bool single = r && r->first.data() == r->second.data();
        if (!lo || !hi || lo->first > hi->first || (!single && (lo->second || hi->second)))
          fail(t.column, "expected a residue number (52, 52A) or a range such as 10-20, found '" +
                             std::string(t.text) + "'");
        n.resi.push_back({lo->first, hi->first, lo->second, !single || lo->second == 0});
        return;
      }
      default:
        return;
    }
  }

  std::string_view query_;
  std::vector<Token> tokens_;
  size_t pos_ = 0;
};

// ---------------------------------------------------------------- evaluation

bool one_of(const char* name, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (std::strcmp(name, n) == 0) return true;
  return false;
}

bool protein_backbone(const char* name) {
  return one_of(name, {"N", "CA", "C", "O", "OXT"});
}
bool nucleic_backbone(const char* name) {
  return one_of(name, {"P", "OP1", "OP2", "OP3", "O1P", "O2P", "O3P", "O5'", "C5'", "C4'", "O4'",
                       "C3'", "O3'", "C2'", "O2'", "C1'"});
}

class Evaluator {
 public:
  explicit Evaluator(const Molecule& mol) : mol_(mol) {}

  // Each level holds at most two masks while its children are evaluated: memory is the
  // query's depth (at most kMaxSelectionDepth) times two bytes per atom.
  std::vector<uint8_t> eval(const SelectionNode& n) {
    size_t count = mol_.atoms.size();
    switch (n.op) {
      case Op::kNot: {
        std::vector<uint8_t> out = eval(*n.children[0]);
        for (uint8_t& v : out) v = !v;
        return out;
      }
      case Op::kAnd:
      case Op::kOr: {
        std::vector<uint8_t> out = eval(*n.children[0]);
        for (size_t c = 1; c < n.children.size(); ++c) {
          std::vector<uint8_t> b = eval(*n.children[c]);
          for (size_t i = 0; i < count; ++i)
            out[i] = n.op == Op::kAnd ? out[i] & b[i] : out[i] | b[i];
        }
        return out;
      }
      case Op::kWithin:
        return within(n.distance, eval(*n.children[0]));
      default:
        break;
    }
    std::vector<uint8_t> out(count, 0);
    switch (n.op) {
      case Op::kBondedTo: {
        std::vector<uint8_t> s = eval(*n.children[0]);
        for (const Bond& b : mol_.bonds) {
          if (s[b.a]) out[b.b] = 1;
          if (s[b.b]) out[b.a] = 1;
        }
        return out;
      }
      case Op::kSameResidue: {
        std::vector<uint8_t> s = eval(*n.children[0]);
        for (const Residue& r : mol_.residues) {
          bool any = false;
          for (uint32_t i = r.atom_begin; i < r.atom_end && !any; ++i) any = s[i];
          if (any) std::fill(out.begin() + r.atom_begin, out.begin() + r.atom_end, 1);
        }
        return out;
      }
      default:
        for (size_t i = 0; i < count; ++i) out[i] = matches(n, mol_.atoms[i]);
        return out;
    }
  }

 private:
  bool matches(const SelectionNode& n, const Atom& a) const {
    const Residue& r = mol_.residues[a.residue];
    auto kind = static_cast<ResidueKind>(r.kind);
    switch (n.op) {
      case Op::kAll:
        return true;
      case Op::kNone:
        return false;
      case Op::kProtein:
        return kind == ResidueKind::AminoAcid;
      case Op::kNucleic:
        return kind == ResidueKind::Nucleotide;
      case Op::kWater:
        return kind == ResidueKind::Water;
      case Op::kIon:
        return kind == ResidueKind::Ion;
      case Op::kLigand:
        return kind == ResidueKind::Other;
      case Op::kHetero:
        return a.is_het();
      case Op::kHydrogen:
        return element_class(a.element) == ElementClass::Hydrogen;
      case Op::kBackbone:
        return (kind == ResidueKind::AminoAcid && protein_backbone(a.name)) ||
               (kind == ResidueKind::Nucleotide && nucleic_backbone(a.name));
      case Op::kSidechain:
        return kind == ResidueKind::AminoAcid && !protein_backbone(a.name);
      case Op::kElement:
        return std::find(n.elements.begin(), n.elements.end(), a.element) != n.elements.end();
      case Op::kName:
        return std::find(n.words.begin(), n.words.end(), a.name) != n.words.end();
      case Op::kResname:
        return std::find(n.words.begin(), n.words.end(), r.name) != n.words.end();
      case Op::kChain:
        return std::find(n.words.begin(), n.words.end(), mol_.chains[r.chain].name) !=
               n.words.end();
      case Op::kModel:
      case Op::kSerial: {
        int32_t v = n.op == Op::kSerial ? a.serial : mol_.models[mol_.chains[r.chain].model].number;
        for (const IntRange& x : n.ints)
          if (v >= x.lo && v <= x.hi) return true;
        return false;
      }
      case Op::kResi:
        for (const ResiRange& x : n.resi)
          if (r.seqnum >= x.lo && r.seqnum <= x.hi && (x.any_icode || r.icode == x.icode))
            return true;
        return false;
      default:
        return false;
    }
  }

  // Atoms of the same model within d of a selected atom: a uniform grid of cell d over the
  // selected atoms, each atom looking in its 27 cells.
  std::vector<uint8_t> within(float d, const std::vector<uint8_t>& s) const {
    size_t count = mol_.atoms.size();
    std::vector<uint8_t> out(count, 0);
    float cell = std::max(d, 1.0f);
    auto key = [&](int64_t x, int64_t y, int64_t z, uint32_t model) {
      return ((x & 0xFFFFF) << 44) ^ ((y & 0xFFFFF) << 24) ^ ((z & 0xFFFFF) << 4) ^
             (int64_t(model) * 0x9E3779B97F4A7C15LL);
    };
    auto model_of = [&](const Atom& a) {
      return mol_.chains[mol_.residues[a.residue].chain].model;
    };
    std::unordered_map<int64_t, std::vector<uint32_t>> grid;
    for (uint32_t i = 0; i < count; ++i) {
      if (!s[i]) continue;
      const Atom& a = mol_.atoms[i];
      grid[key(int64_t(std::floor(a.x / cell)), int64_t(std::floor(a.y / cell)),
               int64_t(std::floor(a.z / cell)), model_of(a))]
          .push_back(i);
    }
    if (grid.empty()) return out;
    float d2 = d * d;
    for (uint32_t i = 0; i < count; ++i) {
      const Atom& a = mol_.atoms[i];
      if (s[i]) {
        out[i] = 1;
        continue;
      }
      int64_t cx = int64_t(std::floor(a.x / cell)), cy = int64_t(std::floor(a.y / cell)),
              cz = int64_t(std::floor(a.z / cell));
      uint32_t m = model_of(a);
      for (int64_t dx = -1; dx <= 1 && !out[i]; ++dx)
        for (int64_t dy = -1; dy <= 1 && !out[i]; ++dy)
          for (int64_t dz = -1; dz <= 1 && !out[i]; ++dz) {
            auto it = grid.find(key(cx + dx, cy + dy, cz + dz, m));
            if (it == grid.end()) continue;
            for (uint32_t j : it->second) {
              const Atom& b = mol_.atoms[j];
              float ex = a.x - b.x, ey = a.y - b.y, ez = a.z - b.z;
              if (ex * ex + ey * ey + ez * ez <= d2 && model_of(b) == m) {
                out[i] = 1;
                break;
              }
            }
          }
    }
    return out;
  }

  const Molecule& mol_;
};

}  // namespace

Selection parse_selection(std::string_view query) {
  if (query.size() > kMaxSelectionLength)
    throw SelectionError(static_cast<int>(kMaxSelectionLength) + 1,
                         "a selection of at most " + std::to_string(kMaxSelectionLength) +
                             " characters was expected");
  Selection s;
  s.root_ = Parser(query).parse();
  return s;
}

std::vector<uint8_t> select_mask(const Molecule& mol, const Selection& selection) {
  return Evaluator(mol).eval(selection.root());
}

std::vector<uint32_t> select_atoms(const Molecule& mol, std::string_view query) {
  std::vector<uint8_t> mask = select_mask(mol, parse_selection(query));
  std::vector<uint32_t> out;
  for (uint32_t i = 0; i < mask.size(); ++i)
    if (mask[i]) out.push_back(i);
  return out;
}

}  // namespace sx3d::chem

// GCC 12 reports a false -Wrestrict inside std::string concatenation (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include "slc/front/parser.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <string_view>
#include <unordered_set>

#include "base/error.h"
#include "slc/limits.h"

namespace sx3d::slc::front {
namespace {

using ir::Base;
using ir::Dialect;
using ir::Expr;
using ir::ExprKind;
using ir::Loc;
using ir::SamplerKind;
using ir::Stmt;
using ir::StmtKind;
using ir::Storage;
using ir::Type;
using ir::VarDecl;

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

bool parse_scalar_word(std::string_view w, Base* base) {
  // Looked up for every identifier the parser asks "is this a type?" of: a flat table.
  static constexpr std::pair<std::string_view, Base> kScalars[] = {
      {"bool", Base::kBool},        {"int", Base::kInt},       {"uint", Base::kUint},
      {"dword", Base::kUint},       {"half", Base::kHalf},     {"fixed", Base::kFixed},
      {"float", Base::kFloat},      {"double", Base::kDouble}, {"min16float", Base::kHalf},
      {"min10float", Base::kFixed}, {"min16int", Base::kInt},  {"min16uint", Base::kUint}};
  for (const auto& [word, b] : kScalars) {
    if (word == w) {
      *base = b;
      return true;
    }
  }
  return false;
}

// Cg/HLSL: float, float3, float3x4, half2 ...
bool parse_cg_type_word(std::string_view w, Type* t) {
  size_t digit = w.find_first_of("0123456789");
  std::string_view stem = w.substr(0, digit);
  Base base;
  if (!parse_scalar_word(stem, &base)) return false;
  if (digit == std::string_view::npos) {
    *t = ir::scalar(base);
    return true;
  }
  std::string_view rest = w.substr(digit);
  if (rest.size() == 1 && rest[0] >= '1' && rest[0] <= '4') {
    *t = rest[0] == '1' ? ir::scalar(base) : ir::vector(base, rest[0] - '0');
    return true;
  }
  if (rest.size() == 3 && rest[1] == 'x' && rest[0] >= '1' && rest[0] <= '4' && rest[2] >= '1' &&
      rest[2] <= '4') {
    *t = ir::matrix(base, rest[0] - '0', rest[2] - '0');
    return true;
  }
  return false;
}

bool parse_glsl_type_word(const std::string& w, Type* t) {
  static const std::map<std::string, Type> kTypes = [] {
    std::map<std::string, Type> m;
    m["void"] = Type{};
    m["bool"] = ir::scalar(Base::kBool);
    m["int"] = ir::scalar(Base::kInt);
    m["uint"] = ir::scalar(Base::kUint);
    m["float"] = ir::scalar(Base::kFloat);
    m["double"] = ir::scalar(Base::kDouble);
    for (int n = 2; n <= 4; ++n) {
      std::string s = std::to_string(n);
      m["vec" + s] = ir::vector(Base::kFloat, n);
      m["ivec" + s] = ir::vector(Base::kInt, n);
      m["uvec" + s] = ir::vector(Base::kUint, n);
      m["bvec" + s] = ir::vector(Base::kBool, n);
      m["dvec" + s] = ir::vector(Base::kDouble, n);
      m["mat" + s] = ir::matrix(Base::kFloat, n, n);
      m["dmat" + s] = ir::matrix(Base::kDouble, n, n);
      for (int r = 2; r <= 4; ++r) {
        // GLSL matCxR: C columns, R rows.
        m["mat" + s + "x" + std::to_string(r)] = ir::matrix(Base::kFloat, r, n);
        m["dmat" + s + "x" + std::to_string(r)] = ir::matrix(Base::kDouble, r, n);
      }
    }
    const std::pair<const char*, SamplerKind> kSamplers[] = {
        {"sampler1D", SamplerKind::k1D},
        {"sampler2D", SamplerKind::k2D},
        {"sampler3D", SamplerKind::k3D},
        {"samplerCube", SamplerKind::kCube},
        {"sampler2DRect", SamplerKind::kRect},
        {"sampler1DShadow", SamplerKind::k1DShadow},
        {"sampler2DShadow", SamplerKind::k2DShadow},
        {"samplerCubeShadow", SamplerKind::kCubeShadow},
        {"sampler2DArray", SamplerKind::k2DArray},
        {"samplerExternalOES", SamplerKind::k2D}};
    for (auto& [name, kind] : kSamplers) {
      m[name] = ir::sampler(kind);
      std::string n = name;
      if (n.rfind("sampler", 0) == 0 && n.find("Shadow") == std::string::npos) {
        m["i" + n] = ir::sampler(kind);
        m["u" + n] = ir::sampler(kind);
      }
    }
    return m;
  }();
  auto it = kTypes.find(w);
  if (it == kTypes.end()) return false;
  *t = it->second;
  return true;
}

bool parse_cg_sampler_word(const std::string& w, Type* t) {
  if (w.empty() || (w[0] != 's' && w[0] != 'S' && w[0] != 'T')) return false;
  static const std::map<std::string, SamplerKind> kSamplers = {
      {"sampler", SamplerKind::kAny},
      {"sampler1D", SamplerKind::k1D},
      {"sampler2D", SamplerKind::k2D},
      {"sampler3D", SamplerKind::k3D},
      {"samplerCUBE", SamplerKind::kCube},
      {"samplerRECT", SamplerKind::kRect},
      {"sampler2DShadow", SamplerKind::k2DShadow},
      {"sampler1DShadow", SamplerKind::k1DShadow},
      {"sampler2DARRAY", SamplerKind::k2DArray},
      {"sampler2DArray", SamplerKind::k2DArray},
      // Unity's precision variants (HLSLSupport.cginc defines them as the plain samplers).
      {"sampler2D_half", SamplerKind::k2D},
      {"sampler2D_float", SamplerKind::k2D},
      {"sampler3D_half", SamplerKind::k3D},
      {"sampler3D_float", SamplerKind::k3D},
      {"samplerCUBE_half", SamplerKind::kCube},
      {"samplerCUBE_float", SamplerKind::kCube},
      {"samplerCube", SamplerKind::kCube},
      {"SamplerState", SamplerKind::kAny},
      {"SamplerComparisonState", SamplerKind::k2DShadow},
      {"Texture1D", SamplerKind::k1D},
      {"Texture2D", SamplerKind::k2D},
      {"Texture3D", SamplerKind::k3D},
      {"TextureCube", SamplerKind::kCube},
      {"Texture2DArray", SamplerKind::k2DArray}};
  auto it = kSamplers.find(w);
  if (it == kSamplers.end()) return false;
  *t = ir::sampler(it->second);
  if (w.rfind("Texture", 0) == 0) t->name = "texture-object";
  if (w.rfind("Sampler", 0) == 0) t->name = "sampler-state";
  return true;
}

class Parser {
 public:
  Parser(const Preprocessed& in, Dialect dialect, ir::StageKind stage,
         std::vector<ParseNote>* notes)
      : toks_(in.tokens), dialect_(dialect), notes_(notes) {
    module_.dialect = dialect;
    module_.stage = stage;
    module_.glsl_version = in.version ? in.version : 110;
    module_.glsl_es = in.es;
  }

  ir::Module run() {
    while (!at_end()) top_level();
    // The uniforms that glstate.* names stand for, at the top, newest first (one insert at
    // the front each was quadratic in their number).
    module_.decls.insert(module_.decls.begin(), std::make_move_iterator(glstate_decls_.rbegin()),
                         std::make_move_iterator(glstate_decls_.rend()));
    return std::move(module_);
  }

  Expr expression_only() {
    Expr e = expression();
    if (!at_end()) fail("unexpected '" + peek().text + "' after the expression");
    return e;
  }

 private:
  bool glsl() const { return dialect_ == Dialect::kGlsl; }

  const Token& peek(size_t ahead = 0) const {
    size_t k = pos_ + ahead;
    return k < toks_.size() ? toks_[k] : toks_.back();
  }
  bool at_end() const { return peek().kind == TokKind::kEnd; }
  bool is(const char* text, size_t ahead = 0) const {
    const Token& t = peek(ahead);
    return t.kind != TokKind::kEnd && t.kind != TokKind::kString && t.text == text;
  }
  const Token& next() {
    const Token& t = peek();
    if (pos_ < toks_.size() - 1) ++pos_;
    return t;
  }
  bool accept(const char* text) {
    if (!is(text)) return false;
    next();
    return true;
  }
  // Recursion and tree height are bounded (slc/limits.h): every recursive parse function
  // holds a Nest while it runs, and every expression function leaves in height_ the height
  // of the tree it returns, so that a long operator chain, which is parsed in a loop, is
  // refused as soon as its tree passes the limit.
  struct Nest {
    explicit Nest(Parser* p, bool statement = false) : p_(p), statement_(statement) {
      ++p_->nest_;
      if (statement) ++p_->stmt_depth_;
      // Said as statements when they are most of the depth.
      if (p_->nest_ > kMaxNesting) p_->too_deep(2 * p_->stmt_depth_ > p_->nest_);
    }
    ~Nest() {
      --p_->nest_;
      if (statement_) --p_->stmt_depth_;
    }
    Nest(const Nest&) = delete;
    Nest& operator=(const Nest&) = delete;
    Parser* p_;
    bool statement_;
  };
  [[noreturn]] void too_deep(bool statement, Loc loc = {}) const {
    fail(statement ? too_deep_message("statements", "blocks and control statements")
                   : too_deep_message("expression", "parentheses, operators, calls"),
         loc);
  }
  // Sets the height of the expression just built (a leaf: 1), which sits stmt_depth_
  // statements deep.
  void set_height(int h, Loc loc) {
    height_ = h;
    if (stmt_depth_ + h > kMaxNesting) too_deep(/*statement=*/stmt_depth_ > h, loc);
  }

  [[noreturn]] void fail(const std::string& message, Loc loc = {}) const {
    if (loc.line == 0) loc = peek().loc;
    throw ParseError(SourceLocation{"", loc.line, loc.column}, message);
  }
  void expect(const char* text, const char* what = nullptr) {
    if (!accept(text)) {
      std::string got = at_end() ? "end of input" : "'" + peek().text + "'";
      fail(std::string("expected '") + text + "'" + (what ? std::string(" ") + what : "") +
           ", found " + got);
    }
  }
  std::string identifier(const char* what) {
    if (peek().kind != TokKind::kIdent) {
      fail(std::string("expected ") + what + ", found " +
           (at_end() ? "end of input" : "'" + peek().text + "'"));
    }
    return next().text;
  }
  void note(Loc loc, std::string message) {
    if (notes_) notes_->push_back({loc, std::move(message)});
  }
  void warn(Loc loc, std::string message) {
    if (notes_) notes_->push_back({loc, std::move(message), true});
  }

  // Skips a balanced {...}, (...), <...> or [...] group starting at the current token.
  void skip_group() {
    std::string open = peek().text;
    std::string close = open == "{" ? "}" : open == "(" ? ")" : open == "<" ? ">" : "]";
    int level = 0;
    Loc start = peek().loc;
    do {
      if (at_end()) fail("unbalanced '" + open + "'", start);
      if (peek().text == open) ++level;
      if (peek().text == close) --level;
      next();
    } while (level > 0);
  }

  // ---- types ------------------------------------------------------------------------
  // Number of tokens of a type starting at ahead (0: not a type).
  size_t type_length(size_t ahead) const {
    const Token& t = peek(ahead);
    if (t.kind != TokKind::kIdent) return 0;
    Type dummy;
    if (!glsl() && (t.text == "vector" || t.text == "matrix")) {
      if (peek(ahead + 1).text != "<") return 1;
      size_t k = ahead + 1;
      while (peek(k).kind != TokKind::kEnd && peek(k).text != ">") ++k;
      return k - ahead + 1;
    }
    if (!glsl() && t.text == "AttribArray" && peek(ahead + 1).text == "<") {
      size_t n = type_length(ahead + 2);  // Cg geometry programs: AttribArray<float4>
      return n > 0 && peek(ahead + 2 + n).text == ">" ? n + 3 : 0;
    }
    if (!glsl() && t.text == "unsigned") {  // unsigned int, unsigned int3, unsigned
      Type it;
      const std::string& next_word = peek(ahead + 1).text;
      return parse_cg_type_word(next_word, &it) && it.base == Base::kInt ? 2 : 1;
    }
    if (glsl() ? parse_glsl_type_word(t.text, &dummy)
               : (parse_cg_type_word(t.text, &dummy) || parse_cg_sampler_word(t.text, &dummy) ||
                  t.text == "void" || t.text == "texture" || t.text == "texture1D" ||
                  t.text == "texture2D" || t.text == "texture3D" || t.text == "textureCUBE" ||
                  t.text == "string")) {
      return 1;
    }
    if (structs_.count(t.text) || typedefs_.count(t.text)) return 1;
    if (t.text == "struct" && peek(ahead + 1).kind == TokKind::kIdent &&
        structs_.count(peek(ahead + 1).text)) {
      return 2;
    }
    return 0;
  }

  Type parse_type() {
    Loc loc = peek().loc;
    if (is("struct") && peek(1).kind == TokKind::kIdent && structs_.count(peek(1).text)) next();
    std::string w = identifier("a type");
    Type t;
    if (glsl()) {
      if (parse_glsl_type_word(w, &t)) return t;
    } else {
      if (w == "void") return Type{};
      if (w == "unsigned") {
        Type it;
        if (peek().kind == TokKind::kIdent && parse_cg_type_word(peek().text, &it) &&
            it.base == Base::kInt) {
          next();
          return ir::with_base(it, Base::kUint);
        }
        return ir::scalar(Base::kUint);
      }
      if (w == "AttribArray" && accept("<")) {
        // A Cg geometry program's per-vertex inputs: an array of the primitive's vertices.
        t = parse_type();
        expect(">", "to close AttribArray<>");
        t.array.insert(t.array.begin(), -1);
        return t;
      }
      if (parse_cg_type_word(w, &t)) return t;
      if (parse_cg_sampler_word(w, &t)) return t;
      if (w == "texture" || w == "texture1D" || w == "texture2D" || w == "texture3D" ||
          w == "textureCUBE") {
        t = ir::sampler(SamplerKind::kAny);
        t.name = "texture-object";
        return t;
      }
      if (w == "string") {
        t.base = Base::kVoid;
        t.name = "string";
        return t;
      }
      if (w == "vector" || w == "matrix") {
        Base base = Base::kFloat;
        int a = 4, b = 4;
        if (accept("<")) {
          std::string s = identifier("a scalar type");
          if (!parse_scalar_word(s, &base)) fail("expected a scalar type in " + w + "<>");
          expect(",");
          a = std::atoi(next().text.c_str());
          if (w == "matrix") {
            expect(",");
            b = std::atoi(next().text.c_str());
          }
          expect(">");
        }
        if (a < 1 || a > 4 || b < 1 || b > 4) fail("bad " + w + " size", loc);
        if (w == "vector") return a == 1 ? ir::scalar(base) : ir::vector(base, a);
        return ir::matrix(base, a, b);
      }
    }
    auto td = typedefs_.find(w);
    if (td != typedefs_.end()) return td->second;
    if (structs_.count(w)) {
      t.base = Base::kStruct;
      t.name = w;
      return t;
    }
    fail("unknown type '" + w + "'", loc);
  }

  static bool is_geometry_prefix(const std::string& w) {
    return w == "POINT" || w == "LINE" || w == "LINE_ADJ" || w == "TRIANGLE" ||
           w == "TRIANGLE_ADJ" || w == "POINT_OUT" || w == "LINE_OUT" || w == "TRIANGLE_OUT";
  }

  // ---- qualifiers ---------------------------------------------------------------------
  bool is_qualifier_word(const std::string& w) const {
    static const std::unordered_set<std::string_view> kGlsl = {
        "const",    "uniform", "attribute", "varying",       "in",        "out",      "inout",
        "centroid", "flat",    "smooth",    "noperspective", "invariant", "highp",    "mediump",
        "lowp",     "precise", "layout",    "buffer",        "coherent",  "readonly", "writeonly"};
    static const std::unordered_set<std::string_view> kCg = {
        "const",           "uniform",  "static",      "extern",
        "shared",          "volatile", "in",          "out",
        "inout",           "inline",   "row_major",   "column_major",
        "nointerpolation", "linear",   "centroid",    "noperspective",
        "sample",          "precise",  "groupshared", "varying",
        "__inline",        "snorm",    "unorm",       "forceinline",
        "noinline",        "flat"};
    // GLSL before 1.30 (ES 1.00, 1.10, 1.20) has none of 1.30's and ES 3.00's layout, smooth,
    // noperspective, buffer, memory or precise qualifiers: they are ordinary names there
    // (vec4 shade(vec4 layout) is valid GLSL ES 1.00). flat stays: ES 1.00 reserves it.
    static const std::unordered_set<std::string_view> kGlsl130 = {
        "smooth", "noperspective", "precise",  "layout",
        "buffer", "coherent",      "readonly", "writeonly"};
    if (glsl() && module_.glsl_version < 130 && kGlsl130.count(std::string_view(w)) != 0)
      return false;
    return glsl() ? kGlsl.count(std::string_view(w)) != 0 : kCg.count(std::string_view(w)) != 0;
  }

  ir::Qualifiers parse_qualifiers(bool* is_inline = nullptr) {
    ir::Qualifiers q;
    while (peek().kind == TokKind::kIdent && is_qualifier_word(peek().text)) {
      // "in" etc. could be variable names in HLSL? Only when followed by an operator.
      const Token& t = peek();
      if (!glsl() &&
          (t.text == "in" || t.text == "out" || t.text == "linear" || t.text == "sample") &&
          (peek(1).kind != TokKind::kIdent)) {
        break;
      }
      std::string w = next().text;
      if (w == "const") {
        if (q.storage == Storage::kNone) q.storage = Storage::kConst;
        q.is_const = true;
      } else if (w == "uniform") {
        q.storage = Storage::kUniform;
      } else if (w == "static") {
        if (q.storage == Storage::kNone || q.storage == Storage::kConst) {
          q.storage = q.is_const ? Storage::kConst : Storage::kStatic;
        }
      } else if (w == "attribute") {
        q.storage = Storage::kIn;
        q.attribute = true;
      } else if (w == "varying") {
        q.varying = true;
        if (q.storage == Storage::kNone || q.storage == Storage::kConst) {
          q.storage = Storage::kShared;
        }
      } else if (w == "in") {
        if (q.storage == Storage::kConst) q.is_const = true;
        q.storage = Storage::kIn;
      } else if (w == "out") {
        q.storage = Storage::kOut;
      } else if (w == "inout") {
        q.storage = Storage::kInOut;
      } else if (w == "flat" || w == "nointerpolation") {
        q.flat = true;
      } else if (w == "centroid") {
        q.centroid = true;
      } else if (w == "noperspective") {
        q.noperspective = true;
      } else if (w == "invariant") {
        q.invariant = true;
      } else if (w == "highp" || w == "mediump" || w == "lowp") {
        q.precision = w;
      } else if (w == "row_major") {
        q.row_major = true;
      } else if (w == "column_major") {
        q.column_major = true;
      } else if (w == "inline" || w == "__inline" || w == "forceinline") {
        if (is_inline) *is_inline = true;
      } else if (w == "layout") {
        expect("(");
        while (!is(")") && !at_end()) {
          std::string key = next().text;
          if (accept("=")) {
            std::string value = next().text;
            if (key == "location") q.location = std::atoi(value.c_str());
          }
          accept(",");
        }
        expect(")");
      }
      // extern, shared, volatile, smooth, linear, precise, sample ...: no meaning here
    }
    return q;
  }

  // Array dimensions after a name or type: [N] [] ...
  void parse_array_dims(Type* t) {
    while (is("[")) {
      next();
      if (accept("]")) {
        t->array.push_back(-1);
        continue;
      }
      Loc loc = peek().loc;
      Expr size = expression();
      expect("]");
      int n = eval_int(size);
      // As the XML reader: arrays of 1 to 65536 elements (a GPU takes far fewer).
      if (n < 1 || n > 65536)
        fail("array size " + std::to_string(n) + ": 1 to 65536 elements", loc);
      t->array.push_back(n);
    }
  }

  // In 64 bits, every step within int's range: no signed overflow, no INT_MIN / -1.
  int eval_int(const Expr& e) {
    long long v = eval_wide(e);
    if (v < INT_MIN || v > INT_MAX)
      fail("array size " + std::to_string(v) + " is out of range", e.loc);
    return static_cast<int>(v);
  }
  long long eval_wide(const Expr& e) {
    switch (e.kind) {
      case ExprKind::kLiteral: {
        long long v = std::strtoll(e.name.c_str(), nullptr, 0);
        return std::clamp(v, static_cast<long long>(INT_MIN) - 1,
                          static_cast<long long>(INT_MAX) + 1);
      }
      case ExprKind::kVar: {
        // The innermost declaration of the name decides (a local int N hides a global
        // static const int N).
        for (size_t k = int_consts_.size(); k-- > 0;) {
          auto it = int_consts_[k].find(e.name);
          if (it == int_consts_[k].end()) continue;
          if (it->second) return *it->second;
          break;
        }
        fail("array size '" + e.name + "' is not a constant integer", e.loc);
      }
      case ExprKind::kUnary: {
        long long a = eval_int(e.args[0]);
        if (e.name == "-") return -a;
        if (e.name == "+") return a;
        if (e.name == "~") return ~a;
        if (e.name == "!") return !a;
        break;
      }
      case ExprKind::kBinary: {
        long long a = eval_int(e.args[0]), b = eval_int(e.args[1]);
        if (e.name == "+") return a + b;
        if (e.name == "-") return a - b;
        if (e.name == "*") return a * b;
        if ((e.name == "/" || e.name == "%") && b != 0) return e.name == "/" ? a / b : a % b;
        if (e.name == "<<") return b >= 0 && b < 31 ? a * (1ll << b) : 0;
        if (e.name == ">>") return b >= 0 && b < 31 ? a >> b : 0;
        if (e.name == "&") return a & b;
        if (e.name == "|") return a | b;
        if (e.name == "^") return a ^ b;
        break;
      }
      case ExprKind::kCast:
      case ExprKind::kConstruct:
        if (e.args.size() == 1) return eval_int(e.args[0]);
        break;
      default:
        break;
    }
    fail("array size is not a constant integer", e.loc);
  }

  // Semantic, register, packoffset and annotations after a declarator.
  void parse_decl_suffix(VarDecl* v) {
    while (true) {
      if (!glsl() && is(":")) {
        next();
        if (is("register") || is("packoffset")) {
          next();
          skip_group();
          continue;
        }
        std::string s = identifier("a semantic");
        // Cg OpenGL state bindings: uniform float4x4 mvp : state.matrix.mvp,
        // state.light[0].position: kept whole, bound to the gl_ state when lowered.
        while (s == "state" || s.rfind("state.", 0) == 0) {
          if (accept(".")) {
            s += "." + identifier("a state name");
          } else if (is("[") && peek(1).kind == TokKind::kInt && peek(2).text == "]") {
            next();
            s += "[" + next().text + "]";
            next();
          } else {
            break;
          }
        }
        v->semantic = upper(s);
        continue;
      }
      if (!glsl() && is("<")) {
        note(peek().loc, "annotation on '" + v->name + "' skipped");
        skip_group();
        continue;
      }
      break;
    }
  }

  // ---- top level ------------------------------------------------------------------------
  void top_level() {
    std::string comment = peek().comment;
    Loc loc = peek().loc;
    if (accept(";")) return;
    if (!glsl() && is("[")) {  // [maxvertexcount(3)] and the like before a function
      skip_group();
      return;
    }
    if (is("precision") && glsl()) {
      next();
      std::string text;
      while (!is(";") && !at_end()) text += (text.empty() ? "" : " ") + next().text;
      expect(";");
      ir::Decl d;
      d.kind = ir::DeclKind::kPrecision;
      d.text = text;
      module_.decls.push_back(std::move(d));
      return;
    }
    if (!glsl() && (is("technique") || is("technique9") || is("technique10") || is("technique11") ||
                    is("pass"))) {
      std::string w = next().text;
      while (!is("{") && !at_end()) next();
      if (at_end()) fail("expected '{' after " + w, loc);
      skip_group();
      note(loc, "effect-file block '" + w + "' skipped");
      return;
    }
    if (dialect_ == Dialect::kCg && is_geometry_prefix(peek().text) &&
        peek(1).kind == TokKind::kIdent) {
      // A Cg geometry program (TRIANGLE TRIANGLE_OUT void gs(AttribArray<float4> p :
      // POSITION) { ... emitVertex(...); }) beside the stages: the targets have no geometry
      // stage, so it is skipped whole, and what only it reaches goes with it.
      std::string prefixes;
      while (is_geometry_prefix(peek().text))
        prefixes += (prefixes.empty() ? "" : " ") + next().text;
      std::string name;
      while (!at_end() && !is("{") && !is(";")) {
        if (peek(1).text == "(" && peek().kind == TokKind::kIdent && name.empty())
          name = peek().text;
        if (is("(") || is("[") || (is("<") && name.empty())) {
          skip_group();
        } else {
          next();
        }
      }
      if (is("{")) skip_group();
      accept(";");
      note(loc, "Cg geometry program '" + name + "' (" + prefixes +
                    ") skipped: the targets have vertex and fragment stages only");
      return;
    }
    if (!glsl() && (is("cbuffer") || is("tbuffer"))) {
      next();
      identifier("a cbuffer name");
      if (accept(":")) {
        next();
        if (is("(")) skip_group();
      }
      expect("{");
      while (!accept("}")) {
        if (at_end()) fail("unterminated cbuffer", loc);
        global_declaration(peek().comment, peek().loc, Storage::kUniform);
      }
      accept(";");
      return;
    }
    if (is("typedef")) {
      parse_typedef(comment);
      return;
    }
    if (glsl() && is("invariant") && peek(1).kind == TokKind::kIdent && peek(2).text == ";") {
      next();
      next();
      next();
      return;
    }
    // GLSL interface block: uniform Name { ... } [instance];
    if (glsl() && peek().kind == TokKind::kIdent && is_qualifier_word(peek().text)) {
      size_t k = 0;
      while (peek(k).kind == TokKind::kIdent && is_qualifier_word(peek(k).text)) {
        if (peek(k).text == "layout") {
          ++k;
          int level = 0;
          do {
            if (peek(k).text == "(") ++level;
            if (peek(k).text == ")") --level;
            ++k;
          } while (level > 0 && peek(k).kind != TokKind::kEnd);
          continue;
        }
        ++k;
      }
      if (peek(k).kind == TokKind::kIdent && peek(k + 1).text == "{" &&
          !structs_.count(peek(k).text)) {
        interface_block(comment);
        return;
      }
    }
    global_declaration(comment, loc, Storage::kNone);
  }

  // typedef T name [dims], ...; at the top level or in a function (DX9 HLSL allows both; the
  // name is known from here on, to the end of the input).
  void parse_typedef(const std::string& comment) {
    expect("typedef");
    ir::Qualifiers q = parse_qualifiers();
    (void)q;
    Type t = is("struct") && peek(2).text == "{"   ? parse_struct(comment)
             : is("struct") && peek(1).text == "{" ? parse_struct(comment)
                                                   : parse_type();
    do {
      std::string name = identifier("a typedef name");
      Type alias = t;
      parse_array_dims(&alias);
      typedefs_[name] = alias;
    } while (accept(","));
    expect(";");
  }

  void interface_block(const std::string& comment) {
    ir::Qualifiers q = parse_qualifiers();
    Loc loc = peek().loc;
    std::string block = identifier("a block name");
    expect("{");
    ir::StructDef s;
    s.name = block;
    s.loc = loc;
    while (!accept("}")) {
      if (at_end()) fail("unterminated interface block", loc);
      ir::Qualifiers mq = parse_qualifiers();
      Type t = parse_type();
      do {
        VarDecl m;
        m.loc = peek().loc;
        m.name = identifier("a member name");
        m.type = t;
        m.qual = mq;
        parse_array_dims(&m.type);
        s.members.push_back(std::move(m));
      } while (accept(","));
      expect(";");
    }
    if (peek().kind == TokKind::kIdent) {
      std::string instance = next().text;
      Type t;
      t.base = Base::kStruct;
      t.name = block;
      parse_array_dims(&t);
      expect(";");
      define_struct(s);
      ir::Decl sd;
      sd.kind = ir::DeclKind::kStruct;
      sd.struct_def = s;
      sd.struct_def.comment = comment;
      module_.decls.push_back(std::move(sd));
      ir::Decl vd;
      vd.kind = ir::DeclKind::kVar;
      VarDecl v;
      v.name = instance;
      v.type = t;
      v.qual = q;
      v.loc = loc;
      vd.vars.push_back(std::move(v));
      module_.decls.push_back(std::move(vd));
      return;
    }
    expect(";");
    ir::Decl vd;
    vd.kind = ir::DeclKind::kVar;
    for (auto& m : s.members) {
      VarDecl v = m;
      v.qual.storage = q.storage;
      vd.vars.push_back(std::move(v));
    }
    vd.vars[0].comment = comment;
    module_.decls.push_back(std::move(vd));
  }

  // A struct type's name is known from here on. Struct types nest too (a member of a struct
  // type), and the passes that follow types recurse (initialiser lists, flattened varyings):
  // at most kMaxNesting deep.
  void define_struct(const ir::StructDef& s) {
    int depth = 1;
    for (const VarDecl& m : s.members) {
      auto it =
          m.type.base == Base::kStruct ? struct_depth_.find(m.type.name) : struct_depth_.end();
      if (it != struct_depth_.end()) depth = std::max(depth, it->second + 1);
    }
    if (depth > kMaxNesting)
      fail(too_deep_message("struct types", "members of struct types"), s.loc);
    struct_depth_[s.name] = depth;
    structs_.insert(s.name);
  }

  Type parse_struct(const std::string& comment) {
    Nest nest(this);
    Loc loc = peek().loc;
    expect("struct");
    std::string name;
    if (peek().kind == TokKind::kIdent) name = next().text;
    if (name.empty()) name = "slc_anon_" + std::to_string(++anon_);
    ir::StructDef s;
    s.name = name;
    s.loc = loc;
    s.comment = comment;
    expect("{", "to open the struct");
    while (!accept("}")) {
      if (at_end()) fail("unterminated struct '" + name + "'", loc);
      std::string mc = peek().comment;
      ir::Qualifiers q = parse_qualifiers();
      Type t = is("struct") && (peek(1).text == "{" || peek(2).text == "{") ? parse_struct("")
                                                                            : parse_type();
      do {
        VarDecl m;
        m.loc = peek().loc;
        m.comment = mc;
        mc.clear();
        m.name = identifier("a member name");
        m.type = t;
        m.qual = q;
        parse_array_dims(&m.type);
        parse_decl_suffix(&m);
        if (is("=")) fail("struct members cannot have initialisers");
        s.members.push_back(std::move(m));
      } while (accept(","));
      expect(";", "after the struct member");
    }
    define_struct(s);
    ir::Decl d;
    d.kind = ir::DeclKind::kStruct;
    d.struct_def = std::move(s);
    module_.decls.push_back(std::move(d));
    Type t;
    t.base = Base::kStruct;
    t.name = name;
    return t;
  }

  void global_declaration(const std::string& comment, Loc loc, Storage forced) {
    bool is_inline = false;
    ir::Qualifiers q = parse_qualifiers(&is_inline);
    if (forced != Storage::kNone) q.storage = forced;
    if (is("struct") && (peek(1).text == "{" || peek(2).text == "{")) {
      Type t = parse_struct(comment);
      if (accept(";")) return;
      declarators(t, q, comment, loc, &module_.decls, nullptr);
      return;
    }
    if (!glsl() && peek().kind == TokKind::kIdent && peek(1).kind == TokKind::kIdent &&
        (is("BlendState") || is("DepthStencilState") || is("RasterizerState"))) {
      // D3D10/11 effect-file render states: BlendState NoBlend { BlendEnable[0] = FALSE; };
      Loc sl = peek().loc;
      std::string what = next().text;
      std::string name = next().text;
      if (is("{")) skip_group();
      expect(";", "after the declaration");
      note(sl, what + " '" + name + "' skipped (render state is the host's)");
      return;
    }
    if (!glsl() && peek().kind == TokKind::kIdent && peek(1).kind == TokKind::kIdent &&
        (is("VertexShader") || is("PixelShader") || is("vertexshader") || is("pixelshader") ||
         is("GeometryShader"))) {
      // Effect-file shader objects: VertexShader vsArray[2] = { compile vs_1_1 VS(1), ... };
      Loc sl = peek().loc;
      std::string what = next().text;
      std::string name = next().text;
      while (!at_end() && !is(";")) {
        if (is("{") || is("(") || is("[")) {
          skip_group();
        } else {
          next();
        }
      }
      expect(";", "after the declaration");
      note(sl, what + " '" + name + "' skipped (an effect-file shader object)");
      return;
    }
    if (type_length(0) == 0) {
      if (at_end()) fail("unexpected end of input");
      fail("expected a declaration, found '" + peek().text + "'");
    }
    Type t = parse_type();
    if (q.storage == Storage::kNone && !glsl()) {
      // HLSL/Cg: a function returning a type, or a global; decided below.
    }
    if (peek().kind == TokKind::kIdent && peek(1).text == "(") {
      function(t, comment, loc, is_inline);
      return;
    }
    declarators(t, q, comment, loc, &module_.decls, nullptr);
  }

  // name [dims] [: semantic] [= init] {, ...} ;  into a global Decl or a local Stmt.
  void declarators(const Type& t, const ir::Qualifiers& q, const std::string& comment, Loc loc,
                   std::vector<ir::Decl>* globals, Stmt* local) {
    std::vector<VarDecl> vars;
    // DX9 texture objects (texture, texture2D) only feed sampler_state blocks; an SM4 Texture2D
    // (typed) is sampled itself (t.Sample(s, uv)) and stays, as a sampler.
    bool skip =
        (t.name == "texture-object" && t.sampler == SamplerKind::kAny) || t.name == "string";
    do {
      VarDecl v;
      v.loc = peek().loc;
      v.name = identifier("a variable name");
      v.type = t;
      v.qual = q;
      v.comment = vars.empty() ? comment : "";
      parse_array_dims(&v.type);
      parse_decl_suffix(&v);
      if (!glsl() && globals && t.base == Base::kSampler && is("{")) {
        // D3D10 effect style: SamplerState s { Filter = ...; AddressU = Wrap; };
        Loc sl = peek().loc;
        skip_group();
        note(sl, "sampler state block for '" + v.name + "' skipped (texture state is the host's)");
      } else if (accept("=")) {
        if (is("sampler_state") || (is("{") && t.base == Base::kSampler)) {
          Loc sl = peek().loc;
          accept("sampler_state");
          skip_group();
          note(sl, "sampler_state for '" + v.name + "' skipped (texture state is the host's)");
        } else if (skip && is("<")) {
          skip_group();
        } else if (t.name == "string" && peek().kind == TokKind::kString) {
          // An effect file's string description = "..." (adjacent literals join).
          while (peek().kind == TokKind::kString) next();
        } else {
          v.init = std::make_unique<Expr>(initializer());
        }
      }
      // What the name means in array sizes from here on in this scope: a constant integer, or
      // nothing (a variable that hides an outer constant).
      std::optional<int> value;
      if (v.init && v.type.is_scalar() && v.type.is_integer() &&
          (q.is_const || q.storage == Storage::kConst || q.storage == Storage::kStatic)) {
        try {
          value = eval_int(*v.init);
        } catch (const ParseError&) {
        }
      }
      int_consts_.back()[v.name] = value;
      vars.push_back(std::move(v));
    } while (accept(","));
    if (!glsl() && is("<")) skip_group();
    expect(";", "after the declaration");
    if (skip) {
      note(loc, "DX9 " + t.name + " declaration skipped");
      return;
    }
    if (globals) {
      ir::Decl d;
      d.kind = ir::DeclKind::kVar;
      d.vars = std::move(vars);
      globals->push_back(std::move(d));
    } else {
      local->kind = StmtKind::kDecl;
      local->decls = std::move(vars);
    }
  }

  Expr initializer() {
    if (is("{")) {
      Nest nest(this);
      Expr list;
      list.kind = ExprKind::kInitList;
      list.loc = next().loc;
      int h = 0;
      while (!accept("}")) {
        list.args.push_back(initializer());
        h = std::max(h, height_);
        if (!accept(",")) {
          expect("}", "to close the initialiser list");
          break;
        }
      }
      set_height(1 + h, list.loc);
      return list;
    }
    return assignment();
  }

  void function(const Type& return_type, const std::string& comment, Loc loc, bool is_inline) {
    ir::Function f;
    f.return_type = return_type;
    f.loc = loc;
    f.comment = comment;
    f.is_inline = is_inline;
    f.name = next().text;
    ConstScope scope(this);  // the parameters and the body
    expect("(");
    if (is("void") && peek(1).text == ")") next();
    while (!accept(")")) {
      VarDecl p;
      p.comment = peek().comment;
      p.qual = parse_qualifiers();
      p.loc = peek().loc;
      p.type = parse_type();
      if (peek().kind == TokKind::kIdent) {
        p.loc = peek().loc;
        p.name = next().text;
      }
      parse_array_dims(&p.type);
      parse_decl_suffix(&p);
      if (accept("=")) p.init = std::make_unique<Expr>(assignment());
      if (!p.name.empty()) int_consts_.back()[p.name] = std::nullopt;
      f.params.push_back(std::move(p));
      if (!accept(",")) {
        expect(")", "to close the parameter list");
        break;
      }
    }
    if (!glsl() && accept(":")) f.return_semantic = upper(identifier("a semantic"));
    if (accept(";")) {
      f.has_body = false;
    } else {
      f.has_body = true;
      f.body = block();
    }
    ir::Decl d;
    d.kind = ir::DeclKind::kFunction;
    d.function = std::move(f);
    module_.decls.push_back(std::move(d));
  }

  // ---- statements -----------------------------------------------------------------------
  // A scope of int_consts_ while it lives.
  struct ConstScope {
    explicit ConstScope(Parser* p) : p_(p) { p_->int_consts_.emplace_back(); }
    ~ConstScope() { p_->int_consts_.pop_back(); }
    ConstScope(const ConstScope&) = delete;
    ConstScope& operator=(const ConstScope&) = delete;
    Parser* p_;
  };

  Stmt block() {
    ConstScope scope(this);
    Stmt s;
    s.kind = StmtKind::kBlock;
    s.loc = peek().loc;
    s.comment = peek().comment;
    expect("{");
    while (!is("}")) {
      if (at_end())
        fail("missing '}' to close the block opened at line " + std::to_string(s.loc.line));
      s.body.push_back(statement());
    }
    if (!peek().comment.empty()) {
      Stmt c;
      c.kind = StmtKind::kEmpty;
      c.comment = peek().comment;
      s.body.push_back(std::move(c));
    }
    next();
    return s;
  }

  bool starts_declaration() const {
    if (peek().kind != TokKind::kIdent) return false;
    if (is_qualifier_word(peek().text)) {
      if (!glsl() && (peek().text == "in" || peek().text == "out") &&
          peek(1).kind != TokKind::kIdent) {
        return false;
      }
      return true;
    }
    if (is("struct")) return true;
    size_t n = type_length(0);
    if (n == 0) return false;
    return peek(n).kind == TokKind::kIdent;
  }

  Stmt statement() {
    Nest nest(this, /*statement=*/true);
    Stmt s;
    s.loc = peek().loc;
    s.comment = peek().comment;
    std::string attributes;
    while (!glsl() && is("[")) {  // [unroll], [loop], [branch], [flatten], [unroll(4)]
      size_t start = pos_;
      skip_group();
      for (size_t k = start; k < pos_; ++k) attributes += toks_[k].text;
    }
    s.attributes = attributes;
    if (is("{")) {
      Stmt b = block();
      b.comment = s.comment;
      return b;
    }
    if (accept(";")) {
      s.kind = StmtKind::kEmpty;
      return s;
    }
    if (accept("if")) {
      s.kind = StmtKind::kIf;
      expect("(");
      if (!glsl() && starts_declaration()) {
        // if (float x = p.x) ... (C++, which some HLSL compilers take): { float x = p.x;
        // if (x) ... }, x seen in both branches. The block counts towards the depth limit.
        Nest block_level(this, /*statement=*/true);
        Loc dl = peek().loc;
        Stmt decl;
        decl.kind = StmtKind::kDecl;
        decl.loc = dl;
        VarDecl v;
        v.qual = parse_qualifiers();
        v.type = parse_type();
        v.loc = peek().loc;
        v.name = identifier("a variable name");
        expect("=", "after the variable declared in the condition");
        v.init = std::make_unique<Expr>(assignment());
        warn(dl, "a declaration in an if condition: '" + v.name + "' is declared before the if");
        int_consts_.back()[v.name] = std::nullopt;
        s.expr = make(ExprKind::kVar, v.name, v.loc);
        decl.decls.push_back(std::move(v));
        expect(")");
        s.body.push_back(statement());
        if (accept("else")) s.body.push_back(statement());
        Stmt b;
        b.kind = StmtKind::kBlock;
        b.loc = s.loc;
        b.comment = s.comment;
        s.comment.clear();
        b.body.push_back(std::move(decl));
        b.body.push_back(std::move(s));
        return b;
      }
      s.expr = expression();
      expect(")");
      s.body.push_back(statement());
      if (accept("else")) s.body.push_back(statement());
      return s;
    }
    if (accept("for")) {
      ConstScope scope(this);  // the init's variables
      s.kind = StmtKind::kFor;
      expect("(");
      Stmt init;
      if (accept(";")) {
        init.kind = StmtKind::kEmpty;
      } else if (starts_declaration()) {
        init = local_declaration();
      } else {
        init.kind = StmtKind::kExpr;
        init.expr = expression();
        expect(";");
      }
      s.body.push_back(std::move(init));
      if (!is(";")) {
        s.expr = expression();
        s.has_expr = true;
      }
      expect(";");
      if (!is(")")) {
        s.step = expression();
        s.has_step = true;
      }
      expect(")");
      s.body.push_back(statement());
      return s;
    }
    if (accept("while")) {
      s.kind = StmtKind::kWhile;
      expect("(");
      s.expr = expression();
      s.has_expr = true;
      expect(")");
      s.body.push_back(statement());
      return s;
    }
    if (accept("do")) {
      s.kind = StmtKind::kDoWhile;
      s.body.push_back(statement());
      expect("while");
      expect("(");
      s.expr = expression();
      s.has_expr = true;
      expect(")");
      expect(";");
      return s;
    }
    if (accept("return")) {
      s.kind = StmtKind::kReturn;
      if (!is(";")) {
        s.expr = expression();
        s.has_expr = true;
      }
      expect(";", "after return");
      return s;
    }
    if (!glsl() && is("typedef")) {
      parse_typedef("");
      s.kind = StmtKind::kEmpty;
      return s;
    }
    if (accept("break")) {
      s.kind = StmtKind::kBreak;
      expect(";");
      return s;
    }
    if (accept("continue")) {
      s.kind = StmtKind::kContinue;
      expect(";");
      return s;
    }
    if (accept("discard")) {
      s.kind = StmtKind::kDiscard;
      expect(";");
      return s;
    }
    if (accept("switch")) {
      s.kind = StmtKind::kSwitch;
      expect("(");
      s.expr = expression();
      expect(")");
      expect("{");
      while (!accept("}")) {
        if (at_end()) fail("unterminated switch", s.loc);
        Stmt c;
        c.kind = StmtKind::kCase;
        c.loc = peek().loc;
        if (accept("case")) {
          c.expr = conditional();
          c.has_expr = true;
        } else {
          expect("default", "or 'case'");
        }
        expect(":");
        while (!is("case") && !is("default") && !is("}") && !at_end()) {
          c.body.push_back(statement());
        }
        s.body.push_back(std::move(c));
      }
      return s;
    }
    if (starts_declaration()) return local_declaration();
    if (peek().kind == TokKind::kIdent && peek(1).kind == TokKind::kIdent) {
      fail("unknown type '" + peek().text + "'");
    }
    s.kind = StmtKind::kExpr;
    s.expr = expression();
    expect(";", "after the expression");
    return s;
  }

  Stmt local_declaration() {
    Stmt s;
    s.loc = peek().loc;
    s.comment = peek().comment;
    ir::Qualifiers q = parse_qualifiers();
    Type t;
    if (is("struct") && (peek(1).text == "{" || peek(2).text == "{")) {
      // A local struct type: its definition goes to the top level, before the function
      // being parsed (which is appended only when its body is done).
      t = parse_struct("");
      if (accept(";")) {
        s.kind = StmtKind::kEmpty;
        return s;
      }
    } else {
      t = parse_type();
    }
    declarators(t, q, s.comment, s.loc, nullptr, &s);
    return s;
  }

  // ---- expressions ----------------------------------------------------------------------
  Expr make(ExprKind kind, std::string name, Loc loc) {
    Expr e;
    e.kind = kind;
    e.name = std::move(name);
    e.loc = loc;
    return e;
  }

  Expr expression() {
    Expr e = assignment();
    if (is(",")) {
      int h = height_;
      Expr c = make(ExprKind::kComma, ",", e.loc);
      c.args.push_back(std::move(e));
      while (accept(",")) {
        c.args.push_back(assignment());
        h = std::max(h, height_);
      }
      set_height(1 + h, c.loc);
      return c;
    }
    return e;
  }

  static bool is_assign_op(const std::string& t) {
    // =, op= for + - * / % & | ^, <<=, >>=
    if (t == "=") return true;
    if (t.size() == 2) return t[1] == '=' && std::strchr("+-*/%&|^", t[0]) != nullptr;
    return t == "<<=" || t == ">>=";
  }

  Expr assignment() {
    Expr lhs = conditional();
    if (peek().kind == TokKind::kPunct && is_assign_op(peek().text)) {
      int h = height_;
      const Token& op = next();
      Expr a = make(ExprKind::kAssign, op.text, op.loc);
      a.glsl_op = glsl();
      a.args.push_back(std::move(lhs));
      {
        Nest nest(this);  // a = b = c ...: the right side recurses
        a.args.push_back(assignment());
      }
      set_height(1 + std::max(h, height_), a.loc);
      return a;
    }
    return lhs;
  }

  Expr conditional() {
    Expr c = binary(0);
    if (is("?")) {
      Nest nest(this);  // a ? b : c ? d : e ...: the branches recurse
      int h = height_;
      const Token& q = next();
      Expr t = make(ExprKind::kTernary, "?", q.loc);
      t.args.push_back(std::move(c));
      t.args.push_back(assignment());
      h = std::max(h, height_);
      expect(":", "in the ?: expression");
      t.args.push_back(assignment());
      set_height(1 + std::max(h, height_), t.loc);
      return t;
    }
    return c;
  }

  static int binary_precedence(const std::string& op) {
    if (op.empty() || op.size() > 2) return -1;
    char a = op[0], b = op.size() > 1 ? op[1] : '\0';
    switch (a) {
      case '|':
        return b == '|' ? 1 : b == '\0' ? 4 : -1;
      case '^':
        return b == '^' ? 2 : b == '\0' ? 5 : -1;
      case '&':
        return b == '&' ? 3 : b == '\0' ? 6 : -1;
      case '=':
        return b == '=' ? 7 : -1;
      case '!':
        return b == '=' ? 7 : -1;
      case '<':
        return b == '\0' || b == '=' ? 8 : b == '<' ? 9 : -1;
      case '>':
        return b == '\0' || b == '=' ? 8 : b == '>' ? 9 : -1;
      case '+':
      case '-':
        return b == '\0' ? 10 : -1;
      case '*':
      case '/':
      case '%':
        return b == '\0' ? 11 : -1;
      default:
        return -1;
    }
  }

  Expr binary(int min_prec) {
    Expr lhs = unary();
    int h = height_;
    while (peek().kind == TokKind::kPunct) {
      std::string op = peek().text;
      if (op == "^" && is("^", 1)) op = "^^";
      int p = binary_precedence(op);
      if (p < 0 || p <= min_prec) break;
      const Token& t = next();
      if (op == "^^") next();
      Expr rhs = binary(p);
      Expr b = make(ExprKind::kBinary, op, t.loc);
      b.glsl_op = glsl();
      b.args.push_back(std::move(lhs));
      b.args.push_back(std::move(rhs));
      lhs = std::move(b);
      h = 1 + std::max(h, height_);
      set_height(h, t.loc);
    }
    height_ = h;
    return lhs;
  }

  Expr unary() {
    Nest nest(this);
    const Token& t = peek();
    if (t.kind == TokKind::kPunct) {
      if (t.text == "-" || t.text == "+" || t.text == "!" || t.text == "~") {
        const Token& op = next();
        Expr u = make(ExprKind::kUnary, op.text, op.loc);
        u.glsl_op = glsl();
        u.args.push_back(unary());
        set_height(1 + height_, u.loc);
        return u;
      }
      if (t.text == "++" || t.text == "--") {
        const Token& op = next();
        Expr u = make(ExprKind::kUnary, op.text + "pre", op.loc);
        u.args.push_back(unary());
        set_height(1 + height_, u.loc);
        return u;
      }
      // C-style cast (Cg/HLSL; GLSL has none): (float3)v, (float3x3)m, (int)x
      if (t.text == "(" && !glsl()) {
        size_t n = type_length(1);
        // (float[3])v: an array type in a cast
        while (n > 0 && peek(1 + n).text == "[" && peek(2 + n).kind == TokKind::kInt &&
               peek(3 + n).text == "]") {
          n += 3;
        }
        if (n > 0 && peek(1 + n).text == ")") {
          Loc loc = next().loc;
          Type ty = parse_type();
          parse_array_dims(&ty);
          expect(")");
          Expr c = make(ExprKind::kCast, "", loc);
          c.type = ty;
          c.args.push_back(unary());
          set_height(1 + height_, c.loc);
          return c;
        }
      }
    }
    return postfix(primary());
  }

  Expr postfix(Expr e) {
    int h = height_;
    while (true) {
      if (is("[")) {
        Loc loc = next().loc;
        Expr idx = make(ExprKind::kIndex, "[]", loc);
        idx.matrix_row = !glsl();
        idx.args.push_back(std::move(e));
        idx.args.push_back(expression());
        expect("]");
        e = std::move(idx);
        h = 1 + std::max(h, height_);
        set_height(h, loc);
      } else if (is(".")) {
        Loc loc = next().loc;
        std::string name = identifier("a member name after '.'");
        if (is("(")) {  // method: tex.Sample(s, uv), arr.length()
          Expr call = make(ExprKind::kCall, "." + name, loc);
          call.args.push_back(std::move(e));
          h = 1 + std::max(h, call_arguments(&call));
          set_height(h, loc);
          e = std::move(call);
          continue;
        }
        Expr m = make(ExprKind::kMember, name, loc);
        m.args.push_back(std::move(e));
        e = std::move(m);
        set_height(++h, loc);
      } else if (is("++") || is("--")) {
        const Token& op = next();
        Expr u = make(ExprKind::kUnary, "post" + op.text, op.loc);
        u.args.push_back(std::move(e));
        e = std::move(u);
        set_height(++h, op.loc);
      } else {
        height_ = h;
        return e;
      }
    }
  }

  // Returns the height of the tallest argument (0 for none).
  int call_arguments(Expr* call) {
    expect("(");
    if (is("void") && peek(1).text == ")") next();
    int h = 0;
    while (!accept(")")) {
      call->args.push_back(assignment());
      h = std::max(h, height_);
      if (!glsl() && is(":") && peek(1).kind == TokKind::kIdent) {
        // Cg geometry programs: emitVertex(p : POSITION, c : COLOR0). The semantics go (no
        // target has a geometry stage; a reached emitVertex is an unknown function).
        next();
        next();
      }
      if (!accept(",")) {
        expect(")", "to close the argument list");
        break;
      }
    }
    return h;
  }

  Expr primary() {
    const Token& t = peek();
    Loc loc = t.loc;
    if (t.kind == TokKind::kFloat && t.text.find('#') != std::string::npos) {
      // Microsoft's printed infinity and NaN, 1.#INF and 1.#QNAN / 1.#IND: 1.0 / 0.0 and
      // 0.0 / 0.0, which every target folds.
      next();
      bool inf = t.text.find("INF") != std::string::npos;
      Expr e = make(ExprKind::kBinary, "/", loc);
      Expr num = make(ExprKind::kLiteral, inf ? "1.0" : "0.0", loc);
      num.type = ir::scalar(Base::kFloat);
      Expr den = make(ExprKind::kLiteral, "0.0", loc);
      den.type = ir::scalar(Base::kFloat);
      e.args.push_back(std::move(num));
      e.args.push_back(std::move(den));
      set_height(2, loc);
      return e;
    }
    if (t.kind == TokKind::kInt || t.kind == TokKind::kFloat) {
      next();
      Expr e = make(ExprKind::kLiteral, t.text, loc);
      e.type = ir::scalar(t.kind == TokKind::kFloat ? Base::kFloat : Base::kInt);
      std::string& s = e.name;
      // Normalise suffixes: 1.0f -> 1.0, 1.0h -> half, 3u -> uint.
      while (!s.empty() && std::strchr("fFhHlL", s.back()) && s.rfind("0x", 0) != 0) {
        if (s.back() == 'h' || s.back() == 'H') e.type = ir::scalar(Base::kHalf);
        s.pop_back();
      }
      if (!s.empty() && (s.back() == 'u' || s.back() == 'U')) {
        s.pop_back();
        e.type = ir::scalar(Base::kUint);
      }
      if (e.type.is_floating() && s.find_first_of(".eE") == std::string::npos) s += ".0";
      if (e.type.is_floating() && s.back() == '.') s += "0";
      if (e.type.is_floating() && s.front() == '.') s = "0" + s;
      set_height(1, loc);
      return e;
    }
    if (t.kind == TokKind::kIdent && !glsl() && t.text == "glstate" && peek(1).text == ".") {
      // Cg glstate.matrix.mvp, glstate.light[0].diffuse: a uniform bound to that state.
      std::string path = "state";
      next();
      while (true) {
        if (accept(".")) {
          path += "." + identifier("a state name");
        } else if (is("[") && peek(1).kind == TokKind::kInt && peek(2).text == "]") {
          next();
          path += "[" + next().text + "]";
          next();
        } else {
          break;
        }
      }
      std::string name = "glstate";
      for (char c : path.substr(5)) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      Type ty = path.rfind("state.matrix.", 0) == 0 ? ir::matrix(Base::kFloat, 4, 4)
                                                    : ir::vector(Base::kFloat, 4);
      if (glstate_names_.insert(name).second) {
        ir::Decl d;
        d.kind = ir::DeclKind::kVar;
        VarDecl v;
        v.name = name;
        v.type = ty;
        v.qual.storage = Storage::kUniform;
        v.semantic = upper(path);
        v.loc = loc;
        d.vars.push_back(std::move(v));
        glstate_decls_.push_back(std::move(d));  // go first, newest first (run)
      }
      set_height(1, loc);
      return make(ExprKind::kVar, name, loc);
    }
    if (t.kind == TokKind::kIdent) {
      if (t.text == "true" || t.text == "false") {
        next();
        Expr e = make(ExprKind::kLiteral, t.text, loc);
        e.type = ir::scalar(Base::kBool);
        set_height(1, loc);
        return e;
      }
      size_t n = type_length(0);
      if (n > 0 && (peek(n).text == "(" || peek(n).text == "[")) {
        Type ty = parse_type();
        if (is("[")) {
          parse_array_dims(&ty);
        }
        Expr c = make(ExprKind::kConstruct, "", loc);
        c.type = ty;
        c.row_major = !glsl();
        set_height(1 + call_arguments(&c), loc);
        return c;
      }
      std::string name = next().text;
      if (is("(")) {
        Expr call = make(ExprKind::kCall, name, loc);
        set_height(1 + call_arguments(&call), loc);
        return call;
      }
      set_height(1, loc);
      return make(ExprKind::kVar, name, loc);
    }
    if (accept("(")) {
      Expr e = expression();
      expect(")", "to close the parenthesis");
      return e;
    }
    if (!glsl() && is("{")) return initializer();
    if (at_end()) fail("unexpected end of input in an expression");
    fail("expected an expression, found '" + t.text + "'");
  }

 private:
  const std::vector<Token>& toks_;
  size_t pos_ = 0;
  Dialect dialect_;
  std::vector<ParseNote>* notes_;
  ir::Module module_;
  std::set<std::string> structs_;
  std::map<std::string, Type> typedefs_;
  // Integer constants for array sizes, by scope (global first); nullopt: a variable of that
  // name, which hides any outer constant.
  std::vector<std::map<std::string, std::optional<int>>> int_consts_ =
      std::vector<std::map<std::string, std::optional<int>>>(1);
  int anon_ = 0;
  std::map<std::string, int> struct_depth_;  // 1: only members of other types
  std::set<std::string> glstate_names_;      // the uniforms made for glstate.* names
  std::vector<ir::Decl> glstate_decls_;
  int nest_ = 0;        // recursive parse functions running (Nest)
  int stmt_depth_ = 0;  // statements open around the current token
  int height_ = 0;      // of the expression the last expression function returned
};

}  // namespace

ir::Module parse(const Preprocessed& input, Dialect dialect, ir::StageKind stage,
                 std::vector<ParseNote>* notes) {
  Parser p(input, dialect, stage, notes);
  ir::Module m = p.run();
  return m;
}

ir::Expr parse_glsl_expression(std::string_view text) {
  PreprocessOptions options;
  options.glsl = true;
  Preprocessed pre = preprocess(text, options);
  Parser p(pre, Dialect::kGlsl, ir::StageKind::kVertex, nullptr);
  return p.expression_only();
}

}  // namespace sx3d::slc::front

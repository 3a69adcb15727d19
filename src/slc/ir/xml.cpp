// GCC 12 reports a false -Wrestrict inside std::string concatenation (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include "slc/ir/xml.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <string_view>
#include <vector>

#include "base/error.h"
#include "base/xml_scan.h"
#include "slc/ir/check.h"
#include "slc/limits.h"

namespace sx3d::slc::ir {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

const std::map<std::string, std::string>& unary_names() {
  static const std::map<std::string, std::string> k = {
      {"-", "op_neg"},          {"+", "op_plus"},        {"!", "op_not"},
      {"~", "op_bitnot"},       {"++pre", "op_preinc"},  {"--pre", "op_predec"},
      {"post++", "op_postinc"}, {"post--", "op_postdec"}};
  return k;
}

const std::map<std::string, std::string>& binary_names() {
  static const std::map<std::string, std::string> k = {{"+", "op_add"},
                                                       {"-", "op_sub"},
                                                       {"*", "op_mul"},
                                                       {"/", "op_div"},
                                                       {"%", "op_mod"},
                                                       {"<", "op_lt"},
                                                       {">", "op_gt"},
                                                       {"<=", "op_le"},
                                                       {">=", "op_ge"},
                                                       {"==", "op_eq"},
                                                       {"!=", "op_ne"},
                                                       {"&&", "op_and"},
                                                       {"||", "op_or"},
                                                       {"^^", "op_xor"},
                                                       {"&", "op_bitand"},
                                                       {"|", "op_bitor"},
                                                       {"^", "op_bitxor"},
                                                       {"<<", "op_shl"},
                                                       {">>", "op_shr"},
                                                       {"=", "op_assign"},
                                                       {"+=", "op_add_assign"},
                                                       {"-=", "op_sub_assign"},
                                                       {"*=", "op_mul_assign"},
                                                       {"/=", "op_div_assign"},
                                                       {"%=", "op_mod_assign"},
                                                       {"&=", "op_bitand_assign"},
                                                       {"|=", "op_bitor_assign"},
                                                       {"^=", "op_bitxor_assign"},
                                                       {"<<=", "op_shl_assign"},
                                                       {">>=", "op_shr_assign"}};
  return k;
}

template <typename M>
std::map<std::string, std::string> invert(const M& m) {
  std::map<std::string, std::string> r;
  for (auto& [a, b] : m) r[b] = a;
  return r;
}

const char* storage_name(Storage s) {
  switch (s) {
    case Storage::kNone:
      return "";
    case Storage::kConst:
      return "const";
    case Storage::kStatic:
      return "static";
    case Storage::kUniform:
      return "uniform";
    case Storage::kIn:
      return "in";
    case Storage::kOut:
      return "out";
    case Storage::kInOut:
      return "inout";
    case Storage::kShared:
      return "varying";
  }
  return "";
}

std::string dims_text(const Type& t) {
  std::string s;
  for (int d : t.array) {
    if (!s.empty()) s += ',';
    s += std::to_string(d);
  }
  return s;
}

// The output of tinyxml2's XMLPrinter (non-compact, entities escaped, declaration first),
// byte for byte, appended straight to one std::string: the writer runs on every conversion
// and XMLPrinter's per-call buffer pushes, strlen and entity table walks were most of its time.
class Printer {
 public:
  Printer() { out_.reserve(1 << 16); }

  void push_header() {
    prepare_for_new_node();
    out_ += "<?xml version=\"1.0\"?>";
  }

  void open(std::string_view name) {
    prepare_for_new_node();
    stack_.push_back(name);
    out_ += '<';
    out_ += name;
    just_opened_ = true;
    ++depth_;
  }

  void attr(const char* name, std::string_view value) {
    out_ += ' ';
    out_ += name;
    out_ += "=\"";
    escaped(value);
    out_ += '"';
  }
  void attr(const char* name, const std::string& value) { attr(name, std::string_view(value)); }
  void attr(const char* name, const char* value) { attr(name, std::string_view(value)); }
  void attr(const char* name, bool v) { attr(name, std::string_view(v ? "true" : "false")); }
  void attr(const char* name, int v) {
    char buf[16];
    int n = std::snprintf(buf, sizeof buf, "%d", v);
    attr(name, std::string_view(buf, static_cast<size_t>(n)));
  }

  void close() {
    --depth_;
    std::string_view name = stack_.back();
    stack_.pop_back();
    if (just_opened_) {
      out_ += "/>";
    } else {
      out_ += '\n';
      space(depth_);
      out_ += "</";
      out_ += name;
      out_ += '>';
    }
    if (depth_ == 0) out_ += '\n';
    just_opened_ = false;
  }

  std::string take() { return std::move(out_); }

 private:
  void prepare_for_new_node() {
    if (just_opened_) {
      just_opened_ = false;
      out_ += '>';
    }
    if (first_) {
      space(depth_);
    } else {
      out_ += '\n';
      space(depth_);
    }
    first_ = false;
  }

  void space(int depth) { out_.append(static_cast<size_t>(depth) * 4, ' '); }

  // Attribute values: the five entities, as XMLPrinter::PrintString(value, false); text ends
  // at a NUL as there.
  void escaped(std::string_view v) {
    size_t nul = v.find('\0');
    if (nul != std::string_view::npos) v = v.substr(0, nul);
    size_t from = 0;
    for (size_t k = 0; k < v.size(); ++k) {
      const char* entity = nullptr;
      switch (v[k]) {
        case '"':
          entity = "&quot;";
          break;
        case '&':
          entity = "&amp;";
          break;
        case '\'':
          entity = "&apos;";
          break;
        case '<':
          entity = "&lt;";
          break;
        case '>':
          entity = "&gt;";
          break;
        default:
          continue;
      }
      out_.append(v.data() + from, k - from);
      out_ += entity;
      from = k + 1;
    }
    out_.append(v.data() + from, v.size() - from);
  }

  std::string out_;
  std::vector<std::string_view> stack_;
  int depth_ = 0;
  bool just_opened_ = false;
  bool first_ = true;
};

class Writer {
 public:
  std::string run(const Module& m) {
    p_.push_header();
    p_.open("shader");
    p_.attr("version", 1);
    p_.attr("dialect", dialect_name(m.dialect));
    p_.attr("stage", m.stage == StageKind::kVertex ? "vertex" : "fragment");
    p_.attr("entry", m.entry);
    if (m.dialect == Dialect::kGlsl) {
      p_.attr("glsl-version", m.glsl_version);
      if (m.glsl_es) p_.attr("es", true);
    }
    for (const Decl& d : m.decls) decl(d);
    p_.close();
    return p_.take();
  }

 private:
  void type_attrs(const Type& t) {
    p_.attr("type", neutral_name(t));
    if (!t.array.empty()) p_.attr("array", dims_text(t));
  }

  void comment(const std::string& c) {
    if (!c.empty()) p_.attr("comment", c);
  }

  void var(const VarDecl& v, const char* tag) {
    p_.open(tag);
    p_.attr("name", v.name);
    type_attrs(v.type);
    const Qualifiers& q = v.qual;
    if (q.storage != Storage::kNone) p_.attr("storage", storage_name(q.storage));
    if (q.is_const && q.storage != Storage::kConst) p_.attr("const", true);
    if (q.attribute) p_.attr("attribute", true);
    if (q.varying) p_.attr("varying", true);
    if (q.flat) p_.attr("flat", true);
    if (q.centroid) p_.attr("centroid", true);
    if (q.noperspective) p_.attr("noperspective", true);
    if (q.invariant) p_.attr("invariant", true);
    if (!q.precision.empty()) p_.attr("precision", q.precision);
    if (q.row_major) p_.attr("row-major", true);
    if (q.column_major) p_.attr("column-major", true);
    if (q.location >= 0) p_.attr("location", q.location);
    if (!v.semantic.empty()) p_.attr("semantic", v.semantic);
    comment(v.comment);
    if (v.init) {
      p_.open("init");
      expr(*v.init);
      p_.close();
    }
    p_.close();
  }

  void decl(const Decl& d) {
    switch (d.kind) {
      case DeclKind::kStruct:
        p_.open("struct");
        p_.attr("name", d.struct_def.name);
        comment(d.struct_def.comment);
        for (const VarDecl& m : d.struct_def.members) var(m, "member");
        p_.close();
        break;
      case DeclKind::kVar:
        p_.open("global");
        for (const VarDecl& v : d.vars) var(v, "variable");
        p_.close();
        break;
      case DeclKind::kPrecision:
        p_.open("precision");
        p_.attr("value", d.text);
        p_.close();
        break;
      case DeclKind::kComment:
        p_.open("comment");
        p_.attr("text", d.text);
        p_.close();
        break;
      case DeclKind::kFunction: {
        const Function& f = d.function;
        p_.open("function");
        p_.attr("name", f.name);
        type_attrs(f.return_type);
        if (!f.return_semantic.empty()) p_.attr("semantic", f.return_semantic);
        if (f.is_inline) p_.attr("inline", true);
        comment(f.comment);
        for (const VarDecl& p : f.params) var(p, "param");
        if (f.has_body) stmt(f.body);
        p_.close();
        break;
      }
    }
  }

  void stmt(const Stmt& s) {
    static const char* const kNames[] = {"block",   "expr",  "decl",   "if",    "for",
                                         "while",   "do",    "return", "break", "continue",
                                         "discard", "empty", "switch", "case"};
    p_.open(kNames[static_cast<int>(s.kind)]);
    if (!s.attributes.empty()) p_.attr("attributes", s.attributes);
    comment(s.comment);
    switch (s.kind) {
      case StmtKind::kBlock:
        for (const Stmt& c : s.body) stmt(c);
        break;
      case StmtKind::kExpr:
        expr(s.expr);
        break;
      case StmtKind::kDecl:
        for (const VarDecl& v : s.decls) var(v, "variable");
        break;
      case StmtKind::kIf:
        wrap("condition", s.expr);
        wrap_stmt("then", s.body[0]);
        if (s.body.size() > 1) wrap_stmt("else", s.body[1]);
        break;
      case StmtKind::kFor:
        wrap_stmt("init", s.body[0]);
        if (s.has_expr) wrap("condition", s.expr);
        if (s.has_step) wrap("step", s.step);
        wrap_stmt("body", s.body[1]);
        break;
      case StmtKind::kWhile:
      case StmtKind::kDoWhile:
        wrap("condition", s.expr);
        wrap_stmt("body", s.body[0]);
        break;
      case StmtKind::kReturn:
        if (s.has_expr) expr(s.expr);
        break;
      case StmtKind::kSwitch:
        wrap("condition", s.expr);
        for (const Stmt& c : s.body) stmt(c);
        break;
      case StmtKind::kCase:
        if (s.has_expr) wrap("value", s.expr);
        for (const Stmt& c : s.body) stmt(c);
        break;
      default:
        break;
    }
    p_.close();
  }

  void wrap(const char* tag, const Expr& e) {
    p_.open(tag);
    expr(e);
    p_.close();
  }
  void wrap_stmt(const char* tag, const Stmt& s) {
    p_.open(tag);
    stmt(s);
    p_.close();
  }

  void expr(const Expr& e) {
    std::string_view tag;
    std::string func;  // func_NAME
    switch (e.kind) {
      case ExprKind::kLiteral:
        tag = "literal";
        break;
      case ExprKind::kVar:
        tag = "var";
        break;
      case ExprKind::kUnary:
        tag = unary_names().at(e.name);
        break;
      case ExprKind::kBinary:
      case ExprKind::kAssign:
        tag = binary_names().at(e.name);
        break;
      case ExprKind::kTernary:
        tag = "op_select";
        break;
      case ExprKind::kCall:
        tag = "call";
        break;
      case ExprKind::kBuiltin:
        func = "func_" + e.name;
        tag = func;
        break;
      case ExprKind::kConstruct:
        tag = "construct";
        break;
      case ExprKind::kCast:
        tag = "cast";
        break;
      case ExprKind::kIndex:
        tag = "index";
        break;
      case ExprKind::kMember:
        tag = e.swizzle ? "swizzle" : "member";
        break;
      case ExprKind::kMatrixElement:
        tag = "element";
        break;
      case ExprKind::kComma:
        tag = "op_comma";
        break;
      case ExprKind::kInitList:
        tag = "list";
        break;
    }
    p_.open(tag);
    type_attrs(e.type);
    switch (e.kind) {
      case ExprKind::kLiteral:
        p_.attr("value", e.name);
        break;
      case ExprKind::kVar:
      case ExprKind::kCall:
        p_.attr("name", e.name);
        break;
      case ExprKind::kMember:
        p_.attr(e.swizzle ? "components" : "name", e.name);
        break;
      case ExprKind::kMatrixElement:
        p_.attr("pairs", e.name);
        break;
      default:
        break;
    }
    if (e.implicit) p_.attr("implicit", true);
    if (e.row_major && e.kind == ExprKind::kConstruct && e.type.matrix) {
      p_.attr("row-major", true);
    }
    if (e.kind == ExprKind::kIndex && e.matrix_row) p_.attr("row", true);
    if (e.glsl_op && (e.kind == ExprKind::kBinary || e.kind == ExprKind::kAssign)) {
      p_.attr("glsl", true);
    }
    for (const Expr& a : e.args) expr(a);
    p_.close();
  }

  Printer p_;
};

class Reader {
 public:
  Module run(std::string_view text) {
    src_ = text;
    line_starts_.push_back(0);
    for (size_t k = 0; k < text.size(); ++k)
      if (text[k] == '\n') line_starts_.push_back(k + 1);
    XMLDocument doc;
    if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) parse_error(doc);
    const XMLElement* root = doc.RootElement();
    if (!root || std::strcmp(root->Name(), "shader") != 0)
      fail(root, "root element must be <shader>");
    Module m;
    std::string d = attr(root, "dialect");
    m.dialect = d == "cg"     ? Dialect::kCg
                : d == "hlsl" ? Dialect::kHlsl
                : d == "glsl" ? Dialect::kGlsl
                              : (fail(root, "unknown dialect '" + d + "'"), Dialect::kGlsl);
    std::string st = attr(root, "stage");
    if (st != "vertex" && st != "fragment") fail(root, "stage must be vertex or fragment");
    m.stage = st == "vertex" ? StageKind::kVertex : StageKind::kFragment;
    m.entry = opt(root, "entry", "main");
    m.glsl_version = root->IntAttribute("glsl-version", 110);
    m.glsl_es = root->BoolAttribute("es", false);
    for (const XMLElement* c = root->FirstChildElement(); c; c = c->NextSiblingElement()) {
      decl(c, &m);
    }
    return m;
  }

 private:
  SourceLocation at_offset(size_t off) const {
    size_t line = static_cast<size_t>(
        std::upper_bound(line_starts_.begin(), line_starts_.end(), off) - line_starts_.begin());
    return {"", static_cast<int>(line), static_cast<int>(off - line_starts_[line - 1] + 1)};
  }

  // tinyxml2 refused the text: say where and what in words.
  [[noreturn]] void parse_error(const XMLDocument& doc) const {
    if (doc.ErrorID() == tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED) {
      // Before the scan: tinyxml2 stops at its depth, the scan would look on to the end.
      throw ParseError(SourceLocation{"", doc.ErrorLineNum(), doc.ErrorLineNum() > 0 ? 1 : 0},
                       "XML: elements nested deeper than " +
                           std::to_string(TINYXML2_MAX_ELEMENT_DEPTH) +
                           " levels (the XML reader's limit)");
    }
    if (std::optional<XmlProblem> p = find_xml_problem(src_))
      throw ParseError(at_offset(p->offset), "malformed XML: " + p->message);
    int line = doc.ErrorLineNum();
    // "Error=XML_ERROR_PARSING_ATTRIBUTE ErrorID=7 (0x7) Line number=3: XMLElement name=var"
    std::string msg = doc.ErrorStr();
    size_t named = msg.find("XMLElement name=");
    std::string element = named == std::string::npos ? "" : msg.substr(named + 16);
    SourceLocation where{"", line, line > 0 ? 1 : 0};
    if (!element.empty() && line > 0 && static_cast<size_t>(line) <= line_starts_.size()) {
      size_t lt = src_.find("<" + element, line_starts_[static_cast<size_t>(line) - 1]);
      if (lt != std::string_view::npos) where = at_offset(lt);
    }
    const char* words = nullptr;
    switch (doc.ErrorID()) {
      case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
        words = "an attribute that is not name=\"value\" (values need quotes; a name once)";
        break;
      case tinyxml2::XML_ERROR_PARSING_TEXT:
        words = "text that is not XML (a bare '&' or '<'?)";
        break;
      case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
        words = "no element at all";
        break;
      case tinyxml2::XML_ERROR_PARSING_ELEMENT:
        words = "a tag that is not well-formed";
        break;
      case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
        words = "an end tag that does not match its start tag";
        break;
      case tinyxml2::XML_ERROR_PARSING_CDATA:
        words = "a CDATA section that is not closed";
        break;
      case tinyxml2::XML_ERROR_PARSING_COMMENT:
        words = "a comment that is not closed";
        break;
      case tinyxml2::XML_ERROR_PARSING_DECLARATION:
        words = "a declaration (<?xml ...?>) that is not well-formed";
        break;
      default:
        words = "text that is not XML";
        break;
    }
    throw ParseError(where, std::string("malformed XML: ") + words +
                                (element.empty() ? "" : " in <" + element + ">"));
  }

  // An element's start tag: tinyxml2 gives its line; the column is that of the first '<name'
  // on the line (the writer puts one element on a line).
  Loc loc(const XMLElement* e) const {
    int line = e->GetLineNum();
    if (line <= 0 || static_cast<size_t>(line) > line_starts_.size()) return Loc{line, 0};
    size_t start = line_starts_[static_cast<size_t>(line) - 1];
    size_t end = static_cast<size_t>(line) < line_starts_.size()
                     ? line_starts_[static_cast<size_t>(line)]
                     : src_.size();
    std::string_view text = src_.substr(start, end - start);
    std::string_view name = e->Name();
    for (size_t k = text.find('<'); k != std::string_view::npos; k = text.find('<', k + 1)) {
      if (text.substr(k + 1, name.size()) == name &&
          (k + 1 + name.size() >= text.size() ||
           std::strchr(" \t\r\n/>", text[k + 1 + name.size()]) != nullptr)) {
        return Loc{line, static_cast<int>(k + 1)};
      }
    }
    return Loc{line, 1};
  }
  [[noreturn]] void fail(const XMLElement* e, const std::string& message) const {
    Loc l = e ? loc(e) : Loc{};
    throw ParseError(SourceLocation{"", l.line, l.column}, "XML: " + message);
  }

  std::string attr(const XMLElement* e, const char* name) const {
    const char* v = e->Attribute(name);
    if (!v) fail(e, std::string("<") + e->Name() + "> needs attribute '" + name + "'");
    return v;
  }
  static std::string opt(const XMLElement* e, const char* name, const char* def = "") {
    const char* v = e->Attribute(name);
    return v ? v : def;
  }

  Type type(const XMLElement* e) const {
    Type t;
    std::string name = attr(e, "type");
    if (!parse_neutral_name(name, &t)) {
      if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_')) {
        fail(e, "bad type '" + name + "'");
      }
      t.base = Base::kStruct;
      t.name = name;
    }
    std::string dims = opt(e, "array");
    size_t k = 0;
    while (k < dims.size()) {
      size_t comma = dims.find(',', k);
      std::string part = dims.substr(k, comma == std::string::npos ? std::string::npos : comma - k);
      char* end = nullptr;
      long v = std::strtol(part.c_str(), &end, 10);
      if (part.empty() || *end != '\0' || v < -1 || v > 65536) fail(e, "bad array '" + dims + "'");
      t.array.push_back(static_cast<int>(v));
      if (comma == std::string::npos) break;
      k = comma + 1;
    }
    return t;
  }

  VarDecl var(const XMLElement* e) {
    VarDecl v;
    v.name = attr(e, "name");
    v.type = type(e);
    v.loc = loc(e);
    std::string s = opt(e, "storage");
    static const std::map<std::string, Storage> kStorage = {
        {"", Storage::kNone},           {"const", Storage::kConst},   {"static", Storage::kStatic},
        {"uniform", Storage::kUniform}, {"in", Storage::kIn},         {"out", Storage::kOut},
        {"inout", Storage::kInOut},     {"varying", Storage::kShared}};
    auto it = kStorage.find(s);
    if (it == kStorage.end()) fail(e, "unknown storage '" + s + "'");
    Qualifiers& q = v.qual;
    q.storage = it->second;
    q.is_const = e->BoolAttribute("const", false) || q.storage == Storage::kConst;
    q.attribute = e->BoolAttribute("attribute", false);
    q.varying = e->BoolAttribute("varying", false);
    q.flat = e->BoolAttribute("flat", false);
    q.centroid = e->BoolAttribute("centroid", false);
    q.noperspective = e->BoolAttribute("noperspective", false);
    q.invariant = e->BoolAttribute("invariant", false);
    q.precision = opt(e, "precision");
    q.row_major = e->BoolAttribute("row-major", false);
    q.column_major = e->BoolAttribute("column-major", false);
    q.location = e->IntAttribute("location", -1);
    v.semantic = opt(e, "semantic");
    v.comment = opt(e, "comment");
    if (const XMLElement* init = e->FirstChildElement("init")) {
      v.init = std::make_unique<Expr>(expr(child(init)));
    }
    return v;
  }

  const XMLElement* child(const XMLElement* e) const {
    const XMLElement* c = e->FirstChildElement();
    if (!c) fail(e, std::string("<") + e->Name() + "> needs a child element");
    return c;
  }

  void decl(const XMLElement* e, Module* m) {
    std::string n = e->Name();
    Decl d;
    if (n == "struct") {
      d.kind = DeclKind::kStruct;
      d.struct_def.name = attr(e, "name");
      d.struct_def.comment = opt(e, "comment");
      d.struct_def.loc = loc(e);
      int depth = 1;  // struct types nest at most kMaxNesting deep, as from the parser
      for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        if (std::strcmp(c->Name(), "member") != 0) fail(c, "<struct> holds <member>s");
        d.struct_def.members.push_back(var(c));
        const Type& t = d.struct_def.members.back().type;
        auto it = t.base == Base::kStruct ? struct_depth_.find(t.name) : struct_depth_.end();
        if (it != struct_depth_.end()) depth = std::max(depth, it->second + 1);
      }
      if (depth > kMaxNesting) fail(e, too_deep_message("struct types", "members of struct types"));
      struct_depth_[d.struct_def.name] = depth;
    } else if (n == "global") {
      d.kind = DeclKind::kVar;
      for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        d.vars.push_back(var(c));
      }
      if (d.vars.empty()) fail(e, "<global> needs a <variable>");
    } else if (n == "precision") {
      d.kind = DeclKind::kPrecision;
      d.text = attr(e, "value");
    } else if (n == "comment") {
      d.kind = DeclKind::kComment;
      d.text = attr(e, "text");
    } else if (n == "function") {
      d.kind = DeclKind::kFunction;
      Function& f = d.function;
      f.name = attr(e, "name");
      f.return_type = type(e);
      f.return_semantic = opt(e, "semantic");
      f.is_inline = e->BoolAttribute("inline", false);
      f.comment = opt(e, "comment");
      f.loc = loc(e);
      for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        if (std::strcmp(c->Name(), "param") == 0) {
          f.params.push_back(var(c));
        } else if (std::strcmp(c->Name(), "block") == 0) {
          f.has_body = true;
          f.body = stmt(c);
        } else {
          fail(c, "unexpected <" + std::string(c->Name()) + "> in <function>");
        }
      }
    } else {
      fail(e, "unexpected <" + n + "> at the top level");
    }
    m->decls.push_back(std::move(d));
  }

  const XMLElement* need(const XMLElement* e, const char* tag) {
    const XMLElement* c = e->FirstChildElement(tag);
    if (!c) fail(e, std::string("<") + e->Name() + "> needs <" + tag + ">");
    return c;
  }

  // Statements and expressions nest at most kMaxNesting deep together, as from the parser
  // (tinyxml2's own element limit is lower today; this holds should it be raised).
  void enter(const XMLElement* e) {
    if (++depth_ > kMaxNesting)
      fail(e, too_deep_message("statements and expressions", "elements in <function>"));
  }

  Stmt stmt(const XMLElement* e) {
    enter(e);
    static const std::map<std::string, StmtKind> kKinds = {
        {"block", StmtKind::kBlock},     {"expr", StmtKind::kExpr},
        {"decl", StmtKind::kDecl},       {"if", StmtKind::kIf},
        {"for", StmtKind::kFor},         {"while", StmtKind::kWhile},
        {"do", StmtKind::kDoWhile},      {"return", StmtKind::kReturn},
        {"break", StmtKind::kBreak},     {"continue", StmtKind::kContinue},
        {"discard", StmtKind::kDiscard}, {"empty", StmtKind::kEmpty},
        {"switch", StmtKind::kSwitch},   {"case", StmtKind::kCase}};
    auto it = kKinds.find(e->Name());
    if (it == kKinds.end()) fail(e, "unknown statement <" + std::string(e->Name()) + ">");
    Stmt s;
    s.kind = it->second;
    s.loc = loc(e);
    s.attributes = opt(e, "attributes");
    s.comment = opt(e, "comment");
    switch (s.kind) {
      case StmtKind::kBlock:
        for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
          s.body.push_back(stmt(c));
        }
        break;
      case StmtKind::kExpr:
        s.expr = expr(child(e));
        break;
      case StmtKind::kDecl:
        for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
          s.decls.push_back(var(c));
        }
        if (s.decls.empty()) fail(e, "<decl> needs a <variable>");
        break;
      case StmtKind::kIf:
        s.expr = expr(child(need(e, "condition")));
        s.body.push_back(stmt(child(need(e, "then"))));
        if (const XMLElement* el = e->FirstChildElement("else")) s.body.push_back(stmt(child(el)));
        break;
      case StmtKind::kFor:
        s.body.push_back(stmt(child(need(e, "init"))));
        if (const XMLElement* c = e->FirstChildElement("condition")) {
          s.expr = expr(child(c));
          s.has_expr = true;
        }
        if (const XMLElement* c = e->FirstChildElement("step")) {
          s.step = expr(child(c));
          s.has_step = true;
        }
        s.body.push_back(stmt(child(need(e, "body"))));
        break;
      case StmtKind::kWhile:
      case StmtKind::kDoWhile:
        s.expr = expr(child(need(e, "condition")));
        s.has_expr = true;
        s.body.push_back(stmt(child(need(e, "body"))));
        break;
      case StmtKind::kReturn:
        if (e->FirstChildElement()) {
          s.expr = expr(e->FirstChildElement());
          s.has_expr = true;
        }
        break;
      case StmtKind::kSwitch:
        s.expr = expr(child(need(e, "condition")));
        for (const XMLElement* c = e->FirstChildElement("case"); c;
             c = c->NextSiblingElement("case")) {
          s.body.push_back(stmt(c));
        }
        break;
      case StmtKind::kCase:
        for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
          if (std::strcmp(c->Name(), "value") == 0) {
            s.expr = expr(child(c));
            s.has_expr = true;
          } else {
            s.body.push_back(stmt(c));
          }
        }
        break;
      default:
        break;
    }
    --depth_;
    return s;
  }

  Expr expr(const XMLElement* e) {
    enter(e);
    static const auto kUnary = invert(unary_names());
    static const auto kBinary = invert(binary_names());
    Expr x;
    std::string tag = e->Name();
    x.loc = loc(e);
    x.type = type(e);
    x.implicit = e->BoolAttribute("implicit", false);
    x.row_major = e->BoolAttribute("row-major", false);
    x.matrix_row = e->BoolAttribute("row", false);
    x.glsl_op = e->BoolAttribute("glsl", false);
    size_t arity = 0;  // 0: any
    if (tag == "literal") {
      x.kind = ExprKind::kLiteral;
      x.name = attr(e, "value");
      arity = 99;
    } else if (tag == "var") {
      x.kind = ExprKind::kVar;
      x.name = attr(e, "name");
      arity = 99;
    } else if (kUnary.count(tag)) {
      x.kind = ExprKind::kUnary;
      x.name = kUnary.at(tag);
      arity = 1;
    } else if (kBinary.count(tag)) {
      x.name = kBinary.at(tag);
      x.kind = x.name.find('=') != std::string::npos && x.name != "==" && x.name != "!=" &&
                       x.name != "<=" && x.name != ">="
                   ? ExprKind::kAssign
                   : ExprKind::kBinary;
      arity = 2;
    } else if (tag == "op_select") {
      x.kind = ExprKind::kTernary;
      arity = 3;
    } else if (tag == "call") {
      x.kind = ExprKind::kCall;
      x.name = attr(e, "name");
    } else if (tag.rfind("func_", 0) == 0) {
      x.kind = ExprKind::kBuiltin;
      x.name = tag.substr(5);
    } else if (tag == "construct") {
      x.kind = ExprKind::kConstruct;
    } else if (tag == "cast") {
      x.kind = ExprKind::kCast;
      arity = 1;
    } else if (tag == "index") {
      x.kind = ExprKind::kIndex;
      arity = 2;
    } else if (tag == "member") {
      x.kind = ExprKind::kMember;
      x.name = attr(e, "name");
      arity = 1;
    } else if (tag == "swizzle") {
      x.kind = ExprKind::kMember;
      x.swizzle = true;
      x.name = attr(e, "components");
      arity = 1;
    } else if (tag == "element") {
      x.kind = ExprKind::kMatrixElement;
      x.name = attr(e, "pairs");
      arity = 1;
    } else if (tag == "op_comma") {
      x.kind = ExprKind::kComma;
    } else if (tag == "list") {
      x.kind = ExprKind::kInitList;
    } else {
      fail(e, "unknown expression <" + tag + ">");
    }
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      x.args.push_back(expr(c));
    }
    if (arity == 99 && !x.args.empty()) fail(e, "<" + tag + "> has no children");
    if (arity != 0 && arity != 99 && x.args.size() != arity) {
      fail(e, "<" + tag + "> needs " + std::to_string(arity) + " children");
    }
    if ((x.kind == ExprKind::kComma || x.kind == ExprKind::kConstruct) && x.args.empty()) {
      fail(e, "<" + tag + "> needs children");
    }
    --depth_;
    return x;
  }

  int depth_ = 0;
  std::map<std::string, int> struct_depth_;
  std::string_view src_;
  std::vector<size_t> line_starts_;  // offset of each line's first byte
};

}  // namespace

std::string write_xml(const Module& module) {
  Writer w;
  return w.run(module);
}

Module read_xml(std::string_view text) {
  Reader r;
  Module m = r.run(text);
  check(m, nullptr);
  return m;
}

}  // namespace sx3d::slc::ir

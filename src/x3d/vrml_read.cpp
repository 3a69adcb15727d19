// Classic VRML encoding reader: a small hand-written lexer over the bytes (no copies of the
// number lists) and a recursive descent parser that fills the scene model.
#include <algorithm>
#include <cstring>
#include <unordered_map>

#include "base/error.h"
#include "base/io.h"
#include "x3d/def_names.h"
#include "x3d/extern_proto.h"
#include "x3d/field_text.h"
#include "x3d/prototypes.h"
#include "x3d/vrml.h"

namespace sx3d::x3d {

bool looks_like_classic(std::string_view b) {
  if (b.substr(0, 3) == "\xEF\xBB\xBF") b.remove_prefix(3);
  return b.substr(0, 5) == "#VRML" || b.substr(0, 4) == "#X3D";
}

Scene read_scene(std::string_view bytes, const ReadOptions& options) {
  if (looks_like_classic(bytes)) return read_vrml(bytes, options);
  std::string_view b = bytes;
  if (b.substr(0, 3) == "\xEF\xBB\xBF") b.remove_prefix(3);
  size_t first = b.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && b[first] == '<') return read_x3d_xml(bytes, options);
  std::string name = input_name_lower(options.name);  // "a.wrz" as "a.wrl"
  for (std::string_view ext : {".wrl", ".x3dv"})
    if (name.size() >= ext.size() && name.compare(name.size() - ext.size(), ext.size(), ext) == 0)
      return read_vrml(bytes, options);
  return read_x3d_xml(bytes, options);
}

bool is_classic_keyword(std::string_view w) {
  static constexpr std::string_view kWords[] = {
      "AS",   "COMPONENT", "DEF",   "EXPORT", "EXTERNPROTO", "FALSE", "IMPORT", "IS", "META",
      "NULL", "PROFILE",   "PROTO", "ROUTE",  "TO",          "TRUE",  "UNIT",   "USE"};
  for (std::string_view k : kWords)
    if (w == k) return true;
  return false;
}

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ',';
}
bool is_word_char(char c) {
  return static_cast<unsigned char>(c) > 0x20 && c != '"' && c != '#' && c != '\'' && c != ',' &&
         c != '[' && c != ']' && c != '\\' && c != '{' && c != '}';
}

class VrmlReader {
 public:
  VrmlReader(Scene& scene, std::string_view src, const ReadOptions& opt)
      : scene_(scene), src_(src), opt_(opt), p_(0) {
    line_starts_.push_back(0);
    for (size_t i = 0; i < src.size(); ++i)
      if (src[i] == '\n') line_starts_.push_back(i + 1);
    defs_.emplace_back();
  }

  void read() {
    if (src_.substr(0, 3) == "\xEF\xBB\xBF") p_ = 3;
    size_t eol = src_.find('\n', p_);
    std::string_view header = src_.substr(p_, eol == std::string_view::npos ? eol : eol - p_);
    if (header.substr(0, 10) == "#VRML V1.0")
      fail(p_, "VRML 1.0 is not supported (only VRML97 '#VRML V2.0 utf8' and X3D classic)");
    if (header.substr(0, 10) == "#VRML V2.0") {
      vrml97_ = true;
      scene_.version = "3.0";
      scene_.profile = "Immersive";
    } else if (header.substr(0, 6) == "#X3D V" || header.substr(0, 8) == "#VRML V3" ||
               header.substr(0, 8) == "#VRML V4") {
      // X3DPSAIL (x3d.py) writes its .x3dv files with "#VRML V4.0 utf8": X3D classic.
      bool vrml_named = header[1] == 'V';
      if (vrml_named)
        warn(p_, "header '#VRML V" + std::string(1, header[7]) +
                     "...' read as X3D classic ('#X3D V" + header[7] + ".x utf8')");
      std::string_view v = header.substr(vrml_named ? 7 : 6);
      size_t sp = v.find_first_of(" \t\r");
      scene_.version = std::string(v.substr(0, sp));
      scene_.profile = "";
    } else {
      fail(p_, "expected a '#VRML V2.0 utf8' or '#X3D V4.0 utf8' header line");
    }
    p_ = eol == std::string_view::npos ? src_.size() : eol;
    if (!vrml97_) {
      read_x3d_header();
      if (scene_.profile.empty()) {
        // X3D requires the statement; Full asks nothing of a browser that it might lack.
        warn(p_, "no PROFILE statement; read as PROFILE Full");
        scene_.profile = "Full";
      }
    }
    read_statements(scene_.root, /*until_brace=*/false);
  }

 private:
  [[noreturn]] void fail(size_t off, const std::string& msg) const {
    throw ParseError(at(off), msg);
  }

  SourceLocation at(size_t off) const {
    auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), off);
    size_t line = static_cast<size_t>(it - line_starts_.begin());
    return {opt_.name, static_cast<int>(line), static_cast<int>(off - line_starts_[line - 1] + 1)};
  }

  void warn(size_t off, const std::string& what) {
    scene_.warnings.push_back(format_location(at(off)) + what);
  }

  void skip() {
    while (p_ < src_.size()) {
      char c = src_[p_];
      if (is_space(c)) {
        ++p_;
      } else if (c == '#') {
        size_t hash = p_;
        while (p_ < src_.size() && src_[p_] != '\n') ++p_;
        note_comment(hash, p_);
      } else {
        break;
      }
    }
  }

  // A comment from '#' at hash to the end of its line. Look-ahead scans the same text more
  // than once, so a comment is noted once, by where it is. A comment on the line right after
  // another one continues it.
  void note_comment(size_t hash, size_t eol) {
    if (hash < noted_up_to_) return;
    // White space proper: is_space() takes ',' as one, which a comment keeps.
    auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
    std::string_view line = src_.substr(hash + 1, eol - hash - 1);
    if (!line.empty() && line[0] == ' ') line.remove_prefix(1);
    while (!line.empty() && blank(line.back())) line.remove_suffix(1);
    bool continues = !lexed_.empty() && noted_up_to_ <= hash;
    for (size_t q = noted_up_to_, newlines = 0; continues && q < hash; ++q) {
      if (src_[q] == '\n') ++newlines;
      continues = newlines <= 1 && blank(src_[q]);
    }
    if (continues) {
      lexed_.back() += '\n';
      lexed_.back().append(line);
    } else {
      lexed_.emplace_back(line);
    }
    noted_up_to_ = eol;
  }

  // The comments noted since the last call, trimmed, moved into a list or a statement list.
  void comments_into(std::vector<std::string>& into) {
    for (std::string& c : lexed_) {
      size_t b = c.find_first_not_of(" \t\n");
      if (b == std::string::npos) continue;
      into.push_back(c.substr(b, c.find_last_not_of(" \t\n") - b + 1));
    }
    lexed_.clear();
  }
  void comments_into(std::vector<Statement>& out) {
    std::vector<std::string> texts;
    comments_into(texts);
    for (std::string& t : texts) {
      scene_.comments.push_back(std::move(t));
      out.push_back({Statement::kComment, static_cast<int32_t>(scene_.comments.size() - 1)});
    }
  }
  void comments_into(std::vector<NodeComment>& into, NodeId before) {
    if (lexed_.empty()) return;  // the usual case, at every field of every node
    std::vector<std::string> texts;
    comments_into(texts);
    for (std::string& t : texts) into.push_back({std::move(t), before});
  }
  // Comments met before a node (or a USE of one) belong to the node around it, if any,
  // placed before that child; those before a prototype at the start.
  void comments_to_enclosing_node(NodeId before = kNoNode) {
    if (comment_node_ != kNoNode) comments_into(scene_.node(comment_node_).comments, before);
  }

  bool at_end() {
    skip();
    return p_ >= src_.size();
  }

  char peek() {
    skip();
    return p_ < src_.size() ? src_[p_] : '\0';
  }

  // A word token (identifier, number, keyword); empty when the next token is not one.
  std::string_view peek_word() {
    skip();
    size_t q = p_;
    while (q < src_.size() && is_word_char(src_[q])) ++q;
    return src_.substr(p_, q - p_);
  }

  std::string_view word(const char* what) {
    std::string_view w = peek_word();
    if (w.empty()) fail(p_, std::string("expected ") + what + found());
    p_ += w.size();
    return w;
  }

  std::string found() {
    skip();
    if (p_ >= src_.size()) return ", found the end of the file";
    std::string_view w = peek_word();
    if (w.empty()) return std::string(", found '") + src_[p_] + "'";
    return ", found '" + std::string(w.substr(0, 40)) + "'";
  }

  void expect(char c) {
    if (peek() != c) fail(p_, std::string("expected '") + c + "'" + found());
    ++p_;
  }

  std::string string_token() {
    skip();
    if (p_ >= src_.size() || src_[p_] != '"')
      fail(p_, "expected a string in double quotes" + found());
    size_t start = p_++;
    std::string s;
    while (true) {
      if (p_ >= src_.size()) fail(start, "string not closed by a double quote");
      char c = src_[p_++];
      if (c == '"') break;
      if (c == '\\' && p_ < src_.size()) c = src_[p_++];
      s += c;
    }
    return s;
  }

  // A META value. Generators (X3DPSAIL) write quotes inside it unescaped ("a/"b"_c"): a
  // closing quote with text glued to it is taken as part of the string, with a warning.
  std::string meta_string() {
    skip();
    size_t start = p_;
    std::string s = string_token();
    bool glued = false;
    while (p_ < src_.size() && is_word_char(src_[p_])) {
      size_t close = p_;
      while (close < src_.size() && src_[close] != '"' && src_[close] != '\n') ++close;
      if (close >= src_.size() || src_[close] != '"') break;
      s += '"';
      s.append(src_.substr(p_, close - p_));
      p_ = close + 1;
      glued = true;
    }
    if (glued) warn(start, "META value with unescaped '\"' inside read as one string");
    return s;
  }

  // PROFILE, COMPONENT, UNIT, META. Comments before the last of them are the head's.
  void read_x3d_header() {
    while (true) {
      std::string_view w = peek_word();
      if (w == "PROFILE" || w == "COMPONENT" || w == "UNIT" || w == "META")
        comments_into(scene_.head_comments);
      if (w == "PROFILE") {
        p_ += w.size();
        scene_.profile = std::string(word("a profile name"));
      } else if (w == "COMPONENT") {
        p_ += w.size();
        size_t at_off = p_;
        std::string_view c = word("a component name:level");
        Component comp;
        size_t colon = c.find(':');
        comp.name = std::string(c.substr(0, colon));
        if (colon == std::string_view::npos) {
          // "COMPONENT Shaders : 1" with spaces
          if (peek() == ':') {
            ++p_;
            c = word("a component level");
            colon = std::string_view::npos;
            comp.level = parse_level(c, at_off);
          }
        } else {
          std::string_view lvl = c.substr(colon + 1);
          if (lvl.empty()) lvl = word("a component level");
          comp.level = parse_level(lvl, at_off);
        }
        scene_.components.push_back(comp);
      } else if (w == "UNIT") {
        p_ += w.size();
        Unit u;
        u.category = std::string(word("a unit category"));
        u.name = std::string(word("a unit name"));
        size_t off = p_;
        std::string_view f = word("a conversion factor");
        if (!parse_double(f.data(), f.data() + f.size(), u.conversion_factor))
          fail(off, "bad conversion factor");
        scene_.units.push_back(u);
      } else if (w == "META") {
        p_ += w.size();
        Meta m;
        m.name = string_token();
        m.content = meta_string();
        scene_.meta.push_back(std::move(m));
      } else {
        break;
      }
    }
  }

  int parse_level(std::string_view s, size_t off) {
    int32_t v;
    if (!parse_int32(s.data(), s.data() + s.size(), v)) fail(off, "bad component level");
    return v;
  }

  void read_statements(std::vector<Statement>& out, bool until_brace) {
    while (true) {
      bool end = at_end();
      comments_into(out);
      if (end) {
        if (until_brace) fail(p_, "expected '}' to close the PROTO body");
        return;
      }
      if (until_brace && peek() == '}') return;
      if (read_statement_keyword(out)) continue;
      // ROUTE and PROTO statements inside node bodies belong to this statement list:
      // prototypes before the node (they are used in it), routes after it.
      pending_.emplace_back();
      NodeId id = read_node_or_null(false);
      std::vector<Statement> inner = std::move(pending_.back());
      pending_.pop_back();
      for (const Statement& s : inner)
        if (s.kind == Statement::kProto) out.push_back(s);
      out.push_back({Statement::kNode, id});
      for (const Statement& s : inner)
        if (s.kind != Statement::kProto) out.push_back(s);
    }
  }

  // PROTO, EXTERNPROTO, ROUTE, IMPORT, EXPORT; false when the next token is none of them.
  bool read_statement_keyword(std::vector<Statement>& out) {
    std::string_view w = peek_word();
    if (w == "PROTO" || w == "EXTERNPROTO") {
      // Nodes of the interface's default values may hold PROTO statements (and ROUTEs) too
      // (OpenVRML's proto-in-proto-default-value.wrl): they go before (after) this one.
      pending_.emplace_back();
      int32_t proto = read_proto();  // before touching `out`: reading may grow what holds it
      std::vector<Statement> inner = std::move(pending_.back());
      pending_.pop_back();
      for (const Statement& s : inner)
        if (s.kind == Statement::kProto) out.push_back(s);
      out.push_back({Statement::kProto, proto});
      for (const Statement& s : inner)
        if (s.kind != Statement::kProto) out.push_back(s);
    } else if (w == "ROUTE") {
      size_t off = p_;
      p_ += w.size();
      Route r;
      split_dotted(word("nodeName.eventName"), off, r.from_node, r.from_field);
      if (word("TO") != "TO") fail(off, "ROUTE needs TO");
      split_dotted(word("nodeName.eventName"), off, r.to_node, r.to_field);
      for (const std::string* d : {&r.from_node, &r.to_node})
        if (!defs_.back().count(*d) && !imported(*d))
          warn(off, "ROUTE names '" + *d + "', which no DEF before it defines");
      auto from = defs_.back().find(r.from_node), to = defs_.back().find(r.to_node);
      if (from != defs_.back().end() && to != defs_.back().end())
        if (auto problem =
                route_problem(scene_, from->second, r.from_field, to->second, r.to_field))
          warn(off, "ROUTE " + r.from_node + "." + r.from_field + " TO " + r.to_node + "." +
                        r.to_field + ": " + *problem + "; kept");
      r.from_node = current_def_name(r.from_node);
      r.to_node = current_def_name(r.to_node);
      scene_.routes.push_back(std::move(r));
      out.push_back({Statement::kRoute, static_cast<int32_t>(scene_.routes.size() - 1)});
    } else if (w == "IMPORT") {
      size_t off = p_;
      p_ += w.size();
      Import i;
      split_dotted(word("inline.exportedName"), off, i.inline_def, i.imported_def);
      i.inline_def = current_def_name(i.inline_def);
      if (peek_word() == "AS") {
        p_ += 2;
        i.as = std::string(word("a name"));
      }
      if (peek_word() == "DESCRIPTION") {
        p_ += 11;
        i.description = string_token();
      }
      scene_.imports.push_back(std::move(i));
      out.push_back({Statement::kImport, static_cast<int32_t>(scene_.imports.size() - 1)});
    } else if (w == "EXPORT") {
      p_ += w.size();
      Export e;
      std::string local(word("a DEF name"));
      e.local_def = current_def_name(local);
      if (peek_word() == "AS") {
        p_ += 2;
        e.as = std::string(word("a name"));
      }
      if (e.as.empty() && e.local_def != local) e.as = local;  // the name others import
      if (peek_word() == "DESCRIPTION") {
        p_ += 11;
        e.description = string_token();
      }
      scene_.exports.push_back(std::move(e));
      out.push_back({Statement::kExport, static_cast<int32_t>(scene_.exports.size() - 1)});
    } else {
      return false;
    }
    return true;
  }

  bool imported(const std::string& name) const {
    for (const Import& i : scene_.imports)
      if ((i.as.empty() ? i.imported_def : i.as) == name) return true;
    return false;
  }

  void split_dotted(std::string_view w, size_t off, std::string& a, std::string& b) {
    size_t dot = w.find('.');
    if (dot == std::string_view::npos || dot == 0 || dot + 1 == w.size())
      fail(off, "expected name.field, found '" + std::string(w) + "'");
    a = std::string(w.substr(0, dot));
    b = std::string(w.substr(dot + 1));
  }

  FieldType read_type(std::string* unknown) {
    size_t off = p_;
    std::string_view t = word("a field type");
    auto ft = parse_type_name(t);
    if (!ft) {
      warn(off, "field of unknown type '" + std::string(t) + "' kept");
      *unknown = std::string(t);
      return FieldType::kUnknown;
    }
    return *ft;
  }

  // An interface declaration after its access keyword: type name [value].
  FieldDecl read_decl(AccessType access, bool with_value, bool external) {
    FieldDecl d;
    d.access = access;
    d.type = read_type(&d.unknown_type);
    d.name = std::string(word("a field name"));
    bool takes_value =
        with_value && !external &&
        (access == AccessType::kInitializeOnly || access == AccessType::kInputOutput);
    if (takes_value) {
      d.value = read_decl_value(d);
      d.has_value = true;
    } else {
      d.value = Value(d.type);
    }
    return d;
  }

  // The value of a declared field. Of a type nobody knows, it is kept as text; nodes there
  // could be kept by neither encoding's declaration (found by fuzz_vrml).
  Value read_decl_value(const FieldDecl& d) {
    skip();
    size_t off = p_;
    Value v = read_value(d.type);
    if (d.type == FieldType::kUnknown && v.type == FieldType::SFNode && v.nodes()[0] == kNoNode)
      return make_raw("NULL");
    if (d.type == FieldType::kUnknown && scalar_kind(v.type) == ScalarKind::kNode)
      fail(off, "field '" + d.name + "' of unknown type '" + d.unknown_type +
                    "' has nodes for its value (node fields are SFNode or MFNode)");
    return v;
  }

  int32_t read_proto() {
    size_t off = p_;
    DepthGuard guard(*this, off);
    bool external = word("PROTO") == "EXTERNPROTO";
    comments_to_enclosing_node();
    NodeId enclosing = comment_node_;
    comment_node_ = kNoNode;  // the interface's and the body's comments are the prototype's
    ProtoDeclare p;
    p.name = std::string(word("a prototype name"));
    p.line = at(off).line;
    p.external = external;
    expect('[');
    while (true) {
      bool close = peek() == ']';
      comments_into(p.comments);
      if (close) break;
      size_t aoff = p_;
      std::string_view a = word("an interface declaration");
      auto access = parse_access_name(a);
      if (!access)
        fail(aoff,
             "expected field, exposedField, eventIn or eventOut, found '" + std::string(a) + "'");
      p.interface.push_back(read_decl(*access, true, external));
    }
    ++p_;
    if (external) {
      skip();
      size_t uoff = p_;
      p.url = read_value(FieldType::MFString).as<std::string>();
      p.resolved = resolve_extern(p, uoff);
      comment_node_ = enclosing;
      scene_.protos.push_back(std::move(p));
      return static_cast<int32_t>(scene_.protos.size() - 1);
    }
    expect('{');
    comments_into(p.comments);
    scene_.protos.push_back(p);
    auto index = static_cast<int32_t>(scene_.protos.size() - 1);
    defs_.emplace_back();
    std::vector<Statement> body;
    // A prototype is not in scope in its own body (recursion is not allowed): a PROTO that
    // redefines a name and uses it inside (X_ITE's Double.x3dv) means the one before it.
    scene_.protos[static_cast<size_t>(index)].name.clear();
    ++proto_bodies_;
    read_statements(body, true);
    --proto_bodies_;
    ++p_;
    defs_.pop_back();
    comment_node_ = enclosing;
    ProtoDeclare& declared = scene_.protos[static_cast<size_t>(index)];
    declared.name = std::move(p.name);
    declared.body = std::move(body);
    return index;
  }

  int32_t resolve_extern(const ProtoDeclare& p, size_t off) {
    std::string tried;
    int32_t index = resolve_extern_proto(scene_, p, opt_, tried);
    // As X3D browsers do, the rest of the scene stays: the declaration and its instances are
    // kept (and written back), unexpanded, with a warning that says which and why.
    if (index < 0)
      warn(off, "EXTERNPROTO '" + p.name + "': none of its urls resolves locally (" + tried +
                    "); kept, its instances are not drawn");
    return index;
  }

  // Values ------------------------------------------------------------------------------

  // The text of a non-node value: for MF the bracket contents or one value.
  Value read_value(FieldType type) {
    if (scalar_kind(type) == ScalarKind::kNode) return read_node_value(type);
    if (type == FieldType::kUnknown) {
      size_t off;
      return read_raw_or_nodes(off);
    }
    skip();
    size_t start = p_;
    if (is_multi(type)) {
      if (peek() == '[') {
        ++p_;
        size_t begin = p_;
        size_t end = scan_to_bracket(start);
        p_ = end + 1;
        return parse_span(type, begin, end);
      }
      // One value without brackets.
      size_t end = scan_single(single_of(type), start);
      p_ = end;
      return parse_span(type, start, end);
    }
    size_t end = scan_single(type, start);
    p_ = end;
    return parse_span(type, start, end);
  }

  Value parse_span(FieldType type, size_t begin, size_t end) {
    std::string_view text = src_.substr(begin, end - begin);
    bool has_comment = text.find('#') != std::string_view::npos;
    try {
      if (!has_comment) return parse_value(type, text, Encoding::kClassic);
      // Comments inside a value: blank them out (keeping offsets) before parsing.
      std::string copy(text);
      bool in_string = false;
      for (size_t i = 0; i < copy.size(); ++i) {
        if (in_string) {
          if (copy[i] == '\\')
            ++i;  // an escaped character: "a\\" ends after its escaped backslash
          else if (copy[i] == '"')
            in_string = false;
          continue;
        }
        if (copy[i] == '"') in_string = true;
        if (copy[i] == '#') {
          size_t hash = i;
          for (; i < copy.size() && copy[i] != '\n'; ++i) copy[i] = ' ';
          note_comment(begin + hash, begin + i);
        }
      }
      return parse_value(type, copy, Encoding::kClassic);
    } catch (const ValueError& e) {
      fail(begin + e.offset, std::string(type_name(type)) + ": " + e.what());
    }
  }

  size_t scan_to_bracket(size_t open) {
    size_t q = p_;
    while (q < src_.size()) {
      char c = src_[q];
      if (c == ']') return q;
      if (c == '"') {
        ++q;
        while (q < src_.size() && src_[q] != '"') q += src_[q] == '\\' ? 2 : 1;
        if (q >= src_.size()) fail(open, "string not closed by a double quote");
      } else if (c == '#') {
        while (q < src_.size() && src_[q] != '\n') ++q;
        continue;
      } else if (c == '[' || c == '{' || c == '}') {
        fail(q, std::string("unexpected '") + c + "' in a value list");
      }
      ++q;
    }
    fail(open, "'[' not closed by ']'");
  }

  // The end of one SF value starting at p_.
  size_t scan_single(FieldType type, size_t start) {
    size_t q = p_;
    if (scalar_kind(type) == ScalarKind::kString) {
      if (q >= src_.size() || src_[q] != '"')
        fail(q, "expected a string in double quotes" + found());
      ++q;
      while (q < src_.size() && src_[q] != '"') q += src_[q] == '\\' ? 2 : 1;
      if (q >= src_.size()) fail(start, "string not closed by a double quote");
      return q + 1;
    }
    int n = components(type);
    if (type == FieldType::SFImage) {
      // width height components, then width*height pixels
      // (The width read first is not the token count: "1 2 1 255 0" has five.)
      int64_t count = 3, width = 0;
      for (int64_t i = 0; i < count; ++i) {
        q = skip_at(q);
        size_t w0 = q;
        while (q < src_.size() && is_word_char(src_[q])) ++q;
        if (q == w0) fail(q, "SFImage needs width*height pixels");
        if (i < 2) {
          int32_t v = 0;
          parse_int32(src_.data() + w0, src_.data() + q, v);
          if (v < 0) fail(w0, "bad SFImage size");
          if (i == 0) width = v;
          if (i == 1) count = 3 + width * v;
          if (count > (int64_t{1} << 28)) fail(w0, "bad SFImage size");
        }
      }
      return q;
    }
    for (int i = 0; i < n; ++i) {
      q = skip_at(q);
      size_t w0 = q;
      while (q < src_.size() && is_word_char(src_[q])) ++q;
      if (q == w0)
        fail(q, "expected " + std::to_string(n) + " numbers for " + std::string(type_name(type)));
    }
    return q;
  }

  size_t skip_at(size_t q) {
    while (q < src_.size()) {
      if (is_space(src_[q])) {
        ++q;
      } else if (src_[q] == '#') {
        while (q < src_.size() && src_[q] != '\n') ++q;
      } else {
        break;
      }
    }
    return q;
  }

  Value read_node_value(FieldType type) {
    Value v(type);
    if (type == FieldType::SFNode) {
      v.nodes()[0] = read_node_or_null(true);
      return v;
    }
    if (peek() == '[') {
      ++p_;
      while (peek() != ']') {
        if (at_end()) fail(p_, "'[' not closed by ']'");
        NodeId id = read_node_or_null(true);
        if (id != kNoNode) v.nodes().push_back(id);
      }
      ++p_;
    } else {
      NodeId id = read_node_or_null(true);
      if (id != kNoNode) v.nodes().push_back(id);
    }
    return v;
  }

  // Raw text of a field of an unknown node: a bracket list or a run of plain values.
  Value read_raw_or_nodes(size_t& kind_offset) {
    skip();
    kind_offset = p_;
    if (peek() == '[') {
      size_t save = p_;
      ++p_;
      std::string_view w = peek_word();
      bool nodes = w == "DEF" || w == "USE" || looks_like_node_start();
      p_ = save;
      if (nodes || (peek_after_bracket() == ']')) {
        if (nodes) return read_node_value(FieldType::MFNode);
      }
      ++p_;
      size_t begin = p_;
      size_t end = scan_to_bracket(save);
      p_ = end + 1;
      return make_raw("[" + without_comments(begin, end) + "]");
    }
    std::string_view w = peek_word();
    if (w == "DEF" || w == "USE" || w == "NULL" || looks_like_node_start())
      return read_node_value(FieldType::SFNode);
    size_t begin = p_;
    while (true) {
      skip();
      if (p_ >= src_.size()) break;
      char c = src_[p_];
      if (c == '"') {
        string_token();
        continue;
      }
      std::string_view v = peek_word();
      if (v.empty()) break;
      bool plain = v == "TRUE" || v == "FALSE" || v == "true" || v == "false" ||
                   (v[0] >= '0' && v[0] <= '9') || v[0] == '-' || v[0] == '+' || v[0] == '.';
      if (!plain) break;
      p_ += v.size();
    }
    if (p_ == begin) fail(p_, "expected a field value" + found());
    std::string text = without_comments(begin, p_);
    while (!text.empty() && is_space(text.back())) text.pop_back();
    return make_raw(std::move(text));
  }

  // The text from begin to end without its comments, which go with the node as the comments
  // of typed values do (kept in the raw text too, they would come back twice).
  std::string without_comments(size_t begin, size_t end) {
    std::string out;
    bool in_string = false;
    for (size_t i = begin; i < end; ++i) {
      char c = src_[i];
      if (in_string && c == '\\' && i + 1 < end) {
        out += c;
        out += src_[++i];
        continue;
      }
      if (c == '"') in_string = !in_string;
      if (c == '#' && !in_string) {
        size_t eol = i;
        while (eol < end && src_[eol] != '\n') ++eol;
        note_comment(i, eol);
        i = eol - 1;
        continue;
      }
      out += c;
    }
    return out;
  }

  char peek_after_bracket() {
    size_t save = p_;
    ++p_;
    char c = peek();
    p_ = save;
    return c;
  }

  // An identifier followed by '{'.
  bool looks_like_node_start() {
    size_t save = p_;
    std::string_view w = peek_word();
    bool yes = false;
    if (!w.empty() && !(w[0] >= '0' && w[0] <= '9') && w[0] != '-' && w[0] != '.') {
      p_ += w.size();
      yes = peek() == '{';
    }
    p_ = save;
    return yes;
  }

  // Nodes -------------------------------------------------------------------------------

  NodeId read_node_or_null(bool allow_null) {
    size_t off = p_;
    std::string_view w = word("a node");
    if (w == "NULL") {
      if (!allow_null) fail(off, "NULL is not a node statement");
      return kNoNode;
    }
    if (w == "USE") {
      skip();
      size_t noff = p_;
      std::string name(word("a DEF name"));
      auto it = defs_.back().find(name);
      if (it == defs_.back().end()) fail(noff, "USE '" + name + "' names no DEF before it");
      comments_to_enclosing_node(it->second);
      return it->second;
    }
    std::string def;
    if (w == "DEF") {
      def = std::string(word("a DEF name"));
      off = p_;
      skip();
      off = p_;
      w = word("a node type");
    }
    return read_node_body(w, std::move(def), off);
  }

  // Deeper input is refused instead of overflowing the stack (100000 nested Groups did);
  // real scenes (H-Anim skeletons included) nest a few dozen levels.
  static constexpr int kMaxDepth = kMaxNodeDepth;
  struct DepthGuard {
    int& depth;
    DepthGuard(VrmlReader& r, size_t off) : depth(r.depth_) {
      if (++depth > kMaxDepth) {
        --depth;
        r.fail(off, "nodes nested deeper than " + std::to_string(kMaxDepth) + " levels");
      }
    }
    ~DepthGuard() { --depth; }
  };

  NodeId read_node_body(std::string_view type, std::string def, size_t off) {
    DepthGuard guard(*this, off);
    std::string type_name_x3d(type);
    NodeId id;
    int proto = scene_.find_proto(type);
    if (proto >= 0) {
      id = scene_.add_node("", def);
      Node& n = scene_.node(id);
      n.type = type_name_x3d;
      n.kind = NodeKind::kProtoInstance;
      n.spec = -1;
      n.proto = proto;
    } else {
      id = scene_.add_node(type, def);
      if (scene_.node(id).kind == NodeKind::kUnknown) {
        if (is_classic_keyword(type))
          fail(off, "'" + type_name_x3d + "' is a keyword, not a node type");
        warn(off, "unknown node " + type_name_x3d + " kept");
      }
    }
    {
      SourceLocation w = at(off);
      Node& n = scene_.node(id);
      n.line = w.line;
      n.column = w.column;
    }
    if (!def.empty())
      if (std::string again = enter_def_name(scene_, id, defs_.back(), next_def_suffix_);
          !again.empty())
        warn(off, again);
    expect('{');
    comments_to_enclosing_node(id);
    NodeId enclosing = comment_node_;
    comment_node_ = id;
    // Comments stay noted until it is known what follows them: a node (they go before it),
    // a plain field, declaration, IS or statement (at the start), or the end of the body.
    auto comments_at = [&](NodeId before) { comments_into(scene_.node(id).comments, before); };
    while (true) {
      if (at_end()) fail(off, "'{' of " + type_name_x3d + " not closed by '}'");
      if (peek() == '}') {
        comments_at(kCommentAtEnd);
        ++p_;
        break;
      }
      // Statements allowed inside node bodies (VRML97 and X3D).
      std::string_view w = peek_word();
      if ((w == "ROUTE" || w == "PROTO" || w == "EXTERNPROTO" || w == "IMPORT" || w == "EXPORT") &&
          !pending_.empty()) {
        // Into a local first: a nested PROTO body grows pending_, which would leave a
        // reference to pending_.back() dangling (found by fuzz_vrml).
        std::vector<Statement> nested;
        comments_at(kNoNode);
        read_statement_keyword(nested);
        pending_.back().insert(pending_.back().end(), nested.begin(), nested.end());
        continue;
      }
      size_t foff = p_;
      std::string_view fname = word("a field name");
      if (auto access = parse_access_name(fname)) {
        comments_at(kNoNode);
        // An interface declaration of a Script / shader node (or a BS Contact shader).
        FieldDecl d = read_decl(*access, false, false);
        bool connected = peek_word() == "IS";
        if (connected) {
          check_inside_proto(foff);
          p_ += 2;
          scene_.node(id).is.push_back({d.name, std::string(word("a prototype field"))});
          d.value = Value(d.type);
        } else if (d.access == AccessType::kInitializeOnly ||
                   d.access == AccessType::kInputOutput) {
          d.value = read_decl_value(d);
          d.has_value = true;
        }
        // The same declaration again: X_ITE's way to give a field with an IS a value of its
        // own (`inputOutput SFFloat in IS userIn` then `inputOutput SFFloat in 1`). One field.
        FieldDecl* earlier = nullptr;
        for (FieldDecl& e : scene_.node(id).decls)
          if (e.name == d.name) earlier = &e;
        if (earlier && earlier->type == d.type && earlier->access == d.access) {
          bool linked = false;  // one of the two has the IS: X_ITE's form, said nothing of
          for (const IsConnect& c : scene_.node(id).is) linked |= c.node_field == d.name;
          if (!linked) warn(foff, "field '" + d.name + "' declared again; read as one field");
          if (d.has_value) {
            earlier->value = std::move(d.value);
            earlier->has_value = true;
          }
          continue;
        }
        if (earlier)
          warn(foff, "field '" + d.name + "' declared again with another type or access");
        scene_.node(id).decls.push_back(std::move(d));
        continue;
      }
      std::string field(fname);
      if (peek_word() == "IS") {
        comments_at(kNoNode);
        check_inside_proto(foff);
        p_ += 2;
        scene_.node(id).is.push_back({std::string(x3d_field_name(scene_.node(id), field)),
                                      std::string(word("a prototype field"))});
        continue;
      }
      field = std::string(x3d_field_name(scene_.node(id), field));
      const FieldSpec* spec = spec_field(scene_.node(id), field);
      if (spec &&
          (spec->access == AccessType::kInputOnly || spec->access == AccessType::kOutputOnly))
        warn(foff, "field '" + field + "' of " + type_name_x3d + " is " +
                       std::string(access_name(spec->access)) + ": a file gives it no value; kept");
      FieldType t = spec ? spec->type : field_type(scene_, scene_.node(id), field);
      if (t == FieldType::kUnknown) {
        if (scene_.node(id).kind != NodeKind::kUnknown)
          warn(foff, "unknown field '" + field + "' of " + type_name_x3d + " kept");
        size_t koff;
        Value v = read_raw_or_nodes(koff);
        scene_.node(id).fields.push_back({field, std::move(v)});
        continue;
      }
      if (scalar_kind(t) != ScalarKind::kNode) comments_at(kNoNode);
      Value v = read_value(t);
      Node& n = scene_.node(id);
      if (Field* f = n.find(field)) {
        warn(foff, "field '" + field + "' set twice; the last value kept");
        f->value = std::move(v);
      } else {
        n.fields.push_back({std::move(field), std::move(v)});
      }
    }
    comment_node_ = enclosing;
    return id;
  }

  // The name the node a DEF name means here has in the scene (its own, if it was renamed).
  std::string current_def_name(const std::string& name) const {
    auto it = defs_.back().find(name);
    return it == defs_.back().end() ? name : scene_.node(it->second).def;
  }

  void check_inside_proto(size_t off) const {
    if (proto_bodies_ == 0)
      fail(off, "IS outside a PROTO body: there is no prototype field to connect");
  }

  Scene& scene_;
  std::string_view src_;
  const ReadOptions& opt_;
  size_t p_;
  bool vrml97_ = false;
  int depth_ = 0;         // nodes and PROTO bodies being read, one inside the other
  int proto_bodies_ = 0;  // PROTO bodies being read (IS is allowed only inside one)
  std::vector<size_t> line_starts_;
  std::vector<std::unordered_map<std::string, NodeId>> defs_;
  std::unordered_map<std::string, int> next_def_suffix_;  // for enter_def_name
  // Routes and prototypes met inside node bodies, per statement list being read.
  std::vector<std::vector<Statement>> pending_;
  // Comments noted and not yet placed, the end of the last one, the innermost node read.
  std::vector<std::string> lexed_;
  size_t noted_up_to_ = 0;
  NodeId comment_node_ = kNoNode;
};

}  // namespace

Scene read_vrml(std::string_view bytes, const ReadOptions& options) {
  Scene scene;
  // "utf8" says the header, but 1990s files have Latin-1 names and comments: converted, so
  // that what is written is UTF-8.
  std::string converted;
  if (latin1_to_utf8(bytes, false, converted)) {
    scene.warnings.push_back(format_location({options.name, 1, 1}) +
                             "bytes that are not UTF-8 read as Latin-1");
    bytes = converted;
  }
  VrmlReader reader(scene, bytes, options);
  reader.read();
  return scene;
}

}  // namespace sx3d::x3d

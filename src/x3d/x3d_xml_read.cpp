// X3D XML encoding reader on tinyxml2. tinyxml2 gives line numbers; columns are found by
// looking for the element or attribute in the source line, so messages point at the spot.
#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <unordered_map>

#include "base/error.h"
#include "base/text.h"
#include "base/xml_scan.h"
#include "x3d/def_names.h"
#include "x3d/extern_proto.h"
#include "x3d/field_text.h"
#include "x3d/prototypes.h"
#include "x3d/vrml.h"
#include "x3d/x3d_xml.h"

namespace sx3d::x3d {
namespace {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

bool is_blank(const char* s) {
  for (; s && *s; ++s)
    if (*s != ' ' && *s != '\t' && *s != '\n' && *s != '\r') return false;
  return true;
}

// tinyxml2 (9.0.0, Debian's, native and wasm) refuses elements nested TINYXML2_MAX_ELEMENT_DEPTH
// (100) deep while parsing, a compile-time constant of the library. Scenes nest Transforms
// deeper than that, so a text refused for that reason is cut into pieces: every element
// that starts kCutDepth levels below the start of its piece becomes a piece of its own,
// parsed by itself, and leaves in its parent piece a stand-in element of the same name,
// <Name sx3d-deep='k'/>, with as many line breaks inside the tag as the cut text had (so
// line numbers after it stay those of the file). The reader follows the stand-ins.
constexpr int kCutDepth = TINYXML2_MAX_ELEMENT_DEPTH / 2;
// Elements nested deeper than this are refused while cutting, before any piece is parsed:
// twice the reader's node depth limit leaves room for field, ProtoBody and IS elements
// between nodes, and keeps the cut linear in the text (at most kMaxElementDepth / kCutDepth
// pieces inside one another). 1e6 nested Groups took 44 s and 363 MiB to be refused when
// every level was cut and parsed first.
constexpr size_t kMaxElementDepth = 2 * kMaxNodeDepth;
constexpr const char* kStandIn = "sx3d-deep";

struct Piece {
  size_t begin = 0, end = 0;  // the element's text in the source
  int parent = -1;
  size_t base = 0;  // open elements outside it
  std::vector<int> cuts;
  std::string text;
};

// Empty when the text does not scan as XML (tinyxml2 then says what is wrong), or when its
// elements nest deeper than kMaxElementDepth: then *too_deep is the offset of the first
// element past that depth.
std::vector<Piece> cut_deep(std::string_view src, size_t* too_deep) {
  std::vector<Piece> pieces(1);
  pieces[0].end = src.size();
  struct Open {
    size_t start;
    int piece;  // the piece it starts, or -1
  };
  std::vector<Open> open;
  int cur = 0;
  bool nested = true;
  std::optional<XmlProblem> markup = scan_xml(src, [&](const XmlTag& t) {
    if (t.kind == XmlTag::kEmpty) return true;
    if (t.kind == XmlTag::kEnd) {
      if (open.empty()) return nested = false;
      Open o = open.back();
      open.pop_back();
      if (o.piece >= 0) {
        pieces[static_cast<size_t>(o.piece)].end = t.end;
        cur = pieces[static_cast<size_t>(o.piece)].parent;
      }
      return true;
    }
    if (open.size() >= kMaxElementDepth) {
      *too_deep = t.begin;
      return nested = false;
    }
    int piece = -1;
    if (open.size() - pieces[static_cast<size_t>(cur)].base + 1 >= static_cast<size_t>(kCutDepth)) {
      Piece p;
      p.begin = t.begin;
      p.parent = cur;
      p.base = open.size();
      piece = static_cast<int>(pieces.size());
      pieces[static_cast<size_t>(cur)].cuts.push_back(piece);
      pieces.push_back(std::move(p));
      cur = piece;
    }
    open.push_back({t.begin, piece});
    return true;
  });
  if (markup || !nested) return {};
  if (!open.empty()) return {};
  for (Piece& p : pieces) {
    size_t at = p.begin;
    for (int c : p.cuts) {
      const Piece& q = pieces[static_cast<size_t>(c)];
      p.text.append(src.substr(at, q.begin - at));
      size_t name_end = q.begin + 1;
      while (name_end < q.end && !std::strchr(" \t\r\n/>", src[name_end])) ++name_end;
      p.text.append(src.substr(q.begin, name_end - q.begin));
      p.text.append(
          static_cast<size_t>(std::count(src.begin() + static_cast<std::ptrdiff_t>(q.begin),
                                         src.begin() + static_cast<std::ptrdiff_t>(q.end), '\n')),
          '\n');
      p.text += ' ';
      p.text += kStandIn;
      p.text += "='" + std::to_string(c) + "'/>";
      at = q.end;
    }
    p.text.append(src.substr(at, p.end - at));
  }
  return pieces;
}

class XmlReader {
 public:
  XmlReader(Scene& scene, std::string_view src, const ReadOptions& opt)
      : scene_(scene), src_(src), opt_(opt) {
    line_starts_.push_back(0);
    for (size_t i = 0; i < src.size(); ++i)
      if (src[i] == '\n') line_starts_.push_back(i + 1);
    defs_.emplace_back();
  }

  void read() {
    // tinyxml2 needs a terminated buffer; the document keeps its own copy anyway.
    std::string text(src_);
    auto whole = std::make_unique<tinyxml2::XMLDocument>(true, tinyxml2::PRESERVE_WHITESPACE);
    tinyxml2::XMLDocument& doc = *whole;
    doc.Parse(text.c_str(), text.size());
    if (doc.ErrorID() == tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED) {
      size_t too_deep = std::string_view::npos;
      std::vector<Piece> pieces = cut_deep(src_, &too_deep);
      if (too_deep != std::string_view::npos)
        throw ParseError(at_offset(too_deep), "elements nested deeper than " +
                                                  std::to_string(kMaxElementDepth) + " levels");
      if (pieces.empty()) {
        // The scan that cuts found the fault: say it where it is.
        if (std::optional<XmlProblem> p = find_xml_problem(src_))
          throw ParseError(at_offset(p->offset), "malformed XML: " + p->message);
        int line = doc.ErrorLineNum();
        throw ParseError({opt_.name, line, line > 0 ? 1 : 0},
                         "malformed XML: elements nested deeper than tinyxml2's limit of " +
                             std::to_string(TINYXML2_MAX_ELEMENT_DEPTH) +
                             " levels (TINYXML2_MAX_ELEMENT_DEPTH), and the text does not scan "
                             "as XML to be read in pieces");
      }
      for (const Piece& p : pieces) {
        auto d = std::make_unique<tinyxml2::XMLDocument>(true, tinyxml2::PRESERVE_WHITESPACE);
        int offset = at_offset(p.begin).line - 1;
        if (d->Parse(p.text.c_str(), p.text.size()) != tinyxml2::XML_SUCCESS)
          parse_error(*d, offset);
        line_offset_[d.get()] = offset;
        pieces_.push_back(std::move(d));
      }
    } else if (doc.Error()) {
      parse_error(doc, 0);
    } else {
      pieces_.push_back(std::move(whole));
    }
    XMLElement* x3d = pieces_[0]->RootElement();
    if (!x3d) throw ParseError({opt_.name, 1, 1}, "no root element");
    if (std::strcmp(x3d->Name(), "X3D") != 0)
      throw ParseError(where(x3d),
                       std::string("root element is <") + x3d->Name() + ">, expected <X3D>");
    // Both are required (x3dom's examples leave them out): what a browser takes then, said,
    // so that the X3D written has them.
    const char* v = x3d->Attribute("version");
    scene_.version = v ? v : "4.0";
    if (!v) warn(where(x3d), "<X3D> without a version; read as version 4.0");
    const char* p = x3d->Attribute("profile");
    scene_.profile = p ? p : "Full";
    if (!p) warn(where(x3d), "<X3D> without a profile; read as profile Full");
    // Comments around the X3D element and between its children belong to the head, in
    // document order: those before it, those in it, those after it.
    std::vector<std::string> after_root;
    bool past_root = false;
    for (const XMLNode* c = pieces_[0]->FirstChild(); c; c = c->NextSibling()) {
      if (c == x3d) past_root = true;
      if (const tinyxml2::XMLComment* k = c->ToComment())
        keep_comment(k, past_root ? after_root : scene_.head_comments);
    }
    for (XMLNode* c = x3d->FirstChild(); c; c = c->NextSibling()) {
      if (const tinyxml2::XMLComment* k = c->ToComment()) {
        keep_comment(k, scene_.head_comments);
        continue;
      }
      XMLElement* e = real(c->ToElement());
      if (!e) continue;
      std::string_view name = e->Name();
      if (name == "head") {
        read_head(e);
      } else if (name == "Scene" || equal_nocase(name, "Scene")) {
        if (name != "Scene") warn(where(e), "<" + std::string(name) + "> read as <Scene>");
        read_statements(e, scene_.root);
      } else {
        throw ParseError(where(e), "unexpected <" + std::string(name) +
                                       "> in <X3D>, expected <head> or <Scene>");
      }
    }
    for (std::string& c : after_root) scene_.head_comments.push_back(std::move(c));
  }

 private:
  [[noreturn]] void parse_error(const tinyxml2::XMLDocument& doc, int line_offset) const {
    int line = doc.ErrorLineNum() + line_offset;
    // "Error=XML_ERROR_PARSING_TEXT ErrorID=8 (0x8) Line number=3: XMLElement name=Foo"
    // (the line number in the text is the piece's when the file was read in pieces)
    std::string msg = doc.ErrorStr();
    if (line_offset == 0) {
      if (std::optional<XmlProblem> p = find_xml_problem(src_))
        throw ParseError(at_offset(p->offset), "malformed XML: " + p->message);
      // tinyxml2's error in words, at the element it names when it names one.
      size_t named = msg.find("XMLElement name=");
      std::string element = named == std::string::npos ? "" : msg.substr(named + 16);
      SourceLocation location{opt_.name, line, line > 0 ? 1 : 0};
      if (!element.empty() && line > 0 && static_cast<size_t>(line) <= line_starts_.size()) {
        size_t lt = src_.find("<" + element, line_starts_[static_cast<size_t>(line) - 1]);
        if (lt != std::string_view::npos) location = at_offset(lt);
      }
      const char* words = nullptr;
      switch (doc.ErrorID()) {
        case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
          words = "an attribute that is not name='value' (values need quotes; a name once)";
          break;
        case tinyxml2::XML_ERROR_PARSING_TEXT:
          words = "text that is not XML (a bare '&' or '<'?)";
          break;
        case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
          words = "no element at all";
          break;
        default:
          break;
      }
      if (words)
        throw ParseError(location, std::string("malformed XML: ") + words +
                                       (element.empty() ? "" : " in <" + element + ">"));
      throw ParseError(location, "malformed XML: " + msg);
    }
    throw ParseError({opt_.name, line, 1}, std::string("malformed XML: ") + doc.ErrorName());
  }

  // The element a stand-in of a deep piece (cut_deep) stands for; e itself otherwise.
  XMLElement* real(XMLElement* e) {
    if (!e || pieces_.size() < 2) return e;
    const char* k = e->Attribute(kStandIn);
    if (!k || e->GetDocument() == nullptr) return e;
    size_t index = std::strtoul(k, nullptr, 10);
    if (index == 0 || index >= pieces_.size()) return e;
    XMLElement* root = pieces_[index]->RootElement();
    if (!root) return e;
    stand_in_[root] = e;
    return root;
  }
  XMLElement* first(XMLElement* parent, const char* name = nullptr) {
    return real(parent->FirstChildElement(name));
  }
  XMLElement* next(XMLElement* e, const char* name = nullptr) {
    if (pieces_.size() > 1)
      if (auto it = stand_in_.find(e); it != stand_in_.end()) e = it->second;
    return real(e->NextSiblingElement(name));
  }
  int line_of(const XMLElement* e) const {
    int line = e->GetLineNum();
    if (line <= 0 || line_offset_.empty()) return line;
    auto it = line_offset_.find(e->GetDocument());
    return it == line_offset_.end() ? line : line + it->second;
  }

  SourceLocation at_offset(size_t off) const {
    auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), off);
    size_t line = static_cast<size_t>(it - line_starts_.begin());
    return {opt_.name, static_cast<int>(line), static_cast<int>(off - line_starts_[line - 1] + 1)};
  }

  // Offset of "<Name" on the element's line (or after), else the line start.
  size_t element_offset(const XMLElement* e) const {
    int line = line_of(e);
    if (line <= 0 || static_cast<size_t>(line) > line_starts_.size()) return 0;
    size_t start = line_starts_[static_cast<size_t>(line) - 1];
    std::string needle = std::string("<") + e->Name();
    size_t pos = src_.find(needle, start);
    return pos == std::string_view::npos ? start : pos;
  }

  SourceLocation where(const XMLElement* e) const {
    if (line_of(e) <= 0) return {opt_.name, 0, 0};
    return at_offset(element_offset(e));
  }

  // Where the value of attribute attr starts, plus offset characters into it.
  SourceLocation where(const XMLElement* e, std::string_view attr, size_t offset = 0) const {
    size_t pos = element_offset(e);
    size_t end = src_.find('>', pos);
    while (true) {
      pos = src_.find(attr, pos);
      if (pos == std::string_view::npos || pos > end) return where(e);
      size_t q = pos + attr.size();
      while (q < src_.size() &&
             (src_[q] == ' ' || src_[q] == '\t' || src_[q] == '\n' || src_[q] == '\r'))
        ++q;
      bool boundary = pos > 0 && (src_[pos - 1] == ' ' || src_[pos - 1] == '\t' ||
                                  src_[pos - 1] == '\n' || src_[pos - 1] == '\r');
      if (boundary && q < src_.size() && src_[q] == '=') {
        ++q;
        while (q < src_.size() && src_[q] != '"' && src_[q] != '\'') ++q;
        return at_offset(std::min(q + 1 + offset, src_.size()));
      }
      pos += attr.size();
    }
  }

  void warn(const SourceLocation& w, const std::string& what) {
    scene_.warnings.push_back(format_location(w) + what);
  }

  Value parse_attr(const XMLElement* e, const char* attr, FieldType type, const char* text) {
    try {
      return parse_value(type, text, Encoding::kXml);
    } catch (const ValueError& err) {
      throw ParseError(where(e, attr, err.offset),
                       std::string(type_name(type)) + " field '" + attr + "': " + err.what());
    }
  }

  // Appends the comment's text without the white space around it (and without CRs); an
  // empty comment says nothing and is not kept (as the classic reader does with a bare '#').
  static bool keep_comment(const tinyxml2::XMLComment* comment, std::vector<std::string>& into) {
    std::string_view t = comment->Value();
    size_t b = t.find_first_not_of(" \t\r\n");
    if (b == std::string_view::npos) return false;
    t = t.substr(b, t.find_last_not_of(" \t\r\n") - b + 1);
    std::string& out = into.emplace_back();
    for (char c : t)
      if (c != '\r') out += c;
    return true;
  }

  // Appends the comments directly inside parent (an element or the document), in order.
  static void comments_of(const XMLNode* parent, std::vector<std::string>& into) {
    for (const XMLNode* c = parent->FirstChild(); c; c = c->NextSibling())
      if (const tinyxml2::XMLComment* k = c->ToComment()) keep_comment(k, into);
  }

  // The comments of a prototype declaration, its interface and its fields, in document order
  // (those of the body are statements of it).
  static void proto_comments(const XMLElement* e, std::vector<std::string>& into) {
    for (const XMLNode* c = e->FirstChild(); c; c = c->NextSibling()) {
      if (const tinyxml2::XMLComment* k = c->ToComment()) {
        keep_comment(k, into);
      } else if (const XMLElement* ce = c->ToElement()) {
        std::string_view name = ce->Name();
        if (name == "ProtoInterface" || name == "field") proto_comments(ce, into);
      }
    }
  }

  void read_head(XMLElement* head) {
    comments_of(head, scene_.head_comments);
    for (XMLElement* e = first(head); e; e = next(e)) {
      std::string_view name = e->Name();
      if (name == "component") {
        Component c;
        c.name = attr_or(e, "name", "");
        c.level = e->IntAttribute("level", 1);
        scene_.components.push_back(c);
      } else if (name == "unit") {
        Unit u;
        u.category = attr_or(e, "category", "");
        u.name = attr_or(e, "name", "");
        u.conversion_factor = e->DoubleAttribute("conversionFactor", 1.0);
        scene_.units.push_back(u);
      } else if (name == "meta") {
        Meta m;
        for (const XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
          std::string_view an = a->Name();
          if (an == "name")
            m.name = a->Value();
          else if (an == "content")
            m.content = a->Value();
          else
            m.other.emplace_back(a->Name(), a->Value());
        }
        scene_.meta.push_back(std::move(m));
      } else {
        throw ParseError(where(e), "unexpected <" + std::string(name) +
                                       "> in <head>, expected component, unit or meta");
      }
    }
  }

  // The text of a field of unknown type; "NULL" is an SFNode field set to NULL, as the
  // classic encoding's `field NULL` (the XML writer writes such a field as field='NULL').
  static Value raw_or_null(const char* text) {
    if (std::strcmp(text, "NULL") == 0) return make_node(kNoNode);
    return make_raw(text);
  }

  static std::string attr_or(const XMLElement* e, const char* name, const char* fallback) {
    const char* v = e->Attribute(name);
    return v ? v : fallback;
  }

  const char* required(const XMLElement* e, const char* name) {
    const char* v = e->Attribute(name);
    if (!v)
      throw ParseError(where(e),
                       std::string("<") + e->Name() + "> needs a '" + name + "' attribute");
    return v;
  }

  void read_statements(XMLElement* parent, std::vector<Statement>& out) {
    for (XMLNode* c = parent->FirstChild(); c; c = c->NextSibling()) {
      if (const tinyxml2::XMLComment* k = c->ToComment()) {
        if (keep_comment(k, scene_.comments))
          out.push_back({Statement::kComment, static_cast<int32_t>(scene_.comments.size() - 1)});
        continue;
      }
      XMLElement* e = real(c->ToElement());
      if (!e) continue;
      // Statements inside the node (or inside the nodes of a prototype's interface) go
      // with this list: prototypes before it, routes and the rest after it.
      pending_.emplace_back();
      std::vector<Statement> here;
      if (!read_statement_element(e, here)) here.push_back({Statement::kNode, read_node(e)});
      std::vector<Statement> inner = std::move(pending_.back());
      pending_.pop_back();
      for (const Statement& s : inner)
        if (s.kind == Statement::kProto) out.push_back(s);
      out.insert(out.end(), here.begin(), here.end());
      for (const Statement& s : inner)
        if (s.kind != Statement::kProto) out.push_back(s);
    }
  }

  // ProtoDeclare, ExternProtoDeclare, ROUTE, IMPORT, EXPORT into out; false for a node.
  bool read_statement_element(XMLElement* e, std::vector<Statement>& out) {
    std::string_view name = e->Name();
    if (name == "ProtoDeclare" || name == "ExternProtoDeclare") {
      out.push_back({Statement::kProto, read_proto(e)});
      return true;
    }
    // The attributes these statements have; any other is said (the model has no place for it).
    static constexpr std::pair<std::string_view, std::string_view> kAttributes[] = {
        {"ROUTE", "|fromNode|fromField|toNode|toField|"},
        {"IMPORT", "|inlineDEF|importedDEF|AS|description|"},
        {"EXPORT", "|localDEF|AS|description|"}};
    for (const auto& [statement, known] : kAttributes) {
      if (name != statement) continue;
      for (const XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
        std::string bar = "|" + std::string(a->Name()) + "|";
        if (known.find(bar) == std::string_view::npos &&
            std::string_view(a->Name()).find(':') == std::string_view::npos)
          warn(where(e, a->Name()), "attribute '" + std::string(a->Name()) + "' of <" +
                                        std::string(name) + "> is not X3D's; dropped");
      }
    }
    if (name == "ROUTE") {
      read_route(e, out);
    } else if (name == "IMPORT") {
      scene_.imports.push_back({current_def_name(required(e, "inlineDEF")),
                                required(e, "importedDEF"), attr_or(e, "AS", ""),
                                attr_or(e, "description", "")});
      out.push_back({Statement::kImport, static_cast<int32_t>(scene_.imports.size() - 1)});
    } else if (name == "EXPORT") {
      // A renamed node keeps the name other files import it by.
      std::string local = required(e, "localDEF"), as = attr_or(e, "AS", "");
      std::string current = current_def_name(local);
      if (as.empty() && current != local) as = local;
      scene_.exports.push_back({current, as, attr_or(e, "description", "")});
      out.push_back({Statement::kExport, static_cast<int32_t>(scene_.exports.size() - 1)});
    } else {
      return false;
    }
    return true;
  }

  void read_route(XMLElement* e, std::vector<Statement>& out) {
    Route r{required(e, "fromNode"), required(e, "fromField"), required(e, "toNode"),
            required(e, "toField")};
    for (const std::string* d : {&r.from_node, &r.to_node})
      if (!find_def(*d) && !imported(*d))
        warn(where(e), "ROUTE names '" + *d + "', which no DEF before it defines");
    if (find_def(r.from_node) && find_def(r.to_node))
      if (auto problem = route_problem(scene_, *find_def(r.from_node), r.from_field,
                                       *find_def(r.to_node), r.to_field))
        warn(where(e), "ROUTE " + r.from_node + "." + r.from_field + " TO " + r.to_node + "." +
                           r.to_field + ": " + *problem + "; kept");
    r.from_node = current_def_name(r.from_node);
    r.to_node = current_def_name(r.to_node);
    scene_.routes.push_back(std::move(r));
    out.push_back({Statement::kRoute, static_cast<int32_t>(scene_.routes.size() - 1)});
  }

  bool imported(const std::string& name) const {
    for (const Import& i : scene_.imports)
      if ((i.as.empty() ? i.imported_def : i.as) == name) return true;
    return false;
  }

  // The name the node a DEF name means here has in the scene (its own, if it was renamed).
  std::string current_def_name(const std::string& name) const {
    const NodeId* id = find_def(name);
    return id ? scene_.node(*id).def : name;
  }

  const NodeId* find_def(const std::string& name) const {
    auto it = defs_.back().find(name);
    return it == defs_.back().end() ? nullptr : &it->second;
  }

  FieldDecl read_field_decl(XMLElement* e) {
    FieldDecl d;
    d.name = required(e, "name");
    const char* type = required(e, "type");
    auto t = parse_type_name(type);
    if (!t) {
      warn(where(e, "type"),
           std::string("field '") + d.name + "' of unknown type '" + type + "' kept");
      d.type = FieldType::kUnknown;
      d.unknown_type = type;
    } else {
      d.type = *t;
    }
    const char* access = e->Attribute("accessType");
    if (access) {
      auto a = parse_access_name(access);
      if (!a)
        throw ParseError(where(e, "accessType"),
                         std::string("unknown accessType '") + access + "'");
      d.access = *a;
    } else {
      d.access = AccessType::kInitializeOnly;
    }
    d.appinfo = attr_or(e, "appinfo", "");
    d.documentation = attr_or(e, "documentation", "");
    if (d.type == FieldType::kUnknown && first(e))
      throw ParseError(where(first(e)), "field '" + d.name + "' of unknown type '" + type +
                                            "' has nodes for its value (node fields are SFNode "
                                            "or MFNode)");
    read_value_content(e, d.type, d.value, d.has_value);
    return d;
  }

  // The value of a <field> or <fieldValue>: a value attribute or child nodes.
  void read_value_content(XMLElement* e, FieldType type, Value& value, bool& has_value) {
    if (scalar_kind(type) == ScalarKind::kNode) {
      value = Value(type);
      for (XMLElement* c = first(e); c; c = next(c)) {
        if (std::strcmp(c->Name(), "IS") == 0) continue;
        NodeId child = read_node(c);
        if (type == FieldType::SFNode)
          value.nodes()[0] = child;
        else
          value.nodes().push_back(child);
        has_value = true;
      }
      if (const char* v = e->Attribute("value"); v && std::strcmp(v, "NULL") == 0) has_value = true;
      if (type == FieldType::MFNode) has_value = true;
      return;
    }
    if (const char* v = e->Attribute("value")) {
      value = parse_attr(e, "value", type, v);
      has_value = true;
    } else {
      value = Value(type);
    }
  }

  int32_t read_proto(XMLElement* e) {
    DepthGuard guard(*this, e);
    ProtoDeclare p;
    p.name = required(e, "name");
    p.line = line_of(e);
    p.appinfo = attr_or(e, "appinfo", "");
    p.documentation = attr_or(e, "documentation", "");
    bool external = std::strcmp(e->Name(), "ExternProtoDeclare") == 0;
    p.external = external;
    if (external) {
      p.url = parse_attr(e, "url", FieldType::MFString, required(e, "url")).as<std::string>();
      proto_comments(e, p.comments);
      for (XMLElement* f = first(e, "field"); f; f = next(f, "field"))
        p.interface.push_back(read_field_decl(f));
      p.resolved = resolve_extern(p, where(e, "url"));
      scene_.protos.push_back(std::move(p));
      return static_cast<int32_t>(scene_.protos.size() - 1);
    }
    proto_comments(e, p.comments);
    if (XMLElement* iface = first(e, "ProtoInterface")) {
      for (XMLElement* f = first(iface); f; f = next(f)) {
        if (std::strcmp(f->Name(), "field") != 0)
          throw ParseError(where(f), std::string("unexpected <") + f->Name() +
                                         "> in <ProtoInterface>, expected <field>");
        p.interface.push_back(read_field_decl(f));
      }
    }
    // The index is taken before the body (nested declarations come after it), but the name is
    // not in scope there: recursion is not allowed, and a redefinition that uses the name in
    // its body (X_ITE's Double.x3dv) means the prototype before it.
    scene_.protos.push_back(p);
    auto index = static_cast<int32_t>(scene_.protos.size() - 1);
    scene_.protos[static_cast<size_t>(index)].name.clear();
    if (XMLElement* body = first(e, "ProtoBody")) {
      defs_.emplace_back();  // DEF names inside a body are its own
      std::vector<Statement> statements;
      read_statements(body, statements);
      defs_.pop_back();
      scene_.protos[static_cast<size_t>(index)].name = p.name;
      scene_.protos[static_cast<size_t>(index)].body = std::move(statements);
    } else {
      throw ParseError(where(e), "<ProtoDeclare name='" + p.name + "'> has no <ProtoBody>");
    }
    return index;
  }

  int32_t resolve_extern(const ProtoDeclare& p, const SourceLocation& w) {
    std::string tried;
    int32_t index = resolve_extern_proto(scene_, p, opt_, tried);
    // As X3D browsers do, the rest of the scene stays: the declaration and its instances are
    // kept (and written back), unexpanded, with a warning that says which and why.
    if (index < 0)
      warn(w, "ExternProtoDeclare '" + p.name + "': none of its urls resolves locally (" + tried +
                  "); kept, its instances are not drawn");
    return index;
  }

  // As the classic reader: deeper input is refused instead of overflowing the stack.
  static constexpr int kMaxDepth = kMaxNodeDepth;
  struct DepthGuard {
    int& depth;
    DepthGuard(XmlReader& r, const XMLElement* e) : depth(r.depth_) {
      if (++depth > kMaxDepth) {
        --depth;
        throw ParseError(r.where(e),
                         "nodes nested deeper than " + std::to_string(kMaxDepth) + " levels");
      }
    }
    ~DepthGuard() { --depth; }
  };

  // Comments among a node's child elements, each placed before the next child node (or at
  // the end), as the writers put them back.
  struct ChildComments {
    Scene& scene;
    NodeId id;
    std::vector<std::string> pending;

    void place(NodeId before) {
      for (std::string& t : pending) scene.node(id).comments.push_back({std::move(t), before});
      pending.clear();
    }
    void at_start(const XMLElement* holder) {
      std::vector<std::string> texts;
      comments_of(holder, texts);
      for (std::string& t : texts) scene.node(id).comments.push_back({std::move(t), kNoNode});
    }
    // An instance's fieldValue: its comments go before the node elements after them, as the
    // node's own do (its nodes are its elements, in order).
    void among(const XMLElement* field_value, const Value& v) {
      size_t element = 0;
      bool nodes = scalar_kind(v.type) == ScalarKind::kNode;
      for (const XMLNode* k = field_value->FirstChild(); k; k = k->NextSibling()) {
        if (const tinyxml2::XMLComment* kc = k->ToComment()) keep_comment(kc, pending);
        if (k->ToElement() && nodes && element < v.nodes().size()) place(v.nodes()[element++]);
      }
    }
  };

  NodeId read_node(XMLElement* e) {
    DepthGuard guard(*this, e);
    std::string_view name = e->Name();
    if (const char* use = e->Attribute("USE")) {
      const NodeId* id = find_def(use);
      if (!id)
        throw ParseError(where(e, "USE"), std::string("USE '") + use + "' names no DEF before it");
      if (e->FirstChildElement()) warn(where(e), "a USE node's children are ignored");
      return *id;
    }
    if (name == "IS" || name == "field" || name == "fieldValue" || name == "connect" ||
        name == "ProtoInterface" || name == "ProtoBody")
      throw ParseError(where(e), "<" + std::string(name) + "> is not allowed here");
    NodeId id = new_node(e);
    bool instance = scene_.node(id).kind == NodeKind::kProtoInstance;
    read_attributes(e, id, instance);
    std::string source;
    bool has_source = false;
    ChildComments comments{scene_, id, {}};
    for (XMLNode* c = e->FirstChild(); c; c = c->NextSibling()) {
      if (const tinyxml2::XMLComment* k = c->ToComment()) {
        keep_comment(k, comments.pending);
        continue;
      }
      if (tinyxml2::XMLText* text = c->ToText()) {
        if (!text->CData() && is_blank(text->Value())) continue;
        source += text->Value();
        has_source = true;
        continue;
      }
      XMLElement* ce = real(c->ToElement());
      if (!ce) continue;
      std::string_view cn = ce->Name();
      // Comments inside these go at the start of the node (the writers put them there).
      if (cn == "IS" || cn == "field" || (cn == "fieldValue" && !instance)) comments.at_start(ce);
      if (!pending_.empty()) {
        // Statements inside a node (allowed by X3D): they join the enclosing statement list.
        // Into a local first: a nested ProtoDeclare's body grows pending_, which would leave
        // a reference to pending_.back() dangling (found by fuzz_x3d_xml).
        std::vector<Statement> nested;
        if (read_statement_element(ce, nested)) {
          pending_.back().insert(pending_.back().end(), nested.begin(), nested.end());
          continue;
        }
      }
      if (cn == "fieldValue" && !instance) {
        read_node_field_value(ce, id);
      } else if (cn == "IS") {
        for (XMLElement* k = first(ce); k; k = next(k)) {
          if (std::strcmp(k->Name(), "connect") != 0)
            throw ParseError(where(k), std::string("unexpected <") + k->Name() + "> in <IS>");
          scene_.node(id).is.push_back({required(k, "nodeField"), required(k, "protoField")});
        }
      } else if (cn == "field") {
        FieldDecl d = read_field_decl(ce);
        scene_.node(id).decls.push_back(std::move(d));
      } else if (cn == "fieldValue") {
        read_instance_field_value(ce, id, comments);
      } else {
        comments.place(add_child_node(ce, id, instance));
      }
    }
    comments.place(kCommentAtEnd);
    if (has_source) {
      Node& n = scene_.node(id);
      if (field_type(scene_, n, "sourceCode") == FieldType::kUnknown &&
          n.kind != NodeKind::kUnknown)
        warn(where(e), "text content of " + n.type + " kept as sourceCode");
      n.fields.push_back({"sourceCode", make_string(std::move(source))});
    }
    // SFNode fields that stayed without a node (only via odd input) become NULL.
    for (Field& f : scene_.node(id).fields)
      if (f.value.type == FieldType::SFNode && f.value.nodes().empty())
        f.value.nodes().push_back(kNoNode);
    return id;
  }

  // The node an element makes: a ProtoInstance, or a node of the element's type (an HTML
  // spelling read as the type it matches but for case), with its place and DEF name.
  NodeId new_node(XMLElement* e) {
    std::string_view name = e->Name();
    NodeId id;
    if (name == "ProtoInstance") {
      const char* pname = required(e, "name");
      id = scene_.add_node("", attr_or(e, "DEF", ""));
      Node& n = scene_.node(id);
      n.type = pname;
      n.kind = NodeKind::kProtoInstance;
      n.spec = -1;
      n.proto = scene_.find_proto(pname);
      if (n.proto < 0)
        warn(where(e), std::string("ProtoInstance of undeclared prototype '") + pname + "' kept");
    } else {
      std::string_view type = name;
      if (!find_node_spec(name)) {
        // x3dom pages and the files made for them are HTML, case-insensitive: <group>,
        // <timeSensor>. A name that matches one node type but for case is read as that type.
        for (const NodeSpec& spec : node_specs())
          if (equal_nocase(spec.name, name)) {
            warn(where(e), "<" + std::string(name) + "> read as <" + spec.name +
                               "> (X3D XML names are case-sensitive)");
            type = spec.name;
            break;
          }
      }
      id = scene_.add_node(type, attr_or(e, "DEF", ""));
      if (scene_.node(id).kind == NodeKind::kUnknown) {
        // <NULL/> (in X_ITE's parser tests) and the like could not be written as classic.
        if (is_classic_keyword(name))
          throw ParseError(where(e), "<" + std::string(name) +
                                         "> is a keyword of the classic encoding, not a node type");
        warn(where(e), "unknown node " + std::string(name) + " kept");
      }
    }
    Node& n = scene_.node(id);
    n.line = line_of(e);
    n.column = where(e).column;
    if (!n.def.empty())
      if (std::string again = enter_def_name(scene_, id, defs_.back(), next_def_suffix_);
          !again.empty())
        warn(where(e, "DEF"), again);
    return id;
  }

  // The element's attributes as the node's fields, typed by the node's spec or prototype.
  void read_attributes(XMLElement* e, NodeId id, bool instance) {
    for (const XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      std::string_view an = a->Name();
      if (an == "DEF" || an == "containerField" || (instance && an == "name")) continue;
      if (an.find(':') != std::string_view::npos) continue;  // xmlns / xsd attributes
      Node& n = scene_.node(id);
      if (an == "collide" && n.kind == NodeKind::kBuiltin && n.type == "Collision") {
        // VRML97's name, still in X3D files converted from it (xj3d's parser tests).
        warn(where(e, a->Name()), "Collision field 'collide' (VRML97) read as 'enabled'");
        an = "enabled";
      }
      const FieldSpec* spec = spec_field(n, an);
      if (spec &&
          (spec->access == AccessType::kInputOnly || spec->access == AccessType::kOutputOnly))
        warn(where(e, a->Name()), "field '" + std::string(an) + "' of " + n.type + " is " +
                                      std::string(access_name(spec->access)) +
                                      ": a file gives it no value; kept");
      FieldType t = spec ? spec->type : field_type(scene_, n, an);
      // On prototype instances too, unless the prototype declares a field of that name.
      if (t == FieldType::kUnknown && is_html_field(an)) t = FieldType::SFString;
      if (t == FieldType::kUnknown || scalar_kind(t) == ScalarKind::kNode) {
        if (n.kind != NodeKind::kUnknown && t == FieldType::kUnknown)
          warn(where(e, a->Name()),
               "unknown field '" + std::string(an) + "' of " + n.type + " kept");
        if (t != FieldType::kUnknown && std::strcmp(a->Value(), "NULL") == 0) continue;
        scene_.node(id).fields.push_back({std::string(an), raw_or_null(a->Value())});
        continue;
      }
      Value v = parse_attr(e, a->Name(), t, a->Value());
      Node& target = scene_.node(id);
      if (Field* twice = target.find(an)) {
        twice->value = std::move(v);  // collide and enabled both given: the last one wins
        continue;
      }
      target.fields.push_back({std::string(an), std::move(v)});
    }
  }

  // <fieldValue> inside a built-in node: not X3D, but some old parser tests set node fields
  // this way (value or text).
  void read_node_field_value(XMLElement* ce, NodeId id) {
    std::string fname = required(ce, "name");
    // The field becomes an attribute when written back, so its name must be one.
    bool xml_name =
        !fname.empty() && (std::isalpha(static_cast<unsigned char>(fname[0])) || fname[0] == '_');
    for (char c : fname)
      xml_name &= std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
                  c == ':';
    if (!xml_name)
      throw ParseError(where(ce), "field name '" + fname + "' is not an X3D field name");
    warn(where(ce),
         "<fieldValue> inside " + scene_.node(id).type + " read as field '" + fname + "'");
    FieldType t = field_type(scene_, scene_.node(id), fname);
    const char* v = ce->Attribute("value");
    if (!v) v = ce->GetText();
    if (!v) v = "";
    if (t == FieldType::kUnknown || scalar_kind(t) == ScalarKind::kNode)
      scene_.node(id).fields.push_back({fname, raw_or_null(v)});
    else
      scene_.node(id).fields.push_back({fname, parse_attr(ce, "value", t, v)});
  }

  // A ProtoInstance's <fieldValue>, typed by the prototype's interface (kept raw, with a
  // warning, when the interface lacks it).
  void read_instance_field_value(XMLElement* ce, NodeId id, ChildComments& comments) {
    std::string fname = required(ce, "name");
    FieldType t = field_type(scene_, scene_.node(id), fname);
    if (t == FieldType::kUnknown) {
      if (scene_.node(id).proto >= 0)
        warn(where(ce), "fieldValue '" + fname + "' is not in prototype " + scene_.node(id).type +
                            "'s interface; kept");
      if (const char* v = ce->Attribute("value")) {
        Value raw = raw_or_null(v);
        comments.among(ce, raw);
        scene_.node(id).fields.push_back({fname, std::move(raw)});
      } else {
        Value nodes(FieldType::MFNode);
        bool has = false;
        read_value_content(ce, FieldType::MFNode, nodes, has);
        comments.among(ce, nodes);
        scene_.node(id).fields.push_back({fname, std::move(nodes)});
      }
      return;
    }
    Value v;
    bool has = false;
    read_value_content(ce, t, v, has);
    // An SF value cannot be empty (and would not read back): say so here.
    if (!has && scalar_kind(t) != ScalarKind::kNode && !is_multi(t))
      throw ParseError(where(ce), "fieldValue '" + fname + "' has no value");
    comments.among(ce, v);
    scene_.node(id).fields.push_back({fname, std::move(v)});
  }

  // A child node element, into the node field its containerField (or its default) names.
  NodeId add_child_node(XMLElement* ce, NodeId id, bool instance) {
    NodeId child = read_node(ce);
    std::string container = attr_or(ce, "containerField", "");
    if (container.empty()) container = default_container_field(scene_, scene_.node(child));
    Node& n = scene_.node(id);
    if (instance && container == "children" && scene_.node(child).type.rfind("Metadata", 0) == 0)
      container = "metadata";
    FieldType t = field_type(scene_, n, container);
    if (scalar_kind(t) != ScalarKind::kNode) {
      if (n.kind != NodeKind::kUnknown)
        warn(where(ce), "<" + std::string(ce->Name()) + "> in field '" + container + "', which " +
                            n.type + " does not have as a node field; kept");
      t = FieldType::MFNode;
    }
    Field* f = n.find(container);
    if (!f) {
      n.fields.push_back({container, Value(t)});
      f = &n.fields.back();
      if (t == FieldType::SFNode) f->value.nodes().clear();
    } else if (scalar_kind(f->value.type) != ScalarKind::kNode) {
      throw ParseError(where(ce), "field '" + container + "' set twice");
    }
    if (f->value.type == FieldType::SFNode && !f->value.nodes().empty()) {
      // A second node for an SFNode field: keep both rather than lose one.
      warn(where(ce), "more than one node for SFNode field '" + container + "'; kept");
      f->value.type = FieldType::MFNode;
    }
    f->value.nodes().push_back(child);
    return child;
  }

  Scene& scene_;
  std::string_view src_;
  const ReadOptions& opt_;
  std::vector<size_t> line_starts_;
  std::vector<std::unordered_map<std::string, NodeId>> defs_;
  std::unordered_map<std::string, int> next_def_suffix_;  // for enter_def_name
  std::vector<std::vector<Statement>> pending_;
  std::vector<std::unique_ptr<tinyxml2::XMLDocument>> pieces_;  // [0] the document
  std::unordered_map<const tinyxml2::XMLDocument*, int> line_offset_;
  std::unordered_map<const XMLElement*, XMLElement*> stand_in_;
  int depth_ = 0;
};

}  // namespace

Scene read_x3d_xml(std::string_view bytes, const ReadOptions& options) {
  Scene scene;
  scene.meta.clear();
  // The declaration's encoding: tinyxml2 reads bytes as UTF-8 only, and our writers write
  // UTF-8, so Latin-1 text is converted first (else it would be written as invalid UTF-8).
  std::string_view decl = bytes.substr(0, std::min<size_t>(bytes.size(), 200));
  size_t q = decl.find("?>");
  decl = decl.substr(0, q == std::string_view::npos ? 0 : q);
  std::string lower;
  for (char c : decl) lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  bool latin1 =
      lower.find("encoding") != std::string::npos &&
      (lower.find("iso-8859-1") != std::string::npos || lower.find("latin1") != std::string::npos ||
       lower.find("latin-1") != std::string::npos ||
       lower.find("windows-1252") != std::string::npos);
  std::string converted;
  if (latin1_to_utf8(bytes, latin1, converted)) {
    scene.warnings.push_back(format_location({options.name, 1, 1}) +
                             (latin1 ? "ISO-8859-1 text read and kept as UTF-8"
                                     : "bytes that are not UTF-8 read as Latin-1"));
    bytes = converted;
  }
  XmlReader reader(scene, bytes, options);
  reader.read();
  return scene;
}

}  // namespace sx3d::x3d

#include <unordered_map>

#include "x3d/comments.h"
#include "x3d/field_text.h"
#include "x3d/x3d_xml.h"

namespace sx3d::x3d {
namespace {

void append_escaped(std::string& out, std::string_view s) {
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '\'':
        out += "&apos;";
        break;
      case '\n':
        out += "&#10;";
        break;
      case '\r':
        out += "&#13;";
        break;
      case '\t':
        out += "&#9;";
        break;
      default:
        out += c;
    }
  }
}

class XmlWriter {
 public:
  XmlWriter(const Scene& s, const XmlWriteOptions& o) : s_(s), o_(o) {
    written_.assign(s.nodes.size(), 0);
    count_references();
  }

  std::string write() {
    reserve_scene_text(out_, s_);
    out_ += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    const std::string& v = s_.version;
    bool known = v == "3.0" || v == "3.1" || v == "3.2" || v == "3.3" || v == "4.0";
    if (o_.doctype && known)
      out_ += "<!DOCTYPE X3D PUBLIC \"ISO//Web3D//DTD X3D " + v +
              "//EN\" \"https://www.web3d.org/specifications/x3d-" + v + ".dtd\">\n";
    out_ += "<X3D";
    if (!s_.profile.empty()) attr("profile", s_.profile);
    if (!v.empty()) attr("version", v);
    attr("xmlns:xsd", "http://www.w3.org/2001/XMLSchema-instance");
    attr("xsd:noNamespaceSchemaLocation",
         "https://www.web3d.org/specifications/x3d-" + (known ? v : std::string("4.0")) + ".xsd");
    out_ += ">";
    if (!s_.components.empty() || !s_.units.empty() || !s_.meta.empty() ||
        !s_.head_comments.empty()) {
      line(1);
      out_ += "<head>";
      comments(s_.head_comments, 2);
      for (const Component& c : s_.components) {
        line(2);
        out_ += "<component";
        attr("name", c.name);
        attr("level", std::to_string(c.level));
        out_ += "/>";
      }
      for (const Unit& u : s_.units) {
        line(2);
        out_ += "<unit";
        attr("category", u.category);
        attr("name", u.name);
        std::string f;
        append_number(f, u.conversion_factor);
        attr("conversionFactor", f);
        out_ += "/>";
      }
      for (const Meta& m : s_.meta) {
        line(2);
        out_ += "<meta";
        if (!m.content.empty() || m.other.empty()) attr("content", m.content);
        if (!m.name.empty()) attr("name", m.name);
        for (const auto& [k, val] : m.other) attr(k, val);
        out_ += "/>";
      }
      line(1);
      out_ += "</head>";
    }
    line(1);
    if (s_.root.empty()) {
      out_ += "<Scene/>";
    } else {
      out_ += "<Scene>";
      statements(s_.root, 2);
      line(1);
      out_ += "</Scene>";
    }
    line(0);
    out_ += "</X3D>\n";
    return std::move(out_);
  }

 private:
  void count_references() {
    refs_.assign(s_.nodes.size(), 0);
    auto count_value = [&](const Value& v) {
      if (scalar_kind(v.type) == ScalarKind::kNode)
        for (NodeId id : v.nodes())
          if (id != kNoNode) ++refs_[static_cast<size_t>(id)];
    };
    auto count_list = [&](const std::vector<Statement>& list) {
      for (const Statement& st : list)
        if (st.kind == Statement::kNode) ++refs_[static_cast<size_t>(st.index)];
    };
    for (const Node& n : s_.nodes) {
      for (const Field& f : n.fields) count_value(f.value);
      for (const FieldDecl& d : n.decls) count_value(d.value);
    }
    for (const ProtoDeclare& p : s_.protos) {
      count_list(p.body);
      for (const FieldDecl& d : p.interface) count_value(d.value);
    }
    count_list(s_.root);
  }

  std::string def_name(NodeId id) const {
    const Node& n = s_.node(id);
    if (!n.def.empty()) return n.def;
    std::string name(1, '_');  // shared in memory without a DEF name: invent one
    name += std::to_string(id);
    return name;
  }

  void line(int depth) {
    if (o_.indent <= 0) return;
    out_ += '\n';
    out_.append(static_cast<size_t>(depth * o_.indent), ' ');
  }

  void attr(std::string_view name, std::string_view value) {
    out_ += ' ';
    out_ += name;
    out_ += "='";
    append_escaped(out_, value);
    out_ += '\'';
  }

  void comment(std::string_view text, int depth) {
    line(depth);
    out_ += "<!-- ";
    out_ += xml_comment_text(text);
    out_ += " -->";
  }
  void comments(const std::vector<std::string>& list, int depth) {
    for (const std::string& text : list) comment(text, depth);
  }
  void comments(const std::vector<const std::string*>& list, int depth) {
    for (const std::string* text : list) comment(*text, depth);
  }

  void value_attr(std::string_view name, const Value& v) {
    ScalarKind k = scalar_kind(v.type);
    if (k != ScalarKind::kString && k != ScalarKind::kRaw) {
      // Numbers and booleans never need escaping: straight into the output.
      out_ += ' ';
      out_ += name;
      out_ += "='";
      append_value(out_, v, Encoding::kXml);
      out_ += '\'';
      return;
    }
    scratch_.clear();
    append_value(scratch_, v, Encoding::kXml);
    attr(name, scratch_);
  }

  void statements(const std::vector<Statement>& list, int depth) {
    for (const Statement& st : list) {
      switch (st.kind) {
        case Statement::kNode:
          node(st.index, "", depth);
          break;
        case Statement::kProto:
          proto(s_.protos[static_cast<size_t>(st.index)], depth);
          break;
        case Statement::kRoute: {
          const Route& r = s_.routes[static_cast<size_t>(st.index)];
          line(depth);
          out_ += "<ROUTE";
          attr("fromField", r.from_field);
          attr("fromNode", r.from_node);
          attr("toField", r.to_field);
          attr("toNode", r.to_node);
          out_ += "/>";
          break;
        }
        case Statement::kImport: {
          const Import& i = s_.imports[static_cast<size_t>(st.index)];
          line(depth);
          out_ += "<IMPORT";
          if (!i.as.empty()) attr("AS", i.as);
          if (!i.description.empty()) attr("description", i.description);
          attr("importedDEF", i.imported_def);
          attr("inlineDEF", i.inline_def);
          out_ += "/>";
          break;
        }
        case Statement::kExport: {
          const Export& e = s_.exports[static_cast<size_t>(st.index)];
          line(depth);
          out_ += "<EXPORT";
          if (!e.as.empty()) attr("AS", e.as);
          if (!e.description.empty()) attr("description", e.description);
          attr("localDEF", e.local_def);
          out_ += "/>";
          break;
        }
        case Statement::kComment:
          comment(s_.comments[static_cast<size_t>(st.index)], depth);
          break;
      }
    }
  }

  void decl(const FieldDecl& d, int depth, bool with_value) {
    line(depth);
    out_ += "<field";
    attr("accessType", access_name(d.access));
    if (!d.appinfo.empty()) attr("appinfo", d.appinfo);
    if (!d.documentation.empty()) attr("documentation", d.documentation);
    attr("name", d.name);
    attr("type",
         d.type == FieldType::kUnknown ? std::string_view(d.unknown_type) : type_name(d.type));
    bool nodes = scalar_kind(d.type) == ScalarKind::kNode;
    if (with_value && d.has_value && !nodes) value_attr("value", d.value);
    if (with_value && nodes && has_nodes(d.value)) {
      out_ += '>';
      for (NodeId c : d.value.nodes())
        if (c != kNoNode) node(c, "", depth + 1, /*container_known=*/true);
      line(depth);
      out_ += "</field>";
    } else {
      out_ += "/>";
    }
  }

  static bool has_nodes(const Value& v) {
    for (NodeId id : v.nodes())
      if (id != kNoNode) return true;
    return false;
  }

  void proto(const ProtoDeclare& p, int depth) {
    line(depth);
    out_ += p.external ? "<ExternProtoDeclare" : "<ProtoDeclare";
    if (!p.appinfo.empty()) attr("appinfo", p.appinfo);
    if (!p.documentation.empty()) attr("documentation", p.documentation);
    attr("name", p.name);
    if (p.external) {
      value_attr("url", make_strings(p.url));
      if (p.interface.empty() && p.comments.empty()) {
        out_ += "/>";
        return;
      }
      out_ += '>';
      comments(p.comments, depth + 1);
      for (const FieldDecl& d : p.interface) decl(d, depth + 1, false);
      line(depth);
      out_ += "</ExternProtoDeclare>";
      return;
    }
    out_ += '>';
    comments(p.comments, depth + 1);
    if (!p.interface.empty()) {
      line(depth + 1);
      out_ += "<ProtoInterface>";
      for (const FieldDecl& d : p.interface) decl(d, depth + 2, true);
      line(depth + 1);
      out_ += "</ProtoInterface>";
    }
    line(depth + 1);
    out_ += "<ProtoBody>";
    statements(p.body, depth + 2);
    line(depth + 1);
    out_ += "</ProtoBody>";
    line(depth);
    out_ += "</ProtoDeclare>";
  }

  // container: the field this node sits in ("" at statement level). container_known: a
  // fieldValue / field parent already names the field.
  void node(NodeId id, std::string_view container, int depth, bool container_known = false) {
    const Node& n = s_.node(id);
    bool instance = n.kind == NodeKind::kProtoInstance;
    line(depth);
    out_ += '<';
    out_ += instance ? std::string_view("ProtoInstance") : std::string_view(n.type);
    std::string_view natural = default_container_field(s_, n);
    bool need_container = !container_known && !container.empty() && container != natural;
    if (written_[static_cast<size_t>(id)]) {
      attr("USE", def_name(id));
      if (need_container) attr("containerField", container);
      out_ += "/>";
      return;
    }
    written_[static_cast<size_t>(id)] = 1;
    if (!n.def.empty() || refs_[static_cast<size_t>(id)] > 1) attr("DEF", def_name(id));
    if (instance) attr("name", n.type);
    if (need_container) attr("containerField", container);
    const Field* source = nullptr;
    bool children = !n.is.empty() || !n.decls.empty() || !n.comments.empty();
    for (const Field& f : n.fields) {
      if (scalar_kind(f.value.type) == ScalarKind::kNode) {
        children |= has_nodes(f.value) || instance;
        // An SFNode field of a type nobody declared, set to NULL (classic `field NULL`): no
        // child says so in XML, and it has no default to fall back on, so it is written as
        // field='NULL' (read back as an SFNode NULL).
        if (!instance && f.value.type == FieldType::SFNode && !has_nodes(f.value) &&
            field_type(s_, n, f.name) == FieldType::kUnknown)
          attr(f.name, "NULL");
        continue;
      }
      // Script and shader text goes out as CDATA; a ProtoInstance has only fieldValues.
      if (f.name == "sourceCode" && f.value.type == FieldType::SFString && !instance) {
        source = &f;
        children = true;
        continue;
      }
      if (instance) {
        children = true;
        continue;
      }
      value_attr(f.name, f.value);
    }
    if (!children) {
      out_ += "/>";
      return;
    }
    out_ += '>';
    ChildComments placed(n);
    comments(placed.start(), depth + 1);
    if (instance) {
      const ProtoDeclare* p = n.proto >= 0 ? &s_.protos[static_cast<size_t>(n.proto)] : nullptr;
      for (const Field& f : n.fields) {
        bool nodes = scalar_kind(f.value.type) == ScalarKind::kNode;
        if (f.name == "metadata" && nodes && (!p || !p->find("metadata"))) continue;
        line(depth + 1);
        out_ += "<fieldValue";
        attr("name", f.name);
        if (!nodes) {
          value_attr("value", f.value);
          out_ += "/>";
        } else if (!has_nodes(f.value)) {
          // A NULL for a field the (undeclared) prototype does not say is SFNode: say it.
          if (f.value.type == FieldType::SFNode && field_type(s_, n, f.name) == FieldType::kUnknown)
            attr("value", "NULL");
          out_ += "/>";
        } else {
          out_ += '>';
          for (NodeId c : f.value.nodes())
            if (c != kNoNode) {
              comments(placed.take(c), depth + 2);
              node(c, f.name, depth + 2, true);
            }
          line(depth + 1);
          out_ += "</fieldValue>";
        }
      }
    }
    for (const FieldDecl& d : n.decls) decl(d, depth + 1, true);
    if (!n.is.empty()) {
      line(depth + 1);
      out_ += "<IS>";
      for (const IsConnect& c : n.is) {
        line(depth + 2);
        out_ += "<connect";
        attr("nodeField", c.node_field);
        attr("protoField", c.proto_field);
        out_ += "/>";
      }
      line(depth + 1);
      out_ += "</IS>";
    }
    // metadata first: the schema wants it before the other child nodes.
    if (const Field* m = metadata_nodes(n);
        m &&
        !(instance && n.proto >= 0 && s_.protos[static_cast<size_t>(n.proto)].find("metadata")))
      for (NodeId c : m->value.nodes())
        if (c != kNoNode) {
          comments(placed.take(c), depth + 1);
          node(c, "metadata", depth + 1);
        }
    if (!instance)
      for (const Field& f : n.fields) {
        if (scalar_kind(f.value.type) != ScalarKind::kNode || f.name == "metadata") continue;
        for (NodeId c : f.value.nodes())
          if (c != kNoNode) {
            comments(placed.take(c), depth + 1);
            node(c, f.name, depth + 1);
          }
      }
    if (source) {
      // CDATA cannot hold "]]>": split it across two sections.
      const std::string& code = source->value.as<std::string>()[0];
      out_ += "<![CDATA[";
      size_t start = 0;
      for (size_t pos; (pos = code.find("]]>", start)) != std::string::npos; start = pos + 2) {
        out_.append(code, start, pos + 2 - start);
        out_ += "]]><![CDATA[";
      }
      out_.append(code, start, std::string::npos);
      out_ += "]]>";
      if (n.fields.size() == 1 && n.decls.empty() && n.is.empty() && n.comments.empty()) {
        out_ += "</";
        out_ += n.type;
        out_ += '>';
        return;
      }
    }
    comments(placed.end(), depth + 1);
    line(depth);
    out_ += "</";
    out_ += instance ? std::string_view("ProtoInstance") : std::string_view(n.type);
    out_ += '>';
  }

  const Scene& s_;
  const XmlWriteOptions& o_;
  std::string out_;
  std::string scratch_;
  std::vector<uint8_t> written_;
  std::vector<uint32_t> refs_;
};

}  // namespace

std::string write_x3d_xml(const Scene& scene, const XmlWriteOptions& options) {
  XmlWriter w(scene, options);
  return w.write();
}

}  // namespace sx3d::x3d

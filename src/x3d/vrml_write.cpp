#include <algorithm>
#include <map>

#include "x3d/comments.h"
#include "x3d/field_text.h"
#include "x3d/source_code.h"
#include "x3d/vrml.h"

namespace sx3d::x3d {
namespace {

class ClassicWriter {
 public:
  ClassicWriter(const Scene& s, bool vrml97, bool bs_contact)
      : s_(s), vrml97_(vrml97), bs_(bs_contact) {
    written_.assign(s.nodes.size(), 0);
    refs_.assign(s.nodes.size(), 0);
    auto count_value = [&](const Value& v) {
      if (scalar_kind(v.type) == ScalarKind::kNode)
        for (NodeId id : v.nodes())
          if (id != kNoNode) ++refs_[static_cast<size_t>(id)];
    };
    for (const Node& n : s.nodes) {
      for (const Field& f : n.fields) count_value(f.value);
      for (const FieldDecl& d : n.decls) count_value(d.value);
    }
    for (const ProtoDeclare& p : s.protos) {
      for (const FieldDecl& d : p.interface) count_value(d.value);
      for (const Statement& st : p.body)
        if (st.kind == Statement::kNode) ++refs_[static_cast<size_t>(st.index)];
    }
    for (const Statement& st : s.root)
      if (st.kind == Statement::kNode) ++refs_[static_cast<size_t>(st.index)];
  }

  std::string write() {
    reserve_scene_text(out_, s_);
    if (vrml97_) {
      out_ += "#VRML V2.0 utf8\n";
      for (const Meta& m : s_.meta) {
        out_ += "# meta ";
        out_ += m.name;
        out_ += ": ";
        for (char c : m.content) out_ += c == '\n' ? ' ' : c;
        out_ += '\n';
      }
      if (!s_.meta.empty() && !s_.head_comments.empty()) out_ += '\n';  // two comments
      comments(s_.head_comments, -1);
    } else {
      out_ += "#X3D V";
      out_ += s_.version.empty() ? std::string("4.0") : s_.version;
      out_ += " utf8\n";
      comments(s_.head_comments, -1);
      out_ += "PROFILE ";
      out_ += s_.profile.empty() ? std::string("Full") : s_.profile;
      out_ += '\n';
      for (const Component& c : s_.components)
        out_ += "COMPONENT " + c.name + ":" + std::to_string(c.level) + "\n";
      for (const Unit& u : s_.units) {
        out_ += "UNIT " + u.category + " " + u.name + " ";
        append_number(out_, u.conversion_factor);
        out_ += '\n';
      }
      for (const Meta& m : s_.meta) {
        out_ += "META ";
        append_quoted(out_, m.name);
        out_ += ' ';
        append_quoted(out_, m.content);
        out_ += '\n';
      }
    }
    out_ += '\n';
    statements(s_.root, 0);
    return std::move(out_);
  }

 private:
  void line(int depth) {
    out_ += '\n';
    out_.append(static_cast<size_t>(depth * 2), ' ');
  }

  void description(const std::string& text) {
    if (text.empty()) return;
    out_ += " DESCRIPTION ";
    append_quoted(out_, text);
  }

  // Comments one after the other, a blank line between them: the reader takes a '#' line
  // right after another as the same comment.
  void comments(const std::vector<std::string>& list, int depth) {
    for (size_t i = 0; i < list.size(); ++i) {
      if (i > 0) out_ += '\n';
      comment(list[i], depth);
    }
  }
  void comments(const std::vector<const std::string*>& list, int depth) {
    for (const std::string* text : list) comment(*text, depth);
  }

  // Each line of the text as a '#' line; depth -1: at the start of the current line (the
  // head), else on lines of their own.
  void comment(std::string_view text, int depth) {
    // Right after another comment's '#' line, a blank line keeps the two apart.
    if (depth >= 0) {
      size_t last = out_.find_last_of('\n');
      size_t hash = out_.find_first_not_of(' ', last == std::string::npos ? 0 : last + 1);
      if (hash != std::string::npos && out_[hash] == '#') out_ += '\n';
    }
    while (true) {
      size_t eol = text.find('\n');
      std::string_view piece = text.substr(0, eol);
      if (depth >= 0) line(depth);
      out_ += '#';
      if (!piece.empty()) {
        out_ += ' ';
        out_ += piece;
      }
      if (depth < 0) out_ += '\n';
      if (eol == std::string_view::npos) return;
      text.remove_prefix(eol + 1);
    }
  }

  std::string_view access(AccessType a) const {
    return vrml97_ ? vrml97_access_name(a) : access_name(a);
  }

  std::string def_name(NodeId id) const {
    const Node& n = s_.node(id);
    if (!n.def.empty()) return n.def;
    std::string name(1, '_');
    name += std::to_string(id);
    return name;
  }

  void statements(const std::vector<Statement>& list, int depth) {
    for (size_t k = 0; k < list.size(); ++k) {
      const Statement& st = list[k];
      switch (st.kind) {
        case Statement::kNode:
          line(depth);
          node(st.index, depth);
          break;
        case Statement::kProto:
          proto(s_.protos[static_cast<size_t>(st.index)], depth);
          break;
        case Statement::kRoute: {
          const Route& r = s_.routes[static_cast<size_t>(st.index)];
          line(depth);
          out_ +=
              "ROUTE " + r.from_node + "." + r.from_field + " TO " + r.to_node + "." + r.to_field;
          break;
        }
        case Statement::kImport: {
          const Import& i = s_.imports[static_cast<size_t>(st.index)];
          line(depth);
          out_ += "IMPORT " + i.inline_def + "." + i.imported_def;
          if (!i.as.empty()) out_ += " AS " + i.as;
          description(i.description);
          break;
        }
        case Statement::kExport: {
          const Export& e = s_.exports[static_cast<size_t>(st.index)];
          line(depth);
          out_ += "EXPORT " + e.local_def;
          if (!e.as.empty()) out_ += " AS " + e.as;
          description(e.description);
          break;
        }
        case Statement::kComment:
          if (k > 0 && list[k - 1].kind == Statement::kComment) out_ += '\n';
          comment(s_.comments[static_cast<size_t>(st.index)], depth);
          break;
      }
    }
    if (depth == 0) out_ += '\n';
  }

  // With placed, the comments of a node value's children go before them.
  void value(const Value& v, int depth, ChildComments* placed = nullptr) {
    ScalarKind k = scalar_kind(v.type);
    if (k == ScalarKind::kNode) {
      if (v.type == FieldType::SFNode) {
        NodeId id = v.nodes().empty() ? kNoNode : v.nodes()[0];
        if (id == kNoNode)
          out_ += "NULL";
        else
          node(id, depth);
        return;
      }
      out_ += '[';
      for (NodeId c : v.nodes()) {
        if (c == kNoNode) continue;
        if (placed) comments(placed->take(c), depth + 1);
        line(depth + 1);
        node(c, depth + 1);
      }
      line(depth);
      out_ += ']';
      return;
    }
    if (k == ScalarKind::kRaw || !is_multi(v.type)) {
      append_value(out_, v, Encoding::kClassic);
      return;
    }
    out_ += "[ ";
    append_value(out_, v, Encoding::kClassic);
    out_ += " ]";
  }

  void decl(const FieldDecl& d, int depth, bool with_value, const std::vector<IsConnect>* is) {
    line(depth);
    out_ += access(d.access);
    out_ += ' ';
    out_ += d.type == FieldType::kUnknown ? std::string_view(d.unknown_type) : type_name(d.type);
    out_ += ' ';
    out_ += d.name;
    if (is)
      for (const IsConnect& c : *is)
        if (c.node_field == d.name) {
          out_ += " IS " + c.proto_field;
          // A value of its own too (the IS is to an event): the declaration again with the
          // value, as X_ITE writes it, which the reader takes as the value of the first. Not
          // for events, which have no value, nor for node fields without nodes (the XML
          // reader marks every MFNode declaration as given).
          bool takes =
              d.access == AccessType::kInitializeOnly || d.access == AccessType::kInputOutput;
          bool nodes = scalar_kind(d.value.type) == ScalarKind::kNode;
          bool empty = nodes && std::all_of(d.value.nodes().begin(), d.value.nodes().end(),
                                            [](NodeId n) { return n == kNoNode; });
          if (with_value && d.has_value && takes && !empty) decl(d, depth, true, nullptr);
          return;
        }
    bool takes = d.access == AccessType::kInitializeOnly || d.access == AccessType::kInputOutput;
    if (with_value && takes) {
      out_ += ' ';
      if (d.has_value || scalar_kind(d.type) == ScalarKind::kNode)
        value(d.value, depth);
      else
        value(zero_value(d.type), depth);  // classic interface fields need a value
    }
  }

  void proto(const ProtoDeclare& p, int depth) {
    line(depth);
    out_ += p.external ? "EXTERNPROTO " : "PROTO ";
    out_ += p.name;
    out_ += " [";
    comments(p.comments, depth + 1);
    for (const FieldDecl& d : p.interface) decl(d, depth + 1, !p.external, nullptr);
    line(depth);
    out_ += ']';
    if (p.external) {
      out_ += ' ';
      value(make_strings(p.url), depth);
      return;
    }
    out_ += " {";
    statements(p.body, depth + 1);
    line(depth);
    out_ += '}';
  }

  std::string_view classic_field_name(const Node& n, const std::string& f) const {
    if (vrml97_ && n.kind == NodeKind::kBuiltin) {
      if (n.type == "LOD" && f == "children") return "level";
      if (n.type == "Switch" && f == "children") return "choice";
      if (n.type == "Collision" && f == "enabled") return "collide";
    }
    return f;
  }

  static const Node* shader_of(const Scene& s, const Node& appearance) {
    const Field* f = appearance.find("shaders");
    if (!f || scalar_kind(f->value.type) != ScalarKind::kNode) return nullptr;
    for (NodeId id : f->value.nodes())
      if (id != kNoNode && s.node(id).type == "ComposedShader") return &s.node(id);
    return nullptr;
  }

  void node(NodeId id, int depth) {
    const Node& n = s_.node(id);
    if (written_[static_cast<size_t>(id)]) {
      out_ += "USE ";
      out_ += def_name(id);
      return;
    }
    written_[static_cast<size_t>(id)] = 1;
    if (!n.def.empty() || refs_[static_cast<size_t>(id)] > 1) {
      out_ += "DEF ";
      out_ += def_name(id);
      out_ += ' ';
    }
    if (bs_ && n.type == "Appearance" && shader_of(s_, n)) {
      bs_appearance(n, *shader_of(s_, n), depth);
      return;
    }
    out_ += n.type;
    out_ += " {";
    body(n, depth, {});
    line(depth);
    out_ += '}';
  }

  void body(const Node& n, int depth, std::string_view skip_field) {
    ChildComments placed(n);
    comments(placed.start(), depth + 1);
    for (const FieldDecl& d : n.decls) decl(d, depth + 1, true, &n.is);
    for (const IsConnect& c : n.is) {
      bool declared = false;
      for (const FieldDecl& d : n.decls) declared |= d.name == c.node_field;
      if (declared) continue;
      line(depth + 1);
      out_ += classic_field_name(n, c.node_field);
      out_ += " IS " + c.proto_field;
    }
    // The code of a Script or shader (the XML encoding's CDATA) is its first url, as the XML
    // encoding defines it: VRML97 has no sourceCode, and classic X3D readers (X_ITE among
    // them) take code only from url.
    const Field* code = holds_code(n) ? n.find("sourceCode") : nullptr;
    if (code && code->value.type != FieldType::SFString) code = nullptr;
    bool url_written = false;
    auto field = [&](const Field& f) {
      bool nodes = scalar_kind(f.value.type) == ScalarKind::kNode;
      if (f.name == skip_field) {
        if (nodes)
          for (NodeId c : f.value.nodes()) comments(placed.take(c), depth + 1);
        return;
      }
      // VRML97 has no class, id and style (X3D 4.0's, for HTML); FontStyle's style it has.
      if (vrml97_ && is_html_field(f.name) && !spec_field(n, f.name)) return;
      if (code && (f.name == "sourceCode" || f.name == "url")) {
        if (url_written) return;
        url_written = true;
        std::vector<std::string> urls = {script_code_url(code->value.as<std::string>()[0])};
        if (const Field* u = n.find("url"); u && u->value.type == FieldType::MFString)
          for (const std::string& x : u->value.as<std::string>()) urls.push_back(x);
        line(depth + 1);
        out_ += "url ";
        value(make_strings(urls), depth + 1);
        return;
      }
      if (nodes) {
        // The comments before the first child go before the field's name.
        for (NodeId c : f.value.nodes())
          if (c != kNoNode) {
            comments(placed.take(c), depth + 1);
            break;
          }
      }
      line(depth + 1);
      out_ += classic_field_name(n, f.name);
      out_ += ' ';
      value(f.value, depth + 1, nodes ? &placed : nullptr);
    };
    // Metadata first, as the XML encoding has it (and comment_places counts it).
    const Field* metadata = metadata_nodes(n);
    if (metadata) field(*metadata);
    for (const Field& f : n.fields)
      if (&f != metadata) field(f);
    comments(placed.end(), depth + 1);
  }

  // BS Contact: Appearance { material M shaders ComposedShader {fields, parts} } becomes
  // ShaderAppearance { material M vertexShader VertexShader {...} fragmentShader ... }.
  void bs_appearance(const Node& appearance, const Node& shader, int depth) {
    out_ += "ShaderAppearance {";
    body(appearance, depth, "shaders");
    const Field* parts = shader.find("parts");
    for (const char* stage : {"VERTEX", "FRAGMENT"}) {
      bool vertex = stage[0] == 'V';
      line(depth + 1);
      out_ += vertex ? "vertexShader VertexShader {" : "fragmentShader FragmentShader {";
      // The uniforms go with both stages: each program reads the ones it declares.
      for (const FieldDecl& d : shader.decls) decl(d, depth + 2, true, &shader.is);
      std::vector<std::string> urls;
      if (parts && scalar_kind(parts->value.type) == ScalarKind::kNode)
        for (NodeId pid : parts->value.nodes()) {
          if (pid == kNoNode) continue;
          const Node& part = s_.node(pid);
          const Field* type = part.find("type");
          std::string t = type && type->value.type == FieldType::SFString
                              ? type->value.as<std::string>()[0]
                              : std::string("VERTEX");
          if (t != stage) continue;
          if (const Field* u = part.find("url"); u && u->value.type == FieldType::MFString)
            for (const std::string& s : u->value.as<std::string>()) urls.push_back(s);
          if (const Field* c = part.find("sourceCode"); c && c->value.type == FieldType::SFString)
            for (const std::string& text : c->value.as<std::string>())
              urls.push_back(text.compare(0, 5, "data:") == 0 ? text
                                                              : shader_data_url(vertex, text));
        }
      line(depth + 2);
      out_ += "url ";
      value(make_strings(urls), depth + 2);
      line(depth + 1);
      out_ += '}';
    }
    line(depth);
    out_ += '}';
  }

  const Scene& s_;
  bool vrml97_, bs_;
  std::string out_;
  std::vector<uint8_t> written_;
  std::vector<uint32_t> refs_;
};

}  // namespace

std::string write_x3dv(const Scene& scene) {
  return ClassicWriter(scene, false, false).write();
}

std::string write_vrml97(const Scene& scene, const Vrml97Options& options) {
  return ClassicWriter(scene, true, options.bs_contact_shaders).write();
}

std::vector<std::string> vrml97_missing_nodes(const Scene& scene, const Vrml97Options& options) {
  // ISO/IEC 14772-1:1997, 6: the node reference.
  static constexpr std::string_view kVrml97[] = {"Anchor",
                                                 "Appearance",
                                                 "AudioClip",
                                                 "Background",
                                                 "Billboard",
                                                 "Box",
                                                 "Collision",
                                                 "Color",
                                                 "ColorInterpolator",
                                                 "Cone",
                                                 "Coordinate",
                                                 "CoordinateInterpolator",
                                                 "Cylinder",
                                                 "CylinderSensor",
                                                 "DirectionalLight",
                                                 "ElevationGrid",
                                                 "Extrusion",
                                                 "Fog",
                                                 "FontStyle",
                                                 "Group",
                                                 "ImageTexture",
                                                 "IndexedFaceSet",
                                                 "IndexedLineSet",
                                                 "Inline",
                                                 "LOD",
                                                 "Material",
                                                 "MovieTexture",
                                                 "NavigationInfo",
                                                 "Normal",
                                                 "NormalInterpolator",
                                                 "OrientationInterpolator",
                                                 "PixelTexture",
                                                 "PlaneSensor",
                                                 "PointLight",
                                                 "PointSet",
                                                 "PositionInterpolator",
                                                 "ProximitySensor",
                                                 "ScalarInterpolator",
                                                 "Script",
                                                 "Shape",
                                                 "Sound",
                                                 "Sphere",
                                                 "SphereSensor",
                                                 "SpotLight",
                                                 "Switch",
                                                 "Text",
                                                 "TextureCoordinate",
                                                 "TextureTransform",
                                                 "TimeSensor",
                                                 "TouchSensor",
                                                 "Transform",
                                                 "Viewpoint",
                                                 "VisibilitySensor",
                                                 "WorldInfo"};
  std::map<std::string_view, size_t> missing;
  for (const Node& n : scene.nodes) {
    if (n.kind != NodeKind::kBuiltin) continue;
    if (std::find(std::begin(kVrml97), std::end(kVrml97), n.type) != std::end(kVrml97)) continue;
    if (options.bs_contact_shaders && (n.type == "ComposedShader" || n.type == "ShaderPart"))
      continue;
    ++missing[n.type];
  }
  std::vector<std::string> out;
  for (const auto& [type, count] : missing)
    out.push_back(std::string(type) + " (" + std::to_string(count) +
                  (count == 1 ? " node)" : " nodes)"));
  return out;
}

}  // namespace sx3d::x3d

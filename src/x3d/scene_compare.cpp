#include "x3d/scene_compare.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_map>

#include "x3d/comments.h"
#include "x3d/field_text.h"
#include "x3d/source_code.h"

namespace sx3d::x3d {

namespace {

class Comparer {
 public:
  Comparer(const Scene& a, const Scene& b, const CompareOptions& o) : a_(a), b_(b), o_(o) {}

  std::optional<std::string> scenes() {
    if (!o_.compare_head) return statements(a_.root, b_.root, "Scene");
    if (a_.profile != b_.profile) return "profile " + a_.profile + " vs " + b_.profile;
    {
      if (a_.meta.size() != b_.meta.size())
        return "meta count " + std::to_string(a_.meta.size()) + " vs " +
               std::to_string(b_.meta.size());
      for (size_t i = 0; i < a_.meta.size(); ++i)
        if (a_.meta[i].name != b_.meta[i].name || a_.meta[i].content != b_.meta[i].content)
          return "meta " + a_.meta[i].name + " differs";
        else if (o_.compare_meta_attributes && a_.meta[i].other != b_.meta[i].other)
          return "meta " + a_.meta[i].name + ": other attributes differ";
    }
    if (a_.units.size() != b_.units.size()) return std::string("unit count differs");
    for (size_t i = 0; i < a_.units.size(); ++i)
      if (a_.units[i].category != b_.units[i].category || a_.units[i].name != b_.units[i].name ||
          !near(a_.units[i].conversion_factor, b_.units[i].conversion_factor, 1e-12))
        return "unit " + a_.units[i].category + " differs";
    if (a_.components.size() != b_.components.size()) return std::string("component count differs");
    for (size_t i = 0; i < a_.components.size(); ++i)
      if (a_.components[i].name != b_.components[i].name ||
          a_.components[i].level != b_.components[i].level)
        return "component " + a_.components[i].name + " differs";
    if (auto d = comments(a_.head_comments, b_.head_comments, "head")) return d;
    return statements(a_.root, b_.root, "Scene");
  }

 private:
  static std::string comment_key(std::string_view text) {
    std::string safe = xml_comment_text(text), key;
    for (char c : safe) {
      bool space = c == ' ' || c == '\t' || c == '\n' || c == '\r';
      if (!space)
        key += c;
      else if (!key.empty() && key.back() != ' ')
        key += ' ';
    }
    if (!key.empty() && key.back() == ' ') key.pop_back();
    return key;
  }

  static std::optional<std::string> comments(const std::vector<std::string>& x,
                                             const std::vector<std::string>& y,
                                             const std::string& path) {
    if (x.size() != y.size())
      return path + ": " + std::to_string(x.size()) + " vs " + std::to_string(y.size()) +
             " comments";
    for (size_t i = 0; i < x.size(); ++i)
      if (comment_key(x[i]) != comment_key(y[i]))
        return path + ": comment '" + x[i].substr(0, 60) + "' vs '" + y[i].substr(0, 60) + "'";
    return std::nullopt;
  }

  std::optional<std::string> statements(const std::vector<Statement>& x,
                                        const std::vector<Statement>& y, const std::string& path) {
    if (!o_.compare_head && &x == &a_.root) {
      // Without a head (VRML97), the head's comments and META join the scene's comments.
      auto no_comments = [](const std::vector<Statement>& list) {
        std::vector<Statement> out;
        for (const Statement& s : list)
          if (s.kind != Statement::kComment) out.push_back(s);
        return out;
      };
      std::vector<Statement> u = no_comments(x), v = no_comments(y);
      if (u.size() != x.size() || v.size() != y.size()) return statements(u, v, path);
    }
    if (x.size() != y.size())
      return path + ": " + std::to_string(x.size()) + " vs " + std::to_string(y.size()) +
             " statements";
    for (size_t i = 0; i < x.size(); ++i) {
      std::string p = path + "[" + std::to_string(i) + "]";
      if (x[i].kind != y[i].kind) return p + ": statement kinds differ";
      std::optional<std::string> d;
      switch (x[i].kind) {
        case Statement::kNode:
          d = node(x[i].index, y[i].index, p);
          break;
        case Statement::kProto:
          d = proto(x[i].index, y[i].index, p);
          break;
        case Statement::kRoute: {
          const Route& r = a_.routes[static_cast<size_t>(x[i].index)];
          const Route& s = b_.routes[static_cast<size_t>(y[i].index)];
          if (r.from_node != s.from_node || r.from_field != s.from_field ||
              r.to_node != s.to_node || r.to_field != s.to_field)
            d = p + ": ROUTE " + r.from_node + "." + r.from_field + " vs " + s.from_node + "." +
                s.from_field;
          break;
        }
        case Statement::kImport: {
          const Import& r = a_.imports[static_cast<size_t>(x[i].index)];
          const Import& s = b_.imports[static_cast<size_t>(y[i].index)];
          if (r.inline_def != s.inline_def || r.imported_def != s.imported_def || r.as != s.as ||
              r.description != s.description)
            d = p + ": IMPORT differs";
          break;
        }
        case Statement::kExport: {
          const Export& r = a_.exports[static_cast<size_t>(x[i].index)];
          const Export& s = b_.exports[static_cast<size_t>(y[i].index)];
          if (r.local_def != s.local_def || r.as != s.as || r.description != s.description)
            d = p + ": EXPORT differs";
          break;
        }
        case Statement::kComment:
          d = comments({a_.comments[static_cast<size_t>(x[i].index)]},
                       {b_.comments[static_cast<size_t>(y[i].index)]}, p);
          break;
      }
      if (d) return d;
    }
    return std::nullopt;
  }

  std::optional<std::string> decl(const FieldDecl& x, const FieldDecl& y, const std::string& p) {
    if (x.name != y.name || x.type != y.type || x.access != y.access)
      return p + ": field " + x.name + " " + std::string(type_name(x.type)) + " vs " + y.name +
             " " + std::string(type_name(y.type));
    // A field given no value has the zero value the classic encoding writes out.
    bool takes = x.access == AccessType::kInitializeOnly || x.access == AccessType::kInputOutput;
    if (!takes || scalar_kind(x.type) == ScalarKind::kNode) {
      if (scalar_kind(x.type) == ScalarKind::kNode)
        return value(x.value, y.value, p + "/" + x.name);
      return std::nullopt;
    }
    return value(x.has_value ? x.value : zero_value(x.type),
                 y.has_value ? y.value : zero_value(y.type), p + "/" + x.name);
  }

  std::optional<std::string> proto(int32_t x, int32_t y, const std::string& path) {
    const ProtoDeclare& p = a_.protos[static_cast<size_t>(x)];
    const ProtoDeclare& q = b_.protos[static_cast<size_t>(y)];
    std::string here = path + "(proto " + p.name + ")";
    if (p.name != q.name) return here + ": name vs " + q.name;
    if (p.external != q.external || p.url != q.url) return here + ": extern/url differ";
    if (p.interface.size() != q.interface.size()) return here + ": interface sizes differ";
    for (size_t i = 0; i < p.interface.size(); ++i)
      if (auto d = decl(p.interface[i], q.interface[i], here)) return d;
    if (auto d = comments(p.comments, q.comments, here)) return d;
    return statements(p.body, q.body, here + "/body");
  }

  static bool near(double x, double y, double tol) {
    double scale = std::max({1.0, std::fabs(x), std::fabs(y)});
    return std::fabs(x - y) <= tol * scale;
  }

  // Two lists of numbers: the same length and each pair near.
  template <typename T>
  std::optional<std::string> numbers(const std::string& p, const std::vector<T>& u,
                                     const std::vector<T>& v) const {
    if (u.size() != v.size())
      return p + ": " + std::to_string(u.size()) + " vs " + std::to_string(v.size()) + " numbers";
    for (size_t i = 0; i < u.size(); ++i)
      if (!near(u[i], v[i], o_.tolerance))
        return p + ": value " + std::to_string(i) + ": " + std::to_string(u[i]) + " vs " +
               std::to_string(v[i]);
    return std::nullopt;
  }

  static std::string text(const Value& v) {
    std::string s;
    if (scalar_kind(v.type) == ScalarKind::kNode) return "<nodes>";
    append_value(s, v, Encoding::kXml);
    return s.size() > 80 ? s.substr(0, 80) + "..." : s;
  }

  std::optional<std::string> value(const Value& x, const Value& y, const std::string& p) {
    if (x.type != y.type) {
      // Raw text against a typed value: equal when the typed value reads the same way.
      if (x.type == FieldType::kUnknown || y.type == FieldType::kUnknown) {
        const Value& raw = x.type == FieldType::kUnknown ? x : y;
        const Value& typed = x.type == FieldType::kUnknown ? y : x;
        try {
          if (scalar_kind(typed.type) != ScalarKind::kNode)
            return value(parse_value(typed.type, raw.as<std::string>()[0], Encoding::kXml), typed,
                         p);
        } catch (const std::exception&) {
        }
      }
      return p + ": types " + std::string(type_name(x.type)) + " vs " +
             std::string(type_name(y.type));
    }
    switch (scalar_kind(x.type)) {
      case ScalarKind::kFloat:
        return numbers(p, x.as<float>(), y.as<float>());
      case ScalarKind::kDouble:
        return numbers(p, x.as<double>(), y.as<double>());
      case ScalarKind::kNode: {
        const auto& u = x.nodes();
        const auto& v = y.nodes();
        if (u.size() != v.size())
          return p + ": " + std::to_string(u.size()) + " vs " + std::to_string(v.size()) + " nodes";
        for (size_t i = 0; i < u.size(); ++i) {
          if ((u[i] == kNoNode) != (v[i] == kNoNode)) return p + ": NULL in one only";
          if (u[i] == kNoNode) continue;
          if (auto d = node(u[i], v[i], p + "[" + std::to_string(i) + "]")) return d;
        }
        return std::nullopt;
      }
      default:
        if (x.data != y.data) return p + ": '" + text(x) + "' vs '" + text(y) + "'";
        return std::nullopt;
    }
  }

  std::optional<std::string> node(NodeId x, NodeId y, const std::string& path) {
    if (!seen_.insert({x, y}).second) return std::nullopt;
    const Node& n = a_.node(x);
    const Node& m = b_.node(y);
    std::string p = path + "/" + n.type;
    if (n.type != m.type || n.kind != m.kind) return p + ": node type vs " + m.type;
    if (o_.compare_def_names && n.def != m.def)
      return p + ": DEF '" + n.def + "' vs '" + m.def + "'";
    std::set<std::string> names;
    for (const Field& f : n.fields) names.insert(f.name);
    for (const Field& f : m.fields) names.insert(f.name);
    if (holds_code(n) && (n.find("sourceCode") || m.find("sourceCode"))) {
      // Code as sourceCode (XML CDATA) or as the first url entry (VRML97) is the same code.
      if (script_urls(n) != script_urls(m)) return p + ": script code or url differ";
      names.erase("sourceCode");
      names.erase("url");
    }
    for (const std::string& name : names) {
      const Field* f = n.find(name);
      const Field* g = m.find(name);
      Value fv, gv;
      if (f) fv = f->value;
      if (g) gv = g->value;
      if (!f || !g) {
        if (!o_.defaults_equal_absent) return p + ": field " + name + " set in one only";
        try {
          if (!f) fv = default_value(a_, n, name);
          if (!g) gv = default_value(b_, m, name);
        } catch (const std::exception&) {
        }
        if ((!f && fv.type == FieldType::kUnknown) || (!g && gv.type == FieldType::kUnknown))
          return p + ": field " + name + " set in one only";
      }
      if (f && g && scalar_kind(fv.type) == ScalarKind::kNode &&
          scalar_kind(gv.type) == ScalarKind::kNode && fv.type != gv.type &&
          field_type(a_, n, name) == FieldType::kUnknown &&
          field_type(b_, m, name) == FieldType::kUnknown) {
        // A node field nobody declared: neither encoding tells one node from a list of one
        // (classic MF values may go without brackets, XML has only child elements).
        Value u(FieldType::MFNode), w(FieldType::MFNode);
        for (NodeId c : fv.nodes())
          if (c != kNoNode) u.nodes().push_back(c);
        for (NodeId c : gv.nodes())
          if (c != kNoNode) w.nodes().push_back(c);
        bool null_f = fv.type == FieldType::SFNode && u.nodes().empty();
        bool null_g = gv.type == FieldType::SFNode && w.nodes().empty();
        if (null_f != null_g) return p + "." + name + ": NULL in one only";
        if (auto d = value(u, w, p + "." + name)) return d;
        continue;
      }
      if (auto d = value(fv, gv, p + "." + name)) return d;
    }
    if (n.decls.size() != m.decls.size()) return p + ": field declaration counts differ";
    for (size_t i = 0; i < n.decls.size(); ++i)
      if (auto d = decl(n.decls[i], m.decls[i], p)) return d;
    auto key = [](const IsConnect& c) { return c.node_field + "=" + c.proto_field; };
    std::set<std::string> is1, is2;
    for (const IsConnect& c : n.is) is1.insert(key(c));
    for (const IsConnect& c : m.is) is2.insert(key(c));
    if (is1 != is2) return p + ": IS connections differ";
    if (auto d = node_comments(n, m, p)) return d;
    return std::nullopt;
  }

  static std::optional<std::string> node_comments(const Node& n, const Node& m,
                                                  const std::string& path) {
    // In the order written: by place, and in their order at one place.
    auto placed = [](const Node& x) {
      std::vector<std::pair<int, std::string>> out;
      std::vector<int> places = comment_places(x);
      for (size_t i = 0; i < places.size(); ++i) out.emplace_back(places[i], x.comments[i].text);
      std::stable_sort(out.begin(), out.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      return out;
    };
    auto u = placed(n), w = placed(m);
    auto texts = [](const std::vector<std::pair<int, std::string>>& list) {
      std::vector<std::string> out;
      for (const auto& c : list) out.push_back(c.second);
      return out;
    };
    if (auto d = comments(texts(u), texts(w), path)) return d;
    for (size_t i = 0; i < u.size(); ++i)
      if (u[i].first != w[i].first)
        return path + ": comment '" + u[i].second.substr(0, 60) + "' placed at child " +
               std::to_string(u[i].first) + " vs " + std::to_string(w[i].first);
    return std::nullopt;
  }

  static std::vector<std::string> script_urls(const Node& n) {
    std::vector<std::string> out;
    if (const Field* c = n.find("sourceCode"); c && c->value.type == FieldType::SFString)
      out.push_back(script_code_url(c->value.as<std::string>()[0]));
    if (const Field* u = n.find("url"); u && u->value.type == FieldType::MFString)
      for (const std::string& x : u->value.as<std::string>()) out.push_back(x);
    return out;
  }

  const Scene& a_;
  const Scene& b_;
  const CompareOptions& o_;
  std::set<std::pair<NodeId, NodeId>> seen_;
};

}  // namespace

std::optional<std::string> compare_scenes(const Scene& a, const Scene& b,
                                          const CompareOptions& options) {
  Comparer c(a, b, options);
  return c.scenes();
}

SceneStats stats(const Scene& scene) {
  SceneStats s;
  s.nodes = scene.nodes.size();
  s.protos = scene.protos.size();
  s.routes = scene.routes.size();
  for (const Node& n : scene.nodes) {
    if (n.kind == NodeKind::kProtoInstance) ++s.instances;
    if (n.kind == NodeKind::kUnknown) ++s.unknown_nodes;
  }
  return s;
}

}  // namespace sx3d::x3d

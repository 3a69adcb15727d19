#include "x3d/scene.h"

#include "x3d/field_text.h"

namespace sx3d::x3d {

ScalarKind scalar_kind(FieldType t) {
  switch (t) {
    case FieldType::kUnknown:
      return ScalarKind::kRaw;
    case FieldType::SFBool:
    case FieldType::MFBool:
      return ScalarKind::kBool;
    case FieldType::SFInt32:
    case FieldType::MFInt32:
    case FieldType::SFImage:
    case FieldType::MFImage:
      return ScalarKind::kInt32;
    case FieldType::SFColor:
    case FieldType::MFColor:
    case FieldType::SFColorRGBA:
    case FieldType::MFColorRGBA:
    case FieldType::SFFloat:
    case FieldType::MFFloat:
    case FieldType::SFRotation:
    case FieldType::MFRotation:
    case FieldType::SFVec2f:
    case FieldType::MFVec2f:
    case FieldType::SFVec3f:
    case FieldType::MFVec3f:
    case FieldType::SFVec4f:
    case FieldType::MFVec4f:
    case FieldType::SFMatrix3f:
    case FieldType::MFMatrix3f:
    case FieldType::SFMatrix4f:
    case FieldType::MFMatrix4f:
      return ScalarKind::kFloat;
    case FieldType::SFDouble:
    case FieldType::MFDouble:
    case FieldType::SFTime:
    case FieldType::MFTime:
    case FieldType::SFVec2d:
    case FieldType::MFVec2d:
    case FieldType::SFVec3d:
    case FieldType::MFVec3d:
    case FieldType::SFVec4d:
    case FieldType::MFVec4d:
    case FieldType::SFMatrix3d:
    case FieldType::MFMatrix3d:
    case FieldType::SFMatrix4d:
    case FieldType::MFMatrix4d:
      return ScalarKind::kDouble;
    case FieldType::SFString:
    case FieldType::MFString:
      return ScalarKind::kString;
    case FieldType::SFNode:
    case FieldType::MFNode:
      return ScalarKind::kNode;
  }
  return ScalarKind::kRaw;
}

int components(FieldType t) {
  switch (single_of(t)) {
    case FieldType::kUnknown:
    case FieldType::SFImage:
      return 0;
    case FieldType::SFVec2f:
    case FieldType::SFVec2d:
      return 2;
    case FieldType::SFColor:
    case FieldType::SFVec3f:
    case FieldType::SFVec3d:
      return 3;
    case FieldType::SFColorRGBA:
    case FieldType::SFRotation:
    case FieldType::SFVec4f:
    case FieldType::SFVec4d:
      return 4;
    case FieldType::SFMatrix3f:
    case FieldType::SFMatrix3d:
      return 9;
    case FieldType::SFMatrix4f:
    case FieldType::SFMatrix4d:
      return 16;
    default:
      return 1;
  }
}

// The enum lists each SF type right before its MF type, starting at SFBool = 1.
bool is_multi(FieldType t) {
  return t != FieldType::kUnknown && static_cast<int>(t) % 2 == 0;
}
FieldType single_of(FieldType t) {
  return is_multi(t) ? static_cast<FieldType>(static_cast<int>(t) - 1) : t;
}

Value::Value(FieldType t) : type(t) {
  switch (scalar_kind(t)) {
    case ScalarKind::kBool:
      data = std::vector<uint8_t>{};
      break;
    case ScalarKind::kInt32:
      data.emplace<1>();
      break;
    case ScalarKind::kFloat:
      data = std::vector<float>{};
      break;
    case ScalarKind::kDouble:
      data = std::vector<double>{};
      break;
    case ScalarKind::kString:
    case ScalarKind::kRaw:
      data = std::vector<std::string>{};
      break;
    case ScalarKind::kNode:
      data.emplace<5>(t == FieldType::SFNode ? std::vector<NodeId>{kNoNode}
                                             : std::vector<NodeId>{});
      break;
  }
}

size_t Value::size() const {
  return std::visit([](const auto& v) { return v.size(); }, data);
}

size_t Value::count() const {
  if (type == FieldType::SFImage) return 1;
  if (type == FieldType::MFImage) {
    const auto& d = as<int32_t>();
    size_t n = 0;
    for (size_t i = 0; i + 2 < d.size(); ++n)
      i += 3 + static_cast<size_t>(d[i]) * static_cast<size_t>(d[i + 1]);
    return n;
  }
  int c = components(type);
  return c > 0 ? size() / static_cast<size_t>(c) : size();
}

Value zero_value(FieldType t) {
  Value v(t);
  if (is_multi(t) || t == FieldType::kUnknown) return v;
  switch (scalar_kind(t)) {
    case ScalarKind::kBool:
      v.as<uint8_t>().push_back(0);
      break;
    case ScalarKind::kInt32:
      v.as<int32_t>().assign(t == FieldType::SFImage ? 3 : 1, 0);
      break;
    case ScalarKind::kString:
      v.as<std::string>().emplace_back();
      break;
    case ScalarKind::kFloat:
    case ScalarKind::kDouble: {
      int n = components(t);
      std::vector<double> z(static_cast<size_t>(n), 0.0);
      if (t == FieldType::SFRotation) z[2] = 1;
      if (n == 9 || n == 16) {
        int side = n == 9 ? 3 : 4;
        for (int i = 0; i < side; ++i) z[static_cast<size_t>(i * side + i)] = 1;
      }
      if (scalar_kind(t) == ScalarKind::kFloat)
        v.as<float>().assign(z.begin(), z.end());
      else
        v.as<double>() = z;
      break;
    }
    default:
      break;
  }
  return v;
}

Value make_bool(bool v) {
  Value r(FieldType::SFBool);
  r.as<uint8_t>().push_back(v);
  return r;
}
Value make_int(int32_t v) {
  Value r(FieldType::SFInt32);
  r.as<int32_t>().push_back(v);
  return r;
}
Value make_double(FieldType type, double v) {
  Value r(type);
  r.as<double>().push_back(v);
  return r;
}
Value make_float(float v) {
  Value r(FieldType::SFFloat);
  r.as<float>().push_back(v);
  return r;
}
Value make_string(std::string v) {
  Value r(FieldType::SFString);
  r.as<std::string>().push_back(std::move(v));
  return r;
}
Value make_strings(std::vector<std::string> v) {
  Value r(FieldType::MFString);
  r.data.emplace<4>(std::move(v));
  return r;
}
Value make_floats(FieldType type, std::vector<float> v) {
  Value r(type);
  r.data.emplace<2>(std::move(v));
  return r;
}
Value make_ints(std::vector<int32_t> v) {
  Value r(FieldType::MFInt32);
  r.data.emplace<1>(std::move(v));
  return r;
}
Value make_node(NodeId v) {
  Value r(FieldType::SFNode);
  r.nodes()[0] = v;
  return r;
}
Value make_nodes(std::vector<NodeId> v) {
  Value r(FieldType::MFNode);
  r.data.emplace<5>(std::move(v));
  return r;
}
Value make_raw(std::string text) {
  Value r(FieldType::kUnknown);
  r.as<std::string>().push_back(std::move(text));
  return r;
}

const Field* Node::find(std::string_view name) const {
  for (const Field& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}
Field* Node::find(std::string_view name) {
  for (Field& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

const FieldDecl* ProtoDeclare::find(std::string_view field) const {
  for (const FieldDecl& f : interface)
    if (f.name == field) return &f;
  return nullptr;
}

NodeId Scene::add_node(std::string_view type, std::string def) {
  Node n;
  n.type = std::string(type);
  n.def = std::move(def);
  n.spec = find_node_spec_index(type);
  n.kind = n.spec >= 0 ? NodeKind::kBuiltin : NodeKind::kUnknown;
  nodes.push_back(std::move(n));
  return static_cast<NodeId>(nodes.size() - 1);
}

NodeId Scene::add_root_node(std::string_view type, std::string def) {
  NodeId id = add_node(type, std::move(def));
  root.push_back({Statement::kNode, id});
  return id;
}

Field& Scene::set(NodeId id, std::string_view name, Value value) {
  Node& n = node(id);
  if (Field* f = n.find(name)) {
    f->value = std::move(value);
    return *f;
  }
  n.fields.push_back({std::string(name), std::move(value)});
  return n.fields.back();
}

void Scene::add_child(NodeId parent, std::string_view name, NodeId child) {
  Node& n = node(parent);
  FieldType t = field_type(*this, n, name);
  if (Field* f = n.find(name)) {
    if (f->value.type == FieldType::SFNode)
      f->value.nodes()[0] = child;
    else
      f->value.nodes().push_back(child);
    return;
  }
  n.fields.push_back(
      {std::string(name), t == FieldType::SFNode ? make_node(child) : make_nodes({child})});
}

int32_t Scene::add_proto(ProtoDeclare proto) {
  protos.push_back(std::move(proto));
  auto i = static_cast<int32_t>(protos.size() - 1);
  root.push_back({Statement::kProto, i});
  return i;
}

int Scene::find_proto(std::string_view name) const {
  for (size_t i = protos.size(); i-- > 0;)
    if (protos[i].name == name) return static_cast<int>(i);
  return -1;
}

NodeId Scene::find_def(std::string_view def) const {
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].def == def) return static_cast<NodeId>(i);
  return kNoNode;
}

const FieldSpec* spec_field(const Node& node, std::string_view field) {
  if (node.kind != NodeKind::kBuiltin || node.spec < 0) return nullptr;
  return find_field_spec(node_specs()[static_cast<size_t>(node.spec)], field);
}

bool is_html_field(std::string_view field) {
  return field == "class" || field == "id" || field == "style";
}

std::string_view x3d_field_name(const Node& node, std::string_view field) {
  if (node.kind != NodeKind::kBuiltin) return field;
  if (node.type == "LOD" && field == "level") return "children";
  if (node.type == "Switch" && field == "choice") return "children";
  if (node.type == "Collision" && field == "collide") return "enabled";
  return field;
}

namespace {

struct KnownField {
  FieldType type;
  AccessType access;
};

// A field of a node as its type, its declarations or its prototype's interface say, with
// metadata and X3D 4.0's class, id and style (every node's, for HTML and CSS; FontStyle's own
// style comes first); nullopt when none of them knows it.
std::optional<KnownField> known_field(const Scene& scene, const Node& node,
                                      std::string_view field) {
  if (const FieldSpec* f = spec_field(node, field)) return KnownField{f->type, f->access};
  for (const FieldDecl& d : node.decls)
    if (d.name == field) return KnownField{d.type, d.access};
  if (node.kind == NodeKind::kProtoInstance && node.proto >= 0)
    if (const FieldDecl* d = scene.protos[static_cast<size_t>(node.proto)].find(field))
      return KnownField{d->type, d->access};
  if (field == "metadata") return KnownField{FieldType::SFNode, AccessType::kInputOutput};
  if (node.kind == NodeKind::kBuiltin && is_html_field(field))
    return KnownField{FieldType::SFString, AccessType::kInputOutput};
  return std::nullopt;
}

}  // namespace

FieldType field_type(const Scene& scene, const Node& node, std::string_view field) {
  auto known = known_field(scene, node, field);
  return known ? known->type : FieldType::kUnknown;
}

namespace {

// The field an event name stands for: itself, or x for set_x / x_changed when x is an
// inputOutput field (the one only receives, the other only sends), by X3D's names or
// VRML97's. Nullopt when the node has none of them.
std::optional<KnownField> event_end(const Scene& scene, const Node& node, std::string_view name) {
  auto lookup = [&](std::string_view field) -> std::optional<KnownField> {
    field = x3d_field_name(node, field);
    if (auto known = known_field(scene, node, field)) return known;
    // A field the node was given that its type lacks (kept): not judged.
    if (const Field* f = node.find(field))
      return KnownField{f->value.type, AccessType::kInputOutput};
    return std::nullopt;
  };
  if (auto e = lookup(name)) return e;
  std::string_view base = name;
  AccessType direction;
  if (base.substr(0, 4) == "set_") {
    base.remove_prefix(4);
    direction = AccessType::kInputOnly;
  } else if (base.size() > 8 && base.substr(base.size() - 8) == "_changed") {
    base.remove_suffix(8);
    direction = AccessType::kOutputOnly;
  } else {
    return std::nullopt;
  }
  auto e = lookup(base);
  if (!e || e->access != AccessType::kInputOutput) return std::nullopt;
  e->access = direction;
  return e;
}

}  // namespace

std::optional<std::string> route_problem(const Scene& scene, NodeId from,
                                         std::string_view from_field, NodeId to,
                                         std::string_view to_field) {
  const Node& a = scene.node(from);
  const Node& b = scene.node(to);
  auto judged = [&](const Node& n) {
    return n.kind == NodeKind::kBuiltin || (n.kind == NodeKind::kProtoInstance && n.proto >= 0);
  };
  if (!judged(a) || !judged(b)) return std::nullopt;
  auto from_end = event_end(scene, a, from_field);
  if (!from_end) return a.type + " has no field '" + std::string(from_field) + "'";
  auto to_end = event_end(scene, b, to_field);
  if (!to_end) return b.type + " has no field '" + std::string(to_field) + "'";
  if (from_end->access == AccessType::kInputOnly || from_end->access == AccessType::kInitializeOnly)
    return a.type + "." + std::string(from_field) + " sends no events (" +
           std::string(access_name(from_end->access)) + ")";
  if (to_end->access == AccessType::kOutputOnly || to_end->access == AccessType::kInitializeOnly)
    return b.type + "." + std::string(to_field) + " receives no events (" +
           std::string(access_name(to_end->access)) + ")";
  if (from_end->type != to_end->type && from_end->type != FieldType::kUnknown &&
      to_end->type != FieldType::kUnknown)
    return "types differ: " + std::string(type_name(from_end->type)) + " to " +
           std::string(type_name(to_end->type));
  return std::nullopt;
}

Value default_value(const Scene& scene, const Node& node, std::string_view field) {
  if (const FieldSpec* f = spec_field(node, field)) {
    if (scalar_kind(f->type) == ScalarKind::kNode) return Value(f->type);
    std::string_view text = f->default_value;
    // The object model writes string defaults with quotes for MFString, bare for SFString.
    return parse_value(f->type, text, Encoding::kXml);
  }
  for (const FieldDecl& d : node.decls)
    if (d.name == field) return d.has_value ? d.value : Value(d.type);
  if (node.kind == NodeKind::kProtoInstance && node.proto >= 0) {
    if (const FieldDecl* d = scene.protos[static_cast<size_t>(node.proto)].find(field))
      return d->has_value ? d->value : Value(d->type);
  }
  return Value();
}

std::string_view default_container_field(const Scene&, const Node& node) {
  if (node.kind == NodeKind::kBuiltin && node.spec >= 0)
    return node_specs()[static_cast<size_t>(node.spec)].container_field;
  return "children";
}

}  // namespace sx3d::x3d

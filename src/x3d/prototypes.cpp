#include "x3d/prototypes.h"

#include <unordered_map>

namespace sx3d::x3d {

namespace {

void shift_nodes(Value& v, int32_t by) {
  if (scalar_kind(v.type) != ScalarKind::kNode) return;
  for (NodeId& id : v.nodes())
    if (id != kNoNode) id += by;
}

void shift_comment_places(std::vector<NodeComment>& list, int32_t by) {
  for (NodeComment& c : list)
    if (c.before >= 0) c.before += by;
}

void shift_statements(std::vector<Statement>& list, const MergeOffsets& off) {
  for (Statement& s : list) {
    if (s.kind == Statement::kNode) s.index += off.nodes;
    if (s.kind == Statement::kProto) s.index += off.protos;
    if (s.kind == Statement::kRoute) s.index += off.routes;
    if (s.kind == Statement::kComment) s.index += off.comments;
  }
}

}  // namespace

MergeOffsets merge_scene(Scene& into, Scene other) {
  MergeOffsets off{
      static_cast<int32_t>(into.nodes.size()), static_cast<int32_t>(into.protos.size()),
      static_cast<int32_t>(into.routes.size()), static_cast<int32_t>(into.comments.size())};
  for (Node& n : other.nodes) {
    for (Field& f : n.fields) shift_nodes(f.value, off.nodes);
    for (FieldDecl& d : n.decls) shift_nodes(d.value, off.nodes);
    shift_comment_places(n.comments, off.nodes);
    if (n.proto >= 0) n.proto += off.protos;
    into.nodes.push_back(std::move(n));
  }
  for (ProtoDeclare& p : other.protos) {
    for (FieldDecl& d : p.interface) shift_nodes(d.value, off.nodes);
    shift_statements(p.body, off);
    if (p.resolved >= 0) p.resolved += off.protos;
    into.protos.push_back(std::move(p));
  }
  for (Route& r : other.routes) into.routes.push_back(std::move(r));
  for (std::string& c : other.comments) into.comments.push_back(std::move(c));
  for (std::string& w : other.warnings) into.warnings.push_back(std::move(w));
  return off;
}

namespace {

struct Instancer {
  Scene& scene;

  // Copies node id (a body node) with IS resolved against instance; copies are memoised
  // so that DEF/USE inside the body stays shared.
  NodeId copy(NodeId id, NodeId instance, const ProtoDeclare& proto,
              std::unordered_map<NodeId, NodeId>& done) {
    if (id == kNoNode) return kNoNode;
    if (auto it = done.find(id); it != done.end()) return it->second;
    Node n = scene.node(id);  // copy: scene.nodes may grow below
    n.is.clear();
    auto new_id = static_cast<NodeId>(scene.nodes.size());
    scene.nodes.push_back(Node{});
    done[id] = new_id;
    for (Field& f : n.fields)
      if (scalar_kind(f.value.type) == ScalarKind::kNode)
        for (NodeId& c : f.value.nodes()) c = copy(c, instance, proto, done);
    for (const IsConnect& c : scene.node(id).is) {
      const Node& inst = scene.node(instance);
      const Field* given = inst.find(c.proto_field);
      Value v;
      if (given) {
        v = given->value;
      } else if (const FieldDecl* d = proto.find(c.proto_field); d && d->has_value) {
        v = d->value;
      } else {
        continue;
      }
      // Node values of the instance are the instance's own nodes: shared, not copied.
      bool set = false;
      for (Field& f : n.fields)
        if (f.name == c.node_field) {
          f.value = v;
          set = true;
        }
      if (!set) n.fields.push_back({c.node_field, v});
    }
    // Nested instances stay instances: the renderer expands them when it meets them.
    scene.node(new_id) = std::move(n);
    return new_id;
  }
};

const ProtoDeclare* declaration(const Scene& scene, int32_t proto) {
  if (proto < 0) return nullptr;
  const ProtoDeclare* p = &scene.protos[static_cast<size_t>(proto)];
  if (p->external) {
    if (p->resolved < 0) return nullptr;
    p = &scene.protos[static_cast<size_t>(p->resolved)];
  }
  return p;
}

}  // namespace

std::vector<NodeId> instantiate(Scene& scene, NodeId instance) {
  const Node& inst = scene.node(instance);
  if (inst.kind != NodeKind::kProtoInstance) return {};
  const ProtoDeclare* p = declaration(scene, inst.proto);
  if (!p) return {};
  ProtoDeclare proto = *p;  // copy: scene.protos does not grow here, but keep it simple
  Instancer in{scene};
  std::unordered_map<NodeId, NodeId> done;
  std::vector<NodeId> roots;
  for (const Statement& s : proto.body)
    if (s.kind == Statement::kNode) roots.push_back(in.copy(s.index, instance, proto, done));
  return roots;
}

}  // namespace sx3d::x3d

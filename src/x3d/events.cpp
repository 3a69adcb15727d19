#include "x3d/events.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <mutex>
#include <unordered_set>

#include "x3d/source_code.h"

namespace sx3d::x3d {
namespace {

bool starts_with(std::string_view s, std::string_view p) {
  return s.substr(0, p.size()) == p;
}

// The code of one Script url entry (or sourceCode): after its protocol, or a data: URL's.
std::optional<std::string> script_source_url(std::string_view url) {
  size_t start = url.find_first_not_of(" \t\r\n");
  if (start == std::string_view::npos) return std::nullopt;
  std::string_view u = url.substr(start);
  for (std::string_view protocol : {"javascript:", "ecmascript:", "vrmlscript:"})
    if (u.size() >= protocol.size()) {
      bool same = true;
      for (size_t i = 0; i < protocol.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(u[i])) != protocol[i]) same = false;
      if (same) return std::string(u.substr(protocol.size()));
    }
  if (starts_with(u, "data:")) return inline_source(u);
  return std::nullopt;
}

// The interval of keys a fraction falls in: i and the weight t of key i+1 (clamped at
// the ends, as the specification's linear interpolators do).
std::pair<size_t, float> interval(const std::vector<float>& key, float fraction) {
  size_t n = key.size();
  if (n == 0) return {0, 0};
  if (fraction <= key[0]) return {0, 0};
  if (fraction >= key[n - 1]) return {n - 1, 0};
  size_t i = size_t(std::upper_bound(key.begin(), key.end(), fraction) - key.begin()) - 1;
  float span = key[i + 1] - key[i];
  return {i, span > 0 ? (fraction - key[i]) / span : 0};
}

using Quat = std::array<double, 4>;  // x y z w

Quat to_quat(const float* r) {
  double len = std::sqrt(double(r[0]) * r[0] + double(r[1]) * r[1] + double(r[2]) * r[2]);
  if (len == 0) return {0, 0, 0, 1};
  double s = std::sin(r[3] / 2) / len;
  return {r[0] * s, r[1] * s, r[2] * s, std::cos(r[3] / 2)};
}

std::array<float, 4> to_rotation(const Quat& q) {
  double w = std::clamp(q[3], -1.0, 1.0);
  double angle = 2 * std::acos(w);
  double s = std::sqrt(std::max(0.0, 1 - w * w));
  if (s < 1e-9) return {0, 0, 1, 0};
  return {float(q[0] / s), float(q[1] / s), float(q[2] / s), float(angle)};
}

// Spherical linear interpolation along the shorter arc.
Quat slerp(Quat a, Quat b, double t) {
  double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  if (dot < 0) {
    for (double& c : b) c = -c;
    dot = -dot;
  }
  double wa = 1 - t, wb = t;
  if (dot < 0.9995) {
    double theta = std::acos(std::min(dot, 1.0));
    wa = std::sin((1 - t) * theta) / std::sin(theta);
    wb = std::sin(t * theta) / std::sin(theta);
  }
  Quat q;
  double len = 0;
  for (int k = 0; k < 4; ++k) {
    q[size_t(k)] = wa * a[size_t(k)] + wb * b[size_t(k)];
    len += q[size_t(k)] * q[size_t(k)];
  }
  len = std::sqrt(len);
  for (double& c : q) c /= len;
  return q;
}

std::array<float, 3> rgb_to_hsv(const float* c) {
  float mx = std::max({c[0], c[1], c[2]}), mn = std::min({c[0], c[1], c[2]});
  float d = mx - mn, h = 0;
  if (d > 0) {
    if (mx == c[0])
      h = std::fmod((c[1] - c[2]) / d + 6.0f, 6.0f);
    else if (mx == c[1])
      h = (c[2] - c[0]) / d + 2;
    else
      h = (c[0] - c[1]) / d + 4;
  }
  return {h * 60.0f, mx > 0 ? d / mx : 0, mx};
}

std::array<float, 3> hsv_to_rgb(float h, float s, float v) {
  h = std::fmod(h, 360.0f);
  if (h < 0) h += 360.0f;
  float c = v * s, x = c * (1 - std::fabs(std::fmod(h / 60.0f, 2.0f) - 1)), m = v - c;
  std::array<float, 3> rgb{};
  int sector = int(h / 60.0f) % 6;
  static const int kOrder[6][3] = {{0, 1, 2}, {1, 0, 2}, {2, 0, 1},
                                   {2, 1, 0}, {1, 2, 0}, {0, 2, 1}};
  float parts[3] = {c, x, 0};
  for (int k = 0; k < 3; ++k) rgb[size_t(k)] = parts[kOrder[sector][k]] + m;
  return rgb;
}

// ColorInterpolator: in HSV, the hue along the shorter way round.
std::array<float, 3> color_lerp(const float* a, const float* b, float t) {
  std::array<float, 3> p = rgb_to_hsv(a), q = rgb_to_hsv(b);
  float dh = q[0] - p[0];
  if (dh > 180) dh -= 360;
  if (dh < -180) dh += 360;
  // A grey has no hue: it takes the other's.
  if (p[1] == 0) p[0] = q[0], dh = 0;
  if (q[1] == 0) dh = 0;
  return hsv_to_rgb(p[0] + t * dh, p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2]));
}

bool is_interpolator(std::string_view type) {
  return type == "ScalarInterpolator" || type == "PositionInterpolator" ||
         type == "PositionInterpolator2D" || type == "ColorInterpolator" ||
         type == "OrientationInterpolator" || type == "CoordinateInterpolator" ||
         type == "CoordinateInterpolator2D" || type == "NormalInterpolator";
}

}  // namespace

namespace {

// A field's access: the node type's, a declared field's, or the prototype's interface.
std::optional<AccessType> access_of(const Scene& scene, const Node& node, std::string_view field) {
  if (const FieldSpec* f = spec_field(node, field)) return f->access;
  for (const FieldDecl& d : node.decls)
    if (d.name == field) return d.access;
  if (node.kind == NodeKind::kProtoInstance && node.proto >= 0 &&
      size_t(node.proto) < scene.protos.size())
    if (const FieldDecl* d = scene.protos[size_t(node.proto)].find(field)) return d->access;
  return std::nullopt;
}

}  // namespace

std::string event_field(const Scene& scene, const Node& node, std::string_view event) {
  if (access_of(scene, node, event)) return std::string(event);
  auto input_output = [&](std::string_view f) {
    std::optional<AccessType> a = access_of(scene, node, f);
    return a && *a == AccessType::kInputOutput;
  };
  if (starts_with(event, "set_") && input_output(event.substr(4)))
    return std::string(event.substr(4));
  constexpr std::string_view kChanged = "_changed";
  if (event.size() > kChanged.size() && event.substr(event.size() - kChanged.size()) == kChanged &&
      input_output(event.substr(0, event.size() - kChanged.size())))
    return std::string(event.substr(0, event.size() - kChanged.size()));
  return std::string(event);
}

uint64_t EventGraph::key(NodeId node, std::string_view field) {
  uint64_t out;
  if (find_key(node, field, out)) return out;
  output_names_.emplace_back(field);
  return (uint64_t(uint32_t(node)) << 32) | (output_names_.size() - 1);
}

bool EventGraph::routed(NodeId node, std::string_view field) const {
  for (size_t i = 0; i < output_names_.size(); ++i)
    if (output_names_[i] == field) return routes_.count((uint64_t(uint32_t(node)) << 32) | i) > 0;
  return false;
}

bool EventGraph::find_key(NodeId node, std::string_view field, uint64_t& out) const {
  for (size_t i = 0; i < output_names_.size(); ++i)
    if (output_names_[i] == field) {
      out = (uint64_t(uint32_t(node)) << 32) | i;
      return true;
    }
  return false;
}

namespace {

// Nodes in walk order from a list of statements, each once: the order instantiate() copies
// a body in (a node, then the nodes of its fields in order, depth first).
void preorder(const Scene& s, NodeId id, std::vector<uint8_t>& seen, std::vector<NodeId>& out) {
  if (id == kNoNode || seen[size_t(id)]) return;
  seen[size_t(id)] = 1;
  out.push_back(id);
  for (const Field& f : s.node(id).fields)
    if (scalar_kind(f.value.type) == ScalarKind::kNode)
      for (NodeId c : f.value.nodes()) preorder(s, c, seen, out);
}

std::vector<NodeId> statement_nodes(const Scene& s, const std::vector<Statement>& list) {
  std::vector<uint8_t> seen(s.nodes.size(), 0);
  std::vector<NodeId> out;
  for (const Statement& st : list)
    if (st.kind == Statement::kNode) preorder(s, st.index, seen, out);
  return out;
}

// DEF name -> node among `nodes` (the first of a name wins, as a later one is renamed).
std::unordered_map<std::string, NodeId> def_scope(const Scene& s,
                                                  const std::vector<NodeId>& nodes) {
  std::unordered_map<std::string, NodeId> out;
  for (NodeId id : nodes)
    if (!s.node(id).def.empty()) out.emplace(s.node(id).def, id);
  return out;
}

const ProtoDeclare* body_of(const Scene& s, int32_t proto) {
  if (proto < 0 || size_t(proto) >= s.protos.size()) return nullptr;
  const ProtoDeclare* p = &s.protos[size_t(proto)];
  if (p->external) p = p->resolved >= 0 ? &s.protos[size_t(p->resolved)] : nullptr;
  return p;
}

}  // namespace

EventGraph::EventGraph(Scene& scene)
    : scene_(scene), in_body_(scene.nodes.size(), 0), changed_(scene.nodes.size(), 0) {
  // A prototype body's own nodes are templates: they neither run nor take routes.
  std::vector<uint8_t> body_route(scene.routes.size(), 0);
  for (const ProtoDeclare& p : scene.protos) {
    for (NodeId id : statement_nodes(scene, p.body)) in_body_[size_t(id)] = 1;
    for (const Statement& st : p.body)
      if (st.kind == Statement::kRoute && size_t(st.index) < body_route.size())
        body_route[size_t(st.index)] = 1;
  }
  std::unordered_map<std::string, NodeId> scope =
      def_scope(scene, statement_nodes(scene, scene.root));
  auto find = [&](const std::string& def) {
    auto it = scope.find(def);
    return it == scope.end() ? kNoNode : it->second;
  };
  for (size_t i = 0; i < scene.routes.size(); ++i) {
    if (body_route[i]) continue;
    const Route& r = scene.routes[i];
    NodeId from = find(r.from_node), to = find(r.to_node);
    std::string where =
        "ROUTE " + r.from_node + "." + r.from_field + " TO " + r.to_node + "." + r.to_field;
    if (from == kNoNode || to == kNoNode) {
      messages_.push_back(where + ": no node " + (from == kNoNode ? r.from_node : r.to_node));
      continue;
    }
    connect(from, r.from_field, to, r.to_field, where);
  }
  for (NodeId i = 0; i < NodeId(scene.nodes.size()); ++i)
    if (!in_body_[size_t(i)] && scene.node(i).kind == NodeKind::kBuiltin &&
        scene.node(i).type == "TimeSensor")
      timers_.push_back(i);
}

bool EventGraph::connect(NodeId from, std::string_view from_field, NodeId to,
                         std::string_view to_field, const std::string& where, bool relay) {
  if (relay) {
    // An IS connection: the instance's interface field relays events into or out of its
    // body whatever its own access; only the types must agree.
    FieldType a =
        field_type(scene_, scene_.node(from), event_field(scene_, scene_.node(from), from_field));
    FieldType b =
        field_type(scene_, scene_.node(to), event_field(scene_, scene_.node(to), to_field));
    if (a != b && a != FieldType::kUnknown && b != FieldType::kUnknown) {
      messages_.push_back(where + ": types differ: " + std::string(type_name(a)) + " and " +
                          std::string(type_name(b)) + "; not made");
      return false;
    }
  } else if (std::optional<std::string> problem =
                 route_problem(scene_, from, from_field, to, to_field)) {
    messages_.push_back(where + ": " + *problem + "; not made");
    return false;
  }
  std::string out = event_field(scene_, scene_.node(from), from_field);
  routes_[key(from, out)].push_back({to, event_field(scene_, scene_.node(to), to_field)});
  ++route_count_;
  return true;
}

bool EventGraph::add_route(NodeId from, std::string_view from_field, NodeId to,
                           std::string_view to_field) {
  const Node& a = scene_.node(from);
  const Node& b = scene_.node(to);
  std::string where = "ROUTE " + (a.def.empty() ? a.type : a.def) + "." + std::string(from_field) +
                      " TO " + (b.def.empty() ? b.type : b.def) + "." + std::string(to_field);
  return connect(from, from_field, to, to_field, where);
}

bool EventGraph::add_instance(NodeId instance, NodeId first_copy, size_t copies) {
  const Node& inst = scene_.node(instance);
  const ProtoDeclare* p = body_of(scene_, inst.proto);
  if (!p) return false;
  std::vector<NodeId> body = statement_nodes(scene_, p->body);
  std::string where = "line " + std::to_string(inst.line) + ": " + inst.type + " instance";
  if (body.size() != copies || size_t(first_copy) + copies > scene_.nodes.size()) {
    messages_.push_back(where + ": its copy does not match its body; its events are not run");
    return false;
  }
  for (size_t k = 0; k < copies; ++k) {
    const Node& t = scene_.node(body[k]);
    const Node& c = scene_.node(first_copy + NodeId(k));
    if (t.type != c.type || t.def != c.def) {
      messages_.push_back(where + ": its copy does not match its body; its events are not run");
      return false;
    }
  }
  auto copy_of = [&](NodeId template_id) {
    auto it = std::find(body.begin(), body.end(), template_id);
    return it == body.end() ? kNoNode : first_copy + NodeId(it - body.begin());
  };
  std::unordered_map<std::string, NodeId> scope = def_scope(scene_, body);
  for (const Statement& st : p->body) {
    if (st.kind != Statement::kRoute || size_t(st.index) >= scene_.routes.size()) continue;
    const Route& r = scene_.routes[size_t(st.index)];
    auto from = scope.find(r.from_node), to = scope.find(r.to_node);
    std::string route =
        "ROUTE " + r.from_node + "." + r.from_field + " TO " + r.to_node + "." + r.to_field;
    if (from == scope.end() || to == scope.end()) {
      messages_.push_back(where + ": " + route + ": no node " +
                          (from == scope.end() ? r.from_node : r.to_node));
      continue;
    }
    connect(copy_of(from->second), r.from_field, copy_of(to->second), r.to_field,
            where + ": " + route);
  }
  for (size_t k = 0; k < copies; ++k) {
    NodeId copy = first_copy + NodeId(k);
    for (const IsConnect& c : scene_.node(body[k]).is) {
      const FieldDecl* d = p->find(c.proto_field);
      if (!d) continue;
      std::string route = where + ": IS " + c.node_field + " " + c.proto_field;
      // An IS to an interface event carries it both ways where the access allows.
      if (d->access == AccessType::kInputOnly || d->access == AccessType::kInputOutput)
        connect(instance, c.proto_field, copy, c.node_field, route, true);
      if (d->access == AccessType::kOutputOnly || d->access == AccessType::kInputOutput) {
        const FieldSpec* f = spec_field(scene_.node(copy), c.node_field);
        if (!f || f->access == AccessType::kOutputOnly || f->access == AccessType::kInputOutput)
          connect(copy, c.node_field, instance, c.proto_field, route, true);
      }
    }
    const Node& n = scene_.node(copy);
    if (n.kind == NodeKind::kBuiltin && n.type == "TimeSensor" &&
        std::find(timers_.begin(), timers_.end(), copy) == timers_.end())
      timers_.push_back(copy);
    if (n.kind == NodeKind::kBuiltin && n.type == "Script") instance_scripts_.push_back(copy);
  }
  return true;
}

const Value& default_field_value(const Scene& scene, const Node& node, std::string_view field) {
  // Parsing a default from the spec's text costs more than a frame's worth of interpolation
  // (10,000 animated Transforms: 45 ms a tick before): once per node type and field.
  static std::mutex lock;
  static std::unordered_map<const FieldSpec*, Value> builtin;
  static std::unordered_map<int, Value> empty;
  std::lock_guard<std::mutex> hold(lock);
  if (const FieldSpec* f = spec_field(node, field)) {
    auto it = builtin.find(f);
    if (it == builtin.end()) it = builtin.emplace(f, default_value(scene, node, field)).first;
    return it->second;
  }
  const FieldDecl* d = nullptr;
  for (const FieldDecl& decl : node.decls)
    if (decl.name == field) d = &decl;
  if (!d && node.kind == NodeKind::kProtoInstance && node.proto >= 0 &&
      size_t(node.proto) < scene.protos.size())
    d = scene.protos[size_t(node.proto)].find(field);
  if (d && d->has_value) return d->value;
  FieldType type = d ? d->type : FieldType::kUnknown;
  auto it = empty.find(int(type));
  if (it == empty.end()) it = empty.emplace(int(type), Value(type)).first;
  return it->second;
}

const Value& EventGraph::field_value(NodeId node, std::string_view field) const {
  const Node& n = scene_.node(node);
  if (const Field* f = n.find(field)) return f->value;
  return default_field_value(scene_, n, field);
}

void EventGraph::store(NodeId node, const std::string& field, const Value& value) {
  scene_.set(node, field, value);
  if (size_t(node) >= changed_.size()) changed_.resize(scene_.nodes.size(), 0);
  if (!changed_[size_t(node)]) {
    changed_[size_t(node)] = 1;
    changed_list_.push_back(node);
  }
}

std::vector<NodeId> EventGraph::take_changed() {
  for (NodeId n : changed_list_) changed_[size_t(n)] = 0;
  return std::exchange(changed_list_, {});
}

void EventGraph::send(NodeId node, std::string_view field, const Value& value, double now) {
  std::vector<Output> out;
  const std::string name = event_field(scene_, scene_.node(node), field);  // outlives the cascade
  receive(node, name, value, now, out);
  cascade(std::move(out), now);
}

void EventGraph::emit(NodeId node, const std::vector<std::pair<std::string, Value>>& outputs,
                      double now) {
  std::vector<Output> out;
  for (const auto& [field, value] : outputs) {
    // Outputs are not fields a file could hold; an inputOutput one (offset) keeps its value.
    const FieldSpec* spec = spec_field(scene_.node(node), field);
    if (!spec || spec->access == AccessType::kInputOutput) store(node, field, value);
    out.push_back({node, field, value});
  }
  cascade(std::move(out), now);
}

bool EventGraph::wants_ticks(double now) const {
  for (NodeId id : timers_) {
    auto st = timer_state_.find(id);
    if (st != timer_state_.end() && st->second.active) return true;
    auto number = [&](const char* f) {
      const Value& v = field_value(id, f);
      return scalar_kind(v.type) == ScalarKind::kDouble && !v.as<double>().empty()
                 ? v.as<double>()[0]
                 : 0.0;
    };
    auto flag = [&](const char* f) {
      const Value& v = field_value(id, f);
      return scalar_kind(v.type) == ScalarKind::kBool && !v.as<uint8_t>().empty() &&
             v.as<uint8_t>()[0];
    };
    if (!flag("enabled")) continue;
    double start = number("startTime"), stop = number("stopTime"), cycle = number("cycleInterval");
    if (cycle <= 0) cycle = 1;
    double end = flag("loop") ? INFINITY : start + cycle;
    if (stop > start) end = std::min(end, stop);
    if (end > now) return true;  // running from its start, or starting later
  }
  return false;
}

void EventGraph::tick(double now) {
  std::vector<Output> out;
  for (NodeId t : timers_) timer(t, now, out);
  cascade(std::move(out), now);
}

void EventGraph::cascade(std::vector<Output> outputs, double now) {
  // Each output field sends once per cascade: a loop of routes ends where it began.
  std::unordered_set<uint64_t>& sent = sent_;  // kept: its buckets are not made again
  sent.clear();
  for (size_t i = 0; i < outputs.size(); ++i) {
    Output o = std::move(outputs[i]);
    uint64_t k;
    if (!find_key(o.node, o.field, k)) continue;  // routed nowhere
    if (!sent.insert(k).second) continue;
    auto it = routes_.find(k);
    if (it == routes_.end()) continue;
    for (const Target& t : it->second) receive(t.node, t.field, o.value, now, outputs);
  }
}

void EventGraph::receive(NodeId id, const std::string& field, const Value& value, double now,
                         std::vector<Output>& out) {
  const Node& n = scene_.node(id);
  const std::string& type = n.type;
  auto send_out = [&](const char* f, Value v) {
    if (routed(id, f)) out.push_back({id, f, std::move(v)});
  };
  auto bool_in = [&]() { return !value.as<uint8_t>().empty() && value.as<uint8_t>()[0]; };
  if (n.kind == NodeKind::kBuiltin && is_interpolator(type) && field == "set_fraction") {
    if (value.as<float>().empty()) return;
    float fraction = value.as<float>()[0];
    const std::vector<float>& key = field_value(id, "key").as<float>();
    const Value& kv = field_value(id, "keyValue");
    const std::vector<float>& v = kv.as<float>();
    if (key.empty() || v.empty()) return;
    auto [i, t] = interval(key, fraction);
    size_t next = std::min(i + 1, key.size() - 1);
    FieldType single = single_of(kv.type);
    size_t per_key = v.size() / key.size();  // numbers per key: 1, 2, 3, 4 or m points
    if (per_key == 0 || v.size() % key.size() != 0) return;
    const float* a = v.data() + i * per_key;
    const float* b = v.data() + next * per_key;
    std::vector<float> r(per_key);
    if (type == "OrientationInterpolator") {
      std::array<float, 4> q = to_rotation(slerp(to_quat(a), to_quat(b), t));
      r.assign(q.begin(), q.end());
    } else if (type == "ColorInterpolator") {
      std::array<float, 3> c = color_lerp(a, b, t);
      r.assign(c.begin(), c.end());
    } else {
      for (size_t k = 0; k < per_key; ++k) r[k] = a[k] + t * (b[k] - a[k]);
      if (type == "NormalInterpolator")
        for (size_t p = 0; p + 2 < per_key; p += 3) {
          float len = std::sqrt(r[p] * r[p] + r[p + 1] * r[p + 1] + r[p + 2] * r[p + 2]);
          if (len > 0)
            for (size_t k = 0; k < 3; ++k) r[p + k] /= len;
        }
    }
    bool many = type == "CoordinateInterpolator" || type == "CoordinateInterpolator2D" ||
                type == "NormalInterpolator";
    send_out("value_changed", make_floats(many ? kv.type : single, std::move(r)));
    return;
  }
  if (n.kind == NodeKind::kBuiltin && type == "Script") {
    for (const FieldDecl& d : n.decls) {
      if (d.name != field) continue;
      if (d.access != AccessType::kInputOnly && d.access != AccessType::kInputOutput) break;
      if (value.type != d.type) return;
      if (d.access == AccessType::kInputOutput) store(id, field, value);
      script_events_.push_back({id, field, value, now});
      return;
    }
  }
  if (n.kind == NodeKind::kBuiltin) {
    if (type == "BooleanFilter" && field == "set_boolean") {
      bool b = bool_in();
      send_out(b ? "inputTrue" : "inputFalse", make_bool(b));
      send_out("inputNegate", make_bool(!b));
      return;
    }
    if (type == "BooleanToggle" && field == "set_boolean") {
      if (!bool_in()) return;
      bool now_on = !field_value(id, "toggle").as<uint8_t>()[0];
      store(id, "toggle", make_bool(now_on));
      send_out("toggle", make_bool(now_on));
      return;
    }
    if (type == "BooleanTrigger" && field == "set_triggerTime") {
      send_out("triggerTrue", make_bool(true));
      return;
    }
    if (type == "IntegerTrigger" && field == "set_boolean") {
      if (bool_in()) send_out("triggerValue", field_value(id, "integerKey"));
      return;
    }
    if (type == "TimeTrigger" && field == "set_boolean") {
      send_out("triggerTime", make_double(FieldType::SFTime, now));
      return;
    }
    if (type == "IntegerSequencer" && field == "set_fraction") {
      if (value.as<float>().empty()) return;
      std::vector<float> key = field_value(id, "key").as<float>();
      std::vector<int32_t> kv = field_value(id, "keyValue").as<int32_t>();
      if (key.empty() || kv.size() != key.size()) return;
      // A sequencer steps: the value of the last key at or below the fraction.
      float f = value.as<float>()[0];
      size_t i =
          f < key[0] ? 0 : size_t(std::upper_bound(key.begin(), key.end(), f) - key.begin()) - 1;
      send_out("value_changed", make_int(kv[i]));
      return;
    }
  }
  // Any other field: an inputOutput or inputOnly field takes the value; an inputOutput one
  // sends it on as x_changed.
  const FieldSpec* spec = spec_field(n, field);
  if (spec &&
      (spec->access == AccessType::kInitializeOnly || spec->access == AccessType::kOutputOnly)) {
    messages_.push_back("an event to " + type + "." + field + ", which takes none, dropped");
    return;
  }
  FieldType want = spec ? spec->type : field_type(scene_, n, field);
  if (value.type != want && want != FieldType::kUnknown)
    return;  // a type the route check let through cannot reach here; an outside send can
  store(id, field, value);
  if (!spec || spec->access == AccessType::kInputOutput) out.push_back({id, field, value});
}

void EventGraph::timer(NodeId id, double now, std::vector<Output>& out) {
  auto num = [&](const char* f) {
    const Value& v = field_value(id, f);
    if (scalar_kind(v.type) == ScalarKind::kDouble && !v.as<double>().empty())
      return v.as<double>()[0];
    if (scalar_kind(v.type) == ScalarKind::kFloat && !v.as<float>().empty())
      return double(v.as<float>()[0]);
    return 0.0;
  };
  auto flag = [&](const char* f) {
    const Value& v = field_value(id, f);
    return !v.as<uint8_t>().empty() && v.as<uint8_t>()[0];
  };
  TimerState& st = timer_state_[id];
  double cycle = num("cycleInterval"), start = num("startTime"), stop = num("stopTime");
  bool loop = flag("loop"), enabled = flag("enabled");
  if (cycle <= 0) cycle = 1;
  // Outputs routed nowhere are not made: most of a TimeSensor's are not routed.
  auto emit = [&](const char* f, Value v) {
    if (routed(id, f)) out.push_back({id, f, std::move(v)});
  };
  // Active from startTime, until stopTime (when after startTime) or, without loop, the end
  // of the first cycle.
  bool window =
      enabled && now >= start && (stop <= start || now < stop) && (loop || now < start + cycle);
  if (!window) {
    if (st.active) {
      // The last fraction: 1 when a single cycle ran out, else where it was stopped.
      double f = loop ? std::fmod((now - start) / cycle, 1.0) : 1.0;
      emit("fraction_changed", make_float(float(f)));
      emit("isActive", make_bool(false));
      st.active = false;
    }
    return;
  }
  double cycles = std::floor((now - start) / cycle);
  double fraction = (now - start) / cycle - cycles;
  if (!st.active) {
    st.active = true;
    st.cycle_start = start + cycles * cycle;
    emit("isActive", make_bool(true));
    emit("cycleTime", make_double(FieldType::SFTime, now));
  } else if (start + cycles * cycle != st.cycle_start) {  // a new cycle (or the clock went back)
    st.cycle_start = start + cycles * cycle;
    emit("cycleTime", make_double(FieldType::SFTime, now));
  }
  emit("fraction_changed", make_float(float(fraction)));
  emit("time", make_double(FieldType::SFTime, now));
}

}  // namespace sx3d::x3d

namespace sx3d::x3d {

std::vector<NodeId> EventGraph::scripts() const {
  std::vector<NodeId> out;
  for (NodeId id : statement_nodes(scene_, scene_.root))
    if (scene_.node(id).kind == NodeKind::kBuiltin && scene_.node(id).type == "Script")
      out.push_back(id);
  for (NodeId id : instance_scripts_)
    if (std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
  return out;
}

std::optional<std::string> script_source(const Node& script) {
  if (const Field* f = script.find("sourceCode"))
    if (scalar_kind(f->value.type) == ScalarKind::kString && !f->value.as<std::string>().empty() &&
        !script_code_url(f->value.as<std::string>()[0]).empty())
      if (std::optional<std::string> code = script_source_url(f->value.as<std::string>()[0]))
        return code;
  if (const Field* f = script.find("url"))
    if (scalar_kind(f->value.type) == ScalarKind::kString)
      for (const std::string& u : f->value.as<std::string>())
        if (std::optional<std::string> code = script_source_url(u)) return code;
  return std::nullopt;
}

}  // namespace sx3d::x3d

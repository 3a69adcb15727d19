#include "x3d/events.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_set>

namespace sx3d::x3d {
namespace {

bool starts_with(std::string_view s, std::string_view p) {
  return s.substr(0, p.size()) == p;
}

bool is_input_output(const Node& n, std::string_view field) {
  const FieldSpec* f = spec_field(n, field);
  return f && f->access == AccessType::kInputOutput;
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

std::string event_field(const Node& node, std::string_view event) {
  if (spec_field(node, event)) return std::string(event);
  if (starts_with(event, "set_") && is_input_output(node, event.substr(4)))
    return std::string(event.substr(4));
  constexpr std::string_view kChanged = "_changed";
  if (event.size() > kChanged.size() && event.substr(event.size() - kChanged.size()) == kChanged &&
      is_input_output(node, event.substr(0, event.size() - kChanged.size())))
    return std::string(event.substr(0, event.size() - kChanged.size()));
  return std::string(event);
}

uint64_t EventGraph::key(NodeId node, const std::string& field) {
  uint64_t out;
  if (find_key(node, field, out)) return out;
  output_names_.push_back(field);
  return (uint64_t(uint32_t(node)) << 32) | (output_names_.size() - 1);
}

bool EventGraph::find_key(NodeId node, const std::string& field, uint64_t& out) const {
  for (size_t i = 0; i < output_names_.size(); ++i)
    if (output_names_[i] == field) {
      out = (uint64_t(uint32_t(node)) << 32) | i;
      return true;
    }
  return false;
}

EventGraph::EventGraph(Scene& scene) : scene_(scene), changed_(scene.nodes.size(), 0) {
  for (const Route& r : scene.routes) {
    NodeId from = scene.find_def(r.from_node), to = scene.find_def(r.to_node);
    std::string where =
        "ROUTE " + r.from_node + "." + r.from_field + " TO " + r.to_node + "." + r.to_field;
    if (from == kNoNode || to == kNoNode) {
      messages_.push_back(where + ": no node " + (from == kNoNode ? r.from_node : r.to_node));
      continue;
    }
    if (std::optional<std::string> problem =
            route_problem(scene, from, r.from_field, to, r.to_field)) {
      messages_.push_back(where + ": " + *problem + "; not made");
      continue;
    }
    std::string out = event_field(scene.node(from), r.from_field);
    routes_[key(from, out)].push_back({to, event_field(scene.node(to), r.to_field)});
    ++route_count_;
  }
  for (NodeId i = 0; i < NodeId(scene.nodes.size()); ++i)
    if (scene.node(i).kind == NodeKind::kBuiltin && scene.node(i).type == "TimeSensor")
      timers_.push_back(i);
}

Value EventGraph::field_value(NodeId node, std::string_view field) const {
  const Node& n = scene_.node(node);
  if (const Field* f = n.find(field)) return f->value;
  return default_value(scene_, n, field);
}

void EventGraph::store(NodeId node, const std::string& field, const Value& value) {
  scene_.set(node, field, value);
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
  receive(node, event_field(scene_.node(node), field), value, now, out);
  cascade(std::move(out), now);
}

void EventGraph::tick(double now) {
  std::vector<Output> out;
  for (NodeId t : timers_) timer(t, now, out);
  cascade(std::move(out), now);
}

void EventGraph::cascade(std::vector<Output> outputs, double now) {
  // Each output field sends once per cascade: a loop of routes ends where it began.
  std::unordered_set<uint64_t> sent;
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
  auto send_out = [&](const char* f, Value v) { out.push_back({id, f, std::move(v)}); };
  auto bool_in = [&]() { return !value.as<uint8_t>().empty() && value.as<uint8_t>()[0]; };
  if (n.kind == NodeKind::kBuiltin && is_interpolator(type) && field == "set_fraction") {
    if (value.as<float>().empty()) return;
    float fraction = value.as<float>()[0];
    std::vector<float> key = field_value(id, "key").as<float>();
    Value kv = field_value(id, "keyValue");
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
  if (value.type != field_type(scene_, n, field) &&
      field_type(scene_, n, field) != FieldType::kUnknown)
    return;  // a type the route check let through cannot reach here; an outside send can
  store(id, field, value);
  if (!spec || spec->access == AccessType::kInputOutput) out.push_back({id, field, value});
}

void EventGraph::timer(NodeId id, double now, std::vector<Output>& out) {
  auto num = [&](const char* f) {
    Value v = field_value(id, f);
    if (scalar_kind(v.type) == ScalarKind::kDouble && !v.as<double>().empty())
      return v.as<double>()[0];
    if (scalar_kind(v.type) == ScalarKind::kFloat && !v.as<float>().empty())
      return double(v.as<float>()[0]);
    return 0.0;
  };
  auto flag = [&](const char* f) {
    Value v = field_value(id, f);
    return !v.as<uint8_t>().empty() && v.as<uint8_t>()[0];
  };
  TimerState& st = timer_state_[id];
  double cycle = num("cycleInterval"), start = num("startTime"), stop = num("stopTime");
  bool loop = flag("loop"), enabled = flag("enabled");
  if (cycle <= 0) cycle = 1;
  auto emit = [&](const char* f, Value v) { out.push_back({id, f, std::move(v)}); };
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
  } else if (start + cycles * cycle > st.cycle_start) {
    st.cycle_start = start + cycles * cycle;
    emit("cycleTime", make_double(FieldType::SFTime, now));
  }
  emit("fraction_changed", make_float(float(fraction)));
  emit("time", make_double(FieldType::SFTime, now));
}

}  // namespace sx3d::x3d

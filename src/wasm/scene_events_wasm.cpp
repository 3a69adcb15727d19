// The page's clock and pointer into an X3D scene's events (render/scene_events.h): what
// web/viewer.js calls each frame while the scene runs, and on pointer events over it.
#include <emscripten/val.h>

#include <optional>

#include "render/scene_events.h"
#include "wasm/viewer.h"

namespace sx3d::wasm {

using emscripten::val;

namespace {

val answer(bool redraw, bool active, const render::SceneEvents* events) {
  val out = val::object();
  out.set("redraw", redraw);
  out.set("active", active);
  out.set("captured", events && events->captured());
  out.set("over", events && events->over_sensor());
  return out;
}

}  // namespace

val Viewer::tick(double seconds) {
  render::SceneEvents* events = kind_ == Kind::kScene ? scene_renderer_->events() : nullptr;
  if (!events) return answer(false, false, nullptr);
  make_current();
  bool redraw = false;
  if (events->has_proximity_sensors()) {
    // Proximity and VisibilitySensors against the camera as it is drawn now.
    glm::mat4 view_projection = camera_.projection() * camera_.view();
    render::SceneUpdate near =
        events->viewer(camera_.eye(), camera_.orientation, seconds, &view_projection);
    scene_renderer_->update(near);
    redraw = near.redraw;
  }
  render::SceneUpdate u = events->tick(seconds);
  scene_renderer_->update(u);
  return answer(u.redraw || redraw, events->wants_ticks(seconds), events);
}

val Viewer::pointer(std::string action, float x, float y, double seconds) {
  render::SceneEvents* events = kind_ == Kind::kScene ? scene_renderer_->events() : nullptr;
  if (!events || !events->has_sensors()) return answer(false, false, events);
  render::PointerAction a = action == "down"    ? render::PointerAction::kDown
                            : action == "up"    ? render::PointerAction::kUp
                            : action == "leave" ? render::PointerAction::kLeave
                                                : render::PointerAction::kMove;
  render::Ray ray = camera_.ray(x, y);
  make_current();
  render::SceneUpdate u = events->pointer(a, ray.origin, ray.direction, seconds);
  scene_renderer_->update(u);
  return answer(u.redraw, events->wants_ticks(seconds), events);
}

val Viewer::key(std::string action, std::string key, double seconds) {
  render::SceneEvents* events = kind_ == Kind::kScene ? scene_renderer_->events() : nullptr;
  if (!events || !events->has_key_sensors()) {
    val out = answer(false, events && events->wants_ticks(seconds), events);
    out.set("used", false);
    return out;
  }
  make_current();
  render::SceneUpdate u = events->key(action == "down", key, seconds);
  scene_renderer_->update(u);
  val out = answer(u.redraw, events->wants_ticks(seconds), events);
  out.set("used", true);
  return out;
}

}  // namespace sx3d::wasm

namespace sx3d::wasm {

namespace {

// A field value for a script: {type: "SFVec3f", components: 3, data: [x, y, z]} (numbers,
// booleans or strings, flat as the core keeps them).
val js_value(const x3d::Value& v) {
  val out = val::object();
  out.set("type", std::string(x3d::type_name(v.type)));
  out.set("components", x3d::components(v.type));  // per element of an MF value
  val data = val::array();
  size_t i = 0;
  switch (x3d::scalar_kind(v.type)) {
    case x3d::ScalarKind::kBool:
      for (uint8_t b : v.as<uint8_t>()) data.set(i++, b != 0);
      break;
    case x3d::ScalarKind::kInt32:
      for (int32_t n : v.as<int32_t>()) data.set(i++, n);
      break;
    case x3d::ScalarKind::kFloat:
      for (float f : v.as<float>()) data.set(i++, f);
      break;
    case x3d::ScalarKind::kDouble:
      for (double d : v.as<double>()) data.set(i++, d);
      break;
    case x3d::ScalarKind::kString:
      for (const std::string& s : v.as<std::string>()) data.set(i++, s);
      break;
    default:
      break;  // nodes are not given to scripts
  }
  out.set("data", data);
  return out;
}

// A script's output as a value of its declared type; nullopt for types scripts cannot set.
std::optional<x3d::Value> core_value(x3d::FieldType type, val data) {
  if (!data.isArray()) return std::nullopt;
  unsigned n = data["length"].as<unsigned>();
  x3d::Value v(type);
  switch (x3d::scalar_kind(type)) {
    case x3d::ScalarKind::kBool:
      v.as<uint8_t>().clear();
      for (unsigned i = 0; i < n; ++i) v.as<uint8_t>().push_back(data[i].as<bool>() ? 1 : 0);
      break;
    case x3d::ScalarKind::kInt32:
      v.as<int32_t>().clear();
      for (unsigned i = 0; i < n; ++i) v.as<int32_t>().push_back(data[i].as<int32_t>());
      break;
    case x3d::ScalarKind::kFloat:
      v.as<float>().clear();
      for (unsigned i = 0; i < n; ++i) v.as<float>().push_back(data[i].as<float>());
      break;
    case x3d::ScalarKind::kDouble:
      v.as<double>().clear();
      for (unsigned i = 0; i < n; ++i) v.as<double>().push_back(data[i].as<double>());
      break;
    case x3d::ScalarKind::kString:
      v.as<std::string>().clear();
      for (unsigned i = 0; i < n; ++i) v.as<std::string>().push_back(data[i].as<std::string>());
      break;
    default:
      return std::nullopt;
  }
  // A single-valued field takes exactly its components.
  if (!x3d::is_multi(type) && x3d::components(type) > 0 &&
      v.size() != size_t(x3d::components(type)))
    return std::nullopt;
  return v;
}

}  // namespace

val Viewer::scripts() {
  val out = val::array();
  render::SceneEvents* events = kind_ == Kind::kScene ? scene_renderer_->events() : nullptr;
  if (!events) return out;
  size_t k = 0;
  for (x3d::NodeId id : events->graph().scripts()) {
    const x3d::Node& n = scene_.node(id);
    val s = val::object();
    s.set("id", id);
    s.set("def", n.def);
    s.set("line", n.line);
    std::optional<std::string> code = x3d::script_source(n);
    s.set("source", code ? val(*code) : val::null());
    val fields = val::array();
    size_t f = 0;
    for (const x3d::FieldDecl& d : n.decls) {
      val field = val::object();
      field.set("name", d.name);
      field.set("access", std::string(x3d::access_name(d.access)));
      const x3d::Field* set = n.find(d.name);
      field.set("value", js_value(set ? set->value : d.has_value ? d.value : x3d::Value(d.type)));
      fields.set(f++, field);
    }
    s.set("fields", fields);
    out.set(k++, s);
  }
  return out;
}

val Viewer::takeScriptEvents() {
  val out = val::array();
  render::SceneEvents* events = kind_ == Kind::kScene ? scene_renderer_->events() : nullptr;
  if (!events) return out;
  size_t k = 0;
  for (const x3d::EventGraph::ScriptEvent& e : events->graph().take_script_events()) {
    val ev = val::object();
    ev.set("script", e.script);
    ev.set("field", e.field);
    ev.set("value", js_value(e.value));
    ev.set("time", e.time);
    out.set(k++, ev);
  }
  return out;
}

val Viewer::scriptOutput(int script, val outputs, double seconds) {
  render::SceneEvents* events = kind_ == Kind::kScene ? scene_renderer_->events() : nullptr;
  val errors = val::array();
  if (!events || script < 0 || size_t(script) >= scene_.nodes.size() ||
      scene_.node(script).type != "Script") {
    val out = answer(false, false, events);
    out.set("errors", errors);
    return out;
  }
  const x3d::Node& n = scene_.node(script);
  std::vector<std::pair<std::string, x3d::Value>> list;
  size_t e = 0;
  unsigned count = outputs.isArray() ? outputs["length"].as<unsigned>() : 0;
  for (unsigned i = 0; i < count; ++i) {
    std::string field = outputs[i][0].as<std::string>();
    const x3d::FieldDecl* decl = nullptr;
    for (const x3d::FieldDecl& d : n.decls)
      if (d.name == field) decl = &d;
    if (!decl || (decl->access != x3d::AccessType::kOutputOnly &&
                  decl->access != x3d::AccessType::kInputOutput)) {
      errors.set(e++, field + " is not an output of the Script");
      continue;
    }
    std::optional<x3d::Value> v = core_value(decl->type, outputs[i][1]);
    if (!v) {
      errors.set(e++, field + ": not a value of type " + std::string(x3d::type_name(decl->type)));
      continue;
    }
    list.push_back({field, std::move(*v)});
  }
  make_current();
  render::SceneUpdate u = events->emit(script, list, seconds);
  scene_renderer_->update(u);
  val out = answer(u.redraw, events->wants_ticks(seconds), events);
  out.set("errors", errors);
  return out;
}

}  // namespace sx3d::wasm

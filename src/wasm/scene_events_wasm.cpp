// The page's clock and pointer into an X3D scene's events (render/scene_events.h): what
// web/viewer.js calls each frame while the scene runs, and on pointer events over it.
#include <emscripten/val.h>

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
  render::SceneUpdate u = events->tick(seconds);
  scene_renderer_->update(u);
  return answer(u.redraw, events->wants_ticks(seconds), events);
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

}  // namespace sx3d::wasm

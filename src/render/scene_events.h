// The live scene: the event model (x3d/events.h) over a flattened scene, driven by the
// page's clock and pointer. Events change the scene's fields; the flat lists follow in place
// (a routed Transform's instance matrices, a Material, a shader's fields, a Switch's choice,
// a rebuilt mesh), never by flattening again. GL-free, so native tests drive it as the page
// does; the GL side uploads what a SceneUpdate names.
//
// Pointer sensors (ISO/IEC 19775-1, clause 20): the geometry under a grouping node serves
// the TouchSensor, PlaneSensor and SphereSensor among that node's children; the innermost
// group with an enabled sensor takes the pointer. A sensor that took the button holds the
// pointer until it is released (the view does not turn meanwhile). CylinderSensor turns
// about its local y: as a disk when the pointer's bearing is within diskAngle of that axis,
// else as the cylinder through the first hit.
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "render/scene_flatten.h"
#include "x3d/events.h"
#include "x3d/scene.h"

namespace sx3d::render {

// What changed in the flat scene since the last update, for the GL side.
struct SceneUpdate {
  std::vector<int32_t> batches;  // instance matrices changed
  std::vector<int32_t> meshes;   // rebuilt
  bool redraw = false;           // anything drawn changed (materials, fields, switches too)
};

// The nearest drawn surface a ray meets: triangles (both sides), Sphere nodes exactly; lines,
// points and Billboards are not hit. LOD levels are those seen from the ray's origin.
struct SceneHit {
  int32_t batch = -1, instance = -1;
  float distance = INFINITY;            // along the (unit) direction
  glm::vec3 point{0.0f}, normal{0.0f};  // world space
};
SceneHit ray_hit(const FlatScene& flat, glm::vec3 origin, glm::vec3 direction);

enum class PointerAction { kMove, kDown, kUp, kLeave };

class SceneEvents {
 public:
  // Resolves the scene's ROUTEs and those of every instance flattening expanded. The scene
  // and flat scene must outlive this.
  SceneEvents(x3d::Scene& scene, FlatScene& flat);

  // The clock at `now` (seconds; X3D's are since 1970): TimeSensors send, the flat scene
  // follows.
  SceneUpdate tick(double now);
  // The pointer's ray (world space, unit direction) at `now`.
  SceneUpdate pointer(PointerAction action, glm::vec3 origin, glm::vec3 direction, double now);

  // The viewer at `eye` with `orientation` (its eye frame, world space) at `now`: each
  // enabled ProximitySensor (X3D 4.0 22.4.1) whose box (center, size, in its own frame)
  // holds the eye sends isActive TRUE and enterTime on entering, position_changed and
  // orientation_changed (the viewer in the sensor's frame) when they change, and isActive
  // FALSE and exitTime on leaving. With the camera's projection * view, each enabled
  // VisibilitySensor (22.4.2) whose box meets the view frustum sends isActive TRUE and
  // enterTime when it comes into view, isActive FALSE and exitTime when it leaves it
  // (occlusion is not considered: the spec allows a browser to be conservative).
  SceneUpdate viewer(glm::vec3 eye, glm::quat orientation, double now,
                     const glm::mat4* view_projection = nullptr);
  bool has_proximity_sensors() const {
    return !flat_.proximity_sensors.empty() || !flat_.visibility_sensors.empty();
  }

  // A key from the page's keyboard (its KeyboardEvent.key, "a", "Shift", "ArrowUp", "F1"):
  // every enabled KeySensor (X3D 4.0 21.4.1) sends isActive TRUE on a press and FALSE on
  // the release, keyPress / keyRelease (SFString) for a character key, actionKeyPress /
  // actionKeyRelease (SFInt32: F1-F12 1-12, HOME 13, END 14, PGUP 15, PGDN 16, UP 17,
  // DOWN 18, LEFT 19, RIGHT 20) for an action key, shiftKey / controlKey / altKey for those.
  SceneUpdate key(bool down, const std::string& key, double now);
  bool has_key_sensors() const { return !flat_.key_sensors.empty(); }

  // Outputs of a node computed outside (a Script's, by the page's ECMAScript) at `now`.
  SceneUpdate emit(x3d::NodeId node, const std::vector<std::pair<std::string, x3d::Value>>& outputs,
                   double now);

  // A ProximitySensor follows the viewer, so a scene with one is ticked every frame.
  bool wants_ticks(double now) const { return graph_.wants_ticks(now) || has_proximity_sensors(); }
  bool has_sensors() const { return !flat_.sensor_groups.empty(); }
  // A sensor holds the pointer (between a press on its geometry and the release).
  bool captured() const { return active_ >= 0; }
  // The pointer is over geometry that a sensor serves.
  bool over_sensor() const { return over_ >= 0; }
  x3d::EventGraph& graph() { return graph_; }
  const std::vector<std::string>& messages() const { return graph_.messages(); }

 private:
  struct Use {
    enum Kind : uint8_t { kTransform, kSwitch, kAppearance, kShader, kMesh } kind;
    int32_t index;
  };
  // A drag sensor's state from its activation.
  struct Drag {
    x3d::NodeId sensor = x3d::kNoNode;
    glm::mat4 to_local{1.0f};  // world to the sensor's frame, as it was at activation
    glm::vec3 start{0.0f};     // the activating hit, sensor frame
    float radius = 0.0f;       // SphereSensor; CylinderSensor: from its axis
    bool disk = false;         // CylinderSensor turned as a disk
    std::vector<float> last;   // the last translation_changed / rotation_changed
  };

  SceneUpdate apply();
  int32_t group_under(const SceneHit& hit) const;
  glm::mat4 sensor_world(int32_t group) const;
  void set_over(int32_t group, double now);
  void activate(int32_t group, const SceneHit& hit, double now);
  void drag(glm::vec3 origin, glm::vec3 direction, double now);
  void release(bool over_same, double now);
  void touch_hit(int32_t group, const SceneHit& hit, double now);

  x3d::Scene& scene_;
  FlatScene& flat_;
  x3d::EventGraph graph_;
  std::unordered_map<x3d::NodeId, std::vector<Use>> uses_;
  std::vector<uint8_t> dirty_;       // per dynamic transform, during apply()
  int32_t over_ = -1, active_ = -1;  // sensor groups
  std::vector<Drag> drags_;
  glm::vec3 direction_{0.0f, 0.0f, -1.0f};  // the pointer's ray, for activate()
  struct Proximity {
    bool inside = false;
    std::vector<float> position, orientation;  // last sent
  };
  std::vector<Proximity> proximity_;  // per flat_.proximity_sensors
  std::vector<uint8_t> visible_;      // per flat_.visibility_sensors
};

}  // namespace sx3d::render

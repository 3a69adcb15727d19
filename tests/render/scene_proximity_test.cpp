// ProximitySensor (X3D 4.0 22.4.1) against the viewer's camera, in the event model: the box
// is the sensor's center and size in its own frame (here under a Transform moved 5 along x
// and scaled 2, so the box is x 0..10 in the world); outputs worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "render/scene_events.h"
#include "x3d/vrml.h"

namespace sx3d::render {
namespace {

const char* kScene = R"(#X3D V4.0 utf8
PROFILE Full
DEF T Transform { translation 5 0 0 scale 2 2 2 children [
  DEF P ProximitySensor { center 0 0 0 size 5 5 5 }
  Shape { geometry Box {} }
] }
DEF FOLLOW Transform { children Shape { geometry Box { size 0.1 0.1 0.1 } } }
DEF TURN Transform { }
DEF L DirectionalLight { on FALSE }
DEF CLOCK TimeSensor { }
ROUTE P.position_changed TO FOLLOW.set_translation
ROUTE P.orientation_changed TO TURN.set_rotation
ROUTE P.isActive TO L.set_on
ROUTE P.enterTime TO CLOCK.set_startTime
ROUTE P.exitTime TO CLOCK.set_stopTime
)";

x3d::NodeId named(const x3d::Scene& s, const std::string& def) {
  for (size_t i = 0; i < s.nodes.size(); ++i)
    if (s.nodes[i].def == def) return x3d::NodeId(i);
  return x3d::kNoNode;
}

std::vector<float> floats_of(const x3d::Scene& s, const std::string& def, const char* field) {
  const x3d::Field* f = s.node(named(s, def)).find(field);
  if (!f) return {};
  if (x3d::scalar_kind(f->value.type) == x3d::ScalarKind::kFloat) return f->value.as<float>();
  if (x3d::scalar_kind(f->value.type) == x3d::ScalarKind::kDouble) {
    std::vector<float> out;
    for (double d : f->value.as<double>()) out.push_back(float(d));
    return out;
  }
  if (x3d::scalar_kind(f->value.type) == x3d::ScalarKind::kBool) {
    std::vector<float> out;
    for (uint8_t b : f->value.as<uint8_t>()) out.push_back(b ? 1.0f : 0.0f);
    return out;
  }
  return {};
}

TEST(SceneProximity, EnterMoveTurnAndLeave) {
  x3d::Scene scene = x3d::read_vrml(kScene);
  FlatScene flat = flatten_scene(scene);
  ASSERT_EQ(flat.proximity_sensors.size(), 1u);
  SceneEvents events(scene, flat);
  EXPECT_TRUE(events.messages().empty()) << events.messages()[0];
  EXPECT_TRUE(events.wants_ticks(0.0));  // the sensor follows the viewer every frame
  glm::quat straight(1, 0, 0, 0);

  // Outside (world x = 20 is local 7.5, past 2.5): nothing.
  events.viewer(glm::vec3(20, 0, 0), straight, 10.0);
  EXPECT_EQ(floats_of(scene, "L", "on"), std::vector<float>{0.0f});

  // World (6, 2, -4) is local (0.5, 1, -2): inside. isActive TRUE, enterTime 11.
  SceneUpdate u = events.viewer(glm::vec3(6, 2, -4), straight, 11.0);
  EXPECT_TRUE(u.redraw);  // FOLLOW moved
  EXPECT_EQ(floats_of(scene, "L", "on"), std::vector<float>{1.0f});
  EXPECT_EQ(floats_of(scene, "CLOCK", "startTime"), std::vector<float>{11.0f});
  std::vector<float> p = floats_of(scene, "FOLLOW", "translation");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NEAR(p[0], 0.5f, 1e-5f);
  EXPECT_NEAR(p[1], 1.0f, 1e-5f);
  EXPECT_NEAR(p[2], -2.0f, 1e-5f);

  // Turned 90 degrees about y: orientation_changed is that turn (the frame has no rotation).
  events.viewer(glm::vec3(6, 2, -4), glm::angleAxis(1.5707963f, glm::vec3(0, 1, 0)), 12.0);
  std::vector<float> r = floats_of(scene, "TURN", "rotation");
  ASSERT_EQ(r.size(), 4u);
  EXPECT_NEAR(r[1], 1.0f, 1e-4f);
  EXPECT_NEAR(r[3], 1.5707963f, 1e-4f);

  // Still inside, not moved: no new events (the Transform's field stays as it was).
  u = events.viewer(glm::vec3(6, 2, -4), glm::angleAxis(1.5707963f, glm::vec3(0, 1, 0)), 13.0);
  EXPECT_FALSE(u.redraw);

  // Out again: isActive FALSE, exitTime 14.
  events.viewer(glm::vec3(-1, 0, 0), straight, 14.0);  // local x = -3
  EXPECT_EQ(floats_of(scene, "L", "on"), std::vector<float>{0.0f});
  EXPECT_EQ(floats_of(scene, "CLOCK", "stopTime"), std::vector<float>{14.0f});
}

TEST(SceneProximity, DisabledOrEmptySensorsNeverFire) {
  x3d::Scene scene = x3d::read_vrml(R"(#X3D V4.0 utf8
PROFILE Full
DEF A ProximitySensor { size 10 10 10 enabled FALSE }
DEF B ProximitySensor { }
DEF L DirectionalLight { on FALSE }
DEF M DirectionalLight { on FALSE }
ROUTE A.isActive TO L.set_on
ROUTE B.isActive TO M.set_on
)");
  FlatScene flat = flatten_scene(scene);
  SceneEvents events(scene, flat);
  events.viewer(glm::vec3(0), glm::quat(1, 0, 0, 0), 1.0);
  EXPECT_EQ(floats_of(scene, "L", "on"), std::vector<float>{0.0f});
  EXPECT_EQ(floats_of(scene, "M", "on"), std::vector<float>{0.0f});  // size 0 0 0: never
}

}  // namespace
}  // namespace sx3d::render

namespace sx3d::render {
namespace {

// VisibilitySensor (22.4.2): its box against the view frustum, here a 90 degree perspective
// from the origin looking down -z; the sensor's 2 m box sits at z = -10.
TEST(SceneVisibility, ComesIntoViewAndLeavesIt) {
  x3d::Scene scene = x3d::read_vrml(R"(#X3D V4.0 utf8
PROFILE Full
DEF T Transform { translation 0 0 -10 children DEF V VisibilitySensor { size 2 2 2 } }
DEF L DirectionalLight { on FALSE }
DEF CLOCK TimeSensor { }
ROUTE V.isActive TO L.set_on
ROUTE V.enterTime TO CLOCK.set_startTime
ROUTE V.exitTime TO CLOCK.set_stopTime
)");
  FlatScene flat = flatten_scene(scene);
  ASSERT_EQ(flat.visibility_sensors.size(), 1u);
  SceneEvents events(scene, flat);
  EXPECT_TRUE(events.has_proximity_sensors());
  glm::mat4 projection = glm::perspective(1.5707963f, 1.0f, 0.1f, 100.0f);
  glm::quat straight(1, 0, 0, 0);
  glm::mat4 ahead = projection * glm::lookAt(glm::vec3(0), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
  events.viewer(glm::vec3(0), straight, 1.0, &ahead);
  EXPECT_EQ(floats_of(scene, "L", "on"), std::vector<float>{1.0f});
  EXPECT_EQ(floats_of(scene, "CLOCK", "startTime"), std::vector<float>{1.0f});
  // Looking the other way (down +z): the box is behind the viewer.
  glm::mat4 behind = projection * glm::lookAt(glm::vec3(0), glm::vec3(0, 0, 1), glm::vec3(0, 1, 0));
  events.viewer(glm::vec3(0), straight, 2.0, &behind);
  EXPECT_EQ(floats_of(scene, "L", "on"), std::vector<float>{0.0f});
  EXPECT_EQ(floats_of(scene, "CLOCK", "stopTime"), std::vector<float>{2.0f});
  // Looking along -x: 45 degrees each side, the box at bearing 90 degrees is out of view;
  // turned to 40 degrees off -z (box at 40 degrees from the axis, half-width 45) it is in.
  glm::mat4 side = projection * glm::lookAt(glm::vec3(0), glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0));
  events.viewer(glm::vec3(0), straight, 3.0, &side);
  EXPECT_EQ(floats_of(scene, "L", "on"), std::vector<float>{0.0f});
  float a = 0.6981317f;  // 40 degrees
  glm::mat4 slant = projection * glm::lookAt(glm::vec3(0), glm::vec3(-std::sin(a), 0, -std::cos(a)),
                                             glm::vec3(0, 1, 0));
  events.viewer(glm::vec3(0), straight, 4.0, &slant);
  EXPECT_EQ(floats_of(scene, "L", "on"), std::vector<float>{1.0f});
}

}  // namespace
}  // namespace sx3d::render

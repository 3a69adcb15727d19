// KeySensor (X3D 4.0 21.4.1) in the event model: the page's KeyboardEvent.key names in,
// the sensor's outputs routed to fields whose values are read back.
#include <gtest/gtest.h>

#include <string>

#include "render/scene_events.h"
#include "x3d/vrml.h"

namespace sx3d::render {
namespace {

x3d::NodeId named(const x3d::Scene& s, const std::string& def) {
  for (size_t i = 0; i < s.nodes.size(); ++i)
    if (s.nodes[i].def == def) return x3d::NodeId(i);
  return x3d::kNoNode;
}

const x3d::Value* value(const x3d::Scene& s, const std::string& def, const char* field) {
  const x3d::Field* f = s.node(named(s, def)).find(field);
  return f ? &f->value : nullptr;
}

bool on(const x3d::Scene& s, const std::string& def) {
  const x3d::Value* v = value(s, def, "on");
  return v && !v->as<uint8_t>().empty() && v->as<uint8_t>()[0];
}

TEST(SceneKeys, KeySensorSendsCharactersActionKeysAndModifiers) {
  x3d::Scene scene = x3d::read_vrml(R"(#X3D V4.0 utf8
PROFILE Full
DEF K KeySensor { }
DEF A Anchor { description "" }
DEF R Anchor { description "" }
DEF S Switch { whichChoice -1 }
DEF SR Switch { whichChoice -1 }
DEF ACTIVE DirectionalLight { on FALSE }
DEF SHIFT DirectionalLight { on FALSE }
ROUTE K.keyPress TO A.set_description
ROUTE K.keyRelease TO R.set_description
ROUTE K.actionKeyPress TO S.set_whichChoice
ROUTE K.actionKeyRelease TO SR.set_whichChoice
ROUTE K.isActive TO ACTIVE.set_on
ROUTE K.shiftKey TO SHIFT.set_on
)");
  FlatScene flat = flatten_scene(scene);
  ASSERT_EQ(flat.key_sensors.size(), 1u);
  SceneEvents events(scene, flat);
  EXPECT_TRUE(events.messages().empty()) << events.messages()[0];
  EXPECT_TRUE(events.has_key_sensors());

  events.key(true, "Shift", 1.0);
  EXPECT_TRUE(on(scene, "SHIFT"));
  EXPECT_TRUE(on(scene, "ACTIVE"));
  events.key(true, "Q", 1.1);
  ASSERT_NE(value(scene, "A", "description"), nullptr);
  EXPECT_EQ(value(scene, "A", "description")->as<std::string>()[0], "Q");
  events.key(false, "Q", 1.2);
  EXPECT_EQ(value(scene, "R", "description")->as<std::string>()[0], "Q");
  EXPECT_FALSE(on(scene, "ACTIVE"));
  events.key(false, "Shift", 1.3);
  EXPECT_FALSE(on(scene, "SHIFT"));

  events.key(true, "ArrowLeft", 2.0);  // LEFT is 19
  EXPECT_EQ(value(scene, "S", "whichChoice")->as<int32_t>()[0], 19);
  events.key(false, "F5", 2.1);
  EXPECT_EQ(value(scene, "SR", "whichChoice")->as<int32_t>()[0], 5);
  events.key(true, "PageDown", 2.2);
  EXPECT_EQ(value(scene, "S", "whichChoice")->as<int32_t>()[0], 16);
  // UTF-8 characters are one key; keys X3D has no output for send nothing.
  events.key(true, "\xC3\xA9", 3.0);
  EXPECT_EQ(value(scene, "A", "description")->as<std::string>()[0], "\xC3\xA9");
  SceneUpdate u = events.key(true, "CapsLock", 3.1);
  EXPECT_FALSE(u.redraw);
  EXPECT_EQ(value(scene, "A", "description")->as<std::string>()[0], "\xC3\xA9");
}

TEST(SceneKeys, DisabledKeySensorIsSilent) {
  x3d::Scene scene = x3d::read_vrml(R"(#X3D V4.0 utf8
PROFILE Full
DEF K KeySensor { enabled FALSE }
DEF ACTIVE DirectionalLight { on FALSE }
ROUTE K.isActive TO ACTIVE.set_on
)");
  FlatScene flat = flatten_scene(scene);
  SceneEvents events(scene, flat);
  events.key(true, "a", 1.0);
  EXPECT_FALSE(on(scene, "ACTIVE"));
}

}  // namespace
}  // namespace sx3d::render

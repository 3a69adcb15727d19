// The live scene (render/scene_events.h): events change the flattened draw data in place.
// The real event files of tests/data turn, fade and follow the pointer; every expected
// matrix, colour and sensor output is worked out by hand from the X3D specification.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "base/io.h"
#include "render/scene_events.h"
#include "x3d/vrml.h"
#include "x3d/x3d_xml.h"

namespace sx3d::render {
namespace {

std::string data_file(const std::string& rel) {
  return read_input(std::string(SHADERX3D_DATA_DIR) + "/" + rel);
}

x3d::Scene classic(const std::string& body) {
  return x3d::read_vrml("#X3D V4.0 utf8\nPROFILE Full\n" + body);
}

void expect_matrix(const glm::mat4& got, const glm::mat4& want, float tol = 2e-3f) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(got[c][r], want[c][r], tol) << "column " << c << " row " << r;
}

// A turn of `angle` about +y, written out: x goes to (cos, 0, -sin), z to (sin, 0, cos).
glm::mat4 about_y(float angle) {
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(std::cos(angle), 0, -std::sin(angle), 0);
  m[2] = glm::vec4(std::sin(angle), 0, std::cos(angle), 0);
  return m;
}

glm::mat4 moved(glm::vec3 t) {
  glm::mat4 m(1.0f);
  m[3] = glm::vec4(t, 1.0f);
  return m;
}

const glm::vec3 kForward(0, 0, -1);

TEST(SceneEvents, TheSpinningBoxTurnsInTheFlattenedDrawData) {
  // xj3d_events_spinning_box.wrl: a 10 s looping TimeSensor, keys 0 .25 .5 .75 1 at 0,
  // 1.571, 3.142, 4.712, 6.2831 rad about y, into the box's Transform.
  x3d::Scene scene = x3d::read_vrml(data_file("vrml/xj3d_events_spinning_box.wrl"));
  FlatScene flat = flatten_scene(scene);
  ASSERT_EQ(flat.batches.size(), 1u);
  ASSERT_EQ(flat.transforms.size(), 1u);
  EXPECT_TRUE(flat.batches[0].dynamic);
  SceneEvents events(scene, flat);
  EXPECT_TRUE(events.messages().empty());
  EXPECT_TRUE(events.wants_ticks(0.0));  // a looping sensor from time 0 runs for ever
  SceneUpdate u = events.tick(2.5);      // fraction 0.25: exactly key 1, 1.571 rad
  EXPECT_EQ(u.batches, std::vector<int32_t>{0});
  expect_matrix(flat.batches[0].matrices[0], about_y(1.571f));
  events.tick(13.75);  // 1.375 cycles: fraction 0.375, halfway from 1.571 to 3.142
  expect_matrix(flat.batches[0].matrices[0], about_y(2.3565f));
}

TEST(SceneEvents, AStillSceneHasNoRecordsAndWantsNoClock) {
  x3d::Scene scene = classic(
      "DEF T Transform { children Shape { geometry Box { } } }\n"
      "DEF S TimeSensor { cycleInterval 2 }\n");  // a single cycle from 0, over at 2
  FlatScene flat = flatten_scene(scene);
  EXPECT_TRUE(flat.transforms.empty());
  EXPECT_TRUE(flat.dynamic_instances.empty());
  EXPECT_FALSE(flat.batches[0].dynamic);
  SceneEvents events(scene, flat);
  EXPECT_FALSE(events.wants_ticks(1e9));
  EXPECT_FALSE(events.tick(1e9).redraw);
}

TEST(SceneEvents, RoutesInsideAPrototypeBodyRunInEachInstance) {
  // xj3d_Rotor.x3d: the body routes its TimeSensor (cycleInterval IS rate, 1 s) through an
  // OrientationInterpolator (0 1.57 3.14 4.71 0 about y) to the body's Transform.
  x3d::ReadOptions o;
  o.name = "xj3d_Rotor.x3d";
  x3d::Scene scene = x3d::read_x3d_xml(data_file("x3d/general/xj3d_Rotor.x3d"), o);
  FlatScene flat = flatten_scene(scene);
  ASSERT_EQ(flat.expanded.size(), 1u);
  ASSERT_EQ(flat.transforms.size(), 1u);
  SceneEvents events(scene, flat);
  EXPECT_TRUE(events.messages().empty()) << events.messages()[0];
  // The body's two ROUTEs, and both ways for startTime and stopTime (inputOutput, IS).
  EXPECT_EQ(events.graph().route_count(), 6u);
  events.tick(100.25);  // fraction 0.25: 1.57 rad
  expect_matrix(flat.batches[0].matrices[0], about_y(1.57f));
  events.tick(100.875);  // 0.875: halfway from 4.71 to 0, the short way: 5.495 = -0.788
  expect_matrix(flat.batches[0].matrices[0], about_y(5.495f));
}

TEST(SceneEvents, TouchingTheBoxStartsItsFade) {
  // xj3d_events_touchable.wrl: the TouchSensor's touchTime starts a 3 s TimeSensor whose
  // fraction goes, through a ScalarInterpolator 0 -> 1, to the box Material's transparency.
  x3d::Scene scene = x3d::read_vrml(data_file("vrml/xj3d_events_touchable.wrl"));
  FlatScene flat = flatten_scene(scene);
  ASSERT_EQ(flat.sensor_groups.size(), 1u);
  ASSERT_EQ(flat.dynamic_appearances.size(), 1u);
  SceneEvents events(scene, flat);
  EXPECT_FALSE(events.wants_ticks(100.0));  // nothing runs before the touch
  const MaterialDesc& m = flat.appearances[size_t(flat.batches[0].appearance)].material;
  glm::vec3 eye(0, 0, 10);
  events.pointer(PointerAction::kMove, eye, kForward, 100.0);
  EXPECT_TRUE(events.over_sensor());
  events.pointer(PointerAction::kDown, eye, kForward, 100.0);
  EXPECT_TRUE(events.captured());
  events.pointer(PointerAction::kUp, eye, kForward, 100.5);  // touchTime 100.5
  EXPECT_FALSE(events.captured());
  EXPECT_TRUE(events.wants_ticks(100.6));
  EXPECT_TRUE(events.tick(102.0).redraw);  // (102 - 100.5) / 3: fraction 0.5
  EXPECT_NEAR(m.transparency, 0.5f, 1e-5f);
  events.tick(104.0);  // past the cycle: the last event is fraction 1
  EXPECT_NEAR(m.transparency, 1.0f, 1e-5f);
  EXPECT_FALSE(events.wants_ticks(104.1));
  // A press beside the box touches nothing.
  glm::vec3 beside(5, 0, 10);
  events.pointer(PointerAction::kDown, beside, kForward, 110.0);
  EXPECT_FALSE(events.captured());
  EXPECT_FALSE(events.over_sensor());
}

TEST(SceneEvents, TouchSensorSendsIsOverAndHitPointInItsFrame) {
  x3d::Scene scene = classic(
      "Transform { translation 3 0 0 children [ DEF TS TouchSensor { }\n"
      "  Shape { geometry Box { } } ] }\n"
      "DEF P Transform { }\nDEF F BooleanFilter { }\nDEF Q Transform { }\n"
      "ROUTE TS.hitPoint_changed TO P.set_translation\n"
      "ROUTE TS.isOver TO F.set_boolean\n"
      "DEF SW Switch { whichChoice 0 }\n"
      "DEF I IntegerTrigger { integerKey 5 }\n"
      "ROUTE F.inputTrue TO I.set_boolean\nROUTE I.triggerValue TO SW.set_whichChoice\n");
  FlatScene flat = flatten_scene(scene);
  SceneEvents events(scene, flat);
  // The box spans x 2..4 in the world; a ray at x 3.5, y 0.25 meets its front face z = 1,
  // which is (0.5, 0.25, 1) in the sensor's frame (the Transform's).
  events.pointer(PointerAction::kMove, {3.5f, 0.25f, 10}, kForward, 1.0);
  const x3d::Field* hit = scene.node(scene.find_def("P")).find("translation");
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->value.as<float>()[0], 0.5f, 1e-4f);
  EXPECT_NEAR(hit->value.as<float>()[1], 0.25f, 1e-4f);
  EXPECT_NEAR(hit->value.as<float>()[2], 1.0f, 1e-4f);
  // isOver TRUE went through the filter and trigger to the Switch.
  EXPECT_EQ(scene.node(scene.find_def("SW")).find("whichChoice")->value.as<int32_t>()[0], 5);
}

TEST(SceneEvents, TheInnermostEnabledSensorsTakeThePointer) {
  // The inner group's sensor is disabled, so the outer one's takes the press; once it is
  // enabled it hides the outer one.
  x3d::Scene scene = classic(
      "Group { children [ DEF OUTER TouchSensor { }\n"
      "  Transform { children [ DEF INNER TouchSensor { enabled FALSE }\n"
      "    Shape { geometry Box { } } ] } ] }\n"
      "DEF A Transform { }\nDEF B Transform { }\n"
      "ROUTE OUTER.hitPoint_changed TO A.set_translation\n"
      "ROUTE INNER.hitPoint_changed TO B.set_translation\n");
  FlatScene flat = flatten_scene(scene);
  ASSERT_EQ(flat.sensor_groups.size(), 2u);
  SceneEvents events(scene, flat);
  events.pointer(PointerAction::kDown, {0.5f, 0, 10}, kForward, 1.0);
  events.pointer(PointerAction::kUp, {0.5f, 0, 10}, kForward, 1.1);
  EXPECT_TRUE(scene.node(scene.find_def("A")).find("translation"));
  EXPECT_FALSE(scene.node(scene.find_def("B")).find("translation"));
  scene.set(scene.find_def("INNER"), "enabled", x3d::make_bool(true));
  scene.set(scene.find_def("A"), "translation",
            x3d::make_floats(x3d::FieldType::SFVec3f, {9, 9, 9}));
  events.pointer(PointerAction::kDown, {0.25f, 0, 10}, kForward, 2.0);
  EXPECT_NEAR(scene.node(scene.find_def("B")).find("translation")->value.as<float>()[0], 0.25f,
              1e-5f);
  EXPECT_EQ(scene.node(scene.find_def("A")).find("translation")->value.as<float>()[0], 9.0f);
}

TEST(SceneEvents, PlaneSensorDragsItsSiblingWithOffsetAndClamp) {
  x3d::Scene scene = classic(
      "Group { children [\n"
      "  DEF PS PlaneSensor { minPosition -1 0 maxPosition 1 0 }\n"
      "  DEF T Transform { children Shape { geometry Box { } } } ] }\n"
      "ROUTE PS.translation_changed TO T.set_translation\n");
  FlatScene flat = flatten_scene(scene);
  SceneEvents events(scene, flat);
  // The press hits the box's front face at (0.5, 0.5, 1): the tracking plane is z = 1.
  events.pointer(PointerAction::kDown, {0.5f, 0.5f, 10}, kForward, 1.0);
  ASSERT_TRUE(events.captured());
  // To (1.25, 2): relative (0.75, 1.5), y held at 0 (min = max), x within [-1, 1].
  events.pointer(PointerAction::kMove, {1.25f, 2.0f, 10}, kForward, 1.1);
  expect_matrix(flat.batches[0].matrices[0], moved({0.75f, 0, 0}));
  events.pointer(PointerAction::kMove, {4.0f, 0.5f, 10}, kForward, 1.2);  // 3.5: clamped to 1
  expect_matrix(flat.batches[0].matrices[0], moved({1, 0, 0}));
  events.pointer(PointerAction::kUp, {4.0f, 0.5f, 10}, kForward, 1.3);
  // autoOffset (TRUE by default): offset is the last translation, so the next drag adds to it.
  const x3d::Field* offset = scene.node(scene.find_def("PS")).find("offset");
  ASSERT_TRUE(offset);
  EXPECT_NEAR(offset->value.as<float>()[0], 1.0f, 1e-5f);
  // The box now spans x 0..2; press at x 1.5, drag 0.75 left: 1 - 0.75.
  events.pointer(PointerAction::kDown, {1.5f, 0.5f, 10}, kForward, 2.0);
  ASSERT_TRUE(events.captured());
  events.pointer(PointerAction::kMove, {0.75f, 0.5f, 10}, kForward, 2.1);
  expect_matrix(flat.batches[0].matrices[0], moved({0.25f, 0, 0}));
}

TEST(SceneEvents, ThePlaneSensorFileMovesItsBox) {
  // xj3d_sensors_planesensor.wrl: the sensor's frame is turned 1.57 rad about x and halved,
  // so its z = 0 plane is (nearly) the world's y = const plane; a drag along world x moves
  // the box along world x by the same amount (local x is world x, scaled by 0.5 both ways).
  x3d::Scene scene = x3d::read_vrml(data_file("vrml/xj3d_sensors_planesensor.wrl"));
  FlatScene flat = flatten_scene(scene);
  ASSERT_EQ(flat.sensor_groups.size(), 1u);
  SceneEvents events(scene, flat);
  ASSERT_EQ(flat.batches.size(), 1u);
  glm::vec3 before = glm::vec3(flat.batches[0].matrices[0][3]);
  // A ray down onto the box from above: the plane it is tracked in is horizontal.
  glm::vec3 top = before + glm::vec3(0, 10, 0);
  glm::vec3 down(0, -1, 0);
  events.pointer(PointerAction::kDown, top, down, 1.0);
  ASSERT_TRUE(events.captured());
  events.pointer(PointerAction::kMove, top + glm::vec3(0.3f, 0, 0), down, 1.1);
  glm::vec3 after = glm::vec3(flat.batches[0].matrices[0][3]);
  EXPECT_NEAR(after.x - before.x, 0.3f, 2e-3f);
  EXPECT_NEAR(after.y - before.y, 0.0f, 2e-3f);
  EXPECT_NEAR(after.z - before.z, 0.0f, 2e-3f);
}

TEST(SceneEvents, ARoutedSwitchDrawsAndPicksOnlyItsChoice) {
  x3d::Scene scene = classic(
      "DEF SW Switch { whichChoice 0 children [\n"
      "  Shape { geometry Box { } }\n"
      "  Transform { translation 5 0 0 children Shape { geometry Sphere { } } } ] }\n"
      "DEF SEQ IntegerSequencer { key [0 1] keyValue [0 1] }\n"
      "ROUTE SEQ.value_changed TO SW.set_whichChoice\n");
  FlatScene flat = flatten_scene(scene);
  ASSERT_EQ(flat.switches.size(), 1u);
  ASSERT_EQ(flat.batches.size(), 2u);  // both children are flattened
  EXPECT_TRUE(switch_visible(flat, flat.batches[0]));
  EXPECT_FALSE(switch_visible(flat, flat.batches[1]));
  EXPECT_EQ(ray_hit(flat, {5, 0, 10}, kForward).batch, -1);
  SceneEvents events(scene, flat);
  events.graph().send(scene.find_def("SEQ"), "set_fraction", x3d::make_float(1.0f), 0.0);
  EXPECT_TRUE(events.tick(0.0).redraw);
  EXPECT_FALSE(switch_visible(flat, flat.batches[0]));
  EXPECT_TRUE(switch_visible(flat, flat.batches[1]));
  SceneHit hit = ray_hit(flat, {5, 0, 10}, kForward);
  EXPECT_EQ(hit.batch, 1);
  EXPECT_NEAR(hit.distance, 9.0f, 1e-4f);  // the unit sphere's front at z = 1
}

TEST(SceneEvents, ARoutedMaterialAndShaderFieldChangeOnlyTheirOwnShapes) {
  x3d::Scene scene = classic(
      "Shape { appearance Appearance { material DEF M Material { diffuseColor 1 0 0 } }\n"
      "  geometry Box { } }\n"
      "Transform { translation 3 0 0 children Shape { appearance Appearance {\n"
      "  material Material { diffuseColor 1 0 0 } } geometry Box { } } }\n"
      "Transform { translation 6 0 0 children Shape { appearance Appearance {\n"
      "  shaders DEF CS ComposedShader { language \"GLSL\" inputOutput SFFloat phongN 10\n"
      "    parts [ ShaderPart { type \"VERTEX\" url \"data:text/plain,void main(){}\" }\n"
      "            ShaderPart { type \"FRAGMENT\" url \"data:text/plain,void main(){}\" } ] }\n"
      "  } geometry Box { } } }\n"
      "DEF C ColorInterpolator { key [0 1] keyValue [1 0 0, 0 0 1] }\n"
      "DEF S ScalarInterpolator { key [0 1] keyValue [10 90] }\n"
      "ROUTE C.value_changed TO M.set_diffuseColor\nROUTE S.value_changed TO CS.phongN\n");
  FlatScene flat = flatten_scene(scene);
  ASSERT_EQ(flat.batches.size(), 3u);
  // The routed Material has an appearance of its own, not shared with the equal one.
  EXPECT_NE(flat.batches[0].appearance, flat.batches[1].appearance);
  SceneEvents events(scene, flat);
  events.graph().send(scene.find_def("C"), "set_fraction", x3d::make_float(1.0f), 0.0);
  events.graph().send(scene.find_def("S"), "set_fraction", x3d::make_float(0.25f), 0.0);
  EXPECT_TRUE(events.tick(0.0).redraw);
  glm::vec3 routed = flat.appearances[size_t(flat.batches[0].appearance)].material.diffuse;
  glm::vec3 other = flat.appearances[size_t(flat.batches[1].appearance)].material.diffuse;
  EXPECT_NEAR(routed.b, 1.0f, 1e-5f);
  EXPECT_NEAR(routed.r, 0.0f, 1e-5f);
  EXPECT_NEAR(other.r, 1.0f, 1e-5f);
  ASSERT_EQ(flat.shaders.size(), 1u);
  ASSERT_EQ(flat.shaders[0].uniforms.size(), 1u);
  EXPECT_NEAR(flat.shaders[0].uniforms[0].floats[0], 30.0f, 1e-4f);  // 10 + 0.25 * 80
}

TEST(SceneEvents, ARoutedCoordinateRebuildsItsMesh) {
  x3d::Scene scene = classic(
      "Shape { geometry IndexedFaceSet { coordIndex [0 1 2 -1]\n"
      "  coord DEF K Coordinate { point [0 0 0, 1 0 0, 0 1 0] } } }\n"
      "Shape { geometry IndexedFaceSet { coordIndex [0 1 2 -1]\n"
      "  coord Coordinate { point [0 0 0, 1 0 0, 0 1 0] } } }\n"
      "DEF CI CoordinateInterpolator { key [0 1] keyValue [0 0 0, 1 0 0, 0 1 0,"
      " 0 0 0, 2 0 0, 0 2 0] }\n"
      "ROUTE CI.value_changed TO K.point\n");
  FlatScene flat = flatten_scene(scene);
  ASSERT_EQ(flat.meshes.size(), 2u);  // equal meshes, but one is routed
  SceneEvents events(scene, flat);
  events.graph().send(scene.find_def("CI"), "set_fraction", x3d::make_float(0.5f), 0.0);
  SceneUpdate u = events.tick(0.0);
  ASSERT_EQ(u.meshes.size(), 1u);
  const Mesh& m = flat.meshes[size_t(u.meshes[0])];
  EXPECT_NEAR(m.hi.x, 1.5f, 1e-5f);
  EXPECT_NEAR(m.hi.y, 1.5f, 1e-5f);
  EXPECT_NEAR(flat.meshes[size_t(1 - u.meshes[0])].hi.x, 1.0f, 1e-5f);
}

TEST(SceneEvents, AnEventIntoAnInstanceReachesItsBodyThroughIs) {
  x3d::Scene scene = classic(
      "PROTO Ball [ inputOutput SFColor color 1 1 1 inputOnly SFFloat fade ] {\n"
      "  Shape { appearance Appearance { material Material { diffuseColor IS color\n"
      "    transparency IS fade } } geometry Sphere { } } }\n"
      "DEF B Ball { }\nBall { }\n"
      "DEF C ColorInterpolator { key [0 1] keyValue [0 1 0, 0 1 0] }\n"
      "DEF S ScalarInterpolator { key [0 1] keyValue [0.25 0.25] }\n"
      "ROUTE C.value_changed TO B.set_color\nROUTE S.value_changed TO B.fade\n");
  FlatScene flat = flatten_scene(scene);
  ASSERT_EQ(flat.expanded.size(), 2u);
  SceneEvents events(scene, flat);
  EXPECT_TRUE(events.messages().empty()) << events.messages()[0];
  events.graph().send(scene.find_def("C"), "set_fraction", x3d::make_float(0.0f), 0.0);
  // An inputOnly interface field relays into the body too.
  events.graph().send(scene.find_def("S"), "set_fraction", x3d::make_float(0.0f), 0.0);
  events.tick(0.0);
  ASSERT_EQ(flat.batches.size(), 2u);
  EXPECT_NEAR(flat.appearances[size_t(flat.batches[0].appearance)].material.transparency, 0.25f,
              1e-6f);
  glm::vec3 routed = flat.appearances[size_t(flat.batches[0].appearance)].material.diffuse;
  glm::vec3 other = flat.appearances[size_t(flat.batches[1].appearance)].material.diffuse;
  EXPECT_NEAR(routed.r, 0.0f, 1e-5f);
  EXPECT_NEAR(routed.g, 1.0f, 1e-5f);
  EXPECT_NEAR(other.r, 1.0f, 1e-5f);
}

TEST(SceneEvents, AnEventReachesANestedInstanceThroughTwoIsConnections) {
  x3d::Scene scene = classic(
      "PROTO Inner [ inputOutput SFColor c 1 1 1 ] {\n"
      "  Shape { appearance Appearance { material Material { diffuseColor IS c } }\n"
      "    geometry Box { } } }\n"
      "PROTO Outer [ inputOutput SFColor c 1 1 1 ] { Inner { c IS c } }\n"
      "DEF O Outer { }\n"
      "DEF C ColorInterpolator { key [0 1] keyValue [0 0 1, 0 0 1] }\n"
      "ROUTE C.value_changed TO O.set_c\n");
  FlatScene flat = flatten_scene(scene);
  ASSERT_EQ(flat.expanded.size(), 2u);
  SceneEvents events(scene, flat);
  EXPECT_TRUE(events.messages().empty()) << events.messages()[0];
  events.graph().send(scene.find_def("C"), "set_fraction", x3d::make_float(0.0f), 0.0);
  EXPECT_TRUE(events.tick(0.0).redraw);
  glm::vec3 d = flat.appearances[size_t(flat.batches[0].appearance)].material.diffuse;
  EXPECT_NEAR(d.r, 0.0f, 1e-6f);
  EXPECT_NEAR(d.b, 1.0f, 1e-6f);
}

TEST(SceneEvents, SphereSensorTurnsByTheDragOnItsSphere) {
  x3d::Scene scene = classic(
      "Group { children [ DEF SS SphereSensor { }\n"
      "  DEF T Transform { children Shape { geometry Sphere { radius 2 } } } ] }\n"
      "ROUTE SS.rotation_changed TO T.set_rotation\n");
  FlatScene flat = flatten_scene(scene);
  SceneEvents events(scene, flat);
  // Press at the sphere's front (0, 0, 2), then a ray that meets it at (2 sin a, 0, 2 cos a):
  // a turn of a about +y.
  events.pointer(PointerAction::kDown, {0, 0, 10}, kForward, 1.0);
  ASSERT_TRUE(events.captured());
  float a = 0.5f;
  events.pointer(PointerAction::kMove, {2 * std::sin(a), 0, 10}, kForward, 1.1);
  // The ray x = 2 sin a meets the sphere at z = 2 cos a.
  expect_matrix(flat.batches[0].matrices[0], about_y(a));
}

TEST(SceneEvents, CylinderSensorTurnsAboutItsAxisAsACylinderOrADisk) {
  x3d::Scene scene = classic(
      "Group { children [ DEF CS CylinderSensor { }\n"
      "  DEF T Transform { children Shape { geometry Cylinder { radius 2 } } } ] }\n"
      "ROUTE CS.rotation_changed TO T.set_rotation\n");
  FlatScene flat = flatten_scene(scene);
  SceneEvents events(scene, flat);
  // From the side (the bearing is 90 degrees off the axis): the side at (0, 0, 2), then a
  // ray meeting the cylinder at (2 sin a, 0, 2 cos a): a turn of a about y.
  float a = 0.4f;
  events.pointer(PointerAction::kDown, {0, 0, 10}, kForward, 1.0);
  ASSERT_TRUE(events.captured());
  events.pointer(PointerAction::kMove, {2 * std::sin(a), 0, 10}, kForward, 1.1);
  expect_matrix(flat.batches[0].matrices[0], about_y(a));
  events.pointer(PointerAction::kUp, {2 * std::sin(a), 0, 10}, kForward, 1.2);
  // From above (along the axis): the top cap y = 1 is a disk; from (0, 1, 1) to
  // (sin b, 1, cos b) turns b more, after the offset a that autoOffset kept.
  float b = -0.3f;
  glm::vec3 down(0, -1, 0);
  events.pointer(PointerAction::kDown, {0, 10, 1}, down, 2.0);
  ASSERT_TRUE(events.captured());
  events.pointer(PointerAction::kMove, {std::sin(b), 10, std::cos(b)}, down, 2.1);
  expect_matrix(flat.batches[0].matrices[0], about_y(a + b));
}

}  // namespace
}  // namespace sx3d::render

// The event model (x3d/events.h): routes, cascades, loops, fan-out, TimeSensor and the
// interpolators and event utilities, each output against a value worked out by hand from
// the specification; and the real file xj3d_events_spinning_box.wrl turning.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "base/io.h"
#include "x3d/events.h"
#include "x3d/vrml.h"
#include "x3d/x3d_test_util.h"

namespace sx3d::x3d {
namespace {

Scene classic(const std::string& body) {
  return read_vrml("#X3D V4.0 utf8\nPROFILE Full\n" + body);
}

std::vector<float> floats(const Scene& s, const char* def, const char* field) {
  NodeId id = s.find_def(def);
  const Field* f = s.node(id).find(field);
  return f ? f->value.as<float>() : std::vector<float>{};
}

void expect_near(const std::vector<float>& got, const std::vector<float>& want, float tol = 1e-4f) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], tol) << "component " << i;
}

TEST(Events, TimeSensorDrivesAPositionInterpolatorIntoATransform) {
  Scene s = classic(
      "DEF T TimeSensor { cycleInterval 4 loop TRUE }\n"
      "DEF P PositionInterpolator { key [0 0.5 1] keyValue [0 0 0, 2 0 0, 2 4 0] }\n"
      "DEF X Transform { }\n"
      "ROUTE T.fraction_changed TO P.set_fraction\n"
      "ROUTE P.value_changed TO X.set_translation\n");
  EventGraph g(s);
  EXPECT_EQ(g.route_count(), 2u);
  EXPECT_TRUE(g.messages().empty());
  g.tick(1.0);  // fraction 0.25: halfway from (0 0 0) to (2 0 0)
  expect_near(floats(s, "X", "translation"), {1, 0, 0});
  g.tick(3.0);  // 0.75: halfway from (2 0 0) to (2 4 0)
  expect_near(floats(s, "X", "translation"), {2, 2, 0});
  g.tick(9.0);  // loop: 9 s is 2.25 cycles, fraction 0.25 again
  expect_near(floats(s, "X", "translation"), {1, 0, 0});
  std::vector<NodeId> changed = g.take_changed();
  EXPECT_EQ(changed, std::vector<NodeId>{s.find_def("X")});
  EXPECT_TRUE(g.take_changed().empty());
}

TEST(Events, ASingleCycleEndsAtFractionOneAndStops) {
  Scene s = classic(
      "DEF T TimeSensor { cycleInterval 2 startTime 10 }\n"
      "DEF S ScalarInterpolator { key [0 1] keyValue [0 100] }\n"
      "DEF M Material { }\n"
      "ROUTE T.fraction_changed TO S.set_fraction\n"
      "ROUTE S.value_changed TO M.set_transparency\n");
  EventGraph g(s);
  g.tick(9.0);  // before startTime: nothing
  EXPECT_TRUE(floats(s, "M", "transparency").empty());
  g.tick(10.5);
  expect_near(floats(s, "M", "transparency"), {25});
  g.tick(20.0);  // past the cycle: the last event is fraction 1, then nothing
  expect_near(floats(s, "M", "transparency"), {100});
  s.set(s.find_def("M"), "transparency", make_float(7));
  g.tick(21.0);
  expect_near(floats(s, "M", "transparency"), {7});
}

TEST(Events, ALoopingSensorStartsACycleWhenTheClockGoesBack) {
  // A held clock set back (a page's test, a recording) starts a new cycle there.
  Scene t = classic(
      "DEF T TimeSensor { cycleInterval 2 loop TRUE }\n"
      "DEF S Script { inputOnly SFTime cycle }\nROUTE T.cycleTime TO S.cycle\n");
  EventGraph h(t);
  EXPECT_EQ(h.route_count(), 1u);
  h.tick(1000.0);
  EXPECT_EQ(h.take_script_events().size(), 1u);
  h.tick(10.5);  // back: cycle 5 starts at 10
  std::vector<EventGraph::ScriptEvent> e = h.take_script_events();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].value.as<double>(), std::vector<double>{10.5});
  h.tick(11.0);  // the same cycle: no cycleTime
  EXPECT_TRUE(h.take_script_events().empty());
}

TEST(Events, LoopsEndBecauseEachFieldSendsOncePerCascade) {
  Scene s = classic(
      "DEF A Transform { }\nDEF B Transform { }\nDEF C Transform { }\n"
      "ROUTE A.translation_changed TO B.set_translation\n"
      "ROUTE B.translation_changed TO C.set_translation\n"
      "ROUTE C.translation_changed TO A.set_translation\n");
  EventGraph g(s);
  g.send(s.find_def("A"), "set_translation", make_floats(FieldType::SFVec3f, {1, 2, 3}), 0.0);
  for (const char* d : {"A", "B", "C"}) expect_near(floats(s, d, "translation"), {1, 2, 3});
  EXPECT_EQ(g.take_changed().size(), 3u);
}

TEST(Events, FanOutReachesEveryTarget) {
  Scene s = classic(
      "DEF C ColorInterpolator { key [0 1] keyValue [1 0 0, 0 1 0] }\n"
      "DEF M1 Material { }\nDEF M2 Material { }\n"
      "ROUTE C.value_changed TO M1.set_diffuseColor\n"
      "ROUTE C.value_changed TO M2.set_emissiveColor\n");
  EventGraph g(s);
  g.send(s.find_def("C"), "set_fraction", make_float(0.5f), 0.0);
  // In HSV: hue 0 to 120, halfway is 60: yellow (a linear RGB mix would give 0.5 0.5 0).
  expect_near(floats(s, "M1", "diffuseColor"), {1, 1, 0});
  expect_near(floats(s, "M2", "emissiveColor"), {1, 1, 0});
}

TEST(Events, OrientationTakesTheShorterArc) {
  Scene s = classic(
      "DEF O OrientationInterpolator { key [0 1] keyValue [0 1 0 0, 0 1 0 3] }\n"
      "DEF X Transform { }\nROUTE O.value_changed TO X.rotation\n");
  EventGraph g(s);
  g.send(s.find_def("O"), "set_fraction", make_float(0.5f), 0.0);
  expect_near(floats(s, "X", "rotation"), {0, 1, 0, 1.5f});
  // From 0 to 6 radians about y the short way is backwards: -0.283 rad, halfway -0.1416,
  // which is the axis -y by 0.1416.
  s.set(s.find_def("O"), "keyValue", make_floats(FieldType::MFRotation, {0, 1, 0, 0, 0, 1, 0, 6}));
  g.send(s.find_def("O"), "set_fraction", make_float(0.5f), 1.0);
  float half = float((2 * M_PI - 6) / 2);
  expect_near(floats(s, "X", "rotation"), {0, -1, 0, half});
}

TEST(Events, CoordinateAndNormalInterpolatorsGiveWholeLists) {
  Scene s = classic(
      "DEF CI CoordinateInterpolator { key [0 1] keyValue [0 0 0, 1 1 1, 2 0 0, 3 3 3] }\n"
      "DEF NI NormalInterpolator { key [0 1] keyValue [1 0 0, 0 1 0] }\n"
      "Shape { geometry IndexedFaceSet { coord DEF K Coordinate { } normal DEF N Normal { } } }\n"
      "ROUTE CI.value_changed TO K.point\nROUTE NI.value_changed TO N.vector\n");
  EventGraph g(s);
  EXPECT_EQ(g.route_count(), 2u);
  g.send(s.find_def("CI"), "set_fraction", make_float(0.5f), 0.0);
  g.send(s.find_def("NI"), "set_fraction", make_float(0.5f), 0.0);
  expect_near(floats(s, "K", "point"), {1, 0, 0, 2, 2, 2});
  float r = float(1 / std::sqrt(2.0));
  expect_near(floats(s, "N", "vector"), {r, r, 0});
}

TEST(Events, EventUtilitiesToggleTriggerAndSequence) {
  Scene s = classic(
      "DEF BT BooleanToggle { }\nDEF IT IntegerTrigger { integerKey 2 }\n"
      "DEF SW Switch { whichChoice -1 }\n"
      "DEF SEQ IntegerSequencer { key [0 0.5 1] keyValue [5 6 7] }\n"
      "DEF SW2 Switch { }\n"
      "DEF BF BooleanFilter { }\nDEF T2 BooleanToggle { }\n"
      "ROUTE BT.toggle TO IT.set_boolean\nROUTE IT.triggerValue TO SW.set_whichChoice\n"
      "ROUTE SEQ.value_changed TO SW2.whichChoice\n"
      "ROUTE BF.inputNegate TO T2.set_boolean\n");
  EventGraph g(s);
  EXPECT_EQ(g.route_count(), 4u);
  g.send(s.find_def("BT"), "set_boolean", make_bool(true), 0.0);  // toggle FALSE -> TRUE
  EXPECT_EQ(s.node(s.find_def("SW")).find("whichChoice")->value.as<int32_t>()[0], 2);
  g.send(s.find_def("SEQ"), "set_fraction", make_float(0.7f), 0.0);  // steps, not blends
  EXPECT_EQ(s.node(s.find_def("SW2")).find("whichChoice")->value.as<int32_t>()[0], 6);
  g.send(s.find_def("BF"), "set_boolean", make_bool(false), 0.0);  // negated: TRUE toggles
  EXPECT_EQ(s.node(s.find_def("T2")).find("toggle")->value.as<uint8_t>()[0], 1);
}

TEST(Events, RoutesThatCannotBeMadeAreSaid) {
  Scene s = classic(
      "DEF T TimeSensor { }\nDEF X Transform { }\nDEF M Material { }\n"
      "ROUTE T.fraction_changed TO X.set_translation\n"      // SFFloat to SFVec3f
      "ROUTE X.translation_changed TO M.set_diffuseColor\n"  // SFVec3f to SFColor
      "ROUTE T.isActive TO X.bboxSize\n");                   // to an initializeOnly field
  EventGraph g(s);
  EXPECT_EQ(g.route_count(), 0u);
  ASSERT_EQ(g.messages().size(), 3u);
  for (const std::string& m : g.messages()) EXPECT_NE(m.find("not made"), std::string::npos) << m;
}

TEST(Events, TheSpinningBoxOfXj3dTurns) {
  // tests/data/vrml/xj3d_events_spinning_box.wrl: a 10 s looping TimeSensor through an
  // OrientationInterpolator (keys 0 .25 .5 .75 1, 0 to 6.2831 about y) into a Transform.
  Scene s = read_vrml(read_input(testing::data_path("vrml/xj3d_events_spinning_box.wrl")));
  EventGraph g(s);
  EXPECT_EQ(g.route_count(), 2u);
  g.tick(1.25);  // fraction 0.125: halfway through the first key span, 0.7855 rad
  expect_near(floats(s, "TG", "rotation"), {0, 1, 0, 0.7855f}, 1e-3f);
  g.tick(6.25);  // 0.625: halfway from 3.142 to 4.712
  expect_near(floats(s, "TG", "rotation"), {0, 1, 0, 3.927f}, 1e-3f);
}

TEST(Events, AScriptGetsItsInputsQueuedAndItsOutputsRouted) {
  // xj3d_groups_switch-dynamic.wrl: the TimeSensor's cycleTime goes to the Script, whose
  // choice output (computed by the page's ECMAScript) goes to the Switch.
  Scene s = read_vrml(read_input(testing::data_path("vrml/xj3d_groups_switch-dynamic.wrl")));
  EventGraph g(s);
  EXPECT_EQ(g.route_count(), 2u);
  NodeId sc = s.find_def("SC");
  ASSERT_EQ(g.scripts(), std::vector<NodeId>{sc});
  std::optional<std::string> code = script_source(s.node(sc));
  ASSERT_TRUE(code);
  EXPECT_NE(code->find("function cycleTime(val)"), std::string::npos);
  g.tick(100.0);  // the first tick starts the sensor: a cycleTime event
  std::vector<EventGraph::ScriptEvent> in = g.take_script_events();
  ASSERT_EQ(in.size(), 1u);
  EXPECT_EQ(in[0].script, sc);
  EXPECT_EQ(in[0].field, "cycleTime");
  EXPECT_EQ(in[0].value.as<double>(), std::vector<double>{100.0});
  EXPECT_TRUE(g.take_script_events().empty());
  g.emit(sc, {{"choice", make_int(1)}}, 100.0);
  EXPECT_EQ(s.node(s.find_def("SW")).find("whichChoice")->value.as<int32_t>()[0], 1);
  g.tick(100.5);  // within the cycle: no cycleTime
  EXPECT_TRUE(g.take_script_events().empty());
  g.tick(101.0);
  EXPECT_EQ(g.take_script_events().size(), 1u);
}

TEST(Events, ScriptCodeComesFromSourceCodeOrAnInlineUrl) {
  Scene s = classic(
      "DEF A Script { url [ \"a.js\" \"ecmascript: function f() {}\" ] }\n"
      "DEF B Script { url \"b.js\" }\n"
      "DEF C Script { url \"data:text/javascript,function%20g()%20%7B%7D\" }\n");
  EXPECT_EQ(script_source(s.node(s.find_def("A"))), " function f() {}");
  EXPECT_EQ(script_source(s.node(s.find_def("B"))), std::nullopt);
  EXPECT_EQ(script_source(s.node(s.find_def("C"))), "function g() {}");
}

}  // namespace
}  // namespace sx3d::x3d

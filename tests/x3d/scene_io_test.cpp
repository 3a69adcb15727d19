// Reading and writing real X3D and VRML files: nothing lost (canonical compare), the
// written text is stable, and errors point at line:column.
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>

#include "base/error.h"
#include "x3d/field_text.h"
#include "x3d/prototypes.h"
#include "x3d/scene_compare.h"
#include "x3d/source_code.h"
#include "x3d/vrml.h"
#include "x3d/x3d_test_util.h"
#include "x3d/x3d_xml.h"

namespace sx3d::x3d {
namespace {

using testing::data_path;
using testing::files_under;

ReadOptions options_for(const std::string& path) {
  ReadOptions o;
  o.name = path;
  std::string dir = path.substr(0, path.rfind('/') + 1);
  o.resolve = [dir](const std::string& url) -> std::optional<std::string> {
    std::string p = dir + url;
    if (!std::filesystem::is_regular_file(p)) return std::nullopt;
    return read_input(p);
  };
  return o;
}

Scene read_any(const std::string& path) {
  std::string bytes = read_input(path);
  ReadOptions o = options_for(path);
  o.name = path;
  return read_scene(bytes, o);
}

// Files that must fail, with the reason: not every parser test file is valid X3D.
bool expected_failure(const std::string& path, std::string* why) {
  if (path.find("xj3d_dvdcontroller.x3d") != std::string::npos) {
    *why = "string not closed";  // url="&quot;Controllable...x3dv" lacks its closing quote
    return true;
  }
  return false;
}

// What molecular-graphics programs export (tests/x3d/data/exported/SOURCES.md).
std::vector<std::string> exported_files() {
  return files_under(std::string(SHADERX3D_SOURCE_DIR) + "/tests/x3d/data/exported",
                     {".x3d", ".wrl"});
}

std::vector<std::string> real_files() {
  auto a = files_under(data_path("x3d"), {".x3d"});
  auto b = files_under(data_path("vrml"), {".wrl"});
  a.insert(a.end(), b.begin(), b.end());
  auto c = exported_files();
  a.insert(a.end(), c.begin(), c.end());
  return a;
}

TEST(RealFiles, ThereAreSome) {
  EXPECT_GE(real_files().size(), 40u);
}

TEST(RealFiles, RoundTripThroughAllThreeEncodingsLosesNothing) {
  int checked = 0;
  for (const std::string& path : real_files()) {
    SCOPED_TRACE(path);
    std::string why;
    if (expected_failure(path, &why)) {
      try {
        read_any(path);
        ADD_FAILURE() << "expected an error";
      } catch (const ParseError& e) {
        EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
        EXPECT_GT(e.where().line, 0);
        EXPECT_GT(e.where().column, 0);
      }
      continue;
    }
    Scene a = read_any(path);
    ASSERT_FALSE(a.nodes.empty());
    ReadOptions o = options_for(path);
    std::string xml = write_x3d_xml(a);
    Scene b = read_x3d_xml(xml, o);
    auto d = compare_scenes(a, b);
    EXPECT_FALSE(d) << "XML: " << *d;
    EXPECT_EQ(write_x3d_xml(b), xml) << "XML output not stable";
    Scene c = read_vrml(write_x3dv(a), o);
    d = compare_scenes(a, c);
    EXPECT_FALSE(d) << "x3dv: " << *d;
    CompareOptions no_head;
    no_head.compare_head = false;  // VRML97 has no profile, components or META
    Scene e = read_vrml(write_vrml97(a), o);
    d = compare_scenes(a, e, no_head);
    EXPECT_FALSE(d) << "wrl: " << *d;
    // Across the encodings: XML -> x3dv -> XML and x3dv -> XML -> x3dv.
    Scene f = read_x3d_xml(write_x3d_xml(c), o);
    d = compare_scenes(a, f);
    EXPECT_FALSE(d) << "x3dv -> XML: " << *d;
    Scene g = read_vrml(write_x3dv(b), o);
    d = compare_scenes(a, g);
    EXPECT_FALSE(d) << "XML -> x3dv: " << *d;
    Scene h = read_vrml(write_x3dv(f), o);
    d = compare_scenes(a, h);
    EXPECT_FALSE(d) << "x3dv -> XML -> x3dv: " << *d;
    Scene k = read_x3d_xml(write_x3d_xml(e), o);
    d = compare_scenes(a, k, no_head);
    EXPECT_FALSE(d) << "wrl -> XML: " << *d;
    // Units are in the head: the XML and x3dv writers keep them (compare_scenes checks).
    EXPECT_EQ(b.units.size(), a.units.size());
    ++checked;
  }
  EXPECT_GE(checked, 38);
}

// Node counts from an independent reader: xmllint's XPath over the same file.
TEST(RealFiles, XmlNodeCountsMatchXmllint) {
  for (const std::string& path : files_under(data_path("x3d/chemistry"), {".x3d"})) {
    SCOPED_TRACE(path);
    std::string out;
    ASSERT_EQ(
        testing::run("xmllint --nonet --xpath 'count(//Scene//*[not(self::ROUTE or self::IS or "
                     "self::connect or self::field or self::fieldValue or self::ProtoDeclare "
                     "or self::ProtoInterface or self::ProtoBody or @USE)])' " +
                         path,
                     &out),
        0);
    Scene s = read_any(path);
    EXPECT_EQ(s.nodes.size(), static_cast<size_t>(std::stoul(out)));
  }
}

TEST(RealFiles, FilesThatValidatedStillValidateAfterWriting) {
  // The seven chemistry examples and the X3D 4.0-valid general files (VALIDATION.txt).
  std::vector<std::string> ok = files_under(data_path("x3d/chemistry"), {".x3d"});
  for (const char* f :
       {"general/cge_container_field_def_use.x3d", "general/cge_test_world.x3d",
        "general/create3000_ShaderPart.x3d", "general/xj3d_Rotor.x3d",
        "general/x3dexamples_SwitchExample.x3d", "general/xj3d_IndexedFaceSetExample.x3d"})
    ok.push_back(data_path(std::string("x3d/") + f));
  for (const std::string& path : ok) {
    SCOPED_TRACE(path);
    Scene s = read_any(path);
    s.version = "4.0";
    std::string msg = testing::validate_x3d(write_x3d_xml(s), "revalidate.x3d");
    EXPECT_EQ(msg, "");
  }
}

// PyMOL's, Jmol's, VTK's (a DEF name given again in every shape), ASE's and MeshLab's files:
// our X3D of each is valid X3D 4.0 and has the file's shapes.
TEST(RealFiles, ExportsOfMolecularProgramsBecomeValidX3d) {
  std::vector<std::string> files = exported_files();
  ASSERT_EQ(files.size(), 6u);
  auto shapes = [](const Scene& s) {
    return std::count_if(s.nodes.begin(), s.nodes.end(),
                         [](const Node& n) { return n.type == "Shape"; });
  };
  for (const std::string& path : files) {
    SCOPED_TRACE(path);
    Scene s = read_any(path);
    // The file's own count: none of them shares a Shape by USE.
    std::string text = read_input(path);
    std::regex shape(path.ends_with(".wrl") ? "Shape\\s*\\{" : "<Shape[\\s/>]");
    auto in_text = std::distance(std::sregex_iterator(text.begin(), text.end(), shape),
                                 std::sregex_iterator());
    EXPECT_EQ(shapes(s), in_text);
    s.version = "4.0";
    std::string xml = write_x3d_xml(s);
    EXPECT_EQ(testing::validate_x3d(xml, "exported.x3d"), "");
    Scene back = read_x3d_xml(xml);
    EXPECT_EQ(shapes(back), shapes(s));
    for (const std::string& w : back.warnings) EXPECT_EQ(w.find("again"), std::string::npos) << w;
  }
}

TEST(RealFiles, ExternProtoResolvesLocally) {
  Scene s = read_any(data_path("x3d/general/create3000_PlaneSensor/PlaneSensor.x3d"));
  int externs = 0;
  for (const ProtoDeclare& p : s.protos)
    if (p.external) {
      ++externs;
      ASSERT_GE(p.resolved, 0);
      EXPECT_EQ(s.protos[static_cast<size_t>(p.resolved)].name, "Grid");
    }
  EXPECT_EQ(externs, 1);
}

TEST(RealFiles, ExternProtoWithoutResolverIsKeptWithAClearWarning) {
  std::string path = data_path("x3d/general/create3000_PlaneSensor/PlaneSensor.x3d");
  ReadOptions o;
  o.name = "PlaneSensor.x3d";
  Scene s = read_x3d_xml(read_input(path), o);
  bool said = false;
  for (const std::string& w : s.warnings)
    said |=
        w.rfind("PlaneSensor.x3d:", 0) == 0 &&
        w.find("ExternProtoDeclare 'Grid': none of its urls resolves locally") != std::string::npos;
  EXPECT_TRUE(said);
  // xite_statements.x3d names proto.x3d, which is not there: read, with the same warning.
  Scene statements = read_any(data_path("x3d/general/xite_statements.x3d"));
  bool warned = false;
  for (const std::string& w : statements.warnings)
    warned |= w.find("none of its urls resolves locally") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(RealFiles, VrmlProtosRoutesAndDefUse) {
  Scene s = read_any(data_path("vrml/xj3d_proto_nested.wrl"));
  EXPECT_GE(s.protos.size(), 2u);
  Scene r = read_any(data_path("vrml/xj3d_events_spinning_box.wrl"));
  EXPECT_GE(r.routes.size(), 1u);
}

TEST(Instantiate, ExpandsIsConnections) {
  const char* text = R"(<X3D profile='Immersive' version='4.0'><Scene>
  <ProtoDeclare name='Ball'><ProtoInterface>
    <field accessType='inputOutput' name='where' type='SFVec3f' value='0 0 0'/>
    <field accessType='initializeOnly' name='size' type='SFFloat' value='2'/>
  </ProtoInterface><ProtoBody>
    <Transform><IS><connect nodeField='translation' protoField='where'/></IS>
      <Shape><Sphere><IS><connect nodeField='radius' protoField='size'/></IS></Sphere></Shape>
    </Transform></ProtoBody></ProtoDeclare>
  <ProtoInstance name='Ball'><fieldValue name='where' value='1 2 3'/></ProtoInstance>
</Scene></X3D>)";
  Scene s = read_x3d_xml(text);
  NodeId inst = s.root.back().index;
  std::vector<NodeId> roots = instantiate(s, inst);
  ASSERT_EQ(roots.size(), 1u);
  const Node& t = s.node(roots[0]);
  EXPECT_EQ(t.type, "Transform");
  EXPECT_EQ(t.find("translation")->value.as<float>(), (std::vector<float>{1, 2, 3}));
  NodeId shape = t.find("children")->value.nodes()[0];
  NodeId sphere = s.node(shape).find("geometry")->value.nodes()[0];
  EXPECT_EQ(s.node(sphere).find("radius")->value.as<float>()[0], 2.0f);  // the default
}

TEST(InlineSource, DataUrlsAndBareTextAreInlineFileNamesAreNot) {
  EXPECT_EQ(inline_source("data:x-shader/x-vertex,void main() {}"), "void main() {}");
  EXPECT_EQ(inline_source("  data:text/plain,a%20b"), "a b");
  // A '%' that is not an escape (GLSL's modulo) leaves the whole text undecoded, as in X_ITE.
  EXPECT_EQ(inline_source("data:x-shader/x-fragment,int a = b % 4; // %20"),
            "int a = b % 4; // %20");
  EXPECT_EQ(inline_source("void main()\n{\n}\n"), "void main()\n{\n}\n");
  EXPECT_EQ(inline_source("shaders/atom.frag"), std::nullopt);
  EXPECT_EQ(inline_source("data:x-shader/x-vertex;base64,dm9pZA=="), std::nullopt);
  EXPECT_EQ(inline_source("data:no-comma"), std::nullopt);
  EXPECT_EQ(inline_source(" \n"), std::nullopt);
  EXPECT_EQ(shader_data_url(false, "x"), "data:x-shader/x-fragment,x");
}

TEST(UnknownNodes, KeptAndWrittenBackWithAWarning) {
  const char* text = R"(<X3D profile='Immersive' version='4.0'><Scene>
  <Transform fancy='1 2' translation='1 0 0'><FooNode bar='"a" "b"'><Shape containerField='thing'/></FooNode></Transform>
</Scene></X3D>)";
  Scene s = read_x3d_xml(text);
  EXPECT_EQ(s.warnings.size(), 2u);  // the unknown field and the unknown node
  std::string out = write_x3d_xml(s);
  EXPECT_NE(out.find("fancy='1 2'"), std::string::npos);
  EXPECT_NE(out.find("<FooNode bar='\"a\" \"b\"'>"), std::string::npos);
  EXPECT_NE(out.find("containerField='thing'"), std::string::npos);
  Scene back = read_x3d_xml(out);
  EXPECT_FALSE(compare_scenes(s, back));
  // and through the classic encoding
  Scene v = read_vrml(write_x3dv(s));
  EXPECT_FALSE(compare_scenes(s, v)) << *compare_scenes(s, v);
}

// Bad input: each message names the line and column of the fault.
struct Bad {
  const char* text;
  bool classic;
  int line, column;
  const char* message;
};

// A ProtoDeclare inside a node body whose own body declares more of them (found by
// fuzz_x3d_xml: the reader held a reference into a list that the nested read grew).
TEST(Protos, NestedDeclarationsInsideNodeBodiesRead) {
  std::string text = "<X3D version='4.0'><Scene><Group>";
  for (int i = 0; i < 12; ++i)
    text += "<ProtoDeclare name='P" + std::to_string(i) +
            "'><ProtoBody><Group><ProtoDeclare name='Q" + std::to_string(i) +
            "'><ProtoBody><Box/></ProtoBody></ProtoDeclare></Group></ProtoBody></ProtoDeclare>";
  text += "</Group></Scene></X3D>";
  Scene s = read_x3d_xml(text);
  EXPECT_EQ(s.protos.size(), 24u);
  Scene back = read_x3d_xml(write_x3d_xml(s));
  EXPECT_EQ(compare_scenes(s, back), std::nullopt);
}

TEST(BadInput, ErrorsCarryLineAndColumn) {
  const Bad cases[] = {
      {"<X3D version='4.0'><Scene>\n  <Transform translation='1 x 3'/>\n</Scene></X3D>", false, 2,
       29, "expected a number"},
      {"<X3D version='4.0'><Scene>\n<Shape>\n  <Box USE='nothing'/>\n</Shape></Scene></X3D>", false,
       3, 13, "names no DEF"},
      // Malformed XML, at the fault and in words (tinyxml2 names the start tag's line).
      {"<X3D><Scene><Group>\n</Scene></X3D>", false, 2, 1,
       "malformed XML: </Scene> where </Group> was expected (<Group> opened at line 1, column "
       "13)"},
      {"<X3D><Scene>\n  <Group>\n", false, 3, 1,
       "the text ends inside <Group> (opened at line 2, column 3): the file is cut short"},
      {"<X3D><Scene>\n <!-- a\n", false, 2, 2, "a comment (<!--) not closed by '-->'"},
      {"<X3D><Scene><Script>\n if (a<b) x();\n</Script></Scene></X3D>", false, 2, 7,
       "a '<' that starts no tag (in text write &lt;, or put code in CDATA)"},
      {"<X3D><Scene>\n<Shape\n</Scene></X3D>", false, 2, 1, "the tag <Shape is not closed by '>'"},
      {"<X3D><Scene>\n<Shape DEF='A/></Scene></X3D>", false, 2, 1,
       "the tag <Shape has a quoted value not closed by its quote"},
      {"<X3D><Scene>\n <Box size=1/></Scene></X3D>", false, 2, 2,
       "an attribute that is not name='value' (values need quotes; a name once) in <Box>"},
      {"<html/>", false, 1, 1, "expected <X3D>"},
      {"<X3D><Scene>\n<Sphere radius='1 2'/></Scene></X3D>", false, 2, 19, "one value"},
      {"#VRML V2.0 utf8\nTransform {\n  translation 1 2\n}\n", true, 4, 1, "expected 3 numbers"},
      {"#VRML V2.0 utf8\nShape { geometry USE Nope }\n", true, 2, 22, "names no DEF"},
      {"#VRML V2.0 utf8\nGroup { children [ Shape { } \n", true, 3, 1, "not closed"},
      {"#VRML V1.0 ascii\nSeparator { }\n", true, 1, 1, "VRML 1.0"},
      {"#VRML V2.0 utf8\nWorldInfo { title \"open\n", true, 2, 19, "string not closed"},
      // A float field value past FLT_MAX is refused, not kept as an infinity (fuzz_vrml).
      {"<X3D><Scene>\n<Material diffuseColor='0 0 1e39'/></Scene></X3D>", false, 2, 29,
       "out of range for a 32-bit float"},
      {"#VRML V2.0 utf8\nTransform { scale 1 1e999 1 }\n", true, 2, 21, "number out of range"},
      // fuzz_x3d_xml: field names that cannot be attributes, SF fieldValues without a value.
      {"<X3D><Scene>\n<Sphere>\n  <fieldValue name='ra$dius' value='1'/></Sphere></Scene></X3D>",
       false, 3, 3, "not an X3D field name"},
      {"<X3D><Scene>\n<ProtoDeclare name='P'><ProtoInterface><field name='p' type='SFVec3f' "
       "accessType='inputOutput' value='0 0 0'/></ProtoInterface><ProtoBody><Group/></ProtoBody>"
       "</ProtoDeclare>\n<ProtoInstance name='P'>\n  <fieldValue name='p'/></ProtoInstance>"
       "</Scene></X3D>",
       false, 4, 3, "has no value"},
  };
  for (const Bad& b : cases) {
    SCOPED_TRACE(b.text);
    ReadOptions o;
    o.name = "bad";
    try {
      if (b.classic)
        read_vrml(b.text, o);
      else
        read_x3d_xml(b.text, o);
      ADD_FAILURE() << "no error";
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(b.message), std::string::npos) << e.what();
      EXPECT_EQ(e.where().file, "bad");
      EXPECT_EQ(e.where().line, b.line) << e.what();
      EXPECT_EQ(e.where().column, b.column) << e.what();
    }
  }
}

TEST(FieldText, EveryTypeRoundTripsThroughBothEncodings) {
  struct C {
    FieldType type;
    const char* xml;
  };
  const C cases[] = {
      {FieldType::SFBool, "true"},
      {FieldType::MFBool, "true false"},
      {FieldType::SFColor, "1 0.5 0"},
      {FieldType::MFColorRGBA, "1 0 0 1 0 1 0 0.5"},
      {FieldType::SFDouble, "1e+300"},
      {FieldType::SFFloat, "-0.125"},
      {FieldType::SFImage, "2 1 1 255 0"},
      {FieldType::MFImage, "1 1 1 7 1 1 3 16711680"},
      {FieldType::SFInt32, "-7"},
      {FieldType::MFInt32, "0 1 -1"},
      {FieldType::SFRotation, "0 1 0 3.1416"},
      {FieldType::MFString, "\"a\" \"b \\\"q\\\"\""},
      {FieldType::SFTime, "12.5"},
      {FieldType::MFVec2d, "1 2 3 4"},
      {FieldType::SFVec3d, "1 2 3"},
      {FieldType::MFVec4f, "1 2 3 4"},
      {FieldType::SFMatrix3f, "1 0 0 0 1 0 0 0 1"},
      {FieldType::SFMatrix4d, "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1"},
  };
  for (const C& c : cases) {
    SCOPED_TRACE(c.xml);
    Value v = parse_value(c.type, c.xml, Encoding::kXml);
    std::string xml, classic;
    append_value(xml, v, Encoding::kXml);
    append_value(classic, v, Encoding::kClassic);
    EXPECT_EQ(parse_value(c.type, xml, Encoding::kXml).data, v.data);
    EXPECT_EQ(parse_value(c.type, classic, Encoding::kClassic).data, v.data);
  }
  EXPECT_EQ(parse_value(FieldType::SFInt32, "0xFF", Encoding::kXml).as<int32_t>()[0], 255);
  EXPECT_EQ(parse_value(FieldType::MFVec3f, "1,2,3, 4 5 6", Encoding::kXml).count(), 2u);
}

}  // namespace
}  // namespace sx3d::x3d

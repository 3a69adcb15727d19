// "Nothing is lost": unknown nodes and fields, NULL node fields, deep nesting, the field types
// and statements of the X3D spec, through XML, classic and across the two.
#include <gtest/gtest.h>

#include "base/error.h"
#include "x3d/comments.h"
#include "x3d/scene_compare.h"
#include "x3d/vrml.h"
#include "x3d/x3d_xml.h"

namespace sx3d::x3d {
namespace {

// a -> XML -> a', a -> x3dv -> a'', and the cross chains XML -> x3dv -> XML, x3dv -> XML ->
// x3dv: all the same scene, and each writer's text stable.
void expect_lossless(const Scene& a, const std::string& what) {
  SCOPED_TRACE(what);
  CompareOptions strict;
  strict.compare_meta_attributes = true;
  std::string xml = write_x3d_xml(a);
  Scene b = read_x3d_xml(xml);
  auto d = compare_scenes(a, b, strict);
  EXPECT_FALSE(d) << "XML: " << *d << "\n" << xml;
  EXPECT_EQ(write_x3d_xml(b), xml);
  std::string x3dv = write_x3dv(a);
  Scene c = read_vrml(x3dv);
  d = compare_scenes(a, c);
  EXPECT_FALSE(d) << "x3dv: " << *d << "\n" << x3dv;
  EXPECT_EQ(write_x3dv(c), x3dv);
  Scene e = read_vrml(write_x3dv(b));  // XML -> classic
  d = compare_scenes(a, e);
  EXPECT_FALSE(d) << "XML -> x3dv: " << *d;
  Scene f = read_x3d_xml(write_x3d_xml(c));  // classic -> XML
  d = compare_scenes(a, f);
  EXPECT_FALSE(d) << "x3dv -> XML: " << *d << "\n" << write_x3d_xml(c);
  // classic -> XML -> classic: the same scene; the text may differ where XML cannot tell
  // (a node field nobody declared, given one node: `f Box {}` comes back as `f [ Box {} ]`).
  Scene g = read_vrml(write_x3dv(f));
  d = compare_scenes(a, g);
  EXPECT_FALSE(d) << "x3dv -> XML -> x3dv: " << *d;
}

const Field* field_of(const Scene& s, const std::string& type, const std::string& field) {
  for (const Node& n : s.nodes)
    if (n.type == type)
      if (const Field* f = n.find(field)) return f;
  return nullptr;
}

TEST(Lossless, NullNodeFieldOfAnUnknownNodeRoundTrips) {
  Scene s = read_vrml(
      "#X3D V4.0 utf8\nPROFILE Full\nFooNode { thing NULL other Box { } }\n"
      "Transform { children FooNode { thing NULL } }\n");
  const Field* f = field_of(s, "FooNode", "thing");
  ASSERT_TRUE(f);
  EXPECT_EQ(f->value.type, FieldType::SFNode);
  std::string xml = write_x3d_xml(s);
  EXPECT_NE(xml.find("<FooNode thing='NULL'>"), std::string::npos) << xml;
  Scene back = read_x3d_xml(xml);
  const Field* g = field_of(back, "FooNode", "thing");
  ASSERT_TRUE(g) << xml;
  EXPECT_EQ(g->value.type, FieldType::SFNode);
  EXPECT_EQ(g->value.nodes(), std::vector<NodeId>{kNoNode});
  expect_lossless(s, "unknown node, NULL field");
  // Unknown fields of known nodes, and of instances of undeclared prototypes.
  Scene t = read_x3d_xml(
      "<X3D profile='Full' version='4.0'><Scene><Transform extra='NULL'/>"
      "<ProtoInstance name='Nowhere'><fieldValue name='n' value='NULL'/>"
      "<fieldValue name='m'><Box/></fieldValue></ProtoInstance></Scene></X3D>");
  ASSERT_TRUE(field_of(t, "Transform", "extra"));
  EXPECT_EQ(field_of(t, "Transform", "extra")->value.type, FieldType::SFNode);
  Scene t2 = read_x3d_xml(write_x3d_xml(t));
  EXPECT_EQ(compare_scenes(t, t2), std::nullopt) << write_x3d_xml(t);
  EXPECT_EQ(field_of(t2, "Nowhere", "n")->value.type, FieldType::SFNode);
}

TEST(Lossless, HtmlFieldsClassIdStyleKeptInXmlAndX3dv) {
  // X3D 4.0's class, id and style are fields of every node (for HTML and CSS): kept by XML and
  // the classic X3D encoding, read without warnings; VRML97 has none of them. FontStyle's own
  // style (BOLD) is another field, which every encoding keeps (the classic writers dropped
  // it, as the node table had left it out with the X3DNode ones).
  Scene s = read_x3d_xml(
      "<X3D profile='Full' version='4.0'><Scene><Transform class='c1' "
      "id='t1' style='color: red'><Shape><Text string='\"a\"'><FontStyle style='BOLD'/>"
      "</Text></Shape></Transform></Scene></X3D>");
  EXPECT_TRUE(s.warnings.empty());
  std::string xml = write_x3d_xml(s);
  EXPECT_NE(xml.find("class='c1' id='t1' style='color: red'"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<FontStyle style='BOLD'/>"), std::string::npos) << xml;
  EXPECT_EQ(compare_scenes(s, read_x3d_xml(xml)), std::nullopt);
  std::string x3dv = write_x3dv(s);
  EXPECT_NE(x3dv.find("class \"c1\""), std::string::npos) << x3dv;
  Scene classic = read_vrml(x3dv);
  EXPECT_TRUE(classic.warnings.empty());
  EXPECT_EQ(compare_scenes(s, classic), std::nullopt);
  std::string wrl = write_vrml97(s);
  EXPECT_EQ(wrl.find("class"), std::string::npos) << wrl;
  EXPECT_EQ(wrl.find("color: red"), std::string::npos) << wrl;
  EXPECT_NE(wrl.find("style \"BOLD\""), std::string::npos) << wrl;
}

std::vector<std::string> texts(const std::vector<NodeComment>& comments) {
  std::vector<std::string> out;
  for (const NodeComment& c : comments) out.push_back(c.text);
  return out;
}

// Every place a comment can be, in both encodings: the prolog and the head, between
// statements, inside nodes (their IS and field declarations too), inside a prototype's
// interface and its body. Multi-line comments stay one comment; "--" (a classic
// "#-----" line) is made legal XML.
TEST(Lossless, CommentsKeptThroughBothEncodings) {
  Scene s = read_x3d_xml(R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- before the root -->
<X3D profile='Immersive' version='4.0'>
  <head><!-- in the head --><meta name='title' content='t'/></head>
  <Scene>
    <!-- first
         second line -->
    <ProtoDeclare name='P'>
      <ProtoInterface><!-- interface --><field accessType='inputOutput' name='s' type='SFVec3f' value='1 2 3'/></ProtoInterface>
      <ProtoBody><!-- body --><Transform><IS><!-- in IS --><connect nodeField='scale' protoField='s'/></IS></Transform></ProtoBody>
    </ProtoDeclare>
    <Transform DEF='T'>
      <!-- one -->
      <!-- two -->
      <Shape><Box/></Shape>
      <!-- last, after the children -->
    </Transform>
    <!---->
    <Script><field accessType='inputOnly' name='go' type='SFTime'><!-- in field --></field><![CDATA[ecmascript: function go(t) {}]]></Script>
    <!-- end -->
  </Scene>
</X3D>
)");
  EXPECT_EQ(s.head_comments, (std::vector<std::string>{"before the root", "in the head"}));
  EXPECT_EQ(s.comments, (std::vector<std::string>{"first\n         second line", "body", "end"}));
  ASSERT_EQ(s.root.size(), 5u);  // comment, proto, Transform, Script, comment (<!----> is empty)
  EXPECT_EQ(s.root[0].kind, Statement::kComment);
  EXPECT_EQ(s.root[4].kind, Statement::kComment);
  ASSERT_EQ(s.protos.size(), 1u);
  EXPECT_EQ(s.protos[0].comments, std::vector<std::string>{"interface"});
  EXPECT_EQ(s.protos[0].body[0].kind, Statement::kComment);
  NodeId t = s.find_def("T");
  EXPECT_EQ(texts(s.node(t).comments),
            (std::vector<std::string>{"one", "two", "last, after the children"}));
  EXPECT_EQ(comment_places(s.node(t)), (std::vector<int>{-1, -1, 1}));
  int looked_at = 0;
  for (const Node& n : s.nodes) {
    if (n.type == "Script") {
      EXPECT_EQ(texts(n.comments), std::vector<std::string>{"in field"});
      ++looked_at;
    }
    if (n.type == "Transform" && n.def.empty()) {
      EXPECT_EQ(texts(n.comments), std::vector<std::string>{"in IS"});
      ++looked_at;
    }
  }
  EXPECT_EQ(looked_at, 2);
  expect_lossless(s, "comments");
  std::string x3dv = write_x3dv(s);
  EXPECT_NE(x3dv.find("# first\n#          second line\n"), std::string::npos) << x3dv;
  EXPECT_NE(x3dv.find("  # one\n\n  # two\n"), std::string::npos) << x3dv;

  // Classic comments: a run of '#' lines is one comment, a blank line ends it; those before
  // PROFILE (and among the head statements) are the head's; inside a value they go with the
  // node; a separator line of dashes comes out as XML can hold it.
  Scene c = read_vrml(
      "#X3D V4.0 utf8\n# made by hand\nPROFILE Immersive\n# scene starts\n"
      "#-----\n\n# second\nShape { # the shape\n  geometry PointSet { coord Coordinate {\n"
      "    point [ 0 0 0, # origin, and\n     1 1 1 ] # the corner\n  } }\n}\n");
  EXPECT_EQ(c.head_comments, std::vector<std::string>{"made by hand"});
  EXPECT_EQ(c.comments, (std::vector<std::string>{"scene starts\n-----", "second"}));
  looked_at = 0;
  for (const Node& n : c.nodes) {
    if (n.type == "Shape") {
      EXPECT_EQ(texts(n.comments), std::vector<std::string>{"the shape"});
      ++looked_at;
    }
    if (n.type == "Coordinate") {
      EXPECT_EQ(texts(n.comments), (std::vector<std::string>{"origin, and", "the corner"}));
      ++looked_at;
    }
  }
  EXPECT_EQ(looked_at, 2);
  std::string xml = write_x3d_xml(c);
  EXPECT_NE(xml.find("<!-- scene starts\n- - - - -  -->"), std::string::npos) << xml;
  for (size_t at = xml.find("<!--"); at != std::string::npos; at = xml.find("<!--", at + 4)) {
    size_t end = xml.find("-->", at + 4);
    ASSERT_NE(end, std::string::npos);
    EXPECT_EQ(xml.substr(at + 4, end - at - 4).find("--"), std::string::npos) << xml;
  }
  expect_lossless(c, "classic comments");

  // Comments inside the raw text of unknown fields go with the node, once: kept in the raw
  // text as well, they came back twice, then four times.
  Scene raw = read_vrml(
      "#X3D V4.0 utf8\nPROFILE Full\nFoo { bar [ # c\n 1 2 ] baz 3 # d\n 4 }\n"
      "Transform { odd 1 # e\n }\n");
  EXPECT_EQ(texts(raw.nodes[0].comments), (std::vector<std::string>{"c", "d"}));
  EXPECT_EQ(texts(raw.nodes[1].comments), std::vector<std::string>{"e"});
  EXPECT_EQ(write_x3d_xml(raw).find("# c"), std::string::npos) << write_x3d_xml(raw);
  expect_lossless(raw, "comments in raw values");
  // A control character from a classic comment is no XML: a space there.
  Scene control = read_vrml("#X3D V4.0 utf8\nPROFILE Full\n# a\fb\nGroup { }\n");
  EXPECT_NE(write_x3d_xml(control).find("<!-- a b -->"), std::string::npos);
}

// A field connected (IS) to an event of the prototype has its own initial value as well
// (X_ITE's initializableReference.x3dv): the classic writers wrote only the IS.
// A comment between two children stays between them, in both encodings and across them:
// in an MF list, before a USE, after the last child, between an SFNode field's node and the
// next, in an instance's fieldValue. Before a plain field (classic) is the start: XML has no
// place between attributes.
TEST(Lossless, CommentsBetweenChildrenStayInPlace) {
  Scene s = read_x3d_xml(R"(<X3D profile='Immersive' version='4.0'><Scene>
<ProtoDeclare name='P'><ProtoInterface>
  <field accessType='inputOutput' name='kids' type='MFNode'/>
</ProtoInterface><ProtoBody><Group/></ProtoBody></ProtoDeclare>
<Shape DEF='B'/>
<Group DEF='G'>
  <!-- first -->
  <Shape DEF='A'><Appearance/><!-- before the box --><Box/><!-- after the box --></Shape>
  <!-- second -->
  <Transform/>
  <!-- third -->
  <Shape USE='B'/>
  <!-- last -->
</Group>
<ProtoInstance DEF='I' name='P'><fieldValue name='kids'><Group/><!-- between kids --><Group/></fieldValue></ProtoInstance>
</Scene></X3D>)");
  const Node& g = s.node(s.find_def("G"));
  EXPECT_EQ(texts(g.comments), (std::vector<std::string>{"first", "second", "third", "last"}));
  EXPECT_EQ(comment_places(g), (std::vector<int>{-1, 1, 2, 3}));
  EXPECT_EQ(comment_places(s.node(s.find_def("A"))), (std::vector<int>{1, 2}));
  EXPECT_EQ(comment_places(s.node(s.find_def("I"))), (std::vector<int>{1}));
  expect_lossless(s, "between children");
  std::string xml = write_x3d_xml(s);
  EXPECT_NE(xml.find("<!-- second -->\n      <Transform/>"), std::string::npos) << xml;
  std::string x3dv = write_x3dv(s);
  EXPECT_NE(x3dv.find("# third\n    USE B"), std::string::npos) << x3dv;
  EXPECT_NE(x3dv.find("# before the box\n      geometry Box"), std::string::npos) << x3dv;

  Scene c = read_vrml(
      "#X3D V4.0 utf8\nPROFILE Immersive\nDEF T Transform { children [ Shape { } # two\n"
      "  Shape { } ] # before a plain field\n translation 1 2 3 # at the end\n}\n");
  const Node& t = c.node(c.find_def("T"));
  EXPECT_EQ(texts(t.comments),
            (std::vector<std::string>{"two", "before a plain field", "at the end"}));
  EXPECT_EQ(comment_places(t), (std::vector<int>{1, -1, 2}));
  expect_lossless(c, "classic between children");
}

TEST(Lossless, FieldWithAnIsToAnEventKeepsItsValue) {
  Scene s = read_vrml(
      "#X3D V4.0 utf8\nPROFILE Immersive\nPROTO Test [ inputOnly SFTime preIn outputOnly SFTime "
      "out inputOnly SFFloat userIn ] {\n"
      "  TimeSensor { pauseTime IS preIn  pauseTime 1  stopTime IS out  stopTime 2 }\n"
      "  Script { inputOutput SFFloat in IS userIn  inputOutput SFFloat in 1\n"
      "           inputOnly SFBool b  inputOnly SFBool b }\n}\nTest { }\n");
  const Node& sensor = s.node(s.protos[0].body[0].index);
  ASSERT_NE(sensor.find("pauseTime"), nullptr);
  EXPECT_EQ(sensor.find("pauseTime")->value.as<double>(), std::vector<double>{1});
  EXPECT_EQ(sensor.is.size(), 2u);
  // A Script field the same: declared twice, once with IS and once with the value. A
  // declaration that only repeats another is one field too, with a warning.
  const Node& script = s.node(s.protos[0].body[1].index);
  ASSERT_EQ(script.decls.size(), 2u);
  EXPECT_TRUE(script.decls[0].has_value);
  EXPECT_EQ(script.decls[0].value.as<float>(), std::vector<float>{1});
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("field 'b' declared again"), std::string::npos) << s.warnings[0];
  expect_lossless(s, "IS and a value");
  Scene wrl = read_vrml(write_vrml97(s));
  CompareOptions no_head;
  no_head.compare_head = false;
  EXPECT_EQ(compare_scenes(s, wrl, no_head), std::nullopt) << write_vrml97(s);
}

// X3D lets grouping nodes hold IMPORT and EXPORT as well as ROUTE and prototypes, and the
// nodes of a prototype's interface hold them too: they join the statement list around.
TEST(Lossless, StatementsInsideNodesJoinTheStatementList) {
  Scene s = read_x3d_xml(
      "<X3D profile='Full' version='4.0'><Scene><Group><Inline DEF='I' url='\"o.x3d\"'/>"
      "<IMPORT inlineDEF='I' importedDEF='X' AS='Y'/><EXPORT localDEF='I'/></Group>"
      "<ProtoDeclare name='P'><ProtoInterface><field name='n' type='SFNode' "
      "accessType='initializeOnly'><Group><TimeSensor DEF='C'/><ROUTE fromNode='C' "
      "fromField='isActive' toNode='C' toField='set_enabled'/></Group></field>"
      "</ProtoInterface><ProtoBody><Group/></ProtoBody></ProtoDeclare></Scene></X3D>");
  std::vector<Statement::Kind> kinds;
  for (const Statement& st : s.root) kinds.push_back(st.kind);
  EXPECT_EQ(kinds,
            (std::vector<Statement::Kind>{Statement::kNode, Statement::kImport, Statement::kExport,
                                          Statement::kProto, Statement::kRoute}));
  Scene c = read_vrml(
      "#X3D V4.0 utf8\nPROFILE Full\nGroup { children DEF I Inline { } IMPORT I.X AS Y }\n");
  ASSERT_EQ(c.root.size(), 2u);
  EXPECT_EQ(c.root[1].kind, Statement::kImport);
}

// A Script's node field and event with an IS, read from XML (which marks every MFNode
// declaration as given): the classic writers write each once, with its IS alone.
TEST(Lossless, DeclarationsWithAnIsAndNoValueOfTheirOwnAreWrittenOnce) {
  Scene s = read_x3d_xml(
      "<X3D profile='Full' version='4.0'><Scene><ProtoDeclare name='P'><ProtoInterface>"
      "<field name='k' type='MFNode' accessType='inputOutput'/><field name='ev' type='MFNode' "
      "accessType='inputOnly'/></ProtoInterface><ProtoBody><Script><field name='kids' "
      "type='MFNode' accessType='inputOutput'/><field name='e' type='MFNode' "
      "accessType='inputOnly'/><IS><connect nodeField='kids' protoField='k'/><connect "
      "nodeField='e' protoField='ev'/></IS></Script></ProtoBody></ProtoDeclare></Scene></X3D>");
  std::string wrl = write_vrml97(s);
  EXPECT_EQ(wrl.find("kids ["), std::string::npos) << wrl;
  EXPECT_EQ(wrl.find("eventIn MFNode e\n"), std::string::npos) << wrl;
  Scene back = read_vrml(wrl);
  EXPECT_TRUE(back.warnings.empty()) << ::testing::PrintToString(back.warnings);
  EXPECT_EQ(write_vrml97(back), wrl);
  expect_lossless(s, "IS declarations");
}

TEST(Lossless, OneNodeOrAListOfOneInAnUnknownFieldAreTheSame) {
  Scene s = read_vrml("#X3D V4.0 utf8\nPROFILE Full\nFooNode { one Box { } list [ Box { } ] }\n");
  expect_lossless(s, "SF and MF node values of an unknown node");
}

std::string nested_xml(int depth, const std::string& inner = "<Shape><Box/></Shape>") {
  std::string t =
      "<?xml version='1.0' encoding='UTF-8'?>\n<X3D profile='Immersive' "
      "version='4.0'>\n<Scene>\n";
  for (int i = 0; i < depth; ++i) t += "<Transform translation='0 1 0'>\n";
  t += inner + "\n";
  for (int i = 0; i < depth; ++i) t += "</Transform>\n";
  return t + "</Scene>\n</X3D>\n";
}

TEST(Lossless, XmlNestedDeeperThanTinyxml2sLimitIsRead) {
  for (int depth : {97, 98, 99, 100, 150, 200, kMaxNodeDepth - 2}) {
    SCOPED_TRACE(depth);
    Scene s = read_x3d_xml(nested_xml(depth));
    EXPECT_EQ(s.nodes.size(), static_cast<size_t>(depth + 2));
    // Lines are the file's: the innermost Shape is on line 4 + depth.
    size_t shape = s.nodes.size() - 2;
    EXPECT_EQ(s.nodes[shape].type, "Shape");
    EXPECT_EQ(s.nodes[shape].line, 4 + depth);
    EXPECT_EQ(s.nodes[shape].column, 1);
    Scene v = read_vrml(write_x3dv(s));
    EXPECT_EQ(compare_scenes(s, v), std::nullopt);
    Scene x = read_x3d_xml(write_x3d_xml(s));
    EXPECT_EQ(compare_scenes(s, x), std::nullopt);
  }
  // Everything inside a deep piece: protos, fields, IS, routes, CDATA, comments, USE.
  std::string inner =
      "<!-- a comment with <Transform> in it -->\n"
      "<ProtoDeclare name='P'><ProtoInterface><field accessType='inputOutput' name='s' "
      "type='SFVec3f' value='1 2 3'/></ProtoInterface><ProtoBody><Transform DEF='T'><IS><connect "
      "nodeField='scale' protoField='s'/></IS></Transform></ProtoBody></ProtoDeclare>\n"
      "<ProtoInstance DEF='I' name='P'><fieldValue name='s' value='4 5 6'/></ProtoInstance>\n"
      "<Script DEF='S'><field accessType='inputOnly' name='go' type='SFTime'/><![CDATA[\n"
      "ecmascript: function go(t) { if (a < b) {} }\n]]></Script>\n"
      "<Group DEF='G'/><Group USE='G'/>\n"
      "<ROUTE fromField='s' fromNode='I' toField='go' toNode='S'/>";
  Scene s = read_x3d_xml(nested_xml(kMaxNodeDepth - 10, inner));
  Scene flat = read_x3d_xml(nested_xml(3, inner));
  EXPECT_EQ(s.protos.size(), 1u);
  EXPECT_EQ(s.routes.size(), 1u);
  EXPECT_EQ(field_of(s, "Script", "sourceCode")->value.as<std::string>(),
            field_of(flat, "Script", "sourceCode")->value.as<std::string>());
  Scene back = read_x3d_xml(write_x3d_xml(s));
  EXPECT_EQ(compare_scenes(s, back), std::nullopt);
}

TEST(Lossless, DeepXmlErrorsNameTheFileLineAndLimit) {
  ReadOptions o;
  o.name = "deep.x3d";
  try {
    read_x3d_xml(nested_xml(kMaxNodeDepth + 1), o);
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("nested deeper than 256 levels"), std::string::npos)
        << e.what();
    EXPECT_EQ(e.where().file, "deep.x3d");
    EXPECT_EQ(e.where().line, 4 + kMaxNodeDepth);
  }
  // Deep and not XML that can be cut into pieces (a comment never closed): said where the
  // comment starts.
  std::string bad = nested_xml(150);
  bad.insert(bad.find("<Shape>"), "<!-- never closed");
  try {
    read_x3d_xml(bad, o);
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("deep.x3d:"), std::string::npos) << m;
    EXPECT_NE(m.find("malformed XML: a comment (<!--) not closed by '-->'"), std::string::npos)
        << m;
    EXPECT_EQ(e.where().line, 4 + 150) << m;
  }
  // Deep and malformed further in: the fault, at its line in the file.
  bad = nested_xml(150);
  bad.insert(bad.find("<Shape>"), "<Box <");
  try {
    read_x3d_xml(bad, o);
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("malformed XML: the tag <Box is not closed by '>'"), std::string::npos) << m;
    EXPECT_EQ(e.where().line, 4 + 150) << m;
  }
  // A fault inside a deep piece is reported at its line in the file.
  std::string fault = nested_xml(150, "<Shape><Box size='1 x 1'/></Shape>");
  try {
    read_x3d_xml(fault, o);
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.where().line, 4 + 150) << e.what();
    EXPECT_EQ(e.where().column, 21) << e.what();
  }
}

TEST(Lossless, FieldTypesStatementsAndCornerCasesOfTheSpec) {
  const char* text = R"(<?xml version="1.0" encoding="UTF-8"?>
<X3D profile='Interchange' version='4.0'>
<head>
  <component name='Shaders' level='1'/>
  <component name='Geospatial' level='2'/>
  <unit category='length' name='millimetres' conversionFactor='0.001'/>
  <unit category='angle' name='degrees' conversionFactor='0.017453292519943295'/>
  <meta name='title' content='Lossless &amp; "quoted" &lt;test&gt;'/>
  <meta http-equiv='refresh' content='30'/>
  <meta name='description' content='two&#10;lines' lang='en' dir='ltr'/>
</head>
<Scene>
  <WorldInfo info='"back\\slash" "quote \"in\" it" "" "&apos;single&apos;"' title='T'/>
  <Shape DEF='S'>
    <MetadataSet containerField='metadata' name='set'>
      <MetadataString name='s' value='"a" "b"'/>
      <MetadataFloat containerField='value' name='f' value='1.5 2.5'/>
      <MetadataInteger containerField='value' name='i' value='1 -2'/>
      <MetadataDouble containerField='value' name='d' value='1e-300'/>
      <MetadataBoolean containerField='value' name='b' value='true false'/>
    </MetadataSet>
    <Appearance>
      <PixelTexture image='2 2 4 0xFF0000FF 0x00FF00FF 0x0000FFFF 0xFFFFFF80'/>
      <Material diffuseColor='1 0 0' emissiveColor='0 0 0.5'/>
    </Appearance>
    <IndexedFaceSet coordIndex='0 1 2 -1' solid='false'>
      <Coordinate point='0 0 0, 1 0 0, 0 1 0'/>
    </IndexedFaceSet>
  </Shape>
  <Transform DEF='T' rotation='0 1 0 1.5708' unknownOne='5 6'>
    <Shape USE='S'/>
    <Group containerField='children'><Shape USE='S'/></Group>
  </Transform>
  <ProtoDeclare name='Thing' appinfo='app' documentation='doc'>
    <ProtoInterface>
      <field accessType='inputOutput' name='size' type='SFFloat' value='2'/>
      <field accessType='inputOnly' name='set_size' type='SFFloat'/>
      <field accessType='outputOnly' name='size_changed' type='SFFloat'/>
      <field accessType='initializeOnly' name='node' type='SFNode'><Box/></field>
      <field accessType='initializeOnly' name='none' type='SFNode'/>
      <field accessType='inputOutput' name='nodes' type='MFNode'><Box/><Sphere/></field>
      <field accessType='initializeOnly' name='img' type='SFImage' value='1 1 3 0xFF8800'/>
      <field accessType='initializeOnly' name='m' type='SFMatrix4f' value='1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1'/>
      <field accessType='initializeOnly' name='names' type='MFString' value='"x y" "z"'/>
    </ProtoInterface>
    <ProtoBody>
      <Transform DEF='Body'>
        <Group><IS><connect nodeField='children' protoField='nodes'/></IS></Group>
        <Shape><Sphere><IS><connect nodeField='radius' protoField='size'/></IS></Sphere></Shape>
      </Transform>
      <Script DEF='Code'>
        <field accessType='inputOnly' name='set_size' type='SFFloat'/>
        <field accessType='outputOnly' name='size_changed' type='SFFloat'/>
        <field accessType='initializeOnly' name='target' type='SFNode'><Group USE='Body'/></field>
        <IS><connect nodeField='set_size' protoField='set_size'/>
            <connect nodeField='size_changed' protoField='size_changed'/></IS>
<![CDATA[
ecmascript:
function set_size(v) { size_changed = v * 2; } // "quotes" & <angles>
]]>
      </Script>
      <ROUTE fromField='size_changed' fromNode='Code' toField='set_size' toNode='Code'/>
    </ProtoBody>
  </ProtoDeclare>
  <ProtoInstance DEF='A' name='Thing'>
    <fieldValue name='size' value='3'/>
    <fieldValue name='nodes'><Shape USE='S'/><Cone/></fieldValue>
    <fieldValue name='names' value='"with \"escapes\"" "&amp;"'/>
  </ProtoInstance>
  <ProtoInstance DEF='B' name='Thing' containerField='children'/>
  <TimeSensor DEF='Clock' cycleInterval='2.5' loop='true'/>
  <ScalarInterpolator DEF='Si' key='0 1' keyValue='1 2'/>
  <ROUTE fromField='fraction_changed' fromNode='Clock' toField='set_fraction' toNode='Si'/>
  <ROUTE fromField='value_changed' fromNode='Si' toField='set_size' toNode='A'/>
  <ROUTE fromField='size_changed' fromNode='A' toField='set_size' toNode='B'/>
  <Inline DEF='In' url='"other.x3d"'/>
  <IMPORT inlineDEF='In' importedDEF='Door' AS='MyDoor'/>
  <EXPORT localDEF='T' AS='Exported'/>
  <ComposedShader DEF='CS' language='GLSL'>
    <field accessType='inputOutput' name='tint' type='SFColor' value='1 0.5 0'/>
    <field accessType='inputOutput' name='tex' type='SFNode'><ImageTexture url='"a.png"'/></field>
    <ShaderPart containerField='parts' type='FRAGMENT'><![CDATA[void main() { gl_FragColor = vec4(1.0); }]]></ShaderPart>
  </ComposedShader>
  <Viewpoint description='view "one"' position='0 0 10' orientation='0 0 1 0'/>
</Scene>
</X3D>
)";
  Scene s = read_x3d_xml(text);
  expect_lossless(s, "spec corner cases");
  // what the XML writer keeps of the head
  std::string xml = write_x3d_xml(s);
  for (const char* part :
       {"<unit category='length' name='millimetres' conversionFactor='0.001'/>",
        "http-equiv='refresh'", "lang='en'", "<component name='Geospatial' level='2'/>",
        "unknownOne='5 6'", "AS='MyDoor'", "AS='Exported'", "appinfo='app'"})
    EXPECT_NE(xml.find(part), std::string::npos) << part << "\n" << xml;
}

}  // namespace
}  // namespace sx3d::x3d

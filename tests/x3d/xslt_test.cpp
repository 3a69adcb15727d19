// The XSLT sheets against the C++ paths: xsl/cml2x3d.xsl (xsltproc) and molecule_scene in
// the classic profile give the same scene (canonical compare, 0.0015 tolerance: the sheet
// computes in double and rounds half up, the C++ in float and half away from zero) on every
// CML of the shared data and on our CML (shaderx3d pdb2cml) of every PDB file;
// xsl/x3d2vrml.xsl and the C++ VRML97 writer give the same scene when both are read back.
// Contract (README.md): for CML input both use the bonds the CML states.
//
// SX3D_UPDATE_XSL=1 test_x3d --gtest_filter=Xslt.* rewrites the atom shader section of
// xsl/cml2x3d.xsl from atom_shader_sources() (after a change of shaders/atom or the SLC).
#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>

#include "base/error.h"
#include "base/io.h"
#include "chem/molecule.h"
#include "x3d/comments.h"
#include "x3d/molecule_scene.h"
#include "x3d/scene_compare.h"
#include "x3d/vrml.h"
#include "x3d/x3d_test_util.h"
#include "x3d/x3d_xml.h"

namespace sx3d::x3d {
namespace {

using testing::data_path;
using testing::run;

ReadOptions named(const std::string& name) {
  ReadOptions o;
  o.name = name;
  return o;
}

std::string sheet(const std::string& name) {
  return std::string(SHADERX3D_SOURCE_DIR) + "/xsl/" + name;
}

CompareOptions xslt_tolerance() {
  CompareOptions o;
  o.tolerance = 1.5e-3;
  return o;
}

// The inputs: every CML of the shared data, and our CML of every PDB file.
std::vector<std::string> inputs() {
  std::vector<std::string> out = testing::files_under(data_path("cml"), {".cml", ".xml"});
  for (const std::string& pdb : testing::files_under(data_path("pdb"), {".pdb", ".gz"})) {
    std::string cml = testing::temp_path(input_name_lower(pdb) + ".cml");
    std::string log;
    EXPECT_EQ(run(std::string(SHADERX3D_CLI) + " pdb2cml " + pdb + " -o " + cml, &log), 0) << log;
    out.push_back(cml);
  }
  return out;
}

std::string xsltproc(const std::string& xsl, const std::string& in, const std::string& params,
                     const std::string& out, std::string* log) {
  int rc = run("xsltproc --nonet --novalid " + params + " -o " + out + " " + xsl + " " + in, log);
  return rc == 0 ? read_input(out) : std::string();
}

// Replaces the text between <![CDATA[ and ]]> of the variable `name` in the sheet.
void update_shader(std::string& xsl, const std::string& name, const std::string& code) {
  std::string open = "<xsl:variable name=\"" + name + "\"><![CDATA[";
  size_t a = xsl.find(open);
  ASSERT_NE(a, std::string::npos);
  a += open.size();
  size_t b = xsl.find("]]></xsl:variable>", a);
  ASSERT_NE(b, std::string::npos);
  xsl.replace(a, b - a, code);
}

TEST(Xslt, SheetCarriesTheLibrarysAtomShader) {
  std::string xsl = read_input(sheet("cml2x3d.xsl"));
  std::string updated = xsl;
  update_shader(updated, "vertexShader", std::string(atom_vertex_shader()));
  update_shader(updated, "fragmentShader", std::string(atom_fragment_shader()));
  if (updated != xsl && std::getenv("SX3D_UPDATE_XSL")) {
    write_output(sheet("cml2x3d.xsl"), updated);
    xsl = updated;
  }
  EXPECT_EQ(updated, xsl) << "xsl/cml2x3d.xsl has another atom shader than the SLC gives: run "
                             "SX3D_UPDATE_XSL=1 test_x3d --gtest_filter=Xslt.*";
}

TEST(Xslt, VdwTableIsTheElementTable) {
  std::string xsl = read_input(sheet("cml2x3d.xsl"));
  size_t a = xsl.find("<xsl:variable name=\"vdw\" select=\"'|");
  ASSERT_NE(a, std::string::npos);
  a = xsl.find('|', a);
  std::string table = xsl.substr(a, xsl.find('\'', a) - a);
  int checked = 0;
  for (int id = 0; id < 256; ++id) {
    const chem::ElementInfo& e = chem::element_info(static_cast<chem::ElementId>(id));
    if (id > 0 && std::string_view(e.symbol) == "X") break;  // past the table
    std::string sym = e.symbol;
    for (char& c : sym) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    size_t at = table.find("|" + sym + ":");
    ASSERT_NE(at, std::string::npos) << sym;
    float v = std::stof(table.substr(at + sym.size() + 2));
    EXPECT_FLOAT_EQ(v, e.vdw_radius) << sym;
    ++checked;
  }
  EXPECT_GE(checked, 119);
}

TEST(Xslt, Cml2x3dGivesTheScenesOfTheCppPath) {
  int compared = 0, refused = 0;
  for (const std::string& path : inputs()) {
    std::string bytes = read_input(path);
    chem::Molecule mol = chem::read_molecule(bytes, input_name_lower(path));
    bool array_form = bytes.find("atomArray atomID=") != std::string::npos;
    std::vector<Style> styles = {Style::kBallAndStick};
    if (mol.atoms.size() < 2000) styles = {Style::kBallAndStick, Style::kSpacefill, Style::kSticks};
    for (Style style : styles) {
      MoleculeSceneOptions o;
      o.profile = Profile::kClassic;
      o.style = style;
      std::string name = input_name_lower(path);
      std::string log;
      std::string text = xsltproc(
          sheet("cml2x3d.xsl"), path,
          "--stringparam name " + name + " --stringparam style " + std::string(style_name(style)),
          testing::temp_path("xslt.x3d"), &log);
      if (array_form) {  // documented: the sheet refuses the array form with a message
        EXPECT_TRUE(text.empty());
        EXPECT_NE(log.find("array form"), std::string::npos) << log;
        ++refused;
        continue;
      }
      ASSERT_FALSE(text.empty()) << path << ": " << log;
      Scene from_xslt = read_x3d_xml(text, named(name + " (xslt)"));
      Scene from_cpp = molecule_scene(mol, o);
      auto diff = compare_scenes(from_cpp, from_xslt, xslt_tolerance());
      EXPECT_FALSE(diff) << path << " " << style_name(style) << ": " << *diff;
      if (style == Style::kBallAndStick) {
        EXPECT_EQ(testing::validate_x3d(text, "xslt_valid.x3d"), "") << path;
      }
      ++compared;
    }
  }
  EXPECT_GE(compared, 15 + 8);  // the CML files and the PDB files
  EXPECT_EQ(refused, 3);        // cs2a.cml, in three styles
}

TEST(Xslt, X3d2vrmlGivesTheScenesOfTheVrml97Writer) {
  int compared = 0;
  for (const std::string& path : inputs()) {
    std::string bytes = read_input(path);
    chem::Molecule mol = chem::read_molecule(bytes, input_name_lower(path));
    if (mol.atoms.size() > 1000) continue;  // the sheet groups children in quadratic time
    MoleculeSceneOptions o;
    o.profile = Profile::kClassic;
    Scene scene = molecule_scene(mol, o);
    std::string x3d = testing::temp_path("x3d2vrml_in.x3d");
    write_output(x3d, write_x3d_xml(scene));
    std::string log;
    std::string wrl =
        xsltproc(sheet("x3d2vrml.xsl"), x3d, "", testing::temp_path("xslt.wrl"), &log);
    ASSERT_FALSE(wrl.empty()) << path << ": " << log;
    ASSERT_EQ(wrl.rfind("#VRML V2.0 utf8", 0), 0u);
    Scene from_xslt = read_vrml(wrl, named(input_name_lower(path) + " (xslt).wrl"));
    Scene from_cpp = read_vrml(write_vrml97(scene), named(input_name_lower(path) + ".wrl"));
    auto diff = compare_scenes(from_cpp, from_xslt);
    EXPECT_FALSE(diff) << path << ": " << *diff;
    ++compared;
  }
  EXPECT_GE(compared, 18);  // 15 CML files, 1CRN, 304D, 1ORC
}

// An X3D text through both x3d2vrml paths, each read back: the sheet's VRML97 (empty when
// xsltproc failed; log says why) and the C++ writer's.
struct BothPaths {
  std::string wrl, log;
  Scene from_xslt, from_cpp;
};
BothPaths x3d2vrml_both_ways(const std::string& name, const std::string& x3d_text) {
  BothPaths out;
  std::string x3d = testing::temp_path("x3d2vrml_" + name + ".x3d");
  write_output(x3d, x3d_text);
  out.wrl = xsltproc(sheet("x3d2vrml.xsl"), x3d, "", testing::temp_path("xslt_" + name + ".wrl"),
                     &out.log);
  if (out.wrl.empty()) return out;
  out.from_xslt = read_vrml(out.wrl);
  out.from_cpp = read_vrml(write_vrml97(read_x3d_xml(x3d_text)));
  return out;
}

// X3D 4.0's class, id and style are no VRML97 fields (both paths leave them out); FontStyle's
// own style is one (both keep it).
TEST(Xslt, X3d2vrmlLeavesOutHtmlFieldsAsTheWriterDoes) {
  BothPaths both = x3d2vrml_both_ways(
      "html",
      "<X3D profile='Immersive' version='4.0'><Scene><Transform class='c1' id='t1' "
      "style='color: red'><Shape><Text string='\"a\"'><FontStyle style='BOLD'/></Text>"
      "</Shape></Transform></Scene></X3D>");
  ASSERT_FALSE(both.wrl.empty()) << both.log;
  const std::string& wrl = both.wrl;
  const Scene& from_xslt = both.from_xslt;
  EXPECT_EQ(wrl.find("class"), std::string::npos) << wrl;
  EXPECT_EQ(wrl.find("color: red"), std::string::npos) << wrl;
  EXPECT_TRUE(from_xslt.warnings.empty());
  auto diff = compare_scenes(both.from_cpp, from_xslt);
  EXPECT_FALSE(diff) << *diff;
  const Node* font = nullptr;
  for (const Node& n : from_xslt.nodes)
    if (n.type == "FontStyle") font = &n;
  ASSERT_NE(font, nullptr);
  ASSERT_NE(font->find("style"), nullptr);
  EXPECT_EQ(font->find("style")->value.as<std::string>()[0], "BOLD");
}

// Comments: both paths write them as '#' lines in the same places (head, statements, nodes,
// prototypes), so both read back to the same comments.
TEST(Xslt, X3d2vrmlKeepsCommentsAsTheWriterDoes) {
  BothPaths both = x3d2vrml_both_ways(
      "comments",
      "<?xml version='1.0'?>\n<!-- made by hand -->\n<X3D profile='Immersive' "
      "version='4.0'><!-- before head --><head><meta name='title' content='t'/>"
      "<!-- head --></head><Scene>"
      "<!-- first\n   two lines --><!-- second --><ProtoDeclare name='P'><ProtoInterface>"
      "<!-- iface --><field accessType='inputOutput' name='c' type='SFColor' "
      "value='1 0 0'/></ProtoInterface><ProtoBody><!-- body --><Material><IS><connect "
      "nodeField='diffuseColor' protoField='c'/></IS></Material></ProtoBody>"
      "</ProtoDeclare><ProtoDeclare name='Q'><ProtoInterface><field accessType='inputOutput' "
      "name='kids' type='MFNode'/></ProtoInterface><ProtoBody><Group/></ProtoBody>"
      "</ProtoDeclare><Transform><!-- in it --><Shape><!-- shape --><Box/></Shape>"
      "<!-- between --><Group/><!-- end of it --></Transform><ProtoInstance name='Q'><!-- i0 -->"
      "<fieldValue name='kids'><Group/><!-- between kids --><Group/><!-- i1 --></fieldValue>"
      "</ProtoInstance><!-- last --></Scene></X3D>\n<!-- after the root -->\n");
  ASSERT_FALSE(both.wrl.empty()) << both.log;
  // The meta line, 4 of the head, 3 statements, the body's: the VRML97 reader has no head.
  EXPECT_EQ(both.from_cpp.comments.size(), 9u);
  EXPECT_EQ(both.from_cpp.comments[4], "after the root");
  auto diff = compare_scenes(both.from_cpp, both.from_xslt);
  EXPECT_FALSE(diff) << *diff << "\n" << both.wrl;
  // The comments between children are in place (compare_scenes looks at places too).
  int placed = 0;
  for (const Node& n : both.from_xslt.nodes)
    for (int place : comment_places(n)) placed += place > 0;
  EXPECT_EQ(placed, 4);  // between, end of it, between kids, i1 (the instance's end)
}

}  // namespace
}  // namespace sx3d::x3d

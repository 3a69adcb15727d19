// The general X3D path without GL: the real chemistry X3D files (another converter's, years
// old) flatten into one instanced batch per atom prototype, with as many instances as the file
// has ProtoInstances of it (counted here from the text); transforms, LOD, Switch, Billboard.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <regex>

#include "base/io.h"
#include "render/scene_flatten.h"
#include "x3d/x3d_xml.h"

namespace sx3d::render {
namespace {

std::string data_file(const std::string& rel) {
  return read_input(std::string(SHADERX3D_DATA_DIR) + "/" + rel);
}

x3d::Scene parse(const std::string& text, const std::string& name = "test.x3d") {
  x3d::ReadOptions o;
  o.name = name;
  return x3d::read_x3d_xml(text, o);
}

std::string wrap(const std::string& body) {
  return "<?xml version='1.0'?><X3D profile='Immersive' version='3.3'><Scene>" + body +
         "</Scene></X3D>";
}

TEST(SceneFlatten, ChemistryFilesBatchAtomsByPrototype) {
  for (const char* file :
       {"Caffeine.x3d", "Histamine.x3d", "Cholesterol.x3d", "Oxytocin.x3d", "Cortisone.x3d"}) {
    std::string text = data_file(std::string("x3d/chemistry/") + file);
    x3d::Scene scene = parse(text, file);
    FlatScene flat = flatten_scene(scene);
    // ProtoInstances per prototype name, counted from the text.
    std::map<std::string, size_t> expected;
    std::regex instance("<ProtoInstance[^>]*name='([A-Za-z]+)'");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), instance);
         it != std::sregex_iterator(); ++it)
      ++expected[(*it)[1]];
    ASSERT_GT(expected["Carbon"], 0u) << file;
    // Each atom prototype body has one Sphere shape (plus a Text label, drawn as glyph quads):
    // the sphere batches' instance counts are exactly the per-element instance counts.
    std::multiset<size_t> sphere_batches, wanted;
    size_t labels = 0;
    for (const Batch& b : flat.batches) {
      const Mesh& m = flat.meshes[size_t(b.mesh)];
      if (m.text_font >= 0)
        labels += b.matrices.size();
      else if (m.primitive == Mesh::kTriangles)
        sphere_batches.insert(b.matrices.size());
    }
    EXPECT_GT(labels, 0u) << file;
    for (auto& [name, n] : expected)
      if (name != "line" && name != "Bond" && name != "bond") wanted.insert(n);
    EXPECT_EQ(sphere_batches, wanted) << file;
    EXPECT_GT(flat.radius(), 1.0f) << file;
    EXPECT_FALSE(flat.lights.empty()) << file;  // the files have a PointLight
  }
}

TEST(SceneFlatten, TransformStackAndDefUse) {
  x3d::Scene scene = parse(
      wrap("<Transform translation='1 2 3' rotation='0 0 1 1.5707963' scale='2 2 2'>"
           "  <Transform translation='1 0 0'><Shape DEF='S'><Box size='1 1 1'/></Shape></Transform>"
           "</Transform>"
           "<Transform translation='-5 0 0'><Shape USE='S'/></Transform>"));
  FlatScene flat = flatten_scene(scene);
  ASSERT_EQ(flat.batches.size(), 1u);  // USE shares geometry and appearance: one batch
  ASSERT_EQ(flat.batches[0].matrices.size(), 2u);
  glm::vec3 p0 = glm::vec3(flat.batches[0].matrices[0] * glm::vec4(0, 0, 0, 1));
  // (1,0,0) scaled by 2, turned 90° about z, moved by (1,2,3): (1, 4, 3).
  EXPECT_NEAR(p0.x, 1.0f, 1e-4f);
  EXPECT_NEAR(p0.y, 4.0f, 1e-4f);
  EXPECT_NEAR(p0.z, 3.0f, 1e-4f);
  glm::vec3 p1 = glm::vec3(flat.batches[0].matrices[1] * glm::vec4(0, 0, 0, 1));
  EXPECT_NEAR(p1.x, -5.0f, 1e-5f);
  EXPECT_EQ(flat.shapes, 2u);
}

TEST(SceneFlatten, SwitchLodBillboardViewpointBackground) {
  x3d::Scene scene = parse(
      wrap("<Background skyColor='0.1 0.2 0.3'/>"
           "<Viewpoint position='0 0 20' description='front'/>"
           "<NavigationInfo headlight='false'/>"
           "<Switch whichChoice='1'><Shape><Sphere/></Shape><Shape><Box/></Shape></Switch>"
           "<LOD range='10'><Shape><Cone/></Shape><Shape><Cylinder/></Shape></LOD>"
           "<Billboard axisOfRotation='0 1 0'><Shape><Sphere radius='0.5'/></Shape></Billboard>"));
  FlatScene flat = flatten_scene(scene);
  ASSERT_TRUE(flat.background.has_value());
  EXPECT_FLOAT_EQ(flat.background->z, 0.3f);
  ASSERT_TRUE(flat.viewpoint.has_value());
  EXPECT_FLOAT_EQ(flat.viewpoint->position.z, 20.0f);
  EXPECT_EQ(flat.viewpoint->description, "front");
  EXPECT_FALSE(flat.headlight);
  // Switch: only the Box; LOD: both levels, tagged; Billboard: one batch tagged.
  ASSERT_EQ(flat.lods.size(), 1u);
  ASSERT_EQ(flat.billboards.size(), 1u);
  int lod_batches = 0, billboard_batches = 0, plain = 0;
  for (const Batch& b : flat.batches) {
    if (b.lod >= 0)
      ++lod_batches;
    else if (b.billboard >= 0)
      ++billboard_batches;
    else
      ++plain;
  }
  EXPECT_EQ(plain, 1);
  EXPECT_EQ(lod_batches, 2);
  EXPECT_EQ(billboard_batches, 1);
  EXPECT_EQ(lod_level(5.0f, flat.lods[0].range, 2), 0);
  EXPECT_EQ(lod_level(15.0f, flat.lods[0].range, 2), 1);
  EXPECT_EQ(lod_level(15.0f, flat.lods[0].range, 1), 0);
}

TEST(SceneFlatten, IndexedFaceSetTriangulatesWithNormalsAndColours) {
  x3d::Scene scene = parse(
      wrap("<Shape><IndexedFaceSet coordIndex='0 1 2 3 -1' colorPerVertex='false' colorIndex='0'>"
           "<Coordinate point='0 0 0 1 0 0 1 1 0 0 1 0'/><Color color='1 0 0'/></IndexedFaceSet>"
           "</Shape>"
           "<Shape><IndexedLineSet coordIndex='0 1 2 -1'><Coordinate point='0 0 0 1 0 0 1 1 0'/>"
           "</IndexedLineSet></Shape>"));
  FlatScene flat = flatten_scene(scene);
  ASSERT_EQ(flat.meshes.size(), 2u);
  const Mesh& quad = flat.meshes[0];
  EXPECT_EQ(quad.vertex_count(), 6u);  // two triangles
  for (size_t i = 0; i < quad.vertex_count(); ++i) {
    EXPECT_FLOAT_EQ(quad.normals[i * 3 + 2], 1.0f);  // counter-clockwise in xy: +z
    EXPECT_FLOAT_EQ(quad.colors[i * 4], 1.0f);
    EXPECT_FLOAT_EQ(quad.colors[i * 4 + 1], 0.0f);
  }
  const Mesh& lines = flat.meshes[1];
  EXPECT_EQ(lines.primitive, Mesh::kLines);
  EXPECT_EQ(lines.vertex_count(), 4u);  // two segments
}

TEST(SceneFlatten, ComposedShaderFieldsBecomeUniforms) {
  x3d::Scene scene = parse(wrap(
      "<Shape><Appearance><ComposedShader language='GLSL'>"
      "<field name='phongN' type='SFFloat' accessType='inputOutput' value='40'/>"
      "<field name='baseColor' type='SFColor' accessType='inputOutput' value='1 0 0'/>"
      "<ShaderPart type='VERTEX'><![CDATA[#version 300 es\nvoid main(){gl_Position=vec4(0.0);}]]>"
      "</ShaderPart>"
      "<ShaderPart type='FRAGMENT'><![CDATA[#version 300 es\nprecision mediump float;\nout vec4 c;"
      "\nvoid main(){c=vec4(1.0);}]]></ShaderPart>"
      "</ComposedShader></Appearance><Sphere/></Shape>"));
  FlatScene flat = flatten_scene(scene);
  ASSERT_EQ(flat.shaders.size(), 1u);
  const ShaderDesc& s = flat.shaders[0];
  EXPECT_NE(s.vertex.find("gl_Position"), std::string::npos);
  EXPECT_NE(s.fragment.find("out vec4 c"), std::string::npos);
  ASSERT_EQ(s.uniforms.size(), 2u);
  EXPECT_EQ(s.uniforms[0].name, "phongN");
  EXPECT_EQ(s.uniforms[0].floats, std::vector<float>{40});
  EXPECT_EQ(s.uniforms[1].floats, (std::vector<float>{1, 0, 0}));
  EXPECT_EQ(flat.appearances[size_t(flat.batches[0].appearance)].shader, 0);
}

TEST(SceneFlatten, TransformMatrixFollowsTheX3dOrder) {
  glm::vec3 t(1, 2, 3), c(0.5f, 0, 0), s(2, 3, 4);
  glm::vec4 r(0, 1, 0, 0.3f), so(1, 0, 0, 0.2f);
  glm::mat4 I(1.0f);
  glm::mat4 sr = glm::rotate(I, so.w, glm::vec3(so));
  glm::mat4 expected = glm::translate(I, t) * glm::translate(I, c) *
                       glm::rotate(I, r.w, glm::vec3(r)) * sr * glm::scale(I, s) *
                       glm::inverse(sr) * glm::translate(I, -c);
  glm::mat4 got = transform_matrix(t, r, s, so, c);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(got[i][j], expected[i][j], 1e-5f);
}

TEST(SceneFlatten, BillboardTurnsTowardsTheViewer) {
  glm::mat4 r = billboard_rotation({3, 0, 0}, {0, 1, 0}, {0, 1, 0});
  glm::vec3 z = glm::vec3(r * glm::vec4(0, 0, 1, 0));
  EXPECT_NEAR(z.x, 1.0f, 1e-5f);
  glm::mat4 screen = billboard_rotation({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
  glm::vec3 y = glm::vec3(screen * glm::vec4(0, 1, 0, 0));
  EXPECT_NEAR(y.y, 1.0f, 1e-5f);
}

}  // namespace
}  // namespace sx3d::render

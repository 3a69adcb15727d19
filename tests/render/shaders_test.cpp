// Every GLSL program the renderer compiles is accepted by glslang (the Khronos reference
// front end) as GLSL ES 3.00, and so is the instancing rewrite of the library's atom shader.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "base/io.h"
#include "render/molecule_shaders.h"
#include "render/scene_flatten.h"
#include "render/scene_shaders.h"
#include "slc/validate/validate.h"

namespace sx3d::render {
namespace {

// Runs glslangValidator on the source; returns its output, empty when accepted.
std::string glslang(const std::string& source, const char* stage) {
  // Per process: ctest runs these tests in parallel, and unseeded rand() repeats its names.
  auto dir =
      std::filesystem::temp_directory_path() / ("sx3d_render_glsl_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  auto file = dir / (std::string("shader_") + std::to_string(std::rand()) + "." + stage);
  std::ofstream(file) << source;
  std::string cmd = "glslangValidator " + file.string() + " 2>&1";
  std::string out;
  FILE* pipe = popen(cmd.c_str(), "r");
  char buf[512];
  while (pipe && fgets(buf, sizeof buf, pipe)) out += buf;
  int rc = pipe ? pclose(pipe) : -1;
  std::filesystem::remove(file);
  return rc == 0 ? std::string() : out + "\n--- source ---\n" + source;
}

TEST(Shaders, MoleculeProgramsAreValidGlslEs300) {
  EXPECT_EQ(glslang(shaders::kSphereVertex, "vert"), "");
  EXPECT_EQ(glslang(shaders::kSphereFragment, "frag"), "");
  EXPECT_EQ(glslang(shaders::kCylinderVertex, "vert"), "");
  EXPECT_EQ(glslang(shaders::kCylinderFragment, "frag"), "");
  EXPECT_EQ(glslang(shaders::kLineVertex, "vert"), "");
  EXPECT_EQ(glslang(shaders::kPointVertex, "vert"), "");
  EXPECT_EQ(glslang(shaders::kFlatFragment, "frag"), "");
  EXPECT_EQ(glslang(shaders::kPointFragment, "frag"), "");
  EXPECT_EQ(glslang(shaders::kMeshVertex, "vert"), "");
  EXPECT_EQ(glslang(shaders::kMeshFragment, "frag"), "");
  EXPECT_EQ(glslang(shaders::kMeshPickFragment, "frag"), "");
  // The mesh stages meet through their varyings: linked, as WebGL will.
  for (const char* fragment : {shaders::kMeshFragment, shaders::kMeshPickFragment}) {
    slc::ValidationResult r =
        slc::validate_program(shaders::kMeshVertex, fragment, slc::Language::kGlslEs300);
    EXPECT_TRUE(r.ok) << r.log;
  }
}

TEST(Shaders, SceneProgramsAreValidGlslEs300) {
  EXPECT_EQ(glslang(shaders::kPhongVertex, "vert"), "");
  EXPECT_EQ(glslang(shaders::kPhongFragment, "frag"), "");
  EXPECT_EQ(glslang(shaders::kGouraudVertex, "vert"), "");
  EXPECT_EQ(glslang(shaders::kGouraudFragment, "frag"), "");
  EXPECT_EQ(glslang(shaders::kSphereImpostorVertex, "vert"), "");
  EXPECT_EQ(glslang(shaders::kSphereImpostorFragment, "frag"), "");
}

TEST(Shaders, TheBrokenShaderIsRejected) {
  // The check itself can fail.
  EXPECT_NE(glslang("#version 300 es\nvoid main() { undefined_thing = 1.0; }\n", "vert"), "");
}

TEST(Shaders, InstancingRewriteOfTheAtomShaderCompiles) {
  std::string vert = read_input(std::string(SHADERX3D_SOURCE_DIR) + "/shaders/atom/atom.vert");
  std::string rewritten = instance_vertex_shader(vert);
  EXPECT_EQ(rewritten.find("uniform mat4 x3d_ModelViewMatrix"), std::string::npos);
  EXPECT_NE(rewritten.find("sx3d_InstanceMatrix"), std::string::npos);
  EXPECT_EQ(glslang(rewritten, "vert"), "");
  // A GLSL ES 1.00 shader keeps its dialect.
  std::string es1 =
      "uniform mat4 x3d_ModelViewMatrix;\nuniform mat4 x3d_ProjectionMatrix;\n"
      "attribute vec4 x3d_Vertex;\nvoid main() { gl_Position = x3d_ProjectionMatrix * "
      "x3d_ModelViewMatrix * x3d_Vertex; }\n";
  EXPECT_EQ(glslang(instance_vertex_shader(es1), "vert"), "");
}

// The instanced profile's vertex stage is written for X_ITE, which hands it the instance
// transform as the attribute x3d_InstanceMatrix; ours has it in x3d_ModelViewMatrix already.
TEST(Shaders, InstancingRewriteOfAnXIteInstancedShaderCompilesWithoutTheAttribute) {
  std::string vert = read_input(std::string(SHADERX3D_SOURCE_DIR) + "/src/x3d/atom_instanced.vert");
  ASSERT_NE(vert.find("in mat4 x3d_InstanceMatrix;"), std::string::npos);
  std::string rewritten = instance_vertex_shader(vert);
  EXPECT_EQ(rewritten.find("in mat4 x3d_InstanceMatrix;"), std::string::npos);
  EXPECT_NE(rewritten.find("#define x3d_InstanceMatrix mat4(1.0)"), std::string::npos);
  EXPECT_EQ(glslang(rewritten, "vert"), "");
}

}  // namespace
}  // namespace sx3d::render

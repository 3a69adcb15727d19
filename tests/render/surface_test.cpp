// The surface-function contract (render/surface_program.h): every library shader, in each of
// its three languages, becomes a sphere and a cylinder impostor program that glslang links
// with the built-in vertex stages; what a surface may not read is refused at its line.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "base/io.h"
#include "render/molecule_shaders.h"
#include "render/surface_program.h"
#include "slc/validate/validate.h"

namespace sx3d::render {
namespace {

slc::Language language_of(const LibrarySource& s) {
  return *slc::parse_language(s.language);
}

TEST(Surface, EveryLibraryShaderLinksOnSpheresCylindersAndMeshes) {
  ASSERT_GE(library_shaders().size(), 12u);
  for (const LibraryShader& shader : library_shaders()) {
    for (const LibrarySource& source : shader.fragment) {
      SCOPED_TRACE(std::string(shader.name) + " (" + source.language + ")");
      slc::SurfaceResult r = convert_surface_shader(source.text, language_of(source), source.entry);
      ASSERT_TRUE(r.ok) << r.first_error();
      slc::ValidationResult sphere = slc::validate_program(
          shaders::kSphereVertex, sphere_surface_fragment(r.code), slc::Language::kGlslEs300);
      EXPECT_TRUE(sphere.ok) << sphere.log << "\n" << sphere_surface_fragment(r.code);
      slc::ValidationResult cylinder = slc::validate_program(
          shaders::kCylinderVertex, cylinder_surface_fragment(r.code), slc::Language::kGlslEs300);
      EXPECT_TRUE(cylinder.ok) << cylinder.log << "\n" << cylinder_surface_fragment(r.code);
      slc::ValidationResult mesh = slc::validate_program(
          shaders::kMeshVertex, mesh_surface_fragment(r.code), slc::Language::kGlslEs300);
      EXPECT_TRUE(mesh.ok) << mesh.log << "\n" << mesh_surface_fragment(r.code);
    }
  }
}

// The manifest is the one list of a shader's uniforms: every language's stage declares
// exactly those.
TEST(Surface, UniformsAreTheManifests) {
  for (const LibraryShader& shader : library_shaders()) {
    std::set<std::string> manifest;
    for (const ManifestUniform& u : shader.uniforms) manifest.insert(u.name);
    for (const LibrarySource& source : shader.fragment) {
      SCOPED_TRACE(std::string(shader.name) + " (" + source.language + ")");
      slc::SurfaceResult r = convert_surface_shader(source.text, language_of(source), source.entry);
      ASSERT_TRUE(r.ok) << r.first_error();
      std::set<std::string> declared;
      for (const slc::UniformInfo& u : r.uniforms) declared.insert(u.name);
      EXPECT_EQ(declared, manifest);
    }
  }
}

std::string error_of(const char* source, slc::Language language) {
  slc::SurfaceResult r = convert_surface_shader(source, language);
  EXPECT_FALSE(r.ok);
  return r.first_error();
}

TEST(Surface, InputsAnImpostorCannotGiveAreRefusedAtTheirLine) {
  EXPECT_EQ(error_of("#version 300 es\nprecision highp float;\nin vec3 vNormal;\n"
                     "in vec4 vColor;\nout vec4 c;\nvoid main() { c = vColor; }\n",
                     slc::Language::kGlsl)
                .substr(0, 48),
            "4:9: input vColor is not one a surface is given;");
  // Cg: the entry parameter's line, under its semantic's name.
  std::string cg = error_of(
      "float4 main(float3 n : TEXCOORD1,\n            float4 c : COLOR0) : COLOR {\n"
      "  return c;\n}\n",
      slc::Language::kCg);
  EXPECT_EQ(cg.substr(0, 4), "2:20") << cg;
  EXPECT_NE(cg.find("input COLOR0"), std::string::npos) << cg;
  EXPECT_NE(cg.find("vNormal or TEXCOORD1 (eye-space normal)"), std::string::npos) << cg;
}

TEST(Surface, OtherBadStagesSayWhy) {
  EXPECT_NE(error_of("#version 300 es\nprecision highp float;\nout vec4 a;\nout vec4 b;\n"
                     "void main() { a = b = vec4(1.0); }\n",
                     slc::Language::kGlsl)
                .find("a second output"),
            std::string::npos);
  EXPECT_NE(
      error_of("float4 f(float4 c : COLOR0) : COLOR { return c;", slc::Language::kCg).find("1:"),
      std::string::npos);
  EXPECT_NE(error_of("#version 300 es\nprecision highp float;\nuniform vec3 x3d_ModelViewMatrix;\n"
                     "out vec4 c;\nvoid main() { c = vec4(x3d_ModelViewMatrix, 1.0); }\n",
                     slc::Language::kGlsl)
                .find("the host gives float4x4"),
            std::string::npos);
}

// A shader's own names that are the host's move out of its way, and early returns still
// hand back the colour.
TEST(Surface, HostNamesAndEarlyReturns) {
  const char* source =
      "#version 300 es\nprecision highp float;\nin vec3 vNormal;\nout vec4 fragColor;\n"
      "float depthOf(vec3 p) { return p.z; }\n"
      "void main() {\n  fragColor = vec4(depthOf(vNormal));\n  if (vNormal.x > 0.0) return;\n"
      "  fragColor = vec4(1.0);\n}\n";
  slc::SurfaceResult r = convert_surface_shader(source, slc::Language::kGlsl);
  ASSERT_TRUE(r.ok) << r.first_error();
  EXPECT_NE(r.code.find("sx3d_surface_depthOf"), std::string::npos) << r.code;
  EXPECT_NE(r.code.find("return sx3d_surface_fragColor;"), std::string::npos) << r.code;
  slc::ValidationResult v = slc::validate_program(
      shaders::kSphereVertex, sphere_surface_fragment(r.code), slc::Language::kGlslEs300);
  EXPECT_TRUE(v.ok) << v.log << sphere_surface_fragment(r.code);
}

// The link check above can fail: a surface uniform that the vertex stage declares otherwise
// (the built-in per-class arrays) does not link.
TEST(Surface, LinkCheckCatchesAUniformBothStagesDeclare) {
  slc::SurfaceResult r = convert_surface_shader(
      "#version 300 es\nprecision highp float;\nuniform float sx3d_Ka;\nout vec4 c;\n"
      "void main() { c = vec4(sx3d_Ka); }\n",
      slc::Language::kGlsl);
  ASSERT_TRUE(r.ok) << r.first_error();
  EXPECT_FALSE(slc::validate_program(shaders::kSphereVertex, sphere_surface_fragment(r.code),
                                     slc::Language::kGlslEs300)
                   .ok);
}

// The examples of shaders/README.md, one per language, are what they say: shaders that shade
// atoms.
TEST(Surface, TheReadmesExamplesShadeAtoms) {
  std::string readme = read_input(std::string(SHADERX3D_SOURCE_DIR) + "/shaders/README.md");
  const std::pair<const char*, slc::Language> fences[] = {{"```glsl\n", slc::Language::kGlsl},
                                                          {"```c\n", slc::Language::kCg},
                                                          {"```hlsl\n", slc::Language::kHlsl}};
  for (const auto& [fence, language] : fences) {
    size_t at = readme.find(fence);
    ASSERT_NE(at, std::string::npos) << fence;
    at += std::string(fence).size();
    std::string code = readme.substr(at, readme.find("```", at) - at);
    slc::SurfaceResult r = convert_surface_shader(code, language);
    ASSERT_TRUE(r.ok) << fence << r.first_error();
    ASSERT_EQ(r.uniforms.size(), 1u);
    EXPECT_EQ(r.uniforms[0].name, "tintColor");
    EXPECT_TRUE(slc::validate_program(shaders::kSphereVertex, sphere_surface_fragment(r.code),
                                      slc::Language::kGlslEs300)
                    .ok);
  }
}

}  // namespace
}  // namespace sx3d::render

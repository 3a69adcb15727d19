// Bad input gives an error with its line and column and says what is wrong; nothing throws
// out of convert().
#include <gtest/gtest.h>

#include "slc_test_util.h"

namespace {

using sx3d::slc::Language;
using sx3d::slc::Stage;

void expect_error(const std::string& src, Language from, const std::string& where,
                  const std::string& what, Stage stage = Stage::kFragment) {
  auto r = sx3d::slc::convert(src, from, Language::kGlslEs300, stage, {});
  ASSERT_FALSE(r.ok) << src << "\n" << r.code;
  std::string e = r.first_error();
  EXPECT_EQ(e.substr(0, where.size() + 1), where + ":") << e;
  EXPECT_NE(e.find(what), std::string::npos) << e;
}

TEST(Errors, MalformedInputHasLineAndColumn) {
  expect_error("float4 main() : COLOR {\n  float x = 1\n  return x;\n}\n", Language::kCg, "3:3",
               "expected ';'");
  expect_error("void main() {\n  gl_FragColor = vec4(1.0;\n}\n", Language::kGlsl, "2:26",
               "expected ')'");
  expect_error("float4 main() : COLOR { return y; }", Language::kHlsl, "1:32",
               "undeclared identifier 'y'");
  expect_error("/* never closed\nvoid main() {}", Language::kGlsl, "1:1",
               "unterminated /* comment");
  expect_error("#if 1\nvoid main() {}\n", Language::kGlsl, "1:1", "#if without #endif");
  expect_error("#include \"common.cg\"\nfloat4 main() : COLOR { return 1; }", Language::kCg, "1:2",
               "#include \"common.cg\" is not supported without an include resolver");
  expect_error("float4 main() : COLOR { foo4 v; return v; }", Language::kCg, "1:25", "foo4");
  expect_error("void main() { vec3 v = vec3(1.0); gl_FragColor = v.xyzq; }", Language::kGlsl,
               "1:51", "bad swizzle");
  expect_error("#error stop here\n", Language::kGlsl, "1:2", "#error stop here");
}

TEST(Errors, UnsupportedConstructsAreNamed) {
  expect_error("float4 main(float2 uv : TEXCOORD0) : COLOR {\n  return noise(uv);\n}\n",
               Language::kCg, "2:10", "'noise' has no equivalent");
  expect_error("float4 main(float x : TEXCOORD0) : COLOR {\n  float e; return frexp(x, e);\n}\n",
               Language::kHlsl, "2:19", "frexp has no GLSL");
  expect_error("float4 main(float4 x : TEXCOORD0) : COLOR { return mix(x, x, 0.5); }",
               Language::kHlsl, "1:52", "'mix' is GLSL");
  expect_error("void main() { gl_FragColor = vec4(saturate(0.5)); }", Language::kGlsl, "1:35",
               "'saturate' (a Cg/HLSL name");
  expect_error("void main() { gl_Position = vec4(dFdx(1.0)); }", Language::kGlsl, "1:34",
               "dFdx is not available in a vertex shader", Stage::kVertex);
  sx3d::slc::Options o;
  o.entry = "ps";
  auto r = sx3d::slc::convert("float4 f() : COLOR { return 1; }", Language::kHlsl,
                              Language::kGlslEs300, Stage::kFragment, o);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.first_error().find("entry function 'ps' not found"), std::string::npos);
}

TEST(Errors, BadXmlHasItsLine) {
  auto r = sx3d::slc::convert("<shader dialect=\"cg\" stage=\"vertex\">\n<oops/>\n</shader>",
                              Language::kXml, Language::kGlslEs300, Stage::kVertex, {});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.first_error().rfind("2:", 0), 0u) << r.first_error();
  auto broken =
      sx3d::slc::convert("<shader>\n<global>\n", Language::kXml, Language::kCg, Stage::kVertex, {});
  EXPECT_FALSE(broken.ok);
}

TEST(Preprocessor, MacrosAndConditionals) {
  const char* src =
      "#define SCALE(x) ((x) * 2.0)\n"
      "#define LEVEL 3\n"
      "#if defined(LEVEL) && LEVEL > 2 && !defined(NOPE)\n"
      "#define COLOR vec4(SCALE(0.25), 0.0, 0.0, 1.0)\n"
      "#elif LEVEL == 2\n"
      "#define COLOR vec4(0.0)\n"
      "#else\n"
      "#error unreachable\n"
      "#endif\n"
      "#ifdef GL_ES\n"
      "precision mediump float;\n"
      "#endif\n"
      "#define CAT(a, b) a##b\n"
      "void main() { float CAT(my, Value) = 1.0; gl_FragColor = COLOR * myValue; }\n";
  auto r = sx3d::slc::convert(src, Language::kGlsl, Language::kGlslEs300, Stage::kFragment, {});
  ASSERT_TRUE(r.ok) << slc_test::errors_of(r);
  EXPECT_NE(r.code.find("vec4(0.25 * 2.0, 0.0, 0.0, 1.0)"), std::string::npos) << r.code;
  EXPECT_NE(r.code.find("float myValue = 1.0;"), std::string::npos) << r.code;
  sx3d::slc::Options o;
  o.defines = {"LEVEL=2"};
  const char* src2 =
      "#ifndef LEVEL\n#error none\n#endif\n#if LEVEL == 2\nvoid main() { gl_FragColor = vec4(0.5); "
      "}\n#endif\n";
  EXPECT_TRUE(
      sx3d::slc::convert(src2, Language::kGlsl, Language::kGlslEs300, Stage::kFragment, o).ok);
  o.include_resolver = [](std::string_view name) -> std::optional<std::string> {
    if (name == "lib.cg") return std::string("float twice(float x) { return 2 * x; }\n");
    return std::nullopt;
  };
  auto inc =
      sx3d::slc::convert("#include \"lib.cg\"\nfloat4 main() : COLOR { return twice(0.25); }",
                         Language::kCg, Language::kGlslEs300, Stage::kFragment, o);
  EXPECT_TRUE(inc.ok) << slc_test::errors_of(inc);
  EXPECT_NE(inc.code.find("float twice(float x)"), std::string::npos) << inc.code;
}

TEST(EffectFiles, TechniquesAndSamplerStatesAreSkippedWithANote) {
  const char* src =
      "texture tex;\n"
      "sampler2D s = sampler_state { Texture = <tex>; MinFilter = Linear; };\n"
      "float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }\n"
      "technique T { pass P { PixelShader = compile ps_2_0 PS(); } }\n";
  auto r = sx3d::slc::convert(src, Language::kHlsl, Language::kGlslEs300, Stage::kFragment, {});
  ASSERT_TRUE(r.ok) << slc_test::errors_of(r);
  int notes = 0;
  for (const auto& d : r.diagnostics) {
    notes += d.severity == sx3d::slc::Diagnostic::Severity::kNote &&
             (d.message.find("technique") != std::string::npos ||
              d.message.find("sampler_state") != std::string::npos);
  }
  EXPECT_EQ(notes, 2);
  EXPECT_NE(r.code.find("uniform sampler2D s;"), std::string::npos) << r.code;
}

}  // namespace

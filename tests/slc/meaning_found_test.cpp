// Conversion bugs that the pixel test (tests/browser/slc_meaning.test.js) found, each with
// its small example: what the output must say, and that glslang accepts it.
#include <gtest/gtest.h>

#include "slc/validate/validate.h"
#include "slc_test_util.h"

namespace {

using sx3d::slc::Language;
using sx3d::slc::Stage;

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// GLSL before 1.30 (ES 1.00, 1.10, 1.20) has no layout, smooth, noperspective, buffer,
// memory or precise qualifiers: they are names there (vec4 shade(vec4 layout) was "expected
// '(', found '.'"), renamed in GLSL ES 3.00, where they are keywords. In 1.30+ and ES 3.00
// they stay qualifiers.
TEST(MeaningFound, NewerQualifierWordsAreNamesInOldGlsl) {
  std::string src =
      "precision mediump float;\nvarying vec2 uv;\nuniform float sample;\n"
      "float buffer = 0.5;\n"
      "vec4 shade(vec4 layout) { float smooth = sample; layout.yx = layout.xy * smooth;\n"
      "  return layout; }\n"
      "void main() { float precise = buffer; float noperspective = 1.0;\n"
      "  gl_FragColor = shade(vec4(uv, 0.0, 1.0)) * precise * noperspective; }\n";
  for (const char* version : {"", "#version 100\n", "#version 120\n"}) {
    sx3d::slc::Options o;
    o.banner = false;
    auto r = sx3d::slc::convert(std::string(version) + src, Language::kGlsl, Language::kGlslEs300,
                                Stage::kFragment, o);
    ASSERT_TRUE(r.ok) << slc_test::errors_of(r) << version;
    EXPECT_TRUE(has(r.code,
                    "vec4 shade(vec4 layout_)\n{\n  float smooth_ = sample_;\n"
                    "  layout_.yx = layout_.xy * smooth_;\n  return layout_;"))
        << r.code;
    EXPECT_TRUE(has(r.code, "float buffer_ = 0.5;")) << r.code;
    EXPECT_TRUE(has(r.code, "  float precise_ = buffer_;")) << r.code;
    auto v = sx3d::slc::validate(r.code, Language::kGlslEs300, Stage::kFragment);
    EXPECT_TRUE(v.ok) << v.log << "\n" << r.code;
  }
  // ES 3.00 keeps them as qualifiers.
  sx3d::slc::Options o;
  o.banner = false;
  auto r = sx3d::slc::convert(
      "#version 300 es\nprecision highp float;\nlayout(location = 0) out vec4 c;\n"
      "smooth in vec2 uv;\nvoid main() { c = vec4(uv, 0.0, 1.0); }\n",
      Language::kGlsl, Language::kGlslEs300, Stage::kFragment, o);
  ASSERT_TRUE(r.ok) << slc_test::errors_of(r);
  EXPECT_TRUE(has(r.code, "layout(location = 0) out vec4 c;")) << r.code;
}

// Found beside the pixel test's swizzle-store case: a matrix element swizzle (m._11_12), a
// part of a matrix row (n[1].xy) or a whole row (n[2]) passed to an out / inout parameter
// became vec2(m[0][0], m[1][0]) / transpose(n)[1].xy, no l-values ("Non-L-value cannot be
// passed for 'out' or 'inout' parameters"). The call goes through a temporary, stored back.
TEST(MeaningFound, MatrixPartsAsOutArguments) {
  std::string src =
      "void g(inout float2 c) { c *= 2; }\n"
      "void r(out float3 k) { k = float3(1, 2, 3); }\n"
      "void h(out float k) { k = 3; }\n"
      "float4 main(float2 uv : TEXCOORD0) : COLOR {\n"
      "  float4x4 m = 1;\n"
      "  g(m._11_12);\n"
      "  float3x3 n = 0;\n"
      "  g(n[1].xy);\n"
      "  r(n[2]);\n"
      "  h(m._44);\n"
      "  float4 v = float4(uv, 0, 0);\n"
      "  g(v.wz);\n"
      "  return float4(m._11 + m._12, n._21 + n._22, n._31 + m._44, v.z);\n}\n";
  for (Language to : {Language::kGlslEs300, Language::kGlsl120}) {
    sx3d::slc::Options o;
    o.banner = false;
    o.entry = "main";
    auto r = sx3d::slc::convert(src, Language::kHlsl, to, Stage::kFragment, o);
    ASSERT_TRUE(r.ok) << slc_test::errors_of(r);
    EXPECT_TRUE(has(r.code,
                    "  {\n    vec2 slc_arg0 = vec2(m[0][0], m[1][0]);\n    g(slc_arg0);\n"
                    "    slc_set_mat4_0001(m, slc_arg0);\n  }\n"))
        << r.code;
    EXPECT_TRUE(has(r.code,
                    "    vec2 slc_arg1 = transpose(n)[1].xy;\n    g(slc_arg1);\n"
                    "    slc_set_part_mat3_xy(n, 1, slc_arg1);\n"))
        << r.code;
    EXPECT_TRUE(has(r.code, "    r(slc_arg2);\n    slc_set_row_mat3(n, 2, slc_arg2);\n")) << r.code;
    EXPECT_TRUE(has(r.code, "  h(m[3][3]);\n")) << r.code;
    EXPECT_TRUE(has(r.code, "  g(v.wz);\n")) << r.code;
    auto v = sx3d::slc::validate(r.code, to, Stage::kFragment);
    EXPECT_TRUE(v.ok) << v.log << "\n" << r.code;
  }
}

}  // namespace

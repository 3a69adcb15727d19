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

}  // namespace

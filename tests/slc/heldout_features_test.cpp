// Constructs met in real shaders outside the corpus (XNA / FX Composer effect files, RetroArch
// Cg shaders): small sources written for these tests, each converted to every target.
#include <gtest/gtest.h>

#include "slc/validate/validate.h"
#include "slc_test_util.h"

namespace {

using sx3d::slc::Language;
using sx3d::slc::Stage;

// Converts to `to` and, for GLSL ES / HLSL, asks glslang to accept the result.
std::string convert_ok(const std::string& src, Language from, Language to, Stage stage,
                       const std::string& entry) {
  sx3d::slc::Options o;
  o.banner = false;
  o.entry = entry;
  auto r = sx3d::slc::convert(src, from, to, stage, o);
  EXPECT_TRUE(r.ok) << slc_test::errors_of(r) << src;
  if (!r.ok) return "";
  if (to == Language::kGlslEs300 || to == Language::kHlsl) {
    auto v = sx3d::slc::validate(r.code, to, stage, r.entry);
    EXPECT_TRUE(v.ok) << v.log << "\n" << r.code;
  }
  return r.code;
}

// HLSL: a tangent frame built row by row (m[0] = T; m[1] = B; m[2] = N;), in a local and in
// an output struct's float3x3. GLSL keeps the matrix transposed, where a row is no l-value.
TEST(HeldOutFeatures, AssignmentToAMatrixRow) {
  std::string src =
      "float4x4 World;\n"
      "struct VSOut { float4 pos : POSITION; float3x3 tbn : TEXCOORD1; };\n"
      "VSOut vs(float4 p : POSITION, float3 n : NORMAL, float3 t : TANGENT) {\n"
      "  VSOut o;\n"
      "  float3x3 m;\n"
      "  m[0] = mul(t, (float3x3)World);\n"
      "  m[1] = cross(n, t);\n"
      "  m[2] = n;\n"
      "  m[1] += 0.5;\n"
      "  o.tbn[0] = m[0];\n"
      "  o.tbn[1] = m[1];\n"
      "  o.tbn[2] = m[2];\n"
      "  o.pos = mul(p, World) + float4(mul(m, n), 0);\n"
      "  return o;\n}\n";
  std::string es = convert_ok(src, Language::kHlsl, Language::kGlslEs300, Stage::kVertex, "vs");
  EXPECT_NE(es.find("slc_set_row_mat3(m, 0, "), std::string::npos) << es;
  EXPECT_NE(es.find("slc_set_row_mat3(m, 1, transpose(m)[1] + "), std::string::npos) << es;
  EXPECT_NE(es.find("  m[2][i] = v[2];"), std::string::npos) << es;
  EXPECT_EQ(es.find("transpose(m)[0] ="), std::string::npos) << es;
  convert_ok(src, Language::kHlsl, Language::kHlsl, Stage::kVertex, "vs");
  convert_ok(src, Language::kHlsl, Language::kGlsl120, Stage::kVertex, "vs");
  // GLSL to HLSL: m[i] = v writes a column, which is a row of the HLSL matrix.
  std::string glsl =
      "attribute vec3 n;\n"
      "void main() { mat3 m = mat3(1.0); m[1] = n; gl_Position = vec4(m * n, 1.0); }\n";
  std::string h = convert_ok(glsl, Language::kGlsl, Language::kHlsl, Stage::kVertex, "");
  EXPECT_NE(h.find("slc_set_row_float3x3(m, 1, "), std::string::npos) << h;
}

// FX Composer effect files: string description = "..."; beside annotated parameters and a
// technique with an asm pixel shader.
TEST(HeldOutFeatures, EffectFileStringGlobals) {
  std::string src =
      "string description = \"Parallax\" \" mapping\";\n"
      "string Category = \"Effects\\\\Bump\";\n"
      "float amount < string UIName = \"Amount\"; float UIMin = 0.0; > = 0.03f;\n"
      "sampler s = sampler_state { MinFilter = Linear; };\n"
      "float4 ps(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv) * amount; }\n"
      "technique T { pass P0 { PixelShader = asm { ps_1_1 tex t0 mov r0, t0 }; } }\n"
      "technique T2 { pass P0 { PixelShader = compile ps_2_0 ps(); } }\n";
  for (Language to : {Language::kGlslEs300, Language::kGlsl120, Language::kCg, Language::kHlsl}) {
    std::string out = convert_ok(src, Language::kHlsl, to, Stage::kFragment, "ps");
    EXPECT_EQ(out.find("description"), std::string::npos) << out;
  }
}

// Cg to HLSL: a struct constructor needs a helper, declared after the struct (which follows a
// function here), and a Cg function called line (an HLSL keyword) is renamed.
TEST(HeldOutFeatures, CgStructConstructorAndHlslKeywordToHlsl) {
  std::string src =
      "float3 line(float y, sampler2D s) { return tex2D(s, float2(0.5, y)).rgb; }\n"
      "struct coords { float2 uv; float k; };\n"
      "void main_vertex(float4 p : POSITION, float2 tex : TEXCOORD0,\n"
      "                 uniform float4x4 modelViewProj, out float4 op : POSITION,\n"
      "                 out coords c) {\n"
      "  op = mul(modelViewProj, p);\n"
      "  c = coords(tex, tex.x * 2.0);\n}\n"
      "float4 main_fragment(in coords c, uniform sampler2D s : TEXUNIT0) : COLOR {\n"
      "  return float4(line(c.uv.y, s) * c.k, 1.0);\n}\n";
  std::string v = convert_ok(src, Language::kCg, Language::kHlsl, Stage::kVertex, "main_vertex");
  size_t s = v.find("struct coords");
  size_t h = v.find("coords slc_make_coords(");
  ASSERT_NE(s, std::string::npos) << v;
  ASSERT_NE(h, std::string::npos) << v;
  EXPECT_LT(s, h) << v;
  std::string f =
      convert_ok(src, Language::kCg, Language::kHlsl, Stage::kFragment, "main_fragment");
  EXPECT_NE(f.find("float3 line_(float y"), std::string::npos) << f;
  EXPECT_NE(f.find("line_(c.uv.y, s)"), std::string::npos) << f;
  convert_ok(src, Language::kCg, Language::kGlslEs300, Stage::kFragment, "main_fragment");
}

// GLSL 1.x vertex shaders that write gl_ClipVertex (user clip planes) or gl_BackColor: Cg and
// HLSL have no such output, so the writes go to a local and a warning says so.
TEST(HeldOutFeatures, GlslClipVertexAndBackColorToCgAndHlsl) {
  std::string src =
      "void main() {\n"
      "  gl_Position = ftransform();\n"
      "  gl_FrontColor = gl_Color;\n"
      "  gl_BackColor = gl_Color * 0.5;\n"
      "  gl_ClipVertex = gl_ModelViewMatrix * gl_Vertex;\n}\n";
  for (Language to : {Language::kCg, Language::kHlsl}) {
    sx3d::slc::Options o;
    auto r = sx3d::slc::convert(src, Language::kGlsl, to, Stage::kVertex, o);
    ASSERT_TRUE(r.ok) << slc_test::errors_of(r);
    EXPECT_NE(r.code.find("static float4 slc_ClipVertex;"), std::string::npos) << r.code;
    EXPECT_EQ(r.code.find("uniform float4 gl_ClipVertex"), std::string::npos) << r.code;
    EXPECT_NE(slc_test::errors_of(r).find("gl_ClipVertex has no"), std::string::npos)
        << slc_test::errors_of(r);
  }
  convert_ok(src, Language::kGlsl, Language::kHlsl, Stage::kVertex, "");
  convert_ok(src, Language::kGlsl, Language::kGlslEs300, Stage::kVertex, "");
}

// XNA-style post effects: tex2Dlod / tex2Dbias on a sampler2D in HLSL output; glslang reads
// the HLSL in its DX9 mode, else it rejects them ("unhandled DX9 texture LoD dimension").
TEST(HeldOutFeatures, HlslOutputWithTex2DlodValidates) {
  std::string src =
      "sampler BaseSampler : register(s1);\n"
      "float4 ps(float2 uv : TEXCOORD0) : COLOR0 {\n"
      "  float4 c = tex2Dlod(BaseSampler, float4(uv, 0, 2));\n"
      "  c += tex2Dbias(BaseSampler, float4(uv, 0, -1));\n"
      "  return c;\n}\n";
  std::string h = convert_ok(src, Language::kHlsl, Language::kHlsl, Stage::kFragment, "ps");
  EXPECT_NE(h.find("tex2Dlod(BaseSampler"), std::string::npos) << h;
  convert_ok(src, Language::kHlsl, Language::kGlslEs300, Stage::kFragment, "ps");
}

}  // namespace

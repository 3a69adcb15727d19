// Golden tests for the rows of the dissertation's mapping tables (chapter 3, Appendix B), in
// each direction. The expected text is what each table row says the other language writes.
#include <gtest/gtest.h>

#include "slc_test_util.h"

namespace {

using sx3d::slc::Language;
using sx3d::slc::Stage;

std::string convert_ok(const std::string& src, Language from, Language to, Stage stage) {
  sx3d::slc::Options o;
  o.bind_x3d = false;
  o.banner = false;
  auto r = sx3d::slc::convert(src, from, to, stage, o);
  EXPECT_TRUE(r.ok) << slc_test::errors_of(r) << src;
  return r.code;
}

struct Row {
  const char* cg;    // a Cg/HLSL fragment-stage declaration or expression
  const char* glsl;  // what GLSL writes for it
};

// Table 3-2 / 3-4 / B1: basic types (Cg/HLSL -> GLSL and back).
TEST(MappingTables, BasicTypes) {
  const Row rows[] = {{"float", "float"},     {"float2", "vec2"},    {"float3", "vec3"},
                      {"float4", "vec4"},     {"int", "int"},        {"bool", "bool"},
                      {"int3", "ivec3"},      {"bool2", "bvec2"},    {"float3x3", "mat3"},
                      {"float4x4", "mat4"},   {"float2x2", "mat2"},  {"half", "float"},
                      {"half3", "vec3"},      {"fixed4", "vec4"},    {"double", "float"},
                      {"float3x4", "mat4x3"}, {"float4x3", "mat3x4"}};
  for (const Row& r : rows) {
    std::string cg =
        std::string("uniform ") + r.cg + " u;\nfloat4 main() : COLOR { u; return 1; }\n";
    std::string glsl = convert_ok(cg, Language::kCg, Language::kGlslEs300, Stage::kFragment);
    EXPECT_NE(glsl.find(std::string("uniform ") + r.glsl + " u;"), std::string::npos)
        << r.cg << "\n"
        << glsl;
    // And back: GLSL's type becomes the Cg type (half/fixed/double come back as float).
    std::string src = std::string("#version 300 es\nprecision highp float;\nuniform ") + r.glsl +
                      " u;\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
    std::string back = convert_ok(src, Language::kGlsl, Language::kCg, Stage::kFragment);
    std::string want = r.cg;
    if (want.rfind("half", 0) == 0 || want.rfind("fixed", 0) == 0)
      want = "float" + want.substr(want.find_first_of("1234") == std::string::npos
                                       ? want.size()
                                       : want.find_first_of("1234"));
    if (want == "double") want = "float";
    EXPECT_NE(back.find("uniform " + want + " u;"), std::string::npos) << r.glsl << "\n" << back;
  }
}

// Table 3-5: samplers.
TEST(MappingTables, Samplers) {
  struct SamplerRow {
    const char* cg;
    const char* glsl;
    const char* lookup;
  };
  const SamplerRow rows[] = {{"sampler2D", "sampler2D", "tex2D(s, float2(0.5, 0.5))"},
                             {"sampler3D", "sampler3D", "tex3D(s, float3(0.5, 0.5, 0.5))"},
                             {"samplerCUBE", "samplerCube", "texCUBE(s, float3(0, 0, 1))"}};
  for (const SamplerRow& r : rows) {
    std::string cg = std::string("uniform ") + r.cg + " s;\nfloat4 main() : COLOR { return " +
                     r.lookup + "; }\n";
    std::string glsl = convert_ok(cg, Language::kCg, Language::kGlsl120, Stage::kFragment);
    EXPECT_NE(glsl.find(std::string("uniform ") + r.glsl + " s;"), std::string::npos) << glsl;
  }
  // sampler1D has no GLSL ES equivalent: a 2D texture one texel high.
  std::string es = convert_ok(
      "float4 main(float t : TEXCOORD0, uniform sampler1D ramp) : COLOR { return tex1D(ramp, t); }",
      Language::kCg, Language::kGlslEs300, Stage::kFragment);
  EXPECT_NE(es.find("texture(ramp, vec2(t, 0.5))"), std::string::npos) << es;
  // GLSL sampler2DShadow <- Cg's depth-compare tex2D on sampler2D.
  std::string shadow = convert_ok(
      "float4 main(float3 c : TEXCOORD0, uniform sampler2D sm) : COLOR { return tex2D(sm, c); }",
      Language::kCg, Language::kGlslEs300, Stage::kFragment);
  EXPECT_NE(shadow.find("sampler2DShadow sm"), std::string::npos) << shadow;
}

// Table 3-6 / B3: qualifiers. Cg varying parameters <-> GLSL in/out (varying/attribute).
TEST(MappingTables, Qualifiers) {
  std::string cg =
      "void main(float4 p : POSITION, float2 uv : TEXCOORD0, out float4 op : POSITION,\n"
      "          out float2 ouv : TEXCOORD0, uniform float4x4 m, const uniform float k) {\n"
      "  op = mul(m, p) * k; ouv = uv; }\n";
  std::string es = convert_ok(cg, Language::kCg, Language::kGlslEs300, Stage::kVertex);
  EXPECT_NE(es.find("uniform mat4 m;"), std::string::npos) << es;
  EXPECT_NE(es.find("out vec4 v_TEXCOORD0;"), std::string::npos) << es;
  EXPECT_NE(
      es.find("in vec4 gl_MultiTexCoord0") == std::string::npos ? es.find("x3d_TexCoord0") : 0,
      std::string::npos)
      << es;
  std::string legacy = convert_ok(cg, Language::kCg, Language::kGlsl120, Stage::kVertex);
  EXPECT_NE(legacy.find("varying vec4 v_TEXCOORD0;"), std::string::npos) << legacy;
  // GLSL varying -> Cg out parameter with a semantic; uniform stays uniform.
  std::string glsl =
      "uniform float k;\nvarying vec2 uv;\nvoid main() { uv = vec2(k); gl_Position = gl_Vertex; "
      "}\n";
  std::string back = convert_ok(glsl, Language::kGlsl, Language::kCg, Stage::kVertex);
  EXPECT_NE(back.find("uniform float k;"), std::string::npos) << back;
  EXPECT_NE(back.find("out float2 uv_out : TEXCOORD0"), std::string::npos) << back;
  EXPECT_NE(back.find("in float4 Vertex_in : POSITION"), std::string::npos) << back;
  EXPECT_NE(back.find("out float4 Position_out : POSITION"), std::string::npos) << back;
}

// Table 3-7 / B4: the transformation matrices. GLSL's gl_ matrices are Cg uniforms of the
// same name, and the GLSL ES output binds them to X_ITE's names.
TEST(MappingTables, TransformationMatrices) {
  std::string glsl =
      "void main() { gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex + gl_ModelViewMatrix * "
      "vec4(gl_NormalMatrix * gl_Normal, 0.0); }\n";
  std::string cg = convert_ok(glsl, Language::kGlsl, Language::kCg, Stage::kVertex);
  EXPECT_NE(cg.find("uniform float4x4 gl_ModelViewProjectionMatrix;"), std::string::npos) << cg;
  EXPECT_NE(cg.find("uniform float4x4 gl_ModelViewMatrix;"), std::string::npos) << cg;
  EXPECT_NE(cg.find("uniform float3x3 gl_NormalMatrix;"), std::string::npos) << cg;
  EXPECT_NE(cg.find("mul(gl_ModelViewProjectionMatrix, Vertex)"), std::string::npos) << cg;
  sx3d::slc::Options o;
  o.banner = false;
  auto es = sx3d::slc::convert(cg, Language::kCg, Language::kGlslEs300, Stage::kVertex, o);
  ASSERT_TRUE(es.ok) << slc_test::errors_of(es);
  EXPECT_NE(es.code.find("x3d_ProjectionMatrix * x3d_ModelViewMatrix"), std::string::npos)
      << es.code;
  EXPECT_NE(es.code.find("uniform mat3 x3d_NormalMatrix;"), std::string::npos) << es.code;
  // The dissertation's Cg names, through the default binding table.
  auto bound = sx3d::slc::convert(
      "void main(float4 p : POSITION, out float4 o : POSITION, uniform float4x4 "
      "modelViewProjection) { o = mul(modelViewProjection, p); }",
      Language::kCg, Language::kGlslEs300, Stage::kVertex, o);
  ASSERT_TRUE(bound.ok);
  EXPECT_NE(bound.code.find("x3d_ProjectionMatrix * x3d_ModelViewMatrix * "), std::string::npos)
      << bound.code;
  // --bind overrides.
  o.bindings = {{"modelViewProjection", "x3d_ProjectionMatrix"}};
  auto user = sx3d::slc::convert(
      "void main(float4 p : POSITION, out float4 o : POSITION, uniform float4x4 "
      "modelViewProjection) { o = mul(modelViewProjection, p); }",
      Language::kCg, Language::kGlslEs300, Stage::kVertex, o);
  ASSERT_TRUE(user.ok);
  EXPECT_NE(user.code.find("uniform mat4 x3d_ProjectionMatrix;"), std::string::npos) << user.code;
  EXPECT_EQ(user.code.find("x3d_ModelViewMatrix"), std::string::npos) << user.code;
}

// Table 3-8 / B5: semantics <-> GLSL built-in attributes and variables.
TEST(MappingTables, Semantics) {
  struct SemanticRow {
    const char* semantic;
    const char* legacy;  // GLSL 1.20 built-in
    const char* es;      // GLSL ES 3.00 (X_ITE) name
  };
  const SemanticRow rows[] = {{"POSITION", "gl_Vertex", "x3d_Vertex"},
                              {"NORMAL", "gl_Normal", "x3d_Normal"},
                              {"COLOR", "gl_Color", "x3d_Color"},
                              {"COLOR0", "gl_Color", "x3d_Color"},
                              {"COLOR1", "gl_SecondaryColor", "x3d_SecondaryColor"},
                              {"TEXCOORD0", "gl_MultiTexCoord0", "x3d_TexCoord0"},
                              {"TEXCOORD1", "gl_MultiTexCoord1", "x3d_TexCoord1"},
                              {"TEXCOORD3", "gl_MultiTexCoord3", "x3d_TexCoord3"},
                              {"TEXCOORD7", "gl_MultiTexCoord7", "x3d_TexCoord7"}};
  for (const SemanticRow& r : rows) {
    std::string cg = std::string("void main(float4 a : ") + r.semantic +
                     ", out float4 o : POSITION) { o = a; }\n";
    std::string legacy = convert_ok(cg, Language::kCg, Language::kGlsl120, Stage::kVertex);
    EXPECT_NE(legacy.find(r.legacy), std::string::npos) << r.semantic << "\n" << legacy;
    EXPECT_NE(legacy.find("gl_Position = "), std::string::npos) << legacy;
    std::string es = convert_ok(cg, Language::kCg, Language::kGlslEs300, Stage::kVertex);
    EXPECT_NE(es.find(std::string("in vec")), std::string::npos);
    EXPECT_NE(es.find(r.es), std::string::npos) << r.semantic << "\n" << es;
    // And back: the GLSL built-in gets the semantic.
    std::string glsl = std::string("void main() { gl_Position = ") + r.legacy +
                       (std::string(r.legacy) == "gl_Normal" ? ".xyzz" : "") + "; }\n";
    std::string back = convert_ok(glsl, Language::kGlsl, Language::kHlsl, Stage::kVertex);
    std::string sem = r.semantic;
    if (sem == "COLOR") sem = "COLOR0";
    EXPECT_NE(back.find(": " + sem), std::string::npos) << r.legacy << "\n" << back;
  }
  // Fragment output COLOR -> the one fragment output; gl_FragColor in 1.20.
  std::string fs = "float4 main() : COLOR { return float4(1, 0, 0, 1); }";
  EXPECT_NE(convert_ok(fs, Language::kCg, Language::kGlslEs300, Stage::kFragment)
                .find("out vec4 fragColor;"),
            std::string::npos);
  EXPECT_NE(
      convert_ok(fs, Language::kCg, Language::kGlsl120, Stage::kFragment).find("gl_FragColor = "),
      std::string::npos);
}

// B2: operators. mul() <-> *, and the matrix conventions behind it.
TEST(MappingTables, Operators) {
  std::string cg =
      "float4 main(float4 v : TEXCOORD0, uniform float4x4 M, uniform float4x4 N) : COLOR {\n"
      "  return mul(M, v) + mul(v, M) + mul(mul(M, N), v) + (M * N)[0]; }\n";
  std::string es = convert_ok(cg, Language::kCg, Language::kGlslEs300, Stage::kFragment);
  EXPECT_NE(es.find("M * v + v * M + M * N * v"), std::string::npos) << es;
  EXPECT_NE(es.find("transpose(matrixCompMult(M, N))[0]"), std::string::npos) << es;
  std::string glsl =
      "#version 300 es\nprecision highp float;\nuniform mat4 M;\nin vec4 v;\nout vec4 c;\nvoid "
      "main() { c = M * v + v * M; }\n";
  std::string back = convert_ok(glsl, Language::kGlsl, Language::kHlsl, Stage::kFragment);
  EXPECT_NE(back.find("mul(M, v) + mul(v, M)"), std::string::npos) << back;
  // HLSL's row-major constructor against GLSL's column-major one.
  std::string ctor =
      convert_ok("float4 main() : COLOR { float2x2 m = float2x2(1, 2, 3, 4); return m[0].xyxy; }",
                 Language::kHlsl, Language::kGlslEs300, Stage::kFragment);
  EXPECT_NE(ctor.find("mat2(1.0, 3.0, 2.0, 4.0)"), std::string::npos) << ctor;
  EXPECT_NE(ctor.find("transpose(m)[0].xyxy"), std::string::npos) << ctor;
}

// B5: functions, in each direction.
TEST(MappingTables, Functions) {
  struct FnRow {
    const char* cg;
    const char* glsl;
  };
  const FnRow rows[] = {
      {"frac(x)", "fract(x)"},
      {"lerp(x, y, 0.5)", "mix(x, y, 0.5)"},
      {"rsqrt(x)", "inversesqrt(x)"},
      {"ddx(x)", "dFdx(x)"},
      {"ddy(x)", "dFdy(x)"},
      {"atan2(y, x)", "atan(y, x)"},
      {"saturate(x)", "clamp(x, 0.0, 1.0)"},
      {"normalize(x)", "normalize(x)"},
      {"dot(x, y)", "dot(x, y)"},
      {"reflect(x, y)", "reflect(x, y)"},
      {"smoothstep(0.0, 1.0, x)", "smoothstep(0.0, 1.0, x)"},
      {"step(y, x)", "step(y, x)"},
      {"clamp(x, 0.0, 1.0)", "clamp(x, 0.0, 1.0)"},
      {"max(x, 0)", "max(x, 0.0)"},
      {"tex2D(s, x.xy)", "texture(s, x.xy)"},
      {"tex2Dproj(s, float4(x, 1))", "textureProj(s, vec4(x, 1.0))"},
      {"tex2Dlod(s, float4(x.xy, 0, 2))", "textureLod(s, x.xy, 2.0)"},
      {"tex2Dbias(s, float4(x.xy, 0, 1))", "texture(s, x.xy, 1.0)"},
  };
  for (const FnRow& r : rows) {
    std::string cg = std::string(
                         "float4 main(float3 x : TEXCOORD0, float3 y : TEXCOORD1, uniform "
                         "sampler2D s) : COLOR {\n  float3 r = ") +
                     r.cg + ";\n  return float4(r, 1);\n}\n";
    std::string es = convert_ok(cg, Language::kCg, Language::kGlslEs300, Stage::kFragment);
    EXPECT_NE(es.find(r.glsl), std::string::npos) << r.cg << "\n" << es;
  }
  const FnRow back_rows[] = {{"frac(x)", "fract(x)"},
                             {"lerp(x, y, 0.5)", "mix(x, y, 0.5)"},
                             {"rsqrt(x)", "inversesqrt(x)"},
                             {"ddx(x)", "dFdx(x)"},
                             {"atan2(y, x)", "atan(y, x)"},
                             {"tex2D(s, x.xy)", "texture(s, x.xy)"},
                             {"tex2D(s, x.xy)", "texture2D(s, x.xy)"}};
  for (const FnRow& r : back_rows) {
    std::string glsl =
        std::string(
            "uniform sampler2D s;\nvarying vec3 x;\nvarying vec3 y;\nvoid main() { vec3 r = ") +
        r.glsl + "; gl_FragColor = vec4(r, 1.0); }\n";
    std::string cg = convert_ok(glsl, Language::kGlsl, Language::kCg, Stage::kFragment);
    EXPECT_NE(cg.find(r.cg), std::string::npos) << r.glsl << "\n" << cg;
  }
  // Sign rules differ: fmod (truncates) and mod (floors) get exact expressions.
  std::string fm = convert_ok("float4 main(float4 x : TEXCOORD0) : COLOR { return fmod(x, 2); }",
                              Language::kHlsl, Language::kGlslEs300, Stage::kFragment);
  EXPECT_NE(fm.find("x - y * trunc(x / y)"), std::string::npos) << fm;
  std::string md = convert_ok("varying vec4 x;\nvoid main() { gl_FragColor = mod(x, 2.0); }",
                              Language::kGlsl, Language::kHlsl, Stage::kFragment);
  EXPECT_NE(md.find("x - y * floor(x / y)"), std::string::npos) << md;
  // lit() expanded, clip() becomes discard.
  std::string lit = convert_ok(
      "float4 main(float2 a : TEXCOORD0) : COLOR { clip(a.x); return lit(a.x, a.y, 8); }",
      Language::kCg, Language::kGlslEs300, Stage::kFragment);
  EXPECT_NE(lit.find("pow(n_dot_h, m)"), std::string::npos) << lit;
  EXPECT_NE(lit.find("discard;"), std::string::npos) << lit;
}

// Statements keep their shape; HLSL's [unroll]/[branch] survive into HLSL only.
TEST(MappingTables, Statements) {
  std::string hlsl =
      "float4 main(float2 uv : TEXCOORD0) : COLOR {\n"
      "  float4 c = 0;\n"
      "  [unroll] for (int i = 0; i < 4; i++) { if (i == 2) continue; c += i; }\n"
      "  int k = 0;\n"
      "  while (k < 3) k++;\n"
      "  do { k--; } while (k > 0);\n"
      "  [branch] if (uv.x > 0.5) c = 1; else c = 2;\n"
      "  return c;\n}\n";
  std::string es = convert_ok(hlsl, Language::kHlsl, Language::kGlslEs300, Stage::kFragment);
  for (const char* s : {"for (int i = 0; i < 4; i++)", "continue;", "while (k < 3)", "do {",
                        "} while (k > 0);", "else"}) {
    EXPECT_NE(es.find(s), std::string::npos) << s << "\n" << es;
  }
  EXPECT_EQ(es.find("[unroll]"), std::string::npos);
  std::string back = convert_ok(hlsl, Language::kHlsl, Language::kHlsl, Stage::kFragment);
  EXPECT_NE(back.find("[unroll]"), std::string::npos) << back;
  EXPECT_NE(back.find("[branch]"), std::string::npos) << back;
}

}  // namespace

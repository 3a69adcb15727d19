// Constructs met in real Cg / DX9 HLSL / GLSL 1.x shaders outside the corpus (Panda3D,
// Irrlicht, effect files, OGRE wiki skinning): each converts to GLSL ES 3.00 that glslang
// accepts, in the form the comment says. Small sources written for these tests.
#include <gtest/gtest.h>

#include "slc/validate/validate.h"
#include "slc_test_util.h"

namespace {

using sx3d::slc::Language;
using sx3d::slc::Stage;

std::string to_es(const std::string& src, Language from, Stage stage, const std::string& entry) {
  sx3d::slc::Options o;
  o.banner = false;
  o.entry = entry;
  auto r = sx3d::slc::convert(src, from, Language::kGlslEs300, stage, o);
  EXPECT_TRUE(r.ok) << slc_test::errors_of(r) << src;
  if (!r.ok) return "";
  auto v = sx3d::slc::validate(r.code, Language::kGlslEs300, stage);
  EXPECT_TRUE(v.ok) << v.log << "\n" << r.code;
  return r.code;
}

// HLSL: a && b and a || b on bool vectors work per component (float4 < float4 gives a bool4).
TEST(RealFeatures, VectorLogicalOperators) {
  std::string src =
      "float4 k;\n"
      "float4 main(float2 uv : TEXCOORD0) : COLOR0 {\n"
      "  float4 d = float4(uv, uv);\n"
      "  float r = d > 0.25 && d < k ? 1 : 0;\n"
      "  bool4 o = d < 0.1 || d > k;\n"
      "  bool2 x = bool2(true, false) ^^ (uv > 0.5);\n"
      "  return r + (any(o) ? 1 : 0) + (x.x ? 1 : 0);\n}\n";
  std::string es = to_es(src, Language::kHlsl, Stage::kFragment, "main");
  EXPECT_NE(es.find("bvec4(vec4(greaterThan("), std::string::npos) << es;
  EXPECT_NE(es.find(")) * vec4(lessThan("), std::string::npos) << es;
  EXPECT_NE(es.find(")) + vec4(greaterThan("), std::string::npos) << es;
  EXPECT_NE(es.find("notEqual(bvec2(true, false), greaterThan("), std::string::npos) << es;
}

// HLSL skinning: float afBlendWeights[3] = (float[3])input.weights; a cast to an array type.
TEST(RealFeatures, CastOfAVectorToAnArray) {
  std::string src =
      "float4x4 Palette[8];\n"
      "float4 main(float4 p : POSITION, float3 w : BLENDWEIGHT, int4 i : BLENDINDICES) : "
      "POSITION {\n"
      "  float aw[3] = (float[3])w;\n"
      "  int ai[4] = (int[4])i;\n"
      "  return mul(p, Palette[ai[0]]) * aw[0] + mul(p, Palette[ai[1]]) * aw[1];\n}\n";
  std::string es = to_es(src, Language::kHlsl, Stage::kVertex, "main");
  EXPECT_NE(es.find("float aw[3] = float[3](w.x, w.y, w.z);"), std::string::npos) << es;
  EXPECT_NE(es.find("int ai[4] = int[4](i.x, i.y, i.z, i.w);"), std::string::npos) << es;
  // A cast of an expression with effects to an array is named, with its place.
  sx3d::slc::Options o;
  o.entry = "main";
  auto r = sx3d::slc::convert(
      "float4 main(float3 w : TEXCOORD0) : COLOR { float a[3] = (float[3])normalize(w); "
      "return a[0]; }",
      Language::kHlsl, Language::kGlslEs300, Stage::kFragment, o);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(slc_test::errors_of(r).find("1:"), std::string::npos) << slc_test::errors_of(r);
}

// Cg: helper functions first, then a struct, then the entry with a uniform of that struct
// (uniform Light lights[2]): the uniform must follow the struct in the output.
TEST(RealFeatures, UniformOfAStructDeclaredAfterAFunction) {
  std::string src =
      "half luma(in const half3 c) { return dot(c, half3(0.3, 0.59, 0.11)); }\n"
      "struct Light { float3 pos; float4 col; };\n"
      "float4 main_fp(float2 uv : TEXCOORD0, uniform Light lights[2]) : COLOR {\n"
      "  return lights[0].col * luma(lights[1].col.rgb);\n}\n";
  std::string es = to_es(src, Language::kCg, Stage::kFragment, "main_fp");
  size_t s = es.find("struct Light");
  size_t u = es.find("uniform Light lights[2];");
  ASSERT_NE(s, std::string::npos) << es;
  ASSERT_NE(u, std::string::npos) << es;
  EXPECT_LT(s, u) << es;
}

// Cg's shadow2D / shadow2Dproj (Panda3D's shadow sample writes shadow2DProj): depth
// comparisons on a sampler2DShadow.
TEST(RealFeatures, CgShadowFunctions) {
  std::string src =
      "void fshader(float4 sc : TEXCOORD1, uniform sampler2DShadow k_depth : TEXUNIT1,\n"
      "             uniform sampler2D plain, out float4 o_color : COLOR) {\n"
      "  float a = shadow2DProj(k_depth, sc).r;\n"
      "  float b = shadow2Dproj(k_depth, sc).r;\n"
      "  float c = shadow2D(plain, sc.xyz).x;\n"
      "  o_color = float4(a, b, c, 1);\n}\n";
  std::string es = to_es(src, Language::kCg, Stage::kFragment, "fshader");
  EXPECT_NE(es.find("float a = textureProj(k_depth, sc);"), std::string::npos) << es;
  EXPECT_NE(es.find("uniform sampler2DShadow plain;"), std::string::npos) << es;
}

// A Cg/HLSL file with both stages: an error in the function the requested entry never calls
// does not fail that entry; asking for the broken one still gives its line and column.
TEST(RealFeatures, AnErrorOutsideTheEntryDoesNotFailIt) {
  std::string src =
      "void vs(float4 p : POSITION, out float4 o : POSITION, uniform float4x4 m) {\n"
      "  o = mul(m, p); }\n"
      "float4 fs(float2 uv : TEXCOORD0, uniform sampler2D t) : COLOR {\n"
      "  return frobnicate(t, uv); }\n";
  std::string es = to_es(src, Language::kCg, Stage::kVertex, "vs");
  EXPECT_NE(es.find("gl_Position"), std::string::npos) << es;
  sx3d::slc::Options o;
  o.entry = "fs";
  auto r = sx3d::slc::convert(src, Language::kCg, Language::kGlslEs300, Stage::kFragment, o);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(slc_test::errors_of(r).find("4:10"), std::string::npos) << slc_test::errors_of(r);
}

// DX9 skinning: blend indices packed as a D3DCOLOR, D3DCOLORtoUBYTE4(idx); dst() and rcp().
TEST(RealFeatures, Dx9IntrinsicsWithoutAGlslFunction) {
  std::string src =
      "float4x4 Bones[20];\n"
      "float4 main(float4 p : POSITION, float4 idx : BLENDINDICES, float4 w : BLENDWEIGHT) : "
      "POSITION {\n"
      "  int4 i = D3DCOLORtoUBYTE4(idx);\n"
      "  float4 d = dst(p, w);\n"
      "  return mul(p, Bones[i.x]) * rcp(w.x) + d;\n}\n";
  std::string es = to_es(src, Language::kHlsl, Stage::kVertex, "main");
  EXPECT_NE(es.find("ivec4 i = ivec4(idx.zyxw * 255.001953);"), std::string::npos) << es;
  EXPECT_NE(es.find("vec4 d = vec4(1.0, p.y * w.y, p.z, w.w);"), std::string::npos) << es;
  EXPECT_NE(es.find("(1.0 / w.x)"), std::string::npos) << es;
}

// HLSL arithmetic on bools counts them as ints: any(a) + all(b), (x > 0.5) * 2.
TEST(RealFeatures, ArithmeticOnBools) {
  std::string src =
      "float4 main(float4 uv : TEXCOORD0) : COLOR {\n"
      "  float4 r = any(uv) + all(uv.xy);\n"
      "  r.x += (uv.x > 0.5) * 2;\n"
      "  return r;\n}\n";
  std::string es = to_es(src, Language::kHlsl, Stage::kFragment, "main");
  EXPECT_NE(es.find("int(any(bvec4(uv))) + int(all(bvec2(uv.xy)))"), std::string::npos) << es;
}

// D3D10-style effect files: SamplerState s { Filter = ...; }; and BlendState / RasterizerState /
// DepthStencilState blocks are skipped with a note, like DX9 sampler_state.
TEST(RealFeatures, EffectStateBlocksAreSkippedWithANote) {
  std::string src =
      "SamplerState g_samVolume\n{\n    Filter = MIN_MAG_LINEAR_MIP_POINT;\n"
      "    AddressU = Wrap;\n};\n"
      "BlendState NoBlend { BlendEnable[0] = FALSE; };\n"
      "RasterizerState NoCull { CullMode = NONE; };\n"
      "DepthStencilState NoDepth { DepthEnable = FALSE; DepthWriteMask = ZERO; };\n"
      "Texture2D Input;\n"
      "float4 main(float4 p : SV_Position, float2 uv : TEXCOORD0) : SV_Target {\n"
      "  float depth = Input.Sample(g_samVolume, uv);\n"
      "  return depth;\n}\n";
  std::string es = to_es(src, Language::kHlsl, Stage::kFragment, "main");
  EXPECT_EQ(es.find("NoBlend"), std::string::npos) << es;
  sx3d::slc::Options o;
  o.entry = "main";
  auto r = sx3d::slc::convert(src, Language::kHlsl, Language::kGlslEs300, Stage::kFragment, o);
  std::string notes = slc_test::errors_of(r);
  EXPECT_NE(notes.find("g_samVolume"), std::string::npos) << notes;
  EXPECT_NE(notes.find("BlendState 'NoBlend' skipped"), std::string::npos) << notes;
}

// DX9 effect files keep compiled shader objects as globals:
// VertexShader vsArray[2] = { compile vs_1_1 VS(1), compile vs_1_1 VS(2) }; skipped with a note.
TEST(RealFeatures, EffectShaderObjectsAreSkipped) {
  std::string src =
      "float4x4 wvp;\n"
      "float4 VS(float4 p : POSITION, uniform int n) : POSITION { return mul(p, wvp) * n; }\n"
      "float4 PS() : COLOR { return 1; }\n"
      "VertexShader vsArray[2] = { compile vs_1_1 VS(1), compile vs_1_1 VS(2) };\n"
      "PixelShader psMain = compile ps_2_0 PS();\n"
      "technique T { pass P { VertexShader = (vsArray[1]); PixelShader = (psMain); } }\n";
  to_es(src, Language::kHlsl, Stage::kVertex, "VS");
  sx3d::slc::Options o;
  o.entry = "PS";
  auto r = sx3d::slc::convert(src, Language::kHlsl, Language::kGlslEs300, Stage::kFragment, o);
  EXPECT_TRUE(r.ok);
  EXPECT_NE(slc_test::errors_of(r).find("4:1: note: VertexShader 'vsArray' skipped"),
            std::string::npos)
      << slc_test::errors_of(r);
}

// GLSL 1.x names that GLSL ES 3.00 reserves or uses for a built-in function: a sampler named
// texture (common in old shaders), an array named sample, a user function round().
TEST(RealFeatures, Glsl1NamesReservedInEs300AreRenamed) {
  std::string src =
      "uniform sampler2D texture;\n"
      "varying vec2 coord;\n"
      "float round(float x) { return floor(x + 0.5); }\n"
      "void main() {\n"
      "  vec4 sample[2];\n"
      "  sample[0] = texture2D(texture, coord);\n"
      "  sample[1] = vec4(round(coord.x));\n"
      "  float filter = 0.5, smooth = 0.25;\n"
      "  gl_FragColor = (sample[0] + sample[1]) * filter * smooth;\n}\n";
  std::string es = to_es(src, Language::kGlsl, Stage::kFragment, "");
  EXPECT_NE(es.find("uniform sampler2D texture_;"), std::string::npos) << es;
  EXPECT_NE(es.find("texture(texture_, coord)"), std::string::npos) << es;
  EXPECT_NE(es.find("float round_(float x)"), std::string::npos) << es;
  EXPECT_NE(es.find("vec4 sample_[2];"), std::string::npos) << es;
}

// Cg fp30/fp40 typed lookups (NVIDIA SDK shaders): h4tex2D, f3tex2D, x1texCUBE ...
TEST(RealFeatures, CgTypedTextureLookups) {
  std::string src =
      "float4 main(float2 uv : TEXCOORD0, float3 d : TEXCOORD1, uniform sampler2D t,\n"
      "            uniform samplerCUBE c) : COLOR {\n"
      "  half4 a = h4tex2D(t, uv);\n"
      "  float3 b = f3tex2D(t, uv);\n"
      "  fixed f = x1texCUBE(c, d);\n"
      "  return a + b.xyzz + f;\n}\n";
  std::string es = to_es(src, Language::kCg, Stage::kFragment, "main");
  EXPECT_NE(es.find("vec4 a = texture(t, uv);"), std::string::npos) << es;
  EXPECT_NE(es.find("vec3 b = texture(t, uv).xyz;"), std::string::npos) << es;
  EXPECT_NE(es.find("float f = texture(c, d).x;"), std::string::npos) << es;
}

// Terrain-style loops over an array of samplers: GLSL takes only a constant sampler index.
TEST(RealFeatures, SamplerArrayIndexedByALoopVariable) {
  std::string hlsl =
      "sampler2D layers[3];\nfloat4 weights;\n"
      "float4 main(float2 uv : TEXCOORD0) : COLOR {\n"
      "  float4 c = 0;\n"
      "  for (int i = 0; i < 3; i++) c += tex2D(layers[i], uv) * weights[i];\n"
      "  return c + tex2D(layers[1], uv);\n}\n";
  std::string es = to_es(hlsl, Language::kHlsl, Stage::kFragment, "main");
  EXPECT_NE(es.find("(i == 0 ? texture(layers[0], uv) : i == 1 ? texture(layers[1], uv) : "
                    "texture(layers[2], uv))"),
            std::string::npos)
      << es;
  EXPECT_NE(es.find("c + texture(layers[1], uv)"), std::string::npos) << es;
  std::string glsl =
      "uniform sampler2D layers[2];\nvarying vec2 uv;\n"
      "void main() { vec4 c = vec4(0.0);\n"
      "  for (int i = 0; i < 2; i++) c += texture2D(layers[i], uv);\n"
      "  gl_FragColor = c; }\n";
  to_es(glsl, Language::kGlsl, Stage::kFragment, "");
}

// HLSL statics set from uniforms: GLSL ES 3.00 takes only constant global initialisers, so
// these are set at the start of main; constant ones stay where they are.
TEST(RealFeatures, NonConstantGlobalInitialisersMoveToMain) {
  std::string src =
      "float4 gColor;\nfloat gScale;\n"
      "static float4 gTint = gColor * 2;\n"
      "static const float3 L = normalize(float3(1, 1, 1));\n"
      "static float2 offs[2] = { float2(gScale, 0), float2(0, gScale) };\n"
      "float4 main(float2 uv : TEXCOORD0) : COLOR {\n"
      "  return gTint * dot(L, uv.xyx) + offs[1].y;\n}\n";
  std::string es = to_es(src, Language::kHlsl, Stage::kFragment, "main");
  EXPECT_NE(es.find("\nvec4 gTint;\n"), std::string::npos) << es;
  size_t m = es.find("void main()");
  ASSERT_NE(m, std::string::npos) << es;
  EXPECT_LT(es.find("vec3 L = normalize(vec3(1.0, 1.0, 1.0));"), m) << es;
  EXPECT_NE(es.find("gTint = gColor * 2.0;", m), std::string::npos) << es;
  EXPECT_NE(es.find("offs = vec2[2](vec2(gScale, 0.0), vec2(0.0, gScale));", m), std::string::npos)
      << es;
}

// Entry output arrays: out float4 oColor[2] : COLOR0 (MRT) and out float2 oUv[3] : TEXCOORD0
// take one slot per element, COLOR0/COLOR1 and TEXCOORD0..2.
TEST(RealFeatures, OutputArraysTakeOneSemanticPerElement) {
  std::string ps =
      "void main(float2 uv : TEXCOORD0, out float4 oColor[2] : COLOR0) {\n"
      "  oColor[0] = uv.xyxy; oColor[1] = uv.yxyx; }\n";
  std::string es = to_es(ps, Language::kHlsl, Stage::kFragment, "main");
  EXPECT_NE(es.find("fragColor = oColor_[0];"), std::string::npos) << es;
  EXPECT_NE(es.find("fragData1 = oColor_[1];"), std::string::npos) << es;
  std::string vs =
      "void main(float4 p : POSITION, out float4 oPos : POSITION, out float2 oUv[3] : TEXCOORD0) "
      "{\n"
      "  oPos = p; oUv[0] = p.xy; oUv[1] = p.yz; oUv[2] = p.zw; }\n";
  es = to_es(vs, Language::kHlsl, Stage::kVertex, "main");
  EXPECT_NE(es.find("v_TEXCOORD2 = vec4(oUv_[2], 0.0, 1.0);"), std::string::npos) << es;
}

// Instancing: a per-instance matrix as a vertex input (float4x4 inst : TEXCOORD4) is one mat4
// attribute; a float3x3 varying (tangent frame : TEXCOORD1) travels as a mat3.
TEST(RealFeatures, MatrixVertexInputsAndVaryings) {
  std::string src =
      "struct VOut { float4 pos : POSITION; float3x3 tbn : TEXCOORD1; };\n"
      "VOut vs(float4 p : POSITION, float3 n : NORMAL, float3 t : TANGENT,\n"
      "        float4x4 inst : TEXCOORD4, uniform float4x4 vp) {\n"
      "  VOut o; o.pos = mul(vp, mul(inst, p)); o.tbn = float3x3(t, cross(n, t), n);\n"
      "  return o; }\n";
  std::string es = to_es(src, Language::kHlsl, Stage::kVertex, "vs");
  EXPECT_NE(es.find("in mat4 a_TEXCOORD4;"), std::string::npos) << es;
  EXPECT_NE(es.find("out mat3 v_TEXCOORD1;"), std::string::npos) << es;
}

// Cg for OpenGL binds uniforms to the GL state (uniform float4x4 mvp : state.matrix.mvp) or
// reads glstate.* directly; both become the GLSL built-ins (then X_ITE's names).
TEST(RealFeatures, CgOpenGlStateBindings) {
  std::string src =
      "void main(float4 p : POSITION, float3 n : NORMAL, out float4 o : POSITION,\n"
      "          out float4 c : COLOR, uniform float4x4 mvp : state.matrix.mvp,\n"
      "          uniform float4 lp : state.light[0].position) {\n"
      "  o = mul(mvp, p);\n"
      "  c = dot(n, lp.xyz) * glstate.light[0].diffuse + glstate.lightmodel.ambient +\n"
      "      mul(glstate.matrix.modelview[0], p);\n}\n";
  std::string es = to_es(src, Language::kCg, Stage::kVertex, "main");
  EXPECT_NE(es.find("x3d_ProjectionMatrix * x3d_ModelViewMatrix"), std::string::npos) << es;
  EXPECT_NE(es.find("slc_LightSource[0].diffuse"), std::string::npos) << es;
  EXPECT_NE(es.find("x3d_ModelViewMatrix * p"), std::string::npos) << es;
  EXPECT_EQ(es.find("glstate"), std::string::npos) << es;
  sx3d::slc::Options o;
  o.entry = "main";
  auto r = sx3d::slc::convert(
      "void main(float4 p : POSITION, out float4 o : POSITION,\n"
      "          uniform float4x4 m : state.matrix.program[0]) { o = mul(m, p); }",
      Language::kCg, Language::kGlslEs300, Stage::kVertex, o);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(slc_test::errors_of(r).find("2:28: error: OpenGL state 'STATE.MATRIX.PROGRAM[0]'"),
            std::string::npos)
      << slc_test::errors_of(r);
}

// An entry parameter whose semantic has no GLSL slot is named with its line and column.
TEST(RealFeatures, InterfaceErrorsHaveTheParametersPlace) {
  sx3d::slc::Options o;
  o.entry = "main";
  auto r = sx3d::slc::convert(
      "void main(float2 uv : TEXCOORD0,\n  out float4 o : TEXCOORD1) { o = uv.xyxy; }",
      Language::kHlsl, Language::kGlslEs300, Stage::kFragment, o);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(slc_test::errors_of(r).find("2:14: error: fragment output semantic 'TEXCOORD1'"),
            std::string::npos)
      << slc_test::errors_of(r);
}

// GLSL 1.x MRT loops: gl_FragData[i] = ... with a loop index; ES 3.00 outputs take only
// constant indexes.
TEST(RealFeatures, FragDataStoresThroughAVariableIndex) {
  std::string src =
      "uniform sampler2D t[2];\nvarying vec2 uv;\n"
      "void main() { for (int i = 0; i < 2; i++) gl_FragData[i] = texture2D(t[i], uv); }\n";
  std::string es = to_es(src, Language::kGlsl, Stage::kFragment, "");
  EXPECT_NE(es.find("if (i == 0)\n      fragColor = "), std::string::npos) << es;
  EXPECT_NE(es.find("else if (i == 1)\n      fragData1 = "), std::string::npos) << es;
}

// HLSL swizzles on float literals: 1.xx, 0.xxxx, 0.5.x; 1.f and 3.e2 stay numbers.
TEST(RealFeatures, SwizzledFloatLiterals) {
  std::string src =
      "float4 main(float2 uv : TEXCOORD0) : COLOR {\n"
      "  float4 a = float4(1.xx, 0.5.x, 2.) + 0.xxxx + 1.f + 3.e2;\n"
      "  return a * uv.x;\n}\n";
  std::string es = to_es(src, Language::kHlsl, Stage::kFragment, "main");
  EXPECT_NE(es.find("vec4(vec2(1.0), 0.5, 2.0) + vec4(0.0) + 1.0 + 3.e2"), std::string::npos) << es;
}

}  // namespace

// The failures and wrong meanings of the SLC's second pass (issue 20), each with a small
// source written for it, and the neighbours found beside them: what the output must say (the
// meaning, not only that it compiles), and that glslang accepts it.
#include <gtest/gtest.h>

#include "slc/validate/validate.h"
#include "slc_test_util.h"

namespace {

using sx3d::slc::Language;
using sx3d::slc::Stage;

// Converts to `to` (GLSL ES 3.00 by default) and, for GLSL ES / GLSL 1.20 / HLSL, asks
// glslang to accept the result.
sx3d::slc::ConvertResult convert(const std::string& src, Language from, Stage stage,
                                 const std::string& entry = "",
                                 Language to = Language::kGlslEs300) {
  sx3d::slc::Options o;
  o.banner = false;
  o.entry = entry;
  auto r = sx3d::slc::convert(src, from, to, stage, o);
  EXPECT_TRUE(r.ok) << slc_test::errors_of(r) << src;
  if (r.ok && (to == Language::kGlslEs300 || to == Language::kGlsl120 || to == Language::kHlsl)) {
    auto v = sx3d::slc::validate(r.code, to, stage, r.entry);
    EXPECT_TRUE(v.ok) << v.log << "\n" << r.code;
  }
  return r;
}

std::string to_es(const std::string& src, Language from, Stage stage,
                  const std::string& entry = "") {
  return convert(src, from, stage, entry).code;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

bool has_warning(const sx3d::slc::ConvertResult& r, const std::string& part) {
  for (const auto& d : r.diagnostics) {
    if (d.severity == sx3d::slc::Diagnostic::Severity::kWarning && has(d.message, part))
      return true;
  }
  return false;
}

// ---- names by declaration ---------------------------------------------------------------

// A written uniform gets a private copy; a local or parameter of the same name is not the
// uniform: the block's own tint is read in the block, f's val += 1 changes f's parameter and
// copies nothing. A uniform passed to an inout parameter is written too.
TEST(SecondPass, WrittenUniformCopiesGoByDeclaration) {
  std::string src =
      "float4 tint;\n"
      "float val;\n"
      "void f(float val) { val += 1; }\n"
      "void g(inout float4 c) { c *= 2; }\n"
      "float4 main(float4 c : COLOR0) : COLOR {\n"
      "  { float4 tint = c * 2; c = tint; }\n"
      "  f(val);\n"
      "  g(tint);\n"
      "  return c * val + tint;\n}\n";
  auto r = convert(src, Language::kHlsl, Stage::kFragment, "main");
  const std::string& es = r.code;
  EXPECT_TRUE(has(es, "    vec4 tint = c * 2.0;\n    c = tint;\n")) << es;
  EXPECT_TRUE(has(es, "void f(float val)\n{\n  val += 1.0;\n}")) << es;
  EXPECT_FALSE(has(es, "val_copy")) << es;
  EXPECT_TRUE(has(es, "  g(tint_copy);\n  return c * val + tint_copy;")) << es;
  EXPECT_TRUE(has(es, "  tint_copy = tint;\n")) << es;
  EXPECT_TRUE(has_warning(r, "uniform 'tint' is written"));
  EXPECT_FALSE(has_warning(r, "uniform 'val' is written"));
}

// GLSL reserves input: the uniform becomes input_ in the output, and its private copy must
// not take that name too (it gave uniform float input_; float input_;).
TEST(SecondPass, WrittenReservedUniformCopyHasItsOwnName) {
  std::string src =
      "float input;\n"
      "float4 main(float2 uv : TEXCOORD0) : COLOR { input *= 2; return input + uv.x; }\n";
  std::string es = to_es(src, Language::kHlsl, Stage::kFragment, "main");
  EXPECT_TRUE(has(es, "uniform float input_;")) << es;
  EXPECT_TRUE(has(es, "float input_copy;")) << es;
  EXPECT_TRUE(has(es, "  input_copy = input_;")) << es;
  EXPECT_TRUE(has(es, "  input_copy *= 2.0;")) << es;
  // A name the back end renames never takes one the shader already has: input_ is taken.
  std::string taken =
      "float input;\nfloat input_;\n"
      "float4 main(float2 uv : TEXCOORD0) : COLOR { return input + input_ + uv.x; }\n";
  es = to_es(taken, Language::kHlsl, Stage::kFragment, "main");
  EXPECT_TRUE(has(es, "uniform float input_2;")) << es;
  EXPECT_TRUE(has(es, "uniform float input_;")) << es;
  EXPECT_TRUE(has(es, "return vec4(input_2 + input_ + uv.x);")) << es;
}

// The binding table binds the global uniform worldViewProj, not a helper's parameter that
// shares its name: xform(texViewProj, p) still multiplies by texViewProj.
TEST(SecondPass, BindingTableGoesByDeclaration) {
  std::string src =
      "float4x4 worldViewProj;\n"
      "float4x4 texViewProj;\n"
      "float4 xform(float4x4 worldViewProj, float4 p) { return mul(worldViewProj, p); }\n"
      "void main(float4 p : POSITION, out float4 o : POSITION, out float4 t : TEXCOORD0) {\n"
      "  o = mul(worldViewProj, p);\n"
      "  t = xform(texViewProj, p);\n}\n";
  std::string es = to_es(src, Language::kHlsl, Stage::kVertex, "main");
  EXPECT_TRUE(has(es, "vec4 xform(mat4 worldViewProj, vec4 p)\n{\n  return worldViewProj * p;"))
      << es;
  EXPECT_TRUE(has(es, "  o = x3d_ProjectionMatrix * x3d_ModelViewMatrix * p;")) << es;
  EXPECT_TRUE(has(es, "  t = xform(texViewProj, p);")) << es;
  // A binding that renames: --bind tint=color, where a helper has a local color of its own.
  sx3d::slc::Options o;
  o.banner = false;
  o.bindings = {{"tint", "color"}};
  auto r = sx3d::slc::convert(
      "float4 tint;\n"
      "float4 shade(float4 c) { float4 color = c * 0.5; return color * tint; }\n"
      "float4 main(float4 c : COLOR0) : COLOR { return shade(c); }\n",
      Language::kHlsl, Language::kGlslEs300, Stage::kFragment, o);
  ASSERT_TRUE(r.ok) << slc_test::errors_of(r);
  EXPECT_TRUE(has(r.code, "uniform vec4 color;")) << r.code;
  EXPECT_TRUE(has(r.code, "vec4 color_local = c * 0.5;\n  return color_local * color;")) << r.code;
  EXPECT_TRUE(sx3d::slc::validate(r.code, Language::kGlslEs300, Stage::kFragment).ok) << r.code;
}

// Neighbour: the globals put in for GLSL 1.x built-ins (fragColor for gl_FragColor, v_COLOR0
// for gl_Color) were hidden by a local of the same name, so gl_FragColor = ... wrote main's
// own local and nothing reached the output.
TEST(SecondPass, BuiltInReplacementsAreNotHiddenByLocals) {
  std::string src =
      "vec4 shade(vec4 x3d_Color) { return x3d_Color * 0.5; }\n"
      "void main() {\n"
      "  vec4 fragColor = vec4(1.0);\n"
      "  float v_COLOR0 = 0.25;\n"
      "  gl_FragColor = shade(fragColor) + gl_Color * v_COLOR0;\n}\n";
  std::string es = to_es(src, Language::kGlsl, Stage::kFragment);
  EXPECT_TRUE(has(es, "out vec4 fragColor;")) << es;
  EXPECT_TRUE(has(es, "in vec4 v_COLOR0;")) << es;
  EXPECT_TRUE(has(es,
                  "  vec4 fragColor_local = vec4(1.0);\n  float v_COLOR0_local = 0.25;\n"
                  "  fragColor = shade(fragColor_local) + v_COLOR0 * v_COLOR0_local;"))
      << es;
}

// Neighbour: a surface function renames the globals that the host also has (here a helper
// global `light`); a parameter of the same name in a function is not that global.
TEST(SecondPass, SurfaceRenamesGoByDeclaration) {
  sx3d::slc::SurfaceOptions so;
  so.slots = {{"vNormal", "TEXCOORD1", "eye-space normal"}};
  so.host_names = {"light"};
  sx3d::slc::Options o;
  o.banner = false;
  auto r = sx3d::slc::convert_surface(
      "#version 300 es\nprecision highp float;\nin vec3 vNormal;\nout vec4 c;\n"
      "vec3 light = vec3(0.0, 0.0, 1.0);\n"
      "float lit(vec3 n, vec3 light) { return max(dot(n, light), 0.0); }\n"
      "void main() { c = vec4(vec3(lit(normalize(vNormal), light)), 1.0); }\n",
      Language::kGlsl, so, o);
  ASSERT_TRUE(r.ok) << slc_test::errors_of(r);
  EXPECT_TRUE(has(r.code, "vec3 surface_light = vec3(0.0, 0.0, 1.0);")) << r.code;
  EXPECT_TRUE(has(r.code, "float lit(vec3 n, vec3 light)\n{\n  return max(dot(n, light), 0.0);"))
      << r.code;
  EXPECT_TRUE(has(r.code, "lit(normalize(vNormal), surface_light)")) << r.code;
}

// Neighbour: GLSL 1.20 writes a declared fragment output as gl_FragColor; a parameter of the
// same name in a helper is not the output.
TEST(SecondPass, Glsl120OutputsGoByDeclaration) {
  std::string src =
      "#version 300 es\nprecision highp float;\nout vec4 color;\n"
      "vec4 shade(vec4 color) { return color * 0.5; }\n"
      "void main() { color = shade(vec4(1.0)); }\n";
  std::string old = convert(src, Language::kGlsl, Stage::kFragment, "", Language::kGlsl120).code;
  EXPECT_TRUE(has(old, "vec4 shade(vec4 color)\n{\n  return color * 0.5;\n}")) << old;
  EXPECT_TRUE(has(old, "  gl_FragColor = shade(vec4(1.0));")) << old;
}

// Neighbour: x3d_ names that the shader declares itself (a local vec4 x3d_Color) are not
// X_ITE's, so no attribute is declared for them.
TEST(SecondPass, LocalX3dNamesAreNotDeclaredAsX3d) {
  std::string es = to_es(
      "void main() { vec4 x3d_Color = vec4(0.5); gl_Position = ftransform() * x3d_Color.x; }\n",
      Language::kGlsl, Stage::kVertex);
  EXPECT_FALSE(has(es, "in vec4 x3d_Color;")) << es;
  EXPECT_TRUE(has(es, "  vec4 x3d_Color = vec4(0.5);")) << es;
}

// Found by the corpus (OGRE 1.12's unified shaders): HLSL / Cg names that start with gl_, GLSL's
// reserved prefix (out float4 gl_Position : POSITION), take fresh ones, by declaration; the
// lowering's own gl_Position stays.
TEST(SecondPass, GlPrefixedHlslNamesAreRenamed) {
  std::string src =
      "float4x4 wvp;\n"
      "void main(in float4 vertex : POSITION, out float4 gl_Position : POSITION) {\n"
      "  float4 gl_tmp = mul(wvp, vertex);\n  gl_Position = gl_tmp;\n}\n";
  for (Language from : {Language::kHlsl, Language::kCg}) {
    std::string es = to_es(src, from, Stage::kVertex, "main");
    EXPECT_TRUE(has(es, "void main_entry(vec4 vertex, out vec4 glPosition)")) << es;
    EXPECT_TRUE(has(es, "  vec4 gltmp = wvp * vertex;\n  glPosition = gltmp;")) << es;
    EXPECT_TRUE(has(es, "  gl_Position = glPosition_;")) << es;
  }
  // HLSL to HLSL keeps them: gl_ is no reserved prefix there.
  std::string h = convert(src, Language::kHlsl, Stage::kVertex, "main", Language::kHlsl).code;
  EXPECT_TRUE(has(h, "out float4 gl_Position : POSITION")) << h;
}

// ---- constant expressions ---------------------------------------------------------------

// HLSL const only forbids writes; GLSL wants a constant expression after const. A local const
// set from a uniform becomes a plain variable, in GLSL ES 3.00 and 1.20.
TEST(SecondPass, ConstSetFromAUniformBecomesAVariable) {
  std::string src =
      "float4 tint;\n"
      "float4 main(float2 uv : TEXCOORD0) : COLOR {\n"
      "  const float k = tint.a * 2;\n"
      "  const float two = 2;\n"
      "  return tint * k * two;\n}\n";
  std::string es = to_es(src, Language::kHlsl, Stage::kFragment, "main");
  EXPECT_TRUE(has(es, "  float k = tint.w * 2.0;")) << es;
  EXPECT_TRUE(has(es, "  const float two = 2.0;")) << es;
  std::string old =
      convert(src, Language::kHlsl, Stage::kFragment, "main", Language::kGlsl120).code;
  EXPECT_TRUE(has(old, "  float k = tint.w * 2.0;")) << old;
}

// A const matrix built from rows stays a constant expression: its components reordered, not
// transpose(mat3(...)) (which glslang does not fold). One whose rows cannot be written twice
// (a normalize) keeps transpose and is set at the start of main.
TEST(SecondPass, ConstMatrixFromRowsStaysConstant) {
  std::string src =
      "const static float3x3 R = float3x3(float3(1, 0, 0), float3(0, 0.8, 0.6), "
      "float3(0, -0.6, 0.8));\n"
      "static const float3 axis = float3(0, 1, 0);\n"
      "const static float3x3 S = float3x3(axis, axis.zxy, -axis);\n"
      "static const float3x3 N = float3x3(normalize(float3(1, 1, 0)), axis, axis);\n"
      "float4 main(float3 n : TEXCOORD0) : COLOR {\n"
      "  return float4(mul(R, n) + mul(S, n) + mul(N, n), 1);\n}\n";
  for (Language to : {Language::kGlslEs300, Language::kGlsl120}) {
    std::string out = convert(src, Language::kHlsl, Stage::kFragment, "main", to).code;
    // Rows (1,0,0), (0,.8,.6), (0,-.6,.8): columns (1,0,0), (0,.8,-.6), (0,.6,.8).
    EXPECT_TRUE(has(out, "const mat3 R = mat3(1.0, 0.0, 0.0, 0.0, 0.8, -0.6, 0.0, 0.6, 0.8);"))
        << out;
    EXPECT_TRUE(has(out, "const vec3 axis = vec3(0.0, 1.0, 0.0);")) << out;
    // Rows axis, axis.zxy, -axis.
    EXPECT_TRUE(has(out,
                    "const mat3 S = mat3(axis.x, axis.z, -axis.x, axis.y, axis.x, -axis.y, "
                    "axis.z, axis.y, -axis.z);"))
        << out;
    EXPECT_TRUE(has(out, "\nmat3 N;\n")) << out;
    EXPECT_TRUE(has(out, "  N = transpose(mat3(normalize(vec3(1.0, 1.0, 0.0)), axis, axis));"))
        << out;
  }
}

// static float4 C = 1; static const float4 arr[2] = { C, C };: C is no constant, so neither
// is arr: it is set at the start of main, after C has its value.
TEST(SecondPass, ConstArrayOfNonConstantsIsSetInMain) {
  std::string src =
      "static float4 C = 1;\n"
      "static const float4 arr[2] = { C, C };\n"
      "float4 main(float2 uv : TEXCOORD0) : COLOR { return arr[1]; }\n";
  std::string es = to_es(src, Language::kHlsl, Stage::kFragment, "main");
  EXPECT_TRUE(has(es, "\nvec4 C = vec4(1.0);\nvec4 arr[2];\n")) << es;
  EXPECT_TRUE(has(es, "void main()\n{\n  arr = vec4[2](C, C);\n")) << es;
  convert(src, Language::kHlsl, Stage::kFragment, "main", Language::kGlsl120);
}

// Neighbours: built-ins that the GLSL back ends write through a helper of their own (fmod) or
// that glslang does not fold (transpose, sinh) make no constant either; a global set from a
// uniform that the shader also writes reads the uniform, not its copy (which is set later).
TEST(SecondPass, GlobalsSetFromHelpersAndWrittenUniforms) {
  std::string src =
      "float4 tint;\n"
      "static float4 k = tint * 2;\n"
      "static const float m = fmod(7.5, 2.0);\n"
      "static const float3x3 T = transpose(float3x3(1, 2, 3, 4, 5, 6, 7, 8, 9));\n"
      "static const float h = sinh(0.5);\n"
      "float4 main(float2 uv : TEXCOORD0) : COLOR {\n"
      "  tint *= 0.5;\n"
      "  return k + tint * m * T[1].x * h;\n}\n";
  std::string es = to_es(src, Language::kHlsl, Stage::kFragment, "main");
  EXPECT_TRUE(has(es, "void main()\n{\n  k = tint * 2.0;\n  m = slc_fmod(7.5, 2.0);\n")) << es;
  EXPECT_TRUE(has(es, "  T = transpose(")) << es;
  EXPECT_TRUE(has(es, "  h = sinh(0.5);\n  tint_copy = tint;\n")) << es;
  convert(src, Language::kHlsl, Stage::kFragment, "main", Language::kGlsl120);
}

// Neighbour, where the checker folds a float literal into an int: only whole numbers an int
// holds (converting 1e30 to a long long was undefined behaviour); others keep their cast.
TEST(SecondPass, FloatLiteralsFoldIntoIntsOnlyWhenWhole) {
  std::string es = to_es(
      "float4 main(float2 uv : TEXCOORD0) : COLOR {\n"
      "  int big = 1e30; int half = 2.5; int k = 3.0;\n  return big + half + k + uv.x;\n}\n",
      Language::kHlsl, Stage::kFragment, "main");
  EXPECT_TRUE(has(es, "  int big = int(1e30);")) << es;
  EXPECT_TRUE(has(es, "  int half_ = int(2.5);")) << es;
  EXPECT_TRUE(has(es, "  int k = 3;")) << es;
}

// ---- matrices -----------------------------------------------------------------------------

// HLSL float2x2 m = 1.0; and float2x2(1.0) set all four elements; GLSL's mat2(1.0) is the
// identity. A non-cheap scalar goes through a helper (it is written once per column).
TEST(SecondPass, ScalarFillsEveryMatrixElement) {
  std::string src =
      "float k;\n"
      "float4 main(float2 p : TEXCOORD0) : COLOR {\n"
      "  float2x2 m = 1.0;\n"
      "  float2x2 n = float2x2(2.0);\n"
      "  float3x3 z = 0;\n"
      "  float2x3 q = k * 2;\n"
      "  float2x2 r = (float2x2)k;\n"
      "  return float4(m[0] + n[1], q[1].xy + r[0] + z[2].xy);\n}\n";
  for (Language to : {Language::kGlslEs300, Language::kGlsl120}) {
    std::string out = convert(src, Language::kHlsl, Stage::kFragment, "main", to).code;
    EXPECT_TRUE(has(out, "  mat2 m = mat2(vec2(1.0), vec2(1.0));")) << out;
    EXPECT_TRUE(has(out, "  mat2 n = mat2(vec2(2.0), vec2(2.0));")) << out;
    EXPECT_TRUE(has(out, "  mat3 z = mat3(0.0);")) << out;
    EXPECT_TRUE(has(out, "  mat3x2 q = slc_fill_mat3x2(k * 2.0);")) << out;
    EXPECT_TRUE(has(out, "  return mat3x2(vec2(x), vec2(x), vec2(x));")) << out;
    EXPECT_TRUE(has(out, "  mat2 r = mat2(vec2(k), vec2(k));")) << out;
  }
  // Back to HLSL it stays a cast, which fills.
  std::string hlsl = convert(src, Language::kHlsl, Stage::kFragment, "main", Language::kHlsl).code;
  EXPECT_TRUE(has(hlsl, "float2x2 n = (float2x2)2.0;")) << hlsl;
}

// Neighbour, the other way: GLSL's mat2(2.0) is the diagonal; HLSL's (float2x2)2.0 would fill.
TEST(SecondPass, GlslDiagonalMatrixToHlsl) {
  std::string src =
      "uniform float k;\n"
      "void main() { mat2 a = mat2(2.0); mat2x3 b = mat2x3(k * 2.0);\n"
      "  gl_FragColor = vec4(a[0], b[1].xy); }\n";
  for (Language to : {Language::kHlsl, Language::kCg}) {
    std::string out = convert(src, Language::kGlsl, Stage::kFragment, "", to).code;
    EXPECT_TRUE(has(out, "float2x2 a = float2x2(2.0, 0.0, 0.0, 2.0);")) << out;
    EXPECT_TRUE(has(out, "float3x2 b = slc_diagonal_float3x2(k * 2.0);")) << out;
    EXPECT_TRUE(has(out, "return float3x2(x, 0.0, 0.0, x, 0.0, 0.0);")) << out;
  }
}

// m._11_12 = p.xy stores two elements: vec2(m[0][0], m[1][0]) = ... was no l-value.
TEST(SecondPass, MatrixElementSwizzleStore) {
  std::string src =
      "float4 main(float2 p : TEXCOORD0) : COLOR {\n"
      "  float4x4 m = 0;\n"
      "  m._11_12 = p.xy;\n"
      "  m._m21_m33 += p;\n"
      "  return float4(m._11_12, m._m21_m33);\n}\n";
  for (Language to : {Language::kGlslEs300, Language::kGlsl120}) {
    std::string out = convert(src, Language::kHlsl, Stage::kFragment, "main", to).code;
    EXPECT_TRUE(has(out, "  slc_set_mat4_0001(m, p.xy);")) << out;
    EXPECT_TRUE(has(out, "  m[0][0] = v.x;\n  m[1][0] = v.y;\n  return v;")) << out;
    EXPECT_TRUE(has(out, "  slc_set_mat4_2133(m, vec2(m[1][2], m[3][3]) + p);")) << out;
    EXPECT_TRUE(has(out, "  m[1][2] = v.x;\n  m[3][3] = v.y;\n  return v;")) << out;
  }
  convert(src, Language::kHlsl, Stage::kFragment, "main", Language::kHlsl);
}

// Neighbour: a swizzle of a matrix row as a store, m[1].xy = p (transpose(m)[1].xy = p was no
// l-value), and one element of it, m[2].z.
TEST(SecondPass, MatrixRowSwizzleStore) {
  std::string src =
      "float4 main(float2 p : TEXCOORD0) : COLOR {\n"
      "  float3x3 m = 0;\n"
      "  m[1].xy = p;\n"
      "  m[2].z += 1;\n"
      "  return float4(m[1], m[2].z);\n}\n";
  std::string es = to_es(src, Language::kHlsl, Stage::kFragment, "main");
  EXPECT_TRUE(has(es, "  slc_set_part_mat3_xy(m, 1, p);")) << es;
  EXPECT_TRUE(has(es, "  m[0][i] = v.x;\n  m[1][i] = v.y;\n")) << es;
  EXPECT_TRUE(has(es, "  m[2][2] += 1.0;")) << es;
  // GLSL m[1].xy sets part of a column, a row of the HLSL matrix.
  std::string glsl =
      "attribute vec3 n;\n"
      "void main() { mat3 m = mat3(1.0); m[1].xy = n.xy; m[2].z = 2.0;\n"
      "  gl_Position = vec4(m * n, 1.0); }\n";
  std::string h = convert(glsl, Language::kGlsl, Stage::kVertex, "", Language::kHlsl).code;
  EXPECT_TRUE(has(h, "  slc_set_part_float3x3_xy(m, 1, n.xy);")) << h;
  EXPECT_TRUE(has(h, "  m[2][2] = 2.0;")) << h;
}

// ---- Direct3D's conventions ------------------------------------------------------------

// SV_VertexID / SV_InstanceID are what the draw counts (gl_VertexID, gl_InstanceID), not user
// attributes that nothing feeds; GLSL 1.20 has neither, which is said with the parameter.
TEST(SecondPass, VertexAndInstanceIds) {
  std::string src =
      "float4 main(uint id : SV_VertexID, uint inst : SV_InstanceID) : POSITION {\n"
      "  return float4(id % 2, id / 2, inst, 1);\n}\n";
  std::string es = to_es(src, Language::kHlsl, Stage::kVertex, "main");
  EXPECT_TRUE(has(es, "  id_ = uint(gl_VertexID);")) << es;
  EXPECT_TRUE(has(es, "  inst_ = uint(gl_InstanceID);")) << es;
  EXPECT_FALSE(has(es, "a_SV")) << es;
  sx3d::slc::Options o;
  o.entry = "main";
  auto old = sx3d::slc::convert(src, Language::kHlsl, Language::kGlsl120, Stage::kVertex, o);
  EXPECT_FALSE(old.ok);
  EXPECT_TRUE(has(old.first_error(), "1:18: SV_VERTEXID has no GLSL 1.20 equivalent"))
      << old.first_error();
  // And back: gl_VertexID is an SV_VertexID input.
  std::string h = convert(
                      "void main() { gl_Position = vec4(float(gl_VertexID), "
                      "float(gl_InstanceID), 0.0, 1.0); }\n",
                      Language::kGlsl, Stage::kVertex, "", Language::kHlsl)
                      .code;
  EXPECT_TRUE(has(h, "in int VertexID_in : SV_VertexID")) << h;
  EXPECT_TRUE(has(h, "in int InstanceID_in : SV_InstanceID")) << h;
}

// D3D9's VPOS counts pixels from the top of the viewport, at their corners; gl_FragCoord from
// the bottom, at their centres. SV_Position has the centres. Cg's WPOS is OpenGL's.
TEST(SecondPass, PixelPositionIsFlipped) {
  std::string es = to_es(
      "sampler2D s;\nfloat4 main(float2 vp : VPOS) : COLOR { return tex2D(s, vp / 512.0); }\n",
      Language::kHlsl, Stage::kFragment, "main");
  EXPECT_TRUE(has(es, "uniform ivec4 x3d_Viewport;")) << es;
  EXPECT_TRUE(has(es,
                  "  vp_ = vec2(gl_FragCoord.x - 0.5, float(x3d_Viewport.y + x3d_Viewport.w) "
                  "- gl_FragCoord.y - 0.5);"))
      << es;
  es = to_es("float4 main(float4 p : SV_Position) : SV_Target { return p * 0.001; }\n",
             Language::kHlsl, Stage::kFragment, "main");
  EXPECT_TRUE(has(es,
                  "  p_ = vec4(gl_FragCoord.x, float(x3d_Viewport.y + x3d_Viewport.w) - "
                  "gl_FragCoord.y, gl_FragCoord.z, 1.0 / gl_FragCoord.w);"))
      << es;
  es = to_es("float4 main(float4 p : WPOS) : COLOR { return p * 0.001; }\n", Language::kCg,
             Stage::kFragment, "main");
  EXPECT_TRUE(has(es, "  p_ = gl_FragCoord;")) << es;
  EXPECT_FALSE(has(es, "x3d_Viewport")) << es;
  // Neighbour, the other way: GLSL's gl_FragCoord from HLSL's VPOS.
  std::string h = convert(
                      "uniform sampler2D s;\n"
                      "void main() { gl_FragColor = texture2D(s, gl_FragCoord.xy / 512.0); }\n",
                      Language::kGlsl, Stage::kFragment, "", Language::kHlsl)
                      .code;
  EXPECT_TRUE(has(h, "uniform int4 x3d_Viewport;")) << h;
  EXPECT_TRUE(has(h,
                  "  FragCoord = float4(FragCoord_in.x + 0.5, float(x3d_Viewport.y + "
                  "x3d_Viewport.w) - FragCoord_in.y - 0.5, 0.0, 1.0);"))
      << h;
}

// HLSL's ddy follows Direct3D's y, down the screen: -dFdy in GLSL (Cg's ddy is OpenGL's).
TEST(SecondPass, DdyChangesSign) {
  std::string src =
      "float4 main(float2 p : TEXCOORD0) : COLOR {\n"
      "  return float4(ddy(p.x), ddx(p.y), ddy_fine(p.y), fwidth(p.x));\n}\n";
  std::string es = to_es(src, Language::kHlsl, Stage::kFragment, "main");
  EXPECT_TRUE(has(es, "return vec4(-dFdy(p.x), dFdx(p.y), -dFdy(p.y), fwidth(p.x));")) << es;
  std::string cg = to_es(src, Language::kCg, Stage::kFragment, "main");
  EXPECT_TRUE(has(cg, "return vec4(dFdy(p.x), dFdx(p.y), dFdy(p.y), fwidth(p.x));")) << cg;
  // HLSL to HLSL keeps ddy; GLSL's dFdy is -ddy in HLSL, ddy in Cg.
  std::string h = convert(src, Language::kHlsl, Stage::kFragment, "main", Language::kHlsl).code;
  EXPECT_TRUE(has(h, "float4(ddy(p.x), ddx(p.y), ddy(p.y), fwidth(p.x))")) << h;
  std::string glsl = "varying vec2 p;\nvoid main() { gl_FragColor = vec4(dFdy(p.x)); }\n";
  h = convert(glsl, Language::kGlsl, Stage::kFragment, "", Language::kHlsl).code;
  EXPECT_TRUE(has(h, "(float4)-ddy(p.x)")) << h;
  h = convert(glsl, Language::kGlsl, Stage::kFragment, "", Language::kCg).code;
  EXPECT_TRUE(has(h, "(float4)ddy(p.x)")) << h;
}

// HLSL's integer % keeps the dividend's sign (-7 % 3 is -1); GLSL ES leaves % undefined for
// negative operands and GLSL 1.20 has none. A constant stays a constant expression in ES.
TEST(SecondPass, IntegerRemainderOfNegatives) {
  std::string src =
      "int n;\nint2 v;\n"
      "float4 main(float2 p : TEXCOORD0) : COLOR {\n"
      "  int a = n % 3;\n"
      "  int2 b = v % n;\n"
      "  int c = n;\n"
      "  c %= 4;\n"
      "  uint u = (uint)n % 5u;\n"
      "  static const int k = -7 % 3;\n"
      "  return float4(a, b.x, c + u + k, 2 % 3);\n}\n";
  std::string es = to_es(src, Language::kHlsl, Stage::kFragment, "main");
  EXPECT_TRUE(has(es, "  int a = (abs(n) % 3) * sign(n);")) << es;
  EXPECT_TRUE(has(es, "  ivec2 b = (abs(v) % abs(ivec2(n))) * sign(v);")) << es;
  EXPECT_TRUE(has(es, "  c = (abs(c) % 4) * sign(c);")) << es;
  EXPECT_TRUE(has(es, "  uint u = uint(n) % 5u;")) << es;
  EXPECT_TRUE(has(es, "  const int k = (abs(-7) % 3) * sign(-7);")) << es;
  EXPECT_TRUE(has(es, ", 2 % 3)")) << es;
  std::string old =
      convert(src, Language::kHlsl, Stage::kFragment, "main", Language::kGlsl120).code;
  EXPECT_TRUE(has(old, "  int a = slc_imod_int_int(n, 3);")) << old;
  EXPECT_TRUE(has(old,
                  "  float q = float(a) / float(b);\n  q = sign(q) * floor(abs(q));\n"
                  "  return a - b * int(q);"))
      << old;
  EXPECT_TRUE(has(old, "  int k = slc_imod_int_int(-7, 3);")) << old;
  // GLSL's own % means in GLSL ES what it meant: it stays.
  std::string glsl =
      "#version 300 es\nprecision highp float;\nuniform int n;\nout vec4 c;\n"
      "void main() { int a = n % 3; c = vec4(float(a)); }\n";
  es = to_es(glsl, Language::kGlsl, Stage::kFragment);
  EXPECT_TRUE(has(es, "  int a = n % 3;")) << es;
}

// ---- programs -----------------------------------------------------------------------------

// --pair: a GLSL fragment input array that the vertex stage does not write is set, element by
// element, to what a missing input reads (it was an uninitialised global array).
TEST(SecondPass, MissingArrayVaryingIsSet) {
  std::string vs = "void main() { gl_Position = ftransform(); }\n";
  std::string fs =
      "uniform sampler2D s;\nvarying vec2 texCoord[5];\nvarying mat2 rot;\n"
      "void main() { vec4 c = vec4(0.0);\n"
      "  for (int i = 0; i < 5; ++i) c += texture2D(s, rot * texCoord[i]);\n"
      "  gl_FragColor = c; }\n";
  for (Language to : {Language::kGlslEs300, Language::kGlsl120}) {
    sx3d::slc::ProgramOptions po;
    po.common.banner = false;
    auto p = sx3d::slc::convert_program(vs, fs, Language::kGlsl, to, po);
    ASSERT_TRUE(p.ok) << slc_test::errors_of(p.fragment);
    const std::string& f = p.fragment.code;
    EXPECT_TRUE(has(f,
                    "  texCoord = vec2[5](vec2(0.0, 0.0), vec2(0.0, 0.0), vec2(0.0, 0.0), "
                    "vec2(0.0, 0.0), vec2(0.0, 0.0));"))
        << f;
    EXPECT_TRUE(has(f, "  rot = mat2(0.0);")) << f;
    EXPECT_TRUE(has_warning(p.fragment, "fragment input 'texCoord' is not written"));
    auto v = sx3d::slc::validate_program(p.vertex.code, f, to);
    EXPECT_TRUE(v.ok) << v.log << "\n" << p.vertex.code << "\n" << f;
  }
}

// ---- preprocessor -------------------------------------------------------------------------

// __LINE__ (the line of a macro's call where it comes from one), token pasting that makes more
// than one token (s##.xy: uv.xy, as the Microsoft and Cg preprocessors leave it), and defined
// brought into an #if by a macro (#define HAS_X defined(X)).
TEST(SecondPass, PreprocessorLineDefinedAndPasting) {
  std::string src =
      "#define UV(s) s##.xy\n"
      "#define X 1\n"
      "#define HAS_X defined(X)\n"
      "#define HAS_Y defined Y\n"
      "#if HAS_X && !HAS_Y\n"
      "#define GOOD 1\n"
      "#endif\n"
      "#define LINE_OF_HERE __LINE__\n"
      "float4 main(float4 t : TEXCOORD0) : COLOR {\n"
      "  float2 uv = UV(t);\n"
      "  int l = __LINE__;\n"
      "  int m = LINE_OF_HERE;\n"
      "#if defined(GOOD) && __LINE__ == 13\n"
      "  return float4(uv, l, m);\n"
      "#else\n"
      "  return 0;\n"
      "#endif\n"
      "}\n";
  for (Language from : {Language::kHlsl, Language::kCg}) {
    std::string es = to_es(src, from, Stage::kFragment, "main");
    EXPECT_TRUE(has(es,
                    "  vec2 uv = t.xy;\n  int l = 11;\n  int m = 12;\n"
                    "  return vec4(uv, l, m);"))
        << es;
  }
  // GLSL: __VERSION__, and __FILE__ is the source string's number.
  std::string es = to_es(
      "#version 120\n#if __VERSION__ >= 120\n"
      "void main() { gl_FragColor = vec4(float(__LINE__), float(__FILE__), 0.0, 1.0); }\n"
      "#endif\n",
      Language::kGlsl, Stage::kFragment);
  EXPECT_TRUE(has(es, "fragColor = vec4(3.0, 0.0, 0.0, 1.0);")) << es;
  // defined still needs a name.
  sx3d::slc::Options o;
  auto r =
      sx3d::slc::convert("#define D defined\n#if D\n#endif\nfloat4 main() : COLOR { return 0; }",
                         Language::kHlsl, Language::kGlslEs300, Stage::kFragment, o);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(has(r.first_error(), "2:5: defined needs a macro name")) << r.first_error();
}

// ---- DX9 syntax ---------------------------------------------------------------------------

// typedef inside a function, Microsoft's 1.#INF / 1.#QNAN, and an array size with a unary
// minus (static const int N = -2; float4 arr[-N];).
TEST(SecondPass, Dx9TypedefInfinityAndNegatedSizes) {
  std::string src =
      "static const int N = -2;\n"
      "float4 arr[-N];\n"
      "float4 main(float2 uv : TEXCOORD0) : COLOR {\n"
      "  typedef float3 color3;\n"
      "  color3 c = uv.xyx;\n"
      "  float big = 1.#INF;\n"
      "  float small = -1.#INF00;\n"
      "  float nan = 1.#QNAN;\n"
      "  return float4(c, min(big, 1) + max(small, 0)) + arr[1] + (isnan(nan) ? 1 : 0);\n}\n";
  for (Language to : {Language::kGlslEs300, Language::kGlsl120, Language::kHlsl}) {
    std::string out = convert(src, Language::kHlsl, Stage::kFragment, "main", to).code;
    EXPECT_TRUE(has(out, "arr[2];")) << out;
    EXPECT_TRUE(has(out, "3 c = uv.xyx;")) << out;
    EXPECT_TRUE(has(out, " big = 1.0 / 0.0;")) << out;
    EXPECT_TRUE(has(out, " small = -(1.0 / 0.0);")) << out;
    EXPECT_TRUE(has(out, " nan = 0.0 / 0.0;")) << out;
    EXPECT_FALSE(has(out, "  ;\n")) << out;
  }
}

// Neighbour: the integer constants that array sizes fold went by name across scopes: a local
// const int M hides the global M, a parameter or a variable hides it too, and a local's value
// does not outlive its block.
TEST(SecondPass, ArraySizeConstantsAreScoped) {
  std::string src =
      "static const int M = 3;\n"
      "float4 f(int M) { float4 a[2]; a[1] = M; return a[1]; }\n"
      "float4 main(float2 uv : TEXCOORD0) : COLOR {\n"
      "  float4 g[M];\n"
      "  { const int M = 2; float4 l[M + 1]; l[2] = uv.x; g[0] = l[2]; }\n"
      "  float4 h[M];\n"
      "  h[2] = f(1);\n"
      "  return g[0] + h[2];\n}\n";
  std::string es = to_es(src, Language::kHlsl, Stage::kFragment, "main");
  EXPECT_TRUE(has(es, "  vec4 g[3];")) << es;
  EXPECT_TRUE(has(es, "    vec4 l[3];")) << es;
  EXPECT_TRUE(has(es, "  vec4 h[3];")) << es;
  sx3d::slc::Options o;
  o.entry = "main";
  auto r = sx3d::slc::convert(
      "static const int M = 3;\n"
      "float4 main(float2 uv : TEXCOORD0) : COLOR { int M = 2; float4 a[M]; return a[0]; }\n",
      Language::kHlsl, Language::kGlslEs300, Stage::kFragment, o);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(has(r.first_error(), "2:66: array size 'M' is not a constant integer"))
      << r.first_error();
}

// ---- samplers and interfaces ----------------------------------------------------------

// GL_EXT_texture_array's texture2DArray, HLSL's sampler2DArray / tex2DArray, and Unity's
// sampler2D_half / samplerCUBE_float (plain samplers).
TEST(SecondPass, TextureArraysAndSamplerVariants) {
  std::string glsl =
      "#version 120\n#extension GL_EXT_texture_array : enable\n"
      "uniform sampler2DArray layers;\nvarying vec3 uvw;\n"
      "void main() { gl_FragColor = texture2DArray(layers, uvw); }\n";
  std::string es = to_es(glsl, Language::kGlsl, Stage::kFragment);
  EXPECT_TRUE(has(es, "uniform sampler2DArray layers;")) << es;
  EXPECT_TRUE(has(es, "fragColor = texture(layers, uvw);")) << es;
  // GLSL 1.20 keeps the extension (glslang has no GL_EXT_texture_array to check it with).
  sx3d::slc::Options o;
  o.banner = false;
  auto old = sx3d::slc::convert(glsl, Language::kGlsl, Language::kGlsl120, Stage::kFragment, o);
  ASSERT_TRUE(old.ok) << slc_test::errors_of(old);
  EXPECT_TRUE(has(old.code, "#extension GL_EXT_texture_array : enable")) << old.code;
  EXPECT_TRUE(has(old.code, "gl_FragColor = texture2DArray(layers, uvw);")) << old.code;
  std::string cg = convert(glsl, Language::kGlsl, Stage::kFragment, "", Language::kCg).code;
  EXPECT_TRUE(has(cg, "uniform sampler2DARRAY layers;")) << cg;
  EXPECT_TRUE(has(cg, "FragColor = tex2DARRAY(layers, uvw);")) << cg;
  std::string hlsl =
      "sampler2DArray layers;\nsampler2D_half h;\nsamplerCUBE_float c;\n"
      "float4 main(float3 uvw : TEXCOORD0) : COLOR {\n"
      "  return tex2DArray(layers, uvw) + tex2D(h, uvw.xy) + texCUBE(c, uvw);\n}\n";
  es = to_es(hlsl, Language::kHlsl, Stage::kFragment, "main");
  EXPECT_TRUE(has(es,
                  "uniform sampler2DArray layers;\nuniform sampler2D h;\n"
                  "uniform samplerCube c;"))
      << es;
  EXPECT_TRUE(has(es, "return texture(layers, uvw) + texture(h, uvw.xy) + texture(c, uvw);")) << es;
}

// A semantic on a struct-typed member (Inner d : TEXCOORD0;) numbers the inner members from
// it, as fxc does; members without semantics (which other compilers let pass) read 0 and are
// not output, with a warning each.
TEST(SecondPass, StructMemberSemantics) {
  std::string src =
      "struct Inner { float2 uv; float3 n; };\n"
      "struct VIn { float4 p : POSITION; Inner d : TEXCOORD0; };\n"
      "float4 main(VIn i) : POSITION { return i.p + float4(i.d.uv, i.d.n.xy); }\n";
  std::string es = to_es(src, Language::kHlsl, Stage::kVertex, "main");
  EXPECT_TRUE(has(es, "  i_.d.uv = x3d_TexCoord0.xy;\n  i_.d.n = x3d_TexCoord1.xyz;")) << es;
  std::string both =
      "struct Inner { float2 uv; float3 n; };\n"
      "struct VOut { float4 p : POSITION; Inner d : TEXCOORD2; float fog; };\n"
      "struct PIn { Inner d : TEXCOORD2; float fog; };\n"
      "VOut vs(float4 p : POSITION) { VOut o; o.p = p; o.d.uv = p.xy; o.d.n = p.xyz;\n"
      "  o.fog = 1; return o; }\n"
      "float4 ps(PIn i) : COLOR { return float4(i.d.uv + i.d.n.xy, i.fog, 1); }\n";
  auto v = convert(both, Language::kHlsl, Stage::kVertex, "vs");
  EXPECT_TRUE(has(v.code,
                  "  v_TEXCOORD2 = vec4(result.d.uv, 0.0, 1.0);\n"
                  "  v_TEXCOORD3 = vec4(result.d.n, 1.0);"))
      << v.code;
  EXPECT_TRUE(has_warning(v, "'fog' of 'VOut' has no semantic; it is not output"));
  auto f = convert(both, Language::kHlsl, Stage::kFragment, "ps");
  EXPECT_TRUE(has(f.code,
                  "  i_.d.uv = v_TEXCOORD2.xy;\n  i_.d.n = v_TEXCOORD3.xyz;\n"
                  "  i_.fog = 0.0;"))
      << f.code;
  EXPECT_TRUE(has_warning(f, "'fog' of 'PIn' has no semantic; it reads 0"));
  sx3d::slc::ProgramOptions po{sx3d::slc::Options{}, std::string("vs"), std::string("ps")};
  auto p = sx3d::slc::convert_program(both, both, Language::kHlsl, Language::kGlslEs300, po);
  ASSERT_TRUE(p.ok);
  auto link = sx3d::slc::validate_program(p.vertex.code, p.fragment.code, Language::kGlslEs300);
  EXPECT_TRUE(link.ok) << link.log;
}

// ---- lenient forms ----------------------------------------------------------------------

// Partial initialiser lists, as C and fxc take them: the rest is zero, with a warning.
TEST(SecondPass, PartialInitialiserListsAreZeroFilled) {
  std::string src =
      "struct L { float3 dir; float4 col; float power; };\n"
      "static float4 v = {0, 0, 1};\n"
      "static float2 a[3] = {1, 2, 3};\n"
      "static float b[4] = {1, 2};\n"
      "static L light = { float3(0, 0, 1) };\n"
      "static float3x3 m = {1, 0, 0, 0, 1};\n"
      "float4 main(float2 uv : TEXCOORD0) : COLOR {\n"
      "  return v + a[1].xyxy + b[3] + light.col + m[1].xyzz;\n}\n";
  auto r = convert(src, Language::kHlsl, Stage::kFragment, "main");
  EXPECT_TRUE(has(r.code, "vec4 v = vec4(0.0, 0.0, 1.0, 0.0);")) << r.code;
  EXPECT_TRUE(has(r.code, "vec2 a[3] = vec2[3](vec2(1.0, 2.0), vec2(3.0, 0.0), vec2(0.0));"))
      << r.code;
  EXPECT_TRUE(has(r.code, "float b[4] = float[4](1.0, 2.0, 0.0, 0.0);")) << r.code;
  EXPECT_TRUE(has(r.code, "L light = L(vec3(0.0, 0.0, 1.0), vec4(0.0), 0.0);")) << r.code;
  EXPECT_TRUE(has(r.code, "mat3 m = mat3(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0);")) << r.code;
  EXPECT_TRUE(has_warning(r, "initialiser gives 3 of the 4 components of float4; the rest are 0"));
  EXPECT_TRUE(has_warning(r, "initialiser has 2 of the 4 elements; the rest are 0"));
  EXPECT_TRUE(has_warning(r, "initialiser of 'L' has 1 of its 3 members; the rest are 0"));
  // Too many stays an error, with its place.
  sx3d::slc::Options o;
  auto bad =
      sx3d::slc::convert("static float2 v = {1, 2, 3};\nfloat4 main() : COLOR { return v.xyxy; }\n",
                         Language::kHlsl, Language::kGlslEs300, Stage::kFragment, o);
  EXPECT_FALSE(bad.ok);
  EXPECT_TRUE(has(bad.first_error(), "1:19: too many components")) << bad.first_error();
}

// if (float x = p.x): the variable is declared before the if, seen in both branches.
TEST(SecondPass, DeclarationInAnIfCondition) {
  std::string src =
      "float4 main(float4 p : TEXCOORD0) : COLOR {\n"
      "  if (float x = p.x) return x;\n"
      "  else if (int k = (int)p.y) return k;\n"
      "  return 0;\n}\n";
  auto r = convert(src, Language::kHlsl, Stage::kFragment, "main");
  EXPECT_TRUE(has(r.code,
                  "  {\n    float x = p.x;\n    if (bool(x))\n      return vec4(x);\n"
                  "    else {\n      int k = int(p.y);\n      if (bool(k))\n"))
      << r.code;
  EXPECT_TRUE(has_warning(r, "a declaration in an if condition: 'x' is declared before the if"));
  convert(src, Language::kHlsl, Stage::kFragment, "main", Language::kHlsl);
}

// ---- Cg files with geometry programs --------------------------------------------------

// A Cg file that also holds geometry-program code (AttribArray<float4>, emitVertex(p :
// POSITION), TRIANGLE / LINE_ADJ / TRIANGLE_OUT entries, unsigned int): its vertex and
// fragment entries convert, chosen or guessed, and code they do not reach does not stop them.
TEST(SecondPass, CgFileWithGeometryPrograms) {
  std::string src =
      "struct VOut { float4 pos : POSITION; float4 col : COLOR0; };\n"
      "VOut vmain(float4 p : POSITION, uniform float4x4 mvp) {\n"
      "  VOut o; o.pos = mul(mvp, p); o.col = 1; return o; }\n"
      "void emit_one(float4 c, float4 col) { emitVertex(c : POSITION, col : COLOR0); }\n"
      "TRIANGLE TRIANGLE_OUT void gmain(AttribArray<float4> pos : POSITION,\n"
      "                                AttribArray<float4> col : COLOR0) {\n"
      "  for (int i = 0; i < pos.length; i++) emit_one(pos[i], col[i]);\n"
      "  restartStrip();\n}\n"
      "LINE_ADJ\nLINE_OUT void gline(AttribArray<float4> pos : POSITION) {\n"
      "  emitVertex(pos[0] : POSITION); }\n"
      "POINT POINT_OUT void gpoint(AttribArray<float4> pos : POSITION);\n"
      "float4 fmain(float4 col : COLOR0, uniform unsigned int mode,\n"
      "             uniform unsigned int2 pair) : COLOR {\n"
      "  return col * (mode % 2u) + pair.x;\n}\n";
  for (const char* entry : {"", "vmain"}) {
    auto v = convert(src, Language::kCg, Stage::kVertex, entry);
    EXPECT_TRUE(has(v.code, "  o.pos = mvp * p;")) << v.code;
    EXPECT_FALSE(has(v.code, "emit")) << v.code;
    bool noted = false;
    for (const auto& d : v.diagnostics) noted |= has(d.message, "Cg geometry program 'gmain'");
    EXPECT_TRUE(noted) << slc_test::errors_of(v);
  }
  for (const char* entry : {"", "fmain"}) {
    auto f = convert(src, Language::kCg, Stage::kFragment, entry);
    EXPECT_TRUE(has(f.code, "uniform uint mode;\nuniform uvec2 pair;")) << f.code;
    EXPECT_TRUE(has(f.code, "  return col * float(mode % 2u) + float(pair.x);")) << f.code;
  }
  // A helper that does emit, asked for as the entry, names what it calls.
  sx3d::slc::Options o;
  o.entry = "emit_one";
  auto r = sx3d::slc::convert(src, Language::kCg, Language::kGlslEs300, Stage::kFragment, o);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(has(r.first_error(), "4:39: undeclared function 'emitVertex'")) << r.first_error();
}

}  // namespace

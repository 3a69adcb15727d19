// The cases of tests/browser/slc_meaning.test.js (its header says what they compare). Each:
//   id, from ('hlsl' | 'cg' | 'glsl'), vs, fs (sources; vsEntry / fsEntry for Cg and HLSL),
//   ref: {vs, fs}, GLSL ES (1.00 or 3.00) drawn as written,
//   uniforms: name -> value (matrices as rows; NAME_rowK gives a reference row K of NAME),
//   draw: 'quad' (default: two triangles over the framebuffer) or 'ids' (a 4-vertex strip from
//         gl_VertexID, 2 instances, no attributes),
//   mutants: [{what, stage, find, replace}]: the wrong output an old bug gave, made from the
//         converted text by a regular expression; it must differ from the reference.
export const W = 8, H = 6;

// ---- shared stages ----------------------------------------------------------------------
// Position and TEXCOORD0 straight through: uv is (0, 0) at the bottom left, (1, 1) top right.
const D3D_VS = `void vs(float4 p : POSITION, float2 uv : TEXCOORD0,
        out float4 oPos : POSITION, out float2 oUv : TEXCOORD0) { oPos = p; oUv = uv; }`;
const REF_VS = `#version 300 es
in vec4 x3d_Vertex;
in vec4 x3d_TexCoord0;
out vec2 uv;
void main() { gl_Position = x3d_Vertex; uv = x3d_TexCoord0.xy; }`;
const refFs = (decls, body) => `#version 300 es
precision highp float;
precision highp int;
in vec2 uv;
out vec4 colour;
${decls}
void main() { ${body} }`;
// The cube map's face colours (lib/slc/meaning.js FACES), picked by the major axis.
const CUBE_FACE = `vec4 face(vec3 d) {
  vec3 a = abs(d);
  if (a.x > a.y && a.x > a.z) return d.x > 0.0 ? vec4(1, 0, 0, 1) : vec4(0, 1, 0, 1);
  if (a.y > a.z) return d.y > 0.0 ? vec4(0, 0, 1, 1) : vec4(1, 1, 0, 1);
  return d.z > 0.0 ? vec4(0, 1, 1, 1) : vec4(1, 0, 1, 1);
}
`;
const GLSL100_VS = `attribute vec4 position;
attribute vec2 texcoord;
varying vec2 uv;
void main() { uv = texcoord; gl_Position = position; }`;

// HLSL / Cg fragment stage with the shared vertex stage.
const d3d = (id, from, fs, ref, extra = {}) => ({
  id, from, vs: D3D_VS, vsEntry: 'vs', fs, fsEntry: 'main', ref: { vs: REF_VS, fs: ref }, ...extra,
});

// Non-symmetric matrices, so that an order or a transpose shows.
const R3 = [[1, 2, 0.5], [-1, 0.25, 3], [0.75, -2, 1.5]];
const M4 = [[1, 2, 3, 4], [0.5, -1, 1.5, -2], [0.25, 0.75, -0.5, 2.5], [-3, 1, 0.125, 0.5]];
const T4 = [[0.5, 0.1, 0, 0.2], [0.3, 0.9, 0.1, 0], [0.1, 0.2, 0.7, 0.3], [0, 0, 0.5, 1]];

export const cases = [
  // ---- HLSL ------------------------------------------------------------------------------
  // float2x2 m = 1.0 and float2x2(0.5) fill all four elements (GLSL's mat2(1.0) is the
  // identity).
  d3d('hlsl matrix from a scalar fills it', 'hlsl',
      `float4 main(float2 uv : TEXCOORD0) : COLOR {
  float2x2 m = 1.0;
  float2x2 n = float2x2(0.5);
  float3x3 z = 0;
  return float4(mul(m, uv), mul(n, uv).x, mul(z, uv.xyx).y + 1);
}`,
      refFs('', 'float s = uv.x + uv.y; colour = vec4(s, s, 0.5 * s, 1.0);'),
      { mutants: [{ what: 'float2x2 m = 1.0 as mat2(1.0)', find: 'mat2\\(vec2\\(1\\.0\\), vec2\\(1\\.0\\)\\)', replace: 'mat2(1.0)' }] }),
  // mul(M, v) is M v, mul(v, M) is v^T M, M[i] is row i, _m02 / _34 pick row and column,
  // float2x2(1, 2, 3, 4) has the rows (1, 2) and (3, 4). The reference reads the rows as vectors.
  d3d('hlsl mul order, rows and element names', 'hlsl',
      `float3x3 R;
float4x4 M;
float4 main(float2 uv : TEXCOORD0) : COLOR {
  float3 v = float3(uv, 1);
  float3 a = mul(R, v);
  float3 b = mul(v, R);
  float4 r1 = M[1];
  float e = M._m02 + M._34 * 10;
  float2x2 k = float2x2(1, 2, 3, 4);
  float2 kv = mul(k, uv);
  float3x3 t = transpose(R);
  return float4(a.x + b.y, a.z - b.x, dot(r1, float4(uv, uv)) + e, kv.x - kv.y * 0.5 + t[0].y);
}`,
      refFs('uniform vec3 R_row0, R_row1, R_row2;\nuniform vec4 M_row0, M_row1, M_row2, M_row3;',
            `vec3 v = vec3(uv, 1.0);
  vec3 a = vec3(dot(R_row0, v), dot(R_row1, v), dot(R_row2, v));
  vec3 b = v.x * R_row0 + v.y * R_row1 + v.z * R_row2;
  float e = M_row0.z + M_row2.w * 10.0;
  vec2 kv = vec2(uv.x + 2.0 * uv.y, 3.0 * uv.x + 4.0 * uv.y);
  colour = vec4(a.x + b.y, a.z - b.x, dot(M_row1, vec4(uv, uv)) + e, kv.x - kv.y * 0.5 + R_row1.x);`),
      { uniforms: { R: R3, M: M4 },
        mutants: [{ what: 'mul(v, M) as M * v', find: 'R \\* v', replace: 'v * R' }] }),
  // A written uniform's private copy goes by declaration: the block's own tint is read in the
  // block, f's val += 1 changes f's parameter only, g(tint) doubles the copy.
  d3d('hlsl written uniforms are copied by declaration', 'hlsl',
      `float4 tint;
float val;
void f(float val) { val += 1; }
void g(inout float4 c) { c *= 2; }
float4 main(float2 uv : TEXCOORD0) : COLOR {
  float4 c = float4(uv, 0.25, 1);
  { float4 tint = c * 2; c = tint; }
  f(val);
  g(tint);
  return c * val + tint;
}`,
      refFs('uniform vec4 tint;\nuniform float val;',
            'vec4 c = vec4(uv, 0.25, 1.0) * 2.0; colour = c * val + tint * 2.0;'),
      { uniforms: { tint: [0.1, 0.2, 0.3, 0.4], val: 0.5 },
        mutants: [{ what: 'the block reads the global copy', find: 'c = tint;', replace: 'c = tint_copy;' }] }),
  // input is reserved in GLSL: the uniform is input_, its written copy another name.
  d3d('hlsl written uniform with a reserved name', 'hlsl',
      `float input;
float4 main(float2 uv : TEXCOORD0) : COLOR { input *= 2; return float4(input + uv.x, input, 0, 1); }`,
      refFs('uniform float input_;', 'colour = vec4(2.0 * input_ + uv.x, 2.0 * input_, 0.0, 1.0);'),
      { uniforms: { input_: 0.3 } }),
  // The binding table binds the global worldViewProj (to x3d_ProjectionMatrix *
  // x3d_ModelViewMatrix), not xform's parameter: xform(texViewProj, p) is texViewProj p.
  {
    id: 'hlsl binding table goes by declaration', from: 'hlsl',
    vs: `float4x4 worldViewProj;
float4x4 texViewProj;
float4 xform(float4x4 worldViewProj, float4 p) { return mul(worldViewProj, p); }
void vs(float4 p : POSITION, out float4 o : POSITION, out float4 t : TEXCOORD0) {
  o = mul(worldViewProj, p);
  t = xform(texViewProj, p);
}`, vsEntry: 'vs',
    fs: 'float4 main(float4 t : TEXCOORD0) : COLOR { return t; }', fsEntry: 'main',
    ref: {
      vs: `#version 300 es
in vec4 x3d_Vertex;
uniform mat4 x3d_ModelViewMatrix, x3d_ProjectionMatrix;
uniform vec4 texViewProj_row0, texViewProj_row1, texViewProj_row2, texViewProj_row3;
out vec4 t;
void main() {
  gl_Position = x3d_ProjectionMatrix * x3d_ModelViewMatrix * x3d_Vertex;
  vec4 p = x3d_Vertex;
  t = vec4(dot(texViewProj_row0, p), dot(texViewProj_row1, p), dot(texViewProj_row2, p), dot(texViewProj_row3, p));
}`,
      fs: '#version 300 es\nprecision highp float;\nin vec4 t;\nout vec4 colour;\nvoid main() { colour = t; }',
    },
    // The quad shrunk and moved by the model-view matrix, so pixels outside it stay clear.
    uniforms: { texViewProj: T4, x3d_ModelViewMatrix: [[0.5, 0, 0, 0.25], [0, 0.75, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],
                x3d_ProjectionMatrix: [[1, 0, 0, 0], [0, 1, 0, -0.1], [0, 0, 1, 0], [0, 0, 0, 1]] },
    mutants: [{ what: "xform's parameter bound to the built-in matrices", stage: 'vertex',
                find: 'return worldViewProj \\* p;', replace: 'return x3d_ProjectionMatrix * x3d_ModelViewMatrix * p;' }],
  },
  // D3D9's VPOS: pixel column from the left, row from the top, at the pixels' corners.
  d3d('hlsl VPOS counts rows from the top', 'hlsl',
      'float4 main(float2 vp : VPOS) : COLOR { return float4(vp, vp.x * 0.5 + vp.y, 1); }',
      refFs('', `vec2 px = vec2(floor(gl_FragCoord.x), float(${H - 1}) - floor(gl_FragCoord.y));
  colour = vec4(px, px.x * 0.5 + px.y, 1.0);`),
      { mutants: [{ what: 'VPOS as gl_FragCoord.xy', find: 'vp_ = vec2\\(gl_FragCoord[^;]*;', replace: 'vp_ = gl_FragCoord.xy;' }] }),
  // SV_Position: from the top too, at the pixels' centres.
  d3d('hlsl SV_Position counts rows from the top', 'hlsl',
      'float4 main(float4 p : SV_Position) : SV_Target { return float4(p.xy, 0, 1); }',
      refFs('', `colour = vec4(floor(gl_FragCoord.x) + 0.5, float(${H - 1}) - floor(gl_FragCoord.y) + 0.5, 0.0, 1.0);`)),
  // HLSL's ddy follows Direct3D's y, down the screen: uv.y falls by 1/H a row.
  d3d('hlsl ddy is down the screen', 'hlsl',
      'float4 main(float2 uv : TEXCOORD0) : COLOR { return float4(ddx(uv.x), ddy(uv.y), ddy(uv.x * 3), ddx(uv.y) + 1); }',
      refFs('', `colour = vec4(1.0 / ${W}.0, -1.0 / ${H}.0, 0.0, 1.0);`),
      { mutants: [{ what: "ddy with OpenGL's sign", find: '-dFdy\\(', replace: 'dFdy(' }] }),
  // HLSL's integer % keeps the dividend's sign (C's truncation): n = -4..3 over x, m = -3..2
  // over y.
  d3d('hlsl integer % with negative operands', 'hlsl',
      `float4 main(float2 uv : TEXCOORD0) : COLOR {
  int n = (int)floor(uv.x * 8) - 4;
  int m = (int)floor(uv.y * 6) - 3;
  int a = n % 3;
  int b = (n * 5) % (m == 0 ? 7 : m);
  int c = n;
  c %= -2;
  int2 d = int2(n, m) % int2(-3, 2);
  return float4(a, b, c, d.x * 10 + d.y);
}`,
      refFs('', `int n = int(floor(uv.x * 8.0)) - 4;
  int m = int(floor(uv.y * 6.0)) - 3;
  int q = (m == 0 ? 7 : m);
  // x % y = x - y * trunc(x / y), written with floats (exact for these small numbers).
  float a = float(n) - 3.0 * trunc(float(n) / 3.0);
  float b = float(n * 5) - float(q) * trunc(float(n * 5) / float(q));
  float c = float(n) + 2.0 * trunc(float(n) / -2.0);
  float dx = float(n) + 3.0 * trunc(float(n) / -3.0);
  float dy = float(m) - 2.0 * trunc(float(m) / 2.0);
  colour = vec4(a, b, c, dx * 10.0 + dy);`),
      { mutants: [{ what: "GLSL's own % (undefined for negatives)", find: '\\(abs\\(n\\) % 3\\) \\* sign\\(n\\)', replace: 'n % 3' }] }),
  // tex2D, tex2Dlod and tex2Dproj of a known texture; the reference fetches the texels by
  // index (NEAREST, every lookup a quarter texel or more from an edge).
  d3d('hlsl tex2D, tex2Dlod, tex2Dproj', 'hlsl',
      `sampler2D s;
float4 main(float2 uv : TEXCOORD0) : COLOR {
  return tex2D(s, uv) * 0.5 + tex2Dlod(s, float4(uv.x + 0.25, uv.y, 0, 0)) * 0.25
       + tex2Dproj(s, float4(uv * 3, 0, 3)).zyxw * 0.25;
}`,
      refFs('uniform sampler2D s;', `ivec2 size = ivec2(4, 3);
  ivec2 t = ivec2(uv * vec2(size));
  ivec2 t2 = ivec2(vec2(uv.x + 0.25, uv.y) * vec2(size)) % size;
  colour = texelFetch(s, t, 0) * 0.5 + texelFetch(s, t2, 0) * 0.25 + texelFetch(s, t, 0).zyxw * 0.25;`)),
  // Swizzle stores: matrix elements (m._11_12 = ...), a matrix row's part (k[1].xy = ...), a
  // vector's write mask.
  d3d('hlsl swizzle and matrix element stores', 'hlsl',
      `float4 main(float2 uv : TEXCOORD0) : COLOR {
  float4x4 m = 0;
  m._11_12 = uv;
  m._m21_m33 += uv;
  float3x3 k = 0;
  k[1].xy = uv.yx;
  k[2].z += 0.5;
  float4 v = 0;
  v.zx = uv;
  v.w = 1;
  return float4(m._12 * 2 + m._m21, m._m33 * 3 + k._22, k._21 - k._33, v.x * 4 + v.z + v.w);
}`,
      refFs('', 'colour = vec4(2.0 * uv.y + uv.x, 3.0 * uv.y + uv.x, uv.y - 0.5, 4.0 * uv.y + uv.x + 1.0);')),
  // Matrix parts as out / inout arguments: m._11_12, a part of a row, a whole row.
  d3d('hlsl matrix parts as out and inout arguments', 'hlsl',
      `void g(inout float2 c) { c = c * 2 + 1; }
void r(out float3 k, float2 uv) { k = float3(uv, 3); }
float4 main(float2 uv : TEXCOORD0) : COLOR {
  float4x4 m = 0;
  m._11_12 = uv;
  g(m._11_12);
  float3x3 n = 0;
  n[1] = float3(uv.yx, 1);
  g(n[1].xy);
  r(n[2], uv * 3);
  return float4(m._11 + m._12 * 10, n._21 - n._22 * 3, n._31 + n._32 * 5, n._33 + n._23);
}`,
      refFs('', `vec2 m = uv * 2.0 + 1.0;
  vec2 n1 = uv.yx * 2.0 + 1.0;
  colour = vec4(m.x + m.y * 10.0, n1.x - n1.y * 3.0, 3.0 * uv.x + 15.0 * uv.y, 3.0 + 1.0);`)),
  // SV_VertexID / SV_InstanceID are what the draw counts: a strip of 4 vertices drawn twice,
  // instance k covering the k-th half of the framebuffer.
  {
    id: 'hlsl SV_VertexID and SV_InstanceID', from: 'hlsl', draw: 'ids',
    vs: `void vs(uint id : SV_VertexID, uint inst : SV_InstanceID, out float4 p : POSITION, out float4 c : TEXCOORD0) {
  float x = (float)(id % 2) + (float)inst - 1;
  float y = (float)(id / 2) * 2 - 1;
  p = float4(x, y, 0, 1);
  c = float4(id % 2, id / 2, inst, 1);
}`, vsEntry: 'vs',
    fs: 'float4 main(float4 c : TEXCOORD0) : COLOR { return c; }', fsEntry: 'main',
    ref: {
      vs: `#version 300 es
out vec4 c;
void main() {
  int id = gl_VertexID, inst = gl_InstanceID;
  gl_Position = vec4(float(id % 2 + inst - 1), float(id / 2) * 2.0 - 1.0, 0.0, 1.0);
  c = vec4(float(id % 2), float(id / 2), float(inst), 1.0);
}`,
      fs: '#version 300 es\nprecision highp float;\nin vec4 c;\nout vec4 colour;\nvoid main() { colour = c; }',
    },
  },
  // Intrinsics whose GLSL namesake means something else: fmod keeps x's sign (GLSL's mod
  // floors), atan2(y, x) is atan(y, x), lerp, frac of negatives, saturate, rsqrt, clip.
  d3d('hlsl fmod, atan2, lerp, frac, saturate, clip', 'hlsl',
      `float4 main(float2 uv : TEXCOORD0) : COLOR {
  clip(uv.x - 0.1);
  float x = uv.x * 8 - 4;
  float2 f = fmod(float2(x, -x), 1.5);
  float a = atan2(uv.y, -uv.x);
  return float4(f, a + lerp(uv.x, uv.y, 0.25), frac(-x) + saturate(x) + rsqrt(uv.y * 4));
}`,
      refFs('', `if (uv.x < 0.1) discard;
  float x = uv.x * 8.0 - 4.0;
  vec2 f = sign(vec2(x, -x)) * mod(abs(vec2(x, -x)), 1.5);
  // atan2(y, x) with x < 0 (uv.x > 0): the angle of (-uv.x, uv.y), in (pi/2, pi).
  float a = 3.14159265 - atan(uv.y / uv.x);
  colour = vec4(f, a + uv.x * 0.75 + uv.y * 0.25, (-x - floor(-x)) + clamp(x, 0.0, 1.0) + 1.0 / sqrt(uv.y * 4.0));`),
      { mutants: [{ what: "fmod as GLSL's mod", find: '= slc_fmod\\(', replace: '= mod(' }] }),
  // Constants and initialisers: a const matrix from rows keeps its rows (now written as
  // reordered components), a local const from a uniform, a static const array of non-constants,
  // a partial initialiser list (the rest is 0).
  d3d('hlsl const matrices, const from a uniform, initialiser lists', 'hlsl',
      `float4 tint;
const static float3x3 R = float3x3(float3(1, 0, 0), float3(0, 0.8, 0.6), float3(0, -0.6, 0.8));
static const float3 axis = float3(0, 1, 0);
const static float3x3 S = float3x3(axis, axis.zxy, -axis);
static float4 C = 1;
static const float4 arr[2] = { C, C * 0.5 };
static float4 v = {0, 0.25, 1};
float4 main(float2 uv : TEXCOORD0) : COLOR {
  const float k = tint.a * 2;
  float3 n = float3(uv, 1);
  float3 a = mul(R, n);
  float3 b = mul(S, n);
  return float4(a.y + b.x, a.z - b.z * 0.5 + k, arr[1].x + v.y, v.z + v.w + b.y);
}`,
      // a = (n.x, 0.8 n.y + 0.6, -0.6 n.y + 0.8); b = (n.y, 1, -n.y).
      refFs('uniform vec4 tint;', `colour = vec4(0.8 * uv.y + 0.6 + uv.y, -0.6 * uv.y + 0.8 + 0.5 * uv.y + 2.0 * tint.w,
                0.75, 2.0);`),
      { uniforms: { tint: [0.1, 0.2, 0.3, 0.4] } }),
  // DX9 syntax and the preprocessor: token pasting into more than one token, defined from a
  // macro, __LINE__, typedef in a function, 1.#INF, an array size -N, a declaration in an if.
  (() => {
    const fs = `#define UV(s) s##.xy
#define X 1
#define HAS_X defined(X)
#if HAS_X
#define GAIN 2
#else
#define GAIN 0
#endif
static const int N = -2;
static float4 arr[-N] = {1, 2, 3, 4, 5, 6, 7, 8};
float4 main(float4 t : TEXCOORD0) : COLOR {
  typedef float3 color3;
  color3 c = UV(t).xyx;
  float big = 1.#INF;
  int l = __LINE__;
  if (float x = t.x - 0.5) c.z = x;
  return float4(c * GAIN, min(big, 3) + l * 0.01 + arr[1].y);
}`;
    const line = fs.split('\n').findIndex((l) => l.includes('int l = __LINE__')) + 1;
    return d3d('hlsl preprocessor and DX9 syntax', 'hlsl', fs,
               refFs('', `colour = vec4(2.0 * uv, 2.0 * (uv.x - 0.5), 3.0 + ${line}.0 * 0.01 + 6.0);`));
  })(),
  // A semantic on a struct-typed member numbers the inner members from it (TEXCOORD2, 3) on
  // both sides of the pair; a member without a semantic reads 0 in the fragment stage.
  {
    id: 'hlsl struct member semantics across the pair', from: 'hlsl', vsEntry: 'vs', fsEntry: 'ps',
    vs: `struct Inner { float2 uv; float3 n; };
struct VOut { float4 p : POSITION; Inner d : TEXCOORD2; float fog; };
VOut vs(float4 p : POSITION, float2 uv : TEXCOORD0) {
  VOut o; o.p = p; o.d.uv = uv; o.d.n = float3(uv.yx, 0.5); o.fog = 1; return o; }`,
    fs: `struct Inner { float2 uv; float3 n; };
struct PIn { Inner d : TEXCOORD2; float fog; };
float4 ps(PIn i) : COLOR { return float4(i.d.uv + i.d.n.xy * 2, i.d.n.z, i.fog + 0.5); }`,
    ref: { vs: REF_VS, fs: refFs('', 'colour = vec4(uv + 2.0 * uv.yx, 0.5, 0.5);') },
  },
  // texCUBE through a samplerCUBE_float, tex2D through a sampler2D_half, tex2DArray: the
  // reference picks the cube face by the major axis by hand (no two of |x|, |y|, |z| are equal
  // at any pixel) and the array layer by index.
  d3d('hlsl texCUBE, sampler2D_half, tex2DArray', 'hlsl',
      `samplerCUBE_float c;
sampler2D_half h;
sampler2DArray layers;
float4 main(float2 uv : TEXCOORD0) : COLOR {
  float3 d = float3(uv * 2 - 1, 0.3);
  float3 e = float3(0.3, d.y, d.x);
  return texCUBE(c, d) * 0.5 + texCUBE(c, e) * 0.25
       + tex2D(h, uv) * 0.125 + tex2DArray(layers, float3(uv, floor(uv.x * 3))) * 0.125;
}`,
      refFs(CUBE_FACE + 'uniform sampler2D h;\nuniform highp sampler2DArray layers;',
            `vec3 d = vec3(uv * 2.0 - 1.0, 0.3);
  vec3 e = vec3(0.3, d.y, d.x);
  colour = face(d) * 0.5 + face(e) * 0.25 + texelFetch(h, ivec2(uv * vec2(4.0, 3.0)), 0) * 0.125
         + texelFetch(layers, ivec3(0, 0, int(floor(uv.x * 3.0))), 0) * 0.125;`)),
  // Non-square matrices (float4x3 is 4 rows of 3: a mat3x4 in GLSL), vector ?: component by
  // component, integer division, implicit truncation, sincos, any / all.
  d3d('hlsl non-square matrices, vector ?:, sincos, promotions', 'hlsl',
      `float4x3 W;
float3x4 Q;
float4 main(float2 uv : TEXCOORD0) : COLOR {
  float f = 7 / 2;
  int i = -7 / 2;
  float2 t = uv > 0.5 ? float2(1, 2) : float2(3, 4);
  float3 v = float4(uv, 0.25, 9);
  float s, c;
  sincos(uv.x, s, c);
  float3 w = mul(float4(uv, 1, 1), W);
  float3 q = mul(Q, float4(uv, 1, 1));
  float3 r = W[2];
  float2x3 k = float2x3(1, 2, 3, 4, 5, 6);
  float3 kv = mul(uv, k);
  bool b = any(uv > 0.7) && !all(uv > 0.7);
  return float4(f + i + t.x * 10 + t.y, v.z + s * c + w.y + r.z, q.z + kv.z + b, Q._24 + W._32);
}`,
      refFs('uniform vec3 W_row0, W_row1, W_row2, W_row3;\nuniform vec4 Q_row0, Q_row1, Q_row2;',
            `vec2 t = vec2(uv.x > 0.5 ? 1.0 : 3.0, uv.y > 0.5 ? 2.0 : 4.0);
  vec3 w = uv.x * W_row0 + uv.y * W_row1 + W_row2 + W_row3;
  vec4 p = vec4(uv, 1.0, 1.0);
  float kz = 3.0 * uv.x + 6.0 * uv.y;
  float b = (uv.x > 0.7) != (uv.y > 0.7) ? 1.0 : 0.0;
  colour = vec4(3.0 - 3.0 + t.x * 10.0 + t.y, 0.25 + sin(uv.x) * cos(uv.x) + w.y + W_row2.z,
                dot(Q_row2, p) + kz + b, Q_row1.w + W_row2.y);`),
      { uniforms: { W: [[1, 0.5, -1], [2, 0.25, 0.75], [-0.5, 1.5, 0.125], [0.3, -0.2, 1]],
                    Q: [[0.5, 1, -1, 2], [0.25, -0.5, 1.5, 0.75], [1, 2, 3, -0.25]] } }),
  // Matrix * matrix is element by element in HLSL (matrixCompMult); rows stored through a
  // dynamic index (m[i] = ...), elements read by loop indices (M[r][c]), a scalar swizzle
  // smeared to a float4, p.x++, == on vectors.
  d3d('hlsl element-wise matrix product, dynamic rows, smearing', 'hlsl',
      `float4x4 M;
sampler2D s;
float4 main(float2 uv : TEXCOORD0) : COLOR {
  float2x2 a = float2x2(1, 2, 3, 4);
  float2x2 b = float2x2(uv.x, 1, 0.5, uv.y);
  float2x2 e = a * b;
  float3x3 m = 0;
  for (int i = 0; i < 3; i++) m[i] = float3(i, i * 2, uv.x);
  float acc = 0;
  for (int r = 0; r < 4; r++) for (int c = 0; c < 4; c++) acc += M[r][c] * (r * 4 + c);
  float4x4 N = M;
  N[2] = float4(uv, uv);
  N[1][3] = 5;
  float2 p = uv; p.x++;
  bool2 eq = uv == uv.yx;
  float4 g = tex2D(s, uv).r;
  return float4(e._12 + e._21, m._32 + m._23 + m._31, acc + N._43 + N._24 + N._31, p.x + eq.x + g.y);
}`,
      // sum of M[r][c] (4r + c) over M4 is 29.5; e = (1 uv.x, 2 1; 3 0.5, 4 uv.y).
      refFs('uniform sampler2D s;', `float r = texelFetch(s, ivec2(uv * vec2(4.0, 3.0)), 0).r;
  colour = vec4(2.0 + 1.5, 4.0 + uv.x + 2.0, 29.5 + 0.125 + 5.0 + uv.x, uv.x + 1.0 + r);`),
      { uniforms: { M: M4 },
        mutants: [{ what: "a * b as GLSL's matrix product", find: 'matrixCompMult\\(a, b\\)', replace: 'a * b' }] }),
  // Uniform arrays and structs, register(), VFACE (the quad faces the viewer), saturate,
  // sign, step.
  d3d('hlsl uniform arrays and structs, VFACE', 'hlsl',
      `float4 tint : register(c0);
float4 lights[3];
struct L { float3 dir; float power; };
L light;
float4 main(float2 uv : TEXCOORD0, float face : VFACE) : COLOR {
  float4 sum = 0;
  for (int i = 0; i < 3; ++i) sum += lights[i] * (i + 1);
  float3 n = normalize(float3(uv, 1));
  float d = saturate(dot(n, light.dir)) * light.power;
  float4 c = tint;
  c.rgb *= d;
  return sum + c + (face > 0 ? 0.5 : -0.5) + sign(uv.x - 0.5) + step(0.5, uv.y);
}`,
      refFs('uniform vec4 tint;\nuniform vec4 lights[3];\nuniform vec3 dir;\nuniform float power;',
            `vec4 sum = lights[0] + 2.0 * lights[1] + 3.0 * lights[2];
  float d = clamp(dot(vec3(uv, 1.0) / length(vec3(uv, 1.0)), dir), 0.0, 1.0) * power;
  colour = sum + vec4(tint.xyz * d, tint.w) + 0.5 + (uv.x > 0.5 ? 1.0 : -1.0) + (uv.y >= 0.5 ? 1.0 : 0.0);`),
      { uniforms: { tint: [0.1, 0.2, 0.3, 0.4], lights: [[1, 0, 0, 0.5], [0, 0.25, 0, 1], [0, 0, 0.125, -1]],
                    'light.dir': [0.6, 0, 0.8], 'light.power': 1.5, dir: [0.6, 0, 0.8], power: 1.5 } }),
  // HLSL intrinsics that GLSL has not, or has another way: clip of a vector (any component
  // below 0), lit, modf, ldexp, log10, determinant of a matrix from rows, dst.
  d3d('hlsl clip of a vector, lit, modf, ldexp, log10, dst', 'hlsl',
      `float4 main(float2 uv : TEXCOORD0) : COLOR {
  clip(float3(uv.x - 0.2, uv.y - 0.3, 1));
  float4 l = lit(uv.x - 0.3, uv.y - 0.2, 4);
  float ip;
  float fr = modf(uv.x * 5 - 2, ip);
  float e = 3;
  float3x3 R = float3x3(1, 2, 0, 0, 1, 3, 2, 0, 1);
  return float4(l.y + l.z * 0.5, fr + ip * 0.1, ldexp(uv.y, e) + log10(uv.x * 100) + determinant(R),
                dst(uv.xyxy, uv.yxyx).w);
}`,
      refFs('', `if (uv.x < 0.2 || uv.y < 0.3) discard;
  float nl = uv.x - 0.3, nh = uv.y - 0.2;
  float spec = (nl < 0.0 || nh < 0.0) ? 0.0 : nh * nh * nh * nh;
  float x = uv.x * 5.0 - 2.0, ip = trunc(x);
  // det of the rows (1, 2, 0), (0, 1, 3), (2, 0, 1) is 1 + 12.
  colour = vec4(max(nl, 0.0) + spec * 0.5, (x - ip) + ip * 0.1, uv.y * 8.0 + log(uv.x * 100.0) / log(10.0) + 13.0, uv.x);`)),
  // ---- Cg --------------------------------------------------------------------------------
  // Cg's matrices are HLSL's: mul order, rows, float2x2(1, 2, 3, 4).
  d3d('cg mul order and rows', 'cg',
      `float4 main(float2 uv : TEXCOORD0, uniform float3x3 R, uniform float4x4 M) : COLOR {
  float3 v = float3(uv, 1);
  float3 a = mul(R, v);
  float3 b = mul(v, R);
  float2x2 k = float2x2(1, 2, 3, 4);
  float2 kv = mul(k, uv);
  return float4(a.x + b.y, a.z - b.x, dot(M[1], float4(uv, uv)) + M._m02, kv.x - kv.y * 0.5);
}`,
      refFs('uniform vec3 R_row0, R_row1, R_row2;\nuniform vec4 M_row0, M_row1;',
            `vec3 v = vec3(uv, 1.0);
  vec3 a = vec3(dot(R_row0, v), dot(R_row1, v), dot(R_row2, v));
  vec3 b = v.x * R_row0 + v.y * R_row1 + v.z * R_row2;
  vec2 kv = vec2(uv.x + 2.0 * uv.y, 3.0 * uv.x + 4.0 * uv.y);
  colour = vec4(a.x + b.y, a.z - b.x, dot(M_row1, vec4(uv, uv)) + M_row0.z, kv.x - kv.y * 0.5);`),
      { uniforms: { R: R3, M: M4 } }),
  // Cg's ddy is OpenGL's (up the screen); WPOS is gl_FragCoord.
  d3d('cg ddy is up the screen, WPOS is gl_FragCoord', 'cg',
      'float4 main(float2 uv : TEXCOORD0, float4 wp : WPOS) : COLOR { return float4(ddx(uv.x), ddy(uv.y), wp.xy); }',
      refFs('', `colour = vec4(1.0 / ${W}.0, 1.0 / ${H}.0, gl_FragCoord.xy);`),
      { mutants: [{ what: "ddy with Direct3D's sign", find: 'dFdy\\(', replace: '-dFdy(' }] }),
  // tex2D and write masks.
  d3d('cg tex2D and write masks', 'cg',
      `float4 main(float2 uv : TEXCOORD0, uniform sampler2D s) : COLOR {
  float4 c = tex2D(s, uv);
  float4 o = 0;
  o.wy = c.xz;
  o.xz = uv.yx;
  return o;
}`,
      refFs('uniform sampler2D s;', 'vec4 c = texelFetch(s, ivec2(uv * vec2(4.0, 3.0)), 0); colour = vec4(uv.y, c.z, uv.x, c.x);')),
  // A Cg file that also holds geometry programs (AttribArray, emitVertex, TRIANGLE_OUT): its
  // vertex and fragment entries still convert, and draw.
  {
    id: 'cg file with geometry programs', from: 'cg', vsEntry: 'vmain', fsEntry: 'fmain',
    vs: `struct VOut { float4 pos : POSITION; float4 col : COLOR0; };
VOut vmain(float4 p : POSITION, float2 uv : TEXCOORD0, uniform float4x4 mvp) {
  VOut o; o.pos = mul(mvp, p); o.col = float4(uv, 0.5, 1); return o; }
void emit_one(float4 c, float4 col) { emitVertex(c : POSITION, col : COLOR0); }
TRIANGLE TRIANGLE_OUT void gmain(AttribArray<float4> pos : POSITION,
                                 AttribArray<float4> col : COLOR0) {
  for (int i = 0; i < pos.length; i++) emit_one(pos[i], col[i]);
  restartStrip();
}`,
    fs: `float4 fmain(float4 col : COLOR0, uniform unsigned int mode, uniform unsigned int2 pair) : COLOR {
  return col * (mode % 2u) + pair.y;
}`,
    ref: { vs: REF_VS, fs: refFs('', 'colour = vec4(uv, 0.5, 1.0) + 2.0;') },
    uniforms: { mvp: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], mode: 3, pair: [5, 2] },
  },
  // Cg's texCUBE.
  d3d('cg texCUBE', 'cg',
      `float4 main(float2 uv : TEXCOORD0, uniform samplerCUBE c) : COLOR {
  return texCUBE(c, float3(0.3, uv.yx * 2 - 1)).zyxw;
}`,
      refFs(CUBE_FACE, 'colour = face(vec3(0.3, uv.yx * 2.0 - 1.0)).zyxw;')),
  // Cg vertex stage: the binding table's modelViewProjection and glstate.matrix.modelview[0]
  // are X_ITE's matrices; half and fixed are float.
  {
    id: 'cg binding table and glstate', from: 'cg', vsEntry: 'vmain', fsEntry: 'fmain',
    vs: `void vmain(float4 p : POSITION, float2 uv : TEXCOORD0, uniform float4x4 modelViewProjection,
           out float4 o : POSITION, out float4 c : COLOR0, out float2 t : TEXCOORD0) {
  o = mul(modelViewProjection, p);
  c = mul(glstate.matrix.modelview[0], p);
  t = uv;
}`,
    fs: `half4 fmain(half4 c : COLOR0, float2 t : TEXCOORD0) : COLOR {
  fixed k = 0.5;
  return c * k + half4(t, 0, 0);
}`,
    ref: {
      vs: `#version 300 es
in vec4 x3d_Vertex;
in vec4 x3d_TexCoord0;
uniform vec4 x3d_ModelViewMatrix_row0, x3d_ModelViewMatrix_row1, x3d_ModelViewMatrix_row2, x3d_ModelViewMatrix_row3;
uniform mat4 x3d_ProjectionMatrix, x3d_ModelViewMatrix;
out vec4 c;
out vec2 uv;
void main() {
  vec4 p = x3d_Vertex;
  c = vec4(dot(x3d_ModelViewMatrix_row0, p), dot(x3d_ModelViewMatrix_row1, p), dot(x3d_ModelViewMatrix_row2, p), dot(x3d_ModelViewMatrix_row3, p));
  gl_Position = x3d_ProjectionMatrix * c;
  uv = x3d_TexCoord0.xy;
}`,
      fs: '#version 300 es\nprecision highp float;\nin vec4 c;\nin vec2 uv;\nout vec4 colour;\nvoid main() { colour = c * 0.5 + vec4(uv, 0.0, 0.0); }',
    },
    uniforms: { x3d_ModelViewMatrix: [[0.75, 0, 0, 0.1], [0, 0.5, 0, 0.2], [0, 0, 1, -2], [0, 0, 0, 1]],
                x3d_ProjectionMatrix: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -0.5, -0.5], [0, 0, -0.5, 0]] },
  },
  // ---- GLSL ES 1.00: the original runs in WebGL2 as written, and is the reference --------
  {
    id: 'glsl es 1.00 matrices', from: 'glsl', vs: GLSL100_VS,
    fs: `precision mediump float;
varying vec2 uv;
uniform mat2 m;
void main() {
  mat2 d = mat2(2.0);
  mat2 k = mat2(1.0, 2.0, 3.0, 4.0);
  vec2 a = m * uv;
  vec2 b = uv * m;
  gl_FragColor = vec4(a + d * uv, b.x + (k * uv).y, k[1].x + m[0].y);
}`,
    uniforms: { m: [[1, 2], [-0.5, 0.25]] },
  },
  {
    id: 'glsl es 1.00 swizzle stores, texture2D, reserved names', from: 'glsl', vs: GLSL100_VS,
    fs: `precision mediump float;
varying vec2 uv;
uniform sampler2D tex;
uniform float sample;
vec4 shade(vec4 layout) { float smooth = sample; layout.yx = layout.xy * smooth; return layout; }
void main() {
  vec4 c = vec4(0.0);
  c.zx = uv;
  c.y = c.z * 2.0;
  c.w += 1.0;
  vec4 t = texture2D(tex, uv) + texture2DProj(tex, vec3(uv * 2.0, 2.0));
  gl_FragColor = shade(c) * 0.5 + t * 0.25;
}`,
    uniforms: { sample: 0.75, sample_: 0.75 },
  },
  {
    id: 'glsl es 1.00 gl_FragCoord and loops', from: 'glsl', vs: GLSL100_VS,
    fs: `precision highp float;
varying vec2 uv;
const int N = 4;
void main() {
  float s = 0.0;
  for (int i = 0; i < N; ++i) s += float(i) * uv.x;
  gl_FragColor = vec4(gl_FragCoord.xy, s, gl_FrontFacing ? 1.0 : 0.0);
}`,
  },
  {
    id: 'glsl es 1.00 vertex stage matrices', from: 'glsl',
    vs: `attribute vec4 position;
attribute vec2 texcoord;
uniform mat4 mv;
uniform mat3 nm;
varying vec3 n;
varying vec2 uv;
void main() { uv = texcoord; n = nm * vec3(texcoord, 1.0); gl_Position = mv * position; }`,
    fs: `precision mediump float;
varying vec3 n;
varying vec2 uv;
void main() { gl_FragColor = vec4(normalize(n), uv.x); }`,
    uniforms: { mv: [[0.8, 0, 0, 0.1], [0, 0.6, 0, -0.2], [0, 0, 1, 0], [0, 0, 0, 1]], nm: R3 },
  },
  // Names that GLSL ES 1.00 leaves free and ES 3.00 takes (texture, round, inverse, trunc):
  // renamed, and the shader's own round still the one called.
  {
    id: 'glsl es 1.00 names that ES 3.00 built-ins take', from: 'glsl', vs: GLSL100_VS,
    fs: `precision mediump float;
varying vec2 uv;
uniform sampler2D texture;
float round(float x) { return floor(x + 0.5) * 2.0; }
vec2 inverse(vec2 v) { return 1.0 / v; }
float trunc = 0.25;
void main() { gl_FragColor = texture2D(texture, uv) + vec4(round(uv.x), inverse(uv + 1.0), trunc); }`,
  },
  // ---- desktop GLSL 1.20: cannot run in WebGL2; the reference is GLSL ES 3.00 by hand -------
  {
    id: 'glsl 1.20 built-ins, non-square matrices', from: 'glsl',
    vs: `#version 120
void main() { gl_TexCoord[0] = gl_MultiTexCoord0; gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex; }`,
    fs: `#version 120
uniform sampler2D tex;
void main() {
  vec2 uv = gl_TexCoord[0].xy;
  mat2x3 q = mat2x3(1.0);
  mat3x2 r = mat3x2(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);
  vec3 w = q * uv;
  vec2 z = r * vec3(uv, 1.0);
  gl_FragColor = vec4(w.xy, z.x - z.y, w.z + 1.0) * 0.5 + texture2D(tex, uv) * 0.5;
}`,
    ref: {
      vs: `#version 300 es
in vec4 x3d_Vertex;
in vec4 x3d_TexCoord0;
uniform mat4 x3d_ModelViewMatrix, x3d_ProjectionMatrix;
out vec2 uv;
void main() { gl_Position = x3d_ProjectionMatrix * x3d_ModelViewMatrix * x3d_Vertex; uv = x3d_TexCoord0.xy; }`,
      // r's columns are (1, 2), (3, 4), (5, 6).
      fs: refFs('uniform sampler2D tex;', `vec2 z = vec2(uv.x + 3.0 * uv.y + 5.0, 2.0 * uv.x + 4.0 * uv.y + 6.0);
  colour = vec4(uv, z.x - z.y, 1.0) * 0.5 + texelFetch(tex, ivec2(uv * vec2(4.0, 3.0)), 0) * 0.5;`),
    },
    uniforms: { x3d_ModelViewMatrix: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -3], [0, 0, 0, 1]],
                x3d_ProjectionMatrix: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, -1], [0, 0, -1, 0]] },
  },
  // GL_EXT_texture_array's texture2DArray and textureCube in desktop GLSL 1.20.
  {
    id: 'glsl 1.20 texture2DArray and textureCube', from: 'glsl',
    vs: `#version 120
varying vec2 uv;
void main() { uv = gl_MultiTexCoord0.xy; gl_Position = gl_Vertex; }`,
    fs: `#version 120
#extension GL_EXT_texture_array : enable
uniform sampler2DArray layers;
uniform samplerCube c;
varying vec2 uv;
void main() {
  gl_FragColor = texture2DArray(layers, vec3(uv, floor(uv.y * 3.0))) * 0.5
               + textureCube(c, vec3(uv * 2.0 - 1.0, -0.3)) * 0.5;
}`,
    ref: {
      vs: REF_VS,
      fs: refFs(CUBE_FACE + 'uniform highp sampler2DArray layers;', `colour = texelFetch(layers, ivec3(0, 0, int(floor(uv.y * 3.0))), 0) * 0.5
         + face(vec3(uv * 2.0 - 1.0, -0.3)) * 0.5;`),
    },
  },
  // GLSL 1.10's fixed-function varyings across the pair: gl_FrontColor to gl_Color,
  // gl_TexCoord[1], and gl_FragData[0]; a swizzle store of its own swizzle (c.xy = c.yx).
  {
    id: 'glsl 1.10 gl_FrontColor, gl_TexCoord[1], gl_FragData', from: 'glsl',
    vs: `void main() {
  gl_FrontColor = vec4(gl_MultiTexCoord0.xy, 0.5, 1.0);
  gl_TexCoord[1] = gl_MultiTexCoord0 * 2.0;
  gl_Position = ftransform();
}`,
    fs: `uniform sampler2D t;
void main() {
  vec4 c = gl_Color;
  c.xy = c.yx;
  gl_FragData[0] = c * 0.5 + texture2D(t, gl_TexCoord[1].xy * 0.5) + vec4(gl_FragCoord.y);
}`,
    ref: {
      vs: REF_VS,
      fs: refFs('uniform sampler2D t;', `colour = vec4(uv.y, uv.x, 0.5, 1.0) * 0.5 + texelFetch(t, ivec2(uv * vec2(4.0, 3.0)), 0)
         + vec4(gl_FragCoord.y);`),
    },
  },
  // --pair: a fragment input array the vertex stage does not write reads zeros (it was an
  // uninitialised global): five lookups at (0, 0).
  {
    id: 'glsl 1.10 unwritten array varying reads zero', from: 'glsl',
    vs: 'void main() { gl_Position = ftransform(); }',
    fs: `uniform sampler2D s;
varying vec2 texCoord[5];
varying mat2 rot;
void main() { vec4 c = vec4(0.0);
  for (int i = 0; i < 5; ++i) c += texture2D(s, rot * texCoord[i] + vec2(0.1, 0.1));
  gl_FragColor = c; }`,
    ref: {
      vs: REF_VS,
      fs: refFs('uniform sampler2D s;', 'colour = 5.0 * texelFetch(s, ivec2(0, 0), 0);'),
    },
  },
];
// GLSL ES 1.00 cases without a ref run the original itself.
for (const c of cases) if (!c.ref) c.ref = { vs: c.vs, fs: c.fs };

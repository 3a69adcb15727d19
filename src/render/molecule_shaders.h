// GLSL ES 3.00 programs of the molecule renderer: ray-cast sphere and cylinder impostors
// lit with the per-element atom shader (shaders/atom/atom.frag, the same Blinn-Phong terms
// and uniform names, as arrays indexed by element class), and lines for wireframe.
//
// Impostors: each instance is one screen-space quad that bounds the projection of the
// primitive's eye-space bounding box; the fragment stage casts the eye ray (rebuilt from the
// fragment's NDC position, so the quad needs no depth of its own), discards misses, lights
// the hit point and writes its true depth, so spheres and cylinders intersect correctly.
// The uniforms x3d_ModelViewMatrix / x3d_ProjectionMatrix are those of the X3D shader
// binding. The projection must be a symmetric perspective (glm::perspective).
#pragma once

namespace sx3d::render::shaders {

// Shared by all programs: the element-class shading table and LOQ thresholds.
#define SX3D_SHADING_UNIFORMS                                           \
  "uniform vec3 baseColor[7];\n"                                        \
  "uniform float Ka[7];\n"                                              \
  "uniform float Kd[7];\n"                                              \
  "uniform float Ks[7];\n"                                              \
  "uniform float phongN[7];\n"                                          \
  "uniform float transparency[7];\n"                                    \
  "uniform vec3 lightPosition;\n"                                       \
  "vec4 shade(uint c, vec3 P, vec3 N, int quality, bool highlight) {\n" \
  "  vec3 L = normalize(lightPosition - P);\n"                          \
  "  vec3 V = normalize(-P);\n"                                         \
  "  float diffuse = max(dot(N, L), 0.0);\n"                            \
  "  vec3 color = baseColor[c] * (Ka[c] + Kd[c] * diffuse);\n"          \
  "  if (quality == 0 && diffuse > 0.0) {\n"                            \
  "    vec3 H = normalize(L + V);\n"                                    \
  "    color += vec3(Ks[c] * pow(max(dot(N, H), 0.0), phongN[c]));\n"   \
  "  }\n"                                                               \
  "  if (highlight) color = mix(color, vec3(1.0, 0.9, 0.1), 0.55);\n"   \
  "  return vec4(color, 1.0 - transparency[c]);\n"                      \
  "}\n"

// The quad bounding an eye-space box [lo, hi] on screen, and the depth of its front.
#define SX3D_BOUNDING_QUAD                                                                         \
  "uniform mat4 x3d_ModelViewMatrix;\n"                                                            \
  "uniform mat4 x3d_ProjectionMatrix;\n"                                                           \
  "out vec2 vNdc;\n"                                                                               \
  "void boundingQuad(vec3 lo, vec3 hi) {\n"                                                        \
  "  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));\n"                 \
  "  float P00 = x3d_ProjectionMatrix[0][0], P11 = x3d_ProjectionMatrix[1][1];\n"                  \
  "  float P22 = x3d_ProjectionMatrix[2][2], P32 = x3d_ProjectionMatrix[3][2];\n"                  \
  "  float nearZ = P32 / (P22 - 1.0);\n"                                                           \
  "  float wn = max(-hi.z, nearZ), wf = max(-lo.z, nearZ);\n"                                      \
  "  vec2 a = lo.xy / wn, b = lo.xy / wf, c = hi.xy / wn, d = hi.xy / wf;\n"                       \
  "  vec2 mn = min(min(a, b), min(c, d)) * vec2(P00, P11);\n"                                      \
  "  vec2 mx = max(max(a, b), max(c, d)) * vec2(P00, P11);\n"                                      \
  "  if (-hi.z <= nearZ) { mn = vec2(-1.0); mx = vec2(1.0); }\n"                                   \
  "  mn = max(mn, vec2(-1.0)); mx = min(mx, vec2(1.0));\n"                                         \
  "  vec2 p = mix(mn, mx, corner);\n"                                                              \
  "  vNdc = p;\n"                                                                                  \
  "  float z = (P22 * -wn + P32) / wn;\n"                                                          \
  "  gl_Position = vec4(p, clamp(z, -1.0, 1.0), 1.0);\n"                                           \
  "}\n"                                                                                            \
  "void cull() { gl_Position = vec4(2.0, 2.0, 2.0, 1.0); vNdc = vec2(0.0); }\n" /* A cylinder a-b  \
                                                                                   of radius r:    \
                                                                                   the rectangle   \
                                                                                   along the       \
                                                                                   projected axis  \
                                                                                   that holds both \
                                                                                   end discs. A    \
                                                                                   sphere at depth \
                                                                                   w projects      \
                                                                                   within r * P11  \
                                                                                   * (1 + |xy| /   \
                                                                                   w) / (w - r) of \
                                                                                   its projected   \
                                                                                   centre          \
                                                                                   (isotropic      \
                                                                                   units: ndc.x *  \
                                                                                   aspect, ndc.y). \
                                                                                 */                \
  "bool orientedQuad(vec3 a, vec3 b, float r) {\n"                                                 \
  "  float P00 = x3d_ProjectionMatrix[0][0], P11 = x3d_ProjectionMatrix[1][1];\n"                  \
  "  float P22 = x3d_ProjectionMatrix[2][2], P32 = x3d_ProjectionMatrix[3][2];\n"                  \
  "  float nearZ = P32 / (P22 - 1.0);\n"                                                           \
  "  float wa = -a.z, wb = -b.z;\n"                                                                \
  "  if (wa - r <= nearZ || wb - r <= nearZ) return false;\n"                                      \
  "  float aspect = P11 / P00;\n"                                                                  \
  "  vec2 pa = a.xy / wa * P11, pb = b.xy / wb * P11;\n"                                           \
  "  float ra = r * P11 * (1.0 + length(a.xy) / wa) / (wa - r);\n"                                 \
  "  float rb = r * P11 * (1.0 + length(b.xy) / wb) / (wb - r);\n"                                 \
  "  float rm = max(ra, rb);\n"                                                                    \
  "  vec2 axis = pb - pa;\n"                                                                       \
  "  float len = length(axis);\n"                                                                  \
  "  vec2 D = len > 1e-6 ? axis / len : vec2(1.0, 0.0);\n"                                         \
  "  vec2 N = vec2(-D.y, D.x);\n"                                                                  \
  "  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));\n"                 \
  "  vec2 along = corner.x < 0.5 ? pa - D * rm : pb + D * rm;\n"                                   \
  "  vec2 q = along + N * rm * (corner.y * 2.0 - 1.0);\n"                                          \
  "  vec2 p = vec2(q.x / aspect, q.y);\n"                                                          \
  "  vNdc = p;\n"                                                                                  \
  "  float wn = min(wa, wb) - r;\n"                                                                \
  "  float z = (P22 * -wn + P32) / wn;\n"                                                          \
  "  gl_Position = vec4(p, clamp(z, -1.0, 1.0), 1.0);\n"                                           \
  "  return true;\n"                                                                               \
  "}\n"

#define SX3D_FRAGMENT_COMMON                                               \
  "uniform mat4 x3d_ProjectionMatrix;\n"                                   \
  "in vec2 vNdc;\n"                                                        \
  "out vec4 fragColor;\n"                                                  \
  "vec3 eyeRay() {\n"                                                      \
  "  return normalize(vec3(vNdc.x / x3d_ProjectionMatrix[0][0],\n"         \
  "                        vNdc.y / x3d_ProjectionMatrix[1][1], -1.0));\n" \
  "}\n"                                                                    \
  "float depthOf(vec3 P) {\n"                                              \
  "  vec4 clip = x3d_ProjectionMatrix * vec4(P, 1.0);\n"                   \
  "  return clamp(clip.z / clip.w * 0.5 + 0.5, 0.0, 1.0);\n"               \
  "}\n"

// Per-pass gating shared by spheres and cylinders: pass 0 draws opaque classes, pass 1
// transparent ones (first into depth only, then colour over the opaque image).
#define SX3D_PASS_UNIFORMS                                                      \
  "uniform int drawPass;\n"                                                     \
  "uniform float transparency[7];\n"                                            \
  "uniform vec3 radiusParams;\n" /* fixed, scale times vdW, highlight factor */ \
  "uniform vec3 loqParams;\n"    /* full px, diffuse px, viewport height px */  \
  "uniform int highlightAtom;\n"

inline constexpr const char* kSphereVertex =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n"
    "layout(location = 0) in vec4 atom;\n"  // centre, van der Waals radius
    "layout(location = 1) in uint atomClass;\n" SX3D_PASS_UNIFORMS SX3D_BOUNDING_QUAD
    "flat out vec3 vCenter;\n"
    "flat out float vRadius;\n"
    "flat out uint vClass;\n"
    "flat out int vQuality;\n"
    "flat out int vHighlight;\n"
    "void main() {\n"
    "  bool highlight = gl_InstanceID == highlightAtom;\n"
    "  float r = (radiusParams.x + radiusParams.y * atom.w) * (highlight ? radiusParams.z : 1.0);\n"
    "  bool transparentClass = transparency[atomClass] > 0.0;\n"
    "  if (transparentClass != (drawPass == 1) || r <= 0.0) { cull(); return; }\n"
    "  vec3 c = (x3d_ModelViewMatrix * vec4(atom.xyz, 1.0)).xyz;\n"
    "  vCenter = c; vRadius = r; vClass = atomClass; vHighlight = highlight ? 1 : 0;\n"
    "  float pixels = r * x3d_ProjectionMatrix[1][1] / max(-c.z, 1e-6) * 0.5 * loqParams.z;\n"
    "  vQuality = pixels >= loqParams.x ? 0 : (pixels >= loqParams.y ? 1 : 2);\n"
    "  boundingQuad(c - vec3(r), c + vec3(r));\n"
    "}\n";

inline constexpr const char* kSphereFragment =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n" SX3D_SHADING_UNIFORMS SX3D_FRAGMENT_COMMON
    "flat in vec3 vCenter;\n"
    "flat in float vRadius;\n"
    "flat in uint vClass;\n"
    "flat in int vQuality;\n"
    "flat in int vHighlight;\n"
    "void main() {\n"
    "  vec3 rd = eyeRay();\n"
    "  float b = dot(rd, vCenter);\n"
    "  float disc = b * b - (dot(vCenter, vCenter) - vRadius * vRadius);\n"
    "  if (disc < 0.0) discard;\n"
    "  float t = b - sqrt(disc);\n"
    "  if (t <= 0.0) discard;\n"
    "  vec3 P = rd * t;\n"
    "  vec3 N = (P - vCenter) / vRadius;\n"
    "  if (vQuality == 2) {\n"  // flat: the colour a head-on diffuse light gives
    "    fragColor = shade(vClass, vCenter, vec3(0.0, 0.0, 1.0), 2, vHighlight == 1);\n"
    "  } else {\n"
    "    fragColor = shade(vClass, P, N, vQuality, vHighlight == 1);\n"
    "  }\n"
    "  gl_FragDepth = depthOf(P);\n"
    "}\n";

inline constexpr const char* kCylinderVertex =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n"
    "layout(location = 0) in vec3 endA;\n"
    "layout(location = 1) in vec3 endB;\n"
    "layout(location = 2) in uvec2 classes;\n"
    "uniform float bondRadius;\n" SX3D_PASS_UNIFORMS SX3D_BOUNDING_QUAD
    "flat out vec3 vA;\n"
    "flat out vec3 vB;\n"
    "flat out uvec2 vClasses;\n"
    "flat out int vQuality;\n"
    "void main() {\n"
    "  float r = bondRadius;\n"
    "  bool transparentBond = transparency[classes.x] > 0.0 || transparency[classes.y] > 0.0;\n"
    "  if (transparentBond != (drawPass == 1) || r <= 0.0) { cull(); return; }\n"
    "  vec3 a = (x3d_ModelViewMatrix * vec4(endA, 1.0)).xyz;\n"
    "  vec3 b = (x3d_ModelViewMatrix * vec4(endB, 1.0)).xyz;\n"
    "  vA = a; vB = b; vClasses = classes;\n"
    "  float depth = max(min(-a.z, -b.z), 1e-6);\n"
    "  float pixels = r * x3d_ProjectionMatrix[1][1] / depth * 0.5 * loqParams.z;\n"
    "  vQuality = pixels >= loqParams.x ? 0 : (pixels >= loqParams.y ? 1 : 2);\n"
    "  if (!orientedQuad(a, b, r)) boundingQuad(min(a, b) - vec3(r), max(a, b) + vec3(r));\n"
    "}\n";

inline constexpr const char* kCylinderFragment =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n"
    "uniform float bondRadius;\n" SX3D_SHADING_UNIFORMS SX3D_FRAGMENT_COMMON
    "flat in vec3 vA;\n"
    "flat in vec3 vB;\n"
    "flat in uvec2 vClasses;\n"
    "flat in int vQuality;\n"
    "void main() {\n"
    "  vec3 rd = eyeRay();\n"
    "  vec3 axis = vB - vA;\n"
    "  float len = length(axis);\n"
    "  if (len <= 0.0) discard;\n"
    "  vec3 A = axis / len;\n"
    "  vec3 oc = -vA;\n"  // the eye is the origin
    "  vec3 dp = rd - A * dot(rd, A);\n"
    "  vec3 op = oc - A * dot(oc, A);\n"
    "  float qa = dot(dp, dp), qb = dot(op, dp), qc = dot(op, op) - bondRadius * bondRadius;\n"
    "  float disc = qb * qb - qa * qc;\n"
    "  if (disc < 0.0 || qa <= 0.0) discard;\n"
    "  float t = (-qb - sqrt(disc)) / qa;\n"
    "  if (t <= 0.0) discard;\n"
    "  vec3 P = rd * t;\n"
    "  float s = dot(P - vA, A);\n"
    "  if (s < 0.0 || s > len) discard;\n"  // open tube: the ends lie inside the atoms
    "  vec3 N = normalize(P - vA - A * s);\n"
    "  uint c = s < 0.5 * len ? vClasses.x : vClasses.y;\n"
    "  fragColor = shade(c, P, N, vQuality, false);\n"
    "  gl_FragDepth = depthOf(P);\n"
    "}\n";

// Wireframe: each bond is two segments (four vertices of one instance), each half in its
// atom's colour; atoms are points, so bondless atoms (ions, waters) stay visible.
inline constexpr const char* kLineVertex =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n"
    "layout(location = 0) in vec3 endA;\n"
    "layout(location = 1) in vec3 endB;\n"
    "layout(location = 2) in uvec2 classes;\n"
    "uniform mat4 x3d_ModelViewMatrix;\n"
    "uniform mat4 x3d_ProjectionMatrix;\n"
    "flat out uint vClass;\n"
    "void main() {\n"
    "  vec3 mid = 0.5 * (endA + endB);\n"
    "  int v = gl_VertexID;\n"
    "  vec3 p = v == 0 ? endA : (v == 3 ? endB : mid);\n"
    "  vClass = v < 2 ? classes.x : classes.y;\n"
    "  gl_Position = x3d_ProjectionMatrix * x3d_ModelViewMatrix * vec4(p, 1.0);\n"
    "}\n";

inline constexpr const char* kPointVertex =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n"
    "layout(location = 0) in vec4 atom;\n"
    "layout(location = 1) in uint atomClass;\n"
    "uniform mat4 x3d_ModelViewMatrix;\n"
    "uniform mat4 x3d_ProjectionMatrix;\n"
    "uniform int highlightAtom;\n"
    "flat out uint vClass;\n"
    "flat out int vHighlight;\n"
    "void main() {\n"
    "  vClass = atomClass;\n"
    "  vHighlight = gl_VertexID == highlightAtom ? 1 : 0;\n"
    "  gl_PointSize = vHighlight == 1 ? 9.0 : 3.0;\n"
    "  gl_Position = x3d_ProjectionMatrix * x3d_ModelViewMatrix * vec4(atom.xyz, 1.0);\n"
    "}\n";

inline constexpr const char* kFlatFragment =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n"
    "uniform vec3 baseColor[7];\n"
    "uniform float Ka[7];\n"
    "uniform float Kd[7];\n"
    "uniform float transparency[7];\n"
    "flat in uint vClass;\n"
    "out vec4 fragColor;\n"
    "void main() {\n"
    "  vec3 color = baseColor[vClass] * min(Ka[vClass] + Kd[vClass], 1.0);\n"
    "  fragColor = vec4(color, 1.0 - transparency[vClass]);\n"
    "}\n";

inline constexpr const char* kPointFragment =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n"
    "uniform vec3 baseColor[7];\n"
    "uniform float Ka[7];\n"
    "uniform float Kd[7];\n"
    "uniform float transparency[7];\n"
    "flat in uint vClass;\n"
    "flat in int vHighlight;\n"
    "out vec4 fragColor;\n"
    "void main() {\n"
    "  vec3 color = baseColor[vClass] * min(Ka[vClass] + Kd[vClass], 1.0);\n"
    "  if (vHighlight == 1) color = mix(color, vec3(1.0, 0.9, 0.1), 0.55);\n"
    "  fragColor = vec4(color, 1.0 - transparency[vClass]);\n"
    "}\n";

#undef SX3D_SHADING_UNIFORMS
#undef SX3D_BOUNDING_QUAD
#undef SX3D_FRAGMENT_COMMON
#undef SX3D_PASS_UNIFORMS

}  // namespace sx3d::render::shaders

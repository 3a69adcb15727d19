// GLSL ES 3.00 pieces shared by the ray-cast impostors of the molecule renderer
// (molecule_shaders.h) and of the general X3D path (scene_shaders.h, Sphere batches).
// Macros, not strings, so that every program stays one compile-time literal.
#pragma once

// Screen-space bounds of impostors. A sphere of radius r at eye-space centre c (depth
// w = -c.z) projects inside the circle of radius r * P11 * (1 + |c.xy| / w) / (w - r) around
// its projected centre (isotropic units: ndc.x * aspect, ndc.y); a sphere is one triangle
// around that circle (three vertices per atom), a cylinder a-b a triangle around the rectangle
// along its projected axis that holds both end circles (three vertices: base at the rectangle's
// start and twice its width, apex 2 L further on, area 2 L W). A primitive reaching the near
// plane covers the screen with one big triangle; one wholly behind it (behind the eye, when
// the view is zoomed into the molecule) is dropped, or every such atom would be a full-screen
// triangle: 4HHB zoomed onto one heme drew seconds a frame on SwiftShader. The primitive's depth is
// its front; the fragment stage writes the true depth of the hit.
#define SX3D_IMPOSTOR_BOUNDS                                                                       \
  "uniform mat4 x3d_ModelViewMatrix;\n"                                                            \
  "uniform mat4 x3d_ProjectionMatrix;\n"                                                           \
  "out vec3 vRay;\n" /* the eye ray through the fragment, not unit: linear across the screen */    \
  "float nearZ() {\n"                                                                              \
  "  return x3d_ProjectionMatrix[3][2] / (x3d_ProjectionMatrix[2][2] - 1.0);\n"                    \
  "}\n"                                                                                            \
  "void emit(vec2 isotropic, float front) {\n"                                                     \
  "  float aspect = x3d_ProjectionMatrix[1][1] / x3d_ProjectionMatrix[0][0];\n"                    \
  "  vec2 ndc = vec2(isotropic.x / aspect, isotropic.y);\n"                                        \
  "  vRay = vec3(ndc.x / x3d_ProjectionMatrix[0][0], ndc.y / x3d_ProjectionMatrix[1][1], -1.0);\n" \
  "  float z = (x3d_ProjectionMatrix[2][2] * -front + x3d_ProjectionMatrix[3][2]) / front;\n"      \
  "  gl_Position = vec4(ndc, clamp(z, -1.0, 1.0), 1.0);\n"                                         \
  "}\n"                                                                                            \
  "float projectedRadius(vec3 c, float r) {\n"                                                     \
  "  float w = -c.z;\n"                                                                            \
  "  return r * x3d_ProjectionMatrix[1][1] * (1.0 + length(c.xy) / w) / (w - r);\n"                \
  "}\n"                                                                                            \
  "vec2 projectIsotropic(vec3 c) { return c.xy / -c.z * x3d_ProjectionMatrix[1][1]; }\n"           \
  "void fullScreen(int corner) {\n"                                                                \
  "  vec2 p = corner == 0 ? vec2(-1.0, -1.0) : (corner == 1 ? vec2(3.0, -1.0) : vec2(-1.0, "       \
  "3.0));\n"                                                                                       \
  "  vRay = vec3(p.x / x3d_ProjectionMatrix[0][0], p.y / x3d_ProjectionMatrix[1][1], -1.0);\n"     \
  "  gl_Position = vec4(p, -1.0, 1.0);\n"                                                          \
  "}\n"                                                                                            \
  "void sphereTriangle(vec3 c, float r, int corner) {\n"                                           \
  "  if (-c.z + r <= nearZ()) { gl_Position = vec4(2.0, 2.0, 2.0, 1.0); return; }\n"               \
  "  if (-c.z - r <= nearZ()) { fullScreen(corner); return; }\n"                                   \
  "  float R = projectedRadius(c, r);\n"                                                           \
  "  vec2 k = corner == 0 ? vec2(0.0, 2.0) : vec2(corner == 1 ? -1.7320508 : 1.7320508, -1.0);\n"  \
  "  emit(projectIsotropic(c) + R * k, -c.z - r);\n"                                               \
  "}\n"                                                                                            \
  "void cylinderTriangle(vec3 a, vec3 b, float r, int corner) {\n"                                 \
  "  if (max(-a.z, -b.z) + r <= nearZ()) { gl_Position = vec4(2.0, 2.0, 2.0, 1.0); return; }\n"    \
  "  if (min(-a.z, -b.z) - r <= nearZ()) { fullScreen(corner); return; }\n"                        \
  "  vec2 pa = projectIsotropic(a), pb = projectIsotropic(b);\n"                                   \
  "  float rm = max(projectedRadius(a, r), projectedRadius(b, r));\n"                              \
  "  vec2 axis = pb - pa;\n"                                                                       \
  "  float len = length(axis);\n"                                                                  \
  "  vec2 D = len > 1e-6 ? axis / len : vec2(1.0, 0.0);\n"                                         \
  "  vec2 N = vec2(-D.y, D.x);\n"                                                                  \
  "  vec2 start = pa - D * rm;\n"                                                                  \
  "  vec2 q = corner == 2 ? start + D * 2.0 * (len + 2.0 * rm)\n"                                  \
  "                       : start + N * 2.0 * rm * (corner == 0 ? -1.0 : 1.0);\n"                  \
  "  emit(q, min(-a.z, -b.z) - r);\n"                                                              \
  "}\n"                                                                                            \
  "void cull() { gl_Position = vec4(2.0, 2.0, 2.0, 1.0); vRay = vec3(0.0, 0.0, -1.0); }\n"

#define SX3D_IMPOSTOR_FRAGMENT                                                                \
  "uniform mat4 x3d_ProjectionMatrix;\n"                                                      \
  "in vec3 vRay;\n"                                                                           \
  "out vec4 fragColor;\n"                                                                     \
  "vec3 eyeRay() { return normalize(vRay); }\n" /* The projection's z and w rows: a symmetric \
                                                   perspective has no other terms. */         \
  "float depthOf(vec3 P) {\n"                                                                 \
  "  float z = x3d_ProjectionMatrix[2][2] * P.z + x3d_ProjectionMatrix[3][2];\n"              \
  "  return clamp(z / -P.z * 0.5 + 0.5, 0.0, 1.0);\n"                                         \
  "}\n"                                                                                       \
  "bool hitSphere(vec3 rd, vec3 c, float r, out vec3 P) {\n"                                  \
  "  float b = dot(rd, c);\n"                                                                 \
  "  float disc = b * b - (dot(c, c) - r * r);\n"                                             \
  "  if (disc < 0.0) return false;\n"                                                         \
  "  float t = b - sqrt(disc);\n"                                                             \
  "  P = rd * t;\n"                                                                           \
  "  return t > 0.0;\n"                                                                       \
  "}\n"

namespace sx3d::render::shaders {

// Width in texels of the textures the impostor vertex stages read (the molecule renderer's
// records, the X3D path's sphere instances); the shaders index with i & 2047 and i >> 11.
inline constexpr int kRecordTextureWidth = 2048;

}  // namespace sx3d::render::shaders

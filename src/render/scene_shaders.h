// The built-in programs of the general X3D path: Material lit per pixel (Phong) or per vertex
// (Gouraud) with the X3D lighting equation (X3D 4.0 17.2.2.4), up to 8 lights in eye space.
// A Text's glyphs are textured quads (textureMode 1, the atlas on unit 1, see
// scene_flatten.h). Every instance has its model matrix as an attribute, so shapes that share
// geometry and appearance are one instanced draw.
#pragma once

#include "render/impostor_glsl.h"

namespace sx3d::render::shaders {

#define SX3D_X3D_LIGHTING                                                                          \
  "uniform int lightCount;\n"                                                                      \
  "uniform int lightType[8];\n" /* 0 directional, 1 point, 2 spot */                               \
  "uniform vec3 lightColor[8];\n"                                                                  \
  "uniform vec3 lightTerms[8];\n" /* intensity, ambientIntensity, radius */                        \
  "uniform vec3 lightPositionEye[8];\n"                                                            \
  "uniform vec3 lightDirectionEye[8];\n"                                                           \
  "uniform vec3 lightAttenuation[8];\n"                                                            \
  "uniform vec3 diffuseColor;\n"                                                                   \
  "uniform vec3 emissiveColor;\n"                                                                  \
  "uniform vec3 specularColor;\n"                                                                  \
  "uniform vec3 materialTerms;\n" /* ambientIntensity, shininess, transparency */                  \
  "uniform int lit;\n"                                                                             \
  "vec3 x3dLighting(vec3 P, vec3 N, vec3 diffuse) {\n"                                             \
  "  if (lit == 0) return diffuse;\n"                                                              \
  "  vec3 V = normalize(-P);\n"                                                                    \
  "  vec3 color = emissiveColor;\n"                                                                \
  "  for (int i = 0; i < 8; ++i) {\n"                                                              \
  "    if (i >= lightCount) break;\n"                                                              \
  "    vec3 L; float att = 1.0;\n"                                                                 \
  "    if (lightType[i] == 0) { L = -lightDirectionEye[i]; }\n"                                    \
  "    else {\n"                                                                                   \
  "      vec3 d = lightPositionEye[i] - P; float dist = length(d); L = d / dist;\n"                \
  "      if (dist > lightTerms[i].z) continue;\n"                                                  \
  "      vec3 a = lightAttenuation[i];\n"                                                          \
  "      att = 1.0 / max(a.x + a.y * dist + a.z * dist * dist, 1.0);\n"                            \
  "    }\n"                                                                                        \
  "    float nl = max(dot(N, L), 0.0);\n"                                                          \
  "    vec3 H = normalize(L + V);\n"                                                               \
  "    float spec = nl > 0.0 ? pow(max(dot(N, H), 0.0), max(materialTerms.y * 128.0, 1.0)) : "     \
  "0.0;\n"                                                                                         \
  "    vec3 ambient = lightTerms[i].y * diffuse * materialTerms.x;\n"                              \
  "    color += att * lightColor[i] * (ambient + lightTerms[i].x * (diffuse * nl + specularColor " \
  "* spec));\n"                                                                                    \
  "  }\n"                                                                                          \
  "  return clamp(color, 0.0, 1.0);\n"                                                             \
  "}\n"

#define SX3D_X3D_ATTRIBUTES                                               \
  "layout(location = 0) in vec4 x3d_Vertex;\n"                            \
  "layout(location = 1) in vec3 x3d_Normal;\n"                            \
  "layout(location = 2) in vec4 x3d_Color;\n"                             \
  "layout(location = 3) in vec2 x3d_TexCoord0;\n"                         \
  "layout(location = 4) in mat4 sx3d_InstanceMatrix;\n"                   \
  "uniform mat4 sx3d_ViewMatrix;\n" /* view * batch (Billboard) matrix */ \
  "uniform mat4 x3d_ProjectionMatrix;\n"                                  \
  "uniform int hasColor;\n"                                               \
  "uniform float pointSize;\n"

inline constexpr const char* kPhongVertex =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n" SX3D_X3D_ATTRIBUTES
    "out vec3 vPosition;\n"
    "out vec3 vNormal;\n"
    "out vec4 vColor;\n"
    "out vec2 vTexCoord;\n"
    "void main() {\n"
    "  mat4 mv = sx3d_ViewMatrix * sx3d_InstanceMatrix;\n"
    "  vec4 eye = mv * x3d_Vertex;\n"
    "  vPosition = eye.xyz;\n"
    "  vNormal = transpose(inverse(mat3(mv))) * x3d_Normal;\n"
    "  vColor = x3d_Color;\n"
    "  vTexCoord = x3d_TexCoord0;\n"
    "  gl_PointSize = pointSize;\n"
    "  gl_Position = x3d_ProjectionMatrix * eye;\n"
    "}\n";

inline constexpr const char* kPhongFragment =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n"
    "uniform int hasColor;\n" SX3D_X3D_LIGHTING
    "in vec3 vPosition;\n"
    "in vec3 vNormal;\n"
    "in vec4 vColor;\n"
    "in vec2 vTexCoord;\n"
    /* 1: a Text's glyph atlas (coverage in red) scales alpha */
    "uniform int textureMode;\n"
    "uniform sampler2D sx3d_Texture;\n"
    "out vec4 fragColor;\n"
    "void main() {\n"
    "  vec3 N = normalize(vNormal);\n"
    "  if (!gl_FrontFacing) N = -N;\n"
    "  vec3 base = hasColor == 1 ? vColor.rgb : (lit == 1 ? diffuseColor : emissiveColor);\n"
    "  float alpha = (1.0 - materialTerms.z) * (hasColor == 1 ? vColor.a : 1.0);\n"
    "  if (textureMode == 1) {\n"
    "    alpha *= texture(sx3d_Texture, vTexCoord).r;\n"
    "    if (alpha < 0.004) discard;\n"
    "  }\n"
    "  fragColor = vec4(x3dLighting(vPosition, N, base), alpha);\n"
    "}\n";

inline constexpr const char* kGouraudVertex =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n" SX3D_X3D_ATTRIBUTES SX3D_X3D_LIGHTING
    "out vec4 vColor;\n"
    "void main() {\n"
    "  mat4 mv = sx3d_ViewMatrix * sx3d_InstanceMatrix;\n"
    "  vec4 eye = mv * x3d_Vertex;\n"
    "  vec3 N = normalize(transpose(inverse(mat3(mv))) * x3d_Normal);\n"
    "  vec3 base = hasColor == 1 ? x3d_Color.rgb : (lit == 1 ? diffuseColor : emissiveColor);\n"
    "  float alpha = (1.0 - materialTerms.z) * (hasColor == 1 ? x3d_Color.a : 1.0);\n"
    "  vColor = vec4(x3dLighting(eye.xyz, N, base), alpha);\n"
    "  gl_PointSize = pointSize;\n"
    "  gl_Position = x3d_ProjectionMatrix * eye;\n"
    "}\n";

inline constexpr const char* kGouraudFragment =
    "#version 300 es\n"
    "precision highp float;\n"
    "in vec4 vColor;\n"
    "out vec4 fragColor;\n"
    "void main() { fragColor = vColor; }\n";

// Sphere batches under similarity transforms with a Material: one ray-cast triangle per
// instance instead of a tessellated sphere each (3 vertices instead of 3,072, and no
// per-instance draw on SwiftShader). Texel i of sphereInstances (RGBA32F, 2048 wide) is
// instance i's world centre and world radius.
inline constexpr const char* kSphereImpostorVertex =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n"
    "uniform highp sampler2D sphereInstances;\n" SX3D_IMPOSTOR_BOUNDS
    "flat out vec3 vCenter;\n"
    "flat out float vRadius;\n"
    "void main() {\n"
    "  int i = gl_VertexID / 3;\n"
    "  int corner = gl_VertexID - i * 3;\n"
    "  vec4 s = texelFetch(sphereInstances, ivec2(i & 2047, i >> 11), 0);\n"
    "  vec3 c = (x3d_ModelViewMatrix * vec4(s.xyz, 1.0)).xyz;\n"
    "  vCenter = c; vRadius = s.w;\n"
    "  sphereTriangle(c, s.w, corner);\n"
    "}\n";

inline constexpr const char* kSphereImpostorFragment =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n" SX3D_X3D_LIGHTING SX3D_IMPOSTOR_FRAGMENT
    "flat in vec3 vCenter;\n"
    "flat in float vRadius;\n"
    "void main() {\n"
    "  vec3 rd = eyeRay();\n"
    "  vec3 P;\n"
    "  if (!hitSphere(rd, vCenter, vRadius, P)) discard;\n"
    "  vec3 N = (P - vCenter) / vRadius;\n"
    "  vec3 base = lit == 1 ? diffuseColor : emissiveColor;\n"
    "  fragColor = vec4(x3dLighting(P, N, base), 1.0 - materialTerms.z);\n"
    "  gl_FragDepth = depthOf(P);\n"
    "}\n";

#undef SX3D_X3D_LIGHTING
#undef SX3D_X3D_ATTRIBUTES

}  // namespace sx3d::render::shaders

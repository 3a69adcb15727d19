// GLSL ES 3.00 programs of the molecule renderer: ray-cast sphere and cylinder impostors
// lit with the per-element atom shader (shaders/atom/atom.frag, the same Blinn-Phong terms
// and uniform names, as arrays indexed by element class), and lines for wireframe.
//
// Impostors: each atom is one screen-space triangle and each bond one quad that bound the
// primitive's projection; the fragment stage casts the eye ray (rebuilt from the fragment's
// NDC position, so the bound needs no depth of its own), discards misses, lights the hit
// point and writes its true depth, so spheres and cylinders intersect correctly.
// The uniforms x3d_ModelViewMatrix / x3d_ProjectionMatrix are those of the X3D shader
// binding. The projection must be a symmetric perspective (glm::perspective).
#pragma once

#include "chem/elements.h"
#include "render/impostor_glsl.h"

// The uniform arrays are indexed by element class: their length is chem::kElementClassCount,
// spelt as a literal for the GLSL text and tied to it here.
#define SX3D_CLASSES_LITERAL 7
#define SX3D_STRINGIFY2(x) #x
#define SX3D_STRINGIFY(x) SX3D_STRINGIFY2(x)
// A uniform array with one entry per element class: SX3D_PER_CLASS("float sx3d_Ka").
#define SX3D_PER_CLASS(decl) "uniform " decl "[" SX3D_STRINGIFY(SX3D_CLASSES_LITERAL) "];\n"
static_assert(SX3D_CLASSES_LITERAL == sx3d::chem::kElementClassCount,
              "the shaders' per-class uniform arrays must have one entry per element class");

namespace sx3d::render::shaders {

// The per-element atom shader in two halves. The vertex stage looks a class's terms up in the
// uniform arrays once per atom or bond (SwiftShader pays a per-fragment indexed uniform read
// dearly: 1CRN spacefill drew 16.7 fps with the lookups in the fragment stage, 24 without), the
// fragment stage lights with them. Terms: ambient = baseColor * Ka, diffuse = baseColor * Kd,
// specular = (Ks, phongN, alpha).
#define SX3D_CLASS_TERMS                                                         \
  SX3D_PER_CLASS("vec3 sx3d_baseColor")                                          \
  SX3D_PER_CLASS("float sx3d_Ka")                                                \
  SX3D_PER_CLASS("float sx3d_Kd")                                                \
  SX3D_PER_CLASS("float sx3d_Ks")                                                \
  SX3D_PER_CLASS("float sx3d_phongN")                                            \
  "void classTerms(uint c, vec4 color, out vec3 ambient, out vec3 diffuse,\n"    \
  "                out vec3 specular) {\n"                                       \
  "  vec3 base = color.a > 0.0 ? color.rgb : sx3d_baseColor[c];\n"               \
  "  ambient = base * sx3d_Ka[c];\n"                                             \
  "  diffuse = base * sx3d_Kd[c];\n"                                             \
  "  specular = vec3(sx3d_Ks[c], sx3d_phongN[c], 1.0 - sx3d_transparency[c]);\n" \
  "}\n"

// Blinn-Phong at eye-space point P with unit normal N, V the unit vector from P to the eye
// (the negated eye ray: no normalize per fragment); quality 0 adds the highlight.
#define SX3D_SHADE                                                                       \
  "uniform vec3 lightPosition;\n"                                                        \
  "vec4 shade(vec3 ambient, vec3 diffuseColor, vec3 specular, vec3 P, vec3 N, vec3 V,\n" \
  "           int quality) {\n"                                                          \
  "  vec3 L = normalize(lightPosition - P);\n"                                           \
  "  float diffuse = max(dot(N, L), 0.0);\n"                                             \
  "  vec3 color = ambient + diffuseColor * diffuse;\n"                                   \
  "  if (quality == 0 && diffuse > 0.0) {\n"                                             \
  "    vec3 H = normalize(L + V);\n"                                                     \
  "    color += vec3(specular.x * pow(max(dot(N, H), 0.0), specular.y));\n"              \
  "  }\n"                                                                                \
  "  return vec4(color, specular.z);\n"                                                  \
  "}\n"

// A highlighted atom (picked, or marked by a selection): a magenta rim that brightens towards
// the silhouette over a lightened body, so that it reads as a mark, not as an element colour
// (Table 4-1 has no magenta).
#define SX3D_GLOW                                                                          \
  "vec3 glow(vec3 c, vec3 N, vec3 V) {\n"                                                  \
  "  float rim = 1.0 - max(dot(N, V), 0.0);\n"                                             \
  "  return mix(mix(c, vec3(1.0), 0.2), vec3(1.0, 0.2, 0.85), 0.35 + 0.65 * rim * rim);\n" \
  "}\n"

// The records (molecule_geometry.h) as the vertex stage reads them: texel i of a texture
// kRecordTextureWidth (2048) texels wide holds record i. atomColor: the colour scheme's
// (color_schemes.h), alpha 0 for the class colour; without a scheme no texture is read.
#define SX3D_RECORDS                                                                            \
  "uniform highp usampler2D atomRecords;\n"                                                     \
  "uniform highp usampler2D bondRecords;\n"                                                     \
  "uvec4 record(highp usampler2D t, int i) {\n"                                                 \
  "  return texelFetch(t, ivec2(i & 2047, i >> 11), 0);\n"                                      \
  "}\n"                                                                                         \
  "vec3 atomCentre(uvec4 a) { return uintBitsToFloat(a.xyz); }\n"                               \
  "uniform highp sampler2D atomColors;\n"                                                       \
  "uniform bool useAtomColors;\n"                                                               \
  "vec4 atomColor(int i) {\n"                                                                   \
  "  return useAtomColors ? texelFetch(atomColors, ivec2(i & 2047, i >> 11), 0) : vec4(0.0);\n" \
  "}\n"                                                                                         \
  "uint atomClass(uvec4 a) { return a.w & 127u; }\n"                                            \
  "bool atomInMesh(uvec4 a) { return (a.w & 0x80u) != 0u; }\n"                                  \
  "int atomLook(uvec4 a) { return int(a.w >> 8 & 63u); }\n"                                     \
  "bool atomMarked(uvec4 a) { return (a.w & 0x4000u) != 0u; }\n"                                \
  "bool atomHidden(uvec4 a) { return (a.w & 0x8000u) != 0u; }\n"                                \
  "float atomVdw(uvec4 a) { return float(a.w >> 16) * (1.0 / 4096.0); }\n"

// Per-pass gating shared by spheres and cylinders: pass 0 draws opaque classes, pass 1
// transparent ones (first into depth only, then colour over the opaque image).
#define SX3D_PASS_UNIFORMS \
  "uniform int drawPass;\n"                                                     \
  SX3D_PER_CLASS("float sx3d_transparency")                                          \
  "uniform vec3 radiusParams;\n" /* fixed, scale times vdW, highlight factor */ \
  "uniform vec3 loqParams;\n"    /* full px, diffuse px, viewport height px */  \
  "uniform int highlightAtom;\n"                                                \
  /* Which atoms this draw is for: look drawLook, and with look 0 the classes in classMask */ \
  "uniform int drawLook;\n"                                                     \
  "uniform uint classMask;\n"                                                   \
  "bool drawn(uvec4 a) {\n"                                                     \
  "  int look = atomLook(a);\n"                                                 \
  "  return look == drawLook && (look != 0 || (classMask >> atomClass(a) & 1u) != 0u);\n" \
  "}\n"

// One triangle per atom: vertex 3i + k is corner k of atom i, or of the atom listed i-th.
inline constexpr const char* kSphereVertex =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n" SX3D_RECORDS SX3D_PASS_UNIFORMS SX3D_IMPOSTOR_BOUNDS
    "flat out vec3 vCenter;\n"
    "flat out float vRadius;\n"
    "flat out int vQuality;\n"
    "flat out int vHighlight;\n"
    "flat out vec3 vAmbient;\n"
    "flat out vec3 vDiffuse;\n"
    "flat out vec3 vSpecular;\n" SX3D_CLASS_TERMS
    "uniform highp usampler2D atomList;\n"
    "uniform bool useList;\n" /* the occlusion culler's atoms, or all */
    "void main() {\n"
    "  int slot = gl_VertexID / 3;\n"
    "  int corner = gl_VertexID - slot * 3;\n"
    "  int atom = useList ? int(record(atomList, slot).x) : slot;\n"
    "  uvec4 rec = record(atomRecords, atom);\n"
    "  uint cls = atomClass(rec);\n"
    "  bool highlight = atom == highlightAtom || atomMarked(rec);\n"
    "  float r = (radiusParams.x + radiusParams.y * atomVdw(rec)) * (atom == highlightAtom ? "
    "radiusParams.z : "
    "1.0);\n"
    "  bool transparentClass = sx3d_transparency[cls] > 0.0;\n"
    "  if (atomHidden(rec) || atomInMesh(rec) || !drawn(rec) ||\n"
    "      transparentClass != (drawPass == 1) || r <= 0.0) {\n"
    "    cull();\n"
    "    return;\n"
    "  }\n"
    "  vec3 c = (x3d_ModelViewMatrix * vec4(atomCentre(rec), 1.0)).xyz;\n"
    "  vCenter = c; vRadius = r; vHighlight = highlight ? 1 : 0;\n"
    "  classTerms(cls, atomColor(atom), vAmbient, vDiffuse, vSpecular);\n"
    "  float pixels = r * x3d_ProjectionMatrix[1][1] / max(-c.z, 1e-6) * 0.5 * loqParams.z;\n"
    "  vQuality = pixels >= loqParams.x ? 0 : (pixels >= loqParams.y ? 1 : 2);\n"
    "  sphereTriangle(c, r, corner);\n"
    "}\n";

inline constexpr const char* kSphereFragment =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n" SX3D_SHADE SX3D_GLOW SX3D_IMPOSTOR_FRAGMENT
    "flat in vec3 vCenter;\n"
    "flat in float vRadius;\n"
    "flat in int vQuality;\n"
    "flat in int vHighlight;\n"
    "flat in vec3 vAmbient;\n"
    "flat in vec3 vDiffuse;\n"
    "flat in vec3 vSpecular;\n"
    "void main() {\n"
    "  vec3 rd = eyeRay();\n"
    "  vec3 P;\n"
    "  if (!hitSphere(rd, vCenter, vRadius, P)) discard;\n"
    "  if (vQuality == 2) {\n"  // flat: the colour a head-on diffuse light gives
    "    fragColor = shade(vAmbient, vDiffuse, vSpecular, vCenter, vec3(0.0, 0.0, 1.0), -rd, 2);\n"
    "  } else {\n"
    "    fragColor =\n"
    "        shade(vAmbient, vDiffuse, vSpecular, P, (P - vCenter) / vRadius, -rd, vQuality);\n"
    "  }\n"
    "  if (vHighlight == 1) fragColor.rgb = glow(fragColor.rgb, (P - vCenter) / vRadius, -rd);\n"
    "  gl_FragDepth = depthOf(P);\n"
    "}\n";

// One triangle per bond: vertex 3i + k is corner k of bond i, or of the bond listed i-th.
inline constexpr const char* kCylinderVertex =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n"
    "uniform float bondRadius;\n" SX3D_RECORDS SX3D_PASS_UNIFORMS SX3D_IMPOSTOR_BOUNDS
    "flat out vec3 vA;\n"
    "flat out vec3 vB;\n"
    "flat out ivec2 vDrawn;\n"   /* which halves this draw is for */
    "flat out int vHighlight;\n" /* bonds are not highlighted; surface stages read it */
    "flat out int vQuality;\n"
    "flat out vec3 vAmbientA, vAmbientB, vDiffuseA, vDiffuseB;\n"
    "flat out vec3 vSpecularA, vSpecularB;\n" SX3D_CLASS_TERMS
    "uniform highp usampler2D bondList;\n"
    "uniform bool useList;\n" /* the occlusion culler's bonds, or all */
    "void main() {\n"
    "  int slot = gl_VertexID / 3;\n"
    "  int corner = gl_VertexID - slot * 3;\n"
    "  int bond = useList ? int(record(bondList, slot).x) : slot;\n"
    "  uvec4 ends = record(bondRecords, bond);\n"
    "  uvec4 atomA = record(atomRecords, int(ends.x)), atomB = record(atomRecords, int(ends.y));\n"
    "  uvec2 classes = uvec2(atomClass(atomA), atomClass(atomB));\n"
    "  float r = bondRadius;\n"
    "  bool transparentBond = sx3d_transparency[classes.x] > 0.0 || sx3d_transparency[classes.y] > "
    "0.0;\n"
    "  vDrawn = ivec2(drawn(atomA) ? 1 : 0, drawn(atomB) ? 1 : 0);\n"
    "  vHighlight = 0;\n"
    "  if (vDrawn == ivec2(0) || atomHidden(atomA) || atomHidden(atomB) || atomInMesh(atomA) ||\n"
    "      atomInMesh(atomB) ||\n"
    "      transparentBond != (drawPass == 1) || r <= 0.0) {\n"
    "    cull();\n"
    "    return;\n"
    "  }\n"
    "  vec3 a = (x3d_ModelViewMatrix * vec4(atomCentre(atomA), 1.0)).xyz;\n"
    "  vec3 b = (x3d_ModelViewMatrix * vec4(atomCentre(atomB), 1.0)).xyz;\n"
    "  vA = a; vB = b;\n"
    "  classTerms(classes.x, atomColor(int(ends.x)), vAmbientA, vDiffuseA, vSpecularA);\n"
    "  classTerms(classes.y, atomColor(int(ends.y)), vAmbientB, vDiffuseB, vSpecularB);\n"
    "  float depth = max(min(-a.z, -b.z), 1e-6);\n"
    "  float pixels = r * x3d_ProjectionMatrix[1][1] / depth * 0.5 * loqParams.z;\n"
    "  vQuality = pixels >= loqParams.x ? 0 : (pixels >= loqParams.y ? 1 : 2);\n"
    "  cylinderTriangle(a, b, r, corner);\n"
    "}\n";

// The eye ray rd against the open tube of radius r from a to b (eye space, the eye at the
// origin): the hit P, its distance s along the unit axis A from a, and the unit normal N; false
// for a miss or a hit outside the drawn half (drawn.x: the half at a, drawn.y: at b).
#define SX3D_HIT_CYLINDER                                                                      \
  "bool hitCylinder(vec3 rd, vec3 a, vec3 b, float r, ivec2 drawn, out vec3 P, out float s,\n" \
  "                 out vec3 A, out vec3 N) {\n"                                               \
  "  vec3 axis = b - a;\n"                                                                     \
  "  float len = length(axis);\n"                                                              \
  "  if (len <= 0.0) return false;\n"                                                          \
  "  A = axis / len;\n"                                                                        \
  "  vec3 dp = rd - A * dot(rd, A);\n"                                                         \
  "  vec3 op = -a + A * dot(a, A);\n"                                                          \
  "  float qa = dot(dp, dp), qb = dot(op, dp), qc = dot(op, op) - r * r;\n"                    \
  "  float disc = qb * qb - qa * qc;\n"                                                        \
  "  if (disc < 0.0 || qa <= 0.0) return false;\n"                                             \
  "  float t = (-qb - sqrt(disc)) / qa;\n"                                                     \
  "  if (t <= 0.0) return false;\n"                                                            \
  "  P = rd * t;\n"                                                                            \
  "  s = dot(P - a, A);\n"                                                                     \
  "  if (s < 0.0 || s > len) return false;\n" /* open tube: the ends lie in the atoms */       \
  "  if ((s < 0.5 * len ? drawn.x : drawn.y) == 0) return false;\n"                            \
  "  N = normalize(P - a - A * s);\n"                                                          \
  "  return true;\n"                                                                           \
  "}\n"

inline constexpr const char* kCylinderFragment =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n"
    "uniform float bondRadius;\n" SX3D_SHADE SX3D_IMPOSTOR_FRAGMENT SX3D_HIT_CYLINDER
    "flat in vec3 vA;\n"
    "flat in vec3 vB;\n"
    "flat in ivec2 vDrawn;\n"
    "flat in int vQuality;\n"
    "flat in vec3 vAmbientA, vAmbientB, vDiffuseA, vDiffuseB;\n"
    "flat in vec3 vSpecularA, vSpecularB;\n"
    "void main() {\n"
    "  vec3 rd = eyeRay();\n"
    "  vec3 P, A, N;\n"
    "  float s;\n"
    "  if (!hitCylinder(rd, vA, vB, bondRadius, vDrawn, P, s, A, N)) discard;\n"
    "  fragColor = s < 0.5 * length(vB - vA)\n"
    "                  ? shade(vAmbientA, vDiffuseA, vSpecularA, P, N, -rd, vQuality)\n"
    "                  : shade(vAmbientB, vDiffuseB, vSpecularB, P, N, -rd, vQuality);\n"
    "  gl_FragDepth = depthOf(P);\n"
    "}\n";

// Impostors shaded by a surface function (surface_program.h): the same vertex stages, and
// fragment stages that find the hit, give the function its point, and write the hit's depth.
// Host names that a surface function must not take (the SLC renames its own out of the way).
inline constexpr const char* kSurfaceHostNames[] = {
    "main",         "vRay",           "fragColor",    "eyeRay",     "depthOf",      "hitSphere",
    "hitCylinder",  "vCenter",        "vRadius",      "vA",         "vB",           "vDrawn",
    "vHighlight",   "bondRadius",     "highlighted",  "glow",       "sx3d_surface", "sx3d_vEye",
    "sx3d_vNormal", "sx3d_vTexCoord", "sx3d_vObject", "sx3d_vKeep", "sx3d_vMarked", "sx3d_vAtom"};

#define SX3D_SURFACE_HEAD                                          \
  "#version 300 es\n"                                              \
  "precision highp float;\n"                                       \
  "precision highp int;\n" SX3D_IMPOSTOR_FRAGMENT                  \
  "uniform mat4 x3d_ModelViewMatrix;\n"                            \
  "uniform mat3 x3d_NormalMatrix;\n"                               \
  "flat in int vHighlight;\n" SX3D_GLOW                            \
  "vec4 highlighted(vec4 c, vec3 N, vec3 V) {\n"                   \
  "  return vHighlight == 1 ? vec4(glow(c.rgb, N, V), c.a) : c;\n" \
  "}\n"

// Object space of the hit: the primitive's own frame, the one the X3D export's Sphere or
// half-bond Cylinder has in its Transform (the view is rigid: its inverse rotation is the
// transpose). Texture coordinates as X3D gives a Sphere or Cylinder: u around the y axis, v
// up it.
inline constexpr const char* kSurfaceSphereHead = SX3D_SURFACE_HEAD
    "flat in vec3 vCenter;\n"
    "flat in float vRadius;\n";
inline constexpr const char* kSurfaceSphereMain =
    "void main() {\n"
    "  vec3 rd = eyeRay();\n"
    "  vec3 P;\n"
    "  if (!hitSphere(rd, vCenter, vRadius, P)) discard;\n"
    "  vec3 N = (P - vCenter) / vRadius;\n"
    "  vec3 local = transpose(mat3(x3d_ModelViewMatrix)) * (P - vCenter);\n"
    "  vec3 d = local / vRadius;\n"
    "  vec2 uv = vec2(atan(d.x, d.z) * 0.15915494 + 0.5, asin(clamp(d.y, -1.0, 1.0)) * 0.31830989 "
    "+ "
    "0.5);\n"
    "  fragColor = highlighted(sx3d_surface(vec4(P, 1.0), vec4(N, 0.0), vec4(uv, 0.0, 1.0),\n"
    "                                       vec4(local, 1.0)), N, -rd);\n"
    "  gl_FragDepth = depthOf(P);\n"
    "}\n";

inline constexpr const char* kSurfaceCylinderHead = SX3D_SURFACE_HEAD SX3D_HIT_CYLINDER
    "uniform float bondRadius;\n"
    "flat in vec3 vA;\n"
    "flat in vec3 vB;\n"
    "flat in ivec2 vDrawn;\n";
// The half's frame: origin at its middle, y along the bond (the rotation that takes the
// bond's model-space direction to +y by the shortest way, as the export's Transform does).
inline constexpr const char* kSurfaceCylinderMain =
    "void main() {\n"
    "  vec3 rd = eyeRay();\n"
    "  vec3 P, A, N;\n"
    "  float s;\n"
    "  if (!hitCylinder(rd, vA, vB, bondRadius, vDrawn, P, s, A, N)) discard;\n"
    "  float len = length(vB - vA);\n"
    "  float mid = s < 0.5 * len ? 0.25 * len : 0.75 * len;\n"
    "  mat3 back = transpose(mat3(x3d_ModelViewMatrix));\n"
    "  vec3 v = back * (P - vA - A * mid), a = back * A;\n"
    "  vec3 k = vec3(-a.z, 0.0, a.x);\n" /* a x (0, 1, 0) */
    "  vec3 local = a.y < -0.9999 ? vec3(v.x, -v.y, -v.z)\n"
    "                             : v * a.y + cross(k, v) + k * dot(k, v) / (1.0 + a.y);\n"
    "  vec2 uv = vec2(atan(local.x, local.z) * 0.15915494 + 0.5, local.y / (0.5 * len) + 0.5);\n"
    "  fragColor = highlighted(sx3d_surface(vec4(P, 1.0), vec4(N, 0.0), vec4(uv, 0.0, 1.0),\n"
    "                                       vec4(local, 1.0)), N, -rd);\n"
    "  gl_FragDepth = depthOf(P);\n"
    "}\n";

// Meshes (triangle_mesh.h: the cartoon, the molecular surface), one interleaved vertex
// buffer: each vertex takes its atom's record, so the atom's class terms, scheme colour, look,
// mark and hidden bit shade, gate and glow the mesh as they do the atom's impostor. A triangle
// whose vertices differ (a hidden residue next to a shown one) is cut where the interpolated
// keep weight crosses one half. Vertex stage shared by the built-in, surface and pick
// programs.
inline constexpr const char* kMeshVertex =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n" SX3D_RECORDS SX3D_PASS_UNIFORMS
    "uniform mat4 x3d_ModelViewMatrix;\n"
    "uniform mat4 x3d_ProjectionMatrix;\n"
    "uniform float meshOpacity;\n"
    "uniform bool pickAll;\n" /* the pick draw: every shown atom, whatever its look or pass */
    "layout(location = 0) in vec3 aPosition;\n"
    "layout(location = 1) in vec2 aNormal;\n" /* octahedral, snorm16 */
    "layout(location = 2) in uint aAtom;\n"
    "layout(location = 3) in vec2 aTexCoord;\n"
    "out vec3 sx3d_vEye;\n"
    "out vec3 sx3d_vNormal;\n"
    "out vec2 sx3d_vTexCoord;\n"
    "out vec3 sx3d_vObject;\n"
    "out float sx3d_vKeep;\n"
    "out float sx3d_vMarked;\n"
    "flat out uint sx3d_vAtom;\n"
    "out vec3 vAmbient, vDiffuse, vSpecular;\n" SX3D_CLASS_TERMS
    "vec3 octahedral(vec2 e) {\n"
    "  vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));\n"
    "  if (n.z < 0.0) n.xy = (1.0 - abs(e.yx)) * vec2(e.x >= 0.0 ? 1.0 : -1.0, e.y >= 0.0 ? 1.0 : "
    "-1.0);\n"
    "  return normalize(n);\n"
    "}\n"
    "void main() {\n"
    "  int atom = int(aAtom);\n"
    "  uvec4 rec = record(atomRecords, atom);\n"
    "  uint cls = atomClass(rec);\n"
    "  bool transparent = sx3d_transparency[cls] > 0.0 || meshOpacity < 1.0;\n"
    "  bool keep = pickAll || (drawn(rec) && transparent == (drawPass == 1));\n"
    "  sx3d_vKeep = !atomHidden(rec) && keep ? 1.0 : 0.0;\n"
    "  sx3d_vMarked = atomMarked(rec) || atom == highlightAtom ? 1.0 : 0.0;\n"
    "  sx3d_vAtom = aAtom;\n"
    "  classTerms(cls, atomColor(atom), vAmbient, vDiffuse, vSpecular);\n"
    "  vSpecular.z *= meshOpacity;\n"
    "  vec4 eye = x3d_ModelViewMatrix * vec4(aPosition, 1.0);\n"
    "  sx3d_vEye = eye.xyz;\n"
    "  sx3d_vNormal = mat3(x3d_ModelViewMatrix) * octahedral(aNormal);\n" /* the view is rigid */
    "  sx3d_vTexCoord = aTexCoord;\n"
    "  sx3d_vObject = aPosition;\n"
    "  gl_Position = x3d_ProjectionMatrix * eye;\n"
    "}\n";

#define SX3D_MESH_INPUTS       \
  "in vec3 sx3d_vEye;\n"       \
  "in vec3 sx3d_vNormal;\n"    \
  "in vec2 sx3d_vTexCoord;\n"  \
  "in vec3 sx3d_vObject;\n"    \
  "in float sx3d_vKeep;\n"     \
  "in float sx3d_vMarked;\n"   \
  "flat in uint sx3d_vAtom;\n" \
  "in vec3 vAmbient, vDiffuse, vSpecular;\n"

// Per-pixel Blinn-Phong over the interpolated normal (a mesh's back faces, seen through a cut
// or an open end, are lit from their side).
inline constexpr const char* kMeshFragment =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n" SX3D_SHADE SX3D_GLOW SX3D_MESH_INPUTS
    "out vec4 fragColor;\n"
    "void main() {\n"
    "  if (sx3d_vKeep < 0.5) discard;\n"
    "  vec3 N = normalize(gl_FrontFacing ? sx3d_vNormal : -sx3d_vNormal);\n"
    "  vec3 V = normalize(-sx3d_vEye);\n"
    "  fragColor = shade(vAmbient, vDiffuse, vSpecular, sx3d_vEye, N, V, 0);\n"
    "  if (sx3d_vMarked > 0.5) fragColor.rgb = glow(fragColor.rgb, N, V);\n"
    "}\n";

// The atom under one pixel: its index + 1 (0: none) and the distance from the eye, the ray
// parameter the CPU picker compares with its impostor hit.
inline constexpr const char* kMeshPickFragment =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n" SX3D_MESH_INPUTS
    "out uvec4 pickId;\n"
    "void main() {\n"
    "  if (sx3d_vKeep < 0.5) discard;\n"
    "  pickId = uvec4(sx3d_vAtom + 1u, floatBitsToUint(length(sx3d_vEye)), 0u, 0u);\n"
    "}\n";

// A surface function on a mesh: the interpolated point, normal and texture coordinate, and
// the molecule's own frame as object space (the cartoon and the surface have no frame of
// their own, and a pattern in the molecule's frame stays on it as the view turns).
inline constexpr const char* kSurfaceMeshHead =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n"
    "uniform mat4 x3d_ModelViewMatrix;\n"
    "uniform mat4 x3d_ProjectionMatrix;\n"
    "uniform mat3 x3d_NormalMatrix;\n"
    "out vec4 fragColor;\n" SX3D_GLOW SX3D_MESH_INPUTS
    "vec4 highlighted(vec4 c, vec3 N, vec3 V) {\n"
    "  return sx3d_vMarked > 0.5 ? vec4(glow(c.rgb, N, V), c.a) : c;\n"
    "}\n";
inline constexpr const char* kSurfaceMeshMain =
    "void main() {\n"
    "  if (sx3d_vKeep < 0.5) discard;\n"
    "  vec3 N = normalize(gl_FrontFacing ? sx3d_vNormal : -sx3d_vNormal);\n"
    "  vec3 V = normalize(-sx3d_vEye);\n"
    "  fragColor = highlighted(sx3d_surface(vec4(sx3d_vEye, 1.0), vec4(N, 0.0),\n"
    "                                       vec4(sx3d_vTexCoord, 0.0, 1.0),\n"
    "                                       vec4(sx3d_vObject, 1.0)), N, V);\n"
    "}\n";

#undef SX3D_MESH_INPUTS

// Wireframe: each bond is two segments (vertices 4i .. 4i+3), each half in its atom's
// colour; atoms are points (vertex i), so bondless atoms (ions, waters) stay visible.
inline constexpr const char* kLineVertex =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n" SX3D_RECORDS
    "uniform mat4 x3d_ModelViewMatrix;\n"
    "uniform mat4 x3d_ProjectionMatrix;\n"
    "flat out uint vClass;\n"
    "flat out vec4 vColor;\n"
    "void main() {\n"
    "  int bond = gl_VertexID >> 2, v = gl_VertexID & 3;\n"
    "  uvec4 ends = record(bondRecords, bond);\n"
    "  uvec4 atomA = record(atomRecords, int(ends.x)), atomB = record(atomRecords, int(ends.y));\n"
    "  vec3 a = atomCentre(atomA), b = atomCentre(atomB);\n"
    "  vec3 p = v == 0 ? a : (v == 3 ? b : 0.5 * (a + b));\n"
    "  vClass = v < 2 ? atomClass(atomA) : atomClass(atomB);\n"
    "  vColor = atomColor(int(v < 2 ? ends.x : ends.y));\n"
    "  gl_Position = x3d_ProjectionMatrix * x3d_ModelViewMatrix * vec4(p, 1.0);\n"
    "  if (atomHidden(atomA) || atomHidden(atomB)) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);\n"
    "}\n";

inline constexpr const char* kPointVertex =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n" SX3D_RECORDS
    "uniform mat4 x3d_ModelViewMatrix;\n"
    "uniform mat4 x3d_ProjectionMatrix;\n"
    "flat out uint vClass;\n"
    "flat out vec4 vColor;\n"
    "uniform int highlightAtom;\n"
    "flat out int vHighlight;\n"
    "void main() {\n"
    "  uvec4 rec = record(atomRecords, gl_VertexID);\n"
    "  vClass = atomClass(rec);\n"
    "  vColor = atomColor(gl_VertexID);\n"
    "  vHighlight = gl_VertexID == highlightAtom || atomMarked(rec) ? 1 : 0;\n"
    "  gl_PointSize = vHighlight == 1 ? 9.0 : 3.0;\n"
    "  gl_Position = x3d_ProjectionMatrix * x3d_ModelViewMatrix * vec4(atomCentre(rec), 1.0);\n"
    "  if (atomHidden(rec)) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);\n"
    "}\n";

// Unlit colour by class (ambient plus diffuse, clamped), for lines and points.
#define SX3D_FLAT_HEAD \
  "#version 300 es\n"                                                                            \
  "precision highp float;\n"                                                                     \
  "precision highp int;\n" SX3D_PER_CLASS("vec3 sx3d_baseColor") SX3D_PER_CLASS("float sx3d_Ka") \
      SX3D_PER_CLASS("float sx3d_Kd")                                                            \
          SX3D_PER_CLASS("float sx3d_transparency") "flat in uint vClass;\n"                 \
              "flat in vec4 vColor;\n"

inline constexpr const char* kFlatFragment = SX3D_FLAT_HEAD
    "out vec4 fragColor;\n"
    "void main() {\n"
    "  vec3 base = vColor.a > 0.0 ? vColor.rgb : sx3d_baseColor[vClass];\n"
    "  vec3 color = base * min(sx3d_Ka[vClass] + sx3d_Kd[vClass], 1.0);\n"
    "  fragColor = vec4(color, 1.0 - sx3d_transparency[vClass]);\n"
    "}\n";

inline constexpr const char* kPointFragment = SX3D_FLAT_HEAD
    "flat in int vHighlight;\n"
    "out vec4 fragColor;\n"
    "void main() {\n"
    "  vec3 base = vColor.a > 0.0 ? vColor.rgb : sx3d_baseColor[vClass];\n"
    "  vec3 color = base * min(sx3d_Ka[vClass] + sx3d_Kd[vClass], 1.0);\n"
    "  if (vHighlight == 1) color = mix(color, vec3(1.0, 0.2, 0.85), 0.6);\n"
    "  fragColor = vec4(color, 1.0 - sx3d_transparency[vClass]);\n"
    "}\n";

#undef SX3D_FLAT_HEAD
#undef SX3D_SURFACE_HEAD
#undef SX3D_HIT_CYLINDER
#undef SX3D_GLOW
#undef SX3D_CLASS_TERMS
#undef SX3D_SHADE
#undef SX3D_RECORDS
#undef SX3D_PASS_UNIFORMS
#undef SX3D_PER_CLASS
#undef SX3D_STRINGIFY
#undef SX3D_STRINGIFY2
#undef SX3D_CLASSES_LITERAL

}  // namespace sx3d::render::shaders

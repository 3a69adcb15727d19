// Impostors shaded by any fragment shader: the surface-function contract.
//
// A library shader's fragment stage (shaders/NAME/) or a dropped one, in GLSL, Cg or HLSL, runs
// on the ray-cast hit of an atom's sphere or a bond half's cylinder instead of on an
// interpolated fragment. The SLC turns it into `vec4 sx3d_surface(...)` (slc/ir/surface.h); the
// impostor's own main finds the hit, hands it over and writes the hit's true depth, so the
// shader needs nothing of its own for impostors. What a surface may read, by its GLSL name or
// its Cg/HLSL semantic (the outputs of the library's shared vertex stage, shaders/common/):
//   vPosition   TEXCOORD0  eye-space position of the hit
//   vNormal     TEXCOORD1  eye-space unit normal
//   vTexCoord   TEXCOORD2  texture coordinate: u around the primitive's y axis, v up it, as
//                          X3D gives a Sphere or a Cylinder
//   vObjectPos  TEXCOORD3  object-space position: in the atom's (bond half's) own frame, the
//                          one the X3D export's Sphere (Cylinder) has in its Transform, so a
//                          procedural pattern stays on the atom as the view turns
// and uniforms: its own (each draw sets them from the look's values, the manifest's defaults
// or zero), x3d_ModelViewMatrix, x3d_ProjectionMatrix and x3d_NormalMatrix (the host's; the
// SLC's binding maps gl_ModelViewMatrix and the dissertation's names to these). A sampler2D
// gets a checker texture, a samplerCube a sky. Any other input is refused at its line.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "render/shader_manifest.h"
#include "slc/slc.h"

namespace sx3d::render {

// The SLC options of the contract above.
const slc::SurfaceOptions& impostor_surface_options();

// One fragment stage -> the surface function (result.code) and its uniforms; errors with
// line and column in result.diagnostics.
slc::SurfaceResult convert_surface_shader(std::string_view source, slc::Language language,
                                          const std::string& entry = {});

// The sphere and cylinder fragment programs (GLSL ES 3.00) around a converted surface; the
// vertex stages are the built-in program's (molecule_shaders.h).
std::string sphere_surface_fragment(std::string_view surface_code);
std::string cylinder_surface_fragment(std::string_view surface_code);
// The same for meshes (the cartoon, the surface), over the mesh vertex stage.
std::string mesh_surface_fragment(std::string_view surface_code);

// The library (shaders/*/manifest.json, embedded at build time), and one of it by name.
std::span<const LibraryShader> library_shaders();
const LibraryShader* find_library_shader(std::string_view name);
// The vertex stage the library's surface shaders share (shaders/common/): glsl, cg, hlsl.
std::span<const LibrarySource> common_vertex_stages();
// The library shader's uniform of that name, or null.
const ManifestUniform* find_uniform(const LibraryShader& shader, std::string_view name);

}  // namespace sx3d::render

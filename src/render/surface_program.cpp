#include "render/surface_program.h"

#include "render/molecule_shaders.h"
#include "render/shader_library_table.h"

namespace sx3d::render {

const slc::SurfaceOptions& impostor_surface_options() {
  static const slc::SurfaceOptions options = [] {
    slc::SurfaceOptions o;
    o.function = "sx3d_surface";
    o.slots = {{"vPosition", "TEXCOORD0", "eye-space position"},
               {"vNormal", "TEXCOORD1", "eye-space normal"},
               {"vTexCoord", "TEXCOORD2", "texture coordinate"},
               {"vObjectPos", "TEXCOORD3", "object-space position"}};
    o.host_uniforms = {{"x3d_ModelViewMatrix", "float4x4"},
                       {"x3d_ProjectionMatrix", "float4x4"},
                       {"x3d_NormalMatrix", "float3x3"}};
    for (const char* n : shaders::kSurfaceHostNames) o.host_names.emplace_back(n);
    return o;
  }();
  return options;
}

slc::SurfaceResult convert_surface_shader(std::string_view source, slc::Language language,
                                          const std::string& entry) {
  slc::Options options;
  options.entry = entry;
  options.banner = false;
  options.keep_comments = false;
  return slc::convert_surface(source, language, impostor_surface_options(), options);
}

namespace {

// #extension lines must come before the host's declarations.
std::string assemble(std::string_view head, std::string_view surface, std::string_view main) {
  std::string extensions, body;
  size_t at = 0;
  while (at < surface.size()) {
    size_t end = surface.find('\n', at);
    if (end == std::string_view::npos) end = surface.size();
    std::string_view line = surface.substr(at, end - at);
    (line.rfind("#extension", 0) == 0 ? extensions : body).append(line).push_back('\n');
    at = end + 1;
  }
  std::string out(head.substr(0, head.find('\n') + 1));  // #version
  out += extensions;
  out += head.substr(head.find('\n') + 1);
  out += body;
  out += main;
  return out;
}

}  // namespace

std::string sphere_surface_fragment(std::string_view surface_code) {
  return assemble(shaders::kSurfaceSphereHead, surface_code, shaders::kSurfaceSphereMain);
}

std::string cylinder_surface_fragment(std::string_view surface_code) {
  return assemble(shaders::kSurfaceCylinderHead, surface_code, shaders::kSurfaceCylinderMain);
}

std::string mesh_surface_fragment(std::string_view surface_code) {
  return assemble(shaders::kSurfaceMeshHead, surface_code, shaders::kSurfaceMeshMain);
}

std::span<const LibraryShader> library_shaders() {
  return library::kShaders;
}

const LibraryShader* find_library_shader(std::string_view name) {
  for (const LibraryShader& s : library::kShaders)
    if (name == s.name) return &s;
  return nullptr;
}

std::span<const LibrarySource> common_vertex_stages() {
  return library::kCommonVertex;
}

const ManifestUniform* find_uniform(const LibraryShader& shader, std::string_view name) {
  for (const ManifestUniform& u : shader.uniforms)
    if (name == u.name) return &u;
  return nullptr;
}

}  // namespace sx3d::render

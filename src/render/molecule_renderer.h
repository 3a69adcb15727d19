// Draws a MoleculeGeometry with WebGL2 / GLES 3 (molecule_renderer_gl.cpp, wasm tree only).
// The records go to two textures once per molecule in upload(); draw() only sets uniforms and
// issues one draw per primitive kind and pass: nothing is allocated per frame.
//
// Why textures and gl_VertexID rather than instanced draws: SwiftShader, the WebGL of
// machines without a GPU (and of headless browsers), runs an instanced draw as one draw per
// instance; measured in Chromium here, a million instanced quads took 18x longer than the
// same million as plain triangles. Pulling records by vertex index is as fast as instancing
// on real GPUs and keeps the GPU copy at the records' own 16 bytes per atom and 8 per bond.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/element_shading.h"
#include "render/molecule_geometry.h"
#include "render/triangle_mesh.h"

namespace sx3d::render {

// Values of a surface program's uniforms by name (a vec3 is three numbers); what is missing
// is zero.
using UniformValues = std::map<std::string, std::vector<float>, std::less<>>;

// One draw of atoms and bond halves with a surface program (surface_program.h): those of look
// `look`, and with look 0 those of the element classes in class_mask.
struct SurfaceDraw {
  std::string key;  // as given to add_surface
  int look = 0;
  uint32_t class_mask = 0;
  bool transparent = false;  // drawn in the transparent pass, blended
  const UniformValues* values = nullptr;
};

struct FrameStats {
  uint32_t draw_calls = 0;
  uint64_t instances = 0;
};

class MoleculeRenderer {
 public:
  MoleculeRenderer() = default;
  ~MoleculeRenderer();
  MoleculeRenderer(const MoleculeRenderer&) = delete;
  MoleculeRenderer& operator=(const MoleculeRenderer&) = delete;

  // Compiles the programs in the current GL context; returns false with the compile log.
  bool init(std::string& error);
  // Replaces the drawn molecule; false (with a message) when it exceeds the GPU's textures.
  bool upload(const MoleculeGeometry& geometry, std::string& error);
  // Replaces one atom's record (a moved atom): one texel, its bonds follow.
  void update_atom(uint32_t index, const AtomRecord& record);
  // Draws nothing until the next upload and gives the textures' storage back (the mesh and
  // the colours too).
  void clear();
  // One colour per atom (color_schemes.h: RGBA8, alpha 0 for the class colour), or an empty
  // span for the element colours everywhere (no texture is read then).
  void upload_colors(std::span<const uint32_t> colors);
  void update_color(uint32_t index, uint32_t color);
  // The style's mesh (the cartoon or the surface, triangle_mesh.h), drawn with the atoms in
  // every draw until replaced; an empty mesh draws none. opacity < 1 draws it in the
  // transparent pass. False (with a message) when it is too big for the GPU's buffers.
  bool upload_mesh(const TriangleMesh& mesh, std::string& error);
  void set_mesh_opacity(float opacity) { mesh_opacity_ = opacity; }
  float mesh_opacity() const { return mesh_opacity_; }
  bool has_mesh() const { return mesh_index_count_ != 0; }
  // The atom whose mesh triangle is under drawing-buffer pixel (x, y), -1 for none, and the
  // distance from the eye to it (a Ray's t): one draw of the mesh into a 1x1 target through a
  // projection that makes that pixel the whole viewport, read back; a second pick at the same
  // view draws and keeps the whole view's ids, and later ones read them (a grid of 1,700
  // picks on 4HHB's cartoon took minutes one pixel at a time on SwiftShader).
  int32_t pick_mesh(const Camera& camera, float x, float y, float& distance);
  // Compiles the sphere and cylinder programs of a converted surface function under `key`
  // (kept until the renderer goes); false with the GL log. uniforms: what the code declares.
  bool add_surface(const std::string& key, const std::string& code,
                   const std::vector<std::pair<std::string, std::string>>& uniforms,
                   std::string& error);
  bool has_surface(const std::string& key) const { return surfaces_.count(key) != 0; }
  // Deletes the programs under `key` (a shader loaded again under its name).
  void forget_surface(const std::string& key);
  // highlight: atom index or -1. only_atoms, only_bonds: the atoms and bonds to draw (the
  // occlusion culler's lists), or a null span for all. The built-in program draws look 0's
  // atoms of the classes in builtin_classes; `surfaces` the rest. Clears nothing: the caller
  // clears and sets the viewport.
  FrameStats draw(const Camera& camera, const ShadingTable& shading, const StyleParams& style,
                  int32_t highlight, std::span<const uint32_t> only_atoms = {},
                  std::span<const uint32_t> only_bonds = {}, const QualityThresholds& quality = {},
                  uint32_t builtin_classes = ~0u, std::span<const SurfaceDraw> surfaces = {});
  size_t gpu_bytes() const { return gpu_bytes_; }

 private:
  struct Program {
    unsigned id = 0;
    int model_view = -1, projection = -1;
    int base_color = -1, ka = -1, kd = -1, ks = -1, phong_n = -1, transparency = -1;
    int light_position = -1, draw_pass = -1, radius_params = -1, loq_params = -1;
    int highlight = -1, bond_radius = -1, use_list = -1, draw_look = -1, class_mask = -1;
    int normal_matrix = -1, use_atom_colors = -1, mesh_opacity = -1, pick_all = -1;
    std::vector<std::pair<int, std::string>> uniforms;  // surface programs: location, type
    std::vector<std::string> names;                     // and name
  };
  struct Surface {
    Program sphere, cylinder, mesh;
  };
  bool build(Program& p, const char* vs, const char* fs, std::string& error);
  void locate(Program& p);  // the uniforms' locations, the record textures' units
  // Draws two atoms and a bond where nothing shows, with the built-in programs or the surface
  // `surface`, so that the driver builds their pipelines now rather than at a frame.
  void warm_up(const std::string& surface = {});
  void set_common(const Program& p, const Camera& camera, const ShadingTable& shading,
                  int32_t highlight);
  void set_surface_uniforms(const Program& p, const UniformValues* values);
  void render_pick_ids(const Camera& camera, const glm::mat4& projection, int w, int h);
  static constexpr int kAtomUnit = 0, kBondUnit = 1, kAtomListUnit = 2, kBondListUnit = 3;
  // The textures a surface's samplers get: a checker (sampler2D) and a sky (samplerCube).
  static constexpr int kTexture2DUnit = 4, kTextureCubeUnit = 5, kAtomColorUnit = 6;

  Program sphere_, cylinder_, line_, point_, mesh_, mesh_pick_;
  std::map<std::string, Surface, std::less<>> surfaces_;
  unsigned checker_texture_ = 0, sky_texture_ = 0;
  unsigned vao_ = 0, atom_texture_ = 0, bond_texture_ = 0, atom_list_texture_ = 0,
           bond_list_texture_ = 0;
  unsigned atom_color_texture_ = 0;
  bool use_atom_colors_ = false;
  unsigned mesh_vao_ = 0, mesh_vertices_ = 0, mesh_indices_ = 0;
  unsigned warm_vao_ = 0, warm_vertices_ = 0, warm_indices_ = 0;  // warm_up's one triangle
  uint32_t mesh_index_count_ = 0;
  float mesh_opacity_ = 1.0f;
  unsigned pick_framebuffer_ = 0, pick_color_ = 0, pick_depth_ = 0;
  int pick_width_ = 0, pick_height_ = 0;
  uint64_t content_epoch_ = 0, pick_epoch_ = ~uint64_t(0);  // records or mesh changed
  glm::mat4 pick_view_{0.0f}, pick_projection_{0.0f};       // of the last pick
  std::vector<uint32_t> pick_ids_;  // the whole view's ids, when a pick read them
  int max_texture_size_ = 0;
  uint32_t atom_count_ = 0, bond_count_ = 0;
  size_t gpu_bytes_ = 0;
};

}  // namespace sx3d::render

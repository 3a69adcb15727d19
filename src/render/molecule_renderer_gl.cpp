#include <GLES3/gl3.h>

#include <algorithm>
#include <cstddef>
#include <cstring>

#include <glm/gtc/type_ptr.hpp>

#include "render/gl_program.h"
#include "render/molecule_renderer.h"
#include "render/molecule_shaders.h"
#include "render/surface_program.h"

namespace sx3d::render {

MoleculeRenderer::~MoleculeRenderer() {
  for (Program* p : {&sphere_, &cylinder_, &line_, &point_, &mesh_, &mesh_pick_})
    if (p->id) glDeleteProgram(p->id);
  for (auto& [key, s] : surfaces_) {
    glDeleteProgram(s.sphere.id);
    glDeleteProgram(s.cylinder.id);
    glDeleteProgram(s.mesh.id);
  }
  if (atom_color_texture_) glDeleteTextures(1, &atom_color_texture_);
  for (unsigned* a : {&mesh_vao_, &warm_vao_})
    if (*a) glDeleteVertexArrays(1, a);
  for (unsigned* b : {&mesh_vertices_, &mesh_indices_, &warm_vertices_, &warm_indices_})
    if (*b) glDeleteBuffers(1, b);
  if (pick_framebuffer_) glDeleteFramebuffers(1, &pick_framebuffer_);
  for (unsigned* r : {&pick_color_, &pick_depth_})
    if (*r) glDeleteRenderbuffers(1, r);
  if (checker_texture_) glDeleteTextures(1, &checker_texture_);
  if (sky_texture_) glDeleteTextures(1, &sky_texture_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (atom_texture_) glDeleteTextures(1, &atom_texture_);
  if (bond_texture_) glDeleteTextures(1, &bond_texture_);
  if (atom_list_texture_) glDeleteTextures(1, &atom_list_texture_);
  if (bond_list_texture_) glDeleteTextures(1, &bond_list_texture_);
}

bool MoleculeRenderer::build(Program& p, const char* vs_source, const char* fs_source,
                             std::string& error) {
  p.id = link_program(vs_source, fs_source, {}, error);
  if (!p.id) return false;
  locate(p);
  return true;
}

void MoleculeRenderer::locate(Program& p) {
  auto at = [&](const char* name) { return glGetUniformLocation(p.id, name); };
  p.model_view = at("x3d_ModelViewMatrix");
  p.projection = at("x3d_ProjectionMatrix");
  p.base_color = at("sx3d_baseColor");
  p.ka = at("sx3d_Ka");
  p.kd = at("sx3d_Kd");
  p.ks = at("sx3d_Ks");
  p.phong_n = at("sx3d_phongN");
  p.transparency = at("sx3d_transparency");
  p.light_position = at("lightPosition");
  p.draw_pass = at("drawPass");
  p.radius_params = at("radiusParams");
  p.loq_params = at("loqParams");
  p.highlight = at("highlightAtom");
  p.bond_radius = at("bondRadius");
  p.use_list = at("useList");
  p.draw_look = at("drawLook");
  p.class_mask = at("classMask");
  p.normal_matrix = at("x3d_NormalMatrix");
  p.use_atom_colors = at("useAtomColors");
  p.mesh_opacity = at("meshOpacity");
  p.pick_all = at("pickAll");
  // The record textures live on fixed units for every program.
  glUseProgram(p.id);
  glUniform1i(at("atomRecords"), kAtomUnit);
  glUniform1i(at("bondRecords"), kBondUnit);
  glUniform1i(at("atomList"), kAtomListUnit);
  glUniform1i(at("bondList"), kBondListUnit);
  glUniform1i(at("atomColors"), kAtomColorUnit);
  glUseProgram(0);
}

// A vertex array over one interleaved buffer as MeshVertex lays it out (24 bytes) and its
// index buffer; the array buffer stays bound for the caller's first glBufferData.
static void make_mesh_buffers(unsigned& vao, unsigned& vertices, unsigned& indices) {
  glGenVertexArrays(1, &vao);
  glGenBuffers(1, &vertices);
  glGenBuffers(1, &indices);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vertices);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices);
  const GLsizei stride = sizeof(MeshVertex);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(0));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_SHORT, GL_TRUE, stride,
                        reinterpret_cast<void*>(offsetof(MeshVertex, normal)));
  glEnableVertexAttribArray(2);
  glVertexAttribIPointer(2, 1, GL_UNSIGNED_INT, stride,
                         reinterpret_cast<void*>(offsetof(MeshVertex, atom)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 2, GL_UNSIGNED_SHORT, GL_TRUE, stride,
                        reinterpret_cast<void*>(offsetof(MeshVertex, u)));
  glBindVertexArray(0);
}

bool MoleculeRenderer::init(std::string& error) {
  // All programs are queued before any is asked about: one wait instead of one per stage,
  // and with KHR_parallel_shader_compile the driver compiles them side by side.
  Program* programs[] = {&sphere_, &cylinder_, &line_, &point_, &mesh_, &mesh_pick_};
  PendingProgram pending[] = {begin_program(shaders::kSphereVertex, shaders::kSphereFragment),
                              begin_program(shaders::kCylinderVertex, shaders::kCylinderFragment),
                              begin_program(shaders::kLineVertex, shaders::kFlatFragment),
                              begin_program(shaders::kPointVertex, shaders::kPointFragment),
                              begin_program(shaders::kMeshVertex, shaders::kMeshFragment),
                              begin_program(shaders::kMeshVertex, shaders::kMeshPickFragment)};
  bool ok = true;
  for (int i = 0; i < 6; ++i) {
    programs[i]->id = finish_program(pending[i], error);
    if (programs[i]->id) locate(*programs[i]);
    ok &= programs[i]->id != 0;
  }
  if (!ok) return false;
  // Every program pulls its data from the record textures by gl_VertexID, so the one vertex
  // array has no attributes (WebGL2 still wants one bound).
  glGenVertexArrays(1, &vao_);
  for (unsigned* t : {&atom_texture_, &bond_texture_, &atom_list_texture_, &bond_list_texture_}) {
    glGenTextures(1, t);
    glBindTexture(GL_TEXTURE_2D, *t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  }
  glGenTextures(1, &atom_color_texture_);
  glBindTexture(GL_TEXTURE_2D, atom_color_texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  make_mesh_buffers(mesh_vao_, mesh_vertices_, mesh_indices_);
  // The warm-up's own triangle, so that a mesh style's first frame finds its pipeline built
  // and warming never draws (or replaces) the mesh shown.
  make_mesh_buffers(warm_vao_, warm_vertices_, warm_indices_);
  {
    MeshVertex v[3] = {mesh_vertex({0, 0, -8}, {0, 0, 1}, 0), mesh_vertex({1, 0, -8}, {0, 0, 1}, 0),
                       mesh_vertex({0, 1, -8}, {0, 0, 1}, 0)};
    const uint32_t index[3] = {0, 1, 2};
    glBindVertexArray(warm_vao_);
    glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof index, index, GL_STATIC_DRAW);
    glBindVertexArray(0);
  }
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture_size_);
  clear();  // the record textures get storage: an empty molecule
  warm_up();
  return true;
}

// WebGL compiles for the GPU at a program's first draw, not at its link (ANGLE builds the
// pipeline for the draw's state then, and SwiftShader's JIT makes its pixel routine when the
// first pixel is shaded): measured on a fresh page at load 9, 1CRN's first frame took 370 to
// 510 ms, the same file's second 130 to 220 ms. So the viewer draws one atom and one bond at
// its creation, before any file arrives, in the opaque pass's state, over a depth buffer
// cleared to 0: every pixel is shaded and fails the depth test, nothing is written.
void MoleculeRenderer::warm_up(const std::string& surface) {
  // Its own two atoms in textures of its own: the molecule shown (if any) stays as it is.
  unsigned kept[4] = {atom_texture_, bond_texture_, atom_list_texture_, bond_list_texture_};
  uint32_t kept_atoms = atom_count_, kept_bonds = bond_count_;
  size_t kept_bytes = gpu_bytes_;
  unsigned* textures[4] = {&atom_texture_, &bond_texture_, &atom_list_texture_,
                           &bond_list_texture_};
  for (unsigned* t : textures) {
    glGenTextures(1, t);
    glBindTexture(GL_TEXTURE_2D, *t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  }
  MoleculeGeometry g;
  g.atoms = {AtomRecord{0, 0, -8, AtomRecord::pack(0, 1.5f)},
             AtomRecord{0, 1.5f, -8, AtomRecord::pack(0, 1.5f)}};
  g.bonds = {BondRecord{0, 1}};
  std::string unused;  // two atoms fit any GPU
  upload(g, unused);
  Camera camera;
  camera.orientation = glm::quat(1, 0, 0, 0);
  camera.center = glm::vec3(0, 0, -8);
  camera.distance = 8;
  camera.scene_center = camera.center;
  camera.scene_radius = 3;
  camera.width = camera.height = 64;
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  glViewport(0, 0, 64, 64);
  glDepthMask(GL_TRUE);
  glClearDepthf(0.0f);
  glClear(GL_DEPTH_BUFFER_BIT);
  glClearDepthf(1.0f);
  const unsigned kept_vao = mesh_vao_;
  const uint32_t kept_mesh = mesh_index_count_;
  mesh_vao_ = warm_vao_;
  mesh_index_count_ = 3;
  SurfaceDraw only{surface, 0, ~0u, false, nullptr};
  draw(camera, ShadingTable::defaults(), style_params(Style::kBallAndStick), -1, {}, {}, {},
       surface.empty() ? ~0u : 0u,
       surface.empty() ? std::span<const SurfaceDraw>() : std::span(&only, 1));
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  mesh_vao_ = kept_vao;
  mesh_index_count_ = kept_mesh;
  for (int k = 0; k < 4; ++k) {
    glDeleteTextures(1, textures[k]);
    *textures[k] = kept[k];
  }
  atom_count_ = kept_atoms;
  bond_count_ = kept_bonds;
  gpu_bytes_ = kept_bytes;
}

// A surface's default textures: an 8 x 8 checker for a sampler2D (tiled across the texture
// coordinates) and a sky for a samplerCube (light above, dark below), so that a textured or
// reflecting shader shows its pattern on atoms without an image of its own.
static unsigned make_checker() {
  unsigned t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  uint8_t texels[8 * 8 * 4];
  for (int i = 0; i < 64; ++i) {
    uint8_t v = ((i & 7) + (i >> 3)) % 2 ? 235 : 90;
    texels[i * 4 + 0] = texels[i * 4 + 1] = texels[i * 4 + 2] = v;
    texels[i * 4 + 3] = 255;
  }
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  return t;
}

static unsigned make_sky() {
  unsigned t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_CUBE_MAP, t);
  // +x -x +y -y +z -z: the horizon's colour on the sides, sky above, ground below.
  const uint8_t side[4] = {150, 180, 220, 255}, up[4] = {90, 140, 230, 255},
                down[4] = {70, 60, 50, 255};
  for (int face = 0; face < 6; ++face) {
    const uint8_t* c = face == 2 ? up : face == 3 ? down : side;
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_RGBA8, 1, 1, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, c);
  }
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
  return t;
}

bool MoleculeRenderer::add_surface(const std::string& key, const std::string& code,
                                   const std::vector<std::pair<std::string, std::string>>& uniforms,
                                   std::string& error) {
  if (surfaces_.count(key)) return true;
  Surface s;
  if (!build(s.sphere, shaders::kSphereVertex, sphere_surface_fragment(code).c_str(), error))
    return false;
  if (!build(s.cylinder, shaders::kCylinderVertex, cylinder_surface_fragment(code).c_str(),
             error)) {
    glDeleteProgram(s.sphere.id);
    return false;
  }
  if (!build(s.mesh, shaders::kMeshVertex, mesh_surface_fragment(code).c_str(), error)) {
    glDeleteProgram(s.sphere.id);
    glDeleteProgram(s.cylinder.id);
    return false;
  }
  for (Program* p : {&s.sphere, &s.cylinder, &s.mesh}) {
    glUseProgram(p->id);
    for (const auto& [name, type] : uniforms) {
      int at = glGetUniformLocation(p->id, name.c_str());
      if (at < 0) continue;  // declared but unused: the compiler dropped it
      if (type == "sampler2D") glUniform1i(at, kTexture2DUnit);
      if (type == "samplerCUBE") glUniform1i(at, kTextureCubeUnit);
      p->uniforms.emplace_back(at, type);
      p->names.push_back(name);
    }
    glUseProgram(0);
  }
  if (!checker_texture_) checker_texture_ = make_checker();
  if (!sky_texture_) sky_texture_ = make_sky();
  surfaces_.emplace(key, std::move(s));
  // A style is chosen by a person, once: its first frame should not wait for the pipeline.
  warm_up(key);
  return true;
}

void MoleculeRenderer::forget_surface(const std::string& key) {
  auto it = surfaces_.find(key);
  if (it == surfaces_.end()) return;
  glDeleteProgram(it->second.sphere.id);
  glDeleteProgram(it->second.cylinder.id);
  glDeleteProgram(it->second.mesh.id);
  surfaces_.erase(it);
}

void MoleculeRenderer::set_surface_uniforms(const Program& p, const UniformValues* values) {
  for (size_t i = 0; i < p.uniforms.size(); ++i) {
    const auto& [at, type] = p.uniforms[i];
    float v[16] = {};
    if (values) {
      auto it = values->find(p.names[i]);
      if (it != values->end())
        for (size_t k = 0; k < it->second.size() && k < 16; ++k) v[k] = it->second[k];
    }
    if (type == "float" || type == "half") glUniform1f(at, v[0]);
    if (type == "float2" || type == "half2") glUniform2fv(at, 1, v);
    if (type == "float3" || type == "half3") glUniform3fv(at, 1, v);
    if (type == "float4" || type == "half4") glUniform4fv(at, 1, v);
    if (type == "int" || type == "bool") glUniform1i(at, int(v[0]));
  }
}

// Writes records 0..count into a texture kRecordTextureWidth texels wide: whole rows in one
// upload, the partial last row in a second, so the records are never copied into a padded
// array.
static void write_rows(unsigned texture, GLenum format, const void* records, size_t count,
                       size_t record_bytes) {
  const size_t width = shaders::kRecordTextureWidth;
  size_t full = count / width, rest = count % width;
  const char* bytes = static_cast<const char*>(records);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  if (full)
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, GLsizei(width), GLsizei(full), format, GL_UNSIGNED_INT,
                    bytes);
  if (rest)
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, GLint(full), GLsizei(rest), 1, format, GL_UNSIGNED_INT,
                    bytes + full * width * record_bytes);
  glBindTexture(GL_TEXTURE_2D, 0);
}

// (Re)allocates a record texture for `count` records and fills it (records may be null:
// storage only). Returns its size in bytes.
static size_t upload_records(unsigned texture, GLenum internal_format, GLenum format,
                             const void* records, size_t count, size_t record_bytes) {
  const size_t width = shaders::kRecordTextureWidth;
  size_t rows = std::max<size_t>((count + width - 1) / width, 1);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GLint(internal_format), GLsizei(width), GLsizei(rows), 0, format,
               GL_UNSIGNED_INT, nullptr);
  if (records) write_rows(texture, format, records, count, record_bytes);
  glBindTexture(GL_TEXTURE_2D, 0);
  return width * rows * record_bytes;
}

bool MoleculeRenderer::upload(const MoleculeGeometry& g, std::string& error) {
  size_t rows_needed = std::max(g.atoms.size(), g.bonds.size()) / shaders::kRecordTextureWidth + 1;
  if (rows_needed > size_t(max_texture_size_)) {
    error = "the molecule has " + std::to_string(std::max(g.atoms.size(), g.bonds.size())) +
            " atoms or bonds; this GPU holds at most " +
            std::to_string(size_t(max_texture_size_) * shaders::kRecordTextureWidth);
    return false;
  }
  gpu_bytes_ = upload_records(atom_texture_, GL_RGBA32UI, GL_RGBA_INTEGER, g.atoms.data(),
                              g.atoms.size(), sizeof(AtomRecord)) +
               upload_records(bond_texture_, GL_RG32UI, GL_RG_INTEGER, g.bonds.data(),
                              g.bonds.size(), sizeof(BondRecord)) +
               upload_records(atom_list_texture_, GL_R32UI, GL_RED_INTEGER, nullptr, g.atoms.size(),
                              sizeof(uint32_t)) +
               upload_records(bond_list_texture_, GL_R32UI, GL_RED_INTEGER, nullptr, g.bonds.size(),
                              sizeof(uint32_t));
  atom_count_ = uint32_t(g.atoms.size());
  bond_count_ = uint32_t(g.bonds.size());
  ++content_epoch_;
  return true;
}

void MoleculeRenderer::update_atom(uint32_t index, const AtomRecord& record) {
  if (index >= atom_count_) return;
  ++content_epoch_;
  const uint32_t width = shaders::kRecordTextureWidth;
  glBindTexture(GL_TEXTURE_2D, atom_texture_);
  glTexSubImage2D(GL_TEXTURE_2D, 0, GLint(index % width), GLint(index / width), 1, 1,
                  GL_RGBA_INTEGER, GL_UNSIGNED_INT, &record);
  glBindTexture(GL_TEXTURE_2D, 0);
}

void MoleculeRenderer::clear() {
  std::string unused;  // an empty molecule and mesh always fit
  upload(MoleculeGeometry(), unused);
  upload_mesh(TriangleMesh(), unused);
  upload_colors({});
}

void MoleculeRenderer::upload_colors(std::span<const uint32_t> colors) {
  use_atom_colors_ = !colors.empty();
  const size_t width = shaders::kRecordTextureWidth;
  size_t rows = std::max<size_t>((colors.size() + width - 1) / width, 1);
  glBindTexture(GL_TEXTURE_2D, atom_color_texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, GLsizei(width), use_atom_colors_ ? GLsizei(rows) : 1, 0,
               GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  if (use_atom_colors_) {
    size_t full = colors.size() / width, rest = colors.size() % width;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    if (full)
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, GLsizei(width), GLsizei(full), GL_RGBA,
                      GL_UNSIGNED_BYTE, colors.data());
    if (rest)
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, GLint(full), GLsizei(rest), 1, GL_RGBA, GL_UNSIGNED_BYTE,
                      colors.data() + full * width);
  }
  glBindTexture(GL_TEXTURE_2D, 0);
}

void MoleculeRenderer::update_color(uint32_t index, uint32_t color) {
  if (!use_atom_colors_ || index >= atom_count_) return;
  const uint32_t width = shaders::kRecordTextureWidth;
  glBindTexture(GL_TEXTURE_2D, atom_color_texture_);
  glTexSubImage2D(GL_TEXTURE_2D, 0, GLint(index % width), GLint(index / width), 1, 1, GL_RGBA,
                  GL_UNSIGNED_BYTE, &color);
  glBindTexture(GL_TEXTURE_2D, 0);
}

bool MoleculeRenderer::upload_mesh(const TriangleMesh& mesh, std::string& error) {
  // WebGL's buffers are ArrayBuffers in the browser's process: Chromium allows 2 GiB, and a
  // mesh that large is a bug upstream, not a view.
  size_t bytes = mesh.vertices.size() * sizeof(MeshVertex) + mesh.indices.size() * 4;
  if (bytes > (size_t(1) << 30)) {
    error = "the mesh has " + std::to_string(mesh.vertices.size()) +
            " vertices; more than 1 GiB is not drawn";
    return false;
  }
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, mesh_vertices_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(MeshVertex)),
               mesh.vertices.empty() ? nullptr : mesh.vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindVertexArray(mesh_vao_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * 4),
               mesh.indices.empty() ? nullptr : mesh.indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  mesh_index_count_ = uint32_t(mesh.indices.size());
  ++content_epoch_;
  return true;
}

void MoleculeRenderer::set_common(const Program& p, const Camera& camera,
                                  const ShadingTable& shading, int32_t highlight) {
  glUseProgram(p.id);
  glm::mat4 view = camera.view(), projection = camera.projection();
  glUniformMatrix4fv(p.model_view, 1, GL_FALSE, glm::value_ptr(view));
  glUniformMatrix4fv(p.projection, 1, GL_FALSE, glm::value_ptr(projection));
  float base[chem::kElementClassCount * 3], ka[chem::kElementClassCount],
      kd[chem::kElementClassCount], ks[chem::kElementClassCount], n[chem::kElementClassCount],
      tr[chem::kElementClassCount];
  for (int i = 0; i < chem::kElementClassCount; ++i) {
    const ElementShading& s = shading.classes[i];
    for (int k = 0; k < 3; ++k) base[i * 3 + k] = s.base_color[k];
    ka[i] = s.ka;
    kd[i] = s.kd;
    ks[i] = s.ks;
    n[i] = s.phong_n;
    tr[i] = s.transparency;
  }
  glUniform3fv(p.base_color, chem::kElementClassCount, base);
  glUniform1fv(p.ka, chem::kElementClassCount, ka);
  glUniform1fv(p.kd, chem::kElementClassCount, kd);
  if (p.ks >= 0) glUniform1fv(p.ks, chem::kElementClassCount, ks);
  if (p.phong_n >= 0) glUniform1fv(p.phong_n, chem::kElementClassCount, n);
  glUniform1fv(p.transparency, chem::kElementClassCount, tr);
  if (p.light_position >= 0) glUniform3fv(p.light_position, 1, shading.light_position);
  if (p.highlight >= 0) glUniform1i(p.highlight, highlight);
  if (p.use_atom_colors >= 0) glUniform1i(p.use_atom_colors, use_atom_colors_ ? 1 : 0);
  if (p.mesh_opacity >= 0) glUniform1f(p.mesh_opacity, mesh_opacity_);
}

FrameStats MoleculeRenderer::draw(const Camera& camera, const ShadingTable& shading,
                                  const StyleParams& style, int32_t highlight,
                                  std::span<const uint32_t> only_atoms,
                                  std::span<const uint32_t> only_bonds,
                                  const QualityThresholds& quality, uint32_t builtin_classes,
                                  std::span<const SurfaceDraw> surfaces) {
  FrameStats stats;
  if (atom_count_ == 0) return stats;
  bool atoms_listed = only_atoms.data() != nullptr, bonds_listed = only_bonds.data() != nullptr;
  uint32_t sphere_count =
      atoms_listed ? uint32_t(std::min<size_t>(only_atoms.size(), atom_count_)) : atom_count_;
  uint32_t cylinder_count =
      bonds_listed ? uint32_t(std::min<size_t>(only_bonds.size(), bond_count_)) : bond_count_;
  glActiveTexture(GL_TEXTURE0);
  if (atoms_listed)
    write_rows(atom_list_texture_, GL_RED_INTEGER, only_atoms.data(), sphere_count,
               sizeof(uint32_t));
  if (bonds_listed)
    write_rows(bond_list_texture_, GL_RED_INTEGER, only_bonds.data(), cylinder_count,
               sizeof(uint32_t));
  glBindVertexArray(vao_);
  glActiveTexture(GL_TEXTURE0 + kAtomUnit);
  glBindTexture(GL_TEXTURE_2D, atom_texture_);
  glActiveTexture(GL_TEXTURE0 + kBondUnit);
  glBindTexture(GL_TEXTURE_2D, bond_texture_);
  glActiveTexture(GL_TEXTURE0 + kAtomListUnit);
  glBindTexture(GL_TEXTURE_2D, atom_list_texture_);
  glActiveTexture(GL_TEXTURE0 + kBondListUnit);
  glBindTexture(GL_TEXTURE_2D, bond_list_texture_);
  glActiveTexture(GL_TEXTURE0 + kAtomColorUnit);
  glBindTexture(GL_TEXTURE_2D, atom_color_texture_);
  if (!surfaces.empty()) {
    glActiveTexture(GL_TEXTURE0 + kTexture2DUnit);
    glBindTexture(GL_TEXTURE_2D, checker_texture_);
    glActiveTexture(GL_TEXTURE0 + kTextureCubeUnit);
    glBindTexture(GL_TEXTURE_CUBE_MAP, sky_texture_);
  }
  glActiveTexture(GL_TEXTURE0);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  if (style.lines) {
    glUseProgram(line_.id);
    set_common(line_, camera, shading, highlight);
    if (bond_count_) {
      glDrawArrays(GL_LINES, 0, GLsizei(4 * bond_count_));
      ++stats.draw_calls;
      stats.instances += bond_count_;
    }
    set_common(point_, camera, shading, highlight);
    glDrawArrays(GL_POINTS, 0, GLsizei(atom_count_));
    ++stats.draw_calls;
    stats.instances += atom_count_;
    glBindVertexArray(0);
    return stats;
  }
  bool transparent = shading.any_transparent() || (has_mesh() && mesh_opacity_ < 1.0f);
  for (const SurfaceDraw& d : surfaces) transparent |= d.transparent;
  float height = float(camera.height);
  // One program's spheres and cylinders for the atoms of (look, class_mask). A surface draw
  // passes its own pass through the transparency uniform the vertex stage gates with.
  auto draw_program = [&](Program& sphere, Program& cylinder, Program& mesh, int pass, int look,
                          uint32_t mask, const SurfaceDraw* surface) {
    float gate[chem::kElementClassCount];
    for (float& g : gate) g = surface && surface->transparent ? 1.0f : 0.0f;
    auto setup = [&](Program& p) {
      set_common(p, camera, shading, highlight);
      glUniform1i(p.draw_pass, pass);
      glUniform1i(p.draw_look, look);
      glUniform1ui(p.class_mask, mask);
      glUniform3f(p.loq_params, quality.full_pixels, quality.diffuse_pixels, height);
      if (surface) {
        glUniform1fv(p.transparency, chem::kElementClassCount, gate);
        glm::mat3 normal(camera.view());
        if (p.normal_matrix >= 0) glUniformMatrix3fv(p.normal_matrix, 1, GL_FALSE, &normal[0][0]);
        set_surface_uniforms(p, surface->values);
      }
    };
    bool atoms = style.atom_fixed > 0.0f || style.atom_scale > 0.0f;
    if (atoms && sphere_count) {
      setup(sphere);
      glUniform1i(sphere.use_list, atoms_listed ? 1 : 0);
      glUniform3f(sphere.radius_params, style.atom_fixed, style.atom_scale, 1.15f);
      glDrawArrays(GL_TRIANGLES, 0, GLsizei(3 * sphere_count));
      ++stats.draw_calls;
      stats.instances += sphere_count;
    }
    if (style.bond_radius > 0.0f && cylinder_count) {
      setup(cylinder);
      glUniform1f(cylinder.bond_radius, style.bond_radius);
      glUniform1i(cylinder.use_list, bonds_listed ? 1 : 0);
      glDrawArrays(GL_TRIANGLES, 0, GLsizei(3 * cylinder_count));
      ++stats.draw_calls;
      stats.instances += cylinder_count;
    }
    // The opaque pass has nothing of a translucent mesh to draw; the transparent one may
    // (a transparent class's part of an opaque mesh).
    if (has_mesh() && !(pass == 0 && mesh_opacity_ < 1.0f)) {
      setup(mesh);
      glBindVertexArray(mesh_vao_);
      glDrawElements(GL_TRIANGLES, GLsizei(mesh_index_count_), GL_UNSIGNED_INT, nullptr);
      glBindVertexArray(vao_);
      ++stats.draw_calls;
      stats.instances += mesh_index_count_ / 3;
    }
  };
  auto draw_impostors = [&](int pass) {
    if (builtin_classes) draw_program(sphere_, cylinder_, mesh_, pass, 0, builtin_classes, nullptr);
    for (const SurfaceDraw& d : surfaces) {
      auto it = surfaces_.find(d.key);
      if (it == surfaces_.end() || d.transparent != (pass == 1)) continue;
      draw_program(it->second.sphere, it->second.cylinder, it->second.mesh, pass, d.look,
                   d.class_mask, &d);
    }
  };
  draw_impostors(0);
  if (transparent) {
    // Order-independent for the front layer: the nearest transparent surface is found in
    // a depth-only pass, then only it is blended over the opaque image.
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    draw_impostors(1);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    draw_impostors(1);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
  }
  glBindVertexArray(0);
  return stats;
}

// Renders the mesh's atom ids into the pick target, w x h pixels, through `projection`.
void MoleculeRenderer::render_pick_ids(const Camera& camera, const glm::mat4& projection, int w,
                                       int h) {
  if (!pick_framebuffer_) {
    glGenFramebuffers(1, &pick_framebuffer_);
    glGenRenderbuffers(1, &pick_color_);
    glGenRenderbuffers(1, &pick_depth_);
  }
  if (w != pick_width_ || h != pick_height_) {
    glBindRenderbuffer(GL_RENDERBUFFER, pick_color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32UI, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, pick_depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, pick_framebuffer_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, pick_color_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, pick_depth_);
    pick_width_ = w;
    pick_height_ = h;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, pick_framebuffer_);
  glViewport(0, 0, w, h);
  const GLuint none[4] = {0, 0, 0, 0};
  glClearBufferuiv(GL_COLOR, 0, none);
  glDepthMask(GL_TRUE);
  glClearDepthf(1.0f);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  set_common(mesh_pick_, camera, ShadingTable::defaults(), -1);
  glUniformMatrix4fv(mesh_pick_.projection, 1, GL_FALSE, glm::value_ptr(projection));
  glUniform1i(mesh_pick_.pick_all, 1);
  glActiveTexture(GL_TEXTURE0 + kAtomUnit);
  glBindTexture(GL_TEXTURE_2D, atom_texture_);
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(mesh_vao_);
  glDrawElements(GL_TRIANGLES, GLsizei(mesh_index_count_), GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

int32_t MoleculeRenderer::pick_mesh(const Camera& camera, float x, float y, float& distance) {
  if (!has_mesh() || atom_count_ == 0) return -1;
  const int w = std::max(camera.width, 1), h = std::max(camera.height, 1);
  const glm::mat4 view = camera.view(), projection = camera.projection();
  // A click picks once: one pixel drawn. Picks that follow at the same view and content (a
  // hover, a test's grid) read a whole-view id image drawn once for them.
  bool same = pick_epoch_ == content_epoch_ && view == pick_view_ && projection == pick_projection_;
  pick_view_ = view;
  pick_projection_ = projection;
  pick_epoch_ = content_epoch_;
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  GLuint id[4] = {0, 0, 0, 0};
  int px = int(x), py = h - 1 - int(y);  // GL rows run up
  if (px < 0 || px >= w || py < 0 || py >= h) return -1;
  if (same && pick_ids_.size() == size_t(w) * size_t(h) * 4) {
    std::memcpy(id, &pick_ids_[(size_t(py) * size_t(w) + size_t(px)) * 4], sizeof id);
  } else if (same) {
    render_pick_ids(camera, projection, w, h);
    pick_ids_.resize(size_t(w) * size_t(h) * 4);
    glReadPixels(0, 0, w, h, GL_RGBA_INTEGER, GL_UNSIGNED_INT, pick_ids_.data());
    std::memcpy(id, &pick_ids_[(size_t(py) * size_t(w) + size_t(px)) * 4], sizeof id);
  } else {
    pick_ids_.clear();
    // The pixel's square, scaled up to the whole clip volume.
    float cx = (2.0f * (float(px) + 0.5f)) / float(w) - 1.0f;
    float cy = (2.0f * (float(py) + 0.5f)) / float(h) - 1.0f;
    glm::mat4 zoom(1.0f);
    zoom[0][0] = float(w);
    zoom[1][1] = float(h);
    zoom[2][0] = -cx * float(w);
    zoom[2][1] = -cy * float(h);
    render_pick_ids(camera, zoom * projection, 1, 1);
    glReadPixels(0, 0, 1, 1, GL_RGBA_INTEGER, GL_UNSIGNED_INT, id);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  if (id[0] == 0 || id[0] > atom_count_) return -1;
  std::memcpy(&distance, &id[1], sizeof distance);
  return int32_t(id[0] - 1);
}

}  // namespace sx3d::render

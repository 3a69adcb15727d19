#include <GLES3/gl3.h>

#include <glm/gtc/type_ptr.hpp>

#include "render/molecule_renderer.h"
#include "render/molecule_shaders.h"

namespace sx3d::render {
namespace {

unsigned compile(GLenum stage, const char* source, std::string& error) {
  unsigned shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    error += std::string(stage == GL_VERTEX_SHADER ? "vertex" : "fragment") + " shader: " + log;
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

}  // namespace

MoleculeRenderer::~MoleculeRenderer() {
  release();
  for (Program* p : {&sphere_, &cylinder_, &line_, &point_})
    if (p->id) glDeleteProgram(p->id);
  if (sphere_vao_) glDeleteVertexArrays(1, &sphere_vao_);
  if (point_vao_) glDeleteVertexArrays(1, &point_vao_);
  if (cylinder_vao_) glDeleteVertexArrays(1, &cylinder_vao_);
}

bool MoleculeRenderer::build(Program& p, const char* vs_source, const char* fs_source,
                             std::string& error) {
  unsigned vs = compile(GL_VERTEX_SHADER, vs_source, error);
  unsigned fs = compile(GL_FRAGMENT_SHADER, fs_source, error);
  if (!vs || !fs) return false;
  p.id = glCreateProgram();
  glAttachShader(p.id, vs);
  glAttachShader(p.id, fs);
  glLinkProgram(p.id);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint linked = 0;
  glGetProgramiv(p.id, GL_LINK_STATUS, &linked);
  if (!linked) {
    char log[2048] = {};
    glGetProgramInfoLog(p.id, sizeof log, nullptr, log);
    error += std::string("link: ") + log;
    return false;
  }
  auto at = [&](const char* name) { return glGetUniformLocation(p.id, name); };
  p.model_view = at("x3d_ModelViewMatrix");
  p.projection = at("x3d_ProjectionMatrix");
  p.base_color = at("baseColor");
  p.ka = at("Ka");
  p.kd = at("Kd");
  p.ks = at("Ks");
  p.phong_n = at("phongN");
  p.transparency = at("transparency");
  p.light_position = at("lightPosition");
  p.draw_pass = at("drawPass");
  p.radius_params = at("radiusParams");
  p.loq_params = at("loqParams");
  p.highlight = at("highlightAtom");
  p.bond_radius = at("bondRadius");
  return true;
}

bool MoleculeRenderer::init(std::string& error) {
  if (!build(sphere_, shaders::kSphereVertex, shaders::kSphereFragment, error) ||
      !build(cylinder_, shaders::kCylinderVertex, shaders::kCylinderFragment, error) ||
      !build(line_, shaders::kLineVertex, shaders::kFlatFragment, error) ||
      !build(point_, shaders::kPointVertex, shaders::kPointFragment, error))
    return false;
  glGenVertexArrays(1, &sphere_vao_);
  glGenVertexArrays(1, &point_vao_);
  glGenVertexArrays(1, &cylinder_vao_);
  glGenBuffers(1, &atom_buffer_);
  glGenBuffers(1, &bond_buffer_);
  // Attribute layout, fixed once: the buffers are refilled per molecule, the VAOs stay.
  auto atom_layout = [&](unsigned vao, unsigned divisor) {
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, atom_buffer_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(AtomInstance), nullptr);
    glVertexAttribDivisor(0, divisor);
    glEnableVertexAttribArray(1);
    glVertexAttribIPointer(1, 1, GL_UNSIGNED_BYTE, sizeof(AtomInstance),
                           reinterpret_cast<void*>(offsetof(AtomInstance, element_class)));
    glVertexAttribDivisor(1, divisor);
  };
  atom_layout(sphere_vao_, 1);
  atom_layout(point_vao_, 0);
  glBindVertexArray(cylinder_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, bond_buffer_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(BondInstance), nullptr);
  glVertexAttribDivisor(0, 1);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(BondInstance),
                        reinterpret_cast<void*>(offsetof(BondInstance, b)));
  glVertexAttribDivisor(1, 1);
  glEnableVertexAttribArray(2);
  glVertexAttribIPointer(2, 2, GL_UNSIGNED_BYTE, sizeof(BondInstance),
                         reinterpret_cast<void*>(offsetof(BondInstance, class_a)));
  glVertexAttribDivisor(2, 1);
  glBindVertexArray(0);
  return true;
}

void MoleculeRenderer::release() {
  atom_count_ = bond_count_ = 0;
  gpu_bytes_ = 0;
}

void MoleculeRenderer::upload(const MoleculeGeometry& g) {
  glBindBuffer(GL_ARRAY_BUFFER, atom_buffer_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(g.atoms.size() * sizeof(AtomInstance)),
               g.atoms.empty() ? nullptr : g.atoms.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, bond_buffer_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(g.bonds.size() * sizeof(BondInstance)),
               g.bonds.empty() ? nullptr : g.bonds.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  atom_count_ = uint32_t(g.atoms.size());
  bond_count_ = uint32_t(g.bonds.size());
  gpu_bytes_ = g.atoms.size() * sizeof(AtomInstance) + g.bonds.size() * sizeof(BondInstance);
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
}

FrameStats MoleculeRenderer::draw(const Camera& camera, const ShadingTable& shading,
                                  const StyleParams& style, int32_t highlight,
                                  const QualityThresholds& quality) {
  FrameStats stats;
  if (atom_count_ == 0) return stats;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  if (style.lines) {
    glUseProgram(line_.id);
    set_common(line_, camera, shading, highlight);
    if (bond_count_) {
      glBindVertexArray(cylinder_vao_);
      glDrawArraysInstanced(GL_LINES, 0, 4, GLsizei(bond_count_));
      ++stats.draw_calls;
      stats.instances += bond_count_;
    }
    set_common(point_, camera, shading, highlight);
    glBindVertexArray(point_vao_);
    glDrawArrays(GL_POINTS, 0, GLsizei(atom_count_));
    ++stats.draw_calls;
    stats.instances += atom_count_;
    glBindVertexArray(0);
    return stats;
  }
  bool transparent = shading.any_transparent();
  float height = float(camera.height);
  auto draw_impostors = [&](int pass) {
    float atom_radius_scale = style.atom_scale;
    bool atoms = style.atom_fixed > 0.0f || atom_radius_scale > 0.0f;
    if (atoms) {
      set_common(sphere_, camera, shading, highlight);
      glUniform1i(sphere_.draw_pass, pass);
      glUniform3f(sphere_.radius_params, style.atom_fixed, atom_radius_scale, 1.15f);
      glUniform3f(sphere_.loq_params, quality.full_pixels, quality.diffuse_pixels, height);
      glBindVertexArray(sphere_vao_);
      glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(atom_count_));
      ++stats.draw_calls;
      stats.instances += atom_count_;
    }
    if (style.bond_radius > 0.0f && bond_count_) {
      set_common(cylinder_, camera, shading, highlight);
      glUniform1i(cylinder_.draw_pass, pass);
      glUniform1f(cylinder_.bond_radius, style.bond_radius);
      glUniform3f(cylinder_.loq_params, quality.full_pixels, quality.diffuse_pixels, height);
      glBindVertexArray(cylinder_vao_);
      glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(bond_count_));
      ++stats.draw_calls;
      stats.instances += bond_count_;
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

}  // namespace sx3d::render

#include <GLES3/gl3.h>
#include <emscripten/val.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "render/gl_program.h"
#include "render/scene_renderer.h"
#include "render/scene_shaders.h"
#include "slc/slc.h"

namespace sx3d::render {
namespace {

// The page's fonts, rasterised on first use (a Text's layout asks for its advances while the
// scene is flattened, its mesh for the atlas when uploaded) and kept for the page's life.
constexpr int kFonts = 12;
constexpr size_t kAtlasBytes =
    size_t(kGlyphColumns * kGlyphCellPixels) * size_t(kGlyphRows * kGlyphCellPixels);
struct PageFont {
  bool ready = false;
  float advances[kGlyphLast - kGlyphFirst + 1] = {};
  std::vector<unsigned char> pixels;  // kept: each renderer (GL context) uploads its own
};
PageFont page_fonts[kFonts];

// A font's glyph atlas drawn by the page in a 2D canvas: code point kGlyphFirst + i in cell
// i, pen at the cell's left edge, baseline kGlyphBaselineEm above its bottom, kGlyphEmPixels
// to the em; its coverage (alpha) to pixels, rows from the top. The browser's own fonts (CSS
// serif, sans-serif, monospace) are what an X3D browser in a page draws with. Where there is
// no canvas (a worker without OffscreenCanvas), advances are 0.6 em and the atlas is empty.
void rasterise_font(int font, PageFont& f) {
  using emscripten::val;
  const int w = kGlyphColumns * kGlyphCellPixels, h = kGlyphRows * kGlyphCellPixels;
  std::fill(std::begin(f.advances), std::end(f.advances), 0.6f);
  val document = val::global("document");
  if (document.isUndefined()) return;
  val canvas = document.call<val>("createElement", std::string("canvas"));
  canvas.set("width", w);
  canvas.set("height", h);
  val ctx = canvas.call<val>("getContext", std::string("2d"));
  if (ctx.isNull() || ctx.isUndefined()) return;
  static const char* families[3] = {"serif", "sans-serif", "monospace"};
  static const char* styles[4] = {"", "bold ", "italic ", "italic bold "};
  ctx.set("font", std::string(styles[font & 3]) + std::to_string(kGlyphEmPixels) + "px " +
                      families[std::min(font >> 2, 2)]);
  ctx.set("textBaseline", std::string("alphabetic"));
  ctx.set("fillStyle", std::string("#fff"));
  for (int c = kGlyphFirst; c <= kGlyphLast; ++c) {
    int i = c - kGlyphFirst;
    int x = (i % kGlyphColumns) * kGlyphCellPixels, y = (i / kGlyphColumns) * kGlyphCellPixels;
    if (c > 126 && c < 160) {  // C1 controls: nothing to draw
      f.advances[i] = 0.0f;
      continue;
    }
    val ch = val::global("String").call<val>("fromCharCode", c);
    f.advances[i] =
        float(ctx.call<val>("measureText", ch)["width"].as<double>()) / float(kGlyphEmPixels);
    ctx.call<void>("save");
    ctx.call<void>("beginPath");
    ctx.call<void>("rect", x, y, kGlyphCellPixels, kGlyphCellPixels);
    ctx.call<void>("clip");
    ctx.call<void>("fillText", ch, x,
                   float(y + kGlyphCellPixels) - kGlyphBaselineEm * float(kGlyphEmPixels));
    ctx.call<void>("restore");
  }
  std::vector<unsigned char> rgba(kAtlasBytes * 4);
  val data = ctx.call<val>("getImageData", 0, 0, w, h)["data"];
  val(emscripten::typed_memory_view(rgba.size(), rgba.data())).call<void>("set", data);
  for (size_t k = 0; k < kAtlasBytes; ++k) f.pixels[k] = rgba[k * 4 + 3];
}

PageFont& page_font(int font) {
  PageFont& f = page_fonts[std::clamp(font, 0, kFonts - 1)];
  if (!f.ready) {
    f.pixels.assign(kAtlasBytes, 0);
    rasterise_font(font, f);
    f.ready = true;
  }
  return f;
}

float page_glyph_advance(int font, uint32_t codepoint) {
  if (codepoint < uint32_t(kGlyphFirst) || codepoint > uint32_t(kGlyphLast)) codepoint = '?';
  return page_font(font).advances[codepoint - uint32_t(kGlyphFirst)];
}

// The font's atlas texture in this renderer's context (mipmapped, so small text does not
// shimmer), made on first use.
unsigned font_texture(unsigned (&textures)[kFonts], int font) {
  font = std::clamp(font, 0, kFonts - 1);
  if (textures[font]) return textures[font];
  PageFont& f = page_font(font);
  glGenTextures(1, &textures[font]);
  glBindTexture(GL_TEXTURE_2D, textures[font]);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, kGlyphColumns * kGlyphCellPixels,
               kGlyphRows * kGlyphCellPixels, 0, GL_RED, GL_UNSIGNED_BYTE, f.pixels.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  return textures[font];
}

unsigned link(const char* vs_source, const char* fs_source, std::string& error) {
  return link_program(
      vs_source, fs_source,
      {"x3d_Vertex", "x3d_Normal", "x3d_Color", "x3d_TexCoord0", "sx3d_InstanceMatrix"}, error);
}

struct ProgramInfo {
  unsigned id = 0;
  int view = -1, projection = -1, has_color = -1, point_size = -1;
  int light_count = -1, light_type = -1, light_color = -1, light_terms = -1, light_pos = -1,
      light_dir = -1, light_att = -1;
  int diffuse = -1, emissive = -1, specular = -1, material_terms = -1, lit = -1;
  int texture_mode = -1;
  // ComposedShader: its fields and the plain x3d_ matrices of the fragment stage.
  std::vector<int> uniform_locations;
  int x3d_projection = -1;
};

void locate(ProgramInfo& p) {
  auto at = [&](const char* n) { return glGetUniformLocation(p.id, n); };
  p.view = at("sx3d_ViewMatrix");
  p.projection = at("x3d_ProjectionMatrix");
  p.has_color = at("hasColor");
  p.point_size = at("pointSize");
  p.light_count = at("lightCount");
  p.light_type = at("lightType");
  p.light_color = at("lightColor");
  p.light_terms = at("lightTerms");
  p.light_pos = at("lightPositionEye");
  p.light_dir = at("lightDirectionEye");
  p.light_att = at("lightAttenuation");
  p.diffuse = at("diffuseColor");
  p.emissive = at("emissiveColor");
  p.specular = at("specularColor");
  p.material_terms = at("materialTerms");
  p.lit = at("lit");
  p.texture_mode = at("textureMode");
  if (int sampler = at("sx3d_Texture"); sampler >= 0) {
    glUseProgram(p.id);
    glUniform1i(sampler, 1);
    glUseProgram(0);
  }
}

// The world centre and radius of each instance of a sphere mesh, when every instance matrix
// is a similarity (rotation, uniform scale, translation): then the instances are spheres and
// can be ray-cast. Empty otherwise.
std::vector<glm::vec4> sphere_instances(const Mesh& mesh, const Batch& batch) {
  std::vector<glm::vec4> out;
  if (mesh.sphere_radius <= 0.0f || batch.billboard >= 0 || batch.dynamic) return out;
  out.reserve(batch.matrices.size());
  for (const glm::mat4& m : batch.matrices) {
    glm::vec3 x(m[0]), y(m[1]), z(m[2]);
    float s = glm::length(x);
    float tolerance = 1e-4f * std::max(s, 1e-6f);
    if (std::abs(glm::length(y) - s) > tolerance || std::abs(glm::length(z) - s) > tolerance ||
        std::abs(glm::dot(x, y)) > tolerance * s || std::abs(glm::dot(y, z)) > tolerance * s ||
        std::abs(glm::dot(x, z)) > tolerance * s || m[0][3] != 0.0f || m[1][3] != 0.0f ||
        m[2][3] != 0.0f || m[3][3] != 1.0f)
      return {};
    out.emplace_back(glm::vec3(m[3]), mesh.sphere_radius * s);
  }
  return out;
}

}  // namespace

struct SceneRenderer::Impl {
  ProgramInfo phong, gouraud, sphere_impostor;
  std::vector<ProgramInfo> user;  // per FlatScene::shaders, id 0 when it failed
  struct GpuMesh {
    unsigned position = 0, normal = 0, color = 0, texcoord = 0;
    GLenum mode = GL_TRIANGLES;
    GLsizei count = 0;
    bool solid = true, has_color = false;
    int font = -1;  // a Text's: its font's atlas texture
  };
  std::vector<GpuMesh> meshes;
  struct GpuBatch {
    unsigned vao = 0, instances = 0;
    unsigned sphere_texture = 0;  // set: drawn as ray-cast spheres, 3 vertices per instance
    GLsizei count = 0;
    bool transparent = false;
  };
  std::vector<GpuBatch> batches;
  unsigned empty_vao = 0;      // impostor draws pull everything from their texture
  unsigned white_texture = 0;  // 1 x 1, on unit 1 when a shape has no texture of its own
  unsigned font_textures[kFonts] = {};
  std::vector<int> lod_levels;  // per frame, sized at load
  std::vector<uint8_t> lod_visible;
  size_t bytes = 0;

  // load's steps: each appends to meshes or batches.
  void upload_mesh(const Mesh& m);
  void upload_batch(const FlatScene& f, const Batch& b);
  void bind_attributes(const GpuBatch& g, const GpuMesh& m);
  // draw's steps.
  struct Frame;
  void draw_batch(Frame& frame, size_t batch);

  void clear() {
    for (GpuMesh& m : meshes)
      for (unsigned b : {m.position, m.normal, m.color, m.texcoord})
        if (b) glDeleteBuffers(1, &b);
    for (GpuBatch& b : batches) {
      if (b.vao) glDeleteVertexArrays(1, &b.vao);
      if (b.instances) glDeleteBuffers(1, &b.instances);
      if (b.sphere_texture) glDeleteTextures(1, &b.sphere_texture);
    }
    for (ProgramInfo& p : user)
      if (p.id) glDeleteProgram(p.id);
    meshes.clear();
    batches.clear();
    user.clear();
    bytes = 0;
  }
};

SceneRenderer::SceneRenderer() : impl_(std::make_unique<Impl>()) {}
SceneRenderer::~SceneRenderer() {
  impl_->clear();
  if (impl_->phong.id) glDeleteProgram(impl_->phong.id);
  if (impl_->gouraud.id) glDeleteProgram(impl_->gouraud.id);
  if (impl_->sphere_impostor.id) glDeleteProgram(impl_->sphere_impostor.id);
  if (impl_->empty_vao) glDeleteVertexArrays(1, &impl_->empty_vao);
  if (impl_->white_texture) glDeleteTextures(1, &impl_->white_texture);
  for (unsigned t : impl_->font_textures)
    if (t) glDeleteTextures(1, &t);
}

size_t SceneRenderer::gpu_bytes() const {
  return impl_->bytes;
}

bool SceneRenderer::init(std::string& error) {
  impl_->phong.id = link(shaders::kPhongVertex, shaders::kPhongFragment, error);
  impl_->gouraud.id = link(shaders::kGouraudVertex, shaders::kGouraudFragment, error);
  impl_->sphere_impostor.id =
      link(shaders::kSphereImpostorVertex, shaders::kSphereImpostorFragment, error);
  if (!impl_->phong.id || !impl_->gouraud.id || !impl_->sphere_impostor.id) return false;
  set_text_metrics(page_glyph_advance);
  locate(impl_->phong);
  locate(impl_->gouraud);
  ProgramInfo& impostor = impl_->sphere_impostor;
  locate(impostor);
  impostor.view = glGetUniformLocation(impostor.id, "x3d_ModelViewMatrix");
  glUseProgram(impostor.id);
  glUniform1i(glGetUniformLocation(impostor.id, "sphereInstances"), 0);
  glUseProgram(0);
  glGenVertexArrays(1, &impl_->empty_vao);
  glGenTextures(1, &impl_->white_texture);
  glBindTexture(GL_TEXTURE_2D, impl_->white_texture);
  const unsigned char white[4] = {255, 255, 255, 255};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  return true;
}

namespace {

// A ComposedShader's program: Cg and HLSL through the SLC; GLSL as written, or through the
// SLC when desktop GLSL fails as written. id 0 when it fails (the reason goes to messages).
ProgramInfo user_program(const ShaderDesc& d, std::vector<std::string>& messages) {
  ProgramInfo p;
  std::string lang = d.language;
  std::transform(lang.begin(), lang.end(), lang.begin(), ::toupper);
  std::string where = d.line > 0 ? "line " + std::to_string(d.line) + ": " : "";
  std::string vertex = d.vertex, fragment = d.fragment;
  if (lang == "CG" || lang == "HLSL") {
    // Cg and HLSL parts are converted to GLSL ES 3.00 by the SLC at load time.
    slc::ProgramResult r = slc::convert_program(
        d.vertex, d.fragment, lang == "CG" ? slc::Language::kCg : slc::Language::kHlsl,
        slc::Language::kGlslEs300);
    if (!r.ok) {
      std::string e = !r.vertex.ok ? "vertex: " + r.vertex.first_error()
                                   : "fragment: " + r.fragment.first_error();
      messages.push_back(where + "ComposedShader (" + d.language + "): " + e);
      return p;
    }
    vertex = r.vertex.code;
    fragment = r.fragment.code;
  } else if (!lang.empty() && lang != "GLSL") {
    messages.push_back(where + "ComposedShader language " + d.language + " is not supported");
    return p;
  }
  std::string error;
  std::string vs = instance_vertex_shader(vertex);
  p.id = link(vs.c_str(), fragment.c_str(), error);
  if (!p.id && lang != "CG" && lang != "HLSL") {
    // X3D files of the 2000s carry desktop GLSL 1.10/1.20 (gl_Vertex, gl_ModelViewMatrix,
    // varying, gl_FragColor), which WebGL2 refuses: through the SLC from GLSL it becomes
    // GLSL ES 3.00 on X_ITE's x3d_ names. Only when the part fails as written, so GLSL ES
    // parts reach the GPU untouched.
    slc::ProgramResult r =
        slc::convert_program(d.vertex, d.fragment, slc::Language::kGlsl, slc::Language::kGlslEs300);
    std::string converted_error;
    if (r.ok) {
      std::string converted_vs = instance_vertex_shader(r.vertex.code);
      p.id = link(converted_vs.c_str(), r.fragment.code.c_str(), converted_error);
    }
    if (p.id) messages.push_back(where + "ComposedShader: desktop GLSL converted to GLSL ES 3.00");
  }
  if (!p.id) {
    messages.push_back(where + "ComposedShader: " + error);
    return p;
  }
  locate(p);
  p.x3d_projection = glGetUniformLocation(p.id, "x3d_ProjectionMatrix");
  for (const UniformValue& u : d.uniforms) {
    int location = glGetUniformLocation(p.id, u.name.c_str());
    // The SLC appends '_' to names GLSL ES reserves (a uniform named `texture`).
    if (location < 0) location = glGetUniformLocation(p.id, (u.name + "_").c_str());
    p.uniform_locations.push_back(location);
  }
  return p;
}

// A ComposedShader field's value, by its X3D type.
void set_user_uniform(int loc, const UniformValue& v) {
  const float* fl = v.floats.data();
  GLsizei n = GLsizei(v.floats.size());
  switch (v.type) {
    case x3d::FieldType::SFFloat:
    case x3d::FieldType::SFTime:
    case x3d::FieldType::SFDouble:
      if (n >= 1) glUniform1f(loc, fl[0]);
      break;
    case x3d::FieldType::MFFloat:
      glUniform1fv(loc, n, fl);
      break;
    case x3d::FieldType::SFVec2f:
      if (n >= 2) glUniform2fv(loc, 1, fl);
      break;
    case x3d::FieldType::MFVec2f:
      glUniform2fv(loc, n / 2, fl);
      break;
    case x3d::FieldType::SFColor:
    case x3d::FieldType::SFVec3f:
    case x3d::FieldType::SFVec3d:
      if (n >= 3) glUniform3fv(loc, 1, fl);
      break;
    case x3d::FieldType::MFColor:
    case x3d::FieldType::MFVec3f:
      glUniform3fv(loc, n / 3, fl);
      break;
    case x3d::FieldType::SFColorRGBA:
    case x3d::FieldType::SFVec4f:
    case x3d::FieldType::SFRotation:
      if (n >= 4) glUniform4fv(loc, 1, fl);
      break;
    case x3d::FieldType::MFColorRGBA:
    case x3d::FieldType::MFVec4f:
      glUniform4fv(loc, n / 4, fl);
      break;
    case x3d::FieldType::SFMatrix3f:
      if (n >= 9) glUniformMatrix3fv(loc, 1, GL_FALSE, fl);
      break;
    case x3d::FieldType::SFMatrix4f:
      if (n >= 16) glUniformMatrix4fv(loc, 1, GL_FALSE, fl);
      break;
    case x3d::FieldType::SFInt32:
    case x3d::FieldType::SFBool:
      if (!v.ints.empty()) glUniform1i(loc, v.ints[0]);
      break;
    case x3d::FieldType::MFInt32:
    case x3d::FieldType::MFBool:
      glUniform1iv(loc, GLsizei(v.ints.size()), v.ints.data());
      break;
    default:
      break;
  }
}

// The lights of a frame in eye space, at most 8; the headlight is a directional light
// along the view.
struct FrameLights {
  int count = 0;
  int types[9];
  float colors[27], terms[27], pos[27], dir[27], att[27];

  void add(const LightDesc& l, const glm::mat4& view) {
    if (count >= 8) return;
    int i = count++;
    types[i] = l.kind == LightDesc::kDirectional ? 0 : (l.kind == LightDesc::kPoint ? 1 : 2);
    glm::vec3 p = glm::vec3(view * glm::vec4(l.position, 1.0f));
    glm::vec3 d = glm::normalize(glm::mat3(view) * l.direction);
    for (int k = 0; k < 3; ++k) {
      colors[i * 3 + k] = l.color[k];
      pos[i * 3 + k] = p[k];
      dir[i * 3 + k] = d[k];
      att[i * 3 + k] = l.attenuation[k];
    }
    terms[i * 3] = l.intensity;
    terms[i * 3 + 1] = l.ambient_intensity;
    terms[i * 3 + 2] = l.radius;
  }

  void set(const ProgramInfo& p) const {
    if (p.light_count < 0) return;
    glUniform1i(p.light_count, count);
    glUniform1iv(p.light_type, count, types);
    glUniform3fv(p.light_color, count, colors);
    glUniform3fv(p.light_terms, count, terms);
    glUniform3fv(p.light_pos, count, pos);
    glUniform3fv(p.light_dir, count, dir);
    glUniform3fv(p.light_att, count, att);
  }
};

FrameLights frame_lights(const FlatScene& f, const glm::mat4& view) {
  FrameLights lights;
  if (f.headlight) {
    LightDesc head;
    head.direction = glm::inverse(glm::mat3(view)) * glm::vec3(0, 0, -1);
    lights.add(head, view);
  }
  for (const LightDesc& l : f.lights) lights.add(l, view);
  return lights;
}

}  // namespace

void SceneRenderer::Impl::upload_mesh(const Mesh& m) {
  GpuMesh g;
  auto buffer = [&](const std::vector<float>& data) {
    unsigned b = 0;
    if (data.empty()) return b;
    glGenBuffers(1, &b);
    glBindBuffer(GL_ARRAY_BUFFER, b);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(),
                 GL_STATIC_DRAW);
    bytes += data.size() * sizeof(float);
    return b;
  };
  g.position = buffer(m.positions);
  g.normal = buffer(m.normals);
  g.color = buffer(m.colors);
  g.texcoord = buffer(m.texcoords);
  g.count = GLsizei(m.vertex_count());
  g.mode = m.primitive == Mesh::kTriangles ? GL_TRIANGLES
           : m.primitive == Mesh::kLines   ? GL_LINES
                                           : GL_POINTS;
  g.solid = m.solid;
  g.has_color = !m.colors.empty();
  if (m.text_font >= 0 && !m.texcoords.empty()) {
    g.font = m.text_font;
    font_texture(font_textures, g.font);
  }
  meshes.push_back(g);
}

void SceneRenderer::Impl::upload_batch(const FlatScene& f, const Batch& b) {
  GpuBatch g;
  g.count = GLsizei(b.matrices.size());
  const AppearanceDesc& appearance = f.appearances[size_t(b.appearance)];
  g.transparent = appearance.material.transparency > 0.0f;
  bool user_shader = appearance.shader >= 0 && user[size_t(appearance.shader)].id;
  std::vector<glm::vec4> spheres =
      user_shader ? std::vector<glm::vec4>() : sphere_instances(f.meshes[size_t(b.mesh)], b);
  if (!spheres.empty()) {
    // Instances that are spheres: ray-cast impostors pulling centre and radius from a texture.
    size_t rows =
        (spheres.size() + shaders::kRecordTextureWidth - 1) / shaders::kRecordTextureWidth;
    spheres.resize(rows * shaders::kRecordTextureWidth, glm::vec4(0.0f));
    glGenTextures(1, &g.sphere_texture);
    glBindTexture(GL_TEXTURE_2D, g.sphere_texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, shaders::kRecordTextureWidth, GLsizei(rows), 0,
                 GL_RGBA, GL_FLOAT, spheres.data());
    glBindTexture(GL_TEXTURE_2D, 0);
    bytes += spheres.size() * sizeof(glm::vec4);
    batches.push_back(g);
    return;
  }
  glGenVertexArrays(1, &g.vao);
  glGenBuffers(1, &g.instances);
  glBindBuffer(GL_ARRAY_BUFFER, g.instances);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(b.matrices.size() * sizeof(glm::mat4)),
               b.matrices.data(), b.dynamic ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW);
  bytes += b.matrices.size() * sizeof(glm::mat4);
  bind_attributes(g, meshes[size_t(b.mesh)]);
  batches.push_back(g);
}

// The batch's vertex array: the mesh's attributes and the per-instance matrix.
void SceneRenderer::Impl::bind_attributes(const GpuBatch& g, const GpuMesh& m) {
  glBindVertexArray(g.vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.position);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  if (m.normal) {
    glBindBuffer(GL_ARRAY_BUFFER, m.normal);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  } else {
    glDisableVertexAttribArray(1);
    glVertexAttrib3f(1, 0.0f, 0.0f, 1.0f);
  }
  if (m.color) {
    glBindBuffer(GL_ARRAY_BUFFER, m.color);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
  } else {
    glDisableVertexAttribArray(2);
    glVertexAttrib4f(2, 1.0f, 1.0f, 1.0f, 1.0f);
  }
  if (m.texcoord) {
    glBindBuffer(GL_ARRAY_BUFFER, m.texcoord);
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  } else {
    glDisableVertexAttribArray(3);
  }
  glBindBuffer(GL_ARRAY_BUFFER, g.instances);
  for (int k = 0; k < 4; ++k) {
    glEnableVertexAttribArray(GLuint(4 + k));
    glVertexAttribPointer(GLuint(4 + k), 4, GL_FLOAT, GL_FALSE, sizeof(glm::mat4),
                          reinterpret_cast<void*>(sizeof(glm::vec4) * size_t(k)));
    glVertexAttribDivisor(GLuint(4 + k), 1);
  }
}

void SceneRenderer::load(x3d::Scene& scene, std::vector<std::string>& messages) {
  Impl& im = *impl_;
  im.clear();
  events_.reset();
  flat_ = flatten_scene(scene);
  events_ = std::make_unique<SceneEvents>(scene, flat_);
  messages.insert(messages.end(), flat_.messages.begin(), flat_.messages.end());
  messages.insert(messages.end(), events_->messages().begin(), events_->messages().end());
  // A ComposedShader that fails is reported, and its shapes fall back to the Material program.
  for (const ShaderDesc& d : flat_.shaders) im.user.push_back(user_program(d, messages));
  for (const Mesh& m : flat_.meshes) im.upload_mesh(m);
  for (const Batch& b : flat_.batches) im.upload_batch(flat_, b);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  im.lod_levels.assign(flat_.lods.size(), 0);
  im.lod_visible.assign(flat_.lods.size(), 1);
}

// What one frame draws with: its camera, lights and the page's per-class overrides.
struct SceneRenderer::Impl::Frame {
  const FlatScene& f;
  const Camera& camera;
  glm::mat4 view, projection;
  glm::vec3 eye;
  FrameLights lights;
  const ShadingTable* overrides;
  const uint8_t* touched;
  int calls = 0;
};

void SceneRenderer::Impl::draw_batch(Frame& fr, size_t bi) {
  const FlatScene& f = fr.f;
  const Batch& b = f.batches[bi];
  const GpuBatch& g = batches[bi];
  const GpuMesh& m = meshes[size_t(b.mesh)];
  if (b.lod >= 0 && (!lod_visible[size_t(b.lod)] || lod_levels[size_t(b.lod)] != b.lod_level))
    return;
  if (!switch_visible(f, b)) return;
  const AppearanceDesc& a = f.appearances[size_t(b.appearance)];
  const ProgramInfo* p = &phong;
  const ShaderDesc* shader = nullptr;
  if (g.sphere_texture) {
    p = &sphere_impostor;
  } else if (a.shader >= 0 && user[size_t(a.shader)].id) {
    p = &user[size_t(a.shader)];
    shader = &f.shaders[size_t(a.shader)];
  } else if (a.gouraud && m.font < 0) {
    p = &gouraud;  // (Text is always per pixel: the glyphs are a texture)
  }
  glUseProgram(p->id);
  glm::mat4 batch_view = fr.view;
  if (b.billboard >= 0) {
    const BillboardDesc& bb = f.billboards[size_t(b.billboard)];
    glm::mat4 inv = glm::inverse(bb.matrix);
    glm::vec3 local_eye = glm::vec3(inv * glm::vec4(fr.eye, 1.0f));
    glm::vec3 up = glm::normalize(glm::mat3(inv) * (fr.camera.orientation * glm::vec3(0, 1, 0)));
    batch_view = fr.view * bb.matrix * billboard_rotation(local_eye, bb.axis, up);
  }
  glUniformMatrix4fv(p->view, 1, GL_FALSE, glm::value_ptr(batch_view));
  glUniformMatrix4fv(p->projection, 1, GL_FALSE, glm::value_ptr(fr.projection));
  if (p->has_color >= 0) glUniform1i(p->has_color, m.has_color ? 1 : 0);
  if (p->point_size >= 0) glUniform1f(p->point_size, 2.0f);
  fr.lights.set(*p);
  // The page's per-class changes, on batches from atom prototypes.
  MaterialDesc mat = a.material;
  uint8_t changed = 0;
  const ElementShading* o = nullptr;
  if (fr.overrides && fr.touched && b.element_class >= 0) {
    changed = fr.touched[b.element_class];
    o = &fr.overrides->classes[size_t(b.element_class)];
    if (changed & 1) mat.diffuse = glm::vec3(o->base_color[0], o->base_color[1], o->base_color[2]);
    if (changed & 16) mat.shininess = std::clamp(o->phong_n / 128.0f, 0.0f, 1.0f);
    if (changed & 32) mat.transparency = o->transparency;
  }
  bool lit = mat.lit && m.mode == GL_TRIANGLES;
  if (p->diffuse >= 0) glUniform3fv(p->diffuse, 1, glm::value_ptr(mat.diffuse));
  // Lines and points are unlit: X3D draws them in the emissive colour.
  if (p->emissive >= 0) glUniform3fv(p->emissive, 1, glm::value_ptr(mat.emissive));
  if (p->specular >= 0) glUniform3fv(p->specular, 1, glm::value_ptr(mat.specular));
  if (p->material_terms >= 0)
    glUniform3f(p->material_terms, mat.ambient_intensity, mat.shininess, mat.transparency);
  if (p->lit >= 0) glUniform1i(p->lit, lit ? 1 : 0);
  if (p->texture_mode >= 0) glUniform1i(p->texture_mode, m.font >= 0 ? 1 : 0);
  if (p->texture_mode >= 0) {
    // Unit 1 always holds a float texture for sx3d_Texture: the molecule path leaves integer
    // textures bound, and a sampler2D over one makes WebGL refuse the draw even unsampled.
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, m.font >= 0 ? font_texture(font_textures, m.font) : white_texture);
    glActiveTexture(GL_TEXTURE0);
  }
  if (shader) {
    for (size_t u = 0; u < shader->uniforms.size(); ++u)
      if (p->uniform_locations[u] >= 0)
        set_user_uniform(p->uniform_locations[u], shader->uniforms[u]);
    if (o && changed) {
      const float* values[6] = {o->base_color, &o->ka,      &o->kd,
                                &o->ks,        &o->phong_n, &o->transparency};
      const char* names[6] = {"baseColor", "Ka", "Kd", "Ks", "phongN", "transparency"};
      for (int k = 0; k < 6; ++k) {
        if (!(changed & (1 << k))) continue;
        int loc = glGetUniformLocation(p->id, names[k]);
        if (loc < 0) continue;
        if (k == 0)
          glUniform3fv(loc, 1, values[k]);
        else
          glUniform1f(loc, *values[k]);
      }
    }
  }
  ++fr.calls;
  if (g.sphere_texture) {
    glDisable(GL_CULL_FACE);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, g.sphere_texture);
    glBindVertexArray(empty_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3 * g.count);
    return;
  }
  if (m.solid && m.mode == GL_TRIANGLES) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
  } else {
    glDisable(GL_CULL_FACE);
  }
  glBindVertexArray(g.vao);
  glDrawArraysInstanced(m.mode, 0, m.count, g.count);
}

void SceneRenderer::update(const SceneUpdate& u) {
  Impl& im = *impl_;
  for (int32_t mi : u.meshes) {
    // A rebuilt mesh: new buffers, and the vertex arrays of its batches point at them.
    const Impl::GpuMesh old = im.meshes[size_t(mi)];
    for (unsigned b : {old.position, old.normal, old.color, old.texcoord})
      if (b) glDeleteBuffers(1, &b);
    im.upload_mesh(flat_.meshes[size_t(mi)]);  // appended, then put in its place
    im.meshes[size_t(mi)] = im.meshes.back();
    im.meshes.pop_back();
    for (size_t bi = 0; bi < flat_.batches.size(); ++bi)
      if (flat_.batches[bi].mesh == mi && im.batches[bi].vao)
        im.bind_attributes(im.batches[bi], im.meshes[size_t(mi)]);
  }
  for (int32_t bi : u.batches) {
    const Batch& b = flat_.batches[size_t(bi)];
    const Impl::GpuBatch& g = im.batches[size_t(bi)];
    if (!g.instances) continue;
    glBindBuffer(GL_ARRAY_BUFFER, g.instances);
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(b.matrices.size() * sizeof(glm::mat4)),
                    b.matrices.data());
  }
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

int SceneRenderer::draw(const Camera& camera, const ShadingTable* overrides,
                        const uint8_t* touched) {
  Impl& im = *impl_;
  const FlatScene& f = flat_;
  glm::mat4 view = camera.view();
  Impl::Frame fr{f,         camera, view, camera.projection(), camera.eye(), frame_lights(f, view),
                 overrides, touched};
  choose_lod_levels(f, fr.eye, im.lod_levels, im.lod_visible);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  bool any_transparent = false;
  for (size_t i = 0; i < im.batches.size(); ++i) {
    const Batch& b = f.batches[i];
    bool t = f.appearances[size_t(b.appearance)].material.transparency > 0.0f;
    if (overrides && touched && b.element_class >= 0 && (touched[b.element_class] & 32))
      t = overrides->classes[size_t(b.element_class)].transparency > 0.0f;
    // A Text's glyph edges are antialiased coverage: blended like a transparent shape.
    if (im.meshes[size_t(b.mesh)].font >= 0) t = true;
    im.batches[i].transparent = t;
    if (t) {
      any_transparent = true;
      continue;
    }
    im.draw_batch(fr, i);
  }
  if (any_transparent) {
    // The nearest transparent layer only, blended over the opaque image: independent of
    // the order of shapes and instances, so no per-frame sorting.
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    for (size_t i = 0; i < im.batches.size(); ++i)
      if (im.batches[i].transparent) im.draw_batch(fr, i);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    for (size_t i = 0; i < im.batches.size(); ++i)
      if (im.batches[i].transparent) im.draw_batch(fr, i);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
  }
  glDisable(GL_CULL_FACE);
  glBindVertexArray(0);
  return fr.calls;
}

}  // namespace sx3d::render

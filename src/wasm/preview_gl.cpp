#include "wasm/preview_gl.h"

#include <GLES3/gl3.h>

#include <string>

namespace sx3d::wasm {
namespace {

// A full-screen triangle; the fragment shader intersects the view ray with a unit sphere.
constexpr const char* kVertexShader = R"(#version 300 es
out vec2 ndc;
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  ndc = p;
  gl_Position = vec4(p, 0.0, 1.0);
})";

constexpr const char* kFragmentShader = R"(#version 300 es
precision highp float;
in vec2 ndc;
uniform float angle;
uniform float aspect;
out vec4 color;
void main() {
  vec2 p = vec2(ndc.x * aspect, ndc.y) * 1.25;
  float r2 = dot(p, p);
  if (r2 > 1.0) discard;
  vec3 n = vec3(p, sqrt(1.0 - r2));
  vec3 l = normalize(vec3(cos(angle), 0.6, sin(angle) + 1.2));
  vec3 h = normalize(l + vec3(0.0, 0.0, 1.0));
  vec3 base = vec3(0.5, 0.5, 0.5);
  float diffuse = max(dot(n, l), 0.0);
  float specular = pow(max(dot(n, h), 0.0), 40.0);
  color = vec4(base * (0.2 + 0.8 * diffuse) + vec3(specular), 1.0);
})";

unsigned compile(GLenum stage, const char* source, std::string& error) {
  unsigned shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    error = std::string("shader compile failed: ") + log;
  }
  return shader;
}

}  // namespace

Preview::Preview(std::string canvas_selector) {
  EmscriptenWebGLContextAttributes attributes;
  emscripten_webgl_init_context_attributes(&attributes);
  attributes.majorVersion = 2;
  attributes.minorVersion = 0;
  attributes.antialias = true;
  attributes.preserveDrawingBuffer = true;  // lets tests and screenshots read pixels back
  context_ = emscripten_webgl_create_context(canvas_selector.c_str(), &attributes);
  if (context_ <= 0) {
    error_ = "WebGL2 is not available for " + canvas_selector;
    return;
  }
  emscripten_webgl_make_context_current(context_);
  unsigned vs = compile(GL_VERTEX_SHADER, kVertexShader, error_);
  unsigned fs = compile(GL_FRAGMENT_SHADER, kFragmentShader, error_);
  if (!ok()) return;
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint linked = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &linked);
  if (!linked) {
    error_ = "program link failed";
    return;
  }
  angle_location_ = glGetUniformLocation(program_, "angle");
  aspect_location_ = glGetUniformLocation(program_, "aspect");
  glGenVertexArrays(1, &vao_);
}

Preview::~Preview() {
  if (context_ > 0) emscripten_webgl_destroy_context(context_);
}

void Preview::draw(float angle) {
  if (!ok()) return;
  emscripten_webgl_make_context_current(context_);
  int width = 0, height = 0;
  emscripten_webgl_get_drawing_buffer_size(context_, &width, &height);
  glViewport(0, 0, width, height);
  glClearColor(0.08f, 0.09f, 0.12f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUseProgram(program_);
  glUniform1f(angle_location_, angle);
  glUniform1f(aspect_location_, height > 0 ? float(width) / float(height) : 1.0f);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace sx3d::wasm

#include "render/gl_program.h"

#include <GLES3/gl3.h>

namespace sx3d::render {
namespace {

unsigned queue_compile(GLenum stage, const char* source) {
  unsigned shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  return shader;
}

// The stage's log when it did not compile ("" when it did).
std::string compile_log(unsigned shader, GLenum stage) {
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok) return {};
  char log[4096] = {};
  glGetShaderInfoLog(shader, sizeof log, nullptr, log);
  return std::string(stage == GL_VERTEX_SHADER ? "vertex" : "fragment") + " shader: " + log;
}

}  // namespace

PendingProgram begin_program(const char* vertex_source, const char* fragment_source,
                             std::initializer_list<const char*> attributes) {
  PendingProgram p;
  p.vertex = queue_compile(GL_VERTEX_SHADER, vertex_source);
  p.fragment = queue_compile(GL_FRAGMENT_SHADER, fragment_source);
  p.program = glCreateProgram();
  glAttachShader(p.program, p.vertex);
  glAttachShader(p.program, p.fragment);
  unsigned location = 0;
  for (const char* name : attributes) glBindAttribLocation(p.program, location++, name);
  glLinkProgram(p.program);
  return p;
}

unsigned finish_program(PendingProgram p, std::string& error) {
  GLint ok = 0;
  glGetProgramiv(p.program, GL_LINK_STATUS, &ok);
  if (!ok) {
    // A stage that did not compile says why; else the linker does.
    std::string log =
        compile_log(p.vertex, GL_VERTEX_SHADER) + compile_log(p.fragment, GL_FRAGMENT_SHADER);
    if (log.empty()) {
      char text[4096] = {};
      glGetProgramInfoLog(p.program, sizeof text, nullptr, text);
      log = std::string("link: ") + text;
    }
    error += log;
    glDeleteProgram(p.program);
    p.program = 0;
  }
  glDeleteShader(p.vertex);
  glDeleteShader(p.fragment);
  return p.program;
}

unsigned link_program(const char* vertex_source, const char* fragment_source,
                      std::initializer_list<const char*> attributes, std::string& error) {
  return finish_program(begin_program(vertex_source, fragment_source, attributes), error);
}

}  // namespace sx3d::render

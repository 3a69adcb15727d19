#include "render/gl_program.h"

#include <GLES3/gl3.h>

namespace sx3d::render {
namespace {

unsigned compile(GLenum stage, const char* source, std::string& error) {
  unsigned shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    error += std::string(stage == GL_VERTEX_SHADER ? "vertex" : "fragment") + " shader: " + log;
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

}  // namespace

unsigned link_program(const char* vertex_source, const char* fragment_source,
                      std::initializer_list<const char*> attributes, std::string& error) {
  unsigned vs = compile(GL_VERTEX_SHADER, vertex_source, error);
  unsigned fs = compile(GL_FRAGMENT_SHADER, fragment_source, error);
  if (!vs || !fs) {
    if (vs) glDeleteShader(vs);
    if (fs) glDeleteShader(fs);
    return 0;
  }
  unsigned p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  unsigned location = 0;
  for (const char* name : attributes) glBindAttribLocation(p, location++, name);
  glLinkProgram(p);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    error += std::string("link: ") + log;
    glDeleteProgram(p);
    return 0;
  }
  return p;
}

}  // namespace sx3d::render

// Building a WebGL2 program from two GLSL ES 3.00 stages, for both renderers.
#pragma once

#include <initializer_list>
#include <string>

namespace sx3d::render {

// Compiles both stages and links them, binding attribute i of `attributes` to location i
// (user shaders name the X3D attributes without layout qualifiers). Returns the program, or
// 0 with the compiler's or linker's log appended to error ("vertex shader: ...", "link: ...").
unsigned link_program(const char* vertex_source, const char* fragment_source,
                      std::initializer_list<const char*> attributes, std::string& error);

}  // namespace sx3d::render

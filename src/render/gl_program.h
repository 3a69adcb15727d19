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

// The same in two halves, so that many programs compile at once: begin_program queues the
// compiles and the link and asks nothing (with KHR_parallel_shader_compile the driver runs
// them on its own threads; without it, each status query is a round trip to the GPU process
// that waits for the work), finish_program waits for one and says how it went.
struct PendingProgram {
  unsigned program = 0, vertex = 0, fragment = 0;
};
PendingProgram begin_program(const char* vertex_source, const char* fragment_source,
                             std::initializer_list<const char*> attributes = {});
unsigned finish_program(PendingProgram pending, std::string& error);

}  // namespace sx3d::render

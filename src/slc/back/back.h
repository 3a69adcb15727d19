// Back ends: print a checked, lowered IR module as target text. They read only the IR.
//   GLSL ES 3.00 and GLSL 1.20 expect the GLSL shape (void main(), in/out globals);
//   Cg and HLSL expect the Cg shape (an entry with semantics). See ir/lower.h.
#pragma once

#include <string>
#include <vector>

#include "slc/ir/check.h"
#include "slc/ir/ir.h"

namespace sx3d::slc::back {

enum class Target { kGlslEs300, kGlsl120, kCg, kHlsl };

struct EmitOptions {
  bool keep_comments = true;
  std::string banner;   // first comment line, e.g. "converted by SLC from cg"
  bool version = true;  // the #version line; off for code that goes into a host's program
};

// Throws sx3d::ParseError (with the IR's source line) for a construct the target lacks.
std::string emit(const ir::Module& module, Target target, const EmitOptions& options,
                 std::vector<ir::Diag>* diags);

}  // namespace sx3d::slc::back

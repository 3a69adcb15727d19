// Recursive-descent parser for Cg, DX9 HLSL and GLSL with a dialect switch. It builds the
// untyped IR (declaration types are known, expression types are left to the checker).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "slc/front/lexer.h"
#include "slc/ir/ir.h"

namespace sx3d::slc::front {

struct ParseNote {
  ir::Loc loc;
  std::string message;
  bool warning = false;  // a lenient reading of what the language does not quite allow
};

// Throws sx3d::ParseError with line:column on a syntax error. Notes collect what was skipped
// (effect-file technique/pass blocks, sampler_state, annotations, register bindings).
ir::Module parse(const Preprocessed& input, ir::Dialect dialect, ir::StageKind stage,
                 std::vector<ParseNote>* notes);

// Parses a single GLSL expression (for bindings); types are left to the checker.
ir::Expr parse_glsl_expression(std::string_view text);

}  // namespace sx3d::slc::front

// The type checker: resolves names, fixes the exact type of every expression, turns calls of
// built-ins into neutral kBuiltin nodes (frac -> fract, lerp -> mix, tex2D -> texture,
// GLSL M * v -> mul), and makes every implicit conversion an explicit kCast (implicit=true),
// retyping literals in place (max(x, 0) -> max(x, 0.0)). It is idempotent, so passes that
// build IR fragments run it again, and the XML reader uses it to validate what it read.
#pragma once

#include <string>
#include <vector>

#include "slc/ir/ir.h"

namespace sx3d::slc::ir {

struct Diag {
  int severity = 2;  // 0 note, 1 warning, 2 error
  Loc loc;
  std::string message;
};

// Throws sx3d::ParseError (line:column) on the first error; warnings go to diags.
void check(Module& module, std::vector<Diag>* diags);

// The GLSL built-in structs of the fixed-function state (gl_LightSourceParameters ...).
const std::vector<StructDef>& glsl_state_structs();

// Type of a GLSL built-in variable (gl_Position, gl_ModelViewMatrix ...); false if unknown.
bool glsl_builtin_variable(const std::string& name, StageKind stage, Type* type);

// Unifies argument types as Cg/HLSL/GLSL built-ins do (scalar promotes, vectors truncate).
Type common_type(const std::vector<Type>& types);

}  // namespace sx3d::slc::ir

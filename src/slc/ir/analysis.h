// Questions about expressions that a lowering pass and a back end must answer alike: whether
// an expression may be written more than once (its components one by one, a scalar spread
// over a matrix) and whether GLSL takes it as a constant expression.
#pragma once

#include <functional>

#include "slc/ir/ir.h"

namespace sx3d::slc::ir {

// Assignments, ++ / --, user function calls (which may write out parameters or globals).
bool has_effects(const Expr& e);

// Small and without effects: written again costs nothing and means the same (a literal, a
// variable, a swizzle or member of one, a constant index into one, a negated one).
bool cheap(const Expr& e);

// A scalar or vector that a back end may write as its components one by one: cheap, or a
// vector constructor whose arguments are.
bool flattenable(const Expr& e);

// A GLSL matrix constructor from HLSL/Cg arguments (row_major) that the GLSL back ends write
// with its components reordered, not as transpose(matCxR(...)): every argument flattenable.
bool reorders_in_place(const Expr& construct);

// Whether GLSL (ES 3.00, or 1.20) takes e, as the GLSL back ends write it, for a constant
// expression (a const initialiser, a global's initialiser). `constant_var` says it of the
// variable a kVar names.
bool glsl_constant(const Expr& e, bool es, const std::function<bool(const Expr&)>& constant_var);

}  // namespace sx3d::slc::ir

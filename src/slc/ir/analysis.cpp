#include "slc/ir/analysis.h"

#include <string>

namespace sx3d::slc::ir {

bool has_effects(const Expr& e) {
  if (e.kind == ExprKind::kAssign || e.kind == ExprKind::kCall) return true;
  if (e.kind == ExprKind::kUnary &&
      (e.name.find("++") != std::string::npos || e.name.find("--") != std::string::npos)) {
    return true;
  }
  for (const Expr& a : e.args) {
    if (has_effects(a)) return true;
  }
  return false;
}

bool cheap(const Expr& e) {
  switch (e.kind) {
    case ExprKind::kLiteral:
    case ExprKind::kVar:
      return true;
    case ExprKind::kMember:
    case ExprKind::kMatrixElement:
      return cheap(e.args[0]);
    case ExprKind::kIndex:
      return e.args[1].kind == ExprKind::kLiteral && cheap(e.args[0]) &&
             !(e.matrix_row && e.args[0].type.matrix);
    case ExprKind::kUnary:
      return (e.name == "-" || e.name == "+") &&
             (e.args[0].kind == ExprKind::kLiteral || e.args[0].kind == ExprKind::kVar);
    case ExprKind::kCast:
      return e.implicit && e.type.is_scalar() && cheap(e.args[0]);
    default:
      return false;
  }
}

bool flattenable(const Expr& e) {
  if (e.type.matrix || e.type.is_array() || !e.type.is_numeric()) return false;
  if (cheap(e)) return true;
  if (e.kind == ExprKind::kConstruct && e.type.is_vector()) {
    for (const Expr& a : e.args) {
      if (!flattenable(a)) return false;
    }
    return true;
  }
  return false;
}

bool reorders_in_place(const Expr& c) {
  for (const Expr& a : c.args) {
    if (!flattenable(a)) return false;
  }
  return !c.args.empty();
}

namespace {

// Built-ins that the GLSL back ends write as a function glslang does not fold (or as a
// helper of their own), or that read textures, derivatives or write arguments.
bool constant_builtin(const std::string& n, bool es) {
  if (n.rfind("texture", 0) == 0 || n.rfind("texel", 0) == 0) return false;
  static const char* const kNot[] = {"dFdx",        "dFdy", "fwidth", "fmod",      "lit",
                                     "sincos",      "modf", "frexp",  "transpose", "inverse",
                                     "determinant", "sinh", "cosh",   "tanh",      "clip"};
  for (const char* k : kNot) {
    if (n == k) return false;
  }
  if (!es && n == "trunc") return false;  // a helper in GLSL 1.20
  return true;
}

}  // namespace

bool glsl_constant(const Expr& e, bool es, const std::function<bool(const Expr&)>& constant_var) {
  auto all_args = [&]() {
    for (const Expr& a : e.args) {
      if (!glsl_constant(a, es, constant_var)) return false;
    }
    return true;
  };
  switch (e.kind) {
    case ExprKind::kLiteral:
      return true;
    case ExprKind::kVar:
      if (e.name.rfind("gl_Max", 0) == 0) return true;  // the implementation's constants
      return constant_var(e);
    case ExprKind::kUnary:
      if (e.name.find("++") != std::string::npos || e.name.find("--") != std::string::npos)
        return false;
      return all_args();
    case ExprKind::kBinary:
      // Two matrices component by component: matrixCompMult, which glslang does not fold.
      if (e.name == "*" && e.args[0].type.matrix && e.args[1].type.matrix) return false;
      // Integer % in GLSL 1.20 (which has none) goes through a helper.
      if (e.name == "%" && !es && e.type.is_integer()) return false;
      return all_args();
    case ExprKind::kTernary:
    case ExprKind::kMember:
    case ExprKind::kMatrixElement:
    case ExprKind::kInitList:
      return all_args();
    case ExprKind::kIndex:
      // A row of a GLSL matrix is written transpose(m)[i].
      if (e.matrix_row && e.args[0].type.matrix && !e.args[0].type.is_array()) return false;
      return all_args();
    case ExprKind::kBuiltin:
      return constant_builtin(e.name, es) && all_args();
    case ExprKind::kConstruct:
      if (e.type.matrix && e.row_major && e.args.size() > 1 && !reorders_in_place(e))
        return false;  // transpose(matCxR(...))
      return all_args();
    case ExprKind::kCast:
      // A scalar spread over a matrix goes through a helper unless it is cheap.
      if (e.type.matrix && e.args[0].type.is_scalar() && !cheap(e.args[0])) return false;
      return all_args();
    case ExprKind::kAssign:
    case ExprKind::kCall:
    case ExprKind::kComma:
      return false;
  }
  return false;
}

}  // namespace sx3d::slc::ir

// Walks every expression of a module or statement, pre-order; the visitor may replace the
// node it is given (the walk then descends into the replacement's children).
#pragma once

#include <functional>

#include "slc/ir/ir.h"

namespace sx3d::slc::ir {

using ExprVisitor = std::function<void(Expr&)>;

inline void walk_expr(Expr& e, const ExprVisitor& f) {
  f(e);
  for (Expr& a : e.args) walk_expr(a, f);
}

inline void walk_stmt(Stmt& s, const ExprVisitor& f) {
  if (s.kind == StmtKind::kExpr || s.kind == StmtKind::kIf || s.kind == StmtKind::kWhile ||
      s.kind == StmtKind::kDoWhile || s.kind == StmtKind::kSwitch ||
      ((s.kind == StmtKind::kReturn || s.kind == StmtKind::kFor || s.kind == StmtKind::kCase) &&
       s.has_expr)) {
    walk_expr(s.expr, f);
  }
  if (s.kind == StmtKind::kFor && s.has_step) walk_expr(s.step, f);
  for (VarDecl& v : s.decls) {
    if (v.init) walk_expr(*v.init, f);
  }
  for (Stmt& c : s.body) walk_stmt(c, f);
}

// Calls f once on every expression that no other expression holds (a statement's, an
// initialiser), without descending: for a walk of its own below each (one that replaces nodes
// and must not walk into what it put in).
inline void walk_stmt_roots(Stmt& s, const ExprVisitor& f) {
  if (s.kind == StmtKind::kExpr || s.kind == StmtKind::kIf || s.kind == StmtKind::kWhile ||
      s.kind == StmtKind::kDoWhile || s.kind == StmtKind::kSwitch ||
      ((s.kind == StmtKind::kReturn || s.kind == StmtKind::kFor || s.kind == StmtKind::kCase) &&
       s.has_expr)) {
    f(s.expr);
  }
  if (s.kind == StmtKind::kFor && s.has_step) f(s.step);
  for (VarDecl& v : s.decls) {
    if (v.init) f(*v.init);
  }
  for (Stmt& c : s.body) walk_stmt_roots(c, f);
}

inline void walk_module_roots(Module& m, const ExprVisitor& f) {
  for (Decl& d : m.decls) {
    for (VarDecl& v : d.vars) {
      if (v.init) f(*v.init);
    }
    if (d.kind == DeclKind::kFunction) {
      for (VarDecl& p : d.function.params) {
        if (p.init) f(*p.init);
      }
      if (d.function.has_body) walk_stmt_roots(d.function.body, f);
    }
  }
}

inline void walk_module(Module& m, const ExprVisitor& f) {
  for (Decl& d : m.decls) {
    for (VarDecl& v : d.vars) {
      if (v.init) walk_expr(*v.init, f);
    }
    if (d.kind == DeclKind::kFunction) {
      for (VarDecl& p : d.function.params) {
        if (p.init) walk_expr(*p.init, f);
      }
      if (d.function.has_body) walk_stmt(d.function.body, f);
    }
  }
}

}  // namespace sx3d::slc::ir

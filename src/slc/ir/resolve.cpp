#include "slc/ir/resolve.h"

#include <unordered_map>
#include <vector>

namespace sx3d::slc::ir {
namespace {

class Resolver {
 public:
  explicit Resolver(const ResolvedVisitor& f) : f_(f) {}

  void module(Module& m) {
    // Every global is seen from every function (the checker declares them all before it
    // checks a body); a global's initialiser sees the globals.
    scopes_.emplace_back();
    for (Decl& d : m.decls) {
      for (VarDecl& v : d.vars) scopes_.back()[v.name] = &v;
    }
    for (Decl& d : m.decls) {
      for (VarDecl& v : d.vars) {
        if (v.init) expr(*v.init);
      }
      if (d.kind != DeclKind::kFunction) continue;
      scopes_.emplace_back();
      for (VarDecl& p : d.function.params) {
        if (p.init) expr(*p.init);
        if (!p.name.empty()) scopes_.back()[p.name] = &p;
      }
      if (d.function.has_body) stmt(d.function.body);
      scopes_.pop_back();
    }
    scopes_.pop_back();
  }

 private:
  VarDecl* lookup(const std::string& name) const {
    for (size_t k = scopes_.size(); k-- > 0;) {
      auto it = scopes_[k].find(name);
      if (it != scopes_[k].end()) return it->second;
    }
    return nullptr;
  }

  void expr(Expr& e) {
    VarDecl* d = e.kind == ExprKind::kVar ? lookup(e.name) : nullptr;
    if (!f_(e, d)) return;
    for (Expr& a : e.args) expr(a);
  }

  void scoped(Stmt& s) {
    scopes_.emplace_back();
    stmt(s);
    scopes_.pop_back();
  }

  void stmt(Stmt& s) {
    switch (s.kind) {
      case StmtKind::kBlock:
        scopes_.emplace_back();
        for (Stmt& c : s.body) stmt(c);
        scopes_.pop_back();
        return;
      case StmtKind::kDecl:
        for (VarDecl& v : s.decls) {
          if (v.init) expr(*v.init);
          scopes_.back()[v.name] = &v;
        }
        return;
      case StmtKind::kFor:
        scopes_.emplace_back();
        stmt(s.body[0]);
        if (s.has_expr) expr(s.expr);
        if (s.has_step) expr(s.step);
        scoped(s.body[1]);
        scopes_.pop_back();
        return;
      case StmtKind::kIf:
        expr(s.expr);
        for (Stmt& c : s.body) scoped(c);
        return;
      case StmtKind::kWhile:
      case StmtKind::kDoWhile:
        expr(s.expr);
        for (Stmt& c : s.body) scoped(c);
        return;
      case StmtKind::kSwitch:
        expr(s.expr);
        for (Stmt& c : s.body) {
          if (c.has_expr) expr(c.expr);
          scopes_.emplace_back();
          for (Stmt& x : c.body) stmt(x);
          scopes_.pop_back();
        }
        return;
      case StmtKind::kExpr:
        expr(s.expr);
        return;
      case StmtKind::kReturn:
        if (s.has_expr) expr(s.expr);
        return;
      default:
        for (Stmt& c : s.body) stmt(c);
        return;
    }
  }

  const ResolvedVisitor& f_;
  std::vector<std::unordered_map<std::string, VarDecl*>> scopes_;
};

// Parameters and locals of the module, each with a callback.
void each_local(Module& m, const std::function<void(VarDecl&)>& f) {
  std::function<void(Stmt&)> walk = [&](Stmt& s) {
    for (VarDecl& v : s.decls) f(v);
    for (Stmt& c : s.body) walk(c);
  };
  for (Decl& d : m.decls) {
    if (d.kind != DeclKind::kFunction) continue;
    for (VarDecl& p : d.function.params) f(p);
    if (d.function.has_body) walk(d.function.body);
  }
}

}  // namespace

void walk_resolved(Module& m, const ResolvedVisitor& f) {
  Resolver r(f);
  r.module(m);
}

void rename_declared(Module& m, const std::set<VarDecl*>& decls, const std::string& to) {
  if (decls.empty()) return;
  walk_resolved(m, [&](Expr& e, VarDecl* d) {
    if (d && decls.count(d)) e.name = to;
    return true;
  });
  for (VarDecl* d : decls) d->name = to;
}

std::set<std::string> all_names(Module& m) {
  std::set<std::string> used;
  walk_resolved(m, [&](Expr& e, VarDecl*) {
    if (e.kind == ExprKind::kVar || e.kind == ExprKind::kCall) used.insert(e.name);
    return true;
  });
  for (Decl& d : m.decls) {
    for (VarDecl& v : d.vars) used.insert(v.name);
    if (d.kind == DeclKind::kFunction) used.insert(d.function.name);
    if (d.kind == DeclKind::kStruct) used.insert(d.struct_def.name);
  }
  each_local(m, [&](VarDecl& v) { used.insert(v.name); });
  return used;
}

std::string fresh_name(std::set<std::string>& used, const std::string& base) {
  std::string n = base;
  for (int k = 2; used.count(n); ++k) n = base + "_" + std::to_string(k);
  used.insert(n);
  return n;
}

void free_for_global(Module& m, const std::string& name, std::set<std::string>* used) {
  std::set<VarDecl*> hiding;
  each_local(m, [&](VarDecl& v) {
    if (v.name == name) hiding.insert(&v);
  });
  if (hiding.empty()) return;
  // One fresh name for all of them: they live in different scopes, and none is a global.
  rename_declared(m, hiding, fresh_name(*used, name + "_local"));
}

}  // namespace sx3d::slc::ir

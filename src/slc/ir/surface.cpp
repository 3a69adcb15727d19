#include "slc/ir/surface.h"

#include <algorithm>

#include "base/error.h"
#include "slc/ir/resolve.h"
#include "slc/ir/walk.h"

namespace sx3d::slc::ir {
namespace {

[[noreturn]] void fail(Loc loc, const std::string& message) {
  throw ParseError(SourceLocation{"", loc.line, loc.column}, message);
}

// slot (a vec4) as a value of type t: its first components, converted.
Expr from_slot(const std::string& slot, const Type& t) {
  Expr v = var_ref(slot, vector(Base::kFloat, 4));
  if (t.rows < 4) {
    Expr sw;
    sw.kind = ExprKind::kMember;
    sw.swizzle = true;
    sw.name = std::string("xyzw").substr(0, t.rows);
    sw.type = t.rows == 1 ? scalar(Base::kFloat) : vector(Base::kFloat, t.rows);
    sw.args.push_back(std::move(v));
    v = std::move(sw);
  }
  if (t.base == Base::kFloat || t.base == Base::kHalf) return v;
  Expr cast;
  cast.kind = ExprKind::kCast;
  cast.type = t;
  cast.args.push_back(std::move(v));
  return cast;
}

std::string slot_list(const SurfaceHost& host) {
  std::string s;
  for (const SurfaceSlot& slot : host.slots) {
    s += (s.empty() ? "" : ", ") + slot.glsl_name + " or " + slot.semantic + " (" + slot.meaning +
         ")";
  }
  return s;
}

void return_value(Stmt& s, const std::string& color) {
  if (s.kind == StmtKind::kReturn && !s.has_expr) {
    s.has_expr = true;
    s.expr = var_ref(color, vector(Base::kFloat, 4));
  }
  for (Stmt& c : s.body) return_value(c, color);
}

}  // namespace

void to_surface_function(Module& m, const std::string& name, const SurfaceHost& host,
                         const std::map<std::string, Loc>& input_lines) {
  if (m.stage != StageKind::kFragment) fail({}, "a surface function is made of a fragment stage");
  Function* main_fn = nullptr;
  for (Decl& d : m.decls) {
    if (d.kind == DeclKind::kFunction && d.function.name == "main" && d.function.has_body)
      main_fn = &d.function;
  }
  if (!main_fn) fail({}, "no main() function");

  std::vector<std::pair<std::string, Expr>> inputs;  // global name, its value from a slot
  std::string color;
  Loc color_loc;
  for (Decl& d : m.decls) {
    for (auto it = d.vars.begin(); it != d.vars.end();) {
      VarDecl& v = *it;
      Storage st = v.qual.storage == Storage::kShared ? Storage::kIn : v.qual.storage;
      if (st == Storage::kUniform) {
        auto h = host.uniforms.find(v.name);
        if (h != host.uniforms.end()) {
          if (v.type != h->second)
            fail(v.loc, "uniform " + v.name + " is " + neutral_name(v.type) + "; the host gives " +
                            neutral_name(h->second));
          it = d.vars.erase(it);
          continue;
        }
      } else if (st == Storage::kIn) {
        auto line = input_lines.find(v.name);
        Loc loc = line != input_lines.end() ? line->second : v.loc;
        if (v.type.matrix || v.type.is_array() || !v.type.is_numeric())
          fail(loc, "input " + v.name + " is " + neutral_name(v.type) +
                        ": a surface function's inputs are scalars or vectors");
        size_t k = 0;
        for (; k < host.slots.size(); ++k) {
          const SurfaceSlot& s = host.slots[k];
          if (v.name == s.glsl_name || v.name == "v_" + s.semantic) break;
        }
        if (k == host.slots.size()) {
          std::string shown = v.name.rfind("v_", 0) == 0 ? v.name.substr(2) : v.name;
          fail(loc,
               "input " + shown + " is not one a surface is given; it may read " + slot_list(host));
        }
        inputs.emplace_back(v.name, from_slot(name + "_slot" + std::to_string(k), v.type));
        v.qual.storage = Storage::kStatic;
        v.qual.flat = v.qual.varying = v.qual.centroid = false;
      } else if (st == Storage::kOut) {
        if (!color.empty())
          fail(v.loc, "a second output, " + v.name + ": a surface function writes one colour");
        if (v.type != vector(Base::kFloat, 4))
          fail(v.loc, "output " + v.name + " is " + neutral_name(v.type) +
                          "; a surface function writes one float4 colour");
        color = v.name;
        color_loc = v.loc;
        v.qual.storage = Storage::kStatic;
        v.qual.location = -1;
      }
      ++it;
    }
  }
  if (color.empty()) fail({}, "the fragment stage writes no colour");
  m.decls.erase(
      std::remove_if(m.decls.begin(), m.decls.end(),
                     [](const Decl& d) { return d.kind == DeclKind::kVar && d.vars.empty(); }),
      m.decls.end());

  // The host's names, and the output (whose GLSL name, fragColor, is the host's too), move
  // out of the way: names that start with the function's own take no other meaning.
  // Globals go by declaration (a parameter or local of the same name is not the host's),
  // functions by name (a call names a function, never a variable).
  std::set<std::string> used = all_names(m);
  std::map<std::string, std::string> renamed;  // functions, and the global variables
  std::map<VarDecl*, std::string> renamed_vars;
  for (Decl& d : m.decls) {
    if (d.kind == DeclKind::kFunction && d.function.name != "main" &&
        host.names.count(d.function.name) && !renamed.count(d.function.name))
      renamed[d.function.name] = fresh_name(used, name + "_" + d.function.name);
    for (VarDecl& v : d.vars) {
      if (v.qual.storage != Storage::kUniform && (host.names.count(v.name) || v.name == color)) {
        if (!renamed.count(v.name)) renamed[v.name] = fresh_name(used, name + "_" + v.name);
        renamed_vars[&v] = renamed[v.name];
      }
    }
  }
  if (renamed.count(color)) color = renamed[color];
  for (Decl& d : m.decls) {
    if (d.kind == DeclKind::kFunction && renamed.count(d.function.name))
      d.function.name = renamed[d.function.name];
  }
  walk_resolved(m, [&](Expr& e, VarDecl* d) {
    if (e.kind == ExprKind::kCall && renamed.count(e.name)) e.name = renamed[e.name];
    auto it = d ? renamed_vars.find(d) : renamed_vars.end();
    if (it != renamed_vars.end()) e.name = it->second;
    return true;
  });
  for (auto& [v, to] : renamed_vars) v->name = to;

  // main -> vec4 NAME(vec4 slot0, ...): inputs set first, the colour returned on every path.
  Function& f = *main_fn;
  f.name = name;
  f.return_type = vector(Base::kFloat, 4);
  f.params.clear();
  for (size_t k = 0; k < host.slots.size(); ++k) {
    VarDecl p;
    p.name = name + "_slot" + std::to_string(k);
    p.type = vector(Base::kFloat, 4);
    p.qual.storage = Storage::kIn;
    f.params.push_back(std::move(p));
  }
  return_value(f.body, color);
  std::vector<Stmt> body;
  for (auto& [input, value] : inputs) {
    Stmt s;
    s.kind = StmtKind::kExpr;
    s.expr.kind = ExprKind::kAssign;
    s.expr.name = "=";
    s.expr.args.push_back(var_ref(renamed.count(input) ? renamed[input] : input, value.type));
    s.expr.args.push_back(std::move(value));
    body.push_back(std::move(s));
  }
  for (Stmt& s : f.body.body) body.push_back(std::move(s));
  Stmt ret;
  ret.kind = StmtKind::kReturn;
  ret.has_expr = true;
  ret.expr = var_ref(color, vector(Base::kFloat, 4));
  ret.loc = color_loc;
  body.push_back(std::move(ret));
  f.body.body = std::move(body);
}

}  // namespace sx3d::slc::ir

// GCC 12 reports a false -Wrestrict inside std::string concatenation (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include "slc/ir/lower.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "base/error.h"
#include "slc/front/parser.h"
#include "slc/ir/analysis.h"
#include "slc/ir/resolve.h"
#include "slc/ir/walk.h"

namespace sx3d::slc::ir {
namespace {

[[noreturn]] void fail(Loc loc, const std::string& message) {
  throw ParseError(SourceLocation{"", loc.line, loc.column}, message);
}

// An array in a stage's interface (out float4 c[2] : COLOR0) becomes one varying per element,
// and a sampler array indexed by a variable a ?: chain of its elements: both are written out
// element by element, so their sizes are bounded (far above what a GPU takes: 16 to 32
// texture units, 15 to 31 varyings).
constexpr int kMaxExpandedArray = 64;
void expanded_array(int n, const char* what, Loc loc = {}) {
  if (n > kMaxExpandedArray) {
    fail(loc, std::string(what) + " of " + std::to_string(n) + " elements: at most " +
                  std::to_string(kMaxExpandedArray) + ", one by one");
  }
}

Expr literal(const std::string& text, Base base) {
  Expr e;
  e.kind = ExprKind::kLiteral;
  e.name = text;
  e.type = scalar(base);
  return e;
}

Expr member(Expr base, const std::string& name, const Type& t) {
  Expr e;
  e.kind = ExprKind::kMember;
  e.name = name;
  e.type = t;
  e.args.push_back(std::move(base));
  return e;
}

Expr swizzle(Expr base, const std::string& comps) {
  Expr e;
  e.kind = ExprKind::kMember;
  e.swizzle = true;
  e.name = comps;
  e.type = comps.size() == 1 ? scalar(base.type.base)
                             : vector(base.type.base, static_cast<int>(comps.size()));
  e.args.push_back(std::move(base));
  return e;
}

Expr index(Expr base, int i) {
  Expr e;
  e.kind = ExprKind::kIndex;
  e.type = element_type(base.type);
  e.args.push_back(std::move(base));
  e.args.push_back(literal(std::to_string(i), Base::kInt));
  return e;
}

Expr assign(Expr lhs, Expr rhs) {
  Expr e;
  e.kind = ExprKind::kAssign;
  e.name = "=";
  e.type = lhs.type;
  e.args.push_back(std::move(lhs));
  e.args.push_back(std::move(rhs));
  return e;
}

Stmt expr_stmt(Expr e) {
  Stmt s;
  s.kind = StmtKind::kExpr;
  s.expr = std::move(e);
  return s;
}

Stmt local_decl(const std::string& name, const Type& t, Expr* init = nullptr) {
  Stmt s;
  s.kind = StmtKind::kDecl;
  VarDecl v;
  v.name = name;
  v.type = t;
  if (init) v.init = std::make_unique<Expr>(std::move(*init));
  s.decls.push_back(std::move(v));
  return s;
}

// Converts an interface value between shapes: truncates with a swizzle or pads with
// (0, 0, 0, 1) as Direct3D and OpenGL fill missing components.
Expr convert(Expr value, const Type& to) {
  const Type& from = value.type;
  if (from == to) return value;
  if (to.is_numeric() && from.is_numeric() && !to.matrix && !from.matrix && to.array.empty() &&
      from.array.empty()) {
    bool scalars = value.kind == ExprKind::kConstruct &&
                   value.args.size() == static_cast<size_t>(from.rows) &&
                   std::all_of(value.args.begin(), value.args.end(),
                               [](const Expr& a) { return a.type.is_scalar(); });
    if (to.rows < from.rows && scalars && to.rows > 1) {  // vec4(a, b, c, d).xy is vec2(a, b)
      value.args.resize(to.rows);
      value.type = to;
      return value;
    }
    if (to.rows < from.rows) {
      Expr s = swizzle(std::move(value), std::string("xyzw").substr(0, to.rows));
      if (s.type.base != to.base) {
        Expr c;
        c.kind = ExprKind::kConstruct;
        c.type = to;
        c.args.push_back(std::move(s));
        return c;
      }
      return s;
    }
    Expr c;
    c.kind = ExprKind::kConstruct;
    c.type = to;
    int have = from.rows;
    c.args.push_back(std::move(value));
    Base lb = to.base == Base::kInt || to.base == Base::kUint || to.base == Base::kBool
                  ? Base::kInt
                  : Base::kFloat;
    for (int k = have; k < to.rows; ++k) {
      c.args.push_back(literal(
          k == 3 ? (lb == Base::kFloat ? "1.0" : "1") : (lb == Base::kFloat ? "0.0" : "0"), lb));
    }
    if (to.rows == 1 || (have == 1 && to.rows > 1 && false)) c.args.resize(1);
    return c;
  }
  Expr c;
  c.kind = ExprKind::kConstruct;
  c.type = to;
  c.args.push_back(std::move(value));
  return c;
}

Function* find_function(Module& m, const std::string& name) {
  for (Decl& d : m.decls) {
    if (d.kind == DeclKind::kFunction && d.function.name == name && d.function.has_body) {
      return &d.function;
    }
  }
  return nullptr;
}

bool has_semantics(const Module& m, const Function& f) {
  if (!f.return_semantic.empty()) return true;
  auto struct_has = [&](const Type& t) {
    if (t.base != Base::kStruct) return false;
    for (const Decl& d : m.decls) {
      if (d.kind == DeclKind::kStruct && d.struct_def.name == t.name) {
        for (const VarDecl& v : d.struct_def.members) {
          if (!v.semantic.empty()) return true;
        }
      }
    }
    return false;
  };
  if (struct_has(f.return_type)) return true;
  for (const VarDecl& p : f.params) {
    if (!p.semantic.empty() || struct_has(p.type)) return true;
  }
  return false;
}

// Output semantics of a candidate entry (return, out params, struct members).
std::set<std::string> output_semantics(const Module& m, const Function& f) {
  std::set<std::string> out;
  auto add_struct = [&](const Type& t) {
    for (const Decl& d : m.decls) {
      if (d.kind == DeclKind::kStruct && d.struct_def.name == t.name) {
        for (const VarDecl& v : d.struct_def.members) out.insert(v.semantic);
      }
    }
  };
  if (!f.return_semantic.empty()) out.insert(f.return_semantic);
  if (f.return_type.base == Base::kStruct) add_struct(f.return_type);
  for (const VarDecl& p : f.params) {
    if (p.qual.storage == Storage::kOut || p.qual.storage == Storage::kInOut) {
      if (!p.semantic.empty()) out.insert(p.semantic);
      if (p.type.base == Base::kStruct) add_struct(p.type);
    }
  }
  return out;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Removes functions, globals and structs the entry does not reach.
void prune(Module& m, const std::string& entry) {
  std::map<std::string, std::vector<size_t>> by_name;
  for (size_t k = 0; k < m.decls.size(); ++k) {
    const Decl& d = m.decls[k];
    if (d.kind == DeclKind::kFunction) by_name[d.function.name].push_back(k);
    if (d.kind == DeclKind::kStruct) by_name[d.struct_def.name].push_back(k);
    for (const VarDecl& v : d.vars) by_name[v.name].push_back(k);
  }
  std::set<size_t> keep;
  std::vector<size_t> work;
  auto reach = [&](const std::string& name) {
    auto it = by_name.find(name);
    if (it == by_name.end()) return;
    for (size_t k : it->second) {
      if (keep.insert(k).second) work.push_back(k);
    }
  };
  auto reach_type = [&](const Type& t) {
    if (t.base == Base::kStruct) reach(t.name);
  };
  reach(entry);
  while (!work.empty()) {
    size_t k = work.back();
    work.pop_back();
    Decl& d = m.decls[k];
    ExprVisitor visit = [&](Expr& e) {
      if (e.kind == ExprKind::kVar || e.kind == ExprKind::kCall) reach(e.name);
      reach_type(e.type);
    };
    if (d.kind == DeclKind::kStruct) {
      for (VarDecl& v : d.struct_def.members) reach_type(v.type);
    }
    for (VarDecl& v : d.vars) {
      reach_type(v.type);
      if (v.init) walk_expr(*v.init, visit);
    }
    if (d.kind == DeclKind::kFunction) {
      reach_type(d.function.return_type);
      for (VarDecl& p : d.function.params) reach_type(p.type);
      if (d.function.has_body) {
        walk_stmt(d.function.body, visit);
        std::function<void(Stmt&)> decls = [&](Stmt& s) {
          for (VarDecl& v : s.decls) reach_type(v.type);
          for (Stmt& c : s.body) decls(c);
        };
        decls(d.function.body);
      }
    }
  }
  std::vector<Decl> kept;
  for (size_t k = 0; k < m.decls.size(); ++k) {
    Decl& d = m.decls[k];
    if (d.kind == DeclKind::kPrecision || d.kind == DeclKind::kComment) {
      kept.push_back(std::move(d));
      continue;
    }
    if (d.kind == DeclKind::kVar) {
      // A declaration with several variables: keep only the reached ones.
      std::vector<VarDecl> vars;
      for (VarDecl& v : d.vars) {
        bool used = false;
        for (size_t j : by_name[v.name]) used |= keep.count(j) && j == k;
        if (used) vars.push_back(std::move(v));
      }
      if (vars.empty()) continue;
      d.vars = std::move(vars);
      kept.push_back(std::move(d));
      continue;
    }
    if (keep.count(k)) kept.push_back(std::move(d));
  }
  m.decls = std::move(kept);
}

// Every name declared or used, locals and parameters included: a name made for a new global
// must not be one that a local hides.
std::set<std::string> used_names(Module& m) {
  return all_names(m);
}

std::string unique_in(std::set<std::string>& used, const std::string& base) {
  return fresh_name(used, base);
}

std::string unique_name(Module& m, const std::string& base) {
  std::set<std::string> used = used_names(m);
  return unique_in(used, base);
}

void insert_globals(Module& m, std::vector<Decl> globals);

const StructDef* find_struct(const Module& m, const std::string& name) {
  for (const Decl& d : m.decls) {
    if (d.kind == DeclKind::kStruct && d.struct_def.name == name) return &d.struct_def;
  }
  return nullptr;
}

// Semantic "TEXCOORD" -> ("TEXCOORD", 0); "COLOR1" -> ("COLOR", 1).
std::pair<std::string, int> split_semantic(const std::string& s) {
  size_t k = s.size();
  while (k > 0 && std::isdigit(static_cast<unsigned char>(s[k - 1]))) --k;
  std::string stem = s.substr(0, k);
  int n = k < s.size() ? std::atoi(s.c_str() + k) : 0;
  if (stem.rfind("SV_", 0) == 0) stem = stem.substr(3);
  return {stem, n};
}

// Root variable of an l-value (a.b[1].xy -> a).
const Expr* root_var(const Expr& e) {
  const Expr* x = &e;
  while (x->kind == ExprKind::kMember || x->kind == ExprKind::kIndex ||
         x->kind == ExprKind::kMatrixElement) {
    x = &x->args[0];
  }
  return x->kind == ExprKind::kVar ? x : nullptr;
}

// The variables (by declaration) that the module writes: assigned, incremented, or passed to
// an out or inout parameter of any overload of the callee.
std::vector<VarDecl*> written_variables(Module& m) {
  std::unordered_map<const Expr*, VarDecl*> resolved;
  walk_resolved(m, [&](Expr& e, VarDecl* d) {
    if (d) resolved.emplace(&e, d);
    return true;
  });
  std::multimap<std::string, const Function*> functions;
  for (const Decl& d : m.decls) {
    if (d.kind == DeclKind::kFunction) functions.emplace(d.function.name, &d.function);
  }
  std::vector<VarDecl*> written;  // in the order first written, without repeats
  std::set<VarDecl*> seen;
  auto note_write = [&](const Expr& lhs) {
    const Expr* r = root_var(lhs);
    auto it = r ? resolved.find(r) : resolved.end();
    if (it != resolved.end() && seen.insert(it->second).second) written.push_back(it->second);
  };
  walk_module(m, [&](Expr& e) {
    if (e.kind == ExprKind::kAssign) note_write(e.args[0]);
    if (e.kind == ExprKind::kUnary &&
        (e.name.find("++") != std::string::npos || e.name.find("--") != std::string::npos)) {
      note_write(e.args[0]);
    }
    if (e.kind == ExprKind::kCall) {
      auto range = functions.equal_range(e.name);
      for (auto it = range.first; it != range.second; ++it) {
        const std::vector<VarDecl>& ps = it->second->params;
        for (size_t k = 0; k < e.args.size() && k < ps.size(); ++k) {
          if (ps[k].qual.storage == Storage::kOut || ps[k].qual.storage == Storage::kInOut)
            note_write(e.args[k]);
        }
      }
    }
  });
  return written;
}

class EntryToGlobals {
 public:
  EntryToGlobals(Module& m, bool int_varyings, std::vector<Diag>* diags)
      : m_(m), diags_(diags), int_varyings_(int_varyings) {}

  void run() {
    Function* f = find_function(m_, m_.entry);
    if (!f) fail({}, "entry function '" + m_.entry + "' not found");
    bool vs = m_.stage == StageKind::kVertex;
    Loc loc = f->loc;
    // The module's names, once: m_ changes only at the end (a walk per parameter made 20,000
    // out parameters take minutes); the names made here are added as they are made.
    used_ = used_names(m_);
    for (Decl& d : m_.decls) {
      for (VarDecl& v : d.vars) globals_.insert(v.name);
    }
    std::string callee = f->name == "main" ? unique_in(used_, "main_entry") : f->name;
    Stmt body;
    body.kind = StmtKind::kBlock;
    std::vector<Stmt> after;
    Expr call;
    call.kind = ExprKind::kCall;
    call.name = callee;
    call.type = f->return_type;
    call.loc = loc;
    std::set<VarDecl*> written;
    bool entry_called = false;
    for (VarDecl* v : written_variables(m_)) written.insert(v);
    walk_module(m_,
                [&](Expr& e) { entry_called |= e.kind == ExprKind::kCall && e.name == f->name; });
    std::set<const VarDecl*> unpassed;
    for (VarDecl& p : f->params) {
      Storage st = p.qual.storage;
      // An entry parameter without a semantic is a uniform (as fxc and cgc take it).
      bool has_sem = !p.semantic.empty();
      if (p.type.base == Base::kStruct) {
        const StructDef* sd = find_struct(m_, p.type.name);
        if (sd) {
          for (const VarDecl& mem : sd->members) has_sem |= !mem.semantic.empty();
        }
      }
      if (!has_sem && (st == Storage::kNone || st == Storage::kIn)) st = Storage::kUniform;
      if (st == Storage::kUniform) {
        // A uniform parameter becomes a global uniform; one the entry writes (Cg allows it)
        // is passed in, so that the writes stay local.
        add_global(p.name, p.type, Storage::kUniform, p.init.get());
        if (p.semantic.rfind("STATE.", 0) == 0 && !new_globals_.empty() &&
            new_globals_.back().vars[0].name == p.name) {
          new_globals_.back().vars[0].semantic = p.semantic;  // bound to the GL state later
          new_globals_.back().vars[0].loc = p.loc;
        }
        p.qual.storage = Storage::kNone;
        p.init.reset();
        p.semantic.clear();
        if (!entry_called && !written.count(&p)) {
          unpassed.insert(&p);  // the body reads the global of the same name
          continue;
        }
        call.args.push_back(var_ref(p.name, p.type));
        continue;
      }
      bool in = st == Storage::kNone || st == Storage::kIn || st == Storage::kInOut;
      bool out = st == Storage::kOut || st == Storage::kInOut;
      std::string local = unique_in(used_, p.name.empty() ? "arg" : p.name + "_");
      Expr init;
      body.body.push_back(local_decl(local, p.type));
      Expr ref = var_ref(local, p.type);
      try {
        if (in) read_interface(ref, p.semantic, p.type, vs, &body, p.qual.flat);
        if (out) write_interface(ref, p.semantic, p.type, vs, &after);
      } catch (const ParseError& e) {
        if (e.where().line != 0) throw;
        fail(p.loc, e.message() + " (parameter '" + p.name + "')");
      }
      call.args.push_back(ref);
      p.semantic.clear();
      if (p.qual.storage == Storage::kNone) p.qual.storage = Storage::kIn;
    }
    if (f->return_type.base != Base::kVoid) {
      std::string r = unique_in(used_, "result");
      body.body.push_back(local_decl(r, f->return_type, &call));
      write_interface(var_ref(r, f->return_type), f->return_semantic, f->return_type, vs, &body);
      f->return_semantic.clear();
    } else {
      body.body.push_back(expr_stmt(call));
    }
    for (Stmt& s : after) body.body.push_back(std::move(s));
    f->params.erase(std::remove_if(f->params.begin(), f->params.end(),
                                   [&](const VarDecl& p) { return unpassed.count(&p) != 0; }),
                    f->params.end());
    f->name = callee;
    // Struct members lose their semantics (GLSL has none); the structs stay as types.
    for (Decl& d : m_.decls) {
      if (d.kind == DeclKind::kStruct) {
        for (VarDecl& v : d.struct_def.members) v.semantic.clear();
      }
      for (VarDecl& v : d.vars) {
        if (v.semantic.rfind("STATE.", 0) != 0) v.semantic.clear();  // Cg state: bound later
      }
    }
    Decl main_decl;
    main_decl.kind = DeclKind::kFunction;
    main_decl.function.name = "main";
    main_decl.function.has_body = true;
    main_decl.function.body = std::move(body);
    main_decl.function.loc = loc;
    // Globals go before the functions that use them: insert new ones at the first function.
    insert_globals(m_, std::move(new_globals_));
    m_.decls.push_back(std::move(main_decl));
    m_.entry = "main";
  }

 private:
  void note(const std::string& message) {
    if (diags_) diags_->push_back({0, {}, message});
  }

  void add_global(const std::string& name, const Type& t, Storage st, const Expr* init,
                  bool flat = false) {
    if (declared_.count(name) || globals_.count(name)) return;
    declared_.insert(name);
    Decl d;
    d.kind = DeclKind::kVar;
    VarDecl v;
    v.name = name;
    v.type = t;
    v.qual.storage = st;
    v.qual.flat = flat;
    if (init) v.init = std::make_unique<Expr>(*init);
    d.vars.push_back(std::move(v));
    new_globals_.push_back(std::move(d));
  }

  // The expression that reads/writes the interface slot of a semantic.
  Expr slot(const std::string& semantic, const Type& t, bool vs, bool input, bool flat) {
    auto [stem, n] = split_semantic(semantic);
    Type v4 = vector(Base::kFloat, 4);
    bool integer = t.base == Base::kInt || t.base == Base::kUint || t.base == Base::kBool;
    // A matrix or array input (instancing: float4x4 world : TEXCOORD4) is one attribute of its
    // own type, not the built-in vec4 of its first register.
    bool whole = t.matrix || t.is_array();
    if (vs && input && !whole) {
      if (stem == "POSITION" && n == 0) return var_ref("gl_Vertex", v4);
      if (stem == "NORMAL" && n == 0) return var_ref("gl_Normal", vector(Base::kFloat, 3));
      if ((stem == "COLOR" || stem == "DIFFUSE") && n == 0) return var_ref("gl_Color", v4);
      if ((stem == "COLOR" && n == 1) || stem == "SPECULAR")
        return var_ref("gl_SecondaryColor", v4);
      if (stem == "TEXCOORD" && n <= 7) return var_ref("gl_MultiTexCoord" + std::to_string(n), v4);
      if (stem == "ATTR") {
        static const char* const kAttr[] = {"gl_Vertex", "", "gl_Normal", "gl_Color",
                                            "gl_SecondaryColor"};
        if (n < 5 && kAttr[n][0]) return var_ref(kAttr[n], n == 2 ? vector(Base::kFloat, 3) : v4);
        if (n >= 8 && n <= 15) return var_ref("gl_MultiTexCoord" + std::to_string(n - 8), v4);
      }
    }
    if (vs && input && (stem == "VERTEXID" || stem == "INSTANCEID")) {
      // SV_VertexID / SV_InstanceID (VERTEXID / INSTANCEID in Cg): what the draw counts.
      if (!int_varyings_)  // the GLSL 1.20 target
        fail({}, semantic + " has no GLSL 1.20 equivalent (gl_" +
                     (stem == "VERTEXID" ? "VertexID" : "InstanceID") +
                     " needs GLSL 1.30 or ES 3.00)");
      return var_ref(stem == "VERTEXID" ? "gl_VertexID" : "gl_InstanceID", scalar(Base::kInt));
    }
    if (vs && input) {
      if (semantic.empty()) fail({}, "vertex input without a semantic");
      std::string name = "a_" + semantic;
      Type at = integer ? vector(Base::kInt, 4) : v4;
      if (t.matrix || t.is_array()) at = t;
      if (t.is_scalar() && !integer) at = scalar(Base::kFloat);
      add_global(name, at, Storage::kIn, nullptr);
      return var_ref(name, at);
    }
    if (vs && !input) {
      if ((stem == "POSITION" || stem == "HPOS") && n == 0) return var_ref("gl_Position", v4);
      if (stem == "PSIZE") return var_ref("gl_PointSize", scalar(Base::kFloat));
    }
    if (!vs && input) {
      if (m_.dialect == Dialect::kHlsl && (stem == "VPOS" || stem == "POSITION")) {
        return window_position(/*d3d9=*/stem == "VPOS" && semantic.rfind("SV_", 0) != 0);
      }
      if (stem == "VPOS" || stem == "WPOS" || stem == "POSITION") {
        return var_ref("gl_FragCoord", v4);  // Cg's WPOS is OpenGL's window position
      }
      if (stem == "VFACE" || stem == "FACE") {
        Expr sel;
        sel.kind = ExprKind::kTernary;
        sel.type = scalar(Base::kFloat);
        sel.args.push_back(var_ref("gl_FrontFacing", scalar(Base::kBool)));
        sel.args.push_back(literal("1.0", Base::kFloat));
        sel.args.push_back(literal("-1.0", Base::kFloat));
        return sel;
      }
      if (stem == "ISFRONTFACE") return var_ref("gl_FrontFacing", scalar(Base::kBool));
    }
    if (!vs && !input) {
      if (stem == "COLOR" || stem == "TARGET") {
        if (n == 0) return var_ref("gl_FragColor", v4);
        Expr data = var_ref("gl_FragData", v4);
        data.type.array.push_back(8);
        return index(data, n);
      }
      if (stem == "DEPTH") return var_ref("gl_FragDepth", scalar(Base::kFloat));
      fail({}, "fragment output semantic '" + semantic + "' has no GLSL equivalent");
    }
    // A varying: one vec4 (or ivec4, flat) per semantic, so that stages converted apart
    // still match.
    std::string sem = semantic;
    if (stem == "COLOR" && sem == "COLOR") sem = "COLOR0";
    if (stem == "TEXCOORD" && sem == "TEXCOORD") sem = "TEXCOORD0";
    if (sem.empty()) fail({}, "varying without a semantic");
    std::string name = "v_" + sem;
    Type vt = integer && int_varyings_ ? vector(Base::kInt, 4) : v4;
    if (t.matrix || t.is_array() || t.base == Base::kStruct) vt = t;
    add_global(name, vt, input ? Storage::kIn : Storage::kOut, nullptr,
               (integer && int_varyings_) || flat);
    return var_ref(name, vt);
  }

  // Direct3D's pixel position from OpenGL's: y runs down from the top of the viewport
  // (X_ITE's x3d_Viewport, x y width height), and D3D9's VPOS is a pixel's corner, not its
  // centre (0, 0 for the first pixel; SV_Position has the .5). SV_Position.w is the clip w,
  // gl_FragCoord.w its inverse.
  Expr window_position(bool d3d9) {
    Type v4 = vector(Base::kFloat, 4), f = scalar(Base::kFloat);
    Type iv4 = vector(Base::kInt, 4);
    Expr frag = var_ref("gl_FragCoord", v4);
    auto comp = [&](const Expr& v, const char* c) {
      Expr x = swizzle(v, c);
      return x;
    };
    auto bin = [&](const char* op, Expr a, Expr b) {
      Expr x;
      x.kind = ExprKind::kBinary;
      x.name = op;
      x.type = a.type.is_scalar() ? b.type : a.type;
      x.args.push_back(std::move(a));
      x.args.push_back(std::move(b));
      return x;
    };
    add_global("x3d_Viewport", iv4, Storage::kUniform, nullptr);
    Expr viewport = var_ref("x3d_Viewport", iv4);
    Expr top;
    top.kind = ExprKind::kConstruct;
    top.type = f;
    top.args.push_back(bin("+", comp(viewport, "y"), comp(viewport, "w")));
    top.args.back().type = scalar(Base::kInt);
    Expr x = comp(frag, "x");
    Expr y = bin("-", std::move(top), comp(frag, "y"));
    if (d3d9) {
      x = bin("-", std::move(x), literal("0.5", Base::kFloat));
      y = bin("-", std::move(y), literal("0.5", Base::kFloat));
    }
    Expr out;
    out.kind = ExprKind::kConstruct;
    out.type = v4;
    out.args.push_back(std::move(x));
    out.args.push_back(std::move(y));
    out.args.push_back(comp(frag, "z"));
    out.args.push_back(bin("/", literal("1.0", Base::kFloat), comp(frag, "w")));
    return out;
  }

  // The semantics of a struct's members: their own, or where the struct has one (Inner d :
  // TEXCOORD0;) the registers from it on, one per member (an array or a matrix takes one per
  // element or row), as fxc counts them.
  std::vector<std::string> member_semantics(const StructDef& s, const std::string& semantic) {
    std::vector<std::string> out;
    auto [stem, n] = split_semantic(semantic);
    if (semantic.rfind("SV_", 0) == 0) stem = "SV_" + stem;
    int next = n;
    for (const VarDecl& mem : s.members) {
      if (!mem.semantic.empty() || semantic.empty()) {
        out.push_back(mem.semantic);
        continue;
      }
      out.push_back(stem + std::to_string(next));
      int used = mem.type.is_array() ? mem.type.array[0] : mem.type.matrix ? mem.type.rows : 1;
      if (mem.type.base == Base::kStruct) {
        const StructDef* inner = find_struct(m_, mem.type.name);
        used = inner ? static_cast<int>(inner->members.size()) : 1;
      }
      next += std::max(used, 1);
    }
    return out;
  }

  void warn(Loc loc, const std::string& message) {
    if (diags_) diags_->push_back({1, loc, message});
  }

  void read_interface(const Expr& target, const std::string& semantic, const Type& t, bool vs,
                      Stmt* body, bool flat) {
    if (t.base == Base::kStruct) {
      const StructDef* s = find_struct(m_, t.name);
      if (!s) fail({}, "unknown struct '" + t.name + "'");
      std::vector<std::string> sems = member_semantics(*s, semantic);
      for (size_t k = 0; k < s->members.size(); ++k) {
        const VarDecl& mem = s->members[k];
        const std::string& sem = sems[k];
        Expr field = member(target, mem.name, mem.type);
        if (mem.type.base == Base::kStruct) {
          read_interface(field, sem, mem.type, vs, body, flat);
          continue;
        }
        if (sem.empty()) {
          // A member without a semantic (which other HLSL compilers let pass): nothing feeds
          // it, so it reads zero.
          warn(mem.loc, "'" + mem.name + "' of '" + t.name + "' has no semantic; it reads 0");
          if (mem.type.is_numeric() && !mem.type.is_array()) {
            Expr zero = literal(mem.type.is_integer() ? "0" : "0.0",
                                mem.type.is_integer() ? Base::kInt : Base::kFloat);
            Expr value;
            value.kind = mem.type.matrix ? ExprKind::kCast : ExprKind::kConstruct;
            value.type = mem.type;
            value.args.push_back(std::move(zero));
            if (mem.type.is_scalar()) {
              Expr inner = std::move(value.args[0]);  // not straight into its own parent, whose
              value = std::move(inner);               // args die mid-move (ASan: use after free)
            }
            body->body.push_back(expr_stmt(assign(field, std::move(value))));
          }
          continue;
        }
        if (mem.type.is_array()) {
          auto [stem, n] = split_semantic(sem);
          expanded_array(mem.type.array[0], "an input array", mem.loc);
          for (int k = 0; k < mem.type.array[0]; ++k) {
            Expr el = index(field, k);
            body->body.push_back(expr_stmt(assign(
                el, convert(slot(stem + std::to_string(n + k), el.type, vs, true, mem.qual.flat),
                            el.type))));
          }
          continue;
        }
        body->body.push_back(expr_stmt(assign(
            field, convert(slot(sem, mem.type, vs, true, mem.qual.flat || flat), mem.type))));
      }
      return;
    }
    if (t.is_array()) {
      auto [stem, n] = split_semantic(semantic);
      expanded_array(t.array[0], "an input array");
      for (int k = 0; k < t.array[0]; ++k) {
        Expr el = index(target, k);
        body->body.push_back(expr_stmt(assign(
            el, convert(slot(stem + std::to_string(n + k), el.type, vs, true, flat), el.type))));
      }
      return;
    }
    body->body.push_back(expr_stmt(assign(target, convert(slot(semantic, t, vs, true, flat), t))));
  }

  void write_interface(const Expr& source, const std::string& semantic, const Type& t, bool vs,
                       std::vector<Stmt>* out) {
    if (t.base == Base::kStruct) {
      const StructDef* s = find_struct(m_, t.name);
      if (!s) fail({}, "unknown struct '" + t.name + "'");
      std::vector<std::string> sems = member_semantics(*s, semantic);
      for (size_t k = 0; k < s->members.size(); ++k) {
        const VarDecl& mem = s->members[k];
        const std::string& sem = sems[k];
        Expr field = member(source, mem.name, mem.type);
        if (mem.type.base == Base::kStruct) {
          write_interface(field, sem, mem.type, vs, out);
          continue;
        }
        if (sem.empty()) {
          warn(mem.loc, "'" + mem.name + "' of '" + t.name + "' has no semantic; it is not output");
          continue;
        }
        if (mem.type.is_array()) {
          auto [stem, n] = split_semantic(sem);
          expanded_array(mem.type.array[0], "an output array", mem.loc);
          for (int k = 0; k < mem.type.array[0]; ++k) {
            Expr el = index(field, k);
            Expr dst = slot(stem + std::to_string(n + k), el.type, vs, false, mem.qual.flat);
            Type dt = dst.type;
            out->push_back(expr_stmt(assign(dst, convert(el, dt))));
          }
          continue;
        }
        Expr dst = slot(sem, mem.type, vs, false, mem.qual.flat);
        Type dt = dst.type;
        out->push_back(expr_stmt(assign(dst, convert(field, dt))));
      }
      return;
    }
    if (semantic.empty()) fail({}, "output without a semantic");
    if (t.is_array()) {  // out float4 oColor[2] : COLOR0 -> COLOR0, COLOR1
      auto [stem, n] = split_semantic(semantic);
      expanded_array(t.array[0], "an output array");
      for (int k = 0; k < t.array[0]; ++k) {
        write_interface(index(source, k), stem + std::to_string(n + k), element_type(t), vs, out);
      }
      return;
    }
    Expr dst = slot(semantic, t, vs, false, false);
    Type dt = dst.type;
    out->push_back(expr_stmt(assign(dst, convert(source, dt))));
  }

  void write_interface(const Expr& source, const std::string& semantic, const Type& t, bool vs,
                       Stmt* block) {
    std::vector<Stmt> tmp;
    write_interface(source, semantic, t, vs, &tmp);
    for (Stmt& st : tmp) block->body.push_back(std::move(st));
  }

  Module& m_;
  std::vector<Diag>* diags_;
  std::vector<Decl> new_globals_;
  std::set<std::string> declared_;
  std::set<std::string> used_;     // names in the module and made here (unique_in)
  std::set<std::string> globals_;  // the module's globals when run() began
  bool int_varyings_ = true;
};

}  // namespace

void select_entry(Module& m, const std::string& requested, bool drop_unreached) {
  if (m.dialect == Dialect::kGlsl) {
    m.entry = "main";
    if (!find_function(m, "main")) fail({}, "no main() function");
    return;
  }
  std::string entry = requested;
  if (entry.empty()) {
    if (find_function(m, "main")) {
      entry = "main";
    } else {
      std::set<std::string> called;
      walk_module(m, [&](Expr& e) {
        if (e.kind == ExprKind::kCall) called.insert(e.name);
      });
      bool vs = m.stage == StageKind::kVertex;
      int best = -1000;
      for (Decl& d : m.decls) {
        if (d.kind != DeclKind::kFunction || !d.function.has_body) continue;
        const Function& f = d.function;
        if (called.count(f.name)) continue;
        int score = has_semantics(m, f) ? 10 : 0;
        std::set<std::string> outs = output_semantics(m, f);
        bool pos = outs.count("POSITION") || outs.count("SV_POSITION") || outs.count("POSITION0");
        bool color = false;
        for (const std::string& s : outs) {
          color |= s.rfind("COLOR", 0) == 0 || s.rfind("SV_TARGET", 0) == 0 || s == "DEPTH";
        }
        if (vs && pos) score += 20;
        if (!vs && color && !pos) score += 20;
        if (!vs && pos) score -= 15;
        std::string n = lower(f.name);
        bool vname = n.find("vs") != std::string::npos || n.find("vert") != std::string::npos ||
                     n.find("vp") != std::string::npos;
        bool pname = n.find("ps") != std::string::npos || n.find("frag") != std::string::npos ||
                     n.find("pixel") != std::string::npos || n.find("fp") != std::string::npos;
        if (vs ? vname : pname) score += 5;
        if (vs ? pname : vname) score -= 5;
        if (score > best) best = score, entry = f.name;
      }
    }
  }
  if (entry.empty() || !find_function(m, entry)) {
    fail({}, entry.empty() ? "no entry function found (give one with --entry)"
                           : "entry function '" + entry + "' not found");
  }
  m.entry = entry;
  if (drop_unreached) prune(m, entry);
}

void rename_gl_prefixed(Module& m) {
  std::map<std::string, std::set<VarDecl*>> by_name;
  std::function<void(Stmt&)> locals = [&](Stmt& s) {
    for (VarDecl& v : s.decls) {
      if (v.name.rfind("gl_", 0) == 0) by_name[v.name].insert(&v);
    }
    for (Stmt& c : s.body) locals(c);
  };
  for (Decl& d : m.decls) {
    for (VarDecl& v : d.vars) {
      // A global named as GLSL's state (uniform float4x4 gl_ModelViewMatrix, as GLSL written
      // for Cg declares it) means that state and keeps its name.
      Type builtin;
      if (v.name.rfind("gl_", 0) == 0 && !glsl_builtin_variable(v.name, m.stage, &builtin))
        by_name[v.name].insert(&v);
    }
    if (d.kind != DeclKind::kFunction) continue;
    for (VarDecl& p : d.function.params) {
      if (p.name.rfind("gl_", 0) == 0) by_name[p.name].insert(&p);
    }
    if (d.function.has_body) locals(d.function.body);
  }
  if (by_name.empty()) return;
  std::set<std::string> used = used_names(m);
  for (auto& [name, decls] : by_name) {
    rename_declared(m, decls, unique_in(used, "gl" + name.substr(3)));
  }
}

void entry_to_globals(Module& m, bool int_varyings, std::vector<Diag>* diags) {
  EntryToGlobals pass(m, int_varyings, diags);
  pass.run();
}

namespace {

VarDecl* find_global(Module& m, const std::string& name) {
  for (Decl& d : m.decls) {
    for (VarDecl& v : d.vars) {
      if (v.name == name) return &v;
    }
  }
  return nullptr;
}

void rename_refs(Module& m, const std::string& from, const std::string& to) {
  walk_module(m, [&](Expr& e) {
    if (e.kind == ExprKind::kVar && e.name == from) e.name = to;
  });
}

Function* main_function(Module& m) {
  return find_function(m, "main");
}

void insert_globals(Module& m, std::vector<Decl> globals) {
  size_t first_fn = 0;
  while (first_fn < m.decls.size() && m.decls[first_fn].kind != DeclKind::kFunction) ++first_fn;
  // A global of a struct type declared after the first function (Cg: helper functions, then
  // struct Light, then the entry with "uniform Light lights[2]") goes right after its struct.
  std::vector<Decl> late;
  std::vector<size_t> late_at;
  for (size_t k = 0; k < globals.size();) {
    const Decl& g = globals[k];
    size_t at = 0;
    if (g.kind == DeclKind::kVar && !g.vars.empty() && g.vars[0].type.base == Base::kStruct) {
      for (size_t j = first_fn; j < m.decls.size(); ++j) {
        if (m.decls[j].kind == DeclKind::kStruct &&
            m.decls[j].struct_def.name == g.vars[0].type.name) {
          at = j + 1;
        }
      }
    }
    if (at > first_fn) {
      late.push_back(std::move(globals[k]));
      late_at.push_back(at);
      globals.erase(globals.begin() + static_cast<long>(k));
    } else {
      ++k;
    }
  }
  std::vector<size_t> order(late.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  // The furthest first, so that an insertion never moves a place still to fill.
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return late_at[a] > late_at[b]; });
  for (size_t k : order) {
    m.decls.insert(m.decls.begin() + static_cast<long>(late_at[k]), std::move(late[k]));
  }
  m.decls.insert(m.decls.begin() + static_cast<long>(first_fn),
                 std::make_move_iterator(globals.begin()), std::make_move_iterator(globals.end()));
}

Decl global_decl(const std::string& name, const Type& t, Storage st, bool flat = false) {
  Decl d;
  d.kind = DeclKind::kVar;
  VarDecl v;
  v.name = name;
  v.type = t;
  v.qual.storage = st;
  v.qual.flat = flat;
  d.vars.push_back(std::move(v));
  return d;
}

// X_ITE's names and the types it gives them.
bool x3d_type(const std::string& name, Type* t, Storage* st) {
  Type m4 = matrix(Base::kFloat, 4, 4);
  static const std::map<std::string, std::pair<Type, Storage>> kNames = {
      {"x3d_ModelViewMatrix", {matrix(Base::kFloat, 4, 4), Storage::kUniform}},
      {"x3d_ProjectionMatrix", {matrix(Base::kFloat, 4, 4), Storage::kUniform}},
      {"x3d_NormalMatrix", {matrix(Base::kFloat, 3, 3), Storage::kUniform}},
      {"x3d_CameraSpaceMatrix", {matrix(Base::kFloat, 4, 4), Storage::kUniform}},
      {"x3d_Vertex", {vector(Base::kFloat, 4), Storage::kIn}},
      {"x3d_Normal", {vector(Base::kFloat, 3), Storage::kIn}},
      {"x3d_Color", {vector(Base::kFloat, 4), Storage::kIn}},
      {"x3d_FogDepth", {scalar(Base::kFloat), Storage::kIn}},
      {"x3d_NormalScale", {scalar(Base::kFloat), Storage::kUniform}},
      {"x3d_Viewport", {vector(Base::kInt, 4), Storage::kUniform}},
  };
  (void)m4;
  auto it = kNames.find(name);
  if (it != kNames.end()) {
    *t = it->second.first;
    *st = it->second.second;
    return true;
  }
  if (name.rfind("x3d_TexCoord", 0) == 0 && name.size() == 13 &&
      std::isdigit(static_cast<unsigned char>(name[12]))) {
    *t = vector(Base::kFloat, 4);
    *st = Storage::kIn;
    return true;
  }
  if (name == "x3d_TextureMatrix") {
    *t = matrix(Base::kFloat, 4, 4);
    t->array.push_back(8);
    *st = Storage::kUniform;
    return true;
  }
  return false;
}

// Declares x3d_ names that the module uses but does not declare.
void declare_x3d(Module& m, bool vertex) {
  std::set<std::string> used;
  walk_resolved(m, [&](Expr& e, VarDecl* d) {
    // Names that nothing declares (a local vec4 x3d_Color is the shader's own).
    if (e.kind == ExprKind::kVar && !d && e.name.rfind("x3d_", 0) == 0) used.insert(e.name);
    return true;
  });
  std::vector<Decl> globals;
  for (const std::string& n : used) {
    if (find_global(m, n)) continue;
    Type t;
    Storage st;
    if (!x3d_type(n, &t, &st)) continue;
    if (st == Storage::kIn && !vertex) continue;
    globals.push_back(global_decl(n, t, st));
  }
  insert_globals(m, std::move(globals));
}

}  // namespace

void copy_written_uniforms(Module& m, const std::string& entry, std::vector<Diag>* diags) {
  // Uniforms the shader writes to (Cg and old HLSL allow it) get a private copy. What is
  // written and what reads the copy goes by declaration: a parameter or local that shares a
  // uniform's name is neither the uniform nor its copy. One walk resolves every name, one
  // finds the writes, one renames (a search and a walk per write or uniform was quadratic).
  std::set<VarDecl*> uniforms;
  for (Decl& d : m.decls) {
    for (VarDecl& v : d.vars) {
      if (v.qual.storage == Storage::kUniform) uniforms.insert(&v);
    }
  }
  std::vector<VarDecl*> written;
  for (VarDecl* v : written_variables(m)) {
    if (uniforms.count(v)) written.push_back(v);
  }
  if (written.empty()) return;
  Function* main_fn = find_function(m, entry);
  std::set<std::string> used = used_names(m);
  std::unordered_map<VarDecl*, std::string> copy_of;
  std::vector<Decl> copies;
  std::vector<Stmt> inits;  // at the top of main, by name
  std::sort(written.begin(), written.end(),
            [&](VarDecl* a, VarDecl* b) { return a->name < b->name; });
  for (VarDecl* g : written) {
    // name_copy, not name_: a back end gives a uniform whose name it reserves (input,
    // sample) a "_", and the copy must not take that name.
    std::string copy = unique_in(used, g->name + "_copy");
    copy_of[g] = copy;
    copies.push_back(global_decl(copy, g->type, Storage::kStatic));
    inits.push_back(expr_stmt(assign(var_ref(copy, g->type), var_ref(g->name, g->type))));
    if (diags)
      diags->push_back(
          {1, g->loc, "uniform '" + g->name + "' is written; the shader uses a private copy"});
  }
  walk_resolved(m, [&](Expr& e, VarDecl* d) {
    auto it = d ? copy_of.find(d) : copy_of.end();
    if (it != copy_of.end()) e.name = it->second;
    return true;
  });
  // A global's initialiser runs before anything writes: it reads the uniform itself (the copy
  // is set at the start of main, after the initialisers that move there).
  std::unordered_map<std::string, std::string> uniform_of;
  for (auto& [g, copy] : copy_of) uniform_of[copy] = g->name;
  for (Decl& d : m.decls) {
    for (VarDecl& v : d.vars) {
      if (!v.init) continue;
      walk_expr(*v.init, [&](Expr& e) {
        auto it = e.kind == ExprKind::kVar ? uniform_of.find(e.name) : uniform_of.end();
        if (it != uniform_of.end()) e.name = it->second;
      });
    }
  }
  if (main_fn) {
    std::vector<Stmt>& body = main_fn->body.body;
    body.insert(body.begin(), std::make_move_iterator(inits.begin()),
                std::make_move_iterator(inits.end()));
  }
  insert_globals(m, std::move(copies));
}

void bind_uniforms(Module& m, const std::vector<std::pair<std::string, std::string>>& table,
                   std::vector<Diag>* diags) {
  copy_written_uniforms(m, "main", diags);
  // One index of the globals and one walk of the module for all the bindings (a walk and a
  // search per binding made 30,000 Cg glstate uses take minutes). The first of two bindings
  // of one name wins; a bound expression is put in as it is, not walked again.
  std::unordered_map<std::string, VarDecl*> globals;
  for (Decl& d : m.decls) {
    for (VarDecl& v : d.vars) globals.emplace(v.name, &v);
  }
  // By declaration: a parameter or local named like a bound uniform (a helper's own
  // float4x4 worldViewProj) keeps its name and meaning.
  std::unordered_map<const VarDecl*, Expr> bound_to;
  std::unordered_map<VarDecl*, std::string> renamed;
  std::vector<std::string> new_names;  // in the table's order
  std::unordered_set<const VarDecl*> dropped;
  for (const auto& binding : table) {
    const std::string& name = binding.first;
    const std::string& text = binding.second;
    auto found = globals.find(name);
    VarDecl* g = found == globals.end() ? nullptr : found->second;
    if (!g || g->qual.storage != Storage::kUniform || bound_to.count(g)) continue;
    Expr bound;
    try {
      bound = front::parse_glsl_expression(text);
    } catch (const ParseError& e) {
      fail(g->loc, "binding '" + name + "=" + text + "': " + e.what());
    }
    if (bound.kind == ExprKind::kVar && bound.name.rfind("gl_", 0) != 0) {
      // A plain rename: keep the declaration under the new name.
      if (!globals.count(bound.name)) {
        renamed[g] = bound.name;
        new_names.push_back(bound.name);
        g->init.reset();
        globals.erase(found);
        globals.emplace(bound.name, g);
      }
      continue;
    }
    // Only bind where the types agree: the table knows its types, a user's expression is
    // taken to have the uniform's.
    static const std::map<std::string, std::string> kTypes = {
        {"gl_ModelViewProjectionMatrix", "float4x4"},
        {"gl_ModelViewMatrix", "float4x4"},
        {"gl_ProjectionMatrix", "float4x4"},
        {"mat4(gl_NormalMatrix)", "float4x4"},
        {"gl_NormalMatrix", "float3x3"},
        {"vec3(0.0)", "float3"},
        {"vec4(0.0, 0.0, 0.0, 1.0)", "float4"},
        {"transpose(gl_ModelViewMatrix)", "float4x4"}};
    auto known = kTypes.find(text);
    if (known != kTypes.end()) {
      Type t = g->type;
      t.base = t.base == Base::kHalf || t.base == Base::kFixed ? Base::kFloat : t.base;
      if (neutral_name(t) != known->second || t.is_array()) {
        if (diags)
          diags->push_back({0, g->loc, "uniform '" + name + "' not bound: its type differs"});
        continue;
      }
    }
    bound_to.emplace(g, std::move(bound));
    dropped.insert(g);
    globals.erase(found);  // a later binding of the name finds no uniform, as once dropped
  }
  if (!renamed.empty()) {
    // The new names are globals' now: locals that would hide them take others.
    std::set<std::string> used = used_names(m);
    for (const std::string& to : new_names) free_for_global(m, to, &used);
  }
  if (!bound_to.empty() || !renamed.empty()) {
    walk_resolved(m, [&](Expr& e, VarDecl* d) {
      if (!d) return true;
      auto b = bound_to.find(d);
      if (b != bound_to.end()) {
        e = b->second;
        return false;  // not walked again
      }
      auto r = renamed.find(d);
      if (r != renamed.end()) e.name = r->second;
      return true;
    });
    for (auto& [g, to] : renamed) g->name = to;
    // Drop the declarations.
    std::vector<Decl> kept;
    kept.reserve(m.decls.size());
    for (Decl& d : m.decls) {
      size_t before = d.vars.size();
      std::vector<VarDecl> vars;
      vars.reserve(before);
      for (VarDecl& v : d.vars) {
        if (!dropped.count(&v)) vars.push_back(std::move(v));
      }
      d.vars = std::move(vars);
      if (d.vars.empty() && before > 0 && d.kind == DeclKind::kVar) continue;
      kept.push_back(std::move(d));
    }
    m.decls = std::move(kept);
  }
  declare_x3d(m, m.stage == StageKind::kVertex);
}

namespace {

struct EsName {
  const char* from;
  const char* to;
  Storage storage;  // kUniform / kIn / kOut / kStatic (a private global)
};

void rename_state_structs(Module& m) {
  auto fix = [](Type& t) {
    if (t.base == Base::kStruct && t.name.rfind("gl_", 0) == 0 &&
        t.name != "gl_DepthRangeParameters") {
      t.name = "slc_" + t.name.substr(3);
    }
  };
  walk_module(m, [&](Expr& e) { fix(e.type); });
  for (Decl& d : m.decls) {
    for (VarDecl& v : d.vars) fix(v.type);
    if (d.kind == DeclKind::kStruct) {
      Type named;
      named.base = Base::kStruct;
      named.name = d.struct_def.name;
      fix(named);
      d.struct_def.name = named.name;
      for (VarDecl& v : d.struct_def.members) fix(v.type);
    }
    if (d.kind == DeclKind::kFunction) {
      fix(d.function.return_type);
      for (VarDecl& p : d.function.params) fix(p.type);
      std::function<void(Stmt&)> locals = [&](Stmt& s) {
        for (VarDecl& v : s.decls) fix(v.type);
        for (Stmt& c : s.body) locals(c);
      };
      locals(d.function.body);
    }
  }
}

}  // namespace

namespace {

// gl_FragData[i] = x with a variable i (MRT loops): GLSL ES 3.00 indexes fragment outputs only
// with constants, so the store becomes if (i == 0) gl_FragData[0] = x; else if ... (the
// gl_MaxDrawBuffers of 4).
void constant_fragdata_stores(Stmt& s) {
  for (Stmt& c : s.body) constant_fragdata_stores(c);
  if (s.kind != StmtKind::kExpr || s.expr.kind != ExprKind::kAssign) return;
  const Expr& lhs = s.expr.args[0];
  if (lhs.kind != ExprKind::kIndex || lhs.args[0].kind != ExprKind::kVar ||
      lhs.args[0].name != "gl_FragData" || lhs.args[1].kind == ExprKind::kLiteral) {
    return;
  }
  Expr idx = lhs.args[1];
  Stmt chain;
  for (int k = 3; k >= 0; --k) {
    Stmt store = s;
    store.expr.args[0].args[1] = literal(std::to_string(k), Base::kInt);
    if (k == 3) {
      chain = std::move(store);
      continue;
    }
    Expr cond;
    cond.kind = ExprKind::kBinary;
    cond.name = "==";
    cond.type = scalar(Base::kBool);
    cond.loc = s.loc;
    cond.args.push_back(idx);
    cond.args.push_back(literal(std::to_string(k), Base::kInt));
    Stmt branch;
    branch.kind = StmtKind::kIf;
    branch.loc = s.loc;
    branch.expr = std::move(cond);
    branch.has_expr = true;
    branch.body.push_back(std::move(store));
    branch.body.push_back(std::move(chain));
    chain = std::move(branch);
  }
  s = std::move(chain);
}

}  // namespace

void legacy_to_es(Module& m, std::vector<Diag>* diags) {
  bool vs = m.stage == StageKind::kVertex;
  if (!vs) {
    for (Decl& d : m.decls) {
      if (d.kind == DeclKind::kFunction && d.function.has_body) {
        constant_fragdata_stores(d.function.body);
      }
    }
  }
  std::map<std::string, int> fragdata_location_;
  std::map<std::string, std::pair<Type, Storage>> declare;  // new globals
  std::set<std::string> state_structs;
  // gl_TexCoord and gl_FragData: separate varyings when every index is a constant.
  bool texcoord_dynamic = false, fragdata_dynamic = false, uses_fragcolor = false;
  walk_module(m, [&](Expr& e) {
    if (e.kind == ExprKind::kIndex && e.args[0].kind == ExprKind::kVar &&
        e.args[1].kind != ExprKind::kLiteral) {
      if (e.args[0].name == "gl_TexCoord") texcoord_dynamic = true;
      if (e.args[0].name == "gl_FragData") fragdata_dynamic = true;
    }
    if (e.kind == ExprKind::kVar && e.name == "gl_FragColor") uses_fragcolor = true;
  });
  std::string frag_color = "fragColor";
  if (find_global(m, frag_color)) frag_color = unique_name(m, "fragColor");
  Type v4 = vector(Base::kFloat, 4), f1 = scalar(Base::kFloat);
  std::function<void(Expr&)> visit = [&](Expr& e) {
    if (e.kind == ExprKind::kIndex && e.args[0].kind == ExprKind::kVar &&
        e.args[1].kind == ExprKind::kLiteral) {
      const std::string& n = e.args[0].name;
      int k = std::atoi(e.args[1].name.c_str());
      if (n == "gl_TexCoord" && !texcoord_dynamic) {
        std::string name = "v_TEXCOORD" + std::to_string(k);
        declare[name] = {v4, vs ? Storage::kOut : Storage::kIn};
        e = var_ref(name, v4);
        return;
      }
      if (n == "gl_FragData" && !fragdata_dynamic) {
        std::string name = k == 0 && !uses_fragcolor ? frag_color : "fragData" + std::to_string(k);
        declare[name] = {v4, Storage::kOut};
        if (k > 0) declare[name].second = Storage::kOut;
        e = var_ref(name, v4);
        e.type = v4;
        fragdata_location_[name] = k;
        return;
      }
    }
    if (e.kind != ExprKind::kVar || e.name.rfind("gl_", 0) != 0) return;
    std::string n = e.name;
    auto use = [&](const std::string& name, const Type& t, Storage st) {
      declare[name] = {t, st};
      Expr r = var_ref(name, t);
      return r;
    };
    auto builtin = [&](const char* f, Expr a) {
      Expr b;
      b.kind = ExprKind::kBuiltin;
      b.name = f;
      b.type = a.type;
      b.args.push_back(std::move(a));
      return b;
    };
    Type m4 = matrix(Base::kFloat, 4, 4);
    static const std::map<std::string, std::string> kMatrices = {
        {"gl_ModelViewMatrix", "x3d_ModelViewMatrix"},
        {"gl_ProjectionMatrix", "x3d_ProjectionMatrix"}};
    for (const char* suffix : {"InverseTranspose", "Inverse", "Transpose", ""}) {
      std::string s = suffix;
      for (const char* base :
           {"gl_ModelViewMatrix", "gl_ProjectionMatrix", "gl_ModelViewProjectionMatrix"}) {
        if (n != base + s) continue;
        Expr x;
        if (std::string(base) == "gl_ModelViewProjectionMatrix") {
          x.kind = ExprKind::kBuiltin;
          x.name = "mul";
          x.type = m4;
          x.args.push_back(use("x3d_ProjectionMatrix", m4, Storage::kUniform));
          x.args.push_back(use("x3d_ModelViewMatrix", m4, Storage::kUniform));
        } else {
          x = use(kMatrices.at(base), m4, Storage::kUniform);
        }
        if (s == "Inverse" || s == "InverseTranspose") x = builtin("inverse", std::move(x));
        if (s == "Transpose" || s == "InverseTranspose") x = builtin("transpose", std::move(x));
        e = std::move(x);
        return;
      }
    }
    if (n == "gl_NormalMatrix")
      return void(e = use("x3d_NormalMatrix", matrix(Base::kFloat, 3, 3), Storage::kUniform));
    if (n.rfind("gl_TextureMatrix", 0) == 0) {
      Type t = m4;
      t.array.push_back(8);
      return void(e = use("x3d_" + n.substr(3), t, Storage::kUniform));
    }
    if (vs) {
      if (n == "gl_Vertex") return void(e = use("x3d_Vertex", v4, Storage::kIn));
      if (n == "gl_Normal")
        return void(e = use("x3d_Normal", vector(Base::kFloat, 3), Storage::kIn));
      if (n == "gl_Color") return void(e = use("x3d_Color", v4, Storage::kIn));
      if (n == "gl_SecondaryColor") return void(e = use("x3d_SecondaryColor", v4, Storage::kIn));
      if (n == "gl_FogCoord") return void(e = use("x3d_FogDepth", f1, Storage::kIn));
      if (n.rfind("gl_MultiTexCoord", 0) == 0)
        return void(e = use("x3d_TexCoord" + n.substr(16), v4, Storage::kIn));
      if (n == "gl_FrontColor") return void(e = use("v_COLOR0", v4, Storage::kOut));
      if (n == "gl_FrontSecondaryColor") return void(e = use("v_COLOR1", v4, Storage::kOut));
      if (n == "gl_BackColor" || n == "gl_BackSecondaryColor" || n == "gl_ClipVertex") {
        return void(e = use("slc_" + n.substr(3), v4, Storage::kStatic));
      }
      if (n == "gl_FogFragCoord") return void(e = use("v_FogFragCoord", f1, Storage::kOut));
      if (n == "gl_TexCoord") {
        Type t = v4;
        t.array.push_back(8);
        return void(e = use("v_TexCoord", t, Storage::kOut));
      }
    } else {
      if (n == "gl_Color") return void(e = use("v_COLOR0", v4, Storage::kIn));
      if (n == "gl_SecondaryColor") return void(e = use("v_COLOR1", v4, Storage::kIn));
      if (n == "gl_FogFragCoord") return void(e = use("v_FogFragCoord", f1, Storage::kIn));
      if (n == "gl_TexCoord") {
        Type t = v4;
        t.array.push_back(8);
        return void(e = use("v_TexCoord", t, Storage::kIn));
      }
      if (n == "gl_FragColor") return void(e = use(frag_color, v4, Storage::kOut));
      if (n == "gl_FragData") {
        Type t = v4;
        t.array.push_back(4);
        return void(e = use("fragData", t, Storage::kOut));
      }
    }
    static const std::map<std::string, int> kConstants = {{"gl_MaxLights", 8},
                                                          {"gl_MaxTextureCoords", 8},
                                                          {"gl_MaxTextureUnits", 8},
                                                          {"gl_MaxClipPlanes", 6},
                                                          {"gl_MaxDrawBuffers", 4}};
    auto c = kConstants.find(n);
    if (c != kConstants.end()) return void(e = literal(std::to_string(c->second), Base::kInt));
    if (n == "gl_NormalScale") return void(e = use("x3d_NormalScale", f1, Storage::kUniform));
    Type t;
    if (n != "gl_DepthRange" && glsl_builtin_variable(n, m.stage, &t) &&
        (t.base == Base::kStruct || t.is_array())) {
      // The fixed-function state: declared uniforms with the same layout.
      if (t.base == Base::kStruct) state_structs.insert(t.name);
      e = use("slc_" + n.substr(3), t, Storage::kUniform);
      return;
    }
  };
  {
    // The globals put in for the built-ins are seen from every function: a parameter or local
    // of one of their names (main's own vec4 fragColor, a helper's vec4 x3d_Color) would hide
    // them. A dry run finds the names; those locals take others first.
    Module dry = m;
    walk_module(dry, visit);
    std::set<std::string> used = used_names(m);
    for (auto& [name, ts] : declare) free_for_global(m, name, &used);
    declare.clear();
    fragdata_location_.clear();
    state_structs.clear();
  }
  walk_module(m, visit);
  // Declare the state structs used (and the ones they contain: none nest).
  std::vector<Decl> globals;
  for (const StructDef& s : glsl_state_structs()) {
    if (!state_structs.count(s.name)) continue;
    Decl d;
    d.kind = DeclKind::kStruct;
    d.struct_def = s;
    globals.push_back(std::move(d));
  }
  for (auto& [name, ts] : declare) {
    if (find_global(m, name)) continue;
    Decl d = global_decl(name, ts.first, ts.second);
    auto loc = fragdata_location_.find(name);
    if (loc != fragdata_location_.end() && (loc->second > 0 || name != frag_color)) {
      d.vars[0].qual.location = loc->second;
    }
    globals.push_back(std::move(d));
  }
  fragdata_location_.clear();
  insert_globals(m, std::move(globals));
  rename_state_structs(m);
  declare_x3d(m, vs);
  (void)diags;
}

namespace {

struct Slot {
  std::string global;  // the GLSL-side name (a gl_ built-in or a declared global)
  std::string local;   // the static global the body uses
  Type type;
  bool input = true;
  std::string semantic;
  int element = -1;  // gl_TexCoord[k] / gl_FragData[k]
  bool flat = false;
};

std::string strip_gl(const std::string& n) {
  return n.rfind("gl_", 0) == 0 ? n.substr(3) : n;
}

}  // namespace

void globals_to_entry(Module& m, bool for_cg, std::map<std::string, std::string>* semantics,
                      std::vector<Diag>* diags) {
  bool vs = m.stage == StageKind::kVertex;
  Function* main_fn = main_function(m);
  if (!main_fn) fail({}, "no main() function");
  std::string body_name = unique_name(m, "glsl_main");
  // Built-ins used, with their constant indices.
  std::set<std::string> builtins;
  std::map<std::string, std::set<int>> indices;
  std::set<std::string> dynamic;
  walk_module(m, [&](Expr& e) {
    if (e.kind == ExprKind::kVar && e.name.rfind("gl_", 0) == 0) builtins.insert(e.name);
    if (e.kind == ExprKind::kIndex && e.args[0].kind == ExprKind::kVar &&
        (e.args[0].name == "gl_TexCoord" || e.args[0].name == "gl_FragData")) {
      if (e.args[1].kind == ExprKind::kLiteral) {
        indices[e.args[0].name].insert(std::atoi(e.args[1].name.c_str()));
      } else {
        dynamic.insert(e.args[0].name);
      }
    }
  });
  for (const std::string& d : dynamic) {
    for (int k = 0; k < (d == "gl_FragData" ? 4 : 8); ++k) indices[d].insert(k);
  }
  std::vector<Slot> slots;
  std::set<std::string> used_semantics;
  Type v4 = vector(Base::kFloat, 4);
  auto add = [&](const std::string& global, const Type& t, bool input, const std::string& sem,
                 int element = -1) {
    Slot s;
    s.global = global;
    s.type = t;
    s.input = input;
    s.semantic = sem;
    s.element = element;
    slots.push_back(s);
    used_semantics.insert(sem);
  };
  std::vector<std::string> dropped;
  // Fixed-function built-ins.
  for (const std::string& b : builtins) {
    Type t;
    if (!glsl_builtin_variable(b, m.stage, &t)) continue;
    if (vs) {
      if (b == "gl_Vertex")
        add(b, t, true, "POSITION");
      else if (b == "gl_Normal")
        add(b, t, true, "NORMAL");
      else if (b == "gl_Color")
        add(b, t, true, "COLOR0");
      else if (b == "gl_SecondaryColor")
        add(b, t, true, "COLOR1");
      else if (b == "gl_FogCoord")
        add(b, t, true, "FOG");
      else if (b == "gl_VertexID")
        add(b, t, true, for_cg ? "VERTEXID" : "SV_VertexID");
      else if (b == "gl_InstanceID")
        add(b, t, true, for_cg ? "INSTANCEID" : "SV_InstanceID");
      else if (b.rfind("gl_MultiTexCoord", 0) == 0)
        add(b, t, true, "TEXCOORD" + b.substr(16));
      else if (b == "gl_Position")
        add(b, t, false, "POSITION");
      else if (b == "gl_PointSize")
        add(b, t, false, "PSIZE");
      else if (b == "gl_FrontColor")
        add(b, t, false, "COLOR0");
      else if (b == "gl_FrontSecondaryColor")
        add(b, t, false, "COLOR1");
      else if (b == "gl_FogFragCoord")
        add(b, t, false, "FOG");
      else if (b == "gl_TexCoord") {
        for (int k : indices[b]) add(b, v4, false, "TEXCOORD" + std::to_string(k), k);
      } else if (b == "gl_BackColor" || b == "gl_BackSecondaryColor" || b == "gl_ClipVertex") {
        // No Cg/HLSL vertex output (two-sided colour, user clip planes): written to a local.
        dropped.push_back(b);
      }
    } else {
      if (b == "gl_Color")
        add(b, t, true, "COLOR0");
      else if (b == "gl_SecondaryColor")
        add(b, t, true, "COLOR1");
      else if (b == "gl_FogFragCoord")
        add(b, t, true, "FOG");
      else if (b == "gl_FragCoord")
        add(b, t, true, for_cg ? "WPOS" : "VPOS");
      else if (b == "gl_FrontFacing")
        add(b, t, true, for_cg ? "FACE" : "VFACE");
      else if (b == "gl_FragColor")
        add(b, t, false, "COLOR0");
      else if (b == "gl_FragDepth")
        add(b, t, false, "DEPTH");
      else if (b == "gl_TexCoord") {
        for (int k : indices[b]) add(b, v4, true, "TEXCOORD" + std::to_string(k), k);
      } else if (b == "gl_FragData") {
        for (int k : indices[b]) add(b, v4, false, "COLOR" + std::to_string(k), k);
      }
    }
  }
  // Declared interface globals.
  std::vector<VarDecl*> user_in, user_out;
  for (Decl& d : m.decls) {
    for (VarDecl& v : d.vars) {
      Storage st = v.qual.storage;
      if (st == Storage::kShared) st = vs ? Storage::kOut : Storage::kIn;
      if (st == Storage::kIn) user_in.push_back(&v);
      if (st == Storage::kOut) user_out.push_back(&v);
    }
  }
  int next_tex = 0;
  auto next_texcoord = [&]() {
    while (used_semantics.count("TEXCOORD" + std::to_string(next_tex))) ++next_tex;
    return "TEXCOORD" + std::to_string(next_tex++);
  };
  auto by_name = [](std::vector<VarDecl*>& v) {
    std::sort(v.begin(), v.end(), [](VarDecl* a, VarDecl* b) { return a->name < b->name; });
  };
  auto pick = [&](VarDecl* v, bool input) -> std::string {
    if (semantics && semantics->count(v->name)) return semantics->at(v->name);
    std::string n = lower(v->name);
    std::string sem;
    if (vs && input) {
      if (v->name == "x3d_Vertex" ||
          ((n.find("position") != std::string::npos || n.find("vertex") != std::string::npos) &&
           !used_semantics.count("POSITION")))
        sem = "POSITION";
      else if (n.find("normal") != std::string::npos && !used_semantics.count("NORMAL"))
        sem = "NORMAL";
      else if (n.find("tangent") != std::string::npos && !used_semantics.count("TANGENT"))
        sem = "TANGENT";
      else if (n.find("color") != std::string::npos && !used_semantics.count("COLOR0"))
        sem = "COLOR0";
      else if (v->name.rfind("x3d_TexCoord", 0) == 0)
        sem = "TEXCOORD" + v->name.substr(12);
      if (sem.empty() || used_semantics.count(sem)) {
        next_tex = std::max(next_tex, 8);
        sem = next_texcoord();
      }
    } else if (!vs && !input) {
      sem = v->qual.location > 0 ? "COLOR" + std::to_string(v->qual.location) : "COLOR0";
    } else {
      sem = next_texcoord();
    }
    used_semantics.insert(sem);
    if (semantics) (*semantics)[v->name] = sem;
    return sem;
  };
  by_name(user_in);
  by_name(user_out);
  // Varyings named by the other stage keep their semantics; reserve them first.
  if (semantics) {
    for (auto& [name, sem] : *semantics) used_semantics.insert(sem);
  }
  for (VarDecl* v : user_in) {
    std::string sem = pick(v, true);
    add(v->name, v->type, true, sem);
    slots.back().flat = v->qual.flat;
  }
  for (VarDecl* v : user_out) {
    std::string sem = pick(v, false);
    add(v->name, v->type, false, sem);
    slots.back().flat = v->qual.flat;
  }
  // Every interface name becomes a static global; built-ins get names without gl_.
  std::vector<Decl> globals;
  std::set<std::string> made;
  for (const std::string& b : dropped) {
    Type t;
    glsl_builtin_variable(b, m.stage, &t);
    std::string local = unique_name(m, "slc_" + strip_gl(b));
    rename_refs(m, b, local);
    globals.push_back(global_decl(local, t, Storage::kStatic));
    made.insert(b);
    if (diags) {
      diags->push_back({1,
                        {},
                        b + " has no " + std::string(for_cg ? "Cg" : "HLSL") +
                            " vertex output; what is written to it is dropped"});
    }
  }
  // The globals by name, once (a search per varying was quadratic in their number).
  std::unordered_map<std::string, VarDecl*> global_of;
  for (Decl& d : m.decls) {
    for (VarDecl& v : d.vars) global_of.emplace(v.name, &v);
  }
  for (Slot& s : slots) {
    if (s.global.rfind("gl_", 0) == 0) {
      std::string local = unique_name(m, strip_gl(s.global));
      if (!made.count(s.global)) {
        Type t;
        glsl_builtin_variable(s.global, m.stage, &t);
        if (s.global == "gl_FragData") t.array[0] = 4;
        std::string existing;
        rename_refs(m, s.global, local);
        globals.push_back(global_decl(local, t, Storage::kStatic));
        made.insert(s.global);
        for (Slot& o : slots) {
          if (o.global == s.global) o.local = local;
        }
      }
    } else {
      s.local = s.global;
      VarDecl* g = global_of.at(s.global);
      g->qual.storage = Storage::kStatic;
      g->qual.attribute = g->qual.varying = g->qual.flat = false;
      g->qual.location = -1;
    }
  }
  // gl_ uniforms (matrices, state) stay under their names as uniforms (Table 3.7).
  for (const std::string& b : builtins) {
    if (made.count(b)) continue;
    Type t;
    if (!glsl_builtin_variable(b, m.stage, &t)) continue;
    if (b.rfind("gl_Max", 0) == 0) continue;
    if (t.base == Base::kStruct) {
      for (const StructDef& sd : glsl_state_structs()) {
        if (sd.name == t.name && !find_struct(m, sd.name)) {
          Decl d;
          d.kind = DeclKind::kStruct;
          d.struct_def = sd;
          globals.insert(globals.begin(), std::move(d));
        }
      }
    }
    globals.push_back(global_decl(b, t, Storage::kUniform));
  }
  insert_globals(m, std::move(globals));
  main_fn = main_function(m);
  main_fn->name = body_name;
  // The entry: parameters with semantics, copy in, run the GLSL main, copy out.
  Function entry;
  entry.name = "main";
  entry.has_body = true;
  entry.body.kind = StmtKind::kBlock;
  std::vector<Stmt> after;
  std::set<std::string> used = used_names(m);  // once: a walk per parameter was quadratic
  for (Slot& s : slots) {
    VarDecl p;
    std::string base = s.element >= 0 ? s.local + std::to_string(s.element) : s.local;
    p.name = unique_in(used, base + (s.input ? "_in" : "_out"));
    p.type = s.element >= 0 ? v4 : s.type;
    p.semantic = s.semantic;
    p.qual.storage = s.input ? Storage::kIn : Storage::kOut;
    p.qual.flat = s.flat;
    Expr local = var_ref(s.local, s.type);
    if (s.element >= 0) local = index(local, s.element);
    Expr param = var_ref(p.name, p.type);
    if (s.global == "gl_FrontFacing") {
      p.type = scalar(Base::kFloat);
      param.type = p.type;
      Expr cmp;
      cmp.kind = ExprKind::kBinary;
      cmp.name = ">=";
      cmp.type = scalar(Base::kBool);
      cmp.args.push_back(param);
      cmp.args.push_back(literal("0.0", Base::kFloat));
      entry.body.body.push_back(expr_stmt(assign(local, cmp)));
    } else if (s.global == "gl_FragCoord" && !for_cg) {
      // D3D9's VPOS is a pixel's corner counted from the top of the viewport (X_ITE's
      // x3d_Viewport, declared for it); OpenGL's window position the centre, from the bottom.
      p.type = vector(Base::kFloat, 2);
      param.type = p.type;
      if (!find_global(m, "x3d_Viewport")) {
        Decl vp = global_decl("x3d_Viewport", vector(Base::kInt, 4), Storage::kUniform);
        m.decls.insert(m.decls.begin(), std::move(vp));
      }
      Expr viewport = var_ref("x3d_Viewport", vector(Base::kInt, 4));
      auto bin = [](const char* op, Expr a, Expr b, const Type& t) {
        Expr x;
        x.kind = ExprKind::kBinary;
        x.name = op;
        x.type = t;
        x.args.push_back(std::move(a));
        x.args.push_back(std::move(b));
        return x;
      };
      Type f = scalar(Base::kFloat);
      Expr top;
      top.kind = ExprKind::kConstruct;
      top.type = f;
      top.args.push_back(
          bin("+", swizzle(viewport, "y"), swizzle(viewport, "w"), scalar(Base::kInt)));
      Expr pos;
      pos.kind = ExprKind::kConstruct;
      pos.type = v4;
      pos.args.push_back(bin("+", swizzle(param, "x"), literal("0.5", Base::kFloat), f));
      pos.args.push_back(bin("-", bin("-", std::move(top), swizzle(param, "y"), f),
                             literal("0.5", Base::kFloat), f));
      pos.args.push_back(literal("0.0", Base::kFloat));
      pos.args.push_back(literal("1.0", Base::kFloat));
      entry.body.body.push_back(expr_stmt(assign(local, std::move(pos))));
    } else if (s.input) {
      entry.body.body.push_back(expr_stmt(assign(local, param)));
    } else {
      after.push_back(expr_stmt(assign(param, local)));
    }
    entry.params.push_back(std::move(p));
  }
  Expr call;
  call.kind = ExprKind::kCall;
  call.name = body_name;
  entry.body.body.push_back(expr_stmt(call));
  for (Stmt& s : after) entry.body.body.push_back(std::move(s));
  Decl d;
  d.kind = DeclKind::kFunction;
  d.function = std::move(entry);
  m.decls.push_back(std::move(d));
  m.entry = "main";
}

std::vector<std::string> interface_names(const Module& m, Storage storage) {
  std::vector<std::string> names;
  bool vs = m.stage == StageKind::kVertex;
  for (const Decl& d : m.decls) {
    for (const VarDecl& v : d.vars) {
      Storage st = v.qual.storage;
      if (st == Storage::kShared) st = vs ? Storage::kOut : Storage::kIn;
      if (st == storage) names.push_back(v.name);
    }
  }
  return names;
}

void drop_inputs(Module& m, const std::vector<std::string>& names) {
  std::set<std::string> drop(names.begin(), names.end());
  for (auto& d : m.decls) {
    for (VarDecl& v : d.vars) {
      if (drop.count(v.name)) {
        // A private global holding what the missing varying would have: (0, 0, 0, 1).
        v.qual.storage = Storage::kStatic;
        v.qual.flat = v.qual.varying = false;
      }
    }
  }
  Function* main_fn = main_function(m);
  if (!main_fn) return;
  // (0, 0, 0, 1) as far as the type goes; every element of an array (vec2 texCoord[5]), a
  // matrix all zero.
  std::function<Expr(const Type&)> value_of = [&](const Type& t) {
    bool integer = t.is_integer() || t.base == Base::kBool;
    Base lb = integer ? Base::kInt : Base::kFloat;
    if (t.is_array()) {
      Type el = element_type(t);
      expanded_array(t.array[0], "a fragment input array that the vertex stage does not write");
      Expr a;
      a.kind = ExprKind::kConstruct;
      a.type = t;
      for (int k = 0; k < t.array[0]; ++k) a.args.push_back(value_of(el));
      return a;
    }
    if (t.matrix) {
      Expr c;
      c.kind = ExprKind::kCast;
      c.type = t;
      c.args.push_back(literal("0.0", Base::kFloat));
      return c;
    }
    if (t.rows == 4) {
      Expr v;
      v.kind = ExprKind::kConstruct;
      v.type = t;
      for (int k = 0; k < 4; ++k)
        v.args.push_back(literal(k == 3 ? (integer ? "1" : "1.0") : (integer ? "0" : "0.0"), lb));
      return v;
    }
    return convert(literal(integer ? "0" : "0.0", lb), t);
  };
  for (const std::string& n : names) {
    VarDecl* g = find_global(m, n);
    if (!g || !g->type.is_numeric()) continue;
    Type t = g->type;
    main_fn->body.body.insert(main_fn->body.body.begin(),
                              expr_stmt(assign(var_ref(n, t), value_of(t))));
  }
}

void constant_sampler_indexes(Module& m) {
  walk_module(m, [](Expr& e) {
    if (e.kind != ExprKind::kBuiltin || e.args.empty()) return;
    const Expr& ix = e.args[0];
    if (ix.kind != ExprKind::kIndex || ix.type.base != Base::kSampler) return;
    if (ix.args[1].kind == ExprKind::kLiteral) return;
    const Type& at = ix.args[0].type;
    if (!at.is_array() || at.array[0] <= 0) return;
    int n = at.array[0];
    expanded_array(n, "a sampler array indexed by a variable", e.loc);
    auto lookup = [&](int k) {
      Expr c = e;
      Expr lit;
      lit.kind = ExprKind::kLiteral;
      lit.name = std::to_string(k);
      lit.type = scalar(Base::kInt);
      lit.loc = e.loc;
      c.args[0].args[1] = std::move(lit);
      return c;
    };
    Expr out = lookup(n - 1);
    for (int k = n - 2; k >= 0; --k) {
      Expr cond;
      cond.kind = ExprKind::kBinary;
      cond.name = "==";
      cond.type = scalar(Base::kBool);
      cond.loc = e.loc;
      cond.args.push_back(ix.args[1]);
      cond.args.push_back(lookup(k).args[0].args[1]);
      Expr t;
      t.kind = ExprKind::kTernary;
      t.type = e.type;
      t.loc = e.loc;
      t.args.push_back(std::move(cond));
      t.args.push_back(lookup(k));
      t.args.push_back(std::move(out));
      out = std::move(t);
    }
    e = std::move(out);
  });
}

void constant_initializers(Module& m, bool es, std::vector<Diag>* diags) {
  // Resolved once: which declaration each kVar names, and which are parameters (a const
  // parameter is no constant expression).
  std::unordered_map<const Expr*, VarDecl*> resolved;
  walk_resolved(m, [&](Expr& e, VarDecl* d) {
    if (d) resolved.emplace(&e, d);
    return true;
  });
  std::set<const VarDecl*> params;
  for (Decl& d : m.decls) {
    if (d.kind == DeclKind::kFunction) {
      for (VarDecl& p : d.function.params) params.insert(&p);
    }
  }
  // A variable is a constant expression when it is const and set from one. Declarations are
  // decided in order (globals, then each function's locals), so a variable's initialiser
  // only names variables already decided.
  std::unordered_map<const VarDecl*, bool> constant;
  std::function<bool(const Expr&)> constant_var = [&](const Expr& e) {
    auto it = resolved.find(&e);
    if (it == resolved.end()) return false;  // a built-in (gl_Max* are taken as constants)
    auto c = constant.find(it->second);
    return c != constant.end() && c->second;
  };
  auto decide = [&](VarDecl& v, bool global) {
    bool is_const = v.qual.is_const || v.qual.storage == Storage::kConst;
    bool ok = v.init && glsl_constant(*v.init, es, constant_var);
    if (is_const && !ok && !params.count(&v)) {
      // HLSL/Cg const only forbids writes (const float k = tint.a * 2;); GLSL wants a
      // constant expression there, so the variable is a plain one.
      v.qual.is_const = false;
      if (v.qual.storage == Storage::kConst)
        v.qual.storage = global ? Storage::kStatic : Storage::kNone;
      if (diags)
        diags->push_back({0, v.loc,
                          "'" + v.name +
                              "' is const but not set from a constant expression: GLSL takes "
                              "it as a variable"});
      is_const = false;
    }
    constant[&v] = is_const && ok;
    return ok;
  };
  std::function<void(Stmt&)> locals = [&](Stmt& s) {
    for (VarDecl& v : s.decls) decide(v, false);
    for (Stmt& c : s.body) locals(c);
  };
  // Globals: GLSL takes only constant initialisers there too; HLSL statics are often set from
  // uniforms (static float4 tint = color * 2;). Such an initialiser moves to the start of
  // main, in the order of the declarations.
  Function* main_fn = main_function(m);
  std::vector<Stmt> sets;
  for (Decl& d : m.decls) {
    for (VarDecl& v : d.vars) {
      bool interface = v.qual.storage == Storage::kUniform || v.qual.storage == Storage::kIn ||
                       v.qual.storage == Storage::kOut || v.qual.storage == Storage::kShared ||
                       v.type.base == Base::kSampler;
      if (interface) continue;
      if (decide(v, true) || !v.init || !main_fn || !main_fn->has_body) continue;
      Expr init = std::move(*v.init);
      v.init.reset();
      sets.push_back(expr_stmt(assign(var_ref(v.name, v.type), std::move(init))));
    }
  }
  for (Decl& d : m.decls) {
    if (d.kind == DeclKind::kFunction && d.function.has_body) locals(d.function.body);
  }
  if (main_fn && main_fn->has_body) {
    main_fn->body.body.insert(main_fn->body.body.begin(), std::make_move_iterator(sets.begin()),
                              std::make_move_iterator(sets.end()));
  }
}

}  // namespace sx3d::slc::ir

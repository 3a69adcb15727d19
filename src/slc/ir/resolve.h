// Names resolved by declaration, for the passes that rename, substitute or fold variables: a
// pass that matches kVar names alone also hits a parameter or local that shadows the global it
// means (a uniform's private copy read through a local of the same name, a bound matrix put
// in for a function's parameter). The scopes are the checker's: globals, then per function
// its parameters, then nested blocks, a for's init, the branches of if / while / switch cases.
#pragma once

#include <functional>
#include <set>
#include <string>

#include "slc/ir/ir.h"

namespace sx3d::slc::ir {

// Called pre-order on every expression of the module; decl is the declaration a kVar names (a
// global, a parameter or a local), nullptr for everything else (built-ins such as gl_Position,
// other kinds of expression). Return false to leave the node's children unvisited (a visitor
// that replaced the node with something it must not walk into).
using ResolvedVisitor = std::function<bool(Expr& e, VarDecl* decl)>;
void walk_resolved(Module& m, const ResolvedVisitor& f);

// Every expression whose kVar names one of `decls` takes `to` as its name, and so do the
// declarations themselves.
void rename_declared(Module& m, const std::set<VarDecl*>& decls, const std::string& to);

// Every name the module declares or uses: globals, functions, structs, parameters, locals,
// and the names that expressions refer to (built-ins included).
std::set<std::string> all_names(Module& m);

// Makes `name` free for a new global that every function may refer to: parameters and locals
// of that name (which would hide it) take a fresh one, with their uses. `used` holds the
// module's names (all_names) and gains the fresh ones.
void free_for_global(Module& m, const std::string& name, std::set<std::string>* used);

// base, or base_2, base_3 ... the first not in used (which then holds it).
std::string fresh_name(std::set<std::string>& used, const std::string& base);

}  // namespace sx3d::slc::ir

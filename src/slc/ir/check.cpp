// GCC 12 reports a false -Wrestrict inside std::string concatenation (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include "slc/ir/check.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <functional>
#include <map>
#include <set>
#include <unordered_map>

#include "base/error.h"

namespace sx3d::slc::ir {
namespace {

[[noreturn]] void fail(Loc loc, const std::string& message) {
  throw ParseError(SourceLocation{"", loc.line, loc.column}, message);
}

int base_rank(Base b) {
  switch (b) {
    case Base::kBool:
      return 0;
    case Base::kInt:
      return 1;
    case Base::kUint:
      return 2;
    case Base::kFixed:
      return 3;
    case Base::kHalf:
      return 4;
    case Base::kFloat:
      return 5;
    case Base::kDouble:
      return 6;
    default:
      return -1;
  }
}

std::string type_text(const Type& t) {
  std::string s = neutral_name(t);
  for (int d : t.array) {
    s += '[';
    if (d >= 0) s += std::to_string(d);
    s += ']';
  }
  return s;
}

Expr make_cast(Expr e, const Type& to) {
  Expr c;
  c.kind = ExprKind::kCast;
  c.type = to;
  c.loc = e.loc;
  c.implicit = true;
  c.args.push_back(std::move(e));
  return c;
}

// .xy of float4(uv, 0, lod) is uv and .w is lod: pick constructor arguments where the
// components line up, so that tex2Dlod(s, float4(uv, 0, lod)) becomes textureLod(s, uv, lod).
bool pick_constructor_part(const Expr& e, const std::string& comps, Expr* out) {
  if (e.kind != ExprKind::kConstruct || !e.type.is_vector()) return false;
  const std::string xyzw = "xyzw";
  size_t first = xyzw.find(comps[0]);
  for (size_t k = 1; k < comps.size(); ++k) {
    if (xyzw.find(comps[k]) != first + k) return false;
  }
  int at = 0;
  for (const Expr& a : e.args) {
    int n = a.type.components();
    if (n <= 0 || !(a.type.is_scalar() || a.type.is_vector())) return false;
    if (at == static_cast<int>(first) && n == static_cast<int>(comps.size())) {
      *out = a;
      return true;
    }
    at += n;
  }
  return false;
}

Expr swizzle_of(const Expr& e, const std::string& comps) {
  Expr picked;
  if (pick_constructor_part(e, comps, &picked)) return picked;
  Expr m;
  m.kind = ExprKind::kMember;
  m.name = comps;
  m.swizzle = true;
  m.loc = e.loc;
  m.args.push_back(e);
  return m;
}

StructDef make_struct(const char* name,
                      std::initializer_list<std::pair<const char*, Type>> members) {
  StructDef s;
  s.name = name;
  for (auto& [n, t] : members) {
    VarDecl v;
    v.name = n;
    v.type = t;
    s.members.push_back(v);
  }
  return s;
}

}  // namespace

const std::vector<StructDef>& glsl_state_structs() {
  static const std::vector<StructDef> kStructs = [] {
    Type f = scalar(Base::kFloat), v3 = vector(Base::kFloat, 3), v4 = vector(Base::kFloat, 4);
    std::vector<StructDef> s;
    s.push_back(make_struct(
        "gl_MaterialParameters",
        {{"emission", v4}, {"ambient", v4}, {"diffuse", v4}, {"specular", v4}, {"shininess", f}}));
    s.push_back(make_struct("gl_LightSourceParameters", {{"ambient", v4},
                                                         {"diffuse", v4},
                                                         {"specular", v4},
                                                         {"position", v4},
                                                         {"halfVector", v4},
                                                         {"spotDirection", v3},
                                                         {"spotExponent", f},
                                                         {"spotCutoff", f},
                                                         {"spotCosCutoff", f},
                                                         {"constantAttenuation", f},
                                                         {"linearAttenuation", f},
                                                         {"quadraticAttenuation", f}}));
    s.push_back(make_struct("gl_LightModelParameters", {{"ambient", v4}}));
    s.push_back(make_struct("gl_LightModelProducts", {{"sceneColor", v4}}));
    s.push_back(
        make_struct("gl_LightProducts", {{"ambient", v4}, {"diffuse", v4}, {"specular", v4}}));
    s.push_back(
        make_struct("gl_FogParameters",
                    {{"color", v4}, {"density", f}, {"start", f}, {"end", f}, {"scale", f}}));
    s.push_back(make_struct("gl_PointParameters", {{"size", f},
                                                   {"sizeMin", f},
                                                   {"sizeMax", f},
                                                   {"fadeThresholdSize", f},
                                                   {"distanceConstantAttenuation", f},
                                                   {"distanceLinearAttenuation", f},
                                                   {"distanceQuadraticAttenuation", f}}));
    s.push_back(make_struct("gl_DepthRangeParameters", {{"near", f}, {"far", f}, {"diff", f}}));
    return s;
  }();
  return kStructs;
}

bool glsl_builtin_variable(const std::string& name, StageKind stage, Type* type) {
  Type f = scalar(Base::kFloat), v2 = vector(Base::kFloat, 2), v3 = vector(Base::kFloat, 3),
       v4 = vector(Base::kFloat, 4), m4 = matrix(Base::kFloat, 4, 4),
       m3 = matrix(Base::kFloat, 3, 3);
  auto st = [](const char* n, int array = 0) {
    Type t;
    t.base = Base::kStruct;
    t.name = n;
    if (array) t.array.push_back(array);
    return t;
  };
  auto arr = [](Type t, int n) {
    t.array.push_back(n);
    return t;
  };
  bool vs = stage == StageKind::kVertex;
  static const std::set<std::string> kMatrices = {"gl_ModelViewMatrix", "gl_ProjectionMatrix",
                                                  "gl_ModelViewProjectionMatrix"};
  for (const char* suffix : {"", "Inverse", "Transpose", "InverseTranspose"}) {
    for (const std::string& m : kMatrices) {
      if (name == m + suffix) return *type = m4, true;
    }
    if (name == std::string("gl_TextureMatrix") + suffix) return *type = arr(m4, 8), true;
  }
  const std::map<std::string, Type> kCommon = {
      {"gl_NormalMatrix", m3},
      {"gl_NormalScale", f},
      {"gl_FrontMaterial", st("gl_MaterialParameters")},
      {"gl_BackMaterial", st("gl_MaterialParameters")},
      {"gl_LightSource", st("gl_LightSourceParameters", 8)},
      {"gl_LightModel", st("gl_LightModelParameters")},
      {"gl_FrontLightModelProduct", st("gl_LightModelProducts")},
      {"gl_BackLightModelProduct", st("gl_LightModelProducts")},
      {"gl_FrontLightProduct", st("gl_LightProducts", 8)},
      {"gl_BackLightProduct", st("gl_LightProducts", 8)},
      {"gl_Fog", st("gl_FogParameters")},
      {"gl_Point", st("gl_PointParameters")},
      {"gl_DepthRange", st("gl_DepthRangeParameters")},
      {"gl_ClipPlane", arr(v4, 8)},
      {"gl_TextureEnvColor", arr(v4, 8)},
      {"gl_EyePlaneS", arr(v4, 8)},
      {"gl_EyePlaneT", arr(v4, 8)},
      {"gl_EyePlaneR", arr(v4, 8)},
      {"gl_EyePlaneQ", arr(v4, 8)},
      {"gl_ObjectPlaneS", arr(v4, 8)},
      {"gl_ObjectPlaneT", arr(v4, 8)},
      {"gl_ObjectPlaneR", arr(v4, 8)},
      {"gl_ObjectPlaneQ", arr(v4, 8)},
      {"gl_MaxLights", scalar(Base::kInt)},
      {"gl_MaxTextureCoords", scalar(Base::kInt)},
      {"gl_MaxTextureUnits", scalar(Base::kInt)},
      {"gl_MaxClipPlanes", scalar(Base::kInt)},
      {"gl_MaxDrawBuffers", scalar(Base::kInt)},
      {"gl_TexCoord", arr(v4, 8)},
      {"gl_FogFragCoord", f},
  };
  auto it = kCommon.find(name);
  if (it != kCommon.end()) return *type = it->second, true;
  if (vs) {
    const std::map<std::string, Type> kVertex = {{"gl_Vertex", v4},
                                                 {"gl_Normal", v3},
                                                 {"gl_Color", v4},
                                                 {"gl_SecondaryColor", v4},
                                                 {"gl_FogCoord", f},
                                                 {"gl_Position", v4},
                                                 {"gl_PointSize", f},
                                                 {"gl_ClipVertex", v4},
                                                 {"gl_FrontColor", v4},
                                                 {"gl_BackColor", v4},
                                                 {"gl_FrontSecondaryColor", v4},
                                                 {"gl_BackSecondaryColor", v4},
                                                 {"gl_VertexID", scalar(Base::kInt)},
                                                 {"gl_InstanceID", scalar(Base::kInt)}};
    auto v = kVertex.find(name);
    if (v != kVertex.end()) return *type = v->second, true;
    if (name.rfind("gl_MultiTexCoord", 0) == 0 && name.size() == 17 && name[16] >= '0' &&
        name[16] <= '7') {
      return *type = v4, true;
    }
    return false;
  }
  const std::map<std::string, Type> kFragment = {
      {"gl_FragCoord", v4},      {"gl_FrontFacing", scalar(Base::kBool)},
      {"gl_FragColor", v4},      {"gl_FragData", arr(v4, 8)},
      {"gl_FragDepth", f},       {"gl_Color", v4},
      {"gl_SecondaryColor", v4}, {"gl_PointCoord", v2}};
  auto fr = kFragment.find(name);
  if (fr != kFragment.end()) return *type = fr->second, true;
  return false;
}

Type common_type(const std::vector<Type>& types) {
  Type r;
  bool any = false;
  int vec = 0;  // 0: all scalars
  int min_vec = 5;
  for (const Type& t : types) {
    if (!t.is_numeric()) continue;
    if (!any || base_rank(t.base) > base_rank(r.base)) r.base = t.base;
    if (t.matrix) {
      r.matrix = true;
      r.rows = t.rows;
      r.cols = t.cols;
    } else if (t.rows > 1) {
      vec = std::max(vec, static_cast<int>(t.rows));
      min_vec = std::min(min_vec, static_cast<int>(t.rows));
    }
    any = true;
  }
  if (!r.matrix && vec > 0) {
    r.rows = static_cast<uint8_t>(min_vec);
    r.cols = 1;
  }
  return r;
}

namespace {

struct Sym {
  Type type;
  Storage storage = Storage::kNone;
  bool is_const = false;
  VarDecl* decl = nullptr;  // globals: to refine HLSL "sampler" by use
};

enum class Rule {
  kGen,       // same type as the unified arguments
  kGenFloat,  // same, floating
  kScalar,    // scalar of the unified arguments (dot, length, distance)
  kBool,      // bool scalar (any, all)
  kBoolVec,   // bool of the unified shape (isnan, lessThan ...)
  kVoid,
  kSpecial,
};

const std::unordered_map<std::string, Rule>& neutral_rules() {
  // Looked up for every call: hashed, not a tree of string compares.
  static const std::unordered_map<std::string, Rule> kRules = {
      {"abs", Rule::kGen},
      {"sign", Rule::kGen},
      {"min", Rule::kGen},
      {"max", Rule::kGen},
      {"clamp", Rule::kGen},
      {"acos", Rule::kGenFloat},
      {"asin", Rule::kGenFloat},
      {"atan", Rule::kGenFloat},
      {"atan2", Rule::kGenFloat},
      {"cos", Rule::kGenFloat},
      {"sin", Rule::kGenFloat},
      {"tan", Rule::kGenFloat},
      {"cosh", Rule::kGenFloat},
      {"sinh", Rule::kGenFloat},
      {"tanh", Rule::kGenFloat},
      {"ceil", Rule::kGenFloat},
      {"floor", Rule::kGenFloat},
      {"fract", Rule::kGenFloat},
      {"round", Rule::kGenFloat},
      {"trunc", Rule::kGenFloat},
      {"degrees", Rule::kGenFloat},
      {"radians", Rule::kGenFloat},
      {"exp", Rule::kGenFloat},
      {"exp2", Rule::kGenFloat},
      {"log", Rule::kGenFloat},
      {"log2", Rule::kGenFloat},
      {"log10", Rule::kGenFloat},
      {"pow", Rule::kGenFloat},
      {"sqrt", Rule::kGenFloat},
      {"inversesqrt", Rule::kGenFloat},
      {"normalize", Rule::kGenFloat},
      {"reflect", Rule::kGenFloat},
      {"faceforward", Rule::kGenFloat},
      {"mix", Rule::kGenFloat},
      {"step", Rule::kGenFloat},
      {"smoothstep", Rule::kGenFloat},
      {"mod", Rule::kGenFloat},
      {"fmod", Rule::kGenFloat},
      {"saturate", Rule::kGenFloat},
      {"dFdx", Rule::kGenFloat},
      {"dFdy", Rule::kGenFloat},
      {"fwidth", Rule::kGenFloat},
      {"dot", Rule::kScalar},
      {"length", Rule::kScalar},
      {"distance", Rule::kScalar},
      {"any", Rule::kBool},
      {"all", Rule::kBool},
      {"isnan", Rule::kBoolVec},
      {"isinf", Rule::kBoolVec},
      {"isfinite", Rule::kBoolVec},
      {"lessThan", Rule::kBoolVec},
      {"lessThanEqual", Rule::kBoolVec},
      {"greaterThan", Rule::kBoolVec},
      {"greaterThanEqual", Rule::kBoolVec},
      {"equal", Rule::kBoolVec},
      {"notEqual", Rule::kBoolVec},
      {"not", Rule::kBoolVec},
      {"clip", Rule::kVoid},
      {"refract", Rule::kSpecial},
      {"cross", Rule::kSpecial},
      {"mul", Rule::kSpecial},
      {"transpose", Rule::kSpecial},
      {"determinant", Rule::kSpecial},
      {"inverse", Rule::kSpecial},
      {"lit", Rule::kSpecial},
      {"sincos", Rule::kSpecial},
      {"modf", Rule::kSpecial},
      {"frexp", Rule::kSpecial},
      {"ldexp", Rule::kSpecial},
      {"outerProduct", Rule::kSpecial},
      {"matrixCompMult", Rule::kSpecial},
      {"texture", Rule::kSpecial},
      {"textureProj", Rule::kSpecial},
      {"textureLod", Rule::kSpecial},
      {"textureProjLod", Rule::kSpecial},
      {"textureBias", Rule::kSpecial},
      {"textureProjBias", Rule::kSpecial},
      {"textureGrad", Rule::kSpecial},
      {"texelFetch", Rule::kSpecial},
      {"textureSize", Rule::kSpecial},
      {"select", Rule::kSpecial},
  };
  return kRules;
}

// Cg/HLSL names that differ from the neutral ones.
const std::map<std::string, std::string>& cg_names() {
  static const std::map<std::string, std::string> kNames = {
      {"frac", "fract"},      {"lerp", "mix"},      {"rsqrt", "inversesqrt"},
      {"ddx", "dFdx"},        {"ddy", "dFdy"},      {"ddx_coarse", "dFdx"},
      {"ddy_coarse", "dFdy"}, {"ddx_fine", "dFdx"}, {"ddy_fine", "dFdy"}};
  return kNames;
}

bool is_glsl_only_name(const std::string& n) {
  return n == "fract" || n == "mix" || n == "mod" || n == "inversesqrt" || n == "dFdx" ||
         n == "dFdy" || n == "matrixCompMult";
}

class Checker {
 public:
  Checker(Module& m, std::vector<Diag>* diags) : m_(m), diags_(diags) {}

  void run() {
    glsl_ = m_.dialect == Dialect::kGlsl;
    scopes_.emplace_back();
    for (const StructDef& s : glsl_state_structs()) structs_[s.name] = &s;
    // Pass 1: structs, globals, function signatures in order (bodies later, so a function
    // may call one defined after it, as Cg allows).
    for (Decl& d : m_.decls) {
      if (d.kind == DeclKind::kStruct) {
        for (VarDecl& v : d.struct_def.members) resolve_type(v.type, v.loc);
        structs_[d.struct_def.name] = &d.struct_def;
      } else if (d.kind == DeclKind::kFunction) {
        resolve_type(d.function.return_type, d.function.loc);
        for (VarDecl& p : d.function.params) resolve_type(p.type, p.loc);
        functions_.emplace(d.function.name, &d.function);
      } else if (d.kind == DeclKind::kVar) {
        for (VarDecl& v : d.vars) global(v);
      }
    }
    for (Decl& d : m_.decls) {
      if (d.kind == DeclKind::kFunction && d.function.has_body) function(d.function);
    }
  }

 private:
  void warn(Loc loc, std::string message) {
    if (diags_) diags_->push_back({1, loc, std::move(message)});
  }

  void resolve_type(Type& t, Loc loc) {
    if (t.base == Base::kStruct && !structs_.count(t.name)) {
      fail(loc, "unknown struct '" + t.name + "'");
    }
  }

  void global(VarDecl& v) {
    resolve_type(v.type, v.loc);
    if (!glsl_ && v.qual.storage == Storage::kNone) v.qual.storage = Storage::kUniform;
    if (v.qual.storage == Storage::kConst && v.qual.is_const == false) v.qual.is_const = true;
    if (v.init) {
      expr(*v.init, &v.type);
      coerce(*v.init, v.type);
    }
    if (v.type.is_array() && v.type.array[0] < 0 && v.init && v.init->type.is_array()) {
      v.type.array[0] = v.init->type.array[0];
    }
    declare(v.name, {v.type, v.qual.storage, v.qual.is_const, &v}, v.loc, true);
  }

  void declare(const std::string& name, Sym sym, Loc loc, bool global_scope = false) {
    auto& scope = global_scope ? scopes_.front() : scopes_.back();
    (void)loc;
    scope[name] = sym;
  }

  Sym* lookup(const std::string& name) {
    for (size_t k = scopes_.size(); k-- > 0;) {
      auto it = scopes_[k].find(name);
      if (it != scopes_[k].end()) return &it->second;
    }
    return nullptr;
  }

  void function(Function& f) {
    current_ = &f;
    scopes_.emplace_back();
    for (VarDecl& p : f.params) {
      if (p.init) expr(*p.init, &p.type), coerce(*p.init, p.type);
      if (!p.name.empty()) declare(p.name, {p.type, p.qual.storage, p.qual.is_const, &p}, p.loc);
    }
    statement(f.body);
    scopes_.pop_back();
    current_ = nullptr;
  }

  void statement(Stmt& s) {
    switch (s.kind) {
      case StmtKind::kBlock:
        scopes_.emplace_back();
        for (Stmt& c : s.body) statement(c);
        scopes_.pop_back();
        break;
      case StmtKind::kExpr:
        expr(s.expr);
        break;
      case StmtKind::kDecl:
        for (VarDecl& v : s.decls) {
          resolve_type(v.type, v.loc);
          if (v.init) {
            expr(*v.init, &v.type);
            coerce(*v.init, v.type);
            if (v.type.is_array() && v.type.array[0] < 0 && v.init->type.is_array()) {
              v.type.array[0] = v.init->type.array[0];
            }
          }
          declare(v.name, {v.type, v.qual.storage, v.qual.is_const, &v}, v.loc);
        }
        break;
      case StmtKind::kIf:
        condition(s.expr);
        for (Stmt& c : s.body) scoped(c);
        break;
      case StmtKind::kFor:
        scopes_.emplace_back();
        statement(s.body[0]);
        if (s.has_expr) condition(s.expr);
        if (s.has_step) expr(s.step);
        scoped(s.body[1]);
        scopes_.pop_back();
        break;
      case StmtKind::kWhile:
      case StmtKind::kDoWhile:
        condition(s.expr);
        scoped(s.body[0]);
        break;
      case StmtKind::kReturn:
        if (!current_) fail(s.loc, "return outside a function");
        if (s.has_expr) {
          if (current_->return_type.base == Base::kVoid) {
            fail(s.loc, "a void function cannot return a value");
          }
          expr(s.expr, &current_->return_type);
          coerce(s.expr, current_->return_type);
        } else if (current_->return_type.base != Base::kVoid) {
          fail(s.loc, "function '" + current_->name + "' must return a value");
        }
        break;
      case StmtKind::kSwitch:
        expr(s.expr);
        coerce(s.expr, scalar(Base::kInt));
        for (Stmt& c : s.body) {
          if (c.has_expr) expr(c.expr), coerce(c.expr, scalar(Base::kInt));
          scopes_.emplace_back();
          for (Stmt& x : c.body) statement(x);
          scopes_.pop_back();
        }
        break;
      default:
        break;
    }
  }

  void scoped(Stmt& s) {
    scopes_.emplace_back();
    statement(s);
    scopes_.pop_back();
  }

  void condition(Expr& e) {
    expr(e);
    if (e.type.is_vector()) {
      warn(e.loc, "vector condition reduced with all()");
      Expr call;
      call.kind = ExprKind::kBuiltin;
      call.name = "all";
      call.loc = e.loc;
      Type bv = with_base(e.type, Base::kBool);
      Expr inner = std::move(e);
      coerce(inner, bv);
      call.args.push_back(std::move(inner));
      call.type = scalar(Base::kBool);
      e = std::move(call);
      return;
    }
    coerce(e, scalar(Base::kBool));
  }

  // Makes e have type `to`: nothing, a retyped literal, or an implicit kCast.
  void coerce(Expr& e, const Type& to) {
    if (e.type == to || to.base == Base::kVoid || e.type.base == Base::kError) return;
    if (to.base == Base::kSampler && e.type.base == Base::kSampler) return;
    if (e.kind == ExprKind::kInitList) return;
    if (to.base == Base::kStruct || e.type.base == Base::kStruct || to.is_array() ||
        e.type.is_array()) {
      if (e.type.base == Base::kStruct && to.base == Base::kStruct && e.type.name == to.name &&
          e.type.array.size() == to.array.size()) {
        return;
      }
      if (to.base == Base::kStruct && e.type.is_scalar()) {  // (S)0
        e = make_cast(std::move(e), to);
        return;
      }
      fail(e.loc, "cannot convert " + type_text(e.type) + " to " + type_text(to));
    }
    if (!e.type.is_numeric() || !to.is_numeric()) {
      fail(e.loc, "cannot convert " + type_text(e.type) + " to " + type_text(to));
    }
    if (e.kind == ExprKind::kLiteral && to.is_scalar() && e.type.is_scalar()) {
      retype_literal(e, to.base);
      return;
    }
    if (e.kind == ExprKind::kLiteral && e.type.is_scalar() && to.base != e.type.base &&
        (to.is_vector() || to.matrix)) {
      retype_literal(e, to.base);
      if (e.type == to) return;
    }
    if (e.type.components() < to.components() && !e.type.is_scalar()) {
      if (!(e.type.matrix && to.matrix)) {
        fail(e.loc, "cannot convert " + type_text(e.type) + " to " + type_text(to));
      }
    }
    if (e.type.components() > to.components() && !to.is_scalar() && !e.type.matrix && !to.matrix) {
      warn(e.loc, "implicit truncation of " + type_text(e.type) + " to " + type_text(to));
    }
    e = make_cast(std::move(e), to);
  }

  static void retype_literal(Expr& e, Base to) {
    Base from = e.type.base;
    if (from == to) return;
    std::string& s = e.name;
    bool from_float = from == Base::kFloat || from == Base::kHalf || from == Base::kDouble ||
                      from == Base::kFixed;
    bool to_float =
        to == Base::kFloat || to == Base::kHalf || to == Base::kDouble || to == Base::kFixed;
    if (from == Base::kBool) {
      s = s == "true" ? (to_float ? "1.0" : "1") : (to_float ? "0.0" : "0");
    } else if (to == Base::kBool) {
      s = std::strtod(s.c_str(), nullptr) != 0 ? "true" : "false";
    } else if (!from_float && to_float) {
      long long v = std::strtoll(s.c_str(), nullptr, 0);
      s = std::to_string(v) + ".0";
    } else if (from_float && !to_float) {
      double v = std::strtod(s.c_str(), nullptr);
      // Folded only where the value is a whole number an int holds (1e30 or a NaN would be
      // undefined to convert, and no target's int takes it).
      bool whole = v >= -2147483648.0 && v <= 2147483647.0 &&
                   v == static_cast<double>(static_cast<long long>(v));
      if (!whole) {
        e.type = scalar(from);  // keep: the caller wraps a cast
        Expr inner = e;
        e = make_cast(std::move(inner), scalar(to));
        return;
      }
      s = std::to_string(static_cast<long long>(v));
    }
    e.type = scalar(to);
  }

  // ---- expressions ------------------------------------------------------------------------
  Type expr(Expr& e, const Type* expected = nullptr) {
    switch (e.kind) {
      case ExprKind::kLiteral:
        if (e.type.base == Base::kVoid) {
          e.type = scalar(e.name == "true" || e.name == "false" ? Base::kBool
                          : e.name.find_first_of(".eE") != std::string::npos &&
                                  e.name.rfind("0x", 0) != 0
                              ? Base::kFloat
                              : Base::kInt);
        }
        break;
      case ExprKind::kVar:
        var(e);
        break;
      case ExprKind::kUnary:
        unary(e);
        break;
      case ExprKind::kBinary:
        binary(e);
        break;
      case ExprKind::kAssign:
        assign(e);
        break;
      case ExprKind::kTernary: {
        if (!glsl_) {
          expr(e.args[0]);
          if (e.args[0].type.is_vector()) {  // HLSL/Cg: a component-wise choice
            Expr sel = builtin_node("select", {e.args[0], e.args[1], e.args[2]}, e.loc);
            for (size_t k = 1; k < 3; ++k) expr(sel.args[k]);
            Type c = common_type(
                {sel.args[1].type, sel.args[2].type, with_base(e.args[0].type, Base::kFloat)});
            c.rows = e.args[0].type.rows;
            sel.args[1].type.is_scalar() ? coerce(sel.args[1], c) : coerce(sel.args[1], c);
            coerce(sel.args[2], c);
            sel.type = c;
            e = std::move(sel);
            builtin_type(e);
            break;
          }
        }
        condition(e.args[0]);
        expr(e.args[1]);
        expr(e.args[2]);
        Type t;
        if (e.args[1].type.base == Base::kStruct || e.args[1].type.is_array()) {
          t = e.args[1].type;
        } else {
          t = common_type({e.args[1].type, e.args[2].type});
        }
        coerce(e.args[1], t);
        coerce(e.args[2], t);
        e.type = t;
        break;
      }
      case ExprKind::kCall:
        call(e);
        break;
      case ExprKind::kBuiltin:
        for (Expr& a : e.args) expr(a);
        builtin_type(e);
        break;
      case ExprKind::kConstruct:
        construct(e);
        break;
      case ExprKind::kCast:
        cast(e);
        break;
      case ExprKind::kIndex:
        index(e);
        break;
      case ExprKind::kMember:
        member(e);
        break;
      case ExprKind::kMatrixElement:
        expr(e.args[0]);
        e.type = e.name.size() == 2
                     ? scalar(e.args[0].type.base)
                     : vector(e.args[0].type.base, static_cast<int>(e.name.size() / 2));
        e.lvalue = e.args[0].lvalue;
        break;
      case ExprKind::kComma:
        for (Expr& a : e.args) expr(a);
        e.type = e.args.back().type;
        break;
      case ExprKind::kInitList:
        if (!expected) fail(e.loc, "an initialiser list needs a declared type");
        init_list(e, *expected);
        break;
    }
    return e.type;
  }

  void var(Expr& e) {
    Sym* s = lookup(e.name);
    if (s) {
      e.type = s->type;
      e.lvalue = !s->is_const && s->storage != Storage::kConst &&
                 (s->storage != Storage::kUniform || !glsl_);
      return;
    }
    Type t;
    if (e.name.rfind("gl_", 0) == 0 && glsl_builtin_variable(e.name, m_.stage, &t)) {
      e.type = t;
      e.lvalue = true;
      return;
    }
    fail(e.loc, "undeclared identifier '" + e.name + "'");
  }

  void unary(Expr& e) {
    Type t = expr(e.args[0]);
    const std::string& op = e.name;
    if (op == "!") {
      if (t.is_vector()) {
        e.kind = ExprKind::kBuiltin;
        e.name = "not";
        coerce(e.args[0], with_base(t, Base::kBool));
        e.type = with_base(t, Base::kBool);
        return;
      }
      coerce(e.args[0], scalar(Base::kBool));
      e.type = scalar(Base::kBool);
      return;
    }
    if (!t.is_numeric()) fail(e.loc, "operator " + op + " needs a number");
    if (op != "-" && op != "+" && op != "~" && !e.args[0].lvalue) {
      fail(e.loc, "operator " + op.substr(op[0] == 'p' ? 4 : 0, 2) + " needs an l-value");
    }
    e.type = t;
  }

  void binary(Expr& e) {
    Type a = expr(e.args[0]);
    Type b = expr(e.args[1]);
    const std::string& op = e.name;
    if (!a.is_numeric() || !b.is_numeric()) {
      if (a.base == Base::kStruct && b.base == Base::kStruct && (op == "==" || op == "!=")) {
        e.type = scalar(Base::kBool);
        return;
      }
      fail(e.loc, "operator " + op + " cannot take " + type_text(a) + " and " + type_text(b));
    }
    if (op == "&&" || op == "||" || op == "^^") {
      coerce(e.args[0], a.is_vector() ? with_base(a, Base::kBool) : scalar(Base::kBool));
      coerce(e.args[1], b.is_vector() ? with_base(b, Base::kBool) : scalar(Base::kBool));
      e.type = e.args[0].type;
      if (e.type.is_vector() || e.args[1].type.is_vector()) vector_logical(e);
      return;
    }
    if (op == "*" && e.glsl_op && (a.matrix || b.matrix) && !a.is_scalar() && !b.is_scalar()) {
      e.kind = ExprKind::kBuiltin;
      e.name = "mul";
      builtin_type(e);
      return;
    }
    Type c = common_type({a, b});
    if (op == "<<" || op == ">>" || op == "&" || op == "|" || op == "^" ||
        (op == "%" && c.is_integer())) {
      if (!a.is_integer() && a.base != Base::kBool) coerce(e.args[0], with_base(a, Base::kInt));
      if (!b.is_integer() && b.base != Base::kBool) coerce(e.args[1], with_base(b, Base::kInt));
      e.type =
          op == "<<" || op == ">>" ? e.args[0].type : common_type({e.args[0].type, e.args[1].type});
      if (op != "<<" && op != ">>") {
        shape(e.args[0], e.type);
        shape(e.args[1], e.type);
      }
      return;
    }
    if (op == "%") {  // float % is fmod in Cg/HLSL
      e.kind = ExprKind::kBuiltin;
      e.name = "fmod";
      builtin_type(e);
      return;
    }
    if (op == "<" || op == ">" || op == "<=" || op == ">=" || op == "==" || op == "!=") {
      shape(e.args[0], c);
      shape(e.args[1], c);
      if (!c.is_scalar() && !(e.glsl_op && (op == "==" || op == "!="))) {
        static const std::map<std::string, std::string> kRel = {
            {"<", "lessThan"},          {">", "greaterThan"}, {"<=", "lessThanEqual"},
            {">=", "greaterThanEqual"}, {"==", "equal"},      {"!=", "notEqual"}};
        e.kind = ExprKind::kBuiltin;
        e.name = kRel.at(op);
        e.type = with_base(c, Base::kBool);
        return;
      }
      e.type = scalar(Base::kBool);
      return;
    }
    // + - * / component-wise: operands take the common base; a scalar stays a scalar.
    // Cg/HLSL arithmetic on bools (any(v) + all(w), (a > b) * 2) counts them as ints.
    if (c.base == Base::kBool && !glsl_) c = with_base(c, Base::kInt);
    if (a.matrix && b.matrix && (a.rows != b.rows || a.cols != b.cols)) {
      fail(e.loc, "operator " + op + " on " + type_text(a) + " and " + type_text(b));
    }
    if (a.matrix != b.matrix && !a.is_scalar() && !b.is_scalar()) {
      fail(e.loc, "operator " + op + " on " + type_text(a) + " and " + type_text(b));
    }
    keep_shape(e.args[0], c);
    keep_shape(e.args[1], c);
    e.type = c;
  }

  // HLSL/Cg a && b, a || b, a ^^ b on bool vectors work per component (no short cut); GLSL
  // takes only scalar bools there. a ^^ b is notEqual(a, b); a && b is bvecN(vecN(a) *
  // vecN(b)) and a || b is bvecN(vecN(a) + vecN(b)) (a non-zero float converts to true).
  void vector_logical(Expr& e) {
    Type bt = e.args[0].type.is_vector() ? e.args[0].type : e.args[1].type;
    for (Expr& x : e.args) shape(x, bt);
    if (e.name == "^^") {
      e.kind = ExprKind::kBuiltin;
      e.name = "notEqual";
      e.type = bt;
      return;
    }
    Type ft = with_base(bt, Base::kFloat);
    Expr sum;
    sum.kind = ExprKind::kBinary;
    sum.name = e.name == "&&" ? "*" : "+";
    sum.loc = e.loc;
    sum.type = ft;
    for (Expr& x : e.args) {
      Expr c;
      c.kind = ExprKind::kConstruct;
      c.type = ft;
      c.loc = x.loc;
      c.args.push_back(std::move(x));
      sum.args.push_back(std::move(c));
    }
    Expr out;
    out.kind = ExprKind::kConstruct;
    out.type = bt;
    out.loc = e.loc;
    out.args.push_back(std::move(sum));
    e = std::move(out);
  }

  // Converts to c's base; scalars stay scalars, other shapes become c's shape.
  void keep_shape(Expr& x, const Type& c) {
    if (x.type.is_scalar()) {
      coerce(x, scalar(c.base));
    } else {
      coerce(x, c);
    }
  }
  void shape(Expr& x, const Type& c) { coerce(x, c); }

  void assign(Expr& e) {
    Type l = expr(e.args[0]);
    if (!e.args[0].lvalue) fail(e.args[0].loc, "assignment to something that is not an l-value");
    Type r = expr(e.args[1], &l);
    std::string op = e.name;
    if (op == "=") {
      coerce(e.args[1], l);
    } else if (op == "*=" && e.glsl_op && !r.is_scalar() && (l.matrix || r.matrix)) {
      // v *= M is v = v * M: a product, written as such.
      Expr lhs = e.args[0];
      Expr prod;
      prod.kind = ExprKind::kBuiltin;
      prod.name = "mul";
      prod.loc = e.loc;
      prod.args.push_back(std::move(lhs));
      prod.args.push_back(std::move(e.args[1]));
      builtin_type(prod);
      e.name = "=";
      e.args[1] = std::move(prod);
      coerce(e.args[1], l);
    } else {
      if (r.is_scalar()) {
        coerce(e.args[1], scalar(l.base));
      } else {
        coerce(e.args[1], l);
      }
    }
    e.type = l;
  }

  void call(Expr& e) {
    // Methods: tex.Sample(s, uv), a.length()
    if (!e.name.empty() && e.name[0] == '.') {
      method(e);
      return;
    }
    for (Expr& a : e.args) expr(a);
    auto range = functions_.equal_range(e.name);
    if (range.first != range.second) {
      Function* best = nullptr;
      int best_cost = 1 << 30;
      for (auto it = range.first; it != range.second; ++it) {
        Function* f = it->second;
        if (f->params.size() < e.args.size()) continue;
        size_t required = 0;
        for (auto& p : f->params) required += p.init ? 0 : 1;
        if (e.args.size() < required) continue;
        int cost = 0;
        for (size_t k = 0; k < e.args.size(); ++k) {
          const Type& pt = f->params[k].type;
          const Type& at = e.args[k].type;
          if (pt == at) continue;
          if (pt.base == Base::kSampler && at.base == Base::kSampler) continue;
          if (pt.is_numeric() && at.is_numeric() && pt.array.empty() && at.array.empty()) {
            cost += at.components() == pt.components() ? 1 : at.is_scalar() ? 2 : 4;
            continue;
          }
          if (pt.base == Base::kStruct && at.base == Base::kStruct && pt.name == at.name &&
              pt.array.size() == at.array.size()) {
            continue;
          }
          cost = 1 << 29;
        }
        if (cost < best_cost) best = f, best_cost = cost;
      }
      if (!best || best_cost >= (1 << 29)) {
        fail(e.loc, "no overload of '" + e.name + "' takes these arguments");
      }
      for (size_t k = 0; k < e.args.size(); ++k) {
        const VarDecl& p = best->params[k];
        Storage st = p.qual.storage;
        if (st == Storage::kOut || st == Storage::kInOut) {
          if (!e.args[k].lvalue)
            fail(e.args[k].loc, "argument to out parameter '" + p.name + "' is not an l-value");
          if (e.args[k].type != p.type && p.type.base != Base::kSampler) {
            warn(e.args[k].loc, "out argument converted");
          }
        } else if (p.type.base != Base::kSampler) {
          coerce(e.args[k], p.type);
        }
      }
      for (size_t k = e.args.size(); k < best->params.size(); ++k) {
        e.args.push_back(*best->params[k].init);
      }
      e.type = best->return_type;
      return;
    }
    if (structs_.count(e.name) && glsl_) {  // GLSL struct constructor
      Expr c;
      c.kind = ExprKind::kConstruct;
      c.type.base = Base::kStruct;
      c.type.name = e.name;
      c.loc = e.loc;
      c.args = std::move(e.args);
      e = std::move(c);
      construct(e);
      return;
    }
    builtin_call(e);
  }

  void method(Expr& e) {
    std::string name = e.name.substr(1);
    if (name == "length" && e.args.size() == 1) {
      expr(e.args[0]);
      if (!e.args[0].type.is_array() || e.args[0].type.array[0] < 0) {
        fail(e.loc, "length() needs a sized array");
      }
      int n = e.args[0].type.array[0];
      e = Expr{};
      e.kind = ExprKind::kLiteral;
      e.name = std::to_string(n);
      e.type = scalar(Base::kInt);
      return;
    }
    for (Expr& a : e.args) expr(a);
    // SM4 texture objects: t.Sample(s, uv) and friends sample the combined texture t.
    if (!e.args.empty() && e.args[0].type.base == Base::kSampler) {
      Expr obj = e.args[0];
      std::vector<Expr> rest(e.args.begin() + 1, e.args.end());
      Expr b;
      b.kind = ExprKind::kBuiltin;
      b.loc = e.loc;
      b.args.push_back(obj);
      if (name == "Sample" && rest.size() >= 2) {
        b.name = "texture";
        b.args.push_back(rest[1]);
      } else if (name == "SampleLevel" && rest.size() >= 3) {
        b.name = "textureLod";
        b.args.push_back(rest[1]);
        b.args.push_back(rest[2]);
      } else if (name == "SampleBias" && rest.size() >= 3) {
        b.name = "textureBias";
        b.args.push_back(rest[1]);
        b.args.push_back(rest[2]);
      } else if (name == "SampleGrad" && rest.size() >= 4) {
        b.name = "textureGrad";
        b.args.push_back(rest[1]);
        b.args.push_back(rest[2]);
        b.args.push_back(rest[3]);
      } else if ((name == "SampleCmp" || name == "SampleCmpLevelZero") && rest.size() >= 3) {
        b.name = "texture";
        obj.type.sampler = SamplerKind::k2DShadow;
        refine_sampler(b.args[0], SamplerKind::k2DShadow);
        Expr c;
        c.kind = ExprKind::kConstruct;
        c.type = vector(Base::kFloat, 3);
        c.loc = e.loc;
        c.args.push_back(rest[1]);
        c.args.push_back(rest[2]);
        expr(c);
        b.args.push_back(c);
      } else {
        fail(e.loc, "texture method '" + name + "' has no equivalent");
      }
      e = std::move(b);
      builtin_type(e);
      return;
    }
    fail(e.loc, "unknown method '" + name + "'");
  }

  Expr builtin_node(const std::string& name, std::vector<Expr> args, Loc loc) {
    Expr b;
    b.kind = ExprKind::kBuiltin;
    b.name = name;
    b.loc = loc;
    b.args = std::move(args);
    return b;
  }

  void refine_sampler(Expr& s, SamplerKind kind) {
    if (s.type.base != Base::kSampler) return;
    if (s.kind == ExprKind::kVar) {
      Sym* sym = lookup(s.name);
      if (sym && (sym->type.sampler == SamplerKind::kAny ||
                  (kind == SamplerKind::k2DShadow && sym->type.sampler == SamplerKind::k2D))) {
        sym->type.sampler = kind;
        if (sym->decl) sym->decl->type.sampler = kind;
        refined_ = true;
      }
      if (sym) s.type = sym->type;
    } else if (s.kind == ExprKind::kIndex && s.args[0].kind == ExprKind::kVar) {
      Sym* sym = lookup(s.args[0].name);
      if (sym && sym->type.sampler == SamplerKind::kAny) {
        sym->type.sampler = kind;
        if (sym->decl) sym->decl->type.sampler = kind;
        refined_ = true;
      }
      if (sym) s.type = element_type(sym->type);
    }
    if (s.type.sampler == SamplerKind::kAny) s.type.sampler = kind;
  }

  // Cg/HLSL tex* and GLSL texture* families, then the rest by name.
  void builtin_call(Expr& e) {
    std::string n = e.name;
    Loc loc = e.loc;
    auto& a = e.args;
    auto sw = [&](size_t k, const char* comps) { return swizzle_of(a[k], comps); };
    auto dims = [](SamplerKind k) {
      switch (k) {
        case SamplerKind::k1D:
        case SamplerKind::k1DShadow:
          return 1;
        case SamplerKind::k3D:
        case SamplerKind::kCube:
        case SamplerKind::kCubeShadow:
        case SamplerKind::k2DArray:
          return 3;
        default:
          return 2;
      }
    };
    if (!glsl_ && n.size() > 5 && (n[0] == 'h' || n[0] == 'f' || n[0] == 'x') && n[1] >= '1' &&
        n[1] <= '4' && n.compare(2, 3, "tex") == 0) {
      // Cg fp30/fp40 typed lookups: h4tex2D, f3tex2D, x1texRECT ... = tex2D(...).xyz
      int k = n[1] - '0';
      Expr inner = e;
      inner.name = n.substr(2);
      inner.kind = ExprKind::kCall;
      if (k == 4) {
        e = std::move(inner);
      } else {
        Expr s;
        s.kind = ExprKind::kMember;
        s.swizzle = true;
        s.name = std::string("xyzw").substr(0, static_cast<size_t>(k));
        s.loc = loc;
        s.args.push_back(std::move(inner));
        e = std::move(s);
      }
      expr(e);
      return;
    }
    if (!glsl_ && !a.empty() &&
        (n == "shadow2D" || n == "shadow2Dproj" || n == "shadow2DProj" || n == "shadow1D" ||
         n == "shadow1Dproj" || n == "shadow1DProj")) {
      // Cg's shadow2D(s, float3) / shadow2Dproj(s, float4) (Panda3D writes shadow2DProj):
      // depth comparisons, as tex2D / tex2Dproj on a shadow sampler.
      bool one = n[6] == '1';
      refine_sampler(a[0], one ? SamplerKind::k1DShadow : SamplerKind::k2DShadow);
      n = std::string(one ? "tex1D" : "tex2D") + (n.size() > 8 ? "proj" : "");
    }
    if (!glsl_ && n.rfind("tex", 0) == 0 && n.rfind("texture", 0) != 0 && n != "texelFetch") {
      static const std::map<std::string, SamplerKind> kKinds = {
          {"1D", SamplerKind::k1D},          {"2D", SamplerKind::k2D},
          {"3D", SamplerKind::k3D},          {"CUBE", SamplerKind::kCube},
          {"RECT", SamplerKind::kRect},      {"2DARRAY", SamplerKind::k2DArray},
          {"2DArray", SamplerKind::k2DArray}};
      std::string rest = n.substr(3);
      SamplerKind kind = SamplerKind::kAny;
      std::string variant;
      for (auto& [k, v] : kKinds) {
        if (rest.rfind(k, 0) == 0 && (variant.empty() || k.size() > 2)) {
          std::string tail = rest.substr(k.size());
          if (tail.empty() || tail == "proj" || tail == "lod" || tail == "bias" || tail == "grad" ||
              tail == "fetch" || tail == "size") {
            kind = v;
            variant = tail.empty() ? "plain" : tail;
          }
        }
      }
      if (kind == SamplerKind::kAny || a.empty()) fail(loc, "unknown texture function '" + n + "'");
      refine_sampler(a[0], kind);
      if (a[0].type.base != Base::kSampler) fail(a[0].loc, n + " needs a sampler");
      SamplerKind actual = a[0].type.sampler;
      int d = dims(kind);
      const char* cd = d == 1 ? "x" : d == 2 ? "xy" : "xyz";
      bool shadow = actual == SamplerKind::k2DShadow || actual == SamplerKind::k1DShadow;
      if (variant == "plain") {
        if (a.size() == 4) {
          e = builtin_node("textureGrad", {a[0], a[1], a[2], a[3]}, loc);
        } else if (a.size() == 2 && kind == SamplerKind::k2D && !glsl_ &&
                   a[1].type.components() >= 3 && a[1].type.is_vector()) {
          // Cg: tex2D(sampler2D, float3 szr) is a depth comparison.
          refine_sampler(a[0], SamplerKind::k2DShadow);
          Expr coord = a[1].type.rows == 3 ? a[1] : sw(1, "xyz");
          Expr t = builtin_node("texture", {a[0], coord}, loc);
          builtin_type(t);
          Expr c;
          c.kind = ExprKind::kConstruct;
          c.type = vector(Base::kFloat, 4);
          c.loc = loc;
          c.args.push_back(std::move(t));
          e = std::move(c);
          construct(e);
          return;
        } else {
          if (a.size() != 2) fail(loc, n + " takes 2 or 4 arguments");
          Expr coord = a[1];
          if (!shadow && a[1].type.rows > d && a[1].type.is_vector()) coord = sw(1, cd);
          e = builtin_node("texture", {a[0], coord}, loc);
        }
      } else if (variant == "proj") {
        if (shadow && a[1].type.rows == 4) {
          e = builtin_node("textureProj", {a[0], a[1]}, loc);
        } else if (kind == SamplerKind::kCube) {
          Expr div;
          div.kind = ExprKind::kBinary;
          div.name = "/";
          div.loc = loc;
          div.args = {sw(1, "xyz"), sw(1, "w")};
          e = builtin_node("texture", {a[0], div}, loc);
        } else {
          e = builtin_node("textureProj", {a[0], a[1]}, loc);
        }
      } else if (variant == "lod" || variant == "bias") {
        if (a.size() != 2) fail(loc, n + " takes a sampler and a float4");
        Expr coord = d == 1 ? sw(1, "x") : sw(1, cd);
        e = builtin_node(variant == "lod" ? "textureLod" : "textureBias", {a[0], coord, sw(1, "w")},
                         loc);
      } else if (variant == "grad") {
        if (a.size() != 4) fail(loc, n + " takes 4 arguments");
        e = builtin_node("textureGrad", {a[0], a[1], a[2], a[3]}, loc);
      } else if (variant == "fetch") {
        Expr c = sw(1, d == 1 ? "x" : cd);
        Expr lod = sw(1, "w");
        e = builtin_node("texelFetch", {a[0], c, lod}, loc);
      } else if (variant == "size") {
        e = builtin_node("textureSize", {a[0], a.size() > 1 ? a[1] : int_literal(0)}, loc);
      }
      for (Expr& x : e.args) expr(x);
      builtin_type(e);
      return;
    }
    if (glsl_ && (n.rfind("texture", 0) == 0 || n.rfind("shadow", 0) == 0) &&
        !neutral_rules().count(n)) {
      static const std::map<std::string, std::pair<SamplerKind, std::string>> kLegacy = [] {
        std::map<std::string, std::pair<SamplerKind, std::string>> m;
        const std::pair<const char*, SamplerKind> kinds[] = {
            {"1D", SamplerKind::k1D},       {"2D", SamplerKind::k2D},
            {"3D", SamplerKind::k3D},       {"Cube", SamplerKind::kCube},
            {"2DRect", SamplerKind::kRect}, {"2DArray", SamplerKind::k2DArray}};
        for (auto& [k, v] : kinds) {
          std::string t = std::string("texture") + k;
          m[t] = {v, "texture"};
          m[t + "Proj"] = {v, "textureProj"};
          m[t + "Lod"] = {v, "textureLod"};
          m[t + "ProjLod"] = {v, "textureProjLod"};
          m[t + "LodEXT"] = {v, "textureLod"};
          m[t + "ProjLodEXT"] = {v, "textureProjLod"};
          m[t + "GradARB"] = {v, "textureGrad"};
          m[t + "GradEXT"] = {v, "textureGrad"};
          m[t + "Grad"] = {v, "textureGrad"};
        }
        m["shadow1D"] = {SamplerKind::k1DShadow, "shadow"};
        m["shadow2D"] = {SamplerKind::k2DShadow, "shadow"};
        m["shadow2DProj"] = {SamplerKind::k2DShadow, "shadowProj"};
        m["shadow1DProj"] = {SamplerKind::k1DShadow, "shadowProj"};
        m["shadow2DEXT"] = {SamplerKind::k2DShadow, "shadow"};
        m["shadow2DProjEXT"] = {SamplerKind::k2DShadow, "shadowProj"};
        m["shadow2DLod"] = {SamplerKind::k2DShadow, "shadowLod"};
        m["textureOffset"] = {SamplerKind::kAny, "textureOffset"};
        return m;
      }();
      auto it = kLegacy.find(n);
      if (it == kLegacy.end()) fail(loc, "unknown texture function '" + n + "'");
      std::string f = it->second.second;
      if (f == "shadow" || f == "shadowProj" || f == "shadowLod") {
        Expr t = builtin_node(f == "shadow"       ? "texture"
                              : f == "shadowProj" ? "textureProj"
                                                  : "textureLod",
                              a, loc);
        builtin_type(t);
        Expr c;
        c.kind = ExprKind::kConstruct;
        c.type = vector(Base::kFloat, 4);
        c.loc = loc;
        c.args.push_back(std::move(t));
        e = std::move(c);
        construct(e);
        return;
      }
      if (f == "texture" && a.size() == 3) f = "textureBias";
      if (f == "textureProj" && a.size() == 3) f = "textureProjBias";
      e = builtin_node(f, a, loc);
      builtin_type(e);
      return;
    }
    if (glsl_ && n == "ftransform" && a.empty()) {  // the fixed-function transform
      Type m4 = matrix(Base::kFloat, 4, 4);
      Expr mvp;
      mvp.kind = ExprKind::kVar;
      mvp.name = "gl_ModelViewProjectionMatrix";
      mvp.loc = loc;
      Expr v = mvp;
      v.name = "gl_Vertex";
      expr(mvp);
      expr(v);
      e = builtin_node("mul", {mvp, v}, loc);
      builtin_type(e);
      return;
    }
    // DX9 HLSL intrinsics without a GLSL function, written with others.
    if (!glsl_ && (n == "D3DCOLORtoUBYTE4" || n == "rcp" || n == "dst")) {
      if (a.size() != (n == "dst" ? 2u : 1u)) fail(loc, n + ": wrong number of arguments");
      auto lit = [&](const char* text) {
        Expr l;
        l.kind = ExprKind::kLiteral;
        l.name = text;
        l.type = scalar(Base::kFloat);
        l.loc = loc;
        return l;
      };
      auto bin = [&](const char* op, Expr x, Expr y) {
        Expr b;
        b.kind = ExprKind::kBinary;
        b.name = op;
        b.loc = loc;
        b.args.push_back(std::move(x));
        b.args.push_back(std::move(y));
        return b;
      };
      Expr out;
      out.kind = ExprKind::kConstruct;
      out.loc = loc;
      if (n == "rcp") {  // 1 / x
        e = bin("/", lit("1.0"), a[0]);
      } else if (n == "D3DCOLORtoUBYTE4") {  // blend indices packed as a D3DCOLOR (BGRA)
        if (!a[0].type.is_vector() || a[0].type.rows != 4) fail(loc, n + " takes a float4");
        out.type = vector(Base::kInt, 4);
        out.args.push_back(bin("*", sw(0, "zyxw"), lit("255.001953")));
        e = std::move(out);
      } else {  // dst(a, b) = (1, a.y * b.y, a.z, b.w)
        out.type = vector(Base::kFloat, 4);
        out.args.push_back(lit("1.0"));
        out.args.push_back(bin("*", sw(0, "y"), sw(1, "y")));
        out.args.push_back(sw(0, "z"));
        out.args.push_back(sw(1, "w"));
        e = std::move(out);
      }
      expr(e);
      return;
    }
    // Everything else: rename and type.
    if (!glsl_) {
      auto it = cg_names().find(n);
      if (it != cg_names().end())
        n = it->second;
      else if (is_glsl_only_name(n))
        fail(loc, "'" + n + "' is GLSL; " + ir::dialect_name(m_.dialect) + " has no such function");
    } else {
      if (n == "atan2" || n == "saturate" || n == "lerp" || n == "frac" || n == "mul" ||
          n == "rsqrt" || n == "clip" || n == "lit" || n == "fmod" || n == "sincos") {
        fail(loc, "undeclared function '" + n + "' (a Cg/HLSL name; GLSL has none)");
      }
      if (n == "atan" && a.size() == 2) n = "atan2";
    }
    if (n == "noise" || n == "noise1" || n == "noise2" || n == "noise3" || n == "noise4") {
      fail(loc, "'" + n + "' has no equivalent in the targets (GLSL ES lacks noise)");
    }
    if (!neutral_rules().count(n)) fail(loc, "undeclared function '" + e.name + "'");
    // Direct3D's y runs down the screen, OpenGL's up: HLSL's ddy(x) is -dFdy(x). (Cg follows
    // the OpenGL profiles' window coordinates, as its WPOS does.)
    bool flip = m_.dialect == Dialect::kHlsl && e.name.rfind("ddy", 0) == 0;
    e.kind = ExprKind::kBuiltin;
    e.name = n;
    builtin_type(e);
    if (flip) {
      Expr neg;
      neg.kind = ExprKind::kUnary;
      neg.name = "-";
      neg.loc = loc;
      neg.type = e.type;
      neg.args.push_back(std::move(e));
      e = std::move(neg);
    }
  }

  static Expr zero_literal(Base b, Loc loc) {
    Expr z;
    z.kind = ExprKind::kLiteral;
    bool floating =
        b == Base::kHalf || b == Base::kFixed || b == Base::kFloat || b == Base::kDouble;
    z.name = b == Base::kBool ? "false" : floating ? "0.0" : "0";
    z.type = scalar(b == Base::kBool ? Base::kBool : floating ? b : Base::kInt);
    z.loc = loc;
    return z;
  }

  // Zero of any type but an array of arrays: a literal, or a cast of one (a struct's cast
  // is its zero).
  static Expr zero_of(const Type& t, Loc loc) {
    if (t.is_array()) {
      Expr a;
      a.kind = ExprKind::kConstruct;
      a.type = t;
      a.loc = loc;
      for (int k = 0; k < t.array[0]; ++k) a.args.push_back(zero_of(element_type(t), loc));
      return a;
    }
    Expr z = zero_literal(t.base == Base::kStruct ? Base::kInt : t.base, loc);
    if (t.is_scalar()) return z;
    Expr c = make_cast(std::move(z), t);
    c.implicit = false;
    return c;
  }

  static Expr int_literal(int v) {
    Expr l;
    l.kind = ExprKind::kLiteral;
    l.name = std::to_string(v);
    l.type = scalar(Base::kInt);
    return l;
  }

  void need_args(const Expr& e, size_t lo, size_t hi) {
    if (e.args.size() < lo || e.args.size() > hi) {
      fail(e.loc, e.name + " takes " + std::to_string(lo) +
                      (hi != lo ? " to " + std::to_string(hi) : "") + " argument" +
                      (hi > 1 ? "s" : "") + ", given " + std::to_string(e.args.size()));
    }
  }

  static Base float_base(Base b) {
    return b == Base::kHalf || b == Base::kFixed || b == Base::kDouble || b == Base::kFloat
               ? b
               : Base::kFloat;
  }

  // Types a kBuiltin whose arguments are already typed.
  void builtin_type(Expr& e) {
    auto rule_it = neutral_rules().find(e.name);
    if (rule_it == neutral_rules().end()) fail(e.loc, "unknown built-in '" + e.name + "'");
    Rule rule = rule_it->second;
    auto& a = e.args;
    for (Expr& x : a) {
      if (x.type.base == Base::kVoid && x.kind != ExprKind::kLiteral)
        expr(x);
      else if (x.type.base == Base::kVoid)
        expr(x);
    }
    std::vector<Type> types;
    for (Expr& x : a) types.push_back(x.type);
    switch (rule) {
      case Rule::kGen:
      case Rule::kGenFloat:
      case Rule::kScalar:
      case Rule::kBoolVec: {
        static const std::map<std::string, std::pair<size_t, size_t>> kArity = {
            {"clamp", {3, 3}},         {"mix", {3, 3}},         {"smoothstep", {3, 3}},
            {"faceforward", {3, 3}},   {"min", {2, 2}},         {"max", {2, 2}},
            {"pow", {2, 2}},           {"step", {2, 2}},        {"atan2", {2, 2}},
            {"mod", {2, 2}},           {"fmod", {2, 2}},        {"reflect", {2, 2}},
            {"dot", {2, 2}},           {"distance", {2, 2}},    {"lessThan", {2, 2}},
            {"lessThanEqual", {2, 2}}, {"greaterThan", {2, 2}}, {"greaterThanEqual", {2, 2}},
            {"equal", {2, 2}},         {"notEqual", {2, 2}}};
        auto ar = kArity.find(e.name);
        if (ar != kArity.end())
          need_args(e, ar->second.first, ar->second.second);
        else
          need_args(e, 1, 1);
        for (const Type& t : types) {
          if (!t.is_numeric() || t.is_array()) {
            fail(e.loc, e.name + " cannot take " + type_text(t));
          }
        }
        Type c = common_type(types);
        if (rule == Rule::kGenFloat || rule == Rule::kScalar) c.base = float_base(c.base);
        if (e.name == "not" || e.name == "any" || e.name == "all") c.base = Base::kBool;
        // Where every language has a scalar form (mix(v, w, t), max(v, 0.0), clamp(v, lo, hi),
        // step(edge, v), smoothstep(lo, hi, v)), a scalar argument stays a scalar.
        static const std::map<std::string, std::vector<size_t>> kScalarOk = {
            {"mix", {2}},      {"min", {1}},  {"max", {1}},
            {"clamp", {1, 2}}, {"step", {0}}, {"smoothstep", {0, 1}}};
        auto scalar_ok = kScalarOk.find(e.name);
        for (size_t k = 0; k < a.size(); ++k) {
          bool keep = scalar_ok != kScalarOk.end() && a[k].type.is_scalar() && !c.matrix &&
                      std::find(scalar_ok->second.begin(), scalar_ok->second.end(), k) !=
                          scalar_ok->second.end();
          coerce(a[k], keep ? scalar(c.base) : c);
        }
        e.type = rule == Rule::kScalar    ? scalar(c.base)
                 : rule == Rule::kBoolVec ? with_base(c, Base::kBool)
                                          : c;
        return;
      }
      case Rule::kBool: {
        need_args(e, 1, 1);
        if (a[0].type.is_vector())
          coerce(a[0], with_base(a[0].type, Base::kBool));
        else
          coerce(a[0], scalar(Base::kBool));
        e.type = scalar(Base::kBool);
        return;
      }
      case Rule::kVoid:
        need_args(e, 1, 1);
        coerce(a[0], with_base(a[0].type, float_base(a[0].type.base)));
        e.type = Type{};
        return;
      case Rule::kSpecial:
        break;
    }
    const std::string& n = e.name;
    if (n == "mul") {
      need_args(e, 2, 2);
      Type x = a[0].type, y = a[1].type;
      Base b = float_base(common_type({x, y}).base);
      if (x.is_scalar() || y.is_scalar()) {
        e.kind = ExprKind::kBinary;
        e.name = "*";
        binary(e);
        return;
      }
      if (!x.matrix && !y.matrix) {  // mul(v, v) is a dot product
        e.name = "dot";
        builtin_type(e);
        return;
      }
      if (x.matrix && y.matrix) {
        int inner = std::min(x.cols, y.rows);
        coerce(a[0], matrix(b, x.rows, inner));
        coerce(a[1], matrix(b, inner, y.cols));
        e.type = matrix(b, x.rows, y.cols);
      } else if (x.matrix) {  // M * column vector
        int inner = std::min(static_cast<int>(x.cols), static_cast<int>(y.rows));
        coerce(a[0], inner == x.cols ? with_base(x, b) : matrix(b, x.rows, inner));
        coerce(a[1], vector(b, inner));
        e.type = x.rows == 1 ? scalar(b) : vector(b, x.rows);
      } else {  // row vector * M
        int inner = std::min(static_cast<int>(x.rows), static_cast<int>(y.rows));
        coerce(a[0], vector(b, inner));
        coerce(a[1], inner == y.rows ? with_base(y, b) : matrix(b, inner, y.cols));
        e.type = y.cols == 1 ? scalar(b) : vector(b, y.cols);
      }
      return;
    }
    if (n == "matrixCompMult") {
      need_args(e, 2, 2);
      e.kind = ExprKind::kBinary;
      e.name = "*";
      e.glsl_op = false;
      binary(e);
      return;
    }
    if (n == "cross") {
      need_args(e, 2, 2);
      Type v = vector(float_base(common_type(types).base), 3);
      coerce(a[0], v);
      coerce(a[1], v);
      e.type = v;
      return;
    }
    if (n == "refract") {
      need_args(e, 3, 3);
      Type c = common_type({types[0], types[1]});
      c.base = float_base(c.base);
      coerce(a[0], c);
      coerce(a[1], c);
      coerce(a[2], scalar(c.base));
      e.type = c;
      return;
    }
    if (n == "transpose" || n == "inverse" || n == "determinant") {
      need_args(e, 1, 1);
      if (!types[0].matrix) fail(e.loc, n + " needs a matrix");
      if (n != "transpose" && types[0].rows != types[0].cols)
        fail(e.loc, n + " needs a square matrix");
      coerce(a[0], with_base(types[0], float_base(types[0].base)));
      e.type = n == "transpose" ? matrix(float_base(types[0].base), types[0].cols, types[0].rows)
               : n == "inverse" ? a[0].type
                                : scalar(float_base(types[0].base));
      return;
    }
    if (n == "outerProduct") {
      need_args(e, 2, 2);
      e.type = matrix(Base::kFloat, types[0].rows, types[1].rows);
      coerce(a[0], vector(Base::kFloat, types[0].rows));
      coerce(a[1], vector(Base::kFloat, types[1].rows));
      return;
    }
    if (n == "lit") {
      need_args(e, 3, 3);
      for (Expr& x : a) coerce(x, scalar(Base::kFloat));
      e.type = vector(Base::kFloat, 4);
      return;
    }
    if (n == "sincos") {
      need_args(e, 3, 3);
      Type c = with_base(types[0], float_base(types[0].base));
      coerce(a[0], c);
      e.type = Type{};
      return;
    }
    if (n == "modf" || n == "frexp") {
      need_args(e, 2, 2);
      Type c = with_base(types[0], float_base(types[0].base));
      coerce(a[0], c);
      e.type = c;
      return;
    }
    if (n == "ldexp") {
      need_args(e, 2, 2);
      Type c = with_base(types[0], float_base(types[0].base));
      coerce(a[0], c);
      coerce(a[1], c);
      e.type = c;
      return;
    }
    if (n == "select") {  // select(cond, a, b): component-wise ?:
      need_args(e, 3, 3);
      Type c = common_type({types[1], types[2]});
      coerce(a[1], c);
      coerce(a[2], c);
      coerce(a[0], with_base(c, Base::kBool));
      e.type = c;
      return;
    }
    // Textures.
    if (a.empty() || a[0].type.base != Base::kSampler) fail(e.loc, n + " needs a sampler");
    SamplerKind k = a[0].type.sampler;
    if (k == SamplerKind::kAny) {
      refine_sampler(a[0], SamplerKind::k2D);
      k = a[0].type.sampler;
    }
    bool shadow =
        k == SamplerKind::k1DShadow || k == SamplerKind::k2DShadow || k == SamplerKind::kCubeShadow;
    int d = k == SamplerKind::k1D || k == SamplerKind::k1DShadow ? 1
            : k == SamplerKind::k3D || k == SamplerKind::kCube || k == SamplerKind::kCubeShadow ||
                    k == SamplerKind::k2DArray
                ? 3
                : 2;
    int coord = d + (shadow ? 1 : 0);
    if (k == SamplerKind::k1DShadow) coord = 3;  // GLSL: vec3 for sampler1DShadow
    if (n == "textureProj" || n == "textureProjLod" || n == "textureProjBias") {
      int c = a.size() > 1 && a[1].type.rows == 4 ? 4 : d + 1;
      if (shadow) c = 4;
      if (a.size() > 1) coerce(a[1], c == 1 ? scalar(Base::kFloat) : vector(Base::kFloat, c));
    } else if (n == "texelFetch") {
      if (a.size() > 1) coerce(a[1], d == 1 ? scalar(Base::kInt) : vector(Base::kInt, d));
      if (a.size() > 2) coerce(a[2], scalar(Base::kInt));
    } else if (n == "textureSize") {
      if (a.size() > 1) coerce(a[1], scalar(Base::kInt));
      e.type = d == 1 ? scalar(Base::kInt)
                      : vector(Base::kInt, d == 3 && k == SamplerKind::kCube ? 2 : d);
      return;
    } else if (a.size() > 1) {
      coerce(a[1], coord == 1 ? scalar(Base::kFloat) : vector(Base::kFloat, coord));
    }
    if (n == "textureLod" || n == "textureBias" || n == "textureProjLod" ||
        n == "textureProjBias") {
      need_args(e, 3, 3);
      coerce(a[2], scalar(Base::kFloat));
    } else if (n == "textureGrad") {
      need_args(e, 4, 4);
      Type g = d == 1 ? scalar(Base::kFloat)
                      : vector(Base::kFloat, d == 3 && k == SamplerKind::k2DArray ? 2 : d);
      coerce(a[2], g);
      coerce(a[3], g);
    } else if (n == "texture" || n == "textureProj") {
      need_args(e, 2, 2);
    }
    e.type = shadow ? scalar(Base::kFloat) : vector(Base::kFloat, 4);
  }

  void construct(Expr& e) {
    Type& t = e.type;
    resolve_type(t, e.loc);
    for (Expr& a : e.args) expr(a);
    if (t.is_array()) {
      Type el = element_type(t);
      if (t.array[0] < 0) t.array[0] = static_cast<int>(e.args.size());
      for (Expr& a : e.args) coerce(a, el);
      return;
    }
    if (t.base == Base::kStruct) {
      const StructDef* s = structs_.at(t.name);
      if (s->members.size() != e.args.size()) {
        fail(e.loc, "constructor of '" + t.name + "' needs " + std::to_string(s->members.size()) +
                        " arguments");
      }
      for (size_t k = 0; k < e.args.size(); ++k) coerce(e.args[k], s->members[k].type);
      return;
    }
    if (!t.is_numeric()) fail(e.loc, "cannot construct " + type_text(t));
    int total = 0;
    for (Expr& a : e.args) {
      if (!a.type.is_numeric() || a.type.is_array()) {
        fail(a.loc, "constructor argument of type " + type_text(a.type));
      }
      total += a.type.components();
      if (a.kind == ExprKind::kLiteral && a.type.base != t.base && t.is_floating()) {
        retype_literal(a, t.base);
      }
    }
    if (e.args.empty()) fail(e.loc, "constructor of " + type_text(t) + " without arguments");
    bool single = e.args.size() == 1;
    if (single && t.matrix && e.args[0].type.is_scalar() && !glsl_) {
      // HLSL/Cg float2x2(x) sets every element to x, as the cast (float2x2)x does; GLSL's
      // mat2(x) is x on the diagonal. The IR keeps GLSL's meaning for the constructor.
      Expr c = make_cast(std::move(e.args[0]), t);
      c.implicit = false;
      c.loc = e.loc;
      e = std::move(c);
      return;
    }
    if (single && (e.args[0].type.is_scalar() || (t.matrix && e.args[0].type.matrix))) return;
    if (total < t.components()) {
      fail(e.loc, "too few components to construct " + type_text(t) + " (" + std::to_string(total) +
                      " given)");
    }
    if (total > t.components() && !(single && !e.args[0].type.matrix)) {
      // GLSL allows vec3(v4); Cg/HLSL: extra components are an error, but be lenient for the
      // single-argument case only.
      if (!single) fail(e.loc, "too many components to construct " + type_text(t));
    }
  }

  void cast(Expr& e) {
    resolve_type(e.type, e.loc);
    Type from = expr(e.args[0]);
    const Type& to = e.type;
    if (from == to) {
      if (e.implicit) {
        Expr inner = std::move(e.args[0]);
        e = std::move(inner);
      }
      return;
    }
    if (to.base == Base::kStruct) {
      if (!from.is_scalar()) fail(e.loc, "cannot cast " + type_text(from) + " to " + to.name);
      return;
    }
    if (to.is_array() && to.array.size() == 1 && !from.is_array() && !from.matrix &&
        from.is_numeric() && element_type(to).is_scalar() && to.array[0] > 0 &&
        to.array[0] <= from.components() &&
        (e.args[0].kind == ExprKind::kVar || e.args[0].kind == ExprKind::kMember ||
         e.args[0].kind == ExprKind::kIndex)) {
      // HLSL (float[3])v, (int[4])indices: the array of v's first components
      Type el = element_type(to);
      Expr c;
      c.kind = ExprKind::kConstruct;
      c.type = to;
      c.loc = e.loc;
      for (int k = 0; k < to.array[0]; ++k) {
        Expr m = e.args[0];
        if (from.is_vector()) {
          Expr s;
          s.kind = ExprKind::kMember;
          s.name = std::string(1, "xyzw"[k]);
          s.swizzle = true;
          s.type = scalar(from.base);
          s.loc = e.loc;
          s.args.push_back(std::move(m));
          m = std::move(s);
        }
        coerce(m, el);
        c.args.push_back(std::move(m));
      }
      e = std::move(c);
      return;
    }
    if (!from.is_numeric() || !to.is_numeric() || from.is_array() || to.is_array()) {
      fail(e.loc, "cannot cast " + type_text(from) + " to " + type_text(to));
    }
    if (e.args[0].kind == ExprKind::kLiteral && from.is_scalar() && to.is_scalar()) {
      retype_literal(e.args[0], to.base);
      if (e.args[0].type == to && e.args[0].kind == ExprKind::kLiteral) {
        if (e.implicit) {
          Expr inner = std::move(e.args[0]);
          e = std::move(inner);
        }
      }
    }
  }

  void index(Expr& e) {
    Type b = expr(e.args[0]);
    Type i = expr(e.args[1]);
    if (!i.is_scalar() || !(i.is_integer() || i.is_floating() || i.base == Base::kBool)) {
      fail(e.args[1].loc, "array index must be an integer");
    }
    if (!i.is_integer()) coerce(e.args[1], scalar(Base::kInt));
    e.lvalue = e.args[0].lvalue;
    if (b.is_array()) {
      e.type = element_type(b);
    } else if (b.matrix) {
      e.type = e.matrix_row ? vector(b.base, b.cols) : vector(b.base, b.rows);
    } else if (b.is_vector()) {
      e.type = scalar(b.base);
    } else {
      fail(e.loc, "cannot index " + type_text(b));
    }
  }

  void member(Expr& e) {
    Type b = expr(e.args[0]);
    e.lvalue = e.args[0].lvalue;
    if (b.base == Base::kStruct && !b.is_array()) {
      const StructDef* s = structs_.at(b.name);
      for (const VarDecl& m : s->members) {
        if (m.name == e.name) {
          e.type = m.type;
          return;
        }
      }
      fail(e.loc, "'" + b.name + "' has no member '" + e.name + "'");
    }
    if (b.matrix && !e.name.empty() && e.name[0] == '_') {
      // HLSL ._m00_m11 (0-based) or ._11_22 (1-based)
      std::string pairs;
      const std::string& s = e.name;
      size_t k = 0;
      while (k < s.size()) {
        if (s[k] != '_') fail(e.loc, "bad matrix member '" + s + "'");
        ++k;
        bool zero = k < s.size() && s[k] == 'm';
        if (zero) ++k;
        if (k + 2 > s.size() || !std::isdigit(static_cast<unsigned char>(s[k])) ||
            !std::isdigit(static_cast<unsigned char>(s[k + 1]))) {
          fail(e.loc, "bad matrix member '" + s + "'");
        }
        int r = s[k] - '0' - (zero ? 0 : 1), c = s[k + 1] - '0' - (zero ? 0 : 1);
        if (r < 0 || c < 0 || r >= b.rows || c >= b.cols)
          fail(e.loc, "matrix member '" + s + "' out of range");
        pairs += static_cast<char>('0' + r);
        pairs += static_cast<char>('0' + c);
        k += 2;
      }
      if (pairs.size() > 8) fail(e.loc, "matrix member '" + s + "' has more than 4 elements");
      e.kind = ExprKind::kMatrixElement;
      e.name = pairs;
      e.type =
          pairs.size() == 2 ? scalar(b.base) : vector(b.base, static_cast<int>(pairs.size() / 2));
      return;
    }
    if (e.kind == ExprKind::kMatrixElement) return;
    if ((b.is_vector() || b.is_scalar()) && b.array.empty()) {
      static const std::string kSets[] = {"xyzw", "rgba", "stpq"};
      const std::string& s = e.name;
      if (s.empty() || s.size() > 4) fail(e.loc, "bad swizzle '." + s + "'");
      std::string norm;
      for (const std::string& set : kSets) {
        norm.clear();
        for (char c : s) {
          size_t p = set.find(c);
          if (p == std::string::npos) break;
          norm += "xyzw"[p];
        }
        if (norm.size() == s.size()) break;
      }
      if (norm.size() != s.size()) fail(e.loc, "bad swizzle '." + s + "' on " + type_text(b));
      for (char c : norm) {
        if (static_cast<int>(std::string("xyzw").find(c)) >= b.rows) {
          fail(e.loc, "swizzle '." + s + "' out of range for " + type_text(b));
        }
      }
      std::set<char> seen(norm.begin(), norm.end());
      if (seen.size() != norm.size()) e.lvalue = false;
      e.name = norm;
      e.swizzle = true;
      e.type = norm.size() == 1 ? scalar(b.base) : vector(b.base, static_cast<int>(norm.size()));
      return;
    }
    fail(e.loc, "'." + e.name + "' on " + type_text(b));
  }

  // Flat or nested { } initialisers: arrays of vectors from scalars, structs, vectors.
  void init_list(Expr& e, const Type& t) {
    std::vector<Expr*> leaves;
    std::function<void(Expr&)> flatten = [&](Expr& x) {
      if (x.kind == ExprKind::kInitList) {
        for (Expr& c : x.args) flatten(c);
      } else {
        leaves.push_back(&x);
      }
    };
    if (t.is_array()) {
      Type el = element_type(t);
      std::vector<Expr> items;
      bool nested = !e.args.empty();
      for (Expr& c : e.args) {
        if (c.kind != ExprKind::kInitList) {
          expr(c, &el);
          if (c.type != el &&
              !(c.type.is_numeric() && el.is_numeric() && c.type.components() == el.components())) {
            nested = false;
          }
        }
      }
      if (nested || (!e.args.empty() && el.base == Base::kStruct)) {
        for (Expr& c : e.args) {
          if (c.kind == ExprKind::kInitList)
            init_list(c, el);
          else
            coerce(c, el);
          items.push_back(std::move(c));
        }
      } else {
        flatten(e);
        for (Expr* l : leaves) expr(*l, &el);
        size_t per = static_cast<size_t>(el.components());
        size_t k = 0;
        while (k < leaves.size()) {
          Expr c;
          c.kind = ExprKind::kConstruct;
          c.type = el;
          c.row_major = !glsl_;
          c.loc = leaves[k]->loc;
          size_t got = 0;
          while (k < leaves.size() && got < per) {
            got += static_cast<size_t>(leaves[k]->type.components());
            c.args.push_back(*leaves[k++]);
          }
          if (got < per && k == leaves.size()) {
            // { 1, 2, 3 } for float2 a[2]: the rest is zero, as in C (and fxc).
            warn(e.loc, "initialiser does not fill the last " + type_text(el) + "; the rest is 0");
            for (; got < per; ++got) c.args.push_back(zero_literal(el.base, c.loc));
          }
          if (got != per) fail(e.loc, "initialiser does not fill " + type_text(el));
          if (per == 1) {
            Expr one = c.args[0];
            coerce(one, el);
            items.push_back(std::move(one));
          } else {
            construct(c);
            items.push_back(std::move(c));
          }
        }
      }
      Type at = t;
      if (at.array[0] < 0) at.array[0] = static_cast<int>(items.size());
      if (static_cast<int>(items.size()) < at.array[0] && !items.empty()) {
        warn(e.loc, "initialiser has " + std::to_string(items.size()) + " of the " +
                        std::to_string(at.array[0]) + " elements; the rest are 0");
        while (static_cast<int>(items.size()) < at.array[0]) items.push_back(zero_of(el, e.loc));
      }
      if (static_cast<int>(items.size()) != at.array[0]) {
        fail(e.loc, "initialiser has " + std::to_string(items.size()) + " elements, " +
                        type_text(at) + " needs " + std::to_string(at.array[0]));
      }
      e.args = std::move(items);
      e.type = at;
      return;
    }
    if (t.base == Base::kStruct) {
      const StructDef* s = structs_.at(t.name);
      if (e.args.size() < s->members.size() && !e.args.empty()) {
        warn(e.loc, "initialiser of '" + t.name + "' has " + std::to_string(e.args.size()) +
                        " of its " + std::to_string(s->members.size()) +
                        " members; the rest are 0");
        while (e.args.size() < s->members.size())
          e.args.push_back(zero_of(s->members[e.args.size()].type, e.loc));
      }
      if (e.args.size() != s->members.size()) {
        fail(e.loc, "initialiser of '" + t.name + "' needs " + std::to_string(s->members.size()) +
                        " elements");
      }
      for (size_t k = 0; k < e.args.size(); ++k) {
        const Type& mt = s->members[k].type;
        if (e.args[k].kind == ExprKind::kInitList)
          init_list(e.args[k], mt);
        else
          expr(e.args[k], &mt), coerce(e.args[k], mt);
      }
      e.type = t;
      return;
    }
    // scalar / vector / matrix: a constructor
    flatten(e);
    Expr c;
    c.kind = ExprKind::kConstruct;
    c.type = t;
    c.row_major = !glsl_;
    c.loc = e.loc;
    for (Expr* l : leaves) c.args.push_back(*l);
    if (c.args.size() > 1 && t.is_numeric()) {
      int got = 0;
      for (Expr& a : c.args) got += expr(a).components();
      if (got < t.components()) {
        // static float4 v = {0, 0, 1};: the rest is zero, as in C (and fxc).
        warn(e.loc, "initialiser gives " + std::to_string(got) + " of the " +
                        std::to_string(t.components()) + " components of " + type_text(t) +
                        "; the rest are 0");
        for (; got < t.components(); ++got) c.args.push_back(zero_literal(t.base, e.loc));
      }
    }
    if (c.args.size() == 1) {
      Expr one = c.args[0];
      expr(one);
      coerce(one, t);
      e = std::move(one);
      return;
    }
    construct(c);
    e = std::move(c);
  }

  Module& m_;
  std::vector<Diag>* diags_;
  bool glsl_ = false;
  bool refined_ = false;
  std::map<std::string, const StructDef*> structs_;
  std::multimap<std::string, Function*> functions_;
  std::vector<std::unordered_map<std::string, Sym>> scopes_;  // looked up for every name
  Function* current_ = nullptr;

 public:
  bool refined() const { return refined_; }
};

}  // namespace

void check(Module& module, std::vector<Diag>* diags) {
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<Diag> local;
    Checker c(module, pass == 0 ? diags : &local);
    c.run();
    if (!c.refined()) break;
  }
}

}  // namespace sx3d::slc::ir

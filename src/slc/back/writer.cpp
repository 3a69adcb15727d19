// GCC 12 reports a false -Wrestrict inside std::string concatenation (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "base/error.h"
#include "slc/back/back.h"
#include "slc/ir/analysis.h"
#include "slc/ir/resolve.h"

namespace sx3d::slc::back {
namespace {

using namespace ir;

[[noreturn]] void fail(Loc loc, const std::string& message) {
  throw ParseError(SourceLocation{"", loc.line, loc.column}, message);
}

enum Prec {
  kComma = 1,
  kAssignP,
  kTernaryP,
  kOrP,
  kXorP,
  kAndP,
  kBitOrP,
  kBitXorP,
  kBitAndP,
  kEqualityP,
  kRelationalP,
  kShiftP,
  kAdditiveP,
  kMultiplicativeP,
  kUnaryP,
  kPostfixP,
  kPrimaryP
};

int binary_prec(const std::string& op) {
  static const std::map<std::string, int> k = {
      {"||", kOrP},           {"^^", kXorP},           {"&&", kAndP},
      {"|", kBitOrP},         {"^", kBitXorP},         {"&", kBitAndP},
      {"==", kEqualityP},     {"!=", kEqualityP},      {"<", kRelationalP},
      {">", kRelationalP},    {"<=", kRelationalP},    {">=", kRelationalP},
      {"<<", kShiftP},        {">>", kShiftP},         {"+", kAdditiveP},
      {"-", kAdditiveP},      {"*", kMultiplicativeP}, {"/", kMultiplicativeP},
      {"%", kMultiplicativeP}};
  return k.at(op);
}

const std::set<std::string>& glsl_reserved() {
  static const std::set<std::string> k = {"attribute",
                                          "const",
                                          "uniform",
                                          "varying",
                                          "layout",
                                          "centroid",
                                          "flat",
                                          "smooth",
                                          "noperspective",
                                          "patch",
                                          "sample",
                                          "break",
                                          "continue",
                                          "do",
                                          "for",
                                          "while",
                                          "switch",
                                          "case",
                                          "default",
                                          "if",
                                          "else",
                                          "subroutine",
                                          "in",
                                          "out",
                                          "inout",
                                          "float",
                                          "double",
                                          "int",
                                          "void",
                                          "bool",
                                          "true",
                                          "false",
                                          "invariant",
                                          "precise",
                                          "discard",
                                          "return",
                                          "lowp",
                                          "mediump",
                                          "highp",
                                          "precision",
                                          "struct",
                                          "common",
                                          "partition",
                                          "active",
                                          "asm",
                                          "class",
                                          "union",
                                          "enum",
                                          "typedef",
                                          "template",
                                          "this",
                                          "resource",
                                          "goto",
                                          "inline",
                                          "noinline",
                                          "public",
                                          "static",
                                          "extern",
                                          "external",
                                          "interface",
                                          "long",
                                          "short",
                                          "half",
                                          "fixed",
                                          "unsigned",
                                          "superp",
                                          "input",
                                          "output",
                                          "hvec2",
                                          "hvec3",
                                          "hvec4",
                                          "fvec2",
                                          "fvec3",
                                          "fvec4",
                                          "sampler3DRect",
                                          "filter",
                                          "image1D",
                                          "image2D",
                                          "image3D",
                                          "imageCube",
                                          "sizeof",
                                          "cast",
                                          "namespace",
                                          "using",
                                          "uint",
                                          "buffer",
                                          "shared",
                                          "coherent",
                                          "volatile",
                                          "restrict",
                                          "readonly",
                                          "writeonly",
                                          "atomic_uint",
                                          "row_major",
                                          "packed",
                                          "texture",
                                          "texture2D",
                                          "texture3D",
                                          "textureCube",
                                          "mix",
                                          "fract",
                                          "mod",
                                          "dot",
                                          "cross",
                                          "normalize",
                                          "length",
                                          "distance",
                                          "reflect",
                                          "refract",
                                          "max",
                                          "min",
                                          "clamp",
                                          "step",
                                          "smoothstep",
                                          "pow",
                                          "exp",
                                          "log",
                                          "exp2",
                                          "log2",
                                          "sqrt",
                                          "abs",
                                          "sign",
                                          "floor",
                                          "ceil",
                                          "sin",
                                          "cos",
                                          "tan",
                                          "asin",
                                          "acos",
                                          "atan",
                                          "radians",
                                          "degrees",
                                          "inversesqrt",
                                          "faceforward",
                                          "transpose",
                                          "inverse",
                                          "determinant",
                                          "round",
                                          "trunc",
                                          "any",
                                          "all",
                                          "not",
                                          "equal",
                                          "notEqual",
                                          "lessThan",
                                          "greaterThan",
                                          "lessThanEqual",
                                          "greaterThanEqual",
                                          "dFdx",
                                          "dFdy",
                                          "fwidth",
                                          "textureLod",
                                          "textureProj",
                                          "textureGrad",
                                          "texelFetch",
                                          "textureSize",
                                          "shadow2D",
                                          "isnan",
                                          "isinf",
                                          "sinh",
                                          "cosh",
                                          "tanh",
                                          "modf",
                                          "outerProduct",
                                          "matrixCompMult",
                                          "gl_Position",
                                          "vec2",
                                          "vec3",
                                          "vec4",
                                          "mat2",
                                          "mat3",
                                          "mat4",
                                          "sampler2D",
                                          "samplerCube"};
  return k;
}

const std::set<std::string>& hlsl_reserved() {
  static const std::set<std::string> k = {"sample",
                                          "texture",
                                          "vector",
                                          "matrix",
                                          "point",
                                          "line",
                                          "triangle",
                                          "lineadj",
                                          "triangleadj",
                                          "pass",
                                          "technique",
                                          "string",
                                          "register",
                                          "packoffset",
                                          "sampler",
                                          "sampler1D",
                                          "sampler2D",
                                          "sampler3D",
                                          "samplerCUBE",
                                          "sampler_state",
                                          "linear",
                                          "centroid",
                                          "nointerpolation",
                                          "noperspective",
                                          "precise",
                                          "shared",
                                          "static",
                                          "uniform",
                                          "in",
                                          "out",
                                          "inout",
                                          "half",
                                          "fixed",
                                          "asm",
                                          "compile",
                                          "decl",
                                          "do",
                                          "double",
                                          "dword",
                                          "extern",
                                          "true",
                                          "false",
                                          "typedef",
                                          "volatile",
                                          "row_major",
                                          "column_major",
                                          "lerp",
                                          "frac",
                                          "saturate",
                                          "mul",
                                          "tex2D",
                                          "tex1D",
                                          "tex3D",
                                          "texCUBE",
                                          "rsqrt",
                                          "ddx",
                                          "ddy",
                                          "clip",
                                          "lit",
                                          "fmod",
                                          "atan2",
                                          "sincos",
                                          "cbuffer",
                                          "tbuffer",
                                          "const",
                                          "struct",
                                          "return",
                                          "discard",
                                          "break",
                                          "continue",
                                          "for",
                                          "while",
                                          "if",
                                          "else",
                                          "switch",
                                          "case",
                                          "default",
                                          "void",
                                          "int",
                                          "uint",
                                          "float",
                                          "bool",
                                          "inline",
                                          "Texture2D",
                                          "SamplerState",
                                          "groupshared",
                                          "unsigned",
                                          "min16float",
                                          "snorm",
                                          "unorm",
                                          "export",
                                          "interface",
                                          "class",
                                          "namespace",
                                          "globallycoherent",
                                          "auto",
                                          "catch",
                                          "char",
                                          "const_cast",
                                          "delete",
                                          "dynamic_cast",
                                          "enum",
                                          "explicit",
                                          "friend",
                                          "goto",
                                          "long",
                                          "mutable",
                                          "new",
                                          "operator",
                                          "private",
                                          "protected",
                                          "public",
                                          "reinterpret_cast",
                                          "short",
                                          "signed",
                                          "sizeof",
                                          "static_cast",
                                          "template",
                                          "this",
                                          "throw",
                                          "try",
                                          "typename",
                                          "union",
                                          "using",
                                          "virtual",
                                          "float2",
                                          "float3",
                                          "float4",
                                          "float4x4",
                                          "float3x3",
                                          "half4",
                                          "half3",
                                          "pixelfragment",
                                          "vertexfragment",
                                          "stateblock",
                                          "stateblock_state",
                                          "compile_fragment",
                                          "Buffer",
                                          "RWTexture2D",
                                          "texture1D",
                                          "texture2D",
                                          "texture3D",
                                          "textureCUBE",
                                          "TextureCube",
                                          "Texture3D",
                                          "Texture1D",
                                          "PixelShader",
                                          "VertexShader",
                                          "emit",
                                          "dot",
                                          "cross",
                                          "normalize",
                                          "length",
                                          "distance",
                                          "reflect",
                                          "refract",
                                          "max",
                                          "min",
                                          "clamp",
                                          "step",
                                          "smoothstep",
                                          "pow",
                                          "exp",
                                          "log",
                                          "exp2",
                                          "log2",
                                          "sqrt",
                                          "abs",
                                          "sign",
                                          "floor",
                                          "ceil",
                                          "sin",
                                          "cos",
                                          "tan",
                                          "asin",
                                          "acos",
                                          "atan",
                                          "radians",
                                          "degrees",
                                          "transpose",
                                          "determinant",
                                          "round",
                                          "trunc",
                                          "any",
                                          "all",
                                          "fwidth",
                                          "isnan",
                                          "isinf",
                                          "sinh",
                                          "cosh",
                                          "tanh",
                                          "modf",
                                          "tex2Dproj",
                                          "tex2Dlod",
                                          "tex2Dbias",
                                          "noise"};
  return k;
}

class Writer {
 public:
  Writer(const Module& m, Target t, const EmitOptions& o, std::vector<Diag>* diags)
      : m_(m), t_(t), o_(o), diags_(diags) {
    glsl_ = t == Target::kGlslEs300 || t == Target::kGlsl120;
    es_ = t == Target::kGlslEs300;
    cg_ = t == Target::kCg;
    vs_ = m.stage == StageKind::kVertex;
    for (const Decl& d : m.decls) {
      if (d.kind == DeclKind::kStruct) structs_[d.struct_def.name] = &d.struct_def;
    }
    for (const StructDef& s : glsl_state_structs()) {
      if (!structs_.count(s.name)) structs_[s.name] = &s;
    }
    if (es_ && !vs_) {
      // GLSL ES needs a location on every fragment output once there are several.
      int outs = 0;
      for (const Decl& d : m.decls)
        for (const VarDecl& v : d.vars)
          outs += d.kind == DeclKind::kVar && v.qual.storage == Storage::kOut;
      many_frag_outputs_ = outs > 1;
    }
    if (t_ == Target::kGlsl120 && !vs_) {
      // GLSL 1.20 has no declared fragment outputs: they are gl_FragColor / gl_FragData[n],
      // for the uses that name them (by declaration: a parameter of the same name is not one).
      std::map<const VarDecl*, std::string> outputs;
      for (const Decl& d : m.decls) {
        for (const VarDecl& v : d.vars) {
          if (v.qual.storage == Storage::kOut) {
            outputs[&v] = v.qual.location > 0
                              ? "gl_FragData[" + std::to_string(v.qual.location) + "]"
                              : "gl_FragColor";
            frag_outputs_[v.name] = outputs[&v];
          }
        }
      }
      // The walk changes nothing: the module stays as the caller gave it.
      walk_resolved(const_cast<Module&>(m), [&](Expr& e, VarDecl* decl) {
        auto it = decl ? outputs.find(decl) : outputs.end();
        if (it != outputs.end()) output_uses_[&e] = it->second;
        return true;
      });
    }
  }

  std::string run() {
    std::string body;
    std::map<std::string, size_t> struct_end;  // struct name -> where its declaration ends
    for (const Decl& d : m_.decls) {
      body += decl(d);
      if (d.kind == DeclKind::kStruct) struct_end[d.struct_def.name] = body.size();
    }
    // An HLSL helper that builds a struct goes right after that struct's declaration (a struct
    // may be declared after the first function); inserted from the end so offsets stay valid.
    std::vector<std::pair<size_t, std::string>> after_structs;
    for (auto it = helpers_.begin(); it != helpers_.end();) {
      auto at = it->first.rfind("make_", 0) == 0 ? struct_end.find(it->first.substr(5))
                                                 : struct_end.end();
      if (at == struct_end.end()) {
        ++it;
        continue;
      }
      after_structs.emplace_back(at->second, it->second);
      it = helpers_.erase(it);
    }
    std::stable_sort(after_structs.begin(), after_structs.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    for (const auto& [at, text] : after_structs) body.insert(at, text);
    std::string out;
    if (o_.version && es_) {
      out += "#version 300 es\n";
    } else if (o_.version && t_ == Target::kGlsl120) {
      out += "#version 120\n";
    }
    for (const std::string& e : extensions_) out += "#extension " + e + " : enable\n";
    if (!o_.banner.empty()) out += "// " + o_.banner + "\n";
    if (es_ && !vs_) {
      // Fragment shaders have no default float precision, nor one for these samplers.
      std::set<std::string> declared;
      for (const Decl& d : m_.decls) {
        if (d.kind == DeclKind::kPrecision) declared.insert(d.text.substr(d.text.find(' ') + 1));
      }
      if (!declared.count("float")) out += "precision highp float;\n";
      for (const char* s :
           {"sampler3D", "sampler2DShadow", "samplerCubeShadow", "sampler2DArray"}) {
        if (samplers_used_.count(s) && !declared.count(s)) {
          out += std::string("precision highp ") + s + ";\n";
        }
      }
    }
    for (const auto& [key, text] : helpers_) out += text;
    out += body;
    return out;
  }

 private:
  void warn(Loc loc, const std::string& message) {
    if (diags_) diags_->push_back({1, loc, message});
  }

  std::string ident(const std::string& n) {
    std::string r = target_name(n);
    if (r == n) return n;
    // A renamed name must not become one the module already has (a uniform input written
    // to is copied; input_ would then name both): take input_2 and so on.
    auto done = renamed_.find(n);
    if (done != renamed_.end()) return done->second;
    if (names_.empty()) collect_names();
    std::string base = r;
    for (int k = 2; names_.count(r); ++k) r = base + std::to_string(k);
    names_.insert(r);
    renamed_[n] = r;
    return r;
  }

  // The name n takes in the target, before collisions are looked at.
  std::string target_name(const std::string& n) const {
    // A name the source's own language accepted stays as it is in that language family, except
    // GLSL 1.x names that GLSL ES 3.00 reserves or gives a built-in function (uniform sampler2D
    // texture; float sample; a user round()): those take a "_" as from Cg/HLSL.
    if (glsl_ == (m_.dialect == Dialect::kGlsl)) {
      // Cg names that HLSL reserves (a function called line) take a "_" in HLSL.
      if (!glsl_ && !cg_ && m_.dialect == Dialect::kCg && hlsl_reserved().count(n)) return n + "_";
      if (!(es_ && glsl_ && n.rfind("gl_", 0) != 0 && glsl_reserved().count(n))) return n;
      return n + "_";
    }
    std::string r = n;
    if (glsl_) {
      if (n.rfind("gl_", 0) == 0) return n;
      size_t p;
      while ((p = r.find("__")) != std::string::npos) r.replace(p, 2, "_x");
      if (glsl_reserved().count(r)) r += "_";
    } else {
      if (hlsl_reserved().count(r)) r += "_";
    }
    return r;
  }

  // Every name the module declares or refers to (what a rename must not take).
  void collect_names() {
    std::function<void(const Expr&)> ex = [&](const Expr& e) {
      if (e.kind == ExprKind::kVar || e.kind == ExprKind::kCall ||
          (e.kind == ExprKind::kMember && !e.swizzle))
        names_.insert(e.name);
      for (const Expr& a : e.args) ex(a);
    };
    std::function<void(const VarDecl&)> var = [&](const VarDecl& v) {
      names_.insert(v.name);
      if (v.init) ex(*v.init);
    };
    std::function<void(const Stmt&)> st = [&](const Stmt& s) {
      ex(s.expr);
      ex(s.step);
      for (const VarDecl& v : s.decls) var(v);
      for (const Stmt& c : s.body) st(c);
    };
    for (const Decl& d : m_.decls) {
      for (const VarDecl& v : d.vars) var(v);
      if (d.kind == DeclKind::kStruct) {
        names_.insert(d.struct_def.name);
        for (const VarDecl& v : d.struct_def.members) var(v);
      }
      if (d.kind == DeclKind::kFunction) {
        names_.insert(d.function.name);
        for (const VarDecl& v : d.function.params) var(v);
        if (d.function.has_body) st(d.function.body);
      }
    }
    names_.insert("");  // never empty once collected
  }

  // ---- types ----------------------------------------------------------------------------
  std::string scalar_word(Base b) {
    switch (b) {
      case Base::kVoid:
        return "void";
      case Base::kBool:
        return "bool";
      case Base::kInt:
        return "int";
      case Base::kUint:
        return glsl_ && !es_ ? "int" : "uint";
      case Base::kHalf:
        return glsl_ ? "float" : "half";
      case Base::kFixed:
        return glsl_ ? "float" : cg_ ? "fixed" : "half";
      case Base::kDouble:
        return glsl_ ? "float" : "double";
      default:
        return "float";
    }
  }

  std::string type_name(const Type& t) {
    if (t.base == Base::kStruct) return ident(t.name);
    if (t.base == Base::kSampler) return sampler_name(t.sampler);
    if (t.base == Base::kVoid) return "void";
    if (glsl_) {
      if (t.matrix) {
        if (t.rows == 1 || t.cols == 1) {
          return t.rows * t.cols == 1 ? "float" : "vec" + std::to_string(t.rows * t.cols);
        }
        std::string s = t.base == Base::kDouble && false ? "dmat" : "mat";
        if (t.rows == t.cols) return s + std::to_string(t.rows);
        return s + std::to_string(t.cols) + "x" + std::to_string(t.rows);
      }
      if (t.rows == 1) return scalar_word(t.base);
      std::string prefix;
      switch (t.base) {
        case Base::kBool:
          prefix = "b";
          break;
        case Base::kInt:
          prefix = "i";
          break;
        case Base::kUint:
          prefix = es_ ? "u" : "i";
          break;
        default:
          break;
      }
      return prefix + "vec" + std::to_string(t.rows);
    }
    std::string s = scalar_word(t.base);
    if (t.matrix) return s + std::to_string(t.rows) + "x" + std::to_string(t.cols);
    if (t.rows > 1) return s + std::to_string(t.rows);
    return s;
  }

  std::string sampler_name(SamplerKind k) {
    std::string s;
    if (glsl_) {
      switch (k) {
        case SamplerKind::k1D:
          s = es_ ? "sampler2D" : "sampler1D";
          break;
        case SamplerKind::k3D:
          s = "sampler3D";
          break;
        case SamplerKind::kCube:
          s = "samplerCube";
          break;
        case SamplerKind::kRect:
          s = es_ ? "sampler2D" : "sampler2DRect";
          if (!es_) extensions_.insert("GL_ARB_texture_rectangle");
          break;
        case SamplerKind::k1DShadow:
          s = es_ ? "sampler2DShadow" : "sampler1DShadow";
          break;
        case SamplerKind::k2DShadow:
          s = "sampler2DShadow";
          break;
        case SamplerKind::kCubeShadow:
          if (!es_) fail({}, "samplerCubeShadow needs GLSL 1.30");
          s = "samplerCubeShadow";
          break;
        case SamplerKind::k2DArray:
          if (!es_) extensions_.insert("GL_EXT_texture_array");
          s = es_ ? "sampler2DArray" : "sampler2DArray";
          break;
        default:
          s = "sampler2D";
          break;
      }
      samplers_used_.insert(s);
      return s;
    }
    switch (k) {
      case SamplerKind::k1D:
      case SamplerKind::k1DShadow:
        return "sampler1D";
      case SamplerKind::k3D:
        return "sampler3D";
      case SamplerKind::kCube:
      case SamplerKind::kCubeShadow:
        return "samplerCUBE";
      case SamplerKind::kRect:
        return cg_ ? "samplerRECT" : "sampler2D";
      case SamplerKind::k2DArray:
        return cg_ ? "sampler2DARRAY" : "sampler2D";
      default:
        return "sampler2D";
    }
  }

  std::string dims(const Type& t) {
    std::string s;
    for (int d : t.array) s += d < 0 ? "[]" : "[" + std::to_string(d) + "]";
    return s;
  }

  Type no_array(const Type& t) {
    Type r = t;
    r.array.clear();
    return r;
  }

  // ---- declarations ---------------------------------------------------------------------
  std::string comment_text(const std::string& c, const std::string& indent) {
    if (!o_.keep_comments || c.empty()) return "";
    std::string out;
    std::istringstream in(c);
    std::string line;
    while (std::getline(in, line)) {
      size_t b = line.find_first_not_of(" \t");
      if (b == std::string::npos) continue;
      out += indent + line.substr(b) + "\n";
    }
    return out;
  }

  std::string qualifiers(const VarDecl& v, bool global) {
    const Qualifiers& q = v.qual;
    std::string s;
    if (q.invariant && glsl_) s += "invariant ";
    Storage st = q.storage;
    bool integer = v.type.is_integer() || v.type.base == Base::kBool;
    if (glsl_ && global) {
      if (st == Storage::kShared) st = vs_ ? Storage::kOut : Storage::kIn;
      bool varying = (st == Storage::kOut && vs_) || (st == Storage::kIn && !vs_);
      if (es_ && (q.location >= 0 || many_frag_outputs_) && st == Storage::kOut && !vs_) {
        s += "layout(location = " + std::to_string(std::max(q.location, 0)) + ") ";
      }
      if (varying && (q.flat || integer)) s += es_ ? "flat " : "";
      if (varying && q.centroid) s += "centroid ";
      if (es_ && varying && q.noperspective) warn(v.loc, "noperspective dropped (GLSL ES)");
      switch (st) {
        case Storage::kUniform:
          s += "uniform ";
          break;
        case Storage::kConst:
          s += "const ";
          break;
        case Storage::kStatic:
        case Storage::kNone:
          if (q.is_const && v.init) s += "const ";  // HLSL static const
          break;
        case Storage::kIn:
          s += es_ ? "in " : vs_ ? "attribute " : "varying ";
          break;
        case Storage::kOut:
          s += es_ ? "out " : "varying ";
          break;
        default:
          break;
      }
      if (es_ && !q.precision.empty()) s += q.precision + " ";
      return s;
    }
    if (glsl_) {  // parameters and locals
      if (q.is_const || st == Storage::kConst) s += "const ";
      switch (st) {
        case Storage::kOut:
          s += "out ";
          break;
        case Storage::kInOut:
          s += "inout ";
          break;
        default:
          break;
      }
      if (es_ && !q.precision.empty()) s += q.precision + " ";
      return s;
    }
    // Cg / HLSL
    if (q.flat) s += cg_ ? "" : "nointerpolation ";
    if (q.centroid && !cg_) s += "centroid ";
    if (q.row_major) s += "row_major ";
    if (q.column_major) s += "column_major ";
    if (global) {
      switch (st) {
        case Storage::kUniform:
          s += "uniform ";
          break;
        case Storage::kConst:
          s += "static const ";
          break;
        case Storage::kStatic:
        case Storage::kNone:
          s += "static ";
          break;
        case Storage::kIn:
        case Storage::kOut:
        case Storage::kShared:
        case Storage::kInOut:
          s += "static ";
          break;
      }
      if (q.is_const && st != Storage::kConst) s += "const ";
      return s;
    }
    switch (st) {
      case Storage::kIn:
        s += "in ";
        break;
      case Storage::kOut:
        s += "out ";
        break;
      case Storage::kInOut:
        s += "inout ";
        break;
      case Storage::kUniform:
        s += "uniform ";
        break;
      case Storage::kConst:
        s += "const ";
        break;
      case Storage::kStatic:
        s += "static ";
        break;
      default:
        break;
    }
    if (q.is_const && st != Storage::kConst) s += "const ";
    return s;
  }

  std::string semantic(const std::string& s) {
    if (glsl_ || s.empty()) return "";
    return " : " + s;
  }

  std::string var_decl(const VarDecl& v, bool global, const std::string& indent) {
    std::string s = comment_text(v.comment, indent) + indent;
    s += qualifiers(v, global) + type_name(no_array(v.type)) + " " + ident(v.name) + dims(v.type);
    s += semantic(v.semantic);
    if (v.init) {
      bool drop = glsl_ && global && v.qual.storage == Storage::kUniform && es_;
      if (drop) {
        s += ";  // default: " + expr(*v.init, kAssignP) + "\n";
        return s;
      }
      if (glsl_ && global && (v.qual.storage == Storage::kIn || v.qual.storage == Storage::kOut)) {
        return s + ";\n";
      }
      s += " = " + expr(*v.init, kAssignP);
    }
    return s + ";\n";
  }

  std::string decl(const Decl& d) {
    switch (d.kind) {
      case DeclKind::kPrecision:
        return es_ ? "precision " + d.text + ";\n" : "";
      case DeclKind::kComment:
        return comment_text(d.text, "");
      case DeclKind::kStruct: {
        const StructDef& s = d.struct_def;
        std::string out = comment_text(s.comment, "") + "struct " + ident(s.name) + " {\n";
        for (const VarDecl& v : s.members) {
          VarDecl mv = v;
          if (glsl_) mv.qual = Qualifiers{};
          mv.qual.storage = Storage::kNone;
          mv.qual.is_const = false;
          out += var_decl(mv, false, "  ");
        }
        return out + "};\n";
      }
      case DeclKind::kVar: {
        std::string out;
        for (const VarDecl& v : d.vars) {
          if (frag_outputs_.count(v.name)) continue;
          if (glsl_ && v.name.rfind("gl_", 0) == 0) continue;
          out += var_decl(v, true, "");
        }
        return out;
      }
      case DeclKind::kFunction:
        return function(d.function);
    }
    return "";
  }

  std::string function(const Function& f) {
    std::string out = comment_text(f.comment, "");
    if (f.is_inline && !glsl_) out += "inline ";
    out += type_name(no_array(f.return_type)) + " " + ident(f.name) + "(";
    for (size_t k = 0; k < f.params.size(); ++k) {
      const VarDecl& p = f.params[k];
      if (k) out += ", ";
      VarDecl pv = p;
      if (glsl_ && pv.qual.storage == Storage::kUniform) pv.qual.storage = Storage::kNone;
      std::string q = qualifiers(pv, false);
      out += q + type_name(no_array(p.type)) + (p.name.empty() ? "" : " " + ident(p.name)) +
             dims(p.type) + semantic(p.semantic);
      if (p.init && !glsl_) out += " = " + expr(*p.init, kAssignP);
    }
    out += ")" + semantic(f.return_semantic);
    if (!f.has_body) return out + ";\n";
    return out + "\n" + block(f.body, "") + "\n";
  }

  // ---- statements -----------------------------------------------------------------------
  std::string block(const Stmt& s, const std::string& indent) {
    std::string out = indent + "{\n";
    for (const Stmt& c : s.body) {
      // An empty statement says nothing in a block (a typedef in a function leaves one).
      if (c.kind == StmtKind::kEmpty && (c.comment.empty() || !o_.keep_comments)) continue;
      out += stmt(c, indent + "  ");
    }
    return out + indent + "}";
  }

  std::string sub(const Stmt& s, const std::string& indent) {
    if (s.kind == StmtKind::kBlock) return " " + block(s, indent).substr(indent.size()) + "\n";
    return "\n" + stmt(s, indent + "  ");
  }

  std::string attrs(const Stmt& s, const std::string& indent) {
    if (glsl_ || s.attributes.empty() || cg_) return "";
    return indent + s.attributes + "\n";
  }

  std::string for_init(const Stmt& s) {
    if (s.kind == StmtKind::kEmpty) return "";
    if (s.kind == StmtKind::kExpr) return expr(s.expr, kComma);
    std::string out;
    for (size_t k = 0; k < s.decls.size(); ++k) {
      const VarDecl& v = s.decls[k];
      if (k == 0)
        out += qualifiers(v, false) + type_name(no_array(v.type)) + " ";
      else
        out += ", ";
      out += ident(v.name) + dims(v.type);
      if (v.init) out += " = " + expr(*v.init, kAssignP);
    }
    return out;
  }

  std::string stmt(const Stmt& s, const std::string& indent) {
    std::string out = s.kind == StmtKind::kBlock ? "" : comment_text(s.comment, indent);
    switch (s.kind) {
      case StmtKind::kBlock:
        return comment_text(s.comment, indent) + block(s, indent) + "\n";
      case StmtKind::kExpr:
        if (s.expr.kind == ExprKind::kBuiltin && s.expr.name == "clip") {
          return out + indent + clip(s.expr) + "\n";
        }
        if (glsl_ && s.expr.kind == ExprKind::kCall) {
          std::string through = call_through_temporaries(s.expr, indent);
          if (!through.empty()) return out + through;
        }
        return out + indent + expr(s.expr, kComma) + ";\n";
      case StmtKind::kDecl:
        for (const VarDecl& v : s.decls) {
          VarDecl c = v;
          c.comment.clear();
          out += var_decl(c, false, indent);
        }
        return out;
      case StmtKind::kIf: {
        out += attrs(s, indent) + indent + "if (" + expr(s.expr, kComma) + ")" +
               sub(s.body[0], indent);
        if (s.body.size() > 1) {
          if (s.body[0].kind == StmtKind::kBlock)
            out.pop_back(), out += " else";
          else
            out += indent + "else";
          if (s.body[1].kind == StmtKind::kIf) {
            std::string inner = stmt(s.body[1], indent);
            out += " " + inner.substr(inner.find_first_not_of(' '));
          } else {
            out += sub(s.body[1], indent);
          }
        }
        return out;
      }
      case StmtKind::kFor:
        return out + attrs(s, indent) + indent + "for (" + for_init(s.body[0]) + "; " +
               (s.has_expr ? expr(s.expr, kComma) : "") + "; " +
               (s.has_step ? expr(s.step, kComma) : "") + ")" + sub(s.body[1], indent);
      case StmtKind::kWhile:
        return out + attrs(s, indent) + indent + "while (" + expr(s.expr, kComma) + ")" +
               sub(s.body[0], indent);
      case StmtKind::kDoWhile: {
        std::string b = sub(s.body[0], indent);
        if (s.body[0].kind == StmtKind::kBlock)
          b.pop_back();
        else
          b += indent;
        return out + attrs(s, indent) + indent + "do" + b + " while (" + expr(s.expr, kComma) +
               ");\n";
      }
      case StmtKind::kReturn:
        return out + indent + "return" + (s.has_expr ? " " + expr(s.expr, kComma) : "") + ";\n";
      case StmtKind::kBreak:
        return out + indent + "break;\n";
      case StmtKind::kContinue:
        return out + indent + "continue;\n";
      case StmtKind::kDiscard:
        return out + indent + (glsl_ ? "discard;\n" : "discard;\n");
      case StmtKind::kEmpty:
        return out.empty() ? indent + ";\n" : out;
      case StmtKind::kSwitch: {
        if (t_ == Target::kGlsl120) fail(s.loc, "switch needs GLSL 1.30 or ES 3.00");
        out += attrs(s, indent) + indent + "switch (" + expr(s.expr, kComma) + ") {\n";
        for (const Stmt& c : s.body) {
          out += indent + (c.has_expr ? "case " + expr(c.expr, kTernaryP) + ":\n" : "default:\n");
          for (const Stmt& x : c.body) out += stmt(x, indent + "  ");
        }
        return out + indent + "}\n";
      }
      case StmtKind::kCase:
        return out;
    }
    return out;
  }

  std::string clip(const Expr& e) {
    const Expr& a = e.args[0];
    if (!glsl_) return "clip(" + expr(a, kAssignP) + ");";
    if (a.type.is_scalar()) return "if (" + expr(a, kRelationalP + 1) + " < 0.0) discard;";
    return "if (any(lessThan(" + expr(a, kAssignP) + ", " + type_name(a.type) + "(0.0)))) discard;";
  }

  // ---- expressions ----------------------------------------------------------------------
  static std::string paren(const std::string& s, int own, int min) {
    return own < min ? "(" + s + ")" : s;
  }

  std::string args_text(const std::vector<Expr>& args, size_t from = 0) {
    std::string s;
    for (size_t k = from; k < args.size(); ++k) {
      if (k > from) s += ", ";
      s += expr(args[k], kAssignP);
    }
    return s;
  }

  std::string literal(const Expr& e) {
    std::string s = e.name;
    if (e.type.base == Base::kUint && !(glsl_ && !es_)) {
      if (s.empty() || (s.back() != 'u' && s.back() != 'U')) s += "u";
    }
    if (e.type.base == Base::kHalf && cg_) s += "h";
    return s;
  }

  std::string zero_of(const Type& t) {
    if (t.is_array()) {
      Type el = element_type(t);
      std::string s;
      for (int k = 0; k < t.array[0]; ++k) s += (k ? ", " : "") + zero_of(el);
      return glsl_ ? type_name(no_array(el)) + dims(t) + "(" + s + ")" : "{" + s + "}";
    }
    if (t.base == Base::kStruct) {
      auto it = structs_.find(t.name);
      if (it == structs_.end()) fail({}, "unknown struct " + t.name);
      std::string s;
      for (const VarDecl& v : it->second->members) s += (s.empty() ? "" : ", ") + zero_of(v.type);
      return glsl_ ? ident(t.name) + "(" + s + ")" : "(" + ident(t.name) + ")0";
    }
    std::string z = t.base == Base::kBool ? "false" : t.is_integer() ? "0" : "0.0";
    if (t.is_scalar()) return z;
    return glsl_ ? type_name(t) + "(" + z + ")" : "(" + type_name(t) + ")" + z;
  }

  std::string expr(const Expr& e, int min) {
    switch (e.kind) {
      case ExprKind::kLiteral: {
        std::string s = literal(e);
        return s[0] == '-' ? paren(s, kUnaryP, min) : s;
      }
      case ExprKind::kVar: {
        if (t_ == Target::kGlsl120 && (e.name == "gl_VertexID" || e.name == "gl_InstanceID"))
          fail(e.loc, e.name + " needs GLSL 1.30 or ES 3.00");
        auto f = output_uses_.find(&e);
        if (f != output_uses_.end()) return f->second;
        return ident(e.name);
      }
      case ExprKind::kUnary: {
        const std::string& op = e.name;
        if (op.rfind("post", 0) == 0)
          return paren(expr(e.args[0], kPostfixP) + op.substr(4), kPostfixP, min);
        if (op == "-" && !glsl_ && !cg_ && e.args[0].kind == ExprKind::kBuiltin &&
            e.args[0].name == "dFdy") {
          return call("ddy", e.args[0]);
        }
        std::string o = op.size() > 3 && op.substr(2) == "pre" ? op.substr(0, 2) : op;
        std::string inner = expr(e.args[0], kUnaryP);
        if ((o == "-" || o == "+") && !inner.empty() && inner[0] == o[0]) inner = "(" + inner + ")";
        return paren(o + inner, kUnaryP, min);
      }
      case ExprKind::kBinary:
        return binary(e, min);
      case ExprKind::kAssign:
        return assign(e, min);
      case ExprKind::kTernary:
        return paren(expr(e.args[0], kOrP) + " ? " + expr(e.args[1], kAssignP) + " : " +
                         expr(e.args[2], kTernaryP),
                     kTernaryP, min);
      case ExprKind::kCall:
        return ident(e.name) + "(" + args_text(e.args) + ")";
      case ExprKind::kBuiltin:
        return builtin(e, min);
      case ExprKind::kConstruct:
        return construct(e, min);
      case ExprKind::kCast:
        return cast(e, min);
      case ExprKind::kIndex:
        return index(e, min);
      case ExprKind::kMember:
        return member(e, min);
      case ExprKind::kMatrixElement:
        return matrix_element(e, min);
      case ExprKind::kComma: {
        std::string s;
        for (size_t k = 0; k < e.args.size(); ++k) s += (k ? ", " : "") + expr(e.args[k], kAssignP);
        return paren(s, kComma, min);
      }
      case ExprKind::kInitList: {
        if (glsl_) {
          if (e.type.is_array()) {
            return type_name(no_array(element_type(e.type))) + dims(e.type) + "(" +
                   args_text(e.args) + ")";
          }
          return type_name(e.type) + "(" + args_text(e.args) + ")";
        }
        return "{" + args_text(e.args) + "}";
      }
    }
    return "";
  }

  std::string binary(const Expr& e, int min) {
    const std::string& op = e.name;
    int p = binary_prec(op);
    const Expr& a = e.args[0];
    const Expr& b = e.args[1];
    if (glsl_ && op == "*" && a.type.matrix && b.type.matrix) {
      return "matrixCompMult(" + expr(a, kAssignP) + ", " + expr(b, kAssignP) + ")";
    }
    if (!glsl_ && e.glsl_op && (op == "==" || op == "!=") && !a.type.is_scalar() &&
        a.type.is_numeric()) {
      return std::string(op == "==" ? "all(" : "any(") + expr(a, kEqualityP) + " " + op + " " +
             expr(b, kEqualityP + 1) + ")";
    }
    // (GLSL's own % stays: in GLSL ES it means what it meant in the source.)
    if (glsl_ && op == "%" &&
        (!es_ || (e.type.base == Base::kInt && m_.dialect != Dialect::kGlsl &&
                  !(non_negative(a) && non_negative(b))))) {
      return int_mod(e, min);
    }
    if (op == "^^" && !glsl_) {
      return paren(expr(a, kEqualityP + 1) + " != " + expr(b, kEqualityP + 1), kEqualityP, min);
    }
    return paren(expr(a, p) + " " + op + " " + expr(b, p + 1), p, min);
  }

  // A literal (so: not negative, as a minus is its own operator).
  static bool non_negative(const Expr& x) {
    return x.kind == ExprKind::kLiteral && !x.name.empty() && x.name[0] != '-';
  }

  // Integer a % b as Cg/HLSL mean it, the remainder's sign the dividend's: GLSL ES leaves %
  // undefined when an operand is negative, and GLSL 1.20 has no % at all.
  std::string int_mod(const Expr& e, int min) {
    const Expr& a = e.args[0];
    const Expr& b = e.args[1];
    std::string ta = type_name(a.type), tb = type_name(b.type), t = type_name(e.type);
    if (es_) {
      if (!has_effects(a) && !has_effects(b)) {  // a constant expression stays one
        auto magnitude = [&](const Expr& x) {
          return non_negative(x) ? expr(x, kMultiplicativeP) : "abs(" + expr(x, kAssignP) + ")";
        };
        return paren(
            "(" + magnitude(a) + " % " + magnitude(b) + ") * sign(" + expr(a, kAssignP) + ")",
            kMultiplicativeP, min);
      }
      return helper("imod_" + ta + "_" + tb, e.type, ta + " a, " + tb + " b",
                    "return (abs(a) % abs(b)) * sign(a);") +
             "(" + expr(a, kAssignP) + ", " + expr(b, kAssignP) + ")";
    }
    std::string ft = type_name(with_base(e.type, Base::kFloat));
    return helper("imod_" + ta + "_" + tb, e.type, ta + " a, " + tb + " b",
                  ft + " q = " + ft + "(a) / " + ft + "(b);\n  q = sign(q) * floor(abs(q));\n" +
                      "  return a - b * " + t + "(q);") +
           "(" + expr(a, kAssignP) + ", " + expr(b, kAssignP) + ")";
  }

  std::string assign(const Expr& e, int min) {
    const Expr& l = e.args[0];
    const Expr& r = e.args[1];
    if (glsl_ && e.name == "%=" && l.type.is_integer() &&
        (!es_ || (l.type.base == Base::kInt && m_.dialect != Dialect::kGlsl))) {
      Expr mod;
      mod.kind = ExprKind::kBinary;
      mod.name = "%";
      mod.type = l.type;
      mod.loc = e.loc;
      mod.args = {l, r};
      return paren(expr(l, kUnaryP) + " = " + int_mod(mod, kAssignP), kAssignP, min);
    }
    if (glsl_ && e.name == "*=" && l.type.matrix && r.type.matrix) {
      return paren(expr(l, kAssignP + 1) + " = matrixCompMult(" + expr(l, kAssignP) + ", " +
                       expr(r, kAssignP) + ")",
                   kAssignP, min);
    }
    if (glsl_ && e.name == "%=" && !l.type.is_integer()) fail(e.loc, "%= on floats");
    if (l.kind == ExprKind::kMember && l.swizzle && l.name.size() > 1 &&
        transposed_index(l.args[0])) {
      // m[i].xy = v on a row of an HLSL matrix (a column of a GLSL one): element by element,
      // as for a whole row below.
      const Expr& row = l.args[0];
      const Expr& m = row.args[0];
      std::string mn = type_name(m.type), vn = type_name(l.type);
      std::string body;
      for (size_t k = 0; k < l.name.size(); ++k) {
        body += "m[" + std::to_string(std::string("xyzw").find(l.name[k])) + "][i] = v." +
                "xyzw"[k] + ";\n  ";
      }
      std::string fn = helper("set_part_" + mn + "_" + l.name, l.type,
                              "inout " + mn + " m, int i, " + vn + " v", body + "return v;");
      std::string i = expr(row.args[1], kComma);
      if (row.args[1].type.base != Base::kInt || !row.args[1].type.is_scalar())
        i = "int(" + i + ")";
      std::string v = expr(r, kComma);
      if (e.name != "=") {
        v = expr(l, kPostfixP) + " " + e.name.substr(0, e.name.size() - 1) + " " + expr(r, kUnaryP);
      }
      return fn + "(" + expr(m, kComma) + ", " + i + ", " + v + ")";
    }
    if (!glsl_ && l.kind == ExprKind::kMatrixElement && l.name.size() > 2 && e.name != "=") {
      // m._m21_m33 += v as m._m21_m33 = m._m21_m33 + v (what glslang's HLSL takes).
      return paren(expr(l, kUnaryP) + " = " + expr(l, kAdditiveP) + " " +
                       e.name.substr(0, e.name.size() - 1) + " " + expr(r, kMultiplicativeP + 1),
                   kAssignP, min);
    }
    if (glsl_ && l.kind == ExprKind::kMatrixElement && l.name.size() > 2) {
      // m._11_12 = v: the elements one by one (vec2(m[0][0], m[1][0]) is no l-value), in a
      // helper that returns v as the assignment would.
      const Expr& m = l.args[0];
      std::string mn = type_name(m.type), vn = type_name(l.type);
      std::string body;
      for (size_t k = 0; k < l.name.size(); k += 2) {
        body += std::string("m[") + l.name[k + 1] + "][" + l.name[k] + "] = v." + "xyzw"[k / 2] +
                ";\n  ";
      }
      std::string fn = helper("set_" + mn + "_" + l.name, l.type,
                              "inout " + mn + " m, " + vn + " v", body + "return v;");
      std::string v = expr(r, kComma);
      if (e.name != "=") {
        v = expr(l, kPostfixP) + " " + e.name.substr(0, e.name.size() - 1) + " " + expr(r, kUnaryP);
      }
      return fn + "(" + expr(m, kComma) + ", " + v + ")";
    }
    if (l.kind == ExprKind::kIndex && l.args[0].type.matrix && !l.args[0].type.is_array() &&
        l.matrix_row == column_major_target()) {
      // m[i] = v on a row of an HLSL matrix (a column of a GLSL one) writes across the
      // target's columns (rows): transpose(m)[i] is no l-value, so a helper sets each element.
      const Expr& m = l.args[0];
      const Type& mt = m.type;
      int n = glsl_ ? mt.cols : mt.rows;
      std::string mn = type_name(mt), vn = type_name(l.type);
      std::string body;
      for (int k = 0; k < n; ++k) {
        body += "m[" + std::to_string(k) + "][i] = v[" + std::to_string(k) + "];\n  ";
      }
      std::string fn = helper("set_row_" + mn, l.type, "inout " + mn + " m, int i, " + vn + " v",
                              body + "return v;");
      std::string i = expr(l.args[1], kComma);
      if (l.args[1].type.base != Base::kInt || !l.args[1].type.is_scalar()) i = "int(" + i + ")";
      std::string v = expr(r, kComma);
      if (e.name != "=") {
        v = expr(l, kPostfixP) + " " + e.name.substr(0, e.name.size() - 1) + " " + expr(r, kUnaryP);
      }
      return fn + "(" + expr(m, kComma) + ", " + i + ", " + v + ")";
    }
    return paren(expr(l, kUnaryP) + " " + e.name + " " + expr(r, kAssignP), kAssignP, min);
  }

  // f(m._11_12), f(m[1].xy), f(m[1]) as a statement, where m is an HLSL / Cg matrix: the GLSL
  // forms of those arguments (vec2(m[0][0], m[1][0]), transpose(m)[1]) are no l-values, so an
  // out or inout parameter cannot take them. The call goes through a temporary per such
  // argument, stored back with the assignment's own helpers (an in parameter's is stored back
  // unchanged). Empty when no argument needs it.
  // (The argument is read and stored back, so it must have no effects of its own: m[i++].xy
  // keeps the old output.)
  bool glsl_non_lvalue(const Expr& a) const {
    if (has_effects(a)) return false;
    return (a.kind == ExprKind::kMatrixElement && a.name.size() > 2) ||
           (a.kind == ExprKind::kMember && a.swizzle && a.name.size() > 1 &&
            transposed_index(a.args[0])) ||
           transposed_index(a);
  }
  std::string call_through_temporaries(const Expr& e, const std::string& indent) {
    bool any = false;
    for (const Expr& a : e.args) any |= a.lvalue && glsl_non_lvalue(a);
    if (!any) return "";
    std::string in = indent + "  ", out = indent + "{\n", back;
    Expr call = e;
    for (size_t k = 0; k < e.args.size(); ++k) {
      const Expr& a = e.args[k];
      if (!a.lvalue || !glsl_non_lvalue(a)) continue;
      std::string t = "slc_arg" + std::to_string(temporaries_++);
      out += in + type_name(a.type) + " " + t + " = " + expr(a, kAssignP) + ";\n";
      Expr var;
      var.kind = ExprKind::kVar;
      var.name = t;
      var.type = a.type;
      var.loc = a.loc;
      var.lvalue = true;
      Expr store;
      store.kind = ExprKind::kAssign;
      store.name = "=";
      store.type = a.type;
      store.loc = a.loc;
      store.args = {a, var};
      back += in + expr(store, kComma) + ";\n";
      call.args[k] = var;
    }
    return out + in + expr(call, kComma) + ";\n" + back + indent + "}\n";
  }

  // An index that selects a row of the target's matrix where the source meant a column, or
  // the other way: written transpose(m)[i], which is no l-value.
  bool transposed_index(const Expr& x) const {
    return x.kind == ExprKind::kIndex && x.args[0].type.matrix && !x.args[0].type.is_array() &&
           x.matrix_row == column_major_target();
  }

  std::string member(const Expr& e, int min) {
    const Expr& b = e.args[0];
    if (e.swizzle && e.name.size() == 1 && transposed_index(b)) {
      // m[i].z: one element, m[2][i] in the target (an l-value, unlike transpose(m)[i].z).
      return expr(b.args[0], kPostfixP) + "[" +
             std::to_string(std::string("xyzw").find(e.name[0])) + "][" + expr(b.args[1], kComma) +
             "]";
    }
    if (e.swizzle && b.type.is_scalar()) {  // HLSL f.xxx
      if (e.name.size() == 1) return expr(b, min);
      std::string t = type_name(e.type);
      return glsl_ ? t + "(" + expr(b, kAssignP) + ")" : "(" + t + ")" + expr(b, kUnaryP);
    }
    (void)min;
    return expr(b, kPostfixP) + "." + (e.swizzle ? e.name : ident(e.name));
  }

  std::string matrix_element(const Expr& e, int min) {
    const Expr& m = e.args[0];
    if (!glsl_) {
      std::string s = expr(m, kPostfixP) + ".";
      for (size_t k = 0; k < e.name.size(); k += 2)
        s += std::string("_m") + e.name[k] + e.name[k + 1];
      return s;
    }
    std::vector<std::string> parts;
    std::string base = expr(m, kPostfixP);
    for (size_t k = 0; k < e.name.size(); k += 2) {
      parts.push_back(base + "[" + e.name[k + 1] + "][" + e.name[k] + "]");
    }
    if (parts.size() == 1) return parts[0];
    std::string s = type_name(e.type) + "(";
    for (size_t k = 0; k < parts.size(); ++k) s += (k ? ", " : "") + parts[k];
    (void)min;
    return s + ")";
  }

  bool column_major_target() const { return glsl_; }

  std::string index(const Expr& e, int min) {
    const Expr& b = e.args[0];
    // m[i][j] where m[i] selects in the other convention: swap the indices.
    if (b.kind == ExprKind::kIndex && b.args[0].type.matrix && !b.args[0].type.is_array() &&
        b.matrix_row == column_major_target()) {
      return expr(b.args[0], kPostfixP) + "[" + expr(e.args[1], kComma) + "][" +
             expr(b.args[1], kComma) + "]";
    }
    if (b.type.matrix && !b.type.is_array() && e.matrix_row == column_major_target()) {
      // A row in GLSL (a column in HLSL) of a matrix: index the transpose.
      return "transpose(" + expr(b, kAssignP) + ")[" + expr(e.args[1], kComma) + "]";
    }
    (void)min;
    return expr(b, kPostfixP) + "[" + expr(e.args[1], kComma) + "]";
  }

  // The scalar components of a flattenable expression (ir/analysis.h), in order.
  void components(const Expr& a, std::vector<std::string>* out) {
    if (a.type.is_scalar()) {
      out->push_back(expr(a, kAssignP));
    } else if (a.kind == ExprKind::kMember && a.swizzle && !a.args[0].type.is_scalar()) {
      for (char c : a.name) out->push_back(sw(a.args[0], std::string(1, c).c_str()));
    } else if (a.kind == ExprKind::kUnary && a.name == "-") {
      std::vector<std::string> inner;
      components(a.args[0], &inner);
      for (const std::string& x : inner) out->push_back("-" + x);
    } else if (a.kind == ExprKind::kConstruct && a.args.size() == 1 && a.args[0].type.is_scalar()) {
      for (int k = 0; k < a.type.rows; ++k) components(a.args[0], out);
    } else if (a.kind == ExprKind::kConstruct) {
      size_t before = out->size();
      for (const Expr& x : a.args) components(x, out);
      out->resize(std::min(out->size(), before + static_cast<size_t>(a.type.rows)));
    } else {
      for (int k = 0; k < a.type.rows; ++k)
        out->push_back(sw(a, std::string(1, "xyzw"[k]).c_str()));
    }
  }

  std::string construct(const Expr& e, int min) {
    const Type& t = e.type;
    if (t.is_array()) {
      if (glsl_)
        return type_name(no_array(element_type(t))) + dims(t) + "(" + args_text(e.args) + ")";
      return "{" + args_text(e.args) + "}";
    }
    if (t.base == Base::kStruct) {
      if (glsl_) return ident(t.name) + "(" + args_text(e.args) + ")";
      // HLSL has no struct constructors: a brace list works only in declarations, so use a
      // helper that builds the value.
      std::string key = "make_" + t.name;
      std::string name = "slc_make_" + ident(t.name);
      if (!helpers_.count(key)) {
        const StructDef* s = structs_.at(t.name);
        std::string h = ident(t.name) + " " + name + "(";
        std::string body;
        for (size_t k = 0; k < s->members.size(); ++k) {
          const VarDecl& m = s->members[k];
          h += (k ? ", " : "") + type_name(no_array(m.type)) + " a" + std::to_string(k) +
               dims(m.type);
          body += "  r." + ident(m.name) + " = a" + std::to_string(k) + ";\n";
        }
        helpers_[key] = h + ")\n{\n  " + ident(t.name) + " r;\n" + body + "  return r;\n}\n";
      }
      return name + "(" + args_text(e.args) + ")";
    }
    std::string tn = type_name(t);
    bool single = e.args.size() == 1;
    if (single && e.args[0].type.is_scalar() && !glsl_ && t.matrix) return diagonal(e.args[0], t);
    if (single && e.args[0].type.is_scalar() && !glsl_ && !t.is_scalar()) {
      return paren("(" + tn + ")" + expr(e.args[0], kUnaryP), kUnaryP, min);
    }
    if (t.matrix && !single && e.row_major == glsl_) {
      // The arguments fill rows (HLSL/Cg) but the target fills columns, or the other way.
      // Written component by component where each argument may be (a constant expression
      // stays one: transpose(mat3(...)) is none for glslang); else through transpose.
      std::vector<std::string> parts;
      if (reorders_in_place(e)) {
        for (const Expr& a : e.args) components(a, &parts);
      }
      if (static_cast<int>(parts.size()) == t.rows * t.cols) {
        std::vector<const std::string*> order;
        // Source order: row-major (HLSL) or column-major (GLSL); write the other.
        for (int outer = 0; outer < (glsl_ ? t.cols : t.rows); ++outer) {
          for (int inner = 0; inner < (glsl_ ? t.rows : t.cols); ++inner) {
            int r = glsl_ ? inner : outer, c = glsl_ ? outer : inner;
            size_t src =
                glsl_ ? static_cast<size_t>(r * t.cols + c) : static_cast<size_t>(c * t.rows + r);
            order.push_back(&parts[src]);
          }
        }
        std::string s = tn + "(";
        for (size_t k = 0; k < order.size(); ++k) s += (k ? ", " : "") + *order[k];
        return s + ")";
      }
      Type tr = matrix(t.base, t.cols, t.rows);
      return "transpose(" + type_name(tr) + "(" + args_text(e.args) + "))";
    }
    if (glsl_ && t.is_scalar() && single && e.args[0].type == t) return expr(e.args[0], min);
    return tn + "(" + args_text(e.args) + ")";
  }

  std::string cast(const Expr& e, int min) {
    const Type& to = e.type;
    const Expr& a = e.args[0];
    const Type& from = a.type;
    if (to.base == Base::kStruct) return zero_of(to);
    std::string tn = type_name(to);
    if (tn == type_name(from) && to.array == from.array) return expr(a, min);
    if (glsl_ && to.matrix && from.is_scalar()) return spread(a, to);
    if (glsl_) {
      if (from.is_vector() && to.is_vector() && to.rows < from.rows && to.base == from.base) {
        return expr(a, kPostfixP) + "." + std::string("xyzw").substr(0, to.rows);
      }
      if (from.is_vector() && to.is_scalar() && to.base == from.base) {
        return expr(a, kPostfixP) + ".x";
      }
      if (from.is_vector() && to.is_scalar()) return tn + "(" + expr(a, kPostfixP) + ".x)";
      if (from.matrix && !to.matrix && to.is_vector()) {
        fail(e.loc, "cannot convert " + type_name(from) + " to " + tn);
      }
      return tn + "(" + expr(a, kAssignP) + ")";
    }
    if (e.implicit) return expr(a, min);
    return paren("(" + tn + ")" + expr(a, kUnaryP), kUnaryP, min);
  }

  // A scalar in every element of a GLSL matrix (HLSL's float2x2 m = x; and float2x2(x): GLSL's
  // mat2(x) would be x on the diagonal): column vectors, or a helper for what may not be
  // written twice (ir/analysis.h, cheap).
  std::string spread(const Expr& a, const Type& to) {
    std::string tn = type_name(to);
    Type column = vector(to.base, to.rows);
    if (a.kind == ExprKind::kLiteral && std::strtod(a.name.c_str(), nullptr) == 0.0)
      return tn + "(" + expr(a, kAssignP) + ")";  // zero on the diagonal is zero everywhere
    auto columns = [&](const std::string& x) {
      std::string s = tn + "(";
      for (int c = 0; c < to.cols; ++c) s += (c ? ", " : "") + type_name(column) + "(" + x + ")";
      return s + ")";
    };
    if (cheap(a)) return columns(expr(a, kAssignP));
    std::string fn = helper("fill_" + tn, to, type_name(scalar(a.type.base)) + " x",
                            "return " + columns("x") + ";");
    return fn + "(" + expr(a, kAssignP) + ")";
  }

  // x on the diagonal of a Cg/HLSL matrix, zero elsewhere (GLSL's mat2(x)).
  std::string diagonal(const Expr& a, const Type& to) {
    std::string tn = type_name(to);
    auto elements = [&](const std::string& x) {
      std::string s = tn + "(";
      std::string zero = to.is_integer() ? "0" : "0.0";
      for (int r = 0; r < to.rows; ++r) {
        for (int c = 0; c < to.cols; ++c)
          s += std::string(r || c ? ", " : "") + (r == c ? x : zero);
      }
      return s + ")";
    };
    if (cheap(a)) return elements(expr(a, kAssignP));
    std::string fn = helper("diagonal_" + tn, to, type_name(scalar(a.type.base)) + " x",
                            "return " + elements("x") + ";");
    return fn + "(" + expr(a, kAssignP) + ")";
  }

  // ---- built-ins ------------------------------------------------------------------------
  std::string call(const std::string& f, const Expr& e, size_t from = 0) {
    return f + "(" + args_text(e.args, from) + ")";
  }

  std::string helper(const std::string& name, const Type& t, const std::string& params,
                     const std::string& body) {
    std::string tn = type_name(t);
    std::string key = name + ":" + tn;
    std::string fn = "slc_" + name;
    if (!helpers_.count(key)) {
      helpers_[key] = tn + " " + fn + "(" + params + ")\n{\n  " + body + "\n}\n";
    }
    return fn;
  }

  std::string builtin(const Expr& e, int min) {
    const std::string& n = e.name;
    const auto& a = e.args;
    std::string T = a.empty() ? "" : type_name(a[0].type);
    if (n == "mul") {
      if (glsl_)
        return paren(expr(a[0], kMultiplicativeP) + " * " + expr(a[1], kMultiplicativeP + 1),
                     kMultiplicativeP, min);
      return call("mul", e);
    }
    if (n.rfind("texture", 0) == 0 || n == "texelFetch") return texture(e);
    if (glsl_) {
      if (n == "atan2") return call("atan", e);
      if (n == "saturate") {
        return "clamp(" + expr(a[0], kAssignP) + ", " +
               (a[0].type.is_integer() ? "0, 1)" : "0.0, 1.0)");
      }
      if (n == "fmod") {
        std::string body = es_ ? "return x - y * trunc(x / y);"
                               : "return x - y * (sign(x / y) * floor(abs(x / y)));";
        return call(helper("fmod", a[0].type, T + " x, " + T + " y", body), e);
      }
      if (n == "log10")
        return paren("log2(" + expr(a[0], kAssignP) + ") * 0.30102999566398120", kMultiplicativeP,
                     min);
      if (n == "lit") {
        return call(helper("lit", vector(Base::kFloat, 4), "float n_dot_l, float n_dot_h, float m",
                           "return vec4(1.0, max(n_dot_l, 0.0), (n_dot_l < 0.0 || n_dot_h < 0.0) ? "
                           "0.0 : pow(n_dot_h, m), 1.0);"),
                    e);
      }
      if (n == "sincos") {
        return paren(expr(a[1], kUnaryP) + " = sin(" + expr(a[0], kAssignP) + "), " +
                         expr(a[2], kUnaryP) + " = cos(" + expr(a[0], kAssignP) + ")",
                     kComma, min);
      }
      if (n == "ldexp")
        return paren(expr(a[0], kMultiplicativeP) + " * exp2(" + expr(a[1], kAssignP) + ")",
                     kMultiplicativeP, min);
      if (n == "frexp") fail(e.loc, "frexp has no GLSL ES 3.00 / 1.20 equivalent");
      if ((n == "any" || n == "all") && a[0].type.is_scalar()) return expr(a[0], min);
      if (n == "select") {
        if (es_) {
          return "mix(" + expr(a[2], kAssignP) + ", " + expr(a[1], kAssignP) + ", " +
                 expr(a[0], kAssignP) + ")";
        }
        if (!e.type.is_floating()) fail(e.loc, "component-wise ?: on integers needs GLSL ES 3.00");
        return "mix(" + expr(a[2], kAssignP) + ", " + expr(a[1], kAssignP) + ", " +
               type_name(e.type) + "(" + expr(a[0], kAssignP) + "))";
      }
      if (n == "isfinite")
        return "!(isinf(" + expr(a[0], kAssignP) + ") || isnan(" + expr(a[0], kAssignP) + "))";
      if (!vs_ || (n != "dFdx" && n != "dFdy" && n != "fwidth")) {
      } else {
        fail(e.loc, n + " is not available in a vertex shader");
      }
      if (!es_) {  // GLSL 1.20 lacks these
        if (n == "round") return "floor(" + expr(a[0], kAdditiveP) + " + 0.5)";
        if (n == "trunc")
          return call(helper("trunc", a[0].type, T + " x", "return sign(x) * floor(abs(x));"), e);
        if (n == "sinh")
          return call(helper("sinh", a[0].type, T + " x", "return (exp(x) - exp(-x)) * 0.5;"), e);
        if (n == "cosh")
          return call(helper("cosh", a[0].type, T + " x", "return (exp(x) + exp(-x)) * 0.5;"), e);
        if (n == "tanh")
          return call(helper("tanh", a[0].type, T + " x",
                             "return (exp(2.0 * x) - 1.0) / (exp(2.0 * x) + 1.0);"),
                      e);
        if (n == "isnan")
          return paren(expr(a[0], kEqualityP) + " != " + expr(a[0], kEqualityP + 1), kEqualityP,
                       min);
        if (n == "determinant") {
          int d = a[0].type.rows;
          std::string body = d == 2   ? "return m[0][0] * m[1][1] - m[1][0] * m[0][1];"
                             : d == 3 ? "return dot(m[0], cross(m[1], m[2]));"
                                      : "";
          if (body.empty()) fail(e.loc, "determinant of a 4x4 matrix needs GLSL ES 3.00");
          return call(helper("determinant", scalar(Base::kFloat), T + " m", body), e);
        }
        if (n == "inverse" || n == "isinf" || n == "modf" || n == "textureSize") {
          fail(e.loc, n + " needs GLSL ES 3.00 (GLSL 1.20 has none)");
        }
      }
      return call(n, e);
    }
    // Cg / HLSL
    static const std::map<std::string, std::string> kNames = {{"fract", "frac"},
                                                              {"mix", "lerp"},
                                                              {"inversesqrt", "rsqrt"},
                                                              {"dFdx", "ddx"},
                                                              {"dFdy", "ddy"}};
    // HLSL's y runs down the screen: OpenGL's dFdy(x) is -ddy(x) (and -dFdy(x), from HLSL's
    // own ddy(x), is ddy(x): unary() below).
    if (n == "dFdy" && !cg_) return paren("-" + call("ddy", e), kUnaryP, min);
    auto it = kNames.find(n);
    if (it != kNames.end()) return call(it->second, e);
    if (n == "mod")
      return call(helper("mod", a[0].type, T + " x, " + T + " y", "return x - y * floor(x / y);"),
                  e);
    static const std::map<std::string, std::string> kRel = {
        {"lessThan", "<"},          {"lessThanEqual", "<="}, {"greaterThan", ">"},
        {"greaterThanEqual", ">="}, {"equal", "=="},         {"notEqual", "!="}};
    auto rel = kRel.find(n);
    if (rel != kRel.end()) {
      return paren(
          expr(a[0], kRelationalP) + " " + rel->second + " " + expr(a[1], kRelationalP + 1),
          kRelationalP, min);
    }
    if (n == "not") return paren("!" + expr(a[0], kUnaryP), kUnaryP, min);
    if (n == "select") {
      return paren(expr(a[0], kOrP) + " ? " + expr(a[1], kAssignP) + " : " + expr(a[2], kTernaryP),
                   kTernaryP, min);
    }
    if (n == "inverse" || n == "outerProduct") fail(e.loc, n + " has no Cg/HLSL equivalent");
    if (n == "isfinite" && cg_)
      return "!(isinf(" + expr(a[0], kAssignP) + ") || isnan(" + expr(a[0], kAssignP) + "))";
    return call(n, e);
  }

  std::string sw(const Expr& x, const char* comps) {
    if (x.type.is_scalar() && std::string(comps) == "x") return expr(x, kAssignP);
    return expr(x, kPostfixP) + "." + comps;
  }

  std::string texture(const Expr& e) {
    const std::string& n = e.name;
    const auto& a = e.args;
    SamplerKind k = a[0].type.sampler;
    bool shadow =
        k == SamplerKind::k1DShadow || k == SamplerKind::k2DShadow || k == SamplerKind::kCubeShadow;
    std::string s = expr(a[0], kAssignP);
    auto arg = [&](size_t i) { return expr(a[i], kAssignP); };
    if (glsl_) {
      if (vs_ && (n == "textureBias" || n == "textureProjBias")) {
        fail(e.loc, "texture lookup with a bias in a vertex shader");
      }
      if (es_) {
        std::string coord = a.size() > 1 ? arg(1) : "";
        if (k == SamplerKind::k1D) {
          // No 1D textures in GLSL ES: a 2D texture one texel high.
          if (n == "textureProj" || n == "textureProjLod" || n == "textureProjBias") {
            std::string c = a[1].type.rows == 4
                                ? "vec2(" + sw(a[1], "x") + " / " + sw(a[1], "w") + ", 0.5)"
                                : "vec2(" + sw(a[1], "x") + " / " + sw(a[1], "y") + ", 0.5)";
            std::string f = n == "textureProjLod" ? "textureLod" : "texture";
            return f + "(" + s + ", " + c + (a.size() > 2 ? ", " + arg(2) : "") + ")";
          }
          coord = n == "texelFetch" ? "ivec2(" + coord + ", 0)" : "vec2(" + coord + ", 0.5)";
        } else if (k == SamplerKind::k1DShadow) {
          coord = "vec3(" + sw(a[1], "x") + ", 0.5, " + sw(a[1], "z") + ")";
        } else if (k == SamplerKind::kRect && n != "texelFetch" && n != "textureSize") {
          if (n == "texture") {
            return "texture(" + s + ", " + expr(a[1], kMultiplicativeP) + " / vec2(textureSize(" +
                   s + ", 0)))";
          }
          if (n == "textureProj") {
            std::string q = a[1].type.rows == 4 ? sw(a[1], "w") : sw(a[1], "z");
            return "texture(" + s + ", " + sw(a[1], "xy") + " / " + q + " / vec2(textureSize(" + s +
                   ", 0)))";
          }
          fail(e.loc, n + " on a rectangle texture has no GLSL ES equivalent");
        }
        std::string f = n == "textureBias" ? "texture" : n == "textureProjBias" ? "textureProj" : n;
        std::string rest;
        for (size_t i = 2; i < a.size(); ++i) rest += ", " + arg(i);
        return f + "(" + s + ", " + coord + rest + ")";
      }
      // GLSL 1.20
      std::string dim = k == SamplerKind::k1D        ? "1D"
                        : k == SamplerKind::k3D      ? "3D"
                        : k == SamplerKind::kCube    ? "Cube"
                        : k == SamplerKind::kRect    ? "2DRect"
                        : k == SamplerKind::k2DArray ? "2DArray"  // GL_EXT_texture_array
                                                     : "2D";
      if (shadow) {
        std::string sd = k == SamplerKind::k1DShadow ? "1D" : "2D";
        if (n == "texture") return "shadow" + sd + "(" + s + ", " + arg(1) + ").r";
        if (n == "textureProj") return "shadow" + sd + "Proj(" + s + ", " + arg(1) + ").r";
        if (n == "textureLod") {
          if (!vs_) extensions_.insert("GL_ARB_shader_texture_lod");
          return "shadow" + sd + "Lod(" + s + ", " + arg(1) + ", " + arg(2) + ").r";
        }
        fail(e.loc, n + " on a shadow sampler has no GLSL 1.20 equivalent");
      }
      std::string base = "texture" + dim;
      if (n == "texture") return base + "(" + s + ", " + arg(1) + ")";
      if (n == "textureBias") return base + "(" + s + ", " + arg(1) + ", " + arg(2) + ")";
      if (n == "textureProj") return base + "Proj(" + s + ", " + arg(1) + ")";
      if (n == "textureProjBias") return base + "Proj(" + s + ", " + arg(1) + ", " + arg(2) + ")";
      if (n == "textureLod" || n == "textureProjLod") {
        if (!vs_) extensions_.insert("GL_ARB_shader_texture_lod");
        return base + (n == "textureProjLod" ? "ProjLod(" : "Lod(") + s + ", " + arg(1) + ", " +
               arg(2) + ")";
      }
      if (n == "textureGrad") {
        extensions_.insert("GL_ARB_shader_texture_lod");
        return base + "GradARB(" + s + ", " + arg(1) + ", " + arg(2) + ", " + arg(3) + ")";
      }
      fail(e.loc, n + " needs GLSL 1.30 or ES 3.00");
    }
    // Cg / HLSL
    if (k == SamplerKind::k2DArray && !cg_)
      fail(e.loc, "a 2D texture array has no HLSL SM3 equivalent (SM4: Texture2DArray)");
    if (k == SamplerKind::k2DArray) {  // Cg's fp40 / gp4 profiles
      if (n == "texture") return "tex2DARRAY(" + s + ", " + arg(1) + ")";
      if (n == "textureLod")
        return "tex2DARRAYlod(" + s + ", float4(" + arg(1) + ", " + arg(2) + "))";
      fail(e.loc, n + " on a 2D texture array has no Cg equivalent");
    }
    std::string dim = k == SamplerKind::k1D || k == SamplerKind::k1DShadow       ? "1D"
                      : k == SamplerKind::k3D                                    ? "3D"
                      : k == SamplerKind::kCube || k == SamplerKind::kCubeShadow ? "CUBE"
                      : k == SamplerKind::kRect && cg_                           ? "RECT"
                                                                                 : "2D";
    std::string f = "tex" + dim;
    int d = dim == "1D" ? 1 : dim == "3D" || dim == "CUBE" ? 3 : 2;
    auto four = [&](const std::string& last) {
      // float4 packing of tex*lod / tex*bias: coordinates, padding, then the level.
      std::string c = arg(1);
      if (d == 1) return "float4(" + c + ", 0.0, 0.0, " + last + ")";
      if (d == 2) return "float4(" + c + ", 0.0, " + last + ")";
      return "float4(" + c + ", " + last + ")";
    };
    if (shadow) {
      if (n == "texture") {
        if (cg_) return f + "(" + s + ", " + arg(1) + ").x";
        return "tex2Dproj(" + s + ", float4(" + arg(1) + ", 1.0)).x";
      }
      if (n == "textureProj") return f + "proj(" + s + ", " + arg(1) + ").x";
      if (n == "textureLod") return f + "lod(" + s + ", float4(" + arg(1) + ", " + arg(2) + ")).x";
      fail(e.loc, n + " on a shadow sampler has no Cg/HLSL equivalent");
    }
    if (k == SamplerKind::kRect && !cg_)
      warn(e.loc, "rectangle texture read as 2D with unnormalised coordinates");
    if (n == "texture") return f + "(" + s + ", " + arg(1) + ")";
    if (n == "textureBias") return f + "bias(" + s + ", " + four(arg(2)) + ")";
    if (n == "textureLod") return f + "lod(" + s + ", " + four(arg(2)) + ")";
    if (n == "textureProj") {
      if (!cg_ && a[1].type.rows == 3) {
        return f + "proj(" + s + ", float4(" + sw(a[1], "xy") + ", 0.0, " + sw(a[1], "z") + "))";
      }
      if (!cg_ && a[1].type.rows == 2) {
        return f + "proj(" + s + ", float4(" + sw(a[1], "x") + ", 0.0, 0.0, " + sw(a[1], "y") +
               "))";
      }
      return f + "proj(" + s + ", " + arg(1) + ")";
    }
    if (n == "textureProjLod" || n == "textureProjBias") {
      std::string q = a[1].type.rows == 4   ? sw(a[1], "w")
                      : a[1].type.rows == 3 ? sw(a[1], "z")
                                            : sw(a[1], "y");
      std::string c = d == 1 ? sw(a[1], "x") : d == 2 ? sw(a[1], "xy") : sw(a[1], "xyz");
      std::string pad = d == 1 ? ", 0.0, 0.0, " : d == 2 ? ", 0.0, " : ", ";
      return f + (n == "textureProjLod" ? "lod(" : "bias(") + s + ", float4(" + c + " / " + q +
             pad + arg(2) + "))";
    }
    if (n == "textureGrad") {
      if (cg_) return f + "(" + s + ", " + arg(1) + ", " + arg(2) + ", " + arg(3) + ")";
      return f + "grad(" + s + ", " + arg(1) + ", " + arg(2) + ", " + arg(3) + ")";
    }
    if (n == "texelFetch" && cg_) {
      std::string c = arg(1);
      std::string pack = d == 1   ? "int4(" + c + ", 0, 0, " + arg(2) + ")"
                         : d == 2 ? "int4(" + c + ", 0, " + arg(2) + ")"
                                  : "int4(" + c + ", " + arg(2) + ")";
      return f + "fetch(" + s + ", " + pack + ")";
    }
    if (n == "textureSize" && cg_) return f + "size(" + s + ", " + arg(1) + ")";
    fail(e.loc, n + " has no " + std::string(cg_ ? "Cg" : "HLSL SM3") + " equivalent");
  }

  const Module& m_;
  Target t_;
  const EmitOptions& o_;
  std::vector<Diag>* diags_;
  bool glsl_ = false, es_ = false, cg_ = false, vs_ = false, many_frag_outputs_ = false;
  std::map<std::string, const StructDef*> structs_;
  std::map<std::string, std::string> helpers_;
  int temporaries_ = 0;  // slc_argN: call_through_temporaries' temporaries
  std::map<std::string, std::string> frag_outputs_;  // GLSL 1.20: output name -> gl_Frag*
  std::map<const Expr*, std::string> output_uses_;   // the kVars that name an output
  std::set<std::string> extensions_;
  std::set<std::string> samplers_used_;
  std::set<std::string> names_;                 // collect_names(), and renames given out
  std::map<std::string, std::string> renamed_;  // by ident()
};

}  // namespace

std::string emit(const ir::Module& module, Target target, const EmitOptions& options,
                 std::vector<ir::Diag>* diags) {
  Writer w(module, target, options, diags);
  return w.run();
}

}  // namespace sx3d::slc::back

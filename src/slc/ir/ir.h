// The SLC intermediate representation: a typed AST of the language that Cg, HLSL and GLSL
// share. Front ends build it, the checker (check.cpp) fixes every expression's exact type
// and makes implicit conversions explicit, xml.cpp writes and reads it, back ends print it.
//
// Matrices are mathematical: rows x cols, whatever the source's storage convention.
// mul(a, b) is the mathematical product; HLSL floatRxC is GLSL matCxR.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace sx3d::slc::ir {

struct Loc {
  int line = 0;
  int column = 0;
};

enum class Dialect : uint8_t { kCg, kHlsl, kGlsl };
enum class StageKind : uint8_t { kVertex, kFragment };

enum class Base : uint8_t {
  kVoid,
  kBool,
  kInt,
  kUint,
  kHalf,
  kFixed,
  kFloat,
  kDouble,
  kSampler,
  kStruct,
  kError,  // after a reported error; never reaches a back end
};

enum class SamplerKind : uint8_t {
  kAny,  // HLSL "sampler": the lookups decide
  k1D,
  k2D,
  k3D,
  kCube,
  kRect,
  k1DShadow,
  k2DShadow,
  kCubeShadow,
  k2DArray,
};

struct Type {
  Base base = Base::kVoid;
  uint8_t rows = 1;  // vector size, or matrix rows
  uint8_t cols = 1;  // matrix columns; 1 for scalars and vectors
  bool matrix = false;
  SamplerKind sampler = SamplerKind::kAny;
  std::string name;        // struct name
  std::vector<int> array;  // array dimensions, outermost first; -1 unsized

  bool is_scalar() const { return !matrix && rows == 1 && array.empty() && is_numeric(); }
  bool is_vector() const { return !matrix && rows > 1 && array.empty(); }
  bool is_numeric() const { return base >= Base::kBool && base <= Base::kDouble; }
  bool is_floating() const { return base >= Base::kHalf && base <= Base::kDouble; }
  bool is_integer() const { return base == Base::kInt || base == Base::kUint; }
  bool is_array() const { return !array.empty(); }
  int components() const { return rows * cols; }
  bool operator==(const Type& o) const {
    return base == o.base && rows == o.rows && cols == o.cols && matrix == o.matrix &&
           sampler == o.sampler && name == o.name && array == o.array;
  }
  bool operator!=(const Type& o) const { return !(*this == o); }
};

Type scalar(Base base);
Type vector(Base base, int size);
Type matrix(Base base, int rows, int cols);
Type sampler(SamplerKind kind);
Type element_type(const Type& array_type);  // drops the outermost array dimension
Type with_base(const Type& t, Base base);
// Neutral (XML) name: "float3", "half4x3" (rows x cols), "sampler2D", struct name. No array.
std::string neutral_name(const Type& t);
bool parse_neutral_name(const std::string& name, Type* out);

enum class ExprKind : uint8_t {
  kLiteral,    // text: "1.0", "3", "true"; type decides
  kVar,        // name
  kUnary,      // op: "-", "+", "!", "~", "++pre", "--pre", "post++", "post--"
  kBinary,     // op: "+", "-", "*" (component-wise), "/", "%", "<", ..., "&&", "||", "&", "|", "^",
               // "<<", ">>"
  kAssign,     // op: "=", "+=", ...
  kTernary,    // args: cond, a, b
  kCall,       // user function: name
  kBuiltin,    // neutral built-in: name ("mul", "mix", "fract", "texture", ...)
  kConstruct,  // type constructor: type; args; row_major for HLSL/Cg matrix constructors
  kCast,       // explicit or implicit conversion to type (args[0]); implicit=true when inserted
  kIndex,      // args: base, index; on matrices: row (HLSL/Cg) or column (GLSL) per matrix_row
  kMember,     // struct field or swizzle: name; swizzle=true for vectors/scalars
  kMatrixElement,  // HLSL m._m01/_11: name holds the element list "01" pairs row,col
  kComma,          // args evaluated in order
  kInitList,       // { a, b, c }: flat brace initialiser (type set by the checker)
};

struct Expr {
  ExprKind kind = ExprKind::kLiteral;
  std::string name;  // op / function / variable / member / literal text
  Type type;         // fixed by the checker
  std::vector<Expr> args;
  Loc loc;
  bool implicit = false;    // kCast inserted by the checker
  bool swizzle = false;     // kMember on a vector
  bool row_major = false;   // kConstruct of a matrix from Cg/HLSL: arguments fill rows
  bool matrix_row = false;  // kIndex of a matrix: selects a row (Cg/HLSL) not a column
  bool lvalue = false;      // set by the checker
  bool glsl_op = false;     // written in GLSL: M * v is a product, v == w compares all
};

enum class Storage : uint8_t {
  kNone,    // local or plain global (HLSL: a non-static global is a uniform)
  kConst,   // const (compile-time where the source says so)
  kStatic,  // HLSL/Cg static global
  kUniform,
  kIn,  // entry parameter in / GLSL in / attribute / varying-in
  kOut,
  kInOut,
  kShared,  // GLSL 1.x varying declared in source but ambiguous; the stage decides
};

struct Qualifiers {
  Storage storage = Storage::kNone;
  bool is_const = false;   // "const" besides another storage (in const, uniform const)
  bool attribute = false;  // GLSL "attribute"
  bool varying = false;    // GLSL "varying"
  bool flat = false;
  bool centroid = false;
  bool noperspective = false;
  bool invariant = false;
  std::string precision;   // "lowp", "mediump", "highp" or ""
  bool row_major = false;  // HLSL row_major / column_major on matrices
  bool column_major = false;
  int location = -1;  // GLSL layout(location = N)
};

struct VarDecl {
  std::string name;
  Type type;
  Qualifiers qual;
  std::string semantic;  // as written, upper-cased: "TEXCOORD0", "POSITION", "COLOR"
  std::unique_ptr<Expr> init;
  Loc loc;
  std::string comment;

  VarDecl() = default;
  VarDecl(const VarDecl& o) { *this = o; }
  VarDecl& operator=(const VarDecl& o) {
    name = o.name, type = o.type, qual = o.qual, semantic = o.semantic, loc = o.loc;
    comment = o.comment;
    init = o.init ? std::make_unique<Expr>(*o.init) : nullptr;
    return *this;
  }
  VarDecl(VarDecl&&) = default;
  VarDecl& operator=(VarDecl&&) = default;
};

enum class StmtKind : uint8_t {
  kBlock,
  kExpr,
  kDecl,  // decls: one or more local variables
  kIf,    // expr = condition, body[0] = then, body[1] = else (optional)
  kFor,   // body[0] = init (kDecl/kExpr/kEmpty), expr = cond (kind kLiteral "" when absent), step,
          // body[1]
  kWhile,
  kDoWhile,
  kReturn,  // has_expr
  kBreak,
  kContinue,
  kDiscard,
  kEmpty,
  kSwitch,  // expr, body = cases (kCase)
  kCase,    // has_expr (false = default), body = statements
};

struct Stmt {
  StmtKind kind = StmtKind::kEmpty;
  Expr expr;
  Expr step;
  bool has_expr = false;
  bool has_step = false;
  std::vector<Stmt> body;
  std::vector<VarDecl> decls;
  std::string attributes;  // "[unroll]" "[loop]" "[branch]" ... as written, kept for HLSL
  std::string comment;
  Loc loc;
};

struct Function {
  std::string name;
  Type return_type;
  std::string return_semantic;
  std::vector<VarDecl> params;
  bool has_body = false;  // false: a prototype
  Stmt body;              // kBlock
  bool is_inline = false;
  Loc loc;
  std::string comment;
};

struct StructDef {
  std::string name;
  std::vector<VarDecl> members;
  Loc loc;
  std::string comment;
};

enum class DeclKind : uint8_t { kStruct, kVar, kFunction, kPrecision, kComment };

struct Decl {
  DeclKind kind = DeclKind::kVar;
  StructDef struct_def;
  std::vector<VarDecl> vars;  // one declaration statement may declare several
  Function function;
  std::string text;  // kPrecision: "mediump float"; kComment: the comment
};

struct Module {
  Dialect dialect = Dialect::kGlsl;
  StageKind stage = StageKind::kVertex;
  int glsl_version = 110;  // from #version (GLSL input); 300 with es for ES 3.00
  bool glsl_es = false;
  std::string entry = "main";
  std::vector<Decl> decls;
};

const char* dialect_name(Dialect d);

// A reference to the variable `name` of type t, for passes that build expressions.
Expr var_ref(const std::string& name, const Type& t);

}  // namespace sx3d::slc::ir

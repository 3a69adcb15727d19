#include "slc/ir/ir.h"

namespace sx3d::slc::ir {

Type scalar(Base base) {
  Type t;
  t.base = base;
  return t;
}

Type vector(Base base, int size) {
  Type t;
  t.base = base;
  t.rows = static_cast<uint8_t>(size);
  return t;
}

Type matrix(Base base, int rows, int cols) {
  Type t;
  t.base = base;
  t.rows = static_cast<uint8_t>(rows);
  t.cols = static_cast<uint8_t>(cols);
  t.matrix = true;
  return t;
}

Type sampler(SamplerKind kind) {
  Type t;
  t.base = Base::kSampler;
  t.sampler = kind;
  return t;
}

Type element_type(const Type& array_type) {
  Type t = array_type;
  if (!t.array.empty()) t.array.erase(t.array.begin());
  return t;
}

Type with_base(const Type& t, Base base) {
  Type r = t;
  r.base = base;
  return r;
}

namespace {
const char* base_word(Base b) {
  switch (b) {
    case Base::kVoid:
      return "void";
    case Base::kBool:
      return "bool";
    case Base::kInt:
      return "int";
    case Base::kUint:
      return "uint";
    case Base::kHalf:
      return "half";
    case Base::kFixed:
      return "fixed";
    case Base::kFloat:
      return "float";
    case Base::kDouble:
      return "double";
    case Base::kSampler:
      return "sampler";
    case Base::kStruct:
      return "struct";
    case Base::kError:
      return "error";
  }
  return "error";
}

const char* sampler_word(SamplerKind k) {
  switch (k) {
    case SamplerKind::kAny:
      return "sampler";
    case SamplerKind::k1D:
      return "sampler1D";
    case SamplerKind::k2D:
      return "sampler2D";
    case SamplerKind::k3D:
      return "sampler3D";
    case SamplerKind::kCube:
      return "samplerCUBE";
    case SamplerKind::kRect:
      return "samplerRECT";
    case SamplerKind::k1DShadow:
      return "sampler1DShadow";
    case SamplerKind::k2DShadow:
      return "sampler2DShadow";
    case SamplerKind::kCubeShadow:
      return "samplerCUBEShadow";
    case SamplerKind::k2DArray:
      return "sampler2DArray";
  }
  return "sampler";
}
}  // namespace

std::string neutral_name(const Type& t) {
  if (t.base == Base::kStruct) return t.name;
  if (t.base == Base::kSampler) return sampler_word(t.sampler);
  std::string s = base_word(t.base);
  if (t.matrix) return s + std::to_string(t.rows) + "x" + std::to_string(t.cols);
  if (t.rows > 1) return s + std::to_string(t.rows);
  return s;
}

bool parse_neutral_name(const std::string& name, Type* out) {
  for (int k = 0; k <= static_cast<int>(SamplerKind::k2DArray); ++k) {
    if (name == sampler_word(static_cast<SamplerKind>(k))) {
      *out = sampler(static_cast<SamplerKind>(k));
      return true;
    }
  }
  for (int b = static_cast<int>(Base::kVoid); b <= static_cast<int>(Base::kDouble); ++b) {
    std::string w = base_word(static_cast<Base>(b));
    if (name.rfind(w, 0) != 0) continue;
    std::string rest = name.substr(w.size());
    if (rest.empty()) {
      *out = scalar(static_cast<Base>(b));
      return true;
    }
    if (rest.size() == 1 && rest[0] >= '2' && rest[0] <= '4') {
      *out = vector(static_cast<Base>(b), rest[0] - '0');
      return true;
    }
    if (rest.size() == 3 && rest[1] == 'x' && rest[0] >= '1' && rest[0] <= '4' && rest[2] >= '1' &&
        rest[2] <= '4') {
      *out = matrix(static_cast<Base>(b), rest[0] - '0', rest[2] - '0');
      return true;
    }
  }
  return false;
}

const char* dialect_name(Dialect d) {
  switch (d) {
    case Dialect::kCg:
      return "cg";
    case Dialect::kHlsl:
      return "hlsl";
    case Dialect::kGlsl:
      return "glsl";
  }
  return "glsl";
}

Expr var_ref(const std::string& name, const Type& t) {
  Expr e;
  e.kind = ExprKind::kVar;
  e.name = name;
  e.type = t;
  return e;
}

}  // namespace sx3d::slc::ir

#include "x3d/field_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include "base/huge_pages.h"
#include "base/run_together.h"

namespace sx3d::x3d {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ',';
}

constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

struct Cursor {
  const char* begin;
  const char* p;
  const char* end;
  void skip() {
    while (p < end && is_space(*p)) ++p;
  }
  bool done() {
    skip();
    return p >= end;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw ValueError(static_cast<size_t>(p - begin), what);
  }
  // The word at p, for messages; p stays where the fault is.
  std::string_view word() const {
    const char* q = p;
    while (q < end && !is_space(*q) && *q != '"') ++q;
    return {p, static_cast<size_t>(q - p)};
  }
};

double read_double(Cursor& c) {
  double v;
  const char* q = parse_double(c.p, c.end, v);
  if (!q) c.fail("expected a number, found '" + std::string(c.word()) + "'");
  if (!std::isfinite(v)) c.fail("number out of range: '" + std::string(c.word()) + "'");
  c.p = q;
  return v;
}

// A float field's value: one that a float cannot hold is an error, not a silent infinity
// (which no X3D reader, ours included, would read back).
float read_float(Cursor& c) {
  const char* at = c.p;
  double v = read_double(c);
  if (std::abs(v) > double(std::numeric_limits<float>::max())) {
    c.p = at;
    c.fail("number out of range for a 32-bit float: '" + std::string(c.word()) + "'");
  }
  return static_cast<float>(v);
}

int32_t read_int(Cursor& c) {
  int32_t v;
  const char* q = parse_int32(c.p, c.end, v);
  if (!q) c.fail("expected an integer, found '" + std::string(c.word()) + "'");
  c.p = q;
  return v;
}

bool read_bool(Cursor& c, Encoding enc) {
  std::string_view w = c.word();
  c.p += w.size();
  if (w == "true" || w == "TRUE") return true;
  if (w == "false" || w == "FALSE") return false;
  c.p -= w.size();
  c.fail(std::string("expected ") + (enc == Encoding::kXml ? "true or false" : "TRUE or FALSE") +
         ", found '" + std::string(w) + "'");
}

std::string read_string(Cursor& c) {
  if (c.p >= c.end || *c.p != '"') c.fail("expected a string in double quotes");
  ++c.p;
  std::string s;
  while (true) {
    if (c.p >= c.end) c.fail("string not closed by a double quote");
    char ch = *c.p++;
    if (ch == '"') break;
    if (ch == '\\' && c.p < c.end) ch = *c.p++;
    s += ch;
  }
  return s;
}

template <class T, class Read>
void read_all(Cursor& c, std::vector<T>& out, bool multi, int comps, Read read) {
  while (!c.done()) {
    if (!multi && out.size() >= static_cast<size_t>(std::max(comps, 1)))
      c.fail("too many numbers for one value");
    out.push_back(read());
  }
  if (comps > 0 && out.size() % static_cast<size_t>(comps) != 0)
    c.fail("expected a multiple of " + std::to_string(comps) + " numbers, found " +
           std::to_string(out.size()));
  if (!multi && comps > 0 && out.size() != static_cast<size_t>(comps))
    c.fail("expected " + std::to_string(comps) + " numbers, found " + std::to_string(out.size()));
}

}  // namespace

const char* parse_double(const char* p, const char* end, double& out) {
  const char* s = p;
  bool negative = false;
  if (p < end && (*p == '-' || *p == '+')) negative = *p++ == '-';
  uint64_t mantissa = 0;
  int digits = 0, exponent = 0;
  bool any = false;
  while (p < end && *p >= '0' && *p <= '9') {
    if (digits < 19) {
      mantissa = mantissa * 10 + static_cast<uint64_t>(*p - '0');
      if (mantissa) ++digits;
    } else {
      ++exponent;
    }
    ++p;
    any = true;
  }
  if (p < end && *p == '.') {
    ++p;
    while (p < end && *p >= '0' && *p <= '9') {
      if (digits < 19) {
        mantissa = mantissa * 10 + static_cast<uint64_t>(*p - '0');
        if (mantissa) ++digits;
        --exponent;
      }
      ++p;
      any = true;
    }
  }
  if (!any) {
    // inf / nan are not X3D; reject them too.
    return nullptr;
  }
  if (p < end && (*p == 'e' || *p == 'E')) {
    const char* e = p + 1;
    bool eneg = false;
    if (e < end && (*e == '-' || *e == '+')) eneg = *e++ == '-';
    if (e < end && *e >= '0' && *e <= '9') {
      int ev = 0;
      while (e < end && *e >= '0' && *e <= '9') {
        if (ev < 100000) ev = ev * 10 + (*e - '0');
        ++e;
      }
      exponent += eneg ? -ev : ev;
      p = e;
    }
  }
  if (p < end && !is_space(*p) && *p != ']' && *p != '"' && *p != '}' && *p != '[' && *p != '#')
    return nullptr;
  if (digits <= 15 && exponent >= -22 && exponent <= 22) {
    double v = static_cast<double>(mantissa);
    v = exponent < 0 ? v / kPow10[-exponent] : v * kPow10[exponent];
    out = negative ? -v : v;
    return p;
  }
  // Rare: many digits or a large exponent. strtod needs a terminated copy.
  char buf[128];
  size_t n = static_cast<size_t>(p - s);
  if (n >= sizeof buf) {
    std::string copy(s, n);
    out = std::strtod(copy.c_str(), nullptr);
  } else {
    std::memcpy(buf, s, n);
    buf[n] = 0;
    out = std::strtod(buf, nullptr);
  }
  return p;
}

const char* parse_int32(const char* p, const char* end, int32_t& out) {
  bool negative = false;
  if (p < end && (*p == '-' || *p == '+')) negative = *p++ == '-';
  int64_t v = 0;
  bool any = false;
  if (end - p > 2 && p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) {
    p += 2;
    while (p < end) {
      char c = *p;
      int d = c >= '0' && c <= '9'   ? c - '0'
              : c >= 'a' && c <= 'f' ? c - 'a' + 10
              : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                     : -1;
      if (d < 0) break;
      v = v * 16 + d;
      if (v > 0xFFFFFFFFLL) return nullptr;
      ++p;
      any = true;
    }
    if (!any) return nullptr;
    // Hex pixels fill all 32 bits.
    if (p < end && !is_space(*p) && *p != ']' && *p != '}' && *p != '#') return nullptr;
    out = static_cast<int32_t>(static_cast<uint32_t>(negative ? -v : v));
    return p;
  }
  while (p < end && *p >= '0' && *p <= '9') {
    v = v * 10 + (*p - '0');
    if (v > 2147483648LL) return nullptr;
    ++p;
    any = true;
  }
  if (!any) return nullptr;
  if (p < end && !is_space(*p) && *p != ']' && *p != '}' && *p != '#') return nullptr;
  if (negative) v = -v;
  if (v > 2147483647LL) return nullptr;
  out = static_cast<int32_t>(v);
  return p;
}

Value parse_value(FieldType type, std::string_view text, Encoding enc) {
  Value v(type);
  Cursor c{text.data(), text.data(), text.data() + text.size()};
  bool multi = is_multi(type);
  int comps = components(type);
  switch (scalar_kind(type)) {
    case ScalarKind::kBool:
      read_all(c, v.as<uint8_t>(), multi, 1, [&] { return uint8_t{read_bool(c, enc)}; });
      break;
    case ScalarKind::kInt32:
      if (type == FieldType::SFImage || type == FieldType::MFImage) {
        auto& out = v.as<int32_t>();
        while (!c.done()) {
          size_t header = out.size();
          for (int i = 0; i < 3; ++i) {
            if (c.done()) c.fail("SFImage needs width, height and components");
            out.push_back(read_int(c));
          }
          int64_t pixels = int64_t{out[header]} * out[header + 1];
          if (out[header] < 0 || out[header + 1] < 0 || out[header + 2] < 0 ||
              out[header + 2] > 4 || pixels > (int64_t{1} << 28))
            c.fail("bad SFImage size");
          for (int64_t i = 0; i < pixels; ++i) {
            if (c.done()) c.fail("SFImage has fewer pixels than width*height");
            out.push_back(read_int(c));
          }
          if (type == FieldType::SFImage) {
            if (!c.done()) c.fail("SFImage has more pixels than width*height");
            break;
          }
        }
        if (type == FieldType::SFImage && out.empty()) out = {0, 0, 0};
      } else {
        read_all(c, v.as<int32_t>(), multi, 1, [&] { return read_int(c); });
      }
      break;
    case ScalarKind::kFloat:
      read_all(c, v.as<float>(), multi, comps, [&] { return read_float(c); });
      break;
    case ScalarKind::kDouble:
      read_all(c, v.as<double>(), multi, comps, [&] { return read_double(c); });
      break;
    case ScalarKind::kString: {
      auto& out = v.as<std::string>();
      if (!multi) {
        if (enc == Encoding::kXml) {
          out.assign(1, std::string(text));
        } else {
          c.skip();
          out.assign(1, read_string(c));
          if (!c.done()) c.fail("one string expected");
        }
        break;
      }
      c.skip();
      // The XML encoding allows a lone unquoted string for a one-string MFString.
      if (enc == Encoding::kXml && c.p < c.end && *c.p != '"') {
        std::string_view rest(c.p, static_cast<size_t>(c.end - c.p));
        while (!rest.empty() && is_space(rest.back()) && rest.back() != ',') rest.remove_suffix(1);
        out.emplace_back(rest);
        break;
      }
      while (!c.done()) out.push_back(read_string(c));
      break;
    }
    case ScalarKind::kNode:
      throw std::logic_error("parse_value: node fields are not text");
    case ScalarKind::kRaw:
      v.as<std::string>().assign(1, std::string(text));
      break;
  }
  return v;
}

void append_number(std::string& out, int32_t v) {
  char buf[16];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

namespace {

// The longest text of a float: "-1.17549435e-38" (shortest round trip) or "-9999999.9999999"
// (the fixed path), each under 24.
constexpr size_t kMaxFloatChars = 24;

// The digits of n with a decimal point `decimals` places from the right (0.00x: leading zeros).
char* put_decimal(char* p, uint64_t n, int decimals) {
  char digits[24];
  int len = 0;
  do {
    digits[len++] = static_cast<char>('0' + n % 10);
    n /= 10;
  } while (n);
  while (len <= decimals) digits[len++] = '0';
  for (int i = len - 1; i >= decimals; --i) *p++ = digits[i];
  if (decimals) {
    *p++ = '.';
    for (int i = decimals - 1; i >= 0; --i) *p++ = digits[i];
  }
  return p;
}

// "00" .. "99".
constexpr char kTwoDigits[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// The digits of n (no sign), two at a time from the right.
char* put_uint(char* p, uint32_t n) {
  int len = n < 10           ? 1
            : n < 100        ? 2
            : n < 1000       ? 3
            : n < 10000      ? 4
            : n < 100000     ? 5
            : n < 1000000    ? 6
            : n < 10000000   ? 7
            : n < 100000000  ? 8
            : n < 1000000000 ? 9
                             : 10;
  char* end = p + len;
  char* q = end;
  while (n >= 100) {
    uint32_t k = (n % 100) * 2;
    n /= 100;
    *--q = kTwoDigits[k + 1];
    *--q = kTwoDigits[k];
  }
  if (n >= 10) {
    *--q = kTwoDigits[n * 2 + 1];
    *--q = kTwoDigits[n * 2];
  } else {
    *--q = static_cast<char>('0' + n);
  }
  return end;
}

// ".ddd" of each fraction 0..999 in thousandths, and how much of it to keep (no trailing
// zeros; nothing for 0).
struct FracTable {
  char text[1000][4];
  uint8_t length[1000];
};
constexpr FracTable make_frac_table() {
  FracTable t{};
  for (int f = 0; f < 1000; ++f) {
    t.text[f][0] = '.';
    t.text[f][1] = static_cast<char>('0' + f / 100);
    t.text[f][2] = static_cast<char>('0' + f / 10 % 10);
    t.text[f][3] = static_cast<char>('0' + f % 10);
    t.length[f] = static_cast<uint8_t>(f == 0 ? 0 : f % 100 == 0 ? 2 : f % 10 == 0 ? 3 : 4);
  }
  return t;
}
constexpr FracTable kFrac = make_frac_table();

// n / 1000 as decimal text without trailing zeros (1500 -> "1.5", 2000 -> "2", 7 -> "0.007"),
// for n < 10^7: fixed-size copies and table lengths, no branch on the digits (they are
// random, and mispredicted branches cost more than the copies). Writes up to 8 bytes.
char* put_milli(char* p, uint32_t n) {
  uint32_t whole = n / 1000, frac = n % 1000;
  if (whole >= 10000) {
    p = put_uint(p, whole);
  } else {
    char w[8] = {kTwoDigits[2 * (whole / 100)], kTwoDigits[2 * (whole / 100) + 1],
                 kTwoDigits[2 * (whole % 100)], kTwoDigits[2 * (whole % 100) + 1]};
    int len = 1 + (whole >= 10) + (whole >= 100) + (whole >= 1000);
    std::memcpy(p, w + 4 - len, 4);
    p += len;
  }
  std::memcpy(p, kFrac.text[frac], 4);
  return p + kFrac.length[frac];
}

// The shortest fixed-point text (no exponent) that reads back to v, for |v| < 1e7 with at
// most 7 decimals: integer arithmetic after one multiply, no library call, no allocation.
// Molecule scenes are made of such numbers (coordinates rounded to 0.001, colours), and
// this is what makes writing a million atoms fast (Emscripten 3.1.6 has no floating-point
// to_chars, and snprintf is several times slower). Returns false for the rest.
//
// Exactness: a decimal r / 10^p is written only when it lies closer to v than half the gap
// to v's neighbouring floats, so the correctly rounded strtof of the text is v; the first p (fewest
// decimals) that has one gives the shortest such text. The test
// FieldText.FastFloatTextReadsBackAndMatchesSnprintf checks millions of values against strtof and
// snprintf.
char* put_fixed(char* p, float v) {
  float a = std::fabs(v);
  if (!(a < 1e7f)) return nullptr;  // also NaN, infinities
  if (std::signbit(v)) *p++ = '-';
  if (a == 0) {
    *p++ = '0';
    return p;
  }
  uint32_t bits;
  std::memcpy(&bits, &a, sizeof bits);
  int exponent = static_cast<int>(bits >> 23) - 127;
  if (exponent < -30) return nullptr;  // tiny and subnormal values: the general path
  // 2^(exponent - 23), the spacing of floats at v, built from its bits (ldexp is a call).
  uint64_t ulp_bits = static_cast<uint64_t>(exponent - 23 + 1023) << 52;
  double ulp;
  std::memcpy(&ulp, &ulp_bits, sizeof ulp);
  double d = a;
  // Scenes round coordinates to 0.001, so start there. Any text with fewer decimals is also a
  // three-decimal text, so if the nearest three-decimal one does not read back, none of those
  // does; and below 8192 the float spacing (<= 2^-10) leaves room for only one three-decimal
  // text that reads back, so the shortest is that one with its trailing zeros dropped.
  int first = 0;
  if (a < 8192.0f) {
    // In thousandths: t = 1000 d is exact in double (24 + 10 bits), so is r - t, and the
    // test |r - t| < 1000 half_gap is the test |r / 1000 - d| < half_gap without the
    // division's rounding (the margin stays). r is t rounded half to even (nearbyint's
    // rounding) by the 2^52 + 2^51 addition, with no library call.
    double t = d * 1000.0;
    double r = (t + 6755399441055744.0) - 6755399441055744.0;
    double half_gap = ((bits & 0x7fffff) == 0 && r < t ? 0.25 : 0.5) * ulp * (1 - 1e-9);
    if (std::fabs(r - t) < 1000.0 * half_gap) return put_milli(p, static_cast<uint32_t>(r));
    first = 4;
  }
  for (int decimals = first; decimals <= 7; ++decimals) {
    double scaled = d * kPow10[decimals];
    double r = std::nearbyint(scaled);
    double back = r / kPow10[decimals];
    // Half the gap to the neighbour on that side (below a power of two the gap halves),
    // less a hair for the rounding of the two double operations above.
    double half_gap = ((bits & 0x7fffff) == 0 && back < d ? 0.25 : 0.5) * ulp * (1 - 1e-9);
    if (std::fabs(back - d) >= half_gap) continue;
    return put_decimal(p, static_cast<uint64_t>(r), decimals);
  }
  return nullptr;
}

}  // namespace

#if defined(__EMSCRIPTEN__)
// Emscripten's libc++ has no floating-point to_chars: find the shortest %g that reads back.
template <class T>
static char* put_shortest(char* p, T v, int max_digits) {
  char buf[40];
  int n = 0;
  for (int digits = 6; digits <= max_digits; ++digits) {
    n = std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(v));
    if (static_cast<T>(std::strtod(buf, nullptr)) == v) break;
  }
  std::memcpy(p, buf, static_cast<size_t>(n));
  return p + n;
}
static char* put_float(char* p, float v) {
  char* end = put_fixed(p, v);
  return end ? end : put_shortest(p, v, 9);
}
void append_number(std::string& out, double v) {
  char buf[40];
  out.append(buf, put_shortest(buf, v, 17));
}
#else
static char* put_float(char* p, float v) {
  char* end = put_fixed(p, v);
  return end ? end : std::to_chars(p, p + kMaxFloatChars, v).ptr;
}
void append_number(std::string& out, double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}
#endif
void append_number(std::string& out, float v) {
  char buf[kMaxFloatChars];
  out.append(buf, put_float(buf, v));
}

size_t text_size_estimate(const Value& v) {
  switch (scalar_kind(v.type)) {
    case ScalarKind::kString:
    case ScalarKind::kRaw: {
      size_t n = 0;
      for (const std::string& s : v.as<std::string>()) n += s.size() + 3;
      return n;
    }
    case ScalarKind::kNode:
      return 0;
    default:
      // "-1234.567 ": an over-estimate costs untouched address space, an under-estimate a
      // copy of the whole text.
      return v.size() * 10;
  }
}

void reserve_scene_text(std::string& out, const Scene& scene) {
  size_t estimate = scene.nodes.size() * 64 + 1024;
  for (const Node& n : scene.nodes)
    for (const Field& f : n.fields) estimate += text_size_estimate(f.value);
  out.reserve(estimate);
  advise_huge_pages(out.data(), out.capacity());
}

void append_quoted(std::string& out, std::string_view s) {
  out += '"';
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  out += '"';
}

namespace {

// A chunk at a time into a buffer on the stack, then one append: a million atoms are 20
// million numbers, and an append per number costs a call and a capacity check each.
// `index` is that of *begin in the whole array (no separator before the first).
void append_floats_serial(std::string& out, const float* begin, const float* end, size_t index) {
  constexpr size_t kChunk = 512;  // 12.8 KB of stack
  char buf[kChunk * (kMaxFloatChars + 1)];
  for (const float* b = begin; b < end; b += kChunk) {
    const float* e = std::min(end, b + kChunk);
    char* p = buf;
    for (const float* f = b; f < e; ++f, ++index) {
      if (index) *p++ = ' ';
      p = put_float(p, *f);
    }
    out.append(buf, p);
  }
}

// Big arrays (a million atoms' translations) are formatted in two halves at once (natively): the
// second half into a string of its own, appended after the first. The copy costs a tenth of
// the formatting.
void append_floats(std::string& out, const float* begin, const float* end, size_t index) {
  constexpr size_t kTogetherFrom = size_t{1} << 16;
  auto n = static_cast<size_t>(end - begin);
  if (!kRunsTogether || n < kTogetherFrom) return append_floats_serial(out, begin, end, index);
  const float* middle = begin + n / 2;
  std::string second;
  run_together([&] { append_floats_serial(out, begin, middle, index); },
               [&] {
                 second.reserve(static_cast<size_t>(end - middle) * (kMaxFloatChars + 1));
                 advise_huge_pages(second.data(), second.capacity());
                 append_floats_serial(second, middle, end, index + n / 2);
               });
  out += second;
}

}  // namespace

void append_value(std::string& out, const Value& v, Encoding enc) {
  auto sep = [&](size_t i) {
    if (i) out += ' ';
  };
  switch (scalar_kind(v.type)) {
    case ScalarKind::kBool: {
      const auto& d = v.as<uint8_t>();
      for (size_t i = 0; i < d.size(); ++i) {
        sep(i);
        out += enc == Encoding::kXml ? (d[i] ? "true" : "false") : (d[i] ? "TRUE" : "FALSE");
      }
      break;
    }
    case ScalarKind::kInt32: {
      // As floats below: a chunk at a time (a million atoms' serials).
      const auto& d = v.as<int32_t>();
      constexpr size_t kChunk = 512;
      char buf[kChunk * 12];
      for (size_t begin = 0; begin < d.size(); begin += kChunk) {
        size_t end = std::min(d.size(), begin + kChunk);
        char* p = buf;
        for (size_t i = begin; i < end; ++i) {
          if (i) *p++ = ' ';
          int32_t x = d[i];
          if (x < 0) *p++ = '-';
          p = put_uint(p, x < 0 ? 0u - static_cast<uint32_t>(x) : static_cast<uint32_t>(x));
        }
        out.append(buf, p);
      }
      break;
    }
    case ScalarKind::kFloat: {
      const auto& d = v.as<float>();
      append_floats(out, d.data(), d.data() + d.size(), 0);
      break;
    }
    case ScalarKind::kDouble: {
      const auto& d = v.as<double>();
      for (size_t i = 0; i < d.size(); ++i) {
        sep(i);
        append_number(out, d[i]);
      }
      break;
    }
    case ScalarKind::kString: {
      const auto& d = v.as<std::string>();
      if (!is_multi(v.type) && enc == Encoding::kXml) {
        if (!d.empty()) out += d[0];
        break;
      }
      for (size_t i = 0; i < d.size(); ++i) {
        sep(i);
        append_quoted(out, d[i]);
      }
      break;
    }
    case ScalarKind::kNode:
      throw std::logic_error("append_value: node fields are not text");
    case ScalarKind::kRaw:
      if (!v.as<std::string>().empty()) out += v.as<std::string>()[0];
      break;
  }
}

namespace {

// Length of the UTF-8 sequence at p (1..4), or 0 when it is not one (overlong forms,
// surrogates and code points past U+10FFFF are not).
size_t utf8_length(const unsigned char* p, const unsigned char* end) {
  unsigned char c = p[0];
  if (c < 0x80) return 1;
  size_t n = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 ? 2 : 0;
  if (n == 0 || c > 0xF4 || static_cast<size_t>(end - p) < n) return 0;
  for (size_t i = 1; i < n; ++i)
    if ((p[i] & 0xC0) != 0x80) return 0;
  if (n == 3 && c == 0xE0 && p[1] < 0xA0) return 0;   // overlong
  if (n == 3 && c == 0xED && p[1] >= 0xA0) return 0;  // surrogate
  if (n == 4 && c == 0xF0 && p[1] < 0x90) return 0;   // overlong
  if (n == 4 && c == 0xF4 && p[1] >= 0x90) return 0;  // past U+10FFFF
  return n;
}

}  // namespace

bool latin1_to_utf8(std::string_view in, bool all_latin1, std::string& out) {
  const auto* p = reinterpret_cast<const unsigned char*>(in.data());
  const auto* end = p + in.size();
  bool high = false, valid = true;
  for (const unsigned char* q = p; q < end;) {
    if (*q < 0x80) {
      ++q;
      continue;
    }
    high = true;
    size_t n = utf8_length(q, end);
    if (n == 0) {
      valid = false;
      break;
    }
    q += n;
  }
  if (!high || (valid && !all_latin1)) return false;
  out.clear();
  out.reserve(in.size() + in.size() / 8);
  for (const unsigned char* q = p; q < end;) {
    size_t n = all_latin1 || *q < 0x80 ? 0 : utf8_length(q, end);
    if (*q < 0x80) {
      out += static_cast<char>(*q++);
    } else if (n > 0) {
      out.append(reinterpret_cast<const char*>(q), n);
      q += n;
    } else {
      out += static_cast<char>(0xC0 | (*q >> 6));
      out += static_cast<char>(0x80 | (*q & 0x3F));
      ++q;
    }
  }
  return true;
}

}  // namespace sx3d::x3d

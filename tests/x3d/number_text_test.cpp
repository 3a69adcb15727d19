// append_number(float): the text reads back to the same float (strtof) for random bit
// patterns and for the numbers molecule scenes hold; values rounded to 0.001 come out as
// snprintf("%.3f") with trailing zeros trimmed; never longer than the shortest round trip.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "x3d/field_text.h"

namespace sx3d::x3d {
namespace {

std::string text_of(float v) {
  std::string s;
  append_number(s, v);
  return s;
}

std::string trimmed_fixed3(float v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", static_cast<double>(v));
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

bool same_bits(float a, float b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(FieldText, FastFloatTextReadsBackAndMatchesSnprintf) {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<uint32_t> bits;
  // -9000 .. 9000 A: across 8192, where the writer stops trying three decimals first.
  std::uniform_int_distribution<int> thousandths(-9000000, 9000000);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  int failures = 0;
  for (int i = 0; i < 3000000 && failures < 10; ++i) {
    // 1: any finite float. 2: a coordinate rounded as molecule_scene rounds it.
    // 3: a colour or coefficient in 0..1.
    float v;
    switch (i % 3) {
      case 0: {
        uint32_t b = bits(rng);
        std::memcpy(&v, &b, sizeof v);
        if (!std::isfinite(v)) continue;
        break;
      }
      case 1:
        v = static_cast<float>(thousandths(rng)) / 1000.0f;
        break;
      default:
        v = unit(rng);
        break;
    }
    std::string s = text_of(v);
    float back = std::strtof(s.c_str(), nullptr);
    if (!same_bits(back, v) && !(v == 0 && back == 0)) {
      ADD_FAILURE() << s << " reads back as " << back << ", not " << v;
      ++failures;
    }
    char shortest[64];
    auto r = std::to_chars(shortest, shortest + sizeof shortest, v);
    size_t shortest_len = static_cast<size_t>(r.ptr - shortest);
    // Fixed notation may need more characters than an exponent form (1e-07), never more
    // significant digits: compare only where the shortest form has no exponent.
    if (std::memchr(shortest, 'e', shortest_len) == nullptr && s.size() > shortest_len) {
      ADD_FAILURE() << s << " is longer than " << std::string(shortest, shortest_len);
      ++failures;
    }
    if (i % 3 == 1 && s != trimmed_fixed3(v)) {
      ADD_FAILURE() << s << " vs snprintf " << trimmed_fixed3(v);
      ++failures;
    }
  }
  EXPECT_EQ(text_of(0.0f), "0");
  EXPECT_EQ(text_of(-0.0f), "-0");
  EXPECT_EQ(text_of(3.1416f), "3.1416");
  EXPECT_EQ(text_of(-12.345f), "-12.345");
  EXPECT_EQ(text_of(0.001f), "0.001");
  EXPECT_EQ(text_of(1e7f), "1e+07");  // outside the fixed range: to_chars / %g
}

}  // namespace
}  // namespace sx3d::x3d

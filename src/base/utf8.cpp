#include "base/utf8.h"

#include <cstdint>
#include <cstring>

namespace sx3d {

size_t utf8_sequence(std::string_view s, size_t i) {
  auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  unsigned char c = byte(i);
  if (c < 0x80) return 1;
  size_t n = c >= 0xC2 && c <= 0xDF   ? 2
             : c >= 0xE0 && c <= 0xEF ? 3
             : c >= 0xF0 && c <= 0xF4 ? 4
                                      : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k)
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  unsigned char d = byte(i + 1);
  if (c == 0xE0 && d < 0xA0) return 0;  // overlong
  if (c == 0xED && d > 0x9F) return 0;  // surrogates
  if (c == 0xF0 && d < 0x90) return 0;  // overlong
  if (c == 0xF4 && d > 0x8F) return 0;  // past U+10FFFF
  return n;
}

namespace {

bool xml_refuses(std::string_view s, size_t i, size_t n) {
  unsigned char c = static_cast<unsigned char>(s[i]);
  if (n == 1) return c < 0x20 && c != '\t' && c != '\n' && c != '\r';
  // U+FFFE and U+FFFF: EF BF BE, EF BF BF.
  return n == 3 && c == 0xEF && static_cast<unsigned char>(s[i + 1]) == 0xBF &&
         static_cast<unsigned char>(s[i + 2]) >= 0xBE;
}

}  // namespace

bool is_xml_text(std::string_view s) {
  // Eight bytes at a time while all are printable ASCII (0x20..0x7F): no high bit, and no
  // byte that borrows when 0x20 is taken from it.
  size_t i = 0;
  constexpr uint64_t kHigh = 0x8080808080808080ull, kSpace = 0x2020202020202020ull;
  for (; i + 8 <= s.size(); i += 8) {
    uint64_t w;
    std::memcpy(&w, s.data() + i, 8);
    if (((w | ((w - kSpace) & ~w)) & kHigh) != 0) break;
  }
  for (; i < s.size();) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x80) {
      ++i;
      continue;
    }
    size_t n = utf8_sequence(s, i);
    if (n == 0 || xml_refuses(s, i, n)) return false;
    i += n;
  }
  return true;
}

std::string to_xml_text(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 8);
  for (size_t i = 0; i < s.size();) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    size_t n = c >= 0x20 && c < 0x80 ? 1 : utf8_sequence(s, i);
    if (n > 0 && xml_refuses(s, i, n)) {
      out += "\xEF\xBF\xBD";  // U+FFFD
    } else if (n > 0) {
      out.append(s, i, n);
    } else {
      n = 1;  // Latin-1: U+0080..U+00FF in two bytes
      out += static_cast<char>(0xC0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3F));
    }
    i += n;
  }
  return out;
}

}  // namespace sx3d

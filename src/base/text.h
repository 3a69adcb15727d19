// Small text helpers every layer needs.
#pragma once

#include <string_view>

namespace sx3d {

// Equal but for ASCII case: "Sulfur" and "sulfur", <group> and <Group>, "AND" and "and".
inline bool equal_nocase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

}  // namespace sx3d

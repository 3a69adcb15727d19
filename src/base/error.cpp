#include "base/error.h"

namespace sx3d {

std::string format_location(const SourceLocation& where) {
  std::string out;
  if (!where.file.empty()) out += where.file + ":";
  if (where.line > 0) {
    out += std::to_string(where.line) + ":";
    if (where.column > 0) out += std::to_string(where.column) + ":";
  }
  if (!out.empty()) out += " ";
  return out;
}

}  // namespace sx3d

#include "x3d/source_code.h"

#include "base/percent_decode.h"

namespace sx3d::x3d {

bool holds_code(const Node& n) {
  return n.kind == NodeKind::kBuiltin &&
         (n.type == "Script" || n.type == "ShaderPart" || n.type == "ShaderProgram");
}

std::string script_code_url(std::string_view source_code) {
  size_t begin = source_code.find_first_not_of(" \t\r\n");
  if (begin == std::string_view::npos) return "";
  size_t end = source_code.find_last_not_of(" \t\r\n");
  return std::string(source_code.substr(begin, end + 1 - begin));
}

std::optional<std::string> inline_source(std::string_view url) {
  size_t start = url.find_first_not_of(" \t\r\n");
  if (start == std::string_view::npos) return std::nullopt;
  std::string_view u = url.substr(start);
  if (u.substr(0, 5) == "data:") {
    size_t comma = u.find(',');
    // Base64 shader text does not occur in X3D files; a URL we cannot read is not inline.
    if (comma == std::string_view::npos || u.substr(0, comma).find(";base64") != u.npos)
      return std::nullopt;
    std::string_view body = u.substr(comma + 1);
    return percent_decode(body).value_or(std::string(body));
  }
  // A file name has neither line breaks nor an entry point.
  if (u.find('\n') != u.npos || u.find("main") != u.npos) return std::string(u);
  return std::nullopt;
}

std::string shader_data_url(bool vertex, std::string_view source) {
  return std::string(vertex ? "data:x-shader/x-vertex," : "data:x-shader/x-fragment,") +
         std::string(source);
}

}  // namespace sx3d::x3d

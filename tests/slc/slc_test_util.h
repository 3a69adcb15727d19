// Helpers shared by the SLC tests: reading the library and corpus from the checkout.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "slc/slc.h"

namespace slc_test {

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::filesystem::path shaders_dir() {
  return std::filesystem::path(SHADERX3D_SOURCE_DIR) / "shaders";
}

inline std::string errors_of(const sx3d::slc::ConvertResult& r) {
  std::string s;
  for (const auto& d : r.diagnostics) s += sx3d::slc::format_diagnostic(d, "") + "\n";
  return s;
}

}  // namespace slc_test

// Request targets as a client could send them: resolution must never escape the root.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string_view>

#include "muse/static_files.h"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const fs::path root = [] {
    fs::path r = fs::temp_directory_path() / "sx3d-fuzz-root" / "site";
    fs::create_directories(r / "sub");
    return fs::canonical(r);
  }();
  std::string_view target(reinterpret_cast<const char*>(data), size);
  sx3d::muse::percent_decode(target);
  if (auto file = sx3d::muse::resolve_static_path(root, target)) {
    auto rel = file->lexically_relative(root);
    if (rel.empty() || *rel.begin() == "..") std::abort();  // escaped the root
  }
  return 0;
}

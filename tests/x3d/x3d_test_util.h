// Helpers shared by the X3D tests: files of the test data, xmllint validation.
#pragma once

#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "base/io.h"

namespace sx3d::x3d::testing {

// A file of the test data (tests/data, SOURCES.md there says where each came from).
inline std::string data_path(const std::string& rel) {
  return std::string(SHADERX3D_DATA_DIR) + "/" + rel;
}

inline std::vector<std::string> files_under(const std::string& dir,
                                            const std::vector<std::string>& exts) {
  std::vector<std::string> out;
  if (!std::filesystem::exists(dir)) return out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::string ext = e.path().extension().string();
    for (const std::string& x : exts)
      if (ext == x) out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

inline std::string temp_path(const std::string& name) {
  // Per process: ctest runs the tests in parallel.
  auto dir =
      std::filesystem::temp_directory_path() / ("sx3d_x3d_tests_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// Runs a shell command; returns its exit status and fills output with stdout+stderr.
inline int run(const std::string& command, std::string* output = nullptr) {
  std::string cmd = command + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  std::string out;
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  int status = pclose(p);
  if (output) *output = out;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// xmllint against the X3D 4.0 schema, offline. Returns "" when valid, else the messages.
inline std::string validate_x3d(const std::string& text, const std::string& name) {
  std::string path = temp_path(name);
  write_output(path, text);
  std::string out;
  int rc = run("xmllint --nonet --noout --schema " + data_path("schemas/x3d-4.0.xsd") + " " + path,
               &out);
  return rc == 0 ? std::string() : out.substr(0, 2000);
}

}  // namespace sx3d::x3d::testing

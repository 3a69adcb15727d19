// Helpers for the chemistry tests: run the independent tools (gemmi through the Debian
// python, Open Babel) and list the real data files.
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <unistd.h>
#include <vector>

#include "base/io.h"
#include "chem/molecule.h"

namespace sx3d::chem::test {

// The test data: tests/data (SOURCES.md there says where each file came from).
inline std::string data_root() {
  return SHADERX3D_DATA_DIR;
}
inline std::string data_dir(const std::string& sub) {
  return data_root() + "/" + sub;
}

// Every regular file in data/<sub> (not recursive unless asked), sorted.
inline std::vector<std::string> data_files(const std::string& sub, bool recursive = false) {
  std::vector<std::string> out;
  std::filesystem::path dir = data_dir(sub);
  if (!std::filesystem::exists(dir)) return out;
  if (recursive) {
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
      if (e.is_regular_file()) out.push_back(e.path().string());
  } else {
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.is_regular_file()) out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Runs a shell command, returns its stdout; *status gets the exit status.
inline std::string run(const std::string& command, int* status = nullptr) {
  std::string out;
  FILE* p = popen(command.c_str(), "r");
  if (!p) return out;
  std::array<char, 65536> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  int rc = pclose(p);
  if (status) *status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

// One folder per test process: ctest runs tests in parallel, and two that write the same
// scratch file read each other's half-written bytes.
inline std::string temp_dir() {
  std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("sx3d_chem_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(d);
  return d.string();
}

inline void write_file(const std::string& path, const std::string& bytes) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return;
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
}

inline Molecule load_file(const std::string& path, const ReadOptions& options = {},
                          bool perceive = true) {
  std::string bytes = read_input(path);
  Molecule mol = read_molecule(bytes, path, options);
  if (perceive) perceive_bonds(mol);
  return mol;
}

inline const char* kGemmiPython = "/usr/bin/python3";

}  // namespace sx3d::chem::test

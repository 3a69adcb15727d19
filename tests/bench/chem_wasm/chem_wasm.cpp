// Read + perceive in WebAssembly: the target is a million atoms in under 2.5 s.
// Usage (node, through emsdk-config/node): bench_chem_wasm.js FILE [REPEATS]
// Prints one JSON line per repetition and a summary line with the best and median times,
// the atom and bond counts, and the wasm memory size at the end. Times are wall clock
// (emscripten_get_now) and this process's CPU time (node's process.cpuUsage): on a shared,
// loaded host the CPU time is the repeatable one.
#include <emscripten.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "base/error.h"
#include "chem/molecule.h"

// User + system CPU time of the node process, in milliseconds.
EM_JS(double, cpu_now_ms, (), {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1000;
});

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_chem_wasm.js FILE [REPEATS]\n");
    return 2;
  }
  std::string path = argv[1];
  int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "cannot open %s\n", path.c_str());
    return 1;
  }
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string name = path.substr(path.find_last_of('/') + 1);
  std::vector<double> read_ms, perceive_ms, total_ms, cpu_read_ms, cpu_perceive_ms, cpu_total_ms;
  size_t atoms = 0, bonds = 0;
  try {
    for (int r = 0; r < repeats; ++r) {
      double c0 = cpu_now_ms(), t0 = emscripten_get_now();
      sx3d::chem::Molecule mol = sx3d::chem::read_molecule(bytes, name);
      double c1 = cpu_now_ms(), t1 = emscripten_get_now();
      sx3d::chem::perceive_bonds(mol);
      double c2 = cpu_now_ms(), t2 = emscripten_get_now();
      atoms = mol.atoms.size();
      bonds = mol.bonds.size();
      read_ms.push_back(t1 - t0);
      perceive_ms.push_back(t2 - t1);
      total_ms.push_back(t2 - t0);
      cpu_read_ms.push_back(c1 - c0);
      cpu_perceive_ms.push_back(c2 - c1);
      cpu_total_ms.push_back(c2 - c0);
      std::printf(
          "{\"run\":%d,\"read_ms\":%.1f,\"perceive_ms\":%.1f,\"total_ms\":%.1f,"
          "\"cpu_read_ms\":%.1f,\"cpu_perceive_ms\":%.1f,\"cpu_total_ms\":%.1f}\n",
          r, t1 - t0, t2 - t1, t2 - t0, c1 - c0, c2 - c1, c2 - c0);
    }
  } catch (const sx3d::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  auto best = [](std::vector<double> v) { return *std::min_element(v.begin(), v.end()); };
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  double memory_mb = static_cast<double>(__builtin_wasm_memory_size(0)) * 65536.0 / 1e6;
  std::printf(
      "{\"file\":\"%s\",\"bytes\":%zu,\"atoms\":%zu,\"bonds\":%zu,\"repeats\":%d,"
      "\"best_read_ms\":%.1f,\"best_perceive_ms\":%.1f,\"best_total_ms\":%.1f,"
      "\"median_total_ms\":%.1f,\"best_cpu_read_ms\":%.1f,\"best_cpu_perceive_ms\":%.1f,"
      "\"best_cpu_total_ms\":%.1f,\"wasm_memory_MB\":%.0f}\n",
      name.c_str(), bytes.size(), atoms, bonds, repeats, best(read_ms), best(perceive_ms),
      best(total_ms), median(total_ms), best(cpu_read_ms), best(cpu_perceive_ms),
      best(cpu_total_ms), memory_mb);
  return 0;
}

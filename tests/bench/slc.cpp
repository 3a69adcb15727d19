// Conversion time per shader (target: under 2 ms for a 200-line shader in WASM; measured
// natively here). Library shaders from each source to GLSL ES 3.00, and a 200-line Cg shader.
#include <benchmark/benchmark.h>

#include <algorithm>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "slc/slc.h"
#include "slc_bench_shader.h"

namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void BM_Convert200LineCg(benchmark::State& state) {
  std::string src = sx3d::bench::two_hundred_lines_of_cg();
  size_t lines = static_cast<size_t>(std::count(src.begin(), src.end(), '\n'));
  for (auto _ : state) {
    auto r = sx3d::slc::convert(src, sx3d::slc::Language::kCg, sx3d::slc::Language::kGlslEs300,
                                sx3d::slc::Stage::kFragment);
    if (!r.ok) state.SkipWithError("conversion failed");
    benchmark::DoNotOptimize(r.code);
  }
  state.counters["lines"] = static_cast<double>(lines);
}
BENCHMARK(BM_Convert200LineCg)->Unit(benchmark::kMicrosecond);

void BM_ConvertLibrary(benchmark::State& state, std::string file, sx3d::slc::Language from,
                       sx3d::slc::Stage stage) {
  std::string src = read(std::filesystem::path(SHADERX3D_SOURCE_DIR) / "shaders" / file);
  for (auto _ : state) {
    auto r = sx3d::slc::convert(src, from, sx3d::slc::Language::kGlslEs300, stage);
    if (!r.ok) state.SkipWithError("conversion failed");
    benchmark::DoNotOptimize(r.code);
  }
}

using sx3d::slc::Language;
using sx3d::slc::Stage;
BENCHMARK_CAPTURE(BM_ConvertLibrary, atom_frag_cg, "atom/atom_frag.cg", Language::kCg,
                  Stage::kFragment)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ConvertLibrary, atom_hlsl_vs, "atom/atom.hlsl", Language::kHlsl,
                  Stage::kVertex)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ConvertLibrary, atom_frag_glsl, "atom/atom.frag", Language::kGlsl,
                  Stage::kFragment)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ConvertLibrary, noisebump_cg, "noisebump/noisebump_frag.cg", Language::kCg,
                  Stage::kFragment)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ConvertLibrary, noisebump_hlsl, "noisebump/noisebump_ps.hlsl", Language::kHlsl,
                  Stage::kFragment)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ConvertLibrary, noisebump_glsl, "noisebump/noisebump.frag", Language::kGlsl,
                  Stage::kFragment)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ConvertLibrary, surface_vert_cg, "common/surface_vert.cg", Language::kCg,
                  Stage::kVertex)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

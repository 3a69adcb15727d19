// SLC conversion time in WebAssembly (the target: under 2 ms for a 200-line shader),
// run by node: bench_slc_wasm.js [FILE LANGUAGE STAGE] [REPEATS]. Without a file it converts
// the 200-line Cg program of the native benchmark; with one (e.g. the corpus's FXAA HLSL) that
// file. Prints the best and median wall-clock time per conversion to GLSL ES 3.00.
#include <emscripten.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "slc/slc.h"
#include "slc_bench_shader.h"

namespace slc = sx3d::slc;

int main(int argc, char** argv) {
  std::string source = sx3d::bench::two_hundred_lines_of_cg(), name = "generated 200-line Cg";
  slc::Language language = slc::Language::kCg;
  slc::Stage stage = slc::Stage::kFragment;
  int repeats = 200;
  if (argc >= 4) {
    std::ifstream in(argv[1], std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "cannot open %s\n", argv[1]);
      return 1;
    }
    source.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    name = argv[1];
    std::string lang = argv[2], st = argv[3];
    language = lang == "hlsl"   ? slc::Language::kHlsl
               : lang == "glsl" ? slc::Language::kGlsl
                                : slc::Language::kCg;
    stage = st == "vertex" ? slc::Stage::kVertex : slc::Stage::kFragment;
    if (argc >= 5) repeats = std::max(1, std::atoi(argv[4]));
  } else if (argc >= 2) {
    repeats = std::max(1, std::atoi(argv[1]));
  }
  size_t lines = static_cast<size_t>(std::count(source.begin(), source.end(), '\n'));
  std::vector<double> ms;
  for (int r = 0; r < repeats; ++r) {
    double t0 = emscripten_get_now();
    slc::ConvertResult result = slc::convert(source, language, slc::Language::kGlslEs300, stage);
    double t1 = emscripten_get_now();
    if (!result.ok) {
      std::fprintf(stderr, "%s: conversion failed: %s\n", name.c_str(),
                   result.first_error().c_str());
      return 1;
    }
    ms.push_back(t1 - t0);
  }
  std::sort(ms.begin(), ms.end());
  std::printf(
      "{\"shader\": \"%s\", \"lines\": %zu, \"repeats\": %d, \"best_ms\": %.3f, "
      "\"median_ms\": %.3f}\n",
      name.c_str(), lines, repeats, ms.front(), ms[ms.size() / 2]);
  return 0;
}

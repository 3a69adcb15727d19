// Real shaders from public projects (tests/slc/corpus/SOURCES.md): how many become GLSL ES 3.00
// that glslang accepts on its own, per dialect. The floor is what this converter reaches now.
#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "slc/validate/validate.h"
#include "slc_test_util.h"

namespace {

TEST(Corpus, PassRatePerDialect) {
  auto dir = std::filesystem::path(SHADERX3D_SOURCE_DIR) / "tests" / "slc" / "corpus";
  std::istringstream list(slc_test::read_file(dir / "corpus.txt"));
  std::string line;
  std::map<std::string, std::pair<int, int>> score;  // dialect -> (passed, total)
  while (std::getline(list, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string dialect, stage, entry, file, define;
    fields >> dialect >> stage >> entry >> file;
    sx3d::slc::Options o;
    if (entry != "-") o.entry = entry;
    // -DNAME[=VALUE] after the file: what the engine defines when it compiles the file (OGRE's
    // unified shaders: OGRE_HLSL, OGRE_VERTEX_SHADER); #include reads beside the file.
    while (fields >> define) {
      if (define.rfind("-D", 0) == 0) o.defines.push_back(define.substr(2));
    }
    std::filesystem::path folder = (dir / file).parent_path();
    o.include_resolver = [folder](std::string_view name) -> std::optional<std::string> {
      std::filesystem::path path = folder / std::string(name);
      if (!std::filesystem::is_regular_file(path)) return std::nullopt;
      return slc_test::read_file(path);
    };
    auto st = *sx3d::slc::parse_stage(stage);
    auto r =
        sx3d::slc::convert(slc_test::read_file(dir / file), *sx3d::slc::parse_language(dialect),
                           sx3d::slc::Language::kGlslEs300, st, o);
    bool ok = r.ok && sx3d::slc::validate(r.code, sx3d::slc::Language::kGlslEs300, st).ok;
    if (!ok)
      std::cout << "corpus: failed " << file << " " << entry << ": " << r.first_error() << "\n";
    score[dialect].first += ok;
    score[dialect].second += 1;
  }
  for (auto& [dialect, s] : score) {
    double rate = static_cast<double>(s.first) / s.second;
    std::cout << "corpus " << dialect << ": " << s.first << "/" << s.second << " = " << rate * 100
              << "%\n";
    EXPECT_GE(rate, 0.95) << dialect;
  }
  EXPECT_EQ(score.size(), 3u);
}

}  // namespace

// Every library shader converts from each of its three sources to each of the four targets,
// and glslang accepts the GLSL and HLSL results; the Cg results parse back in our own front
// end (no Cg compiler exists any more to ask).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "slc/validate/validate.h"
#include "slc_test_util.h"

namespace {

using sx3d::slc::Language;
using sx3d::slc::Stage;

struct Source {
  std::string shader;
  Stage stage;
  Language language;
  std::filesystem::path file;
  std::string entry;
};

std::vector<Source> library_sources() {
  std::vector<Source> out;
  for (const auto& dir : std::filesystem::directory_iterator(slc_test::shaders_dir())) {
    auto manifest_path = dir.path() / "manifest.json";
    if (!std::filesystem::exists(manifest_path)) continue;
    nlohmann::json m = nlohmann::json::parse(slc_test::read_file(manifest_path));
    for (const char* stage : {"vertex", "fragment"}) {
      for (auto& [lang, spec] : m["stages"][stage].items()) {
        out.push_back({m["name"],
                       std::string(stage) == "vertex" ? Stage::kVertex : Stage::kFragment,
                       *sx3d::slc::parse_language(lang),
                       dir.path() / spec["file"].get<std::string>(), spec["entry"]});
      }
    }
  }
  return out;
}

TEST(Library, HasTwelveShadersAndTheAtom) {
  std::set<std::string> names;
  for (const Source& s : library_sources()) names.insert(s.shader);
  for (const char* n : {"atom", "phong", "wood", "brick", "noisebump", "fog", "environment",
                        "metal", "toon", "transparent", "textured", "simple"}) {
    EXPECT_TRUE(names.count(n)) << n;
  }
}

TEST(Library, EverySourceToEveryTargetIsAccepted) {
  int checked = 0;
  for (const Source& s : library_sources()) {
    std::string text = slc_test::read_file(s.file);
    for (Language to : {Language::kGlslEs300, Language::kGlsl120, Language::kHlsl, Language::kCg}) {
      sx3d::slc::Options o;
      o.entry = s.entry;
      auto r = sx3d::slc::convert(text, s.language, to, s.stage, o);
      std::string what = s.file.string() + " -> " + std::string(sx3d::slc::language_name(to));
      ASSERT_TRUE(r.ok) << what << "\n" << slc_test::errors_of(r);
      if (to == Language::kCg) {
        auto back = sx3d::slc::convert(r.code, Language::kCg, Language::kXml, s.stage, {});
        EXPECT_TRUE(back.ok) << what << " does not parse back:\n"
                             << slc_test::errors_of(back) << r.code;
      } else {
        auto v = sx3d::slc::validate(r.code, to, s.stage, r.entry);
        EXPECT_TRUE(v.ok) << what << "\n" << v.log << "\n" << r.code;
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 12 * 2 * 3 * 4);
}

TEST(Library, EveryProgramLinksFromEverySource) {
  std::map<std::pair<std::string, Language>, std::array<const Source*, 2>> pairs;
  auto sources = library_sources();
  for (const Source& s : sources)
    pairs[{s.shader, s.language}][s.stage == Stage::kVertex ? 0 : 1] = &s;
  for (auto& [key, p] : pairs) {
    for (Language to : {Language::kGlslEs300, Language::kGlsl120}) {
      sx3d::slc::ProgramOptions o;
      o.vertex_entry = p[0]->entry;
      o.fragment_entry = p[1]->entry;
      auto r = sx3d::slc::convert_program(slc_test::read_file(p[0]->file),
                                          slc_test::read_file(p[1]->file), key.second, to, o);
      ASSERT_TRUE(r.ok) << key.first << slc_test::errors_of(r.vertex)
                        << slc_test::errors_of(r.fragment);
      auto v = sx3d::slc::validate_program(r.vertex.code, r.fragment.code, to);
      EXPECT_TRUE(v.ok) << key.first << " from " << sx3d::slc::language_name(key.second) << "\n"
                        << v.log << r.vertex.code << r.fragment.code;
    }
  }
}

// The X3D binding: GLSL ES output names X_ITE's uniforms and attributes only.
TEST(Library, GlslEsOutputUsesTheX3dNames) {
  for (const Source& s : library_sources()) {
    if (s.stage != Stage::kVertex) continue;
    sx3d::slc::Options o;
    o.entry = s.entry;
    auto r = sx3d::slc::convert(slc_test::read_file(s.file), s.language, Language::kGlslEs300,
                                s.stage, o);
    ASSERT_TRUE(r.ok);
    EXPECT_NE(r.code.find("uniform mat4 x3d_ModelViewMatrix;"), std::string::npos) << s.file;
    EXPECT_NE(r.code.find("uniform mat4 x3d_ProjectionMatrix;"), std::string::npos) << s.file;
    EXPECT_NE(r.code.find("in vec4 x3d_Vertex;"), std::string::npos) << s.file;
    EXPECT_EQ(r.code.find("gl_ModelView"), std::string::npos) << s.file;
    EXPECT_EQ(r.code.find("uniform mat4 modelViewProjection"), std::string::npos) << s.file;
  }
}

}  // namespace

// Round trip: source -> XML -> source of the same dialect -> XML gives identical XML.
#include <gtest/gtest.h>

#include <sstream>

#include "slc_test_util.h"

namespace {

using sx3d::slc::Language;
using sx3d::slc::Stage;

// The first line where two texts differ, with the lines around it.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream x(a), y(b);
  std::string la, lb;
  int line = 0;
  while (true) {
    bool ga = static_cast<bool>(std::getline(x, la)), gb = static_cast<bool>(std::getline(y, lb));
    ++line;
    if (!ga && !gb) return "";
    if (la != lb || ga != gb) return "line " + std::to_string(line) + ":\n- " + la + "\n+ " + lb;
  }
}

void expect_round_trip(const std::filesystem::path& file, Language lang, Language same,
                       Stage stage) {
  std::string text = slc_test::read_file(file);
  sx3d::slc::Options o;
  o.banner = false;
  auto first = sx3d::slc::convert(text, lang, same, stage, o);
  ASSERT_TRUE(first.ok) << file << slc_test::errors_of(first);
  auto second = sx3d::slc::convert(first.code, lang, same, stage, o);
  ASSERT_TRUE(second.ok) << file << slc_test::errors_of(second) << first.code;
  EXPECT_TRUE(first.xml == second.xml) << file << "\n"
                                       << first_difference(first.xml, second.xml) << "\n"
                                       << first.code;
  // And the text is a fixed point after one pass.
  EXPECT_TRUE(first.code == second.code) << file << "\n"
                                         << first_difference(first.code, second.code);
  // The XML alone rebuilds the same text.
  auto from_xml = sx3d::slc::convert(first.xml, Language::kXml, same, stage, o);
  ASSERT_TRUE(from_xml.ok) << file << slc_test::errors_of(from_xml);
  EXPECT_TRUE(from_xml.xml == first.xml) << file << "\n"
                                         << first_difference(first.xml, from_xml.xml);
}

TEST(RoundTrip, LibrarySourcesKeepTheirXml) {
  int n = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(slc_test::shaders_dir())) {
    auto p = entry.path();
    std::string ext = p.extension().string();
    bool vs = p.filename().string().find("vert") != std::string::npos ||
              p.filename().string().find("_vs") != std::string::npos;
    Stage stage = vs ? Stage::kVertex : Stage::kFragment;
    if (ext == ".cg") expect_round_trip(p, Language::kCg, Language::kCg, stage), ++n;
    if (ext == ".hlsl" && p.filename() != "atom.hlsl") {
      expect_round_trip(p, Language::kHlsl, Language::kHlsl, stage), ++n;
    }
    if (ext == ".vert" || ext == ".frag") {
      expect_round_trip(p, Language::kGlsl, Language::kGlslEs300, stage), ++n;
    }
  }
  EXPECT_GE(n, 30);
}

TEST(RoundTrip, HlslFileWithTwoEntriesKeepsBoth) {
  expect_round_trip(slc_test::shaders_dir() / "atom" / "atom.hlsl", Language::kHlsl,
                    Language::kHlsl, Stage::kVertex);
}

TEST(RoundTrip, LegacyGlsl120StaysGlsl120) {
  const char* src =
      "#version 120\n"
      "// keeps its comment\n"
      "uniform float scale = 2.0;\n"
      "varying vec3 n;\n"
      "void main() {\n"
      "  n = gl_NormalMatrix * gl_Normal;\n"
      "  gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex * scale;\n"
      "}\n";
  sx3d::slc::Options o;
  o.banner = false;
  auto a = sx3d::slc::convert(src, Language::kGlsl, Language::kGlsl120, Stage::kVertex, o);
  ASSERT_TRUE(a.ok) << slc_test::errors_of(a);
  auto b = sx3d::slc::convert(a.code, Language::kGlsl, Language::kGlsl120, Stage::kVertex, o);
  ASSERT_TRUE(b.ok);
  EXPECT_TRUE(a.xml == b.xml) << first_difference(a.xml, b.xml) << a.code;
  EXPECT_NE(a.code.find("// keeps its comment"), std::string::npos);
}

}  // namespace

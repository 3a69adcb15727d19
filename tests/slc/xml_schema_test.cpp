// The XML of every library shader (from every source) validates against the RELAX NG
// grammar in shaders/slc-xml.rng, checked by xmllint (an independent validator).
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdio>
#include <cstdlib>

#include "slc_test_util.h"

namespace {

TEST(XmlSchema, LibraryXmlValidates) {
  auto rng = slc_test::shaders_dir() / "slc-xml.rng";
  auto tmp =
      std::filesystem::temp_directory_path() / ("slc_xml_schema_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(tmp);
  int n = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(slc_test::shaders_dir())) {
    auto p = e.path();
    std::string ext = p.extension().string();
    sx3d::slc::Language lang = ext == ".cg"     ? sx3d::slc::Language::kCg
                               : ext == ".hlsl" ? sx3d::slc::Language::kHlsl
                                                : sx3d::slc::Language::kGlsl;
    if (ext != ".cg" && ext != ".hlsl" && ext != ".vert" && ext != ".frag") continue;
    bool vs = p.filename().string().find("vert") != std::string::npos ||
              p.filename().string().find("_vs") != std::string::npos;
    auto r = sx3d::slc::convert(slc_test::read_file(p), lang, sx3d::slc::Language::kXml,
                                vs ? sx3d::slc::Stage::kVertex : sx3d::slc::Stage::kFragment, {});
    ASSERT_TRUE(r.ok) << p;
    std::string name = p.stem().string();
    name += '.';
    name += ext.substr(1);
    name += ".xml";
    auto out = tmp / name;
    std::FILE* f = std::fopen(out.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fwrite(r.xml.data(), 1, r.xml.size(), f);
    std::fclose(f);
    std::string cmd =
        "xmllint --noout --relaxng '" + rng.string() + "' '" + out.string() + "' 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << p;
    ++n;
  }
  EXPECT_GE(n, 38);
  // A document the grammar must refuse: an unknown built-in.
  auto bad = tmp / "bad.xml";
  std::FILE* f = std::fopen(bad.c_str(), "wb");
  std::fputs(
      "<shader version=\"1\" dialect=\"cg\" stage=\"vertex\" entry=\"main\"><function "
      "name=\"main\" type=\"void\"><block><expr><func_bogus "
      "type=\"float\"/></expr></block></function></shader>",
      f);
  std::fclose(f);
  std::string cmd =
      "xmllint --noout --relaxng '" + rng.string() + "' '" + bad.string() + "' >/dev/null 2>&1";
  EXPECT_NE(std::system(cmd.c_str()), 0);
}

}  // namespace

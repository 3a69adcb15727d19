// gzip output (base/io.h): pieces deflated on several threads must still make one gzip
// stream that zlib and the system's gzip read back byte for byte.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>

#include "base/io.h"

namespace sx3d {
namespace {

// Text like a scene's number arrays: compressible, but not one repeated run.
std::string number_text(size_t size) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> value(-99999, 99999);
  std::string out;
  while (out.size() < size) out += std::to_string(value(rng) / 1000.0).substr(0, 6) + ' ';
  out.resize(size);
  return out;
}

TEST(Gzip, RoundTripsAtEveryPieceBoundary) {
  const size_t piece = size_t{1} << 20;
  for (size_t size : {size_t{0}, size_t{1}, piece - 1, piece, piece + 1, 3 * piece + 12345}) {
    std::string text = number_text(size);
    std::string packed = gzip(text);
    ASSERT_TRUE(is_gzip(packed)) << size;
    EXPECT_EQ(gunzip(packed, "test"), text) << size;
    if (size > 1000) {
      EXPECT_LT(packed.size(), text.size() / 2) << size;
    }
  }
}

TEST(Gzip, SystemGzipReadsWhatWriteOutputCompresses) {
  std::string text = number_text(2 * (size_t{1} << 20) + 777);
  std::string path = testing::TempDir() + "gzip_test.x3dz";
  write_output(path, text);
  std::string on_disk;
  {
    FILE* f = std::fopen(path.c_str(), "rb");
    ASSERT_NE(f, nullptr);
    char buffer[4096];
    for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) on_disk.append(buffer, n);
    std::fclose(f);
  }
  EXPECT_TRUE(is_gzip(on_disk));
  std::string unpacked;
  FILE* p = popen(("gzip -dc '" + path + "' 2>&1").c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buffer[65536];
  for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, p)) > 0;) unpacked.append(buffer, n);
  EXPECT_EQ(pclose(p), 0);
  EXPECT_EQ(unpacked.size(), text.size());
  EXPECT_TRUE(unpacked == text);
  EXPECT_EQ(read_input(path), text);  // and read_input inflates it again
}

TEST(Gzip, NamesThatAskForIt) {
  for (const char* yes : {"a.x3dz", "dir.x3d/A.X3DZ", "a.x3dvz", "a.wrz", "a.cml.gz"})
    EXPECT_TRUE(name_says_gzip(yes)) << yes;
  for (const char* no : {"a.x3d", "a.x3dv", "a.wrl", "x3dz", "a.gz/b.x3d", "-"})
    EXPECT_FALSE(name_says_gzip(no)) << no;
  EXPECT_EQ(input_name_lower("x/Scene.X3DZ"), "scene.x3d");
  EXPECT_EQ(input_name_lower("a.x3dvz"), "a.x3dv");
  EXPECT_EQ(input_name_lower("a.wrz"), "a.wrl");
  EXPECT_EQ(input_name_lower("x/1AON.pdb.gz"), "1aon.pdb");
}

}  // namespace
}  // namespace sx3d

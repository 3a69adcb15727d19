// Whole-file input under limits: gzip stops at a ratio and a size, files over the size limit
// are refused before they are read; memory is measured in bytes (heap.h), never in time.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <unistd.h>

#include "base/error.h"
#include "base/io.h"
#include "heap.h"

namespace sx3d {
namespace {

using test::heap_in_use;
using test::heap_peak;
using test::reset_heap_peak;

std::string temp_dir() {
  auto d =
      std::filesystem::temp_directory_path() / ("sx3d_base_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d.string();
}

void write_file(const std::string& path, const std::string& bytes) {
  FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
}

// One gzip member of 1 MiB (a REMARK line and blanks), repeated: `members` MiB when
// inflated, from about a thousandth of that (deflate's best ratio; each member the same).
std::string bomb(size_t members) {
  std::string mib = "REMARK 999 a long remark" + std::string((1u << 20) - 25, ' ') + "\n";
  std::string member(compressBound(static_cast<uLong>(mib.size())) + 64, '\0');
  z_stream zs{};
  deflateInit2(&zs, 9, Z_DEFLATED, 16 + MAX_WBITS, 9, Z_DEFAULT_STRATEGY);
  zs.next_in = reinterpret_cast<Bytef*>(mib.data());
  zs.avail_in = static_cast<uInt>(mib.size());
  zs.next_out = reinterpret_cast<Bytef*>(member.data());
  zs.avail_out = static_cast<uInt>(member.size());
  deflate(&zs, Z_FINISH);
  member.resize(member.size() - zs.avail_out);
  deflateEnd(&zs);
  std::string out;
  out.reserve(member.size() * members);
  for (size_t i = 0; i < members; ++i) out += member;
  return out;
}

std::string error_of(const std::string& path, const InputLimits& limits = {}) {
  try {
    read_input(path, limits);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Input, GzipBombOfFourGibibytesIsRefusedAtTheRatioHoldingLittle) {
  std::string gz = bomb(4096);  // inflates to 4 GiB
  ASSERT_LT(gz.size(), size_t{8} << 20);
  std::string path = temp_dir() + "/bomb.pdb.gz";
  write_file(path, gz);
  gz = std::string();
  reset_heap_peak();
  size_t before = heap_in_use();
  std::string err = error_of(path);
  size_t peak = heap_peak() - before;
  size_t compressed = std::filesystem::file_size(path);
  EXPECT_EQ(err, path + ": gzip data inflates to more than 20 times its compressed size of " +
                     byte_size_text(compressed) + " (" + byte_size_text(20 * compressed) +
                     "); refused before reading it all (a larger limit can be given: shaderx3d "
                     "--max-ratio)");
  // The input, the inflated bytes up to the limit (20 x 4.2 MiB) while the buffer grows (less
  // than twice the limit: the old buffer and the new) and zlib's state, nothing more.
  EXPECT_LT(peak, compressed + 2 * 20 * compressed + (size_t{1} << 20)) << peak;
  std::printf("bomb: %zu bytes compressed, peak heap %.1f MiB\n", compressed,
              static_cast<double>(peak) / (1 << 20));
}

TEST(Input, RatioAndSizeLimitsCanBeChanged) {
  std::string path = temp_dir() + "/small_bomb.pdb.gz";
  write_file(path, bomb(80));  // 80 MiB from about 80 KiB
  // No ratio limit: the size limit stops it.
  InputLimits limits;
  limits.max_ratio = 0;
  limits.max_bytes = size_t{50} << 20;
  EXPECT_EQ(error_of(path, limits),
            path +
                ": gzip data inflates to more than the input limit of 50 MiB; refused before "
                "reading it all (a larger limit can be given: shaderx3d --max-input)");
  // Neither: it reads.
  limits.max_bytes = size_t{100} << 20;
  EXPECT_EQ(read_input(path, limits).size(), size_t{80} << 20);
  // A small floor makes the ratio bite early.
  limits.max_ratio = 20;
  limits.ratio_floor = 1 << 20;
  std::string err = error_of(path, limits);
  EXPECT_NE(err.find("inflates to more than 20 times its compressed size"), std::string::npos)
      << err;
}

TEST(Input, FileOverTheSizeLimitIsRefusedBeforeItIsRead) {
  std::string path = temp_dir() + "/big.pdb";
  write_file(path, std::string(3u << 20, 'x'));
  InputLimits limits;
  limits.max_bytes = size_t{2} << 20;
  reset_heap_peak();
  size_t before = heap_in_use();
  EXPECT_EQ(error_of(path, limits), path +
                                        ": the input is 3 MiB, over the input limit of 2 MiB (a "
                                        "larger limit can be given: shaderx3d --max-input)");
  EXPECT_LT(heap_peak() - before, size_t{64} << 10);
}

TEST(Input, RealGzipReadsAndCorruptGzipIsSaid) {
  std::string path = std::string(SHADERX3D_DATA_DIR) + "/pdb/1AON.pdb.gz";
  EXPECT_EQ(read_input(path).size(), 4966110u);
  std::string cut = temp_dir() + "/cut.pdb.gz";
  std::string gz = bomb(1);
  write_file(cut, gz.substr(0, gz.size() / 2));
  EXPECT_EQ(error_of(cut), cut + ": gzip data ends early");
}

TEST(Input, ByteSizes) {
  EXPECT_EQ(byte_size_text(1), "1 byte");
  EXPECT_EQ(byte_size_text(1000), "1000 bytes");
  EXPECT_EQ(byte_size_text(1536), "1.5 KiB");
  EXPECT_EQ(byte_size_text(size_t{2} << 30), "2 GiB");
}

}  // namespace
}  // namespace sx3d

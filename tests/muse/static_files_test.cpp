#include "muse/static_files.h"

#include <gtest/gtest.h>

#include <fstream>

namespace fs = std::filesystem;
using sx3d::muse::mime_type_for;
using sx3d::muse::percent_decode;
using sx3d::muse::resolve_static_path;

namespace {

// A web root with a page, a sub-folder, a secret beside the root and symlinks in and out.
class StaticRoot : public ::testing::Test {
 protected:
  void SetUp() override {
    base_ = fs::temp_directory_path() / ("sx3d-static-" + std::to_string(::getpid()));
    fs::remove_all(base_);
    fs::create_directories(base_ / "root" / "sub");
    std::ofstream(base_ / "root" / "index.html") << "<p>page</p>";
    std::ofstream(base_ / "root" / "sub" / "a.wasm") << "wasm";
    std::ofstream(base_ / "root" / "sub" / "index.html") << "sub page";
    std::ofstream(base_ / "secret.txt") << "secret";
    fs::create_symlink(base_ / "secret.txt", base_ / "root" / "leak.txt");
    fs::create_symlink(base_ / "root" / "sub" / "a.wasm", base_ / "root" / "alias.wasm");
    fs::create_directories(base_ / "root" / ".git");
    std::ofstream(base_ / "root" / ".git" / "config") << "[core]";
    std::ofstream(base_ / "root" / ".env") << "SECRET=1";
    fs::create_symlink(base_ / "root" / ".env", base_ / "root" / "env.txt");
    root_ = fs::canonical(base_ / "root");
  }
  void TearDown() override { fs::remove_all(base_); }

  std::optional<fs::path> resolve(std::string_view target) {
    return resolve_static_path(root_, target);
  }

  fs::path base_, root_;
};

TEST_F(StaticRoot, ServesFilesInsideTheRoot) {
  EXPECT_EQ(resolve("/"), root_ / "index.html");
  EXPECT_EQ(resolve("/index.html?x=1#frag"), root_ / "index.html");
  EXPECT_EQ(resolve("/sub/a.wasm"), root_ / "sub" / "a.wasm");
  EXPECT_EQ(resolve("/sub/"), root_ / "sub" / "index.html");
  EXPECT_EQ(resolve("/sub//./a.wasm"), root_ / "sub" / "a.wasm");
  EXPECT_EQ(resolve("/s%75b/a.wasm"), root_ / "sub" / "a.wasm");
  EXPECT_EQ(resolve("/alias.wasm"), root_ / "sub" / "a.wasm");  // symlink inside the root
}

TEST_F(StaticRoot, RefusesTraversal) {
  for (const char* target : {"/../secret.txt",
                             "/sub/../../secret.txt",
                             "/%2e%2e/secret.txt",
                             "/%2E%2E/secret.txt",
                             "/sub/%2e%2e/%2e%2e/secret.txt",
                             "/..%2fsecret.txt",
                             "/..%5csecret.txt",
                             "/..\\secret.txt",
                             "/leak.txt",
                             "//etc/passwd",
                             "/etc/passwd",
                             "http://x/index.html",
                             "secret.txt",
                             "*",
                             "",
                             "/%00",
                             "/index.html%00.png",
                             "/%zz",
                             "/%2",
                             "/C:/x",
                             "/missing.html",
                             "/.env",
                             "/.git/config",
                             "/%2egit/config",
                             "/sub/../.env",
                             "/.git/",
                             "/env.txt"}) {
    EXPECT_EQ(resolve(target), std::nullopt) << target;
  }
}

TEST(PercentDecode, DecodesAndRejects) {
  EXPECT_EQ(percent_decode("a%20b"), "a b");
  EXPECT_EQ(percent_decode("%41%42"), "AB");
  EXPECT_EQ(percent_decode("%"), std::nullopt);
  EXPECT_EQ(percent_decode("%4"), std::nullopt);
  EXPECT_EQ(percent_decode("%2f"), std::nullopt);
  EXPECT_EQ(percent_decode("%00"), std::nullopt);
}

TEST(MimeTypes, WasmAndPage) {
  EXPECT_EQ(mime_type_for("x/shaderx3d.wasm"), "application/wasm");
  EXPECT_EQ(mime_type_for("index.HTML"), "text/html; charset=utf-8");
  EXPECT_EQ(mime_type_for("viewer.js"), "text/javascript; charset=utf-8");
  EXPECT_EQ(mime_type_for("scene.x3d"), "model/x3d+xml");
  EXPECT_EQ(mime_type_for("scene.X3DZ"), "application/gzip");
  EXPECT_EQ(mime_type_for("noext"), "application/octet-stream");
}

}  // namespace

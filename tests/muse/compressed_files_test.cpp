// The page's files compressed on the wire: the real server on a loopback port, with raw
// requests; what comes back is decoded by zlib's inflate and by Debian's brotli decoder
// (libbrotlidec, loaded at run time), independent of the encoders the server uses, and must be
// the file's bytes. Headers: Content-Encoding as Accept-Encoding allows, Vary, an ETag per
// version and encoding, and a 304 for a reload that has it.
#include "muse/compressed_files.h"

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include <boost/asio.hpp>
#include <fstream>
#include <sstream>
#include <thread>

#include "muse/web_server.h"

namespace fs = std::filesystem;
using boost::asio::ip::tcp;

namespace sx3d::muse {
namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string inflate_gzip(const std::string& data) {
  z_stream z{};
  EXPECT_EQ(inflateInit2(&z, 15 + 16), Z_OK);
  std::string out;
  char buf[65536];
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = uInt(data.size());
  int rc = Z_OK;
  while (rc == Z_OK) {
    z.next_out = reinterpret_cast<Bytef*>(buf);
    z.avail_out = sizeof buf;
    rc = inflate(&z, Z_NO_FLUSH);
    out.append(buf, sizeof buf - z.avail_out);
  }
  inflateEnd(&z);
  EXPECT_EQ(rc, Z_STREAM_END);
  return out;
}

// Debian's brotli decoder, found at run time (the server links only the encoder).
std::optional<std::string> unbrotli(const std::string& data, size_t max) {
  void* lib = dlopen("libbrotlidec.so.1", RTLD_NOW);
  if (!lib) return std::nullopt;
  using Decompress = int (*)(size_t, const uint8_t*, size_t*, uint8_t*);
  auto decompress = reinterpret_cast<Decompress>(dlsym(lib, "BrotliDecoderDecompress"));
  if (!decompress) return std::nullopt;
  std::string out(max, '\0');
  size_t size = out.size();
  int ok = decompress(data.size(), reinterpret_cast<const uint8_t*>(data.data()), &size,
                      reinterpret_cast<uint8_t*>(out.data()));
  if (ok != 1) return std::string("(brotli decoding failed)");
  out.resize(size);
  return out;
}

struct Answer {
  std::string status, headers, body;
  // A header's value ("" when absent); names compared without case.
  std::string header(std::string name) const {
    std::string lower = headers;
    std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
    std::transform(name.begin(), name.end(), name.begin(), ::tolower);
    size_t at = lower.find("\r\n" + name + ": ");
    if (at == std::string::npos) return {};
    at += name.size() + 4;
    return headers.substr(at, headers.find("\r\n", at) - at);
  }
};

TEST(CompressedFiles, TheEncodingIsWhatAcceptEncodingAllows) {
  EXPECT_EQ(choose_encoding(""), Encoding::identity);
  EXPECT_EQ(choose_encoding("identity"), Encoding::identity);
  EXPECT_EQ(choose_encoding("gzip, deflate"), Encoding::gzip);
  EXPECT_EQ(choose_encoding("gzip, deflate, br"), Encoding::br);
  EXPECT_EQ(choose_encoding("GZIP"), Encoding::gzip);
  EXPECT_EQ(choose_encoding("br;q=0, gzip;q=0.5"), Encoding::gzip);
  EXPECT_EQ(choose_encoding("br;q=0.000, gzip;q=0"), Encoding::identity);
  EXPECT_EQ(choose_encoding("*"), Encoding::br);
  EXPECT_EQ(choose_encoding("br;q=0, *"), Encoding::gzip);
  EXPECT_EQ(choose_encoding("*;q=0"), Encoding::identity);
  EXPECT_TRUE(compressible("a/viewer.js"));
  EXPECT_TRUE(compressible("shaderx3d.WASM"));
  EXPECT_FALSE(compressible("1crn.pdb"));
  EXPECT_TRUE(etag_matches("\"a\", W/\"b\"", "\"b\""));
  EXPECT_TRUE(etag_matches("*", "\"b\""));
  EXPECT_FALSE(etag_matches("\"a\"", "\"b\""));
  EXPECT_FALSE(etag_matches("", "\"b\""));
}

TEST(CompressedFiles, TheCacheIsBoundedAndFollowsTheFile) {
  fs::path dir = fs::temp_directory_path() / ("sx3d-cache-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string page = read_file(fs::path(SHADERX3D_SOURCE_DIR) / "web" / "viewer.js");
  std::ofstream(dir / "v.js", std::ios::binary) << page;
  CompressedFiles files(3 * (page.size() + 100));
  auto gz = files.get(dir / "v.js", Encoding::gzip);
  ASSERT_TRUE(gz);
  EXPECT_EQ(inflate_gzip(*gz->bytes), page);
  EXPECT_LT(gz->bytes->size(), page.size() / 2);
  EXPECT_LE(files.held_bytes(), 3 * (page.size() + 100));
  // A second file does not fit beside it: it is not kept (the server sends it from disk).
  std::ofstream(dir / "w.js", std::ios::binary) << page;
  EXPECT_FALSE(files.get(dir / "w.js", Encoding::identity));
  // The file changes: its versions go, the ETag with them.
  std::ofstream(dir / "v.js", std::ios::binary) << page << "// more\n";
  auto again = files.get(dir / "v.js", Encoding::gzip);
  ASSERT_TRUE(again);
  EXPECT_NE(again->etag, gz->etag);
  EXPECT_EQ(inflate_gzip(*again->bytes), page + "// more\n");
  fs::remove_all(dir);
}

class CompressedServer : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("sx3d-gz-" + std::to_string(getpid()));
    fs::create_directories(root_);
    const fs::path web = fs::path(SHADERX3D_SOURCE_DIR) / "web";
    fs::copy_file(web / "viewer.js", root_ / "viewer.js");
    fs::copy_file(web / "index.html", root_ / "index.html");
    fs::copy_file(fs::path(SHADERX3D_DATA_DIR) / "pdb" / "1CRN.pdb", root_ / "1crn.pdb");
    options_.port = 0;
    options_.root = root_;
    server_ = std::make_unique<WebServer>(options_);
    thread_ = std::thread([this] { server_->run(false); });
  }
  void TearDown() override {
    server_->stop();
    thread_.join();
    fs::remove_all(root_);
  }
  Answer ask(const std::string& method, const std::string& target, const std::string& headers) {
    boost::asio::io_context io;
    tcp::socket socket(io);
    socket.connect({boost::asio::ip::make_address("127.0.0.1"), server_->port()});
    std::string request = method + " " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\n" + headers +
                          "Connection: close\r\n\r\n";
    boost::asio::write(socket, boost::asio::buffer(request));
    std::string raw;
    boost::system::error_code ec;
    char buf[65536];
    for (;;) {
      size_t n = socket.read_some(boost::asio::buffer(buf), ec);
      raw.append(buf, n);
      if (ec) break;
    }
    Answer a;
    size_t end = raw.find("\r\n\r\n");
    a.status = raw.substr(0, raw.find("\r\n"));
    a.headers = raw.substr(0, end + 2);
    a.body = end == std::string::npos ? "" : raw.substr(end + 4);
    return a;
  }
  ServerOptions options_;
  fs::path root_;
  std::unique_ptr<WebServer> server_;
  std::thread thread_;
};

TEST_F(CompressedServer, FilesGoCompressedAsAskedAndComeBackWhole) {
  const std::string js = read_file(root_ / "viewer.js");
  Answer gz = ask("GET", "/viewer.js", "Accept-Encoding: gzip, deflate\r\n");
  EXPECT_EQ(gz.status, "HTTP/1.1 200 OK");
  EXPECT_EQ(gz.header("Content-Encoding"), "gzip");
  EXPECT_EQ(gz.header("Vary"), "Accept-Encoding");
  EXPECT_EQ(gz.header("Cache-Control"), "no-cache");
  EXPECT_EQ(gz.header("Content-Length"), std::to_string(gz.body.size()));
  EXPECT_EQ(inflate_gzip(gz.body), js);

  Answer br = ask("GET", "/viewer.js", "Accept-Encoding: gzip, deflate, br\r\n");
  EXPECT_EQ(br.header("Content-Encoding"), "br");
  EXPECT_LT(br.body.size(), js.size() / 2);
  if (auto plain = unbrotli(br.body, js.size() + 1))
    EXPECT_EQ(*plain, js);
  else
    ADD_FAILURE() << "libbrotlidec.so.1 is not there to check the brotli answer";

  Answer none = ask("GET", "/viewer.js", "Accept-Encoding: br;q=0, gzip;q=0\r\n");
  EXPECT_EQ(none.header("Content-Encoding"), "");
  EXPECT_EQ(none.header("Vary"), "Accept-Encoding");
  EXPECT_EQ(none.body, js);
  // Three versions, three ETags.
  EXPECT_NE(gz.header("ETag"), br.header("ETag"));
  EXPECT_NE(gz.header("ETag"), none.header("ETag"));

  // A reload that has the version gets a 304 and no body; another version's tag is no match.
  Answer again = ask("GET", "/viewer.js",
                     "Accept-Encoding: gzip\r\nIf-None-Match: " + gz.header("ETag") + "\r\n");
  EXPECT_EQ(again.status, "HTTP/1.1 304 Not Modified");
  EXPECT_EQ(again.header("ETag"), gz.header("ETag"));
  EXPECT_TRUE(again.body.empty());
  Answer other = ask("GET", "/viewer.js",
                     "Accept-Encoding: gzip\r\nIf-None-Match: " + none.header("ETag") + "\r\n");
  EXPECT_EQ(other.status, "HTTP/1.1 200 OK");

  // HEAD says the compressed length and sends nothing.
  Answer head = ask("HEAD", "/viewer.js", "Accept-Encoding: gzip\r\n");
  EXPECT_EQ(head.header("Content-Length"), std::to_string(gz.body.size()));
  EXPECT_TRUE(head.body.empty());

  // The page keeps its policy with its inline scripts' hashes when compressed.
  Answer page = ask("GET", "/", "Accept-Encoding: gzip\r\n");
  Answer plain_page = ask("GET", "/", "");
  EXPECT_EQ(inflate_gzip(page.body), read_file(root_ / "index.html"));
  EXPECT_EQ(page.header("Content-Security-Policy"), plain_page.header("Content-Security-Policy"));

  // Other files go as they are, with an ETag too.
  Answer pdb = ask("GET", "/1crn.pdb", "Accept-Encoding: gzip, br\r\n");
  EXPECT_EQ(pdb.header("Content-Encoding"), "");
  EXPECT_EQ(pdb.header("Vary"), "");
  EXPECT_EQ(pdb.body, read_file(root_ / "1crn.pdb"));
  Answer pdb_again = ask("GET", "/1crn.pdb", "If-None-Match: " + pdb.header("ETag") + "\r\n");
  EXPECT_EQ(pdb_again.status, "HTTP/1.1 304 Not Modified");
}

}  // namespace
}  // namespace sx3d::muse

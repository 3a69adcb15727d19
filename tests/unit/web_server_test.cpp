// The real server on a loopback port, spoken to with raw bytes, so that requests no HTTP
// client would normalise (../, %2e%2e, huge headers) reach it as written.
#include "muse/web_server.h"

#include "base/error.h"

#include <gtest/gtest.h>

#include <boost/asio.hpp>
#include <fstream>
#include <thread>

namespace fs = std::filesystem;
using boost::asio::ip::tcp;

namespace {

class LiveServer : public ::testing::Test {
 protected:
  void SetUp() override {
    base_ = fs::temp_directory_path() / ("sx3d-live-" + std::to_string(::getpid()));
    fs::remove_all(base_);
    fs::create_directories(base_ / "root");
    std::ofstream(base_ / "root" / "index.html") << "<p>hello</p>";
    std::ofstream(base_ / "root" / "m.wasm") << std::string("\0asm", 4);
    std::ofstream(base_ / "secret.txt") << "secret";
    sx3d::muse::ServerOptions options;
    options.port = 0;
    options.root = base_ / "root";
    server_ = std::make_unique<sx3d::muse::WebServer>(options);
    thread_ = std::thread([this] { server_->run(false); });
  }
  void TearDown() override {
    server_->stop();
    thread_.join();
    fs::remove_all(base_);
  }

  // Sends raw request bytes and returns the whole answer (the server closes after it).
  std::string exchange(const std::string& request) {
    boost::asio::io_context io;
    tcp::socket socket(io);
    socket.connect({boost::asio::ip::make_address("127.0.0.1"), server_->port()});
    boost::asio::write(socket, boost::asio::buffer(request));
    std::string answer;
    boost::system::error_code ec;
    char buf[4096];
    for (;;) {
      size_t n = socket.read_some(boost::asio::buffer(buf), ec);
      answer.append(buf, n);
      if (ec) break;
    }
    return answer;
  }
  std::string get(const std::string& target) {
    return exchange("GET " + target + " HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
  }

  fs::path base_;
  std::unique_ptr<sx3d::muse::WebServer> server_;
  std::thread thread_;
};

TEST_F(LiveServer, ServesPageAndWasmWithTypes) {
  std::string page = get("/");
  EXPECT_NE(page.find("HTTP/1.1 200"), std::string::npos) << page;
  EXPECT_NE(page.find("text/html"), std::string::npos);
  EXPECT_NE(page.find("<p>hello</p>"), std::string::npos);
  std::string wasm = get("/m.wasm");
  EXPECT_NE(wasm.find("Content-Type: application/wasm"), std::string::npos) << wasm;
}

TEST_F(LiveServer, RefusesTraversalOnTheWire) {
  for (const char* target :
       {"/../secret.txt", "/%2e%2e/secret.txt", "/..%2fsecret.txt", "/%2e%2e%2fsecret.txt",
        "/./../secret.txt", "http://x/../secret.txt", "//../secret.txt"}) {
    std::string answer = get(target);
    EXPECT_EQ(answer.find("secret"), std::string::npos) << target << "\n" << answer;
    EXPECT_NE(answer.find("HTTP/1.1 404"), std::string::npos) << target << "\n" << answer;
  }
}

TEST_F(LiveServer, BoundsRequestSizeAndMethods) {
  std::string huge = "GET / HTTP/1.1\r\nHost: x\r\nX-Big: " + std::string(64 * 1024, 'a') +
                     "\r\nConnection: close\r\n\r\n";
  EXPECT_NE(exchange(huge).find("HTTP/1.1 413"), std::string::npos);
  EXPECT_NE(
      exchange("POST / HTTP/1.1\r\nHost: x\r\nContent-Length: 2\r\nConnection: close\r\n\r\nab")
          .find("HTTP/1.1 405"),
      std::string::npos);
  EXPECT_NE(exchange("NOT HTTP AT ALL\r\n\r\n").find("HTTP/1.1 400"), std::string::npos);
  std::string head = exchange("HEAD /index.html HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
  EXPECT_NE(head.find("Content-Length: 12"), std::string::npos) << head;
  EXPECT_EQ(head.find("<p>hello</p>"), std::string::npos);
}

TEST(WebServer, RejectsMissingRoot) {
  sx3d::muse::ServerOptions options;
  options.port = 0;
  options.root = "/nonexistent/sx3d-root";
  EXPECT_THROW(sx3d::muse::WebServer server(options), sx3d::Error);
}

}  // namespace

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
    std::ofstream(base_ / "root" / ".env") << "secret";
    fs::create_directories(base_ / "root" / ".git");
    std::ofstream(base_ / "root" / ".git" / "config") << "secret";
    std::ofstream(base_ / "root" / "lab.html") << "<p>lab</p><script type=\"module\">abc</script>";
    options_.port = 0;
    options_.root = base_ / "root";
  }
  void start() {
    server_ = std::make_unique<sx3d::muse::WebServer>(options_);
    thread_ = std::thread([this] { server_->run(false); });
  }
  void TearDown() override {
    if (server_) {
      server_->stop();
      thread_.join();
    }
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
  std::string get(const std::string& target, const std::string& host = "127.0.0.1") {
    return exchange("GET " + target + " HTTP/1.1\r\nHost: " + host +
                    "\r\nConnection: close\r\n\r\n");
  }

  sx3d::muse::ServerOptions options_;
  fs::path base_;
  std::unique_ptr<sx3d::muse::WebServer> server_;
  std::thread thread_;
};

TEST_F(LiveServer, ServesPageAndWasmWithTypes) {
  start();
  std::string page = get("/");
  EXPECT_NE(page.find("HTTP/1.1 200"), std::string::npos) << page;
  EXPECT_NE(page.find("text/html"), std::string::npos);
  EXPECT_NE(page.find("<p>hello</p>"), std::string::npos);
  std::string wasm = get("/m.wasm");
  EXPECT_NE(wasm.find("Content-Type: application/wasm"), std::string::npos) << wasm;
}

TEST_F(LiveServer, RefusesTraversalAndDotfilesOnTheWire) {
  start();
  for (const char* target : {"/../secret.txt", "/%2e%2e/secret.txt", "/..%2fsecret.txt",
                             "/%2e%2e%2fsecret.txt", "/./../secret.txt", "http://x/../secret.txt",
                             "//../secret.txt", "/.env", "/.git/config", "/%2e%65nv"}) {
    std::string answer = get(target);
    EXPECT_EQ(answer.find("secret"), std::string::npos) << target << "\n" << answer;
    EXPECT_NE(answer.find("HTTP/1.1 404"), std::string::npos) << target << "\n" << answer;
  }
}

TEST_F(LiveServer, BoundsRequestSizeAndMethods) {
  start();
  std::string huge = "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Big: " + std::string(64 * 1024, 'a') +
                     "\r\nConnection: close\r\n\r\n";
  EXPECT_NE(exchange(huge).find("HTTP/1.1 413"), std::string::npos);
  EXPECT_NE(
      exchange(
          "POST / HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 2\r\nConnection: close\r\n\r\nab")
          .find("HTTP/1.1 405"),
      std::string::npos);
  EXPECT_NE(exchange("NOT HTTP AT ALL\r\n\r\n").find("HTTP/1.1 400"), std::string::npos);
  std::string head =
      exchange("HEAD /index.html HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n");
  EXPECT_NE(head.find("Content-Length: 12"), std::string::npos) << head;
  EXPECT_EQ(head.find("<p>hello</p>"), std::string::npos);
}

TEST_F(LiveServer, AnswersOnlyToItsOwnNames) {
  options_.server_names = {"lab.example.org"};
  start();
  EXPECT_NE(get("/", "127.0.0.1:8080").find("HTTP/1.1 200"), std::string::npos);
  EXPECT_NE(get("/", "localhost").find("HTTP/1.1 200"), std::string::npos);
  EXPECT_NE(get("/", "lab.example.org").find("HTTP/1.1 200"), std::string::npos);
  std::string rebound = get("/", "evil.example:8080");  // DNS rebinding
  EXPECT_NE(rebound.find("HTTP/1.1 421"), std::string::npos) << rebound;
  EXPECT_NE(rebound.find("--server-name"), std::string::npos) << rebound;
  EXPECT_EQ(rebound.find("hello"), std::string::npos);
  EXPECT_NE(exchange("GET / HTTP/1.1\r\nConnection: close\r\n\r\n").find("HTTP/1.1 421"),
            std::string::npos);
}

TEST_F(LiveServer, AnswersCarryNosniffAndAPolicy) {
  options_.frame_ancestors = "'self' https://lab.example.org";
  start();
  std::string port = std::to_string(server_->port());
  for (const char* target : {"/", "/m.wasm", "/missing"}) {
    std::string answer = get(target, "127.0.0.1:" + port);
    EXPECT_NE(answer.find("X-Content-Type-Options: nosniff"), std::string::npos) << answer;
  }
  std::string page = get("/lab.html", "127.0.0.1:" + port);
  EXPECT_NE(page.find("Content-Security-Policy: default-src 'self'; script-src 'self' "
                      "'unsafe-eval' 'wasm-unsafe-eval' "
                      "'sha256-ungWv48Bz+pBQUDeXa4iI7ADYaOWF3qctBD/YfIAFa0='"),
            std::string::npos)
      << page;
  EXPECT_NE(page.find("ws://127.0.0.1:" + port), std::string::npos) << page;
  EXPECT_NE(page.find("frame-ancestors 'self' https://lab.example.org\r\n"), std::string::npos)
      << page;
}

TEST_F(LiveServer, BoundsConnectionsPerAddress) {
  options_.max_connections_per_address = 2;
  start();
  boost::asio::io_context io;
  std::vector<std::unique_ptr<tcp::socket>> held;
  for (int i = 0; i < 2; ++i) {
    held.push_back(std::make_unique<tcp::socket>(io));
    held.back()->connect({boost::asio::ip::make_address("127.0.0.1"), server_->port()});
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // both accepted
  std::string refused = get("/");
  EXPECT_NE(refused.find("HTTP/1.1 503"), std::string::npos) << refused;
  EXPECT_NE(refused.find("your address has 2 connections"), std::string::npos) << refused;
  held.clear();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // their slots given back
  EXPECT_NE(get("/").find("HTTP/1.1 200"), std::string::npos);
}

TEST(WebServer, RejectsMissingRoot) {
  sx3d::muse::ServerOptions options;
  options.port = 0;
  options.root = "/nonexistent/sx3d-root";
  EXPECT_THROW(sx3d::muse::WebServer server(options), sx3d::Error);
}

}  // namespace

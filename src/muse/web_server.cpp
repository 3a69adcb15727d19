#include "muse/web_server.h"

#include <array>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/version.hpp>
#include <boost/beast/websocket/rfc6455.hpp>
#include <iostream>

#include "base/error.h"
#include "muse/muse_session.h"
#include "muse/static_files.h"

namespace sx3d::muse {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;
namespace fs = std::filesystem;

namespace {

constexpr auto kIdleTimeout = std::chrono::seconds(30);
constexpr auto kLingerTimeout = std::chrono::seconds(2);
constexpr size_t kLingerBytes = 1 << 20;

http::response<http::string_body> text_response(http::status status, unsigned version,
                                                bool keep_alive, std::string text) {
  http::response<http::string_body> res{status, version};
  res.set(http::field::server, "shaderx3d");
  res.set(http::field::content_type, "text/plain; charset=utf-8");
  res.keep_alive(keep_alive);
  res.body() = std::move(text);
  res.prepare_payload();
  return res;
}

// One HTTP/1.1 connection: read a request, answer it, repeat while keep-alive.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, const ServerOptions& options, MuseHub& hub)
      : stream_(std::move(socket)), options_(options), hub_(hub) {}

  void start() { read_request(); }

 private:
  void read_request() {
    parser_.emplace();
    parser_->header_limit(static_cast<std::uint32_t>(options_.max_header_bytes));
    parser_->body_limit(options_.max_body_bytes);
    stream_.expires_after(kIdleTimeout);
    http::async_read(
        stream_, buffer_, *parser_,
        [self = shared_from_this()](beast::error_code ec, size_t) { self->on_read(ec); });
  }

  void on_read(beast::error_code ec) {
    if (ec == http::error::end_of_stream || ec == beast::error::timeout ||
        ec == asio::error::connection_reset || ec == asio::error::eof)
      return close();
    if (ec) {
      // Oversized or malformed requests get an answer, then the connection closes.
      auto status = (ec == http::error::header_limit || ec == http::error::body_limit)
                        ? http::status::payload_too_large
                        : http::status::bad_request;
      return send(text_response(status, 11, false, ec.message() + "\n"));
    }
    handle(parser_->release());
  }

  void handle(http::request<http::string_body> req) {
    const bool keep_alive = req.keep_alive();
    const unsigned version = req.version();
    if (req.method() != http::verb::get && req.method() != http::verb::head)
      return send(text_response(http::status::method_not_allowed, version, keep_alive,
                                "only GET and HEAD are served\n"));
    auto target = req.target();
    if (beast::websocket::is_upgrade(req)) {
      if (muse_room_of(std::string_view(target.data(), target.size())).empty())
        return send(text_response(http::status::not_found, version, false,
                                  "WebSocket rooms are /muse/<room>: letters, digits, '-', '_'\n"));
      return start_muse_session(std::move(stream_), std::move(req), hub_);
    }
    auto file = resolve_static_path(options_.root, std::string_view(target.data(), target.size()));
    if (!file)
      return send(text_response(http::status::not_found, version, keep_alive, "not found\n"));

    http::file_body::value_type body;
    beast::error_code ec;
    body.open(file->c_str(), beast::file_mode::scan, ec);
    if (ec) return send(text_response(http::status::not_found, version, keep_alive, "not found\n"));
    const auto size = body.size();
    const auto type = mime_type_for(*file);
    if (req.method() == http::verb::head) {
      http::response<http::empty_body> res{http::status::ok, version};
      res.set(http::field::server, "shaderx3d");
      res.set(http::field::content_type, beast::string_view(type.data(), type.size()));
      res.content_length(size);
      res.keep_alive(keep_alive);
      return send(std::move(res));
    }
    http::response<http::file_body> res{std::piecewise_construct, std::make_tuple(std::move(body)),
                                        std::make_tuple(http::status::ok, version)};
    res.set(http::field::server, "shaderx3d");
    res.set(http::field::content_type, beast::string_view(type.data(), type.size()));
    // The page is developed against this server: never let a browser keep a stale wasm.
    res.set(http::field::cache_control, "no-cache");
    res.content_length(size);
    res.keep_alive(keep_alive);
    send(std::move(res));
  }

  template <class Body>
  void send(http::response<Body>&& res) {
    auto owned = std::make_shared<http::response<Body>>(std::move(res));
    stream_.expires_after(kIdleTimeout);
    http::async_write(stream_, *owned,
                      [self = shared_from_this(), owned](beast::error_code ec, size_t) {
                        if (ec || !owned->keep_alive()) return self->close();
                        self->read_request();
                      });
  }

  // A lingering close: after our answer, read and drop what the client still sends until it
  // closes too. Closing with unread input makes the kernel answer with a reset, which can destroy
  // our answer (a 413, say) before the client has read it, while it is still writing its request.
  void close() {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
    stream_.expires_after(kLingerTimeout);
    drain(0);
  }

  void drain(size_t drained) {
    if (drained > kLingerBytes) return;
    stream_.async_read_some(asio::buffer(discard_),
                            [self = shared_from_this(), drained](beast::error_code ec, size_t n) {
                              if (!ec) self->drain(drained + n);
                            });
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  const ServerOptions& options_;
  MuseHub& hub_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::array<char, 4096> discard_;
};

}  // namespace

struct WebServer::Impl {
  ServerOptions options;
  MuseHub hub;
  asio::io_context io{1};
  tcp::acceptor acceptor{io};

  void accept() {
    acceptor.async_accept(asio::make_strand(io), [this](beast::error_code ec, tcp::socket socket) {
      if (!acceptor.is_open()) return;
      if (!ec) std::make_shared<HttpSession>(std::move(socket), options, hub)->start();
      accept();
    });
  }
};

WebServer::WebServer(ServerOptions options) : impl_(std::make_unique<Impl>()) {
  std::error_code fs_ec;
  options.root = fs::canonical(options.root, fs_ec);
  if (fs_ec || !fs::is_directory(options.root))
    throw Error("web root '" + options.root.string() + "' is not a folder");
  impl_->options = std::move(options);
  impl_->hub.limits = impl_->options.rooms;

  beast::error_code ec;
  auto address = asio::ip::make_address(impl_->options.host, ec);
  if (ec) throw Error("bad host address '" + impl_->options.host + "': " + ec.message());
  tcp::endpoint endpoint{address, impl_->options.port};
  auto& acceptor = impl_->acceptor;
  acceptor.open(endpoint.protocol(), ec);
  if (!ec) acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) acceptor.bind(endpoint, ec);
  if (!ec) acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec)
    throw Error("cannot listen on " + impl_->options.host + ":" +
                std::to_string(impl_->options.port) + ": " + ec.message());
}

WebServer::~WebServer() = default;

uint16_t WebServer::port() const {
  return impl_->acceptor.local_endpoint().port();
}

void WebServer::run(bool stop_on_signals) {
  asio::signal_set signals(impl_->io);
  if (stop_on_signals) {
    signals.add(SIGINT);
    signals.add(SIGTERM);
    signals.async_wait([this](beast::error_code ec, int) {
      if (!ec) stop();
    });
  }
  impl_->accept();
  impl_->io.run();
}

void WebServer::stop() {
  asio::post(impl_->io, [this] {
    beast::error_code ignored;
    impl_->acceptor.close(ignored);
    impl_->io.stop();
  });
}

}  // namespace sx3d::muse

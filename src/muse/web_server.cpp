#include "muse/web_server.h"

#include <array>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/version.hpp>
#include <boost/beast/websocket/rfc6455.hpp>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unordered_map>

#include "base/error.h"
#include "muse/access.h"
#include "muse/compressed_files.h"
#include "muse/muse_session.h"
#include "muse/shared_rooms.h"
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
constexpr size_t kMaxInlineHtml = 1 << 20;  // pages read whole to hash their inline scripts
// With no descriptor left, accepting again at once would spin: wait this long first.
constexpr auto kAcceptPause = std::chrono::milliseconds(100);

// Connections at once, in all and per address. A slot is held by a connection (HTTP, then
// WebSocket) and given back when it goes; it keeps the counts alive past the server.
struct ConnectionCounts {
  size_t total = 0;
  std::unordered_map<std::string, size_t> per_address;
};

std::shared_ptr<void> take_slot(const std::shared_ptr<ConnectionCounts>& counts,
                                std::string address) {
  ++counts->total;
  ++counts->per_address[address];
  return std::shared_ptr<void>(nullptr, [counts, address](void*) {
    --counts->total;
    if (--counts->per_address[address] == 0) counts->per_address.erase(address);
  });
}

// Headers every answer carries: no sniffing, and the page's policy.
template <class Body>
void secure(http::response<Body>& res, const ServerOptions& options, std::string_view host,
            const std::vector<std::string>& script_hashes = {}) {
  res.set(http::field::server, "shaderx3d");
  res.set("X-Content-Type-Options", "nosniff");
  res.set("Referrer-Policy", "no-referrer");
  res.set("Content-Security-Policy",
          content_security_policy(host, options.frame_ancestors, script_hashes));
}

http::response<http::string_body> text_response(http::status status, unsigned version,
                                                bool keep_alive, std::string text) {
  http::response<http::string_body> res{status, version};
  res.set(http::field::server, "shaderx3d");
  res.set("X-Content-Type-Options", "nosniff");
  res.set(http::field::content_type, "text/plain; charset=utf-8");
  res.keep_alive(keep_alive);
  res.body() = std::move(text);
  res.prepare_payload();
  return res;
}

// One HTTP/1.1 connection: read a request, answer it, repeat while keep-alive.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, const ServerOptions& options, Hub& hub, CompressedFiles& files,
              std::shared_ptr<void> slot)
      : stream_(std::move(socket)),
        options_(options),
        hub_(hub),
        files_(files),
        slot_(std::move(slot)) {}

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
    const std::string host(req[http::field::host]);
    if (!host_allowed(host, options_.server_names))
      return send(text_response(
          http::status::misdirected_request, version, false,
          "this server does not answer to the host '" + host.substr(0, 200) +
              "': it serves IP addresses and localhost, and the names given with --server-name "
              "(a name it was not given is how DNS rebinding reaches it)\n"));
    if (beast::websocket::is_upgrade(req)) {
      if (muse_room_of(std::string_view(target.data(), target.size())).empty())
        return send(text_response(http::status::not_found, version, false,
                                  "WebSocket rooms are /muse/<room>: letters, digits, '-', '_'\n"));
      const std::string origin(req[http::field::origin]);
      if (!origin_allowed(origin, host, options_.allow_origins))
        return send(text_response(http::status::forbidden, version, false,
                                  "pages from " + origin.substr(0, 200) +
                                      " may not join rooms here: the server takes its own pages, "
                                      "and origins given with --allow-origin\n"));
      return start_muse_session(std::move(stream_), std::move(req), hub_, std::move(slot_));
    }
    auto file = resolve_static_path(options_.root, std::string_view(target.data(), target.size()));
    if (!file)
      return send(text_response(http::status::not_found, version, keep_alive, "not found\n"));
    const auto type = mime_type_for(*file);
    const bool html = type.starts_with("text/html");
    const std::string if_none_match(req[http::field::if_none_match]);
    // Every answer to a file is revalidated (no-cache: the page is developed against this
    // server, a stale wasm must never stay), cheaply: a reload that has it gets a 304.
    auto headers = [&](auto& res, std::string_view etag, Encoding encoding,
                       const std::vector<std::string>& hashes) {
      secure(res, options_, host, hashes);
      res.set(http::field::content_type, beast::string_view(type.data(), type.size()));
      res.set(http::field::cache_control, "no-cache");
      res.set(http::field::etag, beast::string_view(etag.data(), etag.size()));
      if (compressible(*file)) res.set(http::field::vary, "Accept-Encoding");
      if (encoding != Encoding::identity) {
        auto name = encoding_name(encoding);
        res.set(http::field::content_encoding, beast::string_view(name.data(), name.size()));
      }
      res.keep_alive(keep_alive);
    };
    std::error_code size_ec;
    if (compressible(*file) &&
        (!html || (fs::file_size(*file, size_ec) <= kMaxInlineHtml && !size_ec))) {
      // Kept in memory, compressed once per encoding; pages' inline scripts are hashed for
      // the policy from the plain text.
      auto plain = files_.get(*file, Encoding::identity);
      const Encoding encoding = choose_encoding(std::string(req[http::field::accept_encoding]));
      auto chosen = plain && encoding != Encoding::identity ? files_.get(*file, encoding) : plain;
      if (chosen) {
        const auto hashes = html ? inline_script_hashes(*plain->bytes) : std::vector<std::string>{};
        if (etag_matches(if_none_match, chosen->etag)) {
          http::response<http::empty_body> res{http::status::not_modified, version};
          headers(res, chosen->etag, encoding, hashes);
          return send(std::move(res));
        }
        http::response<http::string_body> res{http::status::ok, version};
        headers(res, chosen->etag, encoding, hashes);
        res.body() = *chosen->bytes;
        res.prepare_payload();
        if (req.method() == http::verb::head) res.body().clear();
        return send(std::move(res));
      }
    }

    const std::string etag = disk_etag(*file);
    if (etag_matches(if_none_match, etag)) {
      http::response<http::empty_body> res{http::status::not_modified, version};
      headers(res, etag, Encoding::identity, {});
      return send(std::move(res));
    }
    http::file_body::value_type body;
    beast::error_code ec;
    body.open(file->c_str(), beast::file_mode::scan, ec);
    if (ec) return send(text_response(http::status::not_found, version, keep_alive, "not found\n"));
    const auto size = body.size();
    if (req.method() == http::verb::head) {
      http::response<http::empty_body> res{http::status::ok, version};
      headers(res, etag, Encoding::identity, {});
      res.content_length(size);
      return send(std::move(res));
    }
    http::response<http::file_body> res{std::piecewise_construct, std::make_tuple(std::move(body)),
                                        std::make_tuple(http::status::ok, version)};
    headers(res, etag, Encoding::identity, {});
    res.content_length(size);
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
  Hub& hub_;
  CompressedFiles& files_;
  std::shared_ptr<void> slot_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::array<char, 4096> discard_;
};

}  // namespace

struct WebServer::Impl {
  // The io_context goes last: sessions the hub still holds close their sockets before it.
  asio::io_context io{1};
  ServerOptions options;
  Hub hub;
  CompressedFiles files;
  std::unique_ptr<RedisRooms> shared;  // goes before the hub that uses it
  tcp::acceptor acceptor{io};
  asio::steady_timer pause{io}, sweeper{io};
  std::shared_ptr<ConnectionCounts> counts = std::make_shared<ConnectionCounts>();

  void accept() {
    acceptor.async_accept(asio::make_strand(io), [this](beast::error_code ec, tcp::socket socket) {
      if (!acceptor.is_open()) return;
      if (ec == asio::error::no_descriptors || ec == boost::system::errc::too_many_files_open ||
          ec == boost::system::errc::too_many_files_open_in_system ||
          ec == asio::error::no_buffer_space || ec == asio::error::no_memory) {
        // Out of descriptors: what is queued stays queued until some close.
        pause.expires_after(kAcceptPause);
        pause.async_wait([this](beast::error_code wait_ec) {
          if (!wait_ec) accept();
        });
        return;
      }
      if (!ec) admit(std::move(socket));
      accept();
    });
  }

  void admit(tcp::socket socket) {
    beast::error_code ec;
    socket.set_option(tcp::no_delay(true), ec);  // a frame goes when written (Nagle off)
    auto peer = socket.remote_endpoint(ec);
    if (ec) return;
    std::string address = peer.address().to_string();
    std::string refused;
    if (counts->total >= options.max_connections)
      refused = "the server has " + std::to_string(counts->total) +
                " connections, as many as it takes; try again later";
    else if (auto it = counts->per_address.find(address);
             it != counts->per_address.end() && it->second >= options.max_connections_per_address)
      refused = "your address has " + std::to_string(it->second) +
                " connections to this server, as many as it takes; close some tabs";
    if (!refused.empty()) {
      // A short answer fits the socket's buffer: written at once, without waiting for it.
      std::string answer =
          "HTTP/1.1 503 Service Unavailable\r\nContent-Type: text/plain; "
          "charset=utf-8\r\nRetry-After: 5\r\nConnection: close\r\nContent-Length: " +
          std::to_string(refused.size() + 1) + "\r\n\r\n" + refused + "\n";
      socket.non_blocking(true, ec);
      socket.write_some(asio::buffer(answer), ec);
      socket.shutdown(tcp::socket::shutdown_send, ec);
      return;
    }
    std::make_shared<HttpSession>(std::move(socket), options, hub, files,
                                  take_slot(counts, address))
        ->start();
  }

  void sweep() {
    sweeper.expires_after(std::chrono::seconds(1));
    sweeper.async_wait([this](beast::error_code ec) {
      if (ec) return;
      hub.sweep();
      sweep();
    });
  }
};

WebServer::WebServer(ServerOptions options) : impl_(std::make_unique<Impl>()) {
  std::error_code fs_ec;
  options.root = fs::canonical(options.root, fs_ec);
  if (fs_ec || !fs::is_directory(options.root))
    throw Error("web root '" + options.root.string() + "' is not a folder");
  impl_->options = std::move(options);
  impl_->hub = Hub(impl_->options.muse);
  if (!impl_->options.redis.empty()) {
    // Redis keeps a room a minute longer than a server would: the servers sharing it come and
    // go, and a member coming back to another server finds it.
    impl_->shared = std::make_unique<RedisRooms>(
        impl_->io, redis_address(impl_->options.redis), impl_->options.muse,
        std::chrono::duration_cast<std::chrono::milliseconds>(impl_->options.muse.linger) +
            std::chrono::minutes(1));
    impl_->hub.share_through(impl_->shared.get());
  }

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
  impl_->sweep();
  impl_->io.run();
}

void WebServer::stop() {
  asio::post(impl_->io, [this] {
    beast::error_code ignored;
    impl_->acceptor.close(ignored);
    impl_->pause.cancel();
    impl_->sweeper.cancel();
    impl_->io.stop();
  });
}

}  // namespace sx3d::muse

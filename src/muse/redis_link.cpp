#include "muse/redis_link.h"

#include <array>
#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/local/stream_protocol.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>
#include <charconv>
#include <deque>

#include "base/error.h"

namespace sx3d::muse {

namespace asio = boost::asio;
using generic_stream = asio::generic::stream_protocol;

RedisAddress redis_address(std::string_view text) {
  RedisAddress out;
  out.text = text;
  std::string_view rest = text;
  if (rest.starts_with("unix://")) rest.remove_prefix(7);
  if (rest.starts_with("/")) {
    if (rest.size() >= sizeof(sockaddr_un::sun_path))
      throw Error("--redis: the socket path '" + std::string(rest) + "' is longer than " +
                  std::to_string(sizeof(sockaddr_un::sun_path) - 1) + " bytes");
    out.endpoint = generic_stream::endpoint(asio::local::stream_protocol::endpoint(rest));
    return out;
  }
  if (rest.starts_with("redis://")) rest.remove_prefix(8);
  if (rest.ends_with("/")) rest.remove_suffix(1);
  std::string_view host = rest, port = "6379";
  if (size_t colon = rest.rfind(':'); colon != std::string_view::npos) {
    host = rest.substr(0, colon);
    port = rest.substr(colon + 1);
  }
  if (host.starts_with("[") && host.ends_with("]")) host = host.substr(1, host.size() - 2);
  unsigned number = 0;
  auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), number);
  if (host.empty() || ec != std::errc() || end != port.data() + port.size() || number == 0 ||
      number > 65535)
    throw Error("--redis takes redis://HOST:PORT, HOST:PORT or a unix socket path (got '" +
                std::string(text) + "')");
  asio::io_context io;
  asio::ip::tcp::resolver resolver(io);
  boost::system::error_code error;
  auto found = resolver.resolve(std::string(host), std::string(port), error);
  if (error || found.empty())
    throw Error("--redis: cannot resolve '" + std::string(host) + "': " + error.message());
  out.endpoint = generic_stream::endpoint(found.begin()->endpoint());
  return out;
}

// One socket to Redis: what is written is answered in order; replies are parsed as they come.
struct RedisLink::Conn : std::enable_shared_from_this<Conn> {
  Conn(asio::io_context& io, const RedisAddress& address, const RedisLinkLimits& limits,
       bool pubsub)
      : socket(io), timer(io), address(address), limits(limits), pubsub(pubsub) {}

  generic_stream::socket socket;
  asio::steady_timer timer;
  const RedisAddress& address;
  const RedisLinkLimits& limits;
  const bool pubsub;
  enum class State { closed, connecting, open } state = State::closed;
  std::deque<std::string> out;
  bool writing = false;
  std::string in;
  size_t head = 0, need = 0;
  std::deque<Reply> pending;
  std::array<char, 65536> chunk;
  uint64_t generation = 0;  // handlers of a socket that was closed find it changed
  std::function<void(const std::string&)> failed;
  std::function<void(RespValue&&)> pushed;  // pub/sub: a message, not an answer

  void send(std::string bytes, Reply reply) {
    out.push_back(std::move(bytes));
    pending.push_back(std::move(reply));
    if (state == State::closed) return connect();
    if (state == State::open) {
      arm();
      write();
    }
  }

  void connect() {
    state = State::connecting;
    boost::system::error_code ignored;
    socket.open(address.endpoint.protocol(), ignored);
    if (address.endpoint.protocol().family() != AF_UNIX)
      socket.set_option(asio::ip::tcp::no_delay(true), ignored);
    timer.expires_after(limits.connect_timeout);
    timer.async_wait([self = shared_from_this(), g = generation](boost::system::error_code ec) {
      if (!ec && g == self->generation && self->state == State::connecting)
        self->fail("it did not answer within " +
                   std::to_string(self->limits.connect_timeout.count()) + " ms");
    });
    socket.async_connect(address.endpoint,
                         [self = shared_from_this(), g = generation](boost::system::error_code ec) {
                           if (g != self->generation) return;
                           if (ec) return self->fail("cannot connect: " + ec.message());
                           self->state = State::open;
                           self->arm();
                           self->read();
                           self->write();
                         });
  }

  // While answers are due, the reply timeout runs; each byte that comes restarts it.
  void arm() {
    if (pending.empty()) {
      timer.cancel();
      return;
    }
    timer.expires_after(limits.reply_timeout);
    timer.async_wait([self = shared_from_this(), g = generation](boost::system::error_code ec) {
      if (!ec && g == self->generation && !self->pending.empty())
        self->fail("no answer came within " + std::to_string(self->limits.reply_timeout.count()) +
                   " ms");
    });
  }

  void write() {
    if (writing || out.empty()) return;
    writing = true;
    asio::async_write(
        socket, asio::buffer(out.front()),
        [self = shared_from_this(), g = generation](boost::system::error_code ec, size_t) {
          if (g != self->generation) return;
          self->writing = false;
          if (ec) return self->fail("writing failed: " + ec.message());
          self->out.pop_front();
          self->write();
        });
  }

  void read() {
    socket.async_read_some(asio::buffer(chunk), [self = shared_from_this(), g = generation](
                                                    boost::system::error_code ec, size_t n) {
      if (g != self->generation) return;
      if (ec)
        return self->fail(ec == asio::error::eof ? std::string("it closed the connection")
                                                 : "reading failed: " + ec.message());
      self->in.append(self->chunk.data(), n);
      if (!self->pending.empty()) self->arm();
      if (!self->parse()) return;
      self->read();
    });
  }

  // Hands on every whole reply; false once the link failed.
  bool parse() {
    const uint64_t g = generation;
    while (in.size() - head >= need) {
      RespParse p = parse_resp(std::string_view(in).substr(head), limits.resp);
      if (p.status == RespParse::Status::bad) {
        fail("its reply is not RESP: " + p.error);
        return false;
      }
      if (p.status == RespParse::Status::more) {
        need = p.need;
        if (need > limits.max_reply_bytes) {
          fail("a reply of over " + std::to_string(limits.max_reply_bytes >> 20) +
               " MiB was refused");
          return false;
        }
        break;
      }
      head += p.used;
      need = 0;
      if (!deliver(std::move(p.value)) || g != generation) return false;
    }
    if (head == in.size()) {
      in.clear();
      head = 0;
    } else if (head > (size_t(1) << 20) && head > in.size() / 2) {
      in.erase(0, head);
      head = 0;
    }
    return true;
  }

  bool deliver(RespValue&& value) {
    if (value.kind == RespValue::Kind::error) {
      fail("it answered: " + value.text.substr(0, 300));
      return false;
    }
    if (pubsub && value.kind == RespValue::Kind::array && value.items.size() == 3 &&
        value.items[0].text == "message") {
      if (pushed) pushed(std::move(value));
      return true;
    }
    if (pending.empty()) {
      fail("it sent a reply nothing asked for");
      return false;
    }
    Reply reply = std::move(pending.front());
    pending.pop_front();
    arm();
    if (reply) reply(std::move(value));
    return true;
  }

  // Ends this socket; what was pending is dropped. `failed` is told unless quiet.
  void close() {
    ++generation;
    boost::system::error_code ignored;
    socket.close(ignored);
    timer.cancel();
    state = State::closed;
    out.clear();
    writing = false;
    in.clear();
    head = need = 0;
    pending.clear();
  }

  void fail(const std::string& why) {
    close();
    if (failed) failed(why);
  }
};

RedisLink::RedisLink(asio::io_context& io, RedisAddress address, RedisLinkLimits limits)
    : address_(std::move(address)) {
  // The limits live in the link; both sockets refer to them.
  auto shared_limits = std::make_shared<RedisLinkLimits>(limits);
  commands_ = std::make_shared<Conn>(io, address_, *shared_limits, false);
  pubsub_ = std::make_shared<Conn>(io, address_, *shared_limits, true);
  limits_ = shared_limits;
  commands_->failed = pubsub_->failed = [this](const std::string& why) { lost(why); };
  pubsub_->pushed = [this](RespValue&& v) {
    if (on_message) on_message(v.items[1].text, v.items[2].text);
  };
}

RedisLink::~RedisLink() {
  commands_->failed = pubsub_->failed = nullptr;
  pubsub_->pushed = nullptr;
  commands_->close();
  pubsub_->close();
}

const std::string& RedisLink::address() const {
  return address_.text;
}

void RedisLink::command(const std::vector<std::string_view>& args, Reply reply) {
  commands_->send(resp_command(args), std::move(reply));
}

void RedisLink::subscribe(const std::string& channel, std::function<void()> done) {
  pubsub_->send(resp_command({"SUBSCRIBE", channel}), [done = std::move(done)](RespValue&&) {
    if (done) done();
  });
}

void RedisLink::unsubscribe(const std::string& channel) {
  if (pubsub_->state == Conn::State::closed) return;  // nothing is subscribed on a closed socket
  pubsub_->send(resp_command({"UNSUBSCRIBE", channel}), nullptr);
}

void RedisLink::lost(const std::string& why) {
  // Both sockets go: subscriptions and answers are tied together (a room's changes are read
  // on one, announced on the other).
  commands_->close();
  pubsub_->close();
  if (on_lost) on_lost("Redis at " + address_.text + ": " + why);
}

}  // namespace sx3d::muse

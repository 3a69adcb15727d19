// A connection to one Redis server for the rooms that servers share (hub.h, shared_rooms.h):
// commands pipelined on one socket, answered in order, and a second socket for pub/sub. Both
// run on the web server's I/O thread. What Redis sends is parsed with bounds (resp.h); a reply
// that has not come within a bound, a socket that closes, or an error reply ends the link:
// every pending reply is dropped and on_lost says why, once. The next command connects again.
#pragma once

#include <boost/asio/generic/stream_protocol.hpp>
#include <boost/asio/io_context.hpp>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "muse/resp.h"

namespace sx3d::muse {

// "redis://HOST:PORT", "HOST:PORT", "HOST" (port 6379), "unix:///PATH" or "/PATH" (a unix
// socket). HOST is resolved once, here. Throws sx3d::Error saying what it expected.
struct RedisAddress {
  std::string text;  // as given, for messages
  boost::asio::generic::stream_protocol::endpoint endpoint;
};
RedisAddress redis_address(std::string_view text);

struct RedisLinkLimits {
  RespLimits resp;
  size_t max_reply_bytes = size_t(1) << 30;  // one reply, read whole before it is parsed
  std::chrono::milliseconds connect_timeout = std::chrono::seconds(3);
  // A reply that sends no byte for this long ends the link (a Redis that hangs).
  std::chrono::milliseconds reply_timeout = std::chrono::seconds(10);
};

class RedisLink {
 public:
  using Reply = std::function<void(RespValue&& value)>;
  RedisLink(boost::asio::io_context& io, RedisAddress address, RedisLinkLimits limits = {});
  ~RedisLink();
  RedisLink(const RedisLink&) = delete;
  RedisLink& operator=(const RedisLink&) = delete;

  // Sends a command; `reply` gets its answer (never an error reply: that ends the link).
  void command(const std::vector<std::string_view>& args, Reply reply);
  // Subscribes to `channel`; `done` runs once Redis has confirmed it, so no message published
  // after that is missed.
  void subscribe(const std::string& channel, std::function<void()> done);
  void unsubscribe(const std::string& channel);

  // A message published on a channel this link subscribed to.
  std::function<void(const std::string& channel, const std::string& message)> on_message;
  // The link ended (both sockets); nothing pending will be answered.
  std::function<void(const std::string& why)> on_lost;

  const std::string& address() const;
  // Ends the link as if it had failed: what Redis sent was not what it should hold.
  void end(const std::string& why) { lost(why); }

 private:
  struct Conn;
  void lost(const std::string& why);
  std::shared_ptr<RedisLinkLimits> limits_;
  std::shared_ptr<Conn> commands_, pubsub_;
  RedisAddress address_;
};

}  // namespace sx3d::muse

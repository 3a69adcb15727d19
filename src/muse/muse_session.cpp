#include "muse/muse_session.h"

#include <algorithm>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <deque>
#include <memory>

namespace sx3d::muse {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;

namespace {
// A member that falls this far behind (a stalled browser tab) is dropped rather than letting
// the server hold every frame for it.
constexpr size_t kMaxQueuedFrames = 4096;
}  // namespace

std::string muse_room_of(std::string_view target) {
  constexpr std::string_view prefix = "/muse/";
  if (target.substr(0, prefix.size()) != prefix) return {};
  std::string_view name = target.substr(prefix.size());
  name = name.substr(0, name.find('?'));
  return valid_room_name(name) ? std::string(name) : std::string();
}

class MuseSession : public std::enable_shared_from_this<MuseSession> {
 public:
  MuseSession(beast::tcp_stream stream, MuseHub& hub) : ws_(std::move(stream)), hub_(hub) {}

  void start(http::request<http::string_body> request, std::string room) {
    room_ = std::move(room);
    beast::get_lowest_layer(ws_).expires_never();  // the websocket's own timeouts take over
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.read_message_max(std::max(hub_.limits.max_molecule_bytes, hub_.limits.max_text_bytes) + 1);
    ws_.async_accept(request, [self = shared_from_this()](beast::error_code ec) {
      if (!ec) self->join();
    });
  }

  void send(RoomMessage message) {
    if (closing_) return;
    if (queue_.size() >= kMaxQueuedFrames) return drop();
    queue_.push_back(std::move(message));
    if (queue_.size() == 1) write_next();
  }

 private:
  void join() {
    auto& members = hub_.rooms[room_];
    members.sessions.push_back(this);
    joined_ = true;
    for (RoomMessage& m : snapshot(members.room)) send(std::move(m));
    announce_members(members);
    read_next();
  }

  void leave() {
    if (!joined_) return;
    joined_ = false;
    auto it = hub_.rooms.find(room_);
    if (it == hub_.rooms.end()) return;
    std::erase(it->second.sessions, this);
    if (it->second.sessions.empty())
      hub_.rooms.erase(it);
    else
      announce_members(it->second);
  }

  static void announce_members(MuseHub::Members& members) {
    Frame frame = members_frame(members.sessions.size());
    for (MuseSession* s : members.sessions) s->send({false, frame});
  }

  void read_next() {
    buffer_.clear();
    ws_.async_read(
        buffer_, [self = shared_from_this()](beast::error_code ec, size_t) { self->on_read(ec); });
  }

  void on_read(beast::error_code ec) {
    if (ec == websocket::error::message_too_big) {
      send({false, error_frame("frame over " + std::to_string(ws_.read_message_max() - 1) +
                               " bytes refused; the connection closes")});
      return drop();
    }
    if (ec) {
      leave();
      return;
    }
    RoomMessage message{!ws_.got_text(), std::make_shared<const std::string>(
                                             beast::buffers_to_string(buffer_.data()))};
    auto it = hub_.rooms.find(room_);
    if (it == hub_.rooms.end()) return;  // cannot happen while joined
    std::string error = accept_frame(it->second.room, message, hub_.limits);
    if (!error.empty()) {
      send({false, error_frame(error)});
    } else {
      for (MuseSession* s : it->second.sessions)
        if (s != this) s->send(message);
    }
    read_next();
  }

  void write_next() {
    const RoomMessage& m = queue_.front();
    ws_.binary(m.binary);
    ws_.async_write(
        boost::asio::buffer(*m.data),
        [self = shared_from_this()](beast::error_code ec, size_t) { self->on_write(ec); });
  }

  void on_write(beast::error_code ec) {
    if (ec) {
      queue_.clear();
      leave();
      return;
    }
    queue_.pop_front();
    if (!queue_.empty()) write_next();
    if (closing_ && queue_.empty()) close();
  }

  // Leaves the room now; the socket closes once what is queued (an error frame) is written.
  void drop() {
    leave();
    closing_ = true;
    if (queue_.empty()) close();
  }

  void close() {
    ws_.async_close(websocket::close_code::policy_error,
                    [self = shared_from_this()](beast::error_code) {});
  }

  websocket::stream<beast::tcp_stream> ws_;
  MuseHub& hub_;
  std::string room_;
  beast::flat_buffer buffer_;
  std::deque<RoomMessage> queue_;
  bool joined_ = false, closing_ = false;
};

void start_muse_session(beast::tcp_stream stream, http::request<http::string_body> request,
                        MuseHub& hub) {
  std::string room =
      muse_room_of(std::string_view(request.target().data(), request.target().size()));
  std::make_shared<MuseSession>(std::move(stream), hub)->start(std::move(request), std::move(room));
}

}  // namespace sx3d::muse

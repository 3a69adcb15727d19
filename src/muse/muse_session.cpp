#include "muse/muse_session.h"

#include <algorithm>
#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <charconv>
#include <deque>
#include <functional>

#include "base/percent_decode.h"

namespace sx3d::muse {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;

namespace {

// The socket under the WebSocket. It passes everything through, except one thing: when Beast
// fails a connection itself (a text frame that is not UTF-8: close code 1007; a frame whose
// header says it is over read_message_max: 1009) it writes a bare close frame, and this writes
// an error frame that says why just before it, so that every refusal comes with words.
class WordyStream {
 public:
  using executor_type = beast::tcp_stream::executor_type;
  using next_layer_type = beast::tcp_stream;

  explicit WordyStream(beast::tcp_stream stream) : next_(std::move(stream)) {}
  executor_type get_executor() { return next_.get_executor(); }
  next_layer_type& next_layer() { return next_; }

  // The error frame's text for a close code Beast sends on its own; "" for none.
  std::function<std::string(uint16_t code)> words;

  template <class Buffers, class Handler>
  void async_read_some(const Buffers& buffers, Handler&& handler) {
    next_.async_read_some(buffers, std::forward<Handler>(handler));
  }

  template <class Buffers, class Handler>
  void async_write_some(const Buffers& buffers, Handler&& handler) {
    // A server's close frame carrying only a code: 0x88, length 2, the code (unmasked).
    unsigned char head[5];
    const size_t size = net::buffer_size(buffers);
    std::string text;
    if (words && size == 4 && net::buffer_copy(net::buffer(head), buffers) == 4 &&
        head[0] == 0x88 && head[1] == 2)
      text = words(uint16_t(head[2] << 8 | head[3]));
    if (text.empty()) return next_.async_write_some(buffers, std::forward<Handler>(handler));
    words = nullptr;  // once
    // An unmasked text frame with the words, then the close frame, in one write.
    auto bytes = std::make_shared<std::string>();
    bytes->push_back(char(0x81));
    if (text.size() < 126) {
      bytes->push_back(char(text.size()));
    } else {
      text.resize(std::min<size_t>(text.size(), 65535));
      bytes->push_back(char(126));
      bytes->push_back(char(text.size() >> 8));
      bytes->push_back(char(text.size() & 0xff));
    }
    *bytes += text;
    bytes->append(reinterpret_cast<const char*>(head), 4);
    net::async_write(next_, net::buffer(*bytes),
                     [bytes, size, handler = std::forward<Handler>(handler)](
                         beast::error_code ec, size_t) mutable { handler(ec, ec ? 0 : size); });
  }

 private:
  beast::tcp_stream next_;
};

[[maybe_unused]] void teardown(beast::role_type role, WordyStream& stream, beast::error_code& ec) {
  beast::teardown(role, stream.next_layer(), ec);
}

template <class Handler>
void async_teardown(beast::role_type role, WordyStream& stream, Handler&& handler) {
  beast::async_teardown(role, stream.next_layer(), std::forward<Handler>(handler));
}

std::string size_words(size_t bytes) {
  return bytes >= (1 << 20) && bytes % (1 << 20) == 0 ? std::to_string(bytes >> 20) + " MiB"
                                                      : std::to_string(bytes) + " bytes";
}

bool hex_or_word(std::string_view value, size_t max) {
  return !value.empty() && value.size() <= max &&
         std::all_of(value.begin(), value.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                  c == '-' || c == '_';
         });
}

class MuseSession : public Member, public std::enable_shared_from_this<MuseSession> {
 public:
  MuseSession(beast::tcp_stream stream, Hub& hub, std::shared_ptr<void> slot)
      : ws_(std::move(stream)), hub_(hub), slot_(std::move(slot)) {
    const HubLimits& limits = hub_.limits();
    tokens_ = limits.frame_burst;
    ephemeral_tokens_ = limits.ephemeral_burst;
    ws_.next_layer().words = [max = std::max(limits.room.max_molecule_bytes,
                                             limits.room.max_text_bytes)](uint16_t code) {
      if (code == uint16_t(websocket::close_code::bad_payload))
        return std::string(
            "error\na text frame was not UTF-8 and was refused; send settings as UTF-8 text "
            "(JSON.stringify makes it); the connection closes");
      if (code == uint16_t(websocket::close_code::too_big))
        return "error\na frame over " + size_words(max) +
               " (the largest molecule this server takes) was refused from its header; load a "
               "smaller file; the connection closes";
      return std::string();
    };
  }

  void start(http::request<http::string_body> request, std::string room, JoinRequest join) {
    room_ = std::move(room);
    join_ = std::move(join);
    beast::get_lowest_layer(ws_).expires_never();  // the websocket's own timeouts take over
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    const RoomLimits& limits = hub_.limits().room;
    ws_.read_message_max(std::max(limits.max_molecule_bytes, limits.max_text_bytes));
    ws_.async_accept(request, [self = shared_from_this()](beast::error_code ec) {
      if (!ec) self->join();
    });
  }

  bool offer(const RoomMessage& message) override {
    if (closing_) return true;  // on its way out: nothing more is sent to it
    const HubLimits& limits = hub_.limits();
    if (queue_.size() >= limits.max_queued_frames ||
        queued_bytes_ + reading_bytes_ + message.data->size() > limits.max_queued_bytes)
      return false;
    push(message);
    return true;
  }

  void dropped(std::string_view why) override {
    joined_ = false;
    refuse(why);
  }

  void admitted() override {
    if (closing_) return;
    joined_ = true;
    read_next();
  }

 private:
  void join() {
    // The hub admits it (now, or once a shared room is read) or drops it with words.
    std::string why = hub_.join(room_, shared_from_this(), join_);
    if (!why.empty()) return refuse(why);
  }

  void leave() {
    if (!joined_) return;
    joined_ = false;
    hub_.leave(room_, this);
  }

  void read_next() {
    stop_reading();
    buffer_.clear();
    read_more();
  }

  // What was being read no longer counts against the server's bound.
  void stop_reading() {
    hub_.release_reading(reading_bytes_);
    reading_bytes_ = 0;
  }

  // Reads the message in pieces, so that each bound is checked as its bytes come: a text
  // frame over the setting limit is refused once one byte more than it has come, not read whole.
  void read_more() {
    const RoomLimits& limits = hub_.limits().room;
    size_t max =
        buffer_.size() == 0 || ws_.got_text() ? limits.max_text_bytes : limits.max_molecule_bytes;
    size_t want = std::min<size_t>(max + 1 - std::min(max, buffer_.size()), 1 << 20);
    ws_.async_read_some(buffer_, want, [self = shared_from_this()](beast::error_code ec, size_t) {
      self->on_read(ec);
    });
  }

  void on_read(beast::error_code ec) {
    if (ec) {
      // Closed, failed or timed out: a refusal Beast made itself got its words (WordyStream).
      closing_ = true;
      queue_.clear();
      queued_bytes_ = 0;
      stop_reading();
      return leave();
    }
    if (!joined_) return;  // dropped meanwhile
    const HubLimits& limits = hub_.limits();
    const bool text = ws_.got_text();
    const size_t size = buffer_.size();
    if (text && size > limits.room.max_text_bytes)
      return refuse("a setting frame over " + size_words(limits.room.max_text_bytes) +
                    " was refused before it was read whole; send smaller values; the connection "
                    "closes");
    if (queued_bytes_ + size > limits.max_queued_bytes)
      return refuse("this connection would hold over " + size_words(limits.max_queued_bytes) +
                    " (frames to it and from it); read what the room sends, or send smaller "
                    "frames; the connection closes");
    if (size > reading_bytes_) {
      if (!hub_.take_reading(size - reading_bytes_))
        return refuse(
            "the server is holding as much as it may; try again later; the connection "
            "closes");
      reading_bytes_ = size;
    }
    if (!ws_.is_message_done()) return read_more();

    auto now = Clock::now();
    if (text && buffer_.size() >= 7) {
      // Ephemeral frames have their own bucket: a pointer that moves does not use up the
      // member's changes, and one past the bucket is dropped (the next says the same, newer).
      std::string_view head(static_cast<const char*>(buffer_.data().data()),
                            std::min<size_t>(buffer_.size(), 8));
      if (is_ephemeral_key(head.substr(0, head.find('\n')))) {
        ephemeral_tokens_ = std::min(
            limits.ephemeral_burst,
            ephemeral_tokens_ + limits.ephemeral_per_second *
                                    std::chrono::duration<double>(now - ephemeral_refill_).count());
        ephemeral_refill_ = now;
        if (ephemeral_tokens_ >= 1) {
          ephemeral_tokens_ -= 1;
          RoomMessage message{
              false, std::make_shared<const std::string>(beast::buffers_to_string(buffer_.data()))};
          std::string why = hub_.relay_ephemeral(room_, this, message);
          if (!why.empty() && !hub_.refuse_frame(room_, this, why)) push({false, error_frame(why)});
        }
        if (!joined_) return;
        return read_next();
      }
    }
    tokens_ = std::min(limits.frame_burst,
                       tokens_ + limits.frames_per_second *
                                     std::chrono::duration<double>(now - last_refill_).count());
    last_refill_ = now;
    if (tokens_ < 1) {
      const std::string why = "too many frames: at most " +
                              std::to_string(int(limits.frames_per_second)) +
                              " a second (bursts of " + std::to_string(int(limits.frame_burst)) +
                              "); this one was not shared, send it again more slowly";
      if (!hub_.refuse_frame(room_, this, why)) push({false, error_frame(why)});
    } else {
      tokens_ -= 1;
      RoomMessage message{
          !text, std::make_shared<const std::string>(beast::buffers_to_string(buffer_.data()))};
      buffer_.clear();
      std::string why = hub_.relay(room_, this, message, now);
      if (!why.empty()) push({false, error_frame(why)});
    }
    if (!joined_) return;  // the relay found this member stalled
    read_next();
  }

  void push(RoomMessage message) {
    queued_bytes_ += message.data->size();
    queue_.push_back(std::move(message));
    if (!writing_) write_next();
  }

  void write_next() {
    writing_ = true;
    const RoomMessage& m = queue_.front();
    ws_.binary(m.binary);
    ws_.async_write(
        net::buffer(*m.data),
        [self = shared_from_this()](beast::error_code ec, size_t) { self->on_write(ec); });
  }

  void on_write(beast::error_code ec) {
    writing_ = false;
    if (ec) {
      closing_ = true;
      queue_.clear();
      queued_bytes_ = 0;
      return leave();
    }
    queued_bytes_ -= queue_.front().data->size();
    queue_.pop_front();
    if (!queue_.empty()) return write_next();
    if (closing_) close();
  }

  // Says why, out of the room, then closes once that is written. What was queued and not yet
  // being written is dropped: the error frame goes next.
  void refuse(std::string_view why) {
    leave();
    stop_reading();
    if (closing_) return;
    closing_ = true;
    while (queue_.size() > (writing_ ? 1u : 0u)) {
      queued_bytes_ -= queue_.back().data->size();
      queue_.pop_back();
    }
    push({false, error_frame(why)});
  }

  void close() {
    ws_.next_layer().words = nullptr;  // our own close, after our own words
    ws_.async_close(websocket::close_code::policy_error,
                    [self = shared_from_this()](beast::error_code) {});
  }

  websocket::stream<WordyStream> ws_;
  Hub& hub_;
  std::shared_ptr<void> slot_;
  std::string room_;
  JoinRequest join_;
  beast::flat_buffer buffer_;
  std::deque<RoomMessage> queue_;
  size_t queued_bytes_ = 0, reading_bytes_ = 0;
  double tokens_ = 0, ephemeral_tokens_ = 0;
  Clock::time_point last_refill_ = Clock::now(), ephemeral_refill_ = Clock::now();
  bool joined_ = false, closing_ = false, writing_ = false;
};

}  // namespace

std::string muse_room_of(std::string_view target) {
  constexpr std::string_view prefix = "/muse/";
  if (target.substr(0, prefix.size()) != prefix) return {};
  std::string_view name = target.substr(prefix.size());
  name = name.substr(0, name.find('?'));
  return valid_room_name(name) ? std::string(name) : std::string();
}

JoinRequest join_request_of(std::string_view target) {
  JoinRequest request;
  size_t q = target.find('?');
  if (q == std::string_view::npos) return request;
  std::string_view query = target.substr(q + 1);
  query = query.substr(0, query.find('#'));
  while (!query.empty()) {
    std::string_view pair = query.substr(0, query.find('&'));
    query.remove_prefix(std::min(query.size(), pair.size() + 1));
    size_t eq = pair.find('=');
    if (eq == std::string_view::npos) continue;
    std::string_view key = pair.substr(0, eq), value = pair.substr(eq + 1);
    if (key == "invite" && hex_or_word(value, 64)) request.invite = value;
    if (key == "epoch" && hex_or_word(value, 64)) request.epoch = value;
    if (key == "client" && hex_or_word(value, 64)) request.client = value;
    if (key == "password") {
      // Never logged nor said back: only its length is checked here.
      std::string plain(value);
      std::replace(plain.begin(), plain.end(), '+', ' ');
      std::optional<std::string> decoded = sx3d::percent_decode(plain);
      if (!decoded || decoded->empty() || decoded->size() > kMaxPasswordBytes)
        request.problem = "a room password is 1 to " + std::to_string(kMaxPasswordBytes) +
                          " bytes (the password= of the room's address)";
      else
        request.password = std::move(*decoded);
    }
    if (key == "name" || key == "color") {
      // A '+' in a query is a space (URLSearchParams writes one so); "%2B" is a '+'.
      std::string plain(value);
      std::replace(plain.begin(), plain.end(), '+', ' ');
      std::optional<std::string> decoded = sx3d::percent_decode(plain);
      if (key == "name") {
        std::string why =
            decoded ? check_member_name(*decoded) : "a member's name is not %-escaped";
        if (!why.empty())
          request.problem = why + " (the name= of the room's address); choose another name";
        else
          request.name = *decoded;
      } else {
        std::optional<std::string> color = decoded ? member_color(*decoded) : std::nullopt;
        if (!color)
          request.problem = "a member's colour is #rrggbb (the color= of the room's address)";
        else
          request.color = *color;
      }
    }
    if (key == "since") {
      uint64_t n = 0;
      auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
      if (ec == std::errc() && end == value.data() + value.size()) request.since = n;
    }
  }
  return request;
}

void start_muse_session(beast::tcp_stream stream, http::request<http::string_body> request,
                        Hub& hub, std::shared_ptr<void> slot) {
  std::string_view target(request.target().data(), request.target().size());
  std::string room = muse_room_of(target);
  JoinRequest join = join_request_of(target);
  std::make_shared<MuseSession>(std::move(stream), hub, std::move(slot))
      ->start(std::move(request), std::move(room), std::move(join));
}

}  // namespace sx3d::muse

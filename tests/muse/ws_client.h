// A WebSocket member of a MUSE room for tests (Boost.Beast, blocking): joins a server on a
// loopback port and reads frames as "T:" (text) or "B:" (binary) then their bytes.
#pragma once

#include <sys/socket.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sx3d::muse::wstest {

struct WsClient {
  boost::asio::io_context io;
  boost::beast::websocket::stream<boost::asio::ip::tcp::socket> ws{io};
  nlohmann::json welcome;
  // The next frame, as "T:" or "B:" then its bytes.
  std::string next() {
    boost::beast::flat_buffer b;
    ws.read(b);
    return (ws.got_text() ? "T:" : "B:") + boost::beast::buffers_to_string(b.data());
  }
  // The next frame that is not an ack.
  std::string next_change() {
    for (;;) {
      std::string f = next();
      if (!f.starts_with("T:ack\n")) return f;
    }
  }
  // Frames up to and with the welcome (the snapshot or what was missed), the welcome kept.
  std::vector<std::string> until_welcome() {
    std::vector<std::string> before;
    for (;;) {
      std::string f = next();
      if (f.starts_with("T:welcome\n")) {
        welcome = nlohmann::json::parse(f.substr(10));
        return before;
      }
      before.push_back(f);
    }
  }
  // The error frame and the close after it: "error text|close code".
  std::string refusal() {
    std::string error = next();
    try {
      for (;;) next();
    } catch (const boost::system::system_error&) {
    }
    return error + "|" + std::to_string(ws.reason().code);
  }
  void send_text(const std::string& s) {
    ws.text(true);
    ws.write(boost::asio::buffer(s));
  }
  void send_binary(const std::string& s) {
    ws.binary(true);
    ws.write(boost::asio::buffer(s));
  }
};

// A client after its handshake to `target` on 127.0.0.1:`port`; throws when the server
// refuses it. A read that waits past 15 s fails (the test fails) instead of hanging.
inline std::unique_ptr<WsClient> ws_connect(unsigned short port, const std::string& target,
                                            const std::string& origin = "",
                                            int receive_buffer = 0) {
  namespace websocket = boost::beast::websocket;
  auto c = std::make_unique<WsClient>();
  auto& socket = c->ws.next_layer();
  socket.open(boost::asio::ip::tcp::v4());
  if (receive_buffer)
    socket.set_option(boost::asio::socket_base::receive_buffer_size(receive_buffer));
  socket.connect({boost::asio::ip::make_address("127.0.0.1"), port});
  timeval timeout{15, 0};
  ::setsockopt(socket.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  if (!origin.empty())
    c->ws.set_option(websocket::stream_base::decorator([origin](websocket::request_type& r) {
      r.set(boost::beast::http::field::origin, origin);
    }));
  c->ws.handshake("127.0.0.1:" + std::to_string(port), target);
  return c;
}

}  // namespace sx3d::muse::wstest

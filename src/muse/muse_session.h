// MUSE over WebSocket: a page that opens ws://host:port/muse/<room> joins that room; every
// frame it sends is checked by the room (room.h) and passed on to the other members, and a
// newcomer first gets the room's snapshot. All of it runs on the web server's one I/O thread,
// so rooms need no locks.
#pragma once

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/http/message.hpp>
#include <boost/beast/http/string_body.hpp>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "muse/room.h"

namespace sx3d::muse {

class MuseSession;

struct MuseHub {
  struct Members {
    Room room;
    std::vector<MuseSession*> sessions;
  };
  RoomLimits limits;
  std::unordered_map<std::string, Members> rooms;  // a room goes when its last member leaves
};

// The room path of an upgrade request ("/muse/<room>", query ignored); "" when it is none.
std::string muse_room_of(std::string_view target);

// Takes over a connection whose request is a WebSocket upgrade to /muse/<room>.
void start_muse_session(boost::beast::tcp_stream stream,
                        boost::beast::http::request<boost::beast::http::string_body> request,
                        MuseHub& hub);

}  // namespace sx3d::muse

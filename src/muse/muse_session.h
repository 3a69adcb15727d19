// MUSE over WebSocket: a page that opens ws://host:port/muse/<room> joins that room of the
// hub (hub.h), which checks each frame it sends and passes it to the other members. All of it
// runs on the web server's one I/O thread, so rooms need no locks.
#pragma once

#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/http/message.hpp>
#include <boost/beast/http/string_body.hpp>
#include <memory>
#include <string>
#include <string_view>

#include "muse/hub.h"

namespace sx3d::muse {

// The room path of an upgrade request ("/muse/<room>", query ignored); "" when it is none.
std::string muse_room_of(std::string_view target);

// What the query of an upgrade request says (invite, epoch, since, client); unknown or
// malformed parameters are left out.
JoinRequest join_request_of(std::string_view target);

// Takes over a connection whose request is a WebSocket upgrade to /muse/<room>. `slot` is held
// for as long as the connection lives (the server counts connections with it).
void start_muse_session(boost::beast::tcp_stream stream,
                        boost::beast::http::request<boost::beast::http::string_body> request,
                        Hub& hub, std::shared_ptr<void> slot);

}  // namespace sx3d::muse

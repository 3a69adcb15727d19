// The native web server (Boost.Beast): serves the built page from a root folder, and the MUSE
// rooms (WebSocket upgrades to /muse/<room>, muse_session.h) on the same port.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "muse/hub.h"

namespace sx3d::muse {

struct ServerOptions {
  std::string host = "127.0.0.1";
  uint16_t port = 8080;  // 0: any free port (see WebServer::port)
  std::filesystem::path root;
  // Static requests carry no body; a small limit keeps a client from holding memory.
  size_t max_header_bytes = 16 * 1024;
  size_t max_body_bytes = 64 * 1024;
  HubLimits muse;  // the rooms' bounds, and whether they are public
  // Names (DNS) the server answers to besides IP literals and "localhost" (the Host check).
  std::vector<std::string> server_names;
  // Origins whose pages may open a room's WebSocket besides the server's own ("*": any).
  std::vector<std::string> allow_origins;
  std::string frame_ancestors = "'self'";  // who may frame the pages (CSP source list)
  // Redis (redis_address() in redis_link.h) whose rooms this server shares with others on it;
  // "": rooms live in this process.
  std::string redis;
  size_t max_connections = 1024;  // at once, in all
  size_t max_connections_per_address = 64;
};

class WebServer {
 public:
  // Binds and listens; throws sx3d::Error when the root or the address is unusable.
  explicit WebServer(ServerOptions options);
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  uint16_t port() const;
  // Serves until stop() or until SIGINT/SIGTERM when stop_on_signals is true.
  void run(bool stop_on_signals);
  // Safe to call from any thread.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sx3d::muse

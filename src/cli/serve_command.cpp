// shaderx3d serve: the page and, with MUSE, its shared rooms.
#include <charconv>
#include <iostream>

#include "cli/command.h"
#include "muse/web_server.h"

namespace sx3d::cli {
namespace {

// "256M", "64K", "1G" or bytes.
std::optional<size_t> size_option(Args& args, const std::string& name) {
  auto value = args.option(name);
  if (!value) return std::nullopt;
  size_t n = 0;
  const char* end = value->data() + value->size();
  auto [next, ec] = std::from_chars(value->data(), end, n);
  size_t scale = 1;
  if (next != end && next + 1 == end) {
    switch (*next) {
      case 'K':
      case 'k':
        scale = size_t(1) << 10;
        break;
      case 'M':
      case 'm':
        scale = size_t(1) << 20;
        break;
      case 'G':
      case 'g':
        scale = size_t(1) << 30;
        break;
      default:
        scale = 0;
    }
    ++next;
  }
  if (ec != std::errc() || next != end || scale == 0 || n == 0 || n > (SIZE_MAX >> 31))
    throw UsageError(name + " must be a size such as 65536, 64K, 256M or 1G (got '" + *value +
                     "')");
  return n * scale;
}

std::vector<std::string> list_option(Args& args, const std::string& name) {
  std::vector<std::string> out;
  for (const std::string& value : args.options(name)) {
    size_t start = 0;
    while (start <= value.size()) {
      size_t comma = std::min(value.find(',', start), value.size());
      if (comma > start) out.push_back(value.substr(start, comma - start));
      start = comma + 1;
    }
  }
  return out;
}

int run_serve(Args& args) {
  muse::ServerOptions options;
  options.host = args.option("--host").value_or("127.0.0.1");
  options.port = static_cast<uint16_t>(args.integer("--port", 0, 65535).value_or(8080));
  options.root = args.option("--root").value_or(SHADERX3D_DEFAULT_WEB_ROOT);
  options.server_names = list_option(args, "--server-name");
  options.allow_origins = list_option(args, "--allow-origin");
  options.frame_ancestors = args.option("--frame-ancestors").value_or("'self'");
  options.redis = args.option("--redis").value_or("");
  auto& muse = options.muse;
  muse.public_rooms = args.flag("--public");
  muse.room.max_molecule_bytes =
      size_option(args, "--max-molecule").value_or(muse.room.max_molecule_bytes);
  muse.room.max_room_bytes = size_option(args, "--max-room").value_or(muse.room.max_room_bytes);
  muse.room.max_keys =
      static_cast<size_t>(args.integer("--max-keys", 1, 1 << 20).value_or(int(muse.room.max_keys)));
  muse.max_queued_bytes =
      size_option(args, "--max-connection-bytes").value_or(muse.max_queued_bytes);
  muse.max_server_bytes = size_option(args, "--max-server-bytes").value_or(muse.max_server_bytes);
  muse.frames_per_second =
      args.integer("--frames-per-second", 1, 1 << 20).value_or(int(muse.frames_per_second));
  muse.frame_burst = args.integer("--frame-burst", 1, 1 << 20).value_or(int(muse.frame_burst));
  muse.ephemeral_per_second =
      args.integer("--ephemeral-per-second", 1, 1 << 20).value_or(int(muse.ephemeral_per_second));
  muse.ephemeral_burst =
      args.integer("--ephemeral-burst", 1, 1 << 20).value_or(int(muse.ephemeral_burst));
  muse.linger = std::chrono::seconds(
      args.integer("--room-linger", 0, 86400)
          .value_or(int(std::chrono::duration_cast<std::chrono::seconds>(muse.linger).count())));
  options.max_connections = static_cast<size_t>(
      args.integer("--max-connections", 1, 1 << 20).value_or(int(options.max_connections)));
  options.max_connections_per_address =
      static_cast<size_t>(args.integer("--max-connections-per-address", 1, 1 << 20)
                              .value_or(int(options.max_connections_per_address)));
  args.positionals(0, 0);
  if (muse.room.max_room_bytes < muse.room.max_molecule_bytes)
    throw UsageError("--max-room must be at least --max-molecule");
  if (muse.max_queued_bytes < muse.room.max_room_bytes)
    throw UsageError(
        "--max-connection-bytes must be at least --max-room (a newcomer is sent the "
        "whole room)");
  muse::WebServer server(options);
  // The test harness reads this line to learn the port when it asked for --port 0.
  std::cout << "serving " << options.root.string() << " at http://" << options.host << ":"
            << server.port() << "/" << (muse.public_rooms ? " (public rooms)" : "")
            << (options.redis.empty() ? ""
                                      : " (rooms shared through Redis at " + options.redis + ")")
            << std::endl;
  server.run(/*stop_on_signals=*/true);
  std::cout << "stopped" << std::endl;
  return kOk;
}

const CommandRegistration registration{{
    "serve",
    "serve the page and its shared MUSE rooms over HTTP (Ctrl-C stops)",
    "shaderx3d serve [--host H] [--port N] [--root DIR] [options]\n"
    "  --host H    address to listen on (default 127.0.0.1; 0.0.0.0 for every one)\n"
    "  --port N    port, 0 for any free one (default 8080)\n"
    "  --root DIR  folder to serve (default: the built page, build/wasm/site)\n"
    "Access:\n"
    "  --public                 rooms open to anyone who names them (a classroom); by default\n"
    "                           a room is private: whoever opens it first gets an invite link,\n"
    "                           and joining it needs that link\n"
    "  --server-name N[,N..]    DNS names the server answers to (the Host header); IP addresses\n"
    "                           and localhost always (default: none, which stops DNS rebinding)\n"
    "  --allow-origin O[,O..]   origins (https://lab.example.org) whose pages may join rooms\n"
    "                           besides the server's own; '*' for any (default: its own only)\n"
    "  --frame-ancestors S      who may embed the pages in a frame, a CSP source list\n"
    "                           (default 'self'; e.g. \"'self' https://lab.example.org\")\n"
    "Sharing rooms between servers:\n"
    "  --redis ADDRESS          keep the rooms in Redis (redis://HOST:PORT, HOST:PORT or a unix\n"
    "                           socket path), shared with every server given the same one:\n"
    "                           members of one room may sit on different servers, and a\n"
    "                           restarted server loses nothing (default: rooms live in this\n"
    "                           process). Servers sharing a Redis need the same bounds\n"
    "Bounds (sizes as 65536, 64K, 256M, 1G):\n"
    "  --max-molecule SIZE      bytes of one molecule frame (default 256M)\n"
    "  --max-room SIZE          bytes a room holds: molecule, edits, settings (default 320M)\n"
    "  --max-keys N             setting keys in one room (default 1024)\n"
    "  --max-connection-bytes SIZE  unsent and unread bytes of one connection (default 512M)\n"
    "  --max-server-bytes SIZE  bytes all rooms and reads in progress hold (default 1G)\n"
    "  --frames-per-second N    frames a member may send a second, on average (default 100)\n"
    "  --frame-burst N          ... and at once (default 200)\n"
    "  --ephemeral-per-second N  pointer and camera frames a member may send a second; past\n"
    "                           it they are dropped (default 30)\n"
    "  --ephemeral-burst N      ... and at once (default 60)\n"
    "  --max-connections N      connections at once (default 1024)\n"
    "  --max-connections-per-address N  ... from one address (default 64)\n"
    "  --room-linger SECONDS    an empty room is kept this long for members to come back\n"
    "                           (default 120)\n",
    run_serve,
}};

}  // namespace
}  // namespace sx3d::cli

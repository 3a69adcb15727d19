// shaderx3d serve: the page and, with MUSE, its shared rooms.
#include <iostream>

#include "cli/command.h"
#include "muse/web_server.h"

namespace sx3d::cli {
namespace {

int run_serve(Args& args) {
  muse::ServerOptions options;
  options.host = args.option("--host").value_or("127.0.0.1");
  options.port = static_cast<uint16_t>(args.integer("--port", 0, 65535).value_or(8080));
  options.root = args.option("--root").value_or(SHADERX3D_DEFAULT_WEB_ROOT);
  args.positionals(0, 0);
  muse::WebServer server(options);
  // The test harness reads this line to learn the port when it asked for --port 0.
  std::cout << "serving " << options.root.string() << " at http://" << options.host << ":"
            << server.port() << "/" << std::endl;
  server.run(/*stop_on_signals=*/true);
  std::cout << "stopped" << std::endl;
  return kOk;
}

const CommandRegistration registration{{
    "serve",
    "serve the page over HTTP (Ctrl-C stops)",
    "shaderx3d serve [--host H] [--port N] [--root DIR]\n"
    "  --host H    address to listen on (default 127.0.0.1)\n"
    "  --port N    port, 0 for any free one (default 8080)\n"
    "  --root DIR  folder to serve (default: the built page, build/wasm/site)\n",
    run_serve,
}};

}  // namespace
}  // namespace sx3d::cli

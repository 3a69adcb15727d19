// Who may reach the server, and what a served page may do: the Host and Origin checks and the
// Content-Security-Policy. Pure functions, tested without a socket.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace sx3d::muse {

// The Host header names a server this one is: an IP literal ("127.0.0.1:8080", "[::1]:8080"),
// "localhost", or one of `names` (the --server-name list, compared without case and port). A
// DNS name the server was not told of is what DNS rebinding sends, so it is refused.
bool host_allowed(std::string_view host, const std::vector<std::string>& names);

// A WebSocket upgrade's Origin may join: it is the page's own origin (http or https with the
// request's Host), or listed in `allowed` ("*" allows any; entries compare without case and a
// trailing '/'). A request without Origin is not from a browser page and is let through.
bool origin_allowed(std::string_view origin, std::string_view host,
                    const std::vector<std::string>& allowed);

// SHA-256 of `data`, in base64 (as CSP's 'sha256-...' sources want it).
std::string sha256_base64(std::string_view data);

// The CSP hash sources of the inline scripts (<script> without src) of an HTML page.
std::vector<std::string> inline_script_hashes(std::string_view html);

// The policy for a served file: scripts and everything else from this origin only (plus the
// page's own inline scripts by hash, and eval, which Emscripten's embind needs, and
// WebAssembly), WebSockets to this host, framed by `frame_ancestors` (a CSP source list).
std::string content_security_policy(std::string_view host, std::string_view frame_ancestors,
                                    const std::vector<std::string>& script_hashes);

}  // namespace sx3d::muse

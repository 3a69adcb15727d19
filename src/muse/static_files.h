// Mapping request targets to files under a web root, safely. Pure functions, so the
// path-traversal rules are unit-tested without a socket.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace sx3d::muse {

// Decodes %XX escapes. Returns nullopt for a malformed escape or an encoded NUL or slash
// ("%2F" would let a segment smuggle a separator past the segment check).
std::optional<std::string> percent_decode(std::string_view text);

// The file a request target names, or nullopt when the target must be refused: it leaves
// the root (.. segments, encoded or not; absolute forms; backslashes; symlinks pointing
// out of the root), names a dotfile or dot folder (.env, .git/config), or is malformed. Query and
// fragment are ignored; "/" means index.html. `root` must be canonical
// (std::filesystem::canonical).
std::optional<std::filesystem::path> resolve_static_path(const std::filesystem::path& root,
                                                         std::string_view target);

// Content-Type for a file name by extension; application/octet-stream when unknown.
std::string_view mime_type_for(const std::filesystem::path& file);

}  // namespace sx3d::muse

// Where the page may fetch entries from beside its own server: the RCSB's mmCIF downloads
// (?pdb=ID). One place for the address: the page takes it from the core (bindings), and the
// server's Content-Security-Policy lets the page connect to its origin.
#pragma once

#include <string_view>

namespace sx3d {

inline constexpr std::string_view kRcsbDownload = "https://files.rcsb.org/download/";

// "https://files.rcsb.org/download/" -> "https://files.rcsb.org".
constexpr std::string_view origin_of(std::string_view url) {
  size_t scheme = url.find("://");
  if (scheme == std::string_view::npos) return url;
  size_t path = url.find('/', scheme + 3);
  return path == std::string_view::npos ? url : url.substr(0, path);
}

}  // namespace sx3d

// The page's files as the browser can take them fastest: .wasm, .js, .html and .css compressed
// (brotli when the request's Accept-Encoding allows it, else gzip), each compressed once and
// kept until the file changes, within a bound on what all of them hold; and an ETag per file
// and encoding, so that a reload revalidates with a 304 instead of a download. Whatever is not
// compressible, too big for the cache, or asked for without compression is read from disk.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

namespace sx3d::muse {

enum class Encoding { identity, gzip, br };

// The best encoding `accept_encoding` (a request's Accept-Encoding) allows: br, then gzip, then
// identity. "q=0" refuses one; "*" stands for any not named.
Encoding choose_encoding(std::string_view accept_encoding);
std::string_view encoding_name(Encoding encoding);  // "br", "gzip", ""

// Whether files of this name are sent compressed (by extension: .wasm .js .mjs .html .css).
bool compressible(const std::filesystem::path& file);

// gzip (RFC 1952, level 9) and brotli (quality 9) of `data`. Throw sx3d::Error on failure.
std::string gzip_bytes(std::string_view data);
std::string brotli_bytes(std::string_view data);

struct FileVersion {
  std::shared_ptr<const std::string> bytes;
  std::string etag;  // quoted, per file version and encoding
};

class CompressedFiles {
 public:
  explicit CompressedFiles(size_t max_bytes = size_t(128) << 20) : max_bytes_(max_bytes) {}
  // `file` (a compressible one) in `encoding`; nullopt when it cannot be read or would not fit
  // in the bound (the caller sends it from disk, uncompressed).
  std::optional<FileVersion> get(const std::filesystem::path& file, Encoding encoding);
  size_t held_bytes() const { return held_; }

 private:
  struct Entry {
    std::filesystem::file_time_type time;
    uintmax_t size = 0;
    std::string tag;  // size and time, the ETag's stem
    std::shared_ptr<const std::string> versions[3];
    size_t bytes = 0;
  };
  size_t max_bytes_;
  size_t held_ = 0;
  std::unordered_map<std::string, Entry> files_;
};

// The ETag of a file sent from disk, uncompressed: the same stem as the cached versions.
std::string disk_etag(const std::filesystem::path& file);

// Whether a request's If-None-Match names `etag` (or is "*").
bool etag_matches(std::string_view if_none_match, std::string_view etag);

}  // namespace sx3d::muse

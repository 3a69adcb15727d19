#include "muse/compressed_files.h"

#include <brotli/encode.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <fstream>
#include <sstream>

#include "base/error.h"

namespace sx3d::muse {
namespace fs = std::filesystem;

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// Strings are appended, not joined with operator+: GCC 12 warns wrongly on that (-Wrestrict).
std::string stem_of(uintmax_t size, fs::file_time_type time) {
  std::string stem = std::to_string(size);
  stem += '-';
  stem += std::to_string(time.time_since_epoch().count());
  return stem;
}

std::string etag_of(const std::string& stem, Encoding encoding) {
  std::string tag(1, '"');
  tag += stem;
  if (encoding != Encoding::identity) {
    tag += '-';
    tag += encoding_name(encoding);
  }
  tag += '"';
  return tag;
}

}  // namespace

Encoding choose_encoding(std::string_view accept_encoding) {
  // q-values per coding; -1: not named.
  double br = -1, gzip = -1, any = -1;
  std::string_view rest = accept_encoding;
  while (!rest.empty()) {
    size_t comma = std::min(rest.find(','), rest.size());
    std::string_view item = rest.substr(0, comma);
    rest.remove_prefix(std::min(rest.size(), comma + 1));
    size_t semi = item.find(';');
    std::string coding = lower(trim(item.substr(0, semi)));
    double q = 1;
    if (semi != std::string_view::npos) {
      std::string_view param = trim(item.substr(semi + 1));
      if (param.size() > 2 && (param[0] == 'q' || param[0] == 'Q') && param[1] == '=') {
        std::string value(param.substr(2));
        // "0", "0.0", "0.000": refused; anything else is taken (how much is not weighed).
        q = value.find_first_not_of("0.") == std::string::npos ? 0 : 1;
      }
    }
    if (coding == "br") br = q;
    if (coding == "gzip" || coding == "x-gzip") gzip = q;
    if (coding == "*") any = q;
  }
  if (br < 0) br = any;
  if (gzip < 0) gzip = any;
  if (br > 0) return Encoding::br;
  if (gzip > 0) return Encoding::gzip;
  return Encoding::identity;
}

std::string_view encoding_name(Encoding encoding) {
  switch (encoding) {
    case Encoding::br:
      return "br";
    case Encoding::gzip:
      return "gzip";
    default:
      return "";
  }
}

bool compressible(const fs::path& file) {
  const std::string ext = lower(file.extension().string());
  return ext == ".wasm" || ext == ".js" || ext == ".mjs" || ext == ".html" || ext == ".css";
}

std::string gzip_bytes(std::string_view data) {
  z_stream z{};
  // windowBits 15 + 16: a gzip header and trailer, not zlib's.
  if (deflateInit2(&z, 9, Z_DEFLATED, 15 + 16, 9, Z_DEFAULT_STRATEGY) != Z_OK)
    throw Error("gzip: deflateInit2 failed");
  std::string out(deflateBound(&z, uLong(data.size())), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = uInt(data.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  int rc = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  if (rc != Z_STREAM_END) throw Error("gzip: deflate did not finish");
  return out;
}

std::string brotli_bytes(std::string_view data) {
  size_t size = BrotliEncoderMaxCompressedSize(data.size());
  if (size == 0) size = data.size() + 1024;
  std::string out(size, '\0');
  // Quality 9: the 1.9 MB wasm compresses in a fraction of a second, against several seconds
  // at 11, for a few percent more bytes.
  if (!BrotliEncoderCompress(9, BROTLI_DEFAULT_WINDOW, BROTLI_MODE_GENERIC, data.size(),
                             reinterpret_cast<const uint8_t*>(data.data()), &size,
                             reinterpret_cast<uint8_t*>(out.data())))
    throw Error("brotli: compression failed");
  out.resize(size);
  return out;
}

std::optional<FileVersion> CompressedFiles::get(const fs::path& file, Encoding encoding) {
  std::error_code ec;
  const auto time = fs::last_write_time(file, ec);
  const uintmax_t size = ec ? 0 : fs::file_size(file, ec);
  if (ec) return std::nullopt;
  const std::string key = file.string();
  auto it = files_.find(key);
  if (it != files_.end() && (it->second.time != time || it->second.size != size)) {
    held_ -= it->second.bytes;  // the file changed: its versions go
    files_.erase(it);
    it = files_.end();
  }
  if (it == files_.end()) {
    // The file and, at worst, two versions as big as it must fit.
    if (held_ + 3 * size > max_bytes_) return std::nullopt;
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in && !in.eof()) return std::nullopt;
    Entry entry;
    entry.time = time;
    entry.size = size;
    entry.tag = stem_of(size, time);
    entry.versions[0] = std::make_shared<const std::string>(text.str());
    entry.bytes = entry.versions[0]->size();
    held_ += entry.bytes;
    it = files_.emplace(key, std::move(entry)).first;
  }
  Entry& entry = it->second;
  auto& version = entry.versions[static_cast<int>(encoding)];
  if (!version) {
    const std::string& plain = *entry.versions[0];
    version = std::make_shared<const std::string>(encoding == Encoding::br ? brotli_bytes(plain)
                                                                           : gzip_bytes(plain));
    entry.bytes += version->size();
    held_ += version->size();
  }
  return FileVersion{version, etag_of(entry.tag, encoding)};
}

std::string disk_etag(const fs::path& file) {
  std::error_code ec;
  const auto time = fs::last_write_time(file, ec);
  const uintmax_t size = ec ? 0 : fs::file_size(file, ec);
  return ec ? std::string() : etag_of(stem_of(size, time), Encoding::identity);
}

bool etag_matches(std::string_view if_none_match, std::string_view etag) {
  std::string_view rest = if_none_match;
  while (!rest.empty()) {
    size_t comma = std::min(rest.find(','), rest.size());
    std::string_view item = trim(rest.substr(0, comma));
    rest.remove_prefix(std::min(rest.size(), comma + 1));
    if (item.starts_with("W/")) item.remove_prefix(2);  // a weak comparison, as for GET
    if (item == "*" || (!etag.empty() && item == etag)) return true;
  }
  return false;
}

}  // namespace sx3d::muse

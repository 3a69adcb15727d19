#include "base/io.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <new>
#include <sstream>

#include "base/error.h"

#ifndef __EMSCRIPTEN__
#include <zlib.h>

#include <atomic>
#include <system_error>
#include <thread>
#include <vector>
#endif

namespace sx3d {

bool is_gzip(std::string_view bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

std::string byte_size_text(size_t bytes) {
  if (bytes < 1024) return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
  const char* units[] = {"KiB", "MiB", "GiB", "TiB"};
  int u = 0;
  double v = static_cast<double>(bytes) / 1024;
  while (u < 3 && v >= 1024) v /= 1024, ++u;
  char buf[32];
  if (v == static_cast<double>(static_cast<uint64_t>(v)))
    std::snprintf(buf, sizeof buf, "%llu %s", static_cast<unsigned long long>(v), units[u]);
  else
    std::snprintf(buf, sizeof buf, "%.1f %s", v, units[u]);
  return buf;
}

#ifndef __EMSCRIPTEN__
std::string gunzip(std::string_view bytes, const std::string& name_for_errors,
                   const InputLimits& limits) {
  // The most it may inflate to: the size limit, and the ratio limit past its floor.
  size_t limit = limits.max_bytes;
  bool by_ratio = false;
  if (limits.max_ratio > 0) {
    double r = limits.max_ratio * static_cast<double>(bytes.size());
    size_t ratio_limit = std::max(limits.ratio_floor, r < 1e18 ? static_cast<size_t>(r) : SIZE_MAX);
    if (ratio_limit < limit) limit = ratio_limit, by_ratio = true;
  }
  std::string out;
  // Room for what the trailer says a lone member inflates to (ISIZE, the size modulo 2^32;
  // only a hint: more members may follow, or it may lie), then doubled up to the limit and
  // never past it: less than twice the limit is held while growing (the old buffer and the
  // new).
  size_t hint = bytes.size() * 4 + 4096;
  if (bytes.size() >= 18) {
    const unsigned char* t =
        reinterpret_cast<const unsigned char*>(bytes.data() + bytes.size() - 4);
    size_t isize = t[0] | size_t{t[1]} << 8 | size_t{t[2]} << 16 | size_t{t[3]} << 24;
    if (isize > 0) hint = isize;
  }
  out.reserve(std::min(limit, hint));
  z_stream zs{};
  // 16 + MAX_WBITS: expect a gzip header; members are restarted below.
  if (inflateInit2(&zs, 16 + MAX_WBITS) != Z_OK) throw Error("zlib: cannot initialise");
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  zs.avail_in = static_cast<uInt>(std::min<size_t>(bytes.size(), UINT32_MAX));
  size_t fed = zs.avail_in;
  char buffer[1 << 16];
  for (;;) {
    if (zs.avail_in == 0 && fed < bytes.size()) {
      size_t more = std::min<size_t>(bytes.size() - fed, UINT32_MAX);
      zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data() + fed));
      zs.avail_in = static_cast<uInt>(more);
      fed += more;
    }
    zs.next_out = reinterpret_cast<Bytef*>(buffer);
    zs.avail_out = sizeof buffer;
    int rc = inflate(&zs, Z_NO_FLUSH);
    size_t got = sizeof buffer - zs.avail_out;
    if (out.size() + got > limit) {
      inflateEnd(&zs);
      std::string what = by_ratio
                             ? std::to_string(static_cast<long long>(limits.max_ratio)) +
                                   " times its compressed size of " + byte_size_text(bytes.size()) +
                                   " (" + byte_size_text(limit) + ")"
                             : "the input limit of " + byte_size_text(limit);
      throw Error(name_for_errors + ": gzip data inflates to more than " + what +
                  "; refused before reading it all (a larger limit can be given: shaderx3d " +
                  (by_ratio ? "--max-ratio" : "--max-input") + ")");
    }
    if (out.capacity() < out.size() + got) {
      // A fresh string takes exactly the capacity asked for (reserve on a full one would at
      // least double it, past the limit).
      std::string bigger;
      bigger.reserve(std::min(limit, std::max(out.capacity() * 2, out.size() + got)));
      bigger.append(out);
      out.swap(bigger);
    }
    out.append(buffer, got);
    if (rc == Z_STREAM_END) {
      if (zs.avail_in == 0 && fed == bytes.size()) break;
      inflateReset(&zs);  // concatenated gzip members
      continue;
    }
    if (rc != Z_OK) {
      inflateEnd(&zs);
      throw Error(name_for_errors + ": corrupt gzip data (" + (zs.msg ? zs.msg : "truncated") +
                  ")");
    }
    if (zs.avail_in == 0 && fed == bytes.size() && zs.avail_out != 0) {
      inflateEnd(&zs);
      throw Error(name_for_errors + ": gzip data ends early");
    }
  }
  inflateEnd(&zs);
  return out;
}

namespace {

// The input is deflated in pieces of this size, each on whichever thread is free (pigz's way):
// a million-atom scene is about 100 MB of text, which one thread deflates in over ten seconds.
constexpr size_t kGzipPiece = size_t{1} << 20;
// Each piece starts with the 32 KiB before it as its dictionary, so it compresses as well as
// one stream would.
constexpr size_t kDeflateWindow = size_t{1} << 15;

struct DeflatedPiece {
  std::string bytes;
  uLong crc = 0;      // of the piece's input
  size_t length = 0;  // of the piece's input, for crc32_combine
  bool failed = false;
};

// Raw deflate of one piece. Every piece but the last ends with a sync flush, which closes
// its blocks on a byte boundary without marking the stream's end: the pieces concatenate
// into one valid deflate stream (one gzip member, which every reader takes).
DeflatedPiece deflate_piece(std::string_view all, size_t begin, size_t end) {
  DeflatedPiece out;
  z_stream zs{};
  if (deflateInit2(&zs, Z_DEFAULT_COMPRESSION, Z_DEFLATED, -MAX_WBITS, 8, Z_DEFAULT_STRATEGY) !=
      Z_OK) {
    out.failed = true;
    return out;
  }
  if (begin > 0) {
    size_t from = begin > kDeflateWindow ? begin - kDeflateWindow : 0;
    deflateSetDictionary(&zs, reinterpret_cast<const Bytef*>(all.data() + from),
                         static_cast<uInt>(begin - from));
  }
  const bool last = end == all.size();
  out.bytes.resize(deflateBound(&zs, static_cast<uLong>(end - begin)) + 16);
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(all.data() + begin));
  zs.avail_in = static_cast<uInt>(end - begin);
  zs.next_out = reinterpret_cast<Bytef*>(out.bytes.data());
  zs.avail_out = static_cast<uInt>(out.bytes.size());
  for (;;) {
    int rc = deflate(&zs, last ? Z_FINISH : Z_SYNC_FLUSH);
    if (rc == Z_STREAM_ERROR) out.failed = true;
    // Done once a call leaves room: everything is in and flushed (or the stream ended).
    if (out.failed || rc == Z_STREAM_END || (!last && zs.avail_out != 0)) break;
    size_t used = out.bytes.size() - zs.avail_out;
    out.bytes.resize(out.bytes.size() * 2);
    zs.next_out = reinterpret_cast<Bytef*>(out.bytes.data() + used);
    zs.avail_out = static_cast<uInt>(out.bytes.size() - used);
  }
  out.bytes.resize(out.bytes.size() - zs.avail_out);
  deflateEnd(&zs);
  out.crc =
      crc32(0L, reinterpret_cast<const Bytef*>(all.data() + begin), static_cast<uInt>(end - begin));
  out.length = end - begin;
  return out;
}

void put_le32(std::string& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

}  // namespace

std::string gzip(std::string_view bytes) {
  const size_t pieces = std::max<size_t>(1, (bytes.size() + kGzipPiece - 1) / kGzipPiece);
  std::vector<DeflatedPiece> done(pieces);
  std::atomic<size_t> next{0};
  // Nothing may escape a helper thread (that would end the process): a failure is noted.
  auto work = [&] {
    for (size_t i; (i = next.fetch_add(1)) < pieces;) {
      try {
        done[i] =
            deflate_piece(bytes, i * kGzipPiece, std::min(bytes.size(), (i + 1) * kGzipPiece));
      } catch (...) {
        done[i].failed = true;
      }
    }
  };
  size_t helpers = std::min<size_t>(pieces, std::max(1u, std::thread::hardware_concurrency())) - 1;
  std::vector<std::thread> threads;
  try {
    for (size_t t = 0; t < helpers; ++t) threads.emplace_back(work);
  } catch (const std::system_error&) {
    // No more threads to be had: those started and this one do the rest.
  }
  work();
  for (std::thread& t : threads) t.join();

  // Header: deflate, no name, no time stamp, "unix".
  std::string out("\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\x03", 10);
  uLong crc = crc32(0L, nullptr, 0);
  size_t total = out.size() + 8;
  for (const DeflatedPiece& p : done) total += p.bytes.size();
  out.reserve(total);
  for (size_t i = 0; i < pieces; ++i) {
    if (done[i].failed) throw Error("zlib: deflate failed");
    out += done[i].bytes;
    crc = crc32_combine(crc, done[i].crc, static_cast<z_off_t>(done[i].length));
  }
  put_le32(out, static_cast<uint32_t>(crc));
  put_le32(out, static_cast<uint32_t>(bytes.size()));  // ISIZE is the length modulo 2^32
  return out;
}
#else
std::string gunzip(std::string_view, const std::string& name_for_errors, const InputLimits&) {
  throw Error(name_for_errors + ": gzip input must be inflated before it reaches the wasm core");
}
std::string gzip(std::string_view) {
  throw Error("gzip output is compressed by the page (CompressionStream), not the wasm core");
}
#endif

std::string read_input(const std::string& path, const InputLimits& limits) {
  auto too_big = [&](const std::string& size) {
    return Error(path + ": the input is " + size + ", over the input limit of " +
                 byte_size_text(limits.max_bytes) +
                 " (a larger limit can be given: shaderx3d --max-input)");
  };
  std::string bytes;
  if (path == "-") {
    char buffer[1 << 16];
    while (std::cin.read(buffer, sizeof buffer) || std::cin.gcount() > 0) {
      size_t n = static_cast<size_t>(std::cin.gcount());
      if (bytes.size() + n > limits.max_bytes) throw too_big("more than that");
      bytes.append(buffer, n);
    }
  } else {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot open for reading");
    in.seekg(0, std::ios::end);
    auto size = in.tellg();
    if (size < 0) throw Error(path + ": cannot read (not a regular file?)");
    if (static_cast<unsigned long long>(size) > limits.max_bytes)
      throw too_big(byte_size_text(static_cast<size_t>(size)));
    try {
      bytes.resize(static_cast<size_t>(size));
    } catch (const std::bad_alloc&) {
      throw Error(path + ": not enough memory to read its " +
                  byte_size_text(static_cast<size_t>(size)));
    }
    in.seekg(0);
    in.read(bytes.data(), size);
    if (!in) throw Error(path + ": read failed");
  }
  if (is_gzip(bytes)) {
    try {
      return gunzip(bytes, path, limits);
    } catch (const std::bad_alloc&) {
      throw Error(path + ": not enough memory to inflate its " + byte_size_text(bytes.size()) +
                  " of gzip data");
    }
  }
  return bytes;
}

namespace {

std::string file_name_lower(const std::string& path) {
  std::string name = path.substr(path.find_last_of('/') + 1);
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return name;
}

}  // namespace

bool name_says_gzip(const std::string& path) {
  return input_name_lower(path) != file_name_lower(path);  // a compressed name it undid
}

void write_output(const std::string& path, std::string_view bytes) {
  if (path == "-") {
    std::cout.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::cout.flush();
    if (!std::cout) throw Error("cannot write to standard output");
    return;
  }
  std::string compressed;
  if (name_says_gzip(path)) {
    compressed = gzip(bytes);
    bytes = compressed;
  }
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(path + ": cannot open for writing");
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw Error(path + ": write failed");
}

std::string input_name_lower(const std::string& path) {
  std::string name = file_name_lower(path);
  if (name.size() > 3 && name.ends_with(".gz")) name.resize(name.size() - 3);
  // X3D's and VRML's compressed names.
  for (auto [compressed, plain] :
       {std::pair{".x3dz", ".x3d"}, {".x3dvz", ".x3dv"}, {".wrz", ".wrl"}})
    if (name.size() > std::strlen(compressed) && name.ends_with(compressed))
      return name.replace(name.size() - std::strlen(compressed), std::string::npos, plain);
  return name;
}

}  // namespace sx3d

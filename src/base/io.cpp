#include "base/io.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "base/error.h"

#ifndef __EMSCRIPTEN__
#include <zlib.h>
#endif

namespace sx3d {

bool is_gzip(std::string_view bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

#ifndef __EMSCRIPTEN__
std::string gunzip(std::string_view bytes, const std::string& name_for_errors) {
  std::string out;
  out.reserve(bytes.size() * 4);
  z_stream zs{};
  // 16 + MAX_WBITS: expect a gzip header; members are restarted below.
  if (inflateInit2(&zs, 16 + MAX_WBITS) != Z_OK) throw Error("zlib: cannot initialise");
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  zs.avail_in = static_cast<uInt>(bytes.size());
  char buffer[1 << 16];
  for (;;) {
    zs.next_out = reinterpret_cast<Bytef*>(buffer);
    zs.avail_out = sizeof buffer;
    int rc = inflate(&zs, Z_NO_FLUSH);
    out.append(buffer, sizeof buffer - zs.avail_out);
    if (rc == Z_STREAM_END) {
      if (zs.avail_in == 0) break;
      inflateReset(&zs);  // concatenated gzip members
      continue;
    }
    if (rc != Z_OK) {
      inflateEnd(&zs);
      throw Error(name_for_errors + ": corrupt gzip data (" + (zs.msg ? zs.msg : "truncated") +
                  ")");
    }
    if (zs.avail_in == 0 && zs.avail_out != 0) {
      inflateEnd(&zs);
      throw Error(name_for_errors + ": gzip data ends early");
    }
  }
  inflateEnd(&zs);
  return out;
}
#else
std::string gunzip(std::string_view, const std::string& name_for_errors) {
  throw Error(name_for_errors + ": gzip input must be inflated before it reaches the wasm core");
}
#endif

std::string read_input(const std::string& path) {
  std::string bytes;
  if (path == "-") {
    std::ostringstream ss;
    ss << std::cin.rdbuf();
    bytes = std::move(ss).str();
  } else {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot open for reading");
    in.seekg(0, std::ios::end);
    auto size = in.tellg();
    if (size < 0) throw Error(path + ": cannot read (not a regular file?)");
    bytes.resize(static_cast<size_t>(size));
    in.seekg(0);
    in.read(bytes.data(), size);
    if (!in) throw Error(path + ": read failed");
  }
  if (is_gzip(bytes)) return gunzip(bytes, path);
  return bytes;
}

void write_output(const std::string& path, std::string_view bytes) {
  if (path == "-") {
    std::cout.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::cout.flush();
    if (!std::cout) throw Error("cannot write to standard output");
    return;
  }
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(path + ": cannot open for writing");
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw Error(path + ": write failed");
}

std::string input_name_lower(const std::string& path) {
  std::string name = path.substr(path.find_last_of('/') + 1);
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (name.size() > 3 && name.ends_with(".gz")) name.resize(name.size() - 3);
  return name;
}

}  // namespace sx3d

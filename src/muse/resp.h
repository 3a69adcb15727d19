// RESP (the Redis protocol, version 2): commands out, replies in. Pure functions, so the parser
// of what a Redis server sends is tested and fuzzed without a socket. A reply is untrusted
// input like any other: its sizes, item counts and nesting are bounded before anything is
// allocated for them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace sx3d::muse {

struct RespValue {
  enum class Kind { simple, error, integer, bulk, nil, array };
  Kind kind = Kind::nil;
  std::string text;  // simple, error, bulk
  int64_t integer = 0;
  std::vector<RespValue> items;  // array
  bool is_nil() const { return kind == Kind::nil; }
};

struct RespLimits {
  size_t max_bulk_bytes = size_t(512) << 20;  // Redis's own proto-max-bulk-len
  size_t max_items = size_t(1) << 20;         // in one array
  size_t max_depth = 8;                       // arrays in arrays
};

struct RespParse {
  enum class Status { done, more, bad };
  Status status = Status::more;
  size_t used = 0;  // done: the bytes of the reply
  // more: the buffer must hold at least this many bytes before parsing again helps
  size_t need = 0;
  RespValue value;
  std::string error;  // bad: what was wrong, and at which byte
};

// Parses the reply at the front of `data`.
RespParse parse_resp(std::string_view data, const RespLimits& limits = {});

// A command as RESP: an array of bulk strings.
std::string resp_command(const std::vector<std::string_view>& args);

}  // namespace sx3d::muse

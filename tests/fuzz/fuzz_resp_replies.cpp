// libFuzzer target: what a Redis server sends (src/muse/resp.h), under small bounds. The
// parser must answer done, more or bad in bounded time and memory, never crash; a reply it
// takes is taken the same from exactly its bytes; every shorter prefix of it asks for more,
// and never for more bytes than the reply has.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "muse/resp.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sx3d::muse;
  RespLimits limits;
  limits.max_bulk_bytes = 4096;
  limits.max_items = 64;
  limits.max_depth = 4;
  std::string_view input(reinterpret_cast<const char*>(data), size);
  RespParse whole = parse_resp(input, limits);
  if (whole.status == RespParse::Status::bad && whole.error.empty()) std::abort();
  if (whole.status == RespParse::Status::more && whole.need <= size) std::abort();
  if (whole.status != RespParse::Status::done) return 0;
  if (whole.used == 0 || whole.used > size) std::abort();
  RespParse exact = parse_resp(input.substr(0, whole.used), limits);
  if (exact.status != RespParse::Status::done || exact.used != whole.used) std::abort();
  for (size_t cut : {size_t(0), whole.used / 3, whole.used / 2, whole.used - 1}) {
    RespParse part = parse_resp(input.substr(0, cut), limits);
    if (part.status != RespParse::Status::more || part.need <= cut || part.need > whole.used)
      std::abort();
  }
  return 0;
}

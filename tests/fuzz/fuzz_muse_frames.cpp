// libFuzzer target: a stream of MUSE frames into one room. The input is split at 0xff bytes
// into frames; a frame's first byte says text (even) or binary (odd). The room must refuse or
// keep each frame, never crash, and its snapshot must hold only frames it accepted.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

#include "muse/room.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sx3d::muse::Room room;
  sx3d::muse::RoomLimits limits;
  limits.max_text_bytes = 256;
  limits.max_molecule_bytes = 1024;
  limits.max_edit_log_bytes = 512;
  size_t accepted = 0;
  size_t start = 0;
  for (size_t i = 0; i <= size; ++i) {
    if (i < size && data[i] != 0xff) continue;
    if (i > start) {
      bool binary = data[start] & 1;
      auto frame = std::make_shared<const std::string>(
          reinterpret_cast<const char*>(data) + start + 1, i - start - 1);
      if (sx3d::muse::accept_frame(room, {binary, frame}, limits).empty()) ++accepted;
    }
    start = i + 1;
  }
  if (sx3d::muse::snapshot(room).size() > accepted) std::abort();
  return 0;
}

// libFuzzer target: what members do to a MUSE hub. The input is split at 0xff bytes into
// steps; a step's first byte says what and who (four members, each with a queue that stalls
// when told), the rest is the frame or the join query:
//   byte % 8: 0-3 a frame (binary when odd) from member (byte / 8) % 4 (a text frame whose
//   key is "pointer" or "camera" goes as an ephemeral frame, as the session sends it), 4 that
//   member joins with the rest as its query (invite, epoch, since, client, name, color), 5 it
//   leaves, 6 its queue fills
//   after (rest size % 4) more frames, 7 time passes (rooms linger, then go).
// Text frames are made ASCII (the WebSocket lets only UTF-8 through). The hub must refuse or
// relay each, never crash; a stalled member is dropped once and offered nothing after; the
// compact snapshot of the frames' room is the JSON of the full one; once everyone has left and
// the rooms are gone, the hub holds no bytes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "muse/hub.h"
#include "muse/muse_session.h"
#include "muse/presence.h"
#include "muse/room.h"

namespace {

using namespace sx3d::muse;

struct Fake : Member {
  size_t cap = SIZE_MAX, got = 0;
  bool dropped_once = false;
  bool offer(const RoomMessage&) override {
    if (dropped_once) std::abort();  // offered a frame after the hub dropped it
    if (got >= cap) return false;
    ++got;
    return true;
  }
  void dropped(std::string_view) override {
    if (dropped_once) std::abort();
    dropped_once = true;
  }
};

void check_compact(const Room& room) {
  std::vector<RoomMessage> full = snapshot(room), compact = compact_snapshot(room);
  size_t first = room.molecule ? 1 : 0;
  if (compact.size() != first + 1 || compact.back().binary) std::abort();
  const std::string& state = *compact.back().data;
  if (state.rfind("state\n", 0) != 0) std::abort();
  auto parsed = nlohmann::json::parse(state.substr(6));
  if (!parsed.is_array() || parsed.size() != full.size() - first) std::abort();
  for (size_t i = 0; i < parsed.size(); ++i)
    if (parsed[i].get<std::string>() != *full[first + i].data) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  HubLimits limits;
  limits.room.max_text_bytes = 256;
  limits.room.max_molecule_bytes = 1024;
  limits.room.max_edit_log_bytes = 512;
  limits.room.max_room_bytes = 2048;
  limits.room.max_keys = 8;
  limits.max_server_bytes = 3000;
  limits.resume_frames = 4;
  limits.linger = std::chrono::seconds(10);
  limits.public_rooms = size > 0 && (data[0] & 0x80);
  Hub hub(limits);
  Room mirror;  // what the room "r" would hold, to check its snapshots
  std::vector<std::shared_ptr<Fake>> members(4);
  std::vector<bool> in(4, false);
  auto now = Clock::now();
  size_t start = 0;
  for (size_t i = 0; i <= size; ++i) {
    if (i < size && data[i] != 0xff) continue;
    if (i > start) {
      const uint8_t op = data[start];
      const size_t who = (op / 8) % 4;
      std::string rest(reinterpret_cast<const char*>(data) + start + 1, i - start - 1);
      auto& member = members[who];
      switch (op % 8) {
        case 4:
          if (!in[who]) {
            member = std::make_shared<Fake>();
            JoinRequest request = join_request_of("/muse/r?" + rest);
            in[who] = hub.join("r", member, request, now).empty();
          }
          break;
        case 5:
          if (in[who]) hub.leave("r", member.get(), now);
          in[who] = false;
          break;
        case 6:
          if (member) member->cap = member->got + rest.size() % 4;
          break;
        case 7:
          now += std::chrono::seconds(1 + rest.size());
          hub.sweep(now);
          break;
        default: {
          bool binary = op & 1;
          if (!binary)
            for (char& c : rest) c = static_cast<char>(c & 0x7f);
          RoomMessage message{binary, std::make_shared<const std::string>(rest)};
          if (!binary && is_ephemeral_key(std::string_view(rest).substr(0, rest.find('\n')))) {
            if (in[who]) hub.relay_ephemeral("r", member.get(), message);
          } else if (in[who] && hub.relay("r", member.get(), message, now).empty()) {
            // The hub took it: so does a room with the same bounds and no server bound.
            if (!accept_frame(mirror, message, limits.room).empty()) std::abort();
            check_compact(mirror);
          }
        }
      }
      for (size_t m = 0; m < 4; ++m)
        if (members[m] && members[m]->dropped_once) in[m] = false;
      if (hub.room_count() == 0) mirror = Room{};  // the room went: a new one starts empty
    }
    start = i + 1;
  }
  for (size_t m = 0; m < 4; ++m)
    if (in[m]) hub.leave("r", members[m].get(), now);
  hub.sweep(now + std::chrono::hours(1));
  if (hub.room_count() != 0 || hub.held_bytes() != 0) std::abort();
  return 0;
}

// The MUSE hub: every room of one server, who is in it, and how a frame reaches them. No
// sockets: a member is anything that can take a frame (the WebSocket session of
// muse_session.cpp, or a test's fake), so the rules of joining, relaying, numbering, resuming
// and dropping stalled members are tested on their own. Everything runs on the server's one
// I/O thread. The protocol is in src/muse/README.md.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "muse/room.h"

namespace sx3d::muse {

using Clock = std::chrono::steady_clock;

struct HubLimits {
  RoomLimits room;
  size_t max_server_bytes = size_t(1) << 30;  // what all rooms together hold
  // A member whose unsent frames pass either bound (a stalled tab) is dropped.
  size_t max_queued_frames = 16384;
  size_t max_queued_bytes = size_t(512) << 20;  // per connection
  double frames_per_second = 100;               // per member (a token bucket) ...
  double frame_burst = 200;                     // ... holding at most this many
  // What a member coming back may be sent instead of a whole snapshot.
  size_t resume_frames = 1024;
  size_t resume_bytes = size_t(4) << 20;
  // An empty room is kept this long, for its members to come back (0: forgotten at once).
  std::chrono::milliseconds linger = std::chrono::seconds(120);
  bool public_rooms = false;  // true: no invite needed (a classroom)
};

// Someone in a room, as the hub sees them.
class Member {
 public:
  virtual ~Member() = default;
  // Queues a frame for this member. False when the member is stalled (its queue is full): the
  // frame was not taken, and the hub drops the member once it has walked the room.
  virtual bool offer(const RoomMessage& message) = 0;
  // The hub took this member out of its room: it says `why` (an error frame) and closes.
  // Must not call back into the hub.
  virtual void dropped(std::string_view why) = 0;
};

// What a page says when it joins (the query of ws://HOST/muse/NAME?...).
struct JoinRequest {
  std::string invite;             // the room's invite token, from the invite link
  std::string epoch;              // the room instance the page was in before, and ...
  std::optional<uint64_t> since;  // ... the number of the last change it has
  std::string client;             // the page's own id: its changes come back as acks
};

// Tokens and ids: `bytes` from the operating system's CSPRNG, as lowercase hex.
std::string random_hex(size_t bytes);
// Whether a and b are equal, in a time that does not depend on where they differ.
bool same_token(std::string_view a, std::string_view b);
// An invite token as the hub makes them: 32 hex digits (128 bits).
bool valid_invite(std::string_view token);

class Hub {
 public:
  explicit Hub(HubLimits limits = {}) : limits_(limits) {}
  const HubLimits& limits() const { return limits_; }

  // Puts `member` into room `name` (which must be a valid room name), creating the room when
  // there is none, and sends it the room's state: either the changes since request.since (when
  // it was in this room instance and is not too far behind) or one compact snapshot, then a
  // "welcome" frame, then "members" to everyone. Returns "" when it is in, else why not (the
  // member was not added and got nothing).
  std::string join(const std::string& name, const std::shared_ptr<Member>& member,
                   const JoinRequest& request, Clock::time_point now = Clock::now());
  // Takes `member` out of its room (nothing when it is in none); the others get "members".
  void leave(const std::string& name, const Member* member, Clock::time_point now = Clock::now());
  // A frame `sender` sent to its room: checks it, numbers it, passes it to every other member
  // and acknowledges it to the sender. Returns "" or why it was refused (no one got it).
  std::string relay(const std::string& name, const Member* sender, const RoomMessage& message,
                    Clock::time_point now = Clock::now());
  // Forgets the empty rooms that have lingered long enough.
  void sweep(Clock::time_point now = Clock::now());

  // Bytes of messages being read, which count against the server's bound too: false (nothing
  // taken) when `bytes` more would pass it.
  bool take_reading(size_t bytes);
  void release_reading(size_t bytes) { reading_bytes_ -= bytes; }

  size_t held_bytes() const { return held_bytes_; }
  size_t room_count() const { return rooms_.size(); }
  // The number of members in `name` (0 when there is no such room), for tests.
  size_t member_count(const std::string& name) const;
  uint64_t last_change(const std::string& name) const;

 private:
  struct Change {
    uint64_t seq;
    std::string client;
    RoomMessage message;
  };
  struct Seat {
    std::shared_ptr<Member> member;
    std::string client;
  };
  struct Entry {
    Room room;
    std::vector<Seat> members;
    std::string invite;  // "" in a public room
    std::string epoch;
    uint64_t seq = 0;           // the number of the last change
    std::deque<Change> recent;  // the last changes, for members coming back
    size_t recent_bytes = 0;
    Clock::time_point empty_since;
  };

  // Offers `message` to every member but `except`, which is offered `to_except` (when given).
  // The walk does not change the member list; members that are stalled are taken out after
  // it and the others told the new count, again until no one else stalls.
  void deliver(Entry& room, const RoomMessage& message, const Member* except,
               const RoomMessage* to_except);
  void announce_members(Entry& room);
  void forget_if_empty(const std::string& name, Clock::time_point now);

  HubLimits limits_;
  std::unordered_map<std::string, Entry> rooms_;
  size_t held_bytes_ = 0;
  size_t reading_bytes_ = 0;
};

}  // namespace sx3d::muse

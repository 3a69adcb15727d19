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
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "muse/presence.h"
#include "muse/room.h"
#include "muse/shared_store.h"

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
  // Ephemeral frames (pointers, the presenter's camera) of a member, a second and at once;
  // past it they are dropped (the next one says the same, newer).
  double ephemeral_per_second = 30;
  double ephemeral_burst = 60;
  // Members one server lists for a room, as other servers read it from a shared store.
  size_t max_members = 4096;
  // What a member coming back may be sent instead of a whole snapshot.
  size_t resume_frames = 1024;
  size_t resume_bytes = size_t(4) << 20;
  // An empty room is kept this long, for its members to come back (0: forgotten at once).
  std::chrono::milliseconds linger = std::chrono::seconds(120);
  bool public_rooms = false;  // true: no invite needed (a classroom)
  // Shared rooms: the server that wrote every this-many-th change (and every molecule) leaves
  // a checkpoint of the room in the store, so that a server opening it reads at most this
  // many changes after it.
  uint64_t checkpoint_every = 256;
};

// Someone in a room, as the hub sees them.
class Member {
 public:
  virtual ~Member() = default;
  // Queues a frame for this member. False when the member is stalled (its queue is full): the
  // frame was not taken, and the hub drops the member once it has walked the room.
  virtual bool offer(const RoomMessage& message) = 0;
  // The hub took this member out of its room: it says `why` (an error frame) and closes.
  // Must not call back into the hub. Also how a join the hub finished later is refused.
  virtual void dropped(std::string_view why) = 0;
  // The member is in its room (it has the room's state): it may send frames now. In a room
  // shared through a store this may come after join() returned.
  virtual void admitted() {}
};

// What a page says when it joins (the query of ws://HOST/muse/NAME?...).
struct JoinRequest {
  std::string invite;             // the room's invite token, from the invite link
  std::string epoch;              // the room instance the page was in before, and ...
  std::optional<uint64_t> since;  // ... the number of the last change it has
  std::string client;             // the page's own id: its changes come back as acks
  // Who the page says its person is (presence.h); a page that gives a name gets "roster".
  std::string name, color;
  // The room's password: sets it when this join opens the room, else must match it.
  std::string password;
  std::string problem;  // what was wrong with the query, when something was: the join is refused
};

// Tokens and ids: `bytes` from the operating system's CSPRNG, as lowercase hex.
std::string random_hex(size_t bytes);
// Whether a and b are equal, in a time that does not depend on where they differ.
bool same_token(std::string_view a, std::string_view b);
// An invite token as the hub makes them: 32 hex digits (128 bits).
bool valid_invite(std::string_view token);
// What a room keeps of its password: "SALT:HASH", a fresh 64-bit salt in hex and the SHA-256
// of salt and password in base64. Not a slow hash: a room password keeps strangers out of a
// room for a while, it guards no account.
std::string password_record(std::string_view password);
// Whether `password` is the one `record` was made of (compared in constant time).
bool password_matches(std::string_view record, std::string_view password);
// A record as password_record() makes them (what comes from a shared store is checked).
bool valid_password_record(std::string_view record);
inline constexpr size_t kMaxPasswordBytes = 128;

class Hub {
 public:
  explicit Hub(HubLimits limits = {}) : limits_(limits), id_(random_hex(4)) {}
  const HubLimits& limits() const { return limits_; }
  // Rooms live in `store`, shared with other servers, from now on (null: in this process).
  // The store must outlive the hub's use of it; the hub sets its callbacks.
  void share_through(SharedStore* store);

  // Puts `member` into room `name` (which must be a valid room name), creating the room when
  // there is none, and sends it the room's state: either the changes since request.since (when
  // it was in this room instance and is not too far behind) or one compact snapshot, then a
  // "welcome" frame, then "members" to everyone. Returns "" when it is in, else why not (the
  // member was not added and got nothing). With a store, a room this server does not hold yet
  // is read from it first: join() returns "" and the member is admitted() or dropped() later.
  std::string join(const std::string& name, const std::shared_ptr<Member>& member,
                   const JoinRequest& request, Clock::time_point now = Clock::now());
  // Takes `member` out of its room (nothing when it is in none); the others get "members".
  void leave(const std::string& name, const Member* member, Clock::time_point now = Clock::now());
  // A frame `sender` sent to its room: checks it, numbers it, passes it to every other member
  // and acknowledges it to the sender. Returns "" or why it was refused (no one got it). With a
  // store, the frame is appended there and passed on once it comes back numbered; a refusal
  // behind frames still on their way is queued, so every answer keeps its frame's order.
  std::string relay(const std::string& name, const Member* sender, const RoomMessage& message,
                    Clock::time_point now = Clock::now());
  // An ephemeral frame ("pointer\nVALUE", "camera\nVALUE") `sender` sent: passed on at once to
  // every other member (on every server) as "KEY\nID\nVALUE", ID being the sender's, and
  // never kept, numbered or answered. Returns "" or why it was refused.
  std::string relay_ephemeral(const std::string& name, const Member* sender,
                              const RoomMessage& message);
  // Answers a frame of `member` with an error, after the answers still due to it. False when
  // it is in no room (the caller says it itself).
  bool refuse_frame(const std::string& name, const Member* member, std::string_view why);
  // Forgets the empty rooms that have lingered long enough (and keeps the shared rooms that
  // have members here alive in the store).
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
    uint64_t id = 0;
    Presence presence;
    bool roster = false;  // it gave a name: it is sent the roster
    // Shared rooms: answers due, in order: null for the ack of a frame on its way through the
    // store, else an error that must wait for it.
    std::deque<Frame> answers;
  };
  struct Waiting {
    std::shared_ptr<Member> member;
    JoinRequest request;
  };
  struct Entry {
    std::string name;
    Room room;
    std::vector<Seat> members;
    std::string invite;    // "" in a public room
    std::string password;  // "" or a password record (password_record()): salt and hash
    std::string epoch;
    uint64_t seq = 0;           // the number of the last change
    std::deque<Change> recent;  // the last changes, for members coming back
    size_t recent_bytes = 0;
    Clock::time_point empty_since;
    // Shared rooms: being read from the store (with who waits for it); reading its changes.
    bool loading = false;
    std::vector<Waiting> waiting;
    bool fetching = false, fetch_again = false;
    std::unordered_map<std::string, std::vector<Presence>> elsewhere;  // on other servers
  };
  using Rooms = std::unordered_map<std::string, Entry>;

  // Offers `message` to every member but `except`, which is offered `to_except` (when given).
  // The walk does not change the member list; members that are stalled are taken out after
  // it and the others told the new count, again until no one else stalls.
  void deliver(Entry& room, const RoomMessage& message, const Member* except,
               const RoomMessage* to_except);
  // Offers each member what `pick` chooses for it (null: nothing), then takes out those that
  // stalled and tells them. True when some were.
  bool offer_all(Entry& room, const std::function<const RoomMessage*(const Seat&)>& pick);
  std::vector<Presence> presences_here(const Entry& room) const;
  static size_t members_in(const Entry& room);  // here and on other servers
  void announce_members(Entry& room);
  // The member count changed here: the others hear it, and so does the store.
  void members_changed(Entry& room);
  void forget_if_empty(const std::string& name, Clock::time_point now);
  void forget(Rooms::iterator it);
  // Puts a member into a room whose state this server has.
  std::string admit(Rooms::iterator it, const std::shared_ptr<Member>& member,
                    const JoinRequest& request, bool created, Clock::time_point now);
  void remember(Entry& room, uint64_t seq, const std::string& client, const RoomMessage& message);
  // Shared rooms: the store's answers and announcements.
  void opened(const std::string& name, SharedRoomState&& state);
  void fetch(Entry& room);
  void fetched(const std::string& name, std::vector<SharedChange>&& changes, bool more);
  void take(Entry& room, const SharedChange& change);
  void lost(const std::string& why);
  void drop_all(Entry& room, const std::string& why);

  HubLimits limits_;
  std::string id_;  // this hub's part of member ids, when it shares no store
  SharedStore* store_ = nullptr;
  uint64_t next_seat_ = 1;
  Rooms rooms_;
  size_t held_bytes_ = 0;
  size_t reading_bytes_ = 0;
};

}  // namespace sx3d::muse

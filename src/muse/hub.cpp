#include "muse/hub.h"

#include <sys/random.h>

#include <algorithm>
#include <cerrno>
#include <stdexcept>

#include "muse/access.h"

namespace sx3d::muse {
namespace {

Frame text_frame(std::string text) {
  return std::make_shared<const std::string>(std::move(text));
}

size_t footprint(const Room& room, size_t recent_bytes) {
  return room.bytes() + recent_bytes;
}

}  // namespace

std::string random_hex(size_t bytes) {
  std::string raw(bytes, '\0');
  size_t got = 0;
  while (got < bytes) {
    ssize_t n = ::getrandom(raw.data() + got, bytes - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("getrandom failed: no random bytes for a token");
    got += size_t(n);
  }
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex;
  hex.reserve(bytes * 2);
  for (char c : raw) {
    auto u = static_cast<unsigned char>(c);
    hex += kHex[u >> 4];
    hex += kHex[u & 15];
  }
  return hex;
}

bool same_token(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;  // every token has the same length: it tells nothing
  unsigned char diff = 0;
  for (size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

bool valid_invite(std::string_view token) {
  return token.size() == 32 && std::all_of(token.begin(), token.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

std::string password_record(std::string_view password) {
  std::string salt = random_hex(8);
  std::string salted = salt;
  salted += '\n';
  salted += password;
  return salt + ":" + sha256_base64(salted);
}

bool valid_password_record(std::string_view record) {
  return record.size() == 16 + 1 + 44 && record[16] == ':' &&
         valid_invite(std::string(record.substr(0, 16)) + std::string(16, '0'));
}

bool password_matches(std::string_view record, std::string_view password) {
  if (!valid_password_record(record)) return false;
  std::string salted(record.substr(0, 16));
  salted += '\n';
  salted += password;
  return same_token(sha256_base64(salted), record.substr(17));
}

void Hub::share_through(SharedStore* store) {
  store_ = store;
  if (!store_) return;
  store_->on_change = [this](const std::string& name, uint64_t seq) {
    auto it = rooms_.find(name);
    if (it == rooms_.end() || it->second.loading || seq <= it->second.seq) return;
    fetch(it->second);
  };
  store_->on_members = [this](const std::string& name, const std::string& server,
                              std::vector<Presence>&& members) {
    auto it = rooms_.find(name);
    if (it == rooms_.end() || it->second.loading || server == store_->server_id()) return;
    Entry& room = it->second;
    if (members.empty())
      room.elsewhere.erase(server);
    else
      room.elsewhere[server] = std::move(members);
    announce_members(room);
  };
  store_->on_ephemeral = [this](const std::string& name, const std::string& server,
                                const std::string& frame) {
    auto it = rooms_.find(name);
    if (it == rooms_.end() || it->second.loading || server == store_->server_id()) return;
    const RoomMessage message{false, text_frame(frame)};
    if (offer_all(it->second, [&](const Seat&) { return &message; })) members_changed(it->second);
  };
  store_->on_lost = [this](const std::string& why) { lost(why); };
}

std::string Hub::join(const std::string& name, const std::shared_ptr<Member>& member,
                      const JoinRequest& request, Clock::time_point now) {
  if (!request.problem.empty()) return request.problem;
  auto it = rooms_.find(name);
  const bool created = it == rooms_.end();
  if (created) {
    Entry entry;
    entry.name = name;
    entry.epoch = random_hex(8);
    // A page coming back to a room this server no longer has (it restarted) brings the room's
    // invite with it: the room takes it, so the link the members shared stays good.
    if (!limits_.public_rooms)
      entry.invite = valid_invite(request.invite) ? request.invite : random_hex(16);
    // Whoever opens a room may give it a password; the room keeps only its record.
    if (!request.password.empty()) entry.password = password_record(request.password);
    it = rooms_.emplace(name, std::move(entry)).first;
    if (store_) {
      // The store may have the room already (from another server): it says its invite, epoch
      // and state, and the room here takes them before anyone is let in.
      Entry& room = it->second;
      room.loading = true;
      room.waiting.push_back({member, request});
      store_->open(name, room.invite, room.password, room.epoch,
                   [this, name](SharedRoomState&& state) { opened(name, std::move(state)); });
      return {};
    }
  } else if (it->second.loading) {
    it->second.waiting.push_back({member, request});
    return {};
  }
  return admit(it, member, request, created, now);
}

std::string Hub::admit(Rooms::iterator it, const std::shared_ptr<Member>& member,
                       const JoinRequest& request, bool created, Clock::time_point now) {
  const std::string name = it->first;
  Entry& room = it->second;
  // Whoever opens a room gets its invite (in "welcome"); everyone after brings it, and the
  // password when the room has one (the invite first: a wrong one says nothing of a password).
  if (!created && !room.invite.empty() && !same_token(request.invite, room.invite))
    return request.invite.empty()
               ? "room " + name +
                     " is private: join it with the invite link a member shares (it ends in "
                     "#invite=...)"
               : "the invite does not open room " + name +
                     ": ask a member for the room's invite link";
  if (!created && !room.password.empty() && !password_matches(room.password, request.password))
    return request.password.empty()
               ? "room " + name + " has a password: join it with the password its members know"
               : "the password does not open room " + name + ": ask its members for it";

  std::vector<RoomMessage> frames;
  const bool resumed = request.since && request.epoch == room.epoch && *request.since <= room.seq &&
                       (*request.since == room.seq ||
                        (!room.recent.empty() && room.recent.front().seq <= *request.since + 1));
  if (resumed) {
    for (const Change& change : room.recent) {
      if (change.seq <= *request.since) continue;
      if (!request.client.empty() && change.client == request.client)
        frames.push_back({false, text_frame("ack\n" + std::to_string(change.seq))});
      else
        frames.push_back(change.message);
    }
  } else {
    frames = compact_snapshot(room.room);
  }
  const uint64_t seat = next_seat_++;
  Presence presence{(store_ ? store_->server_id() : id_) + "-" + std::to_string(seat), request.name,
                    request.color};
  std::string welcome =
      "welcome\n{\"room\":\"" + name + "\",\"you\":\"" + presence.id + "\",\"invite\":";
  welcome += room.invite.empty() ? "null" : "\"" + room.invite + "\"";
  welcome += ",\"epoch\":\"" + room.epoch + "\",\"seq\":" + std::to_string(room.seq) +
             ",\"resumed\":" + (resumed ? "true" : "false") + "}";
  frames.push_back({false, text_frame(std::move(welcome))});
  for (const RoomMessage& frame : frames) {
    if (member->offer(frame)) continue;
    if (created && room.members.empty()) forget(it);
    return "the room's state is more than this connection may have queued (" +
           std::to_string(limits_.max_queued_frames) + " frames, " +
           std::to_string(limits_.max_queued_bytes >> 20) +
           " MiB); ask the server's operator to raise --max-connection-bytes";
  }
  Seat& added = room.members.emplace_back();
  added.member = member;
  added.client = request.client;
  added.id = seat;
  added.presence = std::move(presence);
  added.roster = !request.name.empty();
  member->admitted();
  members_changed(room);
  forget_if_empty(name, now);  // the newcomer may be the only one, and may have stalled
  return {};
}

void Hub::leave(const std::string& name, const Member* member, Clock::time_point now) {
  auto it = rooms_.find(name);
  if (it == rooms_.end()) return;
  Entry& room = it->second;
  std::erase_if(room.waiting, [&](const Waiting& w) { return w.member.get() == member; });
  if (std::erase_if(room.members, [&](const Seat& s) { return s.member.get() == member; }) == 0)
    return;
  members_changed(room);
  forget_if_empty(name, now);
}

std::string Hub::relay(const std::string& name, const Member* sender, const RoomMessage& message,
                       Clock::time_point now) {
  auto it = rooms_.find(name);
  if (it == rooms_.end()) return "you are in no room: reconnect";
  Entry& room = it->second;
  auto seat = std::find_if(room.members.begin(), room.members.end(),
                           [&](const Seat& s) { return s.member.get() == sender; });
  if (seat == room.members.end()) return "you are not in room " + name + ": reconnect";

  const size_t before = footprint(room.room, room.recent_bytes);
  const size_t others = held_bytes_ - before;
  const size_t room_cap = limits_.max_server_bytes > others + room.recent_bytes
                              ? limits_.max_server_bytes - others - room.recent_bytes
                              : 0;
  std::string why = check_frame(room.room, message, limits_.room, room_cap);
  if (!why.empty()) {
    if (seat->answers.empty()) return why;
    seat->answers.push_back(error_frame(why));
    return {};
  }
  if (store_) {
    // Numbered by the store, and passed on when it comes back (take()).
    seat->answers.push_back(nullptr);
    store_->append(name, seat->id, seat->client, message);
    return {};
  }
  const uint64_t seq = room.seq + 1;
  remember(room, seq, seat->client, message);

  const RoomMessage ack{false, text_frame("ack\n" + std::to_string(seq))};
  deliver(room, message, sender, &ack);
  forget_if_empty(name, now);
  return {};
}

bool Hub::refuse_frame(const std::string& name, const Member* member, std::string_view why) {
  auto it = rooms_.find(name);
  if (it == rooms_.end()) return false;
  Entry& room = it->second;
  auto seat = std::find_if(room.members.begin(), room.members.end(),
                           [&](const Seat& s) { return s.member.get() == member; });
  if (seat == room.members.end()) return false;
  if (seat->answers.empty()) {
    seat->member->offer({false, error_frame(why)});
  } else {
    seat->answers.push_back(error_frame(why));
  }
  return true;
}

// Records a change: the room takes it, members coming back will find it, and the server's
// count of what rooms hold follows.
void Hub::remember(Entry& room, uint64_t seq, const std::string& client,
                   const RoomMessage& message) {
  held_bytes_ -= footprint(room.room, room.recent_bytes);
  apply_frame(room.room, message);
  room.seq = seq;
  if (message.binary) {
    // A change before a new molecule is of no use to anyone coming back: they need the
    // molecule, so they get a snapshot.
    room.recent.clear();
    room.recent_bytes = 0;
  } else {
    room.recent.push_back({seq, client, message});
    room.recent_bytes += message.data->size();
    while (!room.recent.empty() && (room.recent.size() > limits_.resume_frames ||
                                    room.recent_bytes > limits_.resume_bytes)) {
      room.recent_bytes -= room.recent.front().message.data->size();
      room.recent.pop_front();
    }
  }
  held_bytes_ += footprint(room.room, room.recent_bytes);
}

void Hub::deliver(Entry& room, const RoomMessage& message, const Member* except,
                  const RoomMessage* to_except) {
  if (offer_all(room, [&](const Seat& seat) {
        return seat.member.get() == except ? to_except : &message;
      }))
    members_changed(room);
}

bool Hub::offer_all(Entry& room, const std::function<const RoomMessage*(const Seat&)>& pick) {
  std::vector<std::shared_ptr<Member>> stalled;
  // The walk: nothing in it changes room.members (offer never calls the hub).
  for (const Seat& seat : room.members) {
    const RoomMessage* frame = pick(seat);
    if (frame && !seat.member->offer(*frame)) stalled.push_back(seat.member);
  }
  if (stalled.empty()) return false;
  // After it: the stalled go.
  std::erase_if(room.members, [&](const Seat& s) {
    return std::find(stalled.begin(), stalled.end(), s.member) != stalled.end();
  });
  for (const auto& member : stalled)
    member->dropped("you fell too far behind the room (over " +
                    std::to_string(limits_.max_queued_frames) + " frames or " +
                    std::to_string(limits_.max_queued_bytes >> 20) +
                    " MiB unread); reconnect to get its state again");
  return true;
}

size_t Hub::members_in(const Entry& room) {
  size_t n = room.members.size();
  for (const auto& [server, members] : room.elsewhere) n += members.size();
  return n;
}

std::vector<Presence> Hub::presences_here(const Entry& room) const {
  std::vector<Presence> out;
  for (const Seat& seat : room.members) out.push_back(seat.presence);
  return out;
}

void Hub::announce_members(Entry& room) {
  // The rest hear the new count (and roster), which may stall others: again until none does.
  for (bool dropped = true; dropped && !room.members.empty();) {
    const RoomMessage count{false, members_frame(members_in(room))};
    dropped = offer_all(room, [&](const Seat&) { return &count; });
    if (std::any_of(room.members.begin(), room.members.end(),
                    [](const Seat& s) { return s.roster; })) {
      std::vector<Presence> all = presences_here(room);
      std::vector<const std::string*> servers;
      for (const auto& [server, members] : room.elsewhere) servers.push_back(&server);
      std::sort(servers.begin(), servers.end(), [](auto* a, auto* b) { return *a < *b; });
      for (const std::string* server : servers)
        for (const Presence& p : room.elsewhere[*server]) all.push_back(p);
      const RoomMessage roster{false, text_frame(roster_frame(all))};
      dropped =
          offer_all(room, [&](const Seat& s) { return s.roster ? &roster : nullptr; }) || dropped;
    }
    if (dropped && store_) store_->members(room.name, presences_here(room));
  }
}

void Hub::members_changed(Entry& room) {
  if (store_) store_->members(room.name, presences_here(room));
  announce_members(room);
}

std::string Hub::relay_ephemeral(const std::string& name, const Member* sender,
                                 const RoomMessage& message) {
  auto it = rooms_.find(name);
  if (it == rooms_.end()) return "you are in no room: reconnect";
  Entry& room = it->second;
  auto seat = std::find_if(room.members.begin(), room.members.end(),
                           [&](const Seat& s) { return s.member.get() == sender; });
  if (seat == room.members.end()) return "you are not in room " + name + ": reconnect";
  const std::string& data = *message.data;
  const size_t newline = data.find('\n');
  if (message.binary || newline == std::string::npos ||
      !is_ephemeral_key(std::string_view(data).substr(0, newline)))
    return "an ephemeral frame is 'pointer' or 'camera', a line break, then its value";
  if (data.size() - newline - 1 > kMaxEphemeralBytes)
    return "an ephemeral frame's value is at most " + std::to_string(kMaxEphemeralBytes) +
           " bytes; this one was not passed on";
  std::string relayed = data.substr(0, newline + 1) + seat->presence.id + data.substr(newline);
  if (store_) store_->ephemeral(name, relayed);
  const RoomMessage frame{false, text_frame(std::move(relayed))};
  if (offer_all(room, [&](const Seat& s) { return s.member.get() == sender ? nullptr : &frame; }))
    members_changed(room);
  return {};
}

void Hub::forget_if_empty(const std::string& name, Clock::time_point now) {
  auto it = rooms_.find(name);
  if (it == rooms_.end() || !it->second.members.empty() || it->second.loading) return;
  if (limits_.linger.count() > 0) {
    it->second.empty_since = now;
    return;
  }
  forget(it);
}

void Hub::forget(Rooms::iterator it) {
  held_bytes_ -= footprint(it->second.room, it->second.recent_bytes);
  if (store_) store_->close(it->first);
  rooms_.erase(it);
}

void Hub::sweep(Clock::time_point now) {
  std::vector<std::string> kept;
  for (auto it = rooms_.begin(); it != rooms_.end();) {
    Entry& room = it->second;
    if (room.members.empty() && !room.loading && now - room.empty_since >= limits_.linger) {
      auto next = std::next(it);
      forget(it);
      it = next;
    } else {
      if (!room.members.empty()) kept.push_back(it->first);
      ++it;
    }
  }
  if (store_ && !kept.empty()) store_->keep(kept);
}

void Hub::opened(const std::string& name, SharedRoomState&& state) {
  auto it = rooms_.find(name);
  if (it == rooms_.end() || !it->second.loading) return;
  Entry& room = it->second;
  room.loading = false;
  // The first to wait opened the room when the store took the epoch this server made up.
  const bool opener = state.epoch == room.epoch;
  room.invite = std::move(state.invite);
  room.password = std::move(state.password);
  room.epoch = std::move(state.epoch);
  held_bytes_ -= footprint(room.room, room.recent_bytes);
  for (const RoomMessage& frame : state.checkpoint) apply_frame(room.room, frame);
  room.seq = state.checkpoint_seq;
  held_bytes_ += footprint(room.room, room.recent_bytes);
  for (auto& [server, members] : state.members)
    if (server != store_->server_id() && !members.empty())
      room.elsewhere[server] = std::move(members);
  std::vector<Waiting> waiting = std::move(room.waiting);
  room.waiting.clear();
  // The changes after the checkpoint are taken before anyone is in: no one is sent them.
  for (const SharedChange& change : state.changes) {
    if (change.seq <= room.seq) continue;
    if (change.seq != room.seq + 1) {
      for (const Waiting& w : waiting)
        w.member->dropped("the shared store lacks changes of room " + name + " (it holds " +
                          std::to_string(change.seq) + " after " + std::to_string(room.seq) +
                          "); reconnect in a moment");
      return forget(it);
    }
    take(room, change);
  }
  const auto now = Clock::now();
  bool first = true;
  for (const Waiting& w : waiting) {
    const bool created = first && opener;
    first = false;
    // An admit may end the room (its only member stalled at once, no linger): then the next
    // one opens it again.
    auto at = rooms_.find(name);
    if (at == rooms_.end() || at->second.loading) {
      join(name, w.member, w.request, now);
      continue;
    }
    std::string why = admit(at, w.member, w.request, created, now);
    if (!why.empty()) w.member->dropped(why);
  }
  auto at = rooms_.find(name);
  if (at != rooms_.end() && !at->second.loading) fetch(at->second);  // announced meanwhile
}

void Hub::fetch(Entry& room) {
  if (room.fetching) {
    room.fetch_again = true;
    return;
  }
  room.fetching = true;
  room.fetch_again = false;
  store_->fetch(room.name, room.seq,
                [this, name = room.name](std::vector<SharedChange>&& changes, bool more) {
                  fetched(name, std::move(changes), more);
                });
}

void Hub::fetched(const std::string& name, std::vector<SharedChange>&& changes, bool more) {
  auto it = rooms_.find(name);
  if (it == rooms_.end() || it->second.loading) return;
  Entry& room = it->second;
  room.fetching = false;
  more = more || room.fetch_again;
  for (const SharedChange& change : changes) {
    if (change.seq <= room.seq) continue;
    if (change.seq != room.seq + 1) {
      // Changes this server has not taken were trimmed from the store: its members cannot be
      // brought up to date one change at a time; they come back for a snapshot.
      drop_all(room, "this server fell behind room " + name + " (the shared store holds change " +
                         std::to_string(change.seq) + " after " + std::to_string(room.seq) +
                         "); reconnect to get the room's state");
      return forget(it);
    }
    take(room, change);
  }
  if (more) fetch(room);
  forget_if_empty(name, Clock::now());
}

void Hub::take(Entry& room, const SharedChange& change) {
  remember(room, change.seq, change.client, change.message);
  const bool ours = change.server == store_->server_id();
  std::shared_ptr<Member> sender;
  std::vector<Frame> after;  // errors the sender is due after this ack
  if (ours) {
    auto seat = std::find_if(room.members.begin(), room.members.end(),
                             [&](const Seat& s) { return s.id == change.member; });
    if (seat != room.members.end() && !seat->answers.empty() && !seat->answers.front()) {
      sender = seat->member;
      seat->answers.pop_front();
      while (!seat->answers.empty() && seat->answers.front()) {
        after.push_back(seat->answers.front());
        seat->answers.pop_front();
      }
    }
  }
  const RoomMessage ack{false, text_frame("ack\n" + std::to_string(change.seq))};
  deliver(room, change.message, sender.get(), &ack);
  if (sender && std::any_of(room.members.begin(), room.members.end(),
                            [&](const Seat& s) { return s.member == sender; }))
    for (const Frame& error : after) sender->offer({false, error});
  if (ours && (change.message.binary || change.seq % limits_.checkpoint_every == 0)) {
    std::vector<RoomMessage> state = snapshot(room.room);
    if (!state.empty() && state.front().binary) state.erase(state.begin());
    store_->checkpoint(room.name, change.seq, state);
  }
}

void Hub::drop_all(Entry& room, const std::string& why) {
  std::vector<Seat> members = std::move(room.members);
  std::vector<Waiting> waiting = std::move(room.waiting);
  room.members.clear();
  room.waiting.clear();
  for (const Seat& seat : members) seat.member->dropped(why);
  for (const Waiting& w : waiting) w.member->dropped(why);
}

void Hub::lost(const std::string& why) {
  // Every room here was the store's: its members are told, and each room is read again when
  // someone joins it.
  Rooms rooms = std::move(rooms_);
  rooms_.clear();
  held_bytes_ = 0;
  for (auto& [name, room] : rooms)
    drop_all(room, "the rooms' shared store is gone (" + why +
                       "); changes not yet acknowledged were not shared; reconnect in a moment");
}

bool Hub::take_reading(size_t bytes) {
  if (held_bytes_ + reading_bytes_ + bytes > limits_.max_server_bytes) return false;
  reading_bytes_ += bytes;
  return true;
}

size_t Hub::member_count(const std::string& name) const {
  auto it = rooms_.find(name);
  return it == rooms_.end() ? 0 : it->second.members.size();
}

uint64_t Hub::last_change(const std::string& name) const {
  auto it = rooms_.find(name);
  return it == rooms_.end() ? 0 : it->second.seq;
}

}  // namespace sx3d::muse

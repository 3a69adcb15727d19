#include "muse/hub.h"

#include <sys/random.h>

#include <algorithm>
#include <cerrno>
#include <stdexcept>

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

std::string Hub::join(const std::string& name, const std::shared_ptr<Member>& member,
                      const JoinRequest& request, Clock::time_point now) {
  auto it = rooms_.find(name);
  bool created = false;
  if (it == rooms_.end()) {
    Entry entry;
    entry.epoch = random_hex(8);
    // A page coming back to a room this server no longer has (it restarted) brings the room's
    // invite with it: the room takes it, so the link the members shared stays good.
    if (!limits_.public_rooms)
      entry.invite = valid_invite(request.invite) ? request.invite : random_hex(16);
    it = rooms_.emplace(name, std::move(entry)).first;
    created = true;
  } else if (!it->second.invite.empty() && !same_token(request.invite, it->second.invite)) {
    return request.invite.empty()
               ? "room " + name +
                     " is private: join it with the invite link a member shares (it ends in "
                     "#invite=...)"
               : "the invite does not open room " + name +
                     ": ask a member for the room's invite link";
  }
  Entry& room = it->second;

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
  std::string welcome = "welcome\n{\"room\":\"" + name + "\",\"invite\":";
  welcome += room.invite.empty() ? "null" : "\"" + room.invite + "\"";
  welcome += ",\"epoch\":\"" + room.epoch + "\",\"seq\":" + std::to_string(room.seq) +
             ",\"resumed\":" + (resumed ? "true" : "false") + "}";
  frames.push_back({false, text_frame(std::move(welcome))});
  for (const RoomMessage& frame : frames) {
    if (member->offer(frame)) continue;
    if (created) rooms_.erase(it);
    return "the room's state is more than this connection may have queued (" +
           std::to_string(limits_.max_queued_frames) + " frames, " +
           std::to_string(limits_.max_queued_bytes >> 20) +
           " MiB); ask the server's operator to raise --max-connection-bytes";
  }
  room.members.push_back({member, request.client});
  announce_members(room);
  forget_if_empty(name, now);  // the newcomer may be the only one, and may have stalled
  return {};
}

void Hub::leave(const std::string& name, const Member* member, Clock::time_point now) {
  auto it = rooms_.find(name);
  if (it == rooms_.end()) return;
  Entry& room = it->second;
  if (std::erase_if(room.members, [&](const Seat& s) { return s.member.get() == member; }) == 0)
    return;
  announce_members(room);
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
  const std::string client = seat->client;

  const size_t before = footprint(room.room, room.recent_bytes);
  const size_t others = held_bytes_ - before;
  const size_t room_cap = limits_.max_server_bytes > others + room.recent_bytes
                              ? limits_.max_server_bytes - others - room.recent_bytes
                              : 0;
  std::string why = accept_frame(room.room, message, limits_.room, room_cap);
  if (!why.empty()) return why;

  const uint64_t seq = ++room.seq;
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
  held_bytes_ = others + footprint(room.room, room.recent_bytes);

  const RoomMessage ack{false, text_frame("ack\n" + std::to_string(seq))};
  deliver(room, message, sender, &ack);
  forget_if_empty(name, now);
  return {};
}

void Hub::deliver(Entry& room, const RoomMessage& message, const Member* except,
                  const RoomMessage* to_except) {
  const RoomMessage* what = &message;
  RoomMessage count;
  for (;;) {
    std::vector<std::shared_ptr<Member>> stalled;
    // The walk: nothing in it changes room.members (offer never calls the hub).
    for (const Seat& seat : room.members) {
      const RoomMessage* frame = seat.member.get() == except ? to_except : what;
      if (frame && !seat.member->offer(*frame)) stalled.push_back(seat.member);
    }
    if (stalled.empty()) return;
    // After it: the stalled go, and the rest hear the new count (which may stall others).
    std::erase_if(room.members, [&](const Seat& s) {
      return std::find(stalled.begin(), stalled.end(), s.member) != stalled.end();
    });
    for (const auto& member : stalled)
      member->dropped("you fell too far behind the room (over " +
                      std::to_string(limits_.max_queued_frames) + " frames or " +
                      std::to_string(limits_.max_queued_bytes >> 20) +
                      " MiB unread); reconnect to get its state again");
    if (room.members.empty()) return;
    count = {false, members_frame(room.members.size())};
    what = &count;
    except = nullptr;
    to_except = nullptr;
  }
}

void Hub::announce_members(Entry& room) {
  deliver(room, {false, members_frame(room.members.size())}, nullptr, nullptr);
}

void Hub::forget_if_empty(const std::string& name, Clock::time_point now) {
  auto it = rooms_.find(name);
  if (it == rooms_.end() || !it->second.members.empty()) return;
  if (limits_.linger.count() > 0) {
    it->second.empty_since = now;
    return;
  }
  held_bytes_ -= footprint(it->second.room, it->second.recent_bytes);
  rooms_.erase(it);
}

void Hub::sweep(Clock::time_point now) {
  for (auto it = rooms_.begin(); it != rooms_.end();) {
    Entry& room = it->second;
    if (room.members.empty() && now - room.empty_since >= limits_.linger) {
      held_bytes_ -= footprint(room.room, room.recent_bytes);
      it = rooms_.erase(it);
    } else {
      ++it;
    }
  }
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

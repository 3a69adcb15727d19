#include "muse/shared_rooms.h"

#include <charconv>

#include "base/utf8.h"

namespace sx3d::muse {
namespace {

constexpr std::string_view kPrefix = "shaderx3d:muse:";
// The keys of a room, in the order the scripts name them (KEYS[1] .. KEYS[8]).
constexpr std::string_view kKeys[] = {"meta",    "seq", "log",    "snap",
                                      "snapseq", "mol", "molseq", "members"};
constexpr size_t kFetchCount = 256;  // changes one fetch reads
constexpr size_t kOpenCount = 4096;  // ... and the opening read, after the checkpoint

// Every script ends by keeping all of the room's keys for the ttl (ARGV[2]).
#define SX3D_KEEP "for i = 1, #KEYS do redis.call('PEXPIRE', KEYS[i], ARGV[2]) end\n"

// ARGV: channel, ttl, server, member, client, binary, bytes.
constexpr const char* kAppend =
    "local n = redis.call('INCR', KEYS[2])\n"
    "redis.call('XADD', KEYS[3], n .. '-0', 's', ARGV[3], 'm', ARGV[4], 'c', ARGV[5], 'b', "
    "ARGV[6], 'd', ARGV[7])\n"
    "if ARGV[6] == '1' then redis.call('SET', KEYS[6], ARGV[7]) redis.call('SET', KEYS[7], n) "
    "end\n"
    "redis.call('PUBLISH', ARGV[1], 'c ' .. n)\n" SX3D_KEEP "return n\n";

// ARGV: channel, ttl, invite, epoch, count, password. Returns {invite, epoch, snapseq,
// molecule or nil, checkpoint frames, log entries after it, members, password}. The room's
// meta is set whole or not at all: the first to open it sets all three.
constexpr const char* kOpen =
    "if redis.call('HSETNX', KEYS[1], 'epoch', ARGV[4]) == 1 then\n"
    "  redis.call('HSET', KEYS[1], 'invite', ARGV[3], 'password', ARGV[6])\n"
    "end\n"
    "local snapseq = tonumber(redis.call('GET', KEYS[5]) or '0')\n"
    "local molseq = tonumber(redis.call('GET', KEYS[7]) or '0')\n"
    "local mol = false\n"
    "if molseq > 0 and molseq <= snapseq then mol = redis.call('GET', KEYS[6]) end\n"
    "local out = {redis.call('HGET', KEYS[1], 'invite'), redis.call('HGET', KEYS[1], 'epoch'), "
    "snapseq, mol, redis.call('LRANGE', KEYS[4], 0, -1), redis.call('XRANGE', KEYS[3], "
    "(snapseq + 1) .. '-0', '+', 'COUNT', ARGV[5]), redis.call('HGETALL', KEYS[8]), "
    "redis.call('HGET', KEYS[1], 'password')}\n" SX3D_KEEP "return out\n";

// ARGV: channel, ttl, seq, keep, frames... A checkpoint older than the one there, or older
// than the last molecule (whose state it would not match), is not written. The log keeps
// `keep` changes before it, for servers a little behind.
constexpr const char* kCheckpoint =
    "local s = tonumber(ARGV[3])\n"
    "if s <= tonumber(redis.call('GET', KEYS[5]) or '0') then return 0 end\n"
    "if tonumber(redis.call('GET', KEYS[7]) or '0') > s then return 0 end\n"
    "redis.call('DEL', KEYS[4])\n"
    "for i = 5, #ARGV do redis.call('RPUSH', KEYS[4], ARGV[i]) end\n"
    "redis.call('SET', KEYS[5], s)\n"
    "local keep = tonumber(ARGV[4])\n"
    "if s > keep then redis.call('XTRIM', KEYS[3], 'MINID', (s - keep) .. '-0') end\n" SX3D_KEEP
    "return 1\n";

// ARGV: channel, ttl, server, members (a JSON array; "[]": none).
constexpr const char* kMembers =
    "if ARGV[4] == '[]' then redis.call('HDEL', KEYS[8], ARGV[3]) else redis.call('HSET', "
    "KEYS[8], ARGV[3], ARGV[4]) end\n"
    "redis.call('PUBLISH', ARGV[1], 'm ' .. ARGV[3] .. ' ' .. ARGV[4])\n" SX3D_KEEP "return 1\n";

// ARGV: channel, ttl.
constexpr const char* kKeep = SX3D_KEEP "return 1\n";

std::optional<uint64_t> number_of(std::string_view text) {
  uint64_t n = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return n;
}

bool is_utf8(std::string_view s) {
  for (size_t i = 0; i < s.size();) {
    size_t n = utf8_sequence(s, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

}  // namespace

RedisRooms::RedisRooms(boost::asio::io_context& io, RedisAddress address, const HubLimits& limits,
                       std::chrono::milliseconds ttl)
    : link_(io, std::move(address),
            [&] {
              // The largest answer: an opening read with the molecule kept apart, one in the
              // log, and the changes of the log.
              RedisLinkLimits l;
              l.resp.max_bulk_bytes =
                  std::max(limits.room.max_molecule_bytes, limits.room.max_text_bytes) + 64;
              l.resp.max_items = std::max<size_t>(limits.room.max_keys, kOpenCount) * 2 + 64;
              l.max_reply_bytes =
                  2 * limits.room.max_room_bytes + kOpenCount * (limits.room.max_text_bytes + 512);
              return l;
            }()),
      limits_(limits.room),
      resume_keep_(limits.resume_frames),
      max_members_(limits.max_members),
      ttl_ms_(std::to_string(std::max<int64_t>(ttl.count(), 1000))),
      server_(random_hex(8)) {
  link_.on_message = [this](const std::string& channel, const std::string& message) {
    if (!channel.starts_with(kPrefix)) return;
    std::string name = channel.substr(kPrefix.size());
    std::string_view m = message;
    if (m.starts_with("c ")) {
      if (auto seq = number_of(m.substr(2)); seq && on_change) on_change(name, *seq);
    } else if (m.starts_with("m ") || m.starts_with("p ")) {
      const bool members = m[0] == 'm';
      m.remove_prefix(2);
      size_t space = m.find(' ');
      if (space == std::string_view::npos) return;
      std::string server(m.substr(0, space));
      std::string_view rest = m.substr(space + 1);
      if (members) {
        auto list = presences_of_json(rest, max_members_);
        if (!list) return broken("a member list of room " + name + " that is not one");
        if (on_members) on_members(name, server, std::move(*list));
      } else {
        if (!valid_relayed_ephemeral(rest))
          return broken("an ephemeral frame of room " + name + " that is not one");
        if (on_ephemeral) on_ephemeral(name, server, std::string(rest));
      }
    }
  };
  link_.on_lost = [this](const std::string& why) {
    if (on_lost) on_lost(why);
  };
}

void RedisRooms::eval(const char* script, const std::string& name,
                      std::vector<std::string_view> args, RedisLink::Reply reply) {
  std::vector<std::string> keys;
  for (std::string_view k : kKeys)
    keys.push_back(std::string(kPrefix) + name + ":" + std::string(k));
  const std::string channel = std::string(kPrefix) + name;
  const std::string count = std::to_string(std::size(kKeys));
  std::vector<std::string_view> command{"EVAL", script, count};
  for (const std::string& k : keys) command.push_back(k);
  command.push_back(channel);
  command.push_back(ttl_ms_);
  command.insert(command.end(), args.begin(), args.end());
  link_.command(command, std::move(reply));
}

void RedisRooms::broken(const std::string& why) {
  link_.end("it holds " + why);
}

void RedisRooms::open(const std::string& name, const std::string& invite,
                      const std::string& password, const std::string& epoch,
                      std::function<void(SharedRoomState&&)> done) {
  link_.subscribe(std::string(kPrefix) + name, [this, name, invite, password, epoch, done] {
    const std::string count = std::to_string(kOpenCount);
    eval(kOpen, name, {invite, epoch, count, password}, [this, name, done](RespValue&& v) {
      auto& items = v.items;
      auto text_of = [](const RespValue& x) {
        return x.kind == RespValue::Kind::bulk ? x.text : std::string();
      };
      if (v.kind != RespValue::Kind::array || items.size() != 8 ||
          items[2].kind != RespValue::Kind::integer || items[2].integer < 0 ||
          items[4].kind != RespValue::Kind::array || items[6].kind != RespValue::Kind::array ||
          items[6].items.size() % 2 != 0)
        return broken("an opening read of room " + name + " of the wrong shape");
      SharedRoomState state;
      state.invite = text_of(items[0]);
      state.epoch = text_of(items[1]);
      state.password = text_of(items[7]);
      if (state.epoch.empty() || state.epoch.size() > 64 ||
          (!state.invite.empty() && !valid_invite(state.invite)) ||
          (!state.password.empty() && !valid_password_record(state.password)))
        return broken("room " + name + " with an invite, password or epoch of the wrong form");
      state.checkpoint_seq = uint64_t(items[2].integer);
      auto take = [&](bool binary, std::string&& bytes) {
        RoomMessage m{binary, std::make_shared<const std::string>(std::move(bytes))};
        if (!check_frame(Room{}, m, limits_).empty() || (!binary && !is_utf8(*m.data)))
          return false;
        state.checkpoint.push_back(std::move(m));
        return true;
      };
      if (items[3].kind == RespValue::Kind::bulk && !take(true, std::move(items[3].text)))
        return broken("a molecule of room " + name + " that is not a molecule frame");
      for (RespValue& frame : items[4].items)
        if (frame.kind != RespValue::Kind::bulk || !take(false, std::move(frame.text)))
          return broken("a checkpoint of room " + name + " that is not setting frames");
      if (!changes_of(items[5], state.changes)) return;
      for (size_t i = 0; i + 1 < items[6].items.size(); i += 2) {
        auto list = presences_of_json(items[6].items[i + 1].text, max_members_);
        if (!list) return broken("a member list of room " + name + " that is not one");
        state.members.emplace_back(items[6].items[i].text, std::move(*list));
      }
      done(std::move(state));
    });
  });
}

void RedisRooms::close(const std::string& name) {
  link_.unsubscribe(std::string(kPrefix) + name);
}

void RedisRooms::append(const std::string& name, uint64_t member, const std::string& client,
                        const RoomMessage& message) {
  const std::string id = std::to_string(member);
  // The frame's bytes stay alive until the command is written: resp_command copies them.
  eval(kAppend, name, {server_, id, client, message.binary ? "1" : "0", *message.data}, nullptr);
}

void RedisRooms::fetch(const std::string& name, uint64_t after,
                       std::function<void(std::vector<SharedChange>&&, bool)> done) {
  const std::string key = std::string(kPrefix) + name + ":log";
  const std::string from = std::to_string(after + 1) + "-0";
  const std::string count = std::to_string(kFetchCount);
  link_.command({"XRANGE", key, from, "+", "COUNT", count}, [this, done](RespValue&& v) {
    std::vector<SharedChange> changes;
    if (!changes_of(v, changes)) return;
    const bool more = changes.size() >= kFetchCount;
    done(std::move(changes), more);
  });
}

bool RedisRooms::changes_of(const RespValue& entries, std::vector<SharedChange>& out) {
  if (entries.kind != RespValue::Kind::array) {
    broken("a log that is not a list of entries");
    return false;
  }
  for (const RespValue& entry : entries.items) {
    if (entry.kind != RespValue::Kind::array || entry.items.size() != 2 ||
        entry.items[1].kind != RespValue::Kind::array || !entry.items[0].text.ends_with("-0")) {
      broken("a log entry of the wrong shape");
      return false;
    }
    const std::string& id = entry.items[0].text;
    auto seq = number_of(std::string_view(id).substr(0, id.size() - 2));
    SharedChange change;
    std::optional<bool> binary;
    const std::string* bytes = nullptr;
    const auto& fields = entry.items[1].items;
    for (size_t i = 0; i + 1 < fields.size(); i += 2) {
      const std::string& f = fields[i].text;
      const std::string& value = fields[i + 1].text;
      if (f == "s") change.server = value;
      if (f == "m") change.member = number_of(value).value_or(0);
      if (f == "c" && value.size() <= 64) change.client = value;
      if (f == "b" && (value == "0" || value == "1")) binary = value == "1";
      if (f == "d") bytes = &value;
    }
    if (!seq || *seq == 0 || !binary || !bytes) {
      broken("log entry " + id.substr(0, 40) + " without its number, kind or bytes");
      return false;
    }
    change.seq = *seq;
    change.message = {*binary, std::make_shared<const std::string>(*bytes)};
    if (!check_frame(Room{}, change.message, limits_).empty() || (!*binary && !is_utf8(*bytes))) {
      broken("log entry " + id + ", which is not a frame this server takes");
      return false;
    }
    out.push_back(std::move(change));
  }
  return true;
}

void RedisRooms::checkpoint(const std::string& name, uint64_t seq,
                            const std::vector<RoomMessage>& state) {
  const std::string s = std::to_string(seq), keep = std::to_string(resume_keep_);
  std::vector<std::string_view> args{s, keep};
  for (const RoomMessage& m : state) args.push_back(*m.data);
  eval(kCheckpoint, name, args, nullptr);
}

void RedisRooms::members(const std::string& name, const std::vector<Presence>& members) {
  const std::string json = presences_json(members);
  eval(kMembers, name, {server_, json}, nullptr);
}

void RedisRooms::ephemeral(const std::string& name, const std::string& frame) {
  const std::string channel = std::string(kPrefix) + name;
  const std::string message = "p " + server_ + " " + frame;
  link_.command({"PUBLISH", channel, message}, nullptr);
}

void RedisRooms::keep(const std::vector<std::string>& names) {
  for (const std::string& name : names) eval(kKeep, name, {}, nullptr);
}

}  // namespace sx3d::muse

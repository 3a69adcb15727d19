// The rooms' shared store in Redis (shared_store.h over redis_link.h). Per room NAME, keys
// under "shaderx3d:muse:NAME:": `seq` (INCR: the room's one numbering), `log` (a Stream whose
// entry N-0 is change N: server, member, client, binary, bytes), `mol` and `molseq` (the last
// molecule, kept apart so a checkpoint need not copy it), `snap` and `snapseq` (a checkpoint:
// the room's edit and setting frames after change `snapseq`), `meta` (invite and epoch) and
// `members` (server -> its members, as JSON); `meta` holds the invite, the password record
// and the epoch. Changes and counts are announced on the channel
// "shaderx3d:muse:NAME" ("c N"; "m SERVER MEMBERS"; "p SERVER FRAME", an ephemeral frame,
// never kept); each server reads the log from there.
// Every write is one Lua script, so a change is numbered, logged and announced at once; every
// key expires `ttl` after the last write or keep(). What Redis answers is checked as input:
// an entry that is not a frame this server would take ends the link.
#pragma once

#include <memory>
#include <string>

#include "muse/hub.h"
#include "muse/redis_link.h"
#include "muse/shared_store.h"

namespace sx3d::muse {

class RedisRooms : public SharedStore {
 public:
  // `limits` are the rooms' (every server sharing a Redis should have the same); `ttl` how
  // long Redis keeps a room no server keeps.
  RedisRooms(boost::asio::io_context& io, RedisAddress address, const HubLimits& limits,
             std::chrono::milliseconds ttl);

  const std::string& server_id() const override { return server_; }
  void open(const std::string& name, const std::string& invite, const std::string& password,
            const std::string& epoch, std::function<void(SharedRoomState&&)> done) override;
  void close(const std::string& name) override;
  void append(const std::string& name, uint64_t member, const std::string& client,
              const RoomMessage& message) override;
  void fetch(const std::string& name, uint64_t after,
             std::function<void(std::vector<SharedChange>&&, bool more)> done) override;
  void checkpoint(const std::string& name, uint64_t seq,
                  const std::vector<RoomMessage>& state) override;
  void members(const std::string& name, const std::vector<Presence>& members) override;
  void ephemeral(const std::string& name, const std::string& frame) override;
  void keep(const std::vector<std::string>& names) override;

 private:
  // EVAL of `script` with the room's keys and `args` after the channel and the ttl.
  void eval(const char* script, const std::string& name, std::vector<std::string_view> args,
            RedisLink::Reply reply);
  // The changes of an XRANGE answer; false (the link ends) when one is not well formed.
  bool changes_of(const RespValue& entries, std::vector<SharedChange>& out);
  void broken(const std::string& why);

  RedisLink link_;
  RoomLimits limits_;
  uint64_t resume_keep_;
  size_t max_members_;
  std::string ttl_ms_;
  std::string server_;
};

}  // namespace sx3d::muse

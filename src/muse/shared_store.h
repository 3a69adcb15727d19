// What the hub needs from a store that several servers share (Redis: shared_rooms.h), so that
// members of one room may sit on different servers: one numbering of the room's changes, its
// state for whoever joins on any server, one invite and epoch, and each server's member count.
// The hub (hub.h) checks a frame where it is sent, appends it, and applies the changes in the
// store's order as they come back. Everything runs on the server's I/O thread; a store calls
// back later, never from inside a call.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "muse/presence.h"
#include "muse/room.h"

namespace sx3d::muse {

// A change as the store numbered it, with who sent it: the server, and the member there.
struct SharedChange {
  uint64_t seq = 0;
  std::string server;
  uint64_t member = 0;
  std::string client;  // the page's own id (for resuming)
  RoomMessage message;
};

// A room as the store holds it: its last checkpoint, then the changes after it.
struct SharedRoomState {
  std::string invite;    // "" in a public room
  std::string password;  // "" or its record (password_record() in hub.h)
  std::string epoch;
  uint64_t checkpoint_seq = 0;
  std::vector<RoomMessage> checkpoint;  // the room at checkpoint_seq, as snapshot() gives it
  std::vector<SharedChange> changes;    // every change after it that the store has, in order
  std::vector<std::pair<std::string, std::vector<Presence>>> members;  // on each server
};

class SharedStore {
 public:
  virtual ~SharedStore() = default;
  // This server's id among those sharing the store.
  virtual const std::string& server_id() const = 0;
  // Follows room `name` (its changes and counts are announced from now on), then reads it.
  // The room takes `invite`, `password` (a record) and `epoch` when the store has none yet.
  virtual void open(const std::string& name, const std::string& invite, const std::string& password,
                    const std::string& epoch, std::function<void(SharedRoomState&&)> done) = 0;
  // No longer follows room `name`.
  virtual void close(const std::string& name) = 0;
  // Appends a change (the store numbers it and announces it).
  virtual void append(const std::string& name, uint64_t member, const std::string& client,
                      const RoomMessage& message) = 0;
  // The changes after `after`, in order; `more` when there may be more than these.
  virtual void fetch(const std::string& name, uint64_t after,
                     std::function<void(std::vector<SharedChange>&&, bool more)> done) = 0;
  // The room as it is after change `seq`, so that whoever opens it later need not read every
  // change (`state` without the molecule, which the store keeps from its change).
  virtual void checkpoint(const std::string& name, uint64_t seq,
                          const std::vector<RoomMessage>& state) = 0;
  // This server now has `members` in room `name`.
  virtual void members(const std::string& name, const std::vector<Presence>& members) = 0;
  // Passes an ephemeral frame ("KEY\nID\nVALUE") to the room's members on other servers.
  virtual void ephemeral(const std::string& name, const std::string& frame) = 0;
  // Rooms this server has members in: the store keeps them.
  virtual void keep(const std::vector<std::string>& names) = 0;

  // Set by the hub: room `name` has changes up to `seq`; another server has `members` in it;
  // another server passes on an ephemeral frame; the store went away (every room it held here
  // is gone).
  std::function<void(const std::string& name, uint64_t seq)> on_change;
  std::function<void(const std::string& name, const std::string& server,
                     std::vector<Presence>&& members)>
      on_members;
  std::function<void(const std::string& name, const std::string& server, const std::string& frame)>
      on_ephemeral;
  std::function<void(const std::string& why)> on_lost;
};

}  // namespace sx3d::muse

// A MUSE room's shared state: the molecule everyone in it sees, the edits made to it since
// (atoms moved and added, in order) and the latest value of each shared setting (style,
// shader parameters, the highlighted atom). Plain data and free
// functions, no sockets: the WebSocket sessions (muse_session.cpp) drive it, the tests call it
// directly. The protocol is in src/muse/README.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace sx3d::muse {

// A frame as it travels: shared, because one frame goes to every member of a room.
using Frame = std::shared_ptr<const std::string>;

struct RoomMessage {
  bool binary = false;
  Frame data;
};

struct RoomLimits {
  size_t max_text_bytes = 64 * 1024;              // a setting: "key\nvalue"
  size_t max_molecule_bytes = 256 * 1024 * 1024;  // "name\nfile bytes" (1M atoms of mmCIF: ~90 MB)
  size_t max_edit_log_bytes = 16 * 1024 * 1024;   // about 200,000 atom moves
  size_t max_room_bytes = 320 * 1024 * 1024;      // molecule + edits + settings
  size_t max_keys = 1024;                         // distinct setting keys in one room
};

struct Room {
  Frame molecule;  // the last molecule frame, or null
  // Every "edit" frame since that molecule, in order: unlike a setting, an edit builds on the
  // ones before it (an added atom's index is the count before it).
  std::vector<Frame> edits;
  size_t edit_bytes = 0;
  // atom -> the index in `edits` of its move: a later move of that atom replaces it there.
  std::unordered_map<uint32_t, size_t> move_of_atom;
  // key -> the whole text frame that set it, in the order keys first appeared.
  std::vector<std::pair<std::string, Frame>> settings;
  size_t setting_bytes = 0;
  // What the room holds: the molecule, the edits and the settings, in bytes.
  size_t bytes() const { return (molecule ? molecule->size() : 0) + edit_bytes + setting_bytes; }
};

// Room names are what a person types into ?room=: letters, digits, '-' and '_', 1-64 chars.
bool valid_room_name(std::string_view name);

// Checks a frame a member sent and records it in the room. Returns "" when it is to be passed
// on to the other members, else what was wrong with it and how to go on (for an "error" frame
// to the sender). A new molecule clears the highlight, which named an atom of the old one, and
// the edits. `server_room_bytes` is how big the room may grow before the whole server's bound
// is passed (the hub knows what the other rooms hold).
std::string accept_frame(Room& room, const RoomMessage& message, const RoomLimits& limits,
                         size_t server_room_bytes = SIZE_MAX);
// The two halves of accept_frame. check_frame says what accept_frame would refuse, changing
// nothing; apply_frame records a frame check_frame passed. A room shared through Redis checks
// a frame where it is sent and applies it, in the shared order, on every server: the bounds
// were checked against the sender's view, so every server applies it alike.
std::string check_frame(const Room& room, const RoomMessage& message, const RoomLimits& limits,
                        size_t server_room_bytes = SIZE_MAX);
void apply_frame(Room& room, const RoomMessage& message);

// What a newcomer is sent: the molecule first, then its edits, then every setting.
std::vector<RoomMessage> snapshot(const Room& room);

// The same as at most two frames: the molecule (binary, when there is one) and one text frame
// "state\n" + a JSON array of the edit and setting frames as strings, in snapshot order.
std::vector<RoomMessage> compact_snapshot(const Room& room);

// Appends `text` as a JSON string (quotes, backslashes and control characters escaped).
void append_json_string(std::string& out, std::string_view text);

// Text frames the server itself sends.
Frame members_frame(size_t count);
Frame error_frame(std::string_view what);

}  // namespace sx3d::muse

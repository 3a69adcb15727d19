// Who is in a room, as members see it: a name and a colour each page chooses for its person,
// and an id the server gives, so that pointers and the presenter's camera (ephemeral frames,
// never kept in the room) say whose they are. The frames are in src/muse/README.md.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sx3d::muse {

struct Presence {
  std::string id;     // the server's: letters, digits, '-'
  std::string name;   // the page's: UTF-8, 1 to kMaxNameBytes bytes, no control character
  std::string color;  // "#rrggbb", lowercase (both "" for a page that gave none)
};

inline constexpr size_t kMaxNameBytes = 64;
inline constexpr size_t kMaxPresenceIdBytes = 40;
// An ephemeral frame's value (a pointer's position, a camera), in bytes.
inline constexpr size_t kMaxEphemeralBytes = 1024;

// "" when `name` may be a member's name, else what is wrong with it.
std::string check_member_name(std::string_view name);
// "#rrggbb" (lowercase) from "#RRGGBB", "rrggbb" and the like; nullopt when it is not one.
std::optional<std::string> member_color(std::string_view text);

// Whether a text frame's key is one of the ephemeral ones ("pointer", "camera"): passed on to
// the others at once, with the sender's id, and never kept or numbered.
bool is_ephemeral_key(std::string_view key);

// Whether `frame` is an ephemeral frame as a server passes it on ("KEY\nID\nVALUE"), UTF-8
// and within the bounds: what comes from a shared store is checked with it.
bool valid_relayed_ephemeral(std::string_view frame);

// The roster frame: "roster\n" + a JSON array of {"id","name","color"}.
std::string roster_frame(const std::vector<Presence>& members);
// A member list as JSON (what a server keeps in a shared store) and back; the way back takes
// untrusted text and checks every entry (nullopt when one is not a valid member, or more than
// `max_members` are listed).
std::string presences_json(const std::vector<Presence>& members);
std::optional<std::vector<Presence>> presences_of_json(std::string_view json, size_t max_members);

}  // namespace sx3d::muse

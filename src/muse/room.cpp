#include "muse/room.h"

#include <algorithm>
#include <charconv>
#include <optional>

namespace sx3d::muse {
namespace {

constexpr size_t kMaxKeyBytes = 128;
constexpr size_t kMaxFileNameBytes = 255;
constexpr std::string_view kHighlight = "highlight";
constexpr std::string_view kEdit = "edit";

bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
         c == '_';
}

// Keys are paths such as "style" or "shader/Carbon/phongN".
bool valid_key(std::string_view key) {
  if (key.empty() || key.size() > kMaxKeyBytes) return false;
  return std::all_of(key.begin(), key.end(),
                     [](char c) { return is_name_char(c) || c == '/' || c == '.'; });
}

std::string size_text(size_t bytes) {
  return bytes >= 1024 * 1024 ? std::to_string(bytes / (1024 * 1024)) + " MiB"
                              : std::to_string(bytes) + " bytes";
}

// The atom of a move as the page writes it (JSON.stringify of {op, atom, x, y, z}); anything
// else is kept as it comes.
std::optional<uint32_t> moved_atom(std::string_view value) {
  constexpr std::string_view kMove = R"({"op":"move","atom":)";
  if (!value.starts_with(kMove)) return std::nullopt;
  uint32_t atom = 0;
  const char* end = value.data() + value.size();
  auto [next, error] = std::from_chars(value.data() + kMove.size(), end, atom);
  if (error != std::errc() || next == end || *next != ',') return std::nullopt;
  return atom;
}

size_t highlight_bytes(const Room& room) {
  for (const auto& [key, frame] : room.settings)
    if (key == kHighlight) return frame->size();
  return 0;
}

// The bytes of the earlier move an edit frame replaces (0 when it replaces none).
size_t replaced_edit_bytes(const Room& room, const std::string& data, size_t newline) {
  std::optional<uint32_t> moved = moved_atom(std::string_view(data).substr(newline + 1));
  if (!moved) return 0;
  auto earlier = room.move_of_atom.find(*moved);
  return earlier == room.move_of_atom.end() ? 0 : room.edits[earlier->second]->size();
}

}  // namespace

bool valid_room_name(std::string_view name) {
  return !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), is_name_char);
}

std::string check_frame(const Room& room, const RoomMessage& message, const RoomLimits& limits,
                        size_t server_room_bytes) {
  const std::string& data = *message.data;
  size_t newline = data.find('\n');
  // The room's size once this frame is in it is checked against both bounds.
  auto too_big = [&](size_t after) -> std::string {
    if (after > limits.max_room_bytes)
      return " refused: the room would hold " + size_text(after) + ", over its " +
             size_text(limits.max_room_bytes) +
             "; load a smaller molecule or fewer settings, or open a new room";
    if (after > server_room_bytes)
      return " refused: the server is holding as much as it may for all rooms; try again when "
             "other rooms have closed, or open the room on another server";
    return {};
  };
  if (message.binary) {
    if (data.size() > limits.max_molecule_bytes)
      return "molecule of " + size_text(data.size()) + " refused: the room takes at most " +
             size_text(limits.max_molecule_bytes);
    if (newline == std::string::npos || newline == 0 || newline > kMaxFileNameBytes)
      return "a molecule frame is the file name, a line break, then the file's bytes";
    if (std::any_of(data.begin(), data.begin() + std::ptrdiff_t(newline),
                    [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == '/'; }))
      return "the file name of a molecule frame has a control character or a '/'";
    if (std::string why = too_big(data.size() + room.setting_bytes - highlight_bytes(room));
        !why.empty())
      return "molecule of " + size_text(data.size()) + why;
    return {};
  }
  if (data.size() > limits.max_text_bytes)
    return "setting of " + size_text(data.size()) + " refused: at most " +
           size_text(limits.max_text_bytes);
  std::string_view key(data.data(), newline == std::string::npos ? data.size() : newline);
  if (newline == std::string::npos || !valid_key(key))
    return "a setting frame is a key (letters, digits, '-', '_', '.', '/'), a line break, then "
           "its value";
  if (key == "members" || key == "error") {
    std::string why(key);  // appended, not operator+: GCC 12 warns wrongly on that (-Wrestrict)
    why += " is a key only the server sends";
    return why;
  }
  if (key == kEdit) {
    size_t replaced = replaced_edit_bytes(room, data, newline);
    if (room.edit_bytes - replaced + data.size() > limits.max_edit_log_bytes)
      return "edit refused: the room keeps at most " + size_text(limits.max_edit_log_bytes) +
             " of edits per molecule; load the edited molecule again (its CML) to go on";
    if (std::string why = too_big(room.bytes() - replaced + data.size()); !why.empty())
      return "edit" + why;
    return {};
  }
  auto it = std::find_if(room.settings.begin(), room.settings.end(),
                         [&](const auto& s) { return s.first == key; });
  size_t replaced = it != room.settings.end() ? it->second->size() : 0;
  if (it == room.settings.end() && room.settings.size() >= limits.max_keys)
    return "setting " + std::string(key) + " refused: the room keeps at most " +
           std::to_string(limits.max_keys) + " keys; reuse a key or open a new room";
  if (std::string why = too_big(room.bytes() - replaced + data.size()); !why.empty())
    return "setting " + std::string(key) + why;
  return {};
}

void apply_frame(Room& room, const RoomMessage& message) {
  const std::string& data = *message.data;
  size_t newline = data.find('\n');
  if (message.binary) {
    room.setting_bytes -= highlight_bytes(room);
    room.molecule = message.data;
    room.edits.clear();
    room.edit_bytes = 0;
    room.move_of_atom.clear();
    std::erase_if(room.settings, [](const auto& s) { return s.first == kHighlight; });
    return;
  }
  if (newline == std::string::npos) return;  // not a setting: nothing to record
  std::string_view key(data.data(), newline);
  if (key == kEdit) {
    std::optional<uint32_t> moved = moved_atom(std::string_view(data).substr(newline + 1));
    auto earlier = moved ? room.move_of_atom.find(*moved) : room.move_of_atom.end();
    if (earlier != room.move_of_atom.end()) {
      room.edit_bytes = room.edit_bytes - room.edits[earlier->second]->size() + data.size();
      room.edits[earlier->second] = message.data;
    } else {
      room.edit_bytes += data.size();
      if (moved) room.move_of_atom.emplace(*moved, room.edits.size());
      room.edits.push_back(message.data);
    }
    return;
  }
  auto it = std::find_if(room.settings.begin(), room.settings.end(),
                         [&](const auto& s) { return s.first == key; });
  if (it != room.settings.end()) {
    room.setting_bytes = room.setting_bytes - it->second->size() + data.size();
    it->second = message.data;
  } else {
    room.setting_bytes += data.size();
    room.settings.emplace_back(std::string(key), message.data);
  }
}

std::string accept_frame(Room& room, const RoomMessage& message, const RoomLimits& limits,
                         size_t server_room_bytes) {
  std::string why = check_frame(room, message, limits, server_room_bytes);
  if (why.empty()) apply_frame(room, message);
  return why;
}

std::vector<RoomMessage> snapshot(const Room& room) {
  std::vector<RoomMessage> out;
  out.reserve(room.settings.size() + room.edits.size() + 1);
  if (room.molecule) out.push_back({true, room.molecule});
  for (const Frame& edit : room.edits) out.push_back({false, edit});
  for (const auto& [key, frame] : room.settings) out.push_back({false, frame});
  return out;
}

std::vector<RoomMessage> compact_snapshot(const Room& room) {
  std::vector<RoomMessage> out;
  if (room.molecule) out.push_back({true, room.molecule});
  std::string state = "state\n[";
  bool first = true;
  auto add = [&](const Frame& frame) {
    if (!first) state += ',';
    first = false;
    append_json_string(state, *frame);
  };
  for (const Frame& edit : room.edits) add(edit);
  for (const auto& [key, frame] : room.settings) add(frame);
  state += ']';
  out.push_back({false, std::make_shared<const std::string>(std::move(state))});
  return out;
}

void append_json_string(std::string& out, std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  out += '"';
  for (char c : text) {
    auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (u < 0x20) {
      out += "\\u00";
      out += kHex[u >> 4];
      out += kHex[u & 15];
    } else {
      out += c;  // UTF-8 passes as it is: text frames are valid UTF-8 (the WebSocket checks)
    }
  }
  out += '"';
}

Frame members_frame(size_t count) {
  return std::make_shared<const std::string>("members\n" + std::to_string(count));
}

Frame error_frame(std::string_view what) {
  return std::make_shared<const std::string>("error\n" + std::string(what));
}

}  // namespace sx3d::muse

#include "muse/presence.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "base/utf8.h"
#include "muse/room.h"

namespace sx3d::muse {
namespace {

bool valid_presence_id(std::string_view id) {
  return !id.empty() && id.size() <= kMaxPresenceIdBytes &&
         std::all_of(id.begin(), id.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || c == '-';
         });
}

}  // namespace

std::string check_member_name(std::string_view name) {
  if (name.empty()) return "a member's name is empty";
  if (name.size() > kMaxNameBytes)
    return "a member's name is at most " + std::to_string(kMaxNameBytes) + " bytes of UTF-8";
  for (size_t i = 0; i < name.size();) {
    size_t n = utf8_sequence(name, i);
    if (n == 0) return "a member's name is not UTF-8";
    auto u = static_cast<unsigned char>(name[i]);
    if (n == 1 && (u < 0x20 || u == 0x7f)) return "a member's name has a control character";
    i += n;
  }
  return {};
}

std::optional<std::string> member_color(std::string_view text) {
  if (text.starts_with('#')) text.remove_prefix(1);
  if (text.size() != 6) return std::nullopt;
  std::string out = "#";
  for (char c : text) {
    if (c >= 'A' && c <= 'F') c = static_cast<char>(c - 'A' + 'a');
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return std::nullopt;
    out += c;
  }
  return out;
}

bool is_ephemeral_key(std::string_view key) {
  return key == "pointer" || key == "camera";
}

bool valid_relayed_ephemeral(std::string_view frame) {
  size_t first = frame.find('\n');
  if (first == std::string_view::npos || !is_ephemeral_key(frame.substr(0, first))) return false;
  size_t second = frame.find('\n', first + 1);
  if (second == std::string_view::npos ||
      !valid_presence_id(frame.substr(first + 1, second - first - 1)))
    return false;
  std::string_view value = frame.substr(second + 1);
  if (value.size() > kMaxEphemeralBytes) return false;
  for (size_t i = 0; i < value.size();) {
    size_t n = utf8_sequence(value, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

std::string presences_json(const std::vector<Presence>& members) {
  std::string out = "[";
  for (const Presence& p : members) {
    if (out.size() > 1) out += ',';
    out += "{\"id\":";
    append_json_string(out, p.id);
    out += ",\"name\":";
    append_json_string(out, p.name);
    out += ",\"color\":";
    append_json_string(out, p.color);
    out += '}';
  }
  out += ']';
  return out;
}

std::string roster_frame(const std::vector<Presence>& members) {
  return "roster\n" + presences_json(members);
}

std::optional<std::vector<Presence>> presences_of_json(std::string_view json, size_t max_members) {
  // Depth 2 at most (an array of flat objects): the parser's callback refuses deeper.
  auto parsed = nlohmann::json::parse(
      json.begin(), json.end(),
      [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) { return depth <= 2; }, false);
  if (!parsed.is_array() || parsed.size() > max_members) return std::nullopt;
  std::vector<Presence> out;
  for (const auto& entry : parsed) {
    if (!entry.is_object()) return std::nullopt;
    auto field = [&](const char* key) -> std::optional<std::string> {
      auto it = entry.find(key);
      if (it == entry.end() || !it->is_string()) return std::nullopt;
      return it->get<std::string>();
    };
    auto id = field("id"), name = field("name"), color = field("color");
    // A member that gave no name (an older page) is listed with an empty name and colour.
    if (!id || !name || !color || !valid_presence_id(*id) ||
        (!name->empty() && !check_member_name(*name).empty()))
      return std::nullopt;
    auto c = member_color(*color);
    if (!color->empty() && (!c || *c != *color)) return std::nullopt;
    out.push_back({*id, *name, *color});
  }
  return out;
}

}  // namespace sx3d::muse

// %XX escapes, as URLs carry them (request targets, data: URLs).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace sx3d {

// Decodes every %XX escape; nullopt when one is malformed (a '%' not followed by two hex
// digits). What the decoded bytes may be is the caller's business.
std::optional<std::string> percent_decode(std::string_view text);

}  // namespace sx3d

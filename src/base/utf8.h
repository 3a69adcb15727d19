// Text as UTF-8: what the readers take in and every writer puts out. Input bytes that are not
// UTF-8 are taken as the Latin-1 (ISO 8859-1) characters they most likely are (old PDB files
// carry "Å" as the single byte 0xC5), and characters XML 1.0 cannot hold (C0 controls but
// tab, line feed and carriage return) become U+FFFD.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace sx3d {

// The length of the well-formed UTF-8 sequence at s[i] (1 for ASCII), 0 when there is none
// (a stray continuation byte, an overlong form, a surrogate, past U+10FFFF, cut short).
size_t utf8_sequence(std::string_view s, size_t i);

// True when s is UTF-8 and has no character XML 1.0 refuses (C0 controls but \t \n \r,
// U+FFFE, U+FFFF).
bool is_xml_text(std::string_view s);

// s with every byte that starts no UTF-8 sequence read as Latin-1, and the characters XML
// refuses as U+FFFD: the result is_xml_text.
std::string to_xml_text(std::string_view s);

}  // namespace sx3d

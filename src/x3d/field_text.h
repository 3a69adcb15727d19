// Field values as text, in the two encodings: the XML encoding's attribute syntax
// ("0 1 0", '"a" "b"', true) and the classic VRML encoding's (TRUE, [ "a" "b" ]).
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "x3d/scene.h"

namespace sx3d::x3d {

enum class Encoding : uint8_t { kXml, kClassic };

// A bad value; offset is where in the text (bytes) it went wrong, for line:column.
class ValueError : public std::runtime_error {
 public:
  ValueError(size_t offset, const std::string& message)
      : std::runtime_error(message), offset(offset) {}
  size_t offset;
};

// Parses a whole value of a non-node type. For kClassic the text of an MF value is the
// contents without the brackets. Commas count as white space (both encodings allow them).
Value parse_value(FieldType type, std::string_view text, Encoding encoding);

// Appends the value's text (no brackets; the classic writer adds them). Node values are
// not text: they throw std::logic_error.
void append_value(std::string& out, const Value& value, Encoding encoding);

// About how many bytes append_value writes (for reserving the output once).
size_t text_size_estimate(const Value& value);

// Numbers, shortest text that reads back to the same value.
void append_number(std::string& out, float v);
void append_number(std::string& out, double v);
void append_number(std::string& out, int32_t v);

// Reserves out for the text of the whole scene, once (a million-atom InstancedShape is one
// field), with huge pages for a large one: the writers' first step.
void reserve_scene_text(std::string& out, const Scene& scene);

// "a \"b\"" -> "\"a \\\"b\\\"\"": a string in double quotes with \" and \\ escaped.
void append_quoted(std::string& out, std::string_view s);

// Parses a number starting at p (no leading white space); returns the end or nullptr.
const char* parse_double(const char* p, const char* end, double& out);
const char* parse_int32(const char* p, const char* end, int32_t& out);

// Text of files from before UTF-8 was the rule: bytes that are not UTF-8 (Latin-1 or
// Windows-1252 names and comments of 1990s VRML, XML declared encoding='ISO-8859-1') are
// read as Latin-1 and written to out as UTF-8; every byte when all_latin1. False (out left
// alone) when the bytes are already UTF-8 and all_latin1 is false, or have no byte >= 0x80.
bool latin1_to_utf8(std::string_view in, bool all_latin1, std::string& out);

}  // namespace sx3d::x3d

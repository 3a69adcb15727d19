// A scan of XML markup without building a tree, for what a DOM parser cannot say well: where
// a refused text first goes wrong, in words and at the fault (tinyxml2 gives an error name
// and, for an element never closed, the line of its start tag), and the tags of a text too
// deep for the parser to take whole. The X3D, CML and SLC-XML readers share it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace sx3d {

struct XmlProblem {
  size_t offset;        // into the text
  std::string message;  // "the tag <Shape is not closed by '>'"
};

struct XmlTag {
  enum Kind : uint8_t { kStart, kEnd, kEmpty };
  Kind kind;
  std::string_view name;
  size_t begin;  // the '<'
  size_t end;    // past the '>'
};

// Calls on_tag for each tag in order, passing over comments, CDATA sections, processing
// instructions and declarations (a DOCTYPE's internal subset too); stops early when on_tag
// returns false. Returns the first problem of the markup itself: a construct or a tag not
// closed, a quoted value not closed, a '<' that starts no tag. Nesting is on_tag's to check.
std::optional<XmlProblem> scan_xml(std::string_view src,
                                   const std::function<bool(const XmlTag&)>& on_tag);

// scan_xml's problems, and then those of nesting: an end tag that closes nothing or another
// element than the open one, a text that ends inside an element (the open element's place
// given as "line L, column C"). Nullopt when the scan finds nothing wrong.
std::optional<XmlProblem> find_xml_problem(std::string_view src);

}  // namespace sx3d

// Hostile input to the X3D readers, built here: deep nesting is refused with where and why,
// within a CPU-time and address-space cap that fails fast (ulimit, not a wall-clock assert),
// and garbage named for the classic encoding is said to lack its header, not to be bad XML.
#include <gtest/gtest.h>

#include <string>

#include "base/error.h"
#include "x3d/vrml.h"
#include "x3d/x3d_test_util.h"

namespace sx3d::x3d {
namespace {

using testing::run;
using testing::temp_path;

std::string nested_x3d(size_t depth) {
  std::string s = "<?xml version='1.0'?>\n<X3D profile='Full' version='4.0'><Scene>\n";
  s.reserve(s.size() + depth * 15 + 20);
  for (size_t i = 0; i < depth; ++i) s += "<Group>";
  for (size_t i = 0; i < depth; ++i) s += "</Group>";
  return s + "</Scene></X3D>\n";
}

std::string message_of(std::string_view bytes, const std::string& name) {
  ReadOptions o;
  o.name = name;
  try {
    read_scene(bytes, o);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "read without error";
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
constexpr bool kAddressSanitizer = __has_feature(address_sanitizer);
#else
constexpr bool kAddressSanitizer = false;
#endif

// The CLI on a file, with at most `seconds` of CPU and `mib` of address space (CPU only under
// ASan, whose shadow memory is terabytes of address space).
int capped_cli(const std::string& file, int seconds, int mib, std::string* out) {
  std::string caps = "ulimit -t " + std::to_string(seconds * (kAddressSanitizer ? 4 : 1));
  if (!kAddressSanitizer) caps += " && ulimit -v " + std::to_string(mib * 1024);
  return run(
      caps + " && '" SHADERX3D_CLI "' x3d2vrml '" + file + "' -o '" + temp_path("o.wrl") + "'",
      out);
}

TEST(BadInput, XmlNestedAMillionDeepIsRefusedAtTheFirstElementTooDeep) {
  // Refused while the text is scanned: before, every level was cut and parsed (44 s, 363 MiB).
  std::string text = nested_x3d(1000000);
  // X3D and Scene, then Groups: the 513th open element is the 511th Group.
  size_t column = 1 + 7 * 510;
  EXPECT_EQ(message_of(text, "deep.x3d"),
            "deep.x3d:3:" + std::to_string(column) + ": elements nested deeper than 512 levels");
  std::string file = temp_path("deep.x3d");
  write_output(file, text);
  std::string out;
  // 14 MB of input: 5 s of CPU and 512 MiB are ample for a linear refusal.
  EXPECT_EQ(capped_cli(file, 5, 512, &out), 1) << out;
  EXPECT_NE(out.find("elements nested deeper than 512 levels"), std::string::npos) << out;
}

TEST(BadInput, XmlNodesNestedPastTheNodeLimitAreRefused) {
  std::string text = nested_x3d(300);  // under the element limit, over the node limit
  EXPECT_NE(message_of(text, "deep.x3d").find("nodes nested deeper than 256 levels"),
            std::string::npos);
  // Real depths still read: 250 nested Groups (tinyxml2 alone stops at 100).
  EXPECT_EQ(message_of(nested_x3d(250), "ok.x3d"), "read without error");
}

TEST(BadInput, ClassicNestedDeepIsRefusedInBoundedTime) {
  std::string text = "#VRML V2.0 utf8\n";
  for (int i = 0; i < 400000; ++i) text += "Group { children [ ";
  EXPECT_NE(message_of(text, "deep.wrl").find("nodes nested deeper than 256 levels"),
            std::string::npos);
  std::string file = temp_path("deep.wrl");
  write_output(file, text);
  std::string out;
  EXPECT_EQ(capped_cli(file, 5, 512, &out), 1) << out;
  EXPECT_NE(out.find("nodes nested deeper than 256 levels"), std::string::npos) << out;
}

TEST(BadInput, GarbageNamedClassicLacksItsHeaderAndIsNotCalledXml) {
  std::string bytes = "hello world\n\x01\x02\x7f";
  for (const char* name : {"g.wrl", "g.x3dv", "g.wrz", "g.x3dvz", "g.wrl.gz"}) {
    SCOPED_TRACE(name);
    EXPECT_EQ(message_of(bytes, name), std::string(name) +
                                           ":1:1: expected a '#VRML V2.0 utf8' or '#X3D V4.0 "
                                           "utf8' header line");
  }
  // Named .x3d (or not named), the same bytes are XML that is not well-formed.
  EXPECT_NE(message_of(bytes, "g.x3d").find("malformed XML"), std::string::npos);
  // XML content named .wrl is still read as XML, and classic content named .x3d as classic.
  EXPECT_EQ(message_of("<?xml version='1.0'?><X3D profile='Full' version='4.0'><Scene/></X3D>",
                       "xml.wrl"),
            "read without error");
  EXPECT_EQ(message_of("#X3D V4.0 utf8\nPROFILE Full\n", "classic.x3d"), "read without error");
}

}  // namespace
}  // namespace sx3d::x3d

// The X3D XML encoding (.x3d): reading into the scene model and writing it back.
// Bytes in, data out (no file access): external prototypes are resolved through a callback.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "x3d/scene.h"

namespace sx3d::x3d {

// Returns the bytes at url (relative URLs are relative to the file being read), or nullopt
// when it does not resolve locally. The CLI gives one that reads files; the page none.
using UrlResolver = std::function<std::optional<std::string>(const std::string& url)>;

// Both readers refuse nodes nested deeper than this, with line:column: the readers, the
// writers and compare_scenes recurse once per level, and the page's WebAssembly stack is
// 1 MiB (emsdk-config/wasm.cmake), which ASan's larger frames natively also must fit in 8.
// Real scenes nest a few dozen levels (H-Anim skeletons included).
inline constexpr int kMaxNodeDepth = 256;

struct ReadOptions {
  std::string name;     // for error messages: "1CRN.x3d"
  UrlResolver resolve;  // for ExternProtoDeclare and EXTERNPROTO; empty: none resolves
  int max_extern_depth = 8;
};

// Throws sx3d::ParseError ("name:line:column: what") for malformed XML, a root that is not
// <X3D>, bad field values and USE of an unknown DEF. Unknown nodes and fields are kept, with
// a warning in Scene::warnings; so is an ExternProtoDeclare none of whose urls resolves (its
// instances stay unexpanded: instantiate() gives nothing for them, and nothing is drawn).
Scene read_x3d_xml(std::string_view bytes, const ReadOptions& options = {});

struct XmlWriteOptions {
  bool doctype = true;  // <!DOCTYPE X3D ...> for versions 3.0 to 4.0
  int indent = 2;       // spaces per level; 0 writes no line breaks between elements
};

// The X3D XML text. Fields are written as attributes, node fields as child elements
// (containerField only where it is not the child's default), DEF at the first use in
// document order and USE after.
std::string write_x3d_xml(const Scene& scene, const XmlWriteOptions& options = {});

}  // namespace sx3d::x3d

// EXTERNPROTO (classic) and ExternProtoDeclare (XML): the prototype their urls name, read
// from a local file with the reader's resolver. Both readers resolve them this way.
#pragma once

#include <cstdint>
#include <string>

#include "x3d/scene.h"
#include "x3d/x3d_xml.h"

namespace sx3d::x3d {

// Reads the first of p.url that options.resolve finds (a relative or file:// name; "#Name"
// picks the prototype, else the file's first), in either encoding, merges that file's
// scene into `scene` and returns the prototype's index there. Returns -1 when none
// resolves; `tried` then lists the urls. Each level of nesting lowers
// options.max_extern_depth, so files that name each other end.
int32_t resolve_extern_proto(Scene& scene, const ProtoDeclare& p, const ReadOptions& options,
                             std::string& tried);

}  // namespace sx3d::x3d

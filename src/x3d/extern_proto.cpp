#include "x3d/extern_proto.h"

#include <optional>

#include "x3d/prototypes.h"
#include "x3d/vrml.h"

namespace sx3d::x3d {

int32_t resolve_extern_proto(Scene& scene, const ProtoDeclare& p, const ReadOptions& options,
                             std::string& tried) {
  tried.clear();
  for (const std::string& url : p.url) {
    size_t hash = url.find('#');
    std::string file = url.substr(0, hash);
    std::string wanted = hash == std::string::npos ? "" : url.substr(hash + 1);
    if (!tried.empty()) tried += ", ";
    tried += url;
    if (file.empty() || !options.resolve || options.max_extern_depth <= 0) continue;
    if (file.find("://") != std::string::npos && file.rfind("file://", 0) != 0) continue;
    std::optional<std::string> bytes = options.resolve(file);
    if (!bytes) continue;
    ReadOptions sub = options;
    sub.name = file;
    sub.max_extern_depth = options.max_extern_depth - 1;
    Scene other = read_scene(*bytes, sub);
    int found = -1;
    for (const Statement& s : other.root)
      if (s.kind == Statement::kProto && !other.protos[static_cast<size_t>(s.index)].external &&
          (wanted.empty() || other.protos[static_cast<size_t>(s.index)].name == wanted)) {
        found = s.index;
        if (wanted.empty()) break;
      }
    if (found < 0) continue;
    MergeOffsets off = merge_scene(scene, std::move(other));
    return found + off.protos;
  }
  return -1;
}

}  // namespace sx3d::x3d

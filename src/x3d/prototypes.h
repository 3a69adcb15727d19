// Prototypes across scenes: merging one scene into another (for an EXTERNPROTO's file) and
// expanding a ProtoInstance into its body for a renderer.
#pragma once

#include <cstdint>
#include <vector>

#include "x3d/scene.h"

namespace sx3d::x3d {

struct MergeOffsets {
  int32_t nodes = 0, protos = 0, routes = 0, comments = 0;
};

// Appends other's nodes, prototypes, routes and comments to into (ids shifted by the offsets
// returned); other's root statements are not added to into's root.
MergeOffsets merge_scene(Scene& into, Scene other);

// Expands a ProtoInstance: copies its prototype's body (recursively expanding nested
// instances), applies IS connections with the instance's field values or the interface
// defaults, and returns the new body root nodes (the first one is the instance's node type;
// the rest are only for their side effects, as X3D says). Extern prototypes use their
// resolved declaration. Returns {} for an instance of an unknown prototype.
std::vector<NodeId> instantiate(Scene& scene, NodeId instance);

}  // namespace sx3d::x3d

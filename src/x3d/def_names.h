// DEF names in a reader's scope.
#pragma once

#include <string>
#include <unordered_map>

#include "x3d/scene.h"

namespace sx3d::x3d {

// A reader's scope gets node id's DEF name. Given again (VRML97 allows it, X3D not), the
// node takes a name of its own (name_2, name_3, ..., the first the scope does not hold;
// next_suffix remembers where each name's search ended, so n repeats cost n tries) and the
// old name means it from here, as VRML97 has it. Returns the warning to give, or "".
std::string enter_def_name(Scene& scene, NodeId id, std::unordered_map<std::string, NodeId>& defs,
                           std::unordered_map<std::string, int>& next_suffix);

}  // namespace sx3d::x3d

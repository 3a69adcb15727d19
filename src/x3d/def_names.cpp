#include "x3d/def_names.h"

namespace sx3d::x3d {

std::string enter_def_name(Scene& scene, NodeId id, std::unordered_map<std::string, NodeId>& defs,
                           std::unordered_map<std::string, int>& next_suffix) {
  std::string def = scene.node(id).def;
  std::string warning;
  if (defs.count(def)) {
    int& k = next_suffix.try_emplace(def, 2).first->second;
    std::string own;
    do own = def + "_" + std::to_string(k++);
    while (defs.count(own));
    warning = "DEF '" + def + "' again: this node is '" + own +
              "' here (X3D gives a name to one node); USE and ROUTE after here mean it";
    scene.node(id).def = own;
    defs[own] = id;
  }
  defs[def] = id;
  return warning;
}

}  // namespace sx3d::x3d

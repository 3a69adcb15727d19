// The canonical comparison of two scenes that the round-trip, real-file and XSLT tests use,
// and counts for tests and reports.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "x3d/scene.h"

namespace sx3d::x3d {

struct CompareOptions {
  double tolerance = 1e-4;  // absolute, and relative for large values
  bool compare_def_names = true;
  // Profile, components, meta and the head's comments. VRML97 has none of them; its writer
  // puts the head's comments with the scene's, so without the head those go unchecked too.
  bool compare_head = true;
  bool defaults_equal_absent = true;  // a field set to its default equals the field left out
  // META's attributes besides name and content (http-equiv, lang, dir, scheme): the XML
  // encoding has them, the classic encoding's META statement does not.
  bool compare_meta_attributes = false;
};

// Nullopt when the scenes are the same (same statements, node types, fields and values within
// the tolerance, same DAG shape, same comments as xml_comment_text() and white space runs
// leave them), else a description of the first difference with its path
// ("Scene/Transform[2]/children/Shape: field radius 1 vs 1.5").
std::optional<std::string> compare_scenes(const Scene& a, const Scene& b,
                                          const CompareOptions& options = {});

// Counts for tests and reports.
struct SceneStats {
  size_t nodes = 0, protos = 0, routes = 0, instances = 0, unknown_nodes = 0;
};
SceneStats stats(const Scene& scene);

}  // namespace sx3d::x3d

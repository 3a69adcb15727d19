// Operations on whole scenes: merging one into another, expanding prototype instances for
// a renderer, and the canonical comparison the round-trip and XSLT tests use.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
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

// n's metadata field when it holds nodes (the writers put it before the other fields).
const Field* metadata_nodes(const Node& n);

// Where each comment of n goes, in n.comments' order: -1 at the start of the body (also
// before the first child, and when the child it names is not one of n's children), else the
// index, among n's child nodes (metadata first, then the node fields in order, as the XML
// writer writes them), of the child it comes before (the first time, if it is there twice);
// the number of children for kCommentAtEnd (-1 when there are none).
std::vector<int> comment_places(const Node& n);

// n's comments as a writer places them: start() at the start of the body, take(child) before
// that child (the first time it is asked; a child written twice has them once), end() after
// the last child. A comment whose child n does not have is at the start.
class ChildComments {
 public:
  explicit ChildComments(const Node& n);
  const std::vector<const std::string*>& start() const { return start_; }
  const std::vector<const std::string*>& end() const { return end_; }
  std::vector<const std::string*> take(NodeId child);

 private:
  std::vector<const std::string*> start_, end_;
  std::unordered_map<NodeId, std::vector<const std::string*>> before_;
};

// A reader's scope gets node id's DEF name. Given again (VRML97 allows it, X3D not), the
// node takes a name of its own (name_2, name_3, ..., the first the scope does not hold;
// next_suffix remembers where each name's search ended, so n repeats cost n tries) and the
// old name means it from here, as VRML97 has it. Returns the warning to give, or "".
std::string enter_def_name(Scene& scene, NodeId id, std::unordered_map<std::string, NodeId>& defs,
                           std::unordered_map<std::string, int>& next_suffix);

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

// Script and shader text inline in a url value, as X3D allows: a data: URL ("data:x-shader/
// x-vertex,<source>", which X_ITE requires and we write) or, as older files have it, the bare
// source. Percent escapes are decoded only when all of them are well formed (X_ITE's rule:
// "a % b" in GLSL stays as it is). Nullopt for a plain URL of an external file.
std::optional<std::string> inline_source(std::string_view url);

// The url entry the sourceCode (the XML encoding's CDATA) of a Script, ShaderPart or
// ShaderProgram stands for, as the classic encodings have it: "ecmascript:...", "data:..."
// without the white space around it. compare_scenes takes a node with sourceCode and one with
// that entry first in its url as the same.
std::string script_code_url(std::string_view source_code);
// Whether n is one of those three (built in), whose CDATA is code.
bool holds_code(const Node& n);

// Comment text as an XML comment can hold it: "--" inside and a '-' at the end are not
// allowed there, so a classic "#-----" line becomes "- - -"; control characters (but tab
// and line ends) become spaces. Otherwise unchanged.
std::string xml_comment_text(std::string_view text);

// The data: URL our writers put in a ShaderPart (X_ITE reads nothing else inline).
std::string shader_data_url(bool vertex, std::string_view source);

}  // namespace sx3d::x3d

// Where a node's comments go among its children, for the readers, the writers and the scene
// comparison; and comment text that an XML comment can hold.
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "x3d/scene.h"

namespace sx3d::x3d {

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

// Comment text as an XML comment can hold it: "--" inside and a '-' at the end are not
// allowed there, so a classic "#-----" line becomes "- - -"; control characters (but tab
// and line ends) become spaces. Otherwise unchanged.
std::string xml_comment_text(std::string_view text);

}  // namespace sx3d::x3d

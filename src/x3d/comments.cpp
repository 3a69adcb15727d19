#include "x3d/comments.h"

namespace sx3d::x3d {

namespace {

// Calls visit(child) for n's child nodes in comment_places' order; returns their count.
template <typename Visit>
int for_each_child(const Node& n, Visit&& visit) {
  int count = 0;
  auto field = [&](const Field& f) {
    for (NodeId child : f.value.nodes())
      if (child != kNoNode) visit(child, count++);
  };
  const Field* metadata = metadata_nodes(n);
  if (metadata) field(*metadata);
  for (const Field& f : n.fields)
    if (&f != metadata && scalar_kind(f.value.type) == ScalarKind::kNode) field(f);
  return count;
}

}  // namespace

const Field* metadata_nodes(const Node& n) {
  const Field* metadata = n.find("metadata");
  return metadata && scalar_kind(metadata->value.type) == ScalarKind::kNode ? metadata : nullptr;
}

std::vector<int> comment_places(const Node& n) {
  std::vector<int> out(n.comments.size(), -1);
  if (n.comments.empty()) return out;
  std::unordered_map<NodeId, int> first;
  int children = for_each_child(n, [&](NodeId c, int k) { first.emplace(c, k); });
  for (size_t i = 0; i < n.comments.size(); ++i) {
    NodeId b = n.comments[i].before;
    if (b == kCommentAtEnd) {
      out[i] = children;
    } else if (auto it = first.find(b); it != first.end()) {
      out[i] = it->second;
    }
    // Before the first child is the start (XML has nothing between them but declarations
    // and IS, which go first), and so is the end of a node without children.
    if (out[i] == 0) out[i] = -1;
  }
  return out;
}

ChildComments::ChildComments(const Node& n) {
  if (n.comments.empty()) return;
  std::vector<int> places = comment_places(n);
  for (size_t i = 0; i < places.size(); ++i) {
    const NodeComment& c = n.comments[i];
    if (places[i] < 0)
      start_.push_back(&c.text);
    else if (c.before == kCommentAtEnd)
      end_.push_back(&c.text);
    else
      before_[c.before].push_back(&c.text);
  }
}

std::vector<const std::string*> ChildComments::take(NodeId child) {
  if (before_.empty()) return {};
  auto it = before_.find(child);
  if (it == before_.end()) return {};
  std::vector<const std::string*> out = std::move(it->second);
  before_.erase(it);
  return out;
}

std::string xml_comment_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '-' && !out.empty() && out.back() == '-') out += ' ';
    // XML 1.0 allows no control characters but tab and line ends, in a comment neither.
    bool control = static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r';
    out += control ? ' ' : c;
  }
  if (!out.empty() && out.back() == '-') out += ' ';
  return out;
}

}  // namespace sx3d::x3d

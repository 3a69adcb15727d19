// The SLC's bounds on hostile input, in one place. The front end (preprocessor, parser, the
// XML reader) refuses what exceeds them with line:column and words, so the later passes
// (checker, lowering, writers), which recurse over the tree, may rely on them: a tree that
// reaches them is at most kMaxNesting deep, plus the few levels that lowering adds.
#pragma once

#include <cstddef>
#include <string>

namespace sx3d::slc {

// How deep statements and expressions may nest, together: blocks and control statements,
// parentheses, operators, calls, casts, initialiser lists and nested struct definitions,
// also #if groups and #if expressions. A left-to-right operator chain (a + b + c ...) counts
// one level per operator, since it is a tree that deep. Real shaders stay below 40; each
// level costs the recursive passes about a kilobyte of stack (the page's module has 1 MiB).
inline constexpr int kMaxNesting = 256;

// The largest input text (or SLC-XML) convert() takes, checked before any work; #include'd
// text counts towards it. The shader library's largest file is under 10 KiB.
inline constexpr size_t kMaxInputBytes = size_t{1} << 20;

// "expression nested deeper than 256 levels (parentheses, operators, calls)" and the like:
// what is about what nests ("expression", "statements", "#if groups").
inline std::string too_deep_message(const std::string& what, const std::string& which) {
  return what + " nested deeper than " + std::to_string(kMaxNesting) + " levels" +
         (which.empty() ? "" : " (" + which + ")");
}

}  // namespace sx3d::slc

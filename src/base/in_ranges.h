// Runs a long pass as calls over ranges of a few thousand items, one call per range.
// Why: a WebAssembly engine (V8) runs a call in its baseline tier until the call returns, so a
// single call over a million atoms never uses the optimized code. The pass should be marked
// noinline, so that each range really is a call of its own. Natively this costs nothing.
#pragma once

#include <algorithm>
#include <cstddef>

namespace sx3d {

inline constexpr size_t kItemsPerCall = 4096;

// pass(begin, end) for consecutive ranges that cover [0, n).
template <typename Pass>
void in_ranges(size_t n, Pass&& pass) {
  for (size_t begin = 0; begin < n; begin += kItemsPerCall)
    pass(begin, std::min(n, begin + kItemsPerCall));
}

}  // namespace sx3d

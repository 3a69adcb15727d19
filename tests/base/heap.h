// The heap as the tests measure it: every operator new of this program counted (bytes in use,
// the peak since reset), so that a bound on memory is asserted on bytes, not on time.
#pragma once

#include <cstddef>

namespace sx3d::test {

size_t heap_in_use();
size_t heap_peak();
void reset_heap_peak();  // peak := in use

}  // namespace sx3d::test

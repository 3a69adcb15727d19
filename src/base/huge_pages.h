// Transparent huge pages for large buffers written once.
#pragma once

#include <cstddef>

namespace sx3d {

// Asks the kernel to back the whole 2 MiB pages inside [p, p + bytes) with transparent huge
// pages (Linux, where THP is in "madvise" mode; elsewhere nothing), for buffers of many
// megabytes that are written once: the output text of a million atoms (about 100 MB) and the
// instanced profile's per-instance arrays. First touches of 4 KiB pages dominate writing such
// a buffer (on the machines here 3.4 ns a byte, against 0.15 with huge pages). Below 2 MiB it
// does nothing.
void advise_huge_pages(const void* p, size_t bytes);

}  // namespace sx3d

#include "mcl/project/allocator.h"

// Any C library header defines __GLIBC__ (through <features.h>); without one before the test
// below, the settings compiled to nothing.
#include <cstdlib>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace mcl::project {

void keepFreedMemoryForReuse() {
#if defined(__GLIBC__)
  // Free memory at the top of the heap is returned only past 128 MiB (default: 128 KiB, raised
  // dynamically); blocks under 32 MiB (the most glibc allows here) come from the heap, not from
  // mmap, so that freeing them keeps them.
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
#endif
}

}  // namespace mcl::project

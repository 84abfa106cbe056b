#include "mcl/project/allocator.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace mcl::project {

void keepFreedMemoryForReuse() {
#if defined(__GLIBC__)
  // Allocations up to 256 MB from the heap, and no trimming below that: the limits on what one
  // part may hold (LoadLimits) keep a run's peak far below it.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

}  // namespace mcl::project

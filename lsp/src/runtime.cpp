#include "mcl/lsp/runtime.h"

#include <malloc.h>

namespace mcl::lsp {

void keepFreedMemoryForReuse() {
  // Free memory at the top of the heap is returned only past 128 MiB (default: 128 KiB, raised
  // dynamically); blocks under 32 MiB (the most glibc allows here) come from the heap, not from
  // mmap, so that freeing them keeps them.
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
}

}  // namespace mcl::lsp

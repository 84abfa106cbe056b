#include "mcl/project/allocator.h"

// Any C library header defines __GLIBC__ (through <features.h>); without one before the test
// below, the settings compiled to nothing.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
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

// Under AddressSanitizer malloc is the sanitizer's, not glibc's heap: nothing to arrange.
#if defined(__SANITIZE_ADDRESS__)
#define MCL_GLIBC_HEAP 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MCL_GLIBC_HEAP 0
#endif
#endif
#ifndef MCL_GLIBC_HEAP
#define MCL_GLIBC_HEAP 1
#endif

namespace {
void* keptHead = nullptr;  // held here, so that a leak checker sees it is kept on purpose
}  // namespace

bool startHeapOnHugePages() {
#if defined(__GLIBC__) && defined(MADV_HUGEPAGE) && MCL_GLIBC_HEAP
  constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
  constexpr std::size_t kSpan = std::size_t{2} * kHugePage;
  // A block this large comes from the top of glibc's heap (brk): it reserves the span, aligned,
  // without touching it (only the headers at its two ends are written).
  void* probe = std::malloc(kSpan + kHugePage);
  if (!probe) return false;
  const auto begin = reinterpret_cast<std::uintptr_t>(probe);
  const std::uintptr_t aligned = (begin + kHugePage - 1) & ~(kHugePage - 1);
  // Before anything touches the span: its first touch then maps a whole huge page.
  const bool marked = madvise(reinterpret_cast<void*>(aligned), kSpan, MADV_HUGEPAGE) == 0;
  // Shrunk in place to end where the span begins, the block keeps the unaligned head out of
  // use (address space only, never touched) and hands the rest back to the top of the heap, so
  // the blocks that follow are carved from the span. A block of n bytes takes n + 8 in steps of
  // 16, at least 32; freeing it instead could merge it with free blocks before it.
  const std::size_t head = std::max<std::size_t>(aligned - begin + 16, 32);
  keptHead = std::realloc(probe, head - 8);  // shrinks in place; kept for good
  return marked;
#else
  return false;
#endif
}

}  // namespace mcl::project

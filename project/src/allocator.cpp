#include "mcl/project/allocator.h"

// Any C library header defines __GLIBC__ (through <features.h>); without one before the test
// below, the settings compiled to nothing.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#if defined(__GLIBC__)
#include <link.h>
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

bool startHeapOnHugePages() {
#if defined(__GLIBC__) && defined(MADV_HUGEPAGE)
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
  [[maybe_unused]] void* const kept = std::realloc(probe, head - 8);  // shrinks in place; kept for good
  return marked;
#else
  return false;
#endif
}

#if defined(__GLIBC__) && defined(MADV_POPULATE_READ)
namespace {

std::uintptr_t pageDown(std::uintptr_t a) { return a & ~std::uintptr_t(4095); }
std::uintptr_t pageUp(std::uintptr_t a) { return pageDown(a + 4095); }

void populate(std::uintptr_t begin, std::uintptr_t end, int advice) {
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, advice);
}

// The program's own segments (the first object listed): code and constants read, data written.
// The part of the writable segment that becomes read-only after relocation (RELRO) is only read.
int populateSegments(dl_phdr_info* info, std::size_t, void*) {
  std::uintptr_t relroBegin = 0, relroEnd = 0;
  for (int i = 0; i < info->dlpi_phnum; ++i)
    if (info->dlpi_phdr[i].p_type == PT_GNU_RELRO) {
      relroBegin = info->dlpi_addr + info->dlpi_phdr[i].p_vaddr;
      relroEnd = relroBegin + info->dlpi_phdr[i].p_memsz;
    }
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const auto& segment = info->dlpi_phdr[i];
    if (segment.p_type != PT_LOAD) continue;
    const std::uintptr_t begin = info->dlpi_addr + segment.p_vaddr, end = begin + segment.p_memsz;
    if (!(segment.p_flags & PF_W)) {
      populate(pageDown(begin), pageUp(end), MADV_POPULATE_READ);
      continue;
    }
    // Only whole pages of the data are written: a page shared with RELRO would refuse the write.
    const std::uintptr_t data = std::max(begin, relroEnd);
    if (relroEnd > begin && relroBegin < end) populate(pageDown(std::max(begin, relroBegin)), pageUp(relroEnd), MADV_POPULATE_READ);
    populate(pageUp(data), pageUp(end), MADV_POPULATE_WRITE);
  }
  return 1;  // the program only, not the libraries a dynamic one loads
}

}  // namespace
#endif

void prefaultProgramImage() {
#if defined(__GLIBC__) && defined(MADV_POPULATE_READ)
  dl_iterate_phdr(populateSegments, nullptr);
#endif
}

}  // namespace mcl::project

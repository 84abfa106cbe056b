// How a tool's process asks the C library's allocator to behave, set once at the start of main().
#pragma once

namespace mcl::project {

// For a short-lived run over many part files (mcl-check, mcl-part, mcl-gen): large buffers come
// from the heap and stay there for the next file instead of being mapped and unmapped per file.
// Each unmap of a multi-threaded process costs every core a TLB shoot-down, and each fresh map
// costs a page fault per page touched; on a cold check of 31 parts that was a third of the CPU
// time (docs/performance.md). Memory is returned when the process ends, moments later.
void keepFreedMemoryForReuse();

}  // namespace mcl::project

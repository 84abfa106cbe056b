// How a program's allocator (glibc's) treats freed memory, set once at the start of main() by
// each tool and by mcl-lsp: process-wide, so never by library code, which may be embedded in a
// process that tunes its allocator differently.
#pragma once

namespace mcl::project {

// Keep freed memory for reuse instead of handing it back to the system. Memory handed back comes
// again as page faults, and unmapping it costs every core of a multi-threaded process a TLB
// shoot-down:
// - a check reads one part after another into buffers of about the same size (the cold check of
//   31 .glb parts spent a third of its CPU time so);
// - the language server frees and rebuilds a program of about the same size on every edit (an
//   edit outside every rule of a 20 000-line file: p50 14.4 → 12.9 ms in bench_lsp).
// The resident size then stays at its peak, which the process reaches anyway.
void keepFreedMemoryForReuse();

// For a short-lived tool, after keepFreedMemoryForReuse(): the next 4 MiB of the heap are backed
// by transparent huge pages where the system allows them (madvise mode). A fresh process pays a
// page fault for every 4 KiB it touches, on a virtual machine several microseconds each; a check
// that reads 31 parts touched ~350 pages. A huge page costs one fault and up to 2 MiB resident.
// False when the system has no such pages to offer (or the C library is not glibc).
bool startHeapOnHugePages();

}  // namespace mcl::project

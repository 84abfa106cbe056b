// Process-wide settings of the mcl-lsp program, made at its start-up (not by the protocol code,
// which may be embedded in a process that tunes its allocator differently).
#pragma once

namespace mcl::lsp {

// Tells the allocator (glibc) to keep freed memory for reuse instead of handing it back to the
// system after every edit: each re-analysis frees the earlier program and builds a new one of
// about the same size, and memory handed back comes again as page faults (an edit outside every
// rule of a 20 000-line file: p50 14.4 → 12.9 ms in bench_lsp). The server's resident size then
// stays at its peak, which it reaches anyway. mcl-lsp calls it first; bench_lsp too, to measure the same.
void keepFreedMemoryForReuse();

}  // namespace mcl::lsp

// project::keepFreedMemoryForReuse: with glibc, a large block comes from the heap and freeing it
// keeps it there, so the next part read into a buffer of that size faults in no fresh pages.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdlib>
#include <unistd.h>

#include "mcl/project/allocator.h"
#include "sanitizers.h"

#if defined(__GLIBC__) && !MCL_UNDER_ASAN
TEST_CASE("keepFreedMemoryForReuse serves large blocks from the heap and keeps them when freed", "[allocator]") {
  mcl::project::keepFreedMemoryForReuse();
  // Above glibc's default mmap threshold (128 KiB, raised dynamically by the blocks freed so
  // far) and below the 32 MiB the setting asks for.
  const std::size_t size = std::size_t(24) << 20;
  char* block = static_cast<char*>(std::malloc(size));
  REQUIRE(block != nullptr);
  block[0] = block[size - 1] = 1;
  // Compared as integers: Catch would print a char* as a C string.
  const auto blockEnd = reinterpret_cast<std::uintptr_t>(block + size);
  const auto heapEnd = reinterpret_cast<std::uintptr_t>(sbrk(0));
  CHECK(blockEnd <= heapEnd);  // not a mapping of its own
  std::free(block);
  CHECK(reinterpret_cast<std::uintptr_t>(sbrk(0)) == heapEnd);  // not handed back by trimming the heap
}
#endif

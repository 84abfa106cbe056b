// project::keepFreedMemoryForReuse: with glibc, a large block comes from the heap and freeing it
// keeps it there, so the next part read into a buffer of that size faults in no fresh pages.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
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

namespace {
// The VmFlags line of the mapping of /proc/self/smaps that holds `address`.
std::string flagsOfMappingHolding(std::uintptr_t address) {
  std::ifstream smaps("/proc/self/smaps");
  bool inside = false;
  for (std::string line; std::getline(smaps, line);) {
    std::uintptr_t begin = 0, end = 0;
    char dash = 0;
    std::istringstream range(line);
    if (line.find(':') > line.find(' ') && (range >> std::hex >> begin >> dash >> end) && dash == '-') {
      inside = begin <= address && address < end;
    } else if (inside && line.rfind("VmFlags:", 0) == 0) {
      return line;
    }
  }
  return {};
}
}  // namespace

TEST_CASE("startHeapOnHugePages marks the heap the next blocks come from for huge pages", "[allocator]") {
  mcl::project::keepFreedMemoryForReuse();
  if (!mcl::project::startHeapOnHugePages()) {
    WARN("not checked: the system has no transparent huge pages");
    return;
  }
  // Larger than any free block this process could hold yet: carved from the top of the heap.
  char* block = static_cast<char*>(std::malloc(std::size_t(1) << 20));
  REQUIRE(block != nullptr);
  const std::string flags = flagsOfMappingHolding(reinterpret_cast<std::uintptr_t>(block));
  INFO(flags);
  CHECK(flags.find(" hg") != std::string::npos);  // MADV_HUGEPAGE
  std::free(block);
}
#endif

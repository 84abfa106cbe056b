// project::keepFreedMemoryForReuse: with glibc, a large block comes from the heap and freeing it
// keeps it there, so the next part read into a buffer of that size faults in no fresh pages.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <link.h>
#include <sys/mman.h>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>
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

namespace {
// The size and the resident size (KiB) of the mapping of /proc/self/smaps that holds `address`.
struct MappingSizes {
  std::size_t size = 0, resident = 0;
};
MappingSizes sizesOfMappingHolding(std::uintptr_t address) {
  std::ifstream smaps("/proc/self/smaps");
  bool inside = false;
  MappingSizes sizes;
  for (std::string line; std::getline(smaps, line);) {
    std::uintptr_t begin = 0, end = 0;
    char dash = 0;
    std::istringstream range(line);
    if (line.find(':') > line.find(' ') && (range >> std::hex >> begin >> dash >> end) && dash == '-') {
      if (inside) break;
      inside = begin <= address && address < end;
    } else if (inside && line.rfind("Size:", 0) == 0) {
      sizes.size = std::stoul(line.substr(5));
    } else if (inside && line.rfind("Rss:", 0) == 0) {
      sizes.resident = std::stoul(line.substr(4));
    }
  }
  return sizes;
}

// The program's segments that are not written: its code and constants.
int readOnlySegments(dl_phdr_info* info, std::size_t, void* out) {
  auto* segments = static_cast<std::vector<std::pair<std::uintptr_t, std::uintptr_t>>*>(out);
  for (int i = 0; i < info->dlpi_phnum; ++i)
    if (info->dlpi_phdr[i].p_type == PT_LOAD && !(info->dlpi_phdr[i].p_flags & PF_W)) {
      const std::uintptr_t begin = info->dlpi_addr + info->dlpi_phdr[i].p_vaddr;
      segments->emplace_back(begin, begin + info->dlpi_phdr[i].p_memsz);
    }
  return 1;
}
}  // namespace

TEST_CASE("prefaultProgramImage maps all of the program's code and constants", "[allocator]") {
  std::vector<std::pair<std::uintptr_t, std::uintptr_t>> segments;
  dl_iterate_phdr(readOnlySegments, &segments);
  REQUIRE_FALSE(segments.empty());
  const auto first = segments.front().first & ~std::uintptr_t(4095);
  if (madvise(reinterpret_cast<void*>(first), 4096, MADV_POPULATE_READ) != 0) {
    WARN("not checked: the kernel does not populate mappings on advice (Linux < 5.14)");
    return;
  }
  auto residentKilobytes = [&] {
    std::size_t size = 0, resident = 0;
    for (const auto& [begin, end] : segments) {
      const MappingSizes sizes = sizesOfMappingHolding(begin + (end - begin) / 2);
      size += sizes.size;
      resident += sizes.resident;
    }
    return std::make_pair(size, resident);
  };
  const auto [sizeBefore, residentBefore] = residentKilobytes();
  mcl::project::prefaultProgramImage();
  const auto [size, resident] = residentKilobytes();
  INFO("resident before " << residentBefore << " of " << sizeBefore << " KiB, after " << resident << " of " << size);
  CHECK(size > 400);
  CHECK(resident == size);
}
#endif

// A .glb file split into its two chunks, checking the container's framing on the way.
#pragma once
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <string>

#include <nlohmann/json.hpp>

namespace mcl::test {

struct GlbChunks {
  std::string json;  // the JSON chunk's text, padding included
  std::string bin;   // the BIN chunk, empty when the file has none
};

inline std::uint32_t readU32(const std::string& bytes, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;
}

inline GlbChunks splitGlb(const std::string& bytes) {
  REQUIRE(bytes.size() >= 20);
  REQUIRE(bytes.compare(0, 4, "glTF") == 0);
  REQUIRE(readU32(bytes, 4) == 2);
  REQUIRE(readU32(bytes, 8) == bytes.size());
  const std::uint32_t jsonLength = readU32(bytes, 12);
  REQUIRE(bytes.compare(16, 4, "JSON") == 0);
  REQUIRE(jsonLength % 4 == 0);
  REQUIRE(20 + std::size_t{jsonLength} <= bytes.size());
  GlbChunks chunks;
  chunks.json = bytes.substr(20, jsonLength);
  const std::size_t binHeader = 20 + std::size_t{jsonLength};
  if (binHeader < bytes.size()) {
    const std::uint32_t binLength = readU32(bytes, binHeader);
    REQUIRE(bytes.compare(binHeader + 4, 4, std::string("BIN\0", 4)) == 0);
    REQUIRE(binHeader + 8 + binLength == bytes.size());
    chunks.bin = bytes.substr(binHeader + 8, binLength);
  }
  return chunks;
}

}  // namespace mcl::test

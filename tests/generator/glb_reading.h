// Reads back the .glb files the tests write: the header, the JSON chunk and the BIN chunk, each
// length checked.
#pragma once
#include <cstdint>
#include <cstring>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

namespace mcl::test {

inline std::uint32_t readU32(const std::string& bytes, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;
}

struct Glb {
  nlohmann::json json;
  std::string bin;
};

inline Glb parseGlb(const std::string& bytes) {
  REQUIRE(bytes.size() >= 20);
  REQUIRE(bytes.compare(0, 4, "glTF") == 0);
  REQUIRE(readU32(bytes, 4) == 2);
  REQUIRE(readU32(bytes, 8) == bytes.size());
  const std::uint32_t jsonLength = readU32(bytes, 12);
  REQUIRE(bytes.compare(16, 4, "JSON") == 0);
  REQUIRE(jsonLength % 4 == 0);
  Glb glb;
  glb.json = nlohmann::json::parse(bytes.substr(20, jsonLength));
  const std::size_t binHeader = 20 + jsonLength;
  if (binHeader < bytes.size()) {
    const std::uint32_t binLength = readU32(bytes, binHeader);
    REQUIRE(bytes.compare(binHeader + 4, 4, std::string("BIN\0", 4)) == 0);
    REQUIRE(binHeader + 8 + binLength == bytes.size());
    glb.bin = bytes.substr(binHeader + 8, binLength);
  }
  return glb;
}

}  // namespace mcl::test

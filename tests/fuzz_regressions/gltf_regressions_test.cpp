// Regressions of the glTF reader: every input in fuzz/corpus/gltf/ (the fuzz target's seeds and
// the inputs fuzzing found) is read under the fuzz target's limits, and must either load into a
// consistent part or be refused with a message — the invariants fuzz/fuzz_gltf.cpp checks.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "mcl/engine/gltf.h"
#include "read_file.h"

using namespace mcl;

TEST_CASE("glTF: the fuzz corpus and its regressions load or are refused cleanly", "[gltf][regression]") {
  const std::filesystem::path folder = std::filesystem::path(MCL_SOURCE_DIR) / "fuzz" / "corpus" / "gltf";
  REQUIRE(std::filesystem::is_directory(folder));
  std::vector<std::filesystem::path> inputs;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.is_regular_file()) inputs.push_back(entry.path());
  std::sort(inputs.begin(), inputs.end());
  REQUIRE(inputs.size() >= 3);
  std::size_t loaded = 0;
  for (const auto& input : inputs) {
    INFO(input.filename().string());
    engine::LoadLimits limits;
    limits.maxTriangles = 1'000'000;
    limits.maxPositions = 1'000'000;
    limits.maxNodeVisits = 100'000;
    engine::LoadError error;
    auto part = engine::loadGltfBytes(test::readFile(input), "no-such-fuzz-folder/fuzz.glb", error, limits);
    if (!part) {
      INFO("refused: " << error.message);
      CHECK_FALSE(error.message.empty());
      CHECK_FALSE(error.notFound);
      continue;
    }
    ++loaded;
    const std::size_t n = part->positions.size();
    REQUIRE(part->indices.size() % 3 == 0);
    for (auto i : part->indices) REQUIRE(i < n);
    CHECK(part->normals.size() == n);
    CHECK(part->colors.size() == n);
    for (const auto& p : part->positions) REQUIRE((std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)));
    for (const auto& key : part->shapeKeys) CHECK(key.positionDeltas.size() == n);
  }
  // The seeds copied from tests/gltf/synthetic/ are valid parts.
  CHECK(loaded >= 3);
}

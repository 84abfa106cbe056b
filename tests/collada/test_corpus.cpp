// Every file of the public corpus loads, or is refused with a clear error; none crashes or hangs.
#include <chrono>
#include <cmath>
#include <filesystem>

#include <catch2/catch.hpp>

#include "collada_test_support.h"

namespace fs = std::filesystem;
using namespace collada_test;

namespace {

void checkPartIsSound(const mcl::engine::Part& part) {
  const std::size_t n = part.positions.size();
  REQUIRE(part.normals.size() == n);
  REQUIRE(part.colors.size() == n);
  REQUIRE(part.positionIndex.size() == n);
  REQUIRE((part.texcoords.empty() || part.texcoords.size() == n));
  REQUIRE(part.indices.size() % 3 == 0);
  for (auto i : part.indices) REQUIRE(i < n);
  for (std::size_t v = 0; v < n; ++v) {
    REQUIRE(std::isfinite(part.positions[v].x + part.positions[v].y + part.positions[v].z));
    REQUIRE(glm::length(part.normals[v]) == Approx(1.0f).epsilon(1e-3));
  }
  for (const auto& key : part.shapeKeys) {
    REQUIRE(key.positionDeltas.size() == n);
    REQUIRE((key.normalDeltas.empty() || key.normalDeltas.size() == n));
  }
  for (const auto& anchor : part.colorAnchors)
    for (auto v : anchor.vertices) REQUIRE(v < n);
}

}  // namespace

TEST_CASE("every corpus file loads or is refused with a located, readable error", "[collada][corpus]") {
  if (!corpusAvailable()) {
    WARN("shared corpus not found at " MCL_SHARED_CORPUS "; corpus sweep skipped");
    return;
  }
  std::size_t loaded = 0, refused = 0;
  for (const auto& entry : fs::recursive_directory_iterator(MCL_SHARED_CORPUS)) {
    if (!entry.is_regular_file()) continue;
    std::string extension = entry.path().extension().string();
    for (auto& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (extension != ".dae" && extension != ".zae") continue;
    const std::string path = entry.path().string();
    mcl::engine::LoadError error;
    const auto start = std::chrono::steady_clock::now();
    const auto part = mcl::engine::loadColladaFile(path, error);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    INFO(path << ": " << (part ? "loaded" : error.format()));
    CHECK(seconds < 5.0);
    if (part) {
      ++loaded;
      checkPartIsSound(*part);
    } else {
      ++refused;
      CHECK(error.message.size() > 10);
      CHECK(error.path == path);
      CHECK_FALSE(error.notFound);
    }
  }
  INFO(loaded << " loaded, " << refused << " refused");
  CHECK(loaded > 0);
  CHECK(loaded > 4 * refused);  // refusing is for broken files, not a way out
}

TEST_CASE("exporter quirks of the corpus load", "[collada][corpus]") {
  if (!corpusAvailable()) return;
  // UTF-16 and BOM variants of one cube give the same part.
  const auto utf16 = load(corpus("assimp-collada/cube_UTF16LE.dae"));
  const auto bom = load(corpus("assimp-collada/cube_UTF8BOM.dae"));
  CHECK(utf16->triangleCount() == bom->triangleCount());
  CHECK(utf16->triangleCount() > 0);
  CHECK(utf16->boundsMax == bom->boundsMax);
  // A locale's decimal comma in <unit meter="0,010000"> (3ds Max).
  const auto comma = load(corpus("assimp-collada/earthCylindrical.DAE"));
  CHECK(comma->triangleCount() > 0);
  for (const char* file : {"assimp-collada/duck.dae", "assimp-collada/ConcavePolygon.dae", "assimp-collada/cube_tristrips.dae",
                           "assimp-collada/teapot_instancenodes.DAE", "assimp-collada/cube_emptyTags.dae"}) {
    INFO(file);
    CHECK(load(corpus(file))->triangleCount() > 0);
  }
}

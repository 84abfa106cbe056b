// Khronos conformance: every morph case with a baked `_reference` file, evaluated at the weights
// stored in the file, must give the reference geometry.
#include <filesystem>
#include <map>

#include <catch2/catch.hpp>

#include "collada_test_support.h"

namespace fs = std::filesystem;
using namespace collada_test;

namespace {

const std::string kMorphDir = "collada-cts/library_controllers/controller/morph";

// The reference folder names the case it bakes, except the one that covers every vertex input.
std::string caseForReference(const std::string& referenceName) {
  static const std::map<std::string, std::string> renamed = {
      {"morph_vertices_all", "morph_vertices_with_position_normal_texture_color"}};
  std::string name = referenceName.substr(std::string("_reference_").size());
  auto it = renamed.find(name);
  return it == renamed.end() ? name : it->second;
}

// Morphed position of every COLLADA position index the part's triangles use, in index order.
std::vector<glm::vec3> positionsByIndex(const mcl::engine::Part& part, const std::vector<float>& weights) {
  std::vector<glm::vec3> morphed;
  part.morphedPositions(weights, morphed);
  std::map<std::uint32_t, glm::vec3> byIndex;
  for (std::size_t v = 0; v < morphed.size(); ++v) byIndex.emplace(part.positionIndex[v], morphed[v]);
  std::vector<glm::vec3> out;
  for (const auto& [index, position] : byIndex) out.push_back(position);
  return out;
}

}  // namespace

TEST_CASE("morph conformance cases match their baked references at the file's weights", "[collada][conformance]") {
  if (!corpusAvailable()) {
    WARN("shared corpus not found at " MCL_SHARED_CORPUS "; conformance skipped");
    return;
  }
  std::size_t compared = 0;
  for (const auto& entry : fs::directory_iterator(corpus(kMorphDir + "/_reference"))) {
    if (!entry.is_directory()) continue;
    const std::string referenceName = entry.path().filename().string();
    const std::string caseName = caseForReference(referenceName);
    const fs::path casePath = corpus(kMorphDir + "/" + caseName + "/" + caseName + ".dae");
    const fs::path referencePath = entry.path() / (referenceName + ".dae");
    DYNAMIC_SECTION(caseName) {
      REQUIRE(fs::exists(casePath));
      const auto tested = load(casePath.string());
      const auto reference = load(referencePath.string());
      REQUIRE_FALSE(tested->shapeKeys.empty());
      REQUIRE(reference->shapeKeys.empty());
      // Compared per COLLADA position index: triangulating a face can pick either diagonal
      // depending on its shape, but each position must land where the reference baked it.
      const auto got = positionsByIndex(*tested, tested->fileWeights());
      const auto expected = positionsByIndex(*reference, {});
      REQUIRE(got.size() == expected.size());
      for (std::size_t i = 0; i < got.size(); ++i) {
        INFO("position " << i << ": got " << got[i].x << ' ' << got[i].y << ' ' << got[i].z << ", reference "
                         << expected[i].x << ' ' << expected[i].y << ' ' << expected[i].z);
        CHECK(glm::all(glm::lessThanEqual(glm::abs(got[i] - expected[i]), glm::vec3(1e-4f))));
      }
      CHECK(tested->triangleCount() == reference->triangleCount());
      CHECK(surfaceArea(*tested, tested->fileWeights()) == Approx(surfaceArea(*reference, {})).epsilon(1e-4));
      // At weights 0 the part is its base: it must differ from the reference, or the test proves nothing.
      const auto base = positionsByIndex(*tested, {});
      bool differs = false;
      for (std::size_t i = 0; i < base.size(); ++i) differs |= glm::length(base[i] - expected[i]) > 1e-3f;
      CHECK(differs);
    }
    ++compared;
  }
  CHECK(compared == 9);
}

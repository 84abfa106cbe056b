// Parts exported by Blender (tests/gltf/fixtures/blender_*.glb) against the figures Blender itself
// reported for them (blender_*.expected.json): at each weight set, the bounding box of the
// evaluated mesh and where each anchor is, within 1e-4.
//
// Expected file: {"weight_sets": [{"weights": {"Key": w, ...}, "bbox": {"min": [x,y,z], "max": [x,y,z]},
//                                  "anchors": {"name": [x,y,z], ...}, "static_anchors": {...}}, ...]}
// ("anchors" may hold both kinds; "static_anchors" is optional).
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "gltf_test_support.h"

using namespace gltf_test;
namespace fs = std::filesystem;

namespace {

bool close(float got, double want) { return std::abs(double(got) - want) <= 1e-4; }

void checkAnchors(const mcl::engine::Part& part, const std::vector<float>& weights, const Json& anchors) {
  for (const auto& [name, position] : anchors.items()) {
    INFO("anchor " << name);
    glm::vec3 at;
    REQUIRE(part.anchorPosition(name, weights, at));
    for (int i = 0; i < 3; ++i) {
      INFO("axis " << i << ": got " << at[i] << ", Blender " << position[i]);
      CHECK(close(at[i], position[i].get<double>()));
    }
  }
}

}  // namespace

TEST_CASE("glTF Blender fixtures: bounds and anchors as Blender reports them", "[gltf][blender]") {
  std::vector<fs::path> parts;
  if (fs::is_directory(fixtures()))
    for (const auto& entry : fs::directory_iterator(fixtures())) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("blender_", 0) == 0 && entry.path().extension() == ".glb") parts.push_back(entry.path());
    }
  std::sort(parts.begin(), parts.end());
  if (parts.empty()) {
    WARN("no tests/gltf/fixtures/blender_*.glb: the comparison with Blender's own figures is skipped");
    return;
  }
  for (const auto& glbPath : parts) {
    fs::path expectedPath = glbPath;
    expectedPath.replace_extension(".expected.json");
    INFO(glbPath.filename().string());
    REQUIRE(fs::exists(expectedPath));
    std::ifstream in(expectedPath);
    const Json want = Json::parse(in);
    REQUIRE(want.contains("weight_sets"));
    auto part = load(glbPath.string());
    for (const auto& set : want["weight_sets"]) {
      INFO("weights " << set["weights"].dump());
      std::vector<std::pair<std::string, float>> named;
      for (const auto& [key, w] : set["weights"].items()) named.emplace_back(key, w.get<float>());
      const auto weights = weightsFor(*part, named);
      if (set.contains("bbox")) {
        std::vector<glm::vec3> morphed;
        part->morphedPositions(weights, morphed);
        REQUIRE_FALSE(morphed.empty());
        glm::vec3 lo = morphed[0], hi = morphed[0];
        for (const auto& p : morphed) {
          lo = glm::min(lo, p);
          hi = glm::max(hi, p);
        }
        for (int i = 0; i < 3; ++i) {
          INFO("axis " << i << ": got " << lo[i] << " … " << hi[i] << ", Blender " << set["bbox"]["min"][i] << " … "
                       << set["bbox"]["max"][i]);
          CHECK(close(lo[i], set["bbox"]["min"][i].get<double>()));
          CHECK(close(hi[i], set["bbox"]["max"][i].get<double>()));
        }
      }
      if (set.contains("anchors")) checkAnchors(*part, weights, set["anchors"]);
      if (set.contains("static_anchors")) checkAnchors(*part, weights, set["static_anchors"]);
    }
  }
}

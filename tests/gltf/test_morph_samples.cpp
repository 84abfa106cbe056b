// The Khronos morph-target samples of the shared corpus against expected/<sample>.json, which
// make_morph_expected.py computes from the files with json + struct alone: the shape-key names,
// the file weights, and at several weight sets (0, 1, ½, a negative weight, one key alone, mixed,
// the file's) the bounding box of the blended positions and sampled vertices, found in the part
// by their position at weight 0 so that vertex order and welding do not matter.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <set>

#include "gltf_test_support.h"
#include "mcl/engine/model_provider.h"

using namespace gltf_test;

namespace {

bool close(float got, double want) { return std::abs(double(got) - want) <= 1e-4 * std::max(1.0, std::abs(want)); }

glm::vec3 vec(const Json& j) { return {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()}; }

void checkSample(const std::string& name) {
  std::ifstream in(expected(name + ".json"));
  REQUIRE(in);
  const Json want = Json::parse(in);
  const std::string path = corpus(want["file"].get<std::string>());
  INFO(name << ": " << path);
  auto part = load(path);

  const auto keys = want["shape_keys"].get<std::vector<std::string>>();
  std::vector<std::string> got;
  for (const auto& key : part->shapeKeys) got.push_back(key.name);
  CHECK(std::set<std::string>(got.begin(), got.end()) == std::set<std::string>(keys.begin(), keys.end()));
  REQUIRE(got.size() == keys.size());
  for (const auto& key : part->shapeKeys) {
    INFO("shape key " << key.name);
    CHECK(key.positionDeltas.size() == part->positions.size());
    CHECK(key.fileWeight == Approx(want["file_weights"][key.name].get<float>()));
  }
  CHECK(part->triangleCount() == want["triangles"].get<std::size_t>());
  CHECK(part->positions.size() <=
        std::max(want["vertices"].get<std::size_t>(), 3 * want["triangles"].get<std::size_t>()));

  // The sampled vertices: every render vertex at a sample's base position.
  std::vector<std::vector<std::size_t>> sampleVertices;
  for (const auto& base : want["sample_base"]) {
    std::vector<std::size_t> at;
    for (std::size_t v = 0; v < part->positions.size(); ++v)
      if (glm::length(part->positions[v] - vec(base)) <= 1e-4f * std::max(1.0f, glm::length(vec(base)))) at.push_back(v);
    INFO("sample at (" << base[0] << "," << base[1] << "," << base[2] << ")");
    CHECK_FALSE(at.empty());
    sampleVertices.push_back(at);
  }

  for (const auto& set : want["weight_sets"]) {
    INFO("weights " << set["name"].get<std::string>() << ": " << set["weights"].dump());
    std::vector<std::pair<std::string, float>> named;
    for (const auto& [key, w] : set["weights"].items()) named.emplace_back(key, w.get<float>());
    const auto weights = weightsFor(*part, named);
    std::vector<glm::vec3> morphed;
    part->morphedPositions(weights, morphed);
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const auto& p : morphed) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    for (int i = 0; i < 3; ++i) {
      INFO("axis " << i << ": got " << lo[i] << " … " << hi[i] << ", want " << set["bbox"]["min"][i] << " … "
                   << set["bbox"]["max"][i]);
      CHECK(close(lo[i], set["bbox"]["min"][i].get<double>()));
      CHECK(close(hi[i], set["bbox"]["max"][i].get<double>()));
    }
    for (std::size_t s = 0; s < sampleVertices.size(); ++s) {
      const glm::vec3 target = vec(set["samples"][s]);
      for (std::size_t v : sampleVertices[s]) {
        INFO("sample " << s << ", render vertex " << v << ": got (" << morphed[v].x << "," << morphed[v].y << ","
                       << morphed[v].z << "), want (" << target.x << "," << target.y << "," << target.z << ")");
        for (int i = 0; i < 3; ++i) CHECK(close(morphed[v][i], target[i]));
      }
    }
  }
  // The metadata the front end reads names the same keys.
  const mcl::ModelInfo info = mcl::engine::describePart(*part);
  CHECK(info.shapeKeys.size() == keys.size());
}

}  // namespace

TEST_CASE("glTF morph samples: shape keys and blended positions match an independent reading", "[gltf][morph]") {
  if (!corpusAvailable()) {
    WARN("shared corpus not found at " << corpus("") << ": morph samples skipped");
    return;
  }
  for (const char* name :
       {"AnimatedMorphCube", "AnimatedMorphSphere", "MorphPrimitivesTest", "MorphStressTest", "SimpleMorph"}) {
    SECTION(name) { checkSample(name); }
  }
}

TEST_CASE("glTF morph samples: names from targetNames, else target_<i>", "[gltf][morph]") {
  if (!corpusAvailable()) {
    WARN("shared corpus not found at " << corpus("") << ": skipped");
    return;
  }
  auto stress = load(corpus("MorphStressTest/glTF/MorphStressTest.gltf"));
  for (int i = 1; i <= 8; ++i) CHECK(stress->findShapeKey("Key " + std::to_string(i)));
  // AnimatedMorphCube names its target accessors "thin" and "angle", but not its targets:
  // only mesh.extras.targetNames names shape keys.
  auto cube = load(corpus("AnimatedMorphCube/glTF/AnimatedMorphCube.gltf"));
  CHECK(cube->findShapeKey("target_0"));
  CHECK(cube->findShapeKey("target_1"));
  CHECK_FALSE(cube->findShapeKey("thin"));
  // MorphPrimitivesTest: one target over two primitives is one key.
  auto primitives = load(corpus("MorphPrimitivesTest/glTF/MorphPrimitivesTest.gltf"));
  REQUIRE(primitives->shapeKeys.size() == 1);
  CHECK(primitives->shapeKeys[0].name == "target_0");
  CHECK(primitives->shapeKeys[0].fileWeight == Approx(0.5f));
}

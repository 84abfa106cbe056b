// The bundled parts as Blender's own glTF exporter wrote them (examples/parts/*.glb, by
// examples/parts/make_parts.py) are the same parts as their COLLADA exports: the same shape keys
// and anchors under the same names, at the same places for every weight set, the same bounds and
// triangles; and describing a glTF part gives what describing its loaded Part gives.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include <catch2/catch.hpp>

#include "gltf_validator.h"
#include "mcl/engine/gltf.h"
#include "mcl/engine/model_provider.h"
#include "mcl/engine/part_file.h"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> bundledGlbParts() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(MCL_SOURCE_DIR) / "examples/parts"))
    if (e.path().extension() == ".glb") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

bool near(const glm::vec3& a, const glm::vec3& b, float tolerance) { return glm::length(a - b) <= tolerance; }

}  // namespace

TEST_CASE("Blender's glTF export of every bundled part is the part its COLLADA export is", "[gltf][bundled]") {
  const auto parts = bundledGlbParts();
  REQUIRE(parts.size() >= 37);
  for (const fs::path& glbPath : parts) {
    const fs::path daePath = fs::path(glbPath).replace_extension(".dae");
    if (!fs::exists(daePath)) continue;
    INFO(glbPath.filename().string());
    mcl::engine::LoadError error;
    const auto glb = mcl::engine::loadPartFile(glbPath.string(), error);
    REQUIRE(glb);
    const auto dae = mcl::engine::loadPartFile(daePath.string(), error);
    REQUIRE(dae);
    const mcl::ModelInfo a = mcl::engine::describePart(*dae), b = mcl::engine::describePart(*glb);
    CHECK(b.shapeKeys == a.shapeKeys);
    // glTF keeps no vertex identity: places are counted, so coincident vertices that Blender
    // keeps apart (unmerged seams) count once (docs/parts.md).
    CHECK(b.vertexCount <= a.vertexCount);
    CHECK(b.vertexCount > 0);
    CHECK(b.triangleCount == a.triangleCount);
    REQUIRE(b.anchors.size() == a.anchors.size());
    for (std::size_t i = 0; i < a.anchors.size(); ++i) {
      CHECK(b.anchors[i].name == a.anchors[i].name);
      CHECK(b.anchors[i].fromColorSet == a.anchors[i].fromColorSet);
      CHECK(b.anchors[i].keysMovingRegion == a.anchors[i].keysMovingRegion);
    }
    // Weight sets: none, each key alone at 1 and at -0.5, all together at 0.7.
    std::vector<std::vector<float>> weightSets{{}};
    for (std::size_t k = 0; k < dae->shapeKeys.size(); ++k) {
      std::vector<float> w(dae->shapeKeys.size(), 0.0f);
      w[k] = 1.0f;
      weightSets.push_back(w);
      w[k] = -0.5f;
      weightSets.push_back(w);
    }
    weightSets.push_back(std::vector<float>(dae->shapeKeys.size(), 0.7f));
    for (const auto& weights : weightSets) {
      std::vector<glm::vec3> pa, pb;
      dae->morphedPositions(weights, pa);
      glb->morphedPositions(weights, pb);
      glm::vec3 loA(1e30f), hiA(-1e30f), loB(1e30f), hiB(-1e30f);
      for (const auto& p : pa) loA = glm::min(loA, p), hiA = glm::max(hiA, p);
      for (const auto& p : pb) loB = glm::min(loB, p), hiB = glm::max(hiB, p);
      CHECK(near(loA, loB, 1e-5f));
      CHECK(near(hiA, hiB, 1e-5f));
      for (const auto& anchor : a.anchors) {
        glm::vec3 at, bt;
        REQUIRE(dae->anchorPosition(anchor.name, weights, at));
        REQUIRE(glb->anchorPosition(anchor.name, weights, bt));
        CHECK(near(at, bt, 1e-5f));
      }
    }
    // The paint: every glTF vertex has a colour the COLLADA part has (sRGB, to 8 bits).
    for (const auto& color : glb->colors) {
      bool found = false;
      for (const auto& c : dae->colors)
        if (glm::length(c - color) < 1.5f / 255.0f) {
          found = true;
          break;
        }
      if (!found) FAIL_CHECK("a paint colour of the .glb is not among the .dae's");
      if (!found) break;
    }
  }
}

TEST_CASE("describing a glTF part gives what describing the loaded part gives", "[gltf][bundled]") {
  for (const fs::path& glbPath : bundledGlbParts()) {
    INFO(glbPath.filename().string());
    mcl::engine::LoadError error;
    const auto described = mcl::engine::describePartFile(glbPath.string(), error);
    REQUIRE(described);
    const auto part = mcl::engine::loadPartFile(glbPath.string(), error);
    REQUIRE(part);
    const mcl::ModelInfo full = mcl::engine::describePart(*part);
    CHECK(described->shapeKeys == full.shapeKeys);
    CHECK(described->vertexCount == full.vertexCount);
    CHECK(described->triangleCount == full.triangleCount);
    CHECK(described->boundsMin == full.boundsMin);
    CHECK(described->boundsMax == full.boundsMax);
    REQUIRE(described->anchors.size() == full.anchors.size());
    for (std::size_t i = 0; i < full.anchors.size(); ++i) {
      CHECK(described->anchors[i].name == full.anchors[i].name);
      CHECK(described->anchors[i].position == full.anchors[i].position);
      CHECK(described->anchors[i].keysMovingRegion == full.anchors[i].keysMovingRegion);
    }
  }
}

TEST_CASE("every glTF part the project ships passes glTF-Validator without errors or warnings", "[gltf][bundled][validator]") {
  std::vector<std::string> files;
  for (const fs::path& folder : {fs::path(MCL_SOURCE_DIR) / "examples/parts", fs::path(MCL_SOURCE_DIR) / "tests/gltf/fixtures"})
    for (const auto& e : fs::directory_iterator(folder))
      if (e.path().extension() == ".glb" || e.path().extension() == ".gltf") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 41);
  const auto outcome = mcl::test::validateGltfFiles(files);
  if (outcome.skipped) {
    WARN("glTF-Validator unavailable; shipped parts not validated");
    return;
  }
  INFO(outcome.output);
  CHECK(outcome.passed);
  // Zero warnings as well: the summary line of every file says so.
  CHECK(mcl::test::countCleanFiles(outcome) == files.size());
}

TEST_CASE("a part loaded without its keys' normals is the same part but for those", "[gltf][bundled]") {
  // mcl-part's report loads so (PartDetail::WithoutKeyNormals): whatever it prints must not change.
  std::size_t withMovingKeys = 0;
  for (const fs::path& glbPath : bundledGlbParts()) {
    for (const fs::path& path : {glbPath, fs::path(glbPath).replace_extension(".dae")}) {
      if (!fs::exists(path)) continue;
      INFO(path.filename().string());
      mcl::engine::LoadError error;
      const auto full = mcl::engine::loadPartFile(path.string(), error);
      const auto lean = mcl::engine::loadPartFile(path.string(), error, {}, mcl::engine::PartDetail::WithoutKeyNormals);
      REQUIRE(full);
      REQUIRE(lean);
      CHECK(lean->positions == full->positions);
      CHECK(lean->normals == full->normals);
      CHECK(lean->colors == full->colors);
      CHECK(lean->indices == full->indices);
      CHECK(lean->materials.size() == full->materials.size());
      CHECK(lean->colorAnchors.size() == full->colorAnchors.size());
      CHECK(lean->staticAnchors.size() == full->staticAnchors.size());
      REQUIRE(lean->shapeKeys.size() == full->shapeKeys.size());
      bool anyNormals = false;
      for (std::size_t k = 0; k < full->shapeKeys.size(); ++k) {
        CHECK(lean->shapeKeys[k].name == full->shapeKeys[k].name);
        CHECK(lean->shapeKeys[k].positionDeltas == full->shapeKeys[k].positionDeltas);
        CHECK(lean->shapeKeys[k].normalDeltas.empty());
        anyNormals = anyNormals || !full->shapeKeys[k].normalDeltas.empty();
      }
      // The anchors land at the same places at a weight set that moves every key.
      const std::vector<float> weights(full->shapeKeys.size(), 0.75f);
      for (const auto& anchor : full->colorAnchors) {
        glm::vec3 a, b;
        REQUIRE(full->anchorPosition(anchor.name, weights, a));
        REQUIRE(lean->anchorPosition(anchor.name, weights, b));
        CHECK(a == b);
      }
      withMovingKeys += anyNormals;
    }
  }
  CHECK(withMovingKeys >= 20);  // the comparison covered parts whose keys do turn normals
}

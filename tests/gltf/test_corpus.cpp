// The shared public glTF corpus (Assimp's glTF 2.0 test models): every file loads or is refused
// with a message; the broken ones are refused for what is wrong with them; the good ones load
// with the triangle counts and bounding boxes computed independently of the reader
// (expected/corpus.json, by expected/make_morph_expected.py).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "gltf_test_support.h"

using namespace gltf_test;
namespace fs = std::filesystem;

namespace {

// Broken files and the words (any of them, case-insensitive) their message must contain.
const std::map<std::string, std::vector<std::string>> kBroken = {
    {"IndexOutOfRange/IndexOutOfRange.gltf", {"index", "range"}},
    {"IndexOutOfRange/AllIndicesOutOfRange.gltf", {"index", "range"}},
    {"MissingBin/BoxTextured.gltf", {"BoxTextured0.bin"}},
    {"RecursiveNodes/RecursiveNodes.gltf", {"node", "cycle", "recurs", "loop", "parent"}},
    {"SchemaFailures/sceneWrongType.gltf", {"scene"}},
    {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", {"finite", "inf", "nan"}},
    {"wrongTypes/badArray.gltf", {"primitives"}},
    {"wrongTypes/badExtension.gltf", {"KHR_texture_transform", "extension"}},
    {"wrongTypes/badNumber.gltf", {"scale", "number"}},
    {"wrongTypes/badObject.gltf", {"pbrMetallicRoughness", "object"}},
    {"wrongTypes/badString.gltf", {"name", "string"}},
    {"wrongTypes/badUint.gltf", {"index", "-1", "negative", "unsigned"}},
    {"IncorrectVertexArrays/Cube.gltf",
     {"buffer", "view", "accessor", "count", "bytes", "past", "beyond", "corners", "whole number of triangles"}},
    // Required extensions the reader does not read, refused by name.
    {"draco/2CylinderEngine.gltf", {"KHR_draco_mesh_compression"}},
    {"BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf", {"KHR_technique_webgl"}},
};

// Files with points or lines only: no triangles, so an empty part or a refusal.
bool pointsOrLinesOnly(const std::string& relative) {
  for (int i : {0, 1, 2, 3, 7, 8, 9, 10}) {
    char name[64];
    std::snprintf(name, sizeof name, "Mesh_PrimitiveMode_%02d.gltf", i);
    if (relative.find(name) != std::string::npos) return true;
  }
  return false;
}

std::vector<std::string> corpusFiles() {
  std::vector<std::string> files;
  const fs::path root = corpus("");
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const auto ext = entry.path().extension().string();
    if (entry.is_regular_file() && (ext == ".gltf" || ext == ".glb"))
      files.push_back(fs::relative(entry.path(), root).generic_string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

void checkSane(const mcl::engine::Part& part) {
  REQUIRE(part.indices.size() % 3 == 0);
  for (auto i : part.indices) REQUIRE(i < part.positions.size());
  CHECK(part.normals.size() == part.positions.size());
  CHECK(part.colors.size() == part.positions.size());
  CHECK((part.texcoords.empty() || part.texcoords.size() == part.positions.size()));
  for (const auto& p : part.positions) {
    REQUIRE(std::isfinite(p.x));
    REQUIRE(std::isfinite(p.y));
    REQUIRE(std::isfinite(p.z));
    CHECK(glm::all(glm::greaterThanEqual(p, part.boundsMin)));
    CHECK(glm::all(glm::lessThanEqual(p, part.boundsMax)));
  }
  for (const auto& key : part.shapeKeys) {
    CHECK_FALSE(key.name.empty());
    CHECK(key.positionDeltas.size() == part.positions.size());
  }
  for (const auto& anchor : part.colorAnchors)
    for (auto v : anchor.vertices) REQUIRE(v < part.positions.size());
}

bool close(float got, double want) { return std::abs(double(got) - want) <= 1e-4 * std::max(1.0, std::abs(want)); }

}  // namespace

TEST_CASE("glTF corpus: every file loads or is refused with a message", "[gltf][corpus]") {
  if (!corpusAvailable()) {
    WARN("shared corpus not found at " << corpus("") << ": glTF corpus sweep skipped");
    return;
  }
  const auto files = corpusFiles();
  REQUIRE(files.size() >= 40);
  std::size_t loaded = 0, refusedCount = 0;
  for (const auto& relative : files) {
    INFO(relative);
    mcl::engine::LoadError error;
    auto part = mcl::engine::loadGltfFile(corpus(relative), error);
    if (part) {
      ++loaded;
      checkSane(*part);
      if (pointsOrLinesOnly(relative)) CHECK(part->triangleCount() == 0);
    } else {
      ++refusedCount;
      INFO("refused: " << error.format());
      CHECK_FALSE(error.message.empty());
      CHECK_FALSE(error.notFound);
    }
  }
  INFO(loaded << " loaded, " << refusedCount << " refused");
  CHECK(loaded >= 20);
  CHECK(refusedCount >= kBroken.size());
}

TEST_CASE("glTF corpus: the broken files are refused for what is wrong with them", "[gltf][corpus][bad-input]") {
  if (!corpusAvailable()) {
    WARN("shared corpus not found at " << corpus("") << ": skipped");
    return;
  }
  for (const auto& [relative, words] : kBroken) {
    INFO(relative);
    if (!fs::exists(corpus(relative))) {
      WARN(relative << " is not in this copy of the corpus");
      continue;
    }
    mcl::engine::LoadError error;
    auto part = mcl::engine::loadGltfFile(corpus(relative), error);
    INFO("message: " << error.message);
    CHECK_FALSE(part);
    CHECK_FALSE(error.message.empty());
    CHECK_FALSE(error.notFound);
    CHECK(mentionsAny(error.message, words));
  }
}

TEST_CASE("glTF corpus: the good files load with the expected triangles and bounds", "[gltf][corpus]") {
  if (!corpusAvailable()) {
    WARN("shared corpus not found at " << corpus("") << ": skipped");
    return;
  }
  std::ifstream in(expected("corpus.json"));
  REQUIRE(in);
  const Json want = Json::parse(in);
  REQUIRE(want.size() >= 20);
  for (const auto& [relative, entry] : want.items()) {
    INFO(relative);
    auto part = load(corpus(relative));
    checkSane(*part);
    CHECK(part->triangleCount() == entry["triangles"].get<std::size_t>());
    // Render vertices: the file's vertices, fewer when equal corners are welded, more only
    // where flat normals are computed for a file without NORMAL (at most one per corner).
    CHECK(part->positions.size() > 0);
    CHECK(part->positions.size() <=
          std::max(entry["vertices"].get<std::size_t>(), 3 * entry["triangles"].get<std::size_t>()));
    if (entry.contains("bbox")) {
      for (int i = 0; i < 3; ++i) {
        INFO("axis " << i << ": min " << part->boundsMin[i] << " max " << part->boundsMax[i]);
        CHECK(close(part->boundsMin[i], entry["bbox"]["min"][i].get<double>()));
        CHECK(close(part->boundsMax[i], entry["bbox"]["max"][i].get<double>()));
      }
    }
  }
}

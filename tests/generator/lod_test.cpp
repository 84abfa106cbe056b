// Levels of detail (lod_builder.h, lod.h): ratios, locked seams, determinism, the glTF forms.
#include <algorithm>
#include <catch2/catch.hpp>

#include <array>
#include <cstring>
#include <map>
#include <set>
#include <thread>

#include "generator_support.h"
#include "glb_reader.h"
#include "mcl/engine/export.h"
#include "mcl/engine/lod_builder.h"

using namespace mcl::engine;

namespace {

using PositionKey = std::array<std::uint32_t, 3>;  // a position's exact bits: welds split vertices

PositionKey keyOf(const glm::vec3& p) {
  PositionKey key;
  std::memcpy(key.data(), &p.x, sizeof key);
  return key;
}

using Edge = std::pair<PositionKey, PositionKey>;  // the smaller key first

Edge edgeOf(const glm::vec3& a, const glm::vec3& b) {
  const PositionKey x = keyOf(a), y = keyOf(b);
  return x < y ? Edge{x, y} : Edge{y, x};
}

// The mesh's boundary: the edges, between positions (split vertices welded), that exactly one
// triangle uses. A crack between parts or between two colours would show as a boundary edge.
std::set<Edge> boundaryEdges(const SceneMesh& mesh) {
  std::map<Edge, int> uses;
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
    for (int e = 0; e < 3; ++e)
      ++uses[edgeOf(mesh.positions[mesh.indices[i + e]], mesh.positions[mesh.indices[i + (e + 1) % 3]])];
  std::set<Edge> boundary;
  for (const auto& [edge, count] : uses)
    if (count == 1) boundary.insert(edge);
  return boundary;
}

// Positions that must not move: the boundary's, and those where triangles of two colours meet.
std::set<PositionKey> lockedPositions(const SceneMesh& mesh) {
  std::set<PositionKey> locked;
  for (const Edge& edge : boundaryEdges(mesh)) locked.insert(edge.first), locked.insert(edge.second);
  std::map<PositionKey, std::set<std::array<float, 4>>> colorsAt;
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const glm::vec4 c = mesh.colors[mesh.indices[i]];
    if (c != mesh.colors[mesh.indices[i + 1]] || c != mesh.colors[mesh.indices[i + 2]]) continue;
    for (int e = 0; e < 3; ++e) colorsAt[keyOf(mesh.positions[mesh.indices[i + e]])].insert({c.r, c.g, c.b, c.a});
  }
  for (const auto& [position, colors] : colorsAt)
    if (colors.size() > 1) locked.insert(position);
  return locked;
}

std::set<PositionKey> positionsOf(const SceneMesh& mesh) {
  std::set<PositionKey> positions;
  for (const glm::vec3& p : mesh.positions) positions.insert(keyOf(p));
  return positions;
}

mcl::test::LoadedProgram loadHatchback() {
  auto loaded = mcl::test::loadProgram(std::string(MCL_SOURCE_DIR) + "/examples/hatchback/hatchback.mcl");
  INFO(mcl::test::describe(loaded.diagnostics));
  REQUIRE(loaded.compiled);
  return loaded;
}

Scene randomVehicle(const mcl::test::LoadedProgram& loaded, std::uint64_t seed, bool keepMorphs = false) {
  GenerationRequest request;
  request.randomize = true;
  request.seed = seed;
  request.keepMorphs = keepMorphs;
  return mcl::test::generateOrFail(loaded, request);
}

LodSettings chain(std::vector<float> ratios, LodForm form = LodForm::MsftLod) {
  LodSettings settings;
  settings.ratios = std::move(ratios);
  settings.form = form;
  return settings;
}

}  // namespace

TEST_CASE("--lod values: level counts, ratio lists, and what was expected when they are wrong", "[lod]") {
  std::vector<float> ratios;
  std::string error;
  REQUIRE(parseLodLevels("3", ratios, error));
  CHECK(ratios == std::vector<float>{0.5f, 0.25f});
  REQUIRE(parseLodLevels("0.6,0.3,0.1", ratios, error));
  CHECK(ratios == std::vector<float>{0.6f, 0.3f, 0.1f});
  for (const char* bad : {"1", "0", "9", "", "0.5,0.5", "0.25,0.5", "1.5", "0", "-0.5", "0.5,", "half", "0.5;0.25"}) {
    INFO(bad);
    CHECK_FALSE(parseLodLevels(bad, ratios, error));
    CHECK(error.find("--lod expects a number of levels (2 to 8, counting LOD 0) or decreasing triangle ratios") == 0);
    CHECK(error.find(std::string("got '") + bad + "'") != std::string::npos);
    CHECK(ratios.empty());
  }
  float maxError = 0;
  CHECK(parseLodError("0.02", maxError, error));
  CHECK(maxError == 0.02f);
  CHECK_FALSE(parseLodError("0", maxError, error));
  CHECK(error.find("--lod-error expects a number in (0, 1]") == 0);
  LodForm form = LodForm::MsftLod;
  CHECK(parseLodForm("nodes", form, error));
  CHECK(form == LodForm::SiblingNodes);
  CHECK_FALSE(parseLodForm("msft_lod", form, error));
  CHECK(error.find("'msft' (the MSFT_lod extension) or 'nodes'") != std::string::npos);
}

TEST_CASE("a flat grid reaches its ratios with its open border locked", "[lod]") {
  // 24 × 24 quads in the xz plane, one colour: every reduction is free but the border's.
  constexpr int n = 24;
  std::vector<glm::vec3> positions;
  for (int z = 0; z <= n; ++z)
    for (int x = 0; x <= n; ++x) positions.push_back({x * 0.1f, 0.0f, z * 0.1f});
  std::vector<std::uint32_t> indices;
  for (int z = 0; z < n; ++z)
    for (int x = 0; x < n; ++x) {
      const std::uint32_t a = z * (n + 1) + x, b = a + 1, c = a + n + 1, d = c + 1;
      indices.insert(indices.end(), {a, c, b, b, c, d});
    }
  const std::vector<std::uint32_t> keys(positions.size(), 0);
  for (float ratio : {0.5f, 0.25f}) {
    INFO("ratio " << ratio);
    const auto kept = simplifyLockingBorders(positions, keys, indices, ratio, 0.05f);
    const double reached = static_cast<double>(kept.size()) / indices.size();
    CHECK(reached <= ratio * 1.05);
    CHECK(reached >= ratio * 0.8);
    std::set<std::uint32_t> used(kept.begin(), kept.end());
    for (std::uint32_t v = 0; v < positions.size(); ++v) {
      const glm::vec3 p = positions[v];
      const bool onBorder = p.x == 0 || p.z == 0 || p.x == positions.back().x || p.z == positions.back().z;
      if (onBorder) CHECK(used.count(v) == 1);
    }
  }
}

TEST_CASE("a generated vehicle's levels reach their ratios and keep every seam", "[lod]") {
  const auto loaded = loadHatchback();
  const Scene scene = randomVehicle(loaded, 5);
  // The last level asks for more than the locked seams allow, and any error: every part is
  // simplified as far as its borders let it.
  LodSettings settings = chain({0.5f, 0.25f, 0.05f});
  settings.maxError = 1.0f;
  const LodBuilder builder(settings, loaded.compiled);
  LevelsOfDetail levels;
  builder.build(scene, levels);
  REQUIRE(levels.levels.size() == 3);
  REQUIRE(levels.screenCoverage.size() == 4);
  CHECK(levels.screenCoverage[0] > levels.screenCoverage[1]);
  CHECK(levels.screenCoverage[3] == 0.0f);

  for (std::size_t k = 0; k < levels.levels.size(); ++k) {
    const LodLevel& level = levels.levels[k];
    INFO("LOD " << k + 1 << ": " << level.triangleCount() << " of " << scene.triangleCount() << " triangles");
    const double reached = static_cast<double>(level.triangleCount()) / scene.triangleCount();
    if (level.ratio >= 0.25f) {
      CHECK(reached <= level.ratio * 1.25);
      CHECK(reached >= level.ratio * 0.75);
    }
    REQUIRE(level.meshes.size() == scene.meshes.size());
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
      const SceneMesh& full = scene.meshes[m];
      const SceneMesh& simple = level.meshes[m];
      INFO(full.name << " (mesh " << m << ")");
      CHECK(simple.name == full.name);
      CHECK(simple.node == full.node);
      CHECK(simple.triangleCount() <= full.triangleCount());
      // Every vertex the level keeps is one of LOD 0's, where it was.
      const std::set<PositionKey> fullPositions = positionsOf(full), simplePositions = positionsOf(simple);
      for (const PositionKey& p : simplePositions) CHECK(fullPositions.count(p) == 1);
      // Boundary and colour-border vertices are all still there, exactly.
      std::size_t missing = 0;
      for (const PositionKey& p : lockedPositions(full)) missing += simplePositions.count(p) == 0;
      CHECK(missing == 0);
      // No edge of LOD n is open that was not open in LOD 0: no crack opened.
      const std::set<Edge> before = boundaryEdges(full);
      std::size_t opened = 0;
      for (const Edge& edge : boundaryEdges(simple)) opened += before.count(edge) == 0;
      CHECK(opened == 0);
    }
  }
}

TEST_CASE("levels are a pure function of the scene: same bytes, on any thread, with morphs too", "[lod]") {
  const auto loaded = loadHatchback();
  const LodSettings settings = chain({0.5f, 0.25f});
  const auto encode = [&](const LodBuilder& builder, const Scene& scene) {
    LevelsOfDetail levels;
    builder.build(scene, levels);
    ExportOptions options;
    options.levelsOfDetail = &levels;
    std::string bytes;
    writeGlb(scene, options, bytes);
    return bytes;
  };
  const std::vector<Scene> scenes = {randomVehicle(loaded, 1), randomVehicle(loaded, 2), randomVehicle(loaded, 3, true)};
  std::vector<std::string> first;
  {
    const LodBuilder builder(settings, loaded.compiled);
    for (const Scene& scene : scenes) first.push_back(encode(builder, scene));
  }
  // A fresh builder used by two threads at once, in the other order.
  const LodBuilder shared(settings, loaded.compiled);
  std::vector<std::string> second(scenes.size());
  std::thread other([&] { second[2] = encode(shared, scenes[2]); });
  second[1] = encode(shared, scenes[1]);
  second[0] = encode(shared, scenes[0]);
  other.join();
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    INFO("vehicle " << i);
    CHECK(first[i] == second[i]);
  }
  // Keep-morphs levels carry the morph targets of their kept vertices.
  LevelsOfDetail levels;
  shared.build(scenes[2], levels);
  for (const SceneMesh& mesh : levels.levels[0].meshes)
    for (const MorphTarget& target : mesh.morphTargets) CHECK(target.positionDeltas.size() == mesh.positions.size());
}

TEST_CASE("a scene without a program is simplified on its own vertices", "[lod]") {
  const auto loaded = mcl::test::loadFixture("mirror.mcl");
  REQUIRE(loaded.compiled);
  const Scene scene = mcl::test::generateOrFail(loaded);
  LevelsOfDetail planned, own;
  LodBuilder(chain({0.5f}), loaded.compiled).build(scene, planned);
  LodBuilder(chain({0.5f})).build(scene, own);
  REQUIRE(own.levels.size() == 1);
  REQUIRE(own.levels[0].meshes.size() == scene.meshes.size());
  // Mirrored parts keep their outward winding, planned or not.
  for (const LevelsOfDetail* levels : {&planned, &own})
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
      const SceneMesh& simple = levels->levels[0].meshes[m];
      const SceneMesh& mesh = scene.meshes[m];
      std::size_t flipped = 0;
      for (std::size_t i = 0; i + 2 < simple.indices.size(); i += 3) {
        const glm::vec3 a = simple.positions[simple.indices[i]], b = simple.positions[simple.indices[i + 1]],
                        c = simple.positions[simple.indices[i + 2]];
        // A kept triangle faces the way the vertex normals it carries point.
        const glm::vec3 normal = glm::cross(b - a, c - a);
        const glm::vec3 vertexNormals = simple.normals[simple.indices[i]] + simple.normals[simple.indices[i + 1]] +
                                        simple.normals[simple.indices[i + 2]];
        flipped += glm::dot(normal, vertexNormals) < 0;
      }
      INFO(mesh.name << (scene.nodes[mesh.node].mirrored ? " (mirrored)" : ""));
      CHECK(flipped == 0);
    }
}

TEST_CASE("MSFT_lod: the root lists the levels, which no scene holds; sibling nodes: NAME_LODn", "[lod][export]") {
  const auto loaded = mcl::test::loadFixture("snap.mcl");
  REQUIRE(loaded.compiled);
  const Scene scene = mcl::test::generateOrFail(loaded);
  const std::size_t lod0Nodes = scene.nodes.size() + scene.meshes.size();
  for (LodForm form : {LodForm::MsftLod, LodForm::SiblingNodes}) {
    LevelsOfDetail levels;
    LodBuilder(chain({0.5f, 0.25f}, form), loaded.compiled).build(scene, levels);
    ExportOptions options;
    options.levelsOfDetail = &levels;
    std::string bytes;
    writeGlb(scene, options, bytes);
    const mcl::test::Glb glb = mcl::test::parseGlb(bytes);
    const auto& nodes = glb.json["nodes"];
    const std::string root = scene.nodes[0].name;
    // LOD 0's nodes keep their indices: container i, then mesh m at containers + m.
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) CHECK(nodes[scene.nodes.size() + m]["name"] == scene.meshes[m].name);
    const std::vector<std::size_t> levelRoots = {lod0Nodes, lod0Nodes + 1 + scene.meshes.size()};
    for (std::size_t k = 0; k < 2; ++k) {
      const auto& levelRoot = nodes[levelRoots[k]];
      CHECK(levelRoot["name"] == root + "_LOD" + std::to_string(k + 1));
      CHECK(levelRoot["children"].size() == scene.meshes.size());
      for (const auto& child : levelRoot["children"]) CHECK(nodes[child.get<std::size_t>()].contains("mesh"));
    }
    if (form == LodForm::MsftLod) {
      CHECK(glb.json["scenes"][0]["nodes"] == nlohmann::json::array({0}));
      CHECK(nodes[0]["extensions"]["MSFT_lod"]["ids"] == nlohmann::json(levelRoots));
      CHECK(nodes[0]["extras"]["MSFT_screencoverage"].size() == 3);
      CHECK(nodes[0]["name"] == root);
      // MSFT_lod first; the materials' extensions follow.
      CHECK(glb.json["extensionsUsed"][0] == "MSFT_lod");
      CHECK_FALSE(glb.json.contains("extensionsRequired"));
    } else {
      const std::size_t group = nodes.size() - 1;
      CHECK(glb.json["scenes"][0]["nodes"] == nlohmann::json::array({group}));
      CHECK(nodes[group]["name"] == root);
      CHECK(nodes[group]["children"] == nlohmann::json::array({0, levelRoots[0], levelRoots[1]}));
      CHECK(nodes[0]["name"] == root + "_LOD0");
      const auto used = glb.json.value("extensionsUsed", nlohmann::json::array());
      CHECK(std::find(used.begin(), used.end(), "MSFT_lod") == used.end());
    }
  }
}

// The glTF / OBJ writers on scenes built by hand (no rule file, no parts).
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "glb_file.h"
#include "gltf_validator.h"
#include "mcl/engine/export.h"

using namespace mcl::engine;

namespace {

// A unit cube at the node's origin, counter-clockwise from outside, with one morph target.
SceneMesh cube(const std::string& name, std::uint32_t node, bool withMorph) {
  SceneMesh mesh;
  mesh.name = name;
  mesh.node = node;
  const glm::vec3 corners[8] = {{-0.5f, 0, -0.5f}, {0.5f, 0, -0.5f}, {0.5f, 1, -0.5f}, {-0.5f, 1, -0.5f},
                                {-0.5f, 0, 0.5f},  {0.5f, 0, 0.5f},  {0.5f, 1, 0.5f},  {-0.5f, 1, 0.5f}};
  for (const auto& c : corners) {
    mesh.positions.push_back(c);
    mesh.normals.push_back(glm::normalize(c - glm::vec3(0, 0.5f, 0)));
    mesh.colors.push_back({0.2f, 0.4f, 0.6f, 1.0f});
  }
  mesh.indices = {4, 5, 6, 4, 6, 7, 0, 2, 1, 0, 3, 2, 1, 2, 6, 1, 6, 5, 0, 4, 7, 0, 7, 3, 3, 7, 6, 3, 6, 2, 0, 1, 5, 0, 5, 4};
  if (withMorph) {
    MorphTarget target;
    target.name = "taller";
    target.weight = 0.25f;
    for (const auto& c : corners) target.positionDeltas.push_back(c.y > 0 ? glm::vec3(0, 0.5f, 0) : glm::vec3(0));
    mesh.morphTargets.push_back(target);
  }
  return mesh;
}

Scene sampleScene() {
  Scene scene;
  SceneNode root;
  root.name = "Car";
  root.children = {1};
  scene.nodes.push_back(root);
  SceneNode child;
  child.name = "Wheel";
  child.parent = 0;
  child.translation = child.origin = {0.7f, 0.3f, 1.2f};
  child.meshes = {1, 2};
  scene.nodes.push_back(child);
  scene.nodes[0].meshes = {0};
  scene.meshes.push_back(cube("Body", 0, true));
  scene.meshes.push_back(cube("Tyre", 1, false));
  SceneMesh empty;  // a part without triangles is kept as a node without a mesh
  empty.name = "Nothing";
  empty.node = 1;
  scene.meshes.push_back(empty);
  return scene;
}

struct Glb {
  nlohmann::json json;
  std::string bin;
};

Glb parseGlb(const std::string& bytes) {
  mcl::test::GlbChunks chunks = mcl::test::splitGlb(bytes);
  return {nlohmann::json::parse(chunks.json), std::move(chunks.bin)};
}

std::vector<float> readFloats(const Glb& glb, std::size_t accessorIndex) {
  const auto& accessor = glb.json["accessors"][accessorIndex];
  const auto& view = glb.json["bufferViews"][accessor["bufferView"].get<std::size_t>()];
  const std::size_t components = accessor["type"] == "VEC3" ? 3 : 4;
  std::vector<float> values(accessor["count"].get<std::size_t>() * components);
  std::memcpy(values.data(),
              glb.bin.data() + view["byteOffset"].get<std::size_t>() + accessor["byteOffset"].get<std::size_t>(),
              values.size() * sizeof(float));
  return values;
}

}  // namespace

TEST_CASE("GLB holds a node per container and a mesh per part, with exact bounds", "[export]") {
  const Scene scene = sampleScene();
  std::string bytes;
  writeGlb(scene, {}, bytes);
  const Glb glb = parseGlb(bytes);
  const auto& nodes = glb.json["nodes"];
  // Containers first (same indices as the scene), then one node per mesh.
  REQUIRE(nodes.size() == scene.nodes.size() + scene.meshes.size());
  CHECK(nodes[0]["name"] == "Car");
  CHECK(nodes[1]["name"] == "Wheel");
  CHECK(nodes[1]["translation"][0].get<float>() == Approx(0.7f));
  CHECK(nodes[0]["children"] == nlohmann::json::array({1, 2}));
  CHECK(nodes[1]["children"] == nlohmann::json::array({3, 4}));
  CHECK(nodes[2]["name"] == "Body");
  CHECK(nodes[4]["name"] == "Nothing");
  CHECK_FALSE(nodes[4].contains("mesh"));
  REQUIRE(glb.json["meshes"].size() == 2);
  CHECK(glb.json["meshes"][0]["name"] == "Body");

  const auto& primitive = glb.json["meshes"][1]["primitives"][0];
  const auto position = primitive["attributes"]["POSITION"].get<std::size_t>();
  const auto& accessor = glb.json["accessors"][position];
  CHECK(accessor["min"] == nlohmann::json::array({-0.5, 0.0, -0.5}));
  CHECK(accessor["max"] == nlohmann::json::array({0.5, 1.0, 0.5}));
  const std::vector<float> stored = readFloats(glb, position);
  REQUIRE(stored.size() == 24);
  for (std::size_t v = 0; v < 8; ++v)
    for (int c = 0; c < 3; ++c) CHECK(stored[v * 3 + c] == scene.meshes[1].positions[v][c]);
  CHECK(primitive["attributes"].contains("NORMAL"));
  const auto colors = readFloats(glb, primitive["attributes"]["COLOR_0"].get<std::size_t>());
  CHECK(colors[1] == Approx(0.4f));
}

TEST_CASE("morph targets carry their names and the weights used", "[export]") {
  std::string bytes;
  writeGlb(sampleScene(), {}, bytes);
  const Glb glb = parseGlb(bytes);
  const auto& body = glb.json["meshes"][0];
  CHECK(body["extras"]["targetNames"] == nlohmann::json::array({"taller"}));
  CHECK(body["weights"][0].get<float>() == Approx(0.25f));
  const auto& target = body["primitives"][0]["targets"][0];
  const auto& accessor = glb.json["accessors"][target["POSITION"].get<std::size_t>()];
  CHECK(accessor["max"][1].get<float>() == Approx(0.5f));
  CHECK_FALSE(glb.json["meshes"][1]["primitives"][0].contains("targets"));
}

TEST_CASE("equal scenes give byte-identical files", "[export]") {
  std::string a, b, c;
  writeGlb(sampleScene(), {}, a);
  writeGlb(sampleScene(), {}, b);
  CHECK(a == b);
  Scene moved = sampleScene();
  moved.nodes[1].translation.x += 0.001f;
  writeGlb(moved, {}, c);
  CHECK(a != c);
}

TEST_CASE(".gltf embeds the same buffer as a data URI", "[export]") {
  std::string glbBytes, text;
  const Scene scene = sampleScene();
  writeGlb(scene, {}, glbBytes);
  writeGltf(scene, {}, text);
  const auto json = nlohmann::json::parse(text);
  const Glb glb = parseGlb(glbBytes);
  REQUIRE(json["buffers"].size() == 1);
  CHECK(json["buffers"][0]["byteLength"] == glb.json["buffers"][0]["byteLength"]);
  const std::string uri = json["buffers"][0]["uri"];
  CHECK(uri.rfind("data:application/octet-stream;base64,", 0) == 0);
  CHECK(json["nodes"] == glb.json["nodes"]);
}

TEST_CASE("OBJ places every mesh in the vehicle's frame", "[export]") {
  std::string text;
  writeObj(sampleScene(), text);
  std::istringstream lines(text);
  std::string line;
  int vertices = 0, normals = 0, faces = 0;
  float maxX = -1e9f;
  while (std::getline(lines, line)) {
    if (line.rfind("v ", 0) == 0) {
      ++vertices;
      std::istringstream fields(line.substr(2));
      float x;
      fields >> x;
      maxX = std::max(maxX, x);
    } else if (line.rfind("vn ", 0) == 0) ++normals;
    else if (line.rfind("f ", 0) == 0) ++faces;
  }
  CHECK(vertices == 16);
  CHECK(normals == 16);
  CHECK(faces == 24);
  CHECK(maxX == Approx(1.2f));  // the tyre's +0.5 plus its node's 0.7
}

TEST_CASE("the output format follows the extension", "[export]") {
  OutputFormat format;
  CHECK((formatFromPath("car.GLB", format) && format == OutputFormat::Glb));
  CHECK((formatFromPath("out/car.gltf", format) && format == OutputFormat::Gltf));
  CHECK((formatFromPath("car.obj", format) && format == OutputFormat::Obj));
  CHECK_FALSE(formatFromPath("car.fbx", format));
  CHECK_FALSE(formatFromPath("dir.glb/car", format));
}

TEST_CASE("written .glb and .gltf pass glTF-Validator", "[export][validator]") {
  const std::string dir = mcl::test::outputDirectory("export");
  std::string bytes, error;
  writeGlb(sampleScene(), {}, bytes);
  REQUIRE(mcl::writeFileAtomically(dir + "/sample.glb", bytes, error));
  writeGltf(sampleScene(), {}, bytes);
  REQUIRE(mcl::writeFileAtomically(dir + "/sample.gltf", bytes, error));
  Scene empty;
  SceneNode root;
  root.name = "Empty";
  empty.nodes.push_back(root);
  writeGlb(empty, {}, bytes);
  REQUIRE(mcl::writeFileAtomically(dir + "/empty.glb", bytes, error));
  const auto outcome = mcl::test::validateGltfFiles({dir + "/sample.glb", dir + "/sample.gltf", dir + "/empty.glb"});
  if (outcome.skipped) {
    WARN("glTF-Validator unavailable: skipped");
    return;
  }
  INFO(outcome.output);
  CHECK(outcome.passed);
}

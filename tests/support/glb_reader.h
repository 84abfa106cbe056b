// Reading back the .glb files the generator writes, for tests: the JSON and BIN chunks, float
// accessors, and every mesh's vertices in the file's world frame (through the node transforms).
#pragma once
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include "glb_file.h"

namespace mcl::test {

struct Glb {
  nlohmann::json json;
  std::string bin;
};

inline Glb parseGlb(const std::string& bytes) {
  GlbChunks chunks = splitGlb(bytes);
  return {nlohmann::json::parse(chunks.json), std::move(chunks.bin)};
}

// A VEC3 or VEC4 float accessor, tightly packed (as the generator writes them).
inline std::vector<float> readFloats(const Glb& glb, std::size_t accessorIndex) {
  const auto& accessor = glb.json["accessors"][accessorIndex];
  const auto& view = glb.json["bufferViews"][accessor["bufferView"].get<std::size_t>()];
  const std::size_t components = accessor["type"] == "VEC3" ? 3 : 4;
  std::vector<float> values(accessor["count"].get<std::size_t>() * components);
  std::memcpy(values.data(),
              glb.bin.data() + view.value("byteOffset", std::size_t{0}) + accessor.value("byteOffset", std::size_t{0}),
              values.size() * sizeof(float));
  return values;
}

// A node's own transform: `matrix`, or translation · rotation · scale.
inline glm::mat4 localTransform(const nlohmann::json& node) {
  if (node.contains("matrix")) {
    std::vector<float> m = node["matrix"].get<std::vector<float>>();
    return glm::make_mat4(m.data());  // column-major in glTF and glm alike
  }
  glm::vec3 t(0.0f), s(1.0f);
  glm::quat r(1.0f, 0.0f, 0.0f, 0.0f);
  if (node.contains("translation")) t = {node["translation"][0], node["translation"][1], node["translation"][2]};
  if (node.contains("scale")) s = {node["scale"][0], node["scale"][1], node["scale"][2]};
  if (node.contains("rotation"))  // glTF stores x, y, z, w
    r = glm::quat(node["rotation"][3].get<float>(), node["rotation"][0].get<float>(), node["rotation"][1].get<float>(),
                  node["rotation"][2].get<float>());
  glm::mat4 m(1.0f);
  m = glm::translate(m, t) * glm::mat4_cast(r);
  return glm::scale(m, s);
}

struct WorldMesh {
  std::string name;                  // the mesh's name (the model's name in the rule file)
  std::vector<glm::vec3> positions;  // in the file's world frame
};

// Every mesh instance of the default scene, its vertices moved by the transforms above it.
inline std::vector<WorldMesh> worldMeshes(const Glb& glb) {
  std::vector<WorldMesh> out;
  const auto& nodes = glb.json["nodes"];
  std::vector<std::pair<std::size_t, glm::mat4>> stack;
  for (const auto& root : glb.json["scenes"][glb.json.value("scene", 0)]["nodes"])
    stack.emplace_back(root.get<std::size_t>(), glm::mat4(1.0f));
  while (!stack.empty()) {
    const auto [index, parent] = stack.back();
    stack.pop_back();
    const auto& node = nodes[index];
    const glm::mat4 world = parent * localTransform(node);
    if (node.contains("mesh")) {
      const auto& mesh = glb.json["meshes"][node["mesh"].get<std::size_t>()];
      WorldMesh placed;
      placed.name = mesh.value("name", "");
      for (const auto& primitive : mesh["primitives"]) {
        const std::vector<float> p = readFloats(glb, primitive["attributes"]["POSITION"].get<std::size_t>());
        for (std::size_t i = 0; i + 2 < p.size(); i += 3)
          placed.positions.push_back(glm::vec3(world * glm::vec4(p[i], p[i + 1], p[i + 2], 1.0f)));
      }
      out.push_back(std::move(placed));
    }
    for (const auto& child : node.value("children", nlohmann::json::array()))
      stack.emplace_back(child.get<std::size_t>(), world);
  }
  return out;
}

}  // namespace mcl::test

// Levels of detail in the glTF document: one node per level named ROOT_LODk, holding one node per
// part at its container's origin (the levels are flat: a level is shown or hidden as a whole).
#include "gltf_lod.h"

#include "gltf_binary.h"

#include <string>

namespace mcl::engine::gltf_lod {
namespace {

Json translationOf(const glm::vec3& origin) {
  Json translation = Json::array();
  for (int c = 0; c < 3; ++c) translation.push_back(origin[c]);
  return translation;
}

}  // namespace

void appendLevels(const Scene& scene, const LevelsOfDetail& levels, Json& document, Json& nodes, Json& meshes,
                  const std::function<bool(const SceneMesh&)>& isWritable,
                  const std::function<Json(const SceneMesh&)>& meshJson) {
  if (levels.empty() || scene.nodes.empty()) return;
  const std::string rootName = scene.nodes[0].name;
  Json levelRoots = Json::array();
  for (std::size_t k = 0; k < levels.levels.size(); ++k) {
    const LodLevel& level = levels.levels[k];
    const std::size_t root = nodes.size();
    levelRoots.push_back(root);
    Json& rootNode = nodes.emplace_back(Json::value_t::object);
    rootNode["name"] = rootName + "_LOD" + std::to_string(k + 1);
    Json children = Json::array();
    for (std::size_t m = 0; m < level.meshes.size() && m < scene.meshes.size(); ++m) {
      const SceneMesh& mesh = level.meshes[m];
      if (!isWritable(mesh)) continue;
      children.push_back(nodes.size());
      Json& out = nodes.emplace_back(Json::value_t::object);
      out["name"] = mesh.name;
      const std::uint32_t container = scene.meshes[m].node;
      if (container < scene.nodes.size() && scene.nodes[container].origin != glm::vec3(0.0f))
        out["translation"] = translationOf(scene.nodes[container].origin);
      out["mesh"] = meshes.size();
      meshes.push_back(meshJson(mesh));
    }
    // (emplace_back may have moved the root node: index it again.)
    if (!children.empty()) nodes[root]["children"] = std::move(children);
  }

  if (levels.form == LodForm::MsftLod) {
    nodes[0]["extensions"]["MSFT_lod"]["ids"] = levelRoots;
    Json coverage = Json::array();
    for (float c : levels.screenCoverage) coverage.push_back(c);
    nodes[0]["extras"]["MSFT_screencoverage"] = std::move(coverage);
    gltf_binary::addExtensionName(document, "extensionsUsed", "MSFT_lod");
    return;
  }
  // Sibling nodes: NAME holds NAME_LOD0 (the container tree), NAME_LOD1, …, the naming that
  // engines' importers group into a LOD group.
  const std::size_t group = nodes.size();
  Json& groupNode = nodes.emplace_back(Json::value_t::object);
  groupNode["name"] = rootName;
  Json children = Json::array({0});
  for (const Json& root : levelRoots) children.push_back(root);
  groupNode["children"] = std::move(children);
  nodes[0]["name"] = rootName + "_LOD0";
  document["scenes"][0]["nodes"] = Json::array({group});
}

}  // namespace mcl::engine::gltf_lod

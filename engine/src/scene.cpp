#include "mcl/engine/scene.h"

namespace mcl::engine {

std::size_t Scene::triangleCount() const {
  std::size_t total = 0;
  for (const SceneMesh& mesh : meshes) total += mesh.triangleCount();
  return total;
}

std::size_t Scene::vertexCount() const {
  std::size_t total = 0;
  for (const SceneMesh& mesh : meshes) total += mesh.positions.size();
  return total;
}

void Scene::clear() {
  nodes.clear();
  meshes.clear();
}


}  // namespace mcl::engine

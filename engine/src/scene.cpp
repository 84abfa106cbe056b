#include "mcl/engine/scene.h"

#include <glm/common.hpp>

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

bool Scene::bounds(glm::vec3& min, glm::vec3& max) const {
  bool any = false;
  glm::vec3 lo(0.0f), hi(0.0f);
  for (const SceneMesh& mesh : meshes) {
    const glm::vec3 origin = mesh.node < nodes.size() ? nodes[mesh.node].origin : glm::vec3(0.0f);
    for (const glm::vec3& p : mesh.positions) {
      const glm::vec3 v = origin + p;
      lo = any ? glm::min(lo, v) : v;
      hi = any ? glm::max(hi, v) : v;
      any = true;
    }
  }
  if (any) {
    min = lo;
    max = hi;
  }
  return any;
}

void Scene::clear() {
  nodes.clear();
  meshes.clear();
  materials.clear();
}


}  // namespace mcl::engine

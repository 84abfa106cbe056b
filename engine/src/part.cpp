#include "mcl/engine/part.h"

#include <algorithm>

namespace mcl::engine {

const ShapeKey* Part::findShapeKey(const std::string& name) const {
  for (const auto& key : shapeKeys)
    if (key.name == name) return &key;
  return nullptr;
}

void Part::morphedPositions(const std::vector<float>& weights, std::vector<glm::vec3>& out) const {
  out = positions;
  const std::size_t keyCount = std::min(weights.size(), shapeKeys.size());
  for (std::size_t k = 0; k < keyCount; ++k) {
    const float w = weights[k];
    if (w == 0.0f) continue;
    const auto& deltas = shapeKeys[k].positionDeltas;
    for (std::size_t v = 0; v < out.size() && v < deltas.size(); ++v) out[v] += w * deltas[v];
  }
}

bool Part::anchorPosition(const std::string& name, const std::vector<float>& weights, glm::vec3& out) const {
  for (const auto& anchor : staticAnchors) {
    if (anchor.name != name) continue;
    out = anchor.position;
    return true;
  }
  for (const auto& anchor : colorAnchors) {
    if (anchor.name != name) continue;
    glm::dvec3 sum(0.0);
    const std::size_t keyCount = std::min(weights.size(), shapeKeys.size());
    for (std::uint32_t v : anchor.vertices) {
      glm::vec3 p = positions[v];
      for (std::size_t k = 0; k < keyCount; ++k)
        if (weights[k] != 0.0f && v < shapeKeys[k].positionDeltas.size())
          p += weights[k] * shapeKeys[k].positionDeltas[v];
      sum += glm::dvec3(p);
    }
    out = anchor.vertices.empty() ? glm::vec3(0.0f) : glm::vec3(sum / double(anchor.vertices.size()));
    return true;
  }
  return false;
}

std::vector<float> Part::fileWeights() const {
  std::vector<float> weights;
  weights.reserve(shapeKeys.size());
  for (const auto& key : shapeKeys) weights.push_back(key.fileWeight);
  return weights;
}

}  // namespace mcl::engine

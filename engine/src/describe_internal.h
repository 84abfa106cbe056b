// Internal to the engine: the formulas of mcl::ModelInfo shared by describePart (from a Part) and
// the loader's metadata path (from its state before the Part is built), so both give the same
// numbers to the last bit.
#pragma once
#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "mcl/engine/model_provider.h"

namespace mcl::engine::describe_detail {

inline std::array<float, 3> toArray(const glm::vec3& v) { return {v.x, v.y, v.z}; }

// A colour anchor's position at weights 0: the mean of its points, summed in double as
// Part::anchorPosition does.
inline glm::vec3 meanOfPoints(const std::vector<glm::vec3>& points) {
  glm::dvec3 sum(0.0);
  for (const glm::vec3& p : points) sum += glm::dvec3(p);
  return points.empty() ? glm::vec3(0.0f) : glm::vec3(sum / double(points.size()));
}

// Whether a shape key's delta at weight 1 moves a vertex of an anchor's region.
inline bool movesRegion(const glm::vec3& delta) { return glm::length(delta) > kRegionMoveThreshold; }

}  // namespace mcl::engine::describe_detail

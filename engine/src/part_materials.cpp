// Triangles grouped by material, shared by the part loaders.
#include <algorithm>
#include <numeric>

#include "part_building.h"

namespace mcl::engine {

void assignMaterials(Part& part, std::vector<PartMaterial> materials, std::vector<std::uint32_t>& triangleMaterial) {
  part.materials.clear();
  part.materialRanges.clear();
  if (std::all_of(triangleMaterial.begin(), triangleMaterial.end(), [](std::uint32_t m) { return m == kNoPartMaterial; }))
    return;
  part.materials = std::move(materials);
  std::uint32_t paint = kNoPartMaterial;
  for (std::uint32_t& m : triangleMaterial) {
    if (m != kNoPartMaterial) continue;
    if (paint == kNoPartMaterial) {
      paint = std::uint32_t(part.materials.size());
      part.materials.emplace_back();
      part.materials.back().material.name = "paint";
      part.materials.back().material.materialClass = MaterialClass::Paint;
    }
    m = paint;
  }
  const std::size_t triangles = part.indices.size() / 3;
  // Counting sort: stable, and linear in the triangles.
  std::vector<std::uint32_t> first(part.materials.size() + 1, 0);
  for (std::size_t t = 0; t < triangles; ++t) ++first[triangleMaterial[t] + 1];
  std::partial_sum(first.begin(), first.end(), first.begin());
  for (std::uint32_t m = 0; m < part.materials.size(); ++m)
    if (first[m + 1] > first[m]) part.materialRanges.push_back({m, first[m], first[m + 1] - first[m]});
  std::vector<std::uint32_t> sorted(part.indices.size());
  std::vector<std::uint32_t> next(first.begin(), first.end() - 1);
  for (std::size_t t = 0; t < triangles; ++t) {
    const std::uint32_t to = next[triangleMaterial[t]]++;
    for (int c = 0; c < 3; ++c) sorted[3 * std::size_t(to) + c] = part.indices[3 * t + c];
  }
  part.indices = std::move(sorted);
}

}  // namespace mcl::engine

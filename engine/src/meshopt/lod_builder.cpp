// Levels of detail with meshoptimizer 0.18 (Debian's libmeshoptimizer-dev). Borders stay where
// they are by meshopt_SimplifyLockBorder, which locks every vertex on an edge that only one
// triangle of the simplified set uses. Colour regions are simplified one at a time, so the
// border between two colours is such an edge on both sides and is locked too (0.18 has no
// per-vertex lock; that came with meshopt_simplifyWithAttributes in 0.21).
#include "mcl/engine/lod_builder.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <mutex>
#include <string>
#include <unordered_map>

#include <meshoptimizer.h>

#include "../generator_internal.h"

namespace mcl::engine {
namespace {

constexpr std::uint32_t kMixedColors = ~std::uint32_t{0};  // a triangle whose corners differ in colour
constexpr std::uint32_t kNotKept = ~std::uint32_t{0};      // a vertex no kept triangle uses

// Which triangles a level keeps, compacted: the mesh's vertices it uses in order of first use,
// and its triangles as indices into that list.
struct LevelPlan {
  std::vector<std::uint32_t> vertices;
  std::vector<std::uint32_t> indices;
  std::vector<std::uint32_t> keptPerSurface;  // triangles kept of each surface, in surface order
};

LevelPlan compact(const std::vector<std::uint32_t>& kept, std::size_t vertexCount) {
  LevelPlan plan;
  std::vector<std::uint32_t> remap(vertexCount, kNotKept);
  plan.indices.reserve(kept.size());
  for (std::uint32_t v : kept) {
    if (remap[v] == kNotKept) {
      remap[v] = static_cast<std::uint32_t>(plan.vertices.size());
      plan.vertices.push_back(v);
    }
    plan.indices.push_back(remap[v]);
  }
  return plan;
}

// Small keys for the distinct values keyOf(0 … count-1) gives, in order of first appearance.
template <typename Key, typename KeyOf>
std::vector<std::uint32_t> keysOf(std::size_t count, KeyOf keyOf) {
  std::map<Key, std::uint32_t> ids;
  std::vector<std::uint32_t> keys(count);
  for (std::size_t v = 0; v < count; ++v)
    keys[v] = ids.emplace(keyOf(v), static_cast<std::uint32_t>(ids.size())).first->second;
  return keys;
}

using ColorBits = std::array<std::uint32_t, 4>;

ColorBits bitsOf(const glm::vec4& color) {
  ColorBits bits;
  std::memcpy(bits.data(), &color.x, sizeof bits);
  return bits;
}

std::vector<std::uint32_t> meshColorKeys(const std::vector<glm::vec4>& colors) {
  return keysOf<ColorBits>(colors.size(), [&](std::size_t v) { return bitsOf(colors[v]); });
}

// A part's colour regions as the generator paints them: paint-layer white (the primary colour),
// black (the secondary) and each other colour as modelled.
std::vector<std::uint32_t> partColorKeys(const CompiledModel& model) {
  const Part& part = *model.part;
  const bool hasColors = part.colors.size() == part.positions.size();
  return keysOf<std::pair<int, ColorBits>>(part.positions.size(), [&](std::size_t v) {
    const Paint paint = v < model.paint.size() ? model.paint[v] : Paint::Other;
    const ColorBits bits = paint == Paint::Other && hasColors ? bitsOf(part.colors[v]) : ColorBits{};
    return std::make_pair(static_cast<int>(paint), bits);
  });
}

// The surface (material run) of each triangle, from runs of (first triangle, triangle count).
template <typename Runs, typename FirstAndCount>
std::vector<std::uint32_t> surfacesOfTriangles(std::size_t triangles, const Runs& runs, FirstAndCount firstAndCount) {
  std::vector<std::uint32_t> surfaces(triangles, 0);
  for (std::size_t s = 0; s < runs.size(); ++s) {
    const auto [first, count] = firstAndCount(runs[s]);
    for (std::size_t t = first; t < first + count && t < triangles; ++t) surfaces[t] = static_cast<std::uint32_t>(s);
  }
  return surfaces;
}

std::vector<LevelPlan> planLevels(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& colorKeys,
                                  const std::vector<std::uint32_t>& indices,
                                  const std::vector<std::uint32_t>& triangleSurfaces, const LodSettings& settings) {
  std::vector<LevelPlan> plans;
  for (float ratio : settings.ratios) {
    std::vector<std::uint32_t> keptPerSurface;
    plans.push_back(compact(simplifyLockingBorders(positions, colorKeys, indices, ratio, settings.maxError,
                                                   &triangleSurfaces, &keptPerSurface),
                            positions.size()));
    plans.back().keptPerSurface = std::move(keptPerSurface);
  }
  return plans;
}

// Whether the mesh's triangles are the part's (0), the part's with the winding flipped as the
// generator flips a mirrored part's (1), or neither (-1).
int windingAgainst(const std::vector<std::uint32_t>& mesh, const std::vector<std::uint32_t>& part) {
  if (mesh.size() != part.size()) return -1;
  if (mesh == part) return 0;
  for (std::size_t i = 0; i + 2 < mesh.size(); i += 3)
    if (mesh[i] != part[i] || mesh[i + 1] != part[i + 2] || mesh[i + 2] != part[i + 1]) return -1;
  return 1;
}

template <typename T>
void gather(const std::vector<T>& from, const std::vector<std::uint32_t>& vertices, std::vector<T>& to) {
  to.resize(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) to[i] = from[vertices[i]];
}

// `out` becomes `mesh` with only the plan's triangles and the vertices they use.
void applyPlan(const SceneMesh& mesh, const LevelPlan& plan, bool flipWinding, SceneMesh& out) {
  out.name = mesh.name;
  out.node = mesh.node;
  out.callLocation = mesh.callLocation;
  gather(mesh.positions, plan.vertices, out.positions);
  if (mesh.normals.size() == mesh.positions.size()) gather(mesh.normals, plan.vertices, out.normals);
  else out.normals.clear();
  if (mesh.colors.size() == mesh.positions.size()) gather(mesh.colors, plan.vertices, out.colors);
  else out.colors.clear();
  out.indices = plan.indices;
  // The level keeps LOD 0's materials: the plan's triangles come ordered by surface.
  out.surfaces.clear();
  std::uint32_t first = 0;
  for (std::size_t s = 0; s < mesh.surfaces.size() && s < plan.keptPerSurface.size(); ++s) {
    if (plan.keptPerSurface[s] > 0) out.surfaces.push_back({mesh.surfaces[s].material, 3 * first, 3 * plan.keptPerSurface[s]});
    first += plan.keptPerSurface[s];
  }
  if (flipWinding)
    for (std::size_t i = 0; i + 2 < out.indices.size(); i += 3) std::swap(out.indices[i + 1], out.indices[i + 2]);
  out.morphTargets.resize(mesh.morphTargets.size());
  for (std::size_t k = 0; k < mesh.morphTargets.size(); ++k) {
    const MorphTarget& target = mesh.morphTargets[k];
    out.morphTargets[k].name = target.name;
    out.morphTargets[k].weight = target.weight;
    gather(target.positionDeltas, plan.vertices, out.morphTargets[k].positionDeltas);
    if (target.normalDeltas.size() == mesh.normals.size() && !target.normalDeltas.empty())
      gather(target.normalDeltas, plan.vertices, out.morphTargets[k].normalDeltas);
    else
      out.morphTargets[k].normalDeltas.clear();
  }
}

// The shape the mesh shows: with keep-morphs its positions are the base shape.
std::vector<glm::vec3> shownPositions(const SceneMesh& mesh) {
  std::vector<glm::vec3> positions = mesh.positions;
  for (const MorphTarget& target : mesh.morphTargets)
    for (std::size_t v = 0; v < positions.size() && v < target.positionDeltas.size(); ++v)
      positions[v] += target.weight * target.positionDeltas[v];
  return positions;
}

}  // namespace

std::vector<std::uint32_t> simplifyLockingBorders(const std::vector<glm::vec3>& positions,
                                                  const std::vector<std::uint32_t>& colorKeys,
                                                  const std::vector<std::uint32_t>& indices, float ratio,
                                                  float maxError, const std::vector<std::uint32_t>* triangleSurfaces,
                                                  std::vector<std::uint32_t>* keptPerSurface) {
  std::vector<std::uint32_t> kept;
  if (keptPerSurface) keptPerSurface->clear();
  if (positions.empty() || indices.size() < 3) return kept;
  const auto keyOf = [&](std::uint32_t v) { return v < colorKeys.size() ? colorKeys[v] : 0u; };
  const auto surfaceOf = [&](std::size_t triangle) {
    return triangleSurfaces && triangle < triangleSurfaces->size() ? (*triangleSurfaces)[triangle] : 0u;
  };
  // Triangles by surface and colour region, each region's triangles in their original order.
  struct Triangle {
    std::uint32_t surface, key, firstIndex;
  };
  std::vector<Triangle> regions;
  regions.reserve(indices.size() / 3);
  for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
    const std::uint32_t a = keyOf(indices[i]), b = keyOf(indices[i + 1]), c = keyOf(indices[i + 2]);
    regions.push_back({surfaceOf(i / 3), a == b && b == c ? a : kMixedColors, static_cast<std::uint32_t>(i)});
  }
  std::stable_sort(regions.begin(), regions.end(), [](const Triangle& x, const Triangle& y) {
    return x.surface != y.surface ? x.surface < y.surface : x.key < y.key;
  });
  std::vector<std::uint32_t> region, simplified;
  for (std::size_t begin = 0; begin < regions.size();) {
    std::size_t end = begin;
    region.clear();
    for (; end < regions.size() && regions[end].surface == regions[begin].surface && regions[end].key == regions[begin].key;
         ++end)
      region.insert(region.end(), indices.begin() + regions[end].firstIndex, indices.begin() + regions[end].firstIndex + 3);
    const std::size_t target = static_cast<std::size_t>(static_cast<double>(region.size() / 3) * ratio) * 3;
    simplified.resize(region.size());
    const std::size_t count =
        meshopt_simplify(simplified.data(), region.data(), region.size(), &positions[0].x, positions.size(),
                         sizeof(glm::vec3), target, maxError, meshopt_SimplifyLockBorder, nullptr);
    kept.insert(kept.end(), simplified.begin(), simplified.begin() + static_cast<std::ptrdiff_t>(count));
    if (keptPerSurface) {
      const std::uint32_t surface = regions[begin].surface;
      if (keptPerSurface->size() <= surface) keptPerSurface->resize(surface + 1, 0);
      (*keptPerSurface)[surface] += static_cast<std::uint32_t>(count / 3);
    }
    begin = end;
  }
  return kept;
}

struct LodBuilder::Plans {
  std::unordered_map<std::string, std::size_t> modelByName;
  std::unique_ptr<std::once_flag[]> planned;
  std::vector<std::vector<LevelPlan>> models;  // per model of the program, per level

  const std::vector<LevelPlan>& of(const CompiledModel& model, std::size_t index, const LodSettings& settings) {
    std::call_once(planned[index], [&] {
      // The surfaces of every mesh of a model are the part's material ranges, in order
      // (generator_materials.cpp, addSurfaces).
      const Part& part = *model.part;
      const auto surfaces = surfacesOfTriangles(part.indices.size() / 3, part.materialRanges, [](const MaterialRange& r) {
        return std::pair<std::size_t, std::size_t>(r.firstTriangle, r.triangleCount);
      });
      models[index] = planLevels(part.positions, partColorKeys(model), part.indices, surfaces, settings);
    });
    return models[index];
  }
};

LodBuilder::LodBuilder(LodSettings settings, std::shared_ptr<const CompiledProgram> program)
    : settings_(std::move(settings)), program_(std::move(program)), plans_(std::make_unique<Plans>()) {
  if (!program_) return;
  const auto& models = program_->data().models;
  plans_->planned.reset(new std::once_flag[models.size()]);
  plans_->models.resize(models.size());
  for (std::size_t m = 0; m < models.size(); ++m)
    if (models[m].part) plans_->modelByName.emplace(models[m].name, m);
}

LodBuilder::~LodBuilder() = default;

void LodBuilder::build(const Scene& scene, LevelsOfDetail& levels) const {
  levels.form = settings_.form;
  levels.screenCoverage = screenCoverageFor(settings_.ratios);
  levels.levels.resize(settings_.ratios.size());
  for (std::size_t k = 0; k < levels.levels.size(); ++k) {
    levels.levels[k].ratio = settings_.ratios[k];
    levels.levels[k].meshes.resize(scene.meshes.size());
  }
  std::vector<LevelPlan> ownPlans;
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const SceneMesh& mesh = scene.meshes[m];
    const std::vector<LevelPlan>* plans = nullptr;
    int winding = -1;
    const auto found = plans_->modelByName.find(mesh.name);
    if (found != plans_->modelByName.end()) {
      const CompiledModel& model = program_->data().models[found->second];
      winding = mesh.positions.size() == model.part->positions.size()
                    ? windingAgainst(mesh.indices, model.part->indices)
                    : -1;
      if (winding >= 0) plans = &plans_->of(model, found->second, settings_);
    }
    if (!plans) {
      const auto surfaces = surfacesOfTriangles(mesh.indices.size() / 3, mesh.surfaces, [](const SceneSurface& s) {
        return std::pair<std::size_t, std::size_t>(s.firstIndex / 3, s.indexCount / 3);
      });
      ownPlans = planLevels(shownPositions(mesh), meshColorKeys(mesh.colors), mesh.indices, surfaces, settings_);
      plans = &ownPlans;
      winding = 0;
    }
    for (std::size_t k = 0; k < levels.levels.size(); ++k)
      applyPlan(mesh, (*plans)[k], winding == 1, levels.levels[k].meshes[m]);
  }
}

}  // namespace mcl::engine

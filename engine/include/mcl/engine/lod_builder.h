// Makes levels of detail with meshoptimizer (library mcl_engine_meshopt; docs/generator.md,
// "Levels of detail"). Each rendered part is simplified on its own, one primitive at a time,
// with every vertex on a border locked where it is: the part's open boundary (where it meets
// the parts snapped to it) and the borders between its colour regions (the paint layer's
// primary and secondary, trim colours), so no crack opens between parts and no colour bleeds.
//
//   LodBuilder lods(settings, compiled);   // once; shared by any number of threads
//   lods.build(scene, levels);             // per generated scene
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "mcl/engine/generator.h"
#include "mcl/engine/lod.h"
#include "mcl/engine/scene.h"

namespace mcl::engine {

class LodBuilder {
 public:
  // With `program`, each part's levels are planned once, on the part as modelled, and every
  // rendering of it reuses that plan (its shape keys, scale and mirroring move the kept
  // vertices exactly as in LOD 0). Meshes that no part of `program` made, or every mesh when
  // there is no program, are simplified on their own vertices.
  explicit LodBuilder(LodSettings settings, std::shared_ptr<const CompiledProgram> program = nullptr);
  ~LodBuilder();

  const LodSettings& settings() const { return settings_; }

  // Fills `levels` (cleared first, buffers reused) with settings().ratios.size() levels of
  // `scene`. The same scene and settings give the same levels, on any thread.
  void build(const Scene& scene, LevelsOfDetail& levels) const;

  struct Plans;  // the parts' plans, made on first use (lod_builder.cpp)

 private:
  LodSettings settings_;
  std::shared_ptr<const CompiledProgram> program_;
  std::unique_ptr<Plans> plans_;
};

// The triangles of one mesh that a level keeps, as indices into the mesh's vertices: each
// colour region of `indices` (triangles whose corners share one colour key) simplified on its
// own towards `ratio` of its triangles within `maxError`, its border vertices locked. Exposed
// for tests; LodBuilder uses it for every part.
//
// With `triangleSurfaces` (one entry per triangle of `indices`: the surface, i.e. the material
// run, it belongs to) a region is also one surface, so no kept triangle straddles two materials
// and the kept triangles come ordered by surface; `keptPerSurface` (when given) then receives
// how many triangles each surface keeps (index = surface).
std::vector<std::uint32_t> simplifyLockingBorders(const std::vector<glm::vec3>& positions,
                                                  const std::vector<std::uint32_t>& colorKeys,
                                                  const std::vector<std::uint32_t>& indices, float ratio,
                                                  float maxError,
                                                  const std::vector<std::uint32_t>* triangleSurfaces = nullptr,
                                                  std::vector<std::uint32_t>* keptPerSurface = nullptr);

}  // namespace mcl::engine

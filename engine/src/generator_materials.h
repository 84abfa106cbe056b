// Internal to the generator: the materials of rendered parts and procedural wear
// (docs/generator.md, "Materials" and "Wear").
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "generator_internal.h"

namespace mcl::engine {

// A part's SurfaceInfo (generator_internal.h).
inline constexpr float kSharpEdgeDegrees = 45.0f;
SurfaceInfo describeSurfaces(const Part& part);

// The paint's finish from a compiled finish() call's values (roughness, metalness, clearcoat,
// clamped to [0, 1]) or a named finish.
PaintFinish paintFinish(double roughness, double metalness, double clearcoat, const char* name);

// The scene's materials while a vehicle is built: de-duplicated by look, named after the class
// or the part author's material (docs/generator.md).
class SceneMaterials {
 public:
  void clear() { baseNames_.clear(); }
  // The index in scene.materials of `material`, added when no material of the same name and
  // look is there yet (a second look of one name becomes "name.2", …).
  std::uint32_t add(Scene& scene, Material material);

 private:
  std::vector<std::string> baseNames_;  // parallel to scene.materials: the name before numbering
};

// Fills mesh.surfaces for a rendered part: one surface per material range of the part (one for
// a part without materials, which is all paint).
void addSurfaces(const CompiledModel& model, const PaintFinish& finish, float wear, Scene& scene,
                 SceneMaterials& materials, SceneMesh& mesh);

// Paint colour faded by `wear`: lighter and less saturated.
glm::vec3 fadedPaint(const glm::vec3& linear, float wear);

// Bakes dirt on low surfaces and rust at sharp edges into the vertex colours of every mesh;
// `models[m]` is the model of scene.meshes[m]. Deterministic for a given seed.
void applyWear(const CompiledData& data, const std::vector<std::uint32_t>& models, float wear, std::uint64_t seed,
               double vehicleHeight, Scene& scene);

}  // namespace mcl::engine

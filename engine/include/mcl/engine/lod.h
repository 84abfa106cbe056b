// Levels of detail (docs/generator.md, "Levels of detail"): simplified copies of a scene's
// meshes that the glTF writer puts beside LOD 0, as MSFT_lod or as sibling `_LODn` nodes. The
// levels are made by LodBuilder (lod_builder.h, which needs meshoptimizer); this header holds
// what the writer and the command line need, so that every tool can write levels it is given.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "mcl/engine/scene.h"

namespace mcl::engine {

// How the levels appear in a glTF file.
enum class LodForm {
  MsftLod,       // the root node carries MSFT_lod; the levels' nodes are in no scene
  SiblingNodes,  // the scene holds NAME_LOD0, NAME_LOD1, … under one node NAME
};

struct LodSettings {
  // One entry per simplified level (LOD 1, 2, …): the fraction of LOD 0's triangles it aims at,
  // strictly decreasing, each in (0, 1).
  std::vector<float> ratios;
  // The largest deviation a level may have, relative to the size of each part (meshoptimizer's
  // relative error): a part that cannot reach its ratio within it keeps more triangles.
  float maxError = 0.05f;
  LodForm form = LodForm::MsftLod;
};

// One simplified level.
struct LodLevel {
  float ratio = 1;                // the fraction of LOD 0's triangles asked for
  std::vector<SceneMesh> meshes;  // parallel to Scene::meshes: same names and nodes
  std::size_t triangleCount() const;
};

struct LevelsOfDetail {
  LodForm form = LodForm::MsftLod;
  std::vector<LodLevel> levels;  // LOD 1, 2, …
  // MSFT_screencoverage: entry k is the screen height fraction down to which LOD k is shown
  // (k = 0 … levels.size()); the last, 0, means the coarsest level is never culled.
  std::vector<float> screenCoverage;
  bool empty() const { return levels.empty(); }
};

// The screen coverage of each level for `ratios` (see LevelsOfDetail::screenCoverage).
std::vector<float> screenCoverageFor(const std::vector<float>& ratios);

// mcl-gen --lod: "N" (a whole number 2 … 8) is a chain of N levels counting LOD 0, level k
// aiming at 2^-k of LOD 0's triangles; "R1,R2,…" lists the ratios themselves. False with
// `error` saying what was expected.
bool parseLodLevels(std::string_view text, std::vector<float>& ratios, std::string& error);
// mcl-gen --lod-error: a number in (0, 1].
bool parseLodError(std::string_view text, float& error, std::string& message);
// mcl-gen --lod-form: "msft" or "nodes".
bool parseLodForm(std::string_view text, LodForm& form, std::string& error);

}  // namespace mcl::engine

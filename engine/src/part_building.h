// Internal to the engine: what every part loader shares once its format is parsed — reading the
// file within the size limit, and the normals that shape keys turn (so COLLADA and glTF parts
// morph their shading the same way).
#pragma once
#include <string>

#include "mcl/engine/collada.h"
#include "mcl/engine/part.h"

namespace mcl::engine {

// Reads the file's bytes within the size limit; false with `error` filled when it cannot
// (notFound set when the file does not exist).
bool readPartFile(const std::string& path, LoadError& error, const LoadLimits& limits, std::string& bytes);

// A triangle that a loader found no material for.
inline constexpr std::uint32_t kNoPartMaterial = UINT32_MAX;

// Gives the part `materials` and sorts its triangles by `triangleMaterial` (one entry per
// triangle: an index into `materials` or kNoPartMaterial), keeping their order within a
// material, and fills part.materialRanges. Triangles without a material are paint; a part none
// of whose triangles has one keeps no materials (all paint, docs/parts.md).
void assignMaterials(Part& part, std::vector<PartMaterial> materials, std::vector<std::uint32_t>& triangleMaterial);

// Fills ShapeKey::normalDeltas of every key that moves something, from the part's triangles.
void addNormalDeltas(Part& part);

}  // namespace mcl::engine

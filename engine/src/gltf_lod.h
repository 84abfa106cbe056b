// Internal to the engine: how the scene writer (gltf_writer.cpp) puts levels of detail into a
// glTF document. Every level's nodes come after LOD 0's, so node i is still container i and node
// containers + m still mesh m (the editor maps nodes by index).
#pragma once
#include <functional>

#include <nlohmann/json.hpp>

#include "mcl/engine/lod.h"
#include "mcl/engine/scene.h"

namespace mcl::engine::gltf_lod {

using Json = nlohmann::ordered_json;

// Appends the levels' nodes to `nodes` and their meshes (made by `meshJson`, the writer's own,
// so that a level's primitives are written exactly as LOD 0's) to `meshes`, and links them to
// LOD 0 as `levels.form` says. `isWritable` is the writer's test for a mesh worth a glTF mesh.
void appendLevels(const Scene& scene, const LevelsOfDetail& levels, Json& document, Json& nodes, Json& meshes,
                  const std::function<bool(const SceneMesh&)>& isWritable,
                  const std::function<Json(const SceneMesh&)>& meshJson);

}  // namespace mcl::engine::gltf_lod

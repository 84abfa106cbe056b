// Internal to the engine: materials in glTF 2.0, read by the part reader and written by the
// vehicle writer and `mcl-part --convert`, so that what one writes the other reads back.
#pragma once
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gltf_json.h"
#include "mcl/engine/material.h"

namespace mcl::engine::gltf_materials {

using Json = nlohmann::ordered_json;

// One element of a document's `materials`: metallic-roughness factors, emission, alpha,
// KHR_materials_emissive_strength, _transmission, _ior and _clearcoat. Textures are noted, not
// read. Fails (gltf_detail::fail) on a member of the wrong type, naming `where`.
PartMaterial readMaterial(const gltf_detail::JsonValue& material, const std::string& where);

// The element of `materials` for `material`; the extensions it uses are added to `extensions`.
Json materialJson(const Material& material, std::set<std::string>& extensions);

// The document's `materials` and the `extensionsUsed` they need, when there are any.
void addMaterials(const std::vector<Material>& materials, Json& document);

}  // namespace mcl::engine::gltf_materials

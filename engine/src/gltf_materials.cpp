#include "gltf_materials.h"

#include <algorithm>

#include "gltf_binary.h"
#include "gltf_document.h"

namespace mcl::engine::gltf_materials {

namespace {

using gltf_detail::fail;
using gltf_detail::JsonValue;
using gltf_detail::numberMember;
using gltf_detail::objectMember;

float unitMember(const JsonValue& object, const char* key, const std::string& where, float fallback) {
  return std::clamp(static_cast<float>(numberMember(object, key, where, fallback)), 0.0f, 1.0f);
}

// `n` numbers of the array `key`, each clamped to [0, 1]; false when the member is absent.
bool factors(const JsonValue& object, const char* key, const std::string& where, std::size_t n, float* out) {
  const JsonValue* a = gltf_detail::arrayMember(object, key, where);
  if (!a) return false;
  if (a->size() != n) fail(where + "." + key + " has " + std::to_string(a->size()) + " numbers, not " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i) {
    if (!(*a)[i].is_number()) fail(where + "." + key + " holds something that is not a number");
    out[i] = std::clamp((*a)[i].get<float>(), 0.0f, 1.0f);
  }
  return true;
}

}  // namespace

PartMaterial readMaterial(const JsonValue& json, const std::string& where) {
  if (!json.is_object()) fail(where + " must be an object");
  PartMaterial out;
  Material& m = out.material;
  m.name = gltf_detail::stringMember(json, "name", where);
  if (m.name.empty()) m.name = "material";
  m.materialClass = classOfMaterialName(m.name);
  bool texture = false;
  if (const JsonValue* pbr = objectMember(json, "pbrMetallicRoughness", where)) {
    const std::string pw = where + ".pbrMetallicRoughness";
    float base[4];
    if (factors(*pbr, "baseColorFactor", pw, 4, base)) m.baseColor = {base[0], base[1], base[2], base[3]};
    // glTF's defaults: a material that names no factor is fully metallic and rough.
    m.metallic = unitMember(*pbr, "metallicFactor", pw, 1.0f);
    m.roughness = unitMember(*pbr, "roughnessFactor", pw, 1.0f);
    texture = pbr->contains("baseColorTexture") || pbr->contains("metallicRoughnessTexture");
  } else {
    m.metallic = 1.0f;
    m.roughness = 1.0f;
  }
  for (const char* map : {"normalTexture", "occlusionTexture", "emissiveTexture"}) texture = texture || json.contains(map);
  out.ignoredTextures = texture;
  float emissive[3];
  if (factors(json, "emissiveFactor", where, 3, emissive)) m.emissive = {emissive[0], emissive[1], emissive[2]};
  const std::string mode = gltf_detail::stringMember(json, "alphaMode", where);
  if (mode == "BLEND") m.alphaMode = AlphaMode::Blend;
  else if (mode == "MASK") m.alphaMode = AlphaMode::Mask;
  else if (!mode.empty() && mode != "OPAQUE") fail(where + ".alphaMode is '" + mode + "', not OPAQUE, MASK or BLEND");
  m.alphaCutoff = static_cast<float>(numberMember(json, "alphaCutoff", where, 0.5));
  if (auto it = json.find("doubleSided"); it != json.end()) {
    if (!it->is_boolean()) fail(where + ".doubleSided must be true or false");
    m.doubleSided = it->get<bool>();
  }
  if (const JsonValue* extensions = objectMember(json, "extensions", where)) {
    const std::string ew = where + ".extensions";
    if (const JsonValue* e = objectMember(*extensions, "KHR_materials_emissive_strength", ew))
      m.emissiveStrength = std::max(0.0f, float(numberMember(*e, "emissiveStrength", ew + ".KHR_materials_emissive_strength", 1.0)));
    if (const JsonValue* e = objectMember(*extensions, "KHR_materials_transmission", ew))
      m.transmission = unitMember(*e, "transmissionFactor", ew + ".KHR_materials_transmission", 0.0f);
    if (const JsonValue* e = objectMember(*extensions, "KHR_materials_ior", ew))
      m.ior = std::max(1.0f, float(numberMember(*e, "ior", ew + ".KHR_materials_ior", 1.5)));
    if (const JsonValue* e = objectMember(*extensions, "KHR_materials_clearcoat", ew)) {
      m.clearcoat = unitMember(*e, "clearcoatFactor", ew + ".KHR_materials_clearcoat", 0.0f);
      m.clearcoatRoughness = unitMember(*e, "clearcoatRoughnessFactor", ew + ".KHR_materials_clearcoat", 0.0f);
    }
  }
  return out;
}

Json materialJson(const Material& m, std::set<std::string>& extensions) {
  Json out(Json::value_t::object);
  out["name"] = m.name;
  Json pbr(Json::value_t::object);
  if (m.baseColor != glm::vec4(1.0f)) pbr["baseColorFactor"] = {m.baseColor.r, m.baseColor.g, m.baseColor.b, m.baseColor.a};
  pbr["metallicFactor"] = m.metallic;
  pbr["roughnessFactor"] = m.roughness;
  out["pbrMetallicRoughness"] = std::move(pbr);
  if (m.emissive != glm::vec3(0.0f)) out["emissiveFactor"] = {m.emissive.r, m.emissive.g, m.emissive.b};
  if (m.alphaMode != AlphaMode::Opaque) out["alphaMode"] = alphaModeName(m.alphaMode);
  if (m.alphaMode == AlphaMode::Mask && m.alphaCutoff != 0.5f) out["alphaCutoff"] = m.alphaCutoff;
  if (m.doubleSided) out["doubleSided"] = true;
  Json ext(Json::value_t::object);
  if (m.emissiveStrength != 1.0f && m.emissive != glm::vec3(0.0f)) {
    ext["KHR_materials_emissive_strength"]["emissiveStrength"] = m.emissiveStrength;
    extensions.insert("KHR_materials_emissive_strength");
  }
  if (m.transmission > 0.0f) {
    ext["KHR_materials_transmission"]["transmissionFactor"] = m.transmission;
    extensions.insert("KHR_materials_transmission");
  }
  if (m.ior != 1.5f) {
    ext["KHR_materials_ior"]["ior"] = m.ior;
    extensions.insert("KHR_materials_ior");
  }
  if (m.clearcoat > 0.0f) {
    Json& coat = ext["KHR_materials_clearcoat"];
    coat["clearcoatFactor"] = m.clearcoat;
    coat["clearcoatRoughnessFactor"] = m.clearcoatRoughness;
    extensions.insert("KHR_materials_clearcoat");
  }
  if (!ext.empty()) out["extensions"] = std::move(ext);
  return out;
}

void addMaterials(const std::vector<Material>& materials, Json& document) {
  if (materials.empty()) return;
  std::set<std::string> extensions;
  Json array = Json::array();
  for (const Material& m : materials) array.push_back(materialJson(m, extensions));
  document["materials"] = std::move(array);
  if (extensions.empty()) return;
  // Appended: levels of detail (MSFT_lod) may already have named theirs.
  for (const std::string& e : extensions) gltf_binary::addExtensionName(document, "extensionsUsed", e);
}

}  // namespace mcl::engine::gltf_materials

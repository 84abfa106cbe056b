#include "mcl/engine/material.h"

#include <algorithm>
#include <cctype>

#include "mcl/lang/builtins.h"

namespace mcl::engine {

const char* materialClassName(MaterialClass materialClass) {
  switch (materialClass) {
    case MaterialClass::Paint: return "paint";
    case MaterialClass::Glass: return "glass";
    case MaterialClass::Chrome: return "chrome";
    case MaterialClass::Rubber: return "rubber";
    case MaterialClass::Light: return "light";
    case MaterialClass::Plastic: return "plastic";
    case MaterialClass::Metal: return "metal";
    case MaterialClass::Ordinary: break;
  }
  return "ordinary";
}

MaterialClass classOfMaterialName(std::string_view name) {
  const std::string_view word = name.substr(0, name.find('.'));
  std::string lower(word);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (MaterialClass c : {MaterialClass::Paint, MaterialClass::Glass, MaterialClass::Chrome, MaterialClass::Rubber,
                          MaterialClass::Light, MaterialClass::Plastic, MaterialClass::Metal})
    if (lower == materialClassName(c)) return c;
  return MaterialClass::Ordinary;
}

const char* alphaModeName(AlphaMode mode) {
  switch (mode) {
    case AlphaMode::Mask: return "MASK";
    case AlphaMode::Blend: return "BLEND";
    case AlphaMode::Opaque: break;
  }
  return "OPAQUE";
}

bool Material::sameLook(const Material& o) const {
  return materialClass == o.materialClass && baseColor == o.baseColor && metallic == o.metallic &&
         roughness == o.roughness && emissive == o.emissive && emissiveStrength == o.emissiveStrength &&
         alphaMode == o.alphaMode && alphaCutoff == o.alphaCutoff && doubleSided == o.doubleSided &&
         transmission == o.transmission && ior == o.ior && clearcoat == o.clearcoat &&
         clearcoatRoughness == o.clearcoatRoughness;
}

PaintFinish defaultFinish() {
  const FinishName* gloss = findFinishName("Gloss");
  return {float(gloss->roughness), float(gloss->metalness), float(gloss->clearcoat), gloss->name};
}

namespace {

float towards(float value, float target, float amount) { return value + (target - value) * amount; }

}  // namespace

Material classMaterial(MaterialClass materialClass, const Material& modelled, const PaintFinish& finish, float wear) {
  Material m;
  m.materialClass = materialClass;
  m.name = materialClassName(materialClass);
  const glm::vec4 tint = modelled.baseColor;
  wear = std::clamp(wear, 0.0f, 1.0f);
  switch (materialClass) {
    case MaterialClass::Paint:
      // White: the vertex colours carry the primary and secondary colours (docs/parts.md).
      m.roughness = towards(finish.roughness, 1.0f, 0.6f * wear);
      m.metallic = finish.metallic;
      m.clearcoat = finish.clearcoat * (1.0f - 0.8f * wear);
      m.clearcoatRoughness = towards(0.05f, 0.6f, wear);
      // "paint" with the default finish, "paint.matte" with a named one, "paint.custom" else.
      if (!*finish.name) {
        m.name = "paint.custom";
      } else if (std::string_view(finish.name) != "Gloss") {
        m.name = "paint.";
        for (const char* c = finish.name; *c; ++c) m.name += static_cast<char>(std::tolower(static_cast<unsigned char>(*c)));
      }
      break;
    case MaterialClass::Glass:
      // Blended, not transmitted: Godot ignores KHR_materials_transmission, and three.js renders
      // transmission in an extra pass; an alpha of 0.3 reads as glass in every viewer.
      m.baseColor = glm::vec4(glm::vec3(tint), std::min(tint.a, 0.3f));
      m.roughness = towards(0.05f, 0.4f, wear);
      m.alphaMode = AlphaMode::Blend;
      m.doubleSided = true;
      m.ior = modelled.ior;
      break;
    case MaterialClass::Chrome:
      m.baseColor = glm::vec4(glm::vec3(tint), 1.0f);
      m.metallic = 1.0f;
      m.roughness = towards(0.08f, 0.5f, wear);
      break;
    case MaterialClass::Rubber:
      m.baseColor = glm::vec4(0.02f, 0.02f, 0.02f, 1.0f);
      m.roughness = 0.9f;
      break;
    case MaterialClass::Light:
      m.baseColor = glm::vec4(glm::vec3(tint), 1.0f);
      m.emissive = modelled.emissive != glm::vec3(0.0f) ? modelled.emissive : glm::vec3(tint);
      m.roughness = 0.2f;
      break;
    case MaterialClass::Plastic:
      m.baseColor = glm::vec4(glm::vec3(tint), 1.0f);
      m.roughness = towards(0.5f, 0.8f, wear);
      break;
    case MaterialClass::Metal:
      m.baseColor = glm::vec4(glm::vec3(tint), 1.0f);
      m.metallic = 1.0f;
      m.roughness = towards(0.35f, 0.8f, wear);
      break;
    case MaterialClass::Ordinary:
      m = modelled;
      m.materialClass = MaterialClass::Ordinary;
      break;
  }
  return m;
}

}  // namespace mcl::engine

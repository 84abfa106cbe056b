// Materials of parts and of generated vehicles (docs/parts.md, "Materials"). A part's surfaces
// are classified by the name its author gave their material: the first dot-separated word,
// case-insensitive, picks the class (`glass.windshield` → glass); any other name is an ordinary
// material, kept as modelled. A part without materials is all paint.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace mcl::engine {

enum class MaterialClass : std::uint8_t { Ordinary, Paint, Glass, Chrome, Rubber, Light, Plastic, Metal };

// "paint", "glass", …, "ordinary".
const char* materialClassName(MaterialClass materialClass);
// The class a material name stands for: its first dot-separated word, case-insensitive.
MaterialClass classOfMaterialName(std::string_view name);

enum class AlphaMode : std::uint8_t { Opaque, Mask, Blend };
const char* alphaModeName(AlphaMode mode);  // "OPAQUE", "MASK", "BLEND" (glTF's spelling)

// A physically based material in glTF's metallic-roughness terms. Colours are linear.
struct Material {
  std::string name;
  MaterialClass materialClass = MaterialClass::Ordinary;
  glm::vec4 baseColor{1.0f};  // RGBA; alpha is the opacity
  float metallic = 0.0f;
  float roughness = 0.5f;
  glm::vec3 emissive{0.0f};
  float emissiveStrength = 1.0f;  // KHR_materials_emissive_strength when above 1
  AlphaMode alphaMode = AlphaMode::Opaque;
  float alphaCutoff = 0.5f;       // MASK only
  bool doubleSided = false;
  float transmission = 0.0f;      // KHR_materials_transmission
  float ior = 1.5f;               // KHR_materials_ior when not 1.5
  float clearcoat = 0.0f;         // KHR_materials_clearcoat
  float clearcoatRoughness = 0.0f;

  // Every field but the name.
  bool sameLook(const Material& other) const;
};

// A part's material as read from its file, with what the loader left out.
struct PartMaterial {
  Material material;
  bool ignoredTextures = false;  // the file gives it textures, which parts do not carry
};

// Triangles [firstTriangle, firstTriangle + triangleCount) of a part or mesh use one material.
struct MaterialRange {
  std::uint32_t material = 0;
  std::uint32_t firstTriangle = 0;
  std::uint32_t triangleCount = 0;
};

// The finish of the paint (`finish(...)` in a rule body): roughness, metalness, clearcoat.
struct PaintFinish {
  float roughness = 0.35f;
  float metallic = 0.0f;
  float clearcoat = 1.0f;
  const char* name = "";  // a named finish as written ("Matte"), empty for the numeric form
};

// Gloss (mcl/lang/builtins.h, finishNames()): what paint has when no finish() is in force.
PaintFinish defaultFinish();

// The material a class's surfaces get in a generated vehicle. `modelled` is the part's own
// material (its colour tints glass and lights); `wear` in [0, 1] roughens paint and dulls its
// clearcoat.
Material classMaterial(MaterialClass materialClass, const Material& modelled, const PaintFinish& finish, float wear);

}  // namespace mcl::engine

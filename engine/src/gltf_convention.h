// Internal to the engine: the MCL convention for parts in glTF 2.0 (docs/parts.md, "glTF parts"),
// shared by the reader (gltf_reader.cpp) and the writer of `mcl-part --convert`, so that what
// one writes the other reads back unchanged.
#pragma once
#include <cctype>
#include <cmath>
#include <string>
#include <string_view>

namespace mcl::engine::gltf_convention {

// The paint layer: the first colour attribute, which is what Blender's exporter makes of the
// active (render) colour layer.
inline constexpr std::string_view kPaintAttribute = "COLOR_0";

// Custom attribute of an anchor layer, as Blender's exporter names it: `_` + the layer's name in
// upper case. Anchor names are therefore case-insensitive in glTF parts and read in lower case.
inline std::string attributeOfAnchor(std::string_view anchor) {
  std::string out = "_";
  for (char c : anchor) out += char(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

// Colours: glTF stores vertex colours linear, and Blender's glTF exporter converts its colour
// layers to linear (COLOR_0 = srgb_to_linear of what its COLLADA exporter writes, measured on
// Blender 3.4). Parts keep colours as authored (sRGB), like a COLLADA part, so the reader turns
// them back before the paint layer and the anchors' white test see them, and the writer of
// `mcl-part --convert` encodes them the way Blender does.
inline float srgbFromLinear(float c) {
  if (c <= 0.0031308f) return c < 0.0f ? 0.0f : 12.92f * c;
  return c >= 1.0f ? 1.0f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}
inline float linearFromSrgb(float c) {
  if (c <= 0.04045f) return c < 0.0f ? 0.0f : c / 12.92f;
  return c >= 1.0f ? 1.0f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

// Texture coordinates: glTF's V runs downwards from the top of the image, COLLADA's upwards; a
// Part holds them as COLLADA does.
inline float flippedV(float v) { return 1.0f - v; }

// A shape key for a morph target that has no name in mesh.extras.targetNames: `target_<index>`,
// counting the mesh's targets from 0.
inline std::string unnamedTargetName(std::size_t index) { return "target_" + std::to_string(index); }

}  // namespace mcl::engine::gltf_convention

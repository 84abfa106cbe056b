// A model part as the generator uses it: one triangle mesh in Y-up metres with its shape keys,
// anchors and paint layer. Produced by the COLLADA loader (collada.h), cached across generations.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "mcl/engine/material.h"

namespace mcl::engine {

enum class MorphMethod { Normalized, Relative };

// What a load builds of a part (loadPartFile and the format loaders).
enum class PartDetail {
  Full,  // everything the generator and mcl-part --convert read
  // Without ShapeKey::normalDeltas, which are derived from the triangles (about a third of
  // reading a small part): enough for positions at any weights, anchors, bounds and materials.
  WithoutKeyNormals,
};

struct ShapeKey {
  std::string name;
  // Per vertex (parallel to Part::positions): how far weight 1 moves it. For NORMALIZED morphs
  // this is target − base, for RELATIVE the target itself, so both blend as base + Σ w·delta.
  std::vector<glm::vec3> positionDeltas;
  // How weight 1 turns each vertex's normal (the face-weighted normal of the morphed mesh minus
  // that of the base); empty when the key moves nothing.
  std::vector<glm::vec3> normalDeltas;
  float fileWeight = 0;                 // the MORPH_WEIGHT stored in the file
};

struct ColorAnchor {
  std::string name;                     // the colour set's name
  std::vector<std::uint32_t> vertices;  // vertices whose position index is white in the set; each position once
};

struct StaticAnchor {
  std::string name;  // the empty node's name
  glm::vec3 position{0.0f};
};

struct Part {
  std::string path;
  // Render vertices: one per distinct (position, normal, colour, texcoord) corner.
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec4> colors;      // paint-layer colour, RGBA in [0, 1]; white default
  std::vector<glm::vec2> texcoords;   // empty when the file has none
  std::vector<std::uint32_t> indices; // triangles, counter-clockwise seen from outside
  // For each render vertex, the COLLADA position index it came from: anchors and shape-key
  // weights apply per position, so corners split for normals still move together.
  std::vector<std::uint32_t> positionIndex;
  MorphMethod morphMethod = MorphMethod::Normalized;
  std::vector<ShapeKey> shapeKeys;
  std::vector<ColorAnchor> colorAnchors;
  std::vector<StaticAnchor> staticAnchors;
  glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};  // at weights 0
  // The part's materials in the order the file first uses them, and the triangles grouped by
  // material (`indices` sorted so that each range is contiguous). Both empty for a part without
  // materials, which is all paint.
  std::vector<PartMaterial> materials;
  std::vector<MaterialRange> materialRanges;

  const ShapeKey* findShapeKey(const std::string& name) const;
  // Positions after applying `weights` (parallel to shapeKeys; missing entries are 0).
  void morphedPositions(const std::vector<float>& weights, std::vector<glm::vec3>& out) const;
  // Anchor position for `weights`; false when the part has no anchor of that name.
  bool anchorPosition(const std::string& name, const std::vector<float>& weights, glm::vec3& out) const;
  // The MORPH_WEIGHTs stored in the file, parallel to shapeKeys.
  std::vector<float> fileWeights() const;
  std::size_t triangleCount() const { return indices.size() / 3; }
};

}  // namespace mcl::engine

// What one generation produces: the container tree (spec §6, thesis 4.5.3) and the meshes of the
// parts rendered in it. Written to glTF / OBJ by export.h, shown by the editor's preview.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "mcl/engine/material.h"
#include "mcl/lang/source.h"

namespace mcl::engine {

inline constexpr std::uint32_t kNoNode = ~std::uint32_t{0};

// A shape key kept as a glTF morph target (--keep-morphs): deltas in the mesh's own frame.
struct MorphTarget {
  std::string name;
  std::vector<glm::vec3> positionDeltas;  // parallel to SceneMesh::positions
  std::vector<glm::vec3> normalDeltas;    // parallel to SceneMesh::normals; may be empty
  float weight = 0;                        // the weight the generation used
};

// Indices [firstIndex, firstIndex + indexCount) of a mesh drawn with one of the scene's
// materials: a glTF primitive, an OBJ `usemtl` group.
struct SceneSurface {
  std::uint32_t material = 0;  // index into Scene::materials
  std::uint32_t firstIndex = 0, indexCount = 0;
};

// One rendered part. Scale and mirror are baked into the vertices, so the mesh sits in its
// node's frame (origin = the container's origin, axes = the vehicle's axes). Winding is
// counter-clockwise seen from outside even when the part was mirrored.
struct SceneMesh {
  std::string name;  // the model's name in the rule file
  std::uint32_t node = kNoNode;
  SourceLocation callLocation;  // the render() call
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec4> colors;  // linear RGBA
  std::vector<std::uint32_t> indices;
  // Non-empty only with keep-morphs: `positions` then hold the base shape, and the
  // generated shape is base + Σ weight·delta.
  std::vector<MorphTarget> morphTargets;
  // The mesh's indices by material, in order and covering them all; empty: one surface without
  // a material (a scene not made by the generator).
  std::vector<SceneSurface> surfaces;

  std::size_t triangleCount() const { return indices.size() / 3; }
};

// One container. Boxes and origins are in the vehicle's frame: +Y up, +Z front, +X left, metres.
struct SceneNode {
  std::string name;  // the rule that ran in the container
  std::uint32_t parent = kNoNode;
  std::vector<std::uint32_t> children;
  std::vector<std::uint32_t> meshes;
  glm::vec3 translation{0.0f};  // origin relative to the parent's origin (the glTF node translation)
  glm::vec3 origin{0.0f};       // origin in the vehicle's frame
  glm::vec3 boxMin{0.0f}, boxMax{0.0f};  // the box in the vehicle's frame
  glm::vec3 scale{1.0f};        // product of the scale factors from the root down
  bool mirrored = false;        // an odd number of mirror() above (and including) this container
  // Where it came from: the rule's name in its declaration, and the call that created the
  // container (the start declaration for the root).
  SourceLocation ruleLocation;
  SourceLocation callLocation;
};

struct Scene {
  std::vector<SceneNode> nodes;  // [0] is the root (the start rule), parents before children
  std::vector<SceneMesh> meshes;
  std::vector<Material> materials;  // every surface's material, each once

  std::size_t triangleCount() const;
  std::size_t vertexCount() const;
  // The box around every mesh vertex in the vehicle's frame (meshes sit at their container's
  // origin; with keep-morphs the base shape); false, leaving `min`/`max` alone, when there is none.
  bool bounds(glm::vec3& min, glm::vec3& max) const;
  void clear();
};

}  // namespace mcl::engine

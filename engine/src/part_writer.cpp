// The part writer: JSON through nlohmann::ordered_json (stable key order → stable bytes), one
// binary buffer with one buffer view per accessor, so no view needs a byteStride.
#include "mcl/engine/part_writer.h"

#include <filesystem>
#include <limits>
#include <set>

#include <nlohmann/json.hpp>

#include "gltf_binary.h"
#include "gltf_convention.h"
#include "gltf_materials.h"

namespace mcl::engine {
namespace {

using Json = nlohmann::ordered_json;
using namespace gltf_binary;

// 65535 is the primitive restart value of UNSIGNED_SHORT indices, which glTF forbids.
constexpr std::size_t kMaxShortIndexedVertices = 65535;

static_assert(sizeof(glm::vec2) == 8 && sizeof(glm::vec3) == 12 && sizeof(glm::vec4) == 16,
              "glm vectors are written as packed floats");

class BinaryBuffer {
 public:
  Json views = Json::array();
  Json accessors = Json::array();
  std::string bytes;

  // A float accessor over `count` elements of `components` floats each.
  std::size_t addFloats(const float* data, std::size_t count, int components, bool withBounds) {
    Json& accessor = accessors.emplace_back(Json::value_t::object);
    accessor["bufferView"] = addView(data, count * components * sizeof(float), kArrayBuffer);
    accessor["componentType"] = kFloat;
    accessor["count"] = count;
    accessor["type"] = components == 2 ? "VEC2" : components == 3 ? "VEC3" : "VEC4";
    if (withBounds) {
      Json min = Json::array(), max = Json::array();
      for (int c = 0; c < components; ++c) {
        float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
        for (std::size_t i = 0; i < count; ++i) {
          const float v = data[i * components + c];
          lo = v < lo ? v : lo;
          hi = v > hi ? v : hi;
        }
        min.push_back(lo);
        max.push_back(hi);
      }
      accessor["min"] = std::move(min);
      accessor["max"] = std::move(max);
    }
    return accessors.size() - 1;
  }

  template <typename Vector>
  std::size_t addVectors(const std::vector<Vector>& values, bool withBounds) {
    return addFloats(&values[0].x, values.size(), Vector::length(), withBounds);
  }

  // Indices as UNSIGNED_SHORT when every vertex fits, else UNSIGNED_INT.
  std::size_t addIndices(const std::vector<std::uint32_t>& indices, std::size_t vertexCount) {
    Json& accessor = accessors.emplace_back(Json::value_t::object);
    if (vertexCount <= kMaxShortIndexedVertices) {
      const std::vector<std::uint16_t> shortIndices(indices.begin(), indices.end());
      accessor["bufferView"] = addView(shortIndices.data(), shortIndices.size() * 2, kElementArrayBuffer);
      accessor["componentType"] = kUnsignedShort;
    } else {
      accessor["bufferView"] = addView(indices.data(), indices.size() * 4, kElementArrayBuffer);
      accessor["componentType"] = kUnsignedInt;
    }
    accessor["count"] = indices.size();
    accessor["type"] = "SCALAR";
    return accessors.size() - 1;
  }

 private:
  // Every view starts on a 4-byte boundary, as float accessors require.
  std::size_t addView(const void* data, std::size_t length, std::uint32_t target) {
    const std::size_t offset = bytes.size();
    bytes.append(static_cast<const char*>(data), length);
    padTo4(bytes, '\0');
    Json& view = views.emplace_back(Json::value_t::object);
    view["buffer"] = 0;
    view["byteOffset"] = offset;
    view["byteLength"] = length;
    view["target"] = target;
    return views.size() - 1;
  }
};

// `values` with exactly `count` entries (missing ones zero): every accessor of a primitive
// and of its morph targets has the vertex count.
template <typename Vector>
std::vector<Vector> toVertexCount(const std::vector<Vector>& values, std::size_t count) {
  std::vector<Vector> out(values.begin(), values.begin() + std::ptrdiff_t(std::min(values.size(), count)));
  out.resize(count, Vector(0.0f));
  return out;
}

// glTF vertex colours are linear; a Part holds them as authored (sRGB). Alpha is not encoded.
std::vector<glm::vec4> linearColors(const std::vector<glm::vec4>& colors) {
  std::vector<glm::vec4> out;
  out.reserve(colors.size());
  for (const glm::vec4& c : colors)
    out.push_back({gltf_convention::linearFromSrgb(c.r), gltf_convention::linearFromSrgb(c.g),
                   gltf_convention::linearFromSrgb(c.b), c.a});
  return out;
}

// White on every render vertex that shares a position with one listed in the anchor, black
// elsewhere: a corner split off for another normal or colour still belongs to the region.
std::vector<glm::vec3> anchorLayer(const Part& part, const ColorAnchor& anchor) {
  const std::size_t n = part.positions.size();
  std::vector<glm::vec3> layer(n, glm::vec3(0.0f));
  if (part.positionIndex.size() != n) {
    for (std::uint32_t v : anchor.vertices)
      if (v < n) layer[v] = glm::vec3(1.0f);
    return layer;
  }
  std::set<std::uint32_t> positions;
  for (std::uint32_t v : anchor.vertices)
    if (v < n) positions.insert(part.positionIndex[v]);
  for (std::size_t v = 0; v < n; ++v)
    if (positions.count(part.positionIndex[v])) layer[v] = glm::vec3(1.0f);
  return layer;
}

// The mesh's primitives: one per material range (one for a part without materials), sharing
// the vertex accessors and the morph targets.
Json primitivesJson(const Part& part, BinaryBuffer& buffer) {
  const std::size_t n = part.positions.size();
  Json attributes(Json::value_t::object);
  attributes["POSITION"] = buffer.addVectors(part.positions, true);
  if (part.normals.size() == n) attributes["NORMAL"] = buffer.addVectors(part.normals, false);
  if (part.texcoords.size() == n) {
    std::vector<glm::vec2> texcoords = part.texcoords;
    for (auto& t : texcoords) t.y = gltf_convention::flippedV(t.y);
    attributes["TEXCOORD_0"] = buffer.addVectors(texcoords, false);
  }
  if (part.colors.size() == n)
    attributes[std::string(gltf_convention::kPaintAttribute)] = buffer.addVectors(linearColors(part.colors), false);
  // Anchor layers are pure white and black, the same in sRGB and linear: written without conversion.
  for (const ColorAnchor& anchor : part.colorAnchors) {
    const std::string attribute = gltf_convention::attributeOfAnchor(anchor.name);
    if (attributes.contains(attribute)) continue;  // reported by partGltfLosses
    attributes[attribute] = buffer.addVectors(anchorLayer(part, anchor), false);
  }

  Json targets;
  if (!part.shapeKeys.empty()) {
    // All targets carry the same attributes: NORMAL for every key once one key turns normals.
    bool withNormals = part.normals.size() == n;
    bool anyNormalDeltas = false;
    for (const ShapeKey& key : part.shapeKeys) anyNormalDeltas |= !key.normalDeltas.empty();
    withNormals &= anyNormalDeltas;
    targets = Json::array();
    for (const ShapeKey& key : part.shapeKeys) {
      Json& target = targets.emplace_back(Json::value_t::object);
      target["POSITION"] = buffer.addVectors(toVertexCount(key.positionDeltas, n), true);
      if (withNormals) target["NORMAL"] = buffer.addVectors(toVertexCount(key.normalDeltas, n), false);
    }
  }
  std::vector<MaterialRange> ranges = part.materialRanges;
  if (ranges.empty()) ranges.push_back({0, 0, static_cast<std::uint32_t>(part.triangleCount())});
  Json primitives = Json::array();
  for (const MaterialRange& range : ranges) {
    Json& primitive = primitives.emplace_back(Json::value_t::object);
    primitive["attributes"] = attributes;
    const auto first = part.indices.begin() + 3 * std::ptrdiff_t(range.firstTriangle);
    primitive["indices"] = buffer.addIndices({first, first + 3 * std::ptrdiff_t(range.triangleCount)}, n);
    if (!part.materialRanges.empty()) primitive["material"] = range.material;
    primitive["mode"] = kTriangles;
    if (!targets.is_null()) primitive["targets"] = targets;
  }
  return primitives;
}

std::string meshNameOf(const Part& part) {
  const std::string stem = std::filesystem::path(part.path).stem().string();
  return stem.empty() ? "part" : stem;
}

// The document without its buffer, filling `buffer`. Node 0 holds the mesh; every static anchor
// is an empty root node, so that no node without a mesh groups others (it would read as an anchor).
Json buildDocument(const Part& part, BinaryBuffer& buffer) {
  Json document(Json::value_t::object);
  document["asset"] = {{"version", "2.0"}, {"generator", "mcl-part"}};
  document["scene"] = 0;
  Json nodes = Json::array(), sceneNodes = Json::array();
  if (!part.positions.empty() && part.indices.size() >= 3) {
    Json mesh(Json::value_t::object);
    mesh["name"] = meshNameOf(part);
    mesh["primitives"] = primitivesJson(part, buffer);
    if (!part.shapeKeys.empty()) {
      Json weights = Json::array(), names = Json::array();
      for (const ShapeKey& key : part.shapeKeys) {
        weights.push_back(key.fileWeight);
        names.push_back(key.name);
      }
      mesh["weights"] = std::move(weights);
      mesh["extras"]["targetNames"] = std::move(names);
    }
    document["meshes"] = Json::array();
    document["meshes"].push_back(std::move(mesh));
    std::vector<Material> materials;
    for (const PartMaterial& m : part.materials) materials.push_back(m.material);
    gltf_materials::addMaterials(materials, document);
    sceneNodes.push_back(nodes.size());
    nodes.push_back({{"name", meshNameOf(part)}, {"mesh", 0}});
  }
  for (const StaticAnchor& anchor : part.staticAnchors) {
    sceneNodes.push_back(nodes.size());
    Json& node = nodes.emplace_back(Json::value_t::object);
    node["name"] = anchor.name;
    node["translation"] = {anchor.position.x, anchor.position.y, anchor.position.z};
  }
  Json scene(Json::value_t::object);
  if (!sceneNodes.empty()) scene["nodes"] = std::move(sceneNodes);
  document["scenes"] = Json::array({std::move(scene)});
  if (!nodes.empty()) document["nodes"] = std::move(nodes);
  if (!buffer.accessors.empty()) {
    document["accessors"] = std::move(buffer.accessors);
    document["bufferViews"] = std::move(buffer.views);
  }
  return document;
}

std::string lowerCase(std::string text) {
  for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

void writePartGlb(const Part& part, std::string& out) {
  BinaryBuffer buffer;
  Json document = buildDocument(part, buffer);
  if (!buffer.bytes.empty()) document["buffers"] = Json::array({{{"byteLength", buffer.bytes.size()}}});
  writeGlbContainer(document.dump(), buffer.bytes.size(), [&](std::string& glb) { glb += buffer.bytes; }, out);
}

void writePartGltf(const Part& part, std::string& out) {
  BinaryBuffer buffer;
  Json document = buildDocument(part, buffer);
  if (!buffer.bytes.empty())
    document["buffers"] = Json::array(
        {{{"byteLength", buffer.bytes.size()}, {"uri", std::string(kOctetStreamDataUri) + base64(buffer.bytes)}}});
  out = document.dump(1, '\t');
  out += '\n';
}

std::vector<std::string> partGltfLosses(const Part& part) {
  std::vector<std::string> losses;
  std::set<std::string> attributes;
  for (const ColorAnchor& anchor : part.colorAnchors) {
    const std::string attribute = gltf_convention::attributeOfAnchor(anchor.name);
    if (!attributes.insert(attribute).second)
      losses.push_back("anchor '" + anchor.name + "' is not written: glTF anchor names ignore case, and " + attribute +
                       " already holds an earlier anchor");
    else if (lowerCase(anchor.name) != anchor.name)
      losses.push_back("anchor '" + anchor.name + "' reads back as '" + lowerCase(anchor.name) +
                       "': glTF anchor names are read in lower case");
  }
  return losses;
}

}  // namespace mcl::engine

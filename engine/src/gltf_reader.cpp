// The glTF part reader (gltf.h): walks the default scene, and merges every mesh instance into one
// Part with the same meaning a COLLADA part has. The container, buffers and accessors are
// gltf_document.cpp's; this file decides what they mean for a part.
#include "mcl/engine/gltf.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>
#include <unordered_set>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gltf_convention.h"
#include "gltf_document.h"
#include "gltf_materials.h"
#include "mcl/engine/model_provider.h"
#include "part_building.h"

namespace mcl::engine {

std::string anchorNameOfAttribute(std::string_view attribute) {
  if (attribute.size() < 2 || attribute[0] != '_') return {};
  std::string name;
  for (char c : attribute.substr(1)) name += char(std::tolower(static_cast<unsigned char>(c)));
  return name;
}

namespace {

using namespace gltf_detail;

constexpr float kWhiteLuminance = 0.5f;
constexpr int kTriangles = 4, kTriangleStrip = 5, kTriangleFan = 6;

// The white test of a COLLADA anchor, on the colour as authored (see gltf_convention.h). Anchor
// layers are black and white: those two need no conversion.
bool isWhite(const float* linear) {
  using gltf_convention::srgbFromLinear;
  if (linear[0] <= 0.0f && linear[1] <= 0.0f && linear[2] <= 0.0f) return false;
  if (linear[0] >= 1.0f && linear[1] >= 1.0f && linear[2] >= 1.0f) return true;
  return 0.2126f * srgbFromLinear(linear[0]) + 0.7152f * srgbFromLinear(linear[1]) +
             0.0722f * srgbFromLinear(linear[2]) >=
         kWhiteLuminance;
}

// Paint colours repeat from vertex to vertex: the last conversion is kept.
class PaintDecoder {
 public:
  glm::vec3 operator()(const float* linear) {
    if (std::memcmp(linear, last_, sizeof last_) != 0) {
      std::memcpy(last_, linear, sizeof last_);
      using gltf_convention::srgbFromLinear;
      decoded_ = glm::vec3(srgbFromLinear(linear[0]), srgbFromLinear(linear[1]), srgbFromLinear(linear[2]));
    }
    return decoded_;
  }

 private:
  float last_[3] = {-1.0f, -1.0f, -1.0f};
  glm::vec3 decoded_{0.0f};
};

// The welded positions of one mesh instance: an open-addressing table from a hash of a render
// vertex's place to the first render vertex there and its welded index.
struct Welds {
  struct Entry {
    std::uint64_t hash = 0;
    std::uint32_t vertex = UINT32_MAX;  // UINT32_MAX: empty slot
    std::uint32_t position = 0;
  };
  std::vector<Entry> slots = std::vector<Entry>(64);
  std::size_t count = 0;   // welded positions
  std::size_t filled = 0;  // used slots

  void grow() { rehash(slots.size() * 2); }
  // Room for `more` entries at most half full, in one rehash: a primitive's vertex count is known.
  void reserve(std::size_t more) {
    std::size_t size = slots.size();
    while ((filled + more) * 2 > size) size *= 2;
    if (size != slots.size()) rehash(size);
  }
  void rehash(std::size_t size) {
    std::vector<Entry> old(size);
    old.swap(slots);
    for (const Entry& e : old)
      if (e.vertex != UINT32_MAX) slots[slotFor(e.hash, [](const Entry&) { return false; })] = e;
  }
  // The slot holding an entry with `hash` that `same` accepts, else the empty slot where it goes.
  template <class Same>
  std::size_t slotFor(std::uint64_t hash, Same same) const {
    const std::size_t mask = slots.size() - 1;
    for (std::size_t i = std::size_t(hash) & mask;; i = (i + 1) & mask)
      if (slots[i].vertex == UINT32_MAX || (slots[i].hash == hash && same(slots[i]))) return i;
  }
};

// Room for `more` elements in `v`; at least doubled when it grows, so that many small primitives
// still cost amortised constant time per element.
template <class T>
void growFor(std::vector<T>& v, std::size_t more) {
  if (v.size() + more > v.capacity()) v.reserve(std::max(v.size() + more, 2 * v.capacity()));
}

// One shape key of the part while it is built: deltas per render vertex so far.
struct KeyInProgress {
  std::string name;
  float fileWeight = 0;
  std::vector<glm::vec3> deltas;
};

class GltfReader {
 public:
  // `forDescription`: only describePart() will read the part, so the normals the keys turn are
  // not computed.
  GltfReader(GltfDocument& doc, const LoadLimits& limits, bool forDescription, PartDetail detail)
      : doc_(doc), limits_(limits), forDescription_(forDescription), detail_(detail) {}

  std::shared_ptr<Part> run() {
    collectJoints();
    for (std::size_t root : sceneRoots()) walk(root, glm::mat4(1.0f), 0);
    return finish();
  }

 private:
  std::vector<std::size_t> sceneRoots() const {
    const Json& scenes = doc_.array("scenes");
    std::vector<std::size_t> roots;
    if (!scenes.empty()) {
      const std::size_t chosen = indexMember(doc_.json(), "scene", "the document", 0);
      const Json& scene = doc_.element("scenes", chosen, "the document's scene");
      if (const Json* nodes = arrayMember(scene, "nodes", at("scenes", chosen)))
        for (std::size_t i = 0; i < nodes->size(); ++i) roots.push_back(nodeIndex((*nodes)[i], at("scenes", chosen) + ".nodes"));
      return roots;
    }
    // No scene: every node that is no other node's child, as a viewer shows such a file.
    const Json& nodes = doc_.array("nodes");
    std::vector<bool> isChild(nodes.size(), false);
    for (std::size_t n = 0; n < nodes.size(); ++n)
      if (nodes[n].is_object())
        if (const Json* children = arrayMember(nodes[n], "children", at("nodes", n)))
          for (const Json& c : *children) isChild[nodeIndex(c, at("nodes", n) + ".children")] = true;
    for (std::size_t n = 0; n < nodes.size(); ++n)
      if (!isChild[n]) roots.push_back(n);
    return roots;
  }

  std::size_t nodeIndex(const Json& value, const std::string& where) const {
    if (!value.is_number_unsigned()) fail(where + " holds " + value.dump() + ", not a node index");
    const std::size_t n = value.get<std::size_t>();
    if (n >= doc_.array("nodes").size())
      fail(where + " refers to node " + std::to_string(n) + ", but the file has " + std::to_string(doc_.array("nodes").size()) + " nodes");
    return n;
  }

  void collectJoints() {
    const Json& skins = doc_.array("skins");
    for (std::size_t s = 0; s < skins.size(); ++s) {
      if (!skins[s].is_object()) fail(at("skins", s) + " must be an object");
      if (const Json* joints = arrayMember(skins[s], "joints", at("skins", s)))
        for (const Json& j : *joints) joints_.insert(nodeIndex(j, at("skins", s) + ".joints"));
    }
  }

  glm::mat4 localTransform(const Json& node, const std::string& where) const {
    if (const Json* m = arrayMember(node, "matrix", where)) {
      if (m->size() != 16) fail(where + ".matrix has " + std::to_string(m->size()) + " numbers, not 16");
      float v[16];
      for (int i = 0; i < 16; ++i) {
        if (!(*m)[std::size_t(i)].is_number()) fail(where + ".matrix holds something that is not a number");
        v[i] = (*m)[std::size_t(i)].get<float>();
        if (!std::isfinite(v[i])) fail(where + ".matrix holds a value that is not finite");
      }
      return glm::make_mat4(v);  // column-major, as glTF stores it
    }
    auto vec = [&](const char* key, std::size_t n, const float* fallback, float* out) {
      const Json* a = arrayMember(node, key, where);
      if (!a) {
        std::copy_n(fallback, n, out);
        return;
      }
      if (a->size() != n) fail(where + "." + key + " has " + std::to_string(a->size()) + " numbers, not " + std::to_string(n));
      for (std::size_t i = 0; i < n; ++i) {
        if (!(*a)[i].is_number()) fail(where + "." + key + " holds something that is not a number");
        out[i] = (*a)[i].get<float>();
        if (!std::isfinite(out[i])) fail(where + "." + key + " holds a value that is not finite");
      }
    };
    const float zero[3] = {0, 0, 0}, one[3] = {1, 1, 1}, identity[4] = {0, 0, 0, 1};
    float t[3], r[4], s[3];
    vec("translation", 3, zero, t);
    vec("rotation", 4, identity, r);
    vec("scale", 3, one, s);
    const glm::quat q(r[3], r[0], r[1], r[2]);  // glTF stores x, y, z, w
    const float length = glm::length(q);
    const glm::mat4 rotation = length > 1e-12f ? glm::mat4_cast(q / length) : glm::mat4(1.0f);
    return glm::translate(glm::mat4(1.0f), glm::vec3(t[0], t[1], t[2])) * rotation *
           glm::scale(glm::mat4(1.0f), glm::vec3(s[0], s[1], s[2]));
  }

  void walk(std::size_t index, const glm::mat4& parent, int depth) {
    const std::string where = at("nodes", index);
    if (depth > limits_.maxNodeDepth) fail(where + " is nested more than " + std::to_string(limits_.maxNodeDepth) + " levels deep");
    if (++visits_ > limits_.maxNodeVisits)
      fail("the scene reaches more than " + std::to_string(limits_.maxNodeVisits) + " nodes");
    if (std::find(path_.begin(), path_.end(), index) != path_.end())
      fail(where + " is its own ancestor: the node hierarchy has a cycle");
    // glTF nodes form trees: a node reached twice has two parents (or is a root and a child),
    // which would also let a small file name a huge number of paths.
    if (reached_.size() < doc_.array("nodes").size()) reached_.resize(doc_.array("nodes").size(), false);
    if (reached_[index]) fail(where + " is reached twice from the scene: a glTF node has at most one parent");
    reached_[index] = true;
    const Json& node = doc_.element("nodes", index, "a scene");
    const glm::mat4 world = parent * localTransform(node, where);
    const bool hasMesh = node.contains("mesh");
    if (hasMesh) addInstance(indexMember(node, "mesh", where, 0), world, where);
    const Json* extensions = objectMember(node, "extensions", where);
    const bool isLight = extensions && extensions->contains("KHR_lights_punctual");
    const std::string name = stringMember(node, "name", where);
    if (!hasMesh && !node.contains("camera") && !node.contains("skin") && !isLight && !joints_.count(index) &&
        !name.empty() && staticNames_.insert(name).second) {
      StaticAnchor anchor;
      anchor.name = name;
      anchor.position = glm::vec3(world[3]);
      staticAnchors_.push_back(std::move(anchor));
    }
    path_.push_back(index);
    if (const Json* children = arrayMember(node, "children", where))
      for (const Json& c : *children) walk(nodeIndex(c, where + ".children"), world, depth + 1);
    path_.pop_back();
  }

  // A primitive's triangles as corner lists of its vertices, winding as stored.
  std::vector<std::uint32_t> triangles(const Json& primitive, const std::string& where, std::size_t vertexCount) {
    const int mode = int(indexMember(primitive, "mode", where, kTriangles));
    std::vector<std::uint32_t> order;
    if (primitive.contains("indices")) {
      order = doc_.indices(indexMember(primitive, "indices", where, 0), vertexCount, where);
    } else {
      order.resize(vertexCount);
      for (std::size_t i = 0; i < vertexCount; ++i) order[i] = std::uint32_t(i);
    }
    std::vector<std::uint32_t> corners;
    if (mode == kTriangles) {
      if (order.size() % 3 != 0)
        fail(where + " has " + std::to_string(order.size()) + " corners, which is not a whole number of triangles");
      corners = std::move(order);
    } else if (mode == kTriangleStrip) {
      for (std::size_t i = 0; i + 2 < order.size(); ++i) {
        // Every other triangle of a strip is stored the other way round.
        const bool odd = i % 2 == 1;
        corners.insert(corners.end(), {order[i], order[odd ? i + 2 : i + 1], order[odd ? i + 1 : i + 2]});
      }
    } else if (mode == kTriangleFan) {
      for (std::size_t i = 1; i + 1 < order.size(); ++i) corners.insert(corners.end(), {order[0], order[i], order[i + 1]});
    } else if (mode > 6) {
      fail(where + ".mode " + std::to_string(mode) + " is not a glTF primitive mode");
    }  // points and lines carry no surface: ignored, as COLLADA lines are
    return corners;
  }

  void addInstance(std::size_t meshIndex, const glm::mat4& world, const std::string& nodeWhere) {
    const std::string where = at("meshes", meshIndex);
    const Json& mesh = doc_.element("meshes", meshIndex, nodeWhere);
    const Json* primitives = arrayMember(mesh, "primitives", where);
    if (!primitives || primitives->empty()) fail(where + " has no primitives");
    const glm::mat3 linear(world);
    const glm::mat3 normalMatrix = glm::inverseTranspose(linear);
    const bool mirrored = glm::determinant(linear) < 0;

    // Target names and file weights, as Blender writes them.
    std::vector<std::string> names;
    if (const Json* extras = objectMember(mesh, "extras", where))
      if (auto it = extras->find("targetNames"); it != extras->end() && it->is_array())
        for (const Json& n : *it) names.push_back(n.is_string() ? n.get<std::string>() : std::string());
    std::vector<float> weights;
    if (const Json* w = arrayMember(mesh, "weights", where))
      for (const Json& x : *w) weights.push_back(x.is_number() ? x.get<float>() : 0.0f);

    std::size_t targetCount = SIZE_MAX;
    Welds weldOf;  // welded positions of this instance
    for (std::size_t p = 0; p < primitives->size(); ++p) {
      const std::string pw = where + ".primitives[" + std::to_string(p) + "]";
      const Json& prim = (*primitives)[p];
      if (!prim.is_object()) fail(pw + " must be an object");
      if (const Json* ext = objectMember(prim, "extensions", pw))
        for (auto it = ext->begin(); it != ext->end(); ++it)
          if (it.key() == "KHR_draco_mesh_compression")
            fail(pw + " is compressed with KHR_draco_mesh_compression, which parts may not use: export it without compression");
      const Json* targets = arrayMember(prim, "targets", pw);
      const std::size_t primTargets = targets ? targets->size() : 0;
      if (targetCount == SIZE_MAX) targetCount = primTargets;
      if (primTargets != targetCount)
        fail(pw + " has " + std::to_string(primTargets) + " morph targets, but the mesh's first primitive has " +
             std::to_string(targetCount) + " (glTF requires the same number on every primitive)");
      addPrimitive(prim, pw, targets, names, weights, world, linear, normalMatrix, mirrored, weldOf);
    }
    weldBase_ += weldOf.count;
  }

  std::size_t keyIndex(const std::string& name, float fileWeight) {
    for (std::size_t k = 0; k < keys_.size(); ++k)
      if (keys_[k].name == name) return k;
    if ((keys_.size() + 1) * std::max<std::size_t>(positions_.size(), 1) > limits_.maxShapeKeyValues)
      fail("the part has more shape-key values than the limit of " + std::to_string(limits_.maxShapeKeyValues));
    keys_.push_back({name, fileWeight, std::vector<glm::vec3>(positions_.size(), glm::vec3(0.0f))});
    return keys_.size() - 1;
  }

  // An anchor layer of a primitive: its anchor's slot and, per vertex, whether it is white.
  using AnchorLayer = std::pair<std::size_t, std::vector<bool>>;

  // Anchor layers: colour-like custom attributes of the primitive `pw` of `n` vertices.
  std::vector<AnchorLayer> anchorLayers(const Json& attributes, const std::string& pw, std::size_t n) {
    const std::string aw = pw + ".attributes";
    const std::size_t bound = limits_.maxPositions;
    std::vector<AnchorLayer> layers;
    for (auto it = attributes.begin(); it != attributes.end(); ++it) {
      const std::string anchor = anchorNameOfAttribute(it.key());
      if (anchor.empty()) continue;
      const std::size_t accessor = indexMember(attributes, it.key().c_str(), aw, 0);
      const Json& a = doc_.element("accessors", accessor, aw + "." + it.key());
      const std::string type = stringMember(a, "type", at("accessors", accessor));
      if (type != "VEC3" && type != "VEC4") continue;  // not a colour layer: some other custom data
      std::vector<bool> white = doc_.flags(accessor, {"VEC3", "VEC4"}, aw + "." + it.key(), bound, isWhite);
      if (white.size() != n)
        fail(pw + ": " + it.key() + " has " + std::to_string(white.size()) + " elements, POSITION has " + std::to_string(n));
      // Slotted now, in the file's order: a layer painted all black is still an anchor, as in COLLADA.
      layers.emplace_back(anchorSlot(anchor), std::move(white));
    }
    return layers;
  }

  // The morph targets of the primitive `pw`: the shape key of each and its POSITION deltas
  // (empty when the target has none), each checked by `sameCount` against the vertex count.
  template <class SameCount>
  void readTargets(const Json& targets, const std::string& pw, const std::vector<std::string>& names,
                   const std::vector<float>& weights, const SameCount& sameCount, std::vector<std::size_t>& keyOfTarget,
                   std::vector<DecodedFloats>& targetDeltas) {
    const std::size_t bound = limits_.maxPositions;
    std::unordered_set<std::string> seen;
    for (std::size_t t = 0; t < targets.size(); ++t) {
      const std::string tw = pw + ".targets[" + std::to_string(t) + "]";
      if (!targets[t].is_object()) fail(tw + " must be an object");
      std::string name = t < names.size() && !names[t].empty() ? names[t] : gltf_convention::unnamedTargetName(t);
      if (!seen.insert(name).second) fail(tw + " is named '" + name + "' like an earlier target of the same mesh");
      keyOfTarget.push_back(keyIndex(name, t < weights.size() ? weights[t] : 0.0f));
      DecodedFloats d;
      const std::size_t accessor = indexMember(targets[t], "POSITION", tw, SIZE_MAX);
      if (accessor != SIZE_MAX) {
        d = doc_.floats(accessor, {"VEC3"}, tw + ".POSITION", bound);
        sameCount(d, tw + ".POSITION");
      }
      targetDeltas.push_back(std::move(d));
    }
  }

  void addPrimitive(const Json& prim, const std::string& pw, const Json* targets, const std::vector<std::string>& names,
                    const std::vector<float>& weights, const glm::mat4& world, const glm::mat3& linear,
                    const glm::mat3& normalMatrix, bool mirrored, Welds& weldOf) {
    const Json* attributes = objectMember(prim, "attributes", pw);
    if (!attributes || !attributes->contains("POSITION")) fail(pw + " has no POSITION attribute");
    const int mode = int(indexMember(prim, "mode", pw, kTriangles));
    if (mode < kTriangles) return;  // points and lines
    const std::string aw = pw + ".attributes";
    auto attribute = [&](const char* name) { return indexMember(*attributes, name, aw, SIZE_MAX); };
    const std::size_t bound = limits_.maxPositions;
    const DecodedFloats position = doc_.floats(attribute("POSITION"), {"VEC3"}, aw + ".POSITION", bound);
    const std::size_t n = position.count;
    auto sameCount = [&](const DecodedFloats& d, const std::string& what) {
      if (d.count != n)
        fail(pw + ": " + what + " has " + std::to_string(d.count) + " elements, POSITION has " + std::to_string(n));
    };
    DecodedFloats normal, color, texcoord;
    // A description needs places, motion and anchors only: shading data is not decoded for it.
    if (attribute("NORMAL") != SIZE_MAX && !forDescription_) {
      normal = doc_.floats(attribute("NORMAL"), {"VEC3"}, aw + ".NORMAL", bound);
      sameCount(normal, "NORMAL");
    }
    if (attribute(gltf_convention::kPaintAttribute.data()) != SIZE_MAX && !forDescription_) {
      color = doc_.floats(attribute(gltf_convention::kPaintAttribute.data()), {"VEC3", "VEC4"}, aw + ".COLOR_0", bound);
      sameCount(color, "COLOR_0");
    }
    if (attribute("TEXCOORD_0") != SIZE_MAX && !forDescription_) {
      texcoord = doc_.floats(attribute("TEXCOORD_0"), {"VEC2"}, aw + ".TEXCOORD_0", bound);
      sameCount(texcoord, "TEXCOORD_0");
    }
    const std::vector<AnchorLayer> layers = anchorLayers(*attributes, pw, n);
    // Morph targets: POSITION deltas, in the node's frame.
    std::vector<std::size_t> keyOfTarget;
    std::vector<DecodedFloats> targetDeltas;
    if (targets) readTargets(*targets, pw, names, weights, sameCount, keyOfTarget, targetDeltas);

    const std::vector<std::uint32_t> corners = triangles(prim, pw, n);
    if (triangles_ + corners.size() / 3 > limits_.maxTriangles)
      fail("the part has more than " + std::to_string(limits_.maxTriangles) + " triangles");
    triangles_ += corners.size() / 3;
    triangleMaterial_.insert(triangleMaterial_.end(), corners.size() / 3, materialOf(prim, pw));
    const bool flat = normal.count == 0 && !forDescription_;  // glTF: no normals means flat shading
    // The render vertices made of each glTF vertex: with computed (flat) normals one per
    // distinct face normal, chained through `earlierOf` (indexed from `firstId`).
    std::vector<std::uint32_t> vertexOf(n, UINT32_MAX), earlierOf;
    const auto firstId = std::uint32_t(positions_.size());
    auto finite = [](const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); };
    auto at3 = [](const DecodedFloats& d, std::size_t v) {
      return glm::vec3(d[v * 3], d[v * 3 + 1], d[v * 3 + 2]);
    };
    // Every key's offsets are sized ahead for the vertices this primitive adds (zero where a key
    // does not move them) and trimmed after; the allocation stays within twice the limit, which
    // is checked exactly at the end.
    const std::size_t valueBound = 2 * limits_.maxShapeKeyValues / std::max<std::size_t>(keys_.size(), 1);
    auto sizeKeysFor = [&](std::size_t vertices) {
      if (!keys_.empty() && vertices > valueBound)
        fail("the part has more shape-key values than the limit of " + std::to_string(limits_.maxShapeKeyValues));
      for (auto& key : keys_) key.deltas.resize(vertices, glm::vec3(0.0f));
    };
    sizeKeysFor(std::min(positions_.size() + (flat ? corners.size() : n), std::max(valueBound, positions_.size())));
    weldOf.reserve(std::min(n, limits_.maxPositions));
    // Grown at once to what this primitive can add rather than by doubling while it is read:
    // every copy a vector leaves behind is memory the process touches once more.
    const std::size_t added = std::min(flat ? corners.size() : n, limits_.maxPositions);
    growFor(positions_, added);
    growFor(positionIndex_, added);
    growFor(indices_, corners.size());
    glm::vec3 faceNormal(0.0f);
    for (std::size_t c = 0; c < corners.size(); ++c) {
      const std::size_t triangle = c / 3 * 3;
      // A mirrored node flips the winding back so that faces keep facing outwards.
      const std::size_t corner = mirrored && c % 3 != 0 ? triangle + (c % 3 == 1 ? 2 : 1) : c;
      const std::uint32_t v = corners[corner];
      if (flat && c % 3 == 0) {
        const glm::vec3 a = world * glm::vec4(at3(position, corners[triangle]), 1.0f);
        const glm::vec3 b = world * glm::vec4(at3(position, corners[triangle + 1]), 1.0f);
        const glm::vec3 d = world * glm::vec4(at3(position, corners[triangle + 2]), 1.0f);
        faceNormal = glm::cross(b - a, d - a) * (mirrored ? -1.0f : 1.0f);
        const float length = glm::length(faceNormal);
        faceNormal = length > 1e-20f ? faceNormal / length : glm::vec3(0, 1, 0);
      }
      std::uint32_t reuse = vertexOf[v];
      if (flat)
        while (reuse != UINT32_MAX && normals_[reuse] != faceNormal) reuse = earlierOf[reuse - firstId];
      if (reuse != UINT32_MAX) {
        indices_.push_back(reuse);
        continue;
      }
      if (positions_.size() >= limits_.maxPositions)
        fail("the part would have more than " + std::to_string(limits_.maxPositions) + " vertices");
      const auto id = std::uint32_t(positions_.size());
      if (!keys_.empty() && keys_.front().deltas.size() <= id)
        sizeKeysFor(std::max<std::size_t>(id + 1, std::min<std::size_t>(id + 1 + id / 2, valueBound)));
      positions_.push_back(glm::vec3(world * glm::vec4(at3(position, v), 1.0f)));
      if (!finite(positions_.back()))
        fail(pw + ": the node transform takes vertex " + std::to_string(v) + " beyond the range of a float");
      glm::vec3 nrm = faceNormal;
      if (normal.count) {
        nrm = normalMatrix * at3(normal, v);
        const float length = glm::length(nrm);
        nrm = length > 1e-20f && std::isfinite(length) ? nrm / length : glm::vec3(0, 1, 0);
      }
      if (!forDescription_) normals_.push_back(nrm);
      glm::vec4 col(1.0f);
      if (color.count) {
        float src[4];
        color.copy(v * std::size_t(color.components), std::size_t(color.components), src);
        // Alpha is not a colour: it stays as stored.
        col = glm::vec4(paint_(src), color.components == 4 ? std::clamp(src[3], 0.0f, 1.0f) : 1.0f);
      }
      if (!forDescription_) colors_.push_back(col);
      if (texcoord.count) {
        anyTexcoord_ = true;
        texcoords_.resize(positions_.size() - 1, glm::vec2(0.0f));
        texcoords_.push_back(glm::vec2(texcoord[v * 2], gltf_convention::flippedV(texcoord[v * 2 + 1])));
      }
      for (std::size_t t = 0; t < keyOfTarget.size(); ++t)
        if (targetDeltas[t].count) {
          glm::vec3& delta = keys_[keyOfTarget[t]].deltas[id];
          delta = linear * at3(targetDeltas[t], v);
          if (!finite(delta))
            fail(pw + ".targets[" + std::to_string(t) + "]: the node transform takes the offset of vertex " +
                 std::to_string(v) + " beyond the range of a float");
        }
      // Corners that a modelling tool keeps as one vertex (same place, same shape-key motion)
      // share a position index, so anchors and vertex counts see that vertex once.
      positionIndex_.push_back(std::uint32_t(weldBase_ + weld(weldOf, id)));
      for (const auto& [slot, white] : layers)
        if (white[v]) anchorPositions_[slot].push_back(id);
      earlierOf.push_back(vertexOf[v]);
      vertexOf[v] = id;
      indices_.push_back(id);
    }
    for (auto& key : keys_) key.deltas.resize(positions_.size());
    if (keys_.size() * positions_.size() > limits_.maxShapeKeyValues)
      fail("the part has more shape-key values than the limit of " + std::to_string(limits_.maxShapeKeyValues));
  }

  // The welded position of render vertex `id`: the first earlier vertex of this instance at the
  // same place that every shape key moves the same way, else a new one.
  std::size_t weld(Welds& welds, std::uint32_t id) {
    auto bits = [](std::uint64_t h, const glm::vec3& v) {
      std::uint32_t w[3];
      std::memcpy(w, &v, sizeof w);
      for (std::uint32_t x : w) h = (h ^ x) * 1099511628211ULL;
      return h;
    };
    // By place alone: a key that appears with a later primitive extends every earlier vertex.
    const std::uint64_t hash = bits(1469598103934665603ULL, positions_[id]);
    auto same = [&](std::uint32_t other) {
      if (std::memcmp(&positions_[other], &positions_[id], sizeof(glm::vec3)) != 0) return false;
      for (const auto& key : keys_)
        if (std::memcmp(&key.deltas[other], &key.deltas[id], sizeof(glm::vec3)) != 0) return false;
      return true;
    };
    if ((welds.filled + 1) * 2 > welds.slots.size()) welds.grow();
    const std::size_t slot = welds.slotFor(hash, [&](const Welds::Entry& e) { return same(e.vertex); });
    Welds::Entry& entry = welds.slots[slot];
    if (entry.vertex != UINT32_MAX) return entry.position;
    entry = {hash, id, std::uint32_t(welds.count)};
    ++welds.filled;
    return welds.count++;
  }

  // The part material of a primitive's `material`, read the first time a primitive names it;
  // kNoPartMaterial without one.
  std::uint32_t materialOf(const Json& prim, const std::string& pw) {
    const std::size_t index = indexMember(prim, "material", pw, SIZE_MAX);
    if (index == SIZE_MAX) return kNoPartMaterial;
    const std::string where = at("materials", index);
    const Json& json = doc_.element("materials", index, pw);
    const auto known = partMaterialOf_.find(index);
    if (known != partMaterialOf_.end()) return known->second;
    const auto id = std::uint32_t(materials_.size());
    materials_.push_back(gltf_materials::readMaterial(json, where));
    partMaterialOf_.emplace(index, id);
    return id;
  }

  std::size_t anchorSlot(const std::string& name) {
    for (std::size_t a = 0; a < anchorNames_.size(); ++a)
      if (anchorNames_[a] == name) return a;
    anchorNames_.push_back(name);
    anchorPositions_.emplace_back();
    return anchorNames_.size() - 1;
  }

  std::shared_ptr<Part> finish() {
    auto part = std::make_shared<Part>();
    part->path = doc_.path();
    part->positions = std::move(positions_);
    part->normals = std::move(normals_);
    part->colors = std::move(colors_);
    if (anyTexcoord_) {
      texcoords_.resize(part->positions.size(), glm::vec2(0.0f));
      part->texcoords = std::move(texcoords_);
    }
    part->indices = std::move(indices_);
    part->positionIndex = std::move(positionIndex_);
    assignMaterials(*part, std::move(materials_), triangleMaterial_);
    part->morphMethod = MorphMethod::Relative;  // glTF targets hold offsets
    for (auto& key : keys_) {
      ShapeKey shapeKey;
      shapeKey.name = std::move(key.name);
      shapeKey.fileWeight = key.fileWeight;
      shapeKey.positionDeltas = std::move(key.deltas);
      part->shapeKeys.push_back(std::move(shapeKey));
    }
    if (!forDescription_ && detail_ == PartDetail::Full) addNormalDeltas(*part);
    for (std::size_t a = 0; a < anchorNames_.size(); ++a) {
      ColorAnchor anchor;
      anchor.name = anchorNames_[a];
      // Each welded vertex once: the first render vertex of each position index.
      std::unordered_set<std::uint32_t> seen;
      for (std::uint32_t v : anchorPositions_[a])
        if (seen.insert(part->positionIndex[v]).second) anchor.vertices.push_back(v);
      part->colorAnchors.push_back(std::move(anchor));
    }
    // A colour anchor of a name wins over an empty of the same name, as in a COLLADA part.
    for (auto& anchor : staticAnchors_)
      if (std::find(anchorNames_.begin(), anchorNames_.end(), anchor.name) == anchorNames_.end())
        part->staticAnchors.push_back(std::move(anchor));
    if (!part->positions.empty()) {
      part->boundsMin = part->boundsMax = part->positions[0];
      for (const auto& p : part->positions) {
        part->boundsMin = glm::min(part->boundsMin, p);
        part->boundsMax = glm::max(part->boundsMax, p);
      }
    }
    return part;
  }

  GltfDocument& doc_;
  LoadLimits limits_;
  bool forDescription_ = false;
  PartDetail detail_ = PartDetail::Full;
  std::unordered_set<std::size_t> joints_;
  std::vector<std::size_t> path_;
  std::vector<bool> reached_;  // by node index
  std::size_t visits_ = 0;
  std::size_t triangles_ = 0;
  std::size_t weldBase_ = 0;
  std::vector<glm::vec3> positions_, normals_;
  std::vector<glm::vec4> colors_;
  std::vector<glm::vec2> texcoords_;
  bool anyTexcoord_ = false;
  std::vector<std::uint32_t> indices_, positionIndex_;
  std::vector<KeyInProgress> keys_;
  std::vector<std::string> anchorNames_;
  std::vector<std::vector<std::uint32_t>> anchorPositions_;
  std::vector<StaticAnchor> staticAnchors_;
  std::unordered_set<std::string> staticNames_;
  PaintDecoder paint_;
  std::vector<PartMaterial> materials_;
  std::unordered_map<std::size_t, std::uint32_t> partMaterialOf_;  // glTF material index → materials_
  std::vector<std::uint32_t> triangleMaterial_;                     // per triangle of indices_
};

}  // namespace

namespace {

std::shared_ptr<Part> readGltf(std::string_view bytes, const std::string& path, LoadError& error,
                               const LoadLimits& limits, bool forDescription, PartDetail detail = PartDetail::Full) {
  error = LoadError{};
  error.path = path;
  try {
    if (bytes.size() > limits.maxFileBytes)
      fail("the file is " + std::to_string(bytes.size()) + " bytes, more than the limit of " + std::to_string(limits.maxFileBytes));
    GltfDocument doc(bytes, path, limits);
    GltfReader reader(doc, limits, forDescription, detail);
    return reader.run();
  } catch (const GltfFailure& failure) {
    error.message = failure.message;
    error.refused = failure.refused;
  } catch (const std::bad_alloc&) {
    error.message = "out of memory while reading the part";
  } catch (const std::length_error&) {
    error.message = "the part is too large to read";
  }
  return nullptr;
}

}  // namespace

std::shared_ptr<Part> loadGltfBytes(std::string_view bytes, const std::string& path, LoadError& error,
                                    const LoadLimits& limits, PartDetail detail) {
  return readGltf(bytes, path, error, limits, false, detail);
}

// The file's bytes are needed only while its part is read: one buffer per thread, reused, so that
// reading many parts neither zero-fills nor faults in fresh memory for each.
namespace {
std::string& partBytes() {
  thread_local std::string bytes;
  return bytes;
}
}  // namespace

std::shared_ptr<Part> loadGltfFile(const std::string& path, LoadError& error, const LoadLimits& limits,
                                   PartDetail detail) {
  std::string& bytes = partBytes();
  if (!readPartFile(path, error, limits, bytes)) return nullptr;
  return readGltf(bytes, path, error, limits, false, detail);
}

std::shared_ptr<ModelInfo> describeGltfFile(const std::string& path, LoadError& error, const LoadLimits& limits) {
  std::string& bytes = partBytes();
  if (!readPartFile(path, error, limits, bytes)) return nullptr;
  auto part = readGltf(bytes, path, error, limits, true);
  return part ? std::make_shared<ModelInfo>(describePart(*part)) : nullptr;
}

}  // namespace mcl::engine

// glTF 2.0 writer: JSON through nlohmann::ordered_json (stable key order → stable bytes), one
// binary buffer with two buffer views (vertex data, indices).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <cctype>
#include <limits>

#include <nlohmann/json.hpp>

#include "gltf_binary.h"
#include "gltf_lod.h"
#include "gltf_materials.h"
#include "mcl/engine/export.h"

namespace mcl::engine {
namespace {

using Json = nlohmann::ordered_json;
using namespace gltf_binary;

bool isWritable(const SceneMesh& mesh) {
  bool surfacesFit = true;
  for (const SceneSurface& surface : mesh.surfaces)
    surfacesFit = surfacesFit && std::size_t(surface.firstIndex) + surface.indexCount <= mesh.indices.size();
  return !mesh.positions.empty() && mesh.indices.size() >= 3 && mesh.normals.size() == mesh.positions.size() &&
         mesh.colors.size() == mesh.positions.size() && surfacesFit;
}

// Accessors of one element size share a buffer view with that byteStride (glTF requires a
// stride when several vertex accessors share a view): VEC3 floats, VEC4 floats, then indices.
// The builder only records where each array goes; the bytes are copied once, straight into
// the output, by appendTo().
class BufferBuilder {
 public:
  Json accessors = Json::array();

  // Adds a float accessor of `count` elements with `components` (3 or 4) floats each.
  std::size_t addFloats(const float* data, std::size_t count, int components, bool withBounds) {
    View& view = views_[components == 3 ? 0 : 1];
    const std::size_t offset = view.add(data, count * components * sizeof(float));
    // Built key by key: nested initializer lists would copy every value once more.
    Json& accessor = accessors.emplace_back(Json::value_t::object);
    accessor["bufferView"] = components == 3 ? 0 : 1;
    accessor["byteOffset"] = offset;
    accessor["componentType"] = kFloat;
    accessor["count"] = count;
    accessor["type"] = components == 3 ? "VEC3" : "VEC4";
    if (withBounds) {
      float lo[4], hi[4];
      for (int c = 0; c < components; ++c) {
        lo[c] = std::numeric_limits<float>::max();
        hi[c] = std::numeric_limits<float>::lowest();
      }
      for (std::size_t i = 0; i < count; ++i)
        for (int c = 0; c < components; ++c) {
          const float v = data[i * components + c];
          lo[c] = v < lo[c] ? v : lo[c];
          hi[c] = v > hi[c] ? v : hi[c];
        }
      // (Values of an ordered_json object move when a key is added: no references across inserts.)
      Json min = Json::array(), max = Json::array();
      for (int c = 0; c < components; ++c) {
        min.push_back(lo[c]);
        max.push_back(hi[c]);
      }
      accessor["min"] = std::move(min);
      accessor["max"] = std::move(max);
    }
    return accessors.size() - 1;
  }

  std::size_t addIndices(const std::uint32_t* indices, std::size_t count) {
    const std::size_t offset = views_[2].add(indices, count * sizeof(std::uint32_t));
    Json& accessor = accessors.emplace_back(Json::value_t::object);
    accessor["bufferView"] = 2;
    accessor["byteOffset"] = offset;
    accessor["componentType"] = kUnsignedInt;
    accessor["count"] = count;
    accessor["type"] = "SCALAR";
    return accessors.size() - 1;
  }

  // Only called once a mesh was added, so no view is empty.
  bool empty() const { return views_[2].size == 0; }

  Json views() const {
    const std::size_t a = views_[0].size, b = views_[1].size, c = views_[2].size;
    return Json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", a}, {"byteStride", 12}, {"target", kArrayBuffer}},
                        {{"buffer", 0}, {"byteOffset", a}, {"byteLength", b}, {"byteStride", 16}, {"target", kArrayBuffer}},
                        {{"buffer", 0}, {"byteOffset", a + b}, {"byteLength", c}, {"target", kElementArrayBuffer}}});
  }
  std::size_t byteLength() const { return views_[0].size + views_[1].size + views_[2].size; }
  void appendTo(std::string& out) const {
    out.reserve(out.size() + byteLength());
    for (const View& view : views_)
      for (const Chunk& chunk : view.chunks) out.append(static_cast<const char*>(chunk.data), chunk.bytes);
  }

 private:
  struct Chunk {
    const void* data;
    std::size_t bytes;  // a multiple of 4
  };
  struct View {
    std::vector<Chunk> chunks;
    std::size_t size = 0;
    std::size_t add(const void* data, std::size_t bytes) {
      chunks.push_back({data, bytes});
      size += bytes;
      return size - bytes;
    }
  };
  View views_[3];
};

Json meshJson(const SceneMesh& mesh, BufferBuilder& buffer) {
  Json out(Json::value_t::object);
  out["name"] = mesh.name;
  Json attributes(Json::value_t::object);
  attributes["POSITION"] = buffer.addFloats(&mesh.positions[0].x, mesh.positions.size(), 3, true);
  attributes["NORMAL"] = buffer.addFloats(&mesh.normals[0].x, mesh.normals.size(), 3, false);
  attributes["COLOR_0"] = buffer.addFloats(&mesh.colors[0].x, mesh.colors.size(), 4, false);
  Json targets;
  if (!mesh.morphTargets.empty()) {
    targets = Json::array();
    Json weights = Json::array(), names = Json::array();
    for (const MorphTarget& target : mesh.morphTargets) {
      Json& t = targets.emplace_back(Json::value_t::object);
      t["POSITION"] = buffer.addFloats(&target.positionDeltas[0].x, target.positionDeltas.size(), 3, true);
      if (target.normalDeltas.size() == mesh.normals.size())
        t["NORMAL"] = buffer.addFloats(&target.normalDeltas[0].x, target.normalDeltas.size(), 3, false);
      weights.push_back(target.weight);
      names.push_back(target.name);
    }
    out["weights"] = std::move(weights);
    out["extras"]["targetNames"] = std::move(names);
  }
  // One primitive per surface (material); they share the vertex accessors.
  Json primitives = Json::array();
  const SceneSurface whole{0, 0, static_cast<std::uint32_t>(mesh.indices.size())};
  const bool withMaterials = !mesh.surfaces.empty();
  for (const SceneSurface& surface : withMaterials ? mesh.surfaces : std::vector<SceneSurface>{whole}) {
    if (surface.indexCount == 0) continue;
    Json& primitive = primitives.emplace_back(Json::value_t::object);
    primitive["attributes"] = attributes;
    primitive["indices"] = buffer.addIndices(mesh.indices.data() + surface.firstIndex, surface.indexCount);
    if (withMaterials) primitive["material"] = surface.material;
    primitive["mode"] = kTriangles;
    if (!targets.is_null()) primitive["targets"] = targets;
  }
  out["primitives"] = std::move(primitives);
  return out;
}

// The glTF document for `scene`, filling `buffer`. Node i < nodes.size() is container i; node
// nodes.size() + m holds mesh m (a child of its container), so the editor maps nodes back to
// source by index alone.
Json buildDocument(const Scene& scene, const ExportOptions& options, BufferBuilder& buffer) {
  Json document;
  document["asset"] = {{"version", "2.0"}, {"generator", options.generator}};
  document["scene"] = 0;
  document["scenes"] = Json::array({{{"nodes", Json::array({0})}}});

  Json nodes = Json::array();
  for (const SceneNode& node : scene.nodes) {
    Json& out = nodes.emplace_back(Json::value_t::object);
    out["name"] = node.name;
    if (node.translation != glm::vec3(0.0f)) {
      Json translation = Json::array();
      for (int c = 0; c < 3; ++c) translation.push_back(node.translation[c]);
      out["translation"] = std::move(translation);
    }
    if (!node.children.empty() || !node.meshes.empty()) {
      Json children = Json::array();
      for (std::uint32_t child : node.children) children.push_back(child);
      for (std::uint32_t m : node.meshes) children.push_back(scene.nodes.size() + m);
      out["children"] = std::move(children);
    }
  }
  Json meshes = Json::array();
  for (const SceneMesh& mesh : scene.meshes) {
    Json& out = nodes.emplace_back(Json::value_t::object);
    out["name"] = mesh.name;
    if (isWritable(mesh)) {
      out["mesh"] = meshes.size();
      meshes.push_back(meshJson(mesh, buffer));
    }
  }
  if (options.levelsOfDetail)
    gltf_lod::appendLevels(scene, *options.levelsOfDetail, document, nodes, meshes, isWritable,
                           [&buffer](const SceneMesh& mesh) { return meshJson(mesh, buffer); });
  if (scene.nodes.empty()) document["scenes"][0].erase("nodes");
  document["nodes"] = std::move(nodes);
  if (!meshes.empty()) document["meshes"] = std::move(meshes);
  gltf_materials::addMaterials(scene.materials, document);
  if (!buffer.empty()) {
    document["accessors"] = std::move(buffer.accessors);
    document["bufferViews"] = buffer.views();
  }
  return document;
}

}  // namespace

void writeGlb(const Scene& scene, const ExportOptions& options, std::string& out) {
  BufferBuilder buffer;
  Json document = buildDocument(scene, options, buffer);
  if (!buffer.empty()) document["buffers"] = Json::array({{{"byteLength", buffer.byteLength()}}});
  const std::size_t binLength = buffer.empty() ? 0 : buffer.byteLength();
  writeGlbContainer(document.dump(), binLength, [&](std::string& glb) { buffer.appendTo(glb); }, out);
}

void writeGltf(const Scene& scene, const ExportOptions& options, std::string& out) {
  BufferBuilder buffer;
  Json document = buildDocument(scene, options, buffer);
  if (!buffer.empty()) {
    std::string bytes;
    buffer.appendTo(bytes);
    document["buffers"] = Json::array(
        {{{"byteLength", bytes.size()}, {"uri", std::string(kOctetStreamDataUri) + base64(bytes)}}});
  }
  out = document.dump(1, '\t');
  out += '\n';
}

void writeScene(const Scene& scene, OutputFormat format, const ExportOptions& options, std::string& out) {
  switch (format) {
    case OutputFormat::Glb: writeGlb(scene, options, out); return;
    case OutputFormat::Gltf: writeGltf(scene, options, out); return;
    case OutputFormat::Obj: writeObj(scene, out); return;
  }
}

bool formatFromPath(const std::string& path, OutputFormat& format) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return false;
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == "glb") format = OutputFormat::Glb;
  else if (ext == "gltf") format = OutputFormat::Gltf;
  else if (ext == "obj") format = OutputFormat::Obj;
  else return false;
  return true;
}

}  // namespace mcl::engine

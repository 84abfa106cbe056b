// EXT_meshopt_compression over a finished .glb: the writer's output is read back (its JSON chunk
// is small), so the writer itself stays free of meshoptimizer and of any compression branch.
#include "mcl/engine/meshopt_compression.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <mutex>
#include <vector>

#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

#include "../gltf_binary.h"
#include "../gltf_document.h"

namespace mcl::engine {
namespace {

using Json = nlohmann::ordered_json;
using namespace gltf_binary;

constexpr const char* kExtension = "EXT_meshopt_compression";

// The EXT_meshopt_compression object of one view, with its data appended to `compressed`;
// false when the view cannot be encoded losslessly (then the file is refused).
bool encodeView(const Json& view, std::string_view bin, std::string& compressed, Json& extension) {
  const std::size_t offset = view.value("byteOffset", std::size_t{0}), length = view.value("byteLength", std::size_t{0});
  if (offset > bin.size() || length > bin.size() - offset) return false;
  const auto* data = reinterpret_cast<const unsigned char*>(bin.data() + offset);
  std::vector<unsigned char> encoded;
  std::size_t stride = 0, count = 0;
  const char* mode = nullptr;
  if (view.contains("byteStride")) {
    stride = view["byteStride"].get<std::size_t>();
    if (stride == 0 || stride % 4 != 0 || stride > 256 || length % stride != 0) return false;
    count = length / stride;
    encoded.resize(meshopt_encodeVertexBufferBound(count, stride));
    encoded.resize(meshopt_encodeVertexBuffer(encoded.data(), encoded.size(), data, count, stride));
    mode = "ATTRIBUTES";
  } else if (view.value("target", 0u) == kElementArrayBuffer) {
    // The writer's indices are 32-bit triangle lists.
    stride = 4;
    count = length / 4;
    if (length % 12 != 0) return false;
    std::vector<std::uint32_t> indices(count);
    std::memcpy(indices.data(), data, length);
    std::uint32_t vertices = 0;
    for (std::uint32_t i : indices) vertices = std::max(vertices, i + 1);
    encoded.resize(meshopt_encodeIndexBufferBound(count, vertices));
    encoded.resize(meshopt_encodeIndexBuffer(encoded.data(), encoded.size(), indices.data(), count));
    mode = "TRIANGLES";
  } else {
    return false;
  }
  if (encoded.empty()) return false;
  extension = Json::object();
  extension["buffer"] = 0;
  extension["byteOffset"] = compressed.size();
  extension["byteLength"] = encoded.size();
  extension["byteStride"] = stride;
  extension["count"] = count;
  extension["mode"] = mode;
  compressed.append(reinterpret_cast<const char*>(encoded.data()), encoded.size());
  padTo4(compressed, '\0');
  return true;
}

}  // namespace

bool compressGlbWithMeshopt(std::string& glb, std::string& error) {
  // The extension's decoders read index codec version 1; 0.18 writes version 0 unless told.
  static std::once_flag indexVersion;
  std::call_once(indexVersion, [] { meshopt_encodeIndexVersion(1); });

  if (glb.compare(0, 4, "glTF") != 0) {
    error = "not a .glb file (EXT_meshopt_compression is written into .glb files only)";
    return false;
  }
  Json document;
  std::string bin;
  try {
    const gltf_detail::GltfDocument parsed(glb, "the generated .glb", LoadLimits{});
    document = gltf_detail::toNlohmann(parsed.json());
    bin = std::string(parsed.binChunk());
  } catch (const gltf_detail::GltfFailure& failure) {
    error = failure.message;
    return false;
  }
  if (!document.contains("bufferViews")) return true;
  const std::size_t uncompressedLength = document["buffers"][0].value("byteLength", std::size_t{0});
  std::string compressed;
  for (Json& view : document["bufferViews"]) {
    Json extension;
    if (view.value("buffer", 0) != 0 || !encodeView(view, bin, compressed, extension)) {
      error = "a buffer view cannot be encoded (not one the glTF writer makes)";
      return false;
    }
    view["buffer"] = 1;
    view["extensions"][kExtension] = std::move(extension);
  }
  Json fallback = Json::object();
  fallback["byteLength"] = uncompressedLength;
  fallback["extensions"][kExtension]["fallback"] = true;
  document["buffers"] = Json::array({Json{{"byteLength", compressed.size()}}, std::move(fallback)});
  gltf_binary::addExtensionName(document, "extensionsUsed", kExtension);
  gltf_binary::addExtensionName(document, "extensionsRequired", kExtension);
  writeGlbContainer(document.dump(), compressed.size(), [&](std::string& out) { out += compressed; }, glb);
  return true;
}

}  // namespace mcl::engine

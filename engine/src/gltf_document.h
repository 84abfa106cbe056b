// Internal to the engine: the data layer of the glTF part reader — the .glb/.gltf container, the
// JSON document, buffers (GLB chunk, data: URIs, files beside the part) and accessors decoded to
// floats or indices with every bound checked. The scene and the Part are built in gltf_reader.cpp.
#pragma once
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "gltf_json.h"
#include "mcl/engine/collada.h"  // LoadLimits

namespace mcl::engine::gltf_detail {

// Members keep the file's order: anchors are listed in the order of their colour layers.
using Json = JsonValue;

// Thrown inside the reader and turned into a LoadError at its entry points; nothing else escapes.
struct GltfFailure {
  std::string message;
  bool refused = false;  // an external file the path policy does not allow (MCL019)
};
[[noreturn]] void fail(std::string message);

// The JSON path of an element in messages: "meshes[2].primitives[0]".
std::string at(std::string_view array, std::size_t index);

// Typed reads of JSON members: absent gives the fallback, a value of the wrong type fails with
// the member's path.
std::size_t indexMember(const Json& object, const char* key, const std::string& where, std::size_t fallback);
double numberMember(const Json& object, const char* key, const std::string& where, double fallback);
const Json* arrayMember(const Json& object, const char* key, const std::string& where);
const Json* objectMember(const Json& object, const char* key, const std::string& where);
std::string stringMember(const Json& object, const char* key, const std::string& where);

// An accessor decoded: `components` values per element, `count` elements. Tightly packed float
// data is read where it lies in the part's bytes (positions and morph targets are most of a part,
// and a copy of them was most of the memory a process touched reading one); anything else is
// decoded into storage of its own.
class DecodedFloats {
 public:
  std::size_t count = 0;
  int components = 0;

  float operator[](std::size_t i) const {
    if (!inPlace_) return owned_[i];
    float value;
    std::memcpy(&value, inPlace_ + i * sizeof(float), sizeof value);
    return value;
  }
  // Values first, ..., first + n - 1 into `out`.
  void copy(std::size_t first, std::size_t n, float* out) const {
    if (inPlace_) std::memcpy(out, inPlace_ + first * sizeof(float), n * sizeof(float));
    else std::copy_n(owned_.begin() + std::ptrdiff_t(first), n, out);
  }

 private:
  friend class GltfDocument;
  std::vector<float> owned_;
  const char* inPlace_ = nullptr;  // the part's bytes, which outlive the reading; null: owned_
};

class GltfDocument {
 public:
  // Parses the container and the JSON, checks asset.version and extensionsRequired. `path` is
  // the part file (messages, and the folder external buffers are read from).
  GltfDocument(std::string_view bytes, std::string path, const LoadLimits& limits);

  const Json& json() const { return json_.root(); }
  // The .glb's BIN chunk (empty for .gltf and a .glb without one).
  std::string_view binChunk() const { return binChunk_; }
  const std::string& path() const { return path_; }

  // The top-level array `name`, empty when absent.
  const Json& array(const char* name) const;
  // The element `index` of the top-level array `name`, failing with `where` when out of range.
  const Json& element(const char* name, std::size_t index, const std::string& where) const;

  // Accessor `index` as floats (normalized integers mapped to [-1, 1] / [0, 1], others as their
  // value), sparse substitution applied; NaN and infinities refused. `allowedTypes` lists the
  // accepted `type`s ("VEC3", ...); `maxCount` bounds accessors without a buffer view.
  DecodedFloats floats(std::size_t index, std::initializer_list<const char*> allowedTypes, const std::string& usedBy,
                       std::size_t maxCount);
  // `test` of each element of accessor `index` (decoded as floats() does), without holding them
  // all: for anchor layers.
  std::vector<bool> flags(std::size_t index, std::initializer_list<const char*> allowedTypes, const std::string& usedBy,
                          std::size_t maxCount, bool (*test)(const float*));
  // An index accessor (SCALAR, unsigned byte/short/int), every value below `vertexCount`.
  std::vector<std::uint32_t> indices(std::size_t index, std::size_t vertexCount, const std::string& usedBy);
  // The `count` of accessor `index` (validated), for sizing before decoding.
  std::size_t accessorCount(std::size_t index, const std::string& usedBy) const;

 private:
  // An accessor's validated description.
  struct Layout {
    std::string where;
    std::size_t count = 0, offset = 0, view = 0;
    int components = 0, componentType = 0;
    bool normalized = false, sparse = false, hasView = false;
  };
  Layout layoutOf(std::size_t index, std::initializer_list<const char*> allowedTypes, const std::string& usedBy) const;
  struct ViewBytes {
    std::string_view bytes;    // the view's bytes
    std::size_t stride = 0;    // 0: tightly packed
  };
  void parseContainer(std::string_view bytes);
  void checkExtensions() const;
  void checkCommonMembers() const;
  std::string_view buffer(std::size_t index);
  ViewBytes view(std::size_t index, const std::string& where);
  std::string readExternal(const std::string& uri, const std::string& where, std::size_t expectedBytes);
  // Decodes `count` elements of `components` values of `componentType` from `bytes` (stride 0:
  // packed) into `out` as floats, refusing NaN and infinities.
  void decode(std::string_view bytes, std::size_t stride, std::size_t count, int components, int componentType,
              bool normalized, const std::string& where, float* out) const;

  std::string path_;
  LoadLimits limits_;
  JsonDocument json_;  // views of `bytes`, which outlive the document
  std::string_view binChunk_;
  bool hasBinChunk_ = false;
  std::vector<std::string> loaded_;      // decoded data: URIs and external files, by buffer index
  std::vector<bool> isLoaded_;
  std::size_t externalBytes_ = 0;
};

}  // namespace mcl::engine::gltf_detail

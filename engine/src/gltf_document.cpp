// The data layer of the glTF part reader (gltf_document.h). Every count, offset and length read
// from the file is checked against the bytes that really exist before anything is allocated for
// it, so a hostile file costs at most what its own size allows (LoadLimits::maxFileBytes).
#include "gltf_document.h"
#include "gltf_json.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <type_traits>

namespace mcl::engine::gltf_detail {
namespace {

constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kJsonChunk = 0x4E4F534A;
constexpr std::uint32_t kBinChunk = 0x004E4942;
constexpr int kMaxJsonDepth = 64;

constexpr int kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123, kUnsignedInt = 5125,
              kFloat = 5126;

std::uint32_t readU32(std::string_view bytes, std::size_t offset) {
  std::uint32_t v;
  std::memcpy(&v, bytes.data() + offset, 4);
  return v;  // glTF is little-endian, as every machine the tools are built for
}

int componentSize(int componentType) {
  switch (componentType) {
    case kByte:
    case kUnsignedByte: return 1;
    case kShort:
    case kUnsignedShort: return 2;
    case kUnsignedInt:
    case kFloat: return 4;
    default: return 0;
  }
}

int componentsOf(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4") return 4;
  if (type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  return 0;
}

// Extensions that change nothing the reader uses (materials, textures, lights) or that it reads.
bool isHarmlessExtension(const std::string& name) {
  static const char* const kPrefixes[] = {"KHR_materials_", "KHR_texture_", "EXT_texture_", "KHR_lights_",
                                          "MSFT_texture_", "EXT_lights_"};
  if (name == "KHR_mesh_quantization") return true;
  return std::any_of(std::begin(kPrefixes), std::end(kPrefixes),
                     [&](const char* prefix) { return name.rfind(prefix, 0) == 0; });
}

bool isCompressionExtension(const std::string& name) {
  return name == "KHR_draco_mesh_compression" || name == "EXT_meshopt_compression" ||
         name == "KHR_meshopt_compression";
}

// Whether `count` elements of `element` bytes, one every `stride` bytes, fit into `available`.
void checkFits(std::size_t available, std::size_t stride, std::size_t element, std::size_t count, const std::string& where) {
  if (stride < element)
    fail(where + ": byteStride " + std::to_string(stride) + " is less than an element's " + std::to_string(element) + " bytes");
  if (count > 0 && (available < element || (count - 1) > (available - element) / stride))
    fail(where + ": " + std::to_string(count) + " elements of " + std::to_string(element) + " bytes" +
         (stride != element ? " every " + std::to_string(stride) + " bytes" : std::string()) + " need more than the " +
         std::to_string(available) + " bytes its buffer view holds from the accessor's offset");
}

// Fails when one of the `count` × `components` packed floats at `bytes` is NaN or infinite.
void refuseNonFinite(const char* bytes, std::size_t count, int components, const std::string& where) {
  const std::size_t values = count * std::size_t(components);
  auto notFinite = [&](std::size_t i) {
    std::uint32_t bits;
    std::memcpy(&bits, bytes + i * 4, 4);
    return (bits & 0x7f800000u) == 0x7f800000u;  // exponent all ones: an infinity or a NaN
  };
  bool any = false;
  for (std::size_t i = 0; i < values; ++i) any |= notFinite(i);
  if (any)
    for (std::size_t i = 0; i < values; ++i)
      if (notFinite(i)) fail(where + " holds NaN or an infinite value at element " + std::to_string(i / std::size_t(components)));
}

int base64Value(unsigned char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+' || c == '-') return 62;
  if (c == '/' || c == '_') return 63;
  return -1;
}

std::string decodeBase64(std::string_view text, const std::string& where) {
  std::string out;
  out.reserve(text.size() / 4 * 3);
  std::uint32_t bits = 0;
  int held = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '=') break;
    const int v = base64Value(c);
    if (v < 0) fail(where + ": the data: URI holds a character that is not base64 at position " + std::to_string(i));
    bits = (bits << 6) | std::uint32_t(v);
    held += 6;
    if (held >= 8) {
      held -= 8;
      out += char((bits >> held) & 0xFF);
    }
  }
  return out;
}

std::string percentDecode(const std::string& uri, const std::string& where) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] != '%') {
      out += uri[i];
      continue;
    }
    auto hex = [&](char c) -> int {
      if (c >= '0' && c <= '9') return c - '0';
      if (c >= 'a' && c <= 'f') return c - 'a' + 10;
      if (c >= 'A' && c <= 'F') return c - 'A' + 10;
      return -1;
    };
    if (i + 2 >= uri.size() || hex(uri[i + 1]) < 0 || hex(uri[i + 2]) < 0)
      fail(where + ": the URI '" + uri + "' has a malformed %-escape");
    out += char(hex(uri[i + 1]) * 16 + hex(uri[i + 2]));
    i += 2;
  }
  if (out.find('\0') != std::string::npos) fail(where + ": the URI '" + uri + "' holds a NUL byte");
  return out;
}

// The part's own folder or a folder below it; false for anything else, also through links.
bool staysInside(const std::filesystem::path& folder, const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path realFolder = fs::weakly_canonical(folder, ec);
  if (ec) return false;
  const fs::path realFile = fs::weakly_canonical(file, ec);
  if (ec) return false;
  auto f = realFolder.begin();
  auto p = realFile.begin();
  for (; f != realFolder.end(); ++f, ++p)
    if (p == realFile.end() || *f != *p) return false;
  return p != realFile.end();
}

}  // namespace

void fail(std::string message) { throw GltfFailure{std::move(message), false}; }

std::string at(std::string_view array, std::size_t index) {
  return std::string(array) + "[" + std::to_string(index) + "]";
}

std::size_t indexMember(const Json& object, const char* key, const std::string& where, std::size_t fallback) {
  auto it = object.find(key);
  if (it == object.end()) return fallback;
  if (!it->is_number_unsigned()) {
    if (it->is_number_integer() || it->is_number_float())
      fail(where + "." + key + " must be a non-negative integer, not " + it->dump());
    fail(where + "." + key + " must be a non-negative integer, not a " + std::string(it->type_name()));
  }
  return std::size_t(it->get<std::uint64_t>());
}

double numberMember(const Json& object, const char* key, const std::string& where, double fallback) {
  auto it = object.find(key);
  if (it == object.end()) return fallback;
  if (!it->is_number()) fail(where + "." + key + " must be a number, not a " + std::string(it->type_name()));
  const double v = it->get<double>();
  if (!std::isfinite(v)) fail(where + "." + key + " is not a finite number");
  return v;
}

const Json* arrayMember(const Json& object, const char* key, const std::string& where) {
  auto it = object.find(key);
  if (it == object.end()) return nullptr;
  if (!it->is_array()) fail(where + "." + key + " must be an array, not a " + std::string(it->type_name()));
  return &*it;
}

const Json* objectMember(const Json& object, const char* key, const std::string& where) {
  auto it = object.find(key);
  if (it == object.end()) return nullptr;
  if (!it->is_object()) fail(where + "." + key + " must be an object, not a " + std::string(it->type_name()));
  return &*it;
}

std::string stringMember(const Json& object, const char* key, const std::string& where) {
  auto it = object.find(key);
  if (it == object.end()) return {};
  if (!it->is_string()) fail(where + "." + key + " must be a string, not a " + std::string(it->type_name()));
  return it->get<std::string>();
}

GltfDocument::GltfDocument(std::string_view bytes, std::string path, const LoadLimits& limits)
    : path_(std::move(path)), limits_(limits) {
  parseContainer(bytes);
  if (!json().is_object()) fail("the glTF JSON must be an object, not a " + std::string(json().type_name()));
  const Json* asset = objectMember(json(), "asset", "the document");
  if (!asset) fail("the document has no 'asset' (is this a glTF file?)");
  const std::string version = stringMember(*asset, "version", "asset");
  if (version.empty()) fail("asset.version is missing");
  if (version.rfind("2.", 0) != 0) fail("asset.version is '" + version + "': only glTF 2.0 is read");
  for (const char* top : {"scenes", "nodes", "meshes", "accessors", "bufferViews", "buffers"})
    arrayMember(json(), top, "the document");
  checkExtensions();
  checkCommonMembers();
  const std::size_t buffers = array("buffers").size();
  loaded_.resize(buffers);
  isLoaded_.assign(buffers, false);
}

void GltfDocument::parseContainer(std::string_view bytes) {
  std::string_view text = bytes;
  if (bytes.size() >= 4 && readU32(bytes, 0) == kGlbMagic) {
    if (bytes.size() < 12) fail("the .glb file is truncated: " + std::to_string(bytes.size()) + " bytes, less than its 12-byte header");
    const std::uint32_t version = readU32(bytes, 4), length = readU32(bytes, 8);
    if (version != 2) fail("the .glb header says version " + std::to_string(version) + ": only glTF 2.0 is read");
    if (length > bytes.size())
      fail("the .glb file is truncated: its header says " + std::to_string(length) + " bytes, the file has " +
           std::to_string(bytes.size()));
    if (length < bytes.size())
      fail("the .glb header says " + std::to_string(length) + " bytes, but the file has " +
           std::to_string(bytes.size()) + " (data after the end)");
    std::size_t offset = 12;
    bool first = true;
    while (offset < length) {
      if (length - offset < 8) fail("the .glb chunk at byte " + std::to_string(offset) + " is truncated (no full chunk header)");
      const std::uint32_t chunkLength = readU32(bytes, offset), type = readU32(bytes, offset + 4);
      if (chunkLength > length - offset - 8)
        fail("the .glb chunk at byte " + std::to_string(offset) + " says it has " + std::to_string(chunkLength) +
             " bytes, but only " + std::to_string(length - offset - 8) + " follow");
      if (chunkLength % 4 != 0)
        fail("the .glb chunk at byte " + std::to_string(offset) + " has " + std::to_string(chunkLength) +
             " bytes, which is not a multiple of 4 (chunks are padded to 4-byte boundaries)");
      const std::string_view data = bytes.substr(offset + 8, chunkLength);
      if (first) {
        if (type != kJsonChunk) fail("the first .glb chunk must be JSON, it is of type 0x" + [&] {
          char hex[9];
          std::snprintf(hex, sizeof hex, "%08X", type);
          return std::string(hex);
        }());
        text = data;
        first = false;
      } else if (type == kBinChunk) {
        if (hasBinChunk_) fail("the .glb file has two BIN chunks");
        binChunk_ = data;
        hasBinChunk_ = true;
      }  // chunks of other types are skipped, as the specification asks
      offset += 8 + chunkLength;
    }
    if (first) fail("the .glb file has no JSON chunk");
  }
  if (text.size() >= 3 && std::memcmp(text.data(), "\xEF\xBB\xBF", 3) == 0) text.remove_prefix(3);
  // Most part documents: read at once, nesting bounded as the parser goes.
  if (json_.parseQuickly(text, kMaxJsonDepth)) return;
  // Nesting is bounded before anything is built: parts are shallow, hostile files are not. (A
  // scan of our own: nlohmann's parser with a callback costs time quadratic in the elements.)
  int depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\') ++i;
      else if (c == '"') inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) fail("the JSON nests deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  try {
    json_.adopt(nlohmann::ordered_json::parse(text.begin(), text.end()));
  } catch (const nlohmann::ordered_json::exception& e) {
    std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 2: ..." → from "line".
    const std::size_t line = what.find("line ");
    if (line != std::string::npos) what = what.substr(line);
    fail("not valid JSON: " + what);
  }
}

namespace {

// `extensions` of any glTF object: an object of objects.
void checkExtensionsMember(const Json& object, const std::string& where) {
  if (const Json* extensions = objectMember(object, "extensions", where))
    for (auto it = extensions->begin(); it != extensions->end(); ++it)
      if (!it->is_object()) fail(where + ".extensions." + it.key() + " must be an object, not a " + std::string(it->type_name()));
}

void checkTextureInfo(const Json& material, const char* key, const std::string& where) {
  const Json* info = objectMember(material, key, where);
  if (!info) return;
  const std::string w = where + "." + key;
  indexMember(*info, "index", w, 0);
  indexMember(*info, "texCoord", w, 0);
  numberMember(*info, "scale", w, 1);
  numberMember(*info, "strength", w, 1);
  checkExtensionsMember(*info, w);
}

void checkNumbers(const Json& object, const char* key, std::size_t count, const std::string& where) {
  const Json* a = arrayMember(object, key, where);
  if (!a) return;
  if (a->size() != count) fail(where + "." + key + " has " + std::to_string(a->size()) + " numbers, not " + std::to_string(count));
  for (const Json& x : *a)
    if (!x.is_number()) fail(where + "." + key + " holds a " + std::string(x.type_name()) + ", not a number");
}

}  // namespace

// The members every object may have, and the materials' (which parts do not use yet, but a file
// whose materials break the schema is broken): a wrong type anywhere is reported, not skipped.
void GltfDocument::checkCommonMembers() const {
  for (const char* top : {"scenes", "nodes", "meshes", "materials", "textures", "images", "samplers", "accessors",
                          "bufferViews", "buffers", "cameras", "skins", "animations"}) {
    const Json* elements = arrayMember(json(), top, "the document");
    if (!elements) continue;
    for (std::size_t i = 0; i < elements->size(); ++i) {
      const Json& e = (*elements)[i];
      const std::string where = at(top, i);
      if (!e.is_object()) fail(where + " must be an object, not a " + std::string(e.type_name()));
      stringMember(e, "name", where);
      checkExtensionsMember(e, where);
    }
  }
  const Json& materials = array("materials");
  for (std::size_t i = 0; i < materials.size(); ++i) {
    const Json& m = materials[i];
    const std::string where = at("materials", i);
    if (const Json* pbr = objectMember(m, "pbrMetallicRoughness", where)) {
      const std::string w = where + ".pbrMetallicRoughness";
      checkNumbers(*pbr, "baseColorFactor", 4, w);
      numberMember(*pbr, "metallicFactor", w, 1);
      numberMember(*pbr, "roughnessFactor", w, 1);
      checkTextureInfo(*pbr, "baseColorTexture", w);
      checkTextureInfo(*pbr, "metallicRoughnessTexture", w);
      checkExtensionsMember(*pbr, w);
    }
    for (const char* texture : {"normalTexture", "occlusionTexture", "emissiveTexture"}) checkTextureInfo(m, texture, where);
    checkNumbers(m, "emissiveFactor", 3, where);
    stringMember(m, "alphaMode", where);
    numberMember(m, "alphaCutoff", where, 0.5);
    if (auto it = m.find("doubleSided"); it != m.end() && !it->is_boolean())
      fail(where + ".doubleSided must be true or false, not a " + std::string(it->type_name()));
  }
}

void GltfDocument::checkExtensions() const {
  if (const Json* required = arrayMember(json(), "extensionsRequired", "the document")) {
    for (const Json& e : *required) {
      if (!e.is_string()) fail("extensionsRequired holds a " + std::string(e.type_name()) + ", not a name");
      const std::string name = e.get<std::string>();
      if (isCompressionExtension(name))
        fail("the file requires " + name + ", compressed geometry, which parts may not use: export it without compression");
      if (!isHarmlessExtension(name)) fail("the file requires the extension " + name + ", which the part reader does not support");
    }
  }
}

const Json& GltfDocument::array(const char* name) const {
  auto it = json().find(name);
  return it == json().end() ? Json::emptyArray() : *it;
}

const Json& GltfDocument::element(const char* name, std::size_t index, const std::string& where) const {
  const Json& a = array(name);
  if (index >= a.size())
    fail(where + " refers to " + at(name, index) + ", but the file has " + std::to_string(a.size()) + " " + name);
  const Json& e = a[index];
  if (!e.is_object()) fail(at(name, index) + " must be an object, not a " + std::string(e.type_name()));
  return e;
}

std::string GltfDocument::readExternal(const std::string& uri, const std::string& where, std::size_t expectedBytes) {
  namespace fs = std::filesystem;
  const std::string decoded = percentDecode(uri, where);
  const std::size_t colon = decoded.find(':');
  const std::size_t slash = decoded.find('/');
  if (colon != std::string::npos && (slash == std::string::npos || colon < slash))
    throw GltfFailure{where + ": the buffer's URI '" + uri + "' names another scheme; parts read only data: URIs and files beside them", true};
  const fs::path folder = fs::path(path_).parent_path();
  const fs::path file = (folder.empty() ? fs::path(".") : folder) / fs::path(decoded);
  if (fs::path(decoded).is_absolute() || !staysInside(folder.empty() ? fs::path(".") : folder, file))
    throw GltfFailure{where + ": the buffer '" + uri +
                          "' lies outside the part's folder; a part may read only files in its own folder or below it; it was not read",
                      true};
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) fail(where + ": the buffer file '" + uri + "' does not exist beside the part");
  const auto size = fs::file_size(file, ec);
  if (ec) fail(where + ": the buffer file '" + uri + "' cannot be read");
  if (size < expectedBytes)
    fail(where + ": the buffer file '" + uri + "' has " + std::to_string(size) + " bytes, less than its byteLength " +
         std::to_string(expectedBytes));
  if (externalBytes_ + size > limits_.maxFileBytes)
    fail(where + ": the buffer files add up to more than the limit of " + std::to_string(limits_.maxFileBytes) + " bytes");
  externalBytes_ += size;
  std::string bytes(size, '\0');
  std::ifstream in(file, std::ios::binary);
  if (!in || !in.read(bytes.data(), std::streamsize(size))) fail(where + ": the buffer file '" + uri + "' cannot be read");
  return bytes;
}

std::string_view GltfDocument::buffer(std::size_t index) {
  const std::string where = at("buffers", index);
  const Json& b = element("buffers", index, "a buffer view");
  const std::size_t byteLength = indexMember(b, "byteLength", where, SIZE_MAX);
  if (byteLength == SIZE_MAX) fail(where + " has no byteLength");
  const std::string uri = stringMember(b, "uri", where);
  std::string_view data;
  if (uri.empty()) {
    if (index != 0 || !hasBinChunk_) fail(where + " has no uri and the file has no BIN chunk for it");
    data = binChunk_;
  } else {
    if (!isLoaded_[index]) {
      if (uri.rfind("data:", 0) == 0) {
        const std::size_t comma = uri.find(',');
        if (comma == std::string::npos || uri.compare(comma - 7, 7, ";base64") != 0)
          fail(where + ": only base64 data: URIs are read");
        if ((uri.size() - comma - 1) / 4 * 3 > limits_.maxFileBytes) fail(where + ": the data: URI is larger than the file limit");
        loaded_[index] = decodeBase64(std::string_view(uri).substr(comma + 1), where);
      } else {
        loaded_[index] = readExternal(uri, where, byteLength);
      }
      isLoaded_[index] = true;
    }
    data = loaded_[index];
  }
  if (data.size() < byteLength)
    fail(where + " has byteLength " + std::to_string(byteLength) + " but only " + std::to_string(data.size()) + " bytes of data");
  return data.substr(0, byteLength);
}

GltfDocument::ViewBytes GltfDocument::view(std::size_t index, const std::string& usedBy) {
  const std::string where = at("bufferViews", index);
  const Json& v = element("bufferViews", index, usedBy);
  if (const Json* ext = objectMember(v, "extensions", where))
    for (auto it = ext->begin(); it != ext->end(); ++it)
      if (isCompressionExtension(it.key()))
        fail(where + " is compressed with " + it.key() + ", which parts may not use: export it without compression");
  const std::string_view data = buffer(indexMember(v, "buffer", where, SIZE_MAX));
  const std::size_t offset = indexMember(v, "byteOffset", where, 0);
  const std::size_t length = indexMember(v, "byteLength", where, SIZE_MAX);
  if (length == SIZE_MAX) fail(where + " has no byteLength");
  if (offset > data.size() || length > data.size() - offset)
    fail(where + " covers bytes " + std::to_string(offset) + " to " + std::to_string(offset + length) +
         " of a buffer of " + std::to_string(data.size()) + " bytes");
  const std::size_t stride = indexMember(v, "byteStride", where, 0);
  if (stride != 0 && (stride < 4 || stride > 252 || stride % 4 != 0))
    fail(where + ".byteStride is " + std::to_string(stride) + "; it must be a multiple of 4 from 4 to 252");
  return {data.substr(offset, length), stride};
}

std::size_t GltfDocument::accessorCount(std::size_t index, const std::string& usedBy) const {
  const Json& a = element("accessors", index, usedBy);
  const std::size_t count = indexMember(a, "count", at("accessors", index), SIZE_MAX);
  if (count == SIZE_MAX || count == 0) fail(at("accessors", index) + " has no count of at least 1");
  return count;
}

void GltfDocument::decode(std::string_view bytes, std::size_t stride, std::size_t count, int components,
                          int componentType, bool normalized, const std::string& where, float* out) const {
  const std::size_t size = std::size_t(componentSize(componentType));
  const std::size_t element = size * std::size_t(components);
  if (stride == 0) stride = element;
  checkFits(bytes.size(), stride, element, count, where);
  if (componentType == kFloat) {  // most of a part's data: copied whole, then checked in one sweep
    if (stride == element) {
      std::memcpy(out, bytes.data(), count * element);
    } else {
      for (std::size_t i = 0; i < count; ++i) std::memcpy(out + i * std::size_t(components), bytes.data() + i * stride, element);
    }
    refuseNonFinite(reinterpret_cast<const char*>(out), count, components, where);
    return;
  }
  // Integers, which are always finite: one loop per type, with the conversion chosen outside it.
  // Normalized values are divided (not multiplied by a reciprocal) as the glTF spec writes it.
  auto convert = [&](auto sample, bool normalize, float divisor) {
    using Integer = decltype(sample);
    for (std::size_t i = 0; i < count; ++i) {
      const char* p = bytes.data() + i * stride;
      for (int c = 0; c < components; ++c) {
        Integer x;
        std::memcpy(&x, p + std::size_t(c) * sizeof(Integer), sizeof(Integer));
        out[i * std::size_t(components) + std::size_t(c)] = normalize ? std::max(float(x) / divisor, -1.0f) : float(x);
      }
    }
  };
  switch (componentType) {
    case kByte: return convert(std::int8_t(), normalized, 127.0f);
    case kUnsignedByte: return convert(std::uint8_t(), normalized, 255.0f);
    case kShort: return convert(std::int16_t(), normalized, 32767.0f);
    case kUnsignedShort: return convert(std::uint16_t(), normalized, 65535.0f);
    case kUnsignedInt: return convert(std::uint32_t(), false, 1.0f);
  }
}

GltfDocument::Layout GltfDocument::layoutOf(std::size_t index, std::initializer_list<const char*> allowedTypes,
                                            const std::string& usedBy) const {
  Layout l;
  l.where = at("accessors", index);
  const Json& a = element("accessors", index, usedBy);
  l.count = accessorCount(index, usedBy);
  const std::string type = stringMember(a, "type", l.where);
  if (std::none_of(allowedTypes.begin(), allowedTypes.end(), [&](const char* t) { return type == t; })) {
    std::string allowed;
    for (const char* t : allowedTypes) allowed += (allowed.empty() ? "" : " or ") + std::string(t);
    fail(l.where + " (" + usedBy + ") is of type '" + type + "', not " + allowed);
  }
  l.componentType = int(indexMember(a, "componentType", l.where, 0));
  if (componentSize(l.componentType) == 0)
    fail(l.where + ".componentType " + std::to_string(l.componentType) + " is not a glTF component type");
  if (l.componentType == kUnsignedInt)
    fail(l.where + " (" + usedBy + ") has unsigned int components, which vertex data may not use");
  auto normalizedIt = a.find("normalized");
  if (normalizedIt != a.end() && !normalizedIt->is_boolean()) fail(l.where + ".normalized must be true or false");
  l.normalized = normalizedIt != a.end() && normalizedIt->get<bool>();
  l.components = componentsOf(type);
  l.offset = indexMember(a, "byteOffset", l.where, 0);
  l.sparse = a.contains("sparse");
  l.hasView = a.contains("bufferView");
  if (l.hasView) l.view = indexMember(a, "bufferView", l.where, 0);
  return l;
}

std::vector<bool> GltfDocument::flags(std::size_t index, std::initializer_list<const char*> allowedTypes,
                                      const std::string& usedBy, std::size_t maxCount, bool (*test)(const float*)) {
  const Layout l = layoutOf(index, allowedTypes, usedBy);
  std::vector<bool> out(l.count);
  if (l.sparse || !l.hasView) {  // rare: decoded whole
    const DecodedFloats all = floats(index, allowedTypes, usedBy, maxCount);
    float value[16];  // MAT4 at most
    for (std::size_t i = 0; i < all.count; ++i) {
      all.copy(i * std::size_t(all.components), std::size_t(all.components), value);
      out[i] = test(value);
    }
    return out;
  }
  // Anchor layers are most of a part's bytes: streamed in chunks instead of decoded whole.
  const ViewBytes v = view(l.view, l.where);
  if (l.offset > v.bytes.size())
    fail(l.where + ".byteOffset " + std::to_string(l.offset) + " lies past its buffer view of " + std::to_string(v.bytes.size()) + " bytes");
  const std::size_t element = std::size_t(componentSize(l.componentType) * l.components);
  const std::size_t stride = v.stride ? v.stride : element;
  checkFits(v.bytes.size() - l.offset, stride, element, l.count, l.where);
  if (l.componentType != kFloat) {
    // Integers decode without fail, and an anchor layer is long runs of the same two colours: an
    // element with the bytes of the one before has its result (decoding these layers element by
    // element was a fifth of a check's instructions). The comparison has a fixed width per case.
    const char* first = v.bytes.data() + l.offset;
    auto stream = [&](auto width) {
      constexpr std::size_t fixed = decltype(width)::value;
      const std::size_t bytes = fixed ? fixed : element;
      float value[4];
      bool last = false;
      for (std::size_t i = 0; i < l.count; ++i) {
        const char* p = first + i * stride;
        if (i == 0 || std::memcmp(p, p - stride, bytes) != 0) {
          decode(std::string_view(p, element), 0, 1, l.components, l.componentType, l.normalized, l.where, value);
          last = test(value);
        }
        out[i] = last;
      }
    };
    switch (element) {
      case 3: stream(std::integral_constant<std::size_t, 3>()); break;
      case 4: stream(std::integral_constant<std::size_t, 4>()); break;
      case 6: stream(std::integral_constant<std::size_t, 6>()); break;
      case 8: stream(std::integral_constant<std::size_t, 8>()); break;
      default: stream(std::integral_constant<std::size_t, 0>());
    }
    return out;
  }
  constexpr std::size_t kChunk = 256;
  float values[kChunk * 4];
  for (std::size_t first = 0; first < l.count; first += kChunk) {
    const std::size_t n = std::min(kChunk, l.count - first);
    decode(v.bytes.substr(l.offset + first * stride), v.stride, n, l.components, l.componentType, l.normalized, l.where,
           values);
    for (std::size_t i = 0; i < n; ++i) out[first + i] = test(&values[i * std::size_t(l.components)]);
  }
  return out;
}

DecodedFloats GltfDocument::floats(std::size_t index, std::initializer_list<const char*> allowedTypes,
                                   const std::string& usedBy, std::size_t maxCount) {
  const Layout l = layoutOf(index, allowedTypes, usedBy);
  const Json& a = element("accessors", index, usedBy);
  const std::string& where = l.where;
  const std::size_t count = l.count;
  const int componentType = l.componentType, components = l.components;
  const bool normalized = l.normalized;
  DecodedFloats out;
  out.count = count;
  out.components = components;
  const std::size_t offset = l.offset;
  if (l.hasView) {
    const ViewBytes v = view(l.view, where);
    if (offset > v.bytes.size()) fail(where + ".byteOffset " + std::to_string(offset) + " lies past its buffer view of " + std::to_string(v.bytes.size()) + " bytes");
    // Checked before the allocation, which the view's real size therefore bounds.
    const std::size_t element = std::size_t(componentSize(componentType) * components);
    checkFits(v.bytes.size() - offset, v.stride ? v.stride : element, element, count, where);
    if (componentType == kFloat && (v.stride == 0 || v.stride == element) && !l.sparse) {
      out.inPlace_ = v.bytes.data() + offset;
      refuseNonFinite(out.inPlace_, count, components, where);
    } else {
      out.owned_.resize(count * std::size_t(components));
      decode(v.bytes.substr(offset), v.stride, count, components, componentType, normalized, where, out.owned_.data());
    }
  } else {
    if (count > maxCount) fail(where + " has count " + std::to_string(count) + ", more than the limit of " + std::to_string(maxCount));
    out.owned_.assign(count * std::size_t(components), 0.0f);
  }
  if (const Json* sparse = objectMember(a, "sparse", where)) {
    const std::string sw = where + ".sparse";
    const std::size_t n = indexMember(*sparse, "count", sw, 0);
    if (n == 0 || n > count) fail(sw + ".count must be from 1 to the accessor's count " + std::to_string(count));
    const Json* ind = objectMember(*sparse, "indices", sw);
    const Json* val = objectMember(*sparse, "values", sw);
    if (!ind || !val) fail(sw + " needs 'indices' and 'values'");
    const int indexType = int(indexMember(*ind, "componentType", sw + ".indices", 0));
    if (indexType != kUnsignedByte && indexType != kUnsignedShort && indexType != kUnsignedInt)
      fail(sw + ".indices.componentType must be an unsigned byte, short or int");
    const ViewBytes iv = view(indexMember(*ind, "bufferView", sw + ".indices", SIZE_MAX), sw + ".indices");
    const ViewBytes vv = view(indexMember(*val, "bufferView", sw + ".values", SIZE_MAX), sw + ".values");
    const std::size_t io = indexMember(*ind, "byteOffset", sw + ".indices", 0);
    const std::size_t vo = indexMember(*val, "byteOffset", sw + ".values", 0);
    if (io > iv.bytes.size() || vo > vv.bytes.size()) fail(sw + ": an offset lies past its buffer view");
    std::vector<float> indices(n), values(n * std::size_t(components));
    decode(iv.bytes.substr(io), 0, n, 1, indexType, false, sw + ".indices", indices.data());
    decode(vv.bytes.substr(vo), 0, n, components, componentType, normalized, sw + ".values", values.data());
    for (std::size_t i = 0; i < n; ++i) {
      const double target = indices[i];
      if (target >= double(count))
        fail(sw + ".indices[" + std::to_string(i) + "] is " + std::to_string(std::uint64_t(target)) +
             ", past the accessor's " + std::to_string(count) + " elements");
      std::copy_n(values.begin() + std::ptrdiff_t(i * std::size_t(components)), components,
                  out.owned_.begin() + std::ptrdiff_t(std::size_t(target) * std::size_t(components)));
    }
  }
  return out;
}

std::vector<std::uint32_t> GltfDocument::indices(std::size_t index, std::size_t vertexCount, const std::string& usedBy) {
  const std::string where = at("accessors", index);
  const Json& a = element("accessors", index, usedBy);
  const std::string type = stringMember(a, "type", where);
  if (type != "SCALAR") fail(where + " (indices of " + usedBy + ") is of type '" + type + "', not SCALAR");
  const int componentType = int(indexMember(a, "componentType", where, 0));
  if (componentType != kUnsignedByte && componentType != kUnsignedShort && componentType != kUnsignedInt)
    fail(where + " (indices of " + usedBy + ") must hold unsigned bytes, shorts or ints");
  if (a.contains("sparse")) fail(where + " (indices of " + usedBy + ") is sparse, which indices may not be");
  if (!a.contains("bufferView")) fail(where + " (indices of " + usedBy + ") has no buffer view");
  const std::size_t count = accessorCount(index, usedBy);
  const ViewBytes v = view(indexMember(a, "bufferView", where, 0), where);
  const std::size_t offset = indexMember(a, "byteOffset", where, 0);
  const std::size_t size = std::size_t(componentSize(componentType));
  if (offset > v.bytes.size() || count > (v.bytes.size() - offset) / size)
    fail(where + ": " + std::to_string(count) + " indices need more than the " +
         std::to_string(v.bytes.size() - std::min(offset, v.bytes.size())) + " bytes its buffer view holds");
  std::vector<std::uint32_t> out(count);
  const char* p = v.bytes.data() + offset;
  // One loop per index size, so that each compiles to a plain widening copy.
  auto widen = [&](auto narrow) {
    using Index = decltype(narrow);
    std::uint32_t largest = 0;
    for (std::size_t i = 0; i < count; ++i) {
      Index x;
      std::memcpy(&x, p + i * sizeof(Index), sizeof(Index));
      out[i] = x;
      largest = std::max<std::uint32_t>(largest, x);
    }
    return largest;
  };
  const std::uint32_t largest = size == 1 ? widen(std::uint8_t()) : size == 2 ? widen(std::uint16_t()) : widen(std::uint32_t());
  if (largest >= vertexCount)
    for (std::size_t i = 0; i < count; ++i)
      if (out[i] >= vertexCount)
        fail(where + ": index " + std::to_string(out[i]) + " at position " + std::to_string(i) + " is out of range (" +
             usedBy + " has " + std::to_string(vertexCount) + " vertices)");
  return out;
}

}  // namespace mcl::engine::gltf_detail

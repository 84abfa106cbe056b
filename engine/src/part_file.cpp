#include "mcl/engine/part_file.h"

#include <algorithm>
#include <cctype>

#include "mcl/engine/gltf.h"
#include "mcl/engine/model_provider.h"

namespace mcl::engine {
namespace {

bool endsWithNoCase(const std::string& s, const char* suffix) {
  const std::size_t n = std::char_traits<char>::length(suffix);
  if (s.size() < n) return false;
  return std::equal(s.end() - std::ptrdiff_t(n), s.end(), suffix,
                    [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == b; });
}

}  // namespace

PartFormat partFormatOf(const std::string& path) {
  return endsWithNoCase(path, ".glb") || endsWithNoCase(path, ".gltf") ? PartFormat::Gltf : PartFormat::Collada;
}

const char* partFormatName(PartFormat format) { return format == PartFormat::Gltf ? "glTF" : "COLLADA"; }

std::vector<std::string> partFileCandidates(const std::string& extensionless) {
  return {extensionless + ".glb", extensionless + ".gltf", extensionless + ".dae"};
}

std::shared_ptr<Part> loadPartFile(const std::string& path, LoadError& error, const LoadLimits& limits,
                                   PartDetail detail) {
  return partFormatOf(path) == PartFormat::Gltf ? loadGltfFile(path, error, limits, detail)
                                                : loadColladaFile(path, error, limits, detail);
}

std::shared_ptr<Part> loadPartBytes(std::string_view bytes, const std::string& path, LoadError& error,
                                    const LoadLimits& limits, PartDetail detail) {
  return partFormatOf(path) == PartFormat::Gltf ? loadGltfBytes(bytes, path, error, limits, detail)
                                                : loadColladaText(bytes, path, error, limits, detail);
}

std::shared_ptr<ModelInfo> describePartFile(const std::string& path, LoadError& error, const LoadLimits& limits) {
  return partFormatOf(path) == PartFormat::Gltf ? describeGltfFile(path, error, limits)
                                                : describeColladaFile(path, error, limits);
}

}  // namespace mcl::engine

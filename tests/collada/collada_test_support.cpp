#include "collada_test_support.h"

#include <array>
#include <filesystem>

#include <catch2/catch.hpp>

namespace collada_test {

std::string fixture(const std::string& name) { return std::string(MCL_SOURCE_DIR) + "/tests/collada/fixtures/" + name; }
std::string corpus(const std::string& relative) { return std::string(MCL_SHARED_CORPUS) + "/" + relative; }
bool corpusAvailable() { return std::filesystem::is_directory(MCL_SHARED_CORPUS); }

std::shared_ptr<mcl::engine::Part> load(const std::string& path) {
  mcl::engine::LoadError error;
  auto part = mcl::engine::loadColladaFile(path, error);
  INFO(error.format());
  REQUIRE(part);
  return part;
}

mcl::engine::LoadError loadError(const std::string& text) {
  mcl::engine::LoadError error;
  auto part = mcl::engine::loadColladaText(text, "bad.dae", error);
  INFO(text);
  REQUIRE_FALSE(part);
  // The metadata path (mcl-check's) refuses it with the very same error.
  mcl::engine::LoadError metadataError;
  REQUIRE_FALSE(mcl::engine::describeColladaText(text, "bad.dae", metadataError));
  CHECK(metadataError.message == error.message);
  CHECK(metadataError.line == error.line);
  CHECK(metadataError.column == error.column);
  return error;
}

std::string document(const std::string& body, const std::string& asset) {
  return "<?xml version=\"1.0\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
         "<asset>" + asset + "</asset>\n" + body + "\n</COLLADA>\n";
}

std::vector<std::array<glm::vec3, 3>> triangles(const mcl::engine::Part& part, const std::vector<float>& weights) {
  std::vector<glm::vec3> positions;
  part.morphedPositions(weights, positions);
  std::vector<std::array<glm::vec3, 3>> out;
  for (std::size_t i = 0; i + 2 < part.indices.size(); i += 3)
    out.push_back({positions[part.indices[i]], positions[part.indices[i + 1]], positions[part.indices[i + 2]]});
  return out;
}

double surfaceArea(const mcl::engine::Part& part, const std::vector<float>& weights) {
  double area = 0;
  for (const auto& t : triangles(part, weights)) area += 0.5 * glm::length(glm::cross(t[1] - t[0], t[2] - t[0]));
  return area;
}

}  // namespace collada_test

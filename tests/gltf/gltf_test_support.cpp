#include "gltf_test_support.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstring>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

namespace gltf_test {

std::string synthetic(const std::string& name) { return std::string(MCL_SOURCE_DIR) + "/tests/gltf/synthetic/" + name; }
std::string expected(const std::string& name) { return std::string(MCL_SOURCE_DIR) + "/tests/gltf/expected/" + name; }
std::string fixtures() { return std::string(MCL_SOURCE_DIR) + "/tests/gltf/fixtures"; }
std::string corpus(const std::string& relative) {
  return std::string(MCL_SHARED_CORPUS) + "/assimp-gltf2/" + relative;
}
bool corpusAvailable() { return std::filesystem::is_directory(std::string(MCL_SHARED_CORPUS) + "/assimp-gltf2"); }

std::shared_ptr<mcl::engine::Part> load(const std::string& path, const mcl::engine::LoadLimits& limits) {
  mcl::engine::LoadError error;
  auto part = mcl::engine::loadGltfFile(path, error, limits);
  INFO(path << ": " << error.format());
  REQUIRE(part);
  return part;
}

std::vector<Triangle> triangles(const mcl::engine::Part& part, const std::vector<float>& weights) {
  std::vector<glm::vec3> positions;
  part.morphedPositions(weights, positions);
  std::vector<Triangle> out;
  for (std::size_t i = 0; i + 2 < part.indices.size(); i += 3)
    out.push_back({positions.at(part.indices[i]), positions.at(part.indices[i + 1]), positions.at(part.indices[i + 2])});
  return out;
}

glm::vec3 faceNormal(const Triangle& t) { return glm::cross(t[1] - t[0], t[2] - t[0]); }

bool near(const glm::vec3& a, const glm::vec3& b, float eps) { return glm::all(glm::lessThanEqual(glm::abs(a - b), glm::vec3(eps))); }
bool near(const glm::vec4& a, const glm::vec4& b, float eps) { return glm::all(glm::lessThanEqual(glm::abs(a - b), glm::vec4(eps))); }

bool sameTriangles(const std::vector<Triangle>& got, const std::vector<Triangle>& want, float eps) {
  if (got.size() != want.size()) return false;
  std::vector<bool> used(got.size(), false);
  for (const auto& w : want) {
    bool found = false;
    for (std::size_t g = 0; g < got.size() && !found; ++g) {
      if (used[g]) continue;
      for (int r = 0; r < 3 && !found; ++r)
        if (near(got[g][r], w[0], eps) && near(got[g][(r + 1) % 3], w[1], eps) && near(got[g][(r + 2) % 3], w[2], eps))
          found = used[g] = true;
    }
    if (!found) return false;
  }
  return true;
}

std::string describe(const std::vector<Triangle>& triangles) {
  std::ostringstream out;
  for (const auto& t : triangles) {
    out << "  ";
    for (const auto& p : t) out << "(" << p.x << "," << p.y << "," << p.z << ") ";
    out << "\n";
  }
  return out.str();
}

long vertexAt(const mcl::engine::Part& part, const glm::vec3& position, float eps) {
  long found = -1;
  for (std::size_t v = 0; v < part.positions.size(); ++v) {
    if (!near(part.positions[v], position, eps)) continue;
    if (found < 0) found = long(v);
  }
  return found;
}

std::vector<float> weightsFor(const mcl::engine::Part& part, const std::vector<std::pair<std::string, float>>& named) {
  std::vector<float> weights(part.shapeKeys.size(), 0.0f);
  for (const auto& [name, value] : named) {
    std::size_t k = 0;
    while (k < part.shapeKeys.size() && part.shapeKeys[k].name != name) ++k;
    INFO("shape key " << name);
    REQUIRE(k < part.shapeKeys.size());
    weights[k] = value;
  }
  return weights;
}

namespace {

void put32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out += char((v >> (8 * i)) & 0xff);
}

template <typename T>
void append(std::string& bin, const T& value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  bin.append(bytes, sizeof(T));
}

}  // namespace

std::string glb(const std::string& jsonText, const std::string& bin) {
  std::string json = jsonText;
  while (json.size() % 4) json += ' ';
  std::string binary = bin;
  while (binary.size() % 4) binary += '\0';
  std::string out;
  const std::size_t total = 12 + 8 + json.size() + (bin.empty() ? 0 : 8 + binary.size());
  put32(out, 0x46546C67);  // "glTF"
  put32(out, 2);
  put32(out, std::uint32_t(total));
  put32(out, std::uint32_t(json.size()));
  put32(out, 0x4E4F534A);  // "JSON"
  out += json;
  if (!bin.empty()) {
    put32(out, std::uint32_t(binary.size()));
    put32(out, 0x004E4942);  // "BIN\0"
    out += binary;
  }
  return out;
}

std::string glb(const Json& document, const std::string& bin) { return glb(document.dump(), bin); }

SmallPart smallPart() {
  SmallPart p;
  const float positions[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (const auto& v : positions)
    for (float c : v) append(p.bin, c);  // 0–47
  for (int i = 0; i < 4; ++i) {          // 48–95
    append(p.bin, 0.0f);
    append(p.bin, 0.0f);
    append(p.bin, 1.0f);
  }
  for (std::uint16_t i : {0, 1, 2, 0, 2, 3}) append(p.bin, i);  // 96–107
  const float lift[4][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 1}, {0, 0, 0}};
  for (const auto& v : lift)
    for (float c : v) append(p.bin, c);  // 108–155
  p.document = Json::parse(R"({
    "asset": {"version": "2.0"},
    "scene": 0,
    "scenes": [{"nodes": [0, 1]}],
    "nodes": [{"mesh": 0, "name": "square"}, {"name": "hook", "translation": [0, 2, 0]}],
    "meshes": [{"name": "square", "weights": [0.0], "extras": {"targetNames": ["Lift"]},
                "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "mode": 4,
                                "targets": [{"POSITION": 3}]}]}],
    "accessors": [
      {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
      {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
      {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"},
      {"bufferView": 3, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [0, 0, 1]}],
    "bufferViews": [
      {"buffer": 0, "byteOffset": 0, "byteLength": 48, "target": 34962},
      {"buffer": 0, "byteOffset": 48, "byteLength": 48, "target": 34962},
      {"buffer": 0, "byteOffset": 96, "byteLength": 12, "target": 34963},
      {"buffer": 0, "byteOffset": 108, "byteLength": 48}],
    "buffers": [{"byteLength": 156}]
  })");
  REQUIRE(p.bin.size() == 156);
  return p;
}

SmallPart grid(int n) {
  SmallPart p;
  const int side = n + 1;
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      append(p.bin, float(x));
      append(p.bin, float(y));
      append(p.bin, 0.0f);
    }
  const std::size_t positionBytes = p.bin.size();
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const std::uint32_t a = std::uint32_t(y * side + x), b = a + 1, c = a + std::uint32_t(side) + 1,
                          d = a + std::uint32_t(side);
      for (std::uint32_t i : {a, b, c, a, c, d}) append(p.bin, i);
    }
  const std::size_t indexBytes = p.bin.size() - positionBytes;
  for (int i = 0; i < side * side; ++i) {
    append(p.bin, 0.0f);
    append(p.bin, 0.0f);
    append(p.bin, 0.5f);
  }
  const std::size_t count = std::size_t(side) * std::size_t(side);
  p.document = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", Json::array({{{"nodes", {0}}}})},
      {"nodes", Json::array({{{"mesh", 0}}})},
      {"meshes", Json::array({{{"extras", {{"targetNames", {"Raise"}}}},
                               {"primitives", Json::array({{{"attributes", {{"POSITION", 0}}},
                                                            {"indices", 1},
                                                            {"targets", Json::array({{{"POSITION", 2}}})}}})}}})},
      {"accessors", Json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", count}, {"type", "VEC3"},
                                  {"min", {0, 0, 0}}, {"max", {n, n, 0}}},
                                 {{"bufferView", 1}, {"componentType", 5125}, {"count", 6 * n * n}, {"type", "SCALAR"}},
                                 {{"bufferView", 2}, {"componentType", 5126}, {"count", count}, {"type", "VEC3"},
                                  {"min", {0, 0, 0.5}}, {"max", {0, 0, 0.5}}}})},
      {"bufferViews", Json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", positionBytes}},
                                   {{"buffer", 0}, {"byteOffset", positionBytes}, {"byteLength", indexBytes}},
                                   {{"buffer", 0}, {"byteOffset", positionBytes + indexBytes},
                                    {"byteLength", positionBytes}}})},
      {"buffers", Json::array({{{"byteLength", p.bin.size()}}})}};
  return p;
}

std::shared_ptr<mcl::engine::Part> loadBytes(const std::string& bytes, mcl::engine::LoadError& error,
                                             const std::string& path, const mcl::engine::LoadLimits& limits) {
  error = {};
  return mcl::engine::loadGltfBytes(bytes, path, error, limits);
}

ScratchDir::ScratchDir() {
  static std::atomic<int> counter{0};
  path_ = std::filesystem::temp_directory_path() /
          ("mcl-gltf-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string ScratchDir::write(const std::string& relative, const std::string& bytes) const {
  const auto file = path_ / relative;
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << bytes;
  return file.string();
}

bool mentionsAny(const std::string& text, const std::vector<std::string>& words) {
  auto lower = [](std::string s) {
    for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  const std::string haystack = lower(text);
  return std::any_of(words.begin(), words.end(),
                     [&](const std::string& w) { return haystack.find(lower(w)) != std::string::npos; });
}

}  // namespace gltf_test

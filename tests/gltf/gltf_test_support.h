// Helpers shared by the glTF reader tests: fixture paths, loading that fails the test with the
// loader's message, geometry comparisons that do not depend on vertex order, a .glb writer for
// documents built in the test, and scratch folders for files beside a part.
#pragma once
#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "mcl/engine/gltf.h"

namespace gltf_test {

using Json = nlohmann::json;
using Triangle = std::array<glm::vec3, 3>;

std::string synthetic(const std::string& name);   // tests/gltf/synthetic/<name>
std::string expected(const std::string& name);    // tests/gltf/expected/<name>
std::string fixtures();                            // tests/gltf/fixtures
std::string corpus(const std::string& relative);  // the shared corpus's assimp-gltf2/<relative>
bool corpusAvailable();

// Loads or fails the current test with the load error.
std::shared_ptr<mcl::engine::Part> load(const std::string& path, const mcl::engine::LoadLimits& limits = {});

// Triangles as corner positions after `weights`, in the part's winding.
std::vector<Triangle> triangles(const mcl::engine::Part& part, const std::vector<float>& weights = {});
glm::vec3 faceNormal(const Triangle& t);  // unnormalised, by the winding
// True when `got` holds exactly the triangles of `want` (each with the same winding: any
// rotation of its corners), whatever their order; corners within `eps`.
bool sameTriangles(const std::vector<Triangle>& got, const std::vector<Triangle>& want, float eps = 1e-5f);
std::string describe(const std::vector<Triangle>& triangles);

bool near(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f);
bool near(const glm::vec4& a, const glm::vec4& b, float eps = 1e-5f);
// Index of the first render vertex at `position` (weights 0); -1 when none.
long vertexAt(const mcl::engine::Part& part, const glm::vec3& position, float eps = 1e-5f);
// Weights parallel to part.shapeKeys from name → value (keys the part lacks fail the test).
std::vector<float> weightsFor(const mcl::engine::Part& part, const std::vector<std::pair<std::string, float>>& named);

// A binary glTF file: the 12-byte header, the JSON chunk (padded with spaces) and, unless
// `bin` is empty, the BIN chunk (padded with zeros).
std::string glb(const Json& document, const std::string& bin);
std::string glb(const std::string& jsonText, const std::string& bin);

// A small valid part as a document and its buffer: the unit square in z = 0 (4 positions,
// NORMAL, two triangles by 16-bit indices) with one morph target "Lift" moving vertex 2 by
// (0,0,1), and a static anchor node "hook" at (0,2,0). Buffer layout (bytes):
// positions 0–47, normals 48–95, indices 96–107 (+2 padding), target 108… (see the .cpp).
struct SmallPart {
  Json document;
  std::string bin;
  std::string glbBytes() const { return glb(document, bin); }
};
SmallPart smallPart();
// A grid of n × n quads in z = 0 (2n² triangles, (n+1)² positions) with one morph target.
SmallPart grid(int n);

// Loads `bytes` held in memory; returns the part (may be null) and fills `error`.
std::shared_ptr<mcl::engine::Part> loadBytes(const std::string& bytes, mcl::engine::LoadError& error,
                                             const std::string& path = "mem/part.glb",
                                             const mcl::engine::LoadLimits& limits = {});

// A fresh folder under the system's temporary folder, removed with everything in it.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string write(const std::string& relative, const std::string& bytes) const;  // returns the path

 private:
  std::filesystem::path path_;
};

// Case-insensitive: does `text` contain any of `words`?
bool mentionsAny(const std::string& text, const std::vector<std::string>& words);

}  // namespace gltf_test

// Loads a fixture rule file the way mcl-gen does (analysis with the part cache, then compile)
// and generates scenes from it.
#pragma once
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "mcl/engine/generator.h"
#include "mcl/engine/model_provider.h"

namespace mcl::test {

struct LoadedProgram {
  std::unique_ptr<engine::PartCache> parts = std::make_unique<engine::PartCache>();
  std::unique_ptr<Program> program;
  std::shared_ptr<const engine::CompiledProgram> compiled;
  std::vector<Diagnostic> diagnostics;  // the analysis's errors and compile errors
};

inline std::string fixturePath(const std::string& name) {
  return std::string(MCL_SOURCE_DIR) + "/tests/generator/fixtures/" + name;
}

// The rule file at `path`, analysed and compiled.
inline LoadedProgram loadProgram(const std::string& path) {
  LoadedProgram loaded;
  FileSystemLoader loader;
  AnalysisOptions options;
  options.models = loaded.parts.get();
  loaded.program = analyze(path, loader, options);
  for (const auto& d : loaded.program->diagnostics)
    if (d.severity == Severity::Error) loaded.diagnostics.push_back(d);
  loaded.compiled =
      engine::CompiledProgram::compile(*loaded.program, engine::partSource(*loaded.parts), loaded.diagnostics);
  return loaded;
}

inline LoadedProgram loadFixture(const std::string& name) { return loadProgram(fixturePath(name)); }

inline std::string describe(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics) out += d.code + ": " + d.message + "\n";
  return out;
}

// Generates or fails the test with the errors.
inline engine::Scene generateOrFail(const LoadedProgram& loaded, const engine::GenerationRequest& request = {}) {
  engine::Scene scene;
  std::vector<Diagnostic> errors;
  engine::Generator generator(loaded.compiled);
  const bool ok = generator.generate(request, scene, errors);
  INFO(describe(errors));
  REQUIRE(ok);
  return scene;
}

// The first container node of rule `name` (index), or fails.
inline std::uint32_t nodeOf(const engine::Scene& scene, const std::string& name, int occurrence = 0) {
  for (std::uint32_t i = 0; i < scene.nodes.size(); ++i)
    if (scene.nodes[i].name == name && occurrence-- == 0) return i;
  FAIL("no container of rule " << name);
  return 0;
}

inline engine::GenerationRequest withValue(const std::string& name, double value) {
  engine::GenerationRequest request;
  request.values.push_back({name, value});
  return request;
}

inline void requireCompiled(const mcl::test::LoadedProgram& loaded) {
  INFO(describe(loaded.diagnostics));
  REQUIRE(loaded.compiled);
}

inline const engine::SceneMesh& meshNamed(const engine::Scene& scene, const std::string& name, int occurrence = 0) {
  for (const auto& mesh : scene.meshes)
    if (mesh.name == name && occurrence-- == 0) return mesh;
  FAIL("no mesh " << name);
  return scene.meshes.front();
}

inline glm::vec3 worldPosition(const engine::Scene& scene, const engine::SceneMesh& mesh, std::size_t vertex) {
  return scene.nodes[mesh.node].origin + mesh.positions[vertex];
}

inline float maxZ(const engine::Scene& scene, const engine::SceneMesh& mesh) {
  float z = -1e9f;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) z = std::max(z, worldPosition(scene, mesh, v).z);
  return z;
}


}  // namespace mcl::test

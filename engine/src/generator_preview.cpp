// What a generation leaves for people to read: the rule chain of a container (for messages), and
// the preview's .glb with where each of its nodes came from (the editor's picking).
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "mcl/engine/export.h"
#include "mcl/engine/generator.h"

namespace mcl::engine {

std::string ruleChain(const Scene& scene, std::uint32_t node) {
  std::vector<const std::string*> names;
  for (std::uint32_t n = node; n < scene.nodes.size(); n = scene.nodes[n].parent) names.push_back(&scene.nodes[n].name);
  std::reverse(names.begin(), names.end());
  // Runs of one rule (deep recursion) are written once with a count: "Car → Segment ×63".
  std::string out;
  for (std::size_t i = 0; i < names.size();) {
    std::size_t run = 1;
    while (i + run < names.size() && *names[i + run] == *names[i]) ++run;
    if (!out.empty()) out += " \xE2\x86\x92 ";
    out += *names[i];
    if (run > 1) out += " \xC3\x97" + std::to_string(run);
    i += run;
  }
  return out;
}

PreviewResult generatePreview(const CompiledProgram& program, const GenerationRequest& request) {
  PreviewResult result;
  Scene scene;
  Generator generator(std::shared_ptr<const CompiledProgram>(&program, [](const CompiledProgram*) {}));
  if (!generator.generate(request, scene, result.errors)) return result;
  ExportOptions options;
  options.generator = "mcl preview";
  writeGlb(scene, options, result.glb);
  for (std::uint32_t n = 0; n < scene.nodes.size(); ++n) {
    const SceneNode& node = scene.nodes[n];
    PreviewNode out;
    out.node = n;
    out.name = node.name;
    out.rule = node.name;
    out.call = node.callLocation;
    out.ruleRange = node.ruleLocation;
    out.depth = node.parent == kNoNode ? 0 : result.nodes[node.parent].depth + 1;
    out.boxMin = node.boxMin;
    out.boxMax = node.boxMax;
    result.nodes.push_back(std::move(out));
  }
  for (std::uint32_t m = 0; m < scene.meshes.size(); ++m) {
    const SceneMesh& mesh = scene.meshes[m];
    PreviewNode out;
    out.node = static_cast<std::uint32_t>(scene.nodes.size()) + m;
    out.isPart = true;
    out.name = mesh.name;
    out.rule = scene.nodes[mesh.node].name;
    out.call = mesh.callLocation;
    out.ruleRange = scene.nodes[mesh.node].ruleLocation;
    out.depth = result.nodes[mesh.node].depth + 1;
    result.nodes.push_back(std::move(out));
  }
  return result;
}

}  // namespace mcl::engine

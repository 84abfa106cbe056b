// Generates one vehicle through the installed C++ libraries (MCL::engine) and prints what it is.
#include <cstdio>
#include <string>
#include <vector>

#include "mcl/engine/export.h"
#include "mcl/engine/generator.h"
#include "mcl/engine/model_provider.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  mcl::engine::PartCache parts(mcl::engine::LoadLimits{}, mcl::engine::PartCache::Describe::WholePart);
  mcl::FileSystemLoader loader;
  mcl::AnalysisOptions options;
  options.models = &parts;
  const auto program = mcl::analyze(mcl::normalizePath(argv[1]), loader, options);
  std::vector<mcl::Diagnostic> errors;
  const auto compiled = mcl::engine::CompiledProgram::compile(*program, mcl::engine::partSource(parts), errors);
  if (!compiled) return 1;
  mcl::engine::Generator generator(compiled);
  mcl::engine::GenerationRequest request;
  request.seed = 5;
  request.randomize = true;
  mcl::engine::Scene scene;
  if (!generator.generate(request, scene, errors)) return 1;
  std::string glb;
  mcl::engine::writeGlb(scene, {}, glb);
  std::printf("seed 5: %zu parts, %zu triangles, %zu bytes of .glb\n", scene.meshes.size(), scene.triangleCount(),
              glb.size());
  return 0;
}

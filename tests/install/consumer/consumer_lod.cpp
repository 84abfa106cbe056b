// Levels of detail and EXT_meshopt_compression through the installed MCL::engine_meshopt: the
// example vehicle with two simplified levels, compressed.
#include <cstdio>

#include "mcl/engine/export.h"
#include "mcl/engine/generator.h"
#include "mcl/engine/lod_builder.h"
#include "mcl/engine/meshopt_compression.h"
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
  mcl::engine::Scene scene;
  if (!generator.generate({}, scene, errors)) return 1;
  mcl::engine::LodSettings settings;
  settings.ratios = {0.5f, 0.25f};
  mcl::engine::LevelsOfDetail levels;
  mcl::engine::LodBuilder(settings, compiled).build(scene, levels);
  mcl::engine::ExportOptions exportOptions;
  exportOptions.levelsOfDetail = &levels;
  std::string glb, error;
  mcl::engine::writeGlb(scene, exportOptions, glb);
  const std::size_t plainBytes = glb.size();
  if (!mcl::engine::compressGlbWithMeshopt(glb, error)) return 1;
  std::printf("LOD 0/1/2: %zu/%zu/%zu triangles, %zu bytes compressed to %zu\n", scene.triangleCount(),
              levels.levels[0].triangleCount(), levels.levels[1].triangleCount(), plainBytes, glb.size());
  return levels.levels[1].triangleCount() < scene.triangleCount() ? 0 : 1;
}

// One vehicle through the installed C++ libraries (MCL::engine), for the consumer programs.
#pragma once
#include <string>
#include <vector>

#include "mcl/engine/export.h"
#include "mcl/engine/generator.h"
#include "mcl/engine/model_provider.h"

struct CppVehicle {
  bool generated = false;
  std::size_t parts = 0, triangles = 0;
  std::string glb;
};

// Seed 5 with randomized attributes, as the C consumer asks for it.
inline CppVehicle generateThroughCpp(const char* path) {
  CppVehicle vehicle;
  mcl::engine::PartCache parts(mcl::engine::LoadLimits{}, mcl::engine::PartCache::Describe::WholePart);
  mcl::FileSystemLoader loader;
  mcl::AnalysisOptions options;
  options.models = &parts;
  const auto program = mcl::analyze(mcl::normalizePath(path), loader, options);
  std::vector<mcl::Diagnostic> errors;
  const auto compiled = mcl::engine::CompiledProgram::compile(*program, mcl::engine::partSource(parts), errors);
  if (!compiled) return vehicle;
  mcl::engine::Generator generator(compiled);
  mcl::engine::GenerationRequest request;
  request.seed = 5;
  request.randomize = true;
  mcl::engine::Scene scene;
  if (!generator.generate(request, scene, errors)) return vehicle;
  mcl::engine::writeGlb(scene, {}, vehicle.glb);
  vehicle.generated = true;
  vehicle.parts = scene.meshes.size();
  vehicle.triangles = scene.triangleCount();
  return vehicle;
}

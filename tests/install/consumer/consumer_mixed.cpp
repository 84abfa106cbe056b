// The C++ libraries and the C API in one program (docs/embedding.md, "C and C++ in one
// program"): both generate the same vehicle, byte for byte, and the program exits cleanly.
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "mcl/engine/export.h"
#include "mcl/engine/generator.h"
#include "mcl/engine/model_provider.h"
#include "mcl/mcl.h"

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

  mcl_program* embedded = nullptr;
  if (mcl_program_load_file(argv[1], nullptr, &embedded) != MCL_OK) return 1;
  mcl_result* result = nullptr;
  const bool generated = mcl_program_generate(embedded, 5, MCL_GENERATE_RANDOMIZE, &result) == MCL_OK;
  const uint8_t* bytes = nullptr;
  std::size_t size = 0;
  if (generated) mcl_result_glb(result, &bytes, &size);
  const bool same = generated && size == glb.size() && std::memcmp(bytes, glb.data(), size) == 0;
  mcl_result_free(result);
  mcl_program_free(embedded);
  if (!same) {
    std::fprintf(stderr, "the C API and the C++ libraries disagree\n");
    return 1;
  }
  return 0;
}

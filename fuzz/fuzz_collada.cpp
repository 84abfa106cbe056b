// libFuzzer target: the COLLADA loader on a document held in memory, then the metadata the
// front end reads from it. Limits are lowered so that a single input cannot take the run's
// memory; the loader must refuse bigger inputs with a LoadError, not crash.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "mcl/engine/collada.h"
#include "mcl/engine/model_provider.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  mcl::engine::LoadLimits limits;
  limits.maxTriangles = 1'000'000;
  limits.maxPolygonCorners = 10'000;
  mcl::engine::LoadError error;
  auto part = mcl::engine::loadColladaText(text, "fuzz.dae", error, limits);
  if (!part) {
    if (error.message.empty()) {
      std::fprintf(stderr, "invariant broken: a refused document without a message\n");
      std::abort();
    }
    return 0;
  }
  mcl::ModelInfo info = mcl::engine::describePart(*part);
  (void)info;
  return 0;
}

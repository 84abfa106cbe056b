// libFuzzer target: the COLLADA loader on a document held in memory, then the metadata the
// front end reads from it, against the metadata-only path. Limits are lowered so that a single input cannot take the run's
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
  mcl::engine::LoadError error, metadataError;
  auto part = mcl::engine::loadColladaText(text, "fuzz.dae", error, limits);
  // The metadata path (what mcl-check reads) must refuse exactly what the full loader refuses,
  // with the same error, and otherwise describe the part identically.
  auto metadata = mcl::engine::describeColladaText(text, "fuzz.dae", metadataError, limits);
  auto broken = [](const char* what) {
    std::fprintf(stderr, "invariant broken: %s\n", what);
    std::abort();
  };
  if (!part) {
    if (error.message.empty()) broken("a refused document without a message");
    if (metadata || metadataError.message != error.message || metadataError.line != error.line ||
        metadataError.column != error.column)
      broken("the metadata path and the full loader disagree on a refused document");
    return 0;
  }
  if (!metadata) broken("the metadata path refuses a document the full loader reads");
  const mcl::ModelInfo info = mcl::engine::describePart(*part);
  bool same = info.shapeKeys == metadata->shapeKeys && info.vertexCount == metadata->vertexCount &&
              info.triangleCount == metadata->triangleCount && info.boundsMin == metadata->boundsMin &&
              info.boundsMax == metadata->boundsMax && info.anchors.size() == metadata->anchors.size();
  for (std::size_t a = 0; same && a < info.anchors.size(); ++a)
    same = info.anchors[a].name == metadata->anchors[a].name &&
           info.anchors[a].fromColorSet == metadata->anchors[a].fromColorSet &&
           info.anchors[a].position == metadata->anchors[a].position &&
           info.anchors[a].keysMovingRegion == metadata->anchors[a].keysMovingRegion;
  if (!same) broken("the metadata path and the full loader describe a part differently");
  return 0;
}

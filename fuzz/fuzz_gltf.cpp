// libFuzzer target: the glTF part reader on a .glb or .gltf held in memory, then the metadata
// the front end reads from the part. Limits are lowered so that a single input cannot take the
// run's memory; the reader must refuse bigger inputs with a LoadError, not crash. The part's
// path names a folder that does not exist, so an input's external buffers are never found and
// the run does not depend on files beside it.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "mcl/engine/gltf.h"
#include "mcl/engine/model_provider.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  mcl::engine::LoadLimits limits;
  limits.maxTriangles = 1'000'000;
  limits.maxPositions = 1'000'000;
  limits.maxNodeVisits = 100'000;
  mcl::engine::LoadError error;
  auto part = mcl::engine::loadGltfBytes(bytes, "no-such-fuzz-folder/fuzz.glb", error, limits);
  auto broken = [](const char* what) {
    std::fprintf(stderr, "invariant broken: %s\n", what);
    std::abort();
  };
  if (!part) {
    if (error.message.empty()) broken("a refused input without a message");
    if (error.notFound) broken("notFound for a part held in memory");
    return 0;
  }
  // What a loaded part promises the generator.
  const std::size_t n = part->positions.size();
  if (part->indices.size() % 3 != 0) broken("indices are not whole triangles");
  for (auto i : part->indices)
    if (i >= n) broken("an index past the render vertices");
  if (part->normals.size() != n || part->colors.size() != n) broken("per-vertex arrays of different lengths");
  if (!part->texcoords.empty() && part->texcoords.size() != n) broken("texcoords of a different length");
  for (const auto& p : part->positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) broken("a position that is not finite");
  for (const auto& key : part->shapeKeys) {
    if (key.positionDeltas.size() != n) broken("shape-key deltas not parallel to the positions");
    for (const auto& d : key.positionDeltas)
      if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z)) broken("a delta that is not finite");
  }
  for (const auto& anchor : part->colorAnchors)
    for (auto v : anchor.vertices)
      if (v >= n) broken("an anchor vertex past the render vertices");
  const mcl::ModelInfo info = mcl::engine::describePart(*part);
  if (info.triangleCount != part->triangleCount()) broken("describePart counts other triangles");
  return 0;
}

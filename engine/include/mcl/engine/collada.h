// COLLADA 1.4/1.5 part loader: reads one .dae file into a Part (all of its geometry, in Y-up
// metres), with shape keys from <morph> controllers and anchors from colour sets and empty nodes.
// Never throws and never crashes on bad input: a file that cannot be used gives a LoadError that
// says what is wrong and where (the front end reports it as MCL011).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "mcl/engine/part.h"
#include "mcl/lang/model_info.h"

namespace mcl::engine {

struct LoadError {
  std::string path;      // the file as given to the loader
  std::string message;   // what is wrong, e.g. "<p> index 12 is out of range (source has 8 positions)"
  std::uint32_t line = 0;    // 1-based; 0 when the error concerns the whole file
  std::uint32_t column = 0;  // 1-based; 0 when unknown
  bool notFound = false;     // the file does not exist (MCL010 rather than MCL011)
  bool refused = false;      // the part names a file outside the folders it may read (MCL019)

  // "path:line:col", the line and column left off when unknown.
  std::string location() const;
  // "path:line:col: message".
  std::string format() const;
};

struct LoadLimits {
  std::size_t maxFileBytes = 512u << 20;      // larger files are refused before reading
  std::size_t maxTriangles = 20'000'000;      // after triangulation, over the whole part
  std::size_t maxPositions = 20'000'000;      // over all instances
  // positions × shape keys, over all morphs. Each value costs about 24 bytes while loading, so
  // this caps a part's morph data near 48 MiB; the largest shipped or corpus part has 8 060.
  std::size_t maxShapeKeyValues = 2'000'000;
  std::size_t maxPolygonCorners = 100'000;    // one <polygons>/<polylist> face
  int maxNodeDepth = 256;                     // node nesting including instance_node
  std::size_t maxNodeVisits = 1'000'000;      // nodes reached through the scene (instance_node fan-out)
};

// Loads `path`. On failure returns nullptr and fills `error`.
std::shared_ptr<Part> loadColladaFile(const std::string& path, LoadError& error,
                                      const LoadLimits& limits = {}, PartDetail detail = PartDetail::Full);

// Loads a document held in memory; `path` is only used in messages and as Part::path.
std::shared_ptr<Part> loadColladaText(std::string_view text, const std::string& path, LoadError& error,
                                      const LoadLimits& limits = {}, PartDetail detail = PartDetail::Full);

// What the front end needs of the part (ModelInfo: shape keys, anchors and the keys that move
// them, counts, bounds), equal to describePart(*loadColladaFile(path)) but without building the
// Part: the same parse, the same checks and the same LoadError for a broken file, minus the
// per-vertex arrays, shape-key deltas per render vertex and shape-key normals.
std::shared_ptr<ModelInfo> describeColladaFile(const std::string& path, LoadError& error,
                                               const LoadLimits& limits = {});
std::shared_ptr<ModelInfo> describeColladaText(std::string_view text, const std::string& path, LoadError& error,
                                               const LoadLimits& limits = {});

}  // namespace mcl::engine

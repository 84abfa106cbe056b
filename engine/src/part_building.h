// Internal to the engine: what every part loader shares once its format is parsed — reading the
// file within the size limit, and the normals that shape keys turn (so COLLADA and glTF parts
// morph their shading the same way).
#pragma once
#include <string>

#include "mcl/engine/collada.h"
#include "mcl/engine/part.h"

namespace mcl::engine {

// Reads the file's bytes within the size limit; false with `error` filled when it cannot
// (notFound set when the file does not exist).
bool readPartFile(const std::string& path, LoadError& error, const LoadLimits& limits, std::string& bytes);

// Fills ShapeKey::normalDeltas of every key that moves something, from the part's triangles.
void addNormalDeltas(Part& part);

}  // namespace mcl::engine

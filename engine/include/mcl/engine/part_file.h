// One entry point for every part format: the loader is chosen by the file's extension (.glb and
// .gltf: glTF 2.0, anything else: COLLADA), and a model path without an extension is looked up
// as .glb, .gltf and .dae in that order (docs/parts.md, "Which file a model path names").
#pragma once
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mcl/engine/collada.h"
#include "mcl/engine/part.h"
#include "mcl/lang/model_info.h"

namespace mcl::engine {

enum class PartFormat { Collada, Gltf };

// The format `path`'s extension names (case-insensitive); COLLADA for every other name.
PartFormat partFormatOf(const std::string& path);
const char* partFormatName(PartFormat format);  // "COLLADA", "glTF"

// The files an extensionless model path may name, in the order they are tried.
std::vector<std::string> partFileCandidates(const std::string& extensionless);

std::shared_ptr<Part> loadPartFile(const std::string& path, LoadError& error, const LoadLimits& limits = {},
                                   PartDetail detail = PartDetail::Full);
// A part file held in memory (an embedder's loader supplied it): the format is chosen by `path`'s
// extension as for loadPartFile; `path` names the part in messages and, for glTF, is where
// external buffers are resolved from (they are read from disk beside it).
std::shared_ptr<Part> loadPartBytes(std::string_view bytes, const std::string& path, LoadError& error,
                                    const LoadLimits& limits = {}, PartDetail detail = PartDetail::Full);
// Metadata only where the format's loader has such a path (COLLADA), else describePart of a load.
std::shared_ptr<ModelInfo> describePartFile(const std::string& path, LoadError& error, const LoadLimits& limits = {});

}  // namespace mcl::engine

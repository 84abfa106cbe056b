// glTF 2.0 part loader: reads one .glb or .gltf file (with its .bin buffers and data: URIs) into
// a Part with the same meaning as a COLLADA part (docs/parts.md, "glTF parts"): every mesh the
// default scene instances, merged, in the file's own Y-up metres; morph targets as shape keys,
// named by mesh.extras.targetNames; anchors from colour attributes (`COLOR_n` other than the
// paint layer, and Blender's `_UPPERCASED` custom attributes) and from empty nodes.
// Like the COLLADA loader it never throws and never crashes: a file that cannot be used gives a
// LoadError naming what is wrong (the front end reports it as MCL011; an external buffer outside
// the part's folder as MCL019).
#pragma once
#include <memory>
#include <string>
#include <string_view>

#include "mcl/engine/collada.h"  // LoadError, LoadLimits
#include "mcl/engine/part.h"
#include "mcl/lang/model_info.h"

namespace mcl::engine {

// Loads `path` (.glb or .gltf, told apart by content, not by name). External buffers are
// resolved relative to `path`. On failure returns nullptr and fills `error`.
std::shared_ptr<Part> loadGltfFile(const std::string& path, LoadError& error, const LoadLimits& limits = {},
                                   PartDetail detail = PartDetail::Full);

// Loads a file held in memory; `path` is used in messages, as Part::path and to resolve
// external buffers (which are read from disk beside it).
std::shared_ptr<Part> loadGltfBytes(std::string_view bytes, const std::string& path, LoadError& error,
                                    const LoadLimits& limits = {}, PartDetail detail = PartDetail::Full);

// describePart(*loadGltfFile(path)), or the load error.
std::shared_ptr<ModelInfo> describeGltfFile(const std::string& path, LoadError& error, const LoadLimits& limits = {});

// The anchor name a colour attribute stands for: Blender's exporter writes every colour layer
// but the active one as a custom attribute `_` + the name in upper case (`wheel_fl` →
// `_WHEEL_FL`, `_x` → `__X`); the reader takes off that one underscore and lowers the case.
// Empty for attributes that are not colour layers of that form.
std::string anchorNameOfAttribute(std::string_view attribute);

}  // namespace mcl::engine

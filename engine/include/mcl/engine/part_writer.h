// Writes a Part as a glTF 2.0 part in the MCL convention (docs/parts.md, "glTF parts"), so that
// loading the file back (gltf.h) gives the same part: `mcl-part --convert` turns COLLADA parts
// into glTF ones with it. One mesh with one indexed triangle primitive: POSITION, NORMAL,
// TEXCOORD_0 (when the part has texture coordinates), COLOR_0 (the paint layer), one `_NAME`
// attribute per colour anchor painted white on the anchor's region; the shape keys as morph
// targets named by mesh.extras.targetNames, their file weights as mesh.weights; one empty node
// per static anchor. The bytes depend on the part alone.
#pragma once
#include <string>
#include <vector>

#include "mcl/engine/part.h"

namespace mcl::engine {

// Binary glTF (.glb).
void writePartGlb(const Part& part, std::string& out);
// The same document as .gltf JSON, its buffer embedded as a base64 data: URI.
void writePartGltf(const Part& part, std::string& out);

// What the file written for `part` cannot hold as the part has it, one sentence each (empty when
// the conversion loses nothing): anchor attribute names are case-insensitive, so an anchor
// whose name has upper-case letters reads back in lower case, and of two anchors whose names
// differ only in case the second is not written.
std::vector<std::string> partGltfLosses(const Part& part);

}  // namespace mcl::engine

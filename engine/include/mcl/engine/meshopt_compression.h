// EXT_meshopt_compression for the .glb files the writer makes (library mcl_engine_meshopt;
// docs/generator.md, "Compression"). Every buffer view is encoded losslessly — vertex views with
// meshopt_encodeVertexBuffer (mode ATTRIBUTES, no filter), the index view with
// meshopt_encodeIndexBuffer (mode TRIANGLES) — into the GLB's binary chunk; the uncompressed
// layout stays as a fallback buffer without data, and the extension is required.
#pragma once
#include <string>

namespace mcl::engine {

// Rewrites `glb` (a file writeGlb made) with compressed buffer views. False with `error` set,
// leaving `glb` alone, when it is not such a file. A file without buffer views stays as it is.
bool compressGlbWithMeshopt(std::string& glb, std::string& error);

}  // namespace mcl::engine

// Scene → files: glTF 2.0 binary (.glb) and JSON (.gltf, buffer embedded as a data URI), and
// Wavefront OBJ as a fallback. Output depends only on the scene, so equal scenes give equal bytes.
#pragma once
#include <string>
#include <string_view>

#include "mcl/engine/lod.h"
#include "mcl/engine/scene.h"

namespace mcl::engine {

enum class OutputFormat { Glb, Gltf, Obj };

// The format a file name asks for (.glb, .gltf, .obj, case-insensitive); false for anything else.
bool formatFromPath(const std::string& path, OutputFormat& format);

struct ExportOptions {
  std::string generator = "mcl-gen";  // asset.generator
  // Simplified levels to write beside the scene's meshes (glTF only; lod_builder.h makes them).
  const LevelsOfDetail* levelsOfDetail = nullptr;
};

// Appends the .glb bytes of `scene` to `out` (cleared first).
void writeGlb(const Scene& scene, const ExportOptions& options, std::string& out);
// A self-contained .gltf: the binary buffer is embedded as a base64 data URI.
void writeGltf(const Scene& scene, const ExportOptions& options, std::string& out);
// OBJ with one `o` per mesh, positions in the vehicle's frame, vertex colours after x y z, and
// a `usemtl` group per surface; `materialLibrary` (a file name beside the .obj, e.g.
// "car.mtl") is named by `mtllib` when not empty.
void writeObj(const Scene& scene, std::string& out, const std::string& materialLibrary = "");
// The .mtl of the scene's materials: Kd, Ks, Ns, d, Ke and the PBR extension's Pr, Pm.
void writeMtl(const Scene& scene, std::string& out);
// "car.mtl" for "out/car.obj": the material library written beside an .obj.
std::string materialLibraryPath(const std::string& objPath);
// The .obj at `objPath` and its .mtl beside it, each written atomically; `bytes` is scratch.
bool writeObjFiles(const Scene& scene, const std::string& objPath, std::string& bytes, std::string& error);

void writeScene(const Scene& scene, OutputFormat format, const ExportOptions& options, std::string& out);


}  // namespace mcl::engine

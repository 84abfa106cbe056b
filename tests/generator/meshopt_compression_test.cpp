// EXT_meshopt_compression (meshopt_compression.h): decoding every compressed view with
// meshoptimizer's own decoders gives back the uncompressed file's bytes.
#include <catch2/catch.hpp>

#include <array>
#include <cstring>

#include <meshoptimizer.h>

#include "generator_support.h"
#include "glb_reader.h"
#include "mcl/engine/export.h"
#include "mcl/engine/lod_builder.h"
#include "mcl/engine/meshopt_compression.h"

using namespace mcl::engine;

namespace {

// Triangle (a, b, c) as its rotation that starts with the smallest index: the index codec may
// rotate a triangle's corners (keeping the winding).
std::array<std::uint32_t, 3> canonical(const std::uint32_t* t) {
  const int first = t[0] <= t[1] && t[0] <= t[2] ? 0 : t[1] <= t[2] ? 1 : 2;
  return {t[first], t[(first + 1) % 3], t[(first + 2) % 3]};
}

}  // namespace

TEST_CASE("meshopt-compressed views decode to the uncompressed file's data", "[meshopt][export]") {
  const auto loaded = mcl::test::loadProgram(std::string(MCL_SOURCE_DIR) + "/examples/hatchback/hatchback.mcl");
  REQUIRE(loaded.compiled);
  GenerationRequest request;
  request.randomize = true;
  request.seed = 4;
  request.keepMorphs = true;  // morph targets share the VEC3 view
  const Scene scene = mcl::test::generateOrFail(loaded, request);
  LodSettings settings;
  settings.ratios = {0.5f};
  LevelsOfDetail levels;
  LodBuilder(settings, loaded.compiled).build(scene, levels);
  ExportOptions options;
  options.levelsOfDetail = &levels;
  std::string plain;
  writeGlb(scene, options, plain);
  std::string compressed = plain, error;
  REQUIRE(compressGlbWithMeshopt(compressed, error));
  CHECK(compressed.size() < plain.size() / 2);

  const mcl::test::Glb before = mcl::test::parseGlb(plain), after = mcl::test::parseGlb(compressed);
  CHECK(after.json["extensionsRequired"] == nlohmann::json::array({"EXT_meshopt_compression"}));
  // The compression is named after what the file used before.
  nlohmann::json used = before.json["extensionsUsed"];
  used.push_back("EXT_meshopt_compression");
  CHECK(after.json["extensionsUsed"] == used);
  // Everything but the buffers and views is unchanged.
  for (const char* member : {"accessors", "meshes", "nodes", "scenes"}) CHECK(after.json[member] == before.json[member]);
  REQUIRE(after.json["buffers"].size() == 2);
  CHECK(after.json["buffers"][0]["byteLength"] == after.bin.size());
  CHECK(after.json["buffers"][1]["byteLength"] == before.json["buffers"][0]["byteLength"]);
  CHECK(after.json["buffers"][1]["extensions"]["EXT_meshopt_compression"]["fallback"] == true);

  const auto& views = after.json["bufferViews"];
  REQUIRE(views.size() == before.json["bufferViews"].size());
  for (std::size_t v = 0; v < views.size(); ++v) {
    INFO("bufferViews[" << v << "]");
    const auto& view = views[v];
    const auto& original = before.json["bufferViews"][v];
    CHECK(view["buffer"] == 1);
    for (const char* member : {"byteOffset", "byteLength", "byteStride", "target"})
      CHECK(view.value(member, -1) == original.value(member, -1));
    const auto& ext = view["extensions"]["EXT_meshopt_compression"];
    const std::size_t count = ext["count"], stride = ext["byteStride"], length = view["byteLength"];
    REQUIRE(count * stride == length);
    const auto* source = reinterpret_cast<const unsigned char*>(after.bin.data()) + ext["byteOffset"].get<std::size_t>();
    const std::size_t sourceLength = ext["byteLength"];
    const std::string expected = before.bin.substr(original["byteOffset"].get<std::size_t>(), length);
    std::string decoded(length, '\0');
    if (ext["mode"] == "ATTRIBUTES") {
      REQUIRE(meshopt_decodeVertexBuffer(decoded.data(), count, stride, source, sourceLength) == 0);
      CHECK(decoded == expected);  // lossless: no filter
    } else {
      REQUIRE(ext["mode"] == "TRIANGLES");
      REQUIRE(meshopt_decodeIndexBuffer(decoded.data(), count, stride, source, sourceLength) == 0);
      std::vector<std::uint32_t> got(count), want(count);
      std::memcpy(got.data(), decoded.data(), length);
      std::memcpy(want.data(), expected.data(), length);
      std::size_t different = 0;
      for (std::size_t t = 0; t + 2 < count; t += 3) different += canonical(&got[t]) != canonical(&want[t]);
      CHECK(different == 0);
    }
  }

  // Not a .glb, or a damaged one: refused with the reason, the bytes left alone.
  std::string text = "{\"asset\":{\"version\":\"2.0\"}}";
  CHECK_FALSE(compressGlbWithMeshopt(text, error));
  CHECK(error.find("not a .glb file") == 0);
  std::string broken = plain.substr(0, 100);
  CHECK_FALSE(compressGlbWithMeshopt(broken, error));
  CHECK_FALSE(error.empty());
  CHECK(broken == plain.substr(0, 100));
}

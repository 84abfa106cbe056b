// Bad input: a small valid .glb built here, broken byte by byte and field by field. Every case
// must be refused — nullptr, and a message that says what is wrong — without crashing, hanging
// or allocating what the file claims.
#include <catch2/catch.hpp>

#include <sys/resource.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>

#include "gltf_test_support.h"

using namespace gltf_test;
using mcl::engine::LoadError;
using mcl::engine::LoadLimits;

namespace {

void put32(std::string& bytes, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) bytes[at + std::size_t(i)] = char((v >> (8 * i)) & 0xff);
}
std::uint32_t get32(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | std::uint8_t(bytes[at + std::size_t(i)]);
  return v;
}

// Refused, with a message naming one of `words` (case-insensitive); returns the error.
LoadError refused(const std::string& bytes, const std::vector<std::string>& words, const LoadLimits& limits = {},
                  const std::string& path = "mem/part.glb") {
  LoadError error;
  auto part = loadBytes(bytes, error, path, limits);
  INFO("message: " << error.message);
  CHECK_FALSE(part);
  CHECK_FALSE(error.message.empty());
  CHECK_FALSE(error.notFound);
  CHECK(mentionsAny(error.message, words));
  return error;
}

LoadError refusedDocument(const Json& document, const std::string& bin, const std::vector<std::string>& words,
                          const LoadLimits& limits = {}) {
  INFO(document.dump().substr(0, 600));
  return refused(glb(document, bin), words, limits);
}

float nan() { return std::numeric_limits<float>::quiet_NaN(); }

void putFloat(std::string& bin, std::size_t at, float f) { std::memcpy(&bin[at], &f, 4); }

long peakKilobytes() {
  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

}  // namespace

TEST_CASE("glTF bad input: the base document loads", "[gltf][bad-input]") {
  const SmallPart p = smallPart();
  LoadError error;
  auto part = loadBytes(p.glbBytes(), error);
  INFO(error.format());
  REQUIRE(part);
  CHECK(part->triangleCount() == 2);
  REQUIRE(part->findShapeKey("Lift"));
  glm::vec3 hook;
  REQUIRE(part->anchorPosition("hook", {}, hook));
  CHECK(near(hook, glm::vec3(0, 2, 0)));
}

TEST_CASE("glTF bad input: a .glb truncated anywhere is refused", "[gltf][bad-input][glb]") {
  const std::string bytes = smallPart().glbBytes();
  for (std::size_t size = 0; size < bytes.size(); ++size) {
    INFO("truncated to " << size << " of " << bytes.size() << " bytes");
    LoadError error;
    auto part = loadBytes(bytes.substr(0, size), error);
    INFO("message: " << error.message);
    CHECK_FALSE(part);
    CHECK_FALSE(error.message.empty());
  }
}

TEST_CASE("glTF bad input: broken .glb headers and chunks", "[gltf][bad-input][glb]") {
  const std::string good = smallPart().glbBytes();
  const std::uint32_t jsonLength = get32(good, 12);
  const std::size_t binHeader = 20 + jsonLength;

  SECTION("wrong magic") {
    std::string b = good;
    b[3] = 'G';
    refused(b, {"magic", "glb", "json", "gltf"});
  }
  SECTION("version 1") {
    std::string b = good;
    put32(b, 4, 1);
    refused(b, {"version"});
  }
  SECTION("version 3") {
    std::string b = good;
    put32(b, 4, 3);
    refused(b, {"version"});
  }
  SECTION("total length longer than the file") {
    std::string b = good;
    put32(b, 8, std::uint32_t(good.size() + 64));
    refused(b, {"length", "truncated", "size", "bytes"});
  }
  SECTION("JSON chunk longer than the file") {
    std::string b = good;
    put32(b, 12, std::uint32_t(good.size()));
    refused(b, {"chunk", "length", "truncated"});
  }
  SECTION("JSON chunk length 2^32 − 1") {
    std::string b = good;
    put32(b, 12, 0xffffffffu);
    refused(b, {"chunk", "length", "truncated"});
  }
  SECTION("JSON chunk length not a multiple of 4") {
    std::string b = good;
    put32(b, 12, jsonLength - 1);
    refused(b, {"chunk", "length", "align", "multiple"});
  }
  SECTION("first chunk not of type JSON") {
    std::string b = good;
    put32(b, 16, 0x004E4942);
    refused(b, {"chunk", "json"});
  }
  SECTION("JSON chunk that is not JSON") {
    const std::string bin = smallPart().bin;
    refused(glb(std::string("{\"asset\": {\"version\": \"2.0\"}, \"buffers\": [ oops"), bin), {"json", "parse", "syntax", "expected", "unexpected"});
  }
  SECTION("JSON chunk holding a JSON array, not an object") {
    refused(glb(std::string("[1, 2, 3]"), smallPart().bin), {"object", "json"});
  }
  SECTION("BIN chunk missing while buffer 0 has no uri") {
    std::string b = good.substr(0, binHeader);
    put32(b, 8, std::uint32_t(b.size()));
    refused(b, {"bin", "buffer"});
  }
  SECTION("BIN chunk shorter than the buffer's byteLength") {
    SmallPart p = smallPart();
    p.document["buffers"][0]["byteLength"] = 4000;
    refusedDocument(p.document, p.bin, {"buffer", "bin", "length", "bytes"});
  }
  SECTION("BIN chunk length past the end of the file") {
    std::string b = good;
    put32(b, binHeader, get32(good, binHeader) + 8);
    refused(b, {"chunk", "length", "truncated", "bin"});
  }
  SECTION("second chunk of an unknown type in place of BIN") {
    std::string b = good;
    put32(b, binHeader + 4, 0x12345678);
    refused(b, {"bin", "buffer", "chunk"});
  }
}

TEST_CASE("glTF bad input: single flipped bytes never crash", "[gltf][bad-input][glb]") {
  const std::string good = smallPart().glbBytes();
  std::size_t refusedCount = 0;
  for (std::size_t at = 0; at < good.size(); ++at)
    for (unsigned char value : {0x00u, 0xffu, 0x7fu, unsigned('9'), unsigned('"')}) {
      std::string b = good;
      if (std::uint8_t(b[at]) == value) continue;
      b[at] = char(value);
      LoadError error;
      auto part = loadBytes(b, error);
      if (!part) {
        INFO("byte " << at << " set to " << int(value));
        CHECK_FALSE(error.message.empty());
        ++refusedCount;
      } else {
        for (auto i : part->indices) REQUIRE(i < part->positions.size());
      }
    }
  CHECK(refusedCount > 0);
}

TEST_CASE("glTF bad input: accessors and views that do not fit their buffers", "[gltf][bad-input][accessors]") {
  SmallPart p = smallPart();
  SECTION("accessor count 10^12") {
    p.document["accessors"][0]["count"] = 1000000000000LL;
    const long before = peakKilobytes();
    const auto start = std::chrono::steady_clock::now();
    refusedDocument(p.document, p.bin, {"count", "accessor", "view", "buffer", "exceed", "limit"});
    CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(2));
    CHECK(peakKilobytes() - before < 64 * 1024);
  }
  SECTION("accessor count −1") {
    p.document["accessors"][0]["count"] = -1;
    refusedDocument(p.document, p.bin, {"count"});
  }
  SECTION("accessor count 0 for the positions") {
    p.document["accessors"][0]["count"] = 0;
    refusedDocument(p.document, p.bin, {"count", "index", "position", "range", "vert"});
  }
  SECTION("bufferView byteOffset past the buffer") {
    p.document["bufferViews"][0]["byteOffset"] = 100000;
    refusedDocument(p.document, p.bin, {"buffer", "view", "offset", "past", "beyond", "outside"});
  }
  SECTION("bufferView byteLength past the buffer") {
    p.document["bufferViews"][3]["byteLength"] = 4800;
    refusedDocument(p.document, p.bin, {"buffer", "view", "length", "past", "beyond", "outside"});
  }
  SECTION("accessor byteOffset past its view") {
    p.document["accessors"][0]["byteOffset"] = 40;
    refusedDocument(p.document, p.bin, {"accessor", "view", "offset", "past", "beyond", "outside"});
  }
  SECTION("accessor byteOffset 2^53") {
    p.document["accessors"][0]["byteOffset"] = 9007199254740992LL;
    refusedDocument(p.document, p.bin, {"accessor", "view", "offset", "past", "beyond", "outside", "range"});
  }
  SECTION("byteStride below 4") {
    p.document["bufferViews"][0]["byteStride"] = 2;
    refusedDocument(p.document, p.bin, {"stride"});
  }
  SECTION("byteStride above 252") {
    p.document["bufferViews"][0]["byteStride"] = 256;
    refusedDocument(p.document, p.bin, {"stride"});
  }
  SECTION("byteStride that reads past the view") {
    p.document["bufferViews"][0]["byteStride"] = 252;
    refusedDocument(p.document, p.bin, {"stride", "view", "past", "beyond", "outside", "buffer"});
  }
  SECTION("accessor naming a bufferView that does not exist") {
    p.document["accessors"][0]["bufferView"] = 17;
    refusedDocument(p.document, p.bin, {"bufferview", "view", "17"});
  }
  SECTION("POSITION naming an accessor that does not exist") {
    p.document["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 99;
    refusedDocument(p.document, p.bin, {"accessor", "99"});
  }
  SECTION("POSITION of the wrong type") {
    p.document["accessors"][0]["type"] = "VEC2";
    p.document["accessors"][0].erase("min");
    p.document["accessors"][0].erase("max");
    refusedDocument(p.document, p.bin, {"position", "vec3", "type"});
  }
  SECTION("an unknown componentType") {
    p.document["accessors"][0]["componentType"] = 1234;
    refusedDocument(p.document, p.bin, {"componenttype", "component", "1234"});
  }
  SECTION("an unknown accessor type") {
    p.document["accessors"][1]["type"] = "VEC7";
    refusedDocument(p.document, p.bin, {"type", "vec7"});
  }
  SECTION("float indices") {
    p.document["accessors"][2]["componentType"] = 5126;
    p.document["accessors"][2]["count"] = 3;
    refusedDocument(p.document, p.bin, {"ind", "component"});
  }
  SECTION("a morph target with fewer values than the base") {
    p.document["accessors"][3]["count"] = 3;
    refusedDocument(p.document, p.bin, {"target", "count", "morph", "position"});
  }
  SECTION("a sparse accessor of 10^9 values") {
    p.document["accessors"][3]["sparse"] = {{"count", 1000000000},
                                            {"indices", {{"bufferView", 2}, {"componentType", 5123}}},
                                            {"values", {{"bufferView", 3}}}};
    refusedDocument(p.document, p.bin, {"sparse", "count", "view", "buffer", "past", "beyond", "exceed"});
  }
  SECTION("a sparse index past the accessor") {
    // Sparse index 0x0100 (from the bytes 00 01 of the index view) into 4 values.
    p.document["accessors"][3]["sparse"] = {{"count", 1},
                                            {"indices", {{"bufferView", 2}, {"byteOffset", 1}, {"componentType", 5123}}},
                                            {"values", {{"bufferView", 3}}}};
    refusedDocument(p.document, p.bin, {"sparse", "index", "range", "offset", "align"});
  }
}

TEST_CASE("glTF bad input: index values past the vertex count", "[gltf][bad-input][indices]") {
  SmallPart p = smallPart();
  std::uint16_t big = 4;  // vertex count 4: index 4 is one too far
  std::memcpy(&p.bin[96 + 2 * 4], &big, 2);
  refusedDocument(p.document, p.bin, {"index", "indices", "range", "vertex"});
  big = 65535;
  std::memcpy(&p.bin[96 + 2 * 4], &big, 2);
  refusedDocument(p.document, p.bin, {"index", "indices", "range", "vertex"});
  // The same in a strip.
  SmallPart s = smallPart();
  s.document["meshes"][0]["primitives"][0]["mode"] = 5;
  std::memcpy(&s.bin[96 + 2 * 5], &big, 2);
  refusedDocument(s.document, s.bin, {"index", "indices", "range", "vertex"});
}

TEST_CASE("glTF bad input: NaN and infinite numbers", "[gltf][bad-input][numbers]") {
  for (float bad : {nan(), std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()}) {
    INFO("value " << bad);
    SmallPart positions = smallPart();
    putFloat(positions.bin, 4 * 4, bad);  // vertex 1, y
    refusedDocument(positions.document, positions.bin, {"nan", "finite", "inf"});
    SmallPart target = smallPart();
    putFloat(target.bin, 108 + 4 * 8, bad);  // target, vertex 2, z
    refusedDocument(target.document, target.bin, {"nan", "finite", "inf"});
  }
  SmallPart node = smallPart();
  node.document["nodes"][1]["translation"] = {0, 1e39, 0};  // a JSON number beyond float
  refusedDocument(node.document, node.bin, {"nan", "finite", "inf", "large", "range", "translation"});
}

TEST_CASE("glTF bad input: wrong JSON types", "[gltf][bad-input][json]") {
  struct Case {
    const char* what;
    std::function<void(Json&)> edit;
    std::vector<std::string> words;
  };
  const std::vector<Case> cases = {
      {"scene a string", [](Json& d) { d["scene"] = "hello"; }, {"scene"}},
      {"scene out of range", [](Json& d) { d["scene"] = 5; }, {"scene"}},
      {"nodes an object", [](Json& d) { d["nodes"] = Json::object(); }, {"nodes"}},
      {"a node's mesh a string", [](Json& d) { d["nodes"][0]["mesh"] = "0"; }, {"mesh"}},
      {"a node's mesh out of range", [](Json& d) { d["nodes"][0]["mesh"] = 3; }, {"mesh"}},
      {"children not an array", [](Json& d) { d["nodes"][0]["children"] = 1; }, {"children"}},
      {"a child out of range", [](Json& d) { d["nodes"][0]["children"] = {7}; }, {"children", "node", "7"}},
      {"translation of two numbers", [](Json& d) { d["nodes"][1]["translation"] = {1, 2}; }, {"translation"}},
      {"matrix of 15 numbers", [](Json& d) { d["nodes"][1]["matrix"] = Json(std::vector<int>(15, 0)); }, {"matrix"}},
      {"rotation a string", [](Json& d) { d["nodes"][1]["rotation"] = "x"; }, {"rotation"}},
      {"primitives an object", [](Json& d) { d["meshes"][0]["primitives"] = Json::object(); }, {"primitives"}},
      {"attributes an array", [](Json& d) { d["meshes"][0]["primitives"][0]["attributes"] = Json::array(); },
       {"attributes"}},
      {"count a string", [](Json& d) { d["accessors"][0]["count"] = "4"; }, {"count"}},
      {"count fractional", [](Json& d) { d["accessors"][0]["count"] = 3.5; }, {"count"}},
      {"byteOffset negative", [](Json& d) { d["bufferViews"][0]["byteOffset"] = -4; }, {"byteoffset", "offset"}},
      {"mode 9", [](Json& d) { d["meshes"][0]["primitives"][0]["mode"] = 9; }, {"mode"}},
      {"asset version 1.0", [](Json& d) { d["asset"]["version"] = "1.0"; }, {"version"}},
      {"buffers missing", [](Json& d) { d.erase("buffers"); }, {"buffer"}},
      {"a node's name a number", [](Json& d) { d["nodes"][1]["name"] = 42; }, {"name"}},
  };
  for (const auto& c : cases) {
    INFO(c.what);
    SmallPart p = smallPart();
    c.edit(p.document);
    refusedDocument(p.document, p.bin, c.words);
  }
}

TEST_CASE("glTF bad input: JSON nested deeper than the reader's limit", "[gltf][bad-input][json]") {
  SmallPart p = smallPart();
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  std::string text = p.document.dump();
  text.insert(text.size() - 1, ",\"extras\":" + deep);
  refused(glb(text, p.bin), {"deep", "nest", "depth", "64"});
  // Within the limit, extras are ignored.
  std::string shallow = p.document.dump();
  shallow.insert(shallow.size() - 1, ",\"extras\":" + std::string(20, '[') + std::string(20, ']'));
  LoadError error;
  const bool loads = loadBytes(glb(shallow, p.bin), error) != nullptr;
  INFO(error.message);
  CHECK(loads);
}

TEST_CASE("glTF bad input: required extensions the reader does not read are refused by name",
          "[gltf][bad-input][extensions]") {
  for (const char* extension : {"KHR_draco_mesh_compression", "EXT_meshopt_compression", "EXT_made_up_extension"}) {
    INFO(extension);
    SmallPart p = smallPart();
    p.document["extensionsUsed"] = {extension};
    p.document["extensionsRequired"] = {extension};
    refusedDocument(p.document, p.bin, {extension});
  }
  // Used but not required: the file is readable without it.
  SmallPart used = smallPart();
  used.document["extensionsUsed"] = {"EXT_made_up_extension"};
  LoadError error;
  const bool usedLoads = loadBytes(used.glbBytes(), error) != nullptr;
  INFO(error.message);
  CHECK(usedLoads);
  // KHR_mesh_quantization is read, so requiring it is fine.
  SmallPart quantized = smallPart();
  quantized.document["extensionsUsed"] = {"KHR_mesh_quantization"};
  quantized.document["extensionsRequired"] = {"KHR_mesh_quantization"};
  const bool quantizedLoads = loadBytes(quantized.glbBytes(), error) != nullptr;
  INFO(error.message);
  CHECK(quantizedLoads);
}

TEST_CASE("glTF bad input: node graphs that are not trees", "[gltf][bad-input][nodes]") {
  SECTION("a node that is its own child") {
    SmallPart p = smallPart();
    p.document["nodes"][0]["children"] = {0};
    refusedDocument(p.document, p.bin, {"node", "cycle", "recurs", "loop", "parent"});
  }
  SECTION("a two-node cycle below the scene") {
    SmallPart p = smallPart();
    p.document["nodes"][0]["children"] = {1};
    p.document["nodes"][1]["children"] = {0};
    refusedDocument(p.document, p.bin, {"node", "cycle", "recurs", "loop", "parent"});
  }
  SECTION("fan-out: 40 levels, each naming the next twice (2^40 paths)") {
    SmallPart p = smallPart();
    Json nodes = Json::array();
    for (int i = 0; i < 40; ++i) nodes.push_back({{"children", {i + 1, i + 1}}});
    nodes.push_back({{"mesh", 0}});
    p.document["nodes"] = nodes;
    p.document["scenes"][0]["nodes"] = {0};
    // A node may have one parent only (glTF 2.0, 3.5.3), so a 2 KB file like this can be refused
    // before any walk; walking it to maxNodeVisits costs seconds of CPU for nothing.
    const std::clock_t start = std::clock();
    refusedDocument(p.document, p.bin, {"node", "parent", "visit", "limit", "child"});
    CHECK(double(std::clock() - start) / CLOCKS_PER_SEC < 1.0);
  }
  SECTION("a chain deeper than maxNodeDepth") {
    SmallPart p = smallPart();
    Json nodes = Json::array();
    for (int i = 0; i < 40; ++i) nodes.push_back({{"children", {i + 1}}});
    nodes.push_back({{"mesh", 0}});
    p.document["nodes"] = nodes;
    p.document["scenes"][0]["nodes"] = {0};
    LoadLimits limits;
    limits.maxNodeDepth = 16;
    refusedDocument(p.document, p.bin, {"depth", "deep", "nest", "16"}, limits);
    LoadError error;
    const bool loads = loadBytes(p.glbBytes(), error) != nullptr;  // within the default depth
    INFO(error.message);
    CHECK(loads);
  }
  SECTION("the default chain limit stops a 100 000-node chain without a stack overflow") {
    SmallPart p = smallPart();
    Json nodes = Json::array();
    for (int i = 0; i < 100000; ++i) nodes.push_back({{"children", {i + 1}}});
    nodes.push_back({{"mesh", 0}});
    p.document["nodes"] = nodes;
    p.document["scenes"][0]["nodes"] = {0};
    refusedDocument(p.document, p.bin, {"depth", "deep", "nest", std::to_string(LoadLimits{}.maxNodeDepth)});
  }
  SECTION("more node visits than maxNodeVisits") {
    SmallPart p = smallPart();
    Json children = Json::array();
    Json nodes = Json::array({{{"children", children}}});
    for (int i = 1; i <= 300; ++i) {
      nodes[0]["children"].push_back(i);
      nodes.push_back({{"name", "a" + std::to_string(i)}});
    }
    p.document["nodes"] = nodes;
    p.document["nodes"].push_back({{"mesh", 0}});
    p.document["nodes"][0]["children"].push_back(301);
    p.document["scenes"][0]["nodes"] = {0};
    LoadLimits limits;
    limits.maxNodeVisits = 257;
    refusedDocument(p.document, p.bin, {"257", "visit", "nodes"}, limits);
  }
}

TEST_CASE("glTF bad input: limits refuse big parts with a message naming the limit", "[gltf][bad-input][limits]") {
  const SmallPart g = grid(10);  // 200 triangles, 121 positions, 1 target: 121 shape-key values
  const std::string bytes = g.glbBytes();
  {
    LoadError error;
    auto part = loadBytes(bytes, error);
    INFO(error.message);
    REQUIRE(part);
    CHECK(part->triangleCount() == 200);
    CHECK(part->positions.size() == 121);
  }
  LoadLimits triangles;
  triangles.maxTriangles = 137;
  refused(bytes, {"137"}, triangles);
  LoadLimits positions;
  positions.maxPositions = 117;
  refused(bytes, {"117"}, positions);
  LoadLimits keys;
  keys.maxShapeKeyValues = 113;
  refused(bytes, {"113"}, keys);
  LoadLimits fileBytes;
  fileBytes.maxFileBytes = 1009;
  REQUIRE(bytes.size() > 1009);
  refused(bytes, {"1009"}, fileBytes);
  // At the limits exactly, the part loads.
  LoadLimits exact;
  exact.maxTriangles = 200;
  exact.maxPositions = 121;
  exact.maxShapeKeyValues = 121;
  exact.maxFileBytes = bytes.size();
  LoadError error;
  const bool loads = loadBytes(bytes, error, "mem/part.glb", exact) != nullptr;
  INFO(error.message);
  CHECK(loads);
}

TEST_CASE("glTF bad input: maxFileBytes is checked before a file is read", "[gltf][bad-input][limits]") {
  ScratchDir dir;
  const std::string path = dir.write("big.glb", smallPart().glbBytes() + std::string(1 << 20, '\0'));
  LoadLimits limits;
  limits.maxFileBytes = 4096;
  LoadError error;
  CHECK_FALSE(mcl::engine::loadGltfFile(path, error, limits));
  INFO(error.message);
  CHECK(mentionsAny(error.message, {"4096"}));
}

TEST_CASE("glTF bad input: external buffers", "[gltf][bad-input][files]") {
  ScratchDir dir;
  const SmallPart p = smallPart();
  auto gltfWithUri = [&](const std::string& uri) {
    Json d = p.document;
    d["buffers"][0]["uri"] = uri;
    return d.dump();
  };
  dir.write("outside.bin", p.bin);
  dir.write("part/inside.bin", p.bin);

  SECTION("a .bin beside the part loads") {
    const std::string path = dir.write("part/ok.gltf", gltfWithUri("inside.bin"));
    LoadError error;
    auto part = mcl::engine::loadGltfFile(path, error);
    INFO(error.message);
    REQUIRE(part);
    CHECK(part->triangleCount() == 2);
  }
  SECTION("a .bin in a folder below the part loads") {
    dir.write("part/buffers/below.bin", p.bin);
    const std::string path = dir.write("part/below.gltf", gltfWithUri("buffers/below.bin"));
    LoadError error;
    auto part = mcl::engine::loadGltfFile(path, error);
    INFO(error.message);
    REQUIRE(part);
    CHECK(part->triangleCount() == 2);
  }
  SECTION("a missing .bin") {
    const std::string path = dir.write("part/missing.gltf", gltfWithUri("nothing_here.bin"));
    LoadError error;
    CHECK_FALSE(mcl::engine::loadGltfFile(path, error));
    INFO(error.message);
    CHECK(mentionsAny(error.message, {"nothing_here.bin"}));
    CHECK_FALSE(error.notFound);  // the part exists; what it names does not
  }
  SECTION("a .bin shorter than the buffer's byteLength") {
    dir.write("part/short.bin", p.bin.substr(0, 100));
    const std::string path = dir.write("part/short.gltf", gltfWithUri("short.bin"));
    LoadError error;
    CHECK_FALSE(mcl::engine::loadGltfFile(path, error));
    INFO(error.message);
    CHECK(mentionsAny(error.message, {"short.bin", "byteLength", "bytes"}));
  }
  // Section names stay the same from run to run (the scratch folder's name does not).
  const std::string absolute = (dir.path() / "outside.bin").string();
  for (const auto& [label, uri] : std::vector<std::pair<std::string, std::string>>{
           {"../outside.bin", "../outside.bin"},
           {"an absolute path", absolute},
           {"a file:// URI", "file://" + absolute},
           {"http://", "http://example.com/part.bin"},
           {"sub/../../outside.bin", "sub/../../outside.bin"},
           {"%2E%2E/outside.bin", "%2E%2E/outside.bin"}}) {
    SECTION("refused: " + label) {
      const std::string path = dir.write("part/escape.gltf", gltfWithUri(uri));
      LoadError error;
      CHECK_FALSE(mcl::engine::loadGltfFile(path, error));
      INFO(error.message);
      CHECK_FALSE(error.message.empty());
      CHECK_FALSE(error.notFound);
      CHECK(mentionsAny(error.message, {uri, "outside", "folder", "not allowed", "refused"}));
      CHECK(error.refused);
    }
  }
  SECTION("a part file that does not exist") {
    LoadError error;
    CHECK_FALSE(mcl::engine::loadGltfFile((dir.path() / "none.glb").string(), error));
    CHECK(error.notFound);
    CHECK_FALSE(error.message.empty());
  }
  SECTION("a broken data: URI") {
    Json d = p.document;
    d["buffers"][0]["uri"] = "data:application/octet-stream;base64,@@@@";
    refused(glb(d.dump(), ""), {"data", "base64", "uri"});
  }
}

// The glTF reader, one feature per test, on the synthetic fixtures of tests/gltf/synthetic/
// (written by make_synthetic.py, whose comments work out the values expected here).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "gltf_convention.h"
#include "gltf_test_support.h"
#include "mcl/engine/model_provider.h"
#include "mcl/engine/part_file.h"
#include "read_file.h"

using namespace gltf_test;
using mcl::engine::Part;

namespace {

const std::vector<Triangle> kSquare = {{glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(1, 1, 0)},
                                       {glm::vec3(0, 0, 0), glm::vec3(1, 1, 0), glm::vec3(0, 1, 0)}};

void checkTriangles(const Part& part, const std::vector<Triangle>& want, const std::vector<float>& weights = {}) {
  const auto got = triangles(part, weights);
  INFO("got:\n" << describe(got) << "want:\n" << describe(want));
  CHECK(sameTriangles(got, want));
}

// glTF vertex colours are linear; a Part holds colours as authored, in sRGB (as COLLADA parts
// do), so RGB is converted and alpha is not.
float srgb(float linear) {
  return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}
glm::vec4 fromLinear(const glm::vec4& c) { return {srgb(c.r), srgb(c.g), srgb(c.b), c.a}; }

// The stored colour of the render vertex at `position`, against the file's (linear) colour.
void checkColor(const Part& part, const glm::vec3& position, const glm::vec4& fileColor) {
  const glm::vec4 color = fromLinear(fileColor);
  const long v = vertexAt(part, position);
  INFO("vertex at (" << position.x << "," << position.y << "," << position.z << ")");
  REQUIRE(v >= 0);
  const glm::vec4 got = part.colors.at(std::size_t(v));
  INFO("colour (" << got.r << "," << got.g << "," << got.b << "," << got.a << ")");
  CHECK(near(got, color, 1e-5f));
}

void checkConsistent(const Part& part) {
  REQUIRE(part.indices.size() % 3 == 0);
  for (auto i : part.indices) REQUIRE(i < part.positions.size());
  CHECK(part.normals.size() == part.positions.size());
  CHECK(part.colors.size() == part.positions.size());
  for (const auto& key : part.shapeKeys) CHECK(key.positionDeltas.size() == part.positions.size());
}

}  // namespace

TEST_CASE("glTF: indexed triangles with 8-, 16- and 32-bit indices, data: URIs and a .glb", "[gltf][features]") {
  for (const char* name : {"square_u8.gltf", "square_u16.gltf", "square_u32.glb"}) {
    INFO(name);
    auto part = load(synthetic(name));
    checkConsistent(*part);
    CHECK(part->path == synthetic(name));
    CHECK(part->triangleCount() == 2);
    CHECK(part->positions.size() == 4);
    checkTriangles(*part, kSquare);
    CHECK(near(part->boundsMin, glm::vec3(0, 0, 0)));
    CHECK(near(part->boundsMax, glm::vec3(1, 1, 0)));
    // No NORMAL in the file: computed, facing the way the triangles wind.
    for (const auto& n : part->normals) CHECK(near(n, glm::vec3(0, 0, 1)));
    // No COLOR_0: the paint layer is white, so the part takes the primary colour.
    for (const auto& c : part->colors) CHECK(near(c, glm::vec4(1, 1, 1, 1)));
    CHECK(part->texcoords.empty());
    CHECK(part->shapeKeys.empty());
    CHECK(part->colorAnchors.empty());
  }
}

TEST_CASE("glTF: non-indexed triangles from an external .bin beside the file", "[gltf][features]") {
  auto part = load(synthetic("square_nonindexed.gltf"));
  checkConsistent(*part);
  CHECK(part->triangleCount() == 2);
  checkTriangles(*part, kSquare);
  CHECK(near(part->boundsMax, glm::vec3(1, 1, 0)));
}

TEST_CASE("glTF: a triangle strip keeps every triangle's winding", "[gltf][features]") {
  auto part = load(synthetic("strip.gltf"));
  checkConsistent(*part);
  const glm::vec3 v[6] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 2, 0}, {1, 2, 0}};
  // Triangle i of a strip is (i, i+1, i+2) for even i and (i+1, i, i+2) for odd i.
  checkTriangles(*part, {{v[0], v[1], v[2]}, {v[2], v[1], v[3]}, {v[2], v[3], v[4]}, {v[4], v[3], v[5]}});
  for (const auto& t : triangles(*part)) CHECK(faceNormal(t).z > 0.5f);
}

TEST_CASE("glTF: an indexed triangle fan", "[gltf][features]") {
  auto part = load(synthetic("fan.gltf"));
  checkConsistent(*part);
  const glm::vec3 v[5] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 1, 0}};
  checkTriangles(*part, {{v[0], v[1], v[2]}, {v[0], v[2], v[3]}, {v[0], v[3], v[4]}});
  for (const auto& t : triangles(*part)) CHECK(faceNormal(t).z > 0.5f);
  CHECK(near(part->boundsMin, glm::vec3(-1, 0, 0)));
  CHECK(near(part->boundsMax, glm::vec3(1, 1, 0)));
}

TEST_CASE("glTF: interleaved attributes in one view with byteStride", "[gltf][features]") {
  // Each 28-byte element ends with 4 bytes of 0xFF: a reader that ignores byteStride reads NaNs
  // or wrong values.
  auto part = load(synthetic("interleaved.gltf"));
  checkConsistent(*part);
  checkTriangles(*part, kSquare);
  checkColor(*part, {0, 0, 0}, {1, 0, 0, 1});
  checkColor(*part, {1, 0, 0}, {0, 1, 0, 1});
  checkColor(*part, {1, 1, 0}, {0, 0, 1, 1});
  checkColor(*part, {0, 1, 0}, {1, 1, 1, 128.0f / 255.0f});
  // TEXCOORD_0 is (x, y) of each vertex in the file; V may be flipped to the COLLADA convention,
  // but consistently, and U as it is.
  REQUIRE(part->texcoords.size() == part->positions.size());
  bool asIs = true, flipped = true;
  for (std::size_t v = 0; v < part->positions.size(); ++v) {
    CHECK(part->texcoords[v].x == Approx(part->positions[v].x));
    asIs = asIs && std::abs(part->texcoords[v].y - part->positions[v].y) < 1e-6f;
    flipped = flipped && std::abs(part->texcoords[v].y - (1 - part->positions[v].y)) < 1e-6f;
  }
  CHECK((asIs || flipped));
}

TEST_CASE("glTF: sparse accessors, on a bufferView and without one", "[gltf][features]") {
  auto part = load(synthetic("sparse.gltf"));
  checkConsistent(*part);
  checkTriangles(*part, {{glm::vec3(0, 0, 0), glm::vec3(1, 0, 5), glm::vec3(1, 1, 0)},
                         {glm::vec3(0, 0, 0), glm::vec3(1, 1, 0), glm::vec3(0, 1, 7)},
                         {glm::vec3(0, 0, 0), glm::vec3(3, 0, 0), glm::vec3(3, 1, 0)}});
  CHECK(near(part->boundsMin, glm::vec3(0, 0, 0)));
  CHECK(near(part->boundsMax, glm::vec3(3, 1, 7)));
}

TEST_CASE("glTF: KHR_mesh_quantization — normalized and integer positions, normals and colours", "[gltf][features]") {
  auto part = load(synthetic("quantized.gltf"));
  checkConsistent(*part);
  // −32768 as a normalized SHORT is −1 (clamped), 32767 is 1; the integer positions of the
  // second mesh are scaled by their node.
  checkTriangles(*part, {{glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(1, 1, 0)},
                         {glm::vec3(0, 0, 0), glm::vec3(1, 1, 0), glm::vec3(-1, 1, 0)},
                         {glm::vec3(1, 0, 2), glm::vec3(2, 0, 2), glm::vec3(2, 1, 2)}});
  for (const auto& n : part->normals) CHECK(near(n, glm::vec3(0, 0, 1), 1e-4f));
  // COLOR_0 as normalized UNSIGNED_SHORT VEC3: alpha 1.
  checkColor(*part, {0, 0, 0}, {1, 0, 0, 1});
  checkColor(*part, {1, 0, 0}, {0, 1, 0, 1});
  checkColor(*part, {1, 1, 0}, {0, 0, 1, 1});
  checkColor(*part, {-1, 1, 0}, {1, 1, 1, 1});
  // The second mesh has no colours: white.
  checkColor(*part, {2, 1, 2}, {1, 1, 1, 1});
}

TEST_CASE("glTF: COLOR_0 as float VEC3 and VEC4, two primitives of one mesh merged", "[gltf][features]") {
  auto part = load(synthetic("colors.glb"));
  checkConsistent(*part);
  CHECK(part->triangleCount() == 2);
  checkColor(*part, {0, 0, 0}, {0.25f, 0.5f, 0.75f, 1});
  checkColor(*part, {1, 0, 0}, {1, 0, 0, 1});
  checkColor(*part, {0, 1, 0}, {0, 1, 0, 1});
  checkColor(*part, {2, 0, 0}, {0.1f, 0.2f, 0.3f, 0.4f});
  checkColor(*part, {3, 0, 0}, {0, 0, 1, 0.5f});
  checkColor(*part, {2, 1, 0}, {1, 1, 1, 1});
}

TEST_CASE("glTF: node transforms (TRS, matrix, nested), mirrored ones keep faces outward", "[gltf][features]") {
  auto part = load(synthetic("transforms.gltf"));
  checkConsistent(*part);
  // 3 instances of the triangle + 4 of the tetrahedron; scene 1 (at x = 100) is not the default.
  CHECK(part->triangleCount() == 3 + 4 * 4);
  CHECK(near(part->boundsMin, glm::vec3(-1, -10, -10)));
  CHECK(near(part->boundsMax, glm::vec3(10, 10, 20)));

  std::vector<Triangle> flat, tetra;
  for (const auto& t : triangles(*part)) {
    const glm::vec3 c = (t[0] + t[1] + t[2]) / 3.0f;
    const bool tetraInstance = c.z < -5 || c.z > 15 || c.y > 5 || c.y < -5;
    (tetraInstance ? tetra : flat).push_back(t);
  }
  INFO("triangles:\n" << describe(triangles(*part)));
  // TRS under TRS: (p + (0,1,0)) scaled by 2, turned 90° about +Y, moved by (10,0,0). The matrix
  // node stretches y by 3 and moves z by 5. The mirrored one has its winding flipped: +Z still.
  CHECK(sameTriangles(flat, {{glm::vec3(10, 2, 0), glm::vec3(10, 2, -2), glm::vec3(10, 4, 0)},
                             {glm::vec3(0, 0, 5), glm::vec3(1, 0, 5), glm::vec3(0, 3, 5)},
                             {glm::vec3(0, 0, 0), glm::vec3(0, 1, 0), glm::vec3(-1, 0, 0)}}));

  // Each tetrahedron instance: 4 faces, each facing away from the instance's centre, and the
  // file's NORMALs turned with it (inverse transpose, so also under non-uniform scale).
  const glm::vec3 centres[4] = {{-0.25f, 0.25f, -9.75f},   // mirrored x, at z −10
                                {0.25f, 0.25f, 19.75f},    // matrix mirroring z, at z 20
                                {-0.25f, 9.75f, 0.25f},    // two mirrors, at y 10
                                {0.25f, -9.5f, 0.125f}};   // scaled (1, 2, 0.5), at y −10
  int perInstance[4] = {0, 0, 0, 0};
  for (const auto& t : tetra) {
    const glm::vec3 c = (t[0] + t[1] + t[2]) / 3.0f;
    int nearest = 0;
    for (int i = 1; i < 4; ++i)
      if (glm::length(c - centres[i]) < glm::length(c - centres[nearest])) nearest = i;
    ++perInstance[nearest];
    INFO("instance " << nearest << ", face centre (" << c.x << "," << c.y << "," << c.z << ")");
    CHECK(glm::dot(faceNormal(t), c - centres[nearest]) > 0);
  }
  for (int i = 0; i < 4; ++i) CHECK(perInstance[i] == 4);
  for (std::size_t i = 0; i + 2 < part->indices.size(); i += 3) {
    const Triangle t = {part->positions[part->indices[i]], part->positions[part->indices[i + 1]],
                        part->positions[part->indices[i + 2]]};
    const glm::vec3 geometric = glm::normalize(faceNormal(t));
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 n = part->normals[part->indices[i + k]];
      CHECK(glm::length(n) == Approx(1.0f).margin(1e-4));
      CHECK(glm::dot(n, geometric) > 0.999f);
    }
  }
}

TEST_CASE("glTF: morph targets become shape keys with world-space deltas", "[gltf][features][shape-keys]") {
  auto part = load(synthetic("morph.glb"));
  checkConsistent(*part);
  // "Long" on two meshes is one key; the flap's target has no name: target_0.
  std::set<std::string> names;
  for (const auto& key : part->shapeKeys) names.insert(key.name);
  CHECK(names == std::set<std::string>{"Long", "Tall", "target_0"});
  REQUIRE(part->shapeKeys.size() == 3);
  REQUIRE(part->findShapeKey("Long"));
  REQUIRE(part->findShapeKey("Tall"));
  REQUIRE(part->findShapeKey("target_0"));
  CHECK(part->findShapeKey("Long")->fileWeight == Approx(0.25f));
  CHECK(part->findShapeKey("Tall")->fileWeight == Approx(0.5f));
  CHECK(part->findShapeKey("target_0")->fileWeight == Approx(0.75f));
  // The file's weights are a preview only: the part is at weights 0.
  CHECK(near(part->boundsMin, glm::vec3(0, 0, 0)));
  CHECK(near(part->boundsMax, glm::vec3(6, 6, 1)));
  CHECK(triangles(*part).size() == 4);

  struct Vertex {
    glm::vec3 base, longDelta, tallDelta, target0Delta;
  };
  // World deltas: the body's node scales by 2, so its deltas double; translations do not move them.
  const std::vector<Vertex> vertices = {
      {{0, 0, 1}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, {{2, 0, 1}, {2, 0, 0}, {0, 0, 0}, {0, 0, 0}},
      {{2, 2, 1}, {2, 0, 0}, {0, 2, 0}, {0, 0, 0}}, {{0, 2, 1}, {0, 0, 0}, {0, 2, 0}, {0, 0, 0}},
      {{5, 0, 0}, {0, 0, -1}, {0, 0, 0}, {0, 0, 0}}, {{6, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}},
      {{5, 1, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}},  {{0, 5, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}},
      {{1, 5, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}},  {{0, 6, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 1}}};
  const std::vector<std::array<float, 3>> weightSets = {
      {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.5f, 0.5f, 0}, {-1, 2, 1}, {0.25f, -0.75f, 3}};
  for (const auto& w : weightSets) {
    INFO("Long " << w[0] << ", Tall " << w[1] << ", target_0 " << w[2]);
    const auto weights = weightsFor(*part, {{"Long", w[0]}, {"Tall", w[1]}, {"target_0", w[2]}});
    std::vector<glm::vec3> morphed;
    part->morphedPositions(weights, morphed);
    for (std::size_t v = 0; v < part->positions.size(); ++v) {
      const auto match = std::find_if(vertices.begin(), vertices.end(),
                                      [&](const Vertex& e) { return near(e.base, part->positions[v]); });
      INFO("render vertex " << v << " at (" << part->positions[v].x << "," << part->positions[v].y << ","
                            << part->positions[v].z << ")");
      REQUIRE(match != vertices.end());
      const glm::vec3 want = match->base + w[0] * match->longDelta + w[1] * match->tallDelta + w[2] * match->target0Delta;
      INFO("morphed (" << morphed[v].x << "," << morphed[v].y << "," << morphed[v].z << "), want (" << want.x << ","
                       << want.y << "," << want.z << ")");
      CHECK(near(morphed[v], want));
    }
  }
}

TEST_CASE("glTF: colour-attribute anchors and empty-node anchors", "[gltf][features][anchors]") {
  auto part = load(synthetic("anchors.glb"));
  checkConsistent(*part);
  std::set<std::string> colorAnchors, staticAnchors;
  for (const auto& a : part->colorAnchors) colorAnchors.insert(a.name);
  for (const auto& a : part->staticAnchors) staticAnchors.insert(a.name);
  // COLOR_0 is the paint layer, not an anchor; `_BEND` is a SCALAR attribute, not a colour layer.
  CHECK(colorAnchors == std::set<std::string>{"wheel_fl", "exhaust_pipe"});
  // The camera's node and the mesh's node are not anchors.
  CHECK(staticAnchors == std::set<std::string>{"exhaust", "mount"});

  glm::vec3 at;
  REQUIRE(part->anchorPosition("wheel_fl", {}, at));
  CHECK(near(at, glm::vec3(2, 0.5f, 3)));
  // Linear grey 0.3 (sRGB 0.58) counts as white (luminance ≥ 0.5), 0.15 (sRGB 0.42) does not.
  REQUIRE(part->anchorPosition("exhaust_pipe", {}, at));
  CHECK(near(at, glm::vec3(1.0f / 3, 2.0f / 3, 3)));
  // Colour anchors follow the shape keys.
  REQUIRE(part->anchorPosition("wheel_fl", weightsFor(*part, {{"Long", 1}}), at));
  CHECK(near(at, glm::vec3(3, 0.5f, 3)));
  REQUIRE(part->anchorPosition("exhaust_pipe", weightsFor(*part, {{"Long", 1}}), at));
  CHECK(near(at, glm::vec3(1.0f / 3, 2.0f / 3, 3)));
  // Static anchors at their world position (a child of the mesh's node takes its transform).
  REQUIRE(part->anchorPosition("exhaust", {}, at));
  CHECK(near(at, glm::vec3(0, 0.5f, -3)));
  REQUIRE(part->anchorPosition("mount", {}, at));
  CHECK(near(at, glm::vec3(1, 0, 3)));
  CHECK_FALSE(part->anchorPosition("camera", {}, at));
  CHECK_FALSE(part->anchorPosition("body", {}, at));

  // The paint layer: vertex i (x = i mod 3, y = i div 3) is (i/5, 0.5, 1 − i/5, 1) in the file.
  for (int i = 0; i < 6; ++i) checkColor(*part, {float(i % 3), float(i / 3), 3}, {i / 5.0f, 0.5f, 1 - i / 5.0f, 1});

  // What the front end sees: the key that moves wheel_fl's region, and none for exhaust_pipe.
  const mcl::ModelInfo info = mcl::engine::describePart(*part);
  const auto* wheel = info.findAnchor("wheel_fl");
  REQUIRE(wheel);
  CHECK(wheel->fromColorSet);
  CHECK(wheel->keysMovingRegion == std::vector<std::string>{"Long"});
  const auto* pipe = info.findAnchor("exhaust_pipe");
  REQUIRE(pipe);
  CHECK(pipe->keysMovingRegion.empty());
  const auto* exhaust = info.findAnchor("exhaust");
  REQUIRE(exhaust);
  CHECK_FALSE(exhaust->fromColorSet);
}

TEST_CASE("glTF: anchor names of colour attributes", "[gltf][features][anchors]") {
  using mcl::engine::anchorNameOfAttribute;
  CHECK(anchorNameOfAttribute("_WHEEL_FL") == "wheel_fl");
  CHECK(anchorNameOfAttribute("__X") == "_x");
  CHECK(anchorNameOfAttribute("_EXHAUST2") == "exhaust2");
  CHECK(anchorNameOfAttribute("POSITION").empty());
  CHECK(anchorNameOfAttribute("TEXCOORD_0").empty());
  CHECK(anchorNameOfAttribute("COLOR_0").empty());
  CHECK(anchorNameOfAttribute("_").empty());
  CHECK(anchorNameOfAttribute("").empty());
  // What the writer names an anchor's attribute reads back as the anchor (in lower case).
  namespace convention = mcl::engine::gltf_convention;
  for (const char* name : {"wheel_fl", "hitch", "_x", "mount_2"})
    CHECK(anchorNameOfAttribute(convention::attributeOfAnchor(name)) == name);
  CHECK(convention::unnamedTargetName(3) == "target_3");
}

TEST_CASE("glTF: .glb and .gltf are told apart by content, not by name", "[gltf][features]") {
  mcl::engine::LoadError error;
  const std::string glbBytes = mcl::test::readFile(synthetic("square_u32.glb"));
  auto fromGlb = mcl::engine::loadGltfBytes(glbBytes, "renamed.gltf", error);
  INFO(error.format());
  REQUIRE(fromGlb);
  CHECK(fromGlb->triangleCount() == 2);
  CHECK(fromGlb->path == "renamed.gltf");
  const std::string gltfText = mcl::test::readFile(synthetic("square_u16.gltf"));
  auto fromGltf = mcl::engine::loadGltfBytes(gltfText, "renamed.glb", error);
  INFO(error.format());
  REQUIRE(fromGltf);
  CHECK(fromGltf->triangleCount() == 2);
  // In memory and from the file: the same part.
  auto fromFile = load(synthetic("morph.glb"));
  auto fromMemory = mcl::engine::loadGltfBytes(mcl::test::readFile(synthetic("morph.glb")), synthetic("morph.glb"), error);
  REQUIRE(fromMemory);
  CHECK(fromMemory->positions == fromFile->positions);
  CHECK(fromMemory->indices == fromFile->indices);
  CHECK(fromMemory->shapeKeys.size() == fromFile->shapeKeys.size());
}

TEST_CASE("glTF: describeGltfFile is describePart of the loaded part", "[gltf][features]") {
  for (const char* name : {"anchors.glb", "morph.glb", "transforms.gltf"}) {
    INFO(name);
    mcl::engine::LoadError error;
    auto info = mcl::engine::describeGltfFile(synthetic(name), error);
    INFO(error.format());
    REQUIRE(info);
    const mcl::ModelInfo want = mcl::engine::describePart(*load(synthetic(name)));
    CHECK(info->shapeKeys == want.shapeKeys);
    CHECK(info->triangleCount == want.triangleCount);
    CHECK(info->vertexCount == want.vertexCount);
    CHECK(info->boundsMin == want.boundsMin);
    CHECK(info->boundsMax == want.boundsMax);
    REQUIRE(info->anchors.size() == want.anchors.size());
    for (std::size_t a = 0; a < want.anchors.size(); ++a) {
      CHECK(info->anchors[a].name == want.anchors[a].name);
      CHECK(info->anchors[a].position == want.anchors[a].position);
    }
  }
  mcl::engine::LoadError error;
  CHECK_FALSE(mcl::engine::describeGltfFile(synthetic("no_such_part.glb"), error));
  CHECK(error.notFound);
}

TEST_CASE("part files: the loader is chosen by extension, extensionless paths try .glb, .gltf, .dae",
          "[gltf][part-file]") {
  using mcl::engine::PartFormat;
  CHECK(mcl::engine::partFormatOf("parts/wheel.glb") == PartFormat::Gltf);
  CHECK(mcl::engine::partFormatOf("parts/wheel.GLTF") == PartFormat::Gltf);
  CHECK(mcl::engine::partFormatOf("parts/wheel.dae") == PartFormat::Collada);
  CHECK(mcl::engine::partFormatOf("parts/wheel.DAE") == PartFormat::Collada);
  CHECK(mcl::engine::partFormatOf("parts/wheel") == PartFormat::Collada);
  CHECK(std::string(mcl::engine::partFormatName(PartFormat::Gltf)) == "glTF");
  CHECK(std::string(mcl::engine::partFormatName(PartFormat::Collada)) == "COLLADA");
  CHECK(mcl::engine::partFileCandidates("parts/wheel") ==
        std::vector<std::string>{"parts/wheel.glb", "parts/wheel.gltf", "parts/wheel.dae"});

  mcl::engine::LoadError error;
  auto gltfPart = mcl::engine::loadPartFile(synthetic("transforms.gltf"), error);
  INFO(error.format());
  REQUIRE(gltfPart);
  CHECK(gltfPart->triangleCount() == 19);
  auto colladaPart =
      mcl::engine::loadPartFile(std::string(MCL_SOURCE_DIR) + "/tests/collada/fixtures/blender_morph.dae", error);
  INFO(error.format());
  REQUIRE(colladaPart);
  CHECK(colladaPart->findShapeKey("Long"));
  auto info = mcl::engine::describePartFile(synthetic("anchors.glb"), error);
  REQUIRE(info);
  CHECK(info->findAnchor("wheel_fl"));
}

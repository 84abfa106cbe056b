// One test per COLLADA feature the loader supports, on the hand-written files in fixtures/.
#include <algorithm>

#include <catch2/catch.hpp>

#include "collada_test_support.h"

using namespace collada_test;
using mcl::engine::Part;

namespace {

bool near(const glm::vec3& a, const glm::vec3& b, float tolerance = 1e-5f) {
  return glm::all(glm::lessThanEqual(glm::abs(a - b), glm::vec3(tolerance)));
}

// Triangles with a corner within the box [lo, hi] (the fixtures keep instances apart).
std::vector<std::array<glm::vec3, 3>> trianglesIn(const Part& part, glm::vec3 lo, glm::vec3 hi) {
  std::vector<std::array<glm::vec3, 3>> out;
  for (const auto& t : triangles(part, {}))
    if (glm::all(glm::greaterThanEqual(t[0], lo)) && glm::all(glm::lessThanEqual(t[0], hi))) out.push_back(t);
  return out;
}

double area(const std::vector<std::array<glm::vec3, 3>>& tris) {
  double sum = 0;
  for (const auto& t : tris) sum += 0.5 * glm::length(glm::cross(t[1] - t[0], t[2] - t[0]));
  return sum;
}

std::string describe(const glm::vec3& v) {
  return std::to_string(v.x) + " " + std::to_string(v.y) + " " + std::to_string(v.z);
}

}  // namespace

TEST_CASE("triangles with inputs at shared offsets keep normals and texcoords per corner", "[collada]") {
  const auto part = load(fixture("primitives.dae"));
  const auto quad = trianglesIn(*part, glm::vec3(-0.1f), glm::vec3(1.1f));
  REQUIRE(quad.size() == 2);
  CHECK(area(quad) == Approx(1.0));
  REQUIRE(part->texcoords.size() == part->positions.size());
  for (std::size_t v = 0; v < part->positions.size(); ++v) {
    if (part->positions[v].x > 1.1f) continue;
    INFO("vertex at " << describe(part->positions[v]));
    CHECK(near(part->normals[v], {0, 0, 1}));
    // The texcoords of the fixture are half the position.
    CHECK(part->texcoords[v].x == Approx(part->positions[v].x * 0.5f));
    CHECK(part->texcoords[v].y == Approx(part->positions[v].y * 0.5f));
  }
}

TEST_CASE("a concave polylist face is ear-clipped inside its outline", "[collada]") {
  const auto part = load(fixture("primitives.dae"));
  const auto ell = trianglesIn(*part, {9.9f, -0.1f, -0.1f}, {12.1f, 2.1f, 0.1f});
  REQUIRE(ell.size() == 4);
  CHECK(area(ell) == Approx(3.0));
  for (const auto& t : ell) {
    // Every triangle faces +Z like the outline, and none covers the notch x > 11, y > 1.
    CHECK(glm::cross(t[1] - t[0], t[2] - t[0]).z > 0);
    const glm::vec3 centroid = (t[0] + t[1] + t[2]) / 3.0f;
    CHECK_FALSE((centroid.x > 11.0f && centroid.y > 1.0f));
  }
}

TEST_CASE("normals are computed when the file has none", "[collada]") {
  const auto part = load(fixture("primitives.dae"));
  for (std::size_t v = 0; v < part->positions.size(); ++v)
    if (part->positions[v].x > 9.9f && part->positions[v].x < 12.1f) CHECK(near(part->normals[v], {0, 0, 1}));
}

TEST_CASE("polygons with holes keep the outer boundary; strips and fans wind consistently", "[collada]") {
  const auto part = load(fixture("primitives.dae"));
  const auto poly = trianglesIn(*part, {19.9f, -0.1f, -0.1f}, {22.1f, 2.1f, 0.1f});
  CHECK(poly.size() == 4);
  CHECK(area(poly) == Approx(1.0 + 4.0));
  const auto strip = trianglesIn(*part, {29.9f, -0.1f, -0.1f}, {31.1f, 1.1f, 0.1f});
  REQUIRE(strip.size() == 4);
  CHECK(area(strip) == Approx(2.0));
  for (const auto& t : strip) CHECK(glm::cross(t[1] - t[0], t[2] - t[0]).z > 0);
}

TEST_CASE("node transforms, instance_node, units and mirroring", "[collada]") {
  const auto part = load(fixture("transforms.dae"));
  REQUIRE(part->triangleCount() == 4);
  auto hasTriangle = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    for (const auto& t : triangles(*part, {}))
      for (int r = 0; r < 3; ++r)
        if (near(t[r], a, 1e-4f) && near(t[(r + 1) % 3], b, 1e-4f) && near(t[(r + 2) % 3], c, 1e-4f)) return true;
    return false;
  };
  // translate · rotate 90° about Z · scale 2, centimetres → metres
  CHECK(hasTriangle({10, 0, 0}, {10, 2, 0}, {8, 0, 0}));
  CHECK(hasTriangle({0, 20, 0}, {1, 20, 0}, {0, 21, 0}));   // <matrix>
  CHECK(hasTriangle({0, 0, -2}, {1, 0, -2}, {0, 1, -2}));   // parent · instance_node
  // Mirrored in x: the corners come in reverse order so the face keeps facing +Z.
  CHECK(hasTriangle({-30, 0, 0}, {-30, 1, 0}, {-31, 0, 0}));
  for (std::size_t i = 0; i + 2 < part->indices.size(); i += 3) {
    const glm::vec3 a = part->positions[part->indices[i]], b = part->positions[part->indices[i + 1]],
                    c = part->positions[part->indices[i + 2]];
    CHECK(glm::dot(glm::cross(b - a, c - a), part->normals[part->indices[i]]) > 0);
  }
  CHECK(near(part->boundsMin, {-31, 0, -2}, 1e-4f));
  CHECK(near(part->boundsMax, {10, 21, 0}, 1e-4f));
}

TEST_CASE("Z_UP files become Y-up with Blender's front (-Y) at +Z", "[collada]") {
  const auto part = load(fixture("blender_morph.dae"));
  // Blender (1, -2, 0) → (1, 0, 2); the apex (0, 0, 1) → (0, 1, 0).
  bool front = false, apex = false;
  for (const auto& p : part->positions) {
    front |= near(p, {1, 0, 2});
    apex |= near(p, {0, 1, 0});
  }
  CHECK(front);
  CHECK(apex);
}

TEST_CASE("a morph the scene never instances is found through its source (Blender)", "[collada]") {
  const auto part = load(fixture("blender_morph.dae"));
  REQUIRE(part->shapeKeys.size() == 2);
  CHECK(part->shapeKeys[0].name == "Long");  // the target geometry's name, not its id
  CHECK(part->shapeKeys[1].name == "Tall");
  CHECK(part->morphMethod == mcl::engine::MorphMethod::Normalized);
  CHECK(part->fileWeights() == std::vector<float>{0.25f, 0.0f});
  std::vector<glm::vec3> tall;
  part->morphedPositions({0.0f, 1.0f}, tall);
  bool apexRaised = false;
  for (const auto& p : tall) apexRaised |= near(p, {0, 2, 0});
  CHECK(apexRaised);
  // Weights outside [0, 1] extrapolate.
  std::vector<glm::vec3> shorter;
  part->morphedPositions({-1.0f, 0.0f}, shorter);
  bool front = false;
  for (const auto& p : shorter) front |= near(p, {1, 0, 1});
  CHECK(front);
}

TEST_CASE("RELATIVE morphs add the weighted target; X_UP is converted", "[collada]") {
  const auto part = load(fixture("relative_morph.dae"));
  REQUIRE(part->shapeKeys.size() == 1);
  CHECK(part->morphMethod == mcl::engine::MorphMethod::Relative);
  CHECK(part->shapeKeys[0].fileWeight == 0.5f);
  std::vector<glm::vec3> morphed;
  part->morphedPositions(part->fileWeights(), morphed);
  bool raised = false, side = false;
  for (const auto& p : morphed) {
    raised |= near(p, {0, 1, 0});  // base (0,0,0) + 0.5 · (2,0,0), X up → (0, 1, 0)
    side |= near(p, {-1, 0, 0});   // file (0,1,0) with X up
  }
  CHECK(raised);
  CHECK(side);
}

TEST_CASE("colour-set anchors: white positions, each once, moving with the shape keys", "[collada]") {
  const auto part = load(fixture("blender_morph.dae"));
  REQUIRE(part->colorAnchors.size() == 1);  // "Col" is the paint layer
  const auto& anchor = part->colorAnchors[0];
  CHECK(anchor.name == "wheel_front");
  // Positions 0 and 1; position 1 is white in one of its corners only.
  std::vector<std::uint32_t> positions;
  for (auto v : anchor.vertices) positions.push_back(part->positionIndex[v]);
  std::sort(positions.begin(), positions.end());
  CHECK(positions == std::vector<std::uint32_t>{0, 1});
  glm::vec3 at;
  REQUIRE(part->anchorPosition("wheel_front", {}, at));
  CHECK(near(at, {0, 0, 2}));
  REQUIRE(part->anchorPosition("wheel_front", {1.0f, 0.0f}, at));
  CHECK(near(at, {0, 0, 3}));
  REQUIRE(part->anchorPosition("wheel_front", part->fileWeights(), at));
  CHECK(near(at, {0, 0, 2.25f}));
  CHECK_FALSE(part->anchorPosition("nonexistent", {}, at));
}

TEST_CASE("the paint layer gives the vertex colours", "[collada]") {
  const auto part = load(fixture("blender_morph.dae"));
  std::size_t red = 0, white = 0;
  for (const auto& c : part->colors) {
    if (near(glm::vec3(c), {1, 0, 0})) ++red;
    if (near(glm::vec3(c), {1, 1, 1})) ++white;
  }
  CHECK(red > 0);
  CHECK(white > 0);
  CHECK(red + white == part->colors.size());
}

TEST_CASE("named empty nodes are static anchors; cameras and joints are not", "[collada]") {
  const auto part = load(fixture("blender_morph.dae"));
  REQUIRE(part->staticAnchors.size() == 1);
  CHECK(part->staticAnchors[0].name == "exhaust");
  CHECK(near(part->staticAnchors[0].position, {0, 0.5f, -3}));
  glm::vec3 at;
  REQUIRE(part->anchorPosition("exhaust", {1.0f, 1.0f}, at));
  CHECK(near(at, {0, 0.5f, -3}));
}

TEST_CASE("colour sets in <vertices>, RGBA and RGB, name their anchors", "[collada]") {
  const std::string body = R"(
<library_geometries><geometry id="g" name="g"><mesh>
  <source id="p"><float_array id="pa" count="12">0 0 0 1 0 0 0 1 0 1 1 0</float_array>
    <technique_common><accessor source="#pa" count="4" stride="3"/></technique_common></source>
  <source id="hook" name="hook"><float_array id="ha" count="16">1 1 1 1  0 0 0 1  0 0 0 1  1 1 1 0.5</float_array>
    <technique_common><accessor source="#ha" count="4" stride="4"/></technique_common></source>
  <source id="paint" name="paint"><float_array id="ca" count="12">0 0 1 0 0 1 0 0 1 0 0 1</float_array>
    <technique_common><accessor source="#ca" count="4" stride="3"/></technique_common></source>
  <vertices id="v"><input semantic="POSITION" source="#p"/><input semantic="COLOR" source="#hook"/></vertices>
  <triangles count="2"><input semantic="VERTEX" source="#v" offset="0"/><input semantic="COLOR" source="#paint" offset="0" set="1"/>
    <p>0 1 3 0 3 2</p></triangles>
</mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#s"/></scene>)";
  mcl::engine::LoadError error;
  const auto part = mcl::engine::loadColladaText(document(body), "vertices_colors.dae", error);
  INFO(error.format());
  REQUIRE(part);
  REQUIRE(part->colorAnchors.size() == 1);
  CHECK(part->colorAnchors[0].name == "hook");  // "paint" is the paint layer even though it is not set 0
  glm::vec3 at;
  REQUIRE(part->anchorPosition("hook", {}, at));
  CHECK(near(at, {0.5f, 0.5f, 0}));  // positions 0 and 3
  for (const auto& c : part->colors) CHECK(near(glm::vec3(c), {0, 0, 1}));
}

TEST_CASE("numbers parse exactly as the C library reads them, decimal commas included", "[collada]") {
  const std::vector<std::string> tokens = {"0.1", "-2.5e-3", "+7", "1e+2", "3.14159265358979", "-0", ".5", "5.",
                                           "123456789012345678901234", "1.17549435e-38", "0.000001234567", "2E3"};
  std::string values;
  for (const auto& t : tokens) values += t + " ";
  values += "1,25 0 0";  // a 3ds Max locale writes commas; the last token is padding for the triple
  const std::size_t count = tokens.size() + 3;
  const std::string body = R"(
<library_geometries><geometry id="g"><mesh>
  <source id="p"><float_array id="pa" count=")" + std::to_string(count) + R"(">)" + values + R"(</float_array>
    <technique_common><accessor source="#pa" count=")" + std::to_string(count / 3) + R"(" stride="3"/></technique_common></source>
  <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
  <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
  <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>3 4 0</p></triangles>
</mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#s"/></scene>)";
  mcl::engine::LoadError error;
  const auto part = mcl::engine::loadColladaText(document(body), "numbers.dae", error);
  INFO(error.format());
  REQUIRE(part);
  std::vector<float> parsed(count, 0.0f);
  for (std::size_t v = 0; v < part->positions.size(); ++v)
    for (int c = 0; c < 3; ++c) parsed[part->positionIndex[v] * 3 + std::size_t(c)] = part->positions[v][c];
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    INFO(tokens[i]);
    CHECK(parsed[i] == std::strtof(tokens[i].c_str(), nullptr));
  }
  CHECK(parsed[tokens.size()] == 1.25f);
}

TEST_CASE("shape keys carry normal deltas that turn the normals with the faces", "[collada]") {
  const auto part = load(fixture("relative_morph.dae"));
  REQUIRE(part->shapeKeys.size() == 1);
  const auto& key = part->shapeKeys[0];
  REQUIRE(key.normalDeltas.size() == part->positions.size());
  std::vector<glm::vec3> morphed;
  part->morphedPositions({1.0f}, morphed);
  const glm::vec3 face = glm::normalize(glm::cross(morphed[part->indices[1]] - morphed[part->indices[0]],
                                                   morphed[part->indices[2]] - morphed[part->indices[0]]));
  for (std::size_t v = 0; v < part->positions.size(); ++v) {
    CHECK_FALSE(near(part->normals[v], face, 1e-3f));  // the key does turn the face
    CHECK(near(glm::normalize(part->normals[v] + key.normalDeltas[v]), face, 1e-5f));
  }
}

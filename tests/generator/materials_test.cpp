// Materials from parts to output (docs/parts.md, "Materials"; docs/generator.md, "Materials" and
// "Wear"): the COLLADA and glTF readers, the generated materials with finish(), the glTF and OBJ
// writers, and procedural wear. (glTF-Validator checks these outputs new and worn with the other
// fixtures in generator_test.cpp.)
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <set>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "generator_support.h"
#include "mcl/engine/collada.h"
#include "mcl/engine/export.h"
#include "mcl/engine/gltf.h"

using namespace mcl::engine;
using mcl::test::fixturePath;
using mcl::test::generateOrFail;
using mcl::test::loadFixture;

namespace {

const PartMaterial* findMaterial(const Part& part, const std::string& name) {
  for (const auto& m : part.materials)
    if (m.material.name == name) return &m;
  return nullptr;
}

std::size_t trianglesOf(const Part& part, const std::string& name) {
  std::size_t total = 0;
  for (const auto& range : part.materialRanges)
    if (part.materials[range.material].material.name == name) total += range.triangleCount;
  return total;
}

const Material* sceneMaterial(const Scene& scene, const std::string& name) {
  for (const auto& m : scene.materials)
    if (m.name == name) return &m;
  return nullptr;
}

nlohmann::json glbJson(const std::string& bytes) {
  std::uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  return nlohmann::json::parse(bytes.substr(20, length));
}

const SceneMesh& meshNamed(const Scene& scene, const std::string& name) {
  for (const auto& mesh : scene.meshes)
    if (mesh.name == name) return mesh;
  FAIL("no mesh " << name);
  return scene.meshes.front();
}

// The colours of the vertices of `mesh` used by surfaces of class `c`.
std::vector<glm::vec4> colorsOfClass(const Scene& scene, const SceneMesh& mesh, MaterialClass c) {
  std::vector<glm::vec4> out;
  for (const auto& surface : mesh.surfaces)
    if (scene.materials[surface.material].materialClass == c)
      for (std::uint32_t i = surface.firstIndex; i < surface.firstIndex + surface.indexCount; ++i)
        out.push_back(mesh.colors[mesh.indices[i]]);
  return out;
}

GenerationRequest withWear(double wear, std::uint64_t seed = 7) {
  GenerationRequest request;
  request.values.push_back({"wear", wear});
  request.seed = seed;
  return request;
}

}  // namespace

TEST_CASE("COLLADA parts: materials by name, with their effects' factors", "[materials][collada]") {
  LoadError error;
  const auto part = loadColladaFile(fixturePath("parts/materials_box.dae"), error);
  INFO(error.format());
  REQUIRE(part);
  REQUIRE(part->materials.size() == 5);  // four bound, and paint for the sides
  const auto* glass = findMaterial(*part, "Glass.Windshield");
  REQUIRE(glass);
  CHECK(glass->material.materialClass == MaterialClass::Glass);  // the first word, any case
  CHECK(glass->material.baseColor.a == Approx(0.25f));         // A_ONE: transparent.a × transparency
  CHECK(glass->material.alphaMode == AlphaMode::Blend);
  CHECK(glass->material.ior == Approx(1.52f));
  CHECK(glass->material.roughness == Approx(std::pow(2.0f / 402.0f, 0.25f)));
  const auto* chrome = findMaterial(*part, "chrome.grille");
  REQUIRE(chrome);
  CHECK(chrome->material.materialClass == MaterialClass::Chrome);
  const auto* decal = findMaterial(*part, "Decal");
  REQUIRE(decal);
  CHECK(decal->material.materialClass == MaterialClass::Ordinary);
  CHECK(decal->ignoredTextures);
  CHECK(decal->material.emissive.r == Approx(0.1f));
  const auto* rubber = findMaterial(*part, "rubber");
  REQUIRE(rubber);
  CHECK(rubber->material.baseColor.a == Approx(1.0f));  // RGB_ZERO with a black colour: opaque
  CHECK(rubber->material.alphaMode == AlphaMode::Opaque);
  CHECK(findMaterial(*part, "paint"));
  CHECK(trianglesOf(*part, "paint") == 4);
  CHECK(trianglesOf(*part, "Glass.Windshield") == 2);
  // The ranges are contiguous and cover every triangle once.
  std::uint32_t next = 0;
  for (const auto& range : part->materialRanges) {
    CHECK(range.firstTriangle == next);
    next += range.triangleCount;
  }
  CHECK(next == part->triangleCount());
}

TEST_CASE("COLLADA corpus: a phong effect bound through instance_material", "[materials][collada][corpus]") {
  LoadError error;
  const auto part = loadColladaFile(std::string(MCL_SHARED_CORPUS) + "/assimp-collada/cube_triangulate.dae", error);
  INFO(error.format());
  REQUIRE(part);
  REQUIRE(part->materials.size() == 1);
  const Material& blue = part->materials[0].material;
  CHECK(blue.name == "Blue");
  CHECK(blue.materialClass == MaterialClass::Ordinary);
  CHECK(blue.baseColor.b == Approx(0.870588f));
  CHECK(blue.baseColor.a == Approx(1.0f));  // transparent 0 0 0 1 × 1 with A_ONE: opaque
  CHECK(blue.roughness == Approx(std::pow(2.0f / 18.0f, 0.25f)));
  CHECK(part->materialRanges.size() == 1);
  CHECK(part->materialRanges[0].triangleCount == part->triangleCount());
}

TEST_CASE("glTF corpus: materials with glTF's default factors", "[materials][gltf][corpus]") {
  LoadError error;
  const auto part = loadGltfFile(std::string(MCL_SHARED_CORPUS) + "/assimp-gltf2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb", error);
  INFO(error.format());
  REQUIRE(part);
  const auto* m = findMaterial(*part, "Material_20");
  REQUIRE(m);
  CHECK(m->material.baseColor.r == Approx(0.85f));
  CHECK(m->material.metallic == 0.0f);
  CHECK(m->material.roughness == 1.0f);  // roughnessFactor left out: 1
  std::size_t total = 0;
  for (const auto& range : part->materialRanges) total += range.triangleCount;
  CHECK(total == part->triangleCount());
}

TEST_CASE("a part without materials is all paint", "[materials]") {
  const auto loaded = loadFixture("colors.mcl");
  REQUIRE(loaded.compiled);
  const Scene scene = generateOrFail(loaded);
  REQUIRE(scene.materials.size() == 1);
  CHECK(scene.materials[0].name == "paint");
  CHECK(scene.materials[0].materialClass == MaterialClass::Paint);
  CHECK(scene.materials[0].clearcoat == 1.0f);  // Gloss
  for (const auto& mesh : scene.meshes) {
    REQUIRE(mesh.surfaces.size() == 1);
    CHECK(mesh.surfaces[0].indexCount == mesh.indices.size());
  }
}

TEST_CASE("generated materials: classes, finish() scoped innermost-first, paint colours", "[materials]") {
  const auto loaded = loadFixture("materials.mcl");
  INFO(mcl::test::describe(loaded.diagnostics));
  REQUIRE(loaded.compiled);
  const Scene scene = generateOrFail(loaded);
  const Material* matte = sceneMaterial(scene, "paint.matte");
  REQUIRE(matte);
  CHECK(matte->roughness == Approx(0.85f));
  CHECK(matte->clearcoat == 0.0f);
  const Material* custom = sceneMaterial(scene, "paint.custom");  // the ball's own finish wins
  REQUIRE(custom);
  CHECK(custom->roughness == Approx(0.2f));
  CHECK(custom->metallic == Approx(0.9f));
  CHECK(custom->clearcoat == Approx(0.5f));
  const Material* glass = sceneMaterial(scene, "glass");
  REQUIRE(glass);
  CHECK(glass->alphaMode == AlphaMode::Blend);
  CHECK(glass->baseColor.a <= 0.3f);
  CHECK(sceneMaterial(scene, "chrome")->metallic == 1.0f);
  CHECK(sceneMaterial(scene, "rubber")->roughness >= 0.8f);
  // An ordinary material keeps its name and factors.
  const Material* decal = sceneMaterial(scene, "Decal");
  REQUIRE(decal);
  CHECK(decal->emissive.r == Approx(0.1f));
  // The paint layer colours only paint surfaces: glass stays white (its material tints it).
  const SceneMesh& box = meshNamed(scene, "Box");
  for (const auto& c : colorsOfClass(scene, box, MaterialClass::Paint)) CHECK(glm::vec3(c) == Colors{}.primary);
  for (const auto& c : colorsOfClass(scene, box, MaterialClass::Glass)) CHECK(glm::vec3(c) == glm::vec3(1.0f));
}

TEST_CASE("the .glb holds the materials, one primitive per material", "[materials][export]") {
  const auto loaded = loadFixture("materials.mcl");
  REQUIRE(loaded.compiled);
  const Scene scene = generateOrFail(loaded);
  std::string bytes;
  writeGlb(scene, {}, bytes);
  const auto json = glbJson(bytes);
  REQUIRE(json["materials"].size() == scene.materials.size());
  for (const auto& mesh : json["meshes"]) {
    std::set<std::size_t> used;
    for (const auto& primitive : mesh["primitives"]) {
      REQUIRE(primitive.contains("material"));
      CHECK(used.insert(primitive["material"].get<std::size_t>()).second);  // each once per mesh
      CHECK(primitive["attributes"] == mesh["primitives"][0]["attributes"]);  // shared vertices
    }
  }
  const auto& extensions = json["extensionsUsed"];
  CHECK(std::find(extensions.begin(), extensions.end(), "KHR_materials_clearcoat") != extensions.end());
  CHECK(std::find(extensions.begin(), extensions.end(), "KHR_materials_ior") != extensions.end());
  const auto& glass = json["materials"][std::size_t(sceneMaterial(scene, "glass") - scene.materials.data())];
  CHECK(glass["alphaMode"] == "BLEND");
  CHECK(glass["doubleSided"] == true);
}

TEST_CASE("OBJ export writes usemtl groups and a .mtl", "[materials][export]") {
  const auto loaded = loadFixture("materials.mcl");
  REQUIRE(loaded.compiled);
  const Scene scene = generateOrFail(loaded);
  std::string obj, mtl;
  writeObj(scene, obj, "out/car.mtl");
  writeMtl(scene, mtl);
  CHECK(obj.find("mtllib car.mtl\n") != std::string::npos);
  CHECK(materialLibraryPath("out/car.obj") == "out/car.mtl");
  for (const auto& m : scene.materials) {
    CHECK(obj.find("usemtl " + m.name + "\n") != std::string::npos);
    CHECK(mtl.find("newmtl " + m.name + "\n") != std::string::npos);
  }
  const std::size_t glass = mtl.find("newmtl glass\n");
  REQUIRE(glass != std::string::npos);
  const std::string block = mtl.substr(glass, mtl.find("newmtl", glass + 1) - glass);
  CHECK(block.find("\nd 0.25\n") != std::string::npos);  // the modelled opacity, below the class's 0.3
  CHECK(block.find("\nPm 0\n") != std::string::npos);
  CHECK(mtl.find("\nPm 1\n") != std::string::npos);  // chrome
}

TEST_CASE("wear is deterministic for a seed and 0 changes nothing", "[materials][wear]") {
  const auto loaded = loadFixture("materials.mcl");
  REQUIRE(loaded.compiled);
  std::string plain, none, a, b;
  writeGlb(generateOrFail(loaded, GenerationRequest{}), {}, plain);
  writeGlb(generateOrFail(loaded, withWear(0)), {}, none);
  CHECK(plain == none);
  writeGlb(generateOrFail(loaded, withWear(0.7)), {}, a);
  writeGlb(generateOrFail(loaded, withWear(0.7)), {}, b);
  CHECK(a == b);
  CHECK(a != plain);
  // Worn paint is rougher, with less clearcoat.
  const Scene worn = generateOrFail(loaded, withWear(1));
  CHECK(sceneMaterial(worn, "paint.matte")->roughness > 0.85f);
  CHECK(sceneMaterial(worn, "paint.custom")->clearcoat < 0.5f);
}

TEST_CASE("--randomize leaves the built-in wear new; a declared wear is drawn", "[materials][wear]") {
  GenerationRequest randomized;
  randomized.randomize = true;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    randomized.seed = seed;
    std::string drawn, plain;
    const auto builtIn = loadFixture("materials.mcl");
    REQUIRE(builtIn.compiled);
    writeGlb(generateOrFail(builtIn, randomized), {}, drawn);
    GenerationRequest unworn = randomized;
    unworn.values.push_back({"wear", 0});
    writeGlb(generateOrFail(builtIn, unworn), {}, plain);
    CHECK(drawn == plain);  // a randomized 1.1 file gives the vehicle it always gave
  }
  // Declared, it is drawn like any other attribute: some seed gives a worn box.
  const auto declared = loadFixture("declared_wear.mcl");
  REQUIRE(declared.compiled);
  bool worn = false;
  for (std::uint64_t seed = 1; seed <= 4 && !worn; ++seed) {
    randomized.seed = seed;
    GenerationRequest unworn = randomized;
    unworn.values.push_back({"wear", 0});
    std::string drawn, plain;
    writeGlb(generateOrFail(declared, randomized), {}, drawn);
    writeGlb(generateOrFail(declared, unworn), {}, plain);
    worn = drawn != plain;
  }
  CHECK(worn);
}

TEST_CASE("rust only at edges of 45 degrees or more, and only on paint, metal and chrome", "[materials][wear]") {
  const auto loaded = loadFixture("materials.mcl");  // both parts above the dirt line
  REQUIRE(loaded.compiled);
  const Scene fresh = generateOrFail(loaded, withWear(0));
  const Scene worn = generateOrFail(loaded, withWear(1));
  // The smooth ball (faces meet at about 10°) gets faded paint, the same on every vertex: no rust.
  const SceneMesh& ball = meshNamed(worn, "Ball");
  for (const auto& c : ball.colors) CHECK(c == ball.colors.front());
  const glm::vec3 fadedPrimary(ball.colors.front());
  CHECK(fadedPrimary != Colors{}.primary);
  // Every corner of the box lies on a 90° edge: its paint and chrome rust, glass and rubber not.
  const SceneMesh& box = meshNamed(worn, "Box");
  const SceneMesh& newBox = meshNamed(fresh, "Box");
  for (const auto& c : colorsOfClass(worn, box, MaterialClass::Paint)) CHECK(glm::vec3(c) != fadedPrimary);
  const auto chrome = colorsOfClass(worn, box, MaterialClass::Chrome);
  REQUIRE(!chrome.empty());
  for (const auto& c : chrome) CHECK(c.r > c.b);  // reddish brown
  CHECK(colorsOfClass(worn, box, MaterialClass::Glass) == colorsOfClass(fresh, newBox, MaterialClass::Glass));
  CHECK(colorsOfClass(worn, box, MaterialClass::Rubber) == colorsOfClass(fresh, newBox, MaterialClass::Rubber));
}

TEST_CASE("dirt darkens low surfaces only", "[materials][wear]") {
  const auto loaded = loadFixture("low_box.mcl");
  REQUIRE(loaded.compiled);
  const Scene fresh = generateOrFail(loaded, withWear(0));
  const Scene worn = generateOrFail(loaded, withWear(0.5, 3));
  const SceneMesh& box = meshNamed(worn, "Box");
  const SceneMesh& newBox = meshNamed(fresh, "Box");
  bool lowDarker = false;
  for (std::size_t v = 0; v < box.positions.size(); ++v) {
    const auto klass = [&](std::size_t vertex) {
      for (const auto& s : worn.meshes[0].surfaces)
        for (std::uint32_t i = s.firstIndex; i < s.firstIndex + s.indexCount; ++i)
          if (box.indices[i] == vertex) return worn.materials[s.material].materialClass;
      return MaterialClass::Paint;
    };
    if (klass(v) != MaterialClass::Rubber) continue;  // neither faded nor rusting: dirt alone
    const float before = newBox.colors[v].g, after = box.colors[v].g;
    if (box.positions[v].y == 0.0f) lowDarker = lowDarker || after < before;
  }
  CHECK(lowDarker);
  // The glass front above the dirt line (y = 1 of a 1.5 m vehicle) is untouched.
  CHECK(colorsOfClass(worn, box, MaterialClass::Glass) == colorsOfClass(fresh, newBox, MaterialClass::Glass));
}

// MCL 1.2 in the generator: arguments flowing into parametric rules (numbers, bools, models
// rendered and snapped to), enum attributes (by name, randomized) and rotate().
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "generator_support.h"
#include "mcl/engine/export.h"
#include <nlohmann/json.hpp>

using namespace mcl;
using namespace mcl::engine;
using mcl::test::generateOrFail;
using mcl::test::loadFixture;
using mcl::test::meshNamed;
using mcl::test::requireCompiled;
using mcl::test::worldPosition;

namespace {

GenerationRequest withValues(std::vector<AttributeValue> values) {
  GenerationRequest request;
  request.values = std::move(values);
  return request;
}

GenerationRequest layout(const std::string& name) { return withValues({{"layout", 0, name}}); }

// `p` turned about +Y by `degrees` (right-handed: +Z towards +X).
glm::vec3 yawed(glm::vec3 p, double degrees) {
  const double a = degrees * 3.14159265358979323846 / 180.0;
  return {static_cast<float>(p.x * std::cos(a) + p.z * std::sin(a)), p.y,
          static_cast<float>(-p.x * std::sin(a) + p.z * std::cos(a))};
}

void requireSamePoints(const Scene& scene, const SceneMesh& mesh, const Scene& expectedScene, const SceneMesh& expected,
                       glm::vec3 (*map)(glm::vec3, double), double degrees) {
  REQUIRE(mesh.positions.size() == expected.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const glm::vec3 got = worldPosition(scene, mesh, v);
    const glm::vec3 want = map(worldPosition(expectedScene, expected, v), degrees);
    for (int c = 0; c < 3; ++c) CHECK(got[c] == Approx(want[c]).margin(1e-5));
  }
}

glm::vec3 reflected(glm::vec3 p, double) { return {-p.x, p.y, p.z}; }

}  // namespace

TEST_CASE("a parametric rule generates what the same rules written out in 1.1 generate", "[generator][params]") {
  const auto parametric = loadFixture("params.mcl");
  const auto expanded = loadFixture("params_expanded.mcl");
  requireCompiled(parametric);
  requireCompiled(expanded);
  for (double stretch : {0.0, 0.6})
    for (double wheels : {1.0, 3.0}) {
      const auto request = withValues({{"stretch", stretch}, {"wheels", wheels}});
      const Scene a = generateOrFail(parametric, request), b = generateOrFail(expanded, request);
      REQUIRE(a.meshes.size() == b.meshes.size());
      // The rear axle renders its wheel `wheels` times, the front one once, snapped to the anchor.
      CHECK(a.meshes.size() == 3 + static_cast<std::size_t>(wheels));
      for (std::size_t m = 0; m < a.meshes.size(); ++m) {
        CHECK(a.meshes[m].name == b.meshes[m].name);
        REQUIRE(a.meshes[m].positions.size() == b.meshes[m].positions.size());
        for (std::size_t v = 0; v < a.meshes[m].positions.size(); ++v) {
          const glm::vec3 p = worldPosition(a, a.meshes[m], v), q = worldPosition(b, b.meshes[m], v);
          for (int c = 0; c < 3; ++c) CHECK(p[c] == q[c]);
        }
      }
      // Node names stay the rules' names.
      CHECK(a.nodes[a.meshes[1].node].name == "Tread");
    }
}

TEST_CASE("an enum attribute is set by name, checked against its values and randomized over them", "[generator][enum]") {
  const auto loaded = loadFixture("enums.mcl");
  requireCompiled(loaded);
  auto names = [](const Scene& scene) {
    std::vector<std::string> out;
    for (const auto& m : scene.meshes) out.push_back(m.name);
    return out;
  };
  CHECK(names(generateOrFail(loaded)) == std::vector<std::string>{"Tyre", "Tyre"});  // default coupe
  CHECK(names(generateOrFail(loaded, withValues({{"style", 0, "sedan"}}))) == std::vector<std::string>{"Body", "Tyre"});
  CHECK(names(generateOrFail(loaded, withValues({{"style", 0, "wagon"}}))) == std::vector<std::string>{"Tyre"});

  Generator generator(loaded.compiled);
  Scene scene;
  std::vector<Diagnostic> errors;
  CHECK_FALSE(generator.generate(withValues({{"style", 0, "wagn"}}), scene, errors));
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].code == "MCL201");
  CHECK(errors[0].message == "enum attribute 'style' has no value 'wagn'; its values are 'sedan', 'coupe', 'wagon'; did you mean 'wagon'?");
  errors.clear();
  CHECK_FALSE(generator.generate(withValues({{"style", 3}}), scene, errors));
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].message.find("is not the index of one of its values ('sedan', 'coupe', 'wagon')") != std::string::npos);

  std::vector<int> seen(3, 0);
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    GenerationRequest request;
    request.randomize = true;
    request.seed = seed;
    std::vector<double> values;
    REQUIRE(loaded.compiled->resolveAttributes(request, values, errors));
    REQUIRE(values.size() == 6);  // style, the built-in sizes and wear, the body's shape key
    REQUIRE((values[0] == 0 || values[0] == 1 || values[0] == 2));
    ++seen[static_cast<std::size_t>(values[0])];
  }
  for (int count : seen) CHECK(count >= 10);  // uniform over three values: about 20 each
}

// Reads files from disk, with `prefix` put before the text of `root`.
class PrependingLoader final : public SourceLoader {
 public:
  PrependingLoader(std::string root, std::string prefix) : root_(std::move(root)), prefix_(std::move(prefix)) {}
  std::optional<std::string> read(const std::string& path) override {
    auto text = disk_.read(path);
    if (text && path == root_) *text = prefix_ + *text;
    return text;
  }

 private:
  FileSystemLoader disk_;
  std::string root_, prefix_;
};

TEST_CASE("adding an enum attribute leaves the randomized values of the others as they were", "[generator][enum]") {
  const auto without = loadFixture("params.mcl");
  requireCompiled(without);
  PartCache parts;
  PrependingLoader loader(mcl::test::fixturePath("params.mcl"), "attr enum tint (red, green, blue);\n");
  AnalysisOptions options;
  options.models = &parts;
  const auto program = analyze(mcl::test::fixturePath("params.mcl"), loader, options);
  std::vector<Diagnostic> diagnostics;
  const auto with = CompiledProgram::compile(*program, partSource(parts), diagnostics);
  INFO(mcl::test::describe(diagnostics));
  REQUIRE(with);
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    GenerationRequest request;
    request.randomize = true;
    request.seed = seed;
    std::vector<double> a, b;
    std::vector<Diagnostic> errors;
    REQUIRE(without.compiled->resolveAttributes(request, a, errors));
    REQUIRE(with->resolveAttributes(request, b, errors));
    REQUIRE(b.size() == a.size() + 1);  // tint comes first: declared attributes in source order
    for (std::size_t i = 0; i < a.size(); ++i) CHECK(a[i] == b[i + 1]);
  }
}

TEST_CASE("rotate turns a container about its parent's origin, with anchors, mirror and nesting", "[generator][rotate]") {
  const auto loaded = loadFixture("rotate.mcl");
  requireCompiled(loaded);
  const Scene plain = generateOrFail(loaded, layout("plain"));
  const SceneMesh& body = meshNamed(plain, "Body");

  SECTION("yaw about +Y") {
    const Scene turned = generateOrFail(loaded, layout("turned"));
    requireSamePoints(turned, meshNamed(turned, "Body"), plain, body, yawed, 90);
  }
  SECTION("a part snapped to an anchor of a turned part lands on the turned anchor") {
    const Scene snapped = generateOrFail(loaded, layout("snapped"));
    const SceneNode& wheel = snapped.nodes[mcl::test::nodeOf(snapped, "Show")];
    const glm::vec3 anchor = yawed({0.5f, 0.2f, 0.6f}, 30);  // wheel_fl of the unturned body
    for (int c = 0; c < 3; ++c) CHECK(wheel.origin[c] == Approx(anchor[c]).margin(1e-6));
    // The tyre turns with the container it is snapped in: its points around the anchor are the
    // unturned tyre's (snap.mcl snaps it plainly) turned by 30 degrees.
    const auto unturned = loadFixture("snap.mcl");
    const Scene reference = generateOrFail(unturned);
    const SceneMesh& tyre = meshNamed(snapped, "Tyre");
    const SceneMesh& plainTyre = meshNamed(reference, "Tyre");
    REQUIRE(tyre.positions.size() == plainTyre.positions.size());
    for (std::size_t v = 0; v < tyre.positions.size(); ++v) {
      const glm::vec3 want = yawed(plainTyre.positions[v], 30);
      for (int c = 0; c < 3; ++c) CHECK(tyre.positions[v][c] == Approx(want[c]).margin(1e-5));
    }
  }
  SECTION("the mirror of a rotation is the rotation the other way on the other side") {
    const Scene scene = generateOrFail(loaded, layout("mirrored"));
    const SceneMesh& mirrored = meshNamed(scene, "Body", 0);
    const SceneMesh& direct = meshNamed(scene, "Body", 1);
    CHECK(scene.nodes[mirrored.node].mirrored);
    requireSamePoints(scene, mirrored, scene, direct, reflected, 0);
    requireSamePoints(scene, direct, plain, body, yawed, 30);
  }
  SECTION("nested rotations add up") {
    const Scene nested = generateOrFail(loaded, layout("nested"));
    requireSamePoints(nested, meshNamed(nested, "Body"), plain, body, yawed, 90);
  }
  SECTION("pitch turns +Z, the front, towards -Y") {
    const Scene tilted = generateOrFail(loaded, layout("tilted"));
    const SceneMesh& mesh = meshNamed(tilted, "Body");
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      const glm::vec3 p = worldPosition(plain, body, v), q = worldPosition(tilted, mesh, v);
      CHECK(q.x == Approx(p.x).margin(1e-5));
      CHECK(q.y == Approx(-p.z).margin(1e-5));
      CHECK(q.z == Approx(p.y).margin(1e-5));
    }
  }
}

namespace {

// The bounds of the first mesh named `mesh` in a .glb: its POSITION accessor's min and max.
std::pair<glm::vec3, glm::vec3> glbBounds(const Scene& scene, const std::string& mesh) {
  std::string bytes;
  writeGlb(scene, {}, bytes);
  REQUIRE(bytes.size() > 20);
  std::uint32_t jsonLength = 0;
  std::memcpy(&jsonLength, bytes.data() + 12, 4);
  const auto json = nlohmann::json::parse(bytes.substr(20, jsonLength));
  for (const auto& m : json["meshes"])
    if (m["name"] == mesh) {
      const auto& accessor = json["accessors"][m["primitives"][0]["attributes"]["POSITION"].get<std::size_t>()];
      glm::vec3 lo, hi;
      for (int c = 0; c < 3; ++c) {
        lo[c] = accessor["min"][c].get<float>();
        hi[c] = accessor["max"][c].get<float>();
      }
      return {lo, hi};
    }
  FAIL("no mesh " << mesh << " in the .glb");
  return {};
}

}  // namespace

TEST_CASE("a turned part is written turned into the .glb", "[generator][rotate][export]") {
  const auto loaded = loadFixture("rotate.mcl");
  requireCompiled(loaded);
  const auto [plainLo, plainHi] = glbBounds(generateOrFail(loaded, layout("plain")), "Body");
  const auto [turnedLo, turnedHi] = glbBounds(generateOrFail(loaded, layout("turned")), "Body");
  // A quarter turn to the left: x' = z, z' = -x; the container's origin (the node) stays at 0.
  CHECK(turnedLo.x == Approx(plainLo.z).margin(1e-5));
  CHECK(turnedHi.x == Approx(plainHi.z).margin(1e-5));
  CHECK(turnedLo.y == Approx(plainLo.y).margin(1e-5));
  CHECK(turnedLo.z == Approx(-plainHi.x).margin(1e-5));
  CHECK(turnedHi.z == Approx(-plainLo.x).margin(1e-5));
}

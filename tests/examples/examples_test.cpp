// The example rule sets in examples/ across their whole attribute space: each one analyses
// with no finding at all, and many random draws (attributes and seeds) give valid glTF,
// wheels standing on y = 0, every part attached to the rest, and different vehicles. The
// spaceship, which stands on landing gear instead of wheels, has cases of its own.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "../generator/gltf_validator.h"
#include "glb_reader.h"
#include "mcl/engine/export.h"
#include "mcl/engine/generator.h"
#include "mcl/engine/lod_builder.h"
#include "mcl/engine/meshopt_compression.h"
#include "mcl/engine/model_provider.h"
#include "mcl/lang/analysis.h"

namespace {

using namespace mcl;

const char* const kExamples[] = {"hatchback/hatchback.mcl", "sports/sports.mcl", "pickup/pickup.mcl",
                                 "van/van.mcl", "thesis/fig4_2.mcl"};
constexpr int kDraws = 60;
const char* const kSpaceship = "spaceship/spaceship.mcl";

std::string examplePath(const std::string& name) { return std::string(MCL_SOURCE_DIR) + "/examples/" + name; }

struct Loaded {
  std::unique_ptr<engine::PartCache> parts = std::make_unique<engine::PartCache>();
  std::unique_ptr<Program> program;
  std::shared_ptr<const engine::CompiledProgram> compiled;
  std::vector<Diagnostic> diagnostics;
};

Loaded load(const std::string& path) {
  Loaded loaded;
  FileSystemLoader loader;
  AnalysisOptions options;
  options.models = loaded.parts.get();
  loaded.program = analyze(path, loader, options);
  loaded.diagnostics = loaded.program->diagnostics;
  std::vector<Diagnostic> compileErrors;
  loaded.compiled =
      engine::CompiledProgram::compile(*loaded.program, engine::partSource(*loaded.parts), compileErrors);
  loaded.diagnostics.insert(loaded.diagnostics.end(), compileErrors.begin(), compileErrors.end());
  return loaded;
}

std::string describe(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics) out += d.code + ": " + d.message + "\n";
  return out;
}

struct Box {
  glm::vec3 lo{INFINITY}, hi{-INFINITY};
  void add(const glm::vec3& p) { lo = glm::min(lo, p), hi = glm::max(hi, p); }
  bool touches(const Box& other, float gap) const {
    for (int a = 0; a < 3; ++a)
      if (lo[a] > other.hi[a] + gap || other.lo[a] > hi[a] + gap) return false;
    return true;
  }
};

// Every mesh's bounds in the vehicle's frame (meshes sit in their node's frame).
std::vector<Box> meshBounds(const engine::Scene& scene) {
  std::vector<Box> boxes;
  for (const auto& mesh : scene.meshes) {
    Box box;
    const glm::vec3 origin = scene.nodes[mesh.node].origin;
    for (const auto& p : mesh.positions) box.add(origin + p);
    boxes.push_back(box);
  }
  return boxes;
}

// Number of groups of parts whose bounds touch (within `gap`), transitively.
int attachedGroups(const std::vector<Box>& boxes, float gap) {
  std::vector<int> group(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) group[i] = static_cast<int>(i);
  auto find = [&](int i) {
    while (group[i] != i) i = group[i] = group[group[i]];
    return i;
  };
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j)
      if (boxes[i].touches(boxes[j], gap)) group[find(static_cast<int>(i))] = find(static_cast<int>(j));
  std::set<int> roots;
  for (std::size_t i = 0; i < boxes.size(); ++i) roots.insert(find(static_cast<int>(i)));
  return static_cast<int>(roots.size());
}

bool underRule(const engine::Scene& scene, std::uint32_t node, const std::string& rule) {
  for (; node != engine::kNoNode; node = scene.nodes[node].parent)
    if (scene.nodes[node].name == rule) return true;
  return false;
}

bool isTyre(const std::string& model) { return model.find("Tyre") != std::string::npos; }

// Keeps a generated vehicle's .glb (in `dir`, a test::outputDirectory) for the glTF-Validator run
// at the end of a case.
void keepForValidation(const std::string& dir, const std::string& stem, const std::string& bytes,
                       std::vector<std::string>& written) {
  const std::string file = dir + "/" + stem + ".glb";
  std::string error;
  REQUIRE(mcl::writeFileAtomically(file, bytes, error));
  written.push_back(file);
}

// Every file valid; those in `withoutWarnings` without a warning too.
void checkValidGltf(const std::vector<std::string>& written, const std::vector<std::string>& withoutWarnings = {}) {
  const auto outcome = test::validateGltfFiles(written);
  if (outcome.skipped) {
    WARN("glTF-Validator unavailable: validation skipped");
    return;
  }
  INFO(outcome.output);
  CHECK(outcome.passed);
  for (const std::string& path : withoutWarnings) {
    INFO(path);
    CHECK(outcome.output.find(path + ": 0 errors, 0 warnings,") != std::string::npos);
  }
}

}  // namespace

TEST_CASE("every example rule set analyses with no finding at all", "[examples]") {
  std::vector<const char*> all(std::begin(kExamples), std::end(kExamples));
  all.push_back(kSpaceship);
  for (const char* name : all) {
    INFO(name);
    const Loaded loaded = load(examplePath(name));
    INFO(describe(loaded.diagnostics));
    CHECK(loaded.diagnostics.empty());
    CHECK(loaded.compiled != nullptr);
  }
}

// The first draw of an example with every output option of the levels of detail: MSFT_lod in a
// .glb, sibling nodes in a .gltf, MSFT_lod with EXT_meshopt_compression; the paths written.
std::vector<std::string> writeWithLevels(const engine::Scene& scene, const Loaded& loaded, const std::string& stem) {
  struct Variant {
    engine::LodForm form;
    engine::OutputFormat format;
    bool meshopt;
    const char* suffix;
  };
  const Variant variants[] = {{engine::LodForm::MsftLod, engine::OutputFormat::Glb, false, "-lod.glb"},
                              {engine::LodForm::SiblingNodes, engine::OutputFormat::Gltf, false, "-lodnodes.gltf"},
                              {engine::LodForm::MsftLod, engine::OutputFormat::Glb, true, "-lod-meshopt.glb"}};
  std::vector<std::string> paths;
  for (const Variant& variant : variants) {
    engine::LodSettings settings;
    settings.ratios = {0.5f, 0.25f};
    settings.form = variant.form;
    engine::LevelsOfDetail levels;
    engine::LodBuilder(settings, loaded.compiled).build(scene, levels);
    engine::ExportOptions options;
    options.levelsOfDetail = &levels;
    std::string bytes, error;
    engine::writeScene(scene, variant.format, options, bytes);
    if (variant.meshopt) REQUIRE(engine::compressGlbWithMeshopt(bytes, error));
    paths.push_back(stem + variant.suffix);
    REQUIRE(mcl::writeFileAtomically(paths.back(), bytes, error));
  }
  return paths;
}

TEST_CASE("random draws of every example give grounded, attached, varied, valid vehicles", "[examples]") {
  const std::string dir = test::outputDirectory("examples");
  std::vector<std::string> written, withLevels;
  for (const char* name : kExamples) {
    const Loaded loaded = load(examplePath(name));
    REQUIRE(loaded.compiled != nullptr);
    engine::Generator generator(loaded.compiled);
    bool sizedByBox = false;
    for (const auto& slot : loaded.compiled->attributes())
      if (slot.name == "length" && slot.origin == AttrOrigin::Declared) sizedByBox = true;
    std::set<std::vector<long>> signatures;
    for (int draw = 0; draw < kDraws; ++draw) {
      INFO(name << " --randomize --seed " << draw);
      engine::GenerationRequest request;
      request.randomize = true;
      request.seed = static_cast<std::uint64_t>(draw);
      engine::Scene scene;
      std::vector<Diagnostic> errors;
      REQUIRE(generator.generate(request, scene, errors));
      INFO(describe(errors));
      REQUIRE(scene.meshes.size() > 10);

      const std::vector<Box> boxes = meshBounds(scene);
      Box all;
      float lowestTyre = INFINITY;
      int tyres = 0;
      for (std::size_t m = 0; m < boxes.size(); ++m) {
        all.add(boxes[m].lo), all.add(boxes[m].hi);
        if (isTyre(scene.meshes[m].name)) {
          ++tyres;
          // Every tyre stands on the ground, not only the lowest one.
          CHECK(std::abs(boxes[m].lo.y) < 0.002f);
          lowestTyre = std::min(lowestTyre, boxes[m].lo.y);
        }
      }
      CHECK(tyres >= 4);
      CHECK(std::abs(all.lo.y) < 0.002f);  // nothing sinks below the tyres
      CHECK(std::abs(lowestTyre) < 0.002f);

      // No part floats away: the parts form one attached group.
      CHECK(attachedGroups(boxes, 0.03f) == 1);

      // The vehicle fills the box it was given (when the rule set sizes it by the box):
      // centred across it, as long, as wide give or take the door mirrors, as high give or take
      // a roof rack or a wing. The trailer (the pickup's TrailerRule) is not part of the box.
      if (sizedByBox) {
        const engine::SceneNode& root = scene.nodes[0];
        const glm::vec3 boxSize = root.boxMax - root.boxMin;
        Box vehicle;
        for (std::size_t m = 0; m < boxes.size(); ++m)
          if (!underRule(scene, scene.meshes[m].node, "TrailerRule"))
            vehicle.add(boxes[m].lo), vehicle.add(boxes[m].hi);
        const glm::vec3 size = vehicle.hi - vehicle.lo;
        CHECK(std::abs((vehicle.lo.x + vehicle.hi.x) / 2 - (root.boxMin.x + root.boxMax.x) / 2) < 0.02f);
        CHECK(size.x >= 0.95f * boxSize.x);
        CHECK(size.x <= 1.35f * boxSize.x);
        CHECK(size.y >= 0.95f * boxSize.y);
        CHECK(size.y <= 1.2f * boxSize.y);
        CHECK(size.z == Approx(boxSize.z).epsilon(0.12));
        CHECK(vehicle.lo.z >= root.boxMin.z - 0.12f * boxSize.z);
        CHECK(vehicle.hi.z <= root.boxMax.z + 0.12f * boxSize.z);
      }

      std::vector<long> signature;
      for (std::size_t m = 0; m < boxes.size(); ++m) {
        signature.push_back(static_cast<long>(scene.meshes[m].triangleCount()));
        for (int a = 0; a < 3; ++a) signature.push_back(std::lround(boxes[m].hi[a] * 1000));
      }
      signatures.insert(signature);

      if (draw < 4) {
        std::string bytes;
        engine::writeGlb(scene, {}, bytes);
        const std::string stem = std::filesystem::path(name).stem().string() + "-" + std::to_string(draw);
        keepForValidation(dir, stem, bytes, written);
        if (draw == 0)
          for (const std::string& path : writeWithLevels(scene, loaded, dir + "/" + stem)) withLevels.push_back(path);
      }
    }
    INFO(name);
    CHECK(signatures.size() == static_cast<std::size_t>(kDraws));  // no two draws alike
  }
  written.insert(written.end(), withLevels.begin(), withLevels.end());
  checkValidGltf(written, withLevels);  // the files with levels of detail have no warning either
}

// The examples render most parts through model parameters (1.2): wear must reach those too.
TEST_CASE("every example ages: worn, it keeps its geometry and changes its colours", "[examples][wear]") {
  std::vector<const char*> all(std::begin(kExamples), std::end(kExamples));
  all.push_back(kSpaceship);
  for (const char* name : all) {
    INFO(name);
    const Loaded loaded = load(examplePath(name));
    REQUIRE(loaded.compiled != nullptr);
    engine::Generator generator(loaded.compiled);
    engine::Scene scenes[2];
    for (int worn = 0; worn < 2; ++worn) {
      engine::GenerationRequest request;
      request.seed = 1;
      request.values.push_back({"wear", worn ? 1.0 : 0.0});
      std::vector<Diagnostic> errors;
      REQUIRE(generator.generate(request, scenes[worn], errors));
    }
    REQUIRE(scenes[1].meshes.size() == scenes[0].meshes.size());
    std::size_t changed = 0;
    for (std::size_t m = 0; m < scenes[0].meshes.size(); ++m) {
      const auto &fresh = scenes[0].meshes[m], &aged = scenes[1].meshes[m];
      REQUIRE(aged.positions == fresh.positions);
      REQUIRE(aged.colors.size() == fresh.colors.size());
      for (std::size_t v = 0; v < fresh.colors.size(); ++v) changed += aged.colors[v] != fresh.colors[v];
    }
    CHECK(changed > 0);
  }
}

TEST_CASE("every part of the library loads with its paint layer and a sensible size", "[examples]") {
  engine::PartCache cache;
  int parts = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(MCL_SOURCE_DIR) + "/examples/parts")) {
    if (entry.path().extension() != ".dae") continue;
    ++parts;
    INFO(entry.path().filename().string());
    std::string error;
    const auto part = engine::partSource(cache)(entry.path().string(), error);
    INFO(error);
    REQUIRE(part != nullptr);
    const std::size_t triangles = part->indices.size() / 3;
    CHECK(triangles >= 100);
    CHECK(triangles <= 5000);
    CHECK(!part->shapeKeys.empty());
    // Some paint is the primary colour (white in the paint layer) or a part is all trim colours.
    CHECK(!part->colors.empty());
    for (const auto& anchor : part->colorAnchors) {
      INFO(anchor.name);
      CHECK(!anchor.vertices.empty());
    }
  }
  CHECK(parts >= 30);
}

namespace {

struct PlacedBox {
  std::string model;
  Box box;
};

// The spaceship generated and written as .glb, read back: each part's bounds in the world frame,
// through the node transforms the file holds (rotations included).
std::vector<PlacedBox> generateShip(engine::Generator& generator, std::uint64_t seed, bool landed,
                                    std::string* glbBytes = nullptr) {
  engine::GenerationRequest request;
  request.randomize = true;
  request.seed = seed;
  engine::AttributeValue landedValue;
  landedValue.name = "landed";
  landedValue.value = landed ? 1.0 : 0.0;
  request.values.push_back(landedValue);
  engine::Scene scene;
  std::vector<Diagnostic> errors;
  REQUIRE(generator.generate(request, scene, errors));
  std::string bytes;
  engine::writeGlb(scene, {}, bytes);
  std::vector<PlacedBox> parts;
  for (const test::WorldMesh& mesh : test::worldMeshes(test::parseGlb(bytes))) {
    PlacedBox placed{mesh.name, {}};
    for (const glm::vec3& p : mesh.positions) placed.box.add(p);
    parts.push_back(placed);
  }
  if (glbBytes) *glbBytes = std::move(bytes);
  return parts;
}

bool isLeg(const std::string& model) { return model.rfind("Leg", 0) == 0; }

// The spaceship's program, loaded once for all its cases.
std::shared_ptr<const engine::CompiledProgram> spaceship() {
  static const Loaded loaded = load(examplePath(kSpaceship));
  REQUIRE(loaded.compiled != nullptr);
  return loaded.compiled;
}

}  // namespace

TEST_CASE("a landed spaceship stands on its landing gear, every foot on the ground", "[examples][spaceship]") {
  engine::Generator generator(spaceship());
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    INFO("spaceship --randomize --seed " << seed << " --set landed=true");
    const std::vector<PlacedBox> parts = generateShip(generator, seed, true);
    Box all;
    int legs = 0;
    for (const PlacedBox& part : parts) {
      all.add(part.box.lo), all.add(part.box.hi);
      if (!isLeg(part.model)) continue;
      ++legs;
      CHECK(std::abs(part.box.lo.y) < 0.001f);  // each foot, not only the lowest
    }
    CHECK(legs == 3);
    CHECK(std::abs(all.lo.y) < 0.001f);  // nothing reaches below the feet
    std::vector<Box> boxes;
    for (const PlacedBox& part : parts) boxes.push_back(part.box);
    CHECK(attachedGroups(boxes, 0.03f) == 1);
  }
}

TEST_CASE("a spaceship in flight stows its gear and lights its thrusters", "[examples][spaceship]") {
  engine::Generator generator(spaceship());
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    INFO("spaceship --randomize --seed " << seed << " --set landed=false");
    int thrusters = 0, plumes = 0;
    for (const PlacedBox& part : generateShip(generator, seed, false)) {
      if (isLeg(part.model)) CHECK(part.box.lo.y > 0.5f);
      thrusters += part.model == "Thruster";
      plumes += part.model == "Exhaust";
    }
    CHECK(thrusters >= 1);
    CHECK(plumes == thrusters);
  }
}

TEST_CASE("the spaceship's paint_finish attribute sets the finish of all its paint", "[examples][spaceship]") {
  engine::Generator generator(spaceship());
  struct Expected {
    const char* value;
    float roughness, metallic, clearcoat;
  };
  // The named finishes of docs/language.md; gloss is the paint without a finish() call.
  for (const Expected& expected : {Expected{"gloss", 0.35f, 0.0f, 1.0f}, Expected{"satin", 0.5f, 0.0f, 0.3f},
                                   Expected{"matte", 0.85f, 0.0f, 0.0f}, Expected{"metallic", 0.4f, 0.6f, 1.0f}}) {
    INFO("spaceship --seed 1 --set paint_finish=" << expected.value);
    engine::GenerationRequest request;
    request.seed = 1;
    engine::AttributeValue finish;
    finish.name = "paint_finish";
    finish.valueName = expected.value;
    request.values.push_back(finish);
    engine::Scene scene;
    std::vector<Diagnostic> errors;
    REQUIRE(generator.generate(request, scene, errors));
    int paints = 0;
    for (const engine::Material& material : scene.materials) {
      if (material.materialClass != engine::MaterialClass::Paint) continue;
      ++paints;
      INFO(material.name);
      CHECK(material.roughness == Approx(expected.roughness));
      CHECK(material.metallic == Approx(expected.metallic));
      CHECK(material.clearcoat == Approx(expected.clearcoat));
    }
    CHECK(paints > 0);
  }
}

TEST_CASE("the spaceship's wings, side engines and rear legs mirror each other", "[examples][spaceship]") {
  engine::Generator generator(spaceship());
  const std::string dir = test::outputDirectory("spaceship");
  std::vector<std::string> written;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    INFO("spaceship --randomize --seed " << seed);
    std::string bytes;
    const std::vector<PlacedBox> parts = generateShip(generator, seed, seed % 4 != 0, &bytes);
    // Every part has a partner of the same model whose bounds are its own mirrored across
    // x = 0 (a part on the centre line is its own partner): fins at the same angles on both
    // sides, engines toed out alike, legs splayed alike.
    int offCentre = 0;
    for (const PlacedBox& part : parts) {
      INFO(part.model << " at x " << part.box.lo.x << " .. " << part.box.hi.x);
      const bool centred = std::abs(part.box.lo.x + part.box.hi.x) < 0.002f;
      offCentre += !centred;
      const bool partnered = std::any_of(parts.begin(), parts.end(), [&](const PlacedBox& other) {
        if (other.model != part.model) return false;
        const glm::vec3 mirroredLo(-part.box.hi.x, part.box.lo.y, part.box.lo.z);
        const glm::vec3 mirroredHi(-part.box.lo.x, part.box.hi.y, part.box.hi.z);
        return glm::all(glm::lessThan(glm::abs(other.box.lo - mirroredLo), glm::vec3(0.002f))) &&
               glm::all(glm::lessThan(glm::abs(other.box.hi - mirroredHi), glm::vec3(0.002f)));
      });
      CHECK(partnered);
    }
    CHECK(offCentre >= 4);  // at least the wings and the rear legs stand off the centre line
    if (seed <= 3) keepForValidation(dir, "spaceship-" + std::to_string(seed), bytes, written);
  }
  checkValidGltf(written);
}

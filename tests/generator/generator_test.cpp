// Generator semantics (spec §6–7) on the fixture rule files and parts in fixtures/.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <thread>

#include "generator_support.h"
#include "memory_loader.h"
#include "gltf_validator.h"
#include "mcl/engine/export.h"

using namespace mcl;
using namespace mcl::engine;
using mcl::test::generateOrFail;
using mcl::test::loadFixture;
using mcl::test::nodeOf;

using mcl::test::maxZ;
using mcl::test::meshNamed;
using mcl::test::requireCompiled;
using mcl::test::withValue;
using mcl::test::worldPosition;

TEST_CASE("a snapped wheel lands on the anchor after the shape key moved it", "[generator]") {
  const auto loaded = loadFixture("snap.mcl");
  requireCompiled(loaded);
  // The anchor is the mean of the white triangle (0.4,0.2,0.5) (0.6,0.2,0.5) (0.5,0.2,0.8);
  // stretch moves it 0.4 forward at weight 1.
  for (double stretch : {0.0, 0.5, 1.0}) {
    const Scene scene = generateOrFail(loaded, withValue("stretch", stretch));
    const SceneNode& wheel = scene.nodes[nodeOf(scene, "Wheel")];
    CHECK(wheel.origin.x == Approx(0.5f));
    CHECK(wheel.origin.y == Approx(0.2f));
    CHECK(wheel.origin.z == Approx(0.6f + 0.4f * stretch));
    // The tyre's own origin sits on the anchor: its box z ∈ [-0.3, 0.3] is relative to it.
    const SceneMesh& tyre = meshNamed(scene, "Tyre");
    CHECK(maxZ(scene, tyre) == Approx(0.9f + 0.4f * stretch));
    // The body moved with the key too: its front face is at 1 + 0.4 w.
    CHECK(maxZ(scene, meshNamed(scene, "Body")) == Approx(1.0f + 0.4f * stretch));
  }
}

TEST_CASE("a mirrored part is the reflection, with winding and normals kept outward", "[generator]") {
  const auto loaded = loadFixture("mirror.mcl");
  requireCompiled(loaded);
  const Scene scene = generateOrFail(loaded);
  const SceneMesh& plain = meshNamed(scene, "Tyre", 0);
  const SceneMesh& mirrored = meshNamed(scene, "Tyre", 1);
  CHECK_FALSE(scene.nodes[plain.node].mirrored);
  CHECK(scene.nodes[mirrored.node].mirrored);
  REQUIRE(plain.positions.size() == mirrored.positions.size());
  REQUIRE(plain.indices.size() == mirrored.indices.size());
  for (std::size_t v = 0; v < plain.positions.size(); ++v) {
    const glm::vec3 a = worldPosition(scene, plain, v), b = worldPosition(scene, mirrored, v);
    CHECK(b.x == Approx(-a.x).margin(1e-6));
    CHECK(b.y == Approx(a.y));
    CHECK(b.z == Approx(a.z));
    CHECK(mirrored.normals[v].x == Approx(-plain.normals[v].x).margin(1e-6));
    CHECK(mirrored.normals[v].y == Approx(plain.normals[v].y).margin(1e-6));
  }
  // Each mirrored triangle's face normal is the reflection of the original's, so it still
  // faces outward: the winding was flipped along with the geometry.
  for (std::size_t t = 0; t + 2 < plain.indices.size(); t += 3) {
    const auto faceNormal = [&](const SceneMesh& m) {
      const glm::vec3 p0 = m.positions[m.indices[t]], p1 = m.positions[m.indices[t + 1]], p2 = m.positions[m.indices[t + 2]];
      return glm::cross(p1 - p0, p2 - p0);
    };
    glm::vec3 reflected = faceNormal(plain);
    reflected.x = -reflected.x;
    CHECK(glm::dot(reflected, faceNormal(mirrored)) > 0);
    // and the vertex normals agree with the face normal's side
    CHECK(glm::dot(faceNormal(mirrored), mirrored.normals[mirrored.indices[t]]) > 0);
  }
}

TEST_CASE("quantified containers tile the parent's box along z, back to front", "[generator]") {
  const auto loaded = loadFixture("slots.mcl");
  requireCompiled(loaded);
  for (int seats : {1, 3, 4, 7}) {
    const Scene scene = generateOrFail(loaded, withValue("seats", seats));
    const SceneNode& root = scene.nodes[0];
    CHECK(root.boxMax.z - root.boxMin.z == Approx(4.2f));
    std::vector<const SceneNode*> rows;
    for (const auto& node : scene.nodes)
      if (node.name == "Row") rows.push_back(&node);
    REQUIRE(rows.size() == static_cast<std::size_t>(seats));
    float z = root.boxMin.z;
    for (const SceneNode* row : rows) {
      CHECK(row->boxMin.z == Approx(z).margin(1e-5));
      CHECK(row->boxMax.z - row->boxMin.z == Approx(4.2f / seats));
      CHECK(row->boxMin.x == Approx(root.boxMin.x));
      CHECK(row->boxMax.y == Approx(root.boxMax.y));
      z = row->boxMax.z;
    }
    CHECK(z == Approx(root.boxMax.z));
    // index and count reach the arguments: only the last tail is half as long, at its slot's back.
    std::vector<const SceneNode*> tails;
    for (const auto& node : scene.nodes)
      if (node.name == "Tail") tails.push_back(&node);
    REQUIRE(tails.size() == 3);
    for (std::size_t t = 0; t < tails.size(); ++t) {
      CHECK(tails[t]->boxMin.z == Approx(root.boxMin.z + 1.4f * t));
      CHECK(tails[t]->boxMax.z - tails[t]->boxMin.z == Approx(t == 2 ? 0.7f : 1.4f));
    }
  }
}

TEST_CASE("alignment places the box against the named sides", "[generator]") {
  const auto loaded = loadFixture("slots.mcl");
  requireCompiled(loaded);
  const Scene scene = generateOrFail(loaded);
  const SceneNode& root = scene.nodes[0];
  const SceneNode& front = scene.nodes[nodeOf(scene, "Corner", 0)];
  // Left is +x, Top is +y, Front is +z.
  CHECK(front.boxMax.x == Approx(0.9f));
  CHECK(front.boxMin.x == Approx(0.0f).margin(1e-6));
  CHECK(front.boxMax.y == Approx(1.5f));
  CHECK(front.boxMin.y == Approx(0.75f));
  CHECK(front.boxMax.z == Approx(2.1f));
  CHECK(front.boxMin.z == Approx(0.0f).margin(1e-6));
  CHECK(front.origin.y == Approx(0.75f));  // the origin is the bottom centre
  // Right, Bottom, Back within each of two slots.
  const SceneNode& back0 = scene.nodes[nodeOf(scene, "Corner", 1)];
  const SceneNode& back1 = scene.nodes[nodeOf(scene, "Corner", 2)];
  CHECK(back0.boxMin.x == Approx(-0.9f));
  CHECK(back0.boxMin.y == Approx(0.0f).margin(1e-6));
  CHECK(back0.boxMin.z == Approx(root.boxMin.z));
  CHECK(back0.boxMax.z - back0.boxMin.z == Approx(4.2f / 2 * 0.5f));
  CHECK(back1.boxMin.z == Approx(0.0f).margin(1e-6));
  CHECK(back0.scale.z == Approx(0.5f));
}

TEST_CASE("the innermost shape() in force wins, else the attribute", "[generator]") {
  const auto loaded = loadFixture("shape_scope.mcl");
  requireCompiled(loaded);
  const Scene scene = generateOrFail(loaded, withValue("stretch", 0.75));
  // Mesh order follows the container order: Leaf (under Inner), Outer, Free (under Plain).
  const auto front = [&](int occurrence) { return maxZ(scene, meshNamed(scene, "Body", occurrence)); };
  CHECK(front(0) == Approx(1.0f + 0.4f * 0.25f));  // Inner's shape(stretch, 0.25) beats Car's
  CHECK(front(1) == Approx(1.0f + 0.4f * 1.0f));   // Car's shape(stretch, 1)
  CHECK(front(2) == Approx(1.0f + 0.4f * 1.0f));   // also Car's: it is an ancestor of Free
  // Without any shape() the attribute decides.
  const auto snap = loadFixture("snap.mcl");
  requireCompiled(snap);
  const Scene plain = generateOrFail(snap, withValue("stretch", 0.75));
  CHECK(maxZ(plain, meshNamed(plain, "Body")) == Approx(1.0f + 0.4f * 0.75f));
}

TEST_CASE("keep-morphs writes the base shape with the weights used", "[generator]") {
  const auto loaded = loadFixture("snap.mcl");
  requireCompiled(loaded);
  GenerationRequest request = withValue("stretch", 0.5);
  request.keepMorphs = true;
  const Scene scene = generateOrFail(loaded, request);
  const SceneMesh& body = meshNamed(scene, "Body");
  REQUIRE(body.morphTargets.size() == 1);
  CHECK(body.morphTargets[0].name == "stretch");
  CHECK(body.morphTargets[0].weight == Approx(0.5f));
  CHECK(maxZ(scene, body) == Approx(1.0f));
  float maxDelta = 0;
  for (const auto& d : body.morphTargets[0].positionDeltas) maxDelta = std::max(maxDelta, d.z);
  CHECK(maxDelta == Approx(0.4f));
  // The wheel still snaps to the anchor at the weight used.
  CHECK(scene.nodes[nodeOf(scene, "Wheel")].origin.z == Approx(0.8f));
}

TEST_CASE("paint-layer white and black take the chosen colours unless originals are kept", "[generator]") {
  const auto loaded = loadFixture("colors.mcl");
  requireCompiled(loaded);
  GenerationRequest request;
  REQUIRE(parseHexColor("#ff8000", request.colors.primary));
  REQUIRE(parseHexColor("#000080", request.colors.secondary));
  const Scene scene = generateOrFail(loaded, request);
  const SceneMesh& body = meshNamed(scene, "Body");
  const SceneMesh& tyre = meshNamed(scene, "Tyre");
  CHECK(body.colors[0].r == Approx(1.0f));       // white → primary (linear)
  CHECK(body.colors[0].g == Approx(0.2158605f));
  CHECK(tyre.colors.back().b == Approx(0.2158605f));  // black → secondary
  CHECK(tyre.colors.back().r == Approx(0.0f));
  bool redKept = false;
  for (const auto& c : tyre.colors) redKept = redKept || (c.r == Approx(1.0f) && c.g == Approx(0.0f));
  CHECK(redKept);  // other colours stay

  request.colors.original = true;
  const Scene original = generateOrFail(loaded, request);
  CHECK(meshNamed(original, "Body").colors[0] == glm::vec4(1.0f));
  CHECK(meshNamed(original, "Tyre").colors.back() == glm::vec4(0, 0, 0, 1));
  glm::vec3 c;
  CHECK_FALSE(parseHexColor("ff8000", c));
  CHECK_FALSE(parseHexColor("#ff80zz", c));
}

TEST_CASE("same program, values and seed give byte-identical .glb; threads agree", "[generator][determinism]") {
  const auto loaded = loadFixture("random.mcl");
  requireCompiled(loaded);
  const auto glbFor = [&](std::uint64_t seed) {
    GenerationRequest request;
    request.seed = seed;
    std::string bytes;
    writeGlb(generateOrFail(loaded, request), {}, bytes);
    return bytes;
  };
  const std::string first = glbFor(7);
  CHECK(first == glbFor(7));
  CHECK(first != glbFor(8));

  // One compiled program, several threads at once, each with its own Generator.
  std::vector<std::string> results(4);
  std::atomic<int> failures{0};
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < results.size(); ++t)
    threads.emplace_back([&, t] {
      Generator generator(loaded.compiled);
      Scene scene;
      std::vector<Diagnostic> errors;
      GenerationRequest request;
      request.seed = 7;
      for (int repeat = 0; repeat < 20; ++repeat)
        if (!generator.generate(request, scene, errors)) ++failures;
      writeGlb(scene, {}, results[t]);
    });
  for (auto& thread : threads) thread.join();
  CHECK(failures == 0);
  for (const auto& bytes : results) CHECK(bytes == first);
}

TEST_CASE("a vehicle does not depend on how its program was analysed", "[generator]") {
  // The language server patches its analysis: a rule typed in gets its symbol at the end of the
  // table, out of declaration order. Compiled from there, the rand() draws (numbered in compile
  // order) and so the vehicle must be those of a fresh analysis, which mcl-gen makes.
  mcl::test::MemoryLoader files;
  const std::string path = mcl::test::fixturePath("edited.mcl");  // beside parts/wheel; held in memory only
  std::string& text = files.files[path];
  text = "model Tyre \"parts/wheel\";\nstart Car;\n"
         "Car -> container(rand(0.2, 1), 1, 1, Left, Front), container(Back);\n"
         "Front -> container(rand(0.2, 1), 1, rand(0.2, 1), Left, Wheel);\n"
         "Back -> container(rand(0.5, 2), 1, 1, Left, Wheel);\n"
         "Wheel -> render(Tyre);\n";
  engine::PartCache parts;
  AnalysisOptions options;
  options.models = &parts;
  auto program = reanalyze(nullptr, path, files, options);
  text.insert(text.find("Back ->"), "Middle -> container(rand(0.1, 3), 1, 1, Left, Wheel);\n");
  program = reanalyze(program.get(), path, files, options);
  text.replace(text.find("container(Back);"), 16, "container(Middle), container(Back);");
  program = reanalyze(program.get(), path, files, options);
  // Patched (a fresh analysis numbers the rules in declaration order):
  REQUIRE(program->lookup(SymbolKind::Rule, "Middle") > program->lookup(SymbolKind::Rule, "Back"));
  const auto fresh = analyze(path, files, options);
  REQUIRE(fresh->lookup(SymbolKind::Rule, "Middle") < fresh->lookup(SymbolKind::Rule, "Back"));
  auto glbOf = [&](const Program& analysed) {
    std::vector<Diagnostic> errors;
    const auto compiled = engine::CompiledProgram::compile(analysed, engine::partSource(parts), errors);
    INFO(mcl::test::describe(errors));
    REQUIRE(compiled);
    Generator generator(compiled);
    Scene scene;
    GenerationRequest request;
    request.seed = 11;
    REQUIRE(generator.generate(request, scene, errors));
    std::string bytes;
    writeGlb(scene, {}, bytes);
    return bytes;
  };
  CHECK(glbOf(*program) == glbOf(*fresh));
}

TEST_CASE("randomize draws each attribute within its range", "[generator]") {
  const auto loaded = loadFixture("limits.mcl");
  requireCompiled(loaded);
  bool differs = false;
  std::vector<double> previous;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    GenerationRequest request;
    request.seed = seed;
    request.randomize = true;
    std::vector<double> values;
    std::vector<Diagnostic> errors;
    REQUIRE(loaded.compiled->resolveAttributes(request, values, errors));
    const auto& slots = loaded.compiled->attributes();
    for (std::size_t i = 0; i < slots.size(); ++i) {
      if (!slots[i].hasRange) continue;
      CHECK(values[i] >= slots[i].min);
      CHECK(values[i] <= slots[i].max);
      if (slots[i].type == ast::AttrType::Int) CHECK(values[i] == std::floor(values[i]));
    }
    differs = differs || (!previous.empty() && previous != values);
    previous = values;
  }
  CHECK(differs);
}

TEST_CASE("limits stop generation with an error naming the rule chain", "[generator][limits]") {
  const auto loaded = loadFixture("limits.mcl");
  requireCompiled(loaded);
  Generator generator(loaded.compiled);
  Scene scene;

  SECTION("recursion depth") {
    std::vector<Diagnostic> errors;
    CHECK_FALSE(generator.generate(withValue("n", 100), scene, errors));
    REQUIRE(errors.size() == 1);
    CHECK(errors[0].code == "MCL202");
    CHECK(errors[0].message.find("64") != std::string::npos);
    CHECK(errors[0].message.find("Car \xE2\x86\x92 Nest \xC3\x97" "64") != std::string::npos);
    CHECK(errors[0].where.file == 0);
    // A raised limit lets the same vehicle through.
    GenerationRequest deeper = withValue("n", 100);
    deeper.limits.maxDepth = 200;
    errors.clear();
    CHECK(generator.generate(deeper, scene, errors));
  }
  SECTION("container count") {
    GenerationRequest request = withValue("copies", 500);
    request.limits.maxContainers = 100;
    std::vector<Diagnostic> errors;
    CHECK_FALSE(generator.generate(request, scene, errors));
    REQUIRE(errors.size() == 1);
    CHECK(errors[0].code == "MCL203");
    CHECK(errors[0].message.find("100 containers") != std::string::npos);
  }
  SECTION("triangle count") {
    GenerationRequest request;
    request.limits.maxTriangles = 30;  // each tyre has 12
    std::vector<Diagnostic> errors;
    CHECK_FALSE(generator.generate(request, scene, errors));
    REQUIRE(errors.size() == 1);
    CHECK(errors[0].code == "MCL204");
    CHECK(errors[0].message.find("Car \xE2\x86\x92 Nest") != std::string::npos);
  }
  SECTION("negative quantifier") {
    std::vector<Diagnostic> errors;
    CHECK_FALSE(generator.generate(withValue("gap", -2), scene, errors));
    REQUIRE(errors.size() == 1);
    CHECK(errors[0].code == "MCL205");
    CHECK(errors[0].message.find("-2") != std::string::npos);
    // The location is the quantifier expression `gap`.
    const auto& text = loaded.program->file(errors[0].where.file).text;
    CHECK(text.substr(errors[0].where.range.begin, errors[0].where.range.size()) == "gap");
  }
  SECTION("a fractional quantifier is floored") {
    GenerationRequest request = withValue("gap", 2.7);
    CHECK(generator.generate(request, scene, *std::make_unique<std::vector<Diagnostic>>()));
    std::size_t many = 0;
    for (const auto& node : scene.nodes) many += node.name == "Many";
    CHECK(many == 2 + 2);  // `copies` (2) plus floor(2.7)
  }
}

TEST_CASE("attribute values are checked against type and range, never clamped", "[generator]") {
  const auto loaded = loadFixture("limits.mcl");
  requireCompiled(loaded);
  Generator generator(loaded.compiled);
  Scene scene;
  const auto errorFor = [&](GenerationRequest request) {
    std::vector<Diagnostic> errors;
    CHECK_FALSE(generator.generate(request, scene, errors));
    REQUIRE(errors.size() == 1);
    CHECK(errors[0].code == "MCL201");
    return errors[0];
  };
  const Diagnostic outside = errorFor(withValue("n", 1001));
  CHECK(outside.message.find("outside its range [0, 1000]") != std::string::npos);
  // The location is the attribute's declaration.
  const auto& text = loaded.program->file(outside.where.file).text;
  CHECK(text.substr(outside.where.range.begin, outside.where.range.size()) == "n");
  CHECK(errorFor(withValue("n", 2.5)).message.find("whole number") != std::string::npos);
  CHECK(errorFor(withValue("gap", -5.5)).message.find("outside") != std::string::npos);
  CHECK(errorFor(withValue("width", -1)).message.find("width") != std::string::npos);
  CHECK(errorFor(withValue("copiez", 1)).message.find("did you mean 'copies'") != std::string::npos);
  GenerationRequest lenient = withValue("copiez", 1);
  lenient.ignoreUnknownAttributes = true;
  std::vector<Diagnostic> errors;
  CHECK(generator.generate(lenient, scene, errors));
  // Values at the ends of the range are fine.
  CHECK(generator.generate(withValue("gap", 5), scene, errors));
  CHECK(generator.generate(withValue("gap", -5 + 5), scene, errors));
}

TEST_CASE("a program with analysis errors is refused", "[generator]") {
  const auto loaded = loadFixture("broken.mcl");
  CHECK_FALSE(loaded.compiled);
  REQUIRE_FALSE(loaded.diagnostics.empty());
  bool refused = false;
  for (const auto& d : loaded.diagnostics) refused = refused || d.code == "MCL209";
  CHECK(refused);
}

TEST_CASE("the preview returns the .glb and where each node came from", "[generator][preview]") {
  const auto loaded = loadFixture("snap.mcl");
  requireCompiled(loaded);
  const PreviewResult preview = generatePreview(*loaded.compiled, {});
  REQUIRE(preview.errors.empty());
  CHECK(preview.glb.compare(0, 4, "glTF") == 0);
  REQUIRE(preview.nodes.size() == 4);  // Car, Wheel, Body, Tyre
  const auto& text = loaded.program->file(0).text;
  const auto spelled = [&](SourceLocation where) { return text.substr(where.range.begin, where.range.size()); };
  CHECK(preview.nodes[1].name == "Wheel");
  CHECK(spelled(preview.nodes[1].call) == "snap_container(Body.wheel_fl, Wheel)");
  CHECK(spelled(preview.nodes[1].ruleRange).rfind("Wheel -> render(Tyre)", 0) == 0);
  CHECK(preview.nodes[3].isPart);
  CHECK(preview.nodes[3].name == "Tyre");
  CHECK(preview.nodes[3].rule == "Wheel");
  CHECK(spelled(preview.nodes[3].call) == "render(Tyre)");
  CHECK(preview.nodes[3].node == 3);

  const PreviewResult bad = generatePreview(*loaded.compiled, withValue("stretch", 2));
  CHECK(bad.glb.empty());
  REQUIRE(bad.errors.size() == 1);
}

TEST_CASE("every generated fixture passes glTF-Validator", "[generator][validator]") {
  const std::string dir = mcl::test::outputDirectory("fixtures");
  std::vector<std::string> files;
  for (const char* name : {"snap.mcl", "mirror.mcl", "slots.mcl", "shape_scope.mcl", "random.mcl", "limits.mcl", "colors.mcl",
                           "materials.mcl"}) {
    const auto loaded = loadFixture(name);
    requireCompiled(loaded);
    for (bool keepMorphs : {false, true}) {
      GenerationRequest request;
      request.keepMorphs = keepMorphs;
      request.values.push_back({"wear", keepMorphs ? 1.0 : 0.0});  // materials new and fully worn
      const Scene scene = generateOrFail(loaded, request);
      for (OutputFormat format : {OutputFormat::Glb, OutputFormat::Gltf}) {
        std::string bytes, error;
        writeScene(scene, format, {}, bytes);
        const std::string path = dir + "/" + name + (keepMorphs ? ".morphs" : "") +
                                 (format == OutputFormat::Glb ? ".glb" : ".gltf");
        REQUIRE(writeFileAtomically(path, bytes, error));
        files.push_back(path);
      }
    }
  }
  // The bundled example car, randomized, baked and with morph targets.
  mcl::test::LoadedProgram car;
  FileSystemLoader loader;
  AnalysisOptions options;
  options.models = car.parts.get();
  car.program = analyze(std::string(MCL_SOURCE_DIR) + "/examples/hatchback/hatchback.mcl", loader, options);
  car.compiled = CompiledProgram::compile(*car.program, partSource(*car.parts), car.diagnostics);
  if (car.compiled) {
    for (std::uint64_t seed : {1, 2, 3}) {
      GenerationRequest request;
      request.seed = seed;
      request.randomize = true;
      request.keepMorphs = seed == 3;
      std::string bytes, error;
      writeGlb(generateOrFail(car, request), {}, bytes);
      files.push_back(dir + "/hatchback-" + std::to_string(seed) + ".glb");
      REQUIRE(writeFileAtomically(files.back(), bytes, error));
    }
  } else {
    WARN("examples/hatchback/hatchback.mcl does not compile: " << mcl::test::describe(car.diagnostics));
  }
  const auto outcome = mcl::test::validateGltfFiles(files);
  if (outcome.skipped) {
    WARN("glTF-Validator unavailable: skipped");
    return;
  }
  INFO(outcome.output);
  CHECK(outcome.passed);
  CHECK(mcl::test::countCleanFiles(outcome) == files.size());  // no warnings either
}

TEST_CASE("a huge depth limit is capped instead of overflowing the stack", "[generator][limits]") {
  const auto loaded = loadFixture("deep.mcl");
  requireCompiled(loaded);
  GenerationRequest request = withValue("n", 20000);
  request.limits.maxDepth = 4000000000u;
  Generator generator(loaded.compiled);
  Scene scene;
  std::vector<Diagnostic> errors;
  CHECK_FALSE(generator.generate(request, scene, errors));
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].code == "MCL202");
  CHECK(errors[0].message.find(" levels") != std::string::npos);
  // Deep but allowed nesting also works on a worker thread's stack.
  bool ok = false;
  std::thread worker([&] {
    GenerationRequest deep = withValue("n", 200);
    deep.limits.maxDepth = 240;
    Generator threaded(loaded.compiled);
    Scene result;
    std::vector<Diagnostic> ignored;
    ok = threaded.generate(deep, result, ignored) && result.nodes.size() > 200;
  });
  worker.join();
  CHECK(ok);
}

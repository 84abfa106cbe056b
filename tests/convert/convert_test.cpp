// mcl-part --convert as a user runs it: every bundled COLLADA part (and loader fixture) converted to .glb and .gltf
// describes the same part as its source (mcl-part --json, and the loaded Part in process) at
// several weight sets, the files pass glTF-Validator, the bytes are stable, and bad uses are
// refused with exit status 1.
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "gltf_validator.h"
#include "mcl/engine/gltf.h"
#include "mcl/engine/part_file.h"
#include "mcl/engine/part_writer.h"
#include "read_file.h"

namespace fs = std::filesystem;
using mcl::engine::Part;

namespace {

constexpr float kTolerance = 1e-5f;

std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

struct Run {
  int status = -1;
  std::string out, err;
};

// Runs `mcl-part ARGUMENTS` (passed to the shell as written); stdout and stderr kept apart, as
// --json output is read from stdout alone.
Run mclPart(const std::string& arguments) {
  static const std::string errFile = mcl::test::outputDirectory("convert-stderr") + "/stderr.txt";
  Run run;
  const std::string command = quoted(MCL_PART_EXE) + " " + arguments + " 2>" + quoted(errFile) + " </dev/null";
  FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe);
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.err = mcl::test::readFile(errFile);
  return run;
}

// The bundled parts, and the COLLADA loader's fixtures, which add what they lack: static
// anchors, texture coordinates, RELATIVE morphs and node transforms.
std::vector<fs::path> partsToConvert() {
  std::vector<fs::path> parts;
  for (const char* folder : {"examples/parts", "tests/collada/fixtures"})
    for (const auto& entry : fs::directory_iterator(fs::path(MCL_SOURCE_DIR) / folder))
      if (entry.path().extension() == ".dae") parts.push_back(entry.path());
  std::sort(parts.begin(), parts.end());
  return parts;
}

// Every part converted once per test process through the command line, to <folder>/<stem>.glb
// and <stem>.gltf.
struct Conversions {
  std::string folder;
  std::vector<fs::path> sources;
  std::map<std::string, Run> runs;  // by output path
};

const Conversions& conversions() {
  static const Conversions converted = [] {
    Conversions c;
    c.folder = mcl::test::outputDirectory("convert");
    c.sources = partsToConvert();
    for (const fs::path& source : c.sources)
      for (const char* extension : {".glb", ".gltf"}) {
        const std::string output = c.folder + "/" + source.stem().string() + extension;
        c.runs[output] = mclPart("--convert " + quoted(source.string()) + " -o " + quoted(output));
      }
    return c;
  }();
  return converted;
}

std::string convertedPath(const fs::path& source, const char* extension) {
  return conversions().folder + "/" + source.stem().string() + extension;
}

std::shared_ptr<Part> load(const std::string& path) {
  mcl::engine::LoadError error;
  auto part = mcl::engine::loadPartFile(path, error);
  INFO(error.format());
  REQUIRE(part);
  return part;
}

struct WeightSet {
  std::string label;
  std::vector<float> weights;  // parallel to the part's shape keys
  bool fromFile = false;       // the weights stored in the file (--file-weights)
};

// All 0; each key alone at 1; all keys mixed with negative and beyond-1 weights; all at −1; and
// the file's own weights.
std::vector<WeightSet> weightSets(const Part& part) {
  const std::size_t keys = part.shapeKeys.size();
  std::vector<WeightSet> sets{{"all 0", std::vector<float>(keys, 0.0f)}};
  for (std::size_t k = 0; k < keys; ++k) {
    std::vector<float> weights(keys, 0.0f);
    weights[k] = 1.0f;
    sets.push_back({part.shapeKeys[k].name + " at 1", weights});
  }
  if (keys > 0) {
    std::vector<float> mixed, negative(keys, -1.0f);
    for (std::size_t k = 0; k < keys; ++k)
      mixed.push_back(k % 2 == 0 ? 0.5f + 0.75f * float(k) : -0.25f - 0.5f * float(k));
    sets.push_back({"mixed", mixed});
    sets.push_back({"all -1", negative});
    sets.push_back({"file weights", part.fileWeights(), true});
  }
  return sets;
}

std::string weightArguments(const Part& part, const WeightSet& set) {
  if (set.fromFile) return " --file-weights";
  std::string arguments;
  for (std::size_t k = 0; k < set.weights.size(); ++k)
    arguments += " --weight " + quoted(part.shapeKeys[k].name + "=" + std::to_string(set.weights[k]));
  return arguments;
}

bool near(const glm::vec3& a, const glm::vec3& b) {
  for (int c = 0; c < 3; ++c)
    if (!(std::fabs(a[c] - b[c]) <= kTolerance)) return false;
  return true;
}

glm::vec3 vec3Of(const nlohmann::json& json) {
  return {json.at(0).get<float>(), json.at(1).get<float>(), json.at(2).get<float>()};
}

std::string text(const glm::vec3& v) {
  return "[" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + "]";
}

// Two named-point maps of mcl-part --json ("anchors", "static_anchors") hold the same names at
// the same places.
void checkSamePoints(const nlohmann::json& expected, const nlohmann::json& actual) {
  std::vector<std::string> expectedNames, actualNames;
  for (const auto& [name, at] : expected.items()) expectedNames.push_back(name);
  for (const auto& [name, at] : actual.items()) actualNames.push_back(name);
  CHECK(actualNames == expectedNames);
  for (const auto& [name, at] : expected.items()) {
    if (!actual.contains(name)) continue;
    INFO(name << ": expected " << text(vec3Of(at)) << ", got " << text(vec3Of(actual[name])));
    CHECK(near(vec3Of(at), vec3Of(actual[name])));
  }
}

void checkSameDescription(const nlohmann::json& expected, const nlohmann::json& actual) {
  CHECK(actual["shape_keys"] == expected["shape_keys"]);
  checkSamePoints(expected["anchors"], actual["anchors"]);
  checkSamePoints(expected["static_anchors"], actual["static_anchors"]);
  for (const char* bound : {"min", "max"}) {
    INFO("bbox " << bound << ": expected " << text(vec3Of(expected["bbox"][bound])) << ", got "
                 << text(vec3Of(actual["bbox"][bound])));
    CHECK(near(vec3Of(expected["bbox"][bound]), vec3Of(actual["bbox"][bound])));
  }
  CHECK(actual["vertices"] == expected["vertices"]);
  CHECK(actual["triangles"] == expected["triangles"]);
}

std::uint32_t u32At(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (int b = 3; b >= 0; --b) value = value << 8 | std::uint8_t(bytes.at(at + std::size_t(b)));
  return value;
}

// A GLB file's JSON chunk, and where the data of its BIN chunk starts.
struct GlbChunks {
  std::string json;
  std::size_t binStart = 0;
};

GlbChunks glbChunks(const std::string& glb) {
  const std::uint32_t jsonLength = u32At(glb, 12);
  return {glb.substr(20, jsonLength), 20 + std::size_t(jsonLength) + 8};
}

template <typename Vector>
std::size_t firstDifference(const std::vector<Vector>& a, const std::vector<Vector>& b) {
  if (a.size() != b.size()) return 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < Vector::length(); ++c)
      if (!(std::fabs(a[i][c] - b[i][c]) <= kTolerance)) return i;
  return a.size();
}

// The loaded parts agree vertex for vertex and anchor for anchor at `weights`.
void checkSameAtWeights(const Part& expected, const Part& actual, const std::vector<float>& weights) {
  std::vector<glm::vec3> expectedPositions, actualPositions;
  expected.morphedPositions(weights, expectedPositions);
  actual.morphedPositions(weights, actualPositions);
  REQUIRE(actualPositions.size() == expectedPositions.size());
  const std::size_t differs = firstDifference(expectedPositions, actualPositions);
  INFO("first differing vertex " << differs);
  CHECK(differs == expectedPositions.size());
  std::vector<std::string> anchors;
  for (const auto& anchor : expected.colorAnchors) anchors.push_back(anchor.name);
  for (const auto& anchor : expected.staticAnchors) anchors.push_back(anchor.name);
  for (const std::string& name : anchors) {
    glm::vec3 want, got;
    REQUIRE(expected.anchorPosition(name, weights, want));
    INFO("anchor " << name);
    REQUIRE(actual.anchorPosition(name, weights, got));
    INFO("expected " << text(want) << ", got " << text(got));
    CHECK(near(want, got));
  }
}

// What the loader gives of a converted file, beyond the weight sets: the same render vertices,
// triangles, paint, keys and anchors.
void checkSameMesh(const Part& expected, const Part& actual) {
  CHECK((actual.indices == expected.indices));  // (not decomposed: the lists are long)
  CHECK(firstDifference(expected.positions, actual.positions) == expected.positions.size());
  CHECK(firstDifference(expected.normals, actual.normals) == expected.normals.size());
  CHECK(firstDifference(expected.colors, actual.colors) == expected.colors.size());
  CHECK(firstDifference(expected.texcoords, actual.texcoords) == expected.texcoords.size());
  REQUIRE(actual.shapeKeys.size() == expected.shapeKeys.size());
  for (std::size_t k = 0; k < expected.shapeKeys.size(); ++k) {
    const auto& want = expected.shapeKeys[k];
    const auto& got = actual.shapeKeys[k];
    INFO("shape key " << want.name);
    CHECK(got.name == want.name);
    CHECK(got.fileWeight == want.fileWeight);
    CHECK(firstDifference(want.positionDeltas, got.positionDeltas) == want.positionDeltas.size());
  }
  REQUIRE(actual.colorAnchors.size() == expected.colorAnchors.size());
  for (std::size_t a = 0; a < expected.colorAnchors.size(); ++a)
    CHECK(actual.colorAnchors[a].name == expected.colorAnchors[a].name);
  REQUIRE(actual.staticAnchors.size() == expected.staticAnchors.size());
  for (std::size_t a = 0; a < expected.staticAnchors.size(); ++a) {
    CHECK(actual.staticAnchors[a].name == expected.staticAnchors[a].name);
    CHECK(near(actual.staticAnchors[a].position, expected.staticAnchors[a].position));
  }
}

}  // namespace

TEST_CASE("every bundled part and loader fixture converts to .glb and .gltf", "[convert]") {
  const Conversions& c = conversions();
  REQUIRE(c.sources.size() >= 40);
  CHECK(c.runs.size() == 2 * c.sources.size());  // no two sources share a name
  for (const auto& [output, run] : c.runs) {
    INFO(output << "\n" << run.err);
    CHECK(run.status == 0);
    CHECK(run.err.find("mcl-part: wrote " + output) != std::string::npos);
    CHECK(fs::is_regular_file(output));
  }
}

// As processes, at the weight sets that move every key at once (each key alone is compared in
// process below): a process per file and set is most of this suite's time under the sanitizers.
TEST_CASE("mcl-part --json describes a converted part as its source at every weight set", "[convert]") {
  for (const fs::path& source : conversions().sources) {
    const auto part = load(source.string());
    for (const WeightSet& set : weightSets(*part)) {
      if (set.label.size() > 5 && set.label.compare(set.label.size() - 5, 5, " at 1") == 0) continue;
      const std::string weights = weightArguments(*part, set);
      const Run original = mclPart(quoted(source.string()) + weights + " --json");
      INFO(source.filename().string() << " at " << set.label << "\n" << original.err);
      REQUIRE(original.status == 0);
      for (const char* extension : {".glb", ".gltf"}) {
        const std::string converted = convertedPath(source, extension);
        const Run copy = mclPart(quoted(converted) + weights + " --json");
        INFO(converted << "\n" << copy.err);
        REQUIRE(copy.status == 0);
        checkSameDescription(nlohmann::json::parse(original.out), nlohmann::json::parse(copy.out));
      }
    }
  }
}

TEST_CASE("a converted part loads as its source: positions and anchors at every weight set", "[convert]") {
  for (const fs::path& source : conversions().sources) {
    const auto original = load(source.string());
    for (const char* extension : {".glb", ".gltf"}) {
      const std::string converted = convertedPath(source, extension);
      INFO(converted);
      const auto copy = load(converted);
      checkSameMesh(*original, *copy);
      for (const WeightSet& set : weightSets(*original)) {
        INFO("at " << set.label);
        checkSameAtWeights(*original, *copy, set.weights);
      }
    }
  }
}

TEST_CASE("converted parts pass glTF-Validator", "[convert][validator]") {
  std::vector<std::string> files;
  for (const auto& [output, run] : conversions().runs) files.push_back(output);
  const auto outcome = mcl::test::validateGltfFiles(files);
  if (outcome.skipped) {
    WARN("glTF-Validator unavailable; converted parts not validated");
    return;
  }
  INFO(outcome.output);
  CHECK(outcome.passed);
  // Zero warnings as well: the summary line of every file says so.
  CHECK(mcl::test::countCleanFiles(outcome) == files.size());
}

TEST_CASE("conversion is deterministic and the tool writes what the writer makes", "[convert]") {
  const fs::path source = fs::path(MCL_SOURCE_DIR) / "examples/parts/car_front.dae";
  const std::string again = mcl::test::outputDirectory("convert-again") + "/car_front.glb";
  const Run run = mclPart("--convert " + quoted(source.string()) + " -o " + quoted(again));
  REQUIRE(run.status == 0);
  const std::string first = mcl::test::readFile(convertedPath(source, ".glb"));
  CHECK((mcl::test::readFile(again) == first));  // (bytes: not printed)
  std::string inProcess;
  mcl::engine::writePartGlb(*load(source.string()), inProcess);
  CHECK((inProcess == first));
}

TEST_CASE("a converted .glb converts again to the same document", "[convert]") {
  const fs::path source = fs::path(MCL_SOURCE_DIR) / "examples/parts/car_front.dae";
  const std::string first = convertedPath(source, ".glb");
  const std::string again = mcl::test::outputDirectory("convert-glb") + "/car_front.glb";
  const Run run = mclPart("--convert " + quoted(first) + " -o " + quoted(again));
  INFO(run.err);
  REQUIRE(run.status == 0);
  // The JSON chunks are equal; the binary ones may differ in the last bit of a normal, which
  // every load normalises again.
  CHECK(glbChunks(mcl::test::readFile(again)).json == glbChunks(mcl::test::readFile(first)).json);
  checkSameMesh(*load(first), *load(again));
}

TEST_CASE("the writer keeps large index ranges, texture coordinates and reports case losses", "[convert]") {
  // 70 000 vertices need UNSIGNED_INT indices; one texcoord and one anchor name with capitals.
  Part part;
  part.path = "strip.dae";
  const std::uint32_t columns = 35'000;
  for (std::uint32_t i = 0; i < columns; ++i)
    for (float y : {0.0f, 1.0f}) {
      part.positions.push_back({float(i) * 0.001f, y, 0.0f});
      part.normals.push_back({0.0f, 0.0f, 1.0f});
      part.colors.push_back({1.0f, 0.5f, 0.25f, 1.0f});
      part.texcoords.push_back({float(i) / float(columns), y * 0.75f});
      part.positionIndex.push_back(std::uint32_t(part.positionIndex.size()));
    }
  for (std::uint32_t i = 0; i + 1 < columns; ++i) {
    // Vertices in the order the triangles first use them, as every loader numbers them.
    const std::uint32_t a = 2 * i, b = 2 * i + 1, c = 2 * i + 2, d = 2 * i + 3;
    part.indices.insert(part.indices.end(), {a, b, c, b, d, c});
  }
  mcl::engine::ShapeKey lift{"Lift", std::vector<glm::vec3>(part.positions.size(), glm::vec3(0, 0.5f, 0)), {}, 0.25f};
  part.shapeKeys.push_back(lift);
  part.colorAnchors.push_back({"Hitch", {0, 1}});
  part.staticAnchors.push_back({"origin", glm::vec3(0.0f)});
  part.boundsMin = part.positions.front();
  part.boundsMax = part.positions.back();

  const auto losses = mcl::engine::partGltfLosses(part);
  REQUIRE(losses.size() == 1);
  CHECK(losses[0].find("'hitch'") != std::string::npos);

  const std::string folder = mcl::test::outputDirectory("convert-strip");
  std::string bytes;
  mcl::engine::writePartGlb(part, bytes);
  mcl::engine::LoadError error;
  const auto copy = mcl::engine::loadGltfBytes(bytes, folder + "/strip.glb", error);
  INFO(error.format());
  REQUIRE(copy);
  CHECK((copy->indices == part.indices));
  CHECK(firstDifference(part.texcoords, copy->texcoords) == part.texcoords.size());
  CHECK(firstDifference(part.colors, copy->colors) == part.colors.size());
  // COLOR_0 holds the paint linear, as glTF and Blender's exporter have it: sRGB 0.5 is 0.214.
  {
    const GlbChunks chunks = glbChunks(bytes);
    const auto document = nlohmann::json::parse(chunks.json);
    const auto& attributes = document["meshes"][0]["primitives"][0]["attributes"];
    const auto& accessor = document["accessors"][attributes["COLOR_0"].get<std::size_t>()];
    const auto& view = document["bufferViews"][accessor["bufferView"].get<std::size_t>()];
    float green = 0;
    std::memcpy(&green, bytes.data() + chunks.binStart + view["byteOffset"].get<std::size_t>() + 4, 4);
    CHECK(green == Approx(0.21404f).margin(1e-4));
  }
  REQUIRE(copy->colorAnchors.size() == 1);
  CHECK(copy->colorAnchors[0].name == "hitch");
  glm::vec3 at;
  REQUIRE(copy->anchorPosition("hitch", {1.0f}, at));
  CHECK(near(at, {0.0f, 1.0f, 0.0f}));
  REQUIRE(copy->anchorPosition("origin", {}, at));
  CHECK(near(at, glm::vec3(0.0f)));
  REQUIRE(copy->shapeKeys.size() == 1);
  CHECK(copy->shapeKeys[0].fileWeight == 0.25f);

  std::string gltf;
  mcl::engine::writePartGltf(part, gltf);
  const auto fromText = mcl::engine::loadGltfBytes(gltf, folder + "/strip.gltf", error);
  REQUIRE(fromText);
  CHECK((fromText->indices == part.indices));

  for (const char* extension : {".glb", ".gltf"}) {
    const std::string path = folder + "/strip" + extension;
    std::FILE* file = std::fopen(path.c_str(), "wb");
    REQUIRE(file);
    const std::string& content = std::string(extension) == ".glb" ? bytes : gltf;
    std::fwrite(content.data(), 1, content.size(), file);
    std::fclose(file);
  }
  const auto outcome = mcl::test::validateGltfFiles({folder + "/strip.glb", folder + "/strip.gltf"});
  INFO(outcome.output);
  CHECK((outcome.skipped || outcome.passed));
}

TEST_CASE("mcl-part --convert refuses bad uses with exit status 1", "[convert]") {
  const std::string part = quoted((fs::path(MCL_SOURCE_DIR) / "examples/parts/tyre.dae").string());
  const std::string folder = mcl::test::outputDirectory("convert-refused");

  const Run obj = mclPart("--convert " + part + " -o " + quoted(folder + "/tyre.obj"));
  CHECK(obj.status == 1);
  CHECK(obj.err.find("must be a .glb or .gltf file") != std::string::npos);
  CHECK_FALSE(fs::exists(folder + "/tyre.obj"));

  const Run missing = mclPart("--convert " + quoted(folder + "/missing.dae") + " -o " + quoted(folder + "/m.glb"));
  CHECK(missing.status == 1);
  CHECK(missing.err.find("error[MCL010]") != std::string::npos);
  CHECK_FALSE(fs::exists(folder + "/m.glb"));

  const Run unwritable = mclPart("--convert " + part + " -o " + quoted(folder + "/no/such/folder/tyre.glb"));
  CHECK(unwritable.status == 1);
  CHECK(unwritable.err.find("mcl-part: error: cannot") != std::string::npos);

  CHECK(mclPart("--convert " + part).status != 0);                                     // no -o
  CHECK(mclPart(part + " -o " + quoted(folder + "/tyre.glb")).status != 0);             // -o without --convert
  CHECK(mclPart("--convert " + part + " -o " + quoted(folder + "/t.glb") + " --json").status != 0);
  CHECK_FALSE(fs::exists(folder + "/tyre.glb"));
}

TEST_CASE("mcl-part describes a .glb part in text as well", "[convert]") {
  const fs::path source = fs::path(MCL_SOURCE_DIR) / "examples/parts/tyre.dae";
  const std::string converted = convertedPath(source, ".glb");
  const Run run = mclPart(quoted(converted));
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK(run.out.rfind(converted + ": ", 0) == 0);
  CHECK(run.out.find(" triangles\n") != std::string::npos);
}

// A COLLADA part lists its colour anchors in the order of its colour sets, and a set painted
// all black is still an anchor (without vertices, at the origin). The glTF reader lists anchors
// in the order their first white vertex comes and leaves out a layer with none, so these two
// are expected to fail until it keeps the attributes' order and every layer.
namespace {

Part quadWithAnchors() {
  // One quad; `rear` is painted on the last vertices, `front` on the first, `unpainted` nowhere.
  Part part;
  part.path = "quad.dae";
  part.positions = {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}};
  part.normals.assign(4, glm::vec3(0, 1, 0));
  part.colors.assign(4, glm::vec4(1.0f));
  part.positionIndex = {0, 1, 2, 3};
  part.indices = {0, 2, 1, 0, 3, 2};
  part.colorAnchors = {{"rear", {2, 3}}, {"front", {0, 1}}, {"unpainted", {}}};
  return part;
}

std::shared_ptr<Part> writtenAndRead(const Part& part) {
  std::string bytes;
  mcl::engine::writePartGlb(part, bytes);
  mcl::engine::LoadError error;
  auto copy = mcl::engine::loadGltfBytes(bytes, "quad.glb", error);
  INFO(error.format());
  REQUIRE(copy);
  return copy;
}

}  // namespace

TEST_CASE("colour anchors keep their order", "[convert]") {
  const auto copy = writtenAndRead(quadWithAnchors());
  std::vector<std::string> names;
  for (const auto& anchor : copy->colorAnchors) names.push_back(anchor.name);
  CHECK(names == std::vector<std::string>{"rear", "front", "unpainted"});
}

TEST_CASE("an anchor without white vertices stays an anchor", "[convert]") {
  const Part part = quadWithAnchors();
  const auto copy = writtenAndRead(part);
  glm::vec3 want, got;
  REQUIRE(part.anchorPosition("unpainted", {}, want));
  REQUIRE(copy->anchorPosition("unpainted", {}, got));
  CHECK(near(want, got));
}

TEST_CASE("painted anchors of a part land where they did", "[convert]") {
  const Part part = quadWithAnchors();
  const auto copy = writtenAndRead(part);
  for (const char* name : {"rear", "front"}) {
    glm::vec3 want, got;
    REQUIRE(part.anchorPosition(name, {}, want));
    INFO(name);
    REQUIRE(copy->anchorPosition(name, {}, got));
    CHECK(near(want, got));
  }
}

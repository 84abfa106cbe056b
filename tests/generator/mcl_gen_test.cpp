// mcl-gen as a user runs it: exit codes, messages with locations, files written.
#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "generator_support.h"
#include "glb_reader.h"
#include "gltf_validator.h"
#include "read_file.h"

namespace {

struct Result {
  int status = -1;
  std::string output;  // stdout and stderr
};

// Runs mcl-gen; `output` holds stdout and, unless `stdoutOnly`, stderr.
Result mclGen(const std::string& arguments, bool stdoutOnly = false) {
  Result result;
  const std::string command =
      std::string("'") + MCL_GEN_EXECUTABLE + "' " + arguments + (stdoutOnly ? " 2>/dev/null" : " 2>&1");
  FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe);
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string quoted(const std::string& path) { return "'" + path + "'"; }

}  // namespace

TEST_CASE("mcl-gen --attrs --json lists every attribute with its origin", "[mcl-gen]") {
  const Result r = mclGen(quoted(mcl::test::fixturePath("limits.mcl")) + " --attrs --json");
  REQUIRE(r.status == 0);
  const auto json = nlohmann::json::parse(r.output);
  const auto& attributes = json["attributes"];
  REQUIRE(attributes.size() == 7);  // n, copies, gap, then width, height, length, wear
  CHECK(attributes[0]["name"] == "n");
  CHECK(attributes[0]["type"] == "int");
  CHECK(attributes[0]["min"] == 0);
  CHECK(attributes[0]["max"] == 1000);
  CHECK(attributes[0]["default"] == 3);
  CHECK(attributes[0]["origin"] == "declared");
  CHECK(attributes[0]["line"] == 3);
  CHECK(attributes[2]["default"] == 1.0);
  CHECK(attributes[3]["name"] == "width");
  CHECK(attributes[3]["origin"] == "builtin");
  CHECK(attributes[6]["name"] == "wear");
  CHECK(attributes[6]["min"] == 0);
  CHECK(attributes[6]["max"] == 1);
  CHECK(attributes[6]["default"] == 0);

  // Shape keys of the loaded parts are attributes too.
  const Result shapes = mclGen(quoted(mcl::test::fixturePath("colors.mcl")) + " --attrs --json");
  REQUIRE(shapes.status == 0);
  const auto keys = nlohmann::json::parse(shapes.output)["attributes"];
  REQUIRE_FALSE(keys.empty());
  CHECK(keys.back()["name"] == "stretch");
  CHECK(keys.back()["origin"] == "shapeKey");
}

TEST_CASE("mcl-gen writes a valid file, and refuses bad input with located errors", "[mcl-gen]") {
  const std::string dir = mcl::test::outputDirectory("mcl-gen");
  const std::string snap = quoted(mcl::test::fixturePath("snap.mcl"));

  const Result ok = mclGen(snap + " --set stretch=0.5 --seed 3 -o " + quoted(dir + "/car.glb"));
  INFO(ok.output);
  REQUIRE(ok.status == 0);
  REQUIRE(std::filesystem::exists(dir + "/car.glb"));
  CHECK(mclGen(snap + " -o " + quoted(dir + "/car.gltf")).status == 0);
  CHECK(mclGen(snap + " -o " + quoted(dir + "/car.obj")).status == 0);
  CHECK(std::filesystem::file_size(dir + "/car.obj") > 100);

  const Result outside = mclGen(snap + " --set stretch=1.5 -o " + quoted(dir + "/bad.glb"));
  CHECK(outside.status == 1);
  CHECK(outside.output.find("snap.mcl:2:12: error[MCL201]: attribute 'stretch' = 1.5 is outside its range [0, 1]") !=
        std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir + "/bad.glb"));

  const Result broken = mclGen(quoted(mcl::test::fixturePath("broken.mcl")) + " -o " + quoted(dir + "/broken.glb"));
  CHECK(broken.status == 1);
  CHECK(broken.output.find("broken.mcl:3:18: error[MCL002]") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir + "/broken.glb"));

  CHECK(mclGen(snap + " --set stretch=abc").status == 2);
  CHECK(mclGen(snap + " --primary red").status == 2);
  CHECK(mclGen(snap + " -o car.fbx").status == 2);

  const Result deep = mclGen(quoted(mcl::test::fixturePath("limits.mcl")) + " --set n=100 --dry-run");
  CHECK(deep.status == 1);
  CHECK(deep.output.find("error[MCL202]") != std::string::npos);
  CHECK(mclGen(quoted(mcl::test::fixturePath("limits.mcl")) + " --set n=100 --max-depth 128 --dry-run").status == 0);

  const auto outcome = mcl::test::validateGltfFiles({dir + "/car.glb", dir + "/car.gltf"});
  if (!outcome.skipped) {
    INFO(outcome.output);
    CHECK(outcome.passed);
  }
}

TEST_CASE("mcl-gen --count makes one file per seed; --dry-run writes none", "[mcl-gen]") {
  const std::string dir = mcl::test::outputDirectory("mcl-gen-count");
  const std::string random = quoted(mcl::test::fixturePath("random.mcl"));
  const Result r = mclGen(random + " --count 5 --seed 10 --jobs 2 --randomize --out-dir " + quoted(dir + "/out"));
  INFO(r.output);
  REQUIRE(r.status == 0);
  for (int seed = 10; seed < 15; ++seed) CHECK(std::filesystem::exists(dir + "/out/random-" + std::to_string(seed) + ".glb"));
  CHECK_FALSE(std::filesystem::exists(dir + "/out/random-15.glb"));
  // Batch and single runs agree byte for byte.
  REQUIRE(mclGen(random + " --seed 12 --randomize -o " + quoted(dir + "/single.glb")).status == 0);
  const auto read = [](const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    std::string bytes;
    std::array<char, 4096> buffer;
    std::size_t n;
    while (f && (n = std::fread(buffer.data(), 1, buffer.size(), f)) > 0) bytes.append(buffer.data(), n);
    if (f) std::fclose(f);
    return bytes;
  };
  CHECK(read(dir + "/single.glb") == read(dir + "/out/random-12.glb"));

  const Result dry = mclGen(random + " --count 3 --dry-run --out-dir " + quoted(dir + "/dry"));
  CHECK(dry.status == 0);
  CHECK_FALSE(std::filesystem::exists(dir + "/dry"));
}

TEST_CASE("mcl-gen --tree shows rules with their source lines", "[mcl-gen]") {
  const Result r = mclGen(quoted(mcl::test::fixturePath("snap.mcl")) + " --tree --dry-run");
  REQUIRE(r.status == 0);
  CHECK(r.output.find("Car  (rule ") != std::string::npos);
  CHECK(r.output.find("snap.mcl:6, called at") != std::string::npos);
  CHECK(r.output.find("  Wheel  (rule ") != std::string::npos);
  CHECK(r.output.find("snap.mcl:7, called at") != std::string::npos);
  CHECK(r.output.find("- Tyre  (12 triangles") != std::string::npos);
}

namespace {

// Triangles per level of an MSFT_lod file, LOD 0 first: LOD 0 is every mesh node outside the
// levels' subtrees, level k the meshes under the root node's k-th MSFT_lod id.
std::vector<std::size_t> trianglesPerLevel(const nlohmann::json& gltf) {
  const auto& nodes = gltf["nodes"];
  const auto triangles = [&](const nlohmann::json& node) {
    std::size_t count = 0;
    if (node.contains("mesh"))
      for (const auto& primitive : gltf["meshes"][node["mesh"].get<std::size_t>()]["primitives"])
        count += gltf["accessors"][primitive["indices"].get<std::size_t>()]["count"].get<std::size_t>() / 3;
    return count;
  };
  std::vector<std::size_t> levels{0};
  std::vector<bool> inLevel(nodes.size(), false);
  for (const auto& id : nodes[0]["extensions"]["MSFT_lod"]["ids"]) {
    const auto& root = nodes[id.get<std::size_t>()];
    inLevel[id.get<std::size_t>()] = true;
    levels.push_back(0);
    for (const auto& child : root["children"]) {
      inLevel[child.get<std::size_t>()] = true;
      levels.back() += triangles(nodes[child.get<std::size_t>()]);
    }
  }
  for (std::size_t n = 0; n < nodes.size(); ++n)
    if (!inLevel[n]) levels[0] += triangles(nodes[n]);
  return levels;
}

}  // namespace

TEST_CASE("mcl-gen --lod writes the levels; --json and the manifest count them as the file holds them",
          "[mcl-gen][lod]") {
  const std::string dir = mcl::test::outputDirectory("mcl-gen-lod");
  const std::string car = quoted(std::string(MCL_SOURCE_DIR) + "/examples/hatchback/hatchback.mcl");
  const Result r = mclGen(car + " --randomize --seed 2 --lod 3 --json -o " + quoted(dir + "/car.glb"), true);
  INFO(r.output);
  REQUIRE(r.status == 0);
  const auto report = nlohmann::json::parse(r.output);
  CHECK(report["file"] == dir + "/car.glb");
  const auto& levels = report["levels"];
  REQUIRE(levels.size() == 3);
  CHECK(levels[0]["ratio"] == 1.0);
  CHECK(levels[1]["ratio"] == 0.5);
  CHECK(levels[2]["ratio"] == 0.25);
  CHECK(levels[0]["triangles"] == report["triangles"]);
  const std::vector<std::size_t> inFile = trianglesPerLevel(mcl::test::parseGlb(mcl::test::readFile(dir + "/car.glb")).json);
  REQUIRE(inFile.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    INFO("LOD " << k);
    CHECK(levels[k]["level"] == k);
    CHECK(levels[k]["triangles"] == inFile[k]);
  }
  CHECK(inFile[1] < inFile[0]);
  CHECK(inFile[2] < inFile[1]);

  // Without --lod, --json reports LOD 0 alone; a batch's manifest lists every level.
  const Result plain = mclGen(car + " --randomize --seed 2 --json --dry-run", true);
  REQUIRE(plain.status == 0);
  CHECK(nlohmann::json::parse(plain.output)["levels"].size() == 1);
  REQUIRE(mclGen(car + " --count 2 --jobs 2 --lod 0.4 --lod-form nodes --meshopt --out-dir " + quoted(dir + "/batch")).status == 0);
  std::istringstream manifest(mcl::test::readFile(dir + "/batch/manifest.jsonl"));
  std::size_t lines = 0;
  for (std::string line; std::getline(manifest, line); ++lines) {
    const auto entry = nlohmann::json::parse(line);
    REQUIRE(entry["levels"].size() == 2);
    CHECK(entry["levels"][1]["ratio"] == Approx(0.4));
    CHECK(entry["levels"][1]["triangles"] < entry["triangles"]);
  }
  CHECK(lines == 2);

  // With morph targets too; every file without an error or a warning.
  REQUIRE(mclGen(car + " --randomize --seed 2 --lod 3 --keep-morphs -o " + quoted(dir + "/morphs.gltf")).status == 0);
  const std::vector<std::string> files = {dir + "/car.glb", dir + "/morphs.gltf", dir + "/batch/hatchback-0.glb"};
  const auto outcome = mcl::test::validateGltfFiles(files);
  if (!outcome.skipped) {
    INFO(outcome.output);
    CHECK(outcome.passed);
    CHECK(mcl::test::countCleanFiles(outcome) == files.size());
  }
}

TEST_CASE("mcl-gen refuses bad --lod, --lod-error, --lod-form and --meshopt uses, saying what it expected",
          "[mcl-gen][lod]") {
  const std::string snap = quoted(mcl::test::fixturePath("snap.mcl")) + " --dry-run";
  const std::pair<const char*, const char*> cases[] = {
      {"--lod 1", "--lod expects a number of levels (2 to 8, counting LOD 0) or decreasing triangle ratios"},
      {"--lod 0.5,0.75", "got '0.5,0.75': each ratio must be smaller than the one before it"},
      {"--lod 1.5", "got '1.5': 1.5 is not between 0 and 1 (both excluded)"},
      {"--lod fine", "got 'fine': 'fine' is not a number"},
      {"--lod 3 --lod-error 2", "--lod-error expects a number in (0, 1]"},
      {"--lod 3 --lod-form unity", "--lod-form expects 'msft' (the MSFT_lod extension) or 'nodes'"},
      {"--lod-error 0.1", "--lod-error needs --lod"},
      {"--lod 3 -o car.obj", "--lod writes glTF (.glb or .gltf); OBJ has no levels of detail"},
      {"--meshopt -o car.gltf", "--meshopt compresses .glb files only"},
  };
  for (const auto& [arguments, message] : cases) {
    INFO(arguments);
    const Result r = mclGen(snap + " " + arguments);
    INFO(r.output);
    CHECK(r.status == 2);
    CHECK(r.output.rfind("mcl-gen: error: --", 0) == 0);
    CHECK(r.output.find(message) != std::string::npos);
  }
}

TEST_CASE("mcl-gen sets an enum attribute by name and lists its values", "[mcl-gen][enum]") {
  const std::string dir = mcl::test::outputDirectory("mcl-gen-enum");
  const std::string enums = quoted(mcl::test::fixturePath("enums.mcl"));
  const Result wagon = mclGen(enums + " --set style=wagon -o " + quoted(dir + "/wagon.glb"));
  INFO(wagon.output);
  CHECK(wagon.status == 0);
  CHECK(wagon.output.find("1 parts") != std::string::npos);  // a wagon: one tyre, no extra
  const Result misspelt = mclGen(enums + " --set style=wagn -o " + quoted(dir + "/wagn.glb"));
  CHECK(misspelt.status == 1);
  CHECK(misspelt.output.find("enum attribute 'style' has no value 'wagn'; its values are 'sedan', 'coupe', 'wagon'; "
                             "did you mean 'wagon'?") != std::string::npos);
  const Result listed = mclGen(enums + " --attrs");
  CHECK(listed.output.find("sedan | coupe | wagon") != std::string::npos);
  CHECK(listed.output.find("default \"coupe\"") != std::string::npos);
}

// docs/generator.md promises files without a glTF-Validator error or warning for every option:
// every example, as mcl-gen writes it, new and worn, with its colours as modelled, with levels of
// detail in both forms, compressed, and with each paint finish (the examples have none of their
// own, so a copy of each gets one on its start rule).
TEST_CASE("every example with every output option passes the glTF-Validator without a warning",
          "[mcl-gen][validator][examples]") {
  namespace fs = std::filesystem;
  const std::string dir = mcl::test::outputDirectory("mcl-gen-examples");
  // The copy keeps the examples' relative include and part paths.
  fs::copy(std::string(MCL_SOURCE_DIR) + "/examples", dir + "/examples",
           fs::copy_options::recursive | fs::copy_options::skip_symlinks);
  struct Example {
    const char *file, *start, *finish;
  };
  const Example examples[] = {{"hatchback/hatchback.mcl", "Hatchback", "Satin"},
                              {"sports/sports.mcl", "SportsCar", "Metallic"},
                              {"pickup/pickup.mcl", "Pickup", "Matte"},
                              {"van/van.mcl", "Vehicle", "0.3, 0.2, 0.7"},
                              {"thesis/fig4_2.mcl", "Car", "Metallic"},
                              {"spaceship/spaceship.mcl", "Ship", "Satin"}};
  const std::pair<const char*, const char*> variants[] = {
      {"plain", ".glb"},
      {"worn", ".glb"},
      {"original-colors", ".glb"},
      {"lod-msft", ".glb"},
      {"lod-nodes", ".gltf"},
      {"meshopt", ".glb"},
      {"lod-meshopt-worn", ".glb"},
      {"finish", ".glb"}};
  std::vector<std::string> files;
  for (const Example& example : examples) {
    const std::string source = dir + "/examples/" + example.file;
    // The finish variant: finish(...) as the first item of the start rule, for the whole vehicle.
    std::string text = mcl::test::readFile(source);
    const std::string rule = "\n" + std::string(example.start) + " ->";
    const std::size_t at = text.find(rule);
    REQUIRE(at != std::string::npos);
    text.insert(at + rule.size(), std::string(" finish(") + example.finish + "),");
    const std::string finished = source.substr(0, source.size() - 4) + "-finish.mcl";
    std::ofstream(finished) << text;

    const std::string stem = fs::path(example.file).stem().string();
    for (const auto& [variant, extension] : variants) {
      const std::string variantName = variant;
      const std::string options = variantName == "worn"               ? " --set wear=1"
                                  : variantName == "original-colors"  ? " --original-colors"
                                  : variantName == "lod-msft"         ? " --lod 3 --lod-form msft"
                                  : variantName == "lod-nodes"        ? " --lod 3 --lod-form nodes"
                                  : variantName == "meshopt"          ? " --meshopt"
                                  : variantName == "lod-meshopt-worn" ? " --lod 3 --meshopt --set wear=1"
                                                                      : "";
      files.push_back(dir + "/" + stem + "-" + variantName + extension);
      const Result r = mclGen(quoted(variantName == "finish" ? finished : source) + " --randomize --seed 1" + options +
                              " -o " + ::quoted(files.back()));
      INFO(example.file << " " << variantName << ": " << r.output);
      REQUIRE(r.status == 0);
      if (variantName == "lod-nodes") {
        // Every level keeps LOD 0's materials (the levels once came out as one material-less
        // primitive each, which viewers draw plain white).
        const auto gltf = nlohmann::json::parse(mcl::test::readFile(files.back()));
        std::size_t primitives = 0;
        for (const auto& mesh : gltf["meshes"])
          for (const auto& primitive : mesh["primitives"]) {
            ++primitives;
            CHECK(primitive.contains("material"));
          }
        CHECK(primitives > 3 * gltf["materials"].size());
      }
    }
  }
  const auto outcome = mcl::test::validateGltfFiles(files);
  if (outcome.skipped) {
    WARN("glTF-Validator unavailable: validation skipped");
    return;
  }
  INFO(outcome.output);
  CHECK(outcome.passed);
  CHECK(mcl::test::countCleanFiles(outcome) == files.size());
}

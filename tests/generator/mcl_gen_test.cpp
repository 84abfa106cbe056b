// mcl-gen as a user runs it: exit codes, messages with locations, files written.
#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "generator_support.h"
#include "gltf_validator.h"

namespace {

struct Result {
  int status = -1;
  std::string output;  // stdout and stderr
};

Result mclGen(const std::string& arguments) {
  Result result;
  const std::string command = std::string("'") + MCL_GEN_EXECUTABLE + "' " + arguments + " 2>&1";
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
  REQUIRE(attributes.size() == 6);  // n, copies, gap, then width, height, length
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

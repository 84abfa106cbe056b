// The mcl-part command line: JSON at chosen weights, and MCL011 errors with their location.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "collada_test_support.h"

using namespace collada_test;

#ifdef MCL_PART_EXE
namespace {

struct Run {
  int exitCode = -1;
  std::string out, err;
};

Run runPart(const std::string& arguments) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string outFile = (dir / "mcl_part_test.out").string(), errFile = (dir / "mcl_part_test.err").string();
  const std::string command = std::string("\"") + MCL_PART_EXE + "\" " + arguments + " >" + outFile + " 2>" + errFile;
  Run run;
  const int status = std::system(command.c_str());
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  auto slurp = [](const std::string& file) {
    std::ifstream in(file);
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
  };
  run.out = slurp(outFile);
  run.err = slurp(errFile);
  return run;
}

std::array<float, 3> xyz(const nlohmann::json& j) { return {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()}; }

}  // namespace

TEST_CASE("mcl-part --json lists keys, anchors and bounds at weights 0", "[collada][mcl-part]") {
  const Run run = runPart("\"" + fixture("blender_morph.dae") + "\" --json");
  INFO(run.err);
  REQUIRE(run.exitCode == 0);
  const auto j = nlohmann::json::parse(run.out);
  CHECK(j["shape_keys"] == nlohmann::json::array({"Long", "Tall"}));
  CHECK(xyz(j["anchors"]["wheel_front"]) == std::array<float, 3>{0, 0, 2});
  CHECK(xyz(j["static_anchors"]["exhaust"]) == std::array<float, 3>{0, 0.5f, -3});
  CHECK(xyz(j["bbox"]["min"]) == std::array<float, 3>{-1, 0, -2});
  CHECK(xyz(j["bbox"]["max"]) == std::array<float, 3>{1, 1, 2});
  CHECK(j["triangles"] == 6);
  CHECK(j["vertices"].get<int>() > 0);
}

TEST_CASE("mcl-part applies --file-weights and --weight, outside [0, 1] too", "[collada][mcl-part]") {
  const Run fileWeights = runPart("\"" + fixture("blender_morph.dae") + "\" --file-weights --json");
  REQUIRE(fileWeights.exitCode == 0);
  CHECK(nlohmann::json::parse(fileWeights.out)["anchors"]["wheel_front"][2].get<float>() == Approx(2.25f));
  const Run explicitWeights = runPart("\"" + fixture("blender_morph.dae") + "\" --weight Long=2 --weight Tall=-0.5 --json");
  REQUIRE(explicitWeights.exitCode == 0);
  const auto j = nlohmann::json::parse(explicitWeights.out);
  CHECK(j["anchors"]["wheel_front"][2].get<float>() == Approx(4.0f));
  CHECK(j["bbox"]["max"][1].get<float>() == Approx(0.5f));  // the apex lowered by Tall = -0.5
}

TEST_CASE("mcl-part reports load errors as MCL011 with file, line and column", "[collada][mcl-part]") {
  const std::string bad = (std::filesystem::temp_directory_path() / "mcl_part_bad.dae").string();
  std::ofstream(bad) << "<?xml version=\"1.0\"?>\n<COLLADA>\n  <library_visual_scenes><visual_scene id=\"s\">\n"
                        "    <node><instance_geometry url=\"#nowhere\"/></node>\n"
                        "  </visual_scene></library_visual_scenes>\n</COLLADA>\n";
  const Run run = runPart("\"" + bad + "\" --json");
  CHECK(run.exitCode == 1);
  CHECK(run.err.rfind(bad + ":4:11: error[MCL011]: ", 0) == 0);
  CHECK(run.err.find("nowhere") != std::string::npos);
  const Run unknownKey = runPart("\"" + fixture("blender_morph.dae") + "\" --weight Wide=1");
  CHECK(unknownKey.exitCode == 1);
  CHECK(unknownKey.err.find("no shape key 'Wide'") != std::string::npos);
  const Run missing = runPart("\"" + fixture("absent.dae") + "\"");
  CHECK(missing.exitCode == 1);
  CHECK(missing.err.find("error[MCL010]") != std::string::npos);
}
#endif

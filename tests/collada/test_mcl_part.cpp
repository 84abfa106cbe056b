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

#ifdef MCL_PART_EXE
TEST_CASE("mcl-part's command line: text output, option forms, help and usage errors", "[collada][mcl-part]") {
  const std::string part = "\"" + fixture("blender_morph.dae") + "\"";
  // The text report, with the weights as given (attached values and -w too).
  const Run text = runPart(part + " -w Long=2 --weight=Tall=-0.5");
  REQUIRE(text.exitCode == 0);
  CHECK(text.out.find("shape keys: Long=2 Tall=-0.5\n") != std::string::npos);
  CHECK(text.out.find("anchor wheel_front [0.0,0.0,4.0]\n") != std::string::npos);
  CHECK(text.out.find("static anchor exhaust [0.0,0.5,-3.0]\n") != std::string::npos);
  CHECK(text.out.find("bbox ") != std::string::npos);
  const Run attached = runPart(part + " -wLong=2 --json");
  REQUIRE(attached.exitCode == 0);
  CHECK(nlohmann::json::parse(attached.out)["anchors"]["wheel_front"][2].get<float>() == Approx(4.0f));

  const Run help = runPart("--help");
  CHECK(help.exitCode == 0);
  CHECK(help.out.find("mcl-part --convert PART -o OUT.glb|OUT.gltf") != std::string::npos);
  CHECK(help.out.find("--file-weights") != std::string::npos);
  const Run version = runPart("--version");
  CHECK(version.exitCode == 0);
  CHECK(version.out.rfind("mcl-part ", 0) == 0);

  // Every usage error: exit status 2 and what is wrong, never a load attempt.
  const std::pair<std::string, std::string> wrong[] = {
      {"", "no part given"},
      {part + " --bogus", "unknown option '--bogus'"},
      {part + " other.dae", "unexpected argument 'other.dae'"},
      {part + " --weight", "--weight needs a value"},
      {part + " --json=yes", "--json takes no value"},
      {"--convert " + part, "--convert needs --output"},
      {part + " -o out.glb", "--output is only for --convert"},
      {"--convert " + part + " -o out.glb --json", "--convert writes the part"},
  };
  for (const auto& [arguments, message] : wrong) {
    INFO("mcl-part " << arguments);
    const Run run = runPart(arguments);
    CHECK(run.exitCode == 2);
    CHECK(run.out.empty());
    CHECK(run.err.rfind("mcl-part: error: " + message, 0) == 0);
    CHECK(run.err.find("Run with --help") != std::string::npos);
  }
  // "--" ends the options: a part whose name starts with a dash is still a part.
  const Run dashed = runPart("-- -absent.dae");
  CHECK(dashed.exitCode == 1);
  CHECK(dashed.err.find("error[MCL010]") != std::string::npos);
}
#endif

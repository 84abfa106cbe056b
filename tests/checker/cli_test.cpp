// End-to-end: the real mcl-check binary on the fixture folders in fixtures/.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "mcl/lang/codes.h"
#include "run_check.h"

using namespace checker_test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) out.push_back(line);
  return out;
}

// The codes of a gcc-format report, in order.
std::vector<std::string> codesOf(const std::string& gccOutput) {
  std::vector<std::string> codes;
  std::regex first(R"(^[^:]+:\d+:\d+: \w+\[(MCL\d{3})\]: )");
  for (const auto& line : lines(gccOutput)) {
    std::smatch m;
    if (std::regex_search(line, m, first)) codes.push_back(m[1]);
  }
  return codes;
}

std::size_t countOf(const std::vector<std::string>& codes, const std::string& code) {
  return static_cast<std::size_t>(std::count(codes.begin(), codes.end(), code));
}

}  // namespace

TEST_CASE("text format: first line, excerpt with underline, notes, fix hints, summary", "[cli][text]") {
  auto r = runCheck("--no-models --color=never bad.mcl", fixtures() / "text");
  CHECK(r.status == 1);
  CHECK(r.err.empty());
  CHECK(r.out ==
        "bad.mcl:3:12: error[MCL008]: attribute 'width' is defined twice\n"
        "    3 | attr float width (1, 2);\n"
        "      |            ^~~~~\n"
        "bad.mcl:2:12: note: first defined here\n"
        "    2 | attr float width (0.5, 3);\n"
        "      |            ^~~~~\n"
        "bad.mcl:5:18: error[MCL002]: unknown rule 'Wheel'; did you mean 'Wheels'?\n"
        "    5 | Car -> container(Wheel), render(Body);\n"
        "      |                  ^~~~~\n"
        "  help: replace with 'Wheels' (safe fix)\n"
        "bad.mcl:8:7: warning[MCL102]: model 'Spare' is never rendered\n"
        "    8 | model Spare \"spare\";\n"
        "      |       ^~~~~\n"
        "2 errors, 1 warning in 1 file\n"
        "1 finding has a safe fix (run with --fix)\n");
}

TEST_CASE("control characters of a rule file never reach the terminal", "[cli][text]") {
  fs::path dir = fs::path(MCL_CHECKER_WORK_DIR) / "control";
  writeAll(dir / "esc.mcl", "start Car;\nCar -> container(Wheel); // \x1b[2J\x07 clears the screen\n");
  auto r = runCheck("--no-models --color=never esc.mcl", dir);
  CHECK(r.status == 1);
  CHECK(r.out.find('\x1b') == std::string::npos);
  CHECK(r.out.find('\x07') == std::string::npos);
  CHECK(r.out.find("    2 | Car -> container(Wheel); // ?[2J? clears the screen\n") != std::string::npos);
}

TEST_CASE("gcc format prints only the first lines", "[cli][gcc]") {
  auto r = runCheck("--no-models --format gcc bad.mcl", fixtures() / "text");
  CHECK(r.status == 1);
  CHECK(r.out ==
        "bad.mcl:3:12: error[MCL008]: attribute 'width' is defined twice\n"
        "bad.mcl:5:18: error[MCL002]: unknown rule 'Wheel'; did you mean 'Wheels'?\n"
        "bad.mcl:8:7: warning[MCL102]: model 'Spare' is never rendered\n");
}

TEST_CASE("exit status: 0 clean or warnings only, 1 errors or --werror, 2 usage and I/O", "[cli][exit]") {
  auto dir = fixtures() / "text";
  auto clean = runCheck("--no-models clean.mcl", dir);
  CHECK(clean.status == 0);
  CHECK(clean.out == "0 errors, 0 warnings in 1 file\n");
  CHECK(runCheck("--no-models warn.mcl", dir).status == 0);
  CHECK(runCheck("--no-models --werror warn.mcl", dir).status == 1);
  CHECK(runCheck("--no-models --werror clean.mcl", dir).status == 0);

  auto missing = runCheck("--no-models clean.mcl nothere.mcl", dir);
  CHECK(missing.status == 2);
  CHECK(missing.err.find("'nothere.mcl': no such file or directory") != std::string::npos);
  CHECK(missing.out.find("in 1 file") != std::string::npos);  // the readable file was still checked

  for (const char* args : {"", "--bogus clean.mcl", "--format xml clean.mcl", "--select XYZ clean.mcl",
                           "--jobs 0 clean.mcl", "--fix --diff clean.mcl", "--unsafe-fixes clean.mcl",
                           "'no*match*.mcl'"}) {
    INFO(args);
    auto r = runCheck(args, dir);
    CHECK(r.status == 2);
    CHECK(r.err.find("mcl-check: error: ") == 0);
    CHECK(r.out.empty());
  }
  CHECK(runCheck("--help", dir).status == 0);
  CHECK(runCheck("--version", dir).out.find("mcl-check 1.") == 0);
}

TEST_CASE("--list-codes prints the one code table", "[cli]") {
  auto r = runCheck("--list-codes", fixtures());
  CHECK(r.status == 0);
  auto printed = lines(r.out);
  REQUIRE(printed.size() == mcl::diagnosticCodes().size());
  for (std::size_t i = 0; i < printed.size(); ++i) CHECK(printed[i].find(mcl::diagnosticCodes()[i].code) == 0);
}

TEST_CASE("colour only on a terminal or with --color=always", "[cli][text]") {
  auto dir = fixtures() / "text";
  CHECK(runCheck("--no-models bad.mcl", dir).out.find('\x1b') == std::string::npos);  // stdout is a file here
  auto coloured = runCheck("--no-models --color=always bad.mcl", dir);
  CHECK(coloured.out.find("\x1b[1;31merror[MCL008]") != std::string::npos);
  CHECK(coloured.out.find("\x1b[1;35mwarning[MCL102]") != std::string::npos);
}

TEST_CASE("json: one document with offsets, lines, columns, notes and fixes", "[cli][json]") {
  auto r = runCheck("--no-models --format json bad.mcl", fixtures() / "text");
  CHECK(r.status == 1);
  json doc = json::parse(r.out);
  CHECK(doc["version"] == 1);
  CHECK(doc["tool"]["name"] == "mcl-check");
  CHECK(doc["summary"]["errors"] == 2);
  CHECK(doc["summary"]["warnings"] == 1);
  CHECK(doc["summary"]["files"] == 1);
  REQUIRE(doc["files"].size() == 1);
  CHECK(doc["files"][0]["path"] == "bad.mcl");
  std::string source = readAll(fixtures() / "text" / "bad.mcl");
  REQUIRE(doc["diagnostics"].size() == 3);
  for (const auto& d : doc["diagnostics"]) {
    for (const char* key : {"code", "severity", "path", "range", "message", "notes", "fixes"}) CHECK(d.contains(key));
    std::size_t begin = d["range"]["start"]["offset"], end = d["range"]["end"]["offset"];
    // Line and column agree with the offset.
    std::size_t lineStart = source.rfind('\n', begin == 0 ? 0 : begin - 1);
    lineStart = lineStart == std::string::npos ? 0 : lineStart + 1;
    CHECK(d["range"]["start"]["column"] == begin - lineStart + 1);
    CHECK(d["range"]["start"]["line"] == 1 + std::count(source.begin(), source.begin() + begin, '\n'));
    CHECK(end >= begin);
  }
  const auto& unknownRule = doc["diagnostics"][1];
  CHECK(unknownRule["code"] == "MCL002");
  CHECK(unknownRule["severity"] == "error");
  std::size_t begin = unknownRule["range"]["start"]["offset"], end = unknownRule["range"]["end"]["offset"];
  CHECK(source.substr(begin, end - begin) == "Wheel");
  REQUIRE(unknownRule["fixes"].size() == 1);
  CHECK(unknownRule["fixes"][0]["applicability"] == "safe");
  CHECK(unknownRule["fixes"][0]["edits"][0]["newText"] == "Wheels");
  const auto& duplicate = doc["diagnostics"][0];
  REQUIRE(duplicate["notes"].size() == 1);
  CHECK(duplicate["notes"][0]["path"] == "bad.mcl");
  CHECK(duplicate["notes"][0]["range"]["start"]["line"] == 2);
}

TEST_CASE("sarif: 2.1.0 with rule metadata for every code, results, related locations, fixes", "[cli][sarif]") {
  auto r = runCheck("--no-models --format sarif bad.mcl", fixtures() / "text");
  CHECK(r.status == 1);
  json doc = json::parse(r.out);
  CHECK(doc["version"] == "2.1.0");
  CHECK(doc["$schema"].get<std::string>().find("sarif-2.1.0") != std::string::npos);
  REQUIRE(doc["runs"].size() == 1);
  const auto& run = doc["runs"][0];
  const auto& rules = run["tool"]["driver"]["rules"];
  CHECK(run["tool"]["driver"]["name"] == "mcl-check");
  REQUIRE(rules.size() == mcl::diagnosticCodes().size());
  for (std::size_t i = 0; i < rules.size(); ++i) {
    const auto& info = mcl::diagnosticCodes()[i];
    CHECK(rules[i]["id"] == info.code);
    CHECK(rules[i]["name"] == info.name);
    CHECK(!rules[i]["shortDescription"]["text"].get<std::string>().empty());
    std::string anchor = "diagnostics.md#mcl" + std::string(info.code).substr(3);
    CHECK(rules[i]["helpUri"].get<std::string>().find(anchor) != std::string::npos);
    CHECK(rules[i]["defaultConfiguration"]["level"] == (info.severity == mcl::Severity::Error ? "error" : "warning"));
  }
  const auto& results = run["results"];
  REQUIRE(results.size() == 3);
  for (const auto& result : results) {
    CHECK(rules[result["ruleIndex"].get<std::size_t>()]["id"] == result["ruleId"]);
    const auto& location = result["locations"][0]["physicalLocation"];
    CHECK(location["artifactLocation"]["uri"] == "bad.mcl");
    CHECK(location["artifactLocation"]["uriBaseId"] == "SRCROOT");
    for (const char* key : {"startLine", "startColumn", "endLine", "endColumn"}) CHECK(location["region"].contains(key));
  }
  CHECK(results[0]["level"] == "error");
  CHECK(results[2]["level"] == "warning");
  CHECK(results[0]["relatedLocations"][0]["physicalLocation"]["region"]["startLine"] == 2);
  const auto& region = results[1]["locations"][0]["physicalLocation"]["region"];
  CHECK(region["startLine"] == 5);
  CHECK(region["startColumn"] == 18);
  CHECK(region["endColumn"] == 23);  // one past the end of "Wheel"
  CHECK(region["snippet"]["text"] == "Wheel");
  const auto& replacement = results[1]["fixes"][0]["artifactChanges"][0]["replacements"][0];
  CHECK(replacement["insertedContent"]["text"] == "Wheels");
  CHECK(replacement["deletedRegion"]["startColumn"] == 18);
}

TEST_CASE("sarif passes Microsoft's SARIF validator", "[cli][sarif][validator]") {
  fs::path tool = fs::path(MCL_SARIF_TOOL_DIR) / "node_modules/@microsoft/sarif-multitool-linux/Sarif.Multitool";
  if (!fs::exists(tool)) {
    if (std::system("command -v npm >/dev/null 2>&1") != 0) {
      WARN("npm is not available: skipping the SARIF validator test");
      return;
    }
    std::string install = "cd " + quote(MCL_SARIF_TOOL_DIR) + " && npm ci --no-audit --no-fund --silent >/dev/null 2>&1";
    if (std::system(install.c_str()) != 0 || !fs::exists(tool)) {
      WARN("could not install @microsoft/sarif-multitool-linux with npm: skipping the SARIF validator test");
      return;
    }
  }
  fs::permissions(tool, fs::perms::owner_exec, fs::perm_options::add);
  fs::path work = fs::path(MCL_CHECKER_WORK_DIR) / "sarif";
  fs::create_directories(work);
  fs::path log = work / "mcl.sarif";
  fs::path findings = work / "validation.sarif";
  fs::remove(findings);
  // Findings of many kinds: notes, fixes, a non-ASCII line, several files.
  auto r = runCheck("--format sarif -o " + quote(log.string()) + " text suppress models tree", fixtures());
  CHECK(r.status == 1);
  REQUIRE(fs::exists(log));
  // Rule SARIF2006 would fetch every helpUri over the network: it is disabled by the policy.
  std::string command = quote(tool.string()) + " validate --level 'Error;Warning;Note' -c " +
                        quote((fs::path(MCL_SARIF_TOOL_DIR) / "policy.xml").string()) + " -o " +
                        quote(findings.string()) + " " + quote(log.string()) + " >/dev/null 2>&1";
  int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  json validation = json::parse(readAll(findings));
  std::vector<std::string> problems;
  for (const auto& result : validation["runs"][0]["results"]) {
    std::string level = result.value("level", "warning");
    if (level == "error" || level == "warning") problems.push_back(result.dump());
  }
  INFO(problems.size() << " problems, the first: " << (problems.empty() ? "" : problems[0]));
  CHECK(problems.empty());
}

TEST_CASE("suppression comments: line, next line, file, prefixes, unused and malformed", "[cli][suppress]") {
  auto r = runCheck("--no-models --format gcc suppress.mcl", fixtures() / "suppress");
  CHECK(r.status == 0);
  CHECK(codesOf(r.out) == std::vector<std::string>{"MCL110", "MCL111", "MCL111", "MCL101", "MCL112", "MCL112"});
  // The covered findings are gone: the unused attributes (file-wide), 'Unreached' (same line),
  // 'Stacked' (two stacked comments), 'Covered' (next line).
  for (const char* name : {"'spare'", "'other'", "'Unreached'", "'Stacked'", "'Covered'"}) {
    INFO(name);
    CHECK(r.out.find(name) == std::string::npos);
  }
  CHECK(r.out.find("suppress.mcl:8:23: warning[MCL111]: 'mcl-ignore MCL102' suppresses nothing") != std::string::npos);
  CHECK(r.out.find("'Reached' is not reachable") != std::string::npos);  // MCL002 did not cover it
  // With models read, the MCL105 suppression on line 6 is checked, and unused.
  auto withModels = runCheck("--format gcc suppress.mcl", fixtures() / "suppress");
  CHECK(countOf(codesOf(withModels.out), "MCL111") == 3);
  CHECK(withModels.out.find("suppress.mcl:6:25: warning[MCL111]: 'mcl-ignore MCL105'") != std::string::npos);
  // Unused-suppression warnings follow --select like any other code.
  CHECK(codesOf(runCheck("--no-models --format gcc --ignore MCL111,MCL112 suppress.mcl", fixtures() / "suppress").out) ==
        std::vector<std::string>{"MCL110", "MCL101"});
}

TEST_CASE(".mcl-check.json: nearest file wins, severities, off, ignored paths", "[cli][config]") {
  auto r = runCheck("--no-models --format gcc .", fixtures() / "config");
  CHECK(r.status == 1);  // MCL103 raised to an error
  CHECK(r.out ==
        "main.mcl:1:12: error[MCL103]: attribute 'spare' is never used\n"
        "sub/inner.mcl:4:1: warning[MCL101]: rule 'Unreached' is not reachable from start rule 'Car'\n");
  // Ignored paths are skipped even when named explicitly (as pre-commit does).
  auto named = runCheck("--no-models --format gcc wip.draft.mcl generated/out.mcl main.mcl", fixtures() / "config");
  CHECK(lines(named.out).size() == 1);
  // --no-config restores the defaults; --config uses one file for everything.
  auto plain = runCheck("--no-models --format gcc --no-config main.mcl", fixtures() / "config");
  CHECK(codesOf(plain.out) == std::vector<std::string>{"MCL103", "MCL101"});
  CHECK(plain.status == 0);
  auto forced = runCheck("--no-models --format gcc --config ../config/sub/.mcl-check.json main.mcl", fixtures() / "config");
  CHECK(codesOf(forced.out) == std::vector<std::string>{"MCL101"});
}

TEST_CASE("paths: the workspace confines includes; --allow-root, allowedRoots, folder arguments, --no-confine",
          "[cli][paths]") {
  // A project of its own (its .git marks the workspace root) next to a folder it must not reach.
  const fs::path dir = fs::path(MCL_CHECKER_WORK_DIR) / "paths";
  fs::remove_all(dir);
  fs::create_directories(dir / "project/.git");
  writeAll(dir / "project/cars/car.mcl", "include \"../lib/wheels.mcl\";\ninclude \"../../shared/common.mcl\";\n"
                                          "start Car;\nCar -> container(Wheels), container(Common);\n");
  writeAll(dir / "project/lib/wheels.mcl", "Wheels -> ;\n");
  writeAll(dir / "shared/common.mcl", "Common -> ;\n");
  const fs::path project = dir / "project";

  auto refused = runCheck("--no-models --format gcc cars/car.mcl", project);
  CHECK(refused.status == 1);
  CHECK(countOf(codesOf(refused.out), "MCL019") == 1);
  CHECK(countOf(codesOf(refused.out), "MCL002") == 1);  // not read: Common is unknown
  CHECK(refused.out.find("cars/car.mcl:2:9: error[MCL019]: include path '../../shared/common.mcl' is not allowed") !=
        std::string::npos);

  CHECK(countOf(codesOf(runCheck("--no-models --format gcc --allow-root ../shared cars/car.mcl", project).out),
                "MCL019") == 0);
  CHECK(countOf(codesOf(runCheck("--no-models --format gcc --no-confine cars/car.mcl", project).out), "MCL019") == 0);
  // A folder named on the command line is part of the workspace.
  CHECK(countOf(codesOf(runCheck("--no-models --format gcc project/cars/car.mcl .", dir).out), "MCL019") == 0);
  // "allowedRoots" of .mcl-check.json, relative to the configuration file.
  writeAll(project / ".mcl-check.json", "{ \"allowedRoots\": [\"../shared\"] }\n");
  auto configured = runCheck("--no-models --format gcc cars/car.mcl", project);
  CHECK(countOf(codesOf(configured.out), "MCL019") == 0);
  CHECK(configured.status == 0);
  writeAll(project / ".mcl-check.json", "{ \"allowedRoots\": \"../shared\" }\n");
  auto broken = runCheck("--no-models cars/car.mcl", project);
  CHECK(broken.status == 2);
  CHECK(broken.err.find("\"allowedRoots\" must be an array of folders") != std::string::npos);
}

TEST_CASE("a broken configuration is a usage error with its location", "[cli][config]") {
  auto r = runCheck("--no-models clean.mcl", fixtures() / "badconfig");
  CHECK(r.status == 2);
  CHECK(r.err.find(".mcl-check.json: \"severity\": the value of 'MCL103' must be one of") != std::string::npos);
}

TEST_CASE("--select and --ignore by code and prefix", "[cli][select]") {
  auto dir = fixtures() / "text";
  auto codes = [&](const std::string& args) {
    return codesOf(runCheck("--no-models --format gcc " + args + " bad.mcl warn.mcl", dir).out);
  };
  CHECK(codes("") == std::vector<std::string>{"MCL008", "MCL002", "MCL102", "MCL103"});
  CHECK(codes("--select MCL1") == std::vector<std::string>{"MCL102", "MCL103"});
  CHECK(codes("--select MCL002,MCL103") == std::vector<std::string>{"MCL002", "MCL103"});
  CHECK(codes("--select MCL0 --select MCL102") == std::vector<std::string>{"MCL008", "MCL002", "MCL102"});
  CHECK(codes("--ignore MCL1") == std::vector<std::string>{"MCL008", "MCL002"});
  CHECK(codes("--select MCL --ignore mcl00") == std::vector<std::string>{"MCL102", "MCL103"});
  // Exit status follows what is left.
  CHECK(runCheck("--no-models --ignore MCL0 bad.mcl", dir).status == 0);
}

// Discovery must skip node_modules folders. The folder is made here rather than committed, since
// node_modules is never tracked by git.
static void plantNodeModules() {
  fs::create_directories(fixtures() / "tree/node_modules");
  std::ofstream(fixtures() / "tree/node_modules/skip.mcl") << "this is not MCL and must never be read\n";
}

TEST_CASE("folders recursively, globs, stable order whatever the number of jobs", "[cli][discovery]") {
  plantNodeModules();
  auto one = runCheck("--no-models --format gcc --jobs 1 tree", fixtures());
  CHECK(one.status == 1);
  CHECK(one.out ==
        "tree/b/a/y.mcl:2:16: error[MCL002]: unknown rule 'Gone'\n"
        "tree/b/z.mcl:2:16: error[MCL002]: unknown rule 'Nope'\n"
        "tree/lib/shared.mcl:2:21: error[MCL002]: unknown rule 'Missing'\n");
  // The library file is checked through a.mcl that includes it: no "no start" of its own.
  CHECK(one.out.find("MCL009") == std::string::npos);
  for (int attempt = 0; attempt < 3; ++attempt) CHECK(runCheck("--no-models --format gcc --jobs 4 tree", fixtures()).out == one.out);
  CHECK(runCheck("--no-models --format gcc 'tree/**/*.mcl'", fixtures()).out == one.out);
  CHECK(runCheck("--no-models --format gcc tree/b/z.mcl tree tree/b", fixtures()).out == one.out);  // no duplicates
  auto text = runCheck("--no-models tree", fixtures());
  CHECK(text.out.find("3 errors, 0 warnings in 4 files\n") != std::string::npos);
  CHECK(runCheck("--no-models --format gcc 'tree/b/*.mcl'", fixtures()).out == "tree/b/z.mcl:2:16: error[MCL002]: unknown rule 'Nope'\n");
}

TEST_CASE("model-aware checks read the parts; --no-models skips them", "[cli][models]") {
  auto r = runCheck("--format gcc models.mcl", fixtures() / "models");
  CHECK(r.status == 1);
  auto codes = codesOf(r.out);
  CHECK(countOf(codes, "MCL010") == 1);
  CHECK(countOf(codes, "MCL012") == 1);
  CHECK(r.out.find("did you mean 'hood_center'?") != std::string::npos);
  CHECK(codesOf(runCheck("--no-models --format gcc models.mcl", fixtures() / "models").out).empty());
}

TEST_CASE("glTF parts: an extensionless path prefers .glb, then .gltf, then .dae; broken and escaping parts",
          "[cli][models][gltf]") {
  fs::path dir = fs::path(MCL_CHECKER_WORK_DIR) / "gltf-parts";
  fs::remove_all(dir);
  fs::create_directories(dir / "parts");
  fs::copy_file(fs::path(MCL_SOURCE_DIR) / "examples/parts/car_front.glb", dir / "parts/front.glb");
  writeAll(dir / "car.mcl",
           "model Front \"parts/front\";\nstart Car;\nCar -> render(Front), snap_container(Front.hood_centre, Car2);\n"
           "Car2 -> render(Front);\n");
  // The .glb is read: its anchors are the COLLADA part's, under the same names.
  auto found = runCheck("--no-cache --format gcc car.mcl", dir);
  CHECK(found.out.find("error[MCL012]: model 'Front' has no anchor 'hood_centre'; did you mean 'hood_center'?") !=
        std::string::npos);
  // Nothing of that name: the message says which files were looked for.
  writeAll(dir / "missing.mcl", "model Roof \"parts/roof\";\nstart Car;\nCar -> render(Roof);\n");
  auto missing = runCheck("--no-cache missing.mcl", dir);
  CHECK(missing.out.find("error[MCL010]: model file 'parts/roof' of model 'Roof' not found (no .glb, .gltf or .dae file of "
                         "that name)") != std::string::npos);
  CHECK(missing.out.find("parts/roof.glb', '") != std::string::npos);
  // A broken .glb is MCL011 naming the format and what is wrong.
  std::string glb = readAll(dir / "parts/front.glb");
  writeAll(dir / "parts/broken.glb", glb.substr(0, glb.size() / 2));
  writeAll(dir / "broken.mcl", "model B \"parts/broken\";\nstart Car;\nCar -> render(B);\n");
  auto broken = runCheck("--no-cache --format gcc broken.mcl", dir);
  CHECK(broken.status == 1);
  CHECK(broken.out.find("error[MCL011]: model file 'parts/broken.glb' cannot be read as glTF: the .glb file is truncated") !=
        std::string::npos);
  // A .gltf whose buffer lies outside the part's folder is refused unread (MCL019).
  writeAll(dir / "parts/escape.gltf",
           R"({"asset":{"version":"2.0"},"buffers":[{"uri":"../secret.bin","byteLength":12}],)"
           R"("bufferViews":[{"buffer":0,"byteLength":12}],"accessors":[{"bufferView":0,"componentType":5126,"count":1,"type":"VEC3"}],)"
           R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})");
  writeAll(dir / "secret.bin", std::string(12, '\0'));
  writeAll(dir / "escape.mcl", "model E \"parts/escape.gltf\";\nstart Car;\nCar -> render(E);\n");
  auto escape = runCheck("--no-cache --format gcc escape.mcl", dir);
  CHECK(escape.status == 1);
  CHECK(escape.out.find("error[MCL019]: model file 'parts/escape.gltf' of model 'E' names a file it may not read") !=
        std::string::npos);
  CHECK(escape.out.find("'../secret.bin' lies outside the part's folder") != std::string::npos);
}

TEST_CASE("the part metadata cache gives the same findings and notices changed parts", "[cli][models][cache]") {
  fs::path dir = fs::path(MCL_CHECKER_WORK_DIR) / "cache-test";
  fs::remove_all(dir);
  fs::create_directories(dir / "parts");
  fs::copy_file(fs::path(MCL_SOURCE_DIR) / "examples/parts/car_front.dae", dir / "parts/front.dae");
  writeAll(dir / "car.mcl",
           "model Front \"parts/front\";\nstart Car;\nCar -> render(Front), snap_container(Front.hood_centre, Car2);\n"
           "Car2 -> render(Front);\n");
  fs::path cache = dir / "cache";
  std::string args = "--format gcc --cache-dir " + quote(cache.string()) + " car.mcl";
  auto first = runCheck(args, dir);
  CHECK(first.out.find("error[MCL012]: model 'Front' has no anchor 'hood_centre'; did you mean 'hood_center'?") !=
        std::string::npos);
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(cache)) entries += e.path().extension() == ".json";
  CHECK(entries == 1);
  auto second = runCheck(args, dir);  // served from the cache
  CHECK(second.out == first.out);
  CHECK(second.status == first.status);
  CHECK(runCheck("--no-cache --format gcc car.mcl", dir).out == first.out);
  // A re-exported (here: broken) part is read again, not taken from the cache.
  writeAll(dir / "parts/front.dae", "<COLLADA><broken");
  auto changed = runCheck(args, dir);
  CHECK(changed.out.find("error[MCL011]") != std::string::npos);
  CHECK(changed.out.find("MCL012") == std::string::npos);
}

TEST_CASE("--fix applies safe fixes atomically and leaves no new errors; --unsafe-fixes the rest", "[cli][fix]") {
  auto before = runCheck("--no-models --format gcc fixable.mcl", fixtures() / "fix");
  auto beforeCodes = codesOf(before.out);
  CHECK(countOf(beforeCodes, "MCL002") == 2);
  CHECK(countOf(beforeCodes, "MCL111") == 1);

  fs::path dir = freshCopy("fix", "fix-safe");
  fs::path file = dir / "fixable.mcl";
  ::chmod(file.c_str(), 0640);
  auto fixed = runCheck("--no-models --fix fixable.mcl", dir);
  CHECK(fixed.status == 1);  // the missing start has only an unsafe fix
  CHECK(fixed.out.find("fixed 3 findings\n") != std::string::npos);
  CHECK(readAll(file) ==
        "attr float power (0, 1, 0.5);\n"
        "Car -> container(Wheels), shape(tall, power);\n"
        "Wheels -> container(Whel2);\n"
        "Whel2 -> ;\n"
        "Extra -> ;\n");
  struct stat info {};
  ::stat(file.c_str(), &info);
  CHECK((info.st_mode & 0777) == 0640);
  std::size_t entries = 0;
  for (const auto& entry : fs::directory_iterator(dir)) entries += entry.is_regular_file();
  CHECK(entries == 1);  // no temporary file left behind

  auto after = codesOf(runCheck("--no-models --format gcc fixable.mcl", dir).out);
  CHECK(countOf(after, "MCL002") == 0);
  CHECK(countOf(after, "MCL111") == 0);
  std::size_t errorsBefore = countOf(beforeCodes, "MCL002") + countOf(beforeCodes, "MCL009");
  CHECK(countOf(after, "MCL009") == 1);
  CHECK(after.size() <= beforeCodes.size());
  CHECK(errorsBefore > 1);

  auto unsafe = runCheck("--no-models --fix --unsafe-fixes --format gcc fixable.mcl", dir);
  CHECK(unsafe.err.find("fixed 1 finding in 1 file") != std::string::npos);
  CHECK(readAll(file).find("start Car;\n\nCar -> container(Wheels)") != std::string::npos);
  CHECK(unsafe.status == 0);
  CHECK(countOf(codesOf(unsafe.out), "MCL009") == 0);
}

TEST_CASE("--diff shows the fixes as a unified diff and writes nothing", "[cli][fix]") {
  fs::path dir = freshCopy("fix", "fix-diff");
  fs::path file = dir / "fixable.mcl";
  std::string original = readAll(file);
  auto r = runCheck("--no-models --diff fixable.mcl", dir);
  CHECK(r.status == 1);
  CHECK(readAll(file) == original);
  CHECK(r.out ==
        "--- a/fixable.mcl\n+++ b/fixable.mcl\n"
        "@@ -1,6 +1,5 @@\n"
        " attr float power (0, 1, 0.5);\n"
        "-Car -> container(Wheel), shape(tall, power);\n"
        "-Wheels -> container(Whel);\n"
        "+Car -> container(Wheels), shape(tall, power);\n"
        "+Wheels -> container(Whel2);\n"
        " Whel2 -> ;\n"
        "-// mcl-ignore MCL104\n"
        " Extra -> ;\n");
  // The diff applies with patch and gives what --fix writes.
  if (std::system("command -v patch >/dev/null 2>&1") == 0) {
    writeAll(dir / "fix.diff", r.out);
    CHECK(std::system(("cd " + quote(dir.string()) + " && patch -s -p1 < fix.diff").c_str()) == 0);
    fs::path other = freshCopy("fix", "fix-compare");
    runCheck("--no-models --fix fixable.mcl", other);
    CHECK(readAll(file) == readAll(other / "fixable.mcl"));
  }
  auto none = runCheck("--no-models --diff clean.mcl", fixtures() / "text");
  CHECK(none.status == 0);
  CHECK(none.out.empty());
}

TEST_CASE("-o writes the report to a file", "[cli]") {
  fs::path out = fs::path(MCL_CHECKER_WORK_DIR) / "report.json";
  fs::remove(out);
  auto r = runCheck("--no-models --format json -o " + quote(out.string()) + " bad.mcl", fixtures() / "text");
  CHECK(r.status == 1);
  CHECK(r.out.empty());
  CHECK(json::parse(readAll(out))["diagnostics"].size() == 3);
}

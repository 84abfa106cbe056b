// mcl_checker's own pieces: globs, configuration files and the unified diff.
#include <catch2/catch.hpp>

#include "mcl/project/config.h"
#include "mcl/project/glob.h"
#include "mcl/checker/report.h"

using namespace mcl;
using namespace mcl::checker;
using namespace mcl::project;

TEST_CASE("globs: * and ? stay in a segment, ** spans segments, classes", "[glob]") {
  CHECK(globMatch("*.mcl", "car.mcl"));
  CHECK_FALSE(globMatch("*.mcl", "sub/car.mcl"));
  CHECK(globMatch("**/*.mcl", "car.mcl"));
  CHECK(globMatch("**/*.mcl", "a/b/car.mcl"));
  CHECK(globMatch("generated/**", "generated/x/y.mcl"));
  CHECK_FALSE(globMatch("generated/**", "src/generated.mcl"));
  CHECK(globMatch("car?.mcl", "car1.mcl"));
  CHECK_FALSE(globMatch("car?.mcl", "car12.mcl"));
  CHECK(globMatch("car[0-9].mcl", "car7.mcl"));
  CHECK_FALSE(globMatch("car[!0-9].mcl", "car7.mcl"));
  CHECK(globMatch("a/**/b/*.mcl", "a/x/y/b/c.mcl"));
  CHECK(globMatch("a/**/b/*.mcl", "a/b/c.mcl"));
  CHECK(hasGlobCharacters("src/*.mcl"));
  CHECK_FALSE(hasGlobCharacters("src/car.mcl"));
}

TEST_CASE("configuration: severities by longest selector, ignored paths", "[config]") {
  std::string error;
  auto config = parseConfig("/p/.mcl-check.json",
                            R"({"severity": {"MCL1": "error", "MCL101": "off", "MCL10": "hint"},
                                "ignore": ["generated/**", "*.draft.mcl", "vendor/"]})",
                            error);
  REQUIRE(config);
  CHECK(error.empty());
  CHECK(config->severityFor("MCL101", Severity::Warning) == std::nullopt);
  CHECK(config->severityFor("MCL103", Severity::Warning) == Severity::Hint);
  CHECK(config->severityFor("MCL111", Severity::Warning) == Severity::Error);
  CHECK(config->severityFor("MCL002", Severity::Error) == Severity::Error);
  CHECK(config->ignores("/p/generated/a/b.mcl"));
  CHECK(config->ignores("/p/sub/wip.draft.mcl"));
  CHECK(config->ignores("/p/vendor/x.mcl"));
  CHECK_FALSE(config->ignores("/p/src/car.mcl"));
  CHECK_FALSE(config->ignores("/elsewhere/generated/a.mcl"));
}

TEST_CASE("configuration errors name the file, the place and the problem", "[config]") {
  std::string error;
  CHECK_FALSE(parseConfig("/p/c.json", "{\n  \"severity\": {\"MCL101\": \"loud\"}\n}", error));
  CHECK(error.find("/p/c.json") == 0);
  CHECK(error.find("\"loud\"") == std::string::npos);  // names the allowed values instead
  CHECK(error.find("\"error\", \"warning\"") != std::string::npos);
  CHECK_FALSE(parseConfig("/p/c.json", "{\n  \"severity\": {\"MCL101\" \"off\"}\n}", error));
  CHECK(error.find("/p/c.json:2:") == 0);
  CHECK_FALSE(parseConfig("/p/c.json", "{\"sevrity\": {}}", error));
  CHECK(error.find("unknown key \"sevrity\"") != std::string::npos);
  CHECK_FALSE(parseConfig("/p/c.json", "{\"severity\": {\"XYZ1\": \"off\"}}", error));
  CHECK(error.find("'XYZ1'") != std::string::npos);
  CHECK_FALSE(parseConfig("/p/c.json", "{\"ignore\": \"*.mcl\"}", error));
  CHECK(error.find("array") != std::string::npos);
}

TEST_CASE("unified diff: hunks with context, counts, missing final newline", "[diff]") {
  std::string before, after;
  for (int i = 1; i <= 20; ++i) before += "line " + std::to_string(i) + "\n";
  after = before;
  after.replace(after.find("line 2\n"), 7, "LINE 2\n");
  after.replace(after.find("line 18\n"), 8, "");
  std::string diff = unifiedDiff("x.mcl", before, after);
  CHECK(diff ==
        "--- a/x.mcl\n+++ b/x.mcl\n"
        "@@ -1,5 +1,5 @@\n line 1\n-line 2\n+LINE 2\n line 3\n line 4\n line 5\n"
        "@@ -15,6 +15,5 @@\n line 15\n line 16\n line 17\n-line 18\n line 19\n line 20\n");
  CHECK(unifiedDiff("x.mcl", before, before).empty());
  CHECK(unifiedDiff("y.mcl", "a\nb", "a\nc") ==
        "--- a/y.mcl\n+++ b/y.mcl\n@@ -1,2 +1,2 @@\n a\n-b\n\\ No newline at end of file\n+c\n"
        "\\ No newline at end of file\n");
  CHECK(unifiedDiff("z.mcl", "", "new\n") == "--- a/z.mcl\n+++ b/z.mcl\n@@ -0,0 +1,1 @@\n+new\n");
}

#include <filesystem>
#include <fstream>

#include "mcl/checker/model_cache.h"

namespace {

// Counts the loads it is asked for; describes every part the same way.
class CountingProvider final : public ModelProvider {
 public:
  std::shared_ptr<const ModelInfo> describe(const std::string& path) override {
    ++loads;
    auto info = std::make_shared<ModelInfo>();
    info->path = path;
    info->shapeKeys = {"wide", "round"};
    AnchorInfo anchor;
    anchor.name = "roof";
    anchor.position = {0.5f, 1.25f, -2.0f};
    anchor.keysMovingRegion = {"wide"};
    info->anchors.push_back(anchor);
    AnchorInfo empty;
    empty.name = "hitch";
    empty.fromColorSet = false;
    info->anchors.push_back(empty);
    info->vertexCount = 120;
    info->triangleCount = 200;
    info->boundsMin = {-1, 0, -2};
    info->boundsMax = {1, 1.5f, 2};
    return info;
  }
  int loads = 0;
};

}  // namespace

TEST_CASE("the part metadata cache round-trips ModelInfo and is keyed by file and build", "[cache]") {
  namespace fs = std::filesystem;
  fs::path dir = fs::path(MCL_CHECKER_WORK_DIR) / "cache-unit";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string part = (dir / "part.dae").string();
  std::ofstream(part) << "<COLLADA/>";
  CountingProvider inner;
  CachedModelProvider cache(inner, (dir / "cache").string(), "build-1");
  auto first = cache.describe(part);
  auto second = cache.describe(part);
  CHECK(inner.loads == 1);
  CHECK(cache.hits() == 1);
  REQUIRE(second);
  CHECK(second->path == part);
  CHECK(second->shapeKeys == first->shapeKeys);
  REQUIRE(second->anchors.size() == 2);
  CHECK(second->anchors[0].name == "roof");
  CHECK(second->anchors[0].fromColorSet);
  CHECK(second->anchors[0].position == first->anchors[0].position);
  CHECK(second->anchors[0].keysMovingRegion == std::vector<std::string>{"wide"});
  CHECK_FALSE(second->anchors[1].fromColorSet);
  CHECK(second->triangleCount == 200);
  CHECK(second->boundsMax == first->boundsMax);
  // Another build ignores the entry; so does a changed file.
  CachedModelProvider otherBuild(inner, (dir / "cache").string(), "build-2");
  otherBuild.describe(part);
  CHECK(inner.loads == 2);
  std::ofstream(part) << "<COLLADA></COLLADA>";
  cache.describe(part);
  CHECK(inner.loads == 3);
  // A missing file is never cached, and a damaged entry is a miss, not an error.
  cache.describe((dir / "missing.dae").string());
  cache.describe((dir / "missing.dae").string());
  CHECK(inner.loads == 5);
  for (const auto& e : fs::directory_iterator(dir / "cache")) std::ofstream(e.path()) << "{not json";
  CHECK(cache.describe(part)->anchors.size() == 2);
  CHECK(inner.loads == 6);
}

// The pass table (lang/src/passes/): every code has exactly one owner, and every finding comes
// from a pass that declares its code.
#include <catch2/catch.hpp>

#include <map>
#include <set>

#include "fixture_support.h"
#include "mcl/lang/analysis.h"
#include "mcl/lang/codes.h"
#include "mcl/lang/parser.h"
#include "mcl/lang/passes.h"
#include "read_file.h"

namespace fs = std::filesystem;

namespace {

// Owner by code, from the passes and the owners outside the analysis; codes with two owners are
// listed in `twice`.
std::map<std::string, std::string> ownersByCode(std::vector<std::string>& twice) {
  std::map<std::string, std::string> owner;
  std::vector<mcl::PassInfo> all = mcl::analysisPasses();
  for (auto& other : mcl::ownersOutsideAnalysis()) all.push_back(other);
  for (const auto& pass : all)
    for (mcl::Code code : pass.codes)
      if (!owner.emplace(code.code(), pass.name).second) twice.push_back(std::string(code.code()) + " (" + pass.name + ")");
  return owner;
}

}  // namespace

TEST_CASE("every code of the table belongs to exactly one pass or to the parser, project or engine", "[passes]") {
  std::vector<std::string> twice;
  const auto owner = ownersByCode(twice);
  for (const auto& t : twice) UNSCOPED_INFO("owned twice: " << t);
  CHECK(twice.empty());
  for (const auto& info : mcl::diagnosticCodes()) {
    INFO(info.code);
    CHECK(owner.count(info.code) == 1);
  }
  CHECK(owner.size() == mcl::kCodeCount);
  // The check passes after the resolver, each with at least one code.
  const auto passes = mcl::analysisPasses();
  REQUIRE(passes.size() >= 5);
  CHECK(passes.front().name == "resolve");
  for (const auto& pass : passes) CHECK_FALSE(pass.codes.empty());
}

TEST_CASE("every finding of the fixtures comes from the pass that declares its code", "[passes]") {
  std::vector<std::string> twice;
  const auto owner = ownersByCode(twice);
  const std::size_t undeclaredBefore = mcl::undeclaredReports();
  std::set<std::string> analysisOwners;
  for (const auto& pass : mcl::analysisPasses()) analysisOwners.insert(pass.name);
  const auto roots = mcl::test::fixtureRoots();
  REQUIRE(roots.size() >= 20);
  std::set<std::string> seen;
  for (const auto& root : roots) {
    INFO(fs::relative(root, MCL_SOURCE_DIR).string());
    mcl::FileSystemLoader loader;
    mcl::test::JsonModelProvider models;
    mcl::AnalysisOptions options;
    options.models = &models;
    auto program = mcl::analyze(root.string(), loader, options);
    for (const auto& d : program->diagnostics) {
      INFO(d.code << ": " << d.message);
      REQUIRE(owner.count(d.code));
      // The analysis reports its passes' codes and the parser's, never the project's or engine's.
      CHECK((analysisOwners.count(owner.at(d.code)) || owner.at(d.code) == "parser"));
      seen.insert(owner.at(d.code));
    }
    // The parser alone reports only the parser's codes.
    for (const auto& d : mcl::parse(0, mcl::test::readFile(root.string())).diagnostics) {
      INFO(d.code << ": " << d.message);
      CHECK(owner.at(d.code) == "parser");
    }
  }
  INFO(mcl::lastUndeclaredReport());
  CHECK(mcl::undeclaredReports() == undeclaredBefore);
  // The fixtures reach every pass.
  for (const auto& name : analysisOwners) {
    INFO(name);
    CHECK(seen.count(name));
  }
}

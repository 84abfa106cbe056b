// project::finalize and the locked codes, without processes: the pieces the agreement test
// runs through the tools.
#include <catch2/catch.hpp>

#include "mcl/lang/codes.h"
#include "mcl/lang/parser.h"
#include "mcl/project/config.h"
#include "mcl/project/finalize.h"
#include "mcl/project/policy.h"

using namespace mcl;

namespace {

Diagnostic finding(const std::string& code) {
  Diagnostic d;
  d.code = code;
  d.severity = findCode(code)->severity;
  d.where = {0, {0, 5}};
  d.message = code + " here";
  return d;
}

std::vector<std::string> finalizedCodes(const std::string& text, std::vector<Diagnostic> diagnostics,
                                        const project::FinalizeOptions& options) {
  std::vector<std::unique_ptr<SourceFile>> files;
  files.push_back(std::make_unique<SourceFile>(0, "/virtual/test.mcl", text));
  std::vector<ast::File> trees;
  trees.push_back(parse(0, files[0]->text).tree);
  project::finalize(files, trees, diagnostics, options);
  std::vector<std::string> codes;
  for (const auto& d : diagnostics) codes.push_back(d.code + ":" + severityName(d.severity));
  return codes;
}

}  // namespace

TEST_CASE("finalize: no suppression comment hides an error; --select/--ignore never drop MCL019",
          "[project][finalize]") {
  project::FinalizeOptions options;
  CHECK(finalizedCodes("start Car; // mcl-ignore MCL019\n", {finding("MCL019")}, options) ==
        std::vector<std::string>{"MCL019:error", "MCL111:warning"});
  CHECK(finalizedCodes("start Car; // mcl-ignore MCL002\n", {finding("MCL002")}, options) ==
        std::vector<std::string>{"MCL002:error", "MCL111:warning"});
  CHECK(finalizedCodes("start Car; // mcl-ignore MCL103\n", {finding("MCL103")}, options).empty());
  // --select/--ignore filter mcl-check's report, but never drop MCL019.
  options.ignore = {"MCL0"};
  CHECK(finalizedCodes("start Car;\n", {finding("MCL019"), finding("MCL010"), finding("MCL002")}, options) ==
        std::vector<std::string>{"MCL019:error"});
  options.ignore.clear();
  options.select = {"MCL1"};
  CHECK(finalizedCodes("start Car;\n", {finding("MCL019"), finding("MCL002"), finding("MCL103")}, options) ==
        std::vector<std::string>{"MCL019:error", "MCL103:warning"});
}

TEST_CASE("finalize: without models the model-aware suppressions are not unused", "[project][finalize]") {
  project::FinalizeOptions options;
  options.modelsRead = false;
  CHECK(finalizedCodes("start Car; // mcl-ignore MCL105\n", {}, options).empty());
  options.modelsRead = true;
  CHECK(finalizedCodes("start Car; // mcl-ignore MCL105\n", {}, options) == std::vector<std::string>{"MCL111:warning"});
}

TEST_CASE("the generation rule is: no error left", "[project][finalize]") {
  std::vector<Diagnostic> findings{finding("MCL103")};
  CHECK(project::mayGenerate(findings));
  findings.push_back(finding("MCL002"));
  CHECK_FALSE(project::mayGenerate(findings));
  CHECK(project::generationBlocker(findings)->code == "MCL002");
}

TEST_CASE("a configuration may not turn an error code off or lower it; a prefix does not reach it",
          "[project][config]") {
  std::string error;
  CHECK_FALSE(project::parseConfig("/p/.mcl-check.json", "{\"severity\": {\"MCL019\": \"off\"}}", error));
  CHECK(error.rfind("/p/.mcl-check.json:1:15: \"severity\": MCL019 cannot be turned off or lowered", 0) == 0);
  CHECK(error.find("allowedRoots") != std::string::npos);
  CHECK(error.find("--allow-root") != std::string::npos);
  CHECK_FALSE(project::parseConfig("/p/.mcl-check.json", "{\"severity\": {\"MCL010\": \"warning\"}}", error));
  CHECK_FALSE(project::parseConfig("/p/.mcl-check.json", "{\"severity\": {\"MCL011\": \"hint\"}}", error));
  CHECK_FALSE(project::parseConfig("/p/.mcl-check.json", "{\"severity\": {\"MCL002\": \"off\"}}", error));
  CHECK(error.find("the generator cannot build a program with this error") != std::string::npos);
  auto config = project::parseConfig("/p/.mcl-check.json", "{\"severity\": {\"MCL0\": \"off\", \"MCL019\": \"error\"}}", error);
  REQUIRE(config);
  CHECK(config->severityFor("MCL019", Severity::Error) == Severity::Error);
  CHECK(config->severityFor("MCL010", Severity::Error) == Severity::Error);
  CHECK(config->severityFor("MCL002", Severity::Error) == Severity::Error);
  CHECK(config->severityFor("MCL103", Severity::Warning) == Severity::Warning);
  CHECK(project::hasFixedSeverity("MCL002"));
  CHECK_FALSE(project::hasFixedSeverity("MCL103"));
  CHECK_FALSE(project::hasFixedSeverity("MCL0"));
  CHECK(project::isLockedCode("MCL019"));
  CHECK_FALSE(project::isLockedCode("MCL002"));
}

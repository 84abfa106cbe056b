// The lang pieces mcl-check and mcl-lsp share: the code table, suppression comments, fixes.
#include <catch2/catch.hpp>

#include <regex>
#include <set>

#include "mcl/lang/codes.h"
#include "mcl/lang/fixes.h"
#include "mcl/lang/parser.h"
#include "mcl/lang/suppressions.h"

using namespace mcl;

namespace {

TextEdit edit(std::uint32_t begin, std::uint32_t end, std::string text) { return {{0, {begin, end}}, std::move(text)}; }

Diagnostic finding(const std::string& code, std::uint32_t begin, std::uint32_t end) {
  Diagnostic d;
  d.code = code;
  d.severity = findCode(code) ? findCode(code)->severity : Severity::Error;
  d.where = {0, {begin, end}};
  d.message = code + " here";
  return d;
}

// Parses `text` as file 0 and applies its suppressions to `diagnostics`.
std::vector<Diagnostic> suppress(const std::string& text, std::vector<Diagnostic> diagnostics) {
  std::vector<std::unique_ptr<SourceFile>> files;
  files.push_back(std::make_unique<SourceFile>(0, "/virtual/test.mcl", text));
  std::vector<ast::File> trees;
  trees.push_back(parse(0, files[0]->text).tree);
  applySuppressions(files, trees, diagnostics);
  return diagnostics;
}

std::uint32_t offsetOf(const std::string& text, const std::string& needle) {
  auto at = text.find(needle);
  REQUIRE(at != std::string::npos);
  return static_cast<std::uint32_t>(at);
}

}  // namespace

TEST_CASE("the code table is sorted and unique, and its handles name their rows", "[codes]") {
  // Sources name codes by handle (codes::UnknownRule), so the compiler rejects a code that is not
  // in the table; codes.cpp checks the table's form when it is compiled. What is left to see here
  // is what the tools read at run time: the table through diagnosticCodes() and findCode().
  const auto& codes = diagnosticCodes();
  REQUIRE(codes.size() == kCodeCount);
  std::set<std::string> seen;
  for (std::size_t i = 0; i < codes.size(); ++i) {
    CHECK(std::regex_match(codes[i].code, std::regex("MCL[0-9]{3}")));
    CHECK(seen.insert(codes[i].code).second);
    if (i) CHECK(std::string(codes[i - 1].code) < codes[i].code);
    CHECK(std::regex_match(codes[i].name, std::regex("[A-Z][A-Za-z]+")));
    CHECK(findCode(codes[i].code) == &codes[i]);
    CHECK(codeNamed(codes[i].code)->index() == i);
  }
  CHECK(std::string(mcl::codes::UnknownRule.code()) == "MCL002");
  CHECK(std::string(mcl::codes::DepthLimit.name()) == "DepthLimit");
  CHECK(mcl::codes::SnapTargetMissing.severity() == Severity::Error);
  CHECK(mcl::codes::UnusedModel.severity() == Severity::Warning);
  const Diagnostic d = makeDiagnostic(mcl::codes::UnusedAttribute, {0, {1, 2}}, "attribute 'a' is never used");
  CHECK(d.code == "MCL103");
  CHECK(d.severity == Severity::Warning);
  CHECK(hasCode(d, mcl::codes::UnusedAttribute));
  CHECK_FALSE(hasCode(d, mcl::codes::UnusedModel));
}

TEST_CASE("code selectors are codes or prefixes, case-insensitive", "[codes]") {
  CHECK(selectorMatches("MCL101", "MCL101"));
  CHECK(selectorMatches("MCL1", "MCL101"));
  CHECK(selectorMatches("mcl10", "MCL109"));
  CHECK_FALSE(selectorMatches("MCL1", "MCL002"));
  CHECK_FALSE(selectorMatches("MCL1011", "MCL101"));
  CHECK_FALSE(selectorMatches("", "MCL101"));
  CHECK(isKnownSelector("MCL"));
  CHECK_FALSE(isKnownSelector("MCL999"));
  CHECK_FALSE(isKnownSelector("E501"));
  REQUIRE(findCode("MCL111"));
  CHECK(findCode("MCL111")->severity == Severity::Warning);
  CHECK(findCode("MCL1") == nullptr);
}

TEST_CASE("applyEdits applies by position, keeps insertion order, rejects conflicts", "[fixes]") {
  const std::string text = "abcdefghij";
  SECTION("edits given in any order land by position") {
    auto r = applyEdits(text, {edit(8, 10, "IJ"), edit(0, 1, "A"), edit(4, 6, "")});
    CHECK(r.text == "Abcdgh" "IJ");
    CHECK(r.applied == 3);
    CHECK(r.rejected.empty());
  }
  SECTION("insertions at one offset keep their given order") {
    auto r = applyEdits(text, {edit(3, 3, "1"), edit(3, 3, "2"), edit(3, 3, "3")});
    CHECK(r.text == "abc123defghij");
  }
  SECTION("overlapping edits: the first wins, the later is reported") {
    auto r = applyEdits(text, {edit(2, 5, "X"), edit(4, 7, "Y"), edit(3, 3, "inside")});
    CHECK(r.text == "abXfghij");
    CHECK(r.rejected == std::vector<std::size_t>{1, 2});
  }
  SECTION("touching edits do not conflict; duplicates apply once") {
    auto r = applyEdits(text, {edit(2, 4, "X"), edit(4, 6, "Y"), edit(2, 4, "X"), edit(6, 6, "+")});
    CHECK(r.text == "abXY+ghij");
    CHECK(r.applied == 3);
    CHECK(r.rejected.empty());
  }
  SECTION("edits past the end are rejected, the text is unchanged") {
    auto r = applyEdits(text, {edit(8, 11, "Z")});
    CHECK(r.text == text);
    CHECK(r.rejected == std::vector<std::size_t>{0});
  }
}

TEST_CASE("chooseFixes takes each diagnostic's preferred fix when it fits", "[fixes]") {
  std::vector<Diagnostic> ds(4);
  ds[0].fixes.push_back({"safe", Applicability::Safe, {edit(0, 3, "x")}});
  ds[1].fixes.push_back({"unsafe", Applicability::Unsafe, {edit(5, 6, "y")}});
  ds[2].fixes.push_back({"overlaps the first", Applicability::Safe, {edit(2, 4, "z")}});
  ds[2].fixes.push_back({"alternative", Applicability::Safe, {edit(8, 9, "w")}});
  ds[3].fixes.push_back({"same edit as the first", Applicability::Safe, {edit(0, 3, "x")}});
  auto safe = chooseFixes(ds, FixPolicy::SafeOnly);
  REQUIRE(safe.size() == 2);
  CHECK(safe[0].diagnostic == 0);
  CHECK(safe[1].diagnostic == 3);  // identical edits can be applied together
  auto all = chooseFixes(ds, FixPolicy::SafeAndUnsafe);
  REQUIRE(all.size() == 3);
  CHECK(all[1].fix->title == "unsafe");
  CHECK(editsForFile(all, 0).size() == 3);
  CHECK(editsForFile(all, 1).empty());
}

TEST_CASE("a suppression covers its own line, or the next one when alone", "[suppressions]") {
  const std::string text =
      "start Car;\n"
      "Car -> ; // mcl-ignore MCL101\n"
      "// mcl-ignore MCL102\n"
      "Next -> ;\n"
      "Other -> ;\n";
  std::uint32_t car = offsetOf(text, "Car ->"), next = offsetOf(text, "Next"), other = offsetOf(text, "Other");
  auto left = suppress(text, {finding("MCL101", car, car + 3), finding("MCL102", next, next + 4),
                              finding("MCL102", other, other + 5), finding("MCL103", car, car + 3)});
  REQUIRE(left.size() == 2);
  CHECK(left[0].code == "MCL103");  // another code on the covered line stays
  CHECK(left[1].code == "MCL102");
  CHECK(left[1].where.range.begin == other);  // the line after the next is not covered
}

TEST_CASE("file suppressions, prefixes, several codes, reasons and stacking", "[suppressions]") {
  const std::string text =
      "// mcl-ignore-file MCL103 -- kept for the next version\n"
      "start Car;\n"
      "// mcl-ignore MCL101, MCL107\n"
      "// mcl-ignore MCL1 MCL002\n"
      "Car -> ;\n";
  std::uint32_t car = offsetOf(text, "Car ->");
  auto left = suppress(text, {finding("MCL103", 0, 1), finding("MCL103", car, car + 3), finding("MCL101", car, car + 3),
                              finding("MCL109", car, car + 3)});
  // Everything is covered; MCL107 and MCL002 covered nothing.
  REQUIRE(left.size() == 2);
  CHECK(left[0].code == "MCL111");
  CHECK(left[0].where.range.begin == offsetOf(text, "MCL107"));
  CHECK(left[0].message.find("line 5") != std::string::npos);
  CHECK(left[1].code == "MCL111");
  CHECK(left[1].where.range.begin == offsetOf(text, "MCL002"));
}

TEST_CASE("unused and malformed suppressions are reported with fixes that remove them", "[suppressions]") {
  const std::string text =
      "start Car;\n"
      "// mcl-ignore MCL101\n"
      "Car -> ;\n"
      "Car2 -> ; /* mcl-ignore MCL999 */\n"
      "// mcl-ignore\n"
      "// mcl-ignore-file MCL111\n"
      "// mentions mcl-ignore MCL101 in passing: not a suppression\n";
  auto left = suppress(text, {});
  // The MCL111 for line 2 is itself suppressed file-wide; MCL112 twice.
  REQUIRE(left.size() == 2);
  CHECK(left[0].code == "MCL112");
  CHECK(left[0].where.range.begin == offsetOf(text, "MCL999"));
  CHECK(left[1].code == "MCL112");
  for (const auto& d : left) {
    REQUIRE(d.fixes.size() == 1);
    CHECK(d.fixes[0].applicability == Applicability::Safe);
  }
  auto fixed = applyEdits(text, {left[0].fixes[0].edits[0], left[1].fixes[0].edits[0]});
  CHECK(fixed.text ==
        "start Car;\n"
        "// mcl-ignore MCL101\n"
        "Car -> ;\n"
        "Car2 -> ;\n"
        "// mcl-ignore-file MCL111\n"
        "// mentions mcl-ignore MCL101 in passing: not a suppression\n");
}

TEST_CASE("removing one unused code keeps the others", "[suppressions]") {
  const std::string text = "start Car;\nCar -> ; // mcl-ignore MCL101, MCL105 -- why\n";
  std::uint32_t car = offsetOf(text, "Car ->");
  auto left = suppress(text, {finding("MCL101", car, car + 3)});
  REQUIRE(left.size() == 1);
  CHECK(left[0].code == "MCL111");
  auto fixed = applyEdits(text, left[0].fixes[0].edits);
  CHECK(fixed.text == "start Car;\nCar -> ; // mcl-ignore MCL101 -- why\n");
  CHECK(suppress(fixed.text, {finding("MCL101", car, car + 3)}).empty());
}

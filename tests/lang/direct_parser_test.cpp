// The direct parser reads well-formed declarations; the ANTLR parser generated from
// grammar/MCL.g4 reads everything else. Both must give the same tree and the same findings for
// any text: every rule file of the repository, and each of them damaged in many small ways
// (which moves declarations back and forth across the boundary between the two paths).
#include <catch2/catch.hpp>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "direct_parser.h"
#include "lexer.h"
#include "mcl/lang/incremental.h"
#include "mcl/lang/parser.h"
#include "read_file.h"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> repositoryRuleFiles() {
  std::vector<fs::path> files;
  for (const char* dir : {"examples", "tests", "fuzz/corpus"}) {
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(MCL_SOURCE_DIR) / dir)) {
      if (entry.is_regular_file() && entry.path().extension() == ".mcl") files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string findings(const mcl::ParseResult& result) {
  std::string out;
  for (const auto& d : result.diagnostics) {
    out += d.code + " [" + std::to_string(d.where.range.begin) + "," + std::to_string(d.where.range.end) + ") " +
           d.message + "\n";
    for (const auto& fix : d.fixes) out += "  fix: " + fix.title + "\n";
  }
  return out;
}

// Parses `text` both ways and requires the same tree (with every range) and the same findings.
void requireSameParse(const std::string& text, const std::string& what) {
  mcl::ParseOptions direct, antlrOnly;
  antlrOnly.directParser = false;
  const auto viaDirect = mcl::parse(0, text, direct);
  const auto viaAntlr = mcl::parse(0, text, antlrOnly);
  INFO(what);
  REQUIRE(mcl::ast::dump(viaDirect.tree) == mcl::ast::dump(viaAntlr.tree));
  REQUIRE(findings(viaDirect) == findings(viaAntlr));
}

}  // namespace

TEST_CASE("direct parser: every rule file in the repository parses as the grammar does") {
  const auto files = repositoryRuleFiles();
  REQUIRE(files.size() > 20);
  for (const auto& file : files) requireSameParse(mcl::test::readFile(file), file.string());
}

TEST_CASE("direct parser: damaged rule files still parse as the grammar does") {
  // Deleting, duplicating or replacing one byte turns well-formed declarations into broken ones
  // (and sometimes broken ones into well-formed ones); a fixed seed keeps failures reproducible.
  const std::string replacements = "(),;:?*-+.\"/ aZ_09<=>!";
  std::mt19937 random(20261213);
  std::size_t variants = 0;
  for (const auto& file : repositoryRuleFiles()) {
    const std::string original = mcl::test::readFile(file);
    if (original.empty()) continue;
    for (int k = 0; k < 12; ++k) {
      std::string text = original;
      const std::size_t at = random() % text.size();
      switch (random() % 3) {
        case 0: text.erase(at, 1); break;
        case 1: text.insert(at, 1, text[at]); break;
        default: text[at] = replacements[random() % replacements.size()]; break;
      }
      requireSameParse(text, file.string() + " changed at byte " + std::to_string(at));
      ++variants;
    }
  }
  CHECK(variants > 200);
}

TEST_CASE("direct parser: constructs at the edge of the grammar") {
  const char* cases[] = {
      "R -> ;",
      "R -> a ? render(A) : render(B) * 2;",
      "R -> render(A) * 2 + n * 3, container(1, 1, 1, R) * (count - 1);",
      "R -> not a and b or c < d ? render(A);",
      "R -> - - x > 0 ? render(A);",
      "R -> -(a + b) * c >= 1 ? render(A);",
      "R -> ((a)) ? render(A);",
      "R -> f(a, b) ? rendr(A) * 2;",
      "R -> rendr(A) * 2;",         // an item without '?': the ANTLR path explains it
      "R -> render(A B);",          // a missing comma: the ANTLR path reports and repairs it
      "R -> render(A,);",
      "R -> a ? container(1 1 1, R);",
      "R -> snap_container(Body.hook, 1, 1, 1, R), shape(key, parent.width / 2);",
      "R -> render(Body.x.y);",
      "R -> render(body.x);",
      "attr float a (0, 1, 0.5);\nattr int n (1, 4);\nattr bool b (true);\nattr float c;",
      "attr float a (0, 1) \nmodel M \"m\"",
      "model M \"parts/a \\\"quoted\\\" name\";\ninclude \"x.mcl\";\nstart R;",
      "texture T \"t.png\";",
      "R -> 1e3 > .5e-2 ? render(A);",
      "R -> a % 2 == 0 != true ? render(A);",
      "start;",
      "R R -> render(A);",
      "-> render(A);",
      // 1.2: parameters, arguments, enums, rotate, and their broken forms.
      "R(model m, int n, float x, bool b) -> render(m), snap_container(m.front, S(n, x * 2, not b));",
      "R() -> container(S()), mirror(S(A)), container(1, 1, 1, Left, S(index)) * 3;",
      "R -> rotate(30, S(1)), rotate(0, -15, 5, S) * n + 1, a ? rotate(90, S) : rotate(-90, S(2));",
      "R -> rotate(30, S) + 1 ? render(A);",  // a condition calling an unknown function
      "R(model m, int) -> render(m);",
      "R(model, int n) -> render(A);",
      "R(m, int n) -> render(A);",
      "R(model m int n) -> render(A);",
      "R(model m, -> render(A);",
      "R(enum e) -> render(A);",
      "R(model M) -> render(M);",
      "R -> S(1 2) ? render(A);",
      "attr enum e (a, b, c) = b;\nattr enum f (a);\nattr enum g ();\nattr enum h (a, b) = ;",
      "attr enums e (a, b);",
      "attr float x (0, 1) = 1;",
      "attr enum e (a, b) == a;",
      "R -> e == a and f != b ? render(A);",
  };
  for (const char* text : cases) requireSameParse(text, text);
}

TEST_CASE("direct parser: reads every declaration of the examples itself") {
  // Without this the tests above would also pass if every declaration fell back to ANTLR.
  std::size_t declarations = 0;
  for (const auto& file : repositoryRuleFiles()) {
    if (file.string().find("/examples/") == std::string::npos) continue;
    const std::string text = mcl::test::readFile(file);
    for (mcl::TextRange chunk : mcl::splitDeclarations(text)) {
      std::vector<mcl::lexer::Token> tokens;
      for (const auto& t : mcl::lexer::lex(text.substr(chunk.begin, chunk.size())))
        if (!mcl::lexer::isComment(t.type)) tokens.push_back({t.type, t.begin + chunk.begin, t.end + chunk.begin});
      if (tokens.empty()) continue;
      INFO(file.string() << " at byte " << chunk.begin);
      CHECK(mcl::detail::parseWellFormedDeclaration(text, tokens) != nullptr);
      ++declarations;
    }
  }
  CHECK(declarations > 100);
  // And it refuses what needs the ANTLR path's diagnostics.
  for (const std::string text : {"R -> render(A B);", "R -> rendr(A) * 2;", "R -> render(A),;", "attr float;"}) {
    std::vector<mcl::lexer::Token> tokens = mcl::lexer::lex(text);
    CHECK(mcl::detail::parseWellFormedDeclaration(text, tokens) == nullptr);
  }
}

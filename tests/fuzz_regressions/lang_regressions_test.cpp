// Regressions of the front end found while hardening it.
#include <catch2/catch.hpp>

#include <string>

#include "mcl/lang/analysis.h"
#include "memory_loader.h"
#include "repeat.h"

using namespace mcl;

namespace {

using test::repeat;

std::string program(const std::string& condition) {
  return "attr float x (0, 1, 0.5);\nattr bool b;\nstart A;\nA -> " + condition + " ? container(B);\nB -> ;\n";
}

bool hasErrors(const std::string& text) {
  test::MemoryLoader loader({{"/m/a.mcl", text}});
  auto program = analyze("/m/a.mcl", loader);
  REQUIRE(program);
  return program->hasErrors();
}

// Operators nest in the syntax tree; parentheses leave no node, so only their parse is deep.
void nestedTooDeep(std::size_t depth) {
  INFO("depth " << depth);
  CHECK(hasErrors(program(repeat("-", depth) + "x > 0")));
  CHECK(hasErrors(program(repeat("not ", depth) + "b")));
  CHECK(hasErrors(program(repeat("abs(", depth) + "x" + repeat(")", depth) + " > 0")));
}

}  // namespace

// Nesting within what the analysis accepts is diagnosed by its depth limit (256).
TEST_CASE("front end: expressions nested a little over the limit are diagnosed", "[lang][regression]") {
  REQUIRE_FALSE(hasErrors(program("x > 0")));
  CHECK_FALSE(hasErrors(program(repeat("-", 200) + "x > 0")));
  nestedTooDeep(300);
  hasErrors(program(repeat("(", 300) + "x" + repeat(")", 300) + " > 0"));  // parsed, whatever the verdict
}

// Was a stack overflow (SIGSEGV) in a 400 KB rule file, found with mcl-check: 200 000 '(' made
// the ANTLR parser recurse per parenthesis, 200 000 '-' made the AST builder recurse per prefix
// operator. The parser now measures both on the tokens before parsing a declaration and reports
// one MCL001 past 256 levels.
TEST_CASE("front end: very deep nesting is an error, not a stack overflow", "[lang][regression][lang-deep-nesting]") {
  for (std::size_t depth : {20000u, 200000u}) {
    nestedTooDeep(depth);
    CHECK(hasErrors(program(repeat("(", depth) + "x" + repeat(")", depth) + " > 0")));
  }
}

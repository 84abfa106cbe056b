// The hand lexer must produce exactly the tokens that the grammar's ANTLR lexer rules define.
#include <catch2/catch.hpp>

#include <random>

#include "MCLLexer.h"
#include "antlr4-runtime.h"
#include "lexer.h"

namespace {

struct Seen {
  std::size_t type;
  std::uint32_t begin, end;
  bool operator==(const Seen& o) const { return type == o.type && begin == o.begin && end == o.end; }
};

std::vector<Seen> byAntlr(const std::string& text) {
  antlr4::ANTLRInputStream input(text);
  mcl::grammar::MCLLexer lexer(&input);
  lexer.removeErrorListeners();
  std::vector<Seen> out;
  for (auto t = lexer.nextToken(); t->getType() != antlr4::Token::EOF; t = lexer.nextToken()) {
    if (t->getType() == mcl::grammar::MCLLexer::WS) continue;
    out.push_back({t->getType(), static_cast<std::uint32_t>(t->getStartIndex()), static_cast<std::uint32_t>(t->getStopIndex() + 1)});
  }
  return out;
}

std::vector<Seen> byHand(const std::string& text) {
  std::vector<Seen> out;
  for (const auto& t : mcl::lexer::lex(text)) out.push_back({t.type, t.begin, t.end});
  return out;
}

}  // namespace

TEST_CASE("the hand lexer agrees with the grammar's lexer rules", "[lexer]") {
  const std::vector<std::string> samples = {
      "attr float power (0, 1, .5e-3);",
      "Car -> power >= 0.7 ? snap_container(Hood.hood_center, Scoop) : render(Hood) * 2;",
      "model M \"a\\\"b\\\\c\"; \"open",
      "/* block */ // line\n/* open",
      "1. 1.e5 1e 1e+ .5 a.b Hood.5 -> - -- <= < >= > == != = ! #",
      "renderer render snap_container_x mirror shape texture parent.width not and or",
  };
  for (const auto& s : samples) {
    INFO(s);
    CHECK(byHand(s) == byAntlr(s));
  }
  // Random ASCII text drawn from the characters that matter.
  std::mt19937 random(42);
  const std::string alphabet = "aAzZ_09.eE+-*/%<>=!?:;,()\"\\ \t\r\n#x";
  for (int round = 0; round < 2000; ++round) {
    std::string text;
    std::size_t length = random() % 40;
    for (std::size_t i = 0; i < length; ++i) text += alphabet[random() % alphabet.size()];
    INFO(text);
    REQUIRE(byHand(text) == byAntlr(text));
  }
}

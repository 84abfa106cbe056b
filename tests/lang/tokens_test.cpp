// The public token interface (mcl/lang/tokens.h) that tools outside the parser use: its reserved
// words are exactly the grammar's keywords, and its kinds follow the real lexer.
#include <catch2/catch.hpp>

#include <algorithm>
#include <set>
#include <string>

#include "MCLLexer.h"
#include "antlr4-runtime.h"
#include "mcl/lang/tokens.h"

namespace {

std::vector<mcl::TokenKind> kinds(const std::string& text) {
  std::vector<mcl::TokenKind> out;
  for (const auto& t : mcl::tokenize(text)) out.push_back(t.kind);
  return out;
}

}  // namespace

TEST_CASE("the reserved words are the grammar's keyword literals", "[lexer][tokens]") {
  // Every literal token of the grammar that is a word ('attr', 'snap_container', …).
  std::set<std::string> grammarWords;
  antlr4::ANTLRInputStream input("");
  mcl::grammar::MCLLexer lexer(&input);
  const auto& vocabulary = lexer.getVocabulary();
  for (std::size_t type = 1; type <= vocabulary.getMaxTokenType(); ++type) {
    std::string literal = vocabulary.getLiteralName(type);
    if (literal.size() < 3 || literal.front() != '\'') continue;
    std::string word = literal.substr(1, literal.size() - 2);
    if (std::all_of(word.begin(), word.end(), [](char c) { return (c >= 'a' && c <= 'z') || c == '_'; }))
      grammarWords.insert(word);
  }
  std::set<std::string> reserved;
  for (auto w : mcl::reservedWords()) reserved.insert(std::string(w));
  CHECK(reserved == grammarWords);
  CHECK(reserved.size() == 19);
  for (const auto& w : reserved) {
    INFO(w);
    CHECK(mcl::isReservedWord(w));
    CHECK(mcl::isSingleToken(w, mcl::TokenKind::Keyword));
  }
  CHECK_FALSE(mcl::isReservedWord("renderer"));
  CHECK_FALSE(mcl::isReservedWord("index"));  // a built-in name, not a reserved word
}

TEST_CASE("token kinds follow the lexer", "[lexer][tokens]") {
  using K = mcl::TokenKind;
  CHECK(kinds("Car -> wheel_size > 0.5 ? render(Hood) : shape(long, x);") ==
        std::vector<K>{K::Name, K::Punctuation, K::Variable, K::Punctuation, K::Number, K::Punctuation, K::Keyword,
                       K::Punctuation, K::Name, K::Punctuation, K::Punctuation, K::Keyword, K::Punctuation, K::Variable,
                       K::Punctuation, K::Variable, K::Punctuation, K::Punctuation});
  CHECK(kinds("model M \"a\\\"b\"; // c") == std::vector<K>{K::Keyword, K::Name, K::String, K::Punctuation, K::Comment});
  CHECK(kinds("\"open\nx") == std::vector<K>{K::UnterminatedString, K::Variable});
  CHECK(kinds("/* open") == std::vector<K>{K::UnterminatedComment});
  CHECK(kinds("# \xC3\xA9") == std::vector<K>{K::Unknown, K::Unknown});
  // Offsets are bytes; a byte order mark is skipped only at the start of a file.
  auto tokens = mcl::tokenize("\xEF\xBB\xBF" "attr");
  REQUIRE(tokens.size() == 1);
  CHECK(tokens[0].begin == 3);
  CHECK(tokens[0].end == 7);
  CHECK(mcl::tokenize("\xEF\xBB\xBF" "attr", false).size() == 2);
}

TEST_CASE("single-token names", "[lexer][tokens]") {
  using K = mcl::TokenKind;
  CHECK(mcl::isSingleToken("Wheel_2", K::Name));
  CHECK(mcl::isSingleToken("wheel_size", K::Variable));
  CHECK(mcl::isSingleToken("_hidden", K::Variable));
  CHECK_FALSE(mcl::isSingleToken("render", K::Variable));  // reserved
  CHECK_FALSE(mcl::isSingleToken("wheel size", K::Variable));
  CHECK_FALSE(mcl::isSingleToken("wheel-size", K::Variable));
  CHECK_FALSE(mcl::isSingleToken("2nd", K::Variable));
  CHECK_FALSE(mcl::isSingleToken("Wheel", K::Variable));
  CHECK_FALSE(mcl::isSingleToken("", K::Name));
}

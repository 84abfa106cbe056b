// The hand-written MCL lexer. It produces exactly the tokens the ANTLR lexer rules of
// grammar/MCL.g4 define (a differential test holds the two together), at a fraction of the
// runtime lexer's cost, and with byte offsets instead of code-point indices.
#pragma once
#include <cstdint>
#include <string_view>
#include <vector>

namespace mcl::lexer {

struct Token {
  std::uint32_t type;  // grammar::MCLLexer token type
  std::uint32_t begin, end;
};

// Every token except whitespace, comments included, in order; no EOF token. When `text` starts
// the file, a byte order mark there is skipped like whitespace; anywhere else it is a stray
// character (a declaration that merely starts with one is not at the file's start).
std::vector<Token> lex(std::string_view text, bool startsFile = true);
bool isComment(std::uint32_t type);
// The infix operators of `expr` (`or`, `and`, comparisons, arithmetic).
bool isBinaryOperator(std::uint32_t type);

}  // namespace mcl::lexer

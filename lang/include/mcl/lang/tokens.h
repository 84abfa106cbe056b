// MCL's tokens for tools outside the parser (the language server's completion, its name checks):
// the real lexer (src/lexer.cpp, held to the ANTLR grammar by a differential test) with token
// kinds that do not depend on the generated grammar headers.
#pragma once
#include <cstdint>
#include <string_view>
#include <vector>

namespace mcl {

enum class TokenKind : std::uint8_t {
  Name,                 // upper-case identifier: a rule, model or alignment
  Variable,             // lower-case identifier that is not reserved
  Keyword,              // a reserved word (reservedWords())
  Number,
  String,
  UnterminatedString,   // ends at a line break, a stray backslash or the end of the text
  Comment,
  UnterminatedComment,  // `/*` without `*/`: runs to the end of the text
  Punctuation,          // operators and separators
  Unknown,              // a character no token starts with
};

struct SourceToken {
  TokenKind kind = TokenKind::Unknown;
  std::uint32_t begin = 0, end = 0;  // byte offsets into the text, [begin, end)
};

// Every token of `text` except whitespace, comments included, in order. A byte order mark at the
// start of a file (`startsFile`) is skipped.
std::vector<SourceToken> tokenize(std::string_view text, bool startsFile = true);

// The words the lexer reserves (keywords and the built-in call names), in one place: a word is
// reserved exactly when the lexer does not read it as a Variable.
const std::vector<std::string_view>& reservedWords();
bool isReservedWord(std::string_view word);

// True when `text` is exactly one token of `kind` (e.g. a valid new rule or attribute name).
bool isSingleToken(std::string_view text, TokenKind kind);

}  // namespace mcl

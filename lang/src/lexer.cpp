#include "lexer.h"

#include "MCLLexer.h"
#include "mcl/lang/tokens.h"

namespace mcl::lexer {
namespace {

using L = grammar::MCLLexer;

bool isUpper(char c) { return c >= 'A' && c <= 'Z'; }
bool isLowerStart(char c) { return (c >= 'a' && c <= 'z') || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isIdentChar(char c) { return isUpper(c) || isLowerStart(c) || isDigit(c); }

// The reserved words: the one list of them (the grammar's keyword rules), shortest first so
// that a word is compared only with those of its length.
struct Reserved {
  std::string_view word;
  std::uint32_t type;
};
constexpr Reserved kReserved[] = {
    {"or", L::OR},         {"int", L::INT},         {"and", L::AND},         {"not", L::NOT},
    {"attr", L::ATTR},     {"bool", L::BOOL},       {"true", L::TRUE},       {"model", L::MODEL},
    {"start", L::START},   {"float", L::FLOAT},     {"false", L::FALSE},     {"shape", L::SHAPE},
    {"parent", L::PARENT}, {"render", L::RENDER},   {"mirror", L::MIRROR},   {"include", L::INCLUDE},
    {"texture", L::TEXTURE}, {"container", L::CONTAINER}, {"snap_container", L::SNAP_CONTAINER},
};
constexpr std::size_t kReservedCount = sizeof(kReserved) / sizeof(kReserved[0]);
constexpr std::size_t kLongestReserved = 14;

// firstOfLength[n]: the index of the first reserved word of n letters or more.
struct LengthIndex {
  std::uint8_t firstOfLength[kLongestReserved + 2]{};
  constexpr LengthIndex() {
    std::size_t at = 0;
    for (std::size_t n = 0; n <= kLongestReserved + 1; ++n) {
      while (at < kReservedCount && kReserved[at].word.size() < n) ++at;
      firstOfLength[n] = static_cast<std::uint8_t>(at);
    }
  }
};
constexpr LengthIndex kByLength;

std::uint32_t keywordOrVariable(std::string_view word) {
  if (word.size() > kLongestReserved) return L::VARIABLE;
  for (std::size_t i = kByLength.firstOfLength[word.size()]; i < kByLength.firstOfLength[word.size() + 1]; ++i)
    if (kReserved[i].word == word) return kReserved[i].type;
  return L::VARIABLE;
}

bool isReservedType(std::uint32_t type) {
  for (const auto& r : kReserved)
    if (r.type == type) return true;
  return false;
}

// Length of the code point starting at text[i] (1 for a stray byte).
std::uint32_t codePointLength(std::string_view text, std::uint32_t i) {
  unsigned char lead = static_cast<unsigned char>(text[i]);
  std::uint32_t len = lead < 0x80 ? 1 : (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xE ? 3 : (lead >> 3) == 0x1E ? 4 : 1;
  return i + len <= text.size() ? len : 1;
}

}  // namespace

bool isBinaryOperator(std::uint32_t type) {
  switch (type) {
    case L::OR: case L::AND: case L::LT: case L::LE: case L::GT:
    case L::GE: case L::EQ: case L::NE: case L::PLUS: case L::MINUS:
    case L::STAR: case L::SLASH: case L::PERCENT:
      return true;
    default:
      return false;
  }
}

bool isComment(std::uint32_t type) {
  return type == L::LINE_COMMENT || type == L::BLOCK_COMMENT || type == L::UNTERMINATED_COMMENT;
}

std::vector<Token> lex(std::string_view text, bool startsFile) {
  std::vector<Token> tokens;
  tokens.reserve(text.size() / 4 + 4);
  const std::uint32_t n = static_cast<std::uint32_t>(text.size());
  // A UTF-8 byte order mark, as some Windows editors write, is not part of the text.
  std::uint32_t i = startsFile && text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  auto push = [&](std::uint32_t type, std::uint32_t begin, std::uint32_t end) { tokens.push_back({type, begin, end}); };
  while (i < n) {
    const char c = text[i];
    const std::uint32_t start = i;
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f') {
      ++i;
      continue;
    }
    if (isUpper(c) || isLowerStart(c)) {
      while (i < n && isIdentChar(text[i])) ++i;
      push(isUpper(c) ? static_cast<std::uint32_t>(L::NAME) : keywordOrVariable(text.substr(start, i - start)), start, i);
      continue;
    }
    if (isDigit(c) || (c == '.' && i + 1 < n && isDigit(text[i + 1]))) {
      while (i < n && isDigit(text[i])) ++i;
      if (i < n && text[i] == '.') {
        ++i;
        while (i < n && isDigit(text[i])) ++i;
      }
      if (i < n && (text[i] == 'e' || text[i] == 'E')) {
        std::uint32_t j = i + 1;
        if (j < n && (text[j] == '+' || text[j] == '-')) ++j;
        if (j < n && isDigit(text[j])) {
          while (j < n && isDigit(text[j])) ++j;
          i = j;
        }
      }
      push(L::NUMBER, start, i);
      continue;
    }
    switch (c) {
      case '/':
        if (i + 1 < n && text[i + 1] == '/') {
          i += 2;
          while (i < n && text[i] != '\r' && text[i] != '\n') ++i;
          push(L::LINE_COMMENT, start, i);
          continue;
        }
        if (i + 1 < n && text[i + 1] == '*') {
          auto close = text.find("*/", i + 2);
          if (close == std::string_view::npos) {
            push(L::UNTERMINATED_COMMENT, start, n);
            i = n;
          } else {
            i = static_cast<std::uint32_t>(close) + 2;
            push(L::BLOCK_COMMENT, start, i);
          }
          continue;
        }
        push(L::SLASH, start, ++i);
        continue;
      case '"': {
        ++i;
        bool closed = false;
        while (i < n) {
          char d = text[i];
          if (d == '"') {
            ++i;
            closed = true;
            break;
          }
          if (d == '\\' && i + 1 < n) {
            i += 1 + codePointLength(text, i + 1);
            continue;
          }
          if (d == '\r' || d == '\n' || d == '\\') break;
          i += codePointLength(text, i);
        }
        push(closed ? L::STRING : L::UNTERMINATED_STRING, start, i);
        continue;
      }
      case '-':
        if (i + 1 < n && text[i + 1] == '>') {
          push(L::ARROW, start, i += 2);
        } else {
          push(L::MINUS, start, ++i);
        }
        continue;
      case '<':
      case '>':
      case '=':
      case '!':
        if (i + 1 < n && text[i + 1] == '=') {
          push(c == '<' ? L::LE : c == '>' ? L::GE : c == '=' ? L::EQ : L::NE, start, i += 2);
        } else {
          push(c == '<' ? L::LT : c == '>' ? L::GT : c == '=' ? L::ASSIGN : L::UNKNOWN_CHAR, start, ++i);
        }
        continue;
      case ';': push(L::SEMI, start, ++i); continue;
      case ',': push(L::COMMA, start, ++i); continue;
      case '(': push(L::LPAREN, start, ++i); continue;
      case ')': push(L::RPAREN, start, ++i); continue;
      case '.': push(L::DOT, start, ++i); continue;
      case '?': push(L::QUESTION, start, ++i); continue;
      case ':': push(L::COLON, start, ++i); continue;
      case '*': push(L::STAR, start, ++i); continue;
      case '%': push(L::PERCENT, start, ++i); continue;
      case '+': push(L::PLUS, start, ++i); continue;
      default:
        i += codePointLength(text, i);
        push(L::UNKNOWN_CHAR, start, i);
        continue;
    }
  }
  return tokens;
}

}  // namespace mcl::lexer

namespace mcl {

std::vector<SourceToken> tokenize(std::string_view text, bool startsFile) {
  using L = grammar::MCLLexer;
  std::vector<lexer::Token> raw = lexer::lex(text, startsFile);
  std::vector<SourceToken> out;
  out.reserve(raw.size());
  for (const auto& t : raw) {
    TokenKind kind = TokenKind::Punctuation;
    switch (t.type) {
      case L::NAME: kind = TokenKind::Name; break;
      case L::VARIABLE: kind = TokenKind::Variable; break;
      case L::NUMBER: kind = TokenKind::Number; break;
      case L::STRING: kind = TokenKind::String; break;
      case L::UNTERMINATED_STRING: kind = TokenKind::UnterminatedString; break;
      case L::LINE_COMMENT: case L::BLOCK_COMMENT: kind = TokenKind::Comment; break;
      case L::UNTERMINATED_COMMENT: kind = TokenKind::UnterminatedComment; break;
      case L::UNKNOWN_CHAR: kind = TokenKind::Unknown; break;
      default: kind = lexer::isReservedType(t.type) ? TokenKind::Keyword : TokenKind::Punctuation; break;
    }
    out.push_back({kind, t.begin, t.end});
  }
  return out;
}

const std::vector<std::string_view>& reservedWords() {
  static const std::vector<std::string_view> words = [] {
    std::vector<std::string_view> out;
    for (const auto& r : lexer::kReserved) out.push_back(r.word);
    return out;
  }();
  return words;
}

bool isReservedWord(std::string_view word) { return lexer::keywordOrVariable(word) != grammar::MCLLexer::VARIABLE; }

bool isSingleToken(std::string_view text, TokenKind kind) {
  std::vector<SourceToken> tokens = tokenize(text, false);
  return tokens.size() == 1 && tokens[0].kind == kind && tokens[0].begin == 0 && tokens[0].end == text.size();
}

}  // namespace mcl

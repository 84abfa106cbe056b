#include "lexer.h"

#include "MCLLexer.h"

namespace mcl::lexer {
namespace {

using L = grammar::MCLLexer;

bool isUpper(char c) { return c >= 'A' && c <= 'Z'; }
bool isLowerStart(char c) { return (c >= 'a' && c <= 'z') || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isIdentChar(char c) { return isUpper(c) || isLowerStart(c) || isDigit(c); }

std::uint32_t keywordOrVariable(std::string_view word) {
  switch (word.size()) {
    case 2:
      if (word == "or") return L::OR;
      break;
    case 3:
      if (word == "int") return L::INT;
      if (word == "and") return L::AND;
      if (word == "not") return L::NOT;
      break;
    case 4:
      if (word == "attr") return L::ATTR;
      if (word == "bool") return L::BOOL;
      if (word == "true") return L::TRUE;
      break;
    case 5:
      if (word == "model") return L::MODEL;
      if (word == "start") return L::START;
      if (word == "float") return L::FLOAT;
      if (word == "false") return L::FALSE;
      if (word == "shape") return L::SHAPE;
      break;
    case 6:
      if (word == "parent") return L::PARENT;
      if (word == "render") return L::RENDER;
      if (word == "mirror") return L::MIRROR;
      break;
    case 7:
      if (word == "include") return L::INCLUDE;
      if (word == "texture") return L::TEXTURE;
      break;
    case 9:
      if (word == "container") return L::CONTAINER;
      break;
    case 14:
      if (word == "snap_container") return L::SNAP_CONTAINER;
      break;
    default:
      break;
  }
  return L::VARIABLE;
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
          push(c == '<' ? L::LT : c == '>' ? L::GT : L::UNKNOWN_CHAR, start, ++i);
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

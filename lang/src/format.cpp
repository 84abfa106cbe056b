// Token-level formatter: re-emits every token and comment of the file and decides only the
// whitespace between them. Working on tokens (not the AST) is what guarantees that nothing the
// author wrote, comments included, can be lost.
#include "mcl/lang/format.h"

#include <algorithm>
#include <vector>

#include "MCLLexer.h"
#include "lexer.h"
#include "mcl/lang/incremental.h"
#include "mcl/lang/parser.h"

namespace mcl {
namespace {

using grammar::MCLLexer;

struct Token {
  std::size_t type;
  std::string_view text;
  std::uint32_t begin, end;
  unsigned newlinesBefore;  // line breaks in the whitespace before the token
  bool isComment() const { return type == MCLLexer::LINE_COMMENT || type == MCLLexer::BLOCK_COMMENT; }
};

std::vector<Token> lexAll(std::string_view text) {
  std::vector<Token> tokens;
  std::uint32_t previousEnd = 0;
  for (const auto& t : lexer::lex(text)) {
    unsigned newlines = 0;
    for (std::uint32_t i = previousEnd; i < t.begin; ++i) newlines += text[i] == '\n';
    tokens.push_back({t.type, text.substr(t.begin, t.end - t.begin), t.begin, t.end, newlines});
    previousEnd = t.end;
  }
  return tokens;
}


bool isCallee(std::size_t type) {
  switch (type) {
    case MCLLexer::VARIABLE: case MCLLexer::NAME: case MCLLexer::CONTAINER: case MCLLexer::SNAP_CONTAINER:
    case MCLLexer::RENDER: case MCLLexer::MIRROR: case MCLLexer::SHAPE:
      return true;
    default:
      return false;
  }
}

// A '-' is unary when nothing that ends an operand stands before it.
bool minusIsUnary(const Token* previous) {
  if (!previous) return true;
  switch (previous->type) {
    case MCLLexer::NUMBER: case MCLLexer::VARIABLE: case MCLLexer::NAME: case MCLLexer::RPAREN:
    case MCLLexer::TRUE: case MCLLexer::FALSE:
      return false;
    default:
      return true;
  }
}

class Formatter {
 public:
  Formatter(const std::vector<Token>& tokens, const FormatOptions& options) : tokens_(tokens), options_(options) {}

  // Formats tokens [first, last) — whole declarations and the comments between them.
  std::string run(std::size_t first, std::size_t last) {
    std::size_t i = first;
    while (i < last) {
      // Comments between declarations stand on their own lines.
      if (tokens_[i].isComment()) {
        separateDeclarationLevel(i, first);
        out_ += tokens_[i].text;
        lastWasLineComment_ = tokens_[i].type == MCLLexer::LINE_COMMENT;
        ++i;
        continue;
      }
      std::size_t end = i;
      while (end < last && tokens_[end].type != MCLLexer::SEMI) ++end;
      if (end < last) ++end;  // include ';'
      // A comment on the same line right after ';' stays with its declaration.
      std::size_t trailing = end;
      if (trailing < last && tokens_[trailing].isComment() && tokens_[trailing].newlinesBefore == 0) ++trailing;
      separateDeclarationLevel(i, first);
      declaration(i, end);
      for (std::size_t k = end; k < trailing; ++k) {
        out_ += ' ';
        out_ += tokens_[k].text;
        lastWasLineComment_ = tokens_[k].type == MCLLexer::LINE_COMMENT;
      }
      i = trailing;
    }
    if (!out_.empty() && out_.back() != '\n') out_ += '\n';
    return out_;
  }

 private:
  void separateDeclarationLevel(std::size_t i, std::size_t first) {
    if (i == first) return;
    out_ += tokens_[i].newlinesBefore >= 2 ? "\n\n" : "\n";
  }

  void declaration(std::size_t begin, std::size_t end) {
    bool isRule = end - begin >= 2 && isCallee(tokens_[begin].type) && tokens_[afterParameters(begin + 1, end)].type == MCLLexer::ARROW;
    bool isAttr = tokens_[begin].type == MCLLexer::ATTR;
    bool broken = false;
    if (isRule) {
      bool hasComment = false;
      for (std::size_t k = begin; k < end; ++k) hasComment |= tokens_[k].isComment();
      broken = hasComment || flatLength(begin, end, isAttr) > options_.maxLineLength;
    }
    int depth = 0;
    bool inBody = false;
    const Token* previous = nullptr;
    std::string indent(options_.indent, ' ');
    for (std::size_t k = begin; k < end; ++k) {
      const Token& t = tokens_[k];
      if (previous) {
        if (t.isComment()) {
          if (t.newlinesBefore > 0 || lastWasLineComment_) newline(inBody ? indent : indent);
          else out_ += ' ';
        } else if (lastWasLineComment_) {
          newline(indent);
        } else if (broken && inBody && depth == 0 && (previous->type == MCLLexer::ARROW || previous->type == MCLLexer::COMMA) &&
                   t.type != MCLLexer::SEMI) {
          newline(indent);
        } else {
          out_ += spaceBetween(*previous, t, isAttr, depth, k);
        }
      }
      out_ += t.text;
      lastWasLineComment_ = t.type == MCLLexer::LINE_COMMENT;
      if (t.isComment()) continue;
      if (t.type == MCLLexer::ARROW) inBody = true;
      if (t.type == MCLLexer::LPAREN) ++depth;
      if (t.type == MCLLexer::RPAREN && depth > 0) --depth;
      previous = &t;
    }
  }

  // The token after a rule's parameter list `(...)` at `k` (1.2), or `k` when there is none there.
  std::size_t afterParameters(std::size_t k, std::size_t end) const {
    if (k >= end || tokens_[k].type != MCLLexer::LPAREN) return std::min(k, end - 1);
    for (std::size_t at = k + 1; at < end; ++at)
      if (tokens_[at].type == MCLLexer::RPAREN) return at + 1 < end ? at + 1 : end - 1;
    return end - 1;
  }

  void newline(const std::string& indent) {
    out_ += '\n';
    out_ += indent;
    lastWasLineComment_ = false;
  }

  std::size_t flatLength(std::size_t begin, std::size_t end, bool isAttr) const {
    std::size_t length = 0;
    const Token* previous = nullptr;
    int depth = 0;
    for (std::size_t k = begin; k < end; ++k) {
      const Token& t = tokens_[k];
      if (previous) length += spaceBetween(*previous, t, isAttr, depth, k).size();
      length += t.text.size();
      if (t.type == MCLLexer::LPAREN) ++depth;
      if (t.type == MCLLexer::RPAREN && depth > 0) --depth;
      previous = &t;
    }
    return length;
  }

  const Token* codeBefore(std::size_t k) const {
    while (k-- > 0)
      if (!tokens_[k].isComment()) return &tokens_[k];
    return nullptr;
  }

  std::string spaceBetween(const Token& previous, const Token& t, bool isAttr, int depth, std::size_t k) const {
    (void)depth;
    switch (t.type) {
      case MCLLexer::SEMI:
        return previous.type == MCLLexer::ARROW ? " " : "";  // the empty rule `Name -> ;`
      case MCLLexer::COMMA: case MCLLexer::RPAREN: case MCLLexer::DOT:
        return "";
      case MCLLexer::LPAREN:
        if (isCallee(previous.type) && !isAttr) return "";
        if (previous.type == MCLLexer::LPAREN || (previous.type == MCLLexer::MINUS && minusIsUnary(codeBefore(k - 1))))
          return "";
        return " ";
      default:
        break;
    }
    if (previous.type == MCLLexer::LPAREN || previous.type == MCLLexer::DOT) return "";
    if (previous.type == MCLLexer::MINUS && minusIsUnary(codeBefore(indexOf(previous)))) return "";
    return " ";
  }

  std::size_t indexOf(const Token& t) const { return static_cast<std::size_t>(&t - tokens_.data()); }

  const std::vector<Token>& tokens_;
  const FormatOptions& options_;
  std::string out_;
  bool lastWasLineComment_ = false;
};

}  // namespace

std::optional<std::string> formatSource(std::string_view text, const FormatOptions& options) {
  if (!parse(0, text).diagnostics.empty()) return std::nullopt;
  std::vector<Token> tokens = lexAll(text);
  std::string bom = text.substr(0, 3) == "\xEF\xBB\xBF" ? "\xEF\xBB\xBF" : "";
  if (tokens.empty()) return bom;
  return bom + Formatter(tokens, options).run(0, tokens.size());
}

std::optional<RangeFormat> formatRange(std::string_view text, TextRange range, const FormatOptions& options) {
  if (!parse(0, text).diagnostics.empty()) return std::nullopt;
  std::vector<Token> tokens = lexAll(text);
  // Widen to whole declarations: from the first token after a ';' before the range to the ';'
  // at or after its end.
  std::size_t first = 0, last = tokens.size();
  for (std::size_t k = 0; k < tokens.size(); ++k) {
    if (tokens[k].end <= range.begin && tokens[k].type == MCLLexer::SEMI) first = k + 1;
  }
  for (std::size_t k = first; k < tokens.size(); ++k) {
    if (tokens[k].begin >= range.end && (k == first || tokens[k - 1].type == MCLLexer::SEMI)) {
      last = k;
      break;
    }
  }
  if (first >= last) return RangeFormat{range, std::string(text.substr(range.begin, range.size()))};
  std::string formatted = Formatter(tokens, options).run(first, last);
  if (!formatted.empty() && formatted.back() == '\n') formatted.pop_back();
  return RangeFormat{{tokens[first].begin, tokens[last - 1].end}, formatted};
}

}  // namespace mcl

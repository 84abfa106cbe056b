// Text → AST. The file is first split into declaration chunks (each ends at a ';' or where the
// next declaration evidently starts), and each chunk is lexed and parsed on its own. This bounds
// error recovery to one declaration, so a broken rule never swallows the next one, and it lets an
// editor re-parse only the chunks an edit touched (reparse).
#include "mcl/lang/parser.h"

#include <array>
#include <charconv>
#include <thread>
#include <cstring>
#include <unordered_map>

#include "MCLLexer.h"
#include "MCLParser.h"
#include "antlr4-runtime.h"
#include "ast_building.h"
#include "direct_parser.h"
#include "lexer.h"
#include "mcl/lang/incremental.h"

namespace mcl {
namespace {

using grammar::MCLLexer;
using grammar::MCLParser;

// ---------------------------------------------------------------------------------------------
// Declaration splitting


}  // namespace

namespace {

// Splits `text` from `from` (a chunk boundary) on, calling `onChunk(range)` for each chunk until
// it returns false. The split at a boundary depends only on the text after it.
template <class OnChunk>
void splitFrom(std::string_view text, std::uint32_t from, OnChunk&& onChunk) {
  // Byte classes, so that the loop over the text costs a table lookup per byte.
  enum : unsigned char { kOther, kSpace, kWordStart, kDigit, kSlash, kQuote, kSemicolon };
  static const auto classes = [] {
    std::array<unsigned char, 256> table{};
    for (unsigned c : {' ', '\t', '\r', '\n', '\f'}) table[c] = kSpace;
    for (unsigned c = 'a'; c <= 'z'; ++c) table[c] = kWordStart;
    for (unsigned c = 'A'; c <= 'Z'; ++c) table[c] = kWordStart;
    table['_'] = kWordStart;
    for (unsigned c = '0'; c <= '9'; ++c) table[c] = kDigit;
    table['/'] = kSlash;
    table['"'] = kQuote;
    table[';'] = kSemicolon;
    return table;
  }();
  auto classOf = [&](std::uint32_t at) { return classes[static_cast<unsigned char>(text[at])]; };

  const std::uint32_t n = static_cast<std::uint32_t>(text.size());
  std::uint32_t chunkStart = from;
  bool sawContent = false, going = true;
  std::uint32_t i = from;
  auto cut = [&](std::uint32_t at) {
    if (at > chunkStart && going) going = onChunk(TextRange{chunkStart, at});
    chunkStart = at;
    sawContent = false;
  };
  while (i < n && going) {
    switch (classOf(i)) {
      case kSpace:
        ++i;
        break;
      case kSlash:
        if (i + 1 < n && text[i + 1] == '/') {
          const auto newline = text.find('\n', i);
          i = newline == std::string_view::npos ? n : static_cast<std::uint32_t>(newline);
        } else if (i + 1 < n && text[i + 1] == '*') {
          const auto close = text.find("*/", i + 2);
          i = close == std::string_view::npos ? n : static_cast<std::uint32_t>(close) + 2;
        } else {
          sawContent = true;
          ++i;
        }
        break;
      case kQuote:
        sawContent = true;
        ++i;
        while (i < n && text[i] != '"' && text[i] != '\n') i += (text[i] == '\\' && i + 1 < n && text[i + 1] != '\n') ? 2 : 1;
        if (i < n && text[i] == '"') ++i;
        break;
      case kWordStart: {
        const std::uint32_t start = i;
        while (i < n && (classOf(i) == kWordStart || classOf(i) == kDigit)) ++i;
        const std::uint32_t length = i - start;
        // Keywords that start a declaration are 4 to 7 lower-case letters.
        bool startsDeclaration = false;
        if (length >= 4 && length <= 7) {
          const std::string_view word = text.substr(start, length);
          startsDeclaration = word == "attr" || word == "model" || word == "include" || word == "start";
        }
        if (!startsDeclaration) {
          std::uint32_t j = i;
          while (j < n && classOf(j) == kSpace) ++j;
          startsDeclaration = j + 1 < n && text[j] == '-' && text[j + 1] == '>';
        }
        if (startsDeclaration && sawContent) cut(start);
        sawContent = true;
        break;
      }
      case kSemicolon:
        ++i;
        cut(i);
        break;
      default:  // digits, operators, punctuation and any other byte
        sawContent = true;
        ++i;
        break;
    }
  }
  if (going) cut(n);
}

}  // namespace

std::vector<TextRange> splitDeclarations(std::string_view text) {
  std::vector<TextRange> chunks;
  chunks.reserve(text.size() / 64 + 1);
  splitFrom(text, 0, [&](TextRange chunk) {
    chunks.push_back(chunk);
    return true;
  });
  return chunks;
}

namespace {

// The chunks of `text`, given those of `earlierText`: the chunks before the first changed byte
// are kept, the text is split again from there until a boundary meets an earlier one in the
// unchanged end, and the chunks after it are the earlier ones, moved.
std::vector<TextRange> resplit(std::string_view text, std::string_view earlierText, const std::vector<ParsedChunk>& earlier) {
  const std::size_t common = std::min(text.size(), earlierText.size());
  // Whole blocks first (memcmp compares many bytes at a time), then the bytes of the last one.
  constexpr std::size_t kBlock = 256;
  std::size_t firstChange = 0;
  while (firstChange + kBlock <= common && std::memcmp(text.data() + firstChange, earlierText.data() + firstChange, kBlock) == 0)
    firstChange += kBlock;
  while (firstChange < common && text[firstChange] == earlierText[firstChange]) ++firstChange;
  std::size_t sameEnd = 0;  // bytes equal at the ends, not overlapping the changed start
  const char* textEnd = text.data() + text.size();
  const char* earlierEnd = earlierText.data() + earlierText.size();
  while (sameEnd + kBlock <= common - firstChange &&
         std::memcmp(textEnd - sameEnd - kBlock, earlierEnd - sameEnd - kBlock, kBlock) == 0)
    sameEnd += kBlock;
  while (sameEnd < common - firstChange && textEnd[-1 - static_cast<std::ptrdiff_t>(sameEnd)] == earlierEnd[-1 - static_cast<std::ptrdiff_t>(sameEnd)])
    ++sameEnd;
  const std::int64_t delta = static_cast<std::int64_t>(text.size()) - static_cast<std::int64_t>(earlierText.size());

  std::vector<TextRange> chunks;
  chunks.reserve(earlier.size() + 1);
  // Keep the chunks that end before the change, but the last of them only if the one after it
  // started before the change too: a boundary before a rule name is decided by looking ahead
  // to its '->', which lies in the chunk it starts.
  std::size_t kept = 0;
  while (kept < earlier.size() && earlier[kept].range.end < firstChange) ++kept;
  if (kept > 0) --kept;
  for (std::size_t k = 0; k < kept; ++k) chunks.push_back(earlier[k].range);
  const std::uint32_t from = kept < earlier.size() ? earlier[kept].range.begin : 0;

  // Earlier boundaries in the unchanged end, by their place in the new text.
  const std::size_t unchangedFrom = text.size() - sameEnd;
  std::size_t next = earlier.size();
  while (next > 0 && static_cast<std::int64_t>(earlier[next - 1].range.begin) + delta >= static_cast<std::int64_t>(unchangedFrom)) --next;
  bool synced = false;
  splitFrom(text, from, [&](TextRange chunk) {
    chunks.push_back(chunk);
    // Past the change, a boundary that the earlier split also made means the rest is the same.
    while (next < earlier.size() && static_cast<std::int64_t>(earlier[next].range.begin) + delta < chunk.end) ++next;
    if (chunk.end >= unchangedFrom && next < earlier.size() &&
        static_cast<std::int64_t>(earlier[next].range.begin) + delta == chunk.end) {
      synced = true;
      return false;
    }
    return true;
  });
  if (synced)
    for (std::size_t k = next; k < earlier.size(); ++k)
      chunks.push_back({static_cast<std::uint32_t>(earlier[k].range.begin + delta), static_cast<std::uint32_t>(earlier[k].range.end + delta)});
  return chunks;
}

}  // namespace

namespace {

// Offsets of bytes that are not valid UTF-8 (MCL files are UTF-8; such bytes are reported and
// otherwise read as unknown characters).
std::vector<std::uint32_t> invalidUtf8(std::string_view text) {
  std::vector<std::uint32_t> bad;
  for (std::uint32_t i = 0; i < text.size();) {
    // Eight ASCII bytes at a time: MCL text is nearly all ASCII.
    if (i + 8 <= text.size()) {
      std::uint64_t word;
      std::memcpy(&word, text.data() + i, 8);
      if ((word & 0x8080808080808080ull) == 0) {
        i += 8;
        continue;
      }
    }
    unsigned char lead = static_cast<unsigned char>(text[i]);
    if (lead < 0x80) {
      ++i;
      continue;
    }
    std::uint32_t len = (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xE ? 3 : (lead >> 3) == 0x1E ? 4 : 0;
    bool ok = len > 0 && i + len <= text.size() && !(len == 2 && lead < 0xC2);
    for (std::uint32_t k = 1; ok && k < len; ++k) ok = (static_cast<unsigned char>(text[i + k]) >> 6) == 0x2;
    if (ok) {
      i += len;
    } else {
      bad.push_back(i);
      ++i;
    }
  }
  return bad;
}

// ---------------------------------------------------------------------------------------------
// Plain-words syntax errors

std::string tokenDisplay(antlr4::Token* token) {
  if (!token || token->getType() == antlr4::Token::EOF) return "the end of the declaration";
  std::string text = token->getText();
  if (text.size() > 24) text = text.substr(0, 21) + "...";
  return "'" + text + "'";
}

// What an expected token is called in a message.
const char* tokenWord(std::size_t type) {
  switch (type) {
    case MCLParser::SEMI: return "';'";
    case MCLParser::COMMA: return "','";
    case MCLParser::LPAREN: return "'('";
    case MCLParser::RPAREN: return "')'";
    case MCLParser::ARROW: return "'->'";
    case MCLParser::DOT: return "'.'";
    case MCLParser::QUESTION: return "'?'";
    case MCLParser::COLON: return "':'";
    case MCLParser::STRING: return "a path in double quotes";
    case MCLParser::NAME: return "a name";
    case MCLParser::VARIABLE: return "a lower-case name";
    case MCLParser::NUMBER: return "a number";
    case MCLParser::INT: case MCLParser::FLOAT: case MCLParser::BOOL: return "a type (int, float or bool)";
    case MCLParser::ATTR: return "'attr'";
    case MCLParser::MODEL: return "'model'";
    case MCLParser::INCLUDE: return "'include'";
    case MCLParser::START: return "'start'";
    case antlr4::Token::EOF: return "the end of the declaration";
    default: return nullptr;
  }
}

bool isOperator(std::size_t type) { return lexer::isBinaryOperator(static_cast<std::uint32_t>(type)); }

bool startsExpression(std::size_t type) {
  switch (type) {
    case MCLParser::NUMBER: case MCLParser::TRUE: case MCLParser::FALSE: case MCLParser::PARENT:
    case MCLParser::NAME: case MCLParser::VARIABLE: case MCLParser::LPAREN: case MCLParser::MINUS:
    case MCLParser::NOT:
      return true;
    default:
      return false;
  }
}

std::string joinWords(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += i + 1 == words.size() ? " or " : ", ";
    out += words[i];
  }
  return out;
}

// Describes an expected-token set without dumping it: operators are dropped when the
// construct could also end here, expression starts collapse into "an expression".
std::string describeExpected(const antlr4::misc::IntervalSet& expected) {
  std::vector<std::size_t> types;
  for (const auto& interval : expected.getIntervals())
    for (ssize_t t = interval.a; t <= interval.b; ++t) types.push_back(static_cast<std::size_t>(t));
  bool hasStructural = false, hasExprStart = false;
  for (auto t : types) {
    if (!isOperator(t) && !startsExpression(t)) hasStructural = true;
    if (startsExpression(t) && t != MCLParser::MINUS) hasExprStart = true;
  }
  std::vector<std::string> words;
  bool saidExpression = false, saidType = false;
  for (auto t : types) {
    if (isOperator(t) && (hasStructural || hasExprStart)) continue;
    if (hasExprStart && startsExpression(t)) {
      // A lone NAME or VARIABLE (a name slot) is not "an expression".
      std::size_t exprStarts = 0;
      for (auto u : types) exprStarts += startsExpression(u) ? 1 : 0;
      if (exprStarts > 2) {
        if (!saidExpression) words.push_back("an expression");
        saidExpression = true;
        continue;
      }
    }
    if (t == MCLParser::INT || t == MCLParser::FLOAT || t == MCLParser::BOOL) {
      if (saidType) continue;
      saidType = true;
    }
    if (const char* word = tokenWord(t)) {
      words.push_back(word);
    } else if (isOperator(t)) {
      words.push_back("an operator");
      break;
    }
  }
  // Collapse "a name or a lower-case name" into "a name".
  std::vector<std::string> unique;
  for (auto& w : words) {
    if (w == "a lower-case name" && std::find(words.begin(), words.end(), "a name") != words.end()) continue;
    if (std::find(unique.begin(), unique.end(), w) == unique.end()) unique.push_back(w);
  }
  if (unique.empty()) return "something else";
  return joinWords(unique);
}

// Where in the declaration the parser was, in the author's terms.
std::string describePlace(antlr4::Parser* parser) {
  antlr4::ParserRuleContext* ctx = parser->getContext();
  antlr4::Token* current = parser->getCurrentToken();
  std::size_t here = current ? current->getTokenIndex() : 0;
  antlr4::Token* previous = parser->getTokenStream()->LT(-1);
  if (previous && previous->getType() == MCLParser::STAR) {
    for (auto* c = ctx; c; c = dynamic_cast<antlr4::ParserRuleContext*>(c->parent)) {
      if (dynamic_cast<MCLParser::BranchContext*>(c) || dynamic_cast<MCLParser::CallItemContext*>(c))
        return " after '*' (the number of copies)";
      if (auto* e = dynamic_cast<MCLParser::ExprContext*>(c); e && e->getStart() != current) break;
    }
    return " after '*'";
  }
  for (auto* c = ctx; c; c = dynamic_cast<antlr4::ParserRuleContext*>(c->parent)) {
    if (auto* args = dynamic_cast<MCLParser::ArgumentsContext*>(c)) {
      std::size_t count = 0;
      for (auto* e : args->expr())
        if (e->getStop() && e->getStop()->getTokenIndex() < here) ++count;
      std::string callee;
      if (auto* builtin = dynamic_cast<MCLParser::BuiltinCallContext*>(args->parent)) callee = builtin->callee ? builtin->callee->getText() : "";
      else if (auto* other = dynamic_cast<MCLParser::OtherCallContext*>(args->parent)) callee = other->callee ? other->callee->getText() : "";
      else if (auto* fn = dynamic_cast<MCLParser::FunctionCallContext*>(args->parent)) callee = fn->getStart() ? fn->getStart()->getText() : "";
      else if (dynamic_cast<MCLParser::AttrDeclContext*>(args->parent)) callee = "the attribute's range";
      if (count == 0) return " in the arguments of " + (callee.empty() ? std::string("the call") : "'" + callee + "'");
      if ((callee == "container" || callee == "snap_container") && count == 3)
        return " after the size arguments of '" + callee + "'";
      return " after argument " + std::to_string(count) + " of " +
             (callee.rfind("the ", 0) == 0 ? callee : "'" + callee + "'");
    }
    if (dynamic_cast<MCLParser::ParenthesizedContext*>(c)) return " in the parenthesised expression";
    if (auto* item = dynamic_cast<MCLParser::ConditionalItemContext*>(c)) {
      if (item->QUESTION()) return " in the conditional item";
      return " after the condition";
    }
    if (dynamic_cast<MCLParser::CallItemContext*>(c)) return " after the item";
    if (auto* rule = dynamic_cast<MCLParser::RuleDeclContext*>(c)) {
      std::string name = rule->ident() ? rule->ident()->getText() : "";
      if (!rule->ARROW()) return " after the rule name '" + name + "'";
      return " in rule '" + name + "'";
    }
    if (auto* attr = dynamic_cast<MCLParser::AttrDeclContext*>(c)) {
      if (!attr->attrType() || attr->attrType()->getStart() == nullptr) return " after 'attr'";
      return attr->ident() ? " in the declaration of attribute '" + attr->ident()->getText() + "'" : " in the attribute declaration";
    }
    if (auto* model = dynamic_cast<MCLParser::ModelDeclContext*>(c))
      return model->ident() ? " in the declaration of model '" + model->ident()->getText() + "'" : " after 'model'";
    if (dynamic_cast<MCLParser::IncludeDeclContext*>(c)) return " after 'include'";
    if (dynamic_cast<MCLParser::StartDeclContext*>(c)) return " after 'start'";
    if (dynamic_cast<MCLParser::DeclarationContext*>(c) || dynamic_cast<MCLParser::ChunkContext*>(c))
      return " at the start of a declaration";
  }
  return "";
}

struct SyntaxSink {
  FileId file = kNoFile;
  std::vector<Diagnostic>* out = nullptr;
  std::uint32_t chunkEnd = 0;

  TextRange rangeOf(antlr4::Token* token) const {
    if (!token || token->getType() == antlr4::Token::EOF) return {chunkEnd, chunkEnd};
    // A token conjured by error recovery has no text; callers that know a better place say so
    // (see AstBuilder::tokenAfter), this keeps any other use inside the file.
    if (token->getStartIndex() == INVALID_INDEX) return {chunkEnd, chunkEnd};
    // Token indices are byte offsets (see parseChunk).
    std::uint32_t b = static_cast<std::uint32_t>(token->getStartIndex());
    std::uint32_t e = static_cast<std::uint32_t>(token->getStopIndex() + 1);
    return {b, std::max(b, e)};
  }
  void report(TextRange range, std::string message, std::vector<Fix> fixes = {}) {
    Diagnostic d;
    d.code = "MCL001";
    d.severity = Severity::Error;
    d.where = {file, range};
    d.message = std::move(message);
    d.fixes = std::move(fixes);
    out->push_back(std::move(d));
  }
};

class PlainErrorStrategy : public antlr4::DefaultErrorStrategy {
 public:
  explicit PlainErrorStrategy(SyntaxSink& sink) : sink_(sink) {}

 protected:
  void reportNoViableAlternative(antlr4::Parser* parser, const antlr4::NoViableAltException& e) override {
    antlr4::Token* found = e.getOffendingToken();
    std::string expected = describeExpected(e.getExpectedTokens());
    report(parser, found, "expected " + expected + describePlace(parser) + ", found " + tokenDisplay(found));
  }
  void reportInputMismatch(antlr4::Parser* parser, const antlr4::InputMismatchException& e) override {
    antlr4::Token* found = e.getOffendingToken();
    report(parser, found, "expected " + describeExpected(e.getExpectedTokens()) + describePlace(parser) +
                              ", found " + tokenDisplay(found));
  }
  void reportFailedPredicate(antlr4::Parser* parser, const antlr4::FailedPredicateException& e) override {
    report(parser, e.getOffendingToken(), "unexpected " + tokenDisplay(e.getOffendingToken()));
  }
  void reportUnwantedToken(antlr4::Parser* parser) override {
    if (inErrorRecoveryMode(parser)) return;
    beginErrorCondition(parser);
    antlr4::Token* found = parser->getCurrentToken();
    std::string expected = describeExpected(getExpectedTokens(parser));
    report(parser, found, "unexpected " + tokenDisplay(found) + describePlace(parser) + "; expected " + expected);
  }
  void reportMissingToken(antlr4::Parser* parser) override {
    if (inErrorRecoveryMode(parser)) return;
    beginErrorCondition(parser);
    antlr4::Token* found = parser->getCurrentToken();
    auto expected = getExpectedTokens(parser);
    std::string words = describeExpected(expected);
    // Point just after the previous token: that is where the missing one belongs.
    antlr4::Token* previous = parser->getTokenStream()->LT(-1);
    TextRange at = previous ? TextRange{sink_.rangeOf(previous).end, sink_.rangeOf(previous).end} : sink_.rangeOf(found);
    std::vector<Fix> fixes;
    if (expected.size() == 1) {
      const char* word = tokenWord(expected.getSingleElement());
      std::string literal = parser->getVocabulary().getLiteralName(expected.getSingleElement());
      if (word && literal.size() >= 3 && literal.front() == '\'')
        fixes.push_back({"insert " + std::string(word), Applicability::Safe,
                         {{{sink_.file, at}, literal.substr(1, literal.size() - 2)}}});
    }
    sink_.report(widen(at, found), "missing " + words + describePlace(parser) + " before " + tokenDisplay(found),
                 std::move(fixes));
  }

 private:
  // A zero-width range is hard to see in an editor: underline the next token instead when the
  // missing one would have stood directly before it.
  TextRange widen(TextRange at, antlr4::Token* found) const {
    TextRange next = sink_.rangeOf(found);
    return next.size() > 0 ? next : at;
  }
  void report(antlr4::Parser*, antlr4::Token* found, std::string message) { sink_.report(sink_.rangeOf(found), std::move(message)); }
  SyntaxSink& sink_;
};

// ---------------------------------------------------------------------------------------------
// Parse tree → AST

// Terminal or rule node? A typeid comparison is far cheaper than a failing dynamic_cast.
bool isTerminal(antlr4::tree::ParseTree* node) {
  const std::type_info& type = typeid(*node);
  return type == typeid(antlr4::tree::TerminalNodeImpl) || type == typeid(antlr4::tree::ErrorNodeImpl);
}

class AstBuilder {
 public:
  AstBuilder(const SyntaxSink& sink, std::string_view text) : sink_(sink), text_(text) {}

  std::unique_ptr<ast::Decl> declaration(MCLParser::DeclarationContext* ctx) {
    if (auto* c = ctx->attrDecl()) return attr(c);
    if (auto* c = ctx->modelDecl()) return model(c);
    if (auto* c = ctx->includeDecl()) return include(c);
    if (auto* c = ctx->startDecl()) return start(c);
    if (auto* c = ctx->ruleDecl()) return rule(c);
    return nullptr;
  }
  std::vector<Diagnostic> extra;  // syntax errors the builder finds (missing commas)

 private:
  TextRange range(antlr4::ParserRuleContext* ctx) const {
    if (!ctx || !ctx->getStart()) return {};
    TextRange begin = sink_.rangeOf(ctx->getStart());
    antlr4::Token* stop = ctx->getStop();
    if (!stop || stop->getTokenIndex() < ctx->getStart()->getTokenIndex() || stop->getStartIndex() == INVALID_INDEX)
      return {begin.begin, begin.begin};
    TextRange end = sink_.rangeOf(stop);
    return {begin.begin, std::max(begin.begin, end.end)};
  }
  TextRange range(antlr4::tree::TerminalNode* node) const {
    if (!node) return {};
    antlr4::Token* t = node->getSymbol();
    if (t->getStartIndex() == INVALID_INDEX || t->getTokenIndex() == INVALID_INDEX) return {};  // conjured by recovery
    return sink_.rangeOf(t);
  }
  // The range of `token`; when error recovery conjured it (`parent.` with no field yet), the
  // empty range right after `before`, where the missing text belongs.
  TextRange tokenAfter(antlr4::Token* token, antlr4::Token* before) const {
    if (token->getStartIndex() != INVALID_INDEX) return sink_.rangeOf(token);
    const std::uint32_t at = sink_.rangeOf(before).end;
    return {at, at};
  }
  std::string text(TextRange r) const {
    if (r.end > text_.size() || r.begin > r.end) return {};
    return std::string(text_.substr(r.begin, r.size()));
  }
  void name(antlr4::ParserRuleContext* ident, ast::Decl& decl) {
    if (!ident || !ident->getStart() || ident->children.empty()) return;
    decl.nameRange = range(ident);
    decl.name = text(decl.nameRange);
  }

  std::unique_ptr<ast::Decl> attr(MCLParser::AttrDeclContext* ctx) {
    auto decl = std::make_unique<ast::AttrDecl>();
    decl->range = range(ctx);
    name(ctx->ident(), *decl);
    if (auto* type = ctx->attrType(); type && type->getStart()) {
      decl->typeRange = range(type);
      if (type->INT()) decl->type = ast::AttrType::Int;
      else if (type->BOOL()) decl->type = ast::AttrType::Bool;
      else decl->type = ast::AttrType::Float;
    }
    if (auto* args = ctx->arguments()) {
      decl->argsRange = range(args);
      arguments(args, decl->args, "the attribute's range");
    }
    return decl;
  }

  std::unique_ptr<ast::Decl> model(MCLParser::ModelDeclContext* ctx) {
    auto decl = std::make_unique<ast::ModelDecl>();
    decl->range = range(ctx);
    name(ctx->ident(), *decl);
    if (auto* s = ctx->STRING()) {
      decl->pathRange = range(s);
      decl->path = detail::unquoteString(s->getText());
    }
    return decl;
  }

  std::unique_ptr<ast::Decl> include(MCLParser::IncludeDeclContext* ctx) {
    auto decl = std::make_unique<ast::IncludeDecl>();
    decl->range = range(ctx);
    if (auto* s = ctx->STRING()) {
      decl->pathRange = range(s);
      decl->path = detail::unquoteString(s->getText());
    }
    return decl;
  }

  std::unique_ptr<ast::Decl> start(MCLParser::StartDeclContext* ctx) {
    auto decl = std::make_unique<ast::StartDecl>();
    decl->range = range(ctx);
    name(ctx->ident(), *decl);
    return decl;
  }

  std::unique_ptr<ast::Decl> rule(MCLParser::RuleDeclContext* ctx) {
    auto decl = std::make_unique<ast::RuleDecl>();
    decl->range = range(ctx);
    name(ctx->ident(), *decl);
    decl->arrowRange = range(ctx->ARROW());
    for (auto* item : ctx->item()) {
      if (auto built = this->item(item)) decl->items.push_back(std::move(*built));
    }
    return decl;
  }

  std::optional<ast::Item> item(MCLParser::ItemContext* ctx) {
    ast::Item item;
    item.range = range(ctx);
    if (auto* plain = dynamic_cast<MCLParser::CallItemContext*>(ctx)) {
      if (!plain->builtinCall()) return std::nullopt;
      item.then = branch(plain->builtinCall(), plain->quantity, item.range);
      return item;
    }
    auto* conditional = dynamic_cast<MCLParser::ConditionalItemContext*>(ctx);
    if (!conditional || !conditional->expr()) return std::nullopt;
    if (!conditional->QUESTION()) return bareExpressionItem(conditional);
    item.condition = expr(conditional->expr());
    auto branches = conditional->branch();
    if (branches.empty()) return std::nullopt;
    item.then = branch(branches[0]);
    if (branches.size() > 1) item.otherwise = branch(branches[1]);
    return item;
  }

  // An item that is an expression without '?': a call of an unknown function (`rendr(X) * 2`,
  // kept as a call so that analysis can suggest the built-in) or a condition missing its '?'.
  std::optional<ast::Item> bareExpressionItem(MCLParser::ConditionalItemContext* ctx) {
    ast::Item item;
    item.range = range(ctx);
    auto e = expr(ctx->expr());
    std::unique_ptr<ast::Expr> quantity;
    if (e->kind == ast::ExprKind::Binary && e->binaryOp == ast::BinaryOp::Multiply &&
        e->operands[0]->kind == ast::ExprKind::Call) {
      quantity = std::move(e->operands[1]);
      e = std::move(e->operands[0]);
    }
    if (e->kind == ast::ExprKind::Call) {
      item.then.range = item.range;
      item.then.call.callee = e->name;
      item.then.call.calleeRange = e->nameRange;
      item.then.call.range = e->range;
      item.then.call.argsRange = {e->nameRange.end, e->range.end};
      item.then.call.args = std::move(e->operands);
      item.then.quantity = std::move(quantity);
      return item;
    }
    if (e->kind != ast::ExprKind::Error) {
      TextRange end{item.range.end, item.range.end};
      Diagnostic d;
      d.code = "MCL001";
      d.severity = Severity::Error;
      d.where = {sink_.file, item.range};
      d.message = "expected '?' and a call after this condition, or a call such as render(Model)";
      (void)end;
      extra.push_back(std::move(d));
    }
    return std::nullopt;
  }

  ast::Branch branch(MCLParser::BranchContext* ctx) {
    TextRange r = range(ctx);
    if (ctx->builtinCall()) return branch(ctx->builtinCall(), ctx->quantity, r);
    ast::Branch b;
    b.range = r;
    if (auto* other = ctx->otherCall()) {
      b.call.range = range(other);
      if (other->callee) {
        b.call.calleeRange = sink_.rangeOf(other->callee);
        b.call.callee = other->callee->getText();
      }
      if (auto* args = other->arguments()) {
        b.call.argsRange = range(args);
        arguments(args, b.call.args, b.call.callee);
      }
    }
    if (ctx->quantity) b.quantity = expr(ctx->quantity);
    return b;
  }

  ast::Branch branch(MCLParser::BuiltinCallContext* call, MCLParser::ExprContext* quantity, TextRange whole) {
    ast::Branch b;
    b.range = whole;
    b.call.range = range(call);
    if (call->callee) {
      b.call.calleeRange = sink_.rangeOf(call->callee);
      b.call.callee = call->callee->getText();
    }
    if (auto* args = call->arguments()) {
      b.call.argsRange = range(args);
      arguments(args, b.call.args, b.call.callee);
    }
    if (quantity) b.quantity = expr(quantity);
    return b;
  }

  // Collects the arguments and reports a missing comma between two of them, keeping both.
  void arguments(MCLParser::ArgumentsContext* ctx, std::vector<std::unique_ptr<ast::Expr>>& out,
                 const std::string& callee) {
    bool previousWasArgument = false;
    for (auto* child : ctx->children) {
      if (!isTerminal(child)) {
        auto* e = static_cast<MCLParser::ExprContext*>(child);  // the only rule inside `arguments`
        if (previousWasArgument && !out.empty()) missingComma(out, callee, e);
        out.push_back(expr(e));
        previousWasArgument = true;
      } else {
        previousWasArgument = false;
      }
    }
  }

  void missingComma(const std::vector<std::unique_ptr<ast::Expr>>& before, const std::string& callee,
                    MCLParser::ExprContext* next) {
    std::size_t count = before.size();
    std::string place;
    bool sized = (callee == "container" || callee == "snap_container") && count == 3;
    if (sized) place = "after the size arguments of '" + callee + "'";
    else if (callee.rfind("the ", 0) == 0) place = "after argument " + std::to_string(count) + " of " + callee;
    else place = "after argument " + std::to_string(count) + " of '" + callee + "'";
    TextRange at = range(next);
    std::uint32_t insertAt = before.back()->range.end;
    Diagnostic d;
    d.code = "MCL001";
    d.severity = Severity::Error;
    d.where = {sink_.file, {at.begin, at.begin + static_cast<std::uint32_t>(sink_.rangeOf(next->getStart()).size())}};
    d.message = "expected ',' or ')' " + place + ", found " + tokenDisplay(next->getStart());
    d.fixes.push_back({"insert ','", Applicability::Safe, {{{sink_.file, {insertAt, insertAt}}, ","}}});
    extra.push_back(std::move(d));
  }

  static std::unique_ptr<ast::Expr> error(TextRange r) { return detail::errorExpr(r); }

  // The flat parse tree of an expression, as the sequence that precedence climbing reads.
  std::unique_ptr<ast::Expr> expr(MCLParser::ExprContext* ctx) {
    if (!ctx || ctx->children.empty()) return error(range(ctx));
    std::vector<detail::ExprElement> elements;
    elements.reserve(ctx->children.size());
    bool expectOperand = true;
    for (auto* child : ctx->children) {
      if (isTerminal(child)) {
        antlr4::Token* token = static_cast<antlr4::tree::TerminalNode*>(child)->getSymbol();
        if (token->getTokenIndex() == INVALID_INDEX) continue;  // conjured by error recovery
        detail::ExprElement e{expectOperand ? detail::ExprElement::Prefix : detail::ExprElement::Operator};
        e.range = sink_.rangeOf(token);
        if (expectOperand) e.unaryOp = token->getType() == MCLParser::NOT ? ast::UnaryOp::Not : ast::UnaryOp::Negate;
        else e.binaryOp = detail::binaryOpOfToken(token->getType());
        expectOperand = true;
        elements.push_back(std::move(e));
      } else {
        auto* primaryCtx = static_cast<MCLParser::PrimaryContext*>(child);  // the only rule inside `expr`
        detail::ExprElement e{detail::ExprElement::Operand};
        e.range = range(primaryCtx);
        e.operand = primary(primaryCtx);
        elements.push_back(std::move(e));
        expectOperand = false;
      }
    }
    return detail::climbPrecedence(elements, 0, range(ctx));
  }

  std::unique_ptr<ast::Expr> primary(MCLParser::PrimaryContext* ctx) {
    auto e = std::make_unique<ast::Expr>();
    e->range = range(ctx);
    if (ctx->exception) {
      e->kind = ast::ExprKind::Error;
      return e;
    }
    // Dispatch on the tokens rather than on the context's class: the shape of each alternative
    // is fixed once the rule matched, and this avoids a chain of dynamic_casts per operand.
    const auto& kids = ctx->children;
    antlr4::Token* first = ctx->getStart();
    auto tokenAt = [&](std::size_t i) { return static_cast<antlr4::tree::TerminalNode*>(kids[i])->getSymbol(); };
    switch (first ? first->getType() : 0) {
      case MCLParser::NUMBER: {
        e->kind = ast::ExprKind::Number;
        e->number = detail::numberValue(first->getText());
        break;
      }
      case MCLParser::TRUE:
      case MCLParser::FALSE:
        e->kind = ast::ExprKind::Bool;
        e->boolean = first->getType() == MCLParser::TRUE;
        break;
      case MCLParser::PARENT:
        e->kind = ast::ExprKind::ParentField;
        e->nameRange = sink_.rangeOf(first);
        e->name = "parent";
        if (kids.size() == 3 && isTerminal(kids[2])) {
          e->memberRange = tokenAfter(tokenAt(2), tokenAt(1));
          e->member = text(e->memberRange);
        }
        break;
      case MCLParser::LPAREN:
        // Parentheses leave no node; the inner expression keeps its own range.
        if (kids.size() >= 2 && !isTerminal(kids[1])) return expr(static_cast<MCLParser::ExprContext*>(kids[1]));
        e->kind = ast::ExprKind::Error;
        break;
      case MCLParser::NAME:
      case MCLParser::VARIABLE:
        e->nameRange = sink_.rangeOf(first);
        e->name = first->getText();
        if (kids.size() == 1) {
          e->kind = first->getType() == MCLParser::NAME ? ast::ExprKind::Name : ast::ExprKind::Variable;
        } else if (kids.size() == 3 && isTerminal(kids[1])) {
          e->kind = ast::ExprKind::Anchor;
          e->memberRange = tokenAfter(tokenAt(2), tokenAt(1));
          e->member = text(e->memberRange);
        } else if (kids.size() == 2 && !isTerminal(kids[1])) {
          e->kind = ast::ExprKind::Call;
          arguments(static_cast<MCLParser::ArgumentsContext*>(kids[1]), e->operands, e->name);
        } else {
          e->kind = ast::ExprKind::Error;
        }
        break;
      default:
        e->kind = ast::ExprKind::Error;
        break;
    }
    return e;
  }

  const SyntaxSink& sink_;
  std::string_view text_;
};

// ---------------------------------------------------------------------------------------------

struct ChunkResult {
  std::vector<std::unique_ptr<ast::Decl>> decls;
  std::vector<ast::Comment> comments;
  std::vector<Diagnostic> diagnostics;
};

// Reports what the lexer could not read and decides what the parser sees instead: an
// unterminated string parses as a string, a stray character is dropped.
std::uint32_t reportLexicalError(const lexer::Token& token, std::string_view text, SyntaxSink& sink) {
  TextRange r{token.begin, token.end};
  switch (token.type) {
    case MCLLexer::UNTERMINATED_STRING:
      sink.report(r, "unterminated string: the closing '\"' is missing on this line",
                  {{"insert '\"'", Applicability::Safe, {{{sink.file, {r.end, r.end}}, "\""}}}});
      return MCLLexer::STRING;
    case MCLLexer::UNTERMINATED_COMMENT:
      sink.report({r.begin, r.begin + 2}, "unterminated block comment: '*/' is missing");
      return 0;
    case MCLLexer::UNKNOWN_CHAR: {
      std::string_view ch = text.substr(r.begin, r.size());
      if (ch == "\xEF\xBB\xBF") {  // pasted text often carries one
        sink.report(r, "byte order mark (U+FEFF) inside the file: only the file's first character may be one",
                    {{"remove it", Applicability::Safe, {{{sink.file, r}, ""}}}});
        return 0;
      }
      bool control = ch.size() == 1 && static_cast<unsigned char>(ch[0]) < 0x20;
      sink.report(r, "unexpected character " + (control ? std::string("(a control character)") : "'" + std::string(ch) + "'"));
      return 0;
    }
    case MCLLexer::TEXTURE:
      sink.report(r, "'texture' is reserved for texture resources and cannot be used yet");
      return MCLLexer::MODEL;  // read `texture Name "path";` like a model declaration
    default:
      return token.type;
  }
}

// Feeds the hand lexer's tokens to the ANTLR parser. Tokens name this source so that ANTLR's
// error recovery can conjure missing tokens through its factory.
class ChunkTokenSource final : public antlr4::TokenSource {
 public:
  void add(std::size_t type, std::uint32_t begin, std::uint32_t end, std::string text) {
    auto token = std::make_unique<antlr4::CommonToken>(std::pair<antlr4::TokenSource*, antlr4::CharStream*>{this, nullptr},
                                                       type, antlr4::Token::DEFAULT_CHANNEL, begin, end - 1);
    token->setText(std::move(text));
    tokens_.push_back(std::move(token));
  }
  bool empty() const { return tokens_.empty(); }
  std::unique_ptr<antlr4::Token> nextToken() override {
    if (next_ < tokens_.size()) return std::move(tokens_[next_++]);
    // The parser may ask again after EOF; answer with more EOFs at the same place.
    auto eof = std::make_unique<antlr4::CommonToken>(std::pair<antlr4::TokenSource*, antlr4::CharStream*>{this, nullptr},
                                                     antlr4::Token::EOF, antlr4::Token::DEFAULT_CHANNEL, eofAt_, eofAt_ - 1);
    eof->setText("<EOF>");
    return eof;
  }
  void setEnd(std::uint32_t at) { eofAt_ = at; }
  std::size_t getLine() const override { return 0; }
  std::size_t getCharPositionInLine() override { return 0; }
  antlr4::CharStream* getInputStream() override { return nullptr; }
  std::string getSourceName() override { return "mcl"; }
  antlr4::TokenFactory<antlr4::CommonToken>* getTokenFactory() override { return antlr4::CommonTokenFactory::DEFAULT.get(); }

 private:
  std::vector<std::unique_ptr<antlr4::CommonToken>> tokens_;
  std::size_t next_ = 0;
  std::uint32_t eofAt_ = 0;
};

constexpr int kMaxNesting = 256;

// Lexes and parses the chunk `text.substr(chunk)`; every range is a byte offset into `text`.
ChunkResult parseChunk(FileId file, std::string_view text, TextRange chunk, bool directParser) {
  ChunkResult result;
  std::string_view chunkText = text.substr(chunk.begin, chunk.size());
  SyntaxSink sink{file, &result.diagnostics, chunk.end};
  for (auto at : invalidUtf8(chunkText))
    sink.report({chunk.begin + at, chunk.begin + at + 1}, "invalid UTF-8 byte: MCL files are UTF-8 text");

  std::vector<lexer::Token> tokens;  // what the parser reads: comments and stray characters removed
  // The generated parser recurses once per nesting level; past a sane depth the declaration is
  // reported and skipped instead of risking the stack.
  int depth = 0, deepest = 0, prefixRun = 0;
  std::uint32_t deepAt = chunk.begin;
  for (const lexer::Token& lexed : lexer::lex(chunkText, chunk.begin == 0)) {
    lexer::Token t{lexed.type, lexed.begin + chunk.begin, lexed.end + chunk.begin};
    if (t.type == MCLLexer::LPAREN && ++depth > deepest) {
      deepest = depth;
      if (depth == kMaxNesting + 1) deepAt = t.begin;
    }
    if (t.type == MCLLexer::RPAREN && depth > 0) --depth;
    // A run of prefix operators (`- - - x`, `not not x`) nests as deeply as parentheses do.
    if (t.type == MCLLexer::MINUS || t.type == MCLLexer::NOT) {
      if (++prefixRun > kMaxNesting && deepest <= kMaxNesting) {
        deepest = prefixRun;
        deepAt = t.begin;
      }
    } else {
      prefixRun = 0;
    }
    if (lexer::isComment(t.type)) {
      result.comments.push_back({{t.begin, t.end}, t.type != MCLLexer::LINE_COMMENT});
      if (t.type == MCLLexer::UNTERMINATED_COMMENT) reportLexicalError(t, text, sink);
      continue;
    }
    // Only the error tokens and the reserved `texture` need a look (their types are few and known).
    const bool special = t.type >= MCLLexer::UNTERMINATED_STRING || t.type == MCLLexer::TEXTURE;
    std::uint32_t type = special ? reportLexicalError(t, text, sink) : t.type;
    if (type == 0) continue;
    tokens.push_back({type, t.begin, t.end});
  }
  if (tokens.empty()) return result;
  if (deepest > kMaxNesting) {
    sink.report({deepAt, deepAt + 1}, "expression nested more than " + std::to_string(kMaxNesting) +
                                          " deep (parentheses or prefix operators); this declaration is not read");
    return result;
  }
  if (directParser) {
    if (auto decl = detail::parseWellFormedDeclaration(text, tokens)) {
      result.decls.push_back(std::move(decl));
      return result;
    }
  }
  // Tokens carry byte offsets into `text` as their start/stop indices, so AST ranges need no
  // conversion; their text is set explicitly because there is no ANTLR char stream behind them.
  ChunkTokenSource source;
  source.setEnd(chunk.end);
  for (const auto& t : tokens) source.add(t.type, t.begin, t.end, std::string(text.substr(t.begin, t.end - t.begin)));
  antlr4::CommonTokenStream stream(&source);
  MCLParser parser(&stream);
  parser.removeErrorListeners();
  // Two-stage parsing: fast SLL prediction first; only a chunk that fails it is re-parsed with
  // full LL and error reporting, so a correct file never pays for LL.
  parser.getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(antlr4::atn::PredictionMode::SLL);
  parser.setErrorHandler(std::make_shared<antlr4::BailErrorStrategy>());
  MCLParser::ChunkContext* tree = nullptr;
  try {
    tree = parser.chunk();
  } catch (const antlr4::ParseCancellationException&) {
    tree = nullptr;
  }
  if (!tree) {
    stream.seek(0);
    parser.reset();
    parser.getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(antlr4::atn::PredictionMode::LL);
    parser.setErrorHandler(std::make_shared<PlainErrorStrategy>(sink));
    tree = parser.chunk();
  }
  AstBuilder builder(sink, text);
  if (auto* declaration = tree->declaration()) {
    if (auto decl = builder.declaration(declaration)) result.decls.push_back(std::move(decl));
  }
  for (auto& d : builder.extra) result.diagnostics.push_back(std::move(d));
  return result;
}

// The `//` lines or `/* */` block ending on the line directly above `declStart`, markers removed.
std::string docCommentFor(std::string_view text, const std::vector<ast::Comment>& comments, std::size_t& cursor,
                          std::uint32_t declStart) {
  while (cursor < comments.size() && comments[cursor].range.end <= declStart) ++cursor;
  std::vector<const ast::Comment*> block;
  std::uint32_t expectBefore = declStart;
  for (std::size_t k = cursor; k-- > 0;) {
    const auto& c = comments[k];
    // Only whitespace with at most one line break between the comment and what follows it.
    std::string_view gap = text.substr(c.range.end, expectBefore - c.range.end);
    if (gap.find_first_not_of(" \t\r\n") != std::string_view::npos) break;
    if (std::count(gap.begin(), gap.end(), '\n') > 1) break;
    // The comment must start its line (a trailing comment belongs to the code before it).
    std::uint32_t lineBegin = c.range.begin;
    while (lineBegin > 0 && text[lineBegin - 1] != '\n') --lineBegin;
    if (text.substr(lineBegin, c.range.begin - lineBegin).find_first_not_of(" \t") != std::string_view::npos) break;
    block.insert(block.begin(), &c);
    expectBefore = lineBegin;
    if (c.block) break;
  }
  std::string doc;
  for (const auto* c : block) {
    std::string_view body = text.substr(c->range.begin, c->range.size());
    if (c->block) {
      body.remove_prefix(2);
      if (body.size() >= 2 && body.substr(body.size() - 2) == "*/") body.remove_suffix(2);
      // Drop leading '*' decorations on each line.
      std::string out;
      std::size_t pos = 0;
      while (pos <= body.size()) {
        std::size_t nl = body.find('\n', pos);
        std::string_view line = body.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
        auto first = line.find_first_not_of(" \t*");
        if (first != std::string_view::npos) {
          std::string_view trimmed = line.substr(first);
          while (!trimmed.empty() && (trimmed.back() == ' ' || trimmed.back() == '\r')) trimmed.remove_suffix(1);
          if (!out.empty()) out += "\n";
          out += trimmed;
        }
        if (nl == std::string_view::npos) break;
        pos = nl + 1;
      }
      if (!doc.empty()) doc += "\n";
      doc += out;
    } else {
      body.remove_prefix(2);
      if (!body.empty() && body[0] == ' ') body.remove_prefix(1);
      while (!body.empty() && (body.back() == ' ' || body.back() == '\r')) body.remove_suffix(1);
      if (!doc.empty()) doc += "\n";
      doc += body;
    }
  }
  return doc;
}

// Moves every range of a declaration by `delta` (a reused declaration in its new place).
// Iterative: a chain `a + b + c …` nests as deep as it is long.
void shiftRange(TextRange& r, std::int64_t delta) {
  if (r.begin == 0 && r.end == 0) return;  // a range the node does not have (no name, no arguments)
  r.begin = static_cast<std::uint32_t>(r.begin + delta);
  r.end = static_cast<std::uint32_t>(r.end + delta);
}
void shiftExprs(std::vector<ast::Expr*>& pending, std::int64_t delta) {
  while (!pending.empty()) {
    ast::Expr* e = pending.back();
    pending.pop_back();
    shiftRange(e->range, delta);
    shiftRange(e->nameRange, delta);
    shiftRange(e->memberRange, delta);
    shiftRange(e->opRange, delta);
    for (auto& child : e->operands)
      if (child) pending.push_back(child.get());
  }
}
void shiftBranch(ast::Branch& b, std::int64_t delta, std::vector<ast::Expr*>& pending) {
  shiftRange(b.range, delta);
  shiftRange(b.call.range, delta);
  shiftRange(b.call.calleeRange, delta);
  shiftRange(b.call.argsRange, delta);
  for (auto& a : b.call.args)
    if (a) pending.push_back(a.get());
  if (b.quantity) pending.push_back(b.quantity.get());
}
void shiftDecl(ast::Decl& decl, std::int64_t delta, std::vector<ast::Expr*>& pending) {
  if (delta == 0) return;
  shiftRange(decl.range, delta);
  shiftRange(decl.nameRange, delta);
  switch (decl.kind) {
    case ast::DeclKind::Attr: {
      auto& a = static_cast<ast::AttrDecl&>(decl);
      shiftRange(a.typeRange, delta);
      shiftRange(a.argsRange, delta);
      for (auto& arg : a.args)
        if (arg) pending.push_back(arg.get());
      break;
    }
    case ast::DeclKind::Model: shiftRange(static_cast<ast::ModelDecl&>(decl).pathRange, delta); break;
    case ast::DeclKind::Include: shiftRange(static_cast<ast::IncludeDecl&>(decl).pathRange, delta); break;
    case ast::DeclKind::Start: break;
    case ast::DeclKind::Rule: {
      auto& r = static_cast<ast::RuleDecl&>(decl);
      shiftRange(r.arrowRange, delta);
      for (auto& item : r.items) {
        shiftRange(item.range, delta);
        if (item.condition) pending.push_back(item.condition.get());
        shiftBranch(item.then, delta, pending);
        if (item.otherwise) shiftBranch(*item.otherwise, delta, pending);
      }
      break;
    }
  }
  shiftExprs(pending, delta);
}

void assemble(ParseResult& result, std::string_view text, const ParseOptions& options) {
  std::size_t cursor = 0;
  for (auto& decl : result.tree.decls) decl->doc = docCommentFor(text, result.tree.comments, cursor, decl->range.begin);
  if (result.diagnostics.size() > options.maxSyntaxErrors) {
    std::size_t dropped = result.diagnostics.size() - options.maxSyntaxErrors;
    result.diagnostics.resize(options.maxSyntaxErrors);
    result.diagnostics.back().notes.push_back(
        {result.diagnostics.back().where, std::to_string(dropped) + " more syntax errors in this file are not shown"});
  }
}

}  // namespace

ParseResult parse(FileId file, std::string_view text, const ParseOptions& options) {
  ParseResult result;
  result.tree.file = file;
  std::vector<TextRange> chunks = splitDeclarations(text);
  std::vector<ChunkResult> parts(chunks.size());
  // Chunks are independent, so a large file is parsed on several threads (ANTLR's shared
  // prediction caches are thread-safe); small files stay on the calling thread.
  constexpr std::size_t kChunksPerThread = 1024;
  std::size_t threads = std::min<std::size_t>(std::max(1u, std::thread::hardware_concurrency()),
                                              chunks.size() / kChunksPerThread + 1);
  auto work = [&](std::size_t first, std::size_t last) {
    for (std::size_t k = first; k < last; ++k) parts[k] = parseChunk(file, text, chunks[k], options.directParser);
  };
  if (threads <= 1) {
    work(0, chunks.size());
  } else {
    std::vector<std::thread> pool;
    std::size_t per = (chunks.size() + threads - 1) / threads;
    for (std::size_t t = 1; t < threads; ++t)
      pool.emplace_back(work, std::min(chunks.size(), t * per), std::min(chunks.size(), (t + 1) * per));
    work(0, std::min(chunks.size(), per));
    for (auto& thread : pool) thread.join();
  }
  result.chunks.reserve(chunks.size());
  for (std::size_t k = 0; k < parts.size(); ++k) {
    auto& part = parts[k];
    result.chunks.push_back({chunks[k], part.diagnostics.empty()});
    for (auto& d : part.decls) result.tree.decls.push_back(std::move(d));
    for (auto& c : part.comments) result.tree.comments.push_back(c);
    for (auto& d : part.diagnostics) result.diagnostics.push_back(std::move(d));
  }
  assemble(result, text, options);
  return result;
}

std::size_t countTokens(std::string_view text) { return lexer::lex(text).size(); }

// ---------------------------------------------------------------------------------------------
// reparse: an edit changes a run of chunks; the chunks before and after it are taken over.

ParseResult reparse(FileId file, std::string_view text, EarlierParse earlier, const ParseOptions& options) {
  if (!earlier.tree || !earlier.chunks) return parse(file, text, options);
  const std::vector<ParsedChunk>& before = *earlier.chunks;
  std::vector<TextRange> chunks = resplit(text, earlier.text, before);
  auto same = [&](const ParsedChunk& old, TextRange now) {
    return old.clean && old.range.size() == now.size() && old.range.end <= earlier.text.size() &&
           earlier.text.compare(old.range.begin, old.range.size(), text.substr(now.begin, now.size())) == 0;
  };
  // The common prefix and suffix of the two chunk lists; what lies between is parsed.
  const std::size_t n = before.size(), m = chunks.size();
  std::size_t prefix = 0, suffix = 0;
  while (prefix < n && prefix < m && same(before[prefix], chunks[prefix])) ++prefix;
  while (suffix < n - prefix && suffix < m - prefix && same(before[n - 1 - suffix], chunks[m - 1 - suffix])) ++suffix;

  // Which earlier declarations and comments lie in each earlier chunk (both lists are in order).
  std::vector<std::size_t> firstDecl(n + 1), firstComment(n + 1);
  {
    auto& decls = earlier.tree->decls;
    auto& comments = earlier.tree->comments;
    std::size_t d = 0, c = 0;
    for (std::size_t k = 0; k < n; ++k) {
      while (d < decls.size() && decls[d]->range.begin < before[k].range.begin) ++d;
      firstDecl[k] = d;
      while (c < comments.size() && comments[c].range.begin < before[k].range.begin) ++c;
      firstComment[k] = c;
    }
    firstDecl[n] = decls.size();
    firstComment[n] = comments.size();
  }

  ParseResult result;
  result.tree.file = file;
  result.chunks.reserve(m);
  result.tree.decls.reserve(earlier.tree->decls.size() + 1);
  result.tree.comments.reserve(earlier.tree->comments.size() + 1);
  std::vector<ast::Expr*> pending;  // shiftDecl's work list, reused
  auto take = [&](std::size_t old, TextRange now) {
    const std::int64_t delta = static_cast<std::int64_t>(now.begin) - before[old].range.begin;
    for (std::size_t d = firstDecl[old]; d < firstDecl[old + 1]; ++d) {
      auto& decl = earlier.tree->decls[d];
      if (!decl || decl->range.begin >= before[old].range.end) continue;
      shiftDecl(*decl, delta, pending);
      result.reused.push_back({decl.get(), delta});
      result.tree.decls.push_back(std::move(decl));
    }
    for (std::size_t c = firstComment[old]; c < firstComment[old + 1]; ++c) {
      ast::Comment comment = earlier.tree->comments[c];
      if (comment.range.begin >= before[old].range.end) continue;
      shiftRange(comment.range, delta);
      result.tree.comments.push_back(comment);
    }
    result.chunks.push_back({now, true});
  };
  for (std::size_t k = 0; k < prefix; ++k) take(k, chunks[k]);
  for (std::size_t k = prefix; k < m - suffix; ++k) {
    ChunkResult part = parseChunk(file, text, chunks[k], options.directParser);
    result.chunks.push_back({chunks[k], part.diagnostics.empty()});
    for (auto& d : part.decls) result.tree.decls.push_back(std::move(d));
    for (auto& c : part.comments) result.tree.comments.push_back(c);
    for (auto& d : part.diagnostics) result.diagnostics.push_back(std::move(d));
  }
  for (std::size_t k = m - suffix; k < m; ++k) take(n - (m - k), chunks[k]);
  // What was not taken stays behind, in order, without the holes the moves left.
  auto& rest = earlier.tree->decls;
  rest.erase(std::remove(rest.begin(), rest.end(), nullptr), rest.end());
  assemble(result, text, options);
  return result;
}

}  // namespace mcl

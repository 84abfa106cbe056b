// Plain-words syntax errors: what the ANTLR parser expected, described in the author's terms
// ("expected ',' or ')' after argument 2 of 'container'"), with a fix where one token is
// missing; and the lexical errors of the hand lexer.
#include "antlr_support.h"
#include "mcl/lang/codes.h"

namespace mcl::parser_detail {

using grammar::MCLLexer;
using grammar::MCLParser;

Diagnostic syntaxError(FileId file, TextRange range, std::string message, std::vector<Fix> fixes) {
  Diagnostic d = makeDiagnostic(codes::SyntaxError, {file, range}, std::move(message));
  d.fixes = std::move(fixes);
  return d;
}

std::string tokenDisplay(antlr4::Token* token) {
  if (!token || token->getType() == antlr4::Token::EOF) return "the end of the declaration";
  std::string text = token->getText();
  if (text.size() > 24) text = text.substr(0, 21) + "...";
  return "'" + text + "'";
}

namespace {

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
    case MCLParser::ASSIGN: return "'='";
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
    if (dynamic_cast<MCLParser::ParametersContext*>(c) || dynamic_cast<MCLParser::ParameterContext*>(c)) {
      auto* rule = dynamic_cast<MCLParser::RuleDeclContext*>(c->parent);
      if (!rule && c->parent) rule = dynamic_cast<MCLParser::RuleDeclContext*>(c->parent->parent);
      return " in the parameter list of rule '" + (rule && rule->ident() ? rule->ident()->getText() : std::string()) +
             "' (parameters are written `int n`, `float x`, `bool b` or `model m`)";
    }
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
  void report(antlr4::Parser* parser, antlr4::Token* found, std::string message) {
    // "Found the end of the declaration" points right after its last token, inside the
    // declaration it breaks: where the chunk ends, the next declaration begins.
    if (found && found->getType() == antlr4::Token::EOF && parser)
      if (antlr4::Token* last = parser->getTokenStream()->LT(-1); last && last->getType() != antlr4::Token::EOF) {
        const TextRange after = sink_.rangeOf(last);
        sink_.report({after.end, after.end}, std::move(message));
        return;
      }
    sink_.report(sink_.rangeOf(found), std::move(message));
  }
  SyntaxSink& sink_;
};

}  // namespace

std::shared_ptr<antlr4::ANTLRErrorStrategy> plainErrorStrategy(SyntaxSink& sink) {
  return std::make_shared<PlainErrorStrategy>(sink);
}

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

}  // namespace mcl::parser_detail

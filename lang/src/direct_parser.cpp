#include "direct_parser.h"

#include "mcl/lang/builtins.h"

#include <type_traits>

#include "MCLLexer.h"
#include "ast_building.h"

namespace mcl::detail {
namespace {

using grammar::MCLLexer;

constexpr std::uint32_t kEnd = ~std::uint32_t{0};

// Thrown (and caught in parseWellFormedDeclaration only) when the tokens leave the well-formed
// path; the ANTLR parser then takes over, so this never escapes and never reports anything.
struct NotWellFormed {};

class DirectParser {
 public:
  DirectParser(std::string_view text, const std::vector<lexer::Token>& tokens) : text_(text), tokens_(tokens) {}

  std::unique_ptr<ast::Decl> declaration() {
    std::unique_ptr<ast::Decl> decl;
    switch (peek()) {
      case MCLLexer::ATTR: decl = attr(); break;
      case MCLLexer::MODEL: decl = keywordDeclaration<ast::ModelDecl>(true); break;
      case MCLLexer::INCLUDE: decl = keywordDeclaration<ast::IncludeDecl>(false); break;
      case MCLLexer::START: decl = keywordDeclaration<ast::StartDecl>(true); break;
      case MCLLexer::NAME: case MCLLexer::VARIABLE: decl = rule(); break;
      default: throw NotWellFormed{};
    }
    if (peek() != kEnd) throw NotWellFormed{};
    return decl;
  }

 private:
  std::uint32_t peek(std::size_t ahead = 0) const {
    return next_ + ahead < tokens_.size() ? tokens_[next_ + ahead].type : kEnd;
  }
  const lexer::Token& expect(std::uint32_t type) {
    if (peek() != type) throw NotWellFormed{};
    return tokens_[next_++];
  }
  const lexer::Token& take() { return tokens_[next_++]; }
  static TextRange rangeOf(const lexer::Token& t) { return {t.begin, t.end}; }
  std::string textOf(const lexer::Token& t) const { return std::string(text_.substr(t.begin, t.end - t.begin)); }
  // From the token at `first` through the last token taken.
  TextRange since(std::size_t first) const { return {tokens_[first].begin, tokens_[next_ - 1].end}; }

  const lexer::Token& ident() {
    if (peek() != MCLLexer::NAME && peek() != MCLLexer::VARIABLE) throw NotWellFormed{};
    return take();
  }
  void name(ast::Decl& decl) {
    const auto& t = ident();
    decl.nameRange = rangeOf(t);
    decl.name = textOf(t);
  }

  std::unique_ptr<ast::Decl> attr() {
    auto decl = std::make_unique<ast::AttrDecl>();
    std::size_t first = next_;
    take();
    switch (peek()) {
      case MCLLexer::INT: decl->type = ast::AttrType::Int; break;
      case MCLLexer::BOOL: decl->type = ast::AttrType::Bool; break;
      case MCLLexer::FLOAT: decl->type = ast::AttrType::Float; break;
      case MCLLexer::VARIABLE:
        if (textOf(tokens_[next_]) != "enum") throw NotWellFormed{};
        decl->type = ast::AttrType::Enum;
        break;
      default: throw NotWellFormed{};
    }
    decl->typeRange = rangeOf(take());
    name(*decl);
    if (peek() == MCLLexer::LPAREN) decl->argsRange = arguments(decl->args);
    if (peek() == MCLLexer::ASSIGN) {
      decl->assignRange = rangeOf(take());
      decl->assigned = expr();
    }
    expect(MCLLexer::SEMI);
    decl->range = since(first);
    return decl;
  }

  // `model Name "path";`, `include "path";` and `start Name;`: a keyword, then a name unless
  // `named` is false, then a path unless the declaration has none.
  template <class KeywordDecl>
  std::unique_ptr<ast::Decl> keywordDeclaration(bool named) {
    auto decl = std::make_unique<KeywordDecl>();
    std::size_t first = next_;
    take();
    if (named) name(*decl);
    if constexpr (!std::is_same_v<KeywordDecl, ast::StartDecl>) {
      const auto& path = expect(MCLLexer::STRING);
      decl->pathRange = rangeOf(path);
      decl->path = unquoteString(text_.substr(path.begin, path.end - path.begin));
    }
    expect(MCLLexer::SEMI);
    decl->range = since(first);
    return decl;
  }

  std::unique_ptr<ast::Decl> rule() {
    auto decl = std::make_unique<ast::RuleDecl>();
    std::size_t first = next_;
    name(*decl);
    if (peek() == MCLLexer::LPAREN) parameters(*decl);
    decl->arrowRange = rangeOf(expect(MCLLexer::ARROW));
    if (peek() != MCLLexer::SEMI) {
      decl->items.reserve(4);
      decl->items.push_back(item());
      while (peek() == MCLLexer::COMMA) {
        take();
        decl->items.push_back(item());
      }
    }
    expect(MCLLexer::SEMI);
    decl->range = since(first);
    return decl;
  }

  // LPAREN (parameter (COMMA parameter)*)? RPAREN, parameter: (INT | FLOAT | BOOL | MODEL) ident
  void parameters(ast::RuleDecl& decl) {
    const std::size_t first = next_;
    take();
    while (peek() != MCLLexer::RPAREN) {
      if (!decl.params.empty()) expect(MCLLexer::COMMA);
      ast::Parameter param;
      const std::size_t paramFirst = next_;
      switch (peek()) {
        case MCLLexer::INT: param.type = ast::ParamType::Int; break;
        case MCLLexer::FLOAT: param.type = ast::ParamType::Float; break;
        case MCLLexer::BOOL: param.type = ast::ParamType::Bool; break;
        case MCLLexer::MODEL: param.type = ast::ParamType::Model; break;
        default: throw NotWellFormed{};
      }
      param.typeRange = rangeOf(take());
      const auto& nameToken = ident();
      param.nameRange = rangeOf(nameToken);
      param.name = textOf(nameToken);
      param.range = since(paramFirst);
      decl.params.push_back(std::move(param));
    }
    take();
    decl.paramsRange = since(first);
  }

  static bool isBuiltinCallee(std::uint32_t type) {
    return type == MCLLexer::CONTAINER || type == MCLLexer::SNAP_CONTAINER || type == MCLLexer::RENDER ||
           type == MCLLexer::MIRROR || type == MCLLexer::SHAPE;
  }

  // `rotate (`, `finish (`: built-ins only at the start of an item, so that 1.1 files keep those
  // words as names.
  bool startsContextualCall() const {
    if (peek() != MCLLexer::VARIABLE || peek(1) != MCLLexer::LPAREN) return false;
    const lexer::Token& t = tokens_[next_];
    return isContextualCallee(text_.substr(t.begin, t.end - t.begin));
  }

  ast::Item item() {
    ast::Item item;
    std::size_t first = next_;
    if (isBuiltinCallee(peek()) || startsContextualCall()) {
      // callItem: the branch spans the whole item.
      item.then = branch();
      item.range = item.then.range;
      return item;
    }
    item.condition = expr();
    // An expression without '?' is not a well-formed item (the ANTLR path explains why).
    expect(MCLLexer::QUESTION);
    item.then = branch();
    if (peek() == MCLLexer::COLON) {
      take();
      item.otherwise = branch();
    }
    item.range = since(first);
    return item;
  }

  // (builtinCall | otherCall) (STAR quantity=expr)?
  ast::Branch branch() {
    ast::Branch b;
    std::size_t first = next_;
    std::uint32_t callee = peek();
    if (!isBuiltinCallee(callee) && callee != MCLLexer::NAME && callee != MCLLexer::VARIABLE) throw NotWellFormed{};
    const auto& calleeToken = take();
    b.call.calleeRange = rangeOf(calleeToken);
    b.call.callee = textOf(calleeToken);
    b.call.argsRange = arguments(b.call.args);
    b.call.range = since(first);
    if (peek() == MCLLexer::STAR) {
      take();
      b.quantity = expr();
    }
    b.range = since(first);
    return b;
  }

  // LPAREN (expr (COMMA expr)*)? RPAREN; the grammar's optional comma is for error reporting only.
  TextRange arguments(std::vector<std::unique_ptr<ast::Expr>>& out) {
    std::size_t first = next_;
    expect(MCLLexer::LPAREN);
    if (peek() != MCLLexer::RPAREN) {
      out.reserve(4);
      out.push_back(expr());
      while (peek() == MCLLexer::COMMA) {
        take();
        out.push_back(expr());
      }
    }
    expect(MCLLexer::RPAREN);
    return since(first);
  }

  // expr : (MINUS | NOT)* primary (op (MINUS | NOT)* primary)*
  std::unique_ptr<ast::Expr> expr() {
    std::size_t first = next_;
    std::size_t base = elements_.size();  // nested expressions share the element stack
    if (peek() != MCLLexer::MINUS && peek() != MCLLexer::NOT) {
      // The common expression is one operand: no element list, no climbing.
      auto operand = primary();
      if (!lexer::isBinaryOperator(peek())) return operand;
      ExprElement e{ExprElement::Operand};
      e.range = since(first);
      e.operand = std::move(operand);
      elements_.push_back(std::move(e));
      pushOperator();
    }
    for (;;) {
      while (peek() == MCLLexer::MINUS || peek() == MCLLexer::NOT) {
        const auto& t = take();
        ExprElement e{ExprElement::Prefix};
        e.unaryOp = t.type == MCLLexer::NOT ? ast::UnaryOp::Not : ast::UnaryOp::Negate;
        e.range = rangeOf(t);
        elements_.push_back(std::move(e));
      }
      ExprElement operand{ExprElement::Operand};
      std::size_t primaryFirst = next_;
      operand.operand = primary();
      operand.range = since(primaryFirst);
      elements_.push_back(std::move(operand));
      // A `*` after a branch's call is its quantity, but inside an expression it multiplies:
      // the expression is greedy, as in the grammar.
      if (!lexer::isBinaryOperator(peek())) break;
      pushOperator();
    }
    return climbPrecedence(elements_, base, since(first));
  }

  void pushOperator() {
    const auto& t = take();
    ExprElement op{ExprElement::Operator};
    op.binaryOp = binaryOpOfToken(t.type);
    op.range = rangeOf(t);
    elements_.push_back(std::move(op));
  }

  std::unique_ptr<ast::Expr> primary() {
    std::size_t first = next_;
    std::uint32_t type = peek();
    if (type == MCLLexer::LPAREN) {
      // Parentheses leave no node; the inner expression keeps its own range.
      take();
      auto inner = expr();
      expect(MCLLexer::RPAREN);
      return inner;
    }
    auto e = std::make_unique<ast::Expr>();
    switch (type) {
      case MCLLexer::NUMBER: {
        const auto& t = take();
        e->kind = ast::ExprKind::Number;
        e->number = numberValue(text_.substr(t.begin, t.end - t.begin));
        break;
      }
      case MCLLexer::TRUE:
      case MCLLexer::FALSE:
        take();
        e->kind = ast::ExprKind::Bool;
        e->boolean = type == MCLLexer::TRUE;
        break;
      case MCLLexer::PARENT: {
        e->kind = ast::ExprKind::ParentField;
        e->setNameRange(rangeOf(take()));
        e->name = "parent";
        expect(MCLLexer::DOT);
        const auto& member = expect(MCLLexer::VARIABLE);
        e->setMemberRange(rangeOf(member));
        e->member = textOf(member);
        break;
      }
      case MCLLexer::NAME:
      case MCLLexer::VARIABLE: {
        const auto& t = take();
        e->setNameRange(rangeOf(t));
        e->name = textOf(t);
        if (peek() == MCLLexer::LPAREN) {
          e->kind = ast::ExprKind::Call;
          arguments(e->operands);
        } else if (peek() == MCLLexer::DOT) {
          take();
          const auto& member = expect(MCLLexer::VARIABLE);
          e->kind = ast::ExprKind::Anchor;
          e->setMemberRange(rangeOf(member));
          e->member = textOf(member);
        } else {
          e->kind = type == MCLLexer::NAME ? ast::ExprKind::Name : ast::ExprKind::Variable;
        }
        break;
      }
      default:
        throw NotWellFormed{};
    }
    e->setRange(since(first));
    return e;
  }

  std::string_view text_;
  const std::vector<lexer::Token>& tokens_;
  std::size_t next_ = 0;
  std::vector<ExprElement> elements_;  // the flat expressions being read, innermost last
};

}  // namespace

std::unique_ptr<ast::Decl> parseWellFormedDeclaration(std::string_view text, const std::vector<lexer::Token>& tokens) {
  try {
    return DirectParser(text, tokens).declaration();
  } catch (const NotWellFormed&) {
    return nullptr;
  }
}

}  // namespace mcl::detail

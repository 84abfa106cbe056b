// Parse tree → AST: the builder that walks what the ANTLR parser read (a chunk the direct
// parser did not accept) into the same typed nodes, with the same shared pieces
// (ast_building.h), so that both paths give the same tree.
#include "antlr_support.h"
#include "ast_building.h"

namespace mcl::parser_detail {

using grammar::MCLParser;

namespace {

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
  // A declaration node with the range of `ctx` and the name in `ident` (none when null).
  template <class Decl>
  std::unique_ptr<Decl> node(antlr4::ParserRuleContext* ctx, antlr4::ParserRuleContext* ident) {
    auto decl = std::make_unique<Decl>();
    decl->range = range(ctx);
    name(ident, *decl);
    return decl;
  }

  std::unique_ptr<ast::Decl> attr(MCLParser::AttrDeclContext* ctx) {
    auto decl = node<ast::AttrDecl>(ctx, ctx->ident());
    if (auto* type = ctx->attrType(); type && type->getStart()) {
      decl->typeRange = range(type);
      if (type->INT()) decl->type = ast::AttrType::Int;
      else if (type->BOOL()) decl->type = ast::AttrType::Bool;
      else if (type->FLOAT()) decl->type = ast::AttrType::Float;
      else if (type->getText() == "enum") decl->type = ast::AttrType::Enum;
      else
        extra.push_back(syntaxError(sink_.file, decl->typeRange,
                                    "expected an attribute type (int, float, bool or enum) after 'attr', found '" +
                                        type->getText() + "'"));
    }
    if (auto* args = ctx->arguments()) {
      decl->argsRange = range(args);
      arguments(args, decl->args, decl->type == ast::AttrType::Enum ? "the enum's values" : "the attribute's range");
    }
    if (auto* assign = ctx->ASSIGN()) {
      decl->assignRange = range(assign);
      if (ctx->assigned) decl->assigned = expr(ctx->assigned);
    }
    return decl;
  }

  // The quoted path of a model or include declaration, when it has one.
  template <class PathDecl>
  void path(antlr4::tree::TerminalNode* literal, PathDecl& decl) {
    if (!literal) return;
    decl.pathRange = range(literal);
    decl.path = detail::unquoteString(literal->getText());
  }

  std::unique_ptr<ast::Decl> model(MCLParser::ModelDeclContext* ctx) {
    auto decl = node<ast::ModelDecl>(ctx, ctx->ident());
    path(ctx->STRING(), *decl);
    return decl;
  }

  std::unique_ptr<ast::Decl> include(MCLParser::IncludeDeclContext* ctx) {
    auto decl = node<ast::IncludeDecl>(ctx, nullptr);
    path(ctx->STRING(), *decl);
    return decl;
  }

  std::unique_ptr<ast::Decl> start(MCLParser::StartDeclContext* ctx) {
    return node<ast::StartDecl>(ctx, ctx->ident());
  }

  std::unique_ptr<ast::Decl> rule(MCLParser::RuleDeclContext* ctx) {
    auto decl = node<ast::RuleDecl>(ctx, ctx->ident());
    if (auto* params = ctx->parameters()) {
      decl->paramsRange = range(params);
      for (auto* p : params->parameter()) {
        ast::Parameter param;
        param.range = range(p);
        if (p->paramType && p->paramType->getStartIndex() != INVALID_INDEX) {
          param.typeRange = sink_.rangeOf(p->paramType);
          switch (p->paramType->getType()) {
            case MCLParser::INT: param.type = ast::ParamType::Int; break;
            case MCLParser::BOOL: param.type = ast::ParamType::Bool; break;
            case MCLParser::MODEL: param.type = ast::ParamType::Model; break;
            default: param.type = ast::ParamType::Float; break;
          }
        }
        if (auto* id = p->ident(); id && id->getStart() && !id->children.empty()) {
          param.nameRange = range(id);
          param.name = text(param.nameRange);
        }
        decl->params.push_back(std::move(param));
      }
    }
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

  // An item that is an expression without '?': 1.2's `rotate(...)` item, a call of an unknown
  // function (`rendr(X) * 2`, kept as a call so that analysis can suggest the built-in) or a
  // condition missing its '?'. A call followed by '*' takes the rest as its quantity, as a
  // branch's `otherCall (STAR expr)?` does, so that `rotate(30, Fin) * n + 1` copies n + 1 times.
  std::optional<ast::Item> bareExpressionItem(MCLParser::ConditionalItemContext* ctx) {
    ast::Item item;
    item.range = range(ctx);
    auto* whole = ctx->expr();
    std::unique_ptr<ast::Expr> e, quantity;
    const auto& kids = whole->children;
    if (kids.size() >= 3 && !isTerminal(kids[0]) && isTerminal(kids[1]) &&
        static_cast<antlr4::tree::TerminalNode*>(kids[1])->getSymbol()->getType() == MCLParser::STAR) {
      e = primary(static_cast<MCLParser::PrimaryContext*>(kids[0]));
      if (e->kind == ast::ExprKind::Call) quantity = expr(whole, 2);
      else e = nullptr;
    }
    if (!e) e = expr(whole);
    if (e->kind == ast::ExprKind::Call) {
      item.then.range = item.range;
      item.then.call.callee = e->name;
      item.then.call.calleeRange = e->nameRange();
      item.then.call.range = e->range();
      item.then.call.argsRange = {openParenAfter(e->nameRange().end), e->range().end};
      item.then.call.args = std::move(e->operands);
      item.then.quantity = std::move(quantity);
      return item;
    }
    if (e->kind != ast::ExprKind::Error)
      extra.push_back(syntaxError(sink_.file, item.range,
                                  "expected '?' and a call after this condition, or a call such as render(Model)"));
    return std::nullopt;
  }

  // The '(' after a callee: only white space and comments lie between them.
  std::uint32_t openParenAfter(std::uint32_t offset) const {
    std::size_t at = offset;
    while (at < text_.size() && text_[at] != '(') {
      std::size_t end = at + 1;
      if (text_.compare(at, 2, "//") == 0) end = text_.find('\n', at);
      else if (text_.compare(at, 2, "/*") == 0) end = text_.find("*/", at + 2) + 2;
      at = end < at ? text_.size() : end;  // npos (+ 2): the text ends in the comment
    }
    return static_cast<std::uint32_t>(at);
  }

  ast::Branch branch(MCLParser::BranchContext* ctx) {
    TextRange r = range(ctx);
    if (ctx->builtinCall()) return branch(ctx->builtinCall(), ctx->quantity, r);
    ast::Branch b;
    b.range = r;
    if (auto* other = ctx->otherCall()) call(other, b.call);
    if (ctx->quantity) b.quantity = expr(ctx->quantity);
    return b;
  }

  ast::Branch branch(MCLParser::BuiltinCallContext* builtin, MCLParser::ExprContext* quantity, TextRange whole) {
    ast::Branch b;
    b.range = whole;
    call(builtin, b.call);
    if (quantity) b.quantity = expr(quantity);
    return b;
  }

  // `callee(arguments)`, of a built-in or of any other callee.
  template <class CallContext>
  void call(CallContext* ctx, ast::Call& out) {
    out.range = range(ctx);
    if (ctx->callee) {
      out.calleeRange = sink_.rangeOf(ctx->callee);
      out.callee = ctx->callee->getText();
    }
    if (auto* args = ctx->arguments()) {
      out.argsRange = range(args);
      arguments(args, out.args, out.callee);
    }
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
    std::uint32_t insertAt = before.back()->range().end;
    extra.push_back(syntaxError(sink_.file,
                                {at.begin, at.begin + static_cast<std::uint32_t>(sink_.rangeOf(next->getStart()).size())},
                                "expected ',' or ')' " + place + ", found " + tokenDisplay(next->getStart()),
                                {{"insert ','", Applicability::Safe, {{{sink_.file, {insertAt, insertAt}}, ","}}}}));
  }

  static std::unique_ptr<ast::Expr> error(TextRange r) { return detail::errorExpr(r); }

  // The flat parse tree of an expression, as the sequence that precedence climbing reads.
  // From child `firstChild` on (an operand's position): the rest of an expression after a '*'.
  std::unique_ptr<ast::Expr> expr(MCLParser::ExprContext* ctx, std::size_t firstChild = 0) {
    if (!ctx || ctx->children.size() <= firstChild) return error(range(ctx));
    std::vector<detail::ExprElement> elements;
    elements.reserve(ctx->children.size());
    bool expectOperand = true;
    for (std::size_t k = firstChild; k < ctx->children.size(); ++k) {
      auto* child = ctx->children[k];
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
    TextRange whole = range(ctx);
    if (firstChild > 0 && !elements.empty()) whole.begin = elements.front().range.begin;
    return detail::climbPrecedence(elements, 0, whole);
  }

  std::unique_ptr<ast::Expr> primary(MCLParser::PrimaryContext* ctx) {
    auto e = std::make_unique<ast::Expr>();
    e->setRange(range(ctx));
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
        e->setNameRange(sink_.rangeOf(first));
        e->name = "parent";
        if (kids.size() == 3 && isTerminal(kids[2])) {
          e->setMemberRange(tokenAfter(tokenAt(2), tokenAt(1)));
          e->member = text(e->memberRange());
        }
        break;
      case MCLParser::LPAREN:
        // Parentheses leave no node; the inner expression keeps its own range.
        if (kids.size() >= 2 && !isTerminal(kids[1])) return expr(static_cast<MCLParser::ExprContext*>(kids[1]));
        e->kind = ast::ExprKind::Error;
        break;
      case MCLParser::NAME:
      case MCLParser::VARIABLE:
        e->setNameRange(sink_.rangeOf(first));
        e->name = first->getText();
        if (kids.size() == 1) {
          e->kind = first->getType() == MCLParser::NAME ? ast::ExprKind::Name : ast::ExprKind::Variable;
        } else if (kids.size() == 3 && isTerminal(kids[1])) {
          e->kind = ast::ExprKind::Anchor;
          e->setMemberRange(tokenAfter(tokenAt(2), tokenAt(1)));
          e->member = text(e->memberRange());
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

}  // namespace

std::unique_ptr<ast::Decl> buildDeclaration(const SyntaxSink& sink, std::string_view text,
                                            MCLParser::DeclarationContext* declaration,
                                            std::vector<Diagnostic>& extra) {
  AstBuilder builder(sink, text);
  auto decl = builder.declaration(declaration);
  for (auto& d : builder.extra) extra.push_back(std::move(d));
  return decl;
}

}  // namespace mcl::parser_detail

#include "ast_building.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>

#include "MCLLexer.h"

namespace mcl::detail {
namespace {

using grammar::MCLLexer;

// Loosest first; `not` sits between `and` and the comparisons, unary minus binds tightest.
int precedence(ast::BinaryOp op) {
  switch (op) {
    case ast::BinaryOp::Or: return 1;
    case ast::BinaryOp::And: return 2;
    case ast::BinaryOp::Less: case ast::BinaryOp::LessEqual: case ast::BinaryOp::Greater:
    case ast::BinaryOp::GreaterEqual: case ast::BinaryOp::Equal: case ast::BinaryOp::NotEqual:
      return 4;
    case ast::BinaryOp::Add: case ast::BinaryOp::Subtract: return 5;
    case ast::BinaryOp::Multiply: case ast::BinaryOp::Divide: case ast::BinaryOp::Modulo: return 6;
  }
  return 6;
}
constexpr int kNotOperand = 4;     // `not` applies to a comparison-level expression
constexpr int kNegateOperand = 7;  // unary minus applies to a primary

std::unique_ptr<ast::Expr> climb(std::vector<ExprElement>& elements, std::size_t first, std::size_t& i, int minPrecedence) {
  std::unique_ptr<ast::Expr> left;
  if (i >= elements.size() || elements[i].kind == ExprElement::Operator) {
    std::uint32_t at = i > first ? elements[i - 1].range.end : 0;
    left = errorExpr({at, at});
  } else if (elements[i].kind == ExprElement::Prefix) {
    const ExprElement& prefix = elements[i++];
    auto e = std::make_unique<ast::Expr>();
    e->kind = ast::ExprKind::Unary;
    e->unaryOp = prefix.unaryOp;
    e->setOpRange(prefix.range);
    auto operand = climb(elements, first, i, prefix.unaryOp == ast::UnaryOp::Not ? kNotOperand : kNegateOperand);
    e->setRange({prefix.range.begin, std::max(prefix.range.end, operand->range().end)});
    e->operands.push_back(std::move(operand));
    left = std::move(e);
  } else {
    ExprElement& operand = elements[i++];
    left = operand.operand ? std::move(operand.operand) : errorExpr(operand.range);
  }
  while (i < elements.size() && elements[i].kind == ExprElement::Operator &&
         precedence(elements[i].binaryOp) >= minPrecedence) {
    const ExprElement& op = elements[i++];
    auto right = climb(elements, first, i, precedence(op.binaryOp) + 1);
    auto e = std::make_unique<ast::Expr>();
    e->kind = ast::ExprKind::Binary;
    e->binaryOp = op.binaryOp;
    e->setOpRange(op.range);
    e->setRange({left->range().begin, std::max(op.range.end, right->range().end)});
    e->operands.reserve(2);
    e->operands.push_back(std::move(left));
    e->operands.push_back(std::move(right));
    left = std::move(e);
  }
  return left;
}

}  // namespace

std::unique_ptr<ast::Expr> errorExpr(TextRange range) {
  auto e = std::make_unique<ast::Expr>();
  e->kind = ast::ExprKind::Error;
  e->setRange(range);
  return e;
}

std::unique_ptr<ast::Expr> climbPrecedence(std::vector<ExprElement>& elements, std::size_t first, TextRange whole) {
  std::unique_ptr<ast::Expr> result;
  // A lone operand needs no climbing (the common case: literals and names as arguments).
  if (elements.size() == first + 1 && elements[first].kind == ExprElement::Operand && elements[first].operand) {
    result = std::move(elements[first].operand);
  } else {
    std::size_t position = first;
    result = climb(elements, first, position, 1);
  }
  elements.erase(elements.begin() + static_cast<std::ptrdiff_t>(first), elements.end());
  return result ? std::move(result) : errorExpr(whole);
}

ast::BinaryOp binaryOpOfToken(std::size_t tokenType) {
  switch (tokenType) {
    case MCLLexer::OR: return ast::BinaryOp::Or;
    case MCLLexer::AND: return ast::BinaryOp::And;
    case MCLLexer::LT: return ast::BinaryOp::Less;
    case MCLLexer::LE: return ast::BinaryOp::LessEqual;
    case MCLLexer::GT: return ast::BinaryOp::Greater;
    case MCLLexer::GE: return ast::BinaryOp::GreaterEqual;
    case MCLLexer::EQ: return ast::BinaryOp::Equal;
    case MCLLexer::NE: return ast::BinaryOp::NotEqual;
    case MCLLexer::PLUS: return ast::BinaryOp::Add;
    case MCLLexer::MINUS: return ast::BinaryOp::Subtract;
    case MCLLexer::STAR: return ast::BinaryOp::Multiply;
    case MCLLexer::SLASH: return ast::BinaryOp::Divide;
    default: return ast::BinaryOp::Modulo;
  }
}

double numberValue(std::string_view text) {
  double value = 0;
  auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc()) value = std::strtod(std::string(text).c_str(), nullptr);
  return value;
}

std::string unquoteString(std::string_view literal) {
  std::string out;
  std::size_t end = literal.size();
  if (end >= 2 && literal.back() == '"') --end;
  for (std::size_t i = 1; i < end; ++i) {
    if (literal[i] == '\\' && i + 1 < end && (literal[i + 1] == '"' || literal[i + 1] == '\\')) ++i;
    out += literal[i];
  }
  return out;
}

}  // namespace mcl::detail

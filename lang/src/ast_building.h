// Pieces of syntax-tree construction shared by the two ways a declaration becomes an AST: the
// direct parser for well-formed declarations (direct_parser.cpp) and the builder that walks an
// ANTLR parse tree (parser.cpp). Sharing them is what keeps the two trees identical.
#pragma once
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mcl/lang/ast.h"

namespace mcl::detail {

// An expression as the grammar reads it, flat: prefix operators, operands and binary operators
// in source order (`expr : (MINUS|NOT)* primary (op (MINUS|NOT)* primary)*`).
struct ExprElement {
  enum Kind { Prefix, Operand, Operator } kind;
  explicit ExprElement(Kind k) : kind(k) {}
  ast::UnaryOp unaryOp = ast::UnaryOp::Negate;
  ast::BinaryOp binaryOp = ast::BinaryOp::Add;
  TextRange range;                       // the token, or the whole primary
  std::unique_ptr<ast::Expr> operand;    // Operand; null when error recovery left nothing
};

// Applies MCL's precedence (spec §4) to the flat sequence `elements[first..]` and removes it
// from `elements` (a parser reuses one vector as a stack for nested expressions); never null.
std::unique_ptr<ast::Expr> climbPrecedence(std::vector<ExprElement>& elements, std::size_t first, TextRange whole);

// A binary operator's token type (grammar::MCLLexer) → operator.
ast::BinaryOp binaryOpOfToken(std::size_t tokenType);

// The value of a NUMBER token's text.
double numberValue(std::string_view text);

// The contents of a STRING token without quotes, `\"` and `\\` unescaped.
std::string unquoteString(std::string_view literal);

std::unique_ptr<ast::Expr> errorExpr(TextRange range);

}  // namespace mcl::detail

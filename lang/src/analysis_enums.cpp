// Enumerated attributes (1.2): `attr enum body_style (sedan, coupe, wagon) = coupe;`. The
// attribute's value is the index of one of its values; an expression compares it with `==` or
// `!=` against a value written bare, which is named in the context of the enum operand.
#include <algorithm>

#include "analysis_internal.h"

namespace mcl::detail {

namespace {

std::uint64_t allValues(std::size_t count) {
  return count >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << count) - 1;
}

std::string valueList(const Symbol& s) { return joinQuoted(s.enumValues); }

}  // namespace

bool hasErrorNode(const ast::Expr& expr) {
  bool error = false;
  walkExpr(expr, [&](const ast::Expr& e) { error = error || e.kind == ast::ExprKind::Error; });
  return error;
}

void Analyzer::validateEnum(FileId file, const ast::AttrDecl& decl, Symbol& s) {
  s.type = ast::AttrType::Enum;
  s.enumValues.clear();
  s.hasRange = false;
  s.min = s.max = s.defaultValue = 0;
  if (isBuiltinSize(decl.name)) {
    report(codes::InvalidAttributeDeclaration, file, decl.typeRange,
           "'" + decl.name + "' is the vehicle's size in metres; it cannot be an enum");
    s.type = ast::AttrType::Float;
    return;
  }
  if (decl.args.empty()) {
    report(codes::InvalidEnumDeclaration, file, decl.argsRange.size() > 0 ? decl.argsRange : decl.nameRange,
           "enum attribute '" + decl.name + "' has no values; list them after the name, e.g. `attr enum " + decl.name +
               " (first, second);`");
    return;
  }
  std::vector<TextRange> valueRanges;
  for (const auto& arg : decl.args) {
    if (!arg || hasErrorNode(*arg)) return;  // the syntax error says enough
    if (arg->kind != ast::ExprKind::Variable) {
      report(codes::InvalidEnumDeclaration, file, arg->range(),
             "the values of enum attribute '" + decl.name + "' are lower-case names; '" + textOf(file, arg->range()) +
                 "' is not one");
      continue;
    }
    const auto earlier = std::find(s.enumValues.begin(), s.enumValues.end(), arg->name);
    if (earlier != s.enumValues.end()) {
      auto& d = report(codes::InvalidEnumDeclaration, file, arg->range(),
                       "value '" + arg->name + "' is listed twice in enum attribute '" + decl.name + "'");
      note(d, file, valueRanges[static_cast<std::size_t>(earlier - s.enumValues.begin())], "first listed here");
      continue;
    }
    s.enumValues.push_back(arg->name);
    valueRanges.push_back(arg->range());
  }
  if (s.enumValues.empty()) return;
  s.hasRange = true;
  s.max = static_cast<double>(s.enumValues.size() - 1);
  if (!decl.assigned) return;  // the default is the first value
  const ast::Expr& given = *decl.assigned;
  if (hasErrorNode(given)) return;
  if (given.kind != ast::ExprKind::Variable) {
    report(codes::InvalidEnumDeclaration, file, given.range(),
           "the default of enum attribute '" + decl.name + "' must be one of its values (" + valueList(s) + ")");
    return;
  }
  const auto at = std::find(s.enumValues.begin(), s.enumValues.end(), given.name);
  if (at != s.enumValues.end()) {
    s.defaultValue = static_cast<double>(at - s.enumValues.begin());
    return;
  }
  auto& d = report(codes::UnknownEnumValue, file, given.nameRange(),
                   "'" + given.name + "' is not a value of enum attribute '" + decl.name + "' (its values: " +
                       valueList(s) + ")");
  suggest(d, given.name, s.enumValues, file, given.nameRange());
}

SymbolId Analyzer::enumAttributeOf(const ast::Expr& operand, const Scope& scope) const {
  if (operand.kind != ast::ExprKind::Variable) return kNoSymbol;
  if (scope.quantified && (operand.name == "index" || operand.name == "count")) return kNoSymbol;
  std::uint32_t parameter = 0;
  if (parameterNamed(scope, operand.name, parameter)) return kNoSymbol;
  const SymbolId id = program_.lookup(SymbolKind::Attribute, operand.name);
  return id != kNoSymbol && program_.symbols[id].type == ast::AttrType::Enum ? id : kNoSymbol;
}

bool Analyzer::checkEnumComparison(ast::Expr& expr, const Scope& scope, Value& result) {
  ast::Expr& left = *expr.operands[0];
  ast::Expr& right = *expr.operands[1];
  // `other` is a value of enum `e` when it is a bare name that is one of its values (the value
  // wins over an attribute of the same name), or a name that is nothing else (a misspelt value).
  auto isValueOf = [&](SymbolId e, const ast::Expr& other) {
    if (e == kNoSymbol || other.kind != ast::ExprKind::Variable) return false;
    const auto& values = program_.symbols[e].enumValues;
    if (std::find(values.begin(), values.end(), other.name) != values.end()) return true;
    std::uint32_t parameter = 0;
    return !parameterNamed(scope, other.name, parameter) && program_.lookup(SymbolKind::Attribute, other.name) == kNoSymbol &&
           !(scope.quantified && (other.name == "index" || other.name == "count"));
  };
  const SymbolId leftEnum = enumAttributeOf(left, scope), rightEnum = enumAttributeOf(right, scope);
  ast::Expr* enumSide = nullptr;
  ast::Expr* valueSide = nullptr;
  if (isValueOf(leftEnum, right)) {
    enumSide = &left;
    valueSide = &right;
  } else if (isValueOf(rightEnum, left)) {
    enumSide = &right;
    valueSide = &left;
  } else {
    return checkUnknownEnumComparison(left, right, scope, result);
  }
  const SymbolId e = enumSide == &left ? leftEnum : rightEnum;
  const Value operand = check(*enumSide, scope);
  const Value value = enumValueOf(*valueSide, e, scope);
  result = Value::ofBool(true, true);
  if (expr.binaryOp != ast::BinaryOp::Equal && expr.binaryOp != ast::BinaryOp::NotEqual) {
    report(codes::TypeMismatch, scope.file, expr.opRange(),
           "'" + std::string(ast::opSpelling(expr.binaryOp)) + "' does not order the values of enum attribute '" +
               program_.symbols[e].name + "'; compare it with == or !=");
    return true;
  }
  if (operand.type != Type::Enum || value.type != Type::Enum) return true;
  const std::uint64_t bit = std::uint64_t{1} << std::min<std::uint32_t>(valueSide->enumValue, 63);
  const bool canBeEqual = (operand.enumValues & bit) != 0;
  const bool canDiffer = (operand.enumValues & ~bit) != 0;
  result = expr.binaryOp == ast::BinaryOp::Equal ? Value::ofBool(canBeEqual, canDiffer) : Value::ofBool(canDiffer, canBeEqual);
  return true;
}

// `rim_styl == steel`: the unknown name is the one mistake (MCL004). The other side, a value of
// some enum attribute and nothing else, is taken as that value rather than a second unknown name.
bool Analyzer::checkUnknownEnumComparison(ast::Expr& left, ast::Expr& right, const Scope& scope, Value& result) {
  auto unknownName = [&](const ast::Expr& x) {
    std::uint32_t parameter = 0;
    return x.kind == ast::ExprKind::Variable && !parameterNamed(scope, x.name, parameter) &&
           program_.lookup(SymbolKind::Attribute, x.name) == kNoSymbol &&
           !(scope.quantified && (x.name == "index" || x.name == "count"));
  };
  auto owningEnum = [&](const ast::Expr& x) {
    if (!unknownName(x)) return kNoSymbol;
    for (SymbolId id = 0; id < program_.symbols.size(); ++id) {
      const Symbol& s = program_.symbols[id];
      if (s.kind == SymbolKind::Attribute && s.type == ast::AttrType::Enum &&
          std::find(s.enumValues.begin(), s.enumValues.end(), x.name) != s.enumValues.end())
        return id;
    }
    return kNoSymbol;
  };
  ast::Expr* unknown = nullptr;
  ast::Expr* value = nullptr;
  SymbolId e = kNoSymbol;
  if (unknownName(left) && (e = owningEnum(right)) != kNoSymbol) {
    unknown = &left;
    value = &right;
  } else if (unknownName(right) && (e = owningEnum(left)) != kNoSymbol) {
    unknown = &right;
    value = &left;
  } else {
    return false;
  }
  check(*unknown, scope);  // MCL004
  enumValueOf(*value, e, scope);
  result = Value::ofBool(true, true);
  return true;
}

Value Analyzer::enumValueOf(ast::Expr& value, SymbolId enumAttribute, const Scope& scope) {
  const Symbol& e = program_.symbols[enumAttribute];
  if (e.enumValues.empty()) return Value::error();  // an enum without values: MCL025 says enough
  const auto at = std::find(e.enumValues.begin(), e.enumValues.end(), value.name);
  if (at == e.enumValues.end()) {
    auto& d = report(codes::UnknownEnumValue, scope.file, value.nameRange(),
                     "'" + value.name + "' is not a value of enum attribute '" + e.name + "' (its values: " +
                         valueList(e) + ")");
    suggest(d, value.name, e.enumValues, scope.file, value.nameRange());
    return Value::error();
  }
  value.role = ast::VariableRole::EnumValue;
  value.symbol = enumAttribute;
  value.enumValue = static_cast<std::uint32_t>(at - e.enumValues.begin());
  Value v{Type::Enum, {}, true, true, true};
  v.enumSymbol = enumAttribute;
  v.enumValues = std::uint64_t{1} << std::min<std::uint32_t>(value.enumValue, 63);
  return v;
}

// The value of a use of an enum attribute: any of its values (attributeValue()).
Value enumAttributeValue(SymbolId id, const Symbol& s, bool unknownRange) {
  Value v{Type::Enum, {}, true, true, !unknownRange};
  v.enumSymbol = id;
  v.enumValues = unknownRange ? ~std::uint64_t{0} : allValues(s.enumValues.size());
  return v;
}

}  // namespace mcl::detail

// Expressions: name resolution, types (number, bool) and interval evaluation over the attributes'
// ranges, in one pass. Intervals over-approximate the values an expression can take, so "always
// true", "can be zero" and "can be negative" are only claimed when they are sound.
#include <algorithm>
#include <cstdio>

#include "analysis_internal.h"

namespace mcl::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// 0 · ∞ counts as 0: the bounds are limits, and a factor that is exactly 0 stays 0.
double times(double a, double b) { return a == 0 || b == 0 ? 0 : a * b; }

Interval hull(std::initializer_list<double> values, bool whole) {
  Interval out{kInf, -kInf, whole};
  for (double v : values) {
    if (std::isnan(v)) return {-kInf, kInf, whole};
    out.lo = std::min(out.lo, v);
    out.hi = std::max(out.hi, v);
  }
  return out;
}

Interval intervalMin(Interval a, Interval b) { return {std::min(a.lo, b.lo), std::min(a.hi, b.hi), a.whole && b.whole}; }
Interval intervalMax(Interval a, Interval b) { return {std::max(a.lo, b.lo), std::max(a.hi, b.hi), a.whole && b.whole}; }

// At most three attribute names with their ranges, to explain a finding about `expr`.
std::string attributeRanges(const ast::Expr& expr, const Program& program) {
  std::vector<SymbolId> seen;
  std::string text;
  walkExpr(expr, [&](const ast::Expr& e) {
    if (e.role != ast::VariableRole::Attribute || e.symbol == kNoSymbol) return;
    if (std::find(seen.begin(), seen.end(), e.symbol) != seen.end() || seen.size() >= 3) return;
    seen.push_back(e.symbol);
    const Symbol& s = program.symbols[e.symbol];
    if (!text.empty()) text += ", ";
    if (s.type == ast::AttrType::Bool)
      text += s.name + " is true or false";
    else if (s.type == ast::AttrType::Enum)
      text += s.name + " is one of " + joinQuoted(s.enumValues);
    else if (s.hasRange)
      text += s.name + " is in [" + formatNumber(s.min) + ", " + formatNumber(s.max) + "]";
    else
      text += s.name + " has no range";
  });
  return text;
}

}  // namespace

std::string formatNumber(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

std::string describeInterval(const Interval& i) {
  if (i.isConstant()) return "exactly " + formatNumber(i.lo);
  if (std::isinf(i.lo) && std::isinf(i.hi)) return "any number";
  if (std::isinf(i.hi)) return "at least " + formatNumber(i.lo);
  if (std::isinf(i.lo)) return "at most " + formatNumber(i.hi);
  return "in [" + formatNumber(i.lo) + ", " + formatNumber(i.hi) + "]";
}

Interval add(Interval a, Interval b) { return hull({a.lo + b.lo, a.hi + b.hi}, a.whole && b.whole); }
Interval subtract(Interval a, Interval b) { return hull({a.lo - b.hi, a.hi - b.lo}, a.whole && b.whole); }
Interval negate(Interval a) { return {-a.hi, -a.lo, a.whole}; }
Interval multiply(Interval a, Interval b) {
  return hull({times(a.lo, b.lo), times(a.lo, b.hi), times(a.hi, b.lo), times(a.hi, b.hi)}, a.whole && b.whole);
}
Interval divide(Interval a, Interval b) {
  Interval out = hull({a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi}, false);
  if (out.isConstant()) out.whole = std::floor(out.lo) == out.lo;
  return out;
}
Interval modulo(Interval a, Interval b) {
  // fmod: |result| < |b|, sign of the dividend.
  if (a.isConstant() && b.isConstant()) return Interval::exact(std::fmod(a.lo, b.lo));
  const double limit = std::max(std::fabs(b.lo), std::fabs(b.hi));
  const bool whole = a.whole && b.whole;
  if (a.lo >= 0) return {0, std::min(a.hi, limit), whole};
  if (a.hi <= 0) return {std::max(a.lo, -limit), 0, whole};
  return {-limit, limit, whole};
}

std::size_t exprDepth(const ast::Expr& root) {
  std::size_t deepest = 0;
  std::vector<std::pair<const ast::Expr*, std::size_t>> stack{{&root, 1}};
  while (!stack.empty()) {
    auto [e, depth] = stack.back();
    stack.pop_back();
    deepest = std::max(deepest, depth);
    for (const auto& child : e->operands)
      if (child) stack.push_back({child.get(), depth + 1});
  }
  return deepest;
}

void Analyzer::addUse(SymbolId symbol, FileId file, TextRange range) {
  if (symbol >= program_.symbols.size() || probing_) return;
  program_.symbols[symbol].uses.push_back({file, range});
  if (recordingUses_) recordingUses_->push_back({symbol, {file, range}});
}

Interval Analyzer::attributeInterval(const Symbol& s) const {
  const bool whole = s.type == ast::AttrType::Int;
  if (s.hasRange) return {s.min, s.max, whole};
  return {-kInf, kInf, whole};
}

Value Analyzer::attributeValue(SymbolId id) const {
  const Symbol& s = program_.symbols[id];
  if (s.type == ast::AttrType::Bool) return Value::ofBool(true, true);
  const bool unknownRange = id < unknownRange_.size() && unknownRange_[id];
  if (s.type == ast::AttrType::Enum) return enumAttributeValue(id, s, unknownRange);
  if (unknownRange) return Value::unknownNumber();
  return Value::ofNumber(attributeInterval(s));
}

Value Analyzer::check(ast::Expr& expr, const Scope& scope) {
  // Checked once at the top of each expression tree; the recursion below is then bounded.
  if (checkDepth_ == 0 && exprDepth(expr) > kMaxExpressionDepth) {
    // The parser's code (a tree too deep for the analysis is a limit of the syntax), not one the
    // resolver reports of its own: hence not through report().
    program_.diagnostics.push_back(makeDiagnostic(codes::SyntaxError, {scope.file, expr.range()},
                                                  "expression nested more than " + std::to_string(kMaxExpressionDepth) +
                                                      " levels deep; split it into smaller parts"));
    return Value::error();
  }
  ++checkDepth_;
  Value value = checkNode(expr, scope);
  --checkDepth_;
  return value;
}

Value Analyzer::checkNode(ast::Expr& expr, const Scope& scope) {
  switch (expr.kind) {
    case ast::ExprKind::Error: return Value::error();
    case ast::ExprKind::Number: return Value::ofNumber(Interval::exact(expr.number));
    case ast::ExprKind::Bool: return Value::ofBool(expr.boolean, !expr.boolean);
    case ast::ExprKind::Variable: return checkVariable(expr, scope);
    case ast::ExprKind::Name: return checkName(expr, scope);
    case ast::ExprKind::Anchor: {
      const SymbolId model = program_.lookup(SymbolKind::Model, expr.name);
      if (model != kNoSymbol) {
        expr.symbol = model;
        addUse(model, scope.file, expr.nameRange());
      }
      report(codes::TypeMismatch, scope.file, expr.range(),
             "'" + expr.name + "." + expr.member +
                 "' is an anchor (a point on a model), not a value; anchors are arguments of snap_container");
      return Value::error();
    }
    case ast::ExprKind::ParentField: {
      // `parent.` with no field yet is a syntax error the parser reported; say nothing more.
      if (expr.member.empty()) return Value::error();
      const auto& fields = parentFields();
      const bool known = std::any_of(fields.begin(), fields.end(), [&](const char* f) { return expr.member == f; });
      if (!known) {
        auto& d = report(codes::UnknownVariable, scope.file, expr.memberRange(),
                         "'parent' has no field '" + expr.member + "' (it has width, height and length)");
        suggest(d, expr.member, {fields.begin(), fields.end()}, scope.file, expr.memberRange());
        return Value::error();
      }
      if (scope.startRule) {
        auto& d = report(codes::ParentWithoutContainer, scope.file, expr.range(),
                         "'parent." + expr.member + "' in start rule '" + std::string(scope.ruleName) +
                             "': the start rule runs in no container; use '" + expr.member +
                             "', the vehicle's size");
        d.fixes.push_back({"use '" + expr.member + "'", Applicability::Unsafe, {{{scope.file, expr.range()}, expr.member}}});
        return Value::error();
      }
      // Container sizes are taken as positive: a zero factor makes an empty container, which
      // renders nothing worth dividing by (docs/language.md).
      return Value::ofNumber({std::numeric_limits<double>::min(), kInf, false});
    }
    case ast::ExprKind::Unary: return checkUnary(expr, scope);
    case ast::ExprKind::Binary: return checkBinary(expr, scope);
    case ast::ExprKind::Call: return checkMathCall(expr, scope);
  }
  return Value::error();
}

SymbolId Analyzer::bindAttribute(ast::Expr& expr, const Scope& scope) {
  const SymbolId id = bindName(SymbolKind::Attribute, expr, scope);
  if (id != kNoSymbol) expr.role = ast::VariableRole::Attribute;
  return id;
}

Value Analyzer::checkVariable(ast::Expr& expr, const Scope& scope) {
  if (scope.quantified && (expr.name == "index" || expr.name == "count")) {
    expr.role = expr.name == "count" ? ast::VariableRole::Count : ast::VariableRole::Index;
    if (!scope.countKnown) return Value::unknownNumber();
    if (expr.name == "count") return Value::ofNumber(scope.count);
    return Value::ofNumber({0, std::max(0.0, scope.count.hi - 1), true});
  }
  // Parameters hide attributes inside their rule (MCL114 says so at the parameter).
  std::uint32_t parameter = 0;
  if (const ast::Parameter* p = parameterNamed(scope, expr.name, parameter)) return checkParameter(expr, scope, *p, parameter);
  if (const SymbolId id = bindAttribute(expr, scope); id != kNoSymbol) return attributeValue(id);
  ++facts_.unknownVariables;
  ++unknownNamesInBody_;
  if (expr.name == "index" || expr.name == "count") {
    report(codes::UnknownVariable, scope.file, expr.nameRange(),
           "'" + expr.name + "' is only defined in the arguments of a quantified call, such as "
           "`container(Slot) * 3`");
    return Value::error();
  }
  auto& d = report(codes::UnknownVariable, scope.file, expr.nameRange(), "unknown variable '" + expr.name + "'");
  if (scope.quantified) {
    auto candidates = namesOfKind(SymbolKind::Attribute);
    candidates.insert(candidates.end(), {"index", "count"});
    suggest(d, expr.name, candidates, scope.file, expr.nameRange());
  } else {
    suggest(d, expr.name, namesOfKind(SymbolKind::Attribute), scope.file, expr.nameRange());
  }
  if (!allModelsLoaded())
    note(d, scope.file, expr.nameRange(),
         "shape keys of models that could not be read are not known; if this is one, load the model");
  return Value::error();
}

Value Analyzer::checkName(ast::Expr& expr, const Scope& scope) {
  // An attribute declared with an upper-case name (MCL018) still resolves, so that its uses do
  // not pile up follow-on errors.
  if (const SymbolId attribute = bindAttribute(expr, scope); attribute != kNoSymbol) return attributeValue(attribute);
  const char* what = nullptr;
  if (findAlignment(expr.name)) {
    what = "an alignment name";
  } else if (SymbolId rule = program_.lookup(SymbolKind::Rule, expr.name); rule != kNoSymbol) {
    expr.symbol = rule;
    addUse(rule, scope.file, expr.nameRange());
    what = "a rule name";
  } else if (SymbolId model = program_.lookup(SymbolKind::Model, expr.name); model != kNoSymbol) {
    expr.symbol = model;
    addUse(model, scope.file, expr.nameRange());
    what = "a model name";
  }
  if (what) {
    report(codes::TypeMismatch, scope.file, expr.range(),
           "'" + expr.name + "' is " + what + ", not a value; a number or bool is needed here");
    return Value::error();
  }
  ++facts_.unknownVariables;
  ++unknownNamesInBody_;
  auto& d = report(codes::UnknownVariable, scope.file, expr.nameRange(),
                   "unknown variable '" + expr.name + "' (variables start with a lower-case letter)");
  suggest(d, expr.name, namesOfKind(SymbolKind::Attribute), scope.file, expr.nameRange());
  return Value::error();
}

Value Analyzer::checkUnary(ast::Expr& expr, const Scope& scope) {
  if (expr.operands.empty() || !expr.operands[0]) return Value::error();
  ast::Expr& operand = *expr.operands[0];
  const Value v = check(operand, scope);
  if (expr.unaryOp == ast::UnaryOp::Negate) {
    if (v.type == Type::Bool || v.type == Type::Enum)
      report(codes::TypeMismatch, scope.file, operand.range(),
             "'-' needs a number, but '" + textOf(scope.file, operand.range()) + "' is " + withArticle(v.type));
    if (v.type != Type::Number) return v.type == Type::Bool ? Value::unknownNumber() : Value::error();
    Value negated = Value::ofNumber(negate(v.number));
    negated.known = v.known;
    return negated;
  }
  if (v.type == Type::Number || v.type == Type::Enum)
    report(codes::TypeMismatch, scope.file, operand.range(),
           "'not' needs a bool, but '" + textOf(scope.file, operand.range()) + "' is " + withArticle(v.type));
  if (v.type != Type::Bool) return v.type == Type::Number ? Value::ofBool(true, true) : Value::error();
  return Value::ofBool(v.canBeFalse, v.canBeTrue);
}

Value Analyzer::checkBinary(ast::Expr& expr, const Scope& scope) {
  if (expr.operands.size() < 2 || !expr.operands[0] || !expr.operands[1]) return Value::error();
  if (expr.binaryOp >= ast::BinaryOp::Less && expr.binaryOp <= ast::BinaryOp::NotEqual) {
    Value compared;
    if (checkEnumComparison(expr, scope, compared)) return compared;
  }
  ast::Expr& left = *expr.operands[0];
  ast::Expr& right = *expr.operands[1];
  const Value a = check(left, scope);
  const Value b = check(right, scope);
  const std::string op = ast::opSpelling(expr.binaryOp);
  auto need = [&](const Value& v, const ast::Expr& operand, Type wanted, const char* why) {
    if (v.type == Type::Error || v.type == wanted) return v.type == wanted;
    report(codes::TypeMismatch, scope.file, operand.range(),
           "'" + op + "' " + why + ", but '" + textOf(scope.file, operand.range()) + "' is " + withArticle(v.type));
    return false;
  };
  // Both operands are numbers (each mismatch reported) whose values are known.
  auto knownNumbers = [&](const char* why) {
    const bool okLeft = need(a, left, Type::Number, why);
    const bool okRight = need(b, right, Type::Number, why);
    return okLeft && okRight && a.known && b.known;
  };
  using Op = ast::BinaryOp;
  switch (expr.binaryOp) {
    case Op::Add:
    case Op::Subtract:
    case Op::Multiply:
    case Op::Divide:
    case Op::Modulo: {
      if (!knownNumbers("is arithmetic on numbers")) return Value::unknownNumber();
      if (expr.binaryOp == Op::Add) return Value::ofNumber(add(a.number, b.number));
      if (expr.binaryOp == Op::Subtract) return Value::ofNumber(subtract(a.number, b.number));
      if (expr.binaryOp == Op::Multiply) return Value::ofNumber(multiply(a.number, b.number));
      if (b.number.containsZero()) {
        const std::string divisor = textOf(scope.file, right.range());
        std::string message = b.number.isConstant()
                                  ? "division by zero: '" + divisor + "' is 0"
                                  : "division by zero possible: '" + divisor + "' can be 0 (it is " +
                                        describeInterval(b.number) + ")";
        const std::string ranges = rangesOf(right, scope);
        if (!ranges.empty() && !b.number.isConstant()) message += "; " + ranges;
        report(codes::PossibleDivisionByZero, scope.file, right.range(), message);
        return Value::unknownNumber();
      }
      return Value::ofNumber(expr.binaryOp == Op::Divide ? divide(a.number, b.number) : modulo(a.number, b.number));
    }
    case Op::Less:
    case Op::LessEqual:
    case Op::Greater:
    case Op::GreaterEqual: {
      if (!knownNumbers("compares numbers")) return Value::ofBool(true, true);
      const Interval& x = a.number;
      const Interval& y = b.number;
      switch (expr.binaryOp) {
        case Op::Less: return Value::ofBool(x.lo < y.hi, x.hi >= y.lo);
        case Op::LessEqual: return Value::ofBool(x.lo <= y.hi, x.hi > y.lo);
        case Op::Greater: return Value::ofBool(x.hi > y.lo, x.lo <= y.hi);
        default: return Value::ofBool(x.hi >= y.lo, x.lo < y.hi);
      }
    }
    case Op::Equal:
    case Op::NotEqual: {
      if (a.type == Type::Error || b.type == Type::Error) return Value::ofBool(true, true);
      bool canBeEqual, canDiffer;
      if (a.type != b.type) {
        report(codes::TypeMismatch, scope.file, expr.opRange(),
               "'" + op + "' compares " + withArticle(a.type) + " with " + withArticle(b.type));
        return Value::ofBool(true, true);
      }
      if (a.type == Type::Enum) {  // two enum attributes: of one enum, each may be any value
        if (a.enumSymbol != b.enumSymbol)
          report(codes::TypeMismatch, scope.file, expr.opRange(),
                 "'" + op + "' compares values of two different enum attributes, '" + program_.symbols[a.enumSymbol].name +
                     "' and '" + program_.symbols[b.enumSymbol].name + "'");
        return Value::ofBool(true, true);
      }
      if (a.type == Type::Number && !(a.known && b.known)) {
        canBeEqual = canDiffer = true;
      } else if (a.type == Type::Number) {
        canBeEqual = a.number.lo <= b.number.hi && b.number.lo <= a.number.hi;
        canDiffer = !(a.number.isConstant() && b.number.isConstant() && a.number.lo == b.number.lo);
      } else {
        canBeEqual = (a.canBeTrue && b.canBeTrue) || (a.canBeFalse && b.canBeFalse);
        canDiffer = (a.canBeTrue && b.canBeFalse) || (a.canBeFalse && b.canBeTrue);
      }
      return expr.binaryOp == Op::Equal ? Value::ofBool(canBeEqual, canDiffer) : Value::ofBool(canDiffer, canBeEqual);
    }
    case Op::And:
    case Op::Or: {
      const bool okLeft = need(a, left, Type::Bool, "needs bools");
      const bool okRight = need(b, right, Type::Bool, "needs bools");
      if (!okLeft || !okRight) return Value::ofBool(true, true);
      if (expr.binaryOp == Op::And) return Value::ofBool(a.canBeTrue && b.canBeTrue, a.canBeFalse || b.canBeFalse);
      return Value::ofBool(a.canBeTrue || b.canBeTrue, a.canBeFalse && b.canBeFalse);
    }
  }
  return Value::error();
}

Value Analyzer::checkMathCall(ast::Expr& expr, const Scope& scope) {
  std::vector<Value> args;
  for (auto& operand : expr.operands) args.push_back(operand ? check(*operand, scope) : Value::error());
  const MathFunction* function = findMathFunction(expr.name);
  if (!function) {
    std::string message = "unknown function '" + expr.name + "'";
    if (isBuiltinCallee(expr.name))
      message = "'" + expr.name + "' is called in a rule body, not inside an expression";
    auto& d = report(codes::UnknownFunction, scope.file, expr.nameRange(), message);
    if (!isBuiltinCallee(expr.name)) {
      std::vector<std::string> names;
      for (const auto& f : mathFunctions()) names.push_back(f.name);
      suggest(d, expr.name, names, scope.file, expr.nameRange());
    }
    return Value::error();
  }
  expr.function = function;
  std::string signature = std::string(function->name) + "(";
  for (std::size_t i = 0; i < function->params.size(); ++i) signature += (i ? ", " : "") + std::string(function->params[i]);
  signature += ")";
  if (args.size() != function->params.size()) {
    report(codes::NoMatchingOverload, scope.file, expr.nameRange(),
           "'" + expr.name + "' takes " + std::to_string(function->params.size()) +
               (function->params.size() == 1 ? " argument" : " arguments") + ", not " + std::to_string(args.size()) +
               ": " + signature);
    return Value::unknownNumber();
  }
  bool numeric = true;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i].type == Type::Number && args[i].known) continue;
    numeric = false;
    if (args[i].type == Type::Bool || args[i].type == Type::Enum)
      report(codes::TypeMismatch, scope.file, expr.operands[i]->range(),
             "argument " + std::to_string(i + 1) + " of " + signature + " must be a number, but '" +
                 textOf(scope.file, expr.operands[i]->range()) + "' is " + withArticle(args[i].type));
  }
  if (!numeric) return Value::unknownNumber();
  auto arg = [&](std::size_t i) { return args[i].number; };
  const std::string name = expr.name;
  if (name == "min") return Value::ofNumber(intervalMin(arg(0), arg(1)));
  if (name == "max") return Value::ofNumber(intervalMax(arg(0), arg(1)));
  if (name == "clamp") return Value::ofNumber(intervalMin(intervalMax(arg(0), arg(1)), arg(2)));
  if (name == "abs") {
    Interval x = arg(0);
    if (x.lo >= 0) return Value::ofNumber(x);
    if (x.hi <= 0) return Value::ofNumber(negate(x));
    return Value::ofNumber({0, std::max(-x.lo, x.hi), x.whole});
  }
  if (name == "floor") return Value::ofNumber({std::floor(arg(0).lo), std::floor(arg(0).hi), true});
  if (name == "ceil") return Value::ofNumber({std::ceil(arg(0).lo), std::ceil(arg(0).hi), true});
  if (name == "round") return Value::ofNumber({std::round(arg(0).lo), std::round(arg(0).hi), true});
  if (name == "sqrt") {
    Interval x = arg(0);
    if (x.hi < 0) return Value::ofNumber({});
    return Value::ofNumber({std::sqrt(std::max(0.0, x.lo)), std::sqrt(x.hi), false});
  }
  if (name == "pow") {
    if (arg(0).isConstant() && arg(1).isConstant()) return Value::ofNumber(Interval::exact(std::pow(arg(0).lo, arg(1).lo)));
    return Value::ofNumber({});
  }
  if (name == "lerp") return Value::ofNumber(add(arg(0), multiply(subtract(arg(1), arg(0)), arg(2))));
  if (name == "rand") return Value::ofNumber({std::min(arg(0).lo, arg(1).lo), std::max(arg(0).hi, arg(1).hi), false});
  return Value::ofNumber({});
}

std::string Analyzer::enumHint(const Value& v, const ast::Expr& expr, const Scope& scope) const {
  if (v.enumSymbol == kNoSymbol || program_.symbols[v.enumSymbol].enumValues.empty()) return "";
  return "; compare it with one of its values, e.g. '" + textOf(scope.file, expr.range()) + " == " +
         program_.symbols[v.enumSymbol].enumValues[0] + "'";
}

std::string Analyzer::rangesOf(const ast::Expr& expr, const Scope& scope) const {
  std::string text = attributeRanges(expr, program_);
  const std::string parameters = parameterRanges(expr, scope);
  if (!text.empty() && !parameters.empty()) text += ", ";
  return text + parameters;
}

std::string Subject::text() const {
  if (phrase) return phrase;
  return "argument " + std::to_string(index + 1) + " (" + std::string(param) + ") of '" + call->callee + "'";
}

Value Analyzer::checkNumber(ast::Expr& expr, const Scope& scope, const Subject& what) {
  Value v = check(expr, scope);
  if (v.type == Type::Bool || v.type == Type::Enum) {
    report(codes::TypeMismatch, scope.file, expr.range(),
           what.text() + " must be a number, but '" + textOf(scope.file, expr.range()) + "' is " + withArticle(v.type) +
               (v.type == Type::Enum ? enumHint(v, expr, scope) : std::string()));
    return Value::error();
  }
  return v;
}

Value Analyzer::checkBool(ast::Expr& expr, const Scope& scope, const char* what) {
  Value v = check(expr, scope);
  if (v.type == Type::Enum) {
    report(codes::TypeMismatch, scope.file, expr.range(),
           std::string(what) + " must be true or false, but '" + textOf(scope.file, expr.range()) + "' is an enum value" +
               enumHint(v, expr, scope));
    return Value::error();
  }
  if (v.type == Type::Number) {
    report(codes::TypeMismatch, scope.file, expr.range(),
           std::string(what) + " must be true or false, but '" + textOf(scope.file, expr.range()) +
               "' is a number; compare it, e.g. '" + textOf(scope.file, expr.range()) + " > 0'");
    return Value::error();
  }
  return v;
}

void Analyzer::checkCondition(ast::Expr& condition, const Scope& scope, Value& value) {
  value = checkBool(condition, scope, "a condition");
  if (value.type != Type::Bool || (value.canBeTrue && value.canBeFalse)) return;
  if (!value.canBeTrue && !value.canBeFalse) return;  // nothing can be said
  const std::string ranges = rangesOf(condition, scope);
  // A parameter's value comes from the calls, not from a range: say so where one is involved.
  const bool fromCalls = !parameterRanges(condition, scope).empty();
  std::string message = "condition '" + textOf(scope.file, condition.range()) + "' is always " +
                        (value.canBeTrue ? "true" : "false") +
                        (fromCalls ? " over the attributes' ranges and the arguments of every call"
                                   : " over the attributes' ranges");
  if (!ranges.empty()) message += " (" + ranges + ")";
  report(codes::ConstantCondition, scope.file, condition.range(), message);
}

void Analyzer::checkQuantity(ast::Expr& quantity, const Scope& scope, Value& value) {
  value = checkNumber(quantity, scope, "a quantifier");
  if (value.type != Type::Number || !value.known) return;
  const Interval& n = value.number;
  if (n.lo >= 0 && n.whole) return;  // the usual case: nothing to say, so no text is made
  const std::string text = textOf(scope.file, quantity.range());
  std::string ranges = rangesOf(quantity, scope);
  ranges = ranges.empty() ? "" : "; " + ranges;
  if (n.hi < 0) {
    report(codes::SuspiciousQuantifier, scope.file, quantity.range(),
           "quantifier '" + text + "' is always negative (" + describeInterval(n) + "), which is a runtime error" + ranges);
    return;
  }
  if (n.lo < 0) {
    report(codes::SuspiciousQuantifier, scope.file, quantity.range(),
           "quantifier '" + text + "' may be negative (it is " + describeInterval(n) + "), which is a runtime error" +
               ranges);
    return;
  }
  if (!n.whole) {
    auto& d = report(codes::SuspiciousQuantifier, scope.file, quantity.range(),
                     "quantifier '" + text + "' is not always a whole number (it is " + describeInterval(n) +
                         "); the call runs floor(n) times" + ranges);
    // floor() is what the generator applies anyway: writing it out changes nothing but clarity.
    d.fixes.push_back({"write floor(" + text + ")", Applicability::Safe,
                       {{{scope.file, {quantity.range().begin, quantity.range().begin}}, "floor("},
                        {{scope.file, {quantity.range().end, quantity.range().end}}, ")"}}});
  }
}

void Analyzer::checkFinishValue(ast::Expr& arg, const Scope& scope, const Subject& what) {
  const Value v = checkNumber(arg, scope, what);
  if (v.type != Type::Number || !v.known) return;
  const Interval& x = v.number;
  if (x.lo >= 0 && x.hi <= 1) return;
  const bool always = x.hi < 0 || x.lo > 1;
  std::string message = what.text() + (always ? " is always outside [0, 1]: '" : " may lie outside [0, 1]: '") +
                        textOf(scope.file, arg.range()) + "' is " + describeInterval(x) +
                        "; the paint uses it clamped to [0, 1]";
  const std::string ranges = rangesOf(arg, scope);
  if (!ranges.empty()) message += "; " + ranges;
  report(codes::FinishOutOfRange, scope.file, arg.range(), message);
}

}  // namespace mcl::detail

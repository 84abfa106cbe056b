// Parametric rules (1.2): the parameter list of a rule, parameters used inside its body, and the
// arguments of every call that names a rule. Parameters are resolved inside their rule only, so
// what a body's resolution adds stays the body's own (analysis_reuse.cpp keeps it per rule).
#include "analysis_internal.h"

namespace mcl::detail {

namespace {

// "model cabin, int doors" for messages and notes.
std::string parameterList(const ast::RuleDecl& rule) {
  std::string out;
  for (const auto& p : rule.params) out += (out.empty() ? "" : ", ") + std::string(ast::paramTypeName(p.type)) + " " + p.name;
  return out;
}

const char* kindOfParameter(ast::ParamType type) {
  switch (type) {
    case ast::ParamType::Model: return "a model";
    case ast::ParamType::Bool: return "a bool";
    default: return "a number";
  }
}

}  // namespace

void Analyzer::checkParameterDeclarations(FileId file, const ast::RuleDecl& rule) {
  for (std::size_t i = 0; i < rule.params.size(); ++i) {
    const ast::Parameter& p = rule.params[i];
    if (p.name.empty()) continue;  // a syntax error
    bool duplicate = false;
    for (std::size_t j = 0; j < i && !duplicate; ++j) {
      if (rule.params[j].name != p.name) continue;
      auto& d = report(codes::DuplicateParameter, file, p.nameRange,
                       "parameter '" + p.name + "' is declared twice in rule '" + rule.name + "'");
      note(d, file, rule.params[j].nameRange, "first declared here");
      duplicate = true;
    }
    if (duplicate) continue;
    const SymbolId attribute = program_.lookup(SymbolKind::Attribute, p.name);
    if (attribute == kNoSymbol) continue;
    const Symbol& a = program_.symbols[attribute];
    auto& d = report(codes::ParameterShadowsAttribute, file, p.nameRange,
                     "parameter '" + p.name + "' of rule '" + rule.name + "' hides attribute '" + p.name +
                         "': inside the rule's body '" + p.name + "' is the parameter");
    if (a.definition.file != kNoFile) note(d, a.definition.file, a.definition.range, "the attribute is declared here");
  }
}

void Analyzer::reportUnusedParameters(FileId file, const ast::RuleDecl& rule) {
  if (unknownNamesInBody_ > 0) return;  // unknown is not absent: the unknown name may be a parameter
  for (std::size_t i = 0; i < rule.params.size() && i < parameterUses_.size(); ++i) {
    const ast::Parameter& p = rule.params[i];
    // `_name` says "unused on purpose", as in many languages.
    if (parameterUses_[i] > 0 || p.name.empty() || p.name[0] == '_') continue;
    bool duplicate = false;
    for (std::size_t j = 0; j < i; ++j) duplicate = duplicate || rule.params[j].name == p.name;
    if (duplicate) continue;  // MCL023 says enough
    auto& d = report(codes::UnusedParameter, file, p.nameRange,
                     "parameter '" + p.name + "' of rule '" + rule.name + "' is never used in its body (name it '_" +
                         p.name + "' if that is intended)");
    // Renaming changes nothing any program means or generates: arguments are passed by
    // position, and the name is visible in this body alone, which does not use it. Not when the
    // new name is taken (MCL023 or MCL114 would follow). Removing the parameter is no fix we
    // offer: other programs that include this file may call the rule (docs/diagnostics.md).
    const std::string unused = "_" + p.name;
    const bool taken = program_.lookup(SymbolKind::Attribute, unused) != kNoSymbol ||
                       std::any_of(rule.params.begin(), rule.params.end(),
                                   [&](const ast::Parameter& q) { return q.name == unused; });
    if (!taken)
      d.fixes.push_back({"rename to '" + unused + "' (unused on purpose)", Applicability::Safe,
                         {{{file, p.nameRange}, unused}}});
  }
}

const ast::Parameter* Analyzer::parameterNamed(const Scope& scope, const std::string& name, std::uint32_t& index) const {
  if (!scope.rule) return nullptr;
  const auto& params = scope.rule->params;
  for (std::size_t i = 0; i < params.size(); ++i)
    if (params[i].name == name) {
      index = static_cast<std::uint32_t>(i);
      return &params[i];
    }
  return nullptr;
}

Value Analyzer::checkParameter(ast::Expr& expr, const Scope& scope, const ast::Parameter& param, std::uint32_t index) {
  expr.role = ast::VariableRole::Parameter;
  expr.parameter = index;
  if (index < parameterUses_.size()) ++parameterUses_[index];
  // A parameter's value is what its callers pass: the hull over every call site when each is
  // known, else unknown, so that no interval check concludes from it (docs/language.md,
  // "Parameters and the checker").
  const ParameterValue* passed = parameterValueOf(scope, index);
  const bool known = passed && passed->state == ParameterValue::State::Known;
  switch (param.type) {
    case ast::ParamType::Bool: return known ? passed->value : Value::ofBool(true, true);
    case ast::ParamType::Model:
      report(codes::TypeMismatch, scope.file, expr.range(),
             "'" + expr.name + "' is a model parameter, not a value; use it in render(" + expr.name + ") or as " +
                 expr.name + ".anchor in snap_container");
      return Value::error();
    default: {
      if (known) return passed->value;
      Value v = Value::unknownNumber();
      v.number.whole = param.type == ast::ParamType::Int;
      return v;
    }
  }
}

bool Analyzer::bindModelParameter(ast::Expr& arg, ast::Call& call, const Scope& scope) {
  std::uint32_t index = 0;
  const ast::Parameter* param = parameterNamed(scope, arg.name, index);
  if (!param) return false;
  arg.parameter = index;
  if (arg.kind == ast::ExprKind::Variable) arg.role = ast::VariableRole::Parameter;
  if (index < parameterUses_.size()) ++parameterUses_[index];
  if (param->type != ast::ParamType::Model) {
    report(codes::TypeMismatch, scope.file, arg.nameRange(),
           "'" + arg.name + "' is " + kindOfParameter(param->type) + " parameter of rule '" + std::string(scope.ruleName) +
               "', not a model");
    return true;
  }
  call.modelParameter = index;
  return true;
}

void Analyzer::checkRuleArguments(ast::Expr& arg, SymbolId rule, const Scope& scope) {
  const Symbol& callee = program_.symbols[rule];
  const auto* decl = callee.decl ? ast::as<ast::RuleDecl>(*callee.decl) : nullptr;
  if (!decl) return;
  const std::size_t given = arg.kind == ast::ExprKind::Call ? arg.operands.size() : 0;
  if (given != decl->params.size()) {
    const std::size_t wanted = decl->params.size();
    std::string message = "rule '" + callee.name + "' takes " + std::to_string(wanted) +
                          (wanted == 1 ? " argument" : " arguments") + ", not " + std::to_string(given);
    if (arg.kind == ast::ExprKind::Name) message += "; write " + callee.name + "(" + parameterList(*decl) + ")";
    auto& d = report(codes::WrongArgumentCount, scope.file, arg.kind == ast::ExprKind::Call ? arg.range() : arg.nameRange(),
                     message);
    const FileId declFile = callee.definition.file;
    note(d, declFile, decl->paramsRange.size() > 0 ? decl->paramsRange : callee.definition.range,
         wanted == 0 ? "'" + callee.name + "' is declared without parameters here"
                     : "'" + callee.name + "' is declared here with (" + parameterList(*decl) + ")");
    // Still resolve the names in the arguments, so that they count as used and can be navigated.
    for (auto& operand : arg.operands)
      if (operand) resolveOperandLoosely(*operand, scope);
    return;
  }
  for (std::size_t i = 0; i < given; ++i)
    if (arg.operands[i]) checkArgumentFor(*arg.operands[i], decl->params[i], i, callee, scope);
}

void Analyzer::checkArgumentFor(ast::Expr& arg, const ast::Parameter& param, std::size_t index, const Symbol& rule,
                                const Scope& scope) {
  if (arg.kind == ast::ExprKind::Error) return;
  if (param.type == ast::ParamType::Model) return checkModelArgument(arg, param, index, rule, scope);
  const std::string which = "argument " + std::to_string(index + 1) + " of '" + rule.name + "' (" +
                            ast::paramTypeName(param.type) + " " + param.name + ")";
  if (arg.kind == ast::ExprKind::Name && program_.lookup(SymbolKind::Attribute, arg.name) == kNoSymbol &&
      program_.lookup(SymbolKind::Model, arg.name) != kNoSymbol) {
    bindName(SymbolKind::Model, arg, scope);
    report(codes::ArgumentTypeMismatch, scope.file, arg.range(),
           which + " must be " + kindOfParameter(param.type) + ", found '" + arg.name + "' (a model)");
    return;
  }
  const Value v = check(arg, scope);
  const bool wantBool = param.type == ast::ParamType::Bool;
  if (v.type == Type::Error || v.type == (wantBool ? Type::Bool : Type::Number)) return;
  report(codes::ArgumentTypeMismatch, scope.file, arg.range(),
         which + " must be " + kindOfParameter(param.type) + ", but '" + textOf(scope.file, arg.range()) + "' is " +
             withArticle(v.type));
}

void Analyzer::checkModelArgument(ast::Expr& arg, const ast::Parameter& param, std::size_t index, const Symbol& rule,
                                  const Scope& scope) {
  const std::string which = "argument " + std::to_string(index + 1) + " of '" + rule.name + "' (model " + param.name + ")";
  if (arg.kind == ast::ExprKind::Variable) {
    std::uint32_t forwarded = 0;
    const ast::Parameter* own = parameterNamed(scope, arg.name, forwarded);
    if (own && own->type == ast::ParamType::Model) {
      arg.role = ast::VariableRole::Parameter;
      arg.parameter = forwarded;
      if (forwarded < parameterUses_.size()) ++parameterUses_[forwarded];
      return;
    }
  }
  if (arg.kind == ast::ExprKind::Name) {
    if (const SymbolId model = bindName(SymbolKind::Model, arg, scope); model != kNoSymbol) {
      // Counted as rendered for MCL102: the rule it is passed to may render it (analysis_internal.h).
      facts_.renders.push_back({currentRuleSymbol_, model, nullptr, scope.file, false, true});
      ++facts_.renderCountOfModel[model];
      return;
    }
    if (program_.lookup(SymbolKind::Rule, arg.name) == kNoSymbol && !findAlignment(arg.name)) {
      // The unknown model may be any model, which the rule may render (MCL102 stays quiet).
      facts_.renders.push_back({currentRuleSymbol_, kNoSymbol, nullptr, scope.file, false, true});
      return reportUnknownName(codes::UnknownModel, SymbolKind::Model, arg, scope, "unknown model '" + arg.name + "'");
    }
  }
  if (arg.kind == ast::ExprKind::Name) {
    report(codes::ArgumentTypeMismatch, scope.file, arg.range(),
           which + " must be a model, found " + describeArgument(arg, scope.file));
    return;
  }
  const Value v = check(arg, scope);
  if (v.type == Type::Error) return;  // reported already
  report(codes::ArgumentTypeMismatch, scope.file, arg.range(),
         which + " must be a model, but '" + textOf(scope.file, arg.range()) + "' is " + withArticle(v.type));
}

}  // namespace mcl::detail

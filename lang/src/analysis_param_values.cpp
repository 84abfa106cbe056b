// What the calls of a rule pass to its number and bool parameters (1.2), so that the interval
// checks (MCL104, MCL107, MCL109, MCL115) and the recursion check (MCL017, through the
// conditions it reads) see a parameter as the hull of its arguments instead of as unknown.
//
// It runs before the bodies are resolved, since their checks read it. Each round evaluates every
// argument of every rule call with the values of the round before (a parameter of the calling
// rule included), joins them per parameter and repeats until nothing changes; a recursion that
// keeps moving a bound is widened (the bound becomes infinite), so the rounds end. The result is
// sound: a call that passes a value that is not known, a call with the wrong number of
// arguments, a parametric start rule or a call that may run any rule (an unknown rule or
// function) leaves the parameter unknown, as does a rule no call reaches and a rule of an
// included file (docs/language.md).
#include "analysis_internal.h"

namespace mcl::detail {

namespace {

using Values = std::vector<std::vector<ParameterValue>>;

// Rounds before a bound that still moves is widened to infinity; then at most a few more rounds
// per parameter, since each bound can be widened once.
constexpr std::size_t kRoundsBeforeWidening = 8;

bool holdsValue(ast::ParamType type) { return type != ast::ParamType::Model; }

void setUnknown(std::vector<ParameterValue>& params) {
  for (auto& p : params) p.state = ParameterValue::State::Unknown;
}

// `into` joined with what `other` holds.
void merge(ParameterValue& into, const ParameterValue& other) {
  using State = ParameterValue::State;
  if (other.state == State::NoCall || into.state == State::Unknown) return;
  if (other.state == State::Unknown || into.state == State::NoCall) {
    into = other;
    return;
  }
  Value& held = into.value;
  const Value& v = other.value;
  held.number = {std::min(held.number.lo, v.number.lo), std::max(held.number.hi, v.number.hi),
                 held.number.whole && v.number.whole};
  held.canBeTrue = held.canBeTrue || v.canBeTrue;
  held.canBeFalse = held.canBeFalse || v.canBeFalse;
}

// Adds `v`, passed to a parameter of `type`, to what `into` holds.
void join(ParameterValue& into, ast::ParamType type, Value v) {
  using State = ParameterValue::State;
  if (into.state == State::Unknown) return;
  const bool wantBool = type == ast::ParamType::Bool;
  if (v.type != (wantBool ? Type::Bool : Type::Number) || !v.known) {
    into.state = State::Unknown;  // an error (MCL022, MCL014, …) or a value nothing is known of
    return;
  }
  if (type == ast::ParamType::Int)  // an int parameter receives the value rounded down
    v.number = {std::floor(v.number.lo), std::floor(v.number.hi), true};
  merge(into, {State::Known, v});
}

// `next`, with every bound that moved since `before` widened to infinity.
void widen(const ParameterValue& before, ParameterValue& next) {
  if (before.state != ParameterValue::State::Known || next.state != ParameterValue::State::Known) return;
  Interval& n = next.value.number;
  const Interval& b = before.value.number;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  n.lo = n.lo < b.lo ? -kInf : b.lo;
  n.hi = n.hi > b.hi ? kInf : b.hi;
}

}  // namespace

// Whether a rule declares parameters or passes arguments to one (1.2): what the argument checks
// of other rules (passes/parameters.cpp) read of a body, which a patch does not track.
bool usesParameters(const ast::RuleDecl& rule) {
  if (!rule.params.empty()) return true;
  for (const auto& item : rule.items)
    for (const ast::Branch* b : {&item.then, item.otherwise ? &*item.otherwise : nullptr})
      if (b)
        for (const auto& arg : b->call.args)
          if (arg && arg->kind == ast::ExprKind::Call && !arg->name.empty() && arg->name[0] >= 'A' && arg->name[0] <= 'Z')
            return true;
  return false;
}

bool declaresValueParameters(const ast::Decl& decl) {
  const auto* rule = ast::as<ast::RuleDecl>(decl);
  return rule && std::any_of(rule->params.begin(), rule->params.end(),
                             [](const ast::Parameter& p) { return p.type != ast::ParamType::Model; });
}

void Analyzer::computeParameterValues() {
  parameterValues_.assign(program_.symbols.size(), {});
  std::size_t valued = 0;  // number and bool parameters
  for (SymbolId id = 0; id < program_.symbols.size(); ++id) {
    const Symbol& s = program_.symbols[id];
    const auto* decl = s.kind == SymbolKind::Rule && s.decl ? ast::as<ast::RuleDecl>(*s.decl) : nullptr;
    if (!decl) continue;
    parameterValues_[id].resize(decl->params.size());
    for (const auto& p : decl->params) valued += holdsValue(p.type);
  }
  anyValueParameter_ = valued > 0;
  if (valued == 0) return;  // a 1.1 program, or models only: nothing to compute
  const std::size_t roundLimit = kRoundsBeforeWidening + 3 * valued + 2;
  for (std::size_t round = 0;; ++round) {
    Values next(parameterValues_.size());
    for (std::size_t id = 0; id < next.size(); ++id) next[id].resize(parameterValues_[id].size());
    // The start rule runs without arguments (MCL009 says so of one with parameters).
    if (facts_.startIsValid && program_.start < next.size()) setUnknown(next[program_.start]);
    // A rule of an included file is a library's: the other programs that include it may pass
    // other values, so what this program passes proves nothing about its body.
    for (SymbolId id = 0; id < next.size(); ++id)
      if (!next[id].empty() && program_.symbols[id].definition.file != 0) setUnknown(next[id]);
    bool callsKnown = true;  // false once a call may run any rule with any arguments
    std::size_t nthRule = 0;  // rule declarations come in declareAll()'s order
    for (FileId file = 0; file < program_.trees.size() && callsKnown; ++file)
      for (const auto& decl : program_.trees[file].decls) {
        if (decl->kind != ast::DeclKind::Rule) continue;
        const SymbolId symbol = ruleSymbols_[nthRule++];
        // A duplicate definition (MCL008) takes no part in the call graph, nor do its calls.
        if (symbol != kNoSymbol && !collectArguments(file, static_cast<const ast::RuleDecl&>(*decl), symbol, next)) {
          callsKnown = false;
          break;
        }
      }
    currentRule_ = nullptr;
    currentRuleSymbol_ = kNoSymbol;
    if (!callsKnown || round >= roundLimit) {  // unknown is not absent; or, never, no fixpoint
      for (auto& params : parameterValues_) setUnknown(params);
      return;
    }
    bool changed = false;
    for (std::size_t id = 0; id < next.size(); ++id)
      for (std::size_t i = 0; i < next[id].size(); ++i) {
        ParameterValue& n = next[id][i];
        const ParameterValue& before = parameterValues_[id][i];
        // Values only grow from round to round: what a round found was passed by some call.
        merge(n, before);
        if (round >= kRoundsBeforeWidening) widen(before, n);
        changed = changed || n != before;
      }
    parameterValues_ = std::move(next);
    if (!changed) break;
  }
  // A parameter no call reaches is unknown: its rule does not run, and nothing is claimed there.
  for (auto& params : parameterValues_)
    for (auto& p : params)
      if (p.state == ParameterValue::State::NoCall) p.state = ParameterValue::State::Unknown;
}

bool Analyzer::collectArguments(FileId file, const ast::RuleDecl& rule, SymbolId ruleSymbol, Values& next) {
  // A rule whose parameters no call has given a value yet is not known to run: its calls wait.
  for (std::size_t i = 0; i < rule.params.size(); ++i)
    if (holdsValue(rule.params[i].type) && parameterValues_[ruleSymbol][i].state == ParameterValue::State::NoCall)
      return true;
  const Scope scope = scopeOfRule(file, rule, ruleSymbol);
  currentRule_ = &rule;
  currentRuleSymbol_ = ruleSymbol;
  for (const auto& item : rule.items)
    for (const ast::Branch* branch : {&item.then, item.otherwise ? &*item.otherwise : nullptr}) {
      if (!branch) continue;
      const ast::Call& call = branch->call;
      // An unknown function may stand for any call of any rule, with any arguments.
      if (!call.callee.empty() && !isBuiltinCallee(call.callee)) return false;
      Scope callScope = scope;
      if (branch->quantity) {
        bool mayBeSkipped = false;
        callScope = quantifiedScope(scope, probe(*branch->quantity, scope), mayBeSkipped);
      }
      for (std::size_t a = 0; a < call.args.size(); ++a) {
        const ast::Expr* arg = call.args[a].get();
        if (!arg || (arg->kind != ast::ExprKind::Call && arg->kind != ast::ExprKind::Name)) continue;
        if (arg->name.empty() || arg->name[0] < 'A' || arg->name[0] > 'Z') continue;  // a maths function
        if (program_.lookup(SymbolKind::Rule, arg->name) != kNoSymbol) {
          collectRuleCall(*arg, callScope, next);
          continue;
        }
        // `Unknwn(1)`, or a rule argument naming no rule (MCL002, MCL005): the call may run any
        // rule (analysis_internal.h).
        const bool ruleSlot = a + 1 == call.args.size() && call.callee != "render" && call.callee != "finish" &&
                              call.callee != "shape";
        if (arg->kind == ast::ExprKind::Call || ruleSlot) return false;
      }
    }
  currentRule_ = nullptr;
  currentRuleSymbol_ = kNoSymbol;
  return true;
}

void Analyzer::collectRuleCall(const ast::Expr& arg, const Scope& scope, Values& next) {
  const SymbolId callee = program_.lookup(SymbolKind::Rule, arg.name);
  const Symbol& symbol = program_.symbols[callee];
  const auto* decl = symbol.decl ? ast::as<ast::RuleDecl>(*symbol.decl) : nullptr;
  if (!decl || decl->params.empty()) return;
  const std::size_t given = arg.kind == ast::ExprKind::Call ? arg.operands.size() : 0;
  if (given != decl->params.size()) return setUnknown(next[callee]);  // MCL021: no value to go by
  for (std::size_t i = 0; i < given; ++i) {
    const ast::Parameter& param = decl->params[i];
    if (!holdsValue(param.type)) continue;
    if (!arg.operands[i]) {
      next[callee][i].state = ParameterValue::State::Unknown;
      continue;
    }
    join(next[callee][i], param.type, probe(*arg.operands[i], scope));
  }
}

Value Analyzer::probe(const ast::Expr& expr, const Scope& scope) {
  // What check() fills into the tree, kept to be put back: the resolution proper comes later.
  struct Resolution {
    ast::Expr* expr;
    ast::VariableRole role;
    SymbolId symbol;
    const MathFunction* function;
    std::uint32_t parameter, enumValue;
  };
  std::vector<Resolution> saved;
  auto& root = const_cast<ast::Expr&>(expr);
  walkExpr(root, [&](const ast::Expr& e) {
    auto& m = const_cast<ast::Expr&>(e);
    saved.push_back({&m, m.role, m.symbol, m.function, m.parameter, m.enumValue});
  });
  const std::size_t diagnostics = program_.diagnostics.size(), unknownVariables = facts_.unknownVariables,
                    unknownNames = unknownNamesInBody_, suggestions = suggestionsMade_;
  const std::vector<std::uint32_t> uses = parameterUses_;
  probing_ = true;
  const Value value = check(root, scope);
  probing_ = false;
  program_.diagnostics.resize(diagnostics);
  facts_.unknownVariables = unknownVariables;
  unknownNamesInBody_ = unknownNames;
  suggestionsMade_ = suggestions;
  parameterUses_ = uses;
  for (const Resolution& r : saved) {
    r.expr->role = r.role;
    r.expr->symbol = r.symbol;
    r.expr->function = r.function;
    r.expr->parameter = r.parameter;
    r.expr->enumValue = r.enumValue;
  }
  return value;
}

const ParameterValue* Analyzer::parameterValueOf(const Scope& scope, std::uint32_t index) const {
  // Only the rule of the symbol: a duplicate definition's parameters are not what calls reach.
  if (!scope.rule || currentRuleSymbol_ >= parameterValues_.size() ||
      program_.symbols[currentRuleSymbol_].decl != scope.rule)
    return nullptr;
  const auto& params = parameterValues_[currentRuleSymbol_];
  return index < params.size() ? &params[index] : nullptr;
}

std::string Analyzer::parameterRanges(const ast::Expr& expr, const Scope& scope) const {
  std::vector<std::uint32_t> seen;
  std::string text;
  walkExpr(expr, [&](const ast::Expr& e) {
    if (e.role != ast::VariableRole::Parameter || !scope.rule || e.parameter >= scope.rule->params.size()) return;
    if (std::find(seen.begin(), seen.end(), e.parameter) != seen.end() || seen.size() >= 3) return;
    const ParameterValue* passed = parameterValueOf(scope, e.parameter);
    if (!passed || passed->state != ParameterValue::State::Known) return;
    seen.push_back(e.parameter);
    const Value& v = passed->value;
    if (!text.empty()) text += ", ";
    text += "parameter " + scope.rule->params[e.parameter].name + " is ";
    if (v.type == Type::Bool) text += v.canBeTrue && v.canBeFalse ? "true or false" : v.canBeTrue ? "always true" : "always false";
    else text += describeInterval(v.number);
    text += " in every call of '" + std::string(scope.ruleName) + "'";
  });
  return text;
}

}  // namespace mcl::detail

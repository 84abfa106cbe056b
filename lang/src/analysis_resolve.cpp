// Rule bodies: every call matched to an overload of the one signature table (builtins.cpp), its
// rule, model, anchor and alignment arguments resolved, its expressions checked.
#include <algorithm>
#include <set>

#include "analysis_internal.h"

namespace mcl::detail {

namespace {

// How an argument looks before it is resolved; overloads are chosen by these shapes.
// RuleCall: `Rule(arguments)` (1.2), a call whose callee is a Name.
enum class Shape { Any, Name, Anchor, Variable, Value, RuleCall };

Shape shapeOf(const ast::Expr& e) {
  switch (e.kind) {
    case ast::ExprKind::Error: return Shape::Any;
    case ast::ExprKind::Name: return Shape::Name;
    case ast::ExprKind::Call: return !e.name.empty() && e.name[0] >= 'A' && e.name[0] <= 'Z' ? Shape::RuleCall : Shape::Value;
    case ast::ExprKind::Anchor: return Shape::Anchor;
    case ast::ExprKind::Variable: return Shape::Variable;
    default: return Shape::Value;
  }
}

const char* article(ValueKind kind) { return kind == ValueKind::Alignment ? "an" : "a"; }

}  // namespace

void Analyzer::resolveRules() {
  program_.callsOf.reserve(program_.symbols.capacity());  // room for rules a patch adds, as the table has
  program_.callsOf.assign(program_.symbols.size(), {});
  facts_.renderCountOfModel.assign(program_.symbols.size(), 0);
  if (memo_) memo_->rules.reserve(ruleSymbols_.size() + ruleSymbols_.size() / 8 + 64);  // room for rules that come
  // The same symbols as before, or renumbered: expect as many uses of each (replayRule adds
  // them one body at a time).
  if (reuseFacts_)
    for (SymbolId was = 0; was < earlier_->symbols.size(); ++was)
      if (const SymbolId is = renumbered_.empty() ? was : renumbered_[was]; is != kNoSymbol)
        program_.symbols[is].uses.reserve(earlier_->symbols[was].uses.size());
  std::size_t nthRule = 0;  // rule declarations come in declareAll()'s order
  for (FileId file = 0; file < program_.trees.size(); ++file) {
    for (auto& decl : program_.trees[file].decls) {
      if (decl->kind != ast::DeclKind::Rule) continue;
      auto& rule = static_cast<ast::RuleDecl&>(*decl);
      // A duplicate definition (MCL008) is still checked for its own errors, outside the graph.
      const SymbolId symbol = ruleSymbols_[nthRule++];
      if (memo_) resolveOrReuse(file, rule, symbol);
      else resolveRuleBody(file, rule, symbol);
    }
  }
}

Scope Analyzer::scopeOfRule(FileId file, const ast::RuleDecl& rule, SymbolId ruleSymbol) const {
  Scope scope;
  scope.file = file;
  scope.startRule = facts_.startIsValid && ruleSymbol == program_.start;
  scope.ruleName = rule.name;
  scope.rule = &rule;
  return scope;
}

Scope Analyzer::quantifiedScope(const Scope& scope, const Value& quantity, bool& mayBeSkipped) {
  Scope callScope = scope;
  callScope.quantified = true;
  callScope.countKnown = quantity.type == Type::Number && quantity.known;
  if (callScope.countKnown) {
    const double lo = std::floor(quantity.number.lo), hi = std::floor(quantity.number.hi);
    // Inside the call at least one copy exists, so count >= 1 there.
    callScope.count = {std::max(1.0, lo), std::max(1.0, hi), true};
    mayBeSkipped = mayBeSkipped || !(lo >= 1);
  } else {
    callScope.count = {1, std::numeric_limits<double>::infinity(), true};
    mayBeSkipped = true;
  }
  return callScope;
}

void Analyzer::resolveRuleBody(FileId file, ast::RuleDecl& rule, SymbolId ruleSymbol) {
  const Scope scope = scopeOfRule(file, rule, ruleSymbol);
  currentRule_ = &rule;
  currentRuleSymbol_ = ruleSymbol;
  parameterUses_.assign(rule.params.size(), 0);
  unknownNamesInBody_ = 0;
  checkParameterDeclarations(file, rule);
  for (auto& item : rule.items) {
    bool mayBeFalse = true, mayBeTrue = true;
    if (item.condition) {
      Value condition;
      checkCondition(*item.condition, scope, condition);
      if (condition.type == Type::Bool) {
        mayBeFalse = condition.canBeFalse;
        mayBeTrue = condition.canBeTrue;
      }
    }
    resolveBranch(item.then, item, scope, ruleSymbol, item.condition ? mayBeFalse : false);
    if (item.otherwise) resolveBranch(*item.otherwise, item, scope, ruleSymbol, mayBeTrue);
  }
  reportUnusedParameters(file, rule);
  currentRule_ = nullptr;
  currentRuleSymbol_ = kNoSymbol;
}

bool Analyzer::resolveBranch(ast::Branch& branch, const ast::Item& item, Scope scope, SymbolId ruleSymbol,
                             bool conditionMaySkip) {
  // A repaired item may have lost the condition or quantifier that stops a recursion.
  bool mayBeSkipped = conditionMaySkip || facts_.overlapsSyntaxError(scope.file, item.range);
  Scope callScope = scope;
  if (branch.quantity) {
    Value quantity;
    checkQuantity(*branch.quantity, scope, quantity);
    callScope = quantifiedScope(scope, quantity, mayBeSkipped);
  }
  resolveCall(branch.call, callScope, ruleSymbol);
  if (ruleSymbol != kNoSymbol) {
    program_.callsOf[ruleSymbol].push_back({&branch.call, &item, ruleSymbol});
    // A call that may run a rule but names no known one may run any (analysis_internal.h).
    const bool runsRule = branch.call.rule != kNoSymbol || (!branch.call.callee.empty() &&
                                                            branch.call.callee != "render" && branch.call.callee != "shape");
    if (runsRule) facts_.edges.push_back({ruleSymbol, branch.call.rule, &branch.call, scope.file, mayBeSkipped});
  }
  return mayBeSkipped;
}

void Analyzer::resolveUnknownFunction(ast::Call& call, const Scope& scope, SymbolId ruleSymbol) {
  std::string message = "unknown function '" + call.callee + "'";
  const SymbolId rule = program_.lookup(SymbolKind::Rule, call.callee);
  if (findMathFunction(call.callee))
    message = "'" + call.callee + "' is a maths function: use it inside an argument, not as an item of a rule";
  else if (rule != kNoSymbol)
    message += "; to run rule '" + call.callee + "' in a child container, write container(" + call.callee + ")";
  auto& d = report(codes::UnknownFunction, scope.file, call.calleeRange, message);
  if (rule != kNoSymbol && call.args.empty()) {
    d.fixes.push_back({"write container(" + call.callee + ")", Applicability::Unsafe,
                       {{{scope.file, call.range}, "container(" + call.callee + ")"}}});
  } else if (!findMathFunction(call.callee) && rule == kNoSymbol) {
    std::vector<std::string> callees;
    for (const auto& o : builtinOverloads())
      if (callees.empty() || callees.back() != o.callee) callees.push_back(o.callee);
    suggest(d, call.callee, callees, scope.file, call.calleeRange);
  }
  resolveLoosely(call, scope);
  // An unknown function may stand for anything; count it as rendering so that MCL110 stays quiet.
  facts_.renders.push_back({ruleSymbol, kNoSymbol, &call, scope.file});
}

bool Analyzer::accepts(ValueKind kind, const ast::Expr& arg) const {
  const Shape shape = shapeOf(arg);
  if (shape == Shape::Any) return true;
  switch (kind) {
    case ValueKind::Number:
      return shape == Shape::Value || shape == Shape::Variable ||
             (shape == Shape::Name && program_.lookup(SymbolKind::Attribute, arg.name) != kNoSymbol);
    case ValueKind::Rule:
      return shape == Shape::Name || shape == Shape::RuleCall ||
             (shape == Shape::Variable && program_.lookup(SymbolKind::Rule, arg.name) != kNoSymbol);
    case ValueKind::Model:
      return shape == Shape::Name || (shape == Shape::Variable && (program_.lookup(SymbolKind::Model, arg.name) != kNoSymbol ||
                                                                    isModelParameter(arg.name)));
    case ValueKind::Anchor: return shape == Shape::Anchor;
    case ValueKind::Alignment:
    case ValueKind::Finish: return shape == Shape::Name;
    case ValueKind::ShapeKey: return shape == Shape::Variable;
    default: return false;
  }
}

std::string Analyzer::describeArgument(const ast::Expr& arg, FileId file) const {
  const std::string found = "'" + textOf(file, arg.range()) + "'";
  switch (shapeOf(arg)) {
    case Shape::Name:
      return found + (findAlignment(arg.name)                                         ? " (an alignment)"
                      : program_.lookup(SymbolKind::Rule, arg.name) != kNoSymbol  ? " (a rule)"
                      : program_.lookup(SymbolKind::Model, arg.name) != kNoSymbol ? " (a model)"
                                                                                  : " (a name)");
    case Shape::Anchor: return found + " (an anchor)";
    case Shape::RuleCall: return found + " (a rule call)";
    case Shape::Variable: return found + " (a variable)";
    default: return found + " (a value)";
  }
}

void Analyzer::resolveAlignmentArg(ast::Expr& arg, ast::Call& call, const Scope& scope, const ast::Expr* (&byAxis)[3]) {
  const AlignmentName* alignment = findAlignment(arg.name);
  if (!alignment) {
    auto& d = report(codes::InvalidAlignment, scope.file, arg.range(),
                     "unknown alignment '" + arg.name + "' (alignments are Left, Right, Bottom, Top, Back, "
                     "Front and Center)");
    std::vector<std::string> names;
    for (const auto& a : alignmentNames()) names.push_back(a.name);
    suggest(d, arg.name, names, scope.file, arg.range());
    return;
  }
  if (alignment->axis < 0) return;  // Center occupies no axis
  const int axis = alignment->axis;
  if (const ast::Expr* first = byAxis[axis]) {
    const char* axisName = axis == 0 ? "x" : axis == 1 ? "y" : "z";
    std::string message = first->name == arg.name
                              ? "alignment '" + arg.name + "' is given twice"
                              : "'" + first->name + "' and '" + arg.name + "' contradict each other: both align the " +
                                    axisName + " axis, and at most one alignment per axis is allowed";
    auto& d = report(codes::InvalidAlignment, scope.file, arg.range(), message);
    note(d, scope.file, first->range(), "'" + first->name + "' aligns the " + axisName + " axis here");
    return;
  }
  byAxis[axis] = &arg;
  call.align[axis] = static_cast<std::int8_t>(alignment->side);
}

void Analyzer::resolveCall(ast::Call& call, const Scope& scope, SymbolId ruleSymbol) {
  if (call.callee.empty()) return;  // what the parser could not read, it reported
  const auto& overloads = overloadsOf(call.callee);
  if (overloads.empty()) return resolveUnknownFunction(call, scope, ruleSymbol);

  // A call that lost text to a syntax error: its arguments may be shifted or missing, so only
  // resolve the names that are there and leave the rest to the syntax error. (A call the parser
  // repaired exactly, such as a missing comma, is checked in full.)
  bool repaired = facts_.overlapsSyntaxError(scope.file, call.range);
  for (const auto& arg : call.args)
    if (!arg) repaired = true;
    else walkExpr(*arg, [&](const ast::Expr& e) { repaired = repaired || e.kind == ast::ExprKind::Error; });
  if (repaired) {
    resolveLoosely(call, scope);
    for (const auto& arg : call.args) {
      if (!arg || arg->symbol == kNoSymbol) continue;
      const Symbol& s = program_.symbols[arg->symbol];
      if (s.kind == SymbolKind::Rule && call.callee != "render") call.rule = arg->symbol;
      if (s.kind == SymbolKind::Model) call.model = arg->symbol;
    }
    if (call.callee == "render") {
      facts_.renders.push_back({ruleSymbol, call.model, &call, scope.file});
      if (call.model != kNoSymbol) ++facts_.renderCountOfModel[call.model];
    }
    return;
  }

  auto listOverloads = [&](Diagnostic& d) {
    for (const auto* o : overloads) note(d, scope.file, call.calleeRange, "candidate: " + o->label());
  };

  // Sizes come in threes: one or two leading numbers (or four and more) is the likeliest mistake
  // in a container call, and naming it beats "argument 1 must be an alignment".
  if (call.callee == "container" || call.callee == "snap_container") {
    auto isSize = [&](const ast::Expr& arg) {
      const Shape shape = shapeOf(arg);
      return shape == Shape::Value ||
             (shape == Shape::Variable && program_.lookup(SymbolKind::Rule, arg.name) == kNoSymbol &&
              program_.lookup(SymbolKind::Model, arg.name) == kNoSymbol);
    };
    std::size_t sizes = 0;
    while (sizes < call.args.size() && call.args[sizes] && isSize(*call.args[sizes])) ++sizes;
    if (sizes != 0 && sizes != 3) {
      const TextRange span{call.args[0]->range().begin, call.args[sizes - 1]->range().end};
      auto& d = report(codes::NoMatchingOverload, scope.file, span,
                       "no overload of '" + call.callee + "' takes these arguments: the sizes come as three numbers " +
                           "(sx, sy, sz), found " + std::to_string(sizes));
      listOverloads(d);
      resolveLoosely(call, scope);
      return;
    }
  }

  const BuiltinOverload* best = nullptr;
  std::size_t bestMismatches = SIZE_MAX;
  for (const auto* o : overloads) {
    if (o->params.size() != call.args.size()) continue;
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < call.args.size(); ++i)
      if (!call.args[i] || !accepts(o->params[i].kind, *call.args[i])) ++mismatches;
    if (mismatches < bestMismatches) {
      best = o;
      bestMismatches = mismatches;
    }
  }
  if (!best) {
    std::set<std::size_t> counts;
    for (const auto* o : overloads) counts.insert(o->params.size());
    std::string takes;
    std::size_t k = 0;
    for (std::size_t c : counts) {
      if (k++) takes += k == counts.size() ? " or " : ", ";
      takes += std::to_string(c);
    }
    auto& d = report(codes::NoMatchingOverload, scope.file, call.calleeRange,
                     "no overload of '" + call.callee + "' takes " + std::to_string(call.args.size()) +
                         (call.args.size() == 1 ? " argument" : " arguments") + " (it takes " + takes + ")");
    listOverloads(d);
    resolveLoosely(call, scope);
    if (call.callee == "render") facts_.renders.push_back({ruleSymbol, kNoSymbol, &call, scope.file});
    return;
  }

  call.overload = best;
  bool reported = false;
  std::vector<bool> done(call.args.size(), false);
  const ast::Expr* byAxis[3] = {nullptr, nullptr, nullptr};  // the alignment given for each axis
  bool firstAlignment = true;
  for (std::size_t i = 0; i < call.args.size(); ++i) {
    if (!call.args[i]) continue;
    ast::Expr& arg = *call.args[i];
    const BuiltinParam& param = best->params[i];
    if (param.kind == ValueKind::Alignment) {
      if (firstAlignment) call.firstAlignArg = static_cast<std::uint8_t>(i);
      firstAlignment = false;
      ++call.alignCount;
    }
    const Subject argument(call, i, param.name);
    if (!accepts(param.kind, arg)) {
      if (!reported) {
        // A lower-case name that is no parameter may have meant one (MCL113 stays quiet).
        if (arg.kind == ast::ExprKind::Variable || arg.kind == ast::ExprKind::Anchor) ++unknownNamesInBody_;
        const std::string found = describeArgument(arg, scope.file);
        auto& d = report(codes::NoMatchingOverload, scope.file, arg.range(),
                         "no overload of '" + call.callee + "' takes these arguments: " + argument.text() + " must be " +
                             article(param.kind) + " " + valueKindName(param.kind) + ", found " + found +
                             (param.kind == ValueKind::Alignment && shapeOf(arg) != Shape::Name
                                  ? "; sizes come as three numbers (sx, sy, sz) before the alignments"
                                  : ""));
        listOverloads(d);
        reported = true;
      }
      continue;
    }
    if (arg.kind == ast::ExprKind::Error) continue;
    done[i] = true;
    switch (param.kind) {
      case ValueKind::Number:
        if (best->function == BuiltinFunction::Finish) checkFinishValue(arg, scope, argument);
        else checkNumber(arg, scope, argument);
        break;
      case ValueKind::Finish: resolveFinishArg(arg, scope); break;
      case ValueKind::Rule:
        call.ruleArg = static_cast<std::uint32_t>(i);
        resolveRuleArg(arg, call, scope);
        break;
      case ValueKind::Model: resolveModelArg(arg, call, scope); break;
      case ValueKind::Anchor: resolveAnchorArg(arg, call, scope); break;
      case ValueKind::ShapeKey: resolveShapeKeyArg(arg, scope); break;
      case ValueKind::Alignment: resolveAlignmentArg(arg, call, scope, byAxis); break;
      default: break;
    }
  }
  if (reported) resolveLoosely(call, scope, &done);
  if (best->function == BuiltinFunction::Render) {
    facts_.renders.push_back({ruleSymbol, call.model, &call, scope.file, call.modelParameter != ast::kNoIndex});
    if (call.model != kNoSymbol) ++facts_.renderCountOfModel[call.model];
  }
  // A snap to an anchor of a model parameter is checked for every model that can reach it.
  if (best->function == BuiltinFunction::SnapContainer && !reported &&
      (call.model != kNoSymbol || call.modelParameter != ast::kNoIndex)) {
    const ast::Expr* anchorArg = nullptr;
    for (std::size_t i = 0; i < call.args.size(); ++i)
      if (best->params[i].kind == ValueKind::Anchor) anchorArg = call.args[i].get();
    facts_.snaps.push_back({ruleSymbol, &call, anchorArg, scope.file});
  }
}

// After an argument mismatch: resolve the names that are known, so that go-to-definition still
// works, and report nothing about the rest, which the MCL005 already covers.
void Analyzer::resolveLoosely(ast::Call& call, const Scope& scope, const std::vector<bool>* done) {
  for (std::size_t i = 0; i < call.args.size(); ++i) {
    if (!call.args[i] || (done && (*done)[i])) continue;
    ast::Expr& arg = *call.args[i];
    if (arg.symbol != kNoSymbol || arg.role != ast::VariableRole::Unresolved) continue;  // resolved already
    resolveOperandLoosely(arg, scope);
  }
}

// An argument that nothing says the kind of (of an unknown rule or function, or of a call with
// the wrong number of arguments). Unknown stands for anything: a model passed may be rendered, a
// parameter passed on is used, and nothing is reported about names that could be meant here.
void Analyzer::resolveOperandLoosely(ast::Expr& arg, const Scope& scope) {
  std::uint32_t parameter = 0;
  switch (arg.kind) {
    case ast::ExprKind::Name:
    case ast::ExprKind::Anchor: {
      if (parameterNamed(scope, arg.name, parameter)) {
        arg.parameter = parameter;
        if (parameter < parameterUses_.size()) ++parameterUses_[parameter];
        break;
      }
      SymbolId id = arg.kind == ast::ExprKind::Name ? program_.lookup(SymbolKind::Rule, arg.name) : kNoSymbol;
      if (id == kNoSymbol) id = program_.lookup(SymbolKind::Model, arg.name);
      if (id != kNoSymbol) {
        arg.symbol = id;
        addUse(id, scope.file, arg.nameRange());
        if (arg.kind == ast::ExprKind::Name && program_.symbols[id].kind == SymbolKind::Model) {
          facts_.renders.push_back({currentRuleSymbol_, id, nullptr, scope.file, false, true});
          ++facts_.renderCountOfModel[id];
        }
      }
      break;
    }
    case ast::ExprKind::Variable:
      if (parameterNamed(scope, arg.name, parameter)) {
        arg.role = ast::VariableRole::Parameter;
        arg.parameter = parameter;
        if (parameter < parameterUses_.size()) ++parameterUses_[parameter];
      } else if (program_.lookup(SymbolKind::Attribute, arg.name) != kNoSymbol) {
        check(arg, scope);
      }
      break;
    case ast::ExprKind::Error: break;
    case ast::ExprKind::Call:
      if (shapeOf(arg) == Shape::RuleCall) {
        bindName(SymbolKind::Rule, arg, scope);
        for (auto& operand : arg.operands)
          if (operand) resolveOperandLoosely(*operand, scope);
        break;
      }
      check(arg, scope);
      break;
    default: check(arg, scope); break;
  }
}

bool Analyzer::isModelParameter(const std::string& name) const {
  if (!currentRule_) return false;
  for (const auto& p : currentRule_->params)
    if (p.name == name) return p.type == ast::ParamType::Model;
  return false;
}

SymbolId Analyzer::bindName(SymbolKind kind, ast::Expr& name, const Scope& scope) {
  const SymbolId id = program_.lookup(kind, name.name);
  if (id != kNoSymbol) {
    name.symbol = id;
    addUse(id, scope.file, name.nameRange());
  }
  return id;
}

void Analyzer::reportUnknownName(Code code, SymbolKind kind, const ast::Expr& name, const Scope& scope,
                                 std::string message) {
  if (kind != SymbolKind::Rule) ++unknownNamesInBody_;
  auto& d = report(code, scope.file, name.nameRange(), std::move(message));
  suggest(d, name.name, namesOfKind(kind), scope.file, name.nameRange());
}

bool Analyzer::resolveRuleArg(ast::Expr& arg, ast::Call& call, const Scope& scope) {
  if (const SymbolId id = bindName(SymbolKind::Rule, arg, scope); id != kNoSymbol) {
    call.rule = id;
    checkRuleArguments(arg, id, scope);
    return true;
  }
  // The arguments of an unknown rule still resolve, so that their names count as used.
  for (auto& operand : arg.operands)
    if (operand) resolveOperandLoosely(*operand, scope);
  std::string message = "unknown rule '" + arg.name + "'";
  if (findAlignment(arg.name))
    message += " ('" + arg.name + "' is an alignment; the last argument of '" + call.callee + "' is the rule to run)";
  else if (program_.lookup(SymbolKind::Model, arg.name) != kNoSymbol)
    message += " ('" + arg.name + "' is a model; '" + call.callee + "' runs a rule, render(" + arg.name + ") draws the model)";
  reportUnknownName(codes::UnknownRule, SymbolKind::Rule, arg, scope, std::move(message));
  return false;
}

bool Analyzer::resolveModelArg(ast::Expr& arg, ast::Call& call, const Scope& scope) {
  if (arg.kind == ast::ExprKind::Variable && bindModelParameter(arg, call, scope)) return true;
  if (const SymbolId id = bindName(SymbolKind::Model, arg, scope); id != kNoSymbol) {
    call.model = id;
    return true;
  }
  std::string message = "unknown model '" + arg.name + "'";
  if (program_.lookup(SymbolKind::Rule, arg.name) != kNoSymbol)
    message += " ('" + arg.name + "' is a rule; declare the part with `model " + arg.name + " \"path\";`)";
  reportUnknownName(codes::UnknownModel, SymbolKind::Model, arg, scope, std::move(message));
  return false;
}

bool Analyzer::resolveAnchorArg(ast::Expr& arg, ast::Call& call, const Scope& scope) {
  call.anchor = arg.member;
  // `cabin.front` on a model parameter: checked where a model is passed (passes/parameters.cpp).
  if (bindModelParameter(arg, call, scope)) return true;
  const SymbolId id = program_.lookup(SymbolKind::Model, arg.name);
  if (id == kNoSymbol) {
    std::string message = "unknown model '" + arg.name + "'";
    if (!arg.name.empty() && !(arg.name[0] >= 'A' && arg.name[0] <= 'Z'))
      message += " (a lower-case name before '.' is a model parameter, and rule '" + std::string(scope.ruleName) +
                 "' has none of that name)";
    if (program_.lookup(SymbolKind::Rule, arg.name) != kNoSymbol)
      message += " ('" + arg.name + "' is a rule; anchors belong to models)";
    ++unknownNamesInBody_;
    auto& d = report(codes::UnknownModel, scope.file, arg.nameRange(), message);
    suggest(d, arg.name, namesOfKind(SymbolKind::Model), scope.file, arg.nameRange());
    // Renaming to a model that lacks the anchor would only trade this error for MCL012.
    for (auto& fix : d.fixes) {
      const Symbol& candidate = program_.symbols[program_.lookup(SymbolKind::Model, fix.edits.at(0).newText)];
      if (candidate.info && candidate.info->status == ModelInfo::Status::Ok && !candidate.info->findAnchor(arg.member))
        fix.applicability = Applicability::Unsafe;
    }
    return false;
  }
  arg.symbol = id;
  call.model = id;
  addUse(id, scope.file, arg.nameRange());
  facts_.anchorUses.push_back({scope.file, arg.memberRange(), id, arg.member});
  checkAnchor(arg, scope, id);
  return true;
}

void Analyzer::resolveFinishArg(const ast::Expr& arg, const Scope& scope) {
  if (findFinishName(arg.name)) return;
  std::string names;
  std::vector<std::string> candidates;
  for (const auto& f : finishNames()) {
    names += (names.empty() ? "" : ", ") + std::string(f.name);
    candidates.push_back(f.name);
  }
  auto& d = report(codes::UnknownFinish, scope.file, arg.range(),
                   "unknown finish '" + arg.name + "' (finishes are " + names +
                       ", or give roughness, metalness and clearcoat as numbers)");
  suggest(d, arg.name, candidates, scope.file, arg.range());
}

void Analyzer::resolveShapeKeyArg(ast::Expr& arg, const Scope& scope) {
  arg.role = ast::VariableRole::ShapeKeyName;
  const SymbolId id = program_.lookup(SymbolKind::Attribute, arg.name);
  if (id != kNoSymbol && program_.symbols[id].origin == AttrOrigin::ShapeKey) {
    arg.symbol = id;
    addUse(id, scope.file, arg.nameRange());
  }
  checkShapeKeyKnown(arg, scope);
}

}  // namespace mcl::detail

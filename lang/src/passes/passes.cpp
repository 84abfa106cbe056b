// The pass table: which pass reports which codes and reads which facts. Every code of the table
// (codes.h) belongs to exactly one owner: a pass below, or the parser, the project layer or the
// engine (ownersOutsideAnalysis); tests/lang/passes_test.cpp holds both to it.
#include "passes/pass.h"

#include <atomic>
#include <mutex>

#include "analysis_internal.h"
#include "mcl/lang/passes.h"

namespace mcl::detail {

std::vector<Code> CodeSet::codes() const {
  std::vector<Code> out;
  for (std::size_t i = 0; i < kCodeCount; ++i)
    if ((bits_ >> i) & 1u) out.push_back(Code(static_cast<CodeId>(i)));
  return out;
}

const Pass& resolverPass() {
  using namespace codes;
  static const Pass resolver{
      "resolve",
      {UnknownRule, UnknownModel, UnknownVariable, NoMatchingOverload, UnknownFunction, ParentWithoutContainer,
       DuplicateDefinition, StartProblem, ModelFileNotFound, ModelFileUnreadable, UnknownAnchor,
       InvalidAttributeDeclaration, TypeMismatch, InvalidAlignment, IncludeProblem, PathOutsideWorkspace, InputLimit,
       ConstantCondition, UnknownShapeKey, SuspiciousQuantifier, PossibleDivisionByZero, WrongArgumentCount,
       ArgumentTypeMismatch, DuplicateParameter, InvalidEnumDeclaration, UnknownEnumValue, UnusedParameter,
       ParameterShadowsAttribute,
       UnknownFinish, FinishOutOfRange},
      0,
      nullptr};
  return resolver;
}

const std::vector<Pass>& checkPasses() {
  using namespace codes;
  static const std::vector<Pass> passes = {
      {"graph", {UnstoppableRecursion, UnreachableRule, SnapToUnrenderedModel, EmptyContainerSubtree},
       kCallGraph | kRenders | kSnaps | kSyntax | kSymbols, runGraphPass},
      {"unused", {UnusedModel, UnusedAttribute}, kRenders | kUsePresence | kSyntax | kSymbols | kModels, runUnusedPass},
      {"models", {ShapeKeyGap}, kCallGraph | kRenders | kSnaps | kModels, runModelsPass},
      // Reads the bodies of rules with parameters, which a patch never edits (analysis_reuse.cpp).
      {"parameters", {UnknownAnchorOfArgument}, kSymbols | kModels, runParametersPass},
      {"naming", {WrongNameCase}, kSymbols | kUses, runNamingPass},
  };
  return passes;
}

const Pass* checkPassOf(const std::string& code) {
  const std::optional<Code> handle = codeNamed(code);
  if (!handle) return nullptr;
  for (const Pass& pass : checkPasses())
    if (pass.codes.has(*handle)) return &pass;
  return nullptr;
}

namespace {
std::atomic<std::size_t> undeclared{0};
std::mutex lastMutex;
std::string last;
}  // namespace

void countUndeclared(const Pass& pass, Code code) {
  ++undeclared;
  std::lock_guard<std::mutex> lock(lastMutex);
  last = std::string(pass.name) + " reported " + code.code() + ", which it does not declare";
}

Diagnostic& PassContext::report(Code code, FileId file, TextRange range, std::string message) {
  if (!pass_.codes.has(code)) countUndeclared(pass_, code);
  program.diagnostics.push_back(makeDiagnostic(code, {file, range}, std::move(message)));
  return program.diagnostics.back();
}

TextRange ruleArgRange(const ast::Call& call, SymbolId rule) {
  for (const auto& arg : call.args)
    if (arg && arg->symbol == rule && (arg->kind == ast::ExprKind::Name || arg->kind == ast::ExprKind::Variable))
      return arg->nameRange();
  return call.calleeRange;
}

}  // namespace mcl::detail

namespace mcl {

std::vector<PassInfo> analysisPasses() {
  std::vector<PassInfo> out{{detail::resolverPass().name, detail::resolverPass().codes.codes()}};
  for (const auto& pass : detail::checkPasses()) out.push_back({pass.name, pass.codes.codes()});
  return out;
}

std::vector<PassInfo> ownersOutsideAnalysis() {
  using namespace codes;
  return {
      // A syntax tree too deep to walk is the parser's kind of error too, found by the resolver.
      {"parser", {SyntaxError}},
      // Suppression comments are judged when the project layer applies them (finalize).
      {"project", {UnusedSuppression, InvalidSuppression}},
      {"engine",
       {InvalidAttributeValue, DepthLimit, ContainerLimit, TriangleLimit, NegativeQuantifier, SnapTargetMissing,
        PartNotLoadable, InvalidNumber, ProgramHasErrors}},
  };
}

std::size_t undeclaredReports() { return detail::undeclared.load(); }

std::string lastUndeclaredReport() {
  std::lock_guard<std::mutex> lock(detail::lastMutex);
  return detail::last;
}

}  // namespace mcl

// reanalyze(): what an analysis takes over from the earlier analysis of the same root. Unchanged
// declarations are moved rather than parsed (reparse); an unchanged rule body is not resolved
// again while nothing it depends on changed: the facts its resolution added (findings, uses,
// calls, graph edges, renders, snaps, anchors) are added again, moved to its new place. An edit
// inside one rule body patches the earlier program instead (tryPatch, at the end).
#include <algorithm>

#include "analysis_internal.h"
#include "passes/pass.h"
#include "mcl/lang/incremental.h"

namespace mcl::detail {
namespace {

// Forgets what analysis filled into a declaration taken over, so that it is resolved afresh.
void clearResolution(ast::Expr& root) {
  std::vector<ast::Expr*> pending{&root};
  while (!pending.empty()) {
    ast::Expr* e = pending.back();
    pending.pop_back();
    e->role = ast::VariableRole::Unresolved;
    e->symbol = kNoSymbol;
    e->function = nullptr;
    e->parameter = e->enumValue = ast::kNoIndex;
    for (auto& child : e->operands)
      if (child) pending.push_back(child.get());
  }
}

void clearResolution(ast::Branch& branch) {
  ast::Call& call = branch.call;
  call.overload = nullptr;
  call.rule = call.model = kNoSymbol;
  call.modelParameter = call.ruleArg = ast::kNoIndex;
  call.anchor.clear();
  call.align[0] = call.align[1] = call.align[2] = 0;
  call.firstAlignArg = call.alignCount = 0;
  for (auto& arg : call.args)
    if (arg) clearResolution(*arg);
  if (branch.quantity) clearResolution(*branch.quantity);
}

void clearResolution(ast::Decl& decl) {
  switch (decl.kind) {
    case ast::DeclKind::Attr:
      for (auto& arg : static_cast<ast::AttrDecl&>(decl).args)
        if (arg) clearResolution(*arg);
      if (auto& assigned = static_cast<ast::AttrDecl&>(decl).assigned) clearResolution(*assigned);
      break;
    case ast::DeclKind::Start: static_cast<ast::StartDecl&>(decl).rule = kNoSymbol; break;
    case ast::DeclKind::Rule:
      for (auto& item : static_cast<ast::RuleDecl&>(decl).items) {
        if (item.condition) clearResolution(*item.condition);
        clearResolution(item.then);
        if (item.otherwise) clearResolution(*item.otherwise);
      }
      break;
    case ast::DeclKind::Model:
    case ast::DeclKind::Include:
      break;
  }
}

void shift(TextRange& range, std::int64_t delta) {
  range.begin = static_cast<std::uint32_t>(range.begin + delta);
  range.end = static_cast<std::uint32_t>(range.end + delta);
}

template <class T>
void append(std::vector<T>& to, const std::vector<T>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

template <class T>
std::vector<T> tail(const std::vector<T>& of, std::size_t from) {
  return std::vector<T>(of.begin() + static_cast<std::ptrdiff_t>(from), of.end());
}

bool inside(const SourceLocation& where, FileId file, const TextRange& rule) {
  return where.file == file && where.range.begin >= rule.begin && where.range.end <= rule.end;
}

bool overlaps(const SourceLocation& where, FileId file, const TextRange& rule) {
  return where.file == file && where.range.end > rule.begin && where.range.begin < rule.end;
}

// Whether every position the facts hold (findings with their notes and fixes, uses, anchors)
// lies inside `rule`: only then can they move with it.
bool factsInside(const RuleFacts& facts, FileId file, const TextRange& rule) {
  for (const auto& d : facts.diagnostics) {
    if (!inside(d.where, file, rule)) return false;
    for (const auto& n : d.notes)
      if (n.where.file != kNoFile && !inside(n.where, file, rule)) return false;
    for (const auto& f : d.fixes)
      for (const auto& e : f.edits)
        if (!inside(e.where, file, rule)) return false;
  }
  for (const auto& use : facts.uses)
    if (!inside(use.second, file, rule)) return false;
  for (const auto& anchor : facts.anchors)
    if (!inside({anchor.file, anchor.range}, file, rule)) return false;
  return true;
}

// What a call of a rule checks against (1.2): the types of its parameters, in order.
bool sameParameterTypes(const Symbol& a, const Symbol& b) {
  if (a.kind != SymbolKind::Rule) return true;
  const auto* x = a.decl ? ast::as<ast::RuleDecl>(*a.decl) : nullptr;
  const auto* y = b.decl ? ast::as<ast::RuleDecl>(*b.decl) : nullptr;
  if (!x || !y) return x == y;
  return std::equal(x->params.begin(), x->params.end(), y->params.begin(), y->params.end(),
                    [](const ast::Parameter& p, const ast::Parameter& q) { return p.type == q.type; });
}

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

}  // namespace

ParseResult Analyzer::parseReusing(FileId id, const SourceFile& source, const ParseOptions& options) {
  const std::optional<FileId> before = earlier_->findFile(source.path);
  if (!before || *before >= earlier_->memo->chunks.size() || *before >= earlier_->trees.size())
    return parse(id, source.text, options);
  ParseResult parsed = reparse(id, source.text,
                               {earlier_->file(*before).text, &earlier_->trees[*before], &earlier_->memo->chunks[*before]},
                               options);
  // The one declaration parsed afresh, if every other one was taken over (tryPatch's case).
  onlyFreshDecl_ = nullptr;
  if (id == 0 && parsed.reused.size() + 1 == parsed.tree.decls.size() && earlier_->trees[*before].decls.size() == 1) {
    std::size_t r = 0;
    for (auto& decl : parsed.tree.decls) {
      if (r < parsed.reused.size() && parsed.reused[r].decl == decl.get()) ++r;
      else onlyFreshDecl_ = decl.get();
    }
  }
  for (const auto& reused : parsed.reused) {
    // A rule body in the same file may keep its resolution (resolveOrReuse decides); everything
    // else is resolved again.
    RuleFacts* facts = reused.decl->kind == ast::DeclKind::Rule && *before == id
                           ? earlier_->memo->factsOf(static_cast<const ast::RuleDecl&>(*reused.decl))
                           : nullptr;
    if (facts) facts->takenOver = true;
    else if (id == 0) staleResolutions_.push_back(reused.decl);  // tryPatch() may keep it
    else clearResolution(*reused.decl);
  }
  return parsed;
}

bool Analyzer::sameDependencies() {
  // Compared field by field with the program taken over: cheaper than a fingerprint of each.
  const Program& before = *earlier_;
  const AnalysisMemo& memo = *before.memo;
  if (memo.startIsValid != facts_.startIsValid || memo.allModelsLoaded != facts_.allModelsLoaded ||
      memo.models != options_.models || before.start != program_.start ||
      before.files.size() != program_.files.size() || before.symbols.size() != program_.symbols.size())
    return false;
  for (std::size_t f = 0; f < program_.files.size(); ++f)
    if (before.files[f]->path != program_.files[f]->path) return false;
  changedValues_.clear();
  for (std::size_t i = 0; i < program_.symbols.size(); ++i) {
    const Symbol& a = before.symbols[i];
    const Symbol& b = program_.symbols[i];
    // Part metadata by identity: a provider hands out a new description when a part changes.
    if (a.kind != b.kind || a.definition.file != b.definition.file || a.origin != b.origin || a.info != b.info ||
        a.name != b.name || a.resolvedPath != b.resolvedPath || !sameParameterTypes(a, b))
      return false;
    // What a use of an attribute reads (attributeInterval, its type): only its users depend on it.
    auto unknownRange = [](const std::vector<bool>& flags, std::size_t id) { return id < flags.size() && flags[id]; };
    if (a.type != b.type || a.hasRange != b.hasRange || a.min != b.min || a.max != b.max ||
        a.defaultValue != b.defaultValue || a.enumValues != b.enumValues ||
        unknownRange(memo.unknownRange, i) != unknownRange(unknownRange_, i)) {
      changedValues_.resize(program_.symbols.size());
      changedValues_[i] = true;
    }
  }
  return true;
}

bool Analyzer::replayRule(FileId file, ast::RuleDecl& rule, SymbolId ruleSymbol, RuleFacts* earlier) {
  if (!reuseFacts_ || !earlier || !earlier->reusable || earlier->symbol != ruleSymbol) return false;
  RuleFacts& facts = *earlier;
  if (facts_.overlapsSyntaxError(file, rule.range) || suggestionsMade_ + facts.suggestions >= suggestionLimit()) return false;
  if (!changedValues_.empty())
    for (const auto& use : facts.uses)
      if (changedValues_[use.first]) return false;

  if (const std::int64_t delta = std::int64_t{rule.range.begin} - facts.recordedAt) {
    for (auto& d : facts.diagnostics) {
      shift(d.where.range, delta);
      for (auto& n : d.notes)
        if (n.where.file != kNoFile) shift(n.where.range, delta);
      for (auto& f : d.fixes)
        for (auto& e : f.edits) shift(e.where.range, delta);
    }
    for (auto& use : facts.uses) shift(use.second.range, delta);
    for (auto& anchor : facts.anchors) shift(anchor.range, delta);
  }
  append(program_.diagnostics, facts.diagnostics);
  for (const auto& use : facts.uses) program_.symbols[use.first].uses.push_back(use.second);
  if (ruleSymbol != kNoSymbol) append(program_.callsOf[ruleSymbol], facts.calls);
  append(facts_.edges, facts.edges);
  append(facts_.renders, facts.renders);
  for (const auto& render : facts.renders)
    if (render.model != kNoSymbol) ++facts_.renderCountOfModel[render.model];
  append(facts_.snaps, facts.snaps);
  append(facts_.anchorUses, facts.anchors);
  suggestionsMade_ += facts.suggestions;
  facts_.unknownVariables += facts.unknownVariables;
  facts.takenOver = false;
  facts.recordedAt = rule.range.begin;
  memo_->keep(rule, std::move(facts));
  ++memo_->rulesTakenOver;
  return true;
}

void Analyzer::resolveOrReuse(FileId file, ast::RuleDecl& rule, SymbolId ruleSymbol) {
  RuleFacts* earlier = nullptr;
  if (earlier_)
    if (RuleFacts* facts = earlier_->memo->factsOf(rule); facts && facts->takenOver) earlier = facts;
  if (replayRule(file, rule, ruleSymbol, earlier)) return;
  if (earlier) clearResolution(rule);  // taken over, but its resolution may no longer hold

  const std::size_t diagnostics = program_.diagnostics.size(), edges = facts_.edges.size(), renders = facts_.renders.size(),
                    snaps = facts_.snaps.size(), anchors = facts_.anchorUses.size(), suggestions = suggestionsMade_,
                    unknownVariables = facts_.unknownVariables;
  const std::size_t calls = ruleSymbol != kNoSymbol ? program_.callsOf[ruleSymbol].size() : 0;
  RuleFacts facts;
  recordingUses_ = &facts.uses;
  resolveRuleBody(file, rule, ruleSymbol);
  recordingUses_ = nullptr;

  facts.diagnostics = tail(program_.diagnostics, diagnostics);
  if (ruleSymbol != kNoSymbol) facts.calls = tail(program_.callsOf[ruleSymbol], calls);
  facts.edges = tail(facts_.edges, edges);
  facts.renders = tail(facts_.renders, renders);
  facts.snaps = tail(facts_.snaps, snaps);
  facts.anchors = tail(facts_.anchorUses, anchors);
  facts.suggestions = suggestionsMade_ - suggestions;
  facts.unknownVariables = facts_.unknownVariables - unknownVariables;
  // Facts can be moved with the rule only when everything they point at moves with it.
  facts.local = factsInside(facts, file, rule.range);
  facts.reusable = facts.local && !facts_.overlapsSyntaxError(file, rule.range) && suggestionsMade_ < suggestionLimit();
  facts.recordedAt = rule.range.begin;
  facts.symbol = ruleSymbol;
  memo_->keep(rule, std::move(facts));
}

void Analyzer::forgetStaleResolutions() {
  for (ast::Decl* decl : staleResolutions_) clearResolution(*decl);
  staleResolutions_.clear();
}

bool Analyzer::patchable() const {
  if (program_.files.size() != 1 || program_.diagnostics.size() >= options_.maxDiagnosticsPerFile ||
      suggestionsMade_ >= suggestionLimit())
    return false;
  // An include that could not be read would be tried again by a full analysis.
  for (const auto& decl : program_.trees[0].decls)
    if (decl->kind == ast::DeclKind::Include) return false;
  return true;
}

namespace {

// The kinds of fact (passes/pass.h) in which two resolutions of a rule body differ, as far as the
// body's edges, renders, snaps, calls and unknown variables tell. (Uses: tryPatch.)
unsigned changedFacts(const RuleFacts& before, const RuleFacts& after) {
  auto sameEdges = [](const CallEdge& a, const CallEdge& b) { return a.to == b.to && a.mayBeSkipped == b.mayBeSkipped; };
  auto sameRenders = [](const RenderSite& a, const RenderSite& b) { return a.model == b.model; };
  auto sameSnaps = [](const SnapSite& a, const SnapSite& b) {
    return a.call->model == b.call->model && a.call->rule == b.call->rule && (a.anchorArg == nullptr) == (b.anchorArg == nullptr) &&
           (!a.anchorArg || a.anchorArg->member == b.anchorArg->member);
  };
  auto sameCalls = [](const CallSite& a, const CallSite& b) {
    return a.call->rule == b.call->rule && a.call->model == b.call->model && a.call->overload == b.call->overload;
  };
  auto same = [](const auto& a, const auto& b, auto equal) { return std::equal(a.begin(), a.end(), b.begin(), b.end(), equal); };
  unsigned changed = 0;
  // An unknown variable keeps every attribute from being "never used" (MCL103).
  if ((before.unknownVariables > 0) != (after.unknownVariables > 0)) changed |= kUsePresence;
  if (!same(before.edges, after.edges, sameEdges) || !same(before.calls, after.calls, sameCalls)) changed |= kCallGraph;
  if (!same(before.renders, after.renders, sameRenders)) changed |= kRenders;
  if (!same(before.snaps, after.snaps, sameSnaps)) changed |= kSnaps;
  return changed;
}

}  // namespace

// What tryPatch() works with, from the checks to the commit.
struct Analyzer::Patch {
  Patch(Program& earlier, AnalysisMemo& memo) : before(earlier), old(memo) {}
  Program& before;
  AnalysisMemo& old;
  ast::RuleDecl* fresh = nullptr;     // the rule as parsed now
  ast::RuleDecl* replaced = nullptr;  // the rule it replaces, in the earlier program
  RuleFacts* oldFacts = nullptr;
  SymbolId rule = kNoSymbol;
  TextRange was, now;       // the rule's range before and after the edit
  std::int64_t delta = 0;   // how far everything after the rule moves
  bool syntaxErrors = false;  // before or after, in the rule
  std::size_t findingsInside = 0;  // the earlier findings of the body (replaced)
  std::vector<bool> rerun;         // by check pass: runs again after the patch
  bool anyRerun = false;
  std::vector<Diagnostic> parseFindings;
  std::vector<CallSite> oldCalls;
  RuleFacts facts;                      // of the new body
  std::vector<std::uint32_t> newUses;   // by symbol: uses the new body added
};

bool Analyzer::tryPatch() {
  Patch p(*earlier_, *earlier_->memo);
  if (!patchApplies(p)) return false;
  resolvePatchedRule(p);
  if (suggestionsMade_ >= suggestionLimit() || !factsInside(p.facts, 0, p.now)) {
    undoPatch(p);
    return false;
  }
  commitPatchedFindings(p);
  commitPatchedPositions(p);
  commitPatchedMemo(p);
  return true;
}

bool Analyzer::patchApplies(Patch& p) {
  Program& before = p.before;
  AnalysisMemo& old = p.old;
  if (!old.patchable || !onlyFreshDecl_ || onlyFreshDecl_->kind != ast::DeclKind::Rule ||
      before.files.size() != 1 || before.trees.size() != 1 || before.trees[0].decls.size() != 1 ||
      before.trees[0].decls[0]->kind != ast::DeclKind::Rule || old.models != options_.models ||
      old.maxDiagnosticsPerFile != options_.maxDiagnosticsPerFile || old.paths.confine != options_.paths.confine ||
      old.paths.allowedRoots != options_.paths.allowedRoots || before.files[0]->path != program_.files[0]->path)
    return false;
  p.fresh = static_cast<ast::RuleDecl*>(onlyFreshDecl_);
  p.replaced = static_cast<ast::RuleDecl*>(before.trees[0].decls[0].get());
  p.oldFacts = old.factsOf(*p.replaced);
  p.rule = before.lookup(SymbolKind::Rule, p.replaced->name);
  if (!p.oldFacts || !p.oldFacts->local || p.fresh->name != p.replaced->name || p.rule == kNoSymbol ||
      before.symbols[p.rule].decl != p.replaced || usesParameters(*p.fresh) || usesParameters(*p.replaced))
    return false;
  // The edit lies inside the rule, or in the space or comments before it in its chunk (the whole
  // rule moved): before it nothing moved, after it everything by `delta`.
  const TextRange was = p.was = p.replaced->range, now = p.now = p.fresh->range;
  p.delta = std::int64_t(program_.files[0]->text.size()) - std::int64_t(before.files[0]->text.size());
  const std::int64_t ruleMoved = std::int64_t(now.begin) - std::int64_t(was.begin);
  TextRange nameNow = p.replaced->nameRange;
  if (ruleMoved != 0) shift(nameNow, p.delta);
  if ((ruleMoved != 0 && ruleMoved != p.delta) || std::int64_t(now.end) != std::int64_t(was.end) + p.delta ||
      p.fresh->nameRange != nameNow)
    return false;
  // Part metadata must be the very descriptions the earlier analysis used, of the same files: a
  // path without an extension names another file once a part of another format appears.
  for (const Symbol& s : before.symbols) {
    if (s.kind != SymbolKind::Model || s.resolvedPath.empty() || !options_.models) continue;
    if (options_.models->describe(s.resolvedPath) != s.info) return false;
    const auto* decl = static_cast<const ast::ModelDecl*>(s.decl);
    const std::string& written = decl->path;
    if (written.substr(written.rfind('/') + 1).find('.') == std::string::npos &&
        options_.models->locate(s.resolvedPath.substr(0, s.resolvedPath.rfind('.'))) != s.resolvedPath)
      return false;
  }
  // Findings in the rule must be its body's own (they are replaced); no other may point into it.
  // Syntax errors (MCL001, with their notes) may lie only in the edited rule, before and after:
  // they change what the passes read (a broken rule may render anything, names in its text
  // count as used), so those run again.
  p.syntaxErrors = !program_.diagnostics.empty();
  auto insideWith = [](const Diagnostic& d, const TextRange& range) {
    if (!inside(d.where, 0, range)) return false;
    for (const auto& n : d.notes)
      if (n.where.file != kNoFile && !inside(n.where, 0, range)) return false;
    return true;
  };
  for (const Diagnostic& d : program_.diagnostics)
    if (!insideWith(d, now)) return false;
  for (const Diagnostic& d : before.diagnostics)
    if (hasCode(d, codes::SyntaxError)) {
      if (!insideWith(d, was)) return false;
      p.syntaxErrors = true;
    }
  auto pointsInto = [&](const Diagnostic& d) {
    if (overlaps(d.where, 0, was) || inside(d.where, 0, was)) return true;
    for (const auto& n : d.notes)
      if (overlaps(n.where, 0, was)) return true;
    for (const auto& f : d.fixes)
      for (const auto& e : f.edits)
        if (overlaps(e.where, 0, was)) return true;
    return false;
  };
  // A check pass whose finding points into the rule runs again (the finding may have moved with
  // the edit); so does one that reads a kind of fact the new body changed (resolvePatchedRule).
  const std::vector<Pass>& passes = checkPasses();
  p.rerun.assign(passes.size(), false);
  for (const Diagnostic& d : before.diagnostics) {
    if (const Pass* pass = checkPassOf(d.code)) {
      if (pointsInto(d)) p.rerun[static_cast<std::size_t>(pass - passes.data())] = true;
      continue;
    }
    const bool own = inside(d.where, 0, was);
    p.findingsInside += own && !hasCode(d, codes::SyntaxError);  // syntax errors are the parser's, not the body's
    if (!own && pointsInto(d)) return false;
  }
  return p.findingsInside == p.oldFacts->diagnostics.size();
}

void Analyzer::resolvePatchedRule(Patch& p) {
  // Resolve the new body against the earlier symbol table, recording what it adds.
  Program& before = p.before;
  AnalysisMemo& old = p.old;
  program_.symbols = std::move(before.symbols);
  for (int k = 0; k < 3; ++k) program_.symbolsByName[k] = std::move(before.symbolsByName[k]);
  program_.callsOf = std::move(before.callsOf);
  program_.start = before.start;
  facts_.startIsValid = old.startIsValid;
  facts_.allModelsLoaded = old.allModelsLoaded;
  unknownRange_ = old.unknownRange;
  suggestionsMade_ = old.suggestions - p.oldFacts->suggestions;
  facts_.renderCountOfModel.assign(program_.symbols.size(), 0);
  for (const Symbol& s : program_.symbols)
    if (s.kind == SymbolKind::Model && s.info && s.info->status == ModelInfo::Status::Ok)
      facts_.knownShapeKeys.insert(s.info->shapeKeys.begin(), s.info->shapeKeys.end());
  p.oldCalls = std::move(program_.callsOf[p.rule]);
  program_.callsOf[p.rule].clear();
  p.parseFindings = std::move(program_.diagnostics);
  program_.diagnostics.clear();
  collectBrokenDeclarations();
  RuleFacts& facts = p.facts;
  recordingUses_ = &facts.uses;
  resolveRuleBody(0, *p.fresh, p.rule);
  recordingUses_ = nullptr;
  facts.diagnostics = std::move(program_.diagnostics);
  program_.diagnostics.clear();
  facts.calls = program_.callsOf[p.rule];
  facts.edges = std::move(facts_.edges);
  facts.renders = std::move(facts_.renders);
  facts.snaps = std::move(facts_.snaps);
  facts.anchors = std::move(facts_.anchorUses);
  facts.suggestions = suggestionsMade_ - (old.suggestions - p.oldFacts->suggestions);
  facts.unknownVariables = facts_.unknownVariables;

  // What changed, by kind of fact; each pass that reads one of them runs again after the patch,
  // the others keep their findings (moved with the text).
  unsigned changed = changedFacts(*p.oldFacts, facts);
  if (p.syntaxErrors) changed |= kSyntax;  // a broken rule may render anything, names in its text count as used
  std::vector<std::int32_t> useChange(program_.symbols.size(), 0);
  for (const auto& use : p.oldFacts->uses) --useChange[use.first];
  for (const auto& use : facts.uses) ++useChange[use.first];
  p.newUses.assign(program_.symbols.size(), 0);
  for (const auto& use : facts.uses) ++p.newUses[use.first];
  for (SymbolId id = 0; id < program_.symbols.size(); ++id) {
    if (useChange[id] == 0) continue;
    changed |= kUses;
    const std::int64_t usesBefore = std::int64_t(program_.symbols[id].uses.size()) - p.newUses[id];
    if ((usesBefore > 0) != (usesBefore + useChange[id] > 0)) changed |= kUsePresence;
  }
  const std::vector<Pass>& passes = checkPasses();
  for (std::size_t i = 0; i < passes.size(); ++i) {
    p.rerun[i] = p.rerun[i] || (passes[i].reads & changed) != 0;
    p.anyRerun = p.anyRerun || p.rerun[i];
  }
}

void Analyzer::undoPatch(Patch& p) {
  // The earlier program gets its tables back as they were; the full analysis follows.
  Program& before = p.before;
  program_.diagnostics = std::move(p.parseFindings);
  facts_.brokenDeclarations.clear();
  for (auto it = p.facts.uses.rbegin(); it != p.facts.uses.rend(); ++it) program_.symbols[it->first].uses.pop_back();
  program_.callsOf[p.rule] = std::move(p.oldCalls);
  before.symbols = std::move(program_.symbols);
  for (int k = 0; k < 3; ++k) before.symbolsByName[k] = std::move(program_.symbolsByName[k]);
  before.callsOf = std::move(program_.callsOf);
  program_.symbols.clear();
  program_.callsOf.clear();
  for (int k = 0; k < 3; ++k) {
    program_.symbolsByName[k].clear();
    namesByKind_[k].clear();
    namesByKindReady_[k] = false;
  }
  program_.start = kNoSymbol;
  unknownRange_.clear();
  suggestionsMade_ = 0;
  std::vector<std::vector<TextRange>> syntaxErrors = std::move(facts_.syntaxErrors);  // the parse's, kept
  facts_ = Facts();
  facts_.syntaxErrors = std::move(syntaxErrors);
  clearResolution(*p.fresh);
}

void Analyzer::commitPatchedFindings(Patch& p) {
  // Everything after the rule moves by `delta`; the rule's own findings and those of the passes
  // that run again are dropped.
  const std::vector<Pass>& passes = checkPasses();
  std::vector<Diagnostic> diagnostics;
  diagnostics.reserve(p.before.diagnostics.size() - p.findingsInside + p.facts.diagnostics.size());
  for (Diagnostic& d : p.before.diagnostics) {
    const Pass* pass = checkPassOf(d.code);
    if (pass ? p.rerun[static_cast<std::size_t>(pass - passes.data())] : inside(d.where, 0, p.was)) continue;
    moveAfter(p, d.where);
    for (auto& n : d.notes) moveAfter(p, n.where);
    for (auto& f : d.fixes)
      for (auto& e : f.edits) moveAfter(p, e.where);
    diagnostics.push_back(std::move(d));
  }
  for (Diagnostic& d : p.parseFindings) diagnostics.push_back(std::move(d));
  for (const Diagnostic& d : p.facts.diagnostics) diagnostics.push_back(d);
  program_.diagnostics = std::move(diagnostics);
}

void Analyzer::moveAfter(const Patch& p, SourceLocation& at) {
  if (at.file == 0 && at.range.begin >= p.was.end) shift(at.range, p.delta);
}

void Analyzer::commitPatchedPositions(Patch& p) {
  const TextRange was = p.was;
  std::vector<SourceLocation> merged;
  auto inOrder = [](const SourceLocation& a, const SourceLocation& b) {
    return a.file != b.file ? a.file < b.file : a.range.begin < b.range.begin;
  };
  for (SymbolId id = 0; id < program_.symbols.size(); ++id) {
    Symbol& s = program_.symbols[id];
    if (id == p.rule) {
      s.decl = p.fresh;
      s.definition.range = p.fresh->nameRange;
    } else {
      moveAfter(p, s.definition);
    }
    auto& uses = s.uses;
    const std::size_t added = p.newUses[id], kept = uses.size() - added;
    bool touches = added > 0;
    for (std::size_t u = 0; u < kept && !touches; ++u) touches = inside(uses[u], 0, was);
    if (!touches) {
      for (auto& use : uses) moveAfter(p, use);
      continue;
    }
    // Earlier uses before the rule, the rule's new ones, then the earlier ones after it, moved.
    merged.clear();
    for (std::size_t u = 0; u < kept; ++u)
      if (uses[u].file != 0 || uses[u].range.begin < was.begin) merged.push_back(uses[u]);
    const std::size_t firstNew = merged.size();
    merged.insert(merged.end(), uses.begin() + static_cast<std::ptrdiff_t>(kept), uses.end());
    std::sort(merged.begin() + static_cast<std::ptrdiff_t>(firstNew), merged.end(), inOrder);
    for (std::size_t u = 0; u < kept; ++u)
      if (uses[u].file == 0 && uses[u].range.begin >= was.end) {
        merged.push_back(uses[u]);
        shift(merged.back().range, p.delta);
      }
    if (!std::is_sorted(merged.begin(), merged.end(), inOrder)) std::sort(merged.begin(), merged.end(), inOrder);
    uses.assign(merged.begin(), merged.end());
  }

  program_.startDecl = p.before.startDecl;
  // Program::reachable is the graph pass's; it stays when that pass does not run again.
  const std::vector<Pass>& passes = checkPasses();
  for (std::size_t i = 0; i < passes.size(); ++i)
    if (passes[i].run == runGraphPass && !p.rerun[i]) program_.reachable = std::move(p.before.reachable);
  std::vector<Program::AnchorRef> anchors;
  anchors.reserve(p.before.anchorRefs.size() - p.oldFacts->anchors.size() + p.facts.anchors.size());
  bool placed = false;
  auto placeNew = [&] {
    for (const auto& use : p.facts.anchors) anchors.push_back({use.range, use.model, use.anchor, use.file});
    placed = true;
  };
  for (auto& ref : p.before.anchorRefs) {
    SourceLocation at{ref.file, ref.range};
    if (inside(at, 0, was)) continue;
    if (!placed && ref.file == 0 && ref.range.begin >= was.end) placeNew();
    moveAfter(p, at);
    ref.range = at.range;
    anchors.push_back(std::move(ref));
  }
  if (!placed) placeNew();
  program_.anchorRefs = std::move(anchors);
}

void Analyzer::commitPatchedMemo(Patch& p) {
  // Every rule keeps its facts (positions fixed when next taken over), this one anew.
  RuleFacts& facts = p.facts;
  memo_->rules = std::move(p.old.rules);
  for (auto& kept : memo_->rules) kept.takenOver = false;
  facts.local = true;
  facts.reusable = !facts_.overlapsSyntaxError(0, p.fresh->range);
  facts.recordedAt = p.fresh->range.begin;
  facts.symbol = p.rule;
  const std::uint32_t slot = p.replaced->factsSlot;
  facts.rule = p.fresh;
  p.fresh->factsSlot = slot;
  memo_->rules[slot] = std::move(facts);
  memo_->rulesTakenOver = memo_->rules.size() - 1;

  // Passes that read the bodies' graph facts read every rule's edges, renders and snaps in
  // declaration order, as the full analysis adds them; their findings point at the syntax tree,
  // which is current. (The naming pass, say, reads only the symbols.)
  if (passesRead(p.rerun, kCallGraph | kRenders | kSnaps | kUsePresence)) {
    facts_.edges.clear();
    facts_.renders.clear();
    facts_.snaps.clear();
    facts_.renderCountOfModel.assign(program_.symbols.size(), 0);
    facts_.unknownVariables = 0;
    for (const auto& decl : program_.trees[0].decls) {
      if (decl->kind != ast::DeclKind::Rule) continue;
      const RuleFacts* kept = memo_->factsOf(static_cast<const ast::RuleDecl&>(*decl));
      if (!kept) continue;
      append(facts_.edges, kept->edges);
      append(facts_.renders, kept->renders);
      for (const auto& render : kept->renders)
        if (render.model != kNoSymbol) ++facts_.renderCountOfModel[render.model];
      append(facts_.snaps, kept->snaps);
      facts_.unknownVariables += kept->unknownVariables;
    }
  }
  if (p.anyRerun) runPasses(p.rerun);
  sortDiagnostics(program_.diagnostics);
  capFindings();
  memo_->startIsValid = facts_.startIsValid;
  memo_->allModelsLoaded = facts_.allModelsLoaded;
  memo_->unknownRange = unknownRange_;
  memo_->models = options_.models;
  memo_->suggestions = suggestionsMade_;
  memo_->maxDiagnosticsPerFile = options_.maxDiagnosticsPerFile;
  memo_->paths = options_.paths;
  memo_->patchable = patchable();
  memo_->patched = true;
}

}  // namespace mcl::detail

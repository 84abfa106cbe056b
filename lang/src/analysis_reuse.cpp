// reanalyze(): what an analysis takes over from the earlier analysis of the same root. Unchanged
// declarations are moved rather than parsed (reparse); an unchanged rule body is not resolved
// again while nothing it depends on changed: the facts its resolution added (findings, uses,
// calls, graph edges, renders, snaps, anchors) are added again, moved to its new place, and
// renumbered if a rule came or went. An edit inside one rule body patches the earlier program
// instead (tryPatch, analysis_patch.cpp).
#include <algorithm>
#include <cctype>

#include "analysis_internal.h"
#include "analysis_reuse_support.h"
#include "passes/pass.h"
#include "mcl/lang/incremental.h"

namespace mcl::detail {
namespace reuse {
// The expression and branch overloads serve clearResolution(ast::Decl&), declared in the header.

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


}  // namespace reuse

using namespace reuse;

namespace {

template <class T>
std::vector<T> tail(const std::vector<T>& of, std::size_t from) {
  return std::vector<T>(of.begin() + static_cast<std::ptrdiff_t>(from), of.end());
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

}  // namespace

ParseResult Analyzer::parseReusing(FileId id, const SourceFile& source, const ParseOptions& options) {
  const std::optional<FileId> before = earlier_->findFile(source.path);
  if (!before || *before >= earlier_->memo->chunks.size() || *before >= earlier_->trees.size())
    return parse(id, source.text, options);
  ParseResult parsed = reparse(id, source.text,
                               {earlier_->file(*before).text, &earlier_->trees[*before], &earlier_->memo->chunks[*before]},
                               options);
  // The one declaration parsed afresh, if every other one was taken over (tryPatch's case), and
  // the declarations parsed afresh if they are one short run replacing a short run (a rule came
  // or went), with nothing moved before them and everything after them by the edit.
  onlyFreshDecl_ = nullptr;
  freshRun_.clear();
  freshRunAt_ = kNoRun;
  const auto& decls = parsed.tree.decls;
  const std::size_t replaced = earlier_->trees[*before].decls.size();
  const std::size_t fresh = decls.size() - parsed.reused.size();
  if (fresh == 1 && replaced == 1 && id == 0) {
    std::size_t r = 0;
    for (auto& decl : decls) {
      if (r < parsed.reused.size() && parsed.reused[r].decl == decl.get()) ++r;
      else onlyFreshDecl_ = decl.get();
    }
  }
  const std::int64_t delta = std::int64_t(source.text.size()) - std::int64_t(earlier_->file(*before).text.size());
  if (id == 0 && fresh <= 4 && replaced <= 4 && fresh + replaced > 0 && (fresh > 0 || delta != 0)) {
    // Where the run is: its first fresh declaration, or (rules deleted) the first one moved.
    std::size_t at = kNoRun;
    for (std::size_t i = 0, r = 0; i < decls.size() && at == kNoRun; ++i) {
      const bool taken = r < parsed.reused.size() && parsed.reused[r].decl == decls[i].get();
      if (taken ? fresh == 0 && parsed.reused[r].shift != 0 : fresh > 0) at = i;
      r += taken;
    }
    if (at == kNoRun) at = decls.size();
    bool oneRun = true;
    for (std::size_t i = 0, r = 0; i < decls.size() && oneRun; ++i) {
      const bool taken = r < parsed.reused.size() && parsed.reused[r].decl == decls[i].get();
      if (taken) oneRun = (i < at || i >= at + fresh) && parsed.reused[r++].shift == (i < at ? 0 : delta);
      else oneRun = i >= at && i < at + fresh;
    }
    if (oneRun) {
      freshRunAt_ = at;
      for (std::size_t i = at; i < at + fresh; ++i) freshRun_.push_back(decls[i].get());
    }
  }
  // The root's are taken over after tryPatch(), which keeps the earlier resolution of every
  // declaration and reads no mark (visiting 20 000 rules' facts costs a patch a millisecond).
  if (id == 0) {
    rootTakenOver_.clear();
    for (const auto& reused : parsed.reused) rootTakenOver_.push_back(reused.decl);
    rootTakenOverFromRoot_ = *before == id;
  } else {
    takeOver(parsed.reused, *before == id);
  }
  return parsed;
}

void Analyzer::takeOver(const std::vector<ParseResult::Reused>& reused, bool sameFile) {
  for (const auto& taken : reused) {
    // A rule body in the same file may keep its resolution (resolveOrReuse decides); everything
    // else is resolved again.
    RuleFacts* facts = taken.decl->kind == ast::DeclKind::Rule && sameFile
                           ? earlier_->memo->factsOf(static_cast<const ast::RuleDecl&>(*taken.decl))
                           : nullptr;
    if (facts) facts->takenOver = true;
    else clearResolution(*taken.decl);
  }
}

bool Analyzer::sameDependencies() {
  // Compared field by field with the program taken over: cheaper than a fingerprint of each.
  const Program& before = *earlier_;
  const AnalysisMemo& memo = *before.memo;
  if (memo.startIsValid != facts_.startIsValid || memo.allModelsLoaded != facts_.allModelsLoaded ||
      memo.models != options_.models || before.files.size() != program_.files.size())
    return false;
  for (std::size_t f = 0; f < program_.files.size(); ++f)
    if (before.files[f]->path != program_.files[f]->path) return false;
  changedValues_.clear();
  renumbered_.clear();
  bool inPlace = before.symbols.size() == program_.symbols.size();
  for (SymbolId i = 0; inPlace && i < program_.symbols.size(); ++i) inPlace = sameSymbol(i, i);
  if (!inPlace && !renumberSymbols()) return false;
  const SymbolId start = renumbered_.empty() || before.start == kNoSymbol ? before.start : renumbered_[before.start];
  return start == program_.start;
}

bool Analyzer::sameSymbol(SymbolId was, SymbolId is) {
  const Symbol& a = earlier_->symbols[was];
  const Symbol& b = program_.symbols[is];
  // Part metadata by identity: a provider hands out a new description when a part changes.
  if (a.kind != b.kind || a.definition.file != b.definition.file || a.origin != b.origin || a.info != b.info ||
      a.name != b.name || a.resolvedPath != b.resolvedPath || !sameParameterTypes(a, b))
    return false;
  // What a use of an attribute reads (attributeInterval, its type; not its default): only its
  // users depend on it.
  auto unknownRange = [](const std::vector<bool>& flags, std::size_t id) { return id < flags.size() && flags[id]; };
  if (a.type != b.type || a.hasRange != b.hasRange || a.min != b.min || a.max != b.max || a.enumValues != b.enumValues ||
      unknownRange(earlier_->memo->unknownRange, was) != unknownRange(unknownRange_, is)) {
    changedValues_.resize(program_.symbols.size());
    changedValues_[is] = true;
  }
  return true;
}

bool Analyzer::renumberSymbols() {
  // A rule declared or gone (a word typed between a rule's name and its arrow makes two rules, a
  // rename to a taken name one less) numbers every later symbol anew: the earlier symbols are
  // matched by kind and name. Only rules may come and go; the bodies that name one that came
  // (a call that was unknown) are resolved again, those that used one that went fail to renumber.
  const Program& before = *earlier_;
  changedValues_.clear();
  renumbered_.assign(before.symbols.size(), kNoSymbol);
  std::vector<bool> matched(program_.symbols.size(), false);
  std::vector<const std::string*> gone;  // names of the rules that went
  // One rule more or less moves every later symbol by the same step: try that place first, then
  // the same one, before the table by name.
  const std::int64_t step = std::int64_t(program_.symbols.size()) - std::int64_t(before.symbols.size());
  auto holds = [&](std::int64_t j, const Symbol& a) {
    return j >= 0 && j < std::int64_t(program_.symbols.size()) && program_.symbols[j].kind == a.kind &&
           program_.symbols[j].name == a.name;
  };
  for (SymbolId i = 0; i < before.symbols.size(); ++i) {
    const Symbol& a = before.symbols[i];
    const SymbolId j = holds(std::int64_t(i) + step, a) ? SymbolId(std::int64_t(i) + step)
                       : holds(i, a)                    ? i
                                                     : program_.lookup(a.kind, a.name);
    if (j == kNoSymbol) {
      if (a.kind != SymbolKind::Rule) return false;
      gone.push_back(&a.name);
      continue;
    }
    if (!sameSymbol(i, j)) return false;
    renumbered_[i] = j;
    matched[j] = true;
  }
  // The bodies that write the name of a rule that came or went (found in the text) are resolved
  // again: a call that was unknown may resolve, and what a finding says of a name (an unknown
  // function's hint that a rule of that name exists) may change.
  std::vector<const std::string*> names = std::move(gone);
  for (SymbolId j = 0; j < program_.symbols.size(); ++j) {
    if (matched[j]) continue;
    if (program_.symbols[j].kind != SymbolKind::Rule) return false;
    names.push_back(&program_.symbols[j].name);
  }
  namingNewRules_.clear();
  auto isWordChar = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (const std::string* written : names) {
    const std::string& name = *written;
    for (FileId f = 0; f < program_.trees.size(); ++f) {
      const std::string& text = program_.file(f).text;
      const auto& decls = program_.trees[f].decls;
      for (std::size_t at = text.find(name); at != std::string::npos; at = text.find(name, at + 1)) {
        const std::size_t end = at + name.size();
        if ((at > 0 && isWordChar(text[at - 1])) || (end < text.size() && isWordChar(text[end]))) continue;
        auto it = std::upper_bound(decls.begin(), decls.end(), at,
                                   [](std::size_t offset, const std::unique_ptr<ast::Decl>& d) { return offset < d->range.begin; });
        if (it != decls.begin() && (*std::prev(it))->kind == ast::DeclKind::Rule)
          namingNewRules_.push_back(static_cast<const ast::RuleDecl*>(std::prev(it)->get()));
      }
    }
  }
  std::sort(namingNewRules_.begin(), namingNewRules_.end());
  return true;
}

bool Analyzer::renumberFacts(ast::RuleDecl& rule, RuleFacts& facts) {
  // A body that searched the names for a "did you mean" may find others now. (What its
  // parameters were taken to be is compared by replayRule, as without renumbering.)
  if (facts.suggestions > 0 || std::binary_search(namingNewRules_.begin(), namingNewRules_.end(), &rule)) return false;
  auto renumber = [&](SymbolId& id) {
    if (id == kNoSymbol) return true;
    id = renumbered_[id];
    return id != kNoSymbol;
  };
  // The body's syntax tree keeps its resolution: its symbols are renumbered too (the walk's
  // stack is kept across bodies: every body of the file comes here when a rule came or went).
  return forEachSymbolIn(facts, renumber) && forEachSymbolIn(rule, renumberStack_, renumber);
}

bool Analyzer::replayRule(FileId file, ast::RuleDecl& rule, SymbolId ruleSymbol, RuleFacts* earlier) {
  if (!reuseFacts_ || !earlier || !earlier->reusable) return false;
  RuleFacts& facts = *earlier;
  const SymbolId recorded = renumbered_.empty() || facts.symbol == kNoSymbol ? facts.symbol : renumbered_[facts.symbol];
  if (recorded != ruleSymbol) return false;
  if (facts_.overlapsSyntaxError(file, rule.range) || suggestionsMade_ + facts.suggestions >= suggestionLimit()) return false;
  // The body's interval checks read what its callers pass, which an edit elsewhere may change.
  if (facts.parameterValues != parameterValuesOf(ruleSymbol)) return false;
  if (!renumbered_.empty() && !renumberFacts(rule, facts)) return false;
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
  facts.parameterValues = parameterValuesOf(ruleSymbol);
  memo_->keep(rule, std::move(facts));
}

void Analyzer::forgetStaleResolutions() {
  std::vector<ParseResult::Reused> reused;
  reused.reserve(rootTakenOver_.size());
  for (ast::Decl* decl : rootTakenOver_) reused.push_back({decl, 0});
  rootTakenOver_.clear();
  takeOver(reused, rootTakenOverFromRoot_);
}

bool Analyzer::patchableFindings() const {
  // Findings the per-file cap dropped are kept in the memo (restoreDroppedFindings), so a capped
  // program may be patched too.
  return program_.files.size() == 1 && suggestionsMade_ < suggestionLimit();
}

bool Analyzer::patchable() const {
  // (patchable() follows a full analysis, whose computeParameterValues() counted them.)
  if (!patchableFindings() || anyValueParameter_) return false;
  // An include that could not be read would be tried again by a full analysis.
  for (const auto& decl : program_.trees[0].decls)
    if (decl->kind == ast::DeclKind::Include) return false;
  return true;
}

}  // namespace mcl::detail

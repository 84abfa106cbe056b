// tryPatch(): an edit inside one declaration (a rule body, or an attribute's declaration that
// keeps its name and type) patches the earlier program instead of analysing it again; see
// docs/architecture.md, "Patch".
#include <algorithm>
#include <cctype>

#include "analysis_internal.h"
#include "analysis_patch.h"
#include "analysis_reuse_support.h"
#include "passes/pass.h"

namespace mcl::detail {

using namespace reuse;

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

bool Analyzer::tryPatch() {
  {
    Patch p(*earlier_, *earlier_->memo);
    if (patchApplies(p)) return applyPatch(p);
  }
  // The edit is no edit inside one declaration: maybe rules came or went.
  Patch p(*earlier_, *earlier_->memo);
  return runPatchApplies(p) && applyPatch(p);
}

bool Analyzer::applyPatch(Patch& p) {
  resolvePatchedRule(p);
  bool local = suggestionsMade_ < suggestionLimit();
  for (const auto& body : p.bodies) local = local && factsInside(body.facts, 0, body.rule->range);
  if (!local) {
    undoPatch(p);
    return false;
  }
  commitPatchedFindings(p);
  commitPatchedPositions(p);
  commitPatchedMemo(p);
  return true;
}

bool Analyzer::patchPreconditions(const Patch& p) const {
  const Program& before = p.before;
  const AnalysisMemo& old = p.old;
  if (!old.patchable || before.files.size() != 1 || before.trees.size() != 1 || old.models != options_.models ||
      old.maxDiagnosticsPerFile != options_.maxDiagnosticsPerFile || old.paths.confine != options_.paths.confine ||
      old.paths.allowedRoots != options_.paths.allowedRoots || before.files[0]->path != program_.files[0]->path)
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
  return true;
}

bool Analyzer::patchApplies(Patch& p) {
  Program& before = p.before;
  AnalysisMemo& old = p.old;
  if (!onlyFreshDecl_ || before.trees.size() != 1 || before.trees[0].decls.size() != 1 ||
      before.trees[0].decls[0]->kind != onlyFreshDecl_->kind || !patchPreconditions(p))
    return false;
  const bool rule = onlyFreshDecl_->kind == ast::DeclKind::Rule;
  if (!rule && onlyFreshDecl_->kind != ast::DeclKind::Attr) return false;
  // old.patchable says too that no rule has a number or bool parameter: what calls pass to those
  // is computed over the whole program (an edit that adds an unknown call anywhere makes it
  // unknown), so such a program is analysed in full.
  restoreDroppedFindings(before);
  p.fresh = onlyFreshDecl_;
  p.replaced = before.trees[0].decls[0].get();
  p.declared = before.lookup(rule ? SymbolKind::Rule : SymbolKind::Attribute, p.replaced->name);
  if (p.declared == kNoSymbol || before.symbols[p.declared].decl != p.replaced) return false;
  p.renamed = p.fresh->name != p.replaced->name;
  if (p.renamed && !(rule && renameApplies(p))) return false;
  // The edit lies inside the declaration, or in the space or comments before it in its chunk (it
  // moved whole): before it nothing moved, after it everything by `delta`.
  const TextRange was = p.was = p.replaced->range, now = p.now = p.fresh->range;
  p.delta = std::int64_t(program_.files[0]->text.size()) - std::int64_t(before.files[0]->text.size());
  const std::int64_t moved = std::int64_t(now.begin) - std::int64_t(was.begin);
  TextRange nameNow = p.replaced->nameRange;
  if (moved != 0) shift(nameNow, p.delta);
  if ((moved != 0 && moved != p.delta) || std::int64_t(now.end) != std::int64_t(was.end) + p.delta ||
      (!p.renamed && p.fresh->nameRange != nameNow))
    return false;
  if (rule) {
    auto* fresh = static_cast<ast::RuleDecl*>(p.fresh);
    RuleFacts* facts = old.factsOf(static_cast<const ast::RuleDecl&>(*p.replaced));
    if (!facts || !facts->local || usesParameters(*fresh) ||
        usesParameters(static_cast<const ast::RuleDecl&>(*p.replaced)))
      return false;
    p.bodies.push_back({fresh, facts, p.declared, was, 0, {}, {}, true});
    if (p.renamed && !bodiesNaming(p, {&p.replaced->name, &p.fresh->name}, facts->suggestions)) return false;
  } else if (!bodiesUsingAttribute(p)) {
    return false;
  }
  p.replacedRanges.push_back(was);
  for (const auto& body : p.bodies)
    if (body.was != was) p.replacedRanges.push_back(body.was);
  std::sort(p.replacedRanges.begin(), p.replacedRanges.end(), [](const TextRange& a, const TextRange& b) { return a.begin < b.begin; });
  return findingsAllowPatch(p);
}

bool Analyzer::bodiesUsingAttribute(Patch& p) {
  // A redeclared size keeps its built-in range where the declaration gives none, and a syntax
  // error anywhere makes names in broken text count as used: those take the whole analysis.
  const auto& attr = static_cast<const ast::AttrDecl&>(*p.fresh);
  const Symbol& symbol = p.before.symbols[p.declared];
  // A changed type may change which overload a call takes, which the facts compared below do
  // not show for a body resolved again in place: that too takes the whole analysis.
  // An enum's values are what its comparisons resolve against: a changed list re-resolves them all.
  if (isBuiltinSize(attr.name) || symbol.origin != AttrOrigin::Declared || symbol.type != attr.type ||
      attr.type == ast::AttrType::Enum || !program_.diagnostics.empty())
    return false;
  for (const Diagnostic& d : p.before.diagnostics)
    if (hasCode(d, codes::SyntaxError)) return false;
  const auto& decls = program_.trees[0].decls;
  auto startsAfter = [](std::uint32_t offset, const std::unique_ptr<ast::Decl>& d) { return offset < d->range.begin; };
  auto searchFrom = decls.begin();  // uses are in source order: each search gallops on from the last
  for (const SourceLocation& use : symbol.uses) {
    if (use.file != 0) return false;
    std::uint32_t at = use.range.begin;
    if (at >= p.was.end) at = static_cast<std::uint32_t>(at + p.delta);
    if (searchFrom != decls.begin() && startsAfter(at, *searchFrom)) searchFrom = decls.begin();
    auto low = searchFrom;
    std::ptrdiff_t step = 1;
    for (; decls.end() - low > step && !startsAfter(at, low[step]); step *= 2) low += step;
    auto it = std::upper_bound(low, decls.end() - low > step ? low + step : decls.end(), at, startsAfter);
    searchFrom = it == decls.begin() ? it : std::prev(it);
    if (it == decls.begin() || (*std::prev(it))->kind != ast::DeclKind::Rule) return false;
    auto* rule = static_cast<ast::RuleDecl*>(std::prev(it)->get());
    if (!p.bodies.empty() && p.bodies.back().rule == rule) continue;  // uses are in source order
    RuleFacts* facts = p.old.factsOf(*rule);
    if (!facts || !facts->local || !rule->range.touches(at) || usesParameters(*rule)) return false;
    TextRange wasAt = rule->range;
    if (wasAt.begin >= p.now.end) shift(wasAt, -p.delta);
    p.bodies.push_back({rule, facts, facts->symbol, wasAt, 0, {}, {}});
  }
  return true;
}

bool Analyzer::renameApplies(const Patch& p) const {
  // A name taken (by any kind) makes a duplicate or a name that may resolve to the other symbol;
  // a duplicate definition of the old name would take the symbol over; the start rule is
  // resolved by name outside every body. Those take the whole analysis.
  const std::string& name = p.fresh->name;
  if (name.empty() || !p.old.startIsValid || p.before.start == p.declared) return false;
  for (const auto& byName : p.before.symbolsByName)
    if (byName.count(name) || (&byName != &p.before.symbolsByName[static_cast<int>(SymbolKind::Rule)] &&
                               byName.count(p.replaced->name)))
      return false;
  for (const Diagnostic& d : p.before.diagnostics)
    if (hasCode(d, codes::DuplicateDefinition)) return false;
  return true;
}

bool Analyzer::bodiesNaming(Patch& p, const std::vector<const std::string*>& names, std::size_t searchesInEdit) {
  // A body resolves a name differently when a rule is renamed, comes or goes only if it writes
  // one of those names (a use of the rule, unknown now, or a call that was unknown, resolved
  // now), or if it searched the names for a "did you mean", whose candidates changed. Names are
  // found in the text: a word in a comment only resolves a body again for nothing.
  const std::string& text = program_.files[0]->text;
  const auto& decls = program_.trees[0].decls;
  std::vector<ast::RuleDecl*> rules;
  auto isWordChar = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (const std::string* name : names) {
    if (name->empty()) continue;
    for (std::size_t at = text.find(*name); at != std::string::npos; at = text.find(*name, at + 1)) {
      const std::size_t end = at + name->size();
      if ((at > 0 && isWordChar(text[at - 1])) || (end < text.size() && isWordChar(text[end]))) continue;
      if (at >= p.now.begin && at < p.now.end) continue;  // the edited rules themselves
      auto it = std::upper_bound(decls.begin(), decls.end(), at,
                                 [](std::size_t offset, const std::unique_ptr<ast::Decl>& d) { return offset < d->range.begin; });
      if (it == decls.begin() || at >= (*std::prev(it))->range.end) continue;  // between declarations: a comment
      if ((*std::prev(it))->kind != ast::DeclKind::Rule) return false;
      rules.push_back(static_cast<ast::RuleDecl*>(std::prev(it)->get()));
    }
  }
  // Every search made must be a body's (none outside them, whose findings would not be redone).
  std::size_t searches = searchesInEdit;
  if (p.old.suggestions > searches)
    for (const auto& decl : decls)
      if (decl->kind == ast::DeclKind::Rule && !(decl->range.begin >= p.now.begin && decl->range.end <= p.now.end))
        if (const RuleFacts* facts = p.old.factsOf(static_cast<const ast::RuleDecl&>(*decl)); facts && facts->suggestions > 0) {
          rules.push_back(static_cast<ast::RuleDecl*>(decl.get()));
          searches += facts->suggestions;
        }
  if (searches != p.old.suggestions) return false;
  auto inOrder = [](const ast::RuleDecl* a, const ast::RuleDecl* b) { return a->range.begin < b->range.begin; };
  std::sort(rules.begin(), rules.end(), inOrder);
  rules.erase(std::unique(rules.begin(), rules.end()), rules.end());
  for (ast::RuleDecl* rule : rules) {
    RuleFacts* facts = p.old.factsOf(*rule);
    if (!facts || !facts->local || usesParameters(*rule)) return false;
    TextRange wasAt = rule->range;
    if (wasAt.begin >= p.now.end) shift(wasAt, -p.delta);
    p.bodies.push_back({rule, facts, facts->symbol, wasAt, 0, {}, {}});
  }
  std::stable_sort(p.bodies.begin(), p.bodies.end(), [](const Patch::Body& a, const Patch::Body& b) { return a.was.begin < b.was.begin; });
  return true;
}

void Analyzer::renameSymbol(Patch& p, const std::string& from, const std::string& to) {
  // The symbol keeps its slot (a fresh analysis declares it at the same place); its name moves
  // in the table by name and in the list "did you mean" searches (a copy: the earlier program
  // shares it).
  constexpr int kRules = static_cast<int>(SymbolKind::Rule);
  auto& byName = program_.symbolsByName[kRules];
  byName.erase(from);
  byName.emplace(to, p.declared);
  program_.symbols[p.declared].name = to;
  if (!namesByKind_[kRules]) return;
  auto names = std::make_shared<std::vector<std::string>>(*namesByKind_[kRules]);
  if (auto was = std::find(names->begin(), names->end(), from); was != names->end()) *was = to;
  else names->push_back(to);
  namesByKind_[kRules] = std::move(names);
}

bool Analyzer::findingsAllowPatch(Patch& p) {
  // Findings in a replaced body must be its own (they are replaced); no other may point into one.
  // Syntax errors (MCL001, with their notes) may lie only in the edited rule, before and after:
  // they change what the passes read (a broken rule may render anything, names in its text
  // count as used), so those run again.
  const TextRange was = p.was, now = p.now;
  const bool rule = p.isRun() || p.fresh->kind == ast::DeclKind::Rule;
  p.syntaxErrors = !program_.diagnostics.empty();
  auto insideWith = [](const Diagnostic& d, const TextRange& range) {
    if (!inside(d.where, 0, range)) return false;
    for (const auto& n : d.notes)
      if (n.where.file != kNoFile && !inside(n.where, 0, range)) return false;
    return true;
  };
  for (const Diagnostic& d : program_.diagnostics)
    if (!insideWith(d, now)) return false;
  for (const Diagnostic& d : p.before.diagnostics)
    if (hasCode(d, codes::SyntaxError)) {
      if (!insideWith(d, was)) return false;
      p.syntaxErrors = true;
    }
  auto pointsInto = [&](const Diagnostic& d, const TextRange& range) {
    if (overlaps(d.where, 0, range) || inside(d.where, 0, range)) return true;
    for (const auto& n : d.notes)
      if (overlaps(n.where, 0, range)) return true;
    for (const auto& f : d.fixes)
      for (const auto& e : f.edits)
        if (overlaps(e.where, 0, range)) return true;
    return false;
  };
  auto pointsIntoReplaced = [&](const Diagnostic& d) {
    for (const TextRange& range : p.replacedRanges)
      if (pointsInto(d, range)) return true;
    return false;
  };
  // A check pass whose finding points into the edited declaration runs again (the finding may
  // have moved with the edit); so does one that reads a kind of fact a new body changed
  // (resolvePatchedRule). Bodies resolved again without an edit keep their text: their pass
  // findings move with it.
  const std::vector<Pass>& passes = checkPasses();
  p.rerun.assign(passes.size(), false);
  for (const Diagnostic& d : p.before.diagnostics) {
    if (const Pass* pass = checkPassOf(d.code)) {
      if (pointsInto(d, was)) p.rerun[static_cast<std::size_t>(pass - passes.data())] = true;
      continue;
    }
    if (hasCode(d, codes::SyntaxError) && inside(d.where, 0, was)) continue;  // the parser's, not the body's
    if (!rule && inside(d.where, 0, was)) continue;  // the attribute declaration's own: checked again
    // A run's rules are declared and resolved again: whatever lies in it is made again. A second
    // definition elsewhere may change with the names the run declares.
    if (p.isRun() && !p.run.replaced.empty() && inside(d.where, 0, was)) continue;
    if (p.isRun() && hasCode(d, codes::DuplicateDefinition)) return false;
    Patch::Body* body = p.bodyHolding(d.where);
    if (body) ++body->findingsInside;
    else if (pointsIntoReplaced(d)) return false;
  }
  for (const auto& body : p.bodies)
    if (!(p.isRun() && body.fresh) && body.findingsInside != body.oldFacts->diagnostics.size()) return false;
  return true;
}

void Analyzer::resolvePatchedRule(Patch& p) {
  // Resolve the new bodies against the earlier symbol table, recording what they add.
  Program& before = p.before;
  AnalysisMemo& old = p.old;
  program_.symbols = std::move(before.symbols);
  for (int k = 0; k < 3; ++k) {
    program_.symbolsByName[k] = std::move(before.symbolsByName[k]);
    namesByKind_[k] = old.namesByKind[k];  // the same symbol table
  }
  program_.callsOf = std::move(before.callsOf);
  program_.start = before.start;
  facts_.startIsValid = old.startIsValid;
  facts_.allModelsLoaded = old.allModelsLoaded;
  unknownRange_ = old.unknownRange;
  suggestionsMade_ = old.suggestions;
  for (const auto& body : p.bodies) suggestionsMade_ -= body.oldFacts->suggestions;
  for (const RuleFacts* retired : p.run.retired) {
    suggestionsMade_ -= retired->suggestions;
    p.unknownVariablesAdded -= std::int64_t(retired->unknownVariables);
  }
  facts_.renderCountOfModel.assign(program_.symbols.size(), 0);
  for (const Symbol& s : program_.symbols)
    if (s.kind == SymbolKind::Model && s.info && s.info->status == ModelInfo::Status::Ok)
      facts_.knownShapeKeys.insert(s.info->shapeKeys.begin(), s.info->shapeKeys.end());
  p.parseFindings = std::move(program_.diagnostics);
  program_.diagnostics.clear();
  collectBrokenDeclarations();
  if (p.isRun()) {
    declareRun(p);
    facts_.renderCountOfModel.assign(program_.symbols.size(), 0);
  } else if (p.fresh->kind == ast::DeclKind::Attr) {
    redeclarePatchedAttribute(p);
    // A body reads of an attribute its type and interval (attributeValue), not its default: a
    // default typed leaves every body using it as it was, and none is resolved again.
    if (usersReadTheSame(p)) {
      for (const auto& body : p.bodies) suggestionsMade_ += body.oldFacts->suggestions;
      p.bodies.clear();
      p.replacedRanges.assign(1, p.was);
    }
  }
  if (p.renamed) renameSymbol(p, p.replaced->name, p.fresh->name);
  for (auto& body : p.bodies)
    if (body.symbol != kNoSymbol) {
      body.oldCalls = std::move(program_.callsOf[body.symbol]);
      program_.callsOf[body.symbol].clear();
    }
  // A broken rule may render anything, names in its text count as used; a renamed rule changes
  // the symbol table every pass reads names from.
  // A run changes the symbol table and may change anything the passes read: they all run again.
  unsigned changed = (p.syntaxErrors ? kSyntax : 0u) | (p.renamed ? kSymbols : 0u) | (p.isRun() ? ~0u : 0u);
  for (auto& body : p.bodies) {
    if (!body.fresh) clearResolution(*body.rule);  // taken over with its earlier resolution
    RuleFacts& facts = body.facts;
    const std::size_t suggestions = suggestionsMade_, unknownVariables = facts_.unknownVariables;
    recordingUses_ = &facts.uses;
    resolveRuleBody(0, *body.rule, body.symbol);
    recordingUses_ = nullptr;
    facts.diagnostics = std::move(program_.diagnostics);
    program_.diagnostics.clear();
    if (body.symbol != kNoSymbol) facts.calls = program_.callsOf[body.symbol];
    facts.edges = std::move(facts_.edges);
    facts.renders = std::move(facts_.renders);
    facts.snaps = std::move(facts_.snaps);
    facts.anchors = std::move(facts_.anchorUses);
    facts_.edges.clear();
    facts_.renders.clear();
    facts_.snaps.clear();
    facts_.anchorUses.clear();
    facts.suggestions = suggestionsMade_ - suggestions;
    facts.unknownVariables = facts_.unknownVariables - unknownVariables;
    p.unknownVariablesAdded += std::int64_t(facts.unknownVariables) - std::int64_t(body.oldFacts->unknownVariables);
    changed |= changedFacts(*body.oldFacts, facts);
  }

  // What changed, by kind of fact; each pass that reads one of them runs again after the patch,
  // the others keep their findings (moved with the text).
  std::vector<std::int32_t> useChange(program_.symbols.size(), 0);
  p.newUses.assign(program_.symbols.size(), 0);
  for (const auto& body : p.bodies) {
    for (const auto& use : body.oldFacts->uses)
      if (use.first != kNoSymbol) --useChange[use.first];  // (a run's removed symbols are kNoSymbol)
    for (const auto& use : body.facts.uses) {
      ++useChange[use.first];
      ++p.newUses[use.first];
    }
  }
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

void Analyzer::redeclarePatchedAttribute(Patch& p) {
  // What declareAttribute() sets for a declared attribute, read from the new declaration; the
  // rules using it are resolved again after this.
  auto& decl = static_cast<ast::AttrDecl&>(*p.fresh);
  Symbol& symbol = program_.symbols[p.declared];
  p.attributeBefore.type = symbol.type;
  p.attributeBefore.hasRange = symbol.hasRange;
  p.attributeBefore.min = symbol.min;
  p.attributeBefore.max = symbol.max;
  p.attributeBefore.defaultValue = symbol.defaultValue;
  p.attributeBefore.decl = symbol.decl;
  p.attributeBefore.definition = symbol.definition;
  p.unknownRangeBefore = p.declared < unknownRange_.size() && unknownRange_[p.declared];
  symbol.definition = {0, decl.nameRange};
  symbol.decl = &decl;
  validateAttribute(0, decl, symbol);
  const bool unknown = symbol.type != ast::AttrType::Bool && !program_.diagnostics.empty();
  if (unknown || p.unknownRangeBefore) {
    if (unknownRange_.size() <= p.declared) unknownRange_.resize(p.declared + 1);
    unknownRange_[p.declared] = unknown;
  }
  p.declarationFindings = std::move(program_.diagnostics);
  program_.diagnostics.clear();
}

bool Analyzer::usersReadTheSame(const Patch& p) const {
  const Symbol& now = program_.symbols[p.declared];
  const Symbol& was = p.attributeBefore;
  const bool unknownNow = p.declared < unknownRange_.size() && unknownRange_[p.declared];
  return now.type == was.type && now.hasRange == was.hasRange && now.min == was.min && now.max == was.max &&
         unknownNow == p.unknownRangeBefore;
}

void Analyzer::undoPatch(Patch& p) {
  // The earlier program gets its tables back as they were; the full analysis follows.
  Program& before = p.before;
  program_.diagnostics = std::move(p.parseFindings);
  facts_.brokenDeclarations.clear();
  for (auto body = p.bodies.rbegin(); body != p.bodies.rend(); ++body) {
    for (auto it = body->facts.uses.rbegin(); it != body->facts.uses.rend(); ++it) program_.symbols[it->first].uses.pop_back();
    if (body->symbol != kNoSymbol) program_.callsOf[body->symbol] = std::move(body->oldCalls);
    // Its tree now holds the new resolution, not the one its earlier facts describe.
    if (!body->fresh) {
      clearResolution(*body->rule);
      body->oldFacts->reusable = false;
    }
  }
  // A run changed the earlier symbol table (added, removed and renumbered symbols) in ways not
  // undone here: the full analysis matches its symbols by name, and resolves every body afresh.
  if (p.isRun()) {
    for (auto& facts : p.old.rules) facts.reusable = false;
    for (ast::RuleDecl* rule : p.run.fresh) clearResolution(*rule);
  } else if (p.fresh->kind == ast::DeclKind::Attr) {
    Symbol& symbol = program_.symbols[p.declared];
    symbol.type = p.attributeBefore.type;
    symbol.hasRange = p.attributeBefore.hasRange;
    symbol.min = p.attributeBefore.min;
    symbol.max = p.attributeBefore.max;
    symbol.defaultValue = p.attributeBefore.defaultValue;
    symbol.decl = p.attributeBefore.decl;
    symbol.definition = p.attributeBefore.definition;
  }
  if (p.renamed) renameSymbol(p, p.fresh->name, p.replaced->name);
  before.symbols = std::move(program_.symbols);
  for (int k = 0; k < 3; ++k) before.symbolsByName[k] = std::move(program_.symbolsByName[k]);
  before.callsOf = std::move(program_.callsOf);
  program_.symbols.clear();
  program_.callsOf.clear();
  for (int k = 0; k < 3; ++k) {
    program_.symbolsByName[k].clear();
    namesByKind_[k].reset();
  }
  program_.start = kNoSymbol;
  unknownRange_.clear();
  suggestionsMade_ = 0;
  std::vector<std::vector<TextRange>> syntaxErrors = std::move(facts_.syntaxErrors);  // the parse's, kept
  facts_ = Facts();
  facts_.syntaxErrors = std::move(syntaxErrors);
  if (p.fresh) clearResolution(*p.fresh);
}

void Analyzer::commitPatchedFindings(Patch& p) {
  // Everything after the edited declaration moves by `delta`; the replaced bodies' and
  // declaration's own findings and those of the passes that run again are dropped.
  const std::vector<Pass>& passes = checkPasses();
  std::vector<Diagnostic> diagnostics;
  diagnostics.reserve(p.before.diagnostics.size() + p.declarationFindings.size() + p.parseFindings.size());
  for (Diagnostic& d : p.before.diagnostics) {
    const Pass* pass = checkPassOf(d.code);
    if (pass ? p.rerun[static_cast<std::size_t>(pass - passes.data())] : p.inReplaced(d.where)) continue;
    moveAfter(p, d.where);
    for (auto& n : d.notes) moveAfter(p, n.where);
    for (auto& f : d.fixes)
      for (auto& e : f.edits) moveAfter(p, e.where);
    diagnostics.push_back(std::move(d));
  }
  for (Diagnostic& d : p.parseFindings) diagnostics.push_back(std::move(d));
  for (Diagnostic& d : p.declarationFindings) diagnostics.push_back(std::move(d));
  for (const auto& body : p.bodies)
    for (const Diagnostic& d : body.facts.diagnostics) diagnostics.push_back(d);
  program_.diagnostics = std::move(diagnostics);
}

void Analyzer::moveAfter(const Patch& p, SourceLocation& at) {
  if (at.file == 0 && at.range.begin >= p.was.end) shift(at.range, p.delta);
}

void Analyzer::commitPatchedPositions(Patch& p) {
  // The symbols whose uses the replaced bodies held, earlier or now; every other symbol's uses
  // only move.
  std::vector<bool> touched(program_.symbols.size(), false);
  auto touch = [&](const RuleFacts& facts) {
    for (const auto& use : facts.uses)
      if (use.first != kNoSymbol) touched[use.first] = true;
  };
  for (const auto& body : p.bodies) {
    touch(*body.oldFacts);
    touch(body.facts);
  }
  for (const RuleFacts* retired : p.run.retired) touch(*retired);
  auto inOrder = [](const SourceLocation& a, const SourceLocation& b) {
    return a.file != b.file ? a.file < b.file : a.range.begin < b.range.begin;
  };
  std::vector<SourceLocation> kept, added;
  for (SymbolId id = 0; id < program_.symbols.size(); ++id) {
    Symbol& s = program_.symbols[id];
    if (id == p.declared) {
      s.decl = p.fresh;
      s.definition.range = p.fresh->nameRange;
    } else if (!p.isRedefined(id)) {  // (a run's were declared anew)
      moveAfter(p, s.definition);
    }
    auto& uses = s.uses;
    if (!touched[id]) {
      for (auto& use : uses)
        if (use.file == 0 && use.range.begin >= p.was.end) shift(use.range, p.delta);
      continue;
    }
    // The earlier uses outside the replaced bodies, moved, merged with the bodies' new ones (a
    // model rendered by every rule has as many uses as there are rules: no sort of them all).
    const auto firstAdded = uses.end() - static_cast<std::ptrdiff_t>(p.newUses[id]);
    kept.clear();
    std::size_t range = 0;  // the replaced ranges are in order, as are the uses
    for (auto use = uses.begin(); use != firstAdded; ++use) {
      const auto& ranges = p.replacedRanges;
      while (range < ranges.size() && ranges[range].end <= use->range.begin) ++range;
      if (range < ranges.size() && inside(*use, 0, ranges[range])) continue;
      kept.push_back(*use);
      moveAfter(p, kept.back());
    }
    added.assign(firstAdded, uses.end());
    if (!std::is_sorted(added.begin(), added.end(), inOrder)) std::stable_sort(added.begin(), added.end(), inOrder);
    uses.resize(kept.size() + added.size());
    std::merge(kept.begin(), kept.end(), added.begin(), added.end(), uses.begin(), inOrder);
  }

  program_.startDecl = p.before.startDecl;
  // Program::reachable is the graph pass's; it stays when that pass does not run again.
  const std::vector<Pass>& passes = checkPasses();
  for (std::size_t i = 0; i < passes.size(); ++i)
    if (passes[i].run == runGraphPass && !p.rerun[i]) program_.reachable = std::move(p.before.reachable);
  // Anchors in source order: the earlier ones outside the replaced bodies, moved, and theirs now.
  std::vector<Program::AnchorRef> anchors;
  anchors.reserve(p.before.anchorRefs.size());
  for (auto& ref : p.before.anchorRefs) {
    SourceLocation at{ref.file, ref.range};
    if (p.inReplaced(at)) continue;
    moveAfter(p, at);
    ref.range = at.range;
    anchors.push_back(std::move(ref));
  }
  for (const auto& body : p.bodies)
    for (const auto& use : body.facts.anchors) anchors.push_back({use.range, use.model, use.anchor, use.file});
  auto anchorOrder = [](const Program::AnchorRef& a, const Program::AnchorRef& b) {
    return a.file != b.file ? a.file < b.file : a.range.begin < b.range.begin;
  };
  if (!std::is_sorted(anchors.begin(), anchors.end(), anchorOrder)) std::stable_sort(anchors.begin(), anchors.end(), anchorOrder);
  program_.anchorRefs = std::move(anchors);
  std::vector<std::pair<SymbolId, SourceLocation>> newNames;
  for (const auto& body : p.bodies) newNames.insert(newNames.end(), body.facts.uses.begin(), body.facts.uses.end());
  if (p.declared != kNoSymbol) p.redefined.assign(1, p.declared);
  program_.takePositionsOver(p.before, p.replacedRanges, p.was.end, p.delta, p.redefined, p.renumbered, newNames);
}

void Analyzer::commitPatchedMemo(Patch& p) {
  // Every rule keeps its facts (positions fixed when next taken over), the replaced bodies anew.
  // A run's replaced rules that no fresh one took over leave their slots empty; new rules take
  // empty slots (of this patch or earlier ones) first.
  memo_->rules = std::move(p.old.rules);
  std::vector<std::uint32_t>& emptied = memo_->freeSlots;
  emptied = std::move(p.old.freeSlots);
  for (RuleFacts* retired : p.run.retired) {
    emptied.push_back(retired->rule->factsSlot);
    *retired = RuleFacts();
  }
  for (auto& body : p.bodies) {
    RuleFacts& facts = body.facts;
    facts.local = true;
    facts.reusable = !facts_.overlapsSyntaxError(0, body.rule->range);
    facts.recordedAt = body.rule->range.begin;
    facts.symbol = body.symbol;
    std::uint32_t slot = body.rule == p.fresh ? static_cast<ast::RuleDecl*>(p.replaced)->factsSlot
                         : p.isRun() && body.fresh ? body.slot
                                                   : body.rule->factsSlot;
    if (slot == Patch::kNewSlot) {
      if (!emptied.empty()) {
        slot = emptied.back();
        emptied.pop_back();
      } else {
        slot = static_cast<std::uint32_t>(memo_->rules.size());
        if (memo_->rules.size() == memo_->rules.capacity()) memo_->rules.reserve(memo_->rules.size() * 9 / 8 + 64);
        memo_->rules.emplace_back();
      }
    }
    facts.rule = body.rule;
    body.rule->factsSlot = slot;
    memo_->rules[slot] = std::move(facts);
  }
  memo_->rulesTakenOver = memo_->rules.size() - p.bodies.size() - emptied.size();

  // Passes that read the bodies' graph facts read every rule's edges, renders and snaps in
  // declaration order, as the full analysis adds them; their findings point at the syntax tree,
  // which is current. (The naming pass, say, reads only the symbols.) They are the earlier
  // program's with the replaced bodies' spliced out and the new ones in (kept for the next
  // patch too), or, without those, every rule's gathered again.
  if (p.old.graph.valid) {
    spliceGraphFacts(p);
  } else if (passesRead(p.rerun, kCallGraph | kRenders | kSnaps | kUsePresence)) {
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
  if (memo_->graph.valid) {
    memo_->graph.edges = std::move(facts_.edges);
    memo_->graph.renders = std::move(facts_.renders);
    memo_->graph.snaps = std::move(facts_.snaps);
  }
  sortDiagnostics(program_.diagnostics);
  capFindings();
  memo_->startIsValid = facts_.startIsValid;
  memo_->allModelsLoaded = facts_.allModelsLoaded;
  memo_->unknownRange = unknownRange_;
  memo_->models = options_.models;
  for (int k = 0; k < 3; ++k) memo_->namesByKind[k] = namesByKind_[k];
  memo_->suggestions = suggestionsMade_;
  memo_->maxDiagnosticsPerFile = options_.maxDiagnosticsPerFile;
  memo_->paths = options_.paths;
  // Of what patchable() scans the file for, only the edited declaration is new: it replaced one
  // of its own kind (a rule or an attribute, not an include) in a program without parameter values.
  memo_->patchable = patchableFindings() && (!p.fresh || !declaresValueParameters(*p.fresh));
  for (const ast::RuleDecl* rule : p.run.fresh) memo_->patchable = memo_->patchable && !declaresValueParameters(*rule);
  memo_->patched = true;
}

namespace {

// The earlier entries (`entries`, with the begin of each entry's rule in `rules`), patched in
// place: the entries of each replaced range give way to the new ones of the bodies resolved
// there, in declaration order, and the others move with the edit and are renumbered. No new
// buffer: fresh memory for 60 000 edges costs page faults.
template <class Patched, class T, class EntriesOf, class Renumber>
void splice(const Patched& p, AnalysisMemo& memo, std::vector<T>& entries, std::vector<std::uint32_t>& rules,
            EntriesOf entriesOf, Renumber renumber) {
  struct Place {
    TextRange range;  // earlier text
    std::size_t from, to;  // its entries
  };
  std::vector<Place> places;
  for (const TextRange& range : p.replacedRanges) places.push_back({range, 0, 0});
  if (p.isRun() && p.run.replaced.empty()) places.push_back({p.was, 0, 0});  // a rule pasted: replaces nothing
  std::sort(places.begin(), places.end(), [](const Place& a, const Place& b) { return a.range.begin < b.range.begin; });
  for (Place& place : places) {
    place.from = static_cast<std::size_t>(std::lower_bound(rules.begin(), rules.end(), place.range.begin) - rules.begin());
    place.to = std::max(place.from, static_cast<std::size_t>(std::lower_bound(rules.begin(), rules.end(), place.range.end) - rules.begin()));
  }
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (rules[i] >= p.was.end) rules[i] = static_cast<std::uint32_t>(rules[i] + p.delta);
    renumber(entries[i]);
  }
  std::vector<T> fresh;
  std::vector<std::uint32_t> freshRules;
  for (std::size_t k = places.size(); k-- > 0;) {  // from the last, so that the earlier places stay where they are
    const Place& place = places[k];
    fresh.clear();
    freshRules.clear();
    for (const auto& body : p.bodies)
      if (body.was.begin == place.range.begin && body.was.end == place.range.end)
        if (const RuleFacts* facts = memo.factsOf(*body.rule))
          for (const T& entry : entriesOf(*facts)) {
            fresh.push_back(entry);
            freshRules.push_back(body.rule->range.begin);
          }
    const auto from = static_cast<std::ptrdiff_t>(place.from), to = static_cast<std::ptrdiff_t>(place.to);
    entries.erase(entries.begin() + from, entries.begin() + to);
    entries.insert(entries.begin() + from, fresh.begin(), fresh.end());
    rules.erase(rules.begin() + from, rules.begin() + to);
    rules.insert(rules.begin() + from, freshRules.begin(), freshRules.end());
  }
}

}  // namespace

void Analyzer::spliceGraphFacts(Patch& p) {
  GraphFacts& was = p.old.graph;
  GraphFacts& now = memo_->graph;
  auto id = [&](SymbolId& symbol) {
    for (const auto& [from, to] : p.renumbered)
      if (symbol == from) {
        symbol = to;
        return;
      }
  };
  facts_.edges = std::move(was.edges);
  facts_.renders = std::move(was.renders);
  facts_.snaps = std::move(was.snaps);
  now.edgeRule = std::move(was.edgeRule);
  now.renderRule = std::move(was.renderRule);
  now.snapRule = std::move(was.snapRule);
  splice(p, *memo_, facts_.edges, now.edgeRule, [](const RuleFacts& f) -> const std::vector<CallEdge>& { return f.edges; },
         [&](CallEdge& e) {
           id(e.from);
           id(e.to);
         });
  splice(p, *memo_, facts_.renders, now.renderRule,
         [](const RuleFacts& f) -> const std::vector<RenderSite>& { return f.renders; }, [&](RenderSite& r) {
           id(r.rule);
           id(r.model);
         });
  splice(p, *memo_, facts_.snaps, now.snapRule, [](const RuleFacts& f) -> const std::vector<SnapSite>& { return f.snaps; },
         [&](SnapSite& s) { id(s.rule); });
  facts_.renderCountOfModel.assign(program_.symbols.size(), 0);
  for (const auto& render : facts_.renders)
    if (render.model != kNoSymbol) ++facts_.renderCountOfModel[render.model];
  now.unknownVariables = static_cast<std::size_t>(std::int64_t(was.unknownVariables) + p.unknownVariablesAdded);
  facts_.unknownVariables = now.unknownVariables;
  now.valid = true;
}

void Analyzer::keepGraphFacts() {
  GraphFacts& graph = memo_->graph;
  graph = GraphFacts();
  if (program_.trees.size() != 1) return;
  for (const auto& decl : program_.trees[0].decls) {
    if (decl->kind != ast::DeclKind::Rule) continue;
    const RuleFacts* kept = memo_->factsOf(static_cast<const ast::RuleDecl&>(*decl));
    if (!kept) continue;
    graph.edgeRule.insert(graph.edgeRule.end(), kept->edges.size(), decl->range.begin);
    graph.renderRule.insert(graph.renderRule.end(), kept->renders.size(), decl->range.begin);
    graph.snapRule.insert(graph.snapRule.end(), kept->snaps.size(), decl->range.begin);
  }
  // The rules' facts add up to the program's (resolveRules adds them in declaration order).
  if (graph.edgeRule.size() != facts_.edges.size() || graph.renderRule.size() != facts_.renders.size() ||
      graph.snapRule.size() != facts_.snaps.size()) {
    graph = GraphFacts();
    return;
  }
  graph.edges = std::move(facts_.edges);
  graph.renders = std::move(facts_.renders);
  graph.snaps = std::move(facts_.snaps);
  graph.unknownVariables = facts_.unknownVariables;
  graph.valid = true;
}

}  // namespace mcl::detail

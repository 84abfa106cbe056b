// tryPatch()'s second kind: an edit that replaced a run of rules by another run, so that a rule
// came or went (a word typed before a rule's arrow makes two rules, text after a rule's ';' a
// rule of its own, a rename to a taken name one rule less). The earlier program is patched with
// its symbol table: symbols keep their ids, a new rule's is added at the end, and the last
// symbol takes the slot of one that went (docs/architecture.md, "Symbol ids").
#include <algorithm>

#include "analysis_internal.h"
#include "analysis_patch.h"
#include "analysis_reuse_support.h"

namespace mcl::detail {

using namespace reuse;

namespace {

constexpr int kRules = static_cast<int>(SymbolKind::Rule);
// The symbol that takes a removed one's slot is renumbered in every rule that uses it: a few
// rules at most, or the whole analysis renumbers it.
constexpr std::size_t kMaxUsesRenumbered = 64;

using Renumbering = std::vector<std::pair<SymbolId, SymbolId>>;

SymbolId renumbered(SymbolId id, const Renumbering& map) {
  for (const auto& [from, to] : map)
    if (id == from) return to;
  return id;
}

}  // namespace

bool Analyzer::runPatchApplies(Patch& p) {
  if (freshRunAt_ == kNoRun || !patchPreconditions(p) || p.before.trees.size() != 1 || !p.old.startIsValid) return false;
  Program& before = p.before;
  AnalysisMemo& old = p.old;
  auto& run = p.run;
  for (auto& decl : before.trees[0].decls) {
    if (decl->kind != ast::DeclKind::Rule) return false;
    run.replaced.push_back(static_cast<ast::RuleDecl*>(decl.get()));
  }
  for (ast::Decl* decl : freshRun_) {
    if (decl->kind != ast::DeclKind::Rule) return false;
    run.fresh.push_back(static_cast<ast::RuleDecl*>(decl));
  }
  run.active = true;
  restoreDroppedFindings(before);
  // The run's extent, before and after: its rules' ranges (analysis finds nothing in the space
  // between declarations). No rule replaced (a rule pasted) or none fresh (rules deleted): the
  // empty range where the next declaration begins, which replaces nothing (the positions from
  // there on move by the edit).
  const auto& decls = program_.trees[0].decls;
  const std::size_t first = freshRunAt_;
  const std::size_t after = first + run.fresh.size();
  const std::size_t textNow = program_.files[0]->text.size();
  p.delta = std::int64_t(textNow) - std::int64_t(before.files[0]->text.size());
  const std::uint32_t gapBegin = first == 0 ? 0 : decls[first - 1]->range.end;
  const std::uint32_t gapEndNow = after < decls.size() ? decls[after]->range.begin : static_cast<std::uint32_t>(textNow);
  const auto gapEndBefore = static_cast<std::uint32_t>(std::int64_t(gapEndNow) - p.delta);
  p.was = run.replaced.empty() ? TextRange{gapEndBefore, gapEndBefore}
                               : TextRange{run.replaced.front()->range.begin, run.replaced.back()->range.end};
  p.now = run.fresh.empty() ? TextRange{gapEndNow, gapEndNow}
                            : TextRange{run.fresh.front()->range.begin, run.fresh.back()->range.end};
  if (p.was.begin < gapBegin || p.was.end > gapEndBefore) return false;

  // The earlier rule symbol each replaced rule defined (none for a second definition).
  std::vector<SymbolId> owned;
  for (ast::RuleDecl* rule : run.replaced) {
    const RuleFacts* facts = old.factsOf(*rule);
    if (!facts || !facts->local || usesParameters(*rule)) return false;
    const SymbolId s = before.lookup(SymbolKind::Rule, rule->name);
    owned.push_back(s != kNoSymbol && before.symbols[s].decl == rule ? s : kNoSymbol);
  }
  // What each fresh rule declares, as declareRule() does in source order: the symbol of a
  // replaced rule of its name, a new symbol, or nothing (a second definition).
  std::vector<bool> kept(owned.size(), false);
  for (ast::RuleDecl* rule : run.fresh) {
    if (usesParameters(*rule)) return false;
    Patch::Body body{rule, &p.noFacts, kNoSymbol, p.was, 0, {}, {}, true};
    bool duplicate = false;
    if (!rule->name.empty()) {
      // A name another kind declares resolves across kinds: the whole analysis decides that.
      if (before.symbolsByName[static_cast<int>(SymbolKind::Attribute)].count(rule->name) ||
          before.symbolsByName[static_cast<int>(SymbolKind::Model)].count(rule->name))
        return false;
      const SymbolId s = before.lookup(SymbolKind::Rule, rule->name);
      const auto owner = s == kNoSymbol ? owned.end() : std::find(owned.begin(), owned.end(), s);
      if (owner != owned.end()) {
        const auto i = static_cast<std::size_t>(owner - owned.begin());
        duplicate = kept[i];
        if (!kept[i]) {
          kept[i] = true;
          body.symbol = s;
          body.oldFacts = old.factsOf(*run.replaced[i]);
          body.slot = run.replaced[i]->factsSlot;
        }
      } else if (s != kNoSymbol) {
        // Defined before the run, the fresh rule is the second definition; defined after it, the
        // later one would become so.
        if (before.symbols[s].definition.range.begin >= p.was.begin) return false;
        duplicate = true;
      } else if (std::find(run.added.begin(), run.added.end(), rule->name) != run.added.end()) {
        duplicate = true;
      } else {
        run.added.push_back(rule->name);
      }
    }
    run.duplicate.push_back(duplicate);
    p.bodies.push_back(std::move(body));
  }
  for (std::size_t i = 0; i < owned.size(); ++i) {
    if (kept[i]) continue;
    run.retired.push_back(old.factsOf(*run.replaced[i]));
    if (owned[i] == kNoSymbol) continue;
    if (owned[i] == before.start) return false;  // named outside every body
    run.removed.push_back(owned[i]);
  }
  if (!removalsRenumberFew(p)) return false;

  // The bodies that write a name that came or went, or searched the names, are resolved again.
  std::vector<const std::string*> names;
  for (const SymbolId r : run.removed) names.push_back(&before.symbols[r].name);
  for (const auto& name : run.added) names.push_back(&name);
  std::size_t searches = 0;
  for (const auto& body : p.bodies) searches += body.oldFacts->suggestions;
  for (const RuleFacts* retired : run.retired) searches += retired->suggestions;
  if (!bodiesNaming(p, names, searches)) return false;
  if (!run.replaced.empty()) p.replacedRanges.push_back(p.was);
  for (const auto& body : p.bodies)
    if (!body.fresh) p.replacedRanges.push_back(body.was);
  std::sort(p.replacedRanges.begin(), p.replacedRanges.end(), [](const TextRange& a, const TextRange& b) { return a.begin < b.begin; });
  return findingsAllowPatch(p);
}

bool Analyzer::removalsRenumberFew(const Patch& p) const {
  // Removals go from the highest id down; each moves the table's last symbol into its slot. The
  // moved symbol must be used only in a few rule bodies, the run and the start declaration.
  std::vector<SymbolId> removed = p.run.removed;
  std::sort(removed.rbegin(), removed.rend());
  std::vector<SymbolId> table(p.before.symbols.size());  // slot → earlier id, for the slots that move
  for (SymbolId i = 0; i < table.size(); ++i) table[i] = i;
  const auto& decls = program_.trees[0].decls;
  for (const SymbolId r : removed) {
    const SymbolId last = table.back();
    table.pop_back();
    if (r == table.size()) continue;  // the last itself
    table[r] = last;
    const Symbol& moved = p.before.symbols[last];
    if (moved.uses.size() > kMaxUsesRenumbered) return false;
    for (SourceLocation at : moved.uses) {
      if (at.file != 0) return false;
      if (inside(at, 0, p.was)) continue;
      if (at.range.begin >= p.was.end) shift(at.range, p.delta);
      auto it = std::upper_bound(decls.begin(), decls.end(), at.range.begin,
                                 [](std::uint32_t offset, const std::unique_ptr<ast::Decl>& d) { return offset < d->range.begin; });
      if (it == decls.begin() || !(*std::prev(it))->range.touches(at.range.begin)) return false;
      const ast::DeclKind kind = (*std::prev(it))->kind;
      if (kind != ast::DeclKind::Rule && kind != ast::DeclKind::Start) return false;
      if (kind == ast::DeclKind::Rule && !p.old.factsOf(static_cast<const ast::RuleDecl&>(**std::prev(it)))) return false;
    }
  }
  return true;
}

void Analyzer::declareRun(Patch& p) {
  auto& run = p.run;
  std::vector<std::string> removedNames;
  for (const SymbolId r : run.removed) removedNames.push_back(program_.symbols[r].name);
  std::vector<SymbolId> removed = run.removed;
  std::sort(removed.rbegin(), removed.rend());
  for (const SymbolId r : removed) removeRuleSymbol(p, r);
  for (std::size_t i = 0; i < run.fresh.size(); ++i) {
    ast::RuleDecl& rule = *run.fresh[i];
    Patch::Body& body = *std::find_if(p.bodies.begin(), p.bodies.end(), [&](const Patch::Body& b) { return b.rule == &rule; });
    if (run.duplicate[i]) {
      reportDuplicate(SymbolKind::Rule, rule.name, 0, rule.nameRange);
      continue;
    }
    if (rule.name.empty()) continue;
    if (body.symbol == kNoSymbol) {
      Symbol s;
      s.kind = SymbolKind::Rule;
      s.name = rule.name;
      body.symbol = addSymbol(std::move(s));
      program_.callsOf.emplace_back();
    }
    Symbol& symbol = program_.symbols[body.symbol];
    symbol.definition = {0, rule.nameRange};
    symbol.decl = &rule;
    p.redefined.push_back(body.symbol);
  }
  std::sort(p.redefined.begin(), p.redefined.end());
  p.declarationFindings = std::move(program_.diagnostics);
  program_.diagnostics.clear();
  // The names "did you mean" searches (a copy: the earlier program shares the list).
  if (namesByKind_[kRules] && (!removedNames.empty() || !run.added.empty())) {
    auto names = std::make_shared<std::vector<std::string>>(*namesByKind_[kRules]);
    for (const auto& name : removedNames)
      if (auto at = std::find(names->begin(), names->end(), name); at != names->end()) {
        *at = std::move(names->back());
        names->pop_back();
      }
    names->insert(names->end(), run.added.begin(), run.added.end());
    namesByKind_[kRules] = std::move(names);
  }
}

void Analyzer::removeRuleSymbol(Patch& p, SymbolId removed) {
  const SymbolId last = static_cast<SymbolId>(program_.symbols.size() - 1);
  Renumbering map{{removed, kNoSymbol}};
  if (removed != last) map.push_back({last, removed});
  // Every rule whose facts or tree hold one of the two ids: those they are used in (the bodies
  // using the removed one are resolved again, but their earlier facts are read), the moved
  // rule's own, and the run's replaced rules.
  const auto& decls = program_.trees[0].decls;
  std::vector<ast::RuleDecl*> rules;
  for (const SymbolId id : {removed, last}) {
    const Symbol& s = program_.symbols[id];
    for (SourceLocation at : s.uses) {
      if (at.file != 0 || inside(at, 0, p.was)) continue;
      if (at.range.begin >= p.was.end) shift(at.range, p.delta);
      auto it = std::upper_bound(decls.begin(), decls.end(), at.range.begin,
                                 [](std::uint32_t offset, const std::unique_ptr<ast::Decl>& d) { return offset < d->range.begin; });
      if (it != decls.begin() && (*std::prev(it))->kind == ast::DeclKind::Rule)
        rules.push_back(static_cast<ast::RuleDecl*>(std::prev(it)->get()));
      if (it != decls.begin() && (*std::prev(it))->kind == ast::DeclKind::Start) {
        auto& start = static_cast<ast::StartDecl&>(**std::prev(it));
        start.rule = renumbered(start.rule, map);
      }
    }
    if (s.kind == SymbolKind::Rule && s.decl &&
        std::find(p.run.replaced.begin(), p.run.replaced.end(), s.decl) == p.run.replaced.end())
      rules.push_back(const_cast<ast::RuleDecl*>(static_cast<const ast::RuleDecl*>(s.decl)));
  }
  std::sort(rules.begin(), rules.end());
  rules.erase(std::unique(rules.begin(), rules.end()), rules.end());
  for (ast::RuleDecl* rule : rules)
    if (RuleFacts* facts = p.old.factsOf(*rule)) renumberRule(rule, *facts, map);
  for (ast::RuleDecl* rule : p.run.replaced)
    if (RuleFacts* facts = p.old.factsOf(*rule)) renumberRule(nullptr, *facts, map);

  auto& byName = program_.symbolsByName;
  byName[static_cast<int>(program_.symbols[removed].kind)].erase(program_.symbols[removed].name);
  if (removed != last) {
    program_.symbols[removed] = std::move(program_.symbols[last]);
    const Symbol& moved = program_.symbols[removed];
    byName[static_cast<int>(moved.kind)][moved.name] = removed;
    program_.callsOf[removed] = std::move(program_.callsOf[last]);
    for (auto& site : program_.callsOf[removed])
      if (site.caller == last) site.caller = removed;
    if (program_.start == last) program_.start = removed;
    if (last < unknownRange_.size()) unknownRange_[removed] = unknownRange_[last];
    for (auto& ref : p.before.anchorRefs)
      if (ref.model == last) ref.model = removed;
  }
  program_.symbols.pop_back();
  program_.callsOf.pop_back();
  if (unknownRange_.size() > program_.symbols.size()) unknownRange_.resize(program_.symbols.size());
  for (auto& body : p.bodies) body.symbol = renumbered(body.symbol, map);
  // Composed with the earlier removals, for the position index: earlier id → id now.
  for (const auto& step : map) {
    auto entry = std::find_if(p.renumbered.begin(), p.renumbered.end(), [&](const auto& e) { return e.second == step.first; });
    if (entry != p.renumbered.end()) entry->second = step.second;
    else p.renumbered.push_back(step);
  }
}

void Analyzer::renumberRule(ast::RuleDecl* tree, RuleFacts& facts, const Renumbering& map) {
  auto renumber = [&](SymbolId& id) {
    id = renumbered(id, map);
    return true;
  };
  forEachSymbolIn(facts, renumber);
  std::vector<ast::Expr*> pending;
  if (tree) forEachSymbolIn(*tree, pending, renumber);
}

}  // namespace mcl::detail

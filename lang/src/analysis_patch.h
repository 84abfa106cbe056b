// What tryPatch() works with (analysis_patch.cpp, analysis_patch_run.cpp), from the checks to the
// commit.
#pragma once
#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "analysis_internal.h"
#include "analysis_reuse_support.h"

namespace mcl::detail {

// The edited declaration is a rule or an attribute; the bodies resolved again are that rule, or
// the rules that use that attribute (what resolution reads of an attribute is read through a
// use). Or the edit replaced a run of rules by another run (a rule came or went: a word typed
// before a rule's arrow, text after its ';', a rename to a taken name): then `run` holds both.
struct Analyzer::Patch {
  Patch(Program& earlier, AnalysisMemo& memo) : before(earlier), old(memo) {}
  Program& before;
  AnalysisMemo& old;
  ast::Decl* fresh = nullptr;     // the edited declaration as parsed now (null for a run)
  ast::Decl* replaced = nullptr;  // the declaration it replaces, in the earlier program
  SymbolId declared = kNoSymbol;  // their symbol
  bool renamed = false;           // a rule under a new name: its symbol keeps its slot
  TextRange was, now;       // the edited declaration's range (a run's: from its first rule to its last) before and after the edit
  std::int64_t delta = 0;   // how far everything after it moves
  bool syntaxErrors = false;  // before or after, in the edited rule
  static constexpr std::uint32_t kNewSlot = ~std::uint32_t{0};
  struct Body {
    ast::RuleDecl* rule = nullptr;  // as it is now (the fresh rule, or a rule taken over)
    RuleFacts* oldFacts = nullptr;
    SymbolId symbol = kNoSymbol;
    TextRange was;                  // where it was in the earlier text
    std::size_t findingsInside = 0;  // its earlier findings (replaced)
    std::vector<CallSite> oldCalls;
    RuleFacts facts;                 // of its new resolution
    bool fresh = false;              // parsed anew (the edited rule, or one of the run)
    std::uint32_t slot = kNewSlot;   // a rule of the run: the memo slot of the rule whose symbol it keeps
  };
  std::vector<Body> bodies;  // in source order
  std::vector<TextRange> replacedRanges;  // the edited declaration's and every body's, earlier text, in order
  // An edited attribute: what it was, and the findings of its declaration now.
  Symbol attributeBefore;
  bool unknownRangeBefore = false;
  std::vector<Diagnostic> declarationFindings;
  std::vector<bool> rerun;         // by check pass: runs again after the patch
  bool anyRerun = false;
  std::vector<Diagnostic> parseFindings;
  std::vector<std::uint32_t> newUses;   // by symbol: uses the new bodies added
  std::int64_t unknownVariablesAdded = 0;  // by the new bodies, less the replaced ones'

  // A run of rules replaced by a run of rules. Symbols keep their ids across patches: a rule that
  // came is added at the end of the table, the slot of one that went is taken by the last symbol
  // (so ids are no longer in declaration order; every consumer that shows an order sorts).
  struct Run {
    bool active = false;                   // this patch is one of a run
    std::vector<ast::RuleDecl*> fresh;     // as parsed now, in source order
    std::vector<ast::RuleDecl*> replaced;  // in the earlier program, in source order
    std::vector<bool> duplicate;           // per fresh rule: a second definition of its name (MCL008)
    std::vector<SymbolId> removed;         // earlier rule symbols no fresh rule keeps
    std::vector<std::string> added;        // names the fresh rules declare that were not declared
    std::vector<RuleFacts*> retired;       // the facts of replaced rules no fresh rule takes over
  } run;
  bool isRun() const { return run.active; }
  RuleFacts noFacts;  // the earlier facts of a rule of the run that is new
  std::vector<SymbolId> redefined;  // sorted: symbols whose definition the patch set anew
  // Earlier id → id now (kNoSymbol: gone) of the symbols a run renumbered; every other keeps its id.
  std::vector<std::pair<SymbolId, SymbolId>> renumbered;

  // Whether `at` (earlier text) lies in the edited declaration or in a body resolved again.
  bool inReplaced(const SourceLocation& at) const {
    auto it = std::upper_bound(replacedRanges.begin(), replacedRanges.end(), at.range.begin,
                               [](std::uint32_t offset, const TextRange& r) { return offset < r.begin; });
    return it != replacedRanges.begin() && reuse::inside(at, 0, *std::prev(it));
  }
  Body* bodyHolding(const SourceLocation& at) {
    auto it = std::upper_bound(bodies.begin(), bodies.end(), at.range.begin,
                               [](std::uint32_t offset, const Body& b) { return offset < b.was.begin; });
    return it != bodies.begin() && reuse::inside(at, 0, std::prev(it)->was) ? &*std::prev(it) : nullptr;
  }
  bool isRedefined(SymbolId id) const {
    return id == declared || std::binary_search(redefined.begin(), redefined.end(), id);
  }
};

}  // namespace mcl::detail

// What reanalyze() (analysis_reuse.cpp) and its patch (analysis_patch.cpp) share: forgetting a
// declaration's resolution, and where a rule's facts lie.
#pragma once
#include <cstdint>
#include <vector>

#include "analysis_internal.h"

namespace mcl::detail::reuse {

// Forgets what analysis filled into a declaration taken over, so that it is resolved afresh.
void clearResolution(ast::Decl& decl);

inline void shift(TextRange& range, std::int64_t delta) {
  range.begin = static_cast<std::uint32_t>(range.begin + delta);
  range.end = static_cast<std::uint32_t>(range.end + delta);
}

template <class T>
void append(std::vector<T>& to, const std::vector<T>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

inline bool inside(const SourceLocation& where, FileId file, const TextRange& rule) {
  return where.file == file && where.range.begin >= rule.begin && where.range.end <= rule.end;
}

inline bool overlaps(const SourceLocation& where, FileId file, const TextRange& rule) {
  return where.file == file && where.range.end > rule.begin && where.range.begin < rule.end;
}

// Calls `renumber(SymbolId&)` on every symbol id the facts hold, until it returns false; returns
// whether it never did (kNoSymbol ids are passed too).
template <class Fn>
bool forEachSymbolIn(RuleFacts& facts, Fn&& renumber) {
  bool kept = true;
  for (auto& use : facts.uses) kept = kept && renumber(use.first);
  for (auto& call : facts.calls) kept = kept && renumber(call.caller);
  for (auto& edge : facts.edges) kept = kept && renumber(edge.from) && renumber(edge.to);
  for (auto& render : facts.renders) kept = kept && renumber(render.rule) && renumber(render.model);
  for (auto& snap : facts.snaps) kept = kept && renumber(snap.rule);
  for (auto& anchor : facts.anchors) kept = kept && renumber(anchor.model);
  return kept && renumber(facts.symbol);
}

// The same over the resolution in a rule body's syntax tree (calls' rules and models, every
// expression's symbol), with `pending` as the walk's stack (kept by the caller across bodies).
template <class Fn>
bool forEachSymbolIn(ast::RuleDecl& rule, std::vector<ast::Expr*>& pending, Fn&& renumber) {
  pending.clear();
  bool kept = true;
  auto renumberCall = [&](ast::Call& call) {
    kept = kept && renumber(call.rule) && renumber(call.model);
    for (auto& arg : call.args)
      if (arg) pending.push_back(arg.get());
  };
  for (auto& item : rule.items) {
    if (item.condition) pending.push_back(item.condition.get());
    renumberCall(item.then.call);
    if (item.then.quantity) pending.push_back(item.then.quantity.get());
    if (item.otherwise) {
      renumberCall(item.otherwise->call);
      if (item.otherwise->quantity) pending.push_back(item.otherwise->quantity.get());
    }
  }
  while (!pending.empty() && kept) {
    ast::Expr* e = pending.back();
    pending.pop_back();
    kept = renumber(e->symbol);
    for (auto& child : e->operands)
      if (child) pending.push_back(child.get());
  }
  return kept;
}

// Whether every position the facts hold (findings with their notes and fixes, uses, anchors)
// lies inside `rule`: only then can they move with it.
bool factsInside(const RuleFacts& facts, FileId file, const TextRange& rule);

}  // namespace mcl::detail::reuse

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

// Whether every position the facts hold (findings with their notes and fixes, uses, anchors)
// lies inside `rule`: only then can they move with it.
bool factsInside(const RuleFacts& facts, FileId file, const TextRange& rule);

}  // namespace mcl::detail::reuse

#include "mcl/lang/fixes.h"

#include <algorithm>
#include <numeric>

namespace mcl {

bool editsConflict(const TextEdit& a, const TextEdit& b) {
  if (a.where.file != b.where.file) return false;
  const TextRange& x = a.where.range;
  const TextRange& y = b.where.range;
  if (x.size() == 0 && y.size() == 0) return false;  // two insertions: order decides, no conflict
  if (x.size() == 0) return y.begin < x.begin && x.begin < y.end;
  if (y.size() == 0) return x.begin < y.begin && y.begin < x.end;
  return x.begin < y.end && y.begin < x.end;
}

static bool sameEdit(const TextEdit& a, const TextEdit& b) {
  return a.where == b.where && a.newText == b.newText;
}

EditResult applyEdits(std::string_view text, const std::vector<TextEdit>& edits) {
  EditResult result;
  std::vector<std::size_t> accepted;
  for (std::size_t i = 0; i < edits.size(); ++i) {
    const TextEdit& edit = edits[i];
    const TextRange& r = edit.where.range;
    if (r.begin > r.end || r.end > text.size()) {
      result.rejected.push_back(i);
      continue;
    }
    bool duplicate = false, conflict = false;
    for (std::size_t j : accepted) {
      TextEdit a = edits[j], b = edit;
      a.where.file = b.where.file = 0;  // one text: ignore the file ids
      if (sameEdit(a, b)) duplicate = true;
      else if (editsConflict(a, b)) conflict = true;
    }
    if (duplicate) continue;
    if (conflict) {
      result.rejected.push_back(i);
      continue;
    }
    accepted.push_back(i);
  }
  // By position; equal positions keep the given order (stable sort over acceptance order).
  std::stable_sort(accepted.begin(), accepted.end(), [&](std::size_t a, std::size_t b) {
    return edits[a].where.range.begin < edits[b].where.range.begin;
  });
  std::size_t growth = 0;
  for (std::size_t i : accepted) growth += edits[i].newText.size();
  result.text.reserve(text.size() + growth);
  std::uint32_t copied = 0;
  for (std::size_t i : accepted) {
    const TextRange& r = edits[i].where.range;
    result.text.append(text.substr(copied, r.begin - copied));
    result.text.append(edits[i].newText);
    copied = std::max(copied, r.end);
  }
  result.text.append(text.substr(copied));
  result.applied = accepted.size();
  return result;
}

std::vector<ChosenFix> chooseFixes(const std::vector<Diagnostic>& diagnostics, FixPolicy policy) {
  std::vector<ChosenFix> chosen;
  std::vector<const TextEdit*> taken;
  for (std::size_t d = 0; d < diagnostics.size(); ++d) {
    for (const Fix& fix : diagnostics[d].fixes) {
      if (policy == FixPolicy::SafeOnly && fix.applicability != Applicability::Safe) continue;
      if (fix.edits.empty()) continue;
      bool fits = true;
      for (const TextEdit& edit : fix.edits)
        for (const TextEdit* other : taken)
          if (editsConflict(edit, *other) && !sameEdit(edit, *other)) fits = false;
      // Only the preferred (first allowed) fix is considered: a later one is an alternative
      // reading, not a fallback. A conflicting fix waits for the next round of fixing.
      if (fits) {
        for (const TextEdit& edit : fix.edits) taken.push_back(&edit);
        chosen.push_back({d, &fix});
      }
      break;
    }
  }
  return chosen;
}

std::vector<TextEdit> editsForFile(const std::vector<ChosenFix>& fixes, FileId file) {
  std::vector<TextEdit> edits;
  for (const ChosenFix& chosen : fixes)
    for (const TextEdit& edit : chosen.fix->edits)
      if (edit.where.file == file) edits.push_back(edit);
  return edits;
}

}  // namespace mcl

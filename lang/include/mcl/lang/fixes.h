// Applying fixes (text edits) to source text. `mcl-check --fix`/`--diff` and the language
// server's code actions and source.fixAll use these functions, so every tool fixes alike.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "mcl/lang/diagnostic.h"

namespace mcl {

// Two edits conflict when their ranges overlap, or when one is an insertion strictly inside the
// other's replaced range. Edits that only touch at an end point do not conflict.
bool editsConflict(const TextEdit& a, const TextEdit& b);

struct EditResult {
  std::string text;
  std::size_t applied = 0;             // edits applied (identical duplicates count once)
  std::vector<std::size_t> rejected;   // indices into the input of edits left out: conflicts or out of range
};

// Applies `edits` (all meant for `text`; their `where.file` is not looked at) in one pass.
// Edits are accepted in the order given; one that conflicts with an accepted edit, or reaches past
// the end of the text, is rejected. Accepted edits are applied by position; insertions at the same
// offset keep their given order (stable). An edit identical to an accepted one is a no-op.
EditResult applyEdits(std::string_view text, const std::vector<TextEdit>& edits);

enum class FixPolicy { SafeOnly, SafeAndUnsafe };

struct ChosenFix {
  std::size_t diagnostic;  // index into the diagnostics given
  const Fix* fix;
};

// Chooses, in diagnostic order, the first fix of each diagnostic that `policy` allows, when its
// edits conflict with none chosen before (in any file); a diagnostic whose preferred fix conflicts
// is left for the next round (fix, re-analyse, repeat). The chosen fixes can be applied together.
std::vector<ChosenFix> chooseFixes(const std::vector<Diagnostic>& diagnostics, FixPolicy policy);

// The edits of `fixes` that belong to `file`, in the order the fixes were chosen.
std::vector<TextEdit> editsForFile(const std::vector<ChosenFix>& fixes, FileId file);

}  // namespace mcl

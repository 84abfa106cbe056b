#include "mcl/project/finalize.h"

#include <algorithm>

#include "mcl/lang/codes.h"
#include "mcl/lang/suppressions.h"
#include "mcl/project/policy.h"

namespace mcl::project {
namespace {

bool anySelectorMatches(const std::vector<std::string>& selectors, const std::string& code) {
  return std::any_of(selectors.begin(), selectors.end(),
                     [&](const std::string& s) { return selectorMatches(s, code); });
}

bool isModelAware(std::string_view code) {
  for (Code modelAware : {codes::ModelFileNotFound, codes::ModelFileUnreadable, codes::UnknownAnchor,
                          codes::UnknownShapeKey, codes::ShapeKeyGap, codes::SnapToUnrenderedModel})
    if (code == modelAware.code()) return true;
  return false;
}

// Step 4: --select, then --ignore.
bool selected(const std::string& code, const FinalizeOptions& options) {
  if (!options.select.empty() && !anySelectorMatches(options.select, code)) return false;
  return !anySelectorMatches(options.ignore, code);
}

// Steps 2-4 for one finding; false when it is dropped.
bool keep(Diagnostic& d, const std::vector<std::unique_ptr<SourceFile>>& files, const FinalizeOptions& options) {
  if (d.where.file < files.size() && files[d.where.file] && options.configs) {
    const std::string& path = files[d.where.file]->path;
    if (auto config = options.configs->forFile(path)) {
      if (config->ignores(path)) return false;
      auto severity = config->severityFor(d.code, d.severity);
      if (!severity) return false;
      d.severity = *severity;
    }
  }
  return selected(d.code, options);
}

}  // namespace

void finalize(const std::vector<std::unique_ptr<SourceFile>>& files, const std::vector<ast::File>& trees,
              std::vector<Diagnostic>& diagnostics, const FinalizeOptions& options) {
  // Errors of fixed severity are set aside first, so that no suppression comment covers them (a
  // comment naming only them then suppresses nothing and says so, MCL111) and no configuration
  // ignores them; only --select/--ignore may still drop them, MCL019 never.
  std::vector<Diagnostic> fixed, rest;
  for (Diagnostic& d : diagnostics)
    (hasFixedSeverity(d.code) && d.severity == Severity::Error ? fixed : rest).push_back(std::move(d));
  std::function<bool(std::string_view)> checked;
  if (!options.modelsRead) checked = [](std::string_view code) { return !isModelAware(code); };
  applySuppressions(files, trees, rest, checked);
  diagnostics.clear();
  for (Diagnostic& d : rest)
    if (keep(d, files, options)) diagnostics.push_back(std::move(d));
  for (Diagnostic& d : fixed)
    if (isLockedCode(d.code) || selected(d.code, options)) diagnostics.push_back(std::move(d));
  sortDiagnostics(diagnostics);
}

void finalize(Program& program, const FinalizeOptions& options) {
  finalize(program.files, program.trees, program.diagnostics, options);
}

const Diagnostic* generationBlocker(const std::vector<Diagnostic>& finalized) {
  auto it = std::find_if(finalized.begin(), finalized.end(),
                         [](const Diagnostic& d) { return d.severity == Severity::Error; });
  return it == finalized.end() ? nullptr : &*it;
}

}  // namespace mcl::project

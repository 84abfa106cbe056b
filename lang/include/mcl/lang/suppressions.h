// Suppression comments in MCL source, shared by `mcl-check` and `mcl-lsp`:
//
//   Car -> render(Body);  // mcl-ignore MCL102      the line the comment is on
//   // mcl-ignore MCL101, MCL103                    alone on its line: the next line
//   // mcl-ignore-file MCL1 -- generated file       every line of this file
//
// A comment names one or more codes or code prefixes ("MCL1" = every MCL1xx), separated by commas
// or spaces; `--` starts a free-text reason. A finding is covered when the line its range starts on
// is the suppression's target line. Several own-line suppressions stacked above a line all apply to
// it. A suppression that covers nothing gets MCL111, one without a valid code MCL112.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mcl/lang/ast.h"
#include "mcl/lang/diagnostic.h"
#include "mcl/lang/source.h"

namespace mcl {

struct Suppression {
  struct Entry {
    std::string selector;  // as written, e.g. "MCL101" or "MCL1"
    TextRange range;       // of the selector in the file
  };
  FileId file = kNoFile;
  TextRange comment;           // the whole comment, markers included
  bool wholeFile = false;      // mcl-ignore-file
  std::uint32_t targetLine = 0;  // 0-based line covered (line suppressions only)
  std::vector<Entry> entries;
  TextRange reason;            // after "--"; empty when none
};

// Suppressions written in the comments of `tree` (the parse of `file`). Comments that only mention
// "mcl-ignore" in passing (not as their first word) are ordinary comments.
std::vector<Suppression> findSuppressions(const SourceFile& file, const ast::File& tree);

// Removes every diagnostic covered by a suppression in its own file, then adds MCL111 for each
// selector that covered nothing and MCL112 for malformed ones, each with a safe fix that removes
// it. `files` and `trees` are parallel (as in Program). The result is sorted (sortDiagnostics).
// Run it on the analysis's complete diagnostics, before any filtering by code or configuration,
// so that "suppresses nothing" means the same in every tool.
// `checked` says which codes the analysis could report in this run (default: all); a selector
// none of whose codes was checked (e.g. the model-aware ones when no models are read) is never
// reported as unused.
void applySuppressions(const std::vector<std::unique_ptr<SourceFile>>& files,
                       const std::vector<ast::File>& trees, std::vector<Diagnostic>& diagnostics,
                       const std::function<bool(std::string_view code)>& checked = {});

}  // namespace mcl

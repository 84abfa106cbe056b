// The one step between an analysis and what a tool shows or acts on. Every tool — mcl-check,
// mcl-gen, mcl-lsp and its preview — runs it, so that all of them see the same findings:
//
//   1. suppression comments (mcl-ignore…), told which codes this run could report at all;
//   2. the severity overrides of the configuration that applies to each finding's file;
//   3. the configuration's ignored paths;
//   4. --select / --ignore.
//
// Errors of fixed severity (policy.h) pass steps 1-3 unchanged, and MCL019 step 4 too. `mayGenerate` is the one rule that decides
// whether a program may be generated: no error left after this step.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "mcl/lang/analysis.h"
#include "mcl/lang/ast.h"
#include "mcl/lang/diagnostic.h"
#include "mcl/lang/source.h"
#include "mcl/project/config.h"

namespace mcl::project {

struct FinalizeOptions {
  ConfigResolver* configs = nullptr;  // null: no configuration files
  std::vector<std::string> select;    // code selectors to keep (empty: all)
  std::vector<std::string> ignore;    // code selectors to drop (applied after select)
  // False when the analysis had no model provider: the model-aware codes were not checked, so a
  // suppression of them is not "unused".
  bool modelsRead = true;
};

// Replaces `diagnostics` (the complete findings of one analysis of `files`/`trees`) with what the
// tools report, sorted (sortDiagnostics).
void finalize(const std::vector<std::unique_ptr<SourceFile>>& files, const std::vector<ast::File>& trees,
              std::vector<Diagnostic>& diagnostics, const FinalizeOptions& options);

// finalize() on a program's own findings.
void finalize(Program& program, const FinalizeOptions& options);

// The first error of finalized findings, or null: what stops generation.
const Diagnostic* generationBlocker(const std::vector<Diagnostic>& finalized);
inline bool mayGenerate(const std::vector<Diagnostic>& finalized) { return generationBlocker(finalized) == nullptr; }

}  // namespace mcl::project

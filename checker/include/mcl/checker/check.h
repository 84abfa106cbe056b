// Checking a set of rule files: analysis in parallel, suppressions, configuration, code
// selection, and rounds of fixes. The output formats (report.h) print what this produces.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mcl/project/config.h"
#include "mcl/lang/diagnostic.h"
#include "mcl/lang/fixes.h"
#include "mcl/lang/model_info.h"
#include "mcl/lang/source.h"

namespace mcl::checker {

struct CheckOptions {
  std::vector<std::string> select;  // code selectors to keep (empty: all)
  std::vector<std::string> ignore;  // code selectors to drop (applied after select)
  unsigned jobs = 0;                // 0: one per core
  ModelProvider* models = nullptr;  // null: model-aware checks are skipped
  project::ConfigResolver* configs = nullptr;
  // Where include and model paths may lead; each root file's configuration adds its allowedRoots.
  PathPolicy paths;
};

// Texts that replace the disk contents of some files (absolute paths), e.g. during fix rounds.
using Overlay = std::map<std::string, std::string>;

struct Report {
  // Every file a finding, note or fix refers to, sorted by path; a FileId in the diagnostics
  // indexes this list.
  std::vector<std::shared_ptr<const SourceFile>> files;
  std::vector<Diagnostic> diagnostics;  // deduplicated, sorted by file, offset, code
  std::size_t checkedFiles = 0;         // the rule files asked for
  std::vector<std::string> ioErrors;    // files that could not be read

  std::size_t count(Severity severity) const;
  std::size_t errorsIn(const std::string& path) const;
  const SourceFile* findFile(const std::string& path) const;
};

// Checks `files` (absolute paths). A file included by another checked file is reported through
// its includer only (it usually has no `start` of its own), unless the two include each other.
Report check(const std::vector<std::string>& files, const CheckOptions& options, const Overlay& overlay = {});

struct FixOutcome {
  Overlay original;           // text before fixing, for every file that changed
  Overlay fixed;              // text after fixing
  std::size_t fixesApplied = 0;
  std::vector<std::string> reverted;  // files whose fixes were undone: they introduced errors
  Report report;              // the check of the fixed texts
};

// Applies the fixes `policy` allows, in rounds (fix, re-check) until none is left or `maxRounds`
// is reached. A round that adds errors to a file is undone for that file and its fixing stops,
// so a fixed file never has more errors than before. Nothing is written to disk.
FixOutcome fixFiles(const std::vector<std::string>& files, const CheckOptions& options, FixPolicy policy,
                    int maxRounds = 10);


}  // namespace mcl::checker

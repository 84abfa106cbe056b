// The output formats of mcl-check: text, gcc, json and sarif (schemas in docs/checker.md), and
// the unified diff of --diff. Text and gcc findings are printed by project/render.h, as every tool
// prints them.
#pragma once
#include <optional>
#include <ostream>
#include <string>

#include "mcl/checker/check.h"
#include "mcl/project/render.h"

namespace mcl::checker {

enum class Format { Text, Gcc, Json, Sarif };
std::optional<Format> parseFormat(const std::string& name);

struct OutputOptions {
  Format format = Format::Text;
  bool color = false;         // ANSI colours (text format only)
  std::string baseDirectory;  // paths are shown relative to it when below it (the current folder)
  std::string docsUrl;        // base of the diagnostics documentation, for SARIF help links
  std::size_t fixesApplied = 0;  // --fix: mentioned in the text summary
  bool fixing = false;        // --fix was given (no "run with --fix" hint)
  bool summary = true;        // text format: the closing summary lines
};

void writeReport(std::ostream& out, const Report& report, const OutputOptions& options);

// A unified diff (3 lines of context) from `before` to `after`; empty when they are equal.
std::string unifiedDiff(const std::string& label, const std::string& before, const std::string& after);

}  // namespace mcl::checker

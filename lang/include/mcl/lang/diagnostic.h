// The one diagnostic type every tool prints. Codes are stable and documented in docs/diagnostics.md.
#pragma once
#include <string>
#include <vector>

#include "mcl/lang/source.h"

namespace mcl {

enum class Severity { Error, Warning, Info, Hint };
const char* severityName(Severity severity);  // "error", "warning", "info", "hint"

struct TextEdit {
  SourceLocation where;  // range to replace (empty range = insertion)
  std::string newText;
};

// Safe fixes keep the meaning the author evidently intended and are applied by `--fix`;
// unsafe ones may change behaviour and need `--unsafe-fixes` or an explicit click.
enum class Applicability { Safe, Unsafe };

struct Fix {
  std::string title;
  Applicability applicability = Applicability::Safe;
  std::vector<TextEdit> edits;
};

struct RelatedNote {
  SourceLocation where;
  std::string message;
};

struct Diagnostic {
  std::string code;  // "MCL002"
  Severity severity = Severity::Error;
  SourceLocation where;
  std::string message;
  std::vector<RelatedNote> notes;
  std::vector<Fix> fixes;
};

// Sorts by file, then offset, then code, so every tool prints findings in the same stable order.
void sortDiagnostics(std::vector<Diagnostic>& diagnostics);

}  // namespace mcl

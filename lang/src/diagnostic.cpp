#include "mcl/lang/diagnostic.h"

#include <algorithm>
#include <tuple>

namespace mcl {

const char* severityName(Severity severity) {
  switch (severity) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Info: return "info";
    case Severity::Hint: return "hint";
  }
  return "?";
}

void sortDiagnostics(std::vector<Diagnostic>& diagnostics) {
  // Stable, so that two findings with the same key keep the order the analysis produced them in.
  std::stable_sort(diagnostics.begin(), diagnostics.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.where.file, a.where.range.begin, a.code, a.where.range.end) <
           std::tie(b.where.file, b.where.range.begin, b.code, b.where.range.end);
  });
}

}  // namespace mcl

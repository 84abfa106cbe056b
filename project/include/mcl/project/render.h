// The text and gcc forms of findings, printed the same by every tool (mcl-check's text and gcc
// formats, mcl-gen, mcl-part, mcl-lsp --check):
//
//   gcc:   path:line:col: error[MCL002]: unknown rule 'Whel'
//   text:  the gcc line, the source line with a ^~~ marker, notes (with their excerpts) and the
//          titles of the fixes
//
// Columns are 1-based UTF-8 bytes. Control characters of a rule file never reach the terminal.
#pragma once
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <string_view>

#include "mcl/lang/diagnostic.h"
#include "mcl/lang/source.h"

namespace mcl::project {

enum class RenderStyle { Text, Gcc };

struct RenderOptions {
  RenderStyle style = RenderStyle::Gcc;
  bool color = false;         // ANSI colours (text style only)
  std::string baseDirectory;  // paths are shown relative to it when below it
  std::string tool;           // shown instead of a place for a finding without one ("mcl-gen: …"); empty: nothing
};

// The file a FileId stands for in the findings being printed, or null.
using FileLookup = std::function<const SourceFile*(FileId)>;

void renderDiagnostic(std::ostream& out, const Diagnostic& d, const FileLookup& files, const RenderOptions& options);

// "where: severity[CODE]: message" for a finding whose place is not in a rule file (a part file's
// "path:line:col", or a tool name).
void renderFinding(std::ostream& out, std::string_view where, Severity severity, std::string_view code,
                   std::string_view message);
// The same line as a string, for a tool that writes without streams.
std::string findingLine(std::string_view where, Severity severity, std::string_view code, std::string_view message);

// `path` relative to `base` when it lies below it, else unchanged.
std::string displayPath(const std::string& path, const std::string& base);
// displayPath relative to the current folder.
std::string displayPath(const std::string& path);

// 1-based line and column (UTF-8 bytes) of `offset`.
struct Position {
  std::uint32_t line = 1;
  std::uint32_t column = 1;
};
Position positionOf(const SourceFile& file, std::uint32_t offset);

// `text` with every control character but tab replaced by '?'.
std::string printable(std::string_view text);

}  // namespace mcl::project

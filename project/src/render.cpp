#include "mcl/project/render.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace mcl::project {
namespace {

struct Palette {
  bool on = false;
  const char* paint(const char* code) const { return on ? code : ""; }
  const char* bold() const { return paint("\x1b[1m"); }
  const char* reset() const { return paint("\x1b[0m"); }
  const char* caret() const { return paint("\x1b[1;32m"); }
  const char* severity(Severity s) const {
    switch (s) {
      case Severity::Error: return paint("\x1b[1;31m");
      case Severity::Warning: return paint("\x1b[1;35m");
      default: return paint("\x1b[1;36m");
    }
  }
  const char* note() const { return paint("\x1b[1;36m"); }
};

bool isContinuationByte(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

// The source line of `range` with a `^~~~` marker under it, gcc style.
void writeExcerpt(std::ostream& out, const SourceFile& file, TextRange range, const Palette& palette) {
  std::uint32_t offset = std::min<std::uint32_t>(range.begin, static_cast<std::uint32_t>(file.text.size()));
  std::uint32_t line = file.lines.toLineColumn(offset, ColumnUnit::Utf8Bytes).line;
  std::uint32_t start = file.lines.lineStart(line);
  std::uint32_t end = file.lines.lineEnd(line);
  std::string_view text = std::string_view(file.text).substr(start, end - start);
  char gutter[16];
  std::snprintf(gutter, sizeof gutter, "%5u", line + 1);
  out << gutter << " | " << printable(text) << "\n";
  out << "      | ";
  for (std::uint32_t i = start; i < offset; ++i) {
    char c = file.text[i];
    if (c == '\t') out << '\t';
    else if (!isContinuationByte(c)) out << ' ';
  }
  std::uint32_t markEnd = std::min(std::max(range.end, offset), end);
  out << palette.caret() << '^';
  bool first = true;
  for (std::uint32_t i = offset; i < markEnd; ++i) {
    if (isContinuationByte(file.text[i])) continue;
    if (first) {
      first = false;  // the caret stands for the first character
      continue;
    }
    out << '~';
  }
  out << palette.reset() << "\n";
}

const SourceFile* fileAt(const FileLookup& files, const SourceLocation& where) {
  return where.file == kNoFile || !files ? nullptr : files(where.file);
}

void writeLocation(std::ostream& out, const SourceFile* file, const SourceLocation& where, const RenderOptions& options) {
  if (!file) {
    if (!options.tool.empty()) out << options.tool << ": ";
    return;
  }
  Position p = positionOf(*file, where.range.begin);
  out << displayPath(file->path, options.baseDirectory) << ":" << p.line << ":" << p.column << ": ";
}

}  // namespace

void renderDiagnostic(std::ostream& out, const Diagnostic& d, const FileLookup& files, const RenderOptions& options) {
  const bool text = options.style == RenderStyle::Text;
  Palette palette{options.color && text};
  const SourceFile* file = fileAt(files, d.where);
  out << palette.bold();
  writeLocation(out, file, d.where, options);
  out << palette.reset() << palette.severity(d.severity) << severityName(d.severity) << "[" << d.code << "]"
      << palette.reset() << palette.bold() << ": " << palette.reset() << printable(d.message) << "\n";
  if (!text) return;
  if (file) writeExcerpt(out, *file, d.where.range, palette);
  for (const RelatedNote& note : d.notes) {
    // A note about the finding's own place (or none) needs no second excerpt.
    const SourceFile* noteFile = fileAt(files, note.where);
    if (!noteFile || note.where == d.where) {
      out << "  " << palette.note() << "note" << palette.reset() << ": " << printable(note.message) << "\n";
      continue;
    }
    out << palette.bold();
    writeLocation(out, noteFile, note.where, options);
    out << palette.reset() << palette.note() << "note" << palette.reset() << ": " << printable(note.message) << "\n";
    writeExcerpt(out, *noteFile, note.where.range, palette);
  }
  for (const Fix& fix : d.fixes)
    out << "  " << palette.note() << "help" << palette.reset() << ": " << printable(fix.title) << " ("
        << (fix.applicability == Applicability::Safe ? "safe fix" : "unsafe fix") << ")\n";
}

void renderFinding(std::ostream& out, std::string_view where, Severity severity, std::string_view code,
                   std::string_view message) {
  out << findingLine(where, severity, code, message);
}

std::string findingLine(std::string_view where, Severity severity, std::string_view code, std::string_view message) {
  return printable(where) + ": " + severityName(severity) + "[" + std::string(code) + "]: " + printable(message) + "\n";
}

std::string displayPath(const std::string& path, const std::string& base) {
  if (base.empty()) return path;
  std::string prefix = base.back() == '/' ? base : base + "/";
  if (path.size() > prefix.size() && path.compare(0, prefix.size(), prefix) == 0) return path.substr(prefix.size());
  return path;
}

std::string displayPath(const std::string& path) {
  std::error_code error;
  const auto cwd = std::filesystem::current_path(error);
  return error ? path : displayPath(path, cwd.string());
}

Position positionOf(const SourceFile& file, std::uint32_t offset) {
  LineColumn lc = file.lines.toLineColumn(offset, ColumnUnit::Utf8Bytes);
  return {lc.line + 1, lc.column + 1};
}

// Control characters from a rule file must not reach the terminal (an ESC could rewrite the
// screen): each becomes '?', one column wide like the character it replaces.
std::string printable(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7f) c = '?';
  return out;
}

}  // namespace mcl::project

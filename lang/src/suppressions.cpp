#include "mcl/lang/suppressions.h"

#include <algorithm>
#include <string_view>

#include "mcl/lang/codes.h"

namespace mcl {
namespace {

constexpr std::string_view kLineDirective = "mcl-ignore";
constexpr std::string_view kFileDirective = "mcl-ignore-file";

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

bool onlySpaceBetween(std::string_view text, std::uint32_t from, std::uint32_t to) {
  for (std::uint32_t i = from; i < to; ++i)
    if (!isSpace(text[i])) return false;
  return true;
}

// Parses one comment; false when it is not a suppression.
bool parseComment(const SourceFile& file, const ast::Comment& comment, Suppression& out) {
  std::string_view text = file.text;
  if (comment.range.end > text.size() || comment.range.size() < 2) return false;
  std::uint32_t pos = comment.range.begin + 2;  // after "//" or "/*"
  std::uint32_t end = comment.range.end;
  if (comment.block && end - comment.range.begin >= 4 && text.substr(end - 2, 2) == "*/") end -= 2;
  while (pos < end && isSpace(text[pos])) ++pos;
  std::string_view rest = text.substr(pos, end - pos);
  std::uint32_t directiveLength = 0;
  auto startsWithWord = [&](std::string_view word) {
    return rest.substr(0, word.size()) == word && (rest.size() == word.size() || isSpace(rest[word.size()]) ||
                                                   rest[word.size()] == ',');
  };
  if (startsWithWord(kFileDirective)) {
    out.wholeFile = true;
    directiveLength = static_cast<std::uint32_t>(kFileDirective.size());
  } else if (startsWithWord(kLineDirective)) {
    out.wholeFile = false;
    directiveLength = static_cast<std::uint32_t>(kLineDirective.size());
  } else {
    return false;
  }
  out.file = file.id;
  out.comment = comment.range;
  pos += directiveLength;
  while (pos < end) {
    while (pos < end && (isSpace(text[pos]) || text[pos] == ',')) ++pos;
    if (pos >= end) break;
    if (text.substr(pos, 2) == "--") {
      std::uint32_t reasonBegin = pos + 2;
      while (reasonBegin < end && isSpace(text[reasonBegin])) ++reasonBegin;
      std::uint32_t reasonEnd = end;
      while (reasonEnd > reasonBegin && isSpace(text[reasonEnd - 1])) --reasonEnd;
      out.reason = {reasonBegin, reasonEnd};
      break;
    }
    std::uint32_t tokenBegin = pos;
    while (pos < end && !isSpace(text[pos]) && text[pos] != ',') ++pos;
    out.entries.push_back({std::string(text.substr(tokenBegin, pos - tokenBegin)), {tokenBegin, pos}});
  }
  return true;
}

std::uint32_t lineOf(const SourceFile& file, std::uint32_t offset) {
  return file.lines.toLineColumn(offset, ColumnUnit::Utf8Bytes).line;
}

bool ownLine(const SourceFile& file, const TextRange& comment) {
  return onlySpaceBetween(file.text, file.lines.lineStart(lineOf(file, comment.begin)), comment.begin);
}

// The edit that deletes a whole suppression comment: its line when it stands alone, else the
// comment and the blanks before it.
TextEdit removeComment(const SourceFile& file, const Suppression& s) {
  const std::string_view text = file.text;
  std::uint32_t firstLine = lineOf(file, s.comment.begin);
  std::uint32_t lastLine = lineOf(file, s.comment.end);
  std::uint32_t lastLineEnd = file.lines.lineEnd(lastLine);
  bool aloneAfter = onlySpaceBetween(text, s.comment.end, lastLineEnd);
  TextRange range = s.comment;
  if (ownLine(file, s.comment) && aloneAfter) {
    range.begin = file.lines.lineStart(firstLine);
    range.end = lastLine + 1 < file.lines.lineCount() ? file.lines.lineStart(lastLine + 1)
                                                      : static_cast<std::uint32_t>(text.size());
  } else {
    while (range.begin > 0 && (text[range.begin - 1] == ' ' || text[range.begin - 1] == '\t')) --range.begin;
  }
  return {{file.id, range}, ""};
}

// The edit that removes entry `index` with one neighbouring separator.
TextEdit removeEntry(const Suppression& s, std::size_t index) {
  const auto& entries = s.entries;
  TextRange range = entries[index].range;
  if (index + 1 < entries.size()) range.end = entries[index + 1].range.begin;
  else if (index > 0) range.begin = entries[index - 1].range.end;
  return {{s.file, range}, ""};
}

Diagnostic makeWarning(Code code, SourceLocation where, std::string message, Fix fix) {
  Diagnostic d = makeDiagnostic(code, where, std::move(message));
  d.fixes.push_back(std::move(fix));
  return d;
}

}  // namespace

std::vector<Suppression> findSuppressions(const SourceFile& file, const ast::File& tree) {
  std::vector<Suppression> found;
  for (const ast::Comment& comment : tree.comments) {
    Suppression s;
    if (!parseComment(file, comment, s)) continue;
    if (!s.wholeFile) {
      std::uint32_t line = lineOf(file, comment.range.begin);
      s.targetLine = ownLine(file, comment.range) ? lineOf(file, comment.range.end) + 1 : line;
    }
    found.push_back(std::move(s));
  }
  // Stacked own-line suppressions: one whose target line holds another own-line suppression
  // covers that one's target too. Walk from the bottom so chains resolve in one pass.
  for (std::size_t i = found.size(); i-- > 0;) {
    Suppression& s = found[i];
    if (s.wholeFile || !ownLine(file, s.comment)) continue;
    for (std::size_t j = i + 1; j < found.size(); ++j) {
      const Suppression& next = found[j];
      if (!next.wholeFile && ownLine(file, next.comment) && lineOf(file, next.comment.begin) == s.targetLine) {
        s.targetLine = next.targetLine;
        break;
      }
    }
  }
  return found;
}

void applySuppressions(const std::vector<std::unique_ptr<SourceFile>>& files,
                       const std::vector<ast::File>& trees, std::vector<Diagnostic>& diagnostics,
                       const std::function<bool(std::string_view code)>& checked) {
  // True when some code the selector matches was checked in this run.
  auto anyChecked = [&](const std::string& selector) {
    if (!checked) return true;
    for (const CodeInfo& info : diagnosticCodes())
      if (selectorMatches(selector, info.code) && checked(info.code)) return true;
    return false;
  };
  struct FileSuppressions {
    std::vector<Suppression> list;
    std::vector<std::vector<bool>> used;  // per suppression, per entry
  };
  std::vector<FileSuppressions> perFile(files.size());
  for (std::size_t f = 0; f < files.size() && f < trees.size(); ++f) {
    if (!files[f]) continue;
    perFile[f].list = findSuppressions(*files[f], trees[f]);
    for (const auto& s : perFile[f].list) perFile[f].used.emplace_back(s.entries.size(), false);
  }

  // Marks every entry that covers `d`; true when at least one does.
  auto cover = [&](const Diagnostic& d, bool markUsed) {
    if (d.where.file >= perFile.size() || !files[d.where.file]) return false;
    FileSuppressions& fs = perFile[d.where.file];
    if (fs.list.empty()) return false;
    std::uint32_t line = lineOf(*files[d.where.file], d.where.range.begin);
    bool covered = false;
    for (std::size_t i = 0; i < fs.list.size(); ++i) {
      const Suppression& s = fs.list[i];
      if (!s.wholeFile && s.targetLine != line) continue;
      for (std::size_t e = 0; e < s.entries.size(); ++e) {
        const std::string& selector = s.entries[e].selector;
        if (!isKnownSelector(selector) || !selectorMatches(selector, d.code)) continue;
        covered = true;
        if (markUsed) fs.used[i][e] = true;
      }
    }
    return covered;
  };

  diagnostics.erase(std::remove_if(diagnostics.begin(), diagnostics.end(),
                                   [&](const Diagnostic& d) { return cover(d, true); }),
                    diagnostics.end());

  std::vector<Diagnostic> added;
  for (std::size_t f = 0; f < perFile.size(); ++f) {
    const FileSuppressions& fs = perFile[f];
    for (std::size_t i = 0; i < fs.list.size(); ++i) {
      const Suppression& s = fs.list[i];
      const SourceFile& file = *files[f];
      const char* directive = s.wholeFile ? "mcl-ignore-file" : "mcl-ignore";
      if (s.entries.empty()) {
        added.push_back(makeWarning(codes::InvalidSuppression, {file.id, s.comment},
                                    std::string("'") + directive + "' names no code; write the codes it suppresses, e.g. '// " +
                                        directive + " MCL101'",
                                    {"remove the empty suppression", Applicability::Safe, {removeComment(file, s)}}));
        continue;
      }
      // An entry stays when it is valid and covered something, or suppresses the suppression
      // warnings themselves (judged by `cover` below, never reported as unused).
      auto stays = [&](std::size_t e) {
        const std::string& selector = s.entries[e].selector;
        return isKnownSelector(selector) && (fs.used[i][e] || selectorMatches(selector, codes::UnusedSuppression.code()) ||
                                             selectorMatches(selector, codes::InvalidSuppression.code()) || !anyChecked(selector));
      };
      std::size_t remaining = 0;
      for (std::size_t e = 0; e < s.entries.size(); ++e)
        if (stays(e)) ++remaining;
      for (std::size_t e = 0; e < s.entries.size(); ++e) {
        if (stays(e)) continue;
        const Suppression::Entry& entry = s.entries[e];
        bool known = isKnownSelector(entry.selector);
        Fix fix;
        fix.applicability = Applicability::Safe;
        if (remaining == 0) {
          fix.title = "remove the suppression comment";
          fix.edits.push_back(removeComment(file, s));
        } else {
          fix.title = "remove '" + entry.selector + "' from the suppression";
          fix.edits.push_back(removeEntry(s, e));
        }
        std::string message;
        if (!known) {
          message = "'" + entry.selector + "' in '" + directive + "' is not a diagnostic code or a prefix of one";
          added.push_back(makeWarning(codes::InvalidSuppression, {file.id, entry.range}, std::move(message), std::move(fix)));
        } else {
          if (s.wholeFile)
            message = "'" + std::string(directive) + " " + entry.selector + "' suppresses nothing: no " +
                      entry.selector + " finding in this file";
          else
            message = "'" + std::string(directive) + " " + entry.selector + "' suppresses nothing: no " +
                      entry.selector + " finding on line " + std::to_string(s.targetLine + 1);
          added.push_back(makeWarning(codes::UnusedSuppression, {file.id, entry.range}, std::move(message), std::move(fix)));
        }
      }
    }
  }
  for (Diagnostic& d : added)
    if (!cover(d, false)) diagnostics.push_back(std::move(d));
  sortDiagnostics(diagnostics);
}

}  // namespace mcl

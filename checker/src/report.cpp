#include "mcl/checker/report.h"

#include <algorithm>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "mcl/lang/codes.h"
#include "mcl/project/version.h"

namespace mcl::checker {
namespace {

using project::displayPath;
using project::Position;
using project::positionOf;

using nlohmann::ordered_json;

std::string plural(std::size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

const SourceFile* fileOf(const Report& report, const SourceLocation& where) {
  return where.file < report.files.size() ? report.files[where.file].get() : nullptr;
}

std::size_t countFixable(const Report& report, Applicability applicability) {
  return static_cast<std::size_t>(std::count_if(report.diagnostics.begin(), report.diagnostics.end(), [&](const Diagnostic& d) {
    return !d.fixes.empty() && d.fixes.front().applicability == applicability;
  }));
}

void writeText(std::ostream& out, const Report& report, const OutputOptions& options, bool excerpts) {
  project::RenderOptions render;
  render.style = excerpts ? project::RenderStyle::Text : project::RenderStyle::Gcc;
  render.color = options.color && excerpts;
  render.baseDirectory = options.baseDirectory;
  auto files = [&report](FileId id) { return id < report.files.size() ? report.files[id].get() : nullptr; };
  for (const Diagnostic& d : report.diagnostics) project::renderDiagnostic(out, d, files, render);
  const char* bold = render.color ? "\x1b[1m" : "";
  const char* reset = render.color ? "\x1b[0m" : "";
  if (!excerpts || !options.summary) return;
  if (options.fixing) out << "fixed " << plural(options.fixesApplied, "finding") << "\n";
  out << bold << plural(report.count(Severity::Error), "error") << ", "
      << plural(report.count(Severity::Warning), "warning") << " in " << plural(report.checkedFiles, "file")
      << reset << "\n";
  if (!options.fixing) {
    std::size_t safe = countFixable(report, Applicability::Safe);
    std::size_t unsafe = countFixable(report, Applicability::Unsafe);
    if (safe) out << plural(safe, "finding") << (safe == 1 ? " has" : " have") << " a safe fix (run with --fix)\n";
    if (unsafe)
      out << plural(unsafe, "finding") << (unsafe == 1 ? " has" : " have")
          << " an unsafe fix (run with --fix --unsafe-fixes)\n";
  }
}

ordered_json jsonPosition(const SourceFile& file, std::uint32_t offset) {
  Position p = positionOf(file, offset);
  return {{"offset", offset}, {"line", p.line}, {"column", p.column}};
}

ordered_json jsonLocation(const Report& report, const SourceLocation& where, const OutputOptions& options) {
  const SourceFile* file = fileOf(report, where);
  if (!file) return nullptr;
  return {{"path", displayPath(file->path, options.baseDirectory)},
          {"range", {{"start", jsonPosition(*file, where.range.begin)}, {"end", jsonPosition(*file, where.range.end)}}}};
}

void writeJson(std::ostream& out, const Report& report, const OutputOptions& options) {
  ordered_json files = ordered_json::array();
  for (const auto& file : report.files) {
    std::size_t errors = 0, warnings = 0;
    for (const auto& d : report.diagnostics) {
      if (d.where.file != file->id) continue;
      errors += d.severity == Severity::Error;
      warnings += d.severity == Severity::Warning;
    }
    files.push_back({{"path", displayPath(file->path, options.baseDirectory)}, {"errors", errors}, {"warnings", warnings}});
  }
  ordered_json diagnostics = ordered_json::array();
  for (const Diagnostic& d : report.diagnostics) {
    ordered_json item = {{"code", d.code}, {"severity", severityName(d.severity)}};
    ordered_json where = jsonLocation(report, d.where, options);
    item["path"] = where.is_null() ? ordered_json(nullptr) : where["path"];
    item["range"] = where.is_null() ? ordered_json(nullptr) : where["range"];
    item["message"] = d.message;
    ordered_json notes = ordered_json::array();
    for (const RelatedNote& note : d.notes) {
      ordered_json n = {{"message", note.message}};
      ordered_json loc = jsonLocation(report, note.where, options);
      n["path"] = loc.is_null() ? ordered_json(nullptr) : loc["path"];
      n["range"] = loc.is_null() ? ordered_json(nullptr) : loc["range"];
      notes.push_back(std::move(n));
    }
    item["notes"] = std::move(notes);
    ordered_json fixes = ordered_json::array();
    for (const Fix& fix : d.fixes) {
      ordered_json edits = ordered_json::array();
      for (const TextEdit& edit : fix.edits) {
        ordered_json e = jsonLocation(report, edit.where, options);
        if (e.is_null()) continue;
        e["newText"] = edit.newText;
        edits.push_back(std::move(e));
      }
      fixes.push_back({{"title", fix.title},
                       {"applicability", fix.applicability == Applicability::Safe ? "safe" : "unsafe"},
                       {"edits", std::move(edits)}});
    }
    item["fixes"] = std::move(fixes);
    diagnostics.push_back(std::move(item));
  }
  ordered_json document = {
      {"version", 1},
      {"tool", {{"name", "mcl-check"}, {"version", project::kVersion}}},
      {"summary",
       {{"files", report.checkedFiles},
        {"errors", report.count(Severity::Error)},
        {"warnings", report.count(Severity::Warning)},
        {"infos", report.count(Severity::Info)},
        {"hints", report.count(Severity::Hint)},
        {"fixesApplied", options.fixesApplied}}},
      {"files", std::move(files)},
      {"diagnostics", std::move(diagnostics)},
  };
  out << document.dump(2, ' ', false, ordered_json::error_handler_t::replace) << "\n";
}

const char* sarifLevel(Severity s) {
  switch (s) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    default: return "note";
  }
}

std::string lowerCase(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

void writeSarif(std::ostream& out, const Report& report, const OutputOptions& options) {
  const std::string base = options.baseDirectory.empty() || options.baseDirectory.back() == '/'
                               ? options.baseDirectory
                               : options.baseDirectory + "/";
  auto artifactLocation = [&](const SourceFile& file) -> ordered_json {
    std::string shown = displayPath(file.path, options.baseDirectory);
    if (shown != file.path) return {{"uri", percentEncodePath(shown)}, {"uriBaseId", "SRCROOT"}};
    return {{"uri", "file://" + percentEncodePath(file.path)}};
  };
  auto region = [&](const SourceFile& file, TextRange range) -> ordered_json {
    LineColumn a = file.lines.toLineColumn(range.begin, ColumnUnit::Utf16CodeUnits);
    LineColumn b = file.lines.toLineColumn(range.end, ColumnUnit::Utf16CodeUnits);
    return {{"startLine", a.line + 1}, {"startColumn", a.column + 1}, {"endLine", b.line + 1}, {"endColumn", b.column + 1}};
  };
  // Result locations carry the source text (snippet) and its whole lines (contextRegion), so a
  // viewer can show the finding without the checkout.
  auto physical = [&](const SourceLocation& where) -> ordered_json {
    const SourceFile* file = fileOf(report, where);
    if (!file) return nullptr;
    ordered_json r = region(*file, where.range);
    std::string_view text = file->text;
    r["snippet"] = {{"text", std::string(text.substr(where.range.begin, where.range.size()))}};
    std::uint32_t firstLine = file->lines.toLineColumn(where.range.begin, ColumnUnit::Utf8Bytes).line;
    std::uint32_t lastLine = file->lines.toLineColumn(where.range.end, ColumnUnit::Utf8Bytes).line;
    TextRange lines{file->lines.lineStart(firstLine), file->lines.lineEnd(lastLine)};
    ordered_json location = {{"artifactLocation", artifactLocation(*file)}, {"region", std::move(r)}};
    if (lines != where.range) {  // a context region must be larger than the region
      ordered_json context = region(*file, lines);
      context["snippet"] = {{"text", std::string(text.substr(lines.begin, lines.size()))}};
      location["contextRegion"] = std::move(context);
    }
    return location;
  };

  ordered_json rules = ordered_json::array();
  const auto& codes = diagnosticCodes();
  for (const CodeInfo& info : codes) {
    std::string help = options.docsUrl + "diagnostics.md#" + lowerCase(info.code);
    rules.push_back({{"id", info.code},
                     {"name", info.name},
                     {"shortDescription", {{"text", std::string(info.title) + "."}}},
                     {"fullDescription", {{"text", std::string(info.code) + ": " + info.title + ". See " + help + "."}}},
                     {"helpUri", help},
                     {"help", {{"text", std::string(info.title) + ": see " + help},
                               {"markdown", "[" + std::string(info.code) + "](" + help + "): " + info.title}}},
                     {"defaultConfiguration", {{"level", sarifLevel(info.severity)}}}});
  }
  auto ruleIndex = [&](const std::string& code) -> long {
    for (std::size_t i = 0; i < codes.size(); ++i)
      if (code == codes[i].code) return static_cast<long>(i);
    return -1;
  };

  ordered_json results = ordered_json::array();
  for (const Diagnostic& d : report.diagnostics) {
    std::string message = d.message;
    if (!message.empty() && message.back() != '.' && message.back() != '?' && message.back() != '!') message += ".";
    ordered_json result = {{"ruleId", d.code}};
    long index = ruleIndex(d.code);
    if (index >= 0) result["ruleIndex"] = index;
    result["level"] = sarifLevel(d.severity);
    result["message"] = {{"text", message}};
    ordered_json location = physical(d.where);
    result["locations"] = ordered_json::array();
    if (!location.is_null()) result["locations"].push_back({{"physicalLocation", location}});
    ordered_json related = ordered_json::array();
    int id = 0;
    for (const RelatedNote& note : d.notes) {
      ordered_json loc = physical(note.where);
      if (loc.is_null()) continue;
      related.push_back({{"id", id++}, {"physicalLocation", loc}, {"message", {{"text", note.message}}}});
    }
    if (!related.empty()) result["relatedLocations"] = std::move(related);
    ordered_json fixes = ordered_json::array();
    for (const Fix& fix : d.fixes) {
      std::map<FileId, ordered_json> changes;
      for (const TextEdit& edit : fix.edits) {
        const SourceFile* file = fileOf(report, edit.where);
        if (!file) continue;
        ordered_json replacement = {{"deletedRegion", region(*file, edit.where.range)}};
        if (!edit.newText.empty()) replacement["insertedContent"] = {{"text", edit.newText}};
        auto& change = changes[file->id];
        if (change.is_null()) change = {{"artifactLocation", artifactLocation(*file)}, {"replacements", ordered_json::array()}};
        change["replacements"].push_back(std::move(replacement));
      }
      if (changes.empty()) continue;
      ordered_json artifactChanges = ordered_json::array();
      for (auto& [fileId, change] : changes) artifactChanges.push_back(std::move(change));
      std::string title = fix.title + (fix.applicability == Applicability::Safe ? " (safe fix)" : " (unsafe fix)");
      fixes.push_back({{"description", {{"text", title}}}, {"artifactChanges", std::move(artifactChanges)}});
    }
    if (!fixes.empty()) result["fixes"] = std::move(fixes);
    results.push_back(std::move(result));
  }

  ordered_json run = {
      {"tool",
       {{"driver",
         {{"name", "mcl-check"},
          {"version", project::kVersion},
          {"semanticVersion", project::kVersion},
          {"informationUri", options.docsUrl + "checker.md"},
          {"rules", std::move(rules)}}}}},
  };
  if (!base.empty()) run["originalUriBaseIds"] = {{"SRCROOT", {{"uri", "file://" + percentEncodePath(base)}}}};
  run["columnKind"] = "utf16CodeUnits";
  run["results"] = std::move(results);
  ordered_json document = {
      {"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
      {"version", "2.1.0"},
      {"runs", ordered_json::array({std::move(run)})},
  };
  out << document.dump(2, ' ', false, ordered_json::error_handler_t::replace) << "\n";
}

}  // namespace

std::optional<Format> parseFormat(const std::string& name) {
  if (name == "text") return Format::Text;
  if (name == "gcc") return Format::Gcc;
  if (name == "json") return Format::Json;
  if (name == "sarif") return Format::Sarif;
  return std::nullopt;
}

void writeReport(std::ostream& out, const Report& report, const OutputOptions& options) {
  switch (options.format) {
    case Format::Text: writeText(out, report, options, true); break;
    case Format::Gcc: writeText(out, report, options, false); break;
    case Format::Json: writeJson(out, report, options); break;
    case Format::Sarif: writeSarif(out, report, options); break;
  }
}

}  // namespace mcl::checker

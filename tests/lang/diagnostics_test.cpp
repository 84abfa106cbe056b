// The fixture runner: every tests/lang/fixtures/**/*.mcl (except `_*.mcl`, which are only included)
// is analysed, and its findings must equal the annotations written in the fixture files.
//
// Annotation forms (a line of its own; it refers to the nearest line above that is not one):
//   //    ^^^^ error[MCL002]: text      carets under the exact byte columns of the range
//   // @4-9 warning[MCL101]: text       byte columns 4 to 9 (half-open); @4-4 is an empty range
//   // @eof error[MCL009]: text         the empty range at the end of the file
// `text` must occur in the message. Nothing else may be reported: no extra, none missing.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <catch2/catch.hpp>

#include "fixture_support.h"
#include "mcl/lang/analysis.h"
#include "mcl/lang/codes.h"
#include "mcl/lang/fixes.h"

namespace fs = std::filesystem;

namespace {

struct Expected {
  std::string code;
  std::string severity;
  mcl::TextRange range;
  std::string text;
  std::uint32_t line = 0;  // 1-based, of the annotation, for messages
  bool matched = false;
};

const std::regex& annotationPattern() {
  static const std::regex pattern(R"(^(\s*)//(\s*)(\^+|@eof|@(\d+)-(\d+))\s+(error|warning|info|hint)\[(MCL\d{3})\]:\s*(.*?)\s*$)");
  return pattern;
}

bool isAnnotation(const std::string& line) { return std::regex_match(line, annotationPattern()); }

std::vector<Expected> readAnnotations(const mcl::SourceFile& file) {
  std::vector<Expected> out;
  std::istringstream in(file.text);
  std::string line;
  std::uint32_t lineNumber = 0, lineStart = 0, targetStart = 0;
  bool haveTarget = false;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (std::regex_match(line, m, annotationPattern())) {
      Expected e;
      e.severity = m[6];
      e.code = m[7];
      e.text = m[8];
      e.line = lineNumber + 1;
      const std::string marker = m[3];
      if (marker == "@eof") {
        const auto end = static_cast<std::uint32_t>(file.text.size());
        e.range = {end, end};
      } else if (marker[0] == '@') {
        e.range = {targetStart + static_cast<std::uint32_t>(std::stoul(m[4])),
                   targetStart + static_cast<std::uint32_t>(std::stoul(m[5]))};
      } else {
        const auto column = static_cast<std::uint32_t>(m.position(3));
        e.range = {targetStart + column, targetStart + column + static_cast<std::uint32_t>(marker.size())};
      }
      if (haveTarget || marker == "@eof") out.push_back(e);
    } else {
      targetStart = lineStart;
      haveTarget = true;
    }
    lineStart += static_cast<std::uint32_t>(line.size()) + 1;
    ++lineNumber;
  }
  return out;
}

std::string position(const mcl::SourceFile& file, mcl::TextRange range) {
  auto begin = file.lines.toLineColumn(range.begin, mcl::ColumnUnit::Utf8Bytes);
  auto end = file.lines.toLineColumn(range.end, mcl::ColumnUnit::Utf8Bytes);
  return fs::path(file.path).filename().string() + ":" + std::to_string(begin.line + 1) + ":" +
         std::to_string(begin.column) + "-" + (end.line != begin.line ? std::to_string(end.line + 1) + ":" : "") +
         std::to_string(end.column);
}


}  // namespace

TEST_CASE("every fixture reports exactly its annotated findings", "[fixtures]") {
  const auto roots = mcl::test::fixtureRoots();
  REQUIRE(roots.size() >= 20);
  for (const auto& root : roots) {
    DYNAMIC_SECTION(fs::relative(root, MCL_SOURCE_DIR).string()) {
      mcl::FileSystemLoader loader;
      mcl::test::JsonModelProvider models;
      mcl::AnalysisOptions options;
      options.models = &models;
      auto program = mcl::analyze(root.string(), loader, options);
      std::vector<std::vector<Expected>> expected;
      for (const auto& file : program->files) expected.push_back(readAnnotations(*file));

      std::vector<std::string> unexpected;
      for (const auto& d : program->diagnostics) {
        REQUIRE(d.where.file < program->files.size());
        auto& candidates = expected[d.where.file];
        auto match = std::find_if(candidates.begin(), candidates.end(), [&](const Expected& e) {
          return !e.matched && e.code == d.code && e.severity == mcl::severityName(d.severity) && e.range == d.where.range &&
                 d.message.find(e.text) != std::string::npos;
        });
        if (match != candidates.end()) {
          match->matched = true;
          continue;
        }
        unexpected.push_back(position(program->file(d.where.file), d.where.range) + ": " +
                             mcl::severityName(d.severity) + "[" + d.code + "]: " + d.message);
      }
      std::vector<std::string> missing;
      for (std::size_t f = 0; f < expected.size(); ++f)
        for (const auto& e : expected[f])
          if (!e.matched)
            missing.push_back(position(program->file(static_cast<mcl::FileId>(f)), e.range) + " (annotation line " +
                              std::to_string(e.line) + "): " + e.severity + "[" + e.code + "]: " + e.text);
      // Each finding's code is in the code table, with the table's severity.
      for (const auto& d : program->diagnostics) {
        const mcl::CodeInfo* info = mcl::findCode(d.code);
        INFO(d.code);
        REQUIRE(info);
        CHECK(info->severity == d.severity);
      }
      for (const auto& u : unexpected) UNSCOPED_INFO("reported but not annotated: " << u);
      for (const auto& m : missing) UNSCOPED_INFO("annotated but not reported: " << m);
      CHECK(unexpected.empty());
      CHECK(missing.empty());
    }
  }
}

TEST_CASE("the fixtures cover every code the analysis can report, positive and clean", "[fixtures]") {
  std::set<std::string> annotated;
  bool clean = false;
  for (const auto& root : mcl::test::fixtureRoots()) {
    std::ifstream in(root);
    std::stringstream text;
    text << in.rdbuf();
    mcl::SourceFile file(0, root.string(), text.str());
    auto annotations = readAnnotations(file);
    for (const auto& a : annotations) annotated.insert(a.code);
    clean = clean || annotations.empty();
  }
  CHECK(clean);
  for (const char* code : {"MCL001", "MCL002", "MCL003", "MCL004", "MCL005", "MCL006", "MCL007", "MCL008", "MCL009",
                           "MCL010", "MCL011", "MCL012", "MCL013", "MCL014", "MCL015", "MCL016", "MCL017", "MCL018", "MCL019",
                           "MCL101", "MCL102", "MCL103", "MCL104", "MCL105", "MCL106", "MCL107", "MCL108", "MCL109",
                           "MCL110"}) {
    INFO(code);
    CHECK(annotated.count(code) == 1);
  }
}

TEST_CASE("every annotated code has a section in docs/diagnostics.md", "[fixtures][docs]") {
  std::ifstream in(fs::path(MCL_SOURCE_DIR) / "docs/diagnostics.md");
  REQUIRE(in);
  std::stringstream docs;
  docs << in.rdbuf();
  std::set<std::string> codes;
  for (const auto& root : mcl::test::fixtureRoots()) {
    std::ifstream fixture(root);
    std::stringstream text;
    text << fixture.rdbuf();
    mcl::SourceFile file(0, root.string(), text.str());
    for (const auto& a : readAnnotations(file)) codes.insert(a.code);
  }
  for (const auto& code : codes) {
    INFO(code);
    CHECK(docs.str().find("\n## " + code + " — ") != std::string::npos);
  }
}

TEST_CASE("every code of the table is documented with a bad and a good example", "[docs]") {
  std::ifstream in(fs::path(MCL_SOURCE_DIR) / "docs/diagnostics.md");
  REQUIRE(in);
  std::stringstream read;
  read << in.rdbuf();
  const std::string docs = read.str();
  REQUIRE(mcl::diagnosticCodes().size() > 30);
  for (const mcl::CodeInfo& info : mcl::diagnosticCodes()) {
    INFO(info.code);
    const std::size_t heading = docs.find("\n## " + std::string(info.code) + " — ");
    REQUIRE(heading != std::string::npos);
    const std::size_t next = docs.find("\n## ", heading + 1);
    const std::string section = docs.substr(heading, next == std::string::npos ? std::string::npos : next - heading);
    // "Bad:" (what triggers it), then "Good:" (what to write instead).
    const std::size_t bad = section.find("Bad:");
    CHECK(bad != std::string::npos);
    CHECK(section.find("Good:", bad == std::string::npos ? 0 : bad) != std::string::npos);
  }
}

TEST_CASE("annotations are read with exact columns", "[fixtures]") {
  mcl::SourceFile file(0, "/x/a.mcl",
                       "Car -> render(Hood);\n"
                       "//            ^^^^ error[MCL003]: unknown model\n"
                       "// @0-3 warning[MCL101]: unreachable\n"
                       "// @eof error[MCL009]: no start\n");
  auto annotations = readAnnotations(file);
  REQUIRE(annotations.size() == 3);
  CHECK(annotations[0].range == mcl::TextRange{14, 18});
  CHECK(annotations[0].code == "MCL003");
  CHECK(annotations[0].text == "unknown model");
  CHECK(annotations[1].range == mcl::TextRange{0, 3});
  CHECK(annotations[1].severity == "warning");
  const auto end = static_cast<std::uint32_t>(file.text.size());
  CHECK(annotations[2].range == mcl::TextRange{end, end});
  CHECK_FALSE(isAnnotation("// a plain comment ^^^"));
}

// The files of a program as fixed in memory; everything else from the disk.
class OverlayLoader final : public mcl::SourceLoader {
 public:
  std::map<std::string, std::string> files;
  std::optional<std::string> read(const std::string& path) override {
    auto it = files.find(path);
    if (it != files.end()) return it->second;
    return disk_.read(path);
  }

 private:
  mcl::FileSystemLoader disk_;
};

TEST_CASE("applying the safe fixes of a fixture adds no error", "[fixtures][fixes]") {
  for (const auto& root : mcl::test::fixtureRoots()) {
    DYNAMIC_SECTION(fs::relative(root, MCL_SOURCE_DIR).string()) {
      mcl::FileSystemLoader disk;
      mcl::test::JsonModelProvider models;
      mcl::AnalysisOptions options;
      options.models = &models;
      auto before = mcl::analyze(root.string(), disk, options);
      const auto chosen = mcl::chooseFixes(before->diagnostics, mcl::FixPolicy::SafeOnly);
      if (chosen.empty()) continue;
      OverlayLoader fixed;
      for (const auto& file : before->files)
        fixed.files[file->path] = mcl::applyEdits(file->text, mcl::editsForFile(chosen, file->id)).text;
      auto after = mcl::analyze(root.string(), fixed, options);
      std::map<std::string, int> errorsBefore, errorsAfter;
      for (const auto& d : before->diagnostics)
        if (d.severity == mcl::Severity::Error) ++errorsBefore[d.code];
      for (const auto& d : after->diagnostics)
        if (d.severity == mcl::Severity::Error) ++errorsAfter[d.code];
      for (const auto& [code, count] : errorsAfter) {
        INFO(code << " after the fixes");
        CHECK(count <= errorsBefore[code]);
      }
      std::size_t totalBefore = 0, totalAfter = 0;
      for (const auto& [code, count] : errorsBefore) totalBefore += count;
      for (const auto& [code, count] : errorsAfter) totalAfter += count;
      CHECK(totalAfter < totalBefore + (totalBefore == 0 ? 1 : 0));
    }
  }
}

TEST_CASE("the fix test above has fixtures to work on", "[fixtures][fixes]") {
  std::size_t withSafeFixes = 0;
  for (const auto& root : mcl::test::fixtureRoots()) {
    mcl::FileSystemLoader disk;
    mcl::test::JsonModelProvider models;
    mcl::AnalysisOptions options;
    options.models = &models;
    auto program = mcl::analyze(root.string(), disk, options);
    if (!mcl::chooseFixes(program->diagnostics, mcl::FixPolicy::SafeOnly).empty()) ++withSafeFixes;
  }
  CHECK(withSafeFixes >= 8);
}

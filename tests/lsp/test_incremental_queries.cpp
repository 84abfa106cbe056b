// The editor's answers after a keystroke must be those a fresh analysis of the same text gives:
// one workspace follows random keystrokes (each typed and often undone, as a user does) and is
// compared after every edit with a workspace that opens the edited text anew: diagnostics, and
// hover on the edited line and across the file. The keystrokes cover what makes the incremental
// path fall back or patch: renames, `->`, attribute and model lines, includes, syntax errors.
#include <catch2/catch.hpp>

#include <cctype>
#include <random>
#include <sstream>
#include <string>

#include "mcl/lsp/workspace.h"

namespace {

using namespace mcl;
using namespace mcl::lsp;

const std::string kPath = "/incremental/vehicle.mcl";

std::string generated(int rules) {
  std::string text = "attr float power (0, 1, 0.5);\nattr int seats (2, 9, 4);\nattr bool sporty (true);\n"
                     "model Body \"parts/body\";\nmodel Wheel \"parts/wheel\";\nstart R0;\n";
  for (int i = 0; i < rules; ++i) {
    const std::string r = "R" + std::to_string(i), next = i + 1 < rules ? "R" + std::to_string(i + 1) : "Leaf";
    text += "// rule " + std::to_string(i) + "\n" + r + " -> power > 0.3 ? container(1, parent.height / 2, 1, Left, " + next +
            ") : render(Body),\n    sporty ? container(" + next + ") * seats : render(Wheel),\n    shape(round, max(power, 0.2) / seats);\n";
  }
  return text + "Leaf -> render(Wheel);\n";
}

std::string describe(const std::vector<DiagnosticView>& diagnostics) {
  std::ostringstream out;
  for (const auto& d : diagnostics) {
    out << d.code << " " << d.span.start.line << ":" << d.span.start.column << "-" << d.span.end.line << ":"
        << d.span.end.column << " " << d.message << "\n";
    for (const auto& n : d.notes) out << "  note " << n.span.start.line << ":" << n.span.start.column << " " << n.message << "\n";
    for (const auto& f : d.fixes) out << "  fix " << f.title << "\n";
  }
  return out.str();
}

std::string describe(const std::optional<HoverView>& hover) {
  if (!hover) return "-";
  return hover->markdown + " @" + std::to_string(hover->span.start.line) + ":" + std::to_string(hover->span.start.column) +
         "-" + std::to_string(hover->span.end.line) + ":" + std::to_string(hover->span.end.column);
}

LineColumn lineColumnOf(const std::string& text, std::size_t offset) {
  LineColumn at;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++at.line;
      at.column = 0;
    } else {
      ++at.column;
    }
  }
  return at;
}

// One keystroke's worth of change: a character typed or deleted, or a word (a rule's or an
// attribute's name, a keyword, `->`, a declaration line) typed or replaced.
struct Keystroke {
  std::size_t at = 0, removed = 0;
  std::string inserted;
};

Keystroke randomKeystroke(const std::string& text, std::mt19937& random) {
  static const char* pieces[] = {"x", " ", ";", "(", ")", ",", "-", ">", "->", "?", "R3", "R0", "Leaf", "power",
                                 "seats", "Wheel", "render", "attr float extra (0, 1, 0.5);\n", "model Extra \"parts/extra\";\n",
                                 "include \"missing.mcl\";\n", "start R2;\n", "R9 -> render(Body);\n", "/*", "\"", "5"};
  Keystroke k;
  k.at = random() % (text.size() + 1);
  switch (random() % 4) {
    case 0: k.removed = std::min<std::size_t>(text.size() - k.at, 1 + random() % 2); break;
    case 1: {
      // Replace the word there: a rename of a declaration or of a reference.
      auto isWord = [&](std::size_t i) { return i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_'); };
      std::size_t begin = k.at, end = k.at;
      while (begin > 0 && isWord(begin - 1)) --begin;
      while (isWord(end)) ++end;
      k.at = begin;
      k.removed = end - begin;
      k.inserted = pieces[10 + random() % 7];
      break;
    }
    default: k.inserted = pieces[random() % (sizeof pieces / sizeof *pieces)]; break;
  }
  return k;
}

}  // namespace

TEST_CASE("after every keystroke the editor answers as a fresh analysis of the same text does", "[lsp][incremental]") {
  Workspace editing;
  std::string text = generated(12);
  editing.open(kPath, text, 1);
  std::mt19937 random(14);
  std::int64_t version = 1;
  for (int step = 0; step < 250; ++step) {
    std::vector<Keystroke> edits{randomKeystroke(text, random)};
    // Half the time undone at once: the undo must bring the earlier answers back.
    if (random() % 2) edits.push_back({edits[0].at, edits[0].inserted.size(), text.substr(edits[0].at, edits[0].removed)});
    for (const Keystroke& e : edits) {
      const LineColumn start = lineColumnOf(text, e.at), end = lineColumnOf(text, e.at + e.removed);
      text.replace(e.at, e.removed, e.inserted);
      REQUIRE(editing.change(kPath, {{start, end, e.inserted}}, ++version));
      Workspace fresh;
      fresh.open(kPath, text, version);
      INFO("step " << step << ": " << e.removed << " bytes at " << e.at << " became '" << e.inserted << "'");
      REQUIRE(describe(editing.diagnostics(kPath)) == describe(fresh.diagnostics(kPath)));
      // Hover at every column of the edited line, and at every 23rd byte elsewhere.
      LineColumn at;
      for (std::size_t offset = 0; offset <= text.size(); ++offset) {
        if (at.line == start.line || offset % 23 == 0) {
          INFO("hover at " << at.line << ":" << at.column);
          REQUIRE(describe(editing.hover(kPath, at)) == describe(fresh.hover(kPath, at)));
        }
        if (offset < text.size() && text[offset] == '\n') {
          ++at.line;
          at.column = 0;
        } else {
          ++at.column;
        }
      }
    }
  }
}

// MCL 1.2 in the editor: parameters, rule calls with arguments, enum attributes and their values,
// rotate. Through the Workspace, the server's JSON-free core; `mcl-lsp --check` as a process.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "lsp_client.h"
#include "mcl/checker/check.h"
#include "mcl/engine/model_provider.h"
#include "mcl/lsp/workspace.h"
#include "mcl/project/config.h"

namespace {

using mcl::LineColumn;
using mcl::lsp::CompletionKind;
using mcl::lsp::CompletionList;
using mcl::lsp::TokenType;
using mcl::lsp::Workspace;
namespace fs = std::filesystem;

const std::string kPath = "/language12/car.mcl";
const std::string kCar =
    "attr float sportiness (0, 1, 0.5);\n"
    "attr enum body_style (sedan, coupe, wagon) = coupe;\n"
    "attr enum trim (basic, sport);\n"
    "model Cabin5 \"parts/cabin5\";\n"
    "model Cabin3 \"parts/cabin3\";\n"
    "start Car;\n"
    "Car -> body_style == coupe ? container(Doors(Cabin5, 5)) : container(Doors(Cabin3, 3)),\n"
    "       trim != sport ? rotate(30, Fin(sportiness)),\n"
    "       body_style != wagon ? rotate(0, -15, 5, Spoke(1)),\n"
    "       container(Doors(\n"
    "           Cabin5,\n"
    "           4));\n"
    "// Doors of a cabin.\n"
    "Doors(model cabin,\n"
    "      // how many doors the cabin has\n"
    "      int doors) -> render(cabin),\n"
    "       doors > 3 ? snap_container(cabin.front, Fin(0.5));\n"
    "Fin(float size) -> container(size, size, size, Bottom, Wheel);\n"
    "Spoke(float size) -> container(size, 1, 1, Wheel);\n"
    "Wheel -> render(Cabin3);\n";

// The position of the `occurrence`-th `needle` in `text`, `shift` bytes into it (ASCII text).
LineColumn at(const std::string& text, const std::string& needle, int occurrence = 1, int shift = 0) {
  std::size_t found = std::string::npos, from = 0;
  for (int i = 0; i < occurrence; ++i) {
    found = text.find(needle, from);
    REQUIRE(found != std::string::npos);
    from = found + 1;
  }
  found += static_cast<std::size_t>(shift);
  const std::size_t lineStart = text.rfind('\n', found == 0 ? 0 : found - 1);
  const std::uint32_t line = static_cast<std::uint32_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(found), '\n'));
  return {line, static_cast<std::uint32_t>(lineStart == std::string::npos || found == 0 ? found : found - lineStart - 1)};
}

bool same(LineColumn a, LineColumn b) { return a.line == b.line && a.column == b.column; }
bool before(LineColumn a, LineColumn b) { return a.line != b.line ? a.line < b.line : a.column < b.column; }

struct Editor {
  Workspace workspace;
  std::string text;
  explicit Editor(std::string source = kCar) : text(std::move(source)) { REQUIRE(workspace.open(kPath, text, 1).empty()); }
  std::string hover(const std::string& needle, int occurrence = 1, int shift = 0) {
    auto h = workspace.hover(kPath, at(text, needle, occurrence, shift));
    REQUIRE(h);
    return h->markdown;
  }
};

// Completes at the `|` of `typed` appended to the program; the bar is removed.
CompletionList completeAt(const std::string& typed) {
  std::string full = kCar + typed;
  const std::size_t bar = full.find('|');
  REQUIRE(bar != std::string::npos);
  full.erase(bar, 1);
  Workspace workspace;
  REQUIRE(workspace.open(kPath, full, 1).empty());
  return workspace.complete(kPath, at(full.substr(0, bar) + "|", "|"));
}

const mcl::lsp::CompletionView* item(const CompletionList& list, const std::string& label) {
  for (const auto& i : list.items)
    if (i.label == label) return &i;
  return nullptr;
}

std::vector<std::string> labels(const CompletionList& list) {
  std::vector<std::string> out;
  for (const auto& i : list.items) out.push_back(i.label);
  return out;
}

}  // namespace

TEST_CASE("hover explains parameters, parametric rules, enums, their values and rotate", "[lsp][language12]") {
  Editor e;
  const std::string doors = e.hover("doors > 3", 1, 1);
  CHECK(doors.find("**parameter** `int doors`") != std::string::npos);
  CHECK(doors.find("rule `Doors(model cabin, int doors)`") != std::string::npos);
  CHECK(doors.find("how many doors the cabin has") != std::string::npos);  // the comment above it in the list
  CHECK(e.hover("cabin.front", 1, 1).find("`model cabin`") != std::string::npos);

  CHECK(e.hover("Doors(Cabin5", 1, 2).find("**rule** `Doors(model cabin, int doors)`") != std::string::npos);
  CHECK(e.hover("Fin(sportiness", 1, 1).find("`Fin(float size)`") != std::string::npos);
  CHECK(e.hover("Wheel ->", 1, 1).find("**rule** `Wheel`\n") != std::string::npos);  // no parameters, no list

  const std::string style = e.hover("body_style (", 1, 2);
  CHECK(style.find("enum `sedan | coupe | wagon`, default `coupe`") != std::string::npos);
  CHECK(e.hover("trim (", 1, 1).find("default `basic`") != std::string::npos);

  const std::string coupe = e.hover("== coupe", 1, 4);
  CHECK(coupe.find("**enum value** `coupe` of `body_style`") != std::string::npos);
  CHECK(coupe.find("the default") != std::string::npos);
  CHECK(e.hover("!= sport", 1, 4).find("of `trim`") != std::string::npos);

  const std::string rotate = e.hover("rotate(30", 1, 2);
  CHECK(rotate.find("rotate(yaw, rule)") != std::string::npos);
  CHECK(rotate.find("rotate(pitch, yaw, roll, rule)") != std::string::npos);
}

TEST_CASE("definition, references and highlights of parameters stay in their rule", "[lsp][language12]") {
  Editor e;
  auto def = e.workspace.definition(kPath, at(e.text, "size, size, size", 1, 1));
  REQUIRE(def.size() == 1);
  CHECK(same(def[0].start, at(e.text, "size) -> container(size, size")));

  // Fin's `size`: the declaration and three uses; Spoke's `size` is another parameter.
  CHECK(e.workspace.references(kPath, at(e.text, "size) -> container(size, size"), true).size() == 4);
  CHECK(e.workspace.references(kPath, at(e.text, "size) -> container(size, size"), false).size() == 3);
  CHECK(e.workspace.references(kPath, at(e.text, "size, 1, 1"), true).size() == 2);

  // A model parameter is used in render() and before an anchor's dot.
  auto cabin = e.workspace.highlights(kPath, at(e.text, "render(cabin)", 1, 8));
  REQUIRE(cabin.size() == 3);
  CHECK(cabin[0].isDefinition);
  CHECK(same(cabin[0].span.start, at(e.text, "cabin,")));
  CHECK(same(cabin[2].span.start, at(e.text, "cabin.front")));
}

TEST_CASE("definition and references of enum values cover the declaration, the default and every comparison",
          "[lsp][language12]") {
  Editor e;
  auto def = e.workspace.definition(kPath, at(e.text, "== coupe", 1, 5));
  REQUIRE(def.size() == 1);
  CHECK(same(def[0].start, at(e.text, "coupe,")));
  auto coupe = e.workspace.references(kPath, at(e.text, "== coupe", 1, 5), true);
  REQUIRE(coupe.size() == 3);
  CHECK(same(coupe[1].start, at(e.text, "= coupe", 1, 2)));
  CHECK(e.workspace.references(kPath, at(e.text, "wagon)"), true).size() == 2);
  // `sport` of trim: its declaration and `trim != sport`.
  auto sport = e.workspace.highlights(kPath, at(e.text, "sport)"));
  REQUIRE(sport.size() == 2);
  CHECK(sport[0].isDefinition);
  CHECK_FALSE(sport[1].isDefinition);
}

TEST_CASE("rename of parameters stays in the rule and refuses clashes; enum values rename everywhere",
          "[lsp][language12]") {
  Editor e;
  auto target = e.workspace.prepareRename(kPath, at(e.text, "doors > 3"));
  REQUIRE(target);
  CHECK(target->placeholder == "doors");

  auto edits = e.workspace.rename(kPath, at(e.text, "render(cabin)", 1, 7), "part");
  CHECK(edits.size() == 3);
  for (const auto& edit : edits) CHECK(edit.newText == "part");
  CHECK(e.workspace.rename(kPath, at(e.text, "size) -> container(size, size"), "s").size() == 4);

  auto refusal = [&](const std::string& needle, const std::string& newName) {
    try {
      e.workspace.rename(kPath, at(e.text, needle), newName);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  CHECK(refusal("doors > 3", "cabin").find("already has a parameter 'cabin'") != std::string::npos);
  CHECK(refusal("doors > 3", "sportiness").find("would hide it") != std::string::npos);
  CHECK(refusal("doors > 3", "Doors").find("not a valid parameter name") != std::string::npos);
  CHECK(refusal("doors > 3", "index").find("not a valid parameter name") != std::string::npos);

  auto values = e.workspace.rename(kPath, at(e.text, "== coupe", 1, 3), "fastback");
  CHECK(values.size() == 3);
  CHECK(refusal("coupe,", "sedan").find("already has a value 'sedan'") != std::string::npos);
  // The new names are accepted by the language: the renamed text has no new finding.
  std::string renamed = e.text;
  std::sort(values.begin(), values.end(), [](const auto& a, const auto& b) { return before(b.span.start, a.span.start); });
  for (const auto& edit : values) {
    const std::size_t lineStart = edit.span.start.line == 0 ? 0 : [&] {
      std::size_t p = 0;
      for (std::uint32_t l = 0; l < edit.span.start.line; ++l) p = renamed.find('\n', p) + 1;
      return p;
    }();
    renamed.replace(lineStart + edit.span.start.column, edit.span.end.column - edit.span.start.column, edit.newText);
  }
  Editor after(renamed);
  CHECK(after.workspace.diagnostics(kPath).size() == e.workspace.diagnostics(kPath).size());
  CHECK(renamed.find("(sedan, fastback, wagon) = fastback") != std::string::npos);
}

TEST_CASE("semantic tokens mark parameters, enum values, enum attributes and the contextual keywords",
          "[lsp][language12]") {
  Editor e;
  auto tokens = e.workspace.semanticTokens(kPath);
  auto typeAt = [&](const std::string& needle, int occurrence = 1) -> std::optional<TokenType> {
    const LineColumn where = at(e.text, needle, occurrence);
    for (const auto& t : tokens)
      if (t.line == where.line && t.column == where.column) return t.type;
    return std::nullopt;
  };
  CHECK(typeAt("cabin,") == TokenType::Parameter);
  CHECK(typeAt("doors > 3") == TokenType::Parameter);
  CHECK(typeAt("cabin.front") == TokenType::Parameter);
  CHECK(typeAt("coupe,") == TokenType::EnumValue);
  CHECK(typeAt("coupe ?") == TokenType::EnumValue);
  CHECK(typeAt("body_style ==") == TokenType::EnumAttribute);
  CHECK(typeAt("body_style (") == TokenType::EnumAttribute);
  CHECK(typeAt("enum body_style") == TokenType::Keyword);
  CHECK(typeAt("rotate(30") == TokenType::Keyword);
  CHECK(typeAt("container(Doors") == TokenType::Builtin);
  CHECK(typeAt("Doors(Cabin5") == TokenType::Rule);
  CHECK(typeAt("sportiness)") == TokenType::Attribute);
}

TEST_CASE("inlay hints name a rule's parameters before its arguments, within the range asked for",
          "[lsp][language12]") {
  Editor e;
  const LineColumn end = at(e.text, "Wheel -> render");
  auto hints = e.workspace.inlayHints(kPath, {0, 0}, end);
  auto hintAt = [&](const std::string& needle) {
    const LineColumn where = at(e.text, needle);
    for (const auto& h : hints)
      if (same(h.position, where)) return h.label;
    return std::string();
  };
  CHECK(hintAt("Cabin5, 5") == "cabin:");
  CHECK(hintAt("5))") == "doors:");
  CHECK(hintAt("Cabin3, 3") == "cabin:");
  CHECK(hintAt("sportiness))") == "size:");
  CHECK(hintAt("30, Fin") == "yaw:");  // the built-in's own hints stay
  // Only the line asked for: the hints of line 7 alone.
  auto line7 = e.workspace.inlayHints(kPath, {7, 0}, {8, 0});
  REQUIRE(line7.size() == 2);  // yaw: and size:
  for (const auto& h : line7) CHECK(h.position.line == 7);
}

TEST_CASE("signature help shows a rule's parameters with the active one", "[lsp][language12]") {
  std::string text = kCar + "Extra -> container(Doors(Cabin5, ";
  Workspace workspace;
  REQUIRE(workspace.open(kPath, text, 1).empty());
  auto help = workspace.signatureHelp(kPath, at(text + "|", "|"));
  REQUIRE(help);
  REQUIRE(help->signatures.size() == 1);
  CHECK(help->signatures[0].label == "Doors(model cabin, int doors)");
  CHECK(help->signatures[0].parameters == std::vector<std::string>{"model cabin", "int doors"});
  CHECK(help->signatures[0].documentation == "Doors of a cabin.");
  CHECK(help->activeParameter == 1);
  // The built-ins keep theirs: rotate's two overloads.
  std::string rotate = kCar + "Extra -> rotate(";
  REQUIRE(workspace.change(kPath, {{std::nullopt, std::nullopt, rotate}}, 2));
  auto builtin = workspace.signatureHelp(kPath, at(rotate + "|", "|"));
  REQUIRE(builtin);
  CHECK(builtin->signatures.size() == 2);
}

TEST_CASE("completion offers parameters, enum values, rules with their arguments, rotate and the new types",
          "[lsp][language12]") {
  auto number = completeAt("Extra(float scale, model part) -> container(sc|");
  REQUIRE(item(number, "scale"));
  CHECK(item(number, "scale")->detail == "float parameter");
  CHECK(item(number, "scale")->kind == CompletionKind::Parameter);
  CHECK_FALSE(item(completeAt("Extra(float scale, model part) -> container(|"), "part"));  // no model as a number

  auto model = completeAt("Extra(float scale, model part) -> render(|");
  CHECK(item(model, "part"));
  CHECK(item(model, "Cabin5"));
  CHECK_FALSE(item(model, "scale"));
  auto snap = completeAt("Extra(model part) -> snap_container(|");
  REQUIRE(item(snap, "part"));
  CHECK(item(snap, "part")->insertText == "part.");
  CHECK_FALSE(item(completeAt("Other -> container(sc|"), "scale"));  // another rule's parameters are not visible

  auto values = completeAt("Extra -> body_style == |");
  CHECK(labels(values) == std::vector<std::string>{"sedan", "coupe", "wagon"});
  CHECK(values.items[0].kind == CompletionKind::EnumValue);
  auto trim = completeAt("Extra -> trim != s|");
  REQUIRE_FALSE(trim.items.empty());
  CHECK(trim.items[0].label == "sport");  // the prefix match first
  CHECK_FALSE(item(trim, "sedan"));        // body_style's values are not trim's
  CHECK_FALSE(item(trim, "sportiness"));
  CHECK(item(completeAt("Extra -> sportiness == |"), "sportiness"));  // a number compares with expressions

  auto rules = completeAt("Extra -> container(Do|");
  REQUIRE(item(rules, "Doors"));
  CHECK(item(rules, "Doors")->snippet);
  CHECK(item(rules, "Doors")->insertText == "Doors(${1:cabin}, ${2:doors})");
  CHECK(item(rules, "Doors")->detail == "rule Doors(model cabin, int doors)");
  auto plain = completeAt("Extra -> container(Wh|");
  REQUIRE(item(plain, "Wheel"));
  CHECK(item(plain, "Wheel")->insertText.empty());  // no parameters, no snippet

  auto arguments = completeAt("Extra -> container(Doors(|");
  CHECK(item(arguments, "Cabin5"));
  CHECK_FALSE(item(arguments, "sportiness"));
  CHECK(item(completeAt("Extra -> container(Doors(Cabin5, |"), "sportiness"));

  CHECK(item(completeAt("Extra -> |"), "rotate(yaw, rule)"));
  CHECK(item(completeAt("Extra -> |"), "rotate(pitch, yaw, roll, rule)"));
  CHECK(item(completeAt("attr |"), "enum"));
  CHECK(labels(completeAt("Extra(|")) == std::vector<std::string>{"int", "float", "bool", "model"});
  CHECK(labels(completeAt("Extra(float scale, |")) == std::vector<std::string>{"int", "float", "bool", "model"});
  CHECK(completeAt("Extra(float |").items.empty());  // the parameter's name is the user's
}

TEST_CASE("completion after a value written first offers its enums, and finish( offers the finishes",
          "[lsp][language12]") {
  // `coupe == |`: the enum attributes that have the value, here body_style alone.
  CHECK(labels(completeAt("Extra -> coupe == |")) == std::vector<std::string>{"body_style"});
  auto sport = completeAt("Extra -> sport != |");
  CHECK(labels(sport) == std::vector<std::string>{"trim"});
  CHECK(sport.items[0].kind == CompletionKind::Attribute);
  CHECK(sport.items[0].detail == "enum basic | sport");
  // A parameter of that name is no value: it compares as a number, with every expression.
  CHECK(item(completeAt("Extra(float coupe) -> coupe == |"), "sportiness"));
  // A word that is no value of any enum compares as usual.
  CHECK(item(completeAt("Extra -> nothing == |"), "sportiness"));
  // Values after `!=` too, with the enum attribute first.
  CHECK(labels(completeAt("Extra -> body_style != |")) == std::vector<std::string>{"sedan", "coupe", "wagon"});

  auto finish = completeAt("Extra -> finish(|");
  for (const char* name : {"Gloss", "Satin", "Matte", "Metallic"}) CHECK(item(finish, name));
  REQUIRE(item(finish, "Matte"));
  CHECK(item(finish, "Matte")->detail == "finish: roughness 0.85, metalness 0, clearcoat 0");
  CHECK(item(finish, "sportiness"));  // finish(roughness, metalness) takes numbers
  CHECK(item(completeAt("Extra -> finish(Ma|"), "Matte"));
  CHECK_FALSE(item(completeAt("Extra -> container(|"), "Matte"));
  // The parameters of the rule being written, inside its body.
  CHECK(item(completeAt("Extra(float scale) -> finish(sc|"), "scale"));
  CHECK(item(completeAt("Extra(bool on) -> on ? render(Cabin5), not |"), "on"));
}

TEST_CASE("folding covers argument and parameter lists over several lines", "[lsp][language12]") {
  Editor e;
  auto folds = e.workspace.foldingRanges(kPath);
  auto foldFrom = [&](std::uint32_t line) {
    for (const auto& f : folds)
      if (f.startLine == line) return f.endLine;
    return std::uint32_t{0};
  };
  CHECK(foldFrom(at(e.text, "container(Doors(\n").line) == at(e.text, "4));").line);
  CHECK(foldFrom(at(e.text, "Doors(model").line) == at(e.text, "doors > 3").line);
  std::string params = kCar + "Extra(\n    float a,\n    float b) -> container(a, b, 1, Wheel);\n";
  Editor p(params);
  auto extra = p.workspace.foldingRanges(kPath);
  CHECK(std::any_of(extra.begin(), extra.end(), [&](const auto& f) {
    return f.startLine == at(params, "Extra(").line && f.endLine == at(params, "float b)").line;
  }));
}

TEST_CASE("a misspelt enum value has its quick fix", "[lsp][language12]") {
  std::string text = kCar;
  text.replace(text.find("== coupe"), 8, "== cupe");
  Editor e(text);
  auto actions = e.workspace.codeActions(kPath, at(text, "cupe"), at(text, "cupe", 1, 4), false);
  REQUIRE(actions.size() >= 1);
  CHECK(actions[0].diagnostics.at(0).code == "MCL026");
  REQUIRE(actions[0].edits.size() == 1);
  CHECK(actions[0].edits[0].newText == "coupe");
}

TEST_CASE("a parameter never used has the quick fix that names it unused on purpose", "[lsp][language12]") {
  std::string text = kCar;
  text.replace(text.find("Spoke(float size) -> container(size, 1, 1, Wheel);"), 50,
               "Spoke(float size) -> container(1, 1, 1, Wheel);");
  Editor e(text);
  const std::string decl = "Spoke(float size)";
  auto actions = e.workspace.codeActions(kPath, at(text, decl, 1, 12), at(text, decl, 1, 16), false);
  REQUIRE(actions.size() >= 1);
  CHECK(actions[0].diagnostics.at(0).code == "MCL113");
  REQUIRE(actions[0].edits.size() == 1);
  CHECK(actions[0].edits[0].newText == "_size");
}

TEST_CASE("mcl-lsp --check gives mcl-check's findings on a 1.2 file", "[lsp][check][language12]") {
  const fs::path dir = fs::temp_directory_path() / ("mcl-lsp-check12-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "car.mcl";
  std::string text = kCar;
  text.replace(text.find("== coupe"), 8, "== cupe");             // MCL026
  text.replace(text.find("Fin(0.5)"), 8, "Fin(0.5, 1)");         // MCL021
  text += "Unused(float never) -> render(Cabin3);\n";             // MCL113, MCL101
  std::ofstream(file) << text;

  const mcl::test::CheckRun run = mcl::test::runCheck(file.string());
  const std::string& output = run.output;
  INFO(output);
  CHECK(run.status == 1);

  // The checker with the same part loader and configuration as the server.
  mcl::engine::PartCache parts;
  mcl::project::ConfigResolver configs;
  mcl::checker::CheckOptions options;
  options.models = &parts;
  options.configs = &configs;
  auto report = mcl::checker::check({file.string()}, options);
  std::size_t findings = 0;
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);)
    if (line.find("[MCL") != std::string::npos && line.find(": ") != std::string::npos) ++findings;
  CHECK(findings == report.diagnostics.size());
  for (const auto& d : report.diagnostics) {
    const auto lc = report.files[d.where.file]->lines.toLineColumn(d.where.range.begin, mcl::ColumnUnit::Utf8Bytes);
    const std::string expected = ":" + std::to_string(lc.line + 1) + ":" + std::to_string(lc.column + 1) + ": " +
                                 (d.severity == mcl::Severity::Error ? "error" : "warning") + "[" + d.code + "]: " + d.message;
    CHECK(output.find(expected) != std::string::npos);
  }
  for (const char* code : {"MCL026", "MCL021", "MCL113"}) CHECK(output.find(code) != std::string::npos);
  fs::remove_all(dir);
}

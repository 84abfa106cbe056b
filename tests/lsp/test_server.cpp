// Drives the real mcl-lsp binary over pipes through every feature of issue 6.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>

#include "lsp_client.h"
#include "mcl/checker/check.h"
#include "mcl/engine/model_provider.h"
#include "sanitizers.h"
#include "mcl/lang/format.h"

using Json = nlohmann::json;
using mcl::test::LspClient;
namespace fs = std::filesystem;

namespace {

std::string uriOf(const fs::path& p) { return "file://" + p.string(); }

void writeFile(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// A fresh folder per test with a small program: a root file, an include, a real part.
struct Project {
  fs::path dir;
  Project() {
    static int counter = 0;
    dir = fs::temp_directory_path() / ("mcl-lsp-test-" + std::to_string(::getpid()) + "-" + std::to_string(++counter));
    fs::remove_all(dir);
    fs::create_directories(dir / "parts");
    fs::copy_file(fs::path(MCL_SOURCE_DIR) / "examples/parts/car_cabin_4door.dae", dir / "parts/cabin.dae");
    writeFile(dir / "wheels.mcl", wheels);
    writeFile(dir / "car.mcl", car);
  }
  ~Project() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
  std::string carUri() const { return uriOf(dir / "car.mcl"); }
  std::string wheelsUri() const { return uriOf(dir / "wheels.mcl"); }

  const std::string wheels =
      "Wheels -> container(wheel_size, wheel_size, wheel_size, Bottom, Wheel);\n"
      "Wheel -> render(Cabin);\n";
  const std::string car =
      "// Test car.\n"
      "include \"wheels.mcl\";\n"
      "\n"
      "/* Wheel size in metres. */\n"
      "attr float wheel_size (0.3, 0.8, 0.5);\n"
      "attr bool spoiler (false);\n"
      "\n"
      "model Cabin \"parts/cabin\";\n"
      "\n"
      "start Car;\n"
      "\n"
      "Car -> container(1, 1, 1, Bottom, Body);\n"
      "\n"
      "Body ->\n"
      "    render(Cabin),\n"
      "    shape(long, wheel_size),\n"
      "    snap_container(Cabin.front, Wheels),\n"
      "    spoiler ? container(0.5, 0.1, parent.width, Top, Wheels);\n";
};

// LSP position of the `occurrence`-th `needle` in `text`, plus `shift` characters (ASCII text).
Json pos(const std::string& text, const std::string& needle, int occurrence = 1, int shift = 0) {
  std::size_t at = std::string::npos, from = 0;
  for (int i = 0; i < occurrence; ++i) {
    at = text.find(needle, from);
    if (at == std::string::npos) throw std::runtime_error("no '" + needle + "' in the test text");
    from = at + 1;
  }
  at += static_cast<std::size_t>(shift);
  std::size_t line = 0, lineStart = 0;
  for (std::size_t i = 0; i < at; ++i)
    if (text[i] == '\n') {
      ++line;
      lineStart = i + 1;
    }
  return Json{{"line", line}, {"character", at - lineStart}};
}

Json at(const std::string& uri, Json position) {
  return Json{{"textDocument", {{"uri", uri}}}, {"position", std::move(position)}};
}

std::vector<std::string> labels(const Json& completion) {
  std::vector<std::string> out;
  for (const auto& item : completion["items"]) out.push_back(item["label"]);
  return out;
}

bool has(const std::vector<std::string>& list, const std::string& value) {
  return std::find(list.begin(), list.end(), value) != list.end();
}

struct Session {
  Project project;
  LspClient client;
  Session() {
    client.initialize();
    client.open(project.carUri(), project.car);
  }
};

}  // namespace

TEST_CASE("server publishes the diagnostics mcl-check reports", "[lsp][server]") {
  Project project;
  const std::string broken = project.car + "Extra -> container(Bdy);\nOther -> render(Cabn);\n";
  writeFile(project.dir / "car.mcl", broken);
  LspClient client;
  client.initialize();
  client.open(project.carUri(), broken);
  auto published = client.waitDiagnostics(project.carUri());
  REQUIRE(published);
  const Json& items = (*published)["params"]["diagnostics"];
  REQUIRE(items.size() >= 2);

  // The same file through the checker library, with the same part loader.
  mcl::engine::PartCache parts;
  mcl::project::ConfigResolver configs;
  mcl::checker::CheckOptions options;
  options.models = &parts;
  options.configs = &configs;
  auto report = mcl::checker::check({(project.dir / "car.mcl").string()}, options);
  std::vector<std::string> expected, actual;
  for (const auto& d : report.diagnostics) {
    const auto* file = report.files[d.where.file].get();
    if (file->path != (project.dir / "car.mcl").string()) continue;
    auto lc = file->lines.toLineColumn(d.where.range.begin, mcl::ColumnUnit::Utf16CodeUnits);
    expected.push_back(d.code + "@" + std::to_string(lc.line) + ":" + std::to_string(lc.column) + " " + d.message);
  }
  for (const auto& d : items) {
    std::string message = d["message"];
    actual.push_back(d["code"].get<std::string>() + "@" + std::to_string(d["range"]["start"]["line"].get<int>()) + ":" +
                     std::to_string(d["range"]["start"]["character"].get<int>()) + " " +
                     message.substr(0, message.find('\n')));
  }
  std::sort(expected.begin(), expected.end());
  std::sort(actual.begin(), actual.end());
  CHECK(actual == expected);
  bool unknownRule = false, unknownModel = false;
  for (const auto& d : items) {
    if (d["code"] == "MCL002") unknownRule = true;
    if (d["code"] == "MCL003") unknownModel = true;
  }
  CHECK(unknownRule);
  CHECK(unknownModel);

  // Pulled diagnostics are the pushed ones.
  Json pulled = client.result("textDocument/diagnostic", Json{{"textDocument", {{"uri", project.carUri()}}}});
  CHECK(pulled["kind"] == "full");
  CHECK(pulled["items"] == items);

  // Fixing the text clears them; closing clears what was published.
  client.notify("textDocument/didChange", Json{{"textDocument", {{"uri", project.carUri()}, {"version", 2}}},
                                               {"contentChanges", {{{"text", project.car}}}}});
  auto clean = client.waitDiagnostics(project.carUri());
  REQUIRE(clean);
  for (const auto& d : (*clean)["params"]["diagnostics"]) CHECK(d["severity"] != 1);
  CHECK((*clean)["params"]["version"] == 2);
}

TEST_CASE("open buffers of included files win over the disk", "[lsp][server]") {
  Session s;
  s.client.waitDiagnostics(s.project.carUri());
  // The include on disk defines Wheels; the open buffer renames it, so car.mcl loses it.
  s.client.open(s.project.wheelsUri(), "Rollers -> container(Wheel);\nWheel -> render(Cabin);\n");
  std::optional<Json> car;
  for (int i = 0; i < 3 && !car; ++i) {
    auto d = s.client.waitDiagnostics(s.project.carUri());
    if (!d) break;
    for (const auto& item : (*d)["params"]["diagnostics"])
      if (item["code"] == "MCL002") car = d;
  }
  REQUIRE(car);
}

TEST_CASE("hover describes attributes, models, rules and built-ins", "[lsp][server]") {
  Session s;
  const std::string& car = s.project.car;
  Json attr = s.client.result("textDocument/hover", at(s.project.carUri(), pos(car, "wheel_size),", 1, 2)));
  std::string text = attr["contents"]["value"];
  CHECK(text.find("wheel_size") != std::string::npos);
  CHECK(text.find("0.3") != std::string::npos);
  CHECK(text.find("0.5") != std::string::npos);
  CHECK(text.find("Wheel size in metres") != std::string::npos);

  Json model = s.client.result("textDocument/hover", at(s.project.carUri(), pos(car, "render(Cabin)", 1, 8)));
  std::string modelText = model["contents"]["value"];
  CHECK(modelText.find("cabin.dae") != std::string::npos);
  CHECK(modelText.find("front") != std::string::npos);  // an anchor
  CHECK(modelText.find("triangles") != std::string::npos);

  Json rule = s.client.result("textDocument/hover", at(s.project.carUri(), pos(car, "Body);", 1, 1)));
  CHECK(rule["contents"]["value"].get<std::string>().find("rule") != std::string::npos);

  Json builtin = s.client.result("textDocument/hover", at(s.project.carUri(), pos(car, "container(1", 1, 2)));
  std::string overloads = builtin["contents"]["value"];
  CHECK(overloads.find("container(sx, sy, sz, rule)") != std::string::npos);
  CHECK(overloads.find("container(align1, rule)") != std::string::npos);

  Json anchor = s.client.result("textDocument/hover", at(s.project.carUri(), pos(car, "Cabin.front", 1, 8)));
  CHECK(anchor["contents"]["value"].get<std::string>().find("anchor") != std::string::npos);

  Json nothing = s.client.result("textDocument/hover", at(s.project.carUri(), Json{{"line", 2}, {"character", 0}}));
  CHECK(nothing.is_null());
}

TEST_CASE("definition, references, highlights and links cross files", "[lsp][server]") {
  Session s;
  const std::string& car = s.project.car;
  Json def = s.client.result("textDocument/definition", at(s.project.carUri(), pos(car, "Wheels)", 1, 2)));
  REQUIRE(def.size() == 1);
  CHECK(def[0]["uri"] == s.project.wheelsUri());
  CHECK(def[0]["range"]["start"] == (Json{{"line", 0}, {"character", 0}}));

  Json include = s.client.result("textDocument/definition", at(s.project.carUri(), pos(car, "wheels.mcl", 1, 2)));
  REQUIRE(include.size() == 1);
  CHECK(include[0]["uri"] == s.project.wheelsUri());
  Json modelPath = s.client.result("textDocument/definition", at(s.project.carUri(), pos(car, "parts/cabin", 1, 3)));
  REQUIRE(modelPath.size() == 1);
  CHECK(modelPath[0]["uri"] == uriOf(s.project.dir / "parts/cabin.dae"));

  Json refs = s.client.result("textDocument/references",
                              Json{{"textDocument", {{"uri", s.project.carUri()}}},
                                   {"position", pos(car, "wheel_size (", 1, 1)},
                                   {"context", {{"includeDeclaration", true}}}});
  // Declaration, one use in car.mcl, three in wheels.mcl.
  CHECK(refs.size() == 5);
  int inWheels = 0;
  for (const auto& r : refs) inWheels += r["uri"] == s.project.wheelsUri();
  CHECK(inWheels == 3);

  Json highlights = s.client.result("textDocument/documentHighlight", at(s.project.carUri(), pos(car, "Cabin \"", 1, 1)));
  CHECK(highlights.size() == 3);  // declaration + render + snap anchor owner
  int writes = 0;
  for (const auto& h : highlights) writes += h["kind"] == 3;
  CHECK(writes == 1);

  Json links = s.client.result("textDocument/documentLink", Json{{"textDocument", {{"uri", s.project.carUri()}}}});
  REQUIRE(links.size() == 2);
  CHECK(links[0]["target"] == s.project.wheelsUri());
  CHECK(links[1]["target"] == uriOf(s.project.dir / "parts/cabin.dae"));
  CHECK(links[0]["range"]["start"] == pos(car, "wheels.mcl"));
}

TEST_CASE("rename changes every file and refuses bad names", "[lsp][server]") {
  Session s;
  const std::string& car = s.project.car;
  Json prepare = s.client.result("textDocument/prepareRename", at(s.project.carUri(), pos(car, "Wheels)", 1, 1)));
  CHECK(prepare["placeholder"] == "Wheels");
  Json edit = s.client.result("textDocument/rename", Json{{"textDocument", {{"uri", s.project.carUri()}}},
                                                          {"position", pos(car, "Wheels)", 1, 1)},
                                                          {"newName", "Rollers"}});
  REQUIRE(edit["changes"].contains(s.project.wheelsUri()));
  CHECK(edit["changes"][s.project.wheelsUri()].size() == 1);
  CHECK(edit["changes"][s.project.carUri()].size() == 2);
  for (const auto& e : edit["changes"][s.project.carUri()]) CHECK(e["newText"] == "Rollers");

  Json attrRename = s.client.result("textDocument/rename", Json{{"textDocument", {{"uri", s.project.carUri()}}},
                                                                {"position", pos(car, "wheel_size (", 1, 1)},
                                                                {"newName", "rim"}});
  CHECK(attrRename["changes"][s.project.wheelsUri()].size() == 3);

  Json bad = s.client.call("textDocument/rename", Json{{"textDocument", {{"uri", s.project.carUri()}}},
                                                       {"position", pos(car, "Wheels)", 1, 1)},
                                                       {"newName", "lowercase"}});
  CHECK(bad["error"]["code"] == -32803);
  Json taken = s.client.call("textDocument/rename", Json{{"textDocument", {{"uri", s.project.carUri()}}},
                                                         {"position", pos(car, "Wheels)", 1, 1)},
                                                         {"newName", "Body"}});
  CHECK(taken["error"]["message"].get<std::string>().find("already") != std::string::npos);
  Json builtin = s.client.result("textDocument/prepareRename", at(s.project.carUri(), pos(car, "container(1", 1, 2)));
  CHECK(builtin.is_null());
}

TEST_CASE("completion knows where it is", "[lsp][server]") {
  Session s;
  s.client.waitDiagnostics(s.project.carUri());  // the first analysis has names
  auto completeAfter = [&](const std::string& insertion) {
    // Types `insertion` on a new line at the end of Body and completes at its end.
    std::string text = s.project.car;
    std::size_t cursor = text.rfind(';') + 6 + insertion.size();
    text.insert(text.rfind(';'), ",\n    " + insertion);
    s.client.notify("textDocument/didChange", Json{{"textDocument", {{"uri", s.project.carUri()}, {"version", 2}}},
                                                   {"contentChanges", {{{"text", text}}}}});
    Json position = pos(text, text.substr(cursor - 1), 1, 1);  // the last occurrence: at the cursor
    return labels(s.client.result("textDocument/completion", at(s.project.carUri(), position)));
  };
  auto models = completeAfter("render(");
  CHECK(has(models, "Cabin"));
  CHECK_FALSE(has(models, "Body"));
  auto anchors = completeAfter("snap_container(Cabin.");
  CHECK(has(anchors, "front"));
  CHECK(has(anchors, "roof"));
  auto fields = completeAfter("container(parent.");
  CHECK(has(fields, "width"));
  CHECK(has(fields, "length"));
  auto afterAlignment = completeAfter("container(Left, ");
  CHECK(has(afterAlignment, "Body"));
  CHECK(has(afterAlignment, "Top"));
  CHECK_FALSE(has(afterAlignment, "wheel_size"));  // no number after an alignment
  auto firstArgument = completeAfter("container(");
  CHECK(has(firstArgument, "wheel_size"));
  CHECK(has(firstArgument, "Wheels"));
  CHECK(has(firstArgument, "Left"));
  auto shapeKey = completeAfter("shape(");
  CHECK(has(shapeKey, "long"));
  auto item = completeAfter("");
  CHECK(has(item, "container(sx, sy, sz, rule)"));
  CHECK(has(item, "render(model)"));
  CHECK(has(item, "spoiler"));
  auto expression = completeAfter("wheel_size > ");
  CHECK(has(expression, "clamp"));
  CHECK(has(expression, "height"));

  std::string top = s.project.car + "\nstart ";
  s.client.notify("textDocument/didChange", Json{{"textDocument", {{"uri", s.project.carUri()}, {"version", 3}}},
                                                 {"contentChanges", {{{"text", top}}}}});
  auto rules = labels(s.client.result("textDocument/completion",
                                      at(s.project.carUri(), pos(top, "\nstart ", 1, 7))));
  CHECK(has(rules, "Car"));
  CHECK_FALSE(has(rules, "Cabin"));
  // Snippets for built-ins carry placeholders.
  Json full = s.client.result("textDocument/completion", at(s.project.carUri(), pos(top, "Body ->", 1, 7)));
  bool snippet = false;
  for (const auto& i : full["items"])
    if (i["insertTextFormat"] == 2 && i["textEdit"]["newText"].get<std::string>().find("${1:") != std::string::npos)
      snippet = true;
  CHECK(snippet);
  // Nothing inside comments.
  auto comment = labels(s.client.result("textDocument/completion", at(s.project.carUri(), pos(top, "Test", 1, 2))));
  CHECK(comment.empty());
}

TEST_CASE("signature help follows the argument", "[lsp][server]") {
  Session s;
  std::string text = s.project.car + "X -> container(1, ";
  s.client.notify("textDocument/didChange", Json{{"textDocument", {{"uri", s.project.carUri()}, {"version", 2}}},
                                                 {"contentChanges", {{{"text", text}}}}});
  Json help = s.client.result("textDocument/signatureHelp", at(s.project.carUri(), pos(text, "container(1, ", 1, 13)));
  CHECK(help["signatures"].size() == 8);
  CHECK(help["activeParameter"] == 1);
  std::string active = help["signatures"][help["activeSignature"].get<int>()]["label"];
  CHECK(active.rfind("container(sx", 0) == 0);  // a number came first: a scaled form
  text = s.project.car + "X -> container(1, 2, 3, lerp(1, ";
  s.client.notify("textDocument/didChange", Json{{"textDocument", {{"uri", s.project.carUri()}, {"version", 3}}},
                                                 {"contentChanges", {{{"text", text}}}}});
  Json math = s.client.result("textDocument/signatureHelp", at(s.project.carUri(), pos(text, "lerp(1, ", 1, 8)));
  REQUIRE(math["signatures"].size() == 1);
  CHECK(math["signatures"][0]["label"] == "lerp(a, b, t)");
  CHECK(math["activeParameter"] == 1);
}

TEST_CASE("symbols, folding, selection and inlay hints", "[lsp][server]") {
  Session s;
  const std::string& car = s.project.car;
  Json symbols = s.client.result("textDocument/documentSymbol", Json{{"textDocument", {{"uri", s.project.carUri()}}}});
  std::vector<std::string> names;
  for (const auto& sym : symbols) names.push_back(sym["name"]);
  CHECK(has(names, "wheel_size"));
  CHECK(has(names, "Cabin"));
  CHECK(has(names, "Body"));
  CHECK(has(names, "Car"));

  Json found = s.client.result("workspace/symbol", Json{{"query", "whls"}});
  bool wheels = false;
  for (const auto& sym : found)
    if (sym["name"] == "Wheels") wheels = sym["location"]["uri"] == s.project.wheelsUri();
  CHECK(wheels);

  Json folds = s.client.result("textDocument/foldingRange", Json{{"textDocument", {{"uri", s.project.carUri()}}}});
  bool bodyFold = false;
  for (const auto& f : folds) bodyFold |= f["startLine"] == pos(car, "Body ->")["line"] && f["endLine"] == 17;
  CHECK(bodyFold);

  Json selection = s.client.result("textDocument/selectionRange",
                                   Json{{"textDocument", {{"uri", s.project.carUri()}}},
                                        {"positions", {pos(car, "wheel_size),", 1, 2)}}});
  REQUIRE(selection.size() == 1);
  int depth = 0;
  const Json* node = &selection[0];
  Json previous;
  while (node) {
    ++depth;
    node = node->contains("parent") ? &(*node)["parent"] : nullptr;
  }
  CHECK(depth >= 4);  // name, call, rule, file
  CHECK(selection[0]["range"]["start"] == pos(car, "wheel_size),"));

  Json hints = s.client.result("textDocument/inlayHint", Json{{"textDocument", {{"uri", s.project.carUri()}}},
                                                             {"range", {{"start", {{"line", 0}, {"character", 0}}},
                                                                        {"end", {{"line", 100}, {"character", 0}}}}}});
  std::vector<std::string> hintLabels;
  for (const auto& h : hints) hintLabels.push_back(h["label"]);
  CHECK(has(hintLabels, "sx:"));
  CHECK(has(hintLabels, "sz:"));
  CHECK(hints[0]["position"] == pos(car, "1, 1, 1"));
}

TEST_CASE("semantic tokens, full and delta", "[lsp][server]") {
  Session s;
  Json full = s.client.result("textDocument/semanticTokens/full", Json{{"textDocument", {{"uri", s.project.carUri()}}}});
  const Json& data = full["data"];
  REQUIRE(data.size() % 5 == 0);
  REQUIRE(data.size() > 20);
  // Decode and find the declaration of the model.
  std::uint32_t line = 0, column = 0;
  bool modelDeclared = false;
  Json capabilities = s.client.received.empty() ? Json() : Json();
  for (std::size_t i = 0; i < data.size(); i += 5) {
    line += data[i].get<std::uint32_t>();
    column = data[i] == 0 ? column + data[i + 1].get<std::uint32_t>() : data[i + 1].get<std::uint32_t>();
    Json p = pos(s.project.car, "Cabin \"");
    if (line == p["line"] && column == p["character"]) modelDeclared = data[i + 3] == 1 && (data[i + 4].get<int>() & 1);
  }
  CHECK(modelDeclared);
  // One edit on the last line: the delta replaces a small part of the array.
  std::string text = s.project.car + "Extra -> render(Cabin);\n";
  s.client.notify("textDocument/didChange", Json{{"textDocument", {{"uri", s.project.carUri()}, {"version", 2}}},
                                                 {"contentChanges", {{{"text", text}}}}});
  Json delta = s.client.result("textDocument/semanticTokens/full/delta",
                               Json{{"textDocument", {{"uri", s.project.carUri()}}}, {"previousResultId", full["resultId"]}});
  REQUIRE(delta.contains("edits"));
  REQUIRE(delta["edits"].size() == 1);
  CHECK(delta["edits"][0]["start"].get<std::size_t>() == data.size());
  CHECK(delta["edits"][0]["deleteCount"] == 0);
  Json again = s.client.result("textDocument/semanticTokens/full", Json{{"textDocument", {{"uri", s.project.carUri()}}}});
  std::vector<std::uint32_t> rebuilt = data.get<std::vector<std::uint32_t>>();
  auto inserted = delta["edits"][0]["data"].get<std::vector<std::uint32_t>>();
  rebuilt.insert(rebuilt.end(), inserted.begin(), inserted.end());
  CHECK(again["data"].get<std::vector<std::uint32_t>>() == rebuilt);
  // An unknown previous result gives full data.
  Json unknown = s.client.result("textDocument/semanticTokens/full/delta",
                                 Json{{"textDocument", {{"uri", s.project.carUri()}}}, {"previousResultId", "nope"}});
  CHECK(unknown.contains("data"));
}

TEST_CASE("code actions offer the diagnostics' fixes and fix-all", "[lsp][server]") {
  Session s;
  std::string text = s.project.car + "Extra -> container(Bdy), container(Bdy);\n";
  s.client.notify("textDocument/didChange", Json{{"textDocument", {{"uri", s.project.carUri()}, {"version", 2}}},
                                                 {"contentChanges", {{{"text", text}}}}});
  Json range{{"start", pos(text, "Bdy")}, {"end", pos(text, "Bdy", 1, 3)}};
  Json actions = s.client.result("textDocument/codeAction",
                                 Json{{"textDocument", {{"uri", s.project.carUri()}}}, {"range", range},
                                      {"context", {{"diagnostics", Json::array()}}}});
  bool quickFix = false, fixAll = false;
  for (const auto& a : actions) {
    if (a["kind"] == "quickfix" && a["title"].get<std::string>().find("Body") != std::string::npos) {
      quickFix = true;
      CHECK(a["edit"]["changes"][s.project.carUri()][0]["newText"] == "Body");
      CHECK(a["diagnostics"][0]["code"] == "MCL002");
    }
    if (a["kind"] == "source.fixAll.mcl") {
      fixAll = true;
      CHECK(a["edit"]["changes"][s.project.carUri()].size() == 2);
    }
  }
  CHECK(quickFix);
  CHECK(fixAll);
  Json onlyFixAll = s.client.result("textDocument/codeAction",
                                    Json{{"textDocument", {{"uri", s.project.carUri()}}}, {"range", range},
                                         {"context", {{"diagnostics", Json::array()}, {"only", {"source.fixAll"}}}}});
  REQUIRE(onlyFixAll.size() == 1);
  CHECK(onlyFixAll[0]["kind"] == "source.fixAll.mcl");
}

TEST_CASE("formatting gives the formatter's layout", "[lsp][server]") {
  Session s;
  std::string messy = "start   Car ;\nCar->render( Cabin )  ;\nmodel Cabin \"parts/cabin\";";
  s.client.notify("textDocument/didChange", Json{{"textDocument", {{"uri", s.project.carUri()}, {"version", 2}}},
                                                 {"contentChanges", {{{"text", messy}}}}});
  Json edits = s.client.result("textDocument/formatting", Json{{"textDocument", {{"uri", s.project.carUri()}}},
                                                              {"options", {{"tabSize", 4}, {"insertSpaces", true}}}});
  auto expected = mcl::formatSource(messy);
  REQUIRE(expected);
  REQUIRE(edits.size() == 1);
  CHECK(edits[0]["newText"] == *expected);
  Json range = s.client.result("textDocument/rangeFormatting",
                               Json{{"textDocument", {{"uri", s.project.carUri()}}},
                                    {"range", {{"start", {{"line", 1}, {"character", 0}}}, {"end", {{"line", 1}, {"character", 3}}}}},
                                    {"options", {{"tabSize", 4}, {"insertSpaces", true}}}});
  REQUIRE(range.size() == 1);
  CHECK(range[0]["range"]["start"]["line"] == 1);
  // Broken text is left alone.
  s.client.notify("textDocument/didChange", Json{{"textDocument", {{"uri", s.project.carUri()}, {"version", 3}}},
                                                 {"contentChanges", {{{"text", "Car -> ((;"}}}}});
  Json none = s.client.result("textDocument/formatting", Json{{"textDocument", {{"uri", s.project.carUri()}}},
                                                             {"options", {{"tabSize", 4}, {"insertSpaces", true}}}});
  CHECK(none.empty());
}

TEST_CASE("mcl/attributes and mcl/preview follow the extension's contract", "[lsp][server]") {
  Session s;
  Json attrs = s.client.result("mcl/attributes", Json{{"textDocument", {{"uri", s.project.carUri()}}}});
  const Json& list = attrs["attributes"];
  REQUIRE(list.size() >= 5);
  CHECK(list[0]["name"] == "wheel_size");
  CHECK(list[0]["min"] == 0.3);
  CHECK(list[0]["default"] == 0.5);
  CHECK(list[0]["group"] == "Attributes");
  CHECK(list[0]["doc"].get<std::string>().find("Wheel size") != std::string::npos);
  CHECK(list[1]["name"] == "spoiler");
  CHECK(list[1]["default"] == false);
  CHECK_FALSE(list[1].contains("min"));
  bool width = false, shapeKey = false;
  for (const auto& a : list) {
    if (a["name"] == "width") width = a["origin"] == "builtin" && a["group"] == "Dimensions";
    if (a["origin"] == "shapeKey") shapeKey = a["group"] == "Shape keys" && a["min"] == 0 && a["max"] == 1;
  }
  CHECK(width);
  CHECK(shapeKey);

  Json preview = s.client.result("mcl/preview", Json{{"textDocument", {{"uri", s.project.carUri()}}},
                                                     {"values", {{"wheel_size", 0.6}, {"spoiler", true}, {"gone", 1}}},
                                                     {"seed", 7}});
  INFO(preview.dump().substr(0, 400));
  REQUIRE(preview.contains("glb"));
  CHECK(preview["glb"].get<std::string>().rfind("Z2xURg", 0) == 0);  // base64 of "glTF"
  REQUIRE(preview["nodes"].size() >= 1);
  CHECK(preview["nodes"][0]["name"] == "Cabin");
  CHECK(preview["nodes"][0]["rule"] == "Body");
  CHECK(preview["nodes"][0]["range"]["start"] == pos(s.project.car, "render(Cabin)"));
  bool fromInclude = false;
  for (const auto& n : preview["nodes"])
    if (n["rule"] == "Wheel") fromInclude = n["uri"] == s.project.wheelsUri();
  CHECK(fromInclude);
  CHECK(preview["containers"].size() >= 2);

  Json outOfRange = s.client.result("mcl/preview", Json{{"textDocument", {{"uri", s.project.carUri()}}},
                                                        {"values", {{"wheel_size", 5}}}, {"seed", 1}});
  CHECK_FALSE(outOfRange.contains("glb"));
  CHECK(outOfRange["error"]["message"].get<std::string>().find("wheel_size") != std::string::npos);
  CHECK(outOfRange["nodes"].empty());

  Json badSeed = s.client.call("mcl/preview", Json{{"textDocument", {{"uri", s.project.carUri()}}}, {"seed", -1}});
  CHECK(badSeed["error"]["code"] == -32602);
}

TEST_CASE("a changed model file re-diagnoses the documents using it", "[lsp][server]") {
  Project project;
  std::string text = "model Part \"parts/later\";\nstart Car;\nCar -> render(Part), snap_container(Part.front, Car2);\nCar2 -> ;\n";
  LspClient client;
  client.initialize();
  client.open(project.carUri(), text);
  auto before = client.waitDiagnostics(project.carUri());
  REQUIRE(before);
  bool missing = false;
  for (const auto& d : (*before)["params"]["diagnostics"]) missing |= d["code"] == "MCL010";
  CHECK(missing);
  fs::copy_file(project.dir / "parts/cabin.dae", project.dir / "parts/later.dae");
  client.notify("workspace/didChangeWatchedFiles",
                Json{{"changes", {{{"uri", uriOf(project.dir / "parts/later.dae")}, {"type", 1}}}}});
  auto after = client.waitDiagnostics(project.carUri());
  REQUIRE(after);
  for (const auto& d : (*after)["params"]["diagnostics"]) {
    CHECK(d["code"] != "MCL010");
    CHECK(d["code"] != "MCL012");  // the anchor exists in the new part
  }
}

TEST_CASE("positions are UTF-16 by default and UTF-8 when negotiated", "[lsp][server]") {
  Project project;
  // "é" is 2 UTF-8 bytes and 1 UTF-16 unit; "😀" is 4 bytes and 2 units.
  std::string text = "start Car; /* \xc3\xa9\xf0\x9f\x98\x80 */ Car -> container(Nope);\n";
  for (bool utf8 : {false, true}) {
    LspClient client;
    Json caps = utf8 ? Json{{"general", {{"positionEncodings", {"utf-8", "utf-16"}}}}} : Json::object();
    Json init = client.initialize(caps);
    CHECK(init["capabilities"]["positionEncoding"] == (utf8 ? "utf-8" : "utf-16"));
    client.open(project.carUri(), text);
    auto published = client.waitDiagnostics(project.carUri());
    REQUIRE(published);
    int character = -1;
    for (const auto& d : (*published)["params"]["diagnostics"])
      if (d["code"] == "MCL002") character = d["range"]["start"]["character"];
    std::size_t bytes = text.find("Nope");
    CHECK(character == static_cast<int>(utf8 ? bytes : bytes - 1 - 2));
  }
}

TEST_CASE("incremental edits apply, and out-of-range edits are clamped", "[lsp][server]") {
  Session s;
  s.client.waitDiagnostics(s.project.carUri());
  auto edit = [&](int version, Json start, Json end, const std::string& text) {
    s.client.notify("textDocument/didChange",
                    Json{{"textDocument", {{"uri", s.project.carUri()}, {"version", version}}},
                         {"contentChanges", {{{"range", {{"start", start}, {"end", end}}}, {"text", text}}}}});
  };
  // Replace "Body" in the Car rule by "Bdy": MCL002 appears.
  Json p = pos(s.project.car, "Body);");
  Json q = p;
  q["character"] = p["character"].get<int>() + 4;
  edit(2, p, q, "Bdy");
  auto d = s.client.waitDiagnostics(s.project.carUri());
  REQUIRE(d);
  bool unknown = false;
  for (const auto& item : (*d)["params"]["diagnostics"]) unknown |= item["code"] == "MCL002";
  CHECK(unknown);
  // An edit far past the end appends; a reversed range is taken as the range it spans.
  edit(3, Json{{"line", 9999}, {"character", 9999}}, Json{{"line", 99999}, {"character", 0}}, "\nLate -> ;");
  edit(4, q, p, "Body");
  auto after = s.client.waitDiagnostics(s.project.carUri());
  REQUIRE(after);
  Json symbols = s.client.result("textDocument/documentSymbol", Json{{"textDocument", {{"uri", s.project.carUri()}}}});
  bool late = false;
  for (const auto& sym : symbols) late |= sym["name"] == "Late";
  CHECK(late);
}

TEST_CASE("bad input never ends the server", "[lsp][server][robustness]") {
  Session s;
  // Garbage bytes and a malformed header get -32700, and the next message is served.
  s.client.sendRaw("\x01\x02garbage\r\n\r\n");
  auto parseError = s.client.waitFor([](const Json& m) { return m.contains("error") && m["error"]["code"] == -32700; });
  CHECK(parseError);
  s.client.sendRaw("Content-Length: 5\r\n\r\n{oops");
  CHECK(s.client.waitFor([](const Json& m) { return m.contains("error") && m["error"]["code"] == -32700; }));
  // Wrong types: -32602, and unknown documents give empty answers.
  Json wrong = s.client.call("textDocument/hover", Json{{"textDocument", {{"uri", 42}}}, {"position", "x"}});
  CHECK(wrong["error"]["code"] == -32602);
  Json wrongPosition = s.client.call("textDocument/hover", at(s.project.carUri(), Json{{"line", "one"}, {"character", 0}}));
  CHECK(wrongPosition["error"]["code"] == -32602);
  Json unknownDoc = s.client.call("textDocument/hover", at(uriOf(s.project.dir / "nope.mcl"), Json{{"line", 0}, {"character", 0}}));
  CHECK(unknownDoc.contains("result"));
  CHECK(unknownDoc["result"].is_null());
  Json notFile = s.client.call("textDocument/definition", at("untitled:1", Json{{"line", 0}, {"character", 0}}));
  CHECK(notFile["error"]["code"] == -32602);
  Json unknownMethod = s.client.call("textDocument/doesNotExist", Json::object());
  CHECK(unknownMethod["error"]["code"] == -32601);
  s.client.notify("textDocument/didChange", Json{{"textDocument", {{"uri", uriOf(s.project.dir / "nope.mcl")}}},
                                                 {"contentChanges", {{{"text", "x"}}}}});
  s.client.notify("textDocument/didOpen", Json{{"textDocument", {{"uri", s.project.carUri()}}}});  // no text
  // Huge and negative positions are clamped.
  Json far = s.client.call("textDocument/completion", at(s.project.carUri(), Json{{"line", 1e12}, {"character", -5}}));
  CHECK(far.contains("result"));
  // Still serving the real document.
  Json symbols = s.client.result("textDocument/documentSymbol", Json{{"textDocument", {{"uri", s.project.carUri()}}}});
  CHECK(symbols.size() > 5);
  CHECK(s.client.alive());
}

TEST_CASE("requests before initialize, cancellation and the exit status", "[lsp][server]") {
  {
    LspClient client;
    Json early = client.call("textDocument/hover", at("file:///x.mcl", Json{{"line", 0}, {"character", 0}}));
    CHECK(early["error"]["code"] == -32002);
    client.initialize();
    // A cancel that arrives before the request is handled answers it with -32800.
    std::string body1 = Json{{"jsonrpc", "2.0"}, {"method", "$/cancelRequest"}, {"params", {{"id", 777}}}}.dump();
    std::string body2 = Json{{"jsonrpc", "2.0"}, {"id", 777}, {"method", "workspace/symbol"}, {"params", {{"query", ""}}}}.dump();
    client.sendRaw("Content-Length: " + std::to_string(body1.size()) + "\r\n\r\n" + body1 +
                   "Content-Length: " + std::to_string(body2.size()) + "\r\n\r\n" + body2);
    Json cancelled = client.waitResponse(777);
    CHECK(cancelled["error"]["code"] == -32800);
    Json shutdown = client.call("shutdown", nullptr);
    CHECK(shutdown.contains("result"));
    client.notify("exit", nullptr);
    CHECK(client.waitExit() == 0);
  }
  {
    LspClient client;
    client.initialize();
    client.notify("exit", nullptr);
    CHECK(client.waitExit() == 1);
  }
  {
    LspClient client;
    client.initialize();
    // A truncated message and the end of input: the server ends (status 1, no shutdown).
    client.sendRaw("Content-Length: 100\r\n\r\n{\"jsonrpc\":");
    CHECK(client.finish() == 1);
  }
}

TEST_CASE("10 000 random edits keep memory flat", "[lsp][server][robustness]") {
  Session s;
  s.client.waitDiagnostics(s.project.carUri());
  std::mt19937 random(42);
  std::string text = s.project.car;
  auto positionOf = [&](std::size_t offset) {
    std::size_t line = 0, start = 0;
    for (std::size_t i = 0; i < offset; ++i)
      if (text[i] == '\n') {
        ++line;
        start = i + 1;
      }
    return Json{{"line", line}, {"character", offset - start}};
  };
  const char* snippets[] = {"(", ")", ",", ";", "Body", " -> ", "container(", "x", "\n", "\"", "/*", "1.5", "Cabin."};
  long baseline = 0;
  for (int i = 1; i <= 10000; ++i) {
    std::size_t a = random() % (text.size() + 1);
    std::size_t b = std::min(text.size(), a + random() % 6);
    std::string insert = random() % 3 ? snippets[random() % 13] : "";
    if (text.size() > 3000) {
      a = 0;
      b = text.size();
      insert = s.project.car;  // keep the document around its original size
    }
    s.client.notify("textDocument/didChange",
                    Json{{"textDocument", {{"uri", s.project.carUri()}, {"version", i + 1}}},
                         {"contentChanges", {{{"range", {{"start", positionOf(a)}, {"end", positionOf(b)}}}, {"text", insert}}}}});
    text = text.substr(0, a) + insert + text.substr(b);
    if (i % 500 == 0) {
      // Sync: the server has applied every edit once it answers.
      Json symbols = s.client.result("textDocument/documentSymbol", Json{{"textDocument", {{"uri", s.project.carUri()}}}});
      s.client.received.clear();
      if (i == 1000) baseline = s.client.residentKiB();
    }
  }
  long final = s.client.residentKiB();
  // The server applied the edits as we did: the same text opened fresh has the same symbols.
  std::string copyUri = uriOf(s.project.dir / "copy.mcl");
  s.client.open(copyUri, text);
  Json edited = s.client.result("textDocument/documentSymbol", Json{{"textDocument", {{"uri", s.project.carUri()}}}});
  Json fresh = s.client.result("textDocument/documentSymbol", Json{{"textDocument", {{"uri", copyUri}}}});
  CHECK(edited == fresh);
  INFO("resident KiB after 1000 edits: " << baseline << ", after 10000: " << final);
#if MCL_UNDER_ASAN
  // AddressSanitizer keeps freed memory in quarantine, so resident size grows without a leak;
  // LeakSanitizer checks leaks in this build instead.
  WARN("resident KiB after 1000 edits: " << baseline << ", after 10000: " << final << " (not compared under ASan)");
#else
  CHECK(final < baseline * 1.2 + 2048);
#endif
  CHECK(s.client.alive());
}

TEST_CASE("glTF parts in the editor: hover, anchor completion, MCL012, and a .glb that appears wins", "[lsp][server][gltf]") {
  Project project;
  fs::copy_file(fs::path(MCL_SOURCE_DIR) / "examples/parts/car_front.glb", project.dir / "parts/front.glb");
  std::string text =
      "model Front \"parts/front\";\nstart Car;\nCar -> render(Front), snap_container(Front.hood_centre, Car2);\n"
      "Car2 -> ;\n";
  const std::string uri = uriOf(project.dir / "car.mcl");
  LspClient client;
  client.initialize();
  client.open(uri, text);
  auto published = client.waitDiagnostics(uri);
  REQUIRE(published);
  bool unknownAnchor = false;
  for (const auto& d : (*published)["params"]["diagnostics"]) {
    unknownAnchor |= d["code"] == "MCL012" && d["message"].get<std::string>().find("hood_center") != std::string::npos;
    CHECK(d["code"] != "MCL010");
  }
  CHECK(unknownAnchor);

  Json hover = client.result("textDocument/hover", at(uri, pos(text, "render(Front)", 1, 8)));
  const std::string hoverText = hover["contents"]["value"];
  CHECK(hoverText.find("front.glb") != std::string::npos);  // the file the extensionless path chose
  CHECK(hoverText.find("hood_center") != std::string::npos);
  CHECK(hoverText.find("triangles") != std::string::npos);

  std::string typing = text;
  typing.insert(typing.rfind("Car2 -> ") + 8, "snap_container(Front.");
  client.notify("textDocument/didChange",
                Json{{"textDocument", {{"uri", uri}, {"version", 2}}}, {"contentChanges", {{{"text", typing}}}}});
  auto anchors = labels(client.result("textDocument/completion", at(uri, pos(typing, "(Front.", 2, 7))));
  CHECK(has(anchors, "hood_center"));
  CHECK(has(anchors, "wheel_left"));

  // A COLLADA part of the same name is found first; a .glb exported next to it takes over.
  fs::remove(project.dir / "parts/front.glb");
  fs::copy_file(project.dir / "parts/cabin.dae", project.dir / "parts/front.dae");
  client.notify("workspace/didChangeWatchedFiles",
                Json{{"changes", {{{"uri", uriOf(project.dir / "parts/front.glb")}, {"type", 3}}}}});
  client.waitDiagnostics(uri);
  Json daeHover = client.result("textDocument/hover", at(uri, pos(typing, "render(Front)", 1, 8)));
  CHECK(daeHover["contents"]["value"].get<std::string>().find("front.dae") != std::string::npos);
  fs::copy_file(fs::path(MCL_SOURCE_DIR) / "examples/parts/car_front.glb", project.dir / "parts/front.glb");
  client.notify("workspace/didChangeWatchedFiles",
                Json{{"changes", {{{"uri", uriOf(project.dir / "parts/front.glb")}, {"type", 1}}}}});
  client.waitDiagnostics(uri);
  Json glbHover = client.result("textDocument/hover", at(uri, pos(typing, "render(Front)", 1, 8)));
  CHECK(glbHover["contents"]["value"].get<std::string>().find("front.glb") != std::string::npos);
}

TEST_CASE("edits patched into a document keep one finding per unused suppression", "[lsp][server]") {
  // The patched analysis starts from the analysis's own findings, not from the finalized ones.
  Project project;
  const std::string text = "start Car;\nCar -> container(1, 1, 1, Bottom, Car);  // mcl-ignore MCL103\n"
                           "Other -> container(1, 1, 1, Bottom, Car);\n";
  writeFile(project.dir / "car.mcl", text);
  LspClient client;
  client.initialize();
  client.open(project.carUri(), text);
  auto count111 = [](const Json& published) {
    int n = 0;
    for (const auto& d : published["params"]["diagnostics"]) n += d["code"] == "MCL111";
    return n;
  };
  auto first = client.waitDiagnostics(project.carUri());
  REQUIRE(first);
  CHECK(count111(*first) == 1);
  for (int version = 2; version <= 4; ++version) {
    client.notify("textDocument/didChange",
                  Json{{"textDocument", {{"uri", project.carUri()}, {"version", version}}},
                       {"contentChanges", Json::array({Json{{"range", {{"start", {{"line", 2}, {"character", 20}}},
                                                                        {"end", {{"line", 2}, {"character", 20}}}}},
                                                             {"text", " "}}})}});
    auto published = client.waitDiagnostics(project.carUri());
    REQUIRE(published);
    CHECK(count111(*published) == 1);
  }
}

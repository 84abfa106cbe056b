// Every limit that bounds what an input file controls: each is hit on purpose and must give a
// clear error (with a location where one exists), never a crash, a hang or an unbounded
// allocation.
#include <catch2/catch.hpp>

#include <algorithm>
#include <sstream>
#include <string>

#include "mcl/engine/collada.h"
#include "mcl/engine/generator.h"
#include "mcl/engine/model_provider.h"
#include "mcl/lang/analysis.h"
#include "mcl/lang/parser.h"
#include "mcl/lsp/lsp_server.h"
#include "mcl/lsp/message_reader.h"
#include "memory_loader.h"
#include "repeat.h"

using namespace mcl;

namespace {

using test::repeat;

const Diagnostic* findMessage(const std::vector<Diagnostic>& diagnostics, const std::string& part) {
  for (const auto& d : diagnostics)
    if (d.message.find(part) != std::string::npos) return &d;
  return nullptr;
}

// A triangle mesh of `triangles` triangles (one shared vertex fan) inside nodes nested `depth` deep.
std::string colladaDocument(std::size_t triangles, int depth, const std::string& primitive = "") {
  std::string positions, indices;
  for (std::size_t i = 0; i < triangles + 2; ++i) positions += std::to_string(i) + " " + std::to_string(i % 7) + " 0 ";
  for (std::size_t i = 0; i < triangles; ++i)
    indices += "0 " + std::to_string(i + 1) + " " + std::to_string(i + 2) + " ";
  std::string prim = primitive.empty() ? "<triangles count=\"" + std::to_string(triangles) +
                                             "\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/><p>" + indices +
                                             "</p></triangles>"
                                       : primitive;
  std::string open, close;
  for (int i = 0; i < depth; ++i) {
    open += "<node id=\"n" + std::to_string(i) + "\">";
    close += "</node>";
  }
  const std::size_t count = (triangles + 2) * 3;
  return "<?xml version=\"1.0\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
         "<library_geometries><geometry id=\"g\"><mesh><source id=\"p\"><float_array id=\"pa\" count=\"" +
         std::to_string(count) + "\">" + positions +
         "</float_array><technique_common><accessor source=\"#pa\" count=\"" + std::to_string(triangles + 2) +
         "\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
         "<param name=\"Z\" type=\"float\"/></accessor></technique_common></source>"
         "<vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\"/></vertices>" +
         prim +
         "</mesh></geometry></library_geometries>\n<library_visual_scenes><visual_scene id=\"s\">" + open +
         "<node id=\"leaf\"><instance_geometry url=\"#g\"/></node>" + close +
         "</visual_scene></library_visual_scenes><scene><instance_visual_scene url=\"#s\"/></scene></COLLADA>\n";
}

}  // namespace

TEST_CASE("COLLADA: the document builder itself gives a loadable part", "[limits][collada]") {
  engine::LoadError error;
  auto part = engine::loadColladaText(colladaDocument(4, 3), "ok.dae", error);
  INFO(error.format());
  REQUIRE(part);
}

TEST_CASE("COLLADA: the triangle limit is an error with a location", "[limits][collada]") {
  engine::LoadLimits limits;
  limits.maxTriangles = 10;
  engine::LoadError error;
  auto part = engine::loadColladaText(colladaDocument(11, 0), "many.dae", error, limits);
  REQUIRE_FALSE(part);
  CHECK_THAT(error.message, Catch::Contains("more than 10 triangles"));
  CHECK(error.line > 0);
  // Exactly at the limit is fine.
  CHECK(engine::loadColladaText(colladaDocument(10, 0), "ten.dae", error, limits));
}

TEST_CASE("COLLADA: one polygon with too many corners is refused", "[limits][collada]") {
  engine::LoadLimits limits;
  limits.maxPolygonCorners = 5;
  std::string polylist =
      "<polylist count=\"1\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/><vcount>6</vcount>"
      "<p>0 1 2 3 4 5</p></polylist>";
  engine::LoadError error;
  auto part = engine::loadColladaText(colladaDocument(4, 0, polylist), "corners.dae", error, limits);
  REQUIRE_FALSE(part);
  CHECK_THAT(error.message, Catch::Contains("5"));
  CHECK(error.line > 0);
}

TEST_CASE("COLLADA: node nesting deeper than the limit is refused, not recursed into", "[limits][collada]") {
  engine::LoadLimits limits;
  limits.maxNodeDepth = 32;
  engine::LoadError error;
  CHECK(engine::loadColladaText(colladaDocument(1, 30), "shallow.dae", error, limits));
  auto part = engine::loadColladaText(colladaDocument(1, 40), "deep.dae", error, limits);
  REQUIRE_FALSE(part);
  CHECK_THAT(error.message, Catch::Contains("nested more than 32"));
  // The default limit on a document far deeper than it (the XML reader itself stops at its own depth).
  error = {};
  CHECK_FALSE(engine::loadColladaText(colladaDocument(1, 5000), "very-deep.dae", error));
  CHECK_FALSE(error.message.empty());
}

TEST_CASE("COLLADA: an instance_node cycle stops at the depth limit", "[limits][collada]") {
  std::string doc = colladaDocument(1, 0);
  const std::string nodes =
      "<library_nodes><node id=\"a\"><instance_node url=\"#b\"/></node><node id=\"b\"><instance_node url=\"#a\"/>"
      "</node></library_nodes>";
  doc.replace(doc.find("<library_visual_scenes>"), 0, nodes);
  doc.replace(doc.find("<node id=\"leaf\">"), 0, "<node id=\"start\"><instance_node url=\"#a\"/></node>");
  engine::LoadError error;
  REQUIRE_FALSE(engine::loadColladaText(doc, "cycle.dae", error));
  CHECK_THAT(error.message, Catch::Contains("nested more than"));
}

TEST_CASE("COLLADA: files over the size limit are refused before they are read", "[limits][collada]") {
  engine::LoadLimits limits;
  limits.maxFileBytes = 100;
  engine::LoadError error;
  const std::string path = std::string(MCL_SOURCE_DIR) + "/fuzz/corpus/collada/transforms.dae";
  REQUIRE_FALSE(engine::loadColladaFile(path, error, limits));
  CHECK_THAT(error.message, Catch::Contains("100"));
  CHECK_FALSE(error.notFound);
}

TEST_CASE("COLLADA: a DTD's entities are neither fetched nor expanded", "[limits][collada][security]") {
  const std::string path = std::string(MCL_SOURCE_DIR) + "/fuzz/corpus/collada/entity.dae";
  engine::LoadError error;
  auto part = engine::loadColladaFile(path, error);
  // Loaded or refused, the text of the external file must never appear anywhere.
  if (part) {
    for (const auto& anchor : engine::describePart(*part).anchors) CHECK(anchor.name.find("root:") == std::string::npos);
  } else {
    CHECK(error.message.find("root:") == std::string::npos);
  }
}

TEST_CASE("front end: the expression depth limit names the limit", "[limits][lang]") {
  // Parentheses leave no node in the tree; unary minus does.
  const std::string text = "attr float x (0, 1, 0.5);\nstart A;\nA -> " + repeat("-", 300) + "x > 0 ? container(B);\nB -> ;\n";
  test::MemoryLoader loader({{"/m/a.mcl", text}});
  auto program = analyze("/m/a.mcl", loader);
  const Diagnostic* d = findMessage(program->diagnostics, "nested more than");
  REQUIRE(d);
  CHECK(d->where.file == 0);
  CHECK(d->where.range.begin > 0);
}

TEST_CASE("front end: syntax errors per file are capped with a note", "[limits][lang]") {
  const std::string text = repeat("A -> ;;; render( ;\n", 500);
  ParseOptions options;
  options.maxSyntaxErrors = 10;
  ParseResult parsed = parse(0, text, options);
  std::size_t errors = 0;
  for (const auto& d : parsed.diagnostics)
    if (d.severity == Severity::Error) ++errors;
  CHECK(errors <= 11);  // the cap, plus at most the one that says how many were dropped
  CHECK(errors >= 10);
}

TEST_CASE("front end: diagnostics per file are capped", "[limits][lang]") {
  std::string text = "start A;\nA -> container(B);\nB -> ;\n";
  for (int i = 0; i < 2000; ++i) text += "R" + std::to_string(i) + " -> render(nothing" + std::to_string(i) + ");\n";
  test::MemoryLoader loader({{"/m/a.mcl", text}});
  AnalysisOptions options;
  options.maxDiagnosticsPerFile = 100;
  auto program = analyze("/m/a.mcl", loader, options);
  CHECK(program->diagnostics.size() <= 101);
  CHECK(program->diagnostics.size() >= 100);
}

TEST_CASE("front end: a long include chain and an include cycle end", "[limits][lang]") {
  std::map<std::string, std::string> files;
  files["/m/a.mcl"] = "include \"f0.mcl\";\nstart A;\nA -> container(B);\nB -> ;\n";
  for (int i = 0; i < 2000; ++i)
    files["/m/f" + std::to_string(i) + ".mcl"] = "include \"f" + std::to_string(i + 1) + ".mcl\";\n";
  files["/m/f2000.mcl"] = "include \"a.mcl\";\n";
  test::MemoryLoader loader(files);
  // The default limit of 1000 files per program ends the chain first, with the limit named.
  auto program = analyze("/m/a.mcl", loader);
  REQUIRE(program);
  CHECK(program->files.size() == 1000);
  CHECK(findMessage(program->diagnostics, "1000 files, the limit"));
  AnalysisOptions options;
  options.maxFiles = 5000;
  auto whole = analyze("/m/a.mcl", loader, options);
  CHECK(whole->files.size() == 2002);
  CHECK(findMessage(whole->diagnostics, "include cycle"));
}

TEST_CASE("generator: depth, container and triangle limits stop the example car with their codes", "[limits][generator]") {
  engine::PartCache parts;
  FileSystemLoader disk;
  AnalysisOptions options;
  options.models = &parts;
  auto program = analyze(std::string(MCL_SOURCE_DIR) + "/examples/hatchback/hatchback.mcl", disk, options);
  std::vector<Diagnostic> diagnostics;
  auto compiled = engine::CompiledProgram::compile(*program, engine::partSource(parts), diagnostics);
  REQUIRE(compiled);
  struct Case {
    Code code;
    engine::Limits limits;
  };
  engine::Limits depth, containers, triangles;
  depth.maxDepth = 0;
  containers.maxContainers = 1;
  triangles.maxTriangles = 10;
  for (const Case& c : {Case{codes::DepthLimit, depth}, Case{codes::ContainerLimit, containers},
                        Case{codes::TriangleLimit, triangles}}) {
    INFO(c.code.code());
    engine::GenerationRequest request;
    request.limits = c.limits;
    engine::Generator generator(compiled);
    engine::Scene scene;
    std::vector<Diagnostic> errors;
    CHECK_FALSE(generator.generate(request, scene, errors));
    REQUIRE_FALSE(errors.empty());
    CHECK(hasCode(errors.front(), c.code));
    CHECK_FALSE(errors.front().message.empty());
  }
}

TEST_CASE("language server: an oversized message is answered with an error and the server goes on", "[limits][lsp]") {
  auto frame = [](const std::string& body) { return "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body; };
  std::string huge = "{\"jsonrpc\":\"2.0\",\"id\":1,\"method\":\"initialize\",\"params\":{\"x\":\"" + std::string(5000, 'a') + "\"}}";
  std::string input = frame(huge) +
                      frame(R"({"jsonrpc":"2.0","id":2,"method":"initialize","params":{"capabilities":{}}})") +
                      frame(R"({"jsonrpc":"2.0","id":3,"method":"shutdown"})") + frame(R"({"jsonrpc":"2.0","method":"exit"})");
  // runServer's reader thread may still be reading the stream after it returns.
  static std::istringstream in;
  in.str(input);
  std::ostringstream out;
  lsp::Workspace workspace;
  lsp::ReaderLimits limits;
  limits.maxMessageBytes = 4096;
  int status = lsp::runServer(in, out, workspace, {}, limits);
  CHECK(status == 0);
  const std::string written = out.str();
  CHECK_THAT(written, Catch::Contains("4096"));               // the error names the limit
  CHECK_THAT(written, Catch::Contains("\"capabilities\""));  // the next initialize was answered
}

namespace {

// A language server on a workspace with small limits; everything it sends is kept.
struct SmallServer {
  lsp::Workspace workspace;
  std::vector<nlohmann::json> sent;
  lsp::LspServer server;
  explicit SmallServer(lsp::WorkspaceOptions options, nlohmann::json initializeParams = {{"capabilities", nlohmann::json::object()}})
      : workspace(std::move(options)), server(workspace, [this](const nlohmann::json& m) { sent.push_back(m); }) {
    server.dispatcher().handle({{"jsonrpc", "2.0"}, {"id", 1}, {"method", "initialize"}, {"params", initializeParams}});
    server.dispatcher().handle({{"jsonrpc", "2.0"}, {"method", "initialized"}, {"params", nlohmann::json::object()}});
  }
  void open(const std::string& path, const std::string& text) {
    server.dispatcher().handle({{"jsonrpc", "2.0"}, {"method", "textDocument/didOpen"},
                                {"params", {{"textDocument", {{"uri", "file://" + path}, {"languageId", "mcl"}, {"version", 1}, {"text", text}}}}}});
    server.publishStale();
  }
  void insert(const std::string& path, const std::string& text, int version) {
    nlohmann::json change{{"range", {{"start", {{"line", 0}, {"character", 0}}}, {"end", {{"line", 0}, {"character", 0}}}}},
                          {"text", text}};
    server.dispatcher().handle({{"jsonrpc", "2.0"}, {"method", "textDocument/didChange"},
                                {"params", {{"textDocument", {{"uri", "file://" + path}, {"version", version}}},
                                            {"contentChanges", nlohmann::json::array({change})}}}});
    server.publishStale();
  }
  // The diagnostics last published for `path`.
  nlohmann::json published(const std::string& path) const {
    for (auto it = sent.rbegin(); it != sent.rend(); ++it)
      if (it->value("method", "") == "textDocument/publishDiagnostics" && (*it)["params"]["uri"] == "file://" + path)
        return (*it)["params"]["diagnostics"];
    return nullptr;
  }
};

}  // namespace

TEST_CASE("language server: a document grown over the size limit by edits reports the limit, not analysed",
          "[limits][lsp]") {
  lsp::WorkspaceOptions options;
  options.maxDocumentBytes = 200;
  SmallServer s(options);
  const std::string path = "/m/grow.mcl";
  s.open(path, "start A;\nA -> ;\n");
  REQUIRE(s.published(path).is_array());
  CHECK(s.published(path).empty());
  for (int i = 0; i < 30; ++i) s.insert(path, "// ten chars\n", 2 + i);  // grows past 200 bytes
  const auto diagnostics = s.published(path);
  REQUIRE(diagnostics.size() == 1);
  CHECK(diagnostics[0]["code"] == "MCL020");
  CHECK_THAT(diagnostics[0]["message"].get<std::string>(), Catch::Contains("200 bytes"));
  CHECK(s.workspace.text(path)->empty());  // the text over the limit is not held
  // A full-text change within the limit brings it back.
  s.server.dispatcher().handle({{"jsonrpc", "2.0"}, {"method", "textDocument/didChange"},
                                {"params", {{"textDocument", {{"uri", "file://" + path}, {"version", 99}}},
                                            {"contentChanges", nlohmann::json::array({{{"text", "start A;\nA -> ;\n"}}})}}}});
  s.server.publishStale();
  CHECK(s.published(path).empty());
}

TEST_CASE("language server: documents over the open-documents limit are refused with a message and a diagnostic",
          "[limits][lsp]") {
  lsp::WorkspaceOptions options;
  options.maxOpenDocuments = 3;
  options.maxOpenBytes = 1000;
  SmallServer s(options);
  for (int i = 0; i < 3; ++i) s.open("/m/d" + std::to_string(i) + ".mcl", "start A;\nA -> ;\n");
  CHECK(s.workspace.openPaths().size() == 3);
  s.open("/m/d3.mcl", "start A;\nA -> ;\n");
  CHECK(s.workspace.openPaths().size() == 3);
  CHECK_FALSE(s.workspace.isOpen("/m/d3.mcl"));
  const auto diagnostics = s.published("/m/d3.mcl");
  REQUIRE(diagnostics.size() == 1);
  CHECK(diagnostics[0]["code"] == "MCL020");
  CHECK_THAT(diagnostics[0]["message"].get<std::string>(), Catch::Contains("3 documents"));
  bool shown = false;
  for (const auto& m : s.sent)
    if (m.value("method", "") == "window/showMessage" && m["params"]["message"].get<std::string>().find("3 documents") != std::string::npos)
      shown = true;
  CHECK(shown);
  // The bytes of all open documents together are bounded too.
  s.server.dispatcher().handle({{"jsonrpc", "2.0"}, {"method", "textDocument/didClose"},
                                {"params", {{"textDocument", {{"uri", "file:///m/d2.mcl"}}}}}});
  s.open("/m/big.mcl", "start A;\nA -> ;\n" + std::string(990, ' '));
  REQUIRE(s.published("/m/big.mcl").size() == 1);
  CHECK(s.published("/m/big.mcl")[0]["code"] == "MCL020");
}

TEST_CASE("language server: the editor's workspace folders are where include paths may lead", "[paths][lsp]") {
  const std::string car = "/m/project/cars/car.mcl", common = "/m/shared/common.mcl";
  const std::string text = "include \"../../shared/common.mcl\";\nstart Car;\nCar -> container(Common);\n";
  auto codes = [](const nlohmann::json& diagnostics) {
    std::vector<std::string> out;
    for (const auto& d : diagnostics) out.push_back(d["code"]);
    return out;
  };
  SmallServer alone(lsp::WorkspaceOptions{});
  alone.open(common, "Common -> ;\n");
  alone.open(car, text);
  CHECK(codes(alone.published(car)) == std::vector<std::string>{"MCL019", "MCL002"});

  SmallServer inFolder(lsp::WorkspaceOptions{},
                       {{"capabilities", nlohmann::json::object()},
                        {"workspaceFolders", nlohmann::json::array({{{"uri", "file:///m"}, {"name", "m"}}})}});
  inFolder.open(common, "Common -> ;\n");
  inFolder.open(car, text);
  const auto found = codes(inFolder.published(car));
  CHECK(std::count(found.begin(), found.end(), "MCL019") == 0);
  CHECK(std::count(found.begin(), found.end(), "MCL002") == 0);  // common.mcl was read: Common is known
}

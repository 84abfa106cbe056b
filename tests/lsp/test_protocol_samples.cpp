// The mcl/* messages of the extension's contract (vscode-extension/src/protocol.ts) as the
// server's protocol layer reads and writes them. The samples are shared with the extension's
// unit tests (test/unit/protocol.test.ts), which check that they carry every field protocol.ts
// declares and no other; here each sample must survive the server's from_json → to_json
// unchanged, and every field the server can write must appear in them. A field added, renamed
// or dropped on either side fails one of the two.
#include <catch2/catch.hpp>

#include <fstream>
#include <set>
#include <sstream>

#include "mcl/lsp/lsp_server.h"
#include "mcl/lsp/protocol/json.h"

namespace {

using Json = nlohmann::json;
namespace protocol = mcl::lsp::protocol;

Json samples() {
  std::ifstream in(MCL_SOURCE_DIR "/vscode-extension/test/protocol/samples.json");
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  return Json::parse(text.str());
}

template <class T>
Json roundTrip(const Json& sample) {
  T typed = protocol::readParams<T>(sample);
  return Json(typed);
}

void addKeys(std::set<std::string>& keys, const Json& object) {
  for (const auto& [key, value] : object.items()) keys.insert(key);
}

std::set<std::string> keysOf(const Json& object) {
  std::set<std::string> keys;
  addKeys(keys, object);
  return keys;
}

}  // namespace

TEST_CASE("the shared mcl/* samples round-trip through the protocol layer", "[lsp][protocol]") {
  const Json all = samples()["requests"];
  const Json& attributes = all["mcl/attributes"];
  const Json& preview = all["mcl/preview"];
  for (const auto& sample : attributes["params"]) CHECK(roundTrip<protocol::AttributesParams>(sample) == sample);
  for (const auto& sample : attributes["results"]) CHECK(roundTrip<protocol::AttributesResult>(sample) == sample);
  for (const auto& sample : preview["params"]) CHECK(roundTrip<protocol::PreviewParams>(sample) == sample);
  for (const auto& sample : preview["results"]) CHECK(roundTrip<protocol::PreviewResult>(sample) == sample);
}

TEST_CASE("every field the server writes appears in the shared samples", "[lsp][protocol]") {
  const Json all = samples()["requests"];
  std::set<std::string> attributeKeys, attributesResultKeys, nodeKeys, containerKeys, errorKeys, previewKeys, paramsKeys;
  for (const auto& result : all["mcl/attributes"]["results"]) {
    addKeys(attributesResultKeys, result);
    for (const auto& a : result["attributes"]) addKeys(attributeKeys, a);
  }
  for (const auto& result : all["mcl/preview"]["results"]) {
    addKeys(previewKeys, result);
    for (const auto& n : result["nodes"]) addKeys(nodeKeys, n);
    if (result.contains("containers"))
      for (const auto& c : result["containers"]) addKeys(containerKeys, c);
    if (result.contains("error")) addKeys(errorKeys, result["error"]);
  }
  for (const auto& params : all["mcl/preview"]["params"]) addKeys(paramsKeys, params);

  // Each struct with every optional field set: what the server can write at most.
  protocol::AttributeInfo attribute;
  attribute.min = 0;
  attribute.max = 1;
  attribute.doc = "doc";
  attribute.values = std::vector<std::string>{"a"};
  CHECK(keysOf(Json(attribute)) == attributeKeys);
  CHECK(keysOf(Json(protocol::AttributesResult{})) == attributesResultKeys);
  protocol::PreviewNode node;
  node.uri = "file:///a.mcl";
  CHECK(keysOf(Json(node)) == nodeKeys);
  protocol::PreviewContainer container;
  container.range = protocol::Range{};
  container.uri = "file:///a.mcl";
  CHECK(keysOf(Json(container)) == containerKeys);
  protocol::PreviewError error;
  error.uri = "file:///a.mcl";
  CHECK(keysOf(Json(error)) == errorKeys);
  protocol::PreviewResult result;
  result.glb = "";
  result.containers.emplace();
  result.error.emplace();
  CHECK(keysOf(Json(result)) == previewKeys);
  protocol::PreviewParams params;
  params.primaryColor = params.secondaryColor = "#000000";
  params.originalColors = true;
  CHECK(keysOf(Json(params)) == paramsKeys);
}

TEST_CASE("the server binds every method of the shared samples", "[lsp][protocol]") {
  mcl::lsp::Workspace workspace;
  std::vector<Json> sent;
  mcl::lsp::LspServer server(workspace, [&](const Json& m) { sent.push_back(m); });
  server.dispatcher().handle({{"jsonrpc", "2.0"}, {"id", 0}, {"method", "initialize"}, {"params", Json::object()}});
  int id = 0;
  const Json requests = samples()["requests"];  // held: a range-for would not keep samples()'s result alive
  for (const auto& [method, shapes] : requests.items()) {
    INFO(method);
    sent.clear();
    server.dispatcher().handle({{"jsonrpc", "2.0"}, {"id", ++id}, {"method", method}, {"params", shapes["params"][0]}});
    REQUIRE(sent.size() == 1);
    // Known, and the document is not open: InvalidParams saying so, not MethodNotFound.
    CHECK(sent[0]["error"]["code"] == mcl::lsp::error_code::InvalidParams);
    CHECK(sent[0]["error"]["message"].get<std::string>().find("not open") != std::string::npos);
  }
}

TEST_CASE("malformed params are answered with InvalidParams naming the field", "[lsp][protocol]") {
  mcl::lsp::Workspace workspace;
  std::vector<Json> sent;
  mcl::lsp::LspServer server(workspace, [&](const Json& m) { sent.push_back(m); });
  server.dispatcher().handle({{"jsonrpc", "2.0"}, {"id", 0}, {"method", "initialize"}, {"params", Json::object()}});
  const Json document{{"uri", "file:///project/car.mcl"}};
  const Json origin{{"line", 0}, {"character", 0}};
  struct Case {
    const char* method;
    Json params;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"textDocument/hover", Json{{"position", {{"line", 0}, {"character", 0}}}}, "params.textDocument must be an object"},
      {"textDocument/hover", Json{{"textDocument", {{"uri", 42}}}, {"position", {{"line", 0}, {"character", 0}}}},
       "params.textDocument.uri must be a string"},
      {"textDocument/hover", Json{{"textDocument", document}, {"position", {{"line", "one"}, {"character", 0}}}},
       "params.position.line must be a number"},
      {"textDocument/completion", Json{{"textDocument", document}}, "params.position must be an object"},
      {"textDocument/rename", Json{{"textDocument", document}, {"position", {{"line", 0}, {"character", 0}}}},
       "params.newName must be a string"},
      {"textDocument/codeAction", Json{{"textDocument", document}, {"range", Json{{"start", origin}}}},
       "params.range.end must be an object"},
      {"textDocument/selectionRange", Json{{"textDocument", document}, {"positions", Json::array({Json{{"line", 1}}})}},
       "params.positions[0].character must be a number"},
      {"mcl/preview", Json{{"textDocument", document}, {"seed", -1}}, "params.seed must be a whole number in [0, 2^32)"},
      // A string is an enum value's name (1.2), so a list is the wrong type.
      {"mcl/preview", Json{{"textDocument", document}, {"values", {{"doors", Json::array({2})}}}, {"seed", 1}},
       "params.values.doors must be a number, a boolean or an enum value's name"},
  };
  int id = 0;
  for (const auto& c : cases) {
    INFO(c.method << " " << c.params.dump());
    sent.clear();
    server.dispatcher().handle({{"jsonrpc", "2.0"}, {"id", ++id}, {"method", c.method}, {"params", c.params}});
    REQUIRE(sent.size() == 1);
    CHECK(sent[0]["error"]["code"] == mcl::lsp::error_code::InvalidParams);
    CHECK(sent[0]["error"]["message"] == std::string("invalid params for ") + c.method + ": " + c.message);
  }
  // A notification has nobody to answer: the client is told in its log.
  sent.clear();
  server.dispatcher().handle({{"jsonrpc", "2.0"}, {"method", "textDocument/didOpen"}, {"params", {{"textDocument", document}}}});
  REQUIRE(sent.size() == 1);
  CHECK(sent[0]["method"] == "window/logMessage");
  CHECK(sent[0]["params"]["message"].get<std::string>().find("params.textDocument.text must be a string") != std::string::npos);
}

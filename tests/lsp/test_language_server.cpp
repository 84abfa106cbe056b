// The typed server (language_server.h) driven without JSON, as an embedder would: protocol
// structs in, protocol structs out, its own messages through a ClientChannel.
#include <catch2/catch.hpp>

#include "mcl/lsp/language_server.h"

namespace {

using namespace mcl::lsp;

struct RecordingClient : ClientChannel {
  std::vector<protocol::PublishDiagnosticsParams> published;
  std::vector<protocol::MessageParams> shown, logged;
  std::vector<protocol::RegisterWatchedFilesParams> registrations;
  int refreshes = 0;
  void publishDiagnostics(const protocol::PublishDiagnosticsParams& p) override { published.push_back(p); }
  void logMessage(const protocol::MessageParams& p) override { logged.push_back(p); }
  void showMessage(const protocol::MessageParams& p) override { shown.push_back(p); }
  void registerWatchedFiles(const protocol::RegisterWatchedFilesParams& p) override { registrations.push_back(p); }
  void refreshDiagnostics() override { ++refreshes; }
};

// The client's own spelling of the URI (an authority, an escaped character) is what it gets back.
const std::string kUri = "file://localhost/typed/my%20car.mcl";

}  // namespace

TEST_CASE("the typed server pushes diagnostics under the client's spelling of the URI", "[lsp][typed]") {
  Workspace workspace;
  RecordingClient client;
  LanguageServer server(workspace, client);
  protocol::InitializeParams init;
  init.positionEncodings = {"utf-16", "utf-8"};
  init.watchedFilesDynamicRegistration = true;
  protocol::InitializeResult result = server.initialize(init);
  CHECK(result.positionEncoding == "utf-8");
  CHECK(result.semanticTokenTypes.size() == 16);
  server.initialized({});
  REQUIRE(client.registrations.size() == 1);
  CHECK(client.registrations[0].globPatterns.size() == 5);

  server.didOpen({kUri, "start Car;\nCar -> container(Whel);\nWheel -> container(Wheel);\n", 3});
  server.publishStale();
  REQUIRE(client.published.size() == 1);
  const auto& published = client.published[0];
  CHECK(published.uri == kUri);
  CHECK(published.version == 3);
  bool unknownRule = false;
  for (const auto& d : published.diagnostics)
    if (d.code == "MCL002") {
      unknownRule = true;
      CHECK(d.severity == 1);
      CHECK(d.range.start.line == 1);
      CHECK(d.range.start.character == 17);
    }
  CHECK(unknownRule);

  auto hover = server.hover({{kUri}, {2, 1}});
  REQUIRE(hover);
  CHECK(hover->markdown.find("Wheel") != std::string::npos);
  auto edit = server.rename({{kUri}, {2, 1}, "Tyre"});
  REQUIRE(edit.changes.size() == 1);
  CHECK(edit.changes[0].first == kUri);
  CHECK(edit.changes[0].second.size() == 2);  // the declaration and its use

  server.didClose({{kUri}});
  REQUIRE(client.published.size() == 2);
  CHECK(client.published[1].diagnostics.empty());
  CHECK_FALSE(client.published[1].version);
}

TEST_CASE("a client that pulls diagnostics gets no pushes, only refresh requests it supports", "[lsp][typed]") {
  Workspace workspace;
  RecordingClient client;
  LanguageServer server(workspace, client);
  protocol::InitializeParams init;
  init.pullDiagnostics = true;
  init.diagnosticRefreshSupport = true;
  server.initialize(init);
  server.didOpen({"file:///typed/pull.mcl", "start Car;\nCar -> container(Whel);\n", 1});
  server.publishStale();
  CHECK(client.published.empty());
  CHECK(client.refreshes == 1);
  auto report = server.diagnostic({{"file:///typed/pull.mcl"}});
  CHECK_FALSE(report.items.empty());
  CHECK_THROWS_AS(server.hover({{"untitled:1"}, {0, 0}}), mcl::lsp::RpcError);
}

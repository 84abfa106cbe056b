#include <catch2/catch.hpp>

#include <stdexcept>
#include <vector>

#include "mcl/lsp/protocol/dispatcher.h"

using mcl::lsp::Dispatcher;
using mcl::lsp::RpcError;
using Json = nlohmann::json;
namespace code = mcl::lsp::error_code;

namespace {

struct Harness {
  std::vector<Json> sent;
  Dispatcher dispatcher{[this](const Json& m) { sent.push_back(m); }};
  Harness() {
    dispatcher.onRequest("initialize", [](const Json&) { return Json{{"capabilities", Json::object()}}; });
    dispatcher.onRequest("echo", [](const Json& p) { return p.at("value"); });
    dispatcher.onRequest("boom", [](const Json&) -> Json { throw std::runtime_error("kaput"); });
    dispatcher.onRequest("refuse", [](const Json&) -> Json { throw RpcError(code::RequestFailed, "no"); });
    dispatcher.onNotification("note", [this](const Json& p) { notes.push_back(p); });
    dispatcher.onNotification("bad-note", [](const Json&) { throw std::runtime_error("inside a notification"); });
    dispatcher.log = [this](const std::string& text) { logged.push_back(text); };
  }
  std::vector<Json> notes;
  std::vector<std::string> logged;
  Json last() const { return sent.empty() ? Json() : sent.back(); }
  void initialize() {
    dispatcher.handle(Json{{"jsonrpc", "2.0"}, {"id", 0}, {"method", "initialize"}, {"params", Json::object()}});
  }
  int lastErrorCode() const { return last().contains("error") ? last()["error"]["code"].get<int>() : 0; }
};

Json request(int id, const std::string& method, Json params = Json::object()) {
  return Json{{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", params}};
}

}  // namespace

TEST_CASE("requests before initialize are refused with -32002", "[lsp][dispatcher]") {
  Harness h;
  h.dispatcher.handle(request(1, "echo", {{"value", 3}}));
  CHECK(h.lastErrorCode() == code::ServerNotInitialized);
  CHECK(h.last()["id"] == 1);
  h.dispatcher.handle(Json{{"jsonrpc", "2.0"}, {"method", "note"}, {"params", Json::object()}});
  CHECK(h.notes.empty());  // notifications before initialize are dropped
  h.initialize();
  CHECK(h.last()["result"].contains("capabilities"));
  CHECK(h.dispatcher.initialized());
  h.dispatcher.handle(request(2, "echo", {{"value", 3}}));
  CHECK(h.last()["result"] == 3);
  h.dispatcher.handle(request(3, "initialize"));
  CHECK(h.lastErrorCode() == code::InvalidRequest);
}

TEST_CASE("parse errors, invalid requests and unknown methods get their codes", "[lsp][dispatcher]") {
  Harness h;
  h.initialize();
  h.dispatcher.handleText("{not json");
  CHECK(h.lastErrorCode() == code::ParseError);
  CHECK(h.last()["id"].is_null());
  h.dispatcher.handleText("42");
  CHECK(h.lastErrorCode() == code::InvalidRequest);
  h.dispatcher.handle(Json{{"id", 5}, {"method", "echo"}});
  CHECK(h.lastErrorCode() == code::InvalidRequest);  // no "jsonrpc"
  h.dispatcher.handle(Json{{"jsonrpc", "2.0"}, {"id", 6}, {"method", 17}});
  CHECK(h.lastErrorCode() == code::InvalidRequest);
  h.dispatcher.handle(Json{{"jsonrpc", "2.0"}, {"id", Json::array()}, {"method", "echo"}});
  CHECK(h.lastErrorCode() == code::InvalidRequest);
  h.dispatcher.handle(request(7, "no/such/method"));
  CHECK(h.lastErrorCode() == code::MethodNotFound);
  CHECK(h.last()["id"] == 7);
  h.dispatcher.handle(Json{{"jsonrpc", "2.0"}, {"id", 8}, {"method", "echo"}, {"params", 3}});
  CHECK(h.lastErrorCode() == code::InvalidParams);
}

TEST_CASE("wrong parameter types answer -32602 and failures answer only their request", "[lsp][dispatcher]") {
  Harness h;
  h.initialize();
  h.dispatcher.handle(request(1, "echo", {{"other", 1}}));
  CHECK(h.lastErrorCode() == code::InvalidParams);
  h.dispatcher.handle(request(2, "boom"));
  CHECK(h.lastErrorCode() == code::InternalError);
  CHECK(h.last()["error"]["message"].get<std::string>().find("kaput") != std::string::npos);
  h.dispatcher.handle(request(3, "refuse"));
  CHECK(h.lastErrorCode() == code::RequestFailed);
  h.dispatcher.handle(Json{{"jsonrpc", "2.0"}, {"method", "bad-note"}});
  REQUIRE(h.logged.size() == 1);
  // The server still serves.
  h.dispatcher.handle(request(4, "echo", {{"value", "still here"}}));
  CHECK(h.last()["result"] == "still here");
}

TEST_CASE("cancelled requests are answered with -32800", "[lsp][dispatcher]") {
  Harness h;
  h.initialize();
  h.dispatcher.handle(Json{{"jsonrpc", "2.0"}, {"method", "$/cancelRequest"}, {"params", {{"id", 9}}}});
  h.dispatcher.handle(request(9, "echo", {{"value", 1}}));
  CHECK(h.lastErrorCode() == code::RequestCancelled);
  h.dispatcher.handle(request(9, "echo", {{"value", 1}}));  // the cancel is used up
  CHECK(h.last()["result"] == 1);
  // String and number ids are distinct.
  h.dispatcher.cancel("10");
  h.dispatcher.handle(request(10, "echo", {{"value", 2}}));
  CHECK(h.last()["result"] == 2);
}

TEST_CASE("shutdown then exit gives status 0; exit alone gives 1", "[lsp][dispatcher]") {
  {
    Harness h;
    h.initialize();
    h.dispatcher.handle(request(1, "shutdown", nullptr));
    CHECK(h.last()["result"].is_null());
    CHECK(h.last().contains("result"));
    h.dispatcher.handle(request(2, "echo", {{"value", 1}}));
    CHECK(h.lastErrorCode() == code::InvalidRequest);  // nothing but exit after shutdown
    h.dispatcher.handle(Json{{"jsonrpc", "2.0"}, {"method", "exit"}});
    CHECK(h.dispatcher.exitRequested());
    CHECK(h.dispatcher.exitCode() == 0);
  }
  {
    Harness h;
    h.initialize();
    h.dispatcher.handle(Json{{"jsonrpc", "2.0"}, {"method", "exit"}});
    CHECK(h.dispatcher.exitRequested());
    CHECK(h.dispatcher.exitCode() == 1);
  }
}

TEST_CASE("responses from the client are accepted silently", "[lsp][dispatcher]") {
  Harness h;
  h.initialize();
  std::size_t before = h.sent.size();
  h.dispatcher.handle(Json{{"jsonrpc", "2.0"}, {"id", "mcl-1"}, {"result", nullptr}});
  CHECK(h.sent.size() == before);
}

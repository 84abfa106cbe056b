#include "mcl/lsp/protocol/dispatcher.h"

namespace mcl::lsp {

using Json = nlohmann::json;

Dispatcher::Dispatcher(Sink sink) : sink_(std::move(sink)) {}

void Dispatcher::onRequest(const std::string& method, RequestHandler handler) {
  requests_[method] = std::move(handler);
}

void Dispatcher::onNotification(const std::string& method, NotificationHandler handler) {
  notifications_[method] = std::move(handler);
}

void Dispatcher::handleText(std::string_view body) {
  Json message = Json::parse(body.begin(), body.end(), nullptr, /*allow_exceptions=*/false);
  if (message.is_discarded()) {
    respondError(nullptr, error_code::ParseError, "message body is not valid JSON");
    return;
  }
  handle(message);
}

void Dispatcher::handle(const Json& message) {
  if (message.is_array()) {  // a JSON-RPC batch: each member is answered on its own
    if (message.empty()) respondError(nullptr, error_code::InvalidRequest, "empty batch");
    for (const auto& member : message) handle(member);
    return;
  }
  if (!message.is_object()) {
    respondError(nullptr, error_code::InvalidRequest, "a message must be a JSON object");
    return;
  }
  auto idIt = message.find("id");
  bool hasId = idIt != message.end();
  Json id = hasId ? *idIt : Json();
  if (hasId && !(id.is_number_integer() || id.is_string() || id.is_null())) {
    respondError(nullptr, error_code::InvalidRequest, "id must be an integer or a string");
    return;
  }
  auto version = message.find("jsonrpc");
  if (version == message.end() || *version != "2.0") {
    respondError(id, error_code::InvalidRequest, "\"jsonrpc\" must be \"2.0\"");
    return;
  }
  auto methodIt = message.find("method");
  if (methodIt == message.end()) {
    // A response to one of our own requests (a refresh); nothing waits for it.
    if (hasId && (message.contains("result") || message.contains("error"))) return;
    respondError(id, error_code::InvalidRequest, "a request needs a \"method\"");
    return;
  }
  if (!methodIt->is_string()) {
    respondError(id, error_code::InvalidRequest, "\"method\" must be a string");
    return;
  }
  Json params = message.value("params", Json());
  if (!(params.is_null() || params.is_object() || params.is_array())) {
    if (hasId) respondError(id, error_code::InvalidParams, "\"params\" must be an object or an array");
    return;
  }
  if (hasId)
    handleRequest(id, methodIt->get<std::string>(), params);
  else
    handleNotification(methodIt->get<std::string>(), params);
}

void Dispatcher::handleRequest(const Json& id, const std::string& method, const Json& params) {
  if (takeCancelled(id)) {
    respondError(id, error_code::RequestCancelled, "request " + id.dump() + " was cancelled");
    return;
  }
  if (method == "initialize" && initialized_) {
    respondError(id, error_code::InvalidRequest, "initialize was already received");
    return;
  }
  if (method != "initialize" && !initialized_) {
    respondError(id, error_code::ServerNotInitialized, "the server has not been initialized");
    return;
  }
  if (shutdown_) {
    respondError(id, error_code::InvalidRequest, "the server is shutting down; only exit is accepted");
    return;
  }
  if (method == "shutdown" && !requests_.count(method)) {
    shutdown_ = true;
    respond(id, nullptr);
    return;
  }
  auto handler = requests_.find(method);
  if (handler == requests_.end()) {
    respondError(id, error_code::MethodNotFound, "unknown method " + method);
    return;
  }
  try {
    Json result = handler->second(params);
    if (method == "initialize") initialized_ = true;
    if (method == "shutdown") shutdown_ = true;
    respond(id, std::move(result));
  } catch (const RpcError& e) {
    respondError(id, e.code(), e.what());
  } catch (const Json::exception& e) {
    // Missing fields and wrong types in params surface as JSON access errors.
    respondError(id, error_code::InvalidParams, std::string("invalid params for ") + method + ": " + e.what());
  } catch (const std::exception& e) {
    respondError(id, error_code::InternalError, std::string("internal error in ") + method + ": " + e.what());
  }
}

void Dispatcher::handleNotification(const std::string& method, const Json& params) {
  if (method == "exit") {
    exited_ = true;
    return;
  }
  if (method == "$/cancelRequest") {
    if (params.is_object() && params.contains("id")) cancel(params["id"]);
    return;
  }
  // Before initialize and after shutdown, notifications are dropped (the specification).
  if (!initialized_ || shutdown_) return;
  auto handler = notifications_.find(method);
  if (handler == notifications_.end()) return;  // unknown notifications, $/ or not, are ignored
  try {
    handler->second(params);
  } catch (const std::exception& e) {
    if (log) log(std::string("error in notification ") + method + ": " + e.what());
  }
}

void Dispatcher::notify(const std::string& method, Json params) {
  sink_(Json{{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}});
}

void Dispatcher::request(const std::string& method, Json params) {
  Json message{{"jsonrpc", "2.0"}, {"id", "mcl-" + std::to_string(++nextOutgoingId_)}, {"method", method}};
  if (!params.is_null()) message["params"] = std::move(params);
  sink_(message);
}

void Dispatcher::reportFrameError(int code, const std::string& message) { respondError(nullptr, code, message); }

void Dispatcher::cancel(const Json& id) {
  if (!(id.is_number_integer() || id.is_string())) return;
  std::lock_guard<std::mutex> lock(cancelMutex_);
  // Cancels of requests already answered are never taken; forget them before they pile up.
  if (cancelled_.size() > 1024) cancelled_.clear();
  cancelled_.insert(id.dump());
}

bool Dispatcher::takeCancelled(const Json& id) {
  std::lock_guard<std::mutex> lock(cancelMutex_);
  return cancelled_.erase(id.dump()) > 0;
}

void Dispatcher::respond(const Json& id, Json result) {
  sink_(Json{{"jsonrpc", "2.0"}, {"id", id}, {"result", std::move(result)}});
}

void Dispatcher::respondError(const Json& id, int code, const std::string& message) {
  sink_(Json{{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", message}}}});
}

}  // namespace mcl::lsp

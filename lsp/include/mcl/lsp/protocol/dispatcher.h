// JSON-RPC 2.0 dispatch with the LSP life cycle (initialize → requests → shutdown → exit).
// Knows nothing of the transport: messages come in as text or JSON, answers leave through a sink.
#pragma once
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "mcl/lsp/protocol/errors.h"

namespace mcl::lsp {

class Dispatcher {
 public:
  using Json = nlohmann::json;
  using Sink = std::function<void(const Json& message)>;
  using RequestHandler = std::function<Json(const Json& params)>;
  using NotificationHandler = std::function<void(const Json& params)>;

  explicit Dispatcher(Sink sink);

  // `initialize` must be registered like any request; the dispatcher only tracks that it succeeded.
  void onRequest(const std::string& method, RequestHandler handler);
  void onNotification(const std::string& method, NotificationHandler handler);

  // One message body as received: invalid JSON is answered with ParseError.
  void handleText(std::string_view body);
  void handle(const Json& message);

  // Sends a notification or a server → client request (its answer is ignored).
  void notify(const std::string& method, Json params);
  void request(const std::string& method, Json params);
  // Answers a transport-level problem that has no request id (malformed frame, oversized message).
  void reportFrameError(int code, const std::string& message);

  // May be called from another thread (the reader) so that a queued request is skipped early.
  void cancel(const Json& id);

  bool initialized() const { return initialized_; }
  bool shutdownRequested() const { return shutdown_; }
  bool exitRequested() const { return exited_; }
  // The process exit status the specification asks for: 0 after shutdown, 1 without.
  int exitCode() const { return shutdown_ ? 0 : 1; }

  // Failures inside notification handlers have nobody to answer; they are reported here.
  std::function<void(const std::string& text)> log;

 private:
  void handleRequest(const Json& id, const std::string& method, const Json& params);
  void handleNotification(const std::string& method, const Json& params);
  void respond(const Json& id, Json result);
  void respondError(const Json& id, int code, const std::string& message);
  bool takeCancelled(const Json& id);

  Sink sink_;
  std::map<std::string, RequestHandler> requests_;
  std::map<std::string, NotificationHandler> notifications_;
  bool initialized_ = false;
  bool shutdown_ = false;
  bool exited_ = false;
  int nextOutgoingId_ = 0;
  std::mutex cancelMutex_;
  std::set<std::string> cancelled_;  // ids as their JSON text, so 1 and "1" stay distinct
};

}  // namespace mcl::lsp

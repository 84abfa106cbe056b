// LspServer (the dispatcher bound to the typed server) and runServer (the stdio loop).
#include "mcl/lsp/lsp_server.h"

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

#include "bindings.h"
#include "mcl/lsp/protocol/json.h"

namespace mcl::lsp {

using Json = nlohmann::json;

// The typed server's own messages, written as JSON-RPC notifications and requests.
class LspServer::Channel : public ClientChannel {
 public:
  explicit Channel(Dispatcher& dispatcher) : dispatcher_(dispatcher) {}
  void publishDiagnostics(const protocol::PublishDiagnosticsParams& params) override {
    dispatcher_.notify("textDocument/publishDiagnostics", params);
  }
  void logMessage(const protocol::MessageParams& params) override { dispatcher_.notify("window/logMessage", params); }
  void showMessage(const protocol::MessageParams& params) override { dispatcher_.notify("window/showMessage", params); }
  void registerWatchedFiles(const protocol::RegisterWatchedFilesParams& params) override {
    dispatcher_.request("client/registerCapability", params);
  }
  void refreshDiagnostics() override { dispatcher_.request("workspace/diagnostic/refresh", nullptr); }

 private:
  Dispatcher& dispatcher_;
};

LspServer::LspServer(Workspace& workspace, Dispatcher::Sink sink, PreviewGenerator preview)
    : dispatcher_(std::move(sink)),
      channel_(std::make_unique<Channel>(dispatcher_)),
      server_(workspace, *channel_, std::move(preview)) {
  dispatcher_.log = [this](const std::string& text) { channel_->logMessage({1, text}); };
  protocol::bindMethods(dispatcher_, server_);
}

LspServer::~LspServer() = default;

namespace {

// Messages handed from the reader thread to the serving thread.
struct Inbox {
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<ReadOutcome> queue;
  // `$/cancelRequest` ids seen by the reader ahead of the queue; the serving thread hands them to
  // the dispatcher. The reader never touches the server, which may be gone while it still reads.
  std::vector<Json> cancelled;
};

}  // namespace

int runServer(std::istream& in, std::ostream& out, Workspace& workspace, PreviewGenerator preview, ReaderLimits limits) {
  std::mutex outMutex;
  auto sink = [&out, &outMutex](const Json& message) {
    std::string body = message.dump(-1, ' ', false, Json::error_handler_t::replace);
    std::lock_guard<std::mutex> lock(outMutex);
    writeMessage(out, body);
  };
  LspServer server(workspace, sink, std::move(preview));
  Dispatcher& dispatcher = server.dispatcher();

  // std::cin is tied to std::cout: every read would flush the output stream from the reader
  // thread while the serving thread writes to it.
  in.tie(nullptr);
  auto inbox = std::make_shared<Inbox>();
  // The reader owns nothing the server frees: it may still be blocked in a read when we return.
  std::thread reader([inbox, &in, limits] {
    MessageReader messages(in, limits);
    for (;;) {
      ReadOutcome outcome = messages.next();
      if (outcome.kind == ReadOutcome::Kind::Message &&
          outcome.body.find("$/cancelRequest") != std::string::npos) {
        Json message = Json::parse(outcome.body, nullptr, false);
        if (message.is_object() && message.value("method", "") == "$/cancelRequest" && message.contains("params") &&
            message["params"].is_object() && message["params"].contains("id")) {
          std::lock_guard<std::mutex> lock(inbox->mutex);
          if (inbox->cancelled.size() < 4096) inbox->cancelled.push_back(message["params"]["id"]);
        }
      }
      bool end = outcome.kind == ReadOutcome::Kind::EndOfStream;
      {
        std::lock_guard<std::mutex> lock(inbox->mutex);
        inbox->queue.push_back(std::move(outcome));
      }
      inbox->ready.notify_one();
      if (end) return;
    }
  });
  reader.detach();

  std::vector<Json> cancelled;
  for (;;) {
    ReadOutcome outcome;
    {
      std::unique_lock<std::mutex> lock(inbox->mutex);
      if (inbox->queue.empty()) {
        lock.unlock();
        server.publishStale();  // idle: diagnose what the last burst of edits changed
        lock.lock();
        inbox->ready.wait(lock, [&] { return !inbox->queue.empty(); });
      }
      outcome = std::move(inbox->queue.front());
      inbox->queue.pop_front();
      cancelled.swap(inbox->cancelled);
    }
    for (const auto& id : cancelled) dispatcher.cancel(id);
    cancelled.clear();
    switch (outcome.kind) {
      case ReadOutcome::Kind::Message:
        dispatcher.handleText(outcome.body);
        break;
      case ReadOutcome::Kind::Malformed:
        dispatcher.reportFrameError(error_code::ParseError, outcome.problem);
        break;
      case ReadOutcome::Kind::TooLarge:
        dispatcher.reportFrameError(error_code::InvalidRequest, outcome.problem);
        break;
      case ReadOutcome::Kind::EndOfStream:
        return dispatcher.exitCode();
    }
    if (dispatcher.exitRequested()) return dispatcher.exitCode();
  }
}

}  // namespace mcl::lsp

// The language server on JSON-RPC: the protocol layer's entry point. It owns the dispatcher and
// binds every LSP method to the typed server (language_server.h) through protocol/json.h; the
// JSON stops here. runServer() serves it on a byte stream.
#pragma once
#include <istream>
#include <memory>
#include <ostream>

#include "mcl/lsp/language_server.h"
#include "mcl/lsp/message_reader.h"
#include "mcl/lsp/preview.h"
#include "mcl/lsp/protocol/dispatcher.h"
#include "mcl/lsp/uri.h"
#include "mcl/lsp/workspace.h"

namespace mcl::lsp {

class LspServer {
 public:
  using Json = nlohmann::json;
  LspServer(Workspace& workspace, Dispatcher::Sink sink, PreviewGenerator preview = {});
  ~LspServer();
  Dispatcher& dispatcher() { return dispatcher_; }
  // Publishes the diagnostics of every document changed since the last call (push mode only).
  // The loop calls it whenever no message is waiting, so a burst of edits is diagnosed once.
  void publishStale() { server_.publishStale(); }

 private:
  class Channel;
  Dispatcher dispatcher_;
  std::unique_ptr<Channel> channel_;
  LanguageServer server_;
};

// Runs the server on a byte stream until `exit` or the end of input; returns the exit status
// (0 after shutdown, 1 without). Messages are read on a second thread so that $/cancelRequest
// reaches requests that are still queued.
int runServer(std::istream& in, std::ostream& out, Workspace& workspace, PreviewGenerator preview = {},
              ReaderLimits limits = {});

}  // namespace mcl::lsp

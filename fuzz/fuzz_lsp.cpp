// libFuzzer target: the language server's input side. The bytes are a client's stdin: they go
// through the Content-Length framing (MessageReader) into the dispatcher and the LSP layer, as
// runServer does, but on one thread so that runs are reproducible. Small reader and workspace
// limits make the oversized-message, document-size and open-documents paths reachable.
#include <cstdint>
#include <sstream>
#include <string>

#include "mcl/lsp/lsp_server.h"
#include "mcl/lsp/message_reader.h"
#include "mcl/lsp/workspace.h"

using namespace mcl::lsp;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  ReaderLimits limits;
  limits.maxHeaderBytes = 1024;
  limits.maxMessageBytes = 256 * 1024;
  MessageReader reader(in, limits);

  WorkspaceOptions options;
  options.maxDocumentBytes = 8 * 1024;
  options.maxOpenBytes = 32 * 1024;
  options.maxOpenDocuments = 8;
  Workspace workspace(options);
  std::size_t answers = 0;
  LspServer server(workspace, [&answers](const nlohmann::json& message) {
    // Serialise like the real sink does: invalid UTF-8 in strings must not throw.
    (void)message.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    ++answers;
  });
  Dispatcher& dispatcher = server.dispatcher();
  for (int messages = 0; messages < 1000; ++messages) {
    ReadOutcome outcome = reader.next();
    if (outcome.kind == ReadOutcome::Kind::EndOfStream) break;
    if (outcome.kind == ReadOutcome::Kind::Message) dispatcher.handleText(outcome.body);
    else dispatcher.reportFrameError(error_code::ParseError, outcome.problem);
    server.publishStale();
    if (dispatcher.exitRequested()) break;
  }
  return 0;
}

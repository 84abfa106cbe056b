// The language server's LSP semantics without JSON: one method per request or notification,
// taking and returning the protocol structs of protocol/types.h. It translates between those
// and the Workspace (URIs ↔ paths, LSP enums ↔ ours) and keeps the per-client state (the URI
// spellings, semantic-token results). protocol/bindings.cpp binds each method to its LSP name
// and does all JSON; the Workspace below knows neither JSON nor LSP.
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mcl/lsp/preview.h"
#include "mcl/lsp/protocol/errors.h"  // RpcError: what a handler throws for a request it refuses
#include "mcl/lsp/protocol/types.h"
#include "mcl/lsp/workspace.h"

namespace mcl::lsp {

// What the server sends on its own (notifications and server → client requests).
class ClientChannel {
 public:
  virtual ~ClientChannel() = default;
  virtual void publishDiagnostics(const protocol::PublishDiagnosticsParams& params) = 0;
  virtual void logMessage(const protocol::MessageParams& params) = 0;
  virtual void showMessage(const protocol::MessageParams& params) = 0;
  virtual void registerWatchedFiles(const protocol::RegisterWatchedFilesParams& params) = 0;
  virtual void refreshDiagnostics() = 0;  // workspace/diagnostic/refresh
};

class LanguageServer {
 public:
  LanguageServer(Workspace& workspace, ClientChannel& client, PreviewGenerator preview = {});

  // Life cycle.
  protocol::InitializeResult initialize(const protocol::InitializeParams& params);
  void initialized(const protocol::NoParams&);
  std::nullptr_t shutdown(const protocol::NoParams&) { return nullptr; }

  // Documents and files.
  void didOpen(protocol::DidOpenTextDocumentParams&& params);
  void didChange(protocol::DidChangeTextDocumentParams&& params);
  void didClose(const protocol::DidCloseTextDocumentParams& params);
  void didSave(const protocol::NoParams&) {}
  void didChangeWatchedFiles(const protocol::DidChangeWatchedFilesParams& params);
  void didChangeConfiguration(const protocol::NoParams&) {}
  // Publishes the diagnostics of every document changed since the last call (push mode), or
  // asks a pulling client to refresh. The loop calls it whenever no message is waiting.
  void publishStale();

  // Language features.
  protocol::FullDocumentDiagnosticReport diagnostic(const protocol::DocumentDiagnosticParams& params);
  std::optional<protocol::Hover> hover(const protocol::TextDocumentPositionParams& params);
  std::vector<protocol::Location> definition(const protocol::TextDocumentPositionParams& params);
  std::vector<protocol::Location> references(const protocol::ReferenceParams& params);
  std::vector<protocol::DocumentHighlight> documentHighlight(const protocol::TextDocumentPositionParams& params);
  std::optional<protocol::PrepareRenameResult> prepareRename(const protocol::TextDocumentPositionParams& params);
  protocol::WorkspaceEdit rename(const protocol::RenameParams& params);
  protocol::CompletionList completion(const protocol::TextDocumentPositionParams& params);
  std::optional<protocol::SignatureHelp> signatureHelp(const protocol::TextDocumentPositionParams& params);
  std::vector<protocol::DocumentSymbol> documentSymbol(const protocol::DocumentDiagnosticParams& params);
  std::vector<protocol::SymbolInformation> workspaceSymbol(const protocol::WorkspaceSymbolParams& params);
  protocol::SemanticTokens semanticTokensFull(const protocol::DocumentDiagnosticParams& params);
  protocol::SemanticTokensDeltaResult semanticTokensDelta(const protocol::SemanticTokensDeltaParams& params);
  std::vector<protocol::FoldingRange> foldingRange(const protocol::DocumentDiagnosticParams& params);
  std::vector<protocol::SelectionRange> selectionRange(const protocol::SelectionRangeParams& params);
  std::vector<protocol::CodeAction> codeAction(const protocol::CodeActionParams& params);
  std::vector<protocol::TextEdit> formatting(const protocol::DocumentFormattingParams& params);
  std::vector<protocol::InlayHint> inlayHint(const protocol::InlayHintParams& params);
  std::vector<protocol::DocumentLink> documentLink(const protocol::DocumentDiagnosticParams& params);

  // mcl/* (vscode-extension/src/protocol.ts).
  protocol::AttributesResult attributes(const protocol::AttributesParams& params);
  protocol::PreviewResult preview(const protocol::PreviewParams& params);

  // Translations shared with the preview service.
  std::string uriOf(const std::string& path) const;
  protocol::Range rangeOf(const Span& span) const;
  protocol::Diagnostic diagnosticOf(const DiagnosticView& d) const;

 private:
  // The document's path; remembers the client's spelling of its URI. Throws InvalidParams for a
  // URI that is not file://.
  std::string pathOf(const protocol::TextDocumentIdentifier& document);
  std::string pathOf(const std::string& uri);
  std::string openPathOf(const protocol::TextDocumentIdentifier& document);  // … and it must be open
  protocol::Location locationOf(const Span& span) const;
  protocol::WorkspaceEdit workspaceEditOf(const std::vector<Edit>& edits) const;
  std::vector<protocol::Diagnostic> diagnosticsOf(const std::vector<DiagnosticView>& views) const;
  std::vector<std::uint32_t> encodeTokens(const std::string& path);

  Workspace& workspace_;
  ClientChannel& client_;
  PreviewGenerator preview_;
  bool pushDiagnostics_ = true;
  bool refreshPullDiagnostics_ = false;
  bool registerWatchers_ = false;
  std::map<std::string, std::string> uris_;  // path → the URI the client used
  struct TokenState {
    std::string resultId;
    std::vector<std::uint32_t> data;
  };
  std::map<std::string, TokenState> tokens_;
  std::uint64_t nextResultId_ = 0;
};

// LineColumn ↔ protocol positions.
inline LineColumn toLineColumn(const protocol::Position& p) { return {p.line, p.character}; }
inline protocol::Position toPosition(const LineColumn& p) { return {p.line, p.column}; }

}  // namespace mcl::lsp

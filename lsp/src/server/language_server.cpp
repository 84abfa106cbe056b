// The typed server: life cycle, documents and the navigation features. Each method turns its
// protocol params into a Workspace query and the answer into protocol structs.
#include "mcl/lsp/language_server.h"

#include <algorithm>

#include "mcl/lang/codes.h"
#include "mcl/lsp/protocol/errors.h"
#include "mcl/lsp/uri.h"
#include "mcl/project/version.h"
#include "server_enums.h"

namespace mcl::lsp {

using namespace protocol;

LanguageServer::LanguageServer(Workspace& workspace, ClientChannel& client, PreviewGenerator preview)
    : workspace_(workspace), client_(client), preview_(std::move(preview)) {}

std::string LanguageServer::pathOf(const std::string& uri) {
  std::string path = uriToPath(uri);
  if (path.empty()) throw RpcError(error_code::InvalidParams, "only file:// URIs are supported, not \"" + uri + "\"");
  uris_[path] = uri;
  return path;
}

std::string LanguageServer::pathOf(const TextDocumentIdentifier& document) { return pathOf(document.uri); }

std::string LanguageServer::openPathOf(const TextDocumentIdentifier& document) {
  std::string path = pathOf(document);
  if (!workspace_.isOpen(path)) throw RpcError(error_code::InvalidParams, "the document is not open: " + uriOf(path));
  return path;
}

std::string LanguageServer::uriOf(const std::string& path) const {
  auto it = uris_.find(path);
  return it != uris_.end() ? it->second : pathToUri(path);
}

Range LanguageServer::rangeOf(const Span& span) const { return {toPosition(span.start), toPosition(span.end)}; }

Location LanguageServer::locationOf(const Span& span) const { return {uriOf(span.path), rangeOf(span)}; }

protocol::Diagnostic LanguageServer::diagnosticOf(const DiagnosticView& d) const {
  protocol::Diagnostic out;
  out.range = rangeOf(d.span);
  out.severity = severityNumber(d.severity);
  out.code = d.code;
  out.message = d.message;
  for (const auto& n : d.notes) out.relatedInformation.push_back({locationOf(n.span), n.message});
  if (isUnnecessaryCode(d.code)) out.tags.push_back(kTagUnnecessary);
  return out;
}

std::vector<protocol::Diagnostic> LanguageServer::diagnosticsOf(const std::vector<DiagnosticView>& views) const {
  std::vector<protocol::Diagnostic> out;
  out.reserve(views.size());
  for (const auto& d : views) out.push_back(diagnosticOf(d));
  return out;
}

WorkspaceEdit LanguageServer::workspaceEditOf(const std::vector<Edit>& edits) const {
  WorkspaceEdit out;
  for (const auto& e : edits) {
    std::string uri = uriOf(e.span.path);
    auto it = std::find_if(out.changes.begin(), out.changes.end(), [&](const auto& c) { return c.first == uri; });
    if (it == out.changes.end()) it = out.changes.insert(out.changes.end(), {uri, {}});
    it->second.push_back({rangeOf(e.span), e.newText});
  }
  return out;
}

InitializeResult LanguageServer::initialize(const InitializeParams& params) {
  // positionEncoding: UTF-16 unless the client offers UTF-8 (LSP 3.17).
  const bool utf8 = std::count(params.positionEncodings.begin(), params.positionEncodings.end(), "utf-8") > 0;
  // A client that pulls diagnostics gets no pushed copies (they would show twice).
  pushDiagnostics_ = !params.pullDiagnostics;
  refreshPullDiagnostics_ = params.diagnosticRefreshSupport;
  registerWatchers_ = params.watchedFilesDynamicRegistration;
  // The editor's workspace folders (else the older rootUri) are where rule files may reach.
  std::vector<std::string> folders;
  for (const auto& uri : params.workspaceFolderUris)
    if (std::string path = uriToPath(uri); !path.empty()) folders.push_back(path);
  if (folders.empty() && params.rootUri)
    if (std::string path = uriToPath(*params.rootUri); !path.empty()) folders.push_back(path);
  workspace_.setWorkspaceFolders(std::move(folders));
  workspace_.setColumnUnit(utf8 ? ColumnUnit::Utf8Bytes : ColumnUnit::Utf16CodeUnits);
  InitializeResult result;
  result.positionEncoding = utf8 ? "utf-8" : "utf-16";
  result.semanticTokenTypes = semanticTokenTypeNames();
  result.semanticTokenModifiers = semanticTokenModifierNames();
  result.serverName = "mcl-lsp";
  result.serverVersion = project::kVersion;
  return result;
}

void LanguageServer::initialized(const NoParams&) {
  // Part files and includes change outside the editor (a re-export from Blender): ask the
  // client to tell us, when it can watch files for us.
  if (!registerWatchers_) return;
  client_.registerWatchedFiles({"mcl-watched-files", {"**/*.dae", "**/*.glb", "**/*.gltf", "**/*.bin", "**/*.mcl"}});
}

void LanguageServer::didOpen(DidOpenTextDocumentParams&& params) {
  std::string path = pathOf(params.uri);
  const std::string refusal = workspace_.open(path, std::move(params.text), params.version);
  if (refusal.empty()) return;
  // Not kept: tell the user once, and mark the document so that its silence is not mistaken
  // for "no problems".
  client_.showMessage({1, "mcl-lsp: " + refusal});
  DiagnosticView limit;
  limit.code = codes::InputLimit.code();
  limit.span.path = path;
  limit.message = refusal;
  if (pushDiagnostics_) client_.publishDiagnostics({uriOf(path), std::nullopt, {diagnosticOf(limit)}});
}

void LanguageServer::didChange(DidChangeTextDocumentParams&& params) {
  std::string path = pathOf(params.uri);
  std::vector<TextChange> changes;
  changes.reserve(params.contentChanges.size());
  for (auto& c : params.contentChanges) {
    TextChange change;
    change.text = std::move(c.text);
    if (c.range) {
      change.start = toLineColumn(c.range->start);
      change.end = toLineColumn(c.range->end);
    }
    changes.push_back(std::move(change));
  }
  workspace_.change(path, changes, params.version);
}

void LanguageServer::didClose(const DidCloseTextDocumentParams& params) {
  std::string path = pathOf(params.textDocument);
  workspace_.close(path);
  tokens_.erase(path);
  // Clear what was published for it, as clients expect.
  if (pushDiagnostics_) client_.publishDiagnostics({uriOf(path), std::nullopt, {}});
}

void LanguageServer::didChangeWatchedFiles(const DidChangeWatchedFilesParams& params) {
  for (const auto& uri : params.uris) {
    std::string path = uriToPath(uri);
    if (!path.empty() && !workspace_.isOpen(path)) workspace_.fileChangedOnDisk(path);
  }
}

void LanguageServer::publishStale() {
  auto stale = workspace_.takeStale();
  if (stale.empty()) return;
  if (!pushDiagnostics_) {
    if (refreshPullDiagnostics_) client_.refreshDiagnostics();
    return;
  }
  for (const auto& path : stale) {
    std::vector<protocol::Diagnostic> items;
    try {
      items = diagnosticsOf(workspace_.diagnostics(path));
    } catch (const std::exception& e) {
      // One document failing must not stop the others from being diagnosed.
      client_.logMessage({1, "diagnosing " + path + " failed: " + e.what()});
      continue;
    }
    client_.publishDiagnostics({uriOf(path), workspace_.version(path), std::move(items)});
  }
}

FullDocumentDiagnosticReport LanguageServer::diagnostic(const DocumentDiagnosticParams& params) {
  return {diagnosticsOf(workspace_.diagnostics(pathOf(params.textDocument)))};
}

std::optional<Hover> LanguageServer::hover(const TextDocumentPositionParams& params) {
  std::string path = pathOf(params.textDocument);
  auto hover = workspace_.hover(path, toLineColumn(params.position));
  if (!hover) return std::nullopt;
  return Hover{hover->markdown, rangeOf(hover->span)};
}

std::vector<Location> LanguageServer::definition(const TextDocumentPositionParams& params) {
  std::string path = pathOf(params.textDocument);
  std::vector<Location> out;
  for (const auto& span : workspace_.definition(path, toLineColumn(params.position))) out.push_back(locationOf(span));
  return out;
}

std::vector<Location> LanguageServer::references(const ReferenceParams& params) {
  std::string path = pathOf(params.textDocument);
  std::vector<Location> out;
  for (const auto& span : workspace_.references(path, toLineColumn(params.position), params.includeDeclaration))
    out.push_back(locationOf(span));
  return out;
}

std::vector<DocumentHighlight> LanguageServer::documentHighlight(const TextDocumentPositionParams& params) {
  std::string path = pathOf(params.textDocument);
  std::vector<DocumentHighlight> out;
  for (const auto& h : workspace_.highlights(path, toLineColumn(params.position)))
    out.push_back({rangeOf(h.span), h.isDefinition ? kHighlightWrite : kHighlightRead});
  return out;
}

std::optional<PrepareRenameResult> LanguageServer::prepareRename(const TextDocumentPositionParams& params) {
  std::string path = pathOf(params.textDocument);
  auto target = workspace_.prepareRename(path, toLineColumn(params.position));
  if (!target) return std::nullopt;
  return PrepareRenameResult{rangeOf(target->span), target->placeholder};
}

WorkspaceEdit LanguageServer::rename(const RenameParams& params) {
  std::string path = pathOf(params.textDocument);
  try {
    return workspaceEditOf(workspace_.rename(path, toLineColumn(params.position), params.newName));
  } catch (const std::invalid_argument& e) {
    throw RpcError(error_code::RequestFailed, e.what());
  }
}

std::vector<DocumentSymbol> LanguageServer::documentSymbol(const DocumentDiagnosticParams& params) {
  std::string path = pathOf(params.textDocument);
  std::vector<DocumentSymbol> out;
  for (const auto& s : workspace_.documentSymbols(path))
    out.push_back({s.name, symbolKindNumber(s.category), s.detail, rangeOf(s.range), rangeOf(s.selection)});
  return out;
}

std::vector<SymbolInformation> LanguageServer::workspaceSymbol(const WorkspaceSymbolParams& params) {
  std::vector<SymbolInformation> out;
  for (const auto& s : workspace_.workspaceSymbols(params.query))
    out.push_back({s.name, symbolKindNumber(s.category), locationOf(s.selection)});
  return out;
}

std::vector<DocumentLink> LanguageServer::documentLink(const DocumentDiagnosticParams& params) {
  std::string path = pathOf(params.textDocument);
  std::vector<DocumentLink> out;
  for (const auto& link : workspace_.documentLinks(path)) out.push_back({rangeOf(link.span), pathToUri(link.targetPath)});
  return out;
}

}  // namespace mcl::lsp

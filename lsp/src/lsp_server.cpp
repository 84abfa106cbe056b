#include "mcl/lsp/lsp_server.h"

#include <malloc.h>

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

#include "mcl/lang/codes.h"
#include "mcl/lang/source.h"
#include "mcl/project/version.h"

namespace mcl::lsp {

using Json = nlohmann::json;

namespace {

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// LSP numbers for our enums.
int severityNumber(Severity s) {
  switch (s) {
    case Severity::Error: return 1;
    case Severity::Warning: return 2;
    case Severity::Info: return 3;
    case Severity::Hint: return 4;
  }
  return 1;
}

int completionKindNumber(CompletionKind k) {
  switch (k) {
    case CompletionKind::Rule: return 3;        // Function
    case CompletionKind::Model: return 7;       // Class
    case CompletionKind::Attribute: return 6;   // Variable
    case CompletionKind::ShapeKey: return 6;
    case CompletionKind::Anchor: return 10;     // Property
    case CompletionKind::Field: return 5;       // Field
    case CompletionKind::Alignment: return 20;  // EnumMember
    case CompletionKind::Function: return 3;
    case CompletionKind::Keyword: return 14;
    case CompletionKind::Snippet: return 15;
    case CompletionKind::Type: return 25;       // TypeParameter
  }
  return 1;
}

int symbolKindNumber(SymbolCategory c) {
  switch (c) {
    case SymbolCategory::Attribute: return 13;  // Variable
    case SymbolCategory::Model: return 5;       // Class
    case SymbolCategory::Include: return 1;     // File
    case SymbolCategory::Start: return 24;      // Event
    case SymbolCategory::Rule: return 12;       // Function
  }
  return 12;
}

const Json& requireObject(const Json& params, const char* field) {
  if (!params.is_object() || !params.contains(field) || !params[field].is_object())
    throw RpcError(error_code::InvalidParams, std::string("params need an object \"") + field + "\"");
  return params[field];
}

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                 static_cast<unsigned char>(bytes[i + 2]);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += table[v & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

}  // namespace

std::string uriToPath(const std::string& uri) {
  const std::string scheme = "file://";
  if (uri.compare(0, scheme.size(), scheme) != 0) return {};
  std::string rest = uri.substr(scheme.size());
  std::size_t slash = rest.find('/');
  if (slash == std::string::npos) return {};
  rest = rest.substr(slash);  // drops an authority such as "localhost"
  std::string decoded;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (rest[i] == '%' && i + 2 < rest.size() && hexValue(rest[i + 1]) >= 0 && hexValue(rest[i + 2]) >= 0) {
      decoded += static_cast<char>(hexValue(rest[i + 1]) * 16 + hexValue(rest[i + 2]));
      i += 2;
    } else if (rest[i] == '?' || rest[i] == '#') {
      break;
    } else {
      decoded += rest[i];
    }
  }
  if (decoded.find('\0') != std::string::npos) return {};
  return normalizePath(decoded);
}

std::string pathToUri(const std::string& path) { return "file://" + percentEncodePath(path); }

LspServer::LspServer(Workspace& workspace, Dispatcher::Sink sink, PreviewGenerator preview)
    : workspace_(workspace), dispatcher_(std::move(sink)), preview_(std::move(preview)) {
  dispatcher_.log = [this](const std::string& text) {
    dispatcher_.notify("window/logMessage", Json{{"type", 1}, {"message", text}});
  };
  registerHandlers();
}

std::string LspServer::pathOf(const Json& textDocument) {
  if (!textDocument.is_object() || !textDocument.contains("uri") || !textDocument["uri"].is_string())
    throw RpcError(error_code::InvalidParams, "textDocument.uri must be a string");
  const std::string& uri = textDocument["uri"].get_ref<const std::string&>();
  std::string path = uriToPath(uri);
  if (path.empty()) throw RpcError(error_code::InvalidParams, "only file:// URIs are supported, not \"" + uri + "\"");
  uris_[path] = uri;
  return path;
}

std::string LspServer::uriOf(const std::string& path) const {
  auto it = uris_.find(path);
  return it != uris_.end() ? it->second : pathToUri(path);
}

LineColumn LspServer::positionOf(const Json& position) const {
  if (!position.is_object()) throw RpcError(error_code::InvalidParams, "a position must be an object");
  auto coordinate = [&](const char* name) -> std::uint32_t {
    const Json& v = position.at(name);
    if (!v.is_number()) throw RpcError(error_code::InvalidParams, std::string("position.") + name + " must be a number");
    double d = v.get<double>();
    if (!(d >= 0)) return 0;  // negative or NaN: clamp like any stale position
    return d > 4e9 ? 4000000000u : static_cast<std::uint32_t>(d);
  };
  return {coordinate("line"), coordinate("character")};
}

Json LspServer::toJson(const LineColumn& p) const { return Json{{"line", p.line}, {"character", p.column}}; }

Json LspServer::rangeJson(const Span& span) const { return Json{{"start", toJson(span.start)}, {"end", toJson(span.end)}}; }

Json LspServer::locationJson(const Span& span) const {
  return Json{{"uri", uriOf(span.path)}, {"range", rangeJson(span)}};
}

Json LspServer::diagnosticJson(const DiagnosticView& d) const {
  Json j{{"range", rangeJson(d.span)}, {"severity", severityNumber(d.severity)}, {"code", d.code},
         {"source", "mcl"}, {"message", d.message}};
  if (!d.notes.empty()) {
    Json related = Json::array();
    for (const auto& n : d.notes) related.push_back(Json{{"location", locationJson(n.span)}, {"message", n.message}});
    j["relatedInformation"] = related;
  }
  if (d.code == codes::UnreachableRule.code() || d.code == codes::UnusedModel.code() || d.code == codes::UnusedAttribute.code()) j["tags"] = Json::array({1});  // Unnecessary
  return j;
}

Json LspServer::workspaceEditJson(const std::vector<Edit>& edits) const {
  Json changes = Json::object();
  for (const auto& e : edits) {
    std::string uri = uriOf(e.span.path);
    if (!changes.contains(uri)) changes[uri] = Json::array();
    changes[uri].push_back(Json{{"range", rangeJson(e.span)}, {"newText", e.newText}});
  }
  return Json{{"changes", changes}};
}

Json LspServer::initialize(const Json& params) {
  // positionEncoding: UTF-16 unless the client offers UTF-8 (LSP 3.17).
  std::string encoding = "utf-16";
  if (params.is_object()) {
    const Json general = params.value("/capabilities/general/positionEncodings"_json_pointer, Json());
    if (general.is_array())
      for (const auto& e : general)
        if (e == "utf-8") encoding = "utf-8";
    const Json pull = params.value("/capabilities/textDocument/diagnostic"_json_pointer, Json());
    // A client that pulls diagnostics gets no pushed copies (they would show twice).
    pushDiagnostics_ = pull.is_null();
    refreshPullDiagnostics_ =
        params.value("/capabilities/workspace/diagnostics/refreshSupport"_json_pointer, Json()) == true;
    registerWatchers_ =
        params.value("/capabilities/workspace/didChangeWatchedFiles/dynamicRegistration"_json_pointer, Json()) == true;
    // The editor's workspace folders (else the older rootUri) are where rule files may reach.
    std::vector<std::string> folders;
    const Json workspaceFolders = params.value("workspaceFolders", Json());
    if (workspaceFolders.is_array())
      for (const auto& folder : workspaceFolders)
        if (folder.is_object() && folder.value("uri", Json()).is_string())
          if (std::string path = uriToPath(folder["uri"].get<std::string>()); !path.empty()) folders.push_back(path);
    const Json rootUri = params.value("rootUri", Json());
    if (folders.empty() && rootUri.is_string())
      if (std::string path = uriToPath(rootUri.get<std::string>()); !path.empty()) folders.push_back(path);
    workspace_.setWorkspaceFolders(std::move(folders));
  }
  workspace_.setColumnUnit(encoding == "utf-8" ? ColumnUnit::Utf8Bytes : ColumnUnit::Utf16CodeUnits);
  Json tokenLegend{{"tokenTypes", tokenTypeNames()}, {"tokenModifiers", tokenModifierNames()}};
  Json capabilities{
      {"positionEncoding", encoding},
      {"textDocumentSync", {{"openClose", true}, {"change", 2}, {"save", {{"includeText", false}}}}},
      {"diagnosticProvider", {{"interFileDependencies", true}, {"workspaceDiagnostics", false}}},
      {"hoverProvider", true},
      {"definitionProvider", true},
      {"referencesProvider", true},
      {"documentHighlightProvider", true},
      {"renameProvider", {{"prepareProvider", true}}},
      {"completionProvider", {{"triggerCharacters", {".", "(", ","}}, {"resolveProvider", false}}},
      {"signatureHelpProvider", {{"triggerCharacters", {"(", ","}}, {"retriggerCharacters", {","}}}},
      {"documentSymbolProvider", true},
      {"workspaceSymbolProvider", true},
      {"semanticTokensProvider", {{"legend", tokenLegend}, {"full", {{"delta", true}}}, {"range", false}}},
      {"foldingRangeProvider", true},
      {"selectionRangeProvider", true},
      {"codeActionProvider", {{"codeActionKinds", {"quickfix", "source.fixAll", "source.fixAll.mcl"}}}},
      {"inlayHintProvider", true},
      {"documentLinkProvider", {{"resolveProvider", false}}},
      {"executeCommandProvider", {{"commands", Json::array()}}},
  };
  capabilities["documentFormattingProvider"] = true;
  capabilities["documentRangeFormattingProvider"] = true;
  return Json{{"capabilities", capabilities}, {"serverInfo", {{"name", "mcl-lsp"}, {"version", project::kVersion}}}};
}

void LspServer::publishStale() {
  auto stale = workspace_.takeStale();
  if (stale.empty()) return;
  if (!pushDiagnostics_) {
    if (refreshPullDiagnostics_) dispatcher_.request("workspace/diagnostic/refresh", nullptr);
    return;
  }
  for (const auto& path : stale) {
    Json items = Json::array();
    try {
      for (const auto& d : workspace_.diagnostics(path)) items.push_back(diagnosticJson(d));
    } catch (const std::exception& e) {
      // One document failing must not stop the others from being diagnosed.
      dispatcher_.notify("window/logMessage",
                         Json{{"type", 1}, {"message", "diagnosing " + path + " failed: " + e.what()}});
      continue;
    }
    dispatcher_.notify("textDocument/publishDiagnostics",
                       Json{{"uri", uriOf(path)}, {"version", workspace_.version(path)}, {"diagnostics", items}});
  }
}

void LspServer::registerHandlers() {
  Dispatcher& d = dispatcher_;
  d.onRequest("initialize", [this](const Json& p) { return initialize(p); });
  d.onNotification("initialized", [this](const Json&) {
    // Part files and includes change outside the editor (a re-export from Blender): ask the
    // client to tell us, when it can watch files for us.
    if (!registerWatchers_) return;
    Json watchers = Json::array();
    for (const char* pattern : {"**/*.dae", "**/*.glb", "**/*.gltf", "**/*.bin", "**/*.mcl"})
      watchers.push_back(Json{{"globPattern", pattern}});
    dispatcher_.request("client/registerCapability",
                        Json{{"registrations", {{{"id", "mcl-watched-files"}, {"method", "workspace/didChangeWatchedFiles"},
                                                 {"registerOptions", {{"watchers", watchers}}}}}}});
  });
  d.onRequest("shutdown", [](const Json&) { return Json(); });

  d.onNotification("textDocument/didOpen", [this](const Json& p) {
    const Json& doc = requireObject(p, "textDocument");
    std::string path = pathOf(doc);
    const std::string refusal = workspace_.open(path, doc.at("text").get<std::string>(), doc.value("version", 0));
    if (refusal.empty()) return;
    // Not kept: tell the user once, and mark the document so that its silence is not mistaken
    // for "no problems".
    dispatcher_.notify("window/showMessage", Json{{"type", 1}, {"message", "mcl-lsp: " + refusal}});
    DiagnosticView limit;
    limit.code = codes::InputLimit.code();
    limit.span.path = path;
    limit.message = refusal;
    if (pushDiagnostics_)
      dispatcher_.notify("textDocument/publishDiagnostics",
                         Json{{"uri", uriOf(path)}, {"diagnostics", Json::array({diagnosticJson(limit)})}});
  });
  d.onNotification("textDocument/didChange", [this](const Json& p) {
    const Json& doc = requireObject(p, "textDocument");
    std::string path = pathOf(doc);
    std::vector<TextChange> changes;
    for (const auto& c : p.at("contentChanges")) {
      TextChange change;
      change.text = c.at("text").get<std::string>();
      if (c.contains("range") && c["range"].is_object()) {
        change.start = positionOf(c["range"].at("start"));
        change.end = positionOf(c["range"].at("end"));
      }
      changes.push_back(std::move(change));
    }
    workspace_.change(path, changes, doc.value("version", 0));
  });
  d.onNotification("textDocument/didClose", [this](const Json& p) {
    std::string path = pathOf(requireObject(p, "textDocument"));
    workspace_.close(path);
    tokens_.erase(path);
    // Clear what was published for it, as clients expect.
    if (pushDiagnostics_)
      dispatcher_.notify("textDocument/publishDiagnostics", Json{{"uri", uriOf(path)}, {"diagnostics", Json::array()}});
  });
  d.onNotification("textDocument/didSave", [](const Json&) {});
  d.onNotification("workspace/didChangeWatchedFiles", [this](const Json& p) {
    for (const auto& change : p.at("changes")) {
      std::string path = uriToPath(change.at("uri").get<std::string>());
      if (!path.empty() && !workspace_.isOpen(path)) workspace_.fileChangedOnDisk(path);
    }
  });
  d.onNotification("workspace/didChangeConfiguration", [](const Json&) {});

  auto documentAndPosition = [this](const Json& p, std::string& path) {
    path = pathOf(requireObject(p, "textDocument"));
    return positionOf(p.at("position"));
  };

  d.onRequest("textDocument/diagnostic", [this](const Json& p) {
    std::string path = pathOf(requireObject(p, "textDocument"));
    Json items = Json::array();
    for (const auto& diag : workspace_.diagnostics(path)) items.push_back(diagnosticJson(diag));
    return Json{{"kind", "full"}, {"items", items}};
  });
  d.onRequest("textDocument/hover", [this, documentAndPosition](const Json& p) -> Json {
    std::string path;
    LineColumn at = documentAndPosition(p, path);
    auto hover = workspace_.hover(path, at);
    if (!hover) return nullptr;
    return Json{{"contents", {{"kind", "markdown"}, {"value", hover->markdown}}}, {"range", rangeJson(hover->span)}};
  });
  d.onRequest("textDocument/definition", [this, documentAndPosition](const Json& p) -> Json {
    std::string path;
    LineColumn at = documentAndPosition(p, path);
    Json out = Json::array();
    for (const auto& span : workspace_.definition(path, at)) out.push_back(locationJson(span));
    return out;
  });
  d.onRequest("textDocument/references", [this, documentAndPosition](const Json& p) -> Json {
    std::string path;
    LineColumn at = documentAndPosition(p, path);
    bool withDecl = p.value("/context/includeDeclaration"_json_pointer, true);
    Json out = Json::array();
    for (const auto& span : workspace_.references(path, at, withDecl)) out.push_back(locationJson(span));
    return out;
  });
  d.onRequest("textDocument/documentHighlight", [this, documentAndPosition](const Json& p) -> Json {
    std::string path;
    LineColumn at = documentAndPosition(p, path);
    Json out = Json::array();
    for (const auto& h : workspace_.highlights(path, at))
      out.push_back(Json{{"range", rangeJson(h.span)}, {"kind", h.isDefinition ? 3 : 2}});
    return out;
  });
  d.onRequest("textDocument/prepareRename", [this, documentAndPosition](const Json& p) -> Json {
    std::string path;
    LineColumn at = documentAndPosition(p, path);
    auto target = workspace_.prepareRename(path, at);
    if (!target) return nullptr;
    return Json{{"range", rangeJson(target->span)}, {"placeholder", target->placeholder}};
  });
  d.onRequest("textDocument/rename", [this, documentAndPosition](const Json& p) -> Json {
    std::string path;
    LineColumn at = documentAndPosition(p, path);
    std::string newName = p.at("newName").get<std::string>();
    try {
      return workspaceEditJson(workspace_.rename(path, at, newName));
    } catch (const std::invalid_argument& e) {
      throw RpcError(error_code::RequestFailed, e.what());
    }
  });
  d.onRequest("textDocument/completion", [this, documentAndPosition](const Json& p) -> Json {
    std::string path;
    LineColumn at = documentAndPosition(p, path);
    CompletionList list = workspace_.complete(path, at);
    Json items = Json::array();
    for (const auto& item : list.items) {
      Json j{{"label", item.label}, {"kind", completionKindNumber(item.kind)}};
      if (!item.detail.empty()) j["detail"] = item.detail;
      if (!item.documentation.empty()) j["documentation"] = {{"kind", "markdown"}, {"value", item.documentation}};
      std::string insert = item.insertText.empty() ? item.label : item.insertText;
      if (list.replace) j["textEdit"] = {{"range", rangeJson(*list.replace)}, {"newText", insert}};
      else j["insertText"] = insert;
      j["insertTextFormat"] = item.snippet ? 2 : 1;
      if (item.snippet) j["filterText"] = item.label.substr(0, item.label.find('('));
      items.push_back(std::move(j));
    }
    Json result = Json::object();
    result["isIncomplete"] = list.incomplete;
    result["items"] = std::move(items);  // an initializer list would copy every item
    return result;
  });
  d.onRequest("textDocument/signatureHelp", [this, documentAndPosition](const Json& p) -> Json {
    std::string path;
    LineColumn at = documentAndPosition(p, path);
    auto help = workspace_.signatureHelp(path, at);
    if (!help) return nullptr;
    Json signatures = Json::array();
    for (const auto& s : help->signatures) {
      Json params = Json::array();
      for (const auto& name : s.parameters) params.push_back(Json{{"label", name}});
      signatures.push_back(Json{{"label", s.label}, {"documentation", s.documentation}, {"parameters", params}});
    }
    return Json{{"signatures", signatures}, {"activeSignature", help->activeSignature},
                {"activeParameter", help->activeParameter}};
  });
  d.onRequest("textDocument/documentSymbol", [this](const Json& p) -> Json {
    std::string path = pathOf(requireObject(p, "textDocument"));
    Json out = Json::array();
    for (const auto& s : workspace_.documentSymbols(path)) {
      Json j{{"name", s.name}, {"kind", symbolKindNumber(s.category)}, {"range", rangeJson(s.range)},
             {"selectionRange", rangeJson(s.selection)}};
      if (!s.detail.empty()) j["detail"] = s.detail;
      out.push_back(std::move(j));
    }
    return out;
  });
  d.onRequest("workspace/symbol", [this](const Json& p) -> Json {
    std::string query = p.is_object() ? p.value("query", std::string()) : std::string();
    Json out = Json::array();
    for (const auto& s : workspace_.workspaceSymbols(query))
      out.push_back(Json{{"name", s.name}, {"kind", symbolKindNumber(s.category)}, {"location", locationJson(s.selection)}});
    return out;
  });
  auto encodeTokens = [this](const std::string& path) {
    std::vector<std::uint32_t> data;
    std::uint32_t line = 0, column = 0;
    for (const auto& t : workspace_.semanticTokens(path)) {
      std::uint32_t deltaLine = t.line - line;
      std::uint32_t deltaColumn = deltaLine == 0 ? t.column - column : t.column;
      data.insert(data.end(), {deltaLine, deltaColumn, t.length, static_cast<std::uint32_t>(t.type), t.modifiers});
      line = t.line;
      column = t.column;
    }
    return data;
  };
  d.onRequest("textDocument/semanticTokens/full", [this, encodeTokens](const Json& p) -> Json {
    std::string path = pathOf(requireObject(p, "textDocument"));
    TokenState& state = tokens_[path];
    state.data = encodeTokens(path);
    state.resultId = std::to_string(++nextResultId_);
    return Json{{"resultId", state.resultId}, {"data", state.data}};
  });
  d.onRequest("textDocument/semanticTokens/full/delta", [this, encodeTokens](const Json& p) -> Json {
    std::string path = pathOf(requireObject(p, "textDocument"));
    std::string previous = p.value("previousResultId", std::string());
    TokenState& state = tokens_[path];
    std::vector<std::uint32_t> data = encodeTokens(path);
    bool known = !state.resultId.empty() && state.resultId == previous;
    std::vector<std::uint32_t> old = std::move(state.data);
    state.data = data;
    state.resultId = std::to_string(++nextResultId_);
    if (!known) return Json{{"resultId", state.resultId}, {"data", data}};
    // One edit: the part between the common prefix and the common suffix.
    std::size_t prefix = 0;
    while (prefix < old.size() && prefix < data.size() && old[prefix] == data[prefix]) ++prefix;
    std::size_t suffix = 0;
    while (suffix < old.size() - prefix && suffix < data.size() - prefix &&
           old[old.size() - 1 - suffix] == data[data.size() - 1 - suffix])
      ++suffix;
    Json edits = Json::array();
    if (prefix != old.size() || prefix != data.size()) {
      std::vector<std::uint32_t> inserted(data.begin() + static_cast<std::ptrdiff_t>(prefix),
                                          data.end() - static_cast<std::ptrdiff_t>(suffix));
      edits.push_back(Json{{"start", prefix}, {"deleteCount", old.size() - prefix - suffix}, {"data", inserted}});
    }
    return Json{{"resultId", state.resultId}, {"edits", edits}};
  });
  d.onRequest("textDocument/foldingRange", [this](const Json& p) -> Json {
    std::string path = pathOf(requireObject(p, "textDocument"));
    Json out = Json::array();
    for (const auto& f : workspace_.foldingRanges(path)) {
      Json j{{"startLine", f.startLine}, {"endLine", f.endLine}};
      if (f.comment) j["kind"] = "comment";
      out.push_back(std::move(j));
    }
    return out;
  });
  d.onRequest("textDocument/selectionRange", [this](const Json& p) -> Json {
    std::string path = pathOf(requireObject(p, "textDocument"));
    Json out = Json::array();
    for (const auto& position : p.at("positions")) {
      std::vector<Span> chain = workspace_.selectionChain(path, positionOf(position));
      Json node;  // built outermost first, so that each range's parent is the next larger one
      for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
        Json next{{"range", rangeJson(*it)}};
        if (!node.is_null()) next["parent"] = std::move(node);
        node = std::move(next);
      }
      if (node.is_null()) node = Json{{"range", {{"start", position}, {"end", position}}}};
      out.push_back(std::move(node));
    }
    return out;
  });
  d.onRequest("textDocument/codeAction", [this](const Json& p) -> Json {
    std::string path = pathOf(requireObject(p, "textDocument"));
    const Json& range = requireObject(p, "range");
    bool wantFixAll = true, wantQuickFix = true;
    const Json only = p.value("/context/only"_json_pointer, Json());
    if (only.is_array()) {
      wantFixAll = wantQuickFix = false;
      for (const auto& kind : only) {
        std::string k = kind.is_string() ? kind.get<std::string>() : std::string();
        if (k == "quickfix") wantQuickFix = true;
        if (k == "source" || k == "source.fixAll" || k == "source.fixAll.mcl") wantFixAll = true;
      }
    }
    Json out = Json::array();
    for (const auto& action : workspace_.codeActions(path, positionOf(range.at("start")), positionOf(range.at("end")), wantFixAll)) {
      if (!action.fixAll && !wantQuickFix) continue;
      Json diagnostics = Json::array();
      for (const auto& diag : action.diagnostics) diagnostics.push_back(diagnosticJson(diag));
      Json j{{"title", action.title}, {"kind", action.fixAll ? "source.fixAll.mcl" : "quickfix"},
             {"edit", workspaceEditJson(action.edits)}, {"diagnostics", diagnostics}};
      if (action.preferred) j["isPreferred"] = true;
      out.push_back(std::move(j));
    }
    return out;
  });
  auto formatting = [this](const Json& p) -> Json {
    std::string path = pathOf(requireObject(p, "textDocument"));
    std::optional<std::pair<LineColumn, LineColumn>> range;
    if (p.contains("range")) {
      const Json& r = requireObject(p, "range");
      range = std::make_pair(positionOf(r.at("start")), positionOf(r.at("end")));
    }
    Json out = Json::array();
    for (const auto& e : workspace_.format(path, range)) out.push_back(Json{{"range", rangeJson(e.span)}, {"newText", e.newText}});
    return out;
  };
  d.onRequest("textDocument/formatting", formatting);
  d.onRequest("textDocument/rangeFormatting", formatting);
  d.onRequest("textDocument/inlayHint", [this](const Json& p) -> Json {
    std::string path = pathOf(requireObject(p, "textDocument"));
    const Json& range = requireObject(p, "range");
    Json out = Json::array();
    for (const auto& h : workspace_.inlayHints(path, positionOf(range.at("start")), positionOf(range.at("end"))))
      out.push_back(Json{{"position", toJson(h.position)}, {"label", h.label}, {"kind", 2}, {"paddingRight", true}});
    return out;
  });
  d.onRequest("textDocument/documentLink", [this](const Json& p) -> Json {
    std::string path = pathOf(requireObject(p, "textDocument"));
    Json out = Json::array();
    for (const auto& link : workspace_.documentLinks(path))
      out.push_back(Json{{"range", rangeJson(link.span)}, {"target", pathToUri(link.targetPath)}});
    return out;
  });
  d.onRequest("mcl/attributes", [this](const Json& p) -> Json {
    std::string path = pathOf(requireObject(p, "textDocument"));
    if (!workspace_.isOpen(path)) throw RpcError(error_code::InvalidParams, "the document is not open: " + uriOf(path));
    Json attributes = Json::array();
    for (const auto& a : workspace_.attributes(path)) {
      Json j{{"name", a.name}, {"type", ast::attrTypeName(a.type)},
             {"origin", a.origin == AttrOrigin::Declared ? "declared" : a.origin == AttrOrigin::BuiltIn ? "builtin" : "shapeKey"},
             {"group", a.group}};
      if (a.hasRange) {
        j["min"] = a.min;
        j["max"] = a.max;
      }
      if (a.type == ast::AttrType::Bool) j["default"] = a.defaultValue != 0;
      else j["default"] = a.defaultValue;
      if (!a.doc.empty()) j["doc"] = a.doc;
      attributes.push_back(std::move(j));
    }
    Json diagnostics = Json::array();
    for (const auto& diag : workspace_.programDiagnostics(path)) diagnostics.push_back(diagnosticJson(diag));
    return Json{{"attributes", attributes}, {"diagnostics", diagnostics}};
  });
  d.onRequest("mcl/preview", [this](const Json& p) -> Json {
    std::string path = pathOf(requireObject(p, "textDocument"));
    if (!workspace_.isOpen(path)) throw RpcError(error_code::InvalidParams, "the document is not open: " + uriOf(path));
    PreviewRequest request;
    if (p.contains("values")) {
      if (!p["values"].is_object()) throw RpcError(error_code::InvalidParams, "values must be an object");
      for (const auto& [name, value] : p["values"].items()) {
        if (!value.is_number() && !value.is_boolean())
          throw RpcError(error_code::InvalidParams, "value of '" + name + "' must be a number or a boolean");
        request.values[name] = value;
      }
    }
    const Json& seed = p.at("seed");
    if (!seed.is_number() || seed.get<double>() < 0 || seed.get<double>() >= 4294967296.0)
      throw RpcError(error_code::InvalidParams, "seed must be a whole number in [0, 2^32)");
    request.seed = static_cast<std::uint64_t>(seed.get<double>());
    request.primaryColor = p.value("primaryColor", std::string());
    request.secondaryColor = p.value("secondaryColor", std::string());
    request.originalColors = p.value("originalColors", false);
    const Program* program = workspace_.program(path);
    Json result{{"nodes", Json::array()}};
    auto spanIn = [&](const SourceLocation& where) {
      Span span;
      if (program && where.file < program->files.size()) {
        const SourceFile& f = program->file(where.file);
        span.path = f.path;
        span.start = f.lines.toLineColumn(where.range.begin, workspace_.columnUnit());
        span.end = f.lines.toLineColumn(where.range.end, workspace_.columnUnit());
      }
      return span;
    };
    auto setError = [&](const std::string& message, const SourceLocation& where) {
      Span span = spanIn(where);
      if (span.path.empty()) span.path = path;
      Json error{{"message", message}, {"range", rangeJson(span)}};
      if (span.path != path) error["uri"] = uriOf(span.path);
      result["error"] = error;
    };
    // A program with errors is not generated: the first error is the answer.
    for (const auto& diag : program->diagnostics)
      if (diag.severity == Severity::Error) {
        SourceLocation where = diag.where;
        if (where.file == kNoFile && program->startDecl) where = {0, program->startDecl->range};
        setError(diag.code + " " + diag.message, where);
        return result;
      }
    if (!preview_) {
      setError("this mcl-lsp was built without the generator", {0, program->startDecl ? program->startDecl->range : TextRange{}});
      return result;
    }
    PreviewOutcome outcome = preview_(*program, request);
    if (!outcome.error.empty()) {
      SourceLocation where = outcome.errorWhere;
      if (where.file == kNoFile && program->startDecl) where = {0, program->startDecl->range};
      setError(outcome.error, where);
      return result;
    }
    result["glb"] = base64(outcome.glb);
    for (const auto& part : outcome.parts) {
      Span call = spanIn(part.call), rule = spanIn(part.ruleDecl);
      Json j{{"node", part.node}, {"name", part.model}, {"rule", part.rule}, {"range", rangeJson(call)},
             {"ruleRange", rangeJson(rule)}};
      if (!call.path.empty() && call.path != path) j["uri"] = uriOf(call.path);
      result["nodes"].push_back(std::move(j));
    }
    Json boxes = Json::array();
    for (const auto& box : outcome.boxes) {
      Json j{{"min", {box.min[0], box.min[1], box.min[2]}}, {"max", {box.max[0], box.max[1], box.max[2]}},
             {"rule", box.rule}, {"depth", box.depth}};
      Span call = spanIn(box.call);
      if (!call.path.empty()) {
        j["range"] = rangeJson(call);
        if (call.path != path) j["uri"] = uriOf(call.path);
      }
      boxes.push_back(std::move(j));
    }
    result["containers"] = boxes;
    return result;
  });
}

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

void keepFreedMemoryForReuse() {
  // Free memory at the top of the heap is returned only past 128 MiB (default: 128 KiB, raised
  // dynamically); blocks under 32 MiB (the most glibc allows here) come from the heap, not from
  // mmap, so that freeing them keeps them.
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
}

}  // namespace mcl::lsp

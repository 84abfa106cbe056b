// Writing results and server → client messages: the fields of the LSP specification (and of
// vscode-extension/src/protocol.ts for mcl/*), optional ones only when they carry something.
#include "mcl/lsp/protocol/json.h"

namespace mcl::lsp::protocol {

namespace {
template <class T>
Json arrayOf(const std::vector<T>& items) {
  Json out = Json::array();
  for (const auto& item : items) out.push_back(Json(item));
  return out;
}
}  // namespace

void to_json(Json& out, const Position& in) { out = Json{{"line", in.line}, {"character", in.character}}; }

void to_json(Json& out, const Range& in) { out = Json{{"start", in.start}, {"end", in.end}}; }

void to_json(Json& out, const Location& in) { out = Json{{"uri", in.uri}, {"range", in.range}}; }

void to_json(Json& out, const TextEdit& in) { out = Json{{"range", in.range}, {"newText", in.newText}}; }

void to_json(Json& out, const WorkspaceEdit& in) {
  Json changes = Json::object();
  for (const auto& [uri, edits] : in.changes) changes[uri] = arrayOf(edits);
  out = Json{{"changes", std::move(changes)}};
}

void to_json(Json& out, const Diagnostic& in) {
  out = Json{{"range", in.range}, {"severity", in.severity}, {"code", in.code}, {"source", in.source}, {"message", in.message}};
  if (!in.relatedInformation.empty()) {
    Json related = Json::array();
    for (const auto& r : in.relatedInformation) related.push_back(Json{{"location", r.location}, {"message", r.message}});
    out["relatedInformation"] = std::move(related);
  }
  if (!in.tags.empty()) out["tags"] = in.tags;
}

void to_json(Json& out, const InitializeResult& in) {
  Json tokenLegend{{"tokenTypes", in.semanticTokenTypes}, {"tokenModifiers", in.semanticTokenModifiers}};
  Json capabilities{
      {"positionEncoding", in.positionEncoding},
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
      {"documentFormattingProvider", true},
      {"documentRangeFormattingProvider", true},
  };
  out = Json{{"capabilities", std::move(capabilities)},
             {"serverInfo", {{"name", in.serverName}, {"version", in.serverVersion}}}};
}

void to_json(Json& out, const PublishDiagnosticsParams& in) {
  out = Json{{"uri", in.uri}, {"diagnostics", arrayOf(in.diagnostics)}};
  if (in.version) out["version"] = *in.version;
}

void to_json(Json& out, const MessageParams& in) { out = Json{{"type", in.type}, {"message", in.message}}; }

void to_json(Json& out, const RegisterWatchedFilesParams& in) {
  Json watchers = Json::array();
  for (const auto& pattern : in.globPatterns) watchers.push_back(Json{{"globPattern", pattern}});
  out = Json{{"registrations",
              {{{"id", in.id}, {"method", "workspace/didChangeWatchedFiles"}, {"registerOptions", {{"watchers", watchers}}}}}}};
}

void to_json(Json& out, const FullDocumentDiagnosticReport& in) {
  out = Json{{"kind", "full"}, {"items", arrayOf(in.items)}};
}

void to_json(Json& out, const Hover& in) {
  out = Json{{"contents", {{"kind", "markdown"}, {"value", in.markdown}}}, {"range", in.range}};
}

void to_json(Json& out, const DocumentHighlight& in) { out = Json{{"range", in.range}, {"kind", in.kind}}; }

void to_json(Json& out, const PrepareRenameResult& in) {
  out = Json{{"range", in.range}, {"placeholder", in.placeholder}};
}

void to_json(Json& out, const CompletionItem& in) {
  out = Json{{"label", in.label}, {"kind", in.kind}};
  if (!in.detail.empty()) out["detail"] = in.detail;
  if (!in.documentation.empty()) out["documentation"] = {{"kind", "markdown"}, {"value", in.documentation}};
  if (in.textEdit) out["textEdit"] = *in.textEdit;
  else out["insertText"] = in.insertText;
  out["insertTextFormat"] = in.insertTextFormat;
  if (in.filterText) out["filterText"] = *in.filterText;
}

void to_json(Json& out, const CompletionList& in) {
  out = Json::object();
  out["isIncomplete"] = in.isIncomplete;
  Json items = Json::array();
  items.get_ref<Json::array_t&>().reserve(in.items.size());
  for (const auto& item : in.items) items.push_back(Json(item));
  out["items"] = std::move(items);
}

void to_json(Json& out, const SignatureHelp& in) {
  Json signatures = Json::array();
  for (const auto& s : in.signatures) {
    Json params = Json::array();
    for (const auto& label : s.parameterLabels) params.push_back(Json{{"label", label}});
    signatures.push_back(Json{{"label", s.label}, {"documentation", s.documentation}, {"parameters", std::move(params)}});
  }
  out = Json{{"signatures", std::move(signatures)}, {"activeSignature", in.activeSignature},
             {"activeParameter", in.activeParameter}};
}

void to_json(Json& out, const DocumentSymbol& in) {
  out = Json{{"name", in.name}, {"kind", in.kind}, {"range", in.range}, {"selectionRange", in.selectionRange}};
  if (!in.detail.empty()) out["detail"] = in.detail;
}

void to_json(Json& out, const SymbolInformation& in) {
  out = Json{{"name", in.name}, {"kind", in.kind}, {"location", in.location}};
}

void to_json(Json& out, const SemanticTokens& in) { out = Json{{"resultId", in.resultId}, {"data", in.data}}; }

void to_json(Json& out, const SemanticTokensDelta& in) {
  Json edits = Json::array();
  for (const auto& e : in.edits) edits.push_back(Json{{"start", e.start}, {"deleteCount", e.deleteCount}, {"data", e.data}});
  out = Json{{"resultId", in.resultId}, {"edits", std::move(edits)}};
}

void to_json(Json& out, const SemanticTokensDeltaResult& in) {
  std::visit([&](const auto& result) { to_json(out, result); }, in);
}

void to_json(Json& out, const FoldingRange& in) {
  out = Json{{"startLine", in.startLine}, {"endLine", in.endLine}};
  if (in.comment) out["kind"] = "comment";
}

void to_json(Json& out, const SelectionRange& in) {
  Json node;  // built outermost first, so that each range's parent is the next larger one
  for (auto it = in.chain.rbegin(); it != in.chain.rend(); ++it) {
    Json next{{"range", *it}};
    if (!node.is_null()) next["parent"] = std::move(node);
    node = std::move(next);
  }
  out = std::move(node);
}

void to_json(Json& out, const CodeAction& in) {
  out = Json{{"title", in.title}, {"kind", in.kind}, {"edit", in.edit}, {"diagnostics", arrayOf(in.diagnostics)}};
  if (in.isPreferred) out["isPreferred"] = true;
}

void to_json(Json& out, const InlayHint& in) {
  out = Json{{"position", in.position}, {"label", in.label}, {"kind", 2}, {"paddingRight", true}};
}

void to_json(Json& out, const DocumentLink& in) { out = Json{{"range", in.range}, {"target", in.target}}; }

// --- mcl/attributes and mcl/preview ----------------------------------------------------------

void to_json(Json& out, const AttributeInfo& in) {
  out = Json{{"name", in.name}, {"type", in.type}, {"origin", in.origin}, {"group", in.group}};
  if (in.min) out["min"] = *in.min;
  if (in.max) out["max"] = *in.max;
  if (in.values) out["values"] = *in.values;
  std::visit([&](auto value) { out["default"] = value; }, in.defaultValue);
  if (in.doc) out["doc"] = *in.doc;
}

void to_json(Json& out, const AttributesResult& in) {
  out = Json{{"attributes", arrayOf(in.attributes)}, {"diagnostics", arrayOf(in.diagnostics)}};
}

void to_json(Json& out, const PreviewNode& in) {
  out = Json{{"node", in.node}, {"name", in.name}, {"rule", in.rule}, {"range", in.range}, {"ruleRange", in.ruleRange}};
  if (in.uri) out["uri"] = *in.uri;
}

void to_json(Json& out, const PreviewContainer& in) {
  out = Json{{"min", {in.min[0], in.min[1], in.min[2]}}, {"max", {in.max[0], in.max[1], in.max[2]}},
             {"rule", in.rule}, {"depth", in.depth}};
  if (in.range) out["range"] = *in.range;
  if (in.uri) out["uri"] = *in.uri;
}

void to_json(Json& out, const PreviewError& in) {
  out = Json{{"message", in.message}, {"range", in.range}};
  if (in.uri) out["uri"] = *in.uri;
}

void to_json(Json& out, const PreviewResult& in) {
  out = Json{{"nodes", arrayOf(in.nodes)}};
  if (in.glb) out["glb"] = *in.glb;
  if (in.containers) out["containers"] = arrayOf(*in.containers);
  if (in.error) out["error"] = *in.error;
}

void to_json(Json& out, const AttributesParams& in) { out = Json{{"textDocument", {{"uri", in.textDocument.uri}}}}; }

void to_json(Json& out, const PreviewParams& in) {
  Json values = Json::object();
  for (const auto& [name, value] : in.values) std::visit([&, &n = name](auto v) { values[n] = v; }, value);
  out = Json{{"textDocument", {{"uri", in.textDocument.uri}}}, {"values", std::move(values)}, {"seed", in.seed}};
  if (in.primaryColor) out["primaryColor"] = *in.primaryColor;
  if (in.secondaryColor) out["secondaryColor"] = *in.secondaryColor;
  if (in.originalColors) out["originalColors"] = *in.originalColors;
}

}  // namespace mcl::lsp::protocol

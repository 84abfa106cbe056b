// The LSP messages the server reads and writes, as plain structs: one params struct per request
// or notification, one result struct per answer, named and shaped as in the LSP specification
// (and, for mcl/*, as in vscode-extension/src/protocol.ts). No JSON here: protocol/json.h
// converts them, and the typed server (language_server.h) works on them without seeing JSON.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace mcl::lsp::protocol {

// --- Basic structures ---------------------------------------------------------------------

struct Position {
  std::uint32_t line = 0, character = 0;
};
struct Range {
  Position start, end;
};
struct Location {
  std::string uri;
  Range range;
};
struct TextDocumentIdentifier {
  std::string uri;
};
struct TextDocumentPositionParams {
  TextDocumentIdentifier textDocument;
  Position position;
};
struct TextEdit {
  Range range;
  std::string newText;
};
struct WorkspaceEdit {
  // uri → edits, in the order the edits came; a uri appears once.
  std::vector<std::pair<std::string, std::vector<TextEdit>>> changes;
};
struct DiagnosticRelatedInformation {
  Location location;
  std::string message;
};
struct Diagnostic {
  Range range;
  int severity = 1;  // DiagnosticSeverity: 1 error … 4 hint
  std::string code;
  std::string source = "mcl";
  std::string message;
  std::vector<DiagnosticRelatedInformation> relatedInformation;  // sent only when not empty
  std::vector<int> tags;                                         // DiagnosticTag; sent only when not empty
};
struct NoParams {};

// --- Life cycle -----------------------------------------------------------------------------

struct InitializeParams {
  std::vector<std::string> positionEncodings;  // capabilities.general.positionEncodings
  bool pullDiagnostics = false;                // capabilities.textDocument.diagnostic is present
  bool diagnosticRefreshSupport = false;       // capabilities.workspace.diagnostics.refreshSupport
  bool watchedFilesDynamicRegistration = false;
  std::vector<std::string> workspaceFolderUris;  // workspaceFolders[].uri
  std::optional<std::string> rootUri;
};
// The capabilities are fixed but for the position encoding; json.cpp spells them out.
struct InitializeResult {
  std::string positionEncoding;
  std::vector<std::string> semanticTokenTypes, semanticTokenModifiers;
  std::string serverName, serverVersion;
};

// --- Document synchronisation ---------------------------------------------------------------

struct DidOpenTextDocumentParams {
  std::string uri;
  std::string text;
  std::int64_t version = 0;
};
struct TextDocumentContentChangeEvent {
  std::optional<Range> range;  // absent: the whole text is replaced
  std::string text;
};
struct DidChangeTextDocumentParams {
  std::string uri;
  std::int64_t version = 0;
  std::vector<TextDocumentContentChangeEvent> contentChanges;
};
struct DidCloseTextDocumentParams {
  TextDocumentIdentifier textDocument;
};
struct DidChangeWatchedFilesParams {
  std::vector<std::string> uris;  // changes[].uri; the change type does not matter
};

// --- Server → client ------------------------------------------------------------------------

struct PublishDiagnosticsParams {
  std::string uri;
  std::optional<std::int64_t> version;
  std::vector<Diagnostic> diagnostics;
};
struct MessageParams {  // window/logMessage and window/showMessage
  int type = 1;         // MessageType: 1 error … 4 log
  std::string message;
};
struct RegisterWatchedFilesParams {  // client/registerCapability for workspace/didChangeWatchedFiles
  std::string id;
  std::vector<std::string> globPatterns;
};

// --- Language features ----------------------------------------------------------------------

struct DocumentDiagnosticParams {
  TextDocumentIdentifier textDocument;
};
struct FullDocumentDiagnosticReport {  // kind "full"
  std::vector<Diagnostic> items;
};
struct Hover {  // contents: markdown
  std::string markdown;
  Range range;
};
struct ReferenceParams {
  TextDocumentIdentifier textDocument;
  Position position;
  bool includeDeclaration = true;  // context.includeDeclaration
};
struct DocumentHighlight {
  Range range;
  int kind = 1;  // DocumentHighlightKind: 2 read, 3 write
};
struct PrepareRenameResult {
  Range range;
  std::string placeholder;
};
struct RenameParams {
  TextDocumentIdentifier textDocument;
  Position position;
  std::string newName;
};
struct CompletionItem {
  std::string label;
  int kind = 1;  // CompletionItemKind
  std::string detail;            // sent only when not empty
  std::string documentation;     // markdown; sent only when not empty
  std::optional<TextEdit> textEdit;  // else insertText
  std::string insertText;
  int insertTextFormat = 1;  // 1 plain text, 2 snippet
  std::optional<std::string> filterText;
};
struct CompletionList {
  bool isIncomplete = false;
  std::vector<CompletionItem> items;
};
struct SignatureInformation {
  std::string label;
  std::string documentation;
  std::vector<std::string> parameterLabels;
};
struct SignatureHelp {
  std::vector<SignatureInformation> signatures;
  std::uint32_t activeSignature = 0, activeParameter = 0;
};
struct DocumentSymbol {
  std::string name;
  int kind = 12;  // SymbolKind
  std::string detail;  // sent only when not empty
  Range range, selectionRange;
};
struct WorkspaceSymbolParams {
  std::string query;
};
struct SymbolInformation {
  std::string name;
  int kind = 12;
  Location location;
};
struct SemanticTokensDeltaParams {
  TextDocumentIdentifier textDocument;
  std::string previousResultId;
};
struct SemanticTokens {
  std::string resultId;
  std::vector<std::uint32_t> data;
};
struct SemanticTokensEdit {
  std::uint32_t start = 0, deleteCount = 0;
  std::vector<std::uint32_t> data;
};
struct SemanticTokensDelta {
  std::string resultId;
  std::vector<SemanticTokensEdit> edits;
};
using SemanticTokensDeltaResult = std::variant<SemanticTokens, SemanticTokensDelta>;
struct FoldingRange {
  std::uint32_t startLine = 0, endLine = 0;
  bool comment = false;  // kind "comment"
};
struct SelectionRangeParams {
  TextDocumentIdentifier textDocument;
  std::vector<Position> positions;
};
// One position's chain of ranges, innermost first; sent nested (each range's parent the next).
struct SelectionRange {
  std::vector<Range> chain;
};
struct CodeActionParams {
  TextDocumentIdentifier textDocument;
  Range range;
  std::optional<std::vector<std::string>> only;  // context.only; a non-string entry reads as ""
};
struct CodeAction {
  std::string title;
  std::string kind;
  WorkspaceEdit edit;
  std::vector<Diagnostic> diagnostics;
  bool isPreferred = false;  // sent only when true
};
struct DocumentFormattingParams {  // also textDocument/rangeFormatting
  TextDocumentIdentifier textDocument;
  std::optional<Range> range;
};
struct InlayHintParams {
  TextDocumentIdentifier textDocument;
  Range range;
};
struct InlayHint {  // kind 2 (parameter), paddingRight
  Position position;
  std::string label;
};
struct DocumentLink {
  Range range;
  std::string target;
};

// --- mcl/attributes (vscode-extension/src/protocol.ts) ----------------------------------------

struct AttributesParams {
  TextDocumentIdentifier textDocument;
};
struct AttributeInfo {
  std::string name;
  std::string type;  // "int" | "float" | "bool" | "enum"
  std::optional<double> min, max;
  std::optional<std::vector<std::string>> values;  // an enum's values, in declaration order
  std::variant<double, bool, std::string> defaultValue;  // "default"; an enum's by name
  std::string origin;  // "declared" | "builtin" | "shapeKey"
  std::string group;
  std::optional<std::string> doc;
};
struct AttributesResult {
  std::vector<AttributeInfo> attributes;
  std::vector<Diagnostic> diagnostics;
};

// --- mcl/preview ------------------------------------------------------------------------------

struct PreviewParams {
  TextDocumentIdentifier textDocument;
  // Attribute values by name, in name order; a bool as itself and an enum's value by its name, so
  // that the typed server decides.
  std::vector<std::pair<std::string, std::variant<double, bool, std::string>>> values;
  std::uint32_t seed = 0;
  std::optional<std::string> primaryColor, secondaryColor;
  std::optional<bool> originalColors;
};
struct PreviewNode {
  std::uint32_t node = 0;
  std::string name, rule;
  Range range, ruleRange;
  std::optional<std::string> uri;
};
struct PreviewContainer {
  std::array<float, 3> min{}, max{};
  std::string rule;
  std::uint32_t depth = 0;
  std::optional<Range> range;
  std::optional<std::string> uri;
};
struct PreviewError {
  std::string message;
  Range range;
  std::optional<std::string> uri;
};
struct PreviewResult {
  std::optional<std::string> glb;  // base64
  std::vector<PreviewNode> nodes;
  std::optional<std::vector<PreviewContainer>> containers;
  std::optional<PreviewError> error;
};

}  // namespace mcl::lsp::protocol

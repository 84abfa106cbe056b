// JSON ↔ protocol structs (types.h). The one place where LSP messages are read and written:
// every params struct has a from_json that checks shapes and types and names the offending field
// ("params.position.line must be a number"), every result struct a to_json that writes exactly
// the fields the specification (or vscode-extension/src/protocol.ts for mcl/*) defines.
#pragma once
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "mcl/lsp/protocol/types.h"

namespace mcl::lsp::protocol {

using Json = nlohmann::json;

// Params that do not have the shape their method needs. bindings.cpp answers it as -32602.
class ParamsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A value inside the params together with the path that names it in error messages. A missing
// member reads as null, so that optional fields need no special case.
class Field {
 public:
  Field(const Json& value, std::string path) : value_(&value), path_(std::move(path)) {}
  Field operator[](const char* key) const;
  bool present() const { return !value_->is_null(); }
  const Json& json() const { return *value_; }
  const std::string& path() const { return path_; }

  const Json& object() const;  // throws unless an object
  const Json& array() const;   // throws unless an array
  std::string string() const;
  bool boolean() const;
  double number() const;
  std::int64_t integer() const;  // a number, truncated
  // An LSP uinteger coordinate: negative or NaN reads as 0, huge values are capped (a stale
  // position is clamped like any other, never refused).
  std::uint32_t coordinate() const;
  std::string stringOr(std::string fallback) const { return present() ? string() : std::move(fallback); }
  bool booleanOr(bool fallback) const { return present() ? boolean() : fallback; }
  std::int64_t integerOr(std::int64_t fallback) const { return present() ? integer() : fallback; }
  Field at(std::size_t index) const;  // an element of an array
  std::size_t size() const { return array().size(); }

  [[noreturn]] void fail(const std::string& what) const;  // "<path> <what>"

 private:
  const Json* value_;
  std::string path_;
};

// Params (client → server).
void from_json(const Field& in, NoParams& out);
void from_json(const Field& in, Position& out);
void from_json(const Field& in, Range& out);
void from_json(const Field& in, TextDocumentIdentifier& out);
void from_json(const Field& in, TextDocumentPositionParams& out);
void from_json(const Field& in, InitializeParams& out);
void from_json(const Field& in, DidOpenTextDocumentParams& out);
void from_json(const Field& in, DidChangeTextDocumentParams& out);
void from_json(const Field& in, DidCloseTextDocumentParams& out);
void from_json(const Field& in, DidChangeWatchedFilesParams& out);
void from_json(const Field& in, DocumentDiagnosticParams& out);
void from_json(const Field& in, ReferenceParams& out);
void from_json(const Field& in, RenameParams& out);
void from_json(const Field& in, WorkspaceSymbolParams& out);
void from_json(const Field& in, SemanticTokensDeltaParams& out);
void from_json(const Field& in, SelectionRangeParams& out);
void from_json(const Field& in, CodeActionParams& out);
void from_json(const Field& in, DocumentFormattingParams& out);
void from_json(const Field& in, InlayHintParams& out);
void from_json(const Field& in, AttributesParams& out);
void from_json(const Field& in, PreviewParams& out);

// Results and server → client messages.
void to_json(Json& out, const Position& in);
void to_json(Json& out, const Range& in);
void to_json(Json& out, const Location& in);
void to_json(Json& out, const TextEdit& in);
void to_json(Json& out, const WorkspaceEdit& in);
void to_json(Json& out, const Diagnostic& in);
void to_json(Json& out, const InitializeResult& in);
void to_json(Json& out, const PublishDiagnosticsParams& in);
void to_json(Json& out, const MessageParams& in);
void to_json(Json& out, const RegisterWatchedFilesParams& in);
void to_json(Json& out, const FullDocumentDiagnosticReport& in);
void to_json(Json& out, const Hover& in);
void to_json(Json& out, const DocumentHighlight& in);
void to_json(Json& out, const PrepareRenameResult& in);
void to_json(Json& out, const CompletionItem& in);
void to_json(Json& out, const CompletionList& in);
void to_json(Json& out, const SignatureHelp& in);
void to_json(Json& out, const DocumentSymbol& in);
void to_json(Json& out, const SymbolInformation& in);
void to_json(Json& out, const SemanticTokens& in);
void to_json(Json& out, const SemanticTokensDelta& in);
void to_json(Json& out, const SemanticTokensDeltaResult& in);
void to_json(Json& out, const FoldingRange& in);
void to_json(Json& out, const SelectionRange& in);
void to_json(Json& out, const CodeAction& in);
void to_json(Json& out, const InlayHint& in);
void to_json(Json& out, const DocumentLink& in);
void to_json(Json& out, const AttributeInfo& in);
void to_json(Json& out, const AttributesResult& in);
void to_json(Json& out, const PreviewNode& in);
void to_json(Json& out, const PreviewContainer& in);
void to_json(Json& out, const PreviewError& in);
void to_json(Json& out, const PreviewResult& in);

// The mcl/* messages both ways, so that the shared sample messages (tests/lsp) round-trip:
// what the extension sends is read, and what the server sends is read back.
void to_json(Json& out, const PreviewParams& in);
void to_json(Json& out, const AttributesParams& in);
void from_json(const Field& in, Diagnostic& out);
void from_json(const Field& in, AttributeInfo& out);
void from_json(const Field& in, AttributesResult& out);
void from_json(const Field& in, PreviewNode& out);
void from_json(const Field& in, PreviewContainer& out);
void from_json(const Field& in, PreviewError& out);
void from_json(const Field& in, PreviewResult& out);

// Reads a params value whose top level is named "params" in messages.
template <class T>
T readParams(const Json& params) {
  T out{};
  from_json(Field(params, "params"), out);
  return out;
}

}  // namespace mcl::lsp::protocol

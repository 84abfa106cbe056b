// The embeddable core of the language server: open documents, their analyses, and every editor
// feature as a plain C++ query. No JSON and no transport here; positions are lines and columns in
// the unit the client negotiated. lsp_server.h translates these results to LSP.
#pragma once
#include <cstdint>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "mcl/lang/analysis.h"
#include "mcl/lang/diagnostic.h"
#include "mcl/lang/source.h"
#include "mcl/project/config.h"
#include "mcl/project/overlay_loader.h"

namespace mcl::lsp {

// A range in one file, in editor coordinates.
struct Span {
  std::string path;
  LineColumn start, end;
};

struct Edit {
  Span span;
  std::string newText;
};

// One edit of didChange: without a range the whole text is replaced.
struct TextChange {
  std::optional<LineColumn> start, end;
  std::string text;
};

struct NoteView {
  Span span;
  std::string message;
};

struct FixView {
  std::string title;
  bool safe = true;
  std::vector<Edit> edits;
};

struct DiagnosticView {
  std::string code;
  Severity severity = Severity::Error;
  Span span;
  std::string message;
  std::vector<NoteView> notes;
  std::vector<FixView> fixes;
};

struct HoverView {
  std::string markdown;
  Span span;
};

struct HighlightView {
  Span span;
  bool isDefinition = false;
};

struct RenameTarget {
  Span span;
  std::string placeholder;
};

enum class CompletionKind {
  Rule, Model, Attribute, ShapeKey, Anchor, Field, Alignment, Function, Keyword, Snippet, Type,
  Parameter, EnumValue,  // 1.2
};

struct CompletionView {
  std::string label;
  CompletionKind kind = CompletionKind::Keyword;
  std::string detail;
  std::string documentation;
  std::string insertText;  // snippet syntax when `snippet`
  bool snippet = false;
};

struct CompletionList {
  std::vector<CompletionView> items;
  std::optional<Span> replace;  // the word being typed
  bool incomplete = false;      // more candidates matched than were sent: ask again as the word grows
};

// At most this many completion items are returned, best matches of the typed word first.
inline constexpr std::size_t kMaxCompletionItems = 100;

struct SignatureView {
  std::string label;
  std::string documentation;
  std::vector<std::string> parameters;
};

struct SignatureHelpView {
  std::vector<SignatureView> signatures;
  std::uint32_t activeSignature = 0;
  std::uint32_t activeParameter = 0;
};

enum class SymbolCategory { Attribute, Model, Include, Start, Rule };

struct SymbolView {
  std::string name;
  SymbolCategory category = SymbolCategory::Rule;
  std::string detail;
  Span range;      // the whole declaration
  Span selection;  // its name
};

// Semantic token types; the protocol layer announces their LSP names in this order.
enum class TokenType : std::uint32_t {
  Rule, Model, Attribute, ShapeKey, Anchor, Field, Alignment, Builtin, Function, Number, Variable, Comment,
  Parameter, EnumValue, EnumAttribute, Keyword,  // 1.2
};
enum TokenModifier : std::uint32_t { kDeclaration = 1, kDefaultLibrary = 2 };

struct SemanticToken {
  std::uint32_t line = 0, column = 0, length = 0;
  TokenType type = TokenType::Variable;
  std::uint32_t modifiers = 0;
};

struct FoldView {
  std::uint32_t startLine = 0, endLine = 0;
  bool comment = false;
};

struct InlayHintView {
  LineColumn position;
  std::string label;
};

struct LinkView {
  Span span;
  std::string targetPath;
};

struct CodeActionView {
  std::string title;
  bool fixAll = false;  // source.fixAll rather than a quick fix
  bool preferred = false;
  std::vector<Edit> edits;
  std::vector<DiagnosticView> diagnostics;  // the diagnostics it fixes
};

struct AttributeView {
  std::string name;
  ast::AttrType type = ast::AttrType::Float;
  bool hasRange = false;
  double min = 0, max = 0, defaultValue = 0;  // an enum's default: the index of its value
  std::vector<std::string> enumValues;        // an enum's values, in declaration order
  AttrOrigin origin = AttrOrigin::Declared;
  std::string group;
  std::string doc;
};

struct WorkspaceOptions {
  ModelProvider* models = nullptr;              // null: model-aware checks are skipped
  std::function<void(const std::string& path)> forgetModel;  // drops a cached part after it changed
  // The project configuration (.mcl-check.json): its allowedRoots widen the path policy a
  // document is analysed under (the editor's workspace folders are added too), and its severity
  // overrides and ignored paths are applied by project::finalize, as in every tool. Null: no
  // configuration files, suppressions only.
  project::ConfigResolver* configs = nullptr;
  // What the editor can make the server hold: the bytes of one document (as the analysis allows
  // for one rule file), of all open documents together, and their number.
  std::size_t maxDocumentBytes = kMaxSourceBytes;
  std::size_t maxOpenBytes = 256u << 20;
  std::size_t maxOpenDocuments = 256;
};

class Workspace {
 public:
  explicit Workspace(WorkspaceOptions options = {});
  ~Workspace();

  void setColumnUnit(ColumnUnit unit) { unit_ = unit; }
  ColumnUnit columnUnit() const { return unit_; }

  // Folders of the editor's workspace: include and model paths may reach them (MCL019).
  void setWorkspaceFolders(std::vector<std::string> folders);

  // Documents. Paths are absolute and normal (normalizePath). Unknown paths are ignored by edits.
  // Returns why the document is not kept (the open-documents limit), empty when it is. A text
  // over the size limits is kept as a document without text that reports the limit (MCL020)
  // until a full-text change or a new didOpen brings it within the limits.
  std::string open(const std::string& path, std::string text, std::int64_t version);
  // Applies `changes` in order; ranges beyond the text are clamped. False for an unknown document.
  bool change(const std::string& path, const std::vector<TextChange>& changes, std::int64_t version);
  void close(const std::string& path);
  bool isOpen(const std::string& path) const;
  const std::string* text(const std::string& path) const;
  std::int64_t version(const std::string& path) const;
  std::vector<std::string> openPaths() const;
  // A model part file changed on disk: its cached metadata is dropped and every document that
  // uses it is analysed again. Include files changed on disk likewise.
  void fileChangedOnDisk(const std::string& path);
  // Open documents whose diagnostics may have changed since the last call.
  std::vector<std::string> takeStale();

  // Queries on an open document. Unknown documents give empty results.
  std::vector<DiagnosticView> diagnostics(const std::string& path);
  // Every diagnostic of the program covering `path` (all its files), errors first.
  std::vector<DiagnosticView> programDiagnostics(const std::string& path);
  std::optional<HoverView> hover(const std::string& path, LineColumn at);
  std::vector<Span> definition(const std::string& path, LineColumn at);
  std::vector<Span> references(const std::string& path, LineColumn at, bool includeDeclaration);
  std::vector<HighlightView> highlights(const std::string& path, LineColumn at);
  std::optional<RenameTarget> prepareRename(const std::string& path, LineColumn at);
  // Throws std::invalid_argument with a user-facing reason when the rename is not possible.
  std::vector<Edit> rename(const std::string& path, LineColumn at, const std::string& newName);
  CompletionList complete(const std::string& path, LineColumn at);
  std::optional<SignatureHelpView> signatureHelp(const std::string& path, LineColumn at);
  std::vector<SymbolView> documentSymbols(const std::string& path);
  std::vector<SymbolView> workspaceSymbols(const std::string& query);
  std::vector<SemanticToken> semanticTokens(const std::string& path);
  std::vector<FoldView> foldingRanges(const std::string& path);
  std::vector<Span> selectionChain(const std::string& path, LineColumn at);  // innermost first
  std::vector<CodeActionView> codeActions(const std::string& path, LineColumn start, LineColumn end,
                                          bool wantFixAll);
  // The canonical layout (lang's formatter). Empty when the text is already formatted or has
  // syntax errors (the formatter guesses nothing). `range` limits it to the declarations it touches.
  std::vector<Edit> format(const std::string& path, std::optional<std::pair<LineColumn, LineColumn>> range = {});
  std::vector<InlayHintView> inlayHints(const std::string& path, LineColumn start, LineColumn end);
  std::vector<LinkView> documentLinks(const std::string& path);
  std::vector<AttributeView> attributes(const std::string& path);
  // The analysed program that covers `path` (itself, or an open document that includes it).
  const Program* program(const std::string& path);

 private:
  struct Document;
  Document* find(const std::string& path) const;
  // The fresh program covering `doc`, analysing what is stale; never null for an open document.
  const Program* covering(Document& doc);
  void analyse(Document& doc);
  // Destroys a replaced program on another thread (see reanalyze()).
  void retire(std::unique_ptr<Program> program);
  std::uint32_t offsetOf(const Document& doc, LineColumn at) const;
  Span spanOf(const Program& program, const SourceLocation& where) const;
  DiagnosticView viewOf(const Program& program, const Diagnostic& diagnostic) const;
  std::optional<FileId> fileIn(const Program& program, const Document& doc) const;
  // Where a query at `at` of an open document starts: the program covering it, the document's
  // file in that program and the cursor's offset. Nothing for an unknown document.
  struct Located {
    const Program& program;
    FileId file;
    std::uint32_t offset;
  };
  std::optional<Located> locate(const std::string& path, LineColumn at);
  // … and the symbol whose name is under the cursor.
  struct SymbolUnderCursor {
    Located at;
    Program::Hit hit;
    const Symbol* symbol = nullptr;
  };
  std::optional<SymbolUnderCursor> symbolUnder(const std::string& path, LineColumn at);
  CompletionList completeAll(const std::string& path, LineColumn at);  // before narrowing
  std::uint32_t scanStart(const Document& doc, std::uint32_t cursor) const;
  // Sets the text, or drops it when it is over a size limit (MCL020 until it fits again).
  void setTextWithinLimits(Document& doc, std::string text);

  WorkspaceOptions options_;
  ColumnUnit unit_ = ColumnUnit::Utf16CodeUnits;
  std::map<std::string, std::unique_ptr<Document>> documents_;
  std::set<std::string> stale_;
  std::unique_ptr<project::OverlayLoader> loader_;  // open buffers win over the disk
  std::vector<std::string> workspaceFolders_;
  std::vector<std::future<void>> retiring_;  // pending retire()s; declared last, so waited for first
};

}  // namespace mcl::lsp

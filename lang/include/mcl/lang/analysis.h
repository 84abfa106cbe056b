// The semantic model: a program (a root file and its includes) with every name resolved,
// every built-in call matched to an overload, and every check of spec §8 run once.
// checker/, engine/ and lsp/ read MCL only through this API.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "mcl/lang/ast.h"
#include "mcl/lang/builtins.h"
#include "mcl/lang/diagnostic.h"
#include "mcl/lang/model_info.h"
#include "mcl/lang/path_policy.h"
#include "mcl/lang/source.h"

namespace mcl {

enum class SymbolKind : unsigned char { Attribute, Model, Rule };
enum class AttrOrigin : unsigned char { Declared, BuiltIn, ShapeKey };
// An origin as `mcl-gen --attrs --json` and the editor's attribute controls name it.
inline const char* attrOriginName(AttrOrigin origin) {
  static constexpr const char* kNames[] = {"declared", "builtin", "shapeKey"};
  return kNames[static_cast<unsigned>(origin)];
}

struct Symbol {
  SymbolKind kind = SymbolKind::Rule;
  std::string name;
  SourceLocation definition;        // the name in its declaration; kNoFile for built-ins
  const ast::Decl* decl = nullptr;  // null for built-in and shape-key attributes
  std::vector<SourceLocation> uses; // every reference, in source order, definition excluded

  // Attributes
  AttrOrigin origin = AttrOrigin::Declared;
  ast::AttrType type = ast::AttrType::Float;
  bool hasRange = false;
  double min = 0, max = 0, defaultValue = 0;
  // Enum attributes (1.2): the values in declaration order. The attribute's value is the index
  // of one of them (min 0, max values − 1, defaultValue the default's index).
  std::vector<std::string> enumValues;
  // Models
  std::string resolvedPath;                // absolute path of the part file
  std::shared_ptr<const ModelInfo> info;   // null without a ModelProvider
};

struct AnalysisOptions {
  ModelProvider* models = nullptr;  // null: model-aware checks are skipped
  std::size_t maxSyntaxErrorsPerFile = 50;
  std::size_t maxDiagnosticsPerFile = 500;
  // Which files include and model paths may reach (MCL019).
  PathPolicy paths;
  // Input limits (MCL020): the bytes of one rule file (offsets are 32-bit), the files of one
  // program (the root and its includes) and their bytes together.
  std::size_t maxFileBytes = kMaxSourceBytes;
  std::size_t maxFiles = 1000;
  std::size_t maxProgramBytes = 64u << 20;
  // Threads that read part files at once (the provider is thread-safe). A cold one-shot check
  // spends most of its time parsing parts; an editor's provider answers from its cache, where
  // starting threads would only cost time: 1 keeps it on the calling thread. More than one
  // thread is started only when the parts not yet read add up to kBytesWorthAThread
  // (ModelProvider::bytesToRead): below that a thread costs more than it saves.
  unsigned modelThreads = 1;
};

inline constexpr std::uint64_t kBytesWorthAThread = std::uint64_t{8} << 20;

struct CallSite {
  const ast::Call* call = nullptr;
  const ast::Item* item = nullptr;
  SymbolId caller = kNoSymbol;  // the rule whose body holds the call
};

struct AnalysisMemo;  // what reanalyze() takes over from an earlier analysis (internal)
namespace detail {
class Analyzer;
}

class Program {
 public:
  // Files: [0] is the root, then includes in the order they were first reached.
  std::vector<std::unique_ptr<SourceFile>> files;
  std::vector<ast::File> trees;  // parallel to files
  // By SymbolId. analyze() numbers them in declaration order (built-ins, declarations, shape
  // keys); a patching reanalyze() keeps ids, so a rule that came is at the end and the last
  // symbol may have moved into the slot of one that went. What needs an order reads the
  // declarations (Symbol::definition), not the ids.
  std::vector<Symbol> symbols;
  SymbolId start = kNoSymbol;
  const ast::StartDecl* startDecl = nullptr;
  std::vector<Diagnostic> diagnostics;  // sorted (sortDiagnostics)

  // Call graph: for each rule symbol, the calls in its body (in source order).
  std::vector<std::vector<CallSite>> callsOf;  // indexed by SymbolId; empty for non-rules
  std::vector<bool> reachable;                 // indexed by SymbolId; rules reachable from start

  const SourceFile& file(FileId id) const { return *files.at(id); }
  std::optional<FileId> findFile(const std::string& path) const;
  const Symbol* symbol(SymbolId id) const { return id < symbols.size() ? &symbols[id] : nullptr; }
  // Lookup by name within a kind (attributes include built-ins and shape keys).
  SymbolId lookup(SymbolKind kind, const std::string& name) const;

  // The symbol whose definition or use covers `offset` in `file` (cursor after a name counts).
  struct Hit {
    SymbolId symbol = kNoSymbol;
    SourceLocation where;     // the name under the cursor
    bool isDefinition = false;
  };
  std::optional<Hit> symbolAt(FileId file, std::uint32_t offset) const;
  // The declaration of a model name is found by symbol(); the anchor under the cursor here.
  struct AnchorHit {
    SymbolId model = kNoSymbol;
    std::string anchor;
    SourceLocation where;
  };
  std::optional<AnchorHit> anchorAt(FileId file, std::uint32_t offset) const;

  bool hasErrors() const;

  // The index behind lookup(), filled by analyze().
  std::unordered_map<std::string, SymbolId> symbolsByName[3];  // indexed by SymbolKind
  // Every anchor argument (`Model.anchor`), for anchorAt(); filled by analyze().
  struct AnchorRef {
    TextRange range;  // the anchor name after the dot
    SymbolId model = kNoSymbol;
    std::string anchor;
    FileId file = kNoFile;
  };
  std::vector<AnchorRef> anchorRefs;

  // Kept by reanalyze() for the next reanalyze() of the same root; null after analyze().
  std::shared_ptr<AnalysisMemo> memo;

 private:
  // By file, sorted by offset: built on the first symbolAt()/anchorAt(), since a command-line
  // check never asks and an editor asks only between edits.
  struct NameRef {
    TextRange range;
    SymbolId symbol = kNoSymbol;
    bool isDefinition = false;
  };
  struct PositionIndex {
    std::vector<std::vector<NameRef>> names;
    std::vector<std::vector<const AnchorRef*>> anchors;
  };
  const PositionIndex& positions() const;
  // A patching reanalysis (detail::Analyzer) derives this program's name index from the earlier
  // program's, if that one was built: the uses inside `replaced` (earlier offsets in file 0, in
  // order: the edited declaration and the bodies resolved again) and the definition of
  // `declared` become `uses` and its definition now, and every name from `movedFrom` on moves by
  // `delta`. Linear in the names but without rebuilding or sorting them; the result equals what
  // positions() builds. It takes the earlier program's index over, which is left empty.
  friend class detail::Analyzer;
  // `redefined` (sorted): the symbols whose definitions lie in `replaced` and are given anew;
  // `renumbered`: earlier ids that changed (to kNoSymbol: gone).
  void takePositionsOver(Program& earlier, const std::vector<TextRange>& replaced, std::uint32_t movedFrom,
                         std::int64_t delta, const std::vector<SymbolId>& redefined,
                         const std::vector<std::pair<SymbolId, SymbolId>>& renumbered,
                         const std::vector<std::pair<SymbolId, SourceLocation>>& uses);
  mutable std::once_flag positionsBuilt_;
  mutable bool positionsReady_ = false;  // set once positions_ holds the index
  mutable PositionIndex positions_;
};

// Reads `rootPath` through `loader`, follows includes, and analyses the whole program.
std::unique_ptr<Program> analyze(const std::string& rootPath, SourceLoader& loader,
                                 const AnalysisOptions& options = {});

// analyze() again after an edit, for editors. `earlier` (the last result of reanalyze() for the
// same root, or null) is taken apart: every declaration whose text is unchanged is moved from it
// instead of parsed again, and while the declarations that rule bodies depend on (attributes,
// models, rule names, start) are unchanged, the findings of each unchanged rule body are taken
// over instead of checked again. The result equals analyze() on the same input. What is left of
// `earlier` is only fit for destruction, which the caller may do whenever it suits it (the
// language server does it off the path from an edit to its diagnostics).
std::unique_ptr<Program> reanalyze(Program* earlier, const std::string& rootPath, SourceLoader& loader,
                                   const AnalysisOptions& options = {});

// Levenshtein-based "did you mean": the closest candidates to `name` (at most `limit`).
std::vector<std::string> nearestNames(const std::string& name, const std::vector<std::string>& candidates,
                                      std::size_t limit = 3);

}  // namespace mcl

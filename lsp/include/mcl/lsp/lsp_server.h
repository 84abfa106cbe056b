// The protocol layer: LSP methods → Workspace queries → LSP JSON. The only place (with
// dispatcher.h) where LSP types exist. Handlers translate; all analysis lives in Workspace.
#pragma once
#include <istream>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mcl/lsp/dispatcher.h"
#include "mcl/lsp/message_reader.h"
#include "mcl/lsp/workspace.h"

namespace mcl::lsp {

// file:// URIs ↔ absolute normal paths. Non-file URIs give an empty path.
std::string uriToPath(const std::string& uri);
std::string pathToUri(const std::string& path);

// What `mcl/preview` asks for, and what the generator hook gives back. The hook (set by the
// mcl-lsp program from engine/) runs the same generator as mcl-gen.
struct PreviewRequest {
  std::map<std::string, nlohmann::json> values;  // attribute name → number or boolean
  std::uint64_t seed = 0;
  std::string primaryColor, secondaryColor;  // "#rrggbb" or empty
  bool originalColors = false;
};
struct PreviewPart {
  std::uint32_t node = 0;
  std::string model, rule;
  SourceLocation call, ruleDecl;
};
struct PreviewBox {
  float min[3]{}, max[3]{};
  std::string rule;
  std::uint32_t depth = 0;
  SourceLocation call;  // file kNoFile when unknown
};
struct PreviewOutcome {
  std::string glb;  // binary; empty with `error`
  std::vector<PreviewPart> parts;
  std::vector<PreviewBox> boxes;
  std::string error;
  SourceLocation errorWhere;
};
using PreviewGenerator = std::function<PreviewOutcome(const Program& program, const PreviewRequest& request)>;

class LspServer {
 public:
  using Json = nlohmann::json;
  LspServer(Workspace& workspace, Dispatcher::Sink sink, PreviewGenerator preview = {});
  Dispatcher& dispatcher() { return dispatcher_; }
  // Publishes the diagnostics of every document changed since the last call (push mode only).
  // The loop calls it whenever no message is waiting, so a burst of edits is diagnosed once.
  void publishStale();

 private:
  void registerHandlers();
  Json initialize(const Json& params);
  std::string pathOf(const Json& textDocument);  // remembers the client's spelling of the URI
  std::string uriOf(const std::string& path) const;
  LineColumn positionOf(const Json& position) const;
  Json toJson(const LineColumn& p) const;
  Json rangeJson(const Span& span) const;
  Json locationJson(const Span& span) const;
  Json diagnosticJson(const DiagnosticView& d) const;
  Json workspaceEditJson(const std::vector<Edit>& edits) const;

  Workspace& workspace_;
  Dispatcher dispatcher_;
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

// Tells the allocator (glibc) to keep freed memory for reuse instead of handing it back to the
// system after every edit: each re-analysis frees the earlier program and builds a new one of
// about the same size, and memory handed back comes again as page faults (an edit outside every
// rule of a 20 000-line file: p50 14.4 → 12.9 ms in bench_lsp). The server's resident size then
// stays at its peak, which it reaches anyway. mcl-lsp calls it first; bench_lsp too, to measure the same.
void keepFreedMemoryForReuse();

// Runs the server on a byte stream until `exit` or the end of input; returns the exit status
// (0 after shutdown, 1 without). Messages are read on a second thread so that $/cancelRequest
// reaches requests that are still queued.
int runServer(std::istream& in, std::ostream& out, Workspace& workspace, PreviewGenerator preview = {},
              ReaderLimits limits = {});

}  // namespace mcl::lsp

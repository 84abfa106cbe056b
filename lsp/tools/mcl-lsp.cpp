// mcl-lsp: the MCL language server on stdin/stdout, or `--check FILE` to run every feature once
// on one file from the command line and print what it found.
#include <cstring>
#include <iostream>
#include <string>

#include "mcl/lsp/lsp_server.h"
#include "mcl/lsp/workspace.h"

namespace {

const char* kUsage =
    "usage: mcl-lsp [--check FILE]\n"
    "  (no arguments)  serve the Language Server Protocol on stdin/stdout\n"
    "  --check FILE    analyse FILE, run every editor feature on it once, print the findings\n"
    "  --help          this text\n"
    "  --version       print the version\n";

std::string where(const mcl::lsp::Span& span) {
  return span.path + ":" + std::to_string(span.start.line + 1) + ":" + std::to_string(span.start.column + 1);
}

// Like clangd --check: the whole pipeline once, so that a crash or a slow step is reproducible
// without an editor.
int check(const std::string& file, mcl::lsp::Workspace& workspace) {
  using namespace mcl::lsp;
  std::string path = mcl::normalizePath(file);
  mcl::FileSystemLoader disk;
  auto text = disk.read(path);
  if (!text) {
    std::cerr << "mcl-lsp: cannot read " << path << "\n";
    return 2;
  }
  workspace.setColumnUnit(mcl::ColumnUnit::Utf8Bytes);
  workspace.open(path, *text, 1);
  auto diagnostics = workspace.programDiagnostics(path);
  std::size_t errors = 0;
  for (const auto& d : diagnostics) {
    if (d.severity == mcl::Severity::Error) ++errors;
    std::cout << where(d.span) << ": " << mcl::severityName(d.severity) << ": " << d.message << " [" << d.code
              << "]\n";
  }
  auto symbols = workspace.documentSymbols(path);
  std::size_t hovers = 0, definitions = 0, references = 0, completions = 0;
  for (const auto& s : symbols) {
    if (workspace.hover(path, s.selection.start)) ++hovers;
    definitions += workspace.definition(path, s.selection.start).size();
    references += workspace.references(path, s.selection.start, false).size();
    completions += workspace.complete(path, s.range.end).items.size();
    workspace.signatureHelp(path, s.range.end);
    workspace.selectionChain(path, s.selection.start);
    workspace.prepareRename(path, s.selection.start);
  }
  auto tokens = workspace.semanticTokens(path);
  auto folds = workspace.foldingRanges(path);
  auto links = workspace.documentLinks(path);
  auto hints = workspace.inlayHints(path, {0, 0}, {~0u, 0});
  auto actions = workspace.codeActions(path, {0, 0}, {~0u, 0}, true);
  std::cout << "mcl-lsp --check: " << diagnostics.size() << " diagnostics (" << errors << " errors), "
            << symbols.size() << " symbols, " << hovers << " hovers, " << definitions << " definitions, "
            << references << " references, " << completions << " completion items, " << tokens.size()
            << " semantic tokens, " << folds.size() << " folding ranges, " << links.size() << " links, "
            << hints.size() << " inlay hints, " << actions.size() << " code actions\n";
  return errors ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  mcl::lsp::WorkspaceOptions options;
  if (argc >= 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))) {
    std::cout << kUsage;
    return 0;
  }
  if (argc >= 2 && !std::strcmp(argv[1], "--version")) {
    std::cout << "mcl-lsp 1.1.0\n";
    return 0;
  }
  if (argc >= 2 && !std::strcmp(argv[1], "--check")) {
    if (argc != 3) {
      std::cerr << "mcl-lsp: --check needs exactly one FILE\n" << kUsage;
      return 2;
    }
    mcl::lsp::Workspace workspace(options);
    return check(argv[2], workspace);
  }
  if (argc >= 2) {
    // Editors pass options such as --stdio; anything else is a mistake worth a message.
    for (int i = 1; i < argc; ++i)
      if (std::strcmp(argv[i], "--stdio") != 0) {
        std::cerr << "mcl-lsp: unknown option " << argv[i] << "\n" << kUsage;
        return 2;
      }
  }
  std::ios::sync_with_stdio(false);
  mcl::lsp::Workspace workspace(options);
  int status = mcl::lsp::runServer(std::cin, std::cout, workspace);
  std::cout.flush();
  // The reader thread may still be blocked on stdin; leave without waiting for it.
  std::_Exit(status);
}

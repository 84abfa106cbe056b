// mcl-lsp: the MCL language server on stdin/stdout, or `--check FILE` to run every feature once
// on one file from the command line and print what it found.
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

#include "mcl/engine/generator.h"
#include "mcl/engine/model_provider.h"
#include "mcl/lsp/lsp_server.h"
#include "mcl/lsp/workspace.h"
#include "mcl/project/allocator.h"
#include "mcl/project/config.h"
#include "mcl/project/finalize.h"
#include "mcl/project/render.h"
#include "mcl/project/version.h"

namespace {

const char* kUsage =
    "usage: mcl-lsp [--check FILE]\n"
    "  (no arguments)  serve the Language Server Protocol on stdin/stdout\n"
    "  --check FILE    analyse FILE, run every editor feature on it once, print the findings\n"
    "  --help          this text\n"
    "  --version       print the version\n";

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
  const mcl::Program* program = workspace.program(path);
  std::vector<mcl::Diagnostic> diagnostics = program->diagnostics;
  // Errors first, as the editor's problem list shows them.
  std::stable_sort(diagnostics.begin(), diagnostics.end(), [](const mcl::Diagnostic& a, const mcl::Diagnostic& b) {
    return static_cast<int>(a.severity) < static_cast<int>(b.severity);
  });
  mcl::project::RenderOptions render;
  render.style = mcl::project::RenderStyle::Gcc;
  std::error_code error;
  render.baseDirectory = std::filesystem::current_path(error).string();
  render.tool = "mcl-lsp";
  auto files = [program](mcl::FileId id) { return id < program->files.size() ? &program->file(id) : nullptr; };
  std::size_t errors = 0;
  for (const auto& d : diagnostics) {
    if (d.severity == mcl::Severity::Error) ++errors;
    mcl::project::renderDiagnostic(std::cout, d, files, render);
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

// mcl/preview: the generator mcl-gen runs, on the editor's current program.
mcl::lsp::PreviewOutcome preview(mcl::engine::PartCache& parts, const mcl::Program& program,
                                 const mcl::lsp::PreviewRequest& request) {
  using namespace mcl;
  lsp::PreviewOutcome outcome;
  auto firstError = [&](const std::vector<Diagnostic>& diagnostics) {
    const Diagnostic* blocker = project::generationBlocker(diagnostics);
    if (!blocker) return false;
    outcome.error = blocker->code + " " + blocker->message;
    outcome.errorWhere = blocker->where;
    return true;
  };
  // The program's findings are finalized (Workspace::analyse): the rule mcl-check and mcl-gen apply.
  if (firstError(program.diagnostics)) return outcome;
  std::vector<Diagnostic> diagnostics;
  auto source = [&parts](const std::string& path, std::string& error) {
    engine::LoadError loadError;
    auto part = parts.part(path, &loadError);
    if (!part) error = loadError.message;
    return part;
  };
  auto compiled = engine::CompiledProgram::compile(program, source, diagnostics);
  if (!compiled) {
    if (!firstError(diagnostics)) outcome.error = "the program cannot be generated";
    return outcome;
  }
  engine::GenerationRequest generation;
  generation.seed = request.seed;
  generation.ignoreUnknownAttributes = true;  // the panel may be one edit behind the file
  for (const auto& [name, value] : request.values) generation.values.push_back({name, value, {}});
  // An enum's value by name: the generator checks it and names the allowed values (MCL201).
  for (const auto& [name, valueName] : request.valueNames) generation.values.push_back({name, 0, valueName});
  generation.colors.original = request.originalColors;
  if (!request.primaryColor.empty() && !engine::parseHexColor(request.primaryColor, generation.colors.primary)) {
    outcome.error = "primaryColor must be #rrggbb, not \"" + request.primaryColor + "\"";
    return outcome;
  }
  if (!request.secondaryColor.empty() && !engine::parseHexColor(request.secondaryColor, generation.colors.secondary)) {
    outcome.error = "secondaryColor must be #rrggbb, not \"" + request.secondaryColor + "\"";
    return outcome;
  }
  engine::PreviewResult result = engine::generatePreview(*compiled, generation);
  if (firstError(result.errors)) return outcome;
  outcome.glb = std::move(result.glb);
  for (const auto& node : result.nodes) {
    if (node.isPart) {
      outcome.parts.push_back({node.node, node.name, node.rule, node.call, node.ruleRange});
    } else {
      lsp::PreviewBox box;
      for (int i = 0; i < 3; ++i) {
        box.min[i] = node.boxMin[i];
        box.max[i] = node.boxMax[i];
      }
      box.rule = node.rule.empty() ? node.name : node.rule;
      box.depth = node.depth;
      box.call = node.call;
      outcome.boxes.push_back(box);
    }
  }
  return outcome;
}

}  // namespace

int main(int argc, char** argv) {
  // Process-wide, so made here and not by the protocol code (allocator.h has the figures).
  mcl::project::keepFreedMemoryForReuse();
  mcl::engine::PartCache parts;
  mcl::project::ConfigResolver configs;
  mcl::lsp::WorkspaceOptions options;
  options.models = &parts;
  options.forgetModel = [&parts](const std::string& path) { parts.invalidate(path); };
  options.configs = &configs;
  mcl::lsp::PreviewGenerator generator = [&parts](const mcl::Program& program, const mcl::lsp::PreviewRequest& request) {
    return preview(parts, program, request);
  };
  if (argc >= 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))) {
    std::cout << kUsage;
    return 0;
  }
  if (argc >= 2 && !std::strcmp(argv[1], "--version")) {
    std::cout << "mcl-lsp " << mcl::project::kVersion << "\n";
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
  int status = mcl::lsp::runServer(std::cin, std::cout, workspace, generator);
  std::cout.flush();
  // The reader thread may still be blocked on stdin; leave without waiting for it.
  std::_Exit(status);
}

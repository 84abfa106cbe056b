#include "mcl/lsp/workspace.h"

#include <algorithm>
#include <chrono>
#include <sstream>
#include <stdexcept>

#include "mcl/lang/codes.h"
#include "mcl/project/finalize.h"
#include "workspace_internal.h"

namespace mcl::lsp {

namespace {
// A document this large gets room to type in (change() edits it in place) and its position
// index built when opened: for it, a new buffer or a first index build is milliseconds of fresh
// memory that the first keystroke would wait for. A smaller one is not worth the memory.
constexpr std::size_t kLargeDocument = 256u << 10;
constexpr std::size_t kTypingRoom = 4096;  // bytes reserved past a large document's text
}  // namespace

namespace walk {

void forEachExprIn(const ast::RuleDecl& rule, const std::function<void(const ast::Expr&)>& fn) {
  auto visit = [&](const std::unique_ptr<ast::Expr>& e) {
    if (e) ast::forEachExpr(*e, fn);
  };
  auto visitBranch = [&](const ast::Branch& branch) {
    for (const auto& arg : branch.call.args) visit(arg);
    visit(branch.quantity);
  };
  for (const auto& item : rule.items) {
    visit(item.condition);
    visitBranch(item.then);
    if (item.otherwise) visitBranch(*item.otherwise);
  }
}

void forEachExpr(const ast::Decl& decl, const std::function<void(const ast::Expr&)>& fn) {
  if (const auto* attr = ast::as<ast::AttrDecl>(decl)) {
    for (const auto& arg : attr->args)
      if (arg) ast::forEachExpr(*arg, fn);
  } else if (const auto* rule = ast::as<ast::RuleDecl>(decl)) {
    forEachExprIn(*rule, fn);
  }
}

void forEachExpr(const ast::File& tree, const std::function<void(const ast::Expr&)>& fn) {
  for (const auto& decl : tree.decls) forEachExpr(*decl, fn);
}

void forEachCall(const ast::Decl& decl, const std::function<void(const ast::Call&, const ast::RuleDecl&)>& fn) {
  const auto* rule = ast::as<ast::RuleDecl>(decl);
  if (!rule) return;
  for (const auto& item : rule->items) {
    fn(item.then.call, *rule);
    if (item.otherwise) fn(item.otherwise->call, *rule);
  }
}

void forEachCall(const ast::File& tree, const std::function<void(const ast::Call&, const ast::RuleDecl&)>& fn) {
  for (const auto& decl : tree.decls) forEachCall(*decl, fn);
}

std::vector<const ast::Decl*> declarationsAt(const ast::File& tree, std::uint32_t offset) {
  // The last declaration that begins at or before `offset`, and those before it that reach it
  // (a declaration's nodes lie between its start and the next declaration's).
  const auto& decls = tree.decls;
  auto after = std::upper_bound(decls.begin(), decls.end(), offset,
                                [](std::uint32_t at, const std::unique_ptr<ast::Decl>& d) { return at < d->range.begin; });
  std::vector<const ast::Decl*> out;
  for (auto it = after; it != decls.begin();) {
    --it;
    out.insert(out.begin(), it->get());
    if ((*it)->range.begin != offset) break;
  }
  return out;
}

}  // namespace walk

Workspace::Workspace(WorkspaceOptions options)
    : options_(std::move(options)),
      loader_(std::make_unique<project::OverlayLoader>([this](const std::string& path) -> const std::string* {
        Document* doc = find(path);
        return doc ? &doc->text : nullptr;
      })) {}

Workspace::~Workspace() = default;

void Workspace::retire(std::unique_ptr<Program> program) {
  if (!program) return;
  // Freeing a large program takes milliseconds that an editor would wait for; another thread
  // does it while this one answers. At most a few at a time, so memory stays bounded.
  constexpr std::size_t kMaxRetiring = 3;
  retiring_.erase(std::remove_if(retiring_.begin(), retiring_.end(),
                                 [](const std::future<void>& f) {
                                   return f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
                                 }),
                  retiring_.end());
  if (retiring_.size() >= kMaxRetiring) retiring_.erase(retiring_.begin());  // waits for the oldest
  retiring_.push_back(std::async(std::launch::async, [old = std::move(program)]() mutable { old.reset(); }));
}

Workspace::Document* Workspace::find(const std::string& path) const {
  auto it = documents_.find(path);
  return it == documents_.end() ? nullptr : it->second.get();
}

void Workspace::setWorkspaceFolders(std::vector<std::string> folders) {
  workspaceFolders_ = std::move(folders);
  for (auto& entry : documents_) {
    entry.second->dirty = true;
    stale_.insert(entry.first);
  }
}

void Workspace::setTextWithinLimits(Document& doc, std::string text) {
  std::size_t others = 0;
  for (const auto& entry : documents_)
    if (entry.second.get() != &doc) others += entry.second->text.size();
  if (text.size() > options_.maxDocumentBytes || others + text.size() > options_.maxOpenBytes) {
    doc.refusedBytes = text.size();
    doc.setText(std::string());
    return;
  }
  doc.refusedBytes = 0;
  doc.setText(std::move(text));
}

std::string Workspace::open(const std::string& path, std::string text, std::int64_t version) {
  if (!documents_.count(path) && documents_.size() >= options_.maxOpenDocuments)
    return "'" + path + "' is not analysed: " + std::to_string(options_.maxOpenDocuments) +
           " documents are open, the limit of the language server; close some";
  auto& slot = documents_[path];
  if (!slot) slot = std::make_unique<Document>();
  slot->path = path;
  if (text.size() >= kLargeDocument) text.reserve(text.size() + kTypingRoom);
  setTextWithinLimits(*slot, std::move(text));
  slot->version = version;
  fileChangedOnDisk(path);  // every program that read this file from disk now reads the buffer
  slot->dirty = true;
  stale_.insert(path);
  return {};
}

bool Workspace::change(const std::string& path, const std::vector<TextChange>& changes, std::int64_t version) {
  Document* doc = find(path);
  if (!doc) return false;
  for (const auto& c : changes) {
    if (!c.start || !c.end) {
      setTextWithinLimits(*doc, c.text);
      continue;
    }
    if (doc->refusedBytes) continue;  // the text it would apply to is not held
    std::uint32_t begin = doc->lines.toOffset(*c.start, unit_);
    std::uint32_t end = doc->lines.toOffset(*c.end, unit_);
    if (end < begin) std::swap(begin, end);  // a reversed range is read as the range it spans
    const std::size_t nextBytes = doc->text.size() - (end - begin) + c.text.size();
    std::size_t others = 0;
    for (const auto& entry : documents_)
      if (entry.second.get() != doc) others += entry.second->text.size();
    if (nextBytes > options_.maxDocumentBytes || others + nextBytes > options_.maxOpenBytes) {  // refused before it is built
      doc->refusedBytes = nextBytes;
      doc->setText(std::string());
      continue;
    }
    // In place: a keystroke moves the text after it, where a new buffer for the whole text would
    // be fresh memory (page faults) whenever the heap has no block of that size free.
    doc->text.replace(begin, end - begin, c.text);
    doc->lines = LineIndex(doc->text);
  }
  doc->version = version;
  fileChangedOnDisk(path);
  return true;
}

void Workspace::close(const std::string& path) {
  if (documents_.erase(path) == 0) return;
  stale_.erase(path);
  fileChangedOnDisk(path);  // includers read it from disk again
}

bool Workspace::isOpen(const std::string& path) const { return find(path) != nullptr; }

const std::string* Workspace::text(const std::string& path) const {
  Document* doc = find(path);
  return doc ? &doc->text : nullptr;
}

std::int64_t Workspace::version(const std::string& path) const {
  Document* doc = find(path);
  return doc ? doc->version : 0;
}

std::vector<std::string> Workspace::openPaths() const {
  std::vector<std::string> out;
  for (const auto& entry : documents_) out.push_back(entry.first);
  return out;
}

void Workspace::fileChangedOnDisk(const std::string& path) {
  auto endsWith = [&](const char* suffix) {
    const std::size_t n = std::char_traits<char>::length(suffix);
    return path.size() > n && path.compare(path.size() - n, n, suffix) == 0;
  };
  const bool isModel = endsWith(".dae") || endsWith(".glb") || endsWith(".gltf");
  if (isModel && options_.forgetModel) options_.forgetModel(path);
  // A .gltf reads its buffers beside it: a changed .bin changes every .gltf part of that folder.
  const std::string folder = path.substr(0, path.rfind('/') + 1);
  auto readsBuffer = [&](const std::string& model) {
    return endsWith(".bin") && model.size() > 5 && model.compare(model.size() - 5, 5, ".gltf") == 0 &&
           model.compare(0, folder.size(), folder) == 0 && model.find('/', folder.size()) == std::string::npos;
  };
  for (auto& entry : documents_) {
    Document& doc = *entry.second;
    bool bufferChanged = false;
    for (const auto& model : doc.models)
      if (readsBuffer(model)) {
        bufferChanged = true;
        if (options_.forgetModel) options_.forgetModel(model);
      }
    if (doc.path == path || doc.files.count(path) || doc.models.count(path) || bufferChanged) {
      doc.dirty = true;
      stale_.insert(doc.path);
      // Documents analysed as part of this one are stale too.
      for (const auto& file : doc.files)
        if (documents_.count(file)) stale_.insert(file);
    }
  }
}

std::vector<std::string> Workspace::takeStale() {
  std::vector<std::string> out;
  for (const auto& path : stale_)
    if (documents_.count(path)) out.push_back(path);
  stale_.clear();
  return out;
}

void Workspace::analyse(Document& doc) {
  AnalysisOptions options;
  options.models = options_.models;
  options.paths = project::pathPolicyFor(doc.path, {}, options_.configs);
  options.paths.allowedRoots.insert(options.paths.allowedRoots.end(), workspaceFolders_.begin(),
                                    workspaceFolders_.end());
  // Only the declarations an edit touched are parsed again, and only the rule bodies it touched
  // (or that depend on what it changed) are resolved again.
  std::unique_ptr<Program> earlier = std::move(doc.program);
  if (earlier) earlier->diagnostics = std::move(doc.analysisFindings);
  const bool openedLarge = !earlier && doc.text.size() >= kLargeDocument;
  doc.program = reanalyze(earlier.get(), doc.path, *loader_, options);
  retire(std::move(earlier));
  // The index behind symbolAt() is built on its first use; a patch carries an earlier built one
  // over. Built now for a large document just opened, the first keystroke's patch carries it
  // over instead of the hover after it building and sorting it anew.
  if (openedLarge) doc.program->symbolAt(0, 0);
  doc.analysisFindings = doc.program->diagnostics;
  // The step every tool runs, so that the editor shows what mcl-check reports and the preview
  // refuses what mcl-gen refuses.
  project::FinalizeOptions finalizing;
  finalizing.configs = options_.configs;
  finalizing.modelsRead = options_.models != nullptr;
  project::finalize(*doc.program, finalizing);
  // mcl-check and mcl-gen stop on a refused configuration; the editor shows it in the file.
  if (options_.configs)
    if (auto refused = project::configurationError(*options_.configs, doc.path))
      doc.program->diagnostics.insert(doc.program->diagnostics.begin(), std::move(*refused));
  doc.dirty = false;
  doc.files.clear();
  doc.models.clear();
  for (const auto& file : doc.program->files) doc.files.insert(file->path);
  for (const auto& symbol : doc.program->symbols)
    if (symbol.kind == SymbolKind::Model && !symbol.resolvedPath.empty()) {
      doc.models.insert(symbol.resolvedPath);
      // A path without an extension may name another format once such a file appears.
      const std::string& resolved = symbol.resolvedPath;
      const std::size_t dot = resolved.rfind('.');
      if (dot != std::string::npos && dot > resolved.rfind('/') && options_.models)
        for (const auto& candidate : options_.models->candidates(resolved.substr(0, dot))) doc.models.insert(candidate);
    }
}

const Program* Workspace::covering(Document& doc) {
  // An open document that includes this one analyses it in context (its start, its models).
  for (auto& entry : documents_) {
    Document& other = *entry.second;
    if (&other == &doc || !other.files.count(doc.path)) continue;
    if (other.dirty) analyse(other);
    if (other.files.count(doc.path) && other.program) return other.program.get();
  }
  if (doc.dirty || !doc.program) analyse(doc);
  return doc.program.get();
}

const Program* Workspace::program(const std::string& path) {
  Document* doc = find(path);
  return doc ? covering(*doc) : nullptr;
}

std::optional<FileId> Workspace::fileIn(const Program& program, const Document& doc) const {
  return program.findFile(doc.path);
}

std::uint32_t Workspace::offsetOf(const Document& doc, LineColumn at) const { return doc.lines.toOffset(at, unit_); }

Span Workspace::spanOf(const Program& program, const SourceLocation& where) const {
  Span span;
  if (where.file >= program.files.size()) return span;
  const SourceFile& file = program.file(where.file);
  span.path = file.path;
  span.start = file.lines.toLineColumn(where.range.begin, unit_);
  span.end = file.lines.toLineColumn(where.range.end, unit_);
  return span;
}

DiagnosticView Workspace::viewOf(const Program& program, const Diagnostic& d) const {
  DiagnosticView view;
  view.code = d.code;
  view.severity = d.severity;
  view.span = spanOf(program, d.where);
  view.message = d.message;
  for (const auto& note : d.notes) {
    if (note.where.file == kNoFile) {
      view.message += "\n" + note.message;  // a note without a place belongs to the message
      continue;
    }
    view.notes.push_back({spanOf(program, note.where), note.message});
  }
  for (const auto& fix : d.fixes) {
    FixView f;
    f.title = fix.title;
    f.safe = fix.applicability == Applicability::Safe;
    for (const auto& edit : fix.edits) f.edits.push_back({spanOf(program, edit.where), edit.newText});
    view.fixes.push_back(std::move(f));
  }
  return view;
}

std::vector<DiagnosticView> Workspace::diagnostics(const std::string& path) {
  Document* doc = find(path);
  if (!doc) return {};
  if (doc->refusedBytes) {
    DiagnosticView limit;
    limit.code = codes::InputLimit.code();
    limit.span.path = doc->path;
    limit.message = "the document has " + std::to_string(doc->refusedBytes) + " bytes, over the limit of " +
                    std::to_string(options_.maxDocumentBytes) + " bytes for one document (or " +
                    std::to_string(options_.maxOpenBytes) +
                    " for all open ones); it is not analysed, and edits apply again after it is reopened smaller";
    return {limit};
  }
  const Program* prog = covering(*doc);
  auto fid = fileIn(*prog, *doc);
  std::vector<DiagnosticView> out;
  for (const auto& d : prog->diagnostics) {
    bool here = fid ? d.where.file == *fid : false;
    // Findings without a place (no start rule in the whole program) go to the root file.
    if (d.where.file == kNoFile && fid && *fid == 0) here = true;
    if (here) out.push_back(viewOf(*prog, d));
  }
  return out;
}

std::vector<DiagnosticView> Workspace::programDiagnostics(const std::string& path) {
  Document* doc = find(path);
  if (!doc) return {};
  const Program* prog = covering(*doc);
  std::vector<DiagnosticView> out;
  for (const auto& d : prog->diagnostics) out.push_back(viewOf(*prog, d));
  std::stable_sort(out.begin(), out.end(), [](const DiagnosticView& a, const DiagnosticView& b) {
    return static_cast<int>(a.severity) < static_cast<int>(b.severity);
  });
  return out;
}

}  // namespace mcl::lsp

#include "mcl/checker/check.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <functional>
#include <set>
#include <thread>
#include <tuple>

#include "mcl/lang/analysis.h"
#include "mcl/project/finalize.h"
#include "mcl/project/overlay_loader.h"

namespace mcl::checker {
namespace {

// What one root file's analysis left, with file ids local to its program.
struct RootResult {
  std::string root;
  bool readable = true;
  std::string failure;  // an internal error while checking this file
  std::vector<std::unique_ptr<SourceFile>> files;
  std::vector<std::string> paths;  // local FileId → path, kept when `files` are handed on
  std::vector<Diagnostic> diagnostics;
};

RootResult checkRoot(const std::string& root, const CheckOptions& options, const Overlay& overlay,
                     unsigned modelThreads) {
  RootResult result;
  result.root = root;
  project::OverlayLoader loader([&overlay](const std::string& path) {
    auto hit = overlay.find(path);
    return hit == overlay.end() ? nullptr : &hit->second;
  });
  if (!loader.read(root)) {
    result.readable = false;
    return result;
  }
  AnalysisOptions analysisOptions;
  analysisOptions.models = options.models;
  analysisOptions.modelThreads = modelThreads;
  analysisOptions.paths = project::pathPolicyFor(root, options.paths, options.configs);
  std::unique_ptr<Program> program = analyze(root, loader, analysisOptions);
  project::FinalizeOptions finalizing;
  finalizing.configs = options.configs;
  finalizing.select = options.select;
  finalizing.ignore = options.ignore;
  finalizing.modelsRead = options.models != nullptr;
  project::finalize(*program, finalizing);
  result.diagnostics = std::move(program->diagnostics);
  result.files = std::move(program->files);
  for (const auto& f : result.files) result.paths.push_back(f ? f->path : std::string());
  return result;
}

void remap(SourceLocation& where, const std::vector<FileId>& globalIds) {
  if (where.file < globalIds.size()) where.file = globalIds[where.file];
}

}  // namespace

std::size_t Report::count(Severity severity) const {
  return static_cast<std::size_t>(std::count_if(diagnostics.begin(), diagnostics.end(),
                                                [&](const Diagnostic& d) { return d.severity == severity; }));
}

const SourceFile* Report::findFile(const std::string& path) const {
  for (const auto& f : files)
    if (f->path == path) return f.get();
  return nullptr;
}

std::size_t Report::errorsIn(const std::string& path) const {
  std::size_t n = 0;
  for (const auto& d : diagnostics)
    if (d.severity == Severity::Error && d.where.file < files.size() && files[d.where.file]->path == path) ++n;
  return n;
}

Report check(const std::vector<std::string>& roots, const CheckOptions& options, const Overlay& overlay) {
  std::vector<RootResult> results(roots.size());
  unsigned jobs = options.jobs ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  // Cores the roots leave free read the parts of a root in parallel (one big program: all of them).
  const unsigned modelThreads = std::max(1u, jobs / static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(jobs, roots.size()))));
  jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, roots.size()));
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < roots.size();) {
      try {
        results[i] = checkRoot(roots[i], options, overlay, modelThreads);
      } catch (const std::exception& e) {  // one broken file must not take the others down
        results[i] = RootResult{};
        results[i].root = roots[i];
        results[i].failure = e.what();
      }
    }
  };
  if (jobs <= 1) {
    worker();  // no thread start-up for the common single-file case
  } else {
    std::vector<std::thread> threads;
    for (unsigned t = 0; t < jobs; ++t) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
  }

  // A root that another root includes (and that does not include it back) is a library file:
  // its findings come through the includer, where its names are used.
  std::set<std::string> rootSet(roots.begin(), roots.end());
  std::map<std::string, std::set<std::string>> includedBy;  // root → roots whose program holds it
  for (const RootResult& r : results)
    for (std::size_t f = 1; f < r.files.size(); ++f)
      if (r.files[f] && rootSet.count(r.files[f]->path)) includedBy[r.files[f]->path].insert(r.root);
  auto holds = [](const RootResult& r, const std::string& path) {
    return std::find(r.paths.begin(), r.paths.end(), path) != r.paths.end();
  };
  auto isLibrary = [&](const RootResult& r) {
    auto it = includedBy.find(r.root);
    if (it == includedBy.end()) return false;
    for (const std::string& includer : it->second)
      if (!holds(r, includer)) return true;
    return false;
  };

  Report report;
  report.checkedFiles = roots.size();
  std::map<std::string, const SourceFile*> filesByPath;
  for (const RootResult& r : results) {
    if (!r.readable || !r.failure.empty()) {
      report.ioErrors.push_back("'" + r.root + "': " + (r.failure.empty() ? "cannot be read" : "internal error: " + r.failure));
      continue;
    }
    if (isLibrary(r)) continue;
    for (const auto& f : r.files)
      if (f) filesByPath.emplace(f->path, f.get());
  }
  // Global ids in path order, so the output does not depend on which thread finished first.
  std::map<std::string, FileId> globalId;
  for (const auto& [path, file] : filesByPath) {
    FileId id = static_cast<FileId>(report.files.size());
    globalId[path] = id;
    report.files.push_back(std::make_shared<const SourceFile>(id, file->path, file->text));
  }

  std::set<std::tuple<FileId, std::uint32_t, std::uint32_t, std::string, std::string>> seen;
  for (RootResult& r : results) {
    if (!r.readable || !r.failure.empty() || isLibrary(r)) continue;
    std::vector<FileId> ids;
    for (const std::string& path : r.paths) ids.push_back(path.empty() ? kNoFile : globalId[path]);
    for (Diagnostic& d : r.diagnostics) {
      remap(d.where, ids);
      for (auto& note : d.notes) remap(note.where, ids);
      for (auto& fix : d.fixes)
        for (auto& edit : fix.edits) remap(edit.where, ids);
      if (!seen.emplace(d.where.file, d.where.range.begin, d.where.range.end, d.code, d.message).second) continue;
      report.diagnostics.push_back(std::move(d));
    }
  }
  sortDiagnostics(report.diagnostics);
  std::sort(report.ioErrors.begin(), report.ioErrors.end());
  return report;
}

FixOutcome fixFiles(const std::vector<std::string>& roots, const CheckOptions& options, FixPolicy policy,
                    int maxRounds) {
  FixOutcome outcome;
  Overlay overlay;
  std::set<std::string> frozen;  // files whose fixes added errors: left as they were
  Report report = check(roots, options, overlay);
  for (int round = 0; round < maxRounds; ++round) {
    std::vector<ChosenFix> chosen = chooseFixes(report.diagnostics, policy);
    chosen.erase(std::remove_if(chosen.begin(), chosen.end(),
                                [&](const ChosenFix& c) {
                                  for (const TextEdit& e : c.fix->edits)
                                    if (e.where.file >= report.files.size() ||
                                        frozen.count(report.files[e.where.file]->path))
                                      return true;
                                  return false;
                                }),
                 chosen.end());
    if (chosen.empty()) break;
    Overlay before;  // this round's starting text of each file it changes
    for (const auto& file : report.files) {
      std::vector<TextEdit> edits = editsForFile(chosen, file->id);
      if (edits.empty()) continue;
      EditResult edited = applyEdits(file->text, edits);
      if (edited.text == file->text) continue;
      before[file->path] = file->text;
      if (!outcome.original.count(file->path)) outcome.original[file->path] = file->text;
      overlay[file->path] = std::move(edited.text);
    }
    if (before.empty()) break;
    Report next = check(roots, options, overlay);
    std::set<std::string> undone;
    for (const auto& [path, text] : before) {
      if (next.errorsIn(path) > report.errorsIn(path)) {
        overlay[path] = text;
        frozen.insert(path);
        outcome.reverted.push_back(path);
        undone.insert(path);
      }
    }
    for (const ChosenFix& c : chosen) {
      bool kept = std::none_of(c.fix->edits.begin(), c.fix->edits.end(), [&](const TextEdit& e) {
        return undone.count(report.files[e.where.file]->path) > 0;
      });
      if (kept) ++outcome.fixesApplied;
    }
    report = undone.empty() ? std::move(next) : check(roots, options, overlay);
  }
  for (auto it = outcome.original.begin(); it != outcome.original.end();) {
    auto fixed = overlay.find(it->first);
    if (fixed == overlay.end() || fixed->second == it->second) {
      it = outcome.original.erase(it);
    } else {
      outcome.fixed[it->first] = fixed->second;
      ++it;
    }
  }
  outcome.report = std::move(report);
  return outcome;
}


}  // namespace mcl::checker

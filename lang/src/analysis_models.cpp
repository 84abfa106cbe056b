// Part metadata from a ModelProvider, read while resolving: model files (MCL010, MCL011), anchors
// (MCL012) and shape keys (MCL105). The gap check that reads it afterwards is the models pass
// (passes/models.cpp). Without a provider they are skipped.
#include <algorithm>
#include <cctype>
#include <atomic>
#include <system_error>
#include <thread>
#include <unordered_set>

#include "analysis_internal.h"

namespace mcl::detail {

namespace {


std::string baseName(const std::string& path) { return path.substr(path.rfind('/') + 1); }

std::vector<std::string> extensionsOf(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  for (const auto& p : paths) out.push_back(p.substr(p.rfind('.')));
  return out;
}

// "a, b or c".
std::string joinAlternatives(const std::vector<std::string>& words) {
  std::string text;
  for (std::size_t i = 0; i < words.size(); ++i) text += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  return text;
}

// The part format a file name stands for, in messages (the engine reads by the same rule).
const char* partFormatOf(const std::string& path) {
  auto endsWith = [&](const char* suffix) {
    const std::string s(suffix);
    if (path.size() < s.size()) return false;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (std::tolower(static_cast<unsigned char>(path[path.size() - s.size() + i])) != s[i]) return false;
    return true;
  };
  return endsWith(".glb") || endsWith(".gltf") ? "glTF" : "COLLADA";
}

}  // namespace

std::string joinQuoted(const std::vector<std::string>& names, std::size_t limit) {
  std::string text;
  for (std::size_t i = 0; i < names.size() && i < limit; ++i) text += (i ? ", '" : "'") + names[i] + "'";
  if (names.size() > limit) text += ", … (" + std::to_string(names.size() - limit) + " more)";
  return text;
}

bool Analyzer::allModelsLoaded() const { return facts_.allModelsLoaded; }

void Analyzer::describeModels() {
  std::vector<Symbol*> models;
  for (auto& s : program_.symbols) {
    if (s.kind != SymbolKind::Model) continue;
    if (!options_.models || s.resolvedPath.empty()) {
      facts_.allModelsLoaded = false;
      continue;
    }
    models.push_back(&s);
  }
  // Each symbol is written by exactly one thread; the provider shares parts read twice.
  std::atomic<std::size_t> next{0};
  auto describeNext = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < models.size();)
      models[i]->info = options_.models->describe(models[i]->resolvedPath);
  };
  // The calling thread is one of them; 0 threads asked for means it alone. A thread of its own
  // costs a heap of its own, whose every new page is a page fault; on a virtual machine the
  // checks of the 31 bundled vehicle parts (3.5 MB) took less time on one thread than on two.
  std::size_t helpers = std::max<std::size_t>(1, std::min<std::size_t>(options_.modelThreads, models.size())) - 1;
  if (helpers) {
    std::uint64_t bytes = 0;
    for (const Symbol* s : models) bytes += std::min(options_.models->bytesToRead(s->resolvedPath), kBytesWorthAThread);
    if (bytes < kBytesWorthAThread) helpers = 0;
  }
  std::vector<std::thread> threads;
  try {
    for (std::size_t t = 0; t < helpers; ++t) threads.emplace_back(describeNext);
  } catch (const std::system_error&) {
    // No thread to be had: the calling thread reads the rest.
  }
  describeNext();
  for (auto& t : threads) t.join();
  for (const Symbol* s : models)
    if (!s->info || s->info->status != ModelInfo::Status::Ok) facts_.allModelsLoaded = false;
}

void Analyzer::reportModelLoadErrors() {
  for (const auto& s : program_.symbols) {
    if (s.kind != SymbolKind::Model || !s.decl) continue;
    const auto& decl = static_cast<const ast::ModelDecl&>(*s.decl);
    const FileId file = s.definition.file;
    if (decl.path.empty()) {
      report(codes::ModelFileNotFound, file, decl.pathRange, "model '" + s.name + "' has an empty path");
      continue;
    }
    if (!options_.models || s.resolvedPath.empty()) continue;  // empty: refused (MCL019)
    // The path as written, with the extension of the file it named, so that the author
    // recognises it; an extensionless path that found nothing lists every file it tried.
    std::string written = decl.path;
    const bool extensionless = baseName(written).find('.') == std::string::npos;
    if (extensionless) written += s.resolvedPath.substr(s.resolvedPath.rfind('.'));
    if (!s.info || s.info->status == ModelInfo::Status::NotFound) {
      if (extensionless && options_.models->candidates("").size() > 1) {
        const std::string base = s.resolvedPath.substr(0, s.resolvedPath.rfind('.'));
        std::vector<std::string> tried = options_.models->candidates(base);
        auto& d = report(codes::ModelFileNotFound, file, decl.pathRange,
                         "model file '" + decl.path + "' of model '" + s.name + "' not found (no " +
                             joinAlternatives(extensionsOf(tried)) + " file of that name)");
        note(d, file, decl.pathRange, "looked for " + joinQuoted(tried));
      } else {
        auto& d = report(codes::ModelFileNotFound, file, decl.pathRange,
                         "model file '" + written + "' of model '" + s.name + "' not found");
        note(d, file, decl.pathRange, "looked for '" + s.resolvedPath + "'");
      }
    } else if (s.info->status == ModelInfo::Status::Refused) {
      auto& d = report(codes::PathOutsideWorkspace, file, decl.pathRange,
                       "model file '" + written + "' of model '" + s.name + "' names a file it may not read: " + s.info->error);
      note(d, file, decl.pathRange, (s.info->path.empty() ? s.resolvedPath : s.info->path) + ": " + s.info->error);
    } else if (s.info->status == ModelInfo::Status::Unreadable) {
      const std::string partFile = s.info->path.empty() ? s.resolvedPath : s.info->path;
      std::string where = baseName(partFile);
      if (s.info->errorLine) {
        where += ":" + std::to_string(s.info->errorLine);
        if (s.info->errorColumn) where += ":" + std::to_string(s.info->errorColumn);
      }
      auto& d = report(codes::ModelFileUnreadable, file, decl.pathRange,
                       "model file '" + written + "' cannot be read as " + partFormatOf(partFile) + ": " + s.info->error +
                           " (at " + where + ")");
      std::string location = partFile;
      if (s.info->errorLine) location += ":" + std::to_string(s.info->errorLine);
      if (s.info->errorColumn) location += ":" + std::to_string(s.info->errorColumn);
      note(d, file, decl.pathRange, location + ": " + s.info->error);
    }
  }
}

void Analyzer::checkAnchor(ast::Expr& arg, const Scope& scope, SymbolId model) {
  const Symbol& s = program_.symbols[model];
  if (!s.info || s.info->status != ModelInfo::Status::Ok) return;
  // No name at all is a syntax error (`Hood.` while typing), reported by the parser already.
  if (arg.member.empty() || s.info->findAnchor(arg.member)) return;
  std::vector<std::string> names;
  for (const auto& a : s.info->anchors) names.push_back(a.name);
  std::string message = "model '" + s.name + "' has no anchor '" + arg.member + "'";
  if (names.empty()) message += " (it has no anchors)";
  auto& d = report(codes::UnknownAnchor, scope.file, arg.memberRange(), message);
  suggest(d, arg.member, names, scope.file, arg.memberRange());
  if (!names.empty()) d.message += " (its anchors: " + joinQuoted(names) + ")";
}

void Analyzer::checkShapeKeyKnown(const ast::Expr& arg, const Scope& scope) {
  // Only when every part is known: a key of a part that failed to load is not "found in no model".
  if (!options_.models || !facts_.allModelsLoaded) return;
  if (facts_.knownShapeKeys.count(arg.name)) return;
  auto& d = report(codes::UnknownShapeKey, scope.file, arg.nameRange(),
                   "shape key '" + arg.name + "' is found in no model");
  std::vector<std::string> keys(facts_.knownShapeKeys.begin(), facts_.knownShapeKeys.end());
  std::sort(keys.begin(), keys.end());
  suggest(d, arg.name, keys, scope.file, arg.nameRange());
}


}  // namespace mcl::detail

// analyze(): loads the root file and its includes, then runs the stages of analysis_internal.h.
#include "mcl/lang/analysis.h"

#include <algorithm>
#include <cctype>

#include "analysis_internal.h"
#include "passes/pass.h"
#include "mcl/lang/parser.h"

namespace mcl {
namespace detail {

namespace {
std::string fileName(const std::string& path) { return path.substr(path.rfind('/') + 1); }
}  // namespace

// Sorts `items` by `key` (32 bits), stably: a comparison sort below a few thousand items, above
// that two counting passes of 16 bits, linear in the items. The language server builds the
// position index of a 20 000-rule program (some 150 000 names) after every edit it is asked about.
template <class T, class Key>
void sortByOffset(std::vector<T>& items, Key key) {
  if (items.size() < 4096) {
    std::stable_sort(items.begin(), items.end(), [&](const T& a, const T& b) { return key(a) < key(b); });
    return;
  }
  std::vector<T> sorted(items.size());
  std::vector<std::uint32_t> next(65537);
  for (int shift = 0; shift < 32; shift += 16) {
    std::fill(next.begin(), next.end(), 0);
    for (const T& item : items) ++next[((key(item) >> shift) & 0xFFFFu) + 1];
    for (std::size_t d = 1; d < next.size(); ++d) next[d] += next[d - 1];
    for (T& item : items) sorted[next[(key(item) >> shift) & 0xFFFFu]++] = std::move(item);
    items.swap(sorted);
  }
}

const char* typeName(Type type) {
  static const char* const names[] = {"number", "bool", "error", "enum value"};  // by Type
  return names[static_cast<std::size_t>(type)];
}

Diagnostic& Analyzer::report(Code code, FileId file, TextRange range, std::string message) {
  if (!resolverPass().codes.has(code)) countUndeclared(resolverPass(), code);
  program_.diagnostics.push_back(makeDiagnostic(code, {file, range}, std::move(message)));
  return program_.diagnostics.back();
}

void Analyzer::note(Diagnostic& d, FileId file, TextRange range, std::string message) {
  d.notes.push_back({{file, range}, std::move(message)});
}

void Analyzer::suggest(Diagnostic& d, const std::string& name, const std::vector<std::string>& candidates,
                       FileId file, TextRange range) {
  if (suggestionsMade_ >= suggestionLimit()) return;
  ++suggestionsMade_;
  auto nearest = nearestNames(name, candidates);
  if (nearest.empty()) return;
  d.message += "; did you mean ";
  for (std::size_t i = 0; i < nearest.size(); ++i) {
    if (i) d.message += i + 1 == nearest.size() ? " or " : ", ";
    d.message += "'" + nearest[i] + "'";
  }
  d.message += "?";
  // One close candidate is what the author evidently meant; several need a human to choose.
  const Applicability applicability = nearest.size() == 1 ? Applicability::Safe : Applicability::Unsafe;
  for (const auto& candidate : nearest)
    d.fixes.push_back({"replace with '" + candidate + "'", applicability, {{{file, range}, candidate}}});
}

std::string Analyzer::textOf(FileId file, TextRange range) const {
  const std::string& text = program_.file(file).text;
  if (range.begin >= text.size() || range.end <= range.begin) return {};
  return text.substr(range.begin, std::min<std::size_t>(range.end, text.size()) - range.begin);
}

const std::vector<std::string>& Analyzer::namesOfKind(SymbolKind kind) {
  const int k = static_cast<int>(kind);
  if (!namesByKind_[k]) {
    // In table order, unsorted: "did you mean" ranks its candidates itself (nearestNames), and a
    // sort of 20 000 names costs a keystroke milliseconds.
    auto names = std::make_shared<std::vector<std::string>>();
    names->reserve(program_.symbolsByName[k].size());
    for (const Symbol& s : program_.symbols)
      if (s.kind == kind) names->push_back(s.name);
    namesByKind_[k] = std::move(names);
  }
  return *namesByKind_[k];
}

FileId Analyzer::loadFile(const std::string& path, std::string text) {
  const FileId id = static_cast<FileId>(program_.files.size());
  programBytes_ += text.size();
  program_.files.push_back(std::make_unique<SourceFile>(id, path, std::move(text)));
  fileByPath_.emplace(path, id);
  ParseOptions parseOptions;
  parseOptions.maxSyntaxErrors = options_.maxSyntaxErrorsPerFile;
  const SourceFile& source = *program_.files.back();
  ParseResult parsed = earlier_ ? parseReusing(id, source, parseOptions) : parse(id, source.text, parseOptions);
  parsed.tree.file = id;
  if (memo_) {
    if (memo_->chunks.size() <= id) memo_->chunks.resize(id + 1);
    memo_->chunks[id] = std::move(parsed.chunks);
  }
  program_.trees.push_back(std::move(parsed.tree));
  facts_.syntaxErrors.emplace_back();
  for (auto& d : parsed.diagnostics) {
    // An error with a fix (a missing comma or semicolon) was repaired exactly in the tree; only
    // the others may have cost text.
    if (hasCode(d, codes::SyntaxError) && d.fixes.empty()) facts_.syntaxErrors.back().push_back(d.where.range);
    program_.diagnostics.push_back(std::move(d));
  }
  std::sort(facts_.syntaxErrors.back().begin(), facts_.syntaxErrors.back().end(),
            [](const TextRange& a, const TextRange& b) { return a.begin < b.begin; });
  return id;
}

bool Facts::overlapsSyntaxError(FileId file, TextRange range) const {
  if (file >= syntaxErrors.size() || syntaxErrors[file].empty()) return false;
  const auto& errors = syntaxErrors[file];
  // The first error that ends at or after the range's start; it overlaps when it begins before
  // the range's end (an empty error range at the very end counts).
  auto it = std::lower_bound(errors.begin(), errors.end(), range.begin,
                             [](const TextRange& e, std::uint32_t offset) { return e.begin < offset; });
  if (it != errors.begin() && std::prev(it)->end > range.begin) return true;
  return it != errors.end() && it->begin <= range.end;
}

void Analyzer::collectBrokenDeclarations() {
  for (FileId file = 0; file < program_.trees.size(); ++file) {
    if (facts_.syntaxErrors[file].empty()) continue;
    const std::string& text = program_.file(file).text;
    for (const auto& decl : program_.trees[file].decls)
      if (facts_.overlapsSyntaxError(file, decl->range) && decl->range.end <= text.size())
        facts_.brokenDeclarations.push_back(std::string_view(text).substr(decl->range.begin, decl->range.size()));
  }
}

bool Facts::mentionedInBrokenText(const std::string& name) const {
  auto isWordChar = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (std::string_view text : brokenDeclarations) {
    for (std::size_t at = text.find(name); at != std::string_view::npos; at = text.find(name, at + 1)) {
      const bool startsWord = at == 0 || !isWordChar(text[at - 1]);
      const bool endsWord = at + name.size() >= text.size() || !isWordChar(text[at + name.size()]);
      if (startsWord && endsWord) return true;
    }
  }
  return false;
}

// Depth first, so that files are numbered in the order a reader meets them. `chain` holds the
// files being included right now, `via` the include declaration that led to each of them.
void Analyzer::followIncludes(FileId file, std::vector<FileId>& chain, std::vector<const ast::IncludeDecl*>& via) {
  chain.push_back(file);
  // Index loop: loading an include appends to program_.trees; declarations stay put (unique_ptr).
  for (std::size_t i = 0; i < program_.trees[file].decls.size(); ++i) {
    const auto* include = ast::as<ast::IncludeDecl>(*program_.trees[file].decls[i]);
    if (!include) continue;
    const std::string path = resolveRelative(program_.file(file).path, include->path);
    auto known = fileByPath_.find(path);
    if (known != fileByPath_.end()) {
      auto onChain = std::find(chain.begin(), chain.end(), known->second);
      if (onChain == chain.end()) continue;  // reached before by another way: its declarations joined once
      auto& d = report(codes::IncludeProblem, file, include->pathRange,
                       "include cycle: '" + include->path + "' is already being included");
      for (std::size_t k = static_cast<std::size_t>(onChain - chain.begin()) + 1; k < chain.size(); ++k)
        note(d, chain[k - 1], via[k - 1]->pathRange,
             "'" + fileName(program_.file(chain[k - 1]).path) + "' includes '" + via[k - 1]->path + "' here");
      continue;
    }
    if (include->path.empty()) {
      report(codes::IncludeProblem, file, include->pathRange, "include path is empty");
      continue;
    }
    if (refusePath(file, include->pathRange, "include", include->path, path)) continue;
    std::optional<std::string> text = loader_.read(path);
    if (text && refuseText(file, include->pathRange, path, text->size())) continue;
    if (!text) {
      auto& d = report(codes::IncludeProblem, file, include->pathRange,
                       "include file '" + include->path + "' not found");
      note(d, file, include->pathRange, "looked for '" + path + "'");
      for (std::size_t k = 1; k < chain.size(); ++k)
        note(d, chain[k - 1], via[k - 1]->pathRange, "'" + fileName(program_.file(chain[k]).path) + "' is included from here");
      continue;
    }
    const FileId included = loadFile(path, std::move(*text));
    via.push_back(include);
    followIncludes(included, chain, via);
    via.pop_back();
  }
  chain.pop_back();
}

void Analyzer::run(const std::string& rootPath, Program* earlier, bool keepMemo) {
  earlier_ = earlier && earlier->memo ? earlier : nullptr;
  if (keepMemo) {
    program_.memo = std::make_shared<AnalysisMemo>();
    memo_ = program_.memo.get();
  }
  const std::string path = normalizePath(rootPath);
  paths_ = std::make_unique<PathConfinement>(options_.paths, path);
  std::optional<std::string> text = loader_.read(path);
  const std::size_t rootBytes = text ? text->size() : 0;
  const bool tooLarge = rootBytes > options_.maxFileBytes;
  const FileId root = loadFile(path, text && !tooLarge ? std::move(*text) : std::string());
  if (!text || tooLarge) {
    if (tooLarge) refuseText(root, {0, 0}, path, rootBytes);
    else report(codes::IncludeProblem, root, {0, 0}, "cannot read '" + rootPath + "'");
    // An empty program with the built-ins, so that every per-symbol table has its size; "no
    // start" and the like would only be noise.
    declareBuiltins();
    program_.callsOf.assign(program_.symbols.size(), {});
    program_.reachable.assign(program_.symbols.size(), false);
    finish();
    return;
  }
  if (earlier_ && memo_ && tryPatch()) return;
  forgetStaleResolutions();
  std::vector<FileId> chain;
  std::vector<const ast::IncludeDecl*> via;
  followIncludes(root, chain, via);
  collectBrokenDeclarations();

  declareBuiltins();
  declareAll();
  describeModels();
  declareShapeKeyAttributes();
  // The symbol table is complete now: name lists cached before this point are stale.
  for (auto& names : namesByKind_) names.reset();
  resolveStart();
  if (memo_) {
    memo_->startIsValid = facts_.startIsValid;
    memo_->allModelsLoaded = facts_.allModelsLoaded;
    memo_->unknownRange = unknownRange_;
    memo_->models = options_.models;
    reuseFacts_ = earlier_ && sameDependencies();
  }
  computeParameterValues();  // read by the interval checks of the bodies resolved next
  resolveRules();
  reportModelLoadErrors();
  runPasses(std::vector<bool>(checkPasses().size(), true));
  finish();
  if (memo_) {
    for (int k = 0; k < 3; ++k) memo_->namesByKind[k] = namesByKind_[k];
    memo_->suggestions = suggestionsMade_;
    memo_->maxDiagnosticsPerFile = options_.maxDiagnosticsPerFile;
    memo_->paths = options_.paths;
    memo_->patchable = patchable();
    if (memo_->patchable) keepGraphFacts();
  }
}

void Analyzer::runPasses(const std::vector<bool>& run) {
  const auto& passes = checkPasses();
  if (passesRead(run, kCallGraph | kRenders)) facts_.indexGraph(program_.symbols.size());
  for (std::size_t i = 0; i < passes.size(); ++i) {
    if (!run[i]) continue;
    PassContext context(program_, facts_, options_, passes[i]);
    passes[i].run(context);
    if (memo_) memo_->passesRun.push_back(passes[i].name);
  }
}

bool Analyzer::passesRead(const std::vector<bool>& run, unsigned facts) {
  const auto& passes = checkPasses();
  for (std::size_t i = 0; i < passes.size(); ++i)
    if (run[i] && (passes[i].reads & facts)) return true;
  return false;
}

void Analyzer::finish() {
  // Uses in source order, whatever order the stages met them in.
  // Mostly they are in order already (rule bodies are resolved in source order): check first.
  auto inOrder = [](const SourceLocation& a, const SourceLocation& b) {
    return a.file != b.file ? a.file < b.file : a.range.begin < b.range.begin;
  };
  for (auto& symbol : program_.symbols)
    if (!std::is_sorted(symbol.uses.begin(), symbol.uses.end(), inOrder))
      std::sort(symbol.uses.begin(), symbol.uses.end(), inOrder);

  program_.anchorRefs.reserve(facts_.anchorUses.size());
  for (auto& use : facts_.anchorUses) program_.anchorRefs.push_back({use.range, use.model, use.anchor, use.file});

  // Cap per file after sorting, so that the findings kept are the first ones in the text.
  sortDiagnostics(program_.diagnostics);
  capFindings();
}

void Analyzer::capFindings() {
  std::vector<Diagnostic> kept;
  kept.reserve(program_.diagnostics.size());
  std::vector<std::size_t> perFile(program_.files.size(), 0);
  std::vector<std::size_t> dropped(program_.files.size(), 0);
  std::vector<std::size_t> lastKept(program_.files.size(), SIZE_MAX);
  for (auto& d : program_.diagnostics) {
    const FileId file = d.where.file < program_.files.size() ? d.where.file : 0;
    if (perFile[file] >= options_.maxDiagnosticsPerFile) {
      ++dropped[file];
      if (memo_) memo_->droppedFindings.push_back(std::move(d));
      continue;
    }
    ++perFile[file];
    lastKept[file] = kept.size();
    kept.push_back(std::move(d));
  }
  for (FileId file = 0; file < program_.files.size(); ++file)
    if (dropped[file] && lastKept[file] != SIZE_MAX) {
      note(kept[lastKept[file]], file, kept[lastKept[file]].where.range,
           std::to_string(dropped[file]) + " more findings in this file were not reported");
      if (memo_) memo_->cappedAt.push_back(lastKept[file]);
    }
  program_.diagnostics = std::move(kept);
}

void Analyzer::restoreDroppedFindings(Program& earlier) {
  AnalysisMemo& memo = *earlier.memo;
  for (std::size_t at : memo.cappedAt)
    if (at < earlier.diagnostics.size() && !earlier.diagnostics[at].notes.empty()) earlier.diagnostics[at].notes.pop_back();
  for (auto& d : memo.droppedFindings) earlier.diagnostics.push_back(std::move(d));
  memo.droppedFindings.clear();
  memo.cappedAt.clear();
}

}  // namespace detail

std::optional<FileId> Program::findFile(const std::string& path) const {
  const std::string normal = normalizePath(path);
  for (const auto& file : files)
    if (file->path == normal) return file->id;
  return std::nullopt;
}

SymbolId Program::lookup(SymbolKind kind, const std::string& name) const {
  const auto& names = symbolsByName[static_cast<int>(kind)];
  auto it = names.find(name);
  return it == names.end() ? kNoSymbol : it->second;
}

const Program::PositionIndex& Program::positions() const {
  std::call_once(positionsBuilt_, [&] {
    positions_.names.assign(files.size(), {});
    std::vector<std::size_t> perFile(files.size(), 0);
    for (const Symbol& symbol : symbols) {
      if (symbol.definition.file < files.size()) ++perFile[symbol.definition.file];
      for (const auto& use : symbol.uses)
        if (use.file < files.size()) ++perFile[use.file];
    }
    for (std::size_t f = 0; f < files.size(); ++f) positions_.names[f].reserve(perFile[f]);
    for (SymbolId id = 0; id < symbols.size(); ++id) {
      const Symbol& symbol = symbols[id];
      if (symbol.definition.file < files.size())
        positions_.names[symbol.definition.file].push_back({symbol.definition.range, id, true});
      for (const auto& use : symbol.uses)
        if (use.file < files.size()) positions_.names[use.file].push_back({use.range, id, false});
    }
    for (auto& names : positions_.names) detail::sortByOffset(names, [](const NameRef& ref) { return ref.range.begin; });
    positions_.anchors.assign(files.size(), {});
    for (const auto& ref : anchorRefs)
      if (ref.file < files.size()) positions_.anchors[ref.file].push_back(&ref);
    for (auto& anchors : positions_.anchors)
      detail::sortByOffset(anchors, [](const AnchorRef* ref) { return ref->range.begin; });
    positionsReady_ = true;
  });
  return positions_;
}

void Program::takePositionsOver(Program& earlier, const std::vector<TextRange>& replaced, std::uint32_t movedFrom,
                                std::int64_t delta, const std::vector<SymbolId>& redefined,
                                const std::vector<std::pair<SymbolId, SymbolId>>& renumbered,
                                const std::vector<std::pair<SymbolId, SourceLocation>>& uses) {
  if (!earlier.positionsReady_ || files.size() != 1 || earlier.positions_.names.size() != 1) return;
  // The replaced names, in the order positions() gives them: by offset, then by symbol, the
  // definition before the uses.
  std::vector<NameRef> fresh;
  fresh.reserve(uses.size() + redefined.size());
  for (const SymbolId declared : redefined)
    if (declared < symbols.size() && symbols[declared].definition.file == 0)
      fresh.push_back({symbols[declared].definition.range, declared, true});
  for (const auto& use : uses)
    if (use.second.file == 0) fresh.push_back({use.second.range, use.first, false});
  std::stable_sort(fresh.begin(), fresh.end(), [](const NameRef& a, const NameRef& b) {
    if (a.range.begin != b.range.begin) return a.range.begin < b.range.begin;
    if (a.symbol != b.symbol) return a.symbol < b.symbol;
    return a.isDefinition && !b.isDefinition;
  });
  // The earlier names but the replaced ones, moved, merged with the fresh ones: no two begin at
  // the same offset, since names do not overlap. In the earlier index's own buffer, which that
  // program gives up: a fresh one would touch new memory on every edit.
  std::vector<NameRef> names = std::move(earlier.positions_.names[0]);
  earlier.positions_.names.clear();
  earlier.positionsReady_ = false;
  std::size_t kept = 0, range = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    NameRef ref = names[i];
    if (!renumbered.empty()) {
      auto to = std::find_if(renumbered.begin(), renumbered.end(), [&](const auto& r) { return r.first == ref.symbol; });
      if (to != renumbered.end() && (ref.symbol = to->second) == kNoSymbol) continue;
    }
    while (range < replaced.size() && replaced[range].end <= ref.range.begin) ++range;
    // Other definitions (of the bodies resolved again) stay.
    const bool replacedName = !ref.isDefinition || std::binary_search(redefined.begin(), redefined.end(), ref.symbol);
    if (range < replaced.size() && ref.range.begin >= replaced[range].begin && replacedName) continue;
    if (ref.range.begin >= movedFrom) {
      ref.range.begin = static_cast<std::uint32_t>(ref.range.begin + delta);
      ref.range.end = static_cast<std::uint32_t>(ref.range.end + delta);
    }
    names[kept++] = ref;
  }
  names.resize(kept);
  names.insert(names.end(), fresh.begin(), fresh.end());
  // Stable: of two names at one offset (there are none) the earlier one would come first.
  std::inplace_merge(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(kept), names.end(),
                     [](const NameRef& a, const NameRef& b) { return a.range.begin < b.range.begin; });

  std::call_once(positionsBuilt_, [&] {
    positions_.names.clear();
    positions_.names.push_back(std::move(names));  // assign(1, …) would copy it
    // Anchors point into anchorRefs, which the patch rebuilt; there are few of them.
    positions_.anchors.assign(1, {});
    for (const auto& ref : anchorRefs)
      if (ref.file == 0) positions_.anchors[0].push_back(&ref);
    detail::sortByOffset(positions_.anchors[0], [](const AnchorRef* ref) { return ref->range.begin; });
    positionsReady_ = true;
  });
}

std::optional<Program::Hit> Program::symbolAt(FileId file, std::uint32_t offset) const {
  const auto& index = positions().names;
  if (file >= index.size()) return std::nullopt;
  const auto& names = index[file];
  auto it = std::upper_bound(names.begin(), names.end(), offset,
                             [](std::uint32_t value, const NameRef& ref) { return value < ref.range.begin; });
  if (it == names.begin()) return std::nullopt;
  --it;
  if (!it->range.touches(offset)) return std::nullopt;
  return Hit{it->symbol, {file, it->range}, it->isDefinition};
}

std::optional<Program::AnchorHit> Program::anchorAt(FileId file, std::uint32_t offset) const {
  const auto& index = positions().anchors;
  if (file >= index.size()) return std::nullopt;
  const auto& anchors = index[file];
  auto it = std::upper_bound(anchors.begin(), anchors.end(), offset,
                             [](std::uint32_t value, const AnchorRef* ref) { return value < ref->range.begin; });
  if (it == anchors.begin()) return std::nullopt;
  --it;
  if (!(*it)->range.touches(offset)) return std::nullopt;
  return AnchorHit{(*it)->model, (*it)->anchor, {file, (*it)->range}};
}

bool Program::hasErrors() const {
  return std::any_of(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

std::unique_ptr<Program> analyze(const std::string& rootPath, SourceLoader& loader, const AnalysisOptions& options) {
  auto program = std::make_unique<Program>();
  detail::Analyzer(*program, loader, options).run(rootPath);
  return program;
}

std::unique_ptr<Program> reanalyze(Program* earlier, const std::string& rootPath, SourceLoader& loader,
                                   const AnalysisOptions& options) {
  auto program = std::make_unique<Program>();
  detail::Analyzer(*program, loader, options).run(rootPath, earlier, true);
  return program;
}

}  // namespace mcl

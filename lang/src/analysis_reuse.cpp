// reanalyze(): what an analysis takes over from the earlier analysis of the same root. Unchanged
// declarations are moved rather than parsed (reparse); an unchanged rule body is not resolved
// again while nothing it depends on changed: the facts its resolution added (findings, uses,
// calls, graph edges, renders, snaps, anchors) are added again, moved to its new place.
#include <algorithm>

#include "analysis_internal.h"
#include "mcl/lang/incremental.h"

namespace mcl::detail {
namespace {

// Forgets what analysis filled into a declaration taken over, so that it is resolved afresh.
void clearResolution(ast::Expr& root) {
  std::vector<ast::Expr*> pending{&root};
  while (!pending.empty()) {
    ast::Expr* e = pending.back();
    pending.pop_back();
    e->role = ast::VariableRole::Unresolved;
    e->symbol = kNoSymbol;
    e->function = nullptr;
    for (auto& child : e->operands)
      if (child) pending.push_back(child.get());
  }
}

void clearResolution(ast::Branch& branch) {
  ast::Call& call = branch.call;
  call.overload = nullptr;
  call.rule = call.model = kNoSymbol;
  call.anchor.clear();
  call.align[0] = call.align[1] = call.align[2] = 0;
  call.firstAlignArg = call.alignCount = 0;
  for (auto& arg : call.args)
    if (arg) clearResolution(*arg);
  if (branch.quantity) clearResolution(*branch.quantity);
}

void clearResolution(ast::Decl& decl) {
  switch (decl.kind) {
    case ast::DeclKind::Attr:
      for (auto& arg : static_cast<ast::AttrDecl&>(decl).args)
        if (arg) clearResolution(*arg);
      break;
    case ast::DeclKind::Start: static_cast<ast::StartDecl&>(decl).rule = kNoSymbol; break;
    case ast::DeclKind::Rule:
      for (auto& item : static_cast<ast::RuleDecl&>(decl).items) {
        if (item.condition) clearResolution(*item.condition);
        clearResolution(item.then);
        if (item.otherwise) clearResolution(*item.otherwise);
      }
      break;
    case ast::DeclKind::Model:
    case ast::DeclKind::Include:
      break;
  }
}

void shift(TextRange& range, std::int64_t delta) {
  range.begin = static_cast<std::uint32_t>(range.begin + delta);
  range.end = static_cast<std::uint32_t>(range.end + delta);
}

template <class T>
void append(std::vector<T>& to, const std::vector<T>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

template <class T>
std::vector<T> tail(const std::vector<T>& of, std::size_t from) {
  return std::vector<T>(of.begin() + static_cast<std::ptrdiff_t>(from), of.end());
}

}  // namespace

ParseResult Analyzer::parseReusing(FileId id, const SourceFile& source, const ParseOptions& options) {
  const std::optional<FileId> before = earlier_->findFile(source.path);
  if (!before || *before >= earlier_->memo->chunks.size() || *before >= earlier_->trees.size())
    return parse(id, source.text, options);
  ParseResult parsed = reparse(id, source.text,
                               {earlier_->file(*before).text, &earlier_->trees[*before], &earlier_->memo->chunks[*before]},
                               options);
  auto& facts = earlier_->memo->rules;
  for (const auto& reused : parsed.reused) {
    // A rule body in the same file may keep its resolution (resolveOrReuse decides); everything
    // else is resolved again.
    auto found = reused.decl->kind == ast::DeclKind::Rule && *before == id
                     ? facts.find(static_cast<const ast::RuleDecl*>(reused.decl))
                     : facts.end();
    if (found != facts.end()) {
      found->second.takenOver = true;
      found->second.shift = reused.shift;
    } else {
      clearResolution(*reused.decl);
    }
  }
  return parsed;
}

std::string Analyzer::dependencies() const {
  std::string out;
  out.reserve(program_.symbols.size() * 96);
  auto bytes = [&](const void* data, std::size_t size) { out.append(static_cast<const char*>(data), size); };
  auto text = [&](const std::string& s) {
    const std::size_t size = s.size();
    bytes(&size, sizeof size);
    out += s;
  };
  for (const auto& file : program_.files) text(file->path);
  for (const Symbol& s : program_.symbols) {
    bytes(&s.kind, sizeof s.kind);
    text(s.name);
    bytes(&s.definition.file, sizeof s.definition.file);
    bytes(&s.origin, sizeof s.origin);
    bytes(&s.type, sizeof s.type);
    bytes(&s.hasRange, sizeof s.hasRange);
    bytes(&s.min, sizeof s.min);
    bytes(&s.max, sizeof s.max);
    bytes(&s.defaultValue, sizeof s.defaultValue);
    text(s.resolvedPath);
    // Part metadata by identity: a provider hands out a new description when a part changes.
    const void* info = s.info.get();
    bytes(&info, sizeof info);
  }
  bytes(&program_.start, sizeof program_.start);
  bytes(&startIsValid_, sizeof startIsValid_);
  bytes(&allModelsLoaded_, sizeof allModelsLoaded_);
  const void* models = options_.models;
  bytes(&models, sizeof models);
  return out;
}

bool Analyzer::replayRule(FileId file, ast::RuleDecl& rule, SymbolId ruleSymbol, RuleFacts* earlier) {
  if (!reuseFacts_ || !earlier || !earlier->reusable) return false;
  RuleFacts& facts = *earlier;
  if (overlapsSyntaxError(file, rule.range) || suggestionsMade_ + facts.suggestions >= suggestionLimit()) return false;

  if (const std::int64_t delta = facts.shift) {
    for (auto& d : facts.diagnostics) {
      shift(d.where.range, delta);
      for (auto& n : d.notes)
        if (n.where.file != kNoFile) shift(n.where.range, delta);
      for (auto& f : d.fixes)
        for (auto& e : f.edits) shift(e.where.range, delta);
    }
    for (auto& use : facts.uses) shift(use.second.range, delta);
    for (auto& anchor : facts.anchors) shift(anchor.range, delta);
  }
  append(program_.diagnostics, facts.diagnostics);
  for (const auto& use : facts.uses) program_.symbols[use.first].uses.push_back(use.second);
  if (ruleSymbol != kNoSymbol) append(program_.callsOf[ruleSymbol], facts.calls);
  append(edges_, facts.edges);
  append(renders_, facts.renders);
  for (const auto& render : facts.renders)
    if (render.model != kNoSymbol) ++renderCountOfModel_[render.model];
  append(snaps_, facts.snaps);
  append(anchorUses_, facts.anchors);
  suggestionsMade_ += facts.suggestions;
  facts.takenOver = false;
  facts.shift = 0;
  memo_->rules.emplace(&rule, std::move(facts));
  ++memo_->rulesTakenOver;
  return true;
}

void Analyzer::resolveOrReuse(FileId file, ast::RuleDecl& rule, SymbolId ruleSymbol) {
  RuleFacts* earlier = nullptr;
  if (earlier_) {
    auto found = earlier_->memo->rules.find(&rule);
    if (found != earlier_->memo->rules.end() && found->second.takenOver) earlier = &found->second;
  }
  if (replayRule(file, rule, ruleSymbol, earlier)) return;
  if (earlier) clearResolution(rule);  // taken over, but its resolution may no longer hold

  const std::size_t diagnostics = program_.diagnostics.size(), edges = edges_.size(), renders = renders_.size(),
                    snaps = snaps_.size(), anchors = anchorUses_.size(), suggestions = suggestionsMade_;
  const std::size_t calls = ruleSymbol != kNoSymbol ? program_.callsOf[ruleSymbol].size() : 0;
  RuleFacts facts;
  recordingUses_ = &facts.uses;
  resolveRuleBody(file, rule, ruleSymbol);
  recordingUses_ = nullptr;

  // Facts can be moved with the rule only when everything they point at moves with it.
  auto inside = [&](const SourceLocation& where) {
    return where.file == file && where.range.begin >= rule.range.begin && where.range.end <= rule.range.end;
  };
  bool local = !overlapsSyntaxError(file, rule.range) && suggestionsMade_ < suggestionLimit();
  facts.diagnostics = tail(program_.diagnostics, diagnostics);
  for (const auto& d : facts.diagnostics) {
    local = local && inside(d.where);
    for (const auto& n : d.notes) local = local && (n.where.file == kNoFile || inside(n.where));
    for (const auto& f : d.fixes)
      for (const auto& e : f.edits) local = local && inside(e.where);
  }
  for (const auto& use : facts.uses) local = local && inside(use.second);
  if (ruleSymbol != kNoSymbol) facts.calls = tail(program_.callsOf[ruleSymbol], calls);
  facts.edges = tail(edges_, edges);
  facts.renders = tail(renders_, renders);
  facts.snaps = tail(snaps_, snaps);
  facts.anchors = tail(anchorUses_, anchors);
  for (const auto& anchor : facts.anchors) local = local && inside({anchor.file, anchor.range});
  facts.suggestions = suggestionsMade_ - suggestions;
  facts.reusable = local;
  memo_->rules.emplace(&rule, std::move(facts));
}

}  // namespace mcl::detail

// Internal state of one analyze() run, shared by the analysis_*.cpp files. Each file implements
// one stage; analysis.cpp runs them in order:
//   load (analysis.cpp)           files, includes, parsing
//   declare (analysis_symbols)    symbols, attribute checks, models, start
//   resolve (analysis_resolve)    rule bodies: calls, overloads, rule/model/anchor/alignment args
//   expressions (analysis_expr)   variables, types and interval evaluation (MCL104, MCL107, MCL109)
//   models (analysis_models)      part metadata: load errors, anchors, shape keys
// They are the resolver: what they find is the program's facts (Program, Facts). The check passes
// (passes/*.cpp, the table in passes/passes.cpp) run after it and read only facts.
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "mcl/lang/analysis.h"
#include "mcl/lang/codes.h"
#include "mcl/lang/parser.h"

namespace mcl::detail {

// A closed interval of possible numeric values; `whole` when every value in it is a whole number.
struct Interval {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool whole = false;

  static Interval exact(double value) { return {value, value, std::floor(value) == value}; }
  static Interval unbounded() { return {}; }
  bool isConstant() const { return lo == hi; }
  bool containsZero() const { return lo <= 0 && hi >= 0; }
};

enum class Type : unsigned char { Number, Bool, Error, Enum };
const char* typeName(Type type);
// "a number", "an enum value": a type in a message.
inline std::string withArticle(Type type) { return std::string(type == Type::Enum ? "an " : "a ") + typeName(type); }

// The result of checking an expression: its type and what it can evaluate to.
struct Value {
  Type type = Type::Error;
  Interval number;         // Number
  bool canBeTrue = true;   // Bool
  bool canBeFalse = true;  // Bool
  // False when the number depends on something already reported (an unknown name, a type
  // mismatch, a possible division by zero): its interval is no evidence, so no interval check
  // (MCL107, MCL109) concludes from it. An unknown bool is simply one that can be either.
  bool known = true;
  // Enum: the enum attribute, and which of its values can occur (bit i: value i; an enum of more
  // than 64 values keeps every bit set, which claims nothing).
  SymbolId enumSymbol = kNoSymbol;
  std::uint64_t enumValues = ~std::uint64_t{0};

  static Value error() { return {Type::Error, {}, true, true, false}; }
  static Value ofNumber(Interval interval) { return {Type::Number, interval, true, true, true}; }
  static Value unknownNumber() { return {Type::Number, {}, true, true, false}; }
  static Value ofBool(bool canBeTrue, bool canBeFalse) { return {Type::Bool, {}, canBeTrue, canBeFalse, true}; }
};

// What the calls of a rule pass to one of its number or bool parameters (1.2): the hull of the
// argument values over every call site (analysis_param_values.cpp, docs/language.md).
struct ParameterValue {
  enum class State : unsigned char {
    NoCall,   // no call that runs reaches it (yet): the rule is not known to run
    Known,    // `value` holds every argument passed
    Unknown,  // some call passes a value that is not known, or the rule runs without arguments
  };
  State state = State::NoCall;
  Value value;
  bool operator==(const ParameterValue& o) const {
    if (state != o.state) return false;
    if (state != State::Known) return true;
    const Value& a = value;
    const Value& b = o.value;
    return a.type == b.type && a.number.lo == b.number.lo && a.number.hi == b.number.hi &&
           a.number.whole == b.number.whole && a.canBeTrue == b.canBeTrue && a.canBeFalse == b.canBeFalse;
  }
  bool operator!=(const ParameterValue& o) const { return !(*this == o); }
};

// What is in scope while an expression is checked.
struct Scope {
  FileId file = kNoFile;
  bool startRule = false;          // `parent` has no container here (MCL007)
  bool quantified = false;         // inside the arguments of `call(...) * n`: index and count exist
  Interval count;                  // possible values of `count` when quantified
  bool countKnown = true;          // false when the quantifier is itself unknown (see Value::known)
  std::string_view ruleName;       // for messages
  // The rule whose body is checked (its parameters are in scope, 1.2), or null outside rules.
  const ast::RuleDecl* rule = nullptr;
};

// Unknown is not absent. A reference that failed to resolve has already been reported as an
// error; what it would have named is unknown, so no later check may conclude from its absence.
// Resolution keeps each such reference as a wildcard, and this is the rule every check follows:
//   - a call that may run a rule but names none that exists (an unknown rule, an unknown
//     function, a container call without a matching overload) is a CallEdge to kNoSymbol: it may
//     call any rule. A reachable one leaves no rule "unreachable" (MCL101), its rule "renders"
//     (MCL110), and the gap check (MCL106) looks no deeper than the level it may reach;
//   - a render without a known model (an unknown model, an unknown function, no matching
//     overload) is a RenderSite of kNoSymbol: it may render any model. No model is then "never
//     rendered" (MCL102), and it counts as rendering every model above the snaps below it (MCL108);
//   - an unknown variable (MCL004) may have meant any attribute: no attribute is then "never
//     used" (MCL103);
//   - a number computed from an error is not known (Value::known), and neither are `index` and
//     `count` of an unknown quantifier nor a number attribute whose declaration is an error
//     (MCL013, a syntax error): no interval check (MCL104, MCL107, MCL109) concludes from them.
// Checks that conclude from presence (a cycle nothing stops, a snap to an unrendered model on a
// known path) only lose what the wildcard cannot add. A failed snap target (unknown model) makes
// no snap at all, so nothing is concluded about it either.

// A call of one rule from another, with whether anything on the way can prevent it. `to` is
// kNoSymbol for a call of an unknown rule (see above).
struct CallEdge {
  SymbolId from = kNoSymbol;
  SymbolId to = kNoSymbol;
  const ast::Call* call = nullptr;
  FileId file = kNoFile;
  bool mayBeSkipped = true;  // a condition that can be false for it, or a quantifier that can be < 1
};

// One render(Model) call, for MCL102 and the subtree checks; `model` is kNoSymbol for a render of
// an unknown model (see above).
// 1.2: `render(cabin)` of a model parameter is a render of kNoSymbol with `parameter` set: the
// rule renders (MCL110) and snaps below may find any model (MCL108), but it is no wildcard for
// MCL102. A model passed as an argument to a model parameter is a site with `argument` set: it
// counts as rendered for MCL102 alone (analysis_params.cpp, docs/language.md).
struct RenderSite {
  SymbolId rule = kNoSymbol;
  SymbolId model = kNoSymbol;
  const ast::Call* call = nullptr;
  FileId file = kNoFile;
  bool parameter = false;
  bool argument = false;
};

// One snap_container(..., Model.anchor, Rule) call, for MCL106 and MCL108.
struct SnapSite {
  SymbolId rule = kNoSymbol;  // the rule whose body holds the call
  const ast::Call* call = nullptr;
  const ast::Expr* anchorArg = nullptr;
  FileId file = kNoFile;
};

// A `Model.anchor` argument, for the language server's anchor lookups.
struct AnchorUse {
  FileId file;
  TextRange range;
  SymbolId model;
  std::string anchor;
};

// Indexes 0..count-1 grouped by a key (a rule's symbol), in one array: a counting sort instead of
// a vector per key, since a 10 000-rule program would otherwise allocate one per rule every run.
class Groups {
 public:
  template <class KeyOf>  // keyOf(i): the key of index i, or a key >= keys to leave it out
  void build(std::size_t keys, std::size_t count, KeyOf&& keyOf) {
    first_.assign(keys + 1, 0);
    for (std::size_t i = 0; i < count; ++i)
      if (const std::size_t k = keyOf(i); k < keys) ++first_[k + 1];
    for (std::size_t k = 0; k < keys; ++k) first_[k + 1] += first_[k];
    items_.resize(first_[keys]);
    std::vector<std::uint32_t> next(first_.begin(), first_.end() - 1);
    for (std::size_t i = 0; i < count; ++i)
      if (const std::size_t k = keyOf(i); k < keys) items_[next[k]++] = static_cast<std::uint32_t>(i);
  }
  struct Span {
    const std::uint32_t* first;
    const std::uint32_t* last;
    const std::uint32_t* begin() const { return first; }
    const std::uint32_t* end() const { return last; }
  };
  Span operator[](std::size_t key) const {
    if (key + 1 >= first_.size()) return {nullptr, nullptr};
    return {items_.data() + first_[key], items_.data() + first_[key + 1]};
  }

 private:
  std::vector<std::uint32_t> first_, items_;
};

// The program's facts beyond the Program itself: what the resolver finds and the check passes
// (passes/) read. Each field is one kind of fact (passes/pass.h, FactKind), so that a reanalysis
// can tell which passes an edit concerns.
struct Facts {
  std::vector<CallEdge> edges;                      // CallGraph
  std::vector<RenderSite> renders;                  // Renders
  std::vector<SnapSite> snaps;                      // Snaps
  std::vector<std::size_t> renderCountOfModel;      // Renders, by SymbolId
  std::size_t unknownVariables = 0;                 // Uses: unknown variables, which may mean any attribute
  std::unordered_set<std::string> knownShapeKeys;   // Models
  std::vector<AnchorUse> anchorUses;                // for the language server's anchor lookups
  std::vector<std::vector<TextRange>> syntaxErrors;   // Syntax: per file, lossy MCL001 ranges in order
  std::vector<std::string_view> brokenDeclarations;  // Syntax: text of declarations with a syntax error
  bool startIsValid = false;                        // Symbols
  bool allModelsLoaded = true;  // Models: false when a model could not be described (or no provider)
  Groups outEdges;       // per rule: indexes into edges (indexGraph)
  Groups rendersOfRule;  // per rule: indexes into renders (indexGraph)

  // Builds outEdges and rendersOfRule from edges and renders, for `symbols` symbols.
  void indexGraph(std::size_t symbols) {
    outEdges.build(symbols, edges.size(), [&](std::size_t e) { return edges[e].from; });
    // A model passed as an argument is no render of the caller's (RenderSite::argument).
    rendersOfRule.build(symbols, renders.size(), [&](std::size_t r) { return renders[r].argument ? symbols : renders[r].rule; });
  }
  // Whether a syntax error that cost text (one the parser could not repair exactly, i.e. without a
  // fix) lies in `range`: findings there would be follow-on errors.
  bool overlapsSyntaxError(FileId file, TextRange range) const;
  // Whether `name` occurs as a word in a declaration with a syntax error, where a use may be lost.
  bool mentionedInBrokenText(const std::string& name) const;
};

// What resolving one rule body added to the analysis, kept so that a reanalysis can add it again
// without resolving the body (when neither the body nor what it depends on changed).
struct RuleFacts {
  const ast::RuleDecl* rule = nullptr;  // whose facts these are
  // The rule's symbol when they were recorded: kNoSymbol for a duplicate definition (MCL008),
  // whose calls are outside the graph. Facts hold only for the same symbol.
  SymbolId symbol = kNoSymbol;
  bool local = false;     // every finding, use and anchor lies inside the rule
  bool reusable = false;  // local, no syntax error touches the rule, suggestions were not capped
  // Set while a reanalysis takes the rule over unchanged (same file).
  bool takenOver = false;
  // Where the rule began when these positions were right: a rule moved since then moves them by
  // the difference when they are taken over (a patched reanalysis moves rules but not facts).
  std::uint32_t recordedAt = 0;
  std::vector<Diagnostic> diagnostics;                      // the body's findings
  std::vector<std::pair<SymbolId, SourceLocation>> uses;   // kUses, kUsePresence
  std::vector<CallSite> calls;                             // kCallGraph (Program::callsOf)
  std::vector<CallEdge> edges;                             // kCallGraph
  std::vector<RenderSite> renders;                         // kRenders
  std::vector<SnapSite> snaps;                             // kSnaps
  std::vector<AnchorUse> anchors;                          // for Program::anchorRefs
  std::size_t suggestions = 0;
  std::size_t unknownVariables = 0;  // MCL004s that may have meant an attribute
  // What the rule's parameters were taken to be: the facts hold only while its callers pass the same.
  std::vector<ParameterValue> parameterValues;
};

// The graph facts of a whole one-file program (Facts::edges, renders, snaps) in declaration
// order, each entry with where its rule begins: a patch splices the replaced bodies' entries out
// and their new ones in (Analyzer::spliceGraphFacts) instead of gathering every rule's again.
struct GraphFacts {
  bool valid = false;
  std::vector<CallEdge> edges;
  std::vector<RenderSite> renders;
  std::vector<SnapSite> snaps;
  std::vector<std::uint32_t> edgeRule, renderRule, snapRule;  // the begin of each entry's rule
  std::size_t unknownVariables = 0;
};

// Expressions nest at most this deep; a deeper one gets one MCL001 (an error, so nothing generates
// from it) and is not analysed, so that no recursion over it can exhaust the stack.
inline constexpr std::size_t kMaxExpressionDepth = 256;

// Like ast::forEachExpr (parents first), but with an explicit stack: safe at any depth.
template <class Fn>
void walkExpr(const ast::Expr& root, Fn&& fn) {
  // Iterative: a chain `a + b + c …` is as deep as it is long. A local buffer serves the usual
  // small expression; only a deep one spills onto the heap.
  constexpr std::size_t kLocal = 32;
  const ast::Expr* local[kLocal];
  std::size_t size = 0;
  std::vector<const ast::Expr*> spill;
  auto push = [&](const ast::Expr* e) {
    if (size < kLocal && spill.empty()) local[size++] = e;
    else spill.push_back(e);
  };
  push(&root);
  while (size > 0 || !spill.empty()) {
    const ast::Expr* e;
    if (!spill.empty()) {
      e = spill.back();
      spill.pop_back();
    } else {
      e = local[--size];
    }
    fn(*e);
    for (auto it = e->operands.rbegin(); it != e->operands.rend(); ++it)
      if (*it) push(it->get());
  }
}

// Whether a rule declares parameters or passes arguments to one (1.2): what the argument checks
// of other rules (passes/parameters.cpp) read of a body, which a patch does not track.
bool usesParameters(const ast::RuleDecl& rule);
// Whether `decl` is a rule with a number or bool parameter (analysis_param_values.cpp).
bool declaresValueParameters(const ast::Decl& decl);

inline bool isBuiltinSize(const std::string& name) { return name == "width" || name == "height" || name == "length"; }
bool hasErrorNode(const ast::Expr& expr);
// The value of a use of enum attribute `id`: any of its values (analysis_enums.cpp).
Value enumAttributeValue(SymbolId id, const Symbol& s, bool unknownRange);

// "attribute", "model", "rule".
const char* kindNoun(SymbolKind kind);
// "'a', 'b', 'c'", with "… (n more)" past `limit` names.
std::string joinQuoted(const std::vector<std::string>& names, std::size_t limit = 12);

// The depth of `root` (1 for a leaf), counted without recursion.
std::size_t exprDepth(const ast::Expr& root);

// What a checked expression is, in a message ("a quantifier", "argument 2 (sy) of 'container'");
// spelled out only when a finding is reported, so that checking a correct call costs no strings.
struct Subject {
  Subject(const char* text) : phrase(text) {}  // NOLINT(implicit): a phrase is the usual subject
  Subject(const ast::Call& of, std::size_t argument, const char* name) : call(&of), index(argument), param(name) {}
  std::string text() const;

  const char* phrase = nullptr;
  const ast::Call* call = nullptr;
  std::size_t index = 0;
  const char* param = nullptr;
};

}  // namespace mcl::detail

namespace mcl {
// Kept in a Program by reanalyze() for the next reanalyze().
struct AnalysisMemo {
  std::vector<std::vector<ParsedChunk>> chunks;  // per file, as parsed
  // What rule bodies depend on besides the symbols (Analyzer::sameDependencies).
  bool startIsValid = false;
  bool allModelsLoaded = false;
  std::vector<bool> unknownRange;  // Analyzer::unknownRange_
  const ModelProvider* models = nullptr;
  std::vector<detail::RuleFacts> rules;  // indexed by RuleDecl::factsSlot
  // Slots of `rules` a patch emptied (a rule that went), taken first by rules that come; `rules`
  // keeps room for more, since growing it moves every rule's facts (milliseconds at 20 000).
  std::vector<std::uint32_t> freeSlots;
  detail::GraphFacts graph;  // of the program, for the next patch
  // Analyzer::namesOfKind's lists for the symbol table, if they were built (null otherwise).
  std::shared_ptr<const std::vector<std::string>> namesByKind[3];
  // The facts kept for `rule`, or null.
  detail::RuleFacts* factsOf(const ast::RuleDecl& rule) {
    return rule.factsSlot < rules.size() && rules[rule.factsSlot].rule == &rule ? &rules[rule.factsSlot] : nullptr;
  }
  void keep(ast::RuleDecl& rule, detail::RuleFacts facts) {
    facts.rule = &rule;
    rule.factsSlot = static_cast<std::uint32_t>(rules.size());
    rules.push_back(std::move(facts));
  }
  std::size_t rulesTakenOver = 0;  // rule bodies this analysis did not resolve again
  std::size_t suggestions = 0;     // "did you mean" searches made, against suggestionLimit()
  std::size_t maxDiagnosticsPerFile = 0;
  PathPolicy paths;  // what model paths were confined by
  // The findings the per-file cap dropped, and which kept findings got the note that says so: a
  // patch starts from every finding of the earlier program (Analyzer::restoreDroppedFindings).
  std::vector<Diagnostic> droppedFindings;
  std::vector<std::size_t> cappedAt;  // indexes into Program::diagnostics
  // The next reanalysis may patch this program (Analyzer::tryPatch): one file, no includes, no
  // number or bool parameters (syntax errors are checked there: all in the edited rule).
  bool patchable = false;
  bool patched = false;  // this analysis patched the earlier program instead of rebuilding it
  // The check passes this analysis ran (by name; all of them unless it patched the program).
  std::vector<const char*> passesRun;
  bool ran(const char* pass) const {
    return std::any_of(passesRun.begin(), passesRun.end(), [&](const char* p) { return std::string_view(p) == pass; });
  }
};
}  // namespace mcl

namespace mcl::detail {

class Analyzer {
 public:
  Analyzer(Program& program, SourceLoader& loader, const AnalysisOptions& options)
      : program_(program), loader_(loader), options_(options) {}
  // `earlier`: reanalyze()'s consumed program, or null; `keepMemo`: leave a memo in the program.
  void run(const std::string& rootPath, Program* earlier = nullptr, bool keepMemo = false);

  // --- diagnostics (analysis.cpp)
  // A finding of `code` at its default severity (the table's).
  Diagnostic& report(Code code, FileId file, TextRange range, std::string message);
  static void note(Diagnostic& d, FileId file, TextRange range, std::string message);
  // Adds "did you mean" to `d` and, when exactly one candidate is close, a fix replacing `range`.
  // Each search costs time linear in the candidates, so a run makes a bounded number of them: a
  // file full of unknown names stays linear (the findings beyond the cap are dropped anyway).
  void suggest(Diagnostic& d, const std::string& name, const std::vector<std::string>& candidates,
               FileId file, TextRange range);
  std::size_t suggestionLimit() const { return std::max<std::size_t>(1000, options_.maxDiagnosticsPerFile); }
  std::string textOf(FileId file, TextRange range) const;
  // The names of one kind, unsorted; computed once, when the symbol table is complete.
  const std::vector<std::string>& namesOfKind(SymbolKind kind);

 private:
  // --- load (analysis.cpp)
  FileId loadFile(const std::string& path, std::string text);
  void collectBrokenDeclarations();
  void followIncludes(FileId file, std::vector<FileId>& chain, std::vector<const ast::IncludeDecl*>& via);
  void finish();
  // Keeps the first maxDiagnosticsPerFile findings of each file (they must be sorted), with a
  // note on the last one kept saying how many were dropped.
  void capFindings();
  // Gives the earlier program's findings back what the cap dropped from them (tryPatch).
  void restoreDroppedFindings(Program& earlier);

  // --- declare (analysis_symbols.cpp)
  void declareBuiltins();
  void declareAll();
  void declareAttribute(FileId file, ast::AttrDecl& decl);
  void validateAttribute(FileId file, const ast::AttrDecl& decl, Symbol& symbol);
  void declareModel(FileId file, ast::ModelDecl& decl);
  void declareRule(FileId file, ast::RuleDecl& decl);
  void declareShapeKeyAttributes();
  void resolveStart();
  SymbolId addSymbol(Symbol symbol);
  bool reportDuplicate(SymbolKind kind, const std::string& name, FileId file, TextRange range);

  // --- reanalysis (analysis_reuse.cpp)
  // Parses a file, taking unchanged declarations over from the earlier program.
  ParseResult parseReusing(FileId id, const SourceFile& source, const ParseOptions& options);
  // Whether everything that resolving a rule body reads besides the body itself (files, symbols,
  // part metadata, start) is as in the program taken over. An attribute whose type, range or
  // default alone changed is marked in changedValues_ instead: only the rules using it are
  // resolved again (an edit of an attribute declaration is common, and cheap that way).
  bool sameDependencies();
  bool sameSymbol(SymbolId was, SymbolId is);  // the earlier symbol `was` reads as `is` does now
  bool renumberSymbols();  // matches the earlier symbols to the new ones by kind and name (renumbered_)
  bool renumberFacts(ast::RuleDecl& rule, RuleFacts& facts);  // a replayed body's facts and tree, renumbered
  // Resolves a rule body, or adds the earlier facts of an unchanged one; keeps the facts.
  void resolveOrReuse(FileId file, ast::RuleDecl& rule, SymbolId ruleSymbol);
  // Adds the facts of a rule body taken over unchanged, if they still hold.
  bool replayRule(FileId file, ast::RuleDecl& rule, SymbolId ruleSymbol, RuleFacts* earlier);
  // When the edit stayed inside one rule body, takes the earlier program over whole, replaces
  // only that rule's facts and runs the graph checks again if the rule changed what they read.
  // An edit inside an attribute's declaration that keeps its name and type does the same for
  // every rule that uses the attribute. Returns false, having changed nothing, when the edit
  // needs the whole analysis.
  // When rules came or went (a run of rules replaced by another, all else taken over), patches
  // the symbol table too (analysis_patch_run.cpp).
  bool tryPatch();
  struct Patch;  // what tryPatch() works with (analysis_patch.h)
  bool applyPatch(Patch& p);  // resolves, then commits or undoes
  bool patchPreconditions(const Patch& p) const;  // one file, the same options and part descriptions
  bool patchApplies(Patch& p);        // the edit is one a patch can take, no finding stands in the way
  bool bodiesUsingAttribute(Patch& p);  // the rules an edited attribute's uses lie in, if a patch can take it
  bool renameApplies(const Patch& p) const;  // the edited rule's new name is free, nothing else names it
  // Adds the rules that write one of `names` or searched for a "did you mean" (besides the
  // `searchesInEdit` of the edited rules), if a patch can take them.
  bool bodiesNaming(Patch& p, const std::vector<const std::string*>& names, std::size_t searchesInEdit);
  bool runPatchApplies(Patch& p);  // the fresh run of rules is one a patch can take
  bool removalsRenumberFew(const Patch& p) const;  // each symbol moved into a removed one's slot is used in few rules
  void declareRun(Patch& p);       // the run's symbols: kept, added, removed, duplicates
  void removeRuleSymbol(Patch& p, SymbolId removed);  // the last symbol takes its slot
  // Renumbers `map`'s symbols in a rule's facts, and in its syntax tree if `tree`.
  static void renumberRule(ast::RuleDecl* tree, RuleFacts& facts, const std::vector<std::pair<SymbolId, SymbolId>>& map);
  void renameSymbol(Patch& p, const std::string& from, const std::string& to);  // the renamed rule's symbol
  bool findingsAllowPatch(Patch& p);    // no earlier finding outside the replaced bodies points into them
  void resolvePatchedRule(Patch& p);  // the new bodies against the earlier symbol table; which passes run again
  void redeclarePatchedAttribute(Patch& p);  // the edited attribute's symbol from its new declaration
  bool usersReadTheSame(const Patch& p) const;  // the redeclared attribute reads as before in every use
  void undoPatch(Patch& p);           // the earlier program as it was (the facts were not local)
  void commitPatchedFindings(Patch& p);
  void commitPatchedPositions(Patch& p);  // definitions, uses, anchors moved; the rule's own replaced
  void commitPatchedMemo(Patch& p);       // the memo, the passes that run again, the cap
  void spliceGraphFacts(Patch& p);        // facts_'s graph facts from the earlier ones and the new bodies'
  void keepGraphFacts();                  // the memo's graph facts, after a full analysis
  static void moveAfter(const Patch& p, SourceLocation& at);  // by the edit's length, if after the rule
  // Whether the next reanalysis may patch this program: patchableFindings(), no include and no
  // number or bool parameter (what calls pass to those is computed over the whole program).
  bool patchable() const;
  bool patchableFindings() const;
  // Clears what analysis filled into the root's declarations taken over without their facts, and
  // marks the facts of the others taken over: deferred past tryPatch(), which keeps the earlier
  // resolution of every declaration.
  void forgetStaleResolutions();
  void takeOver(const std::vector<ParseResult::Reused>& reused, bool sameFile);

  // --- resolve (analysis_resolve.cpp)
  void resolveRules();
  void resolveRuleBody(FileId file, ast::RuleDecl& rule, SymbolId ruleSymbol);
  Scope scopeOfRule(FileId file, const ast::RuleDecl& rule, SymbolId ruleSymbol) const;
  // The scope of the arguments of a call quantified by `quantity` (index and count visible);
  // sets `mayBeSkipped` when the quantifier can be below 1.
  static Scope quantifiedScope(const Scope& scope, const Value& quantity, bool& mayBeSkipped);
  // Returns whether the branch can be skipped at run time (quantifier possibly < 1).
  bool resolveBranch(ast::Branch& branch, const ast::Item& item, Scope scope, SymbolId ruleSymbol, bool conditionMaySkip);
  void resolveCall(ast::Call& call, const Scope& scope, SymbolId ruleSymbol);
  void resolveUnknownFunction(ast::Call& call, const Scope& scope, SymbolId ruleSymbol);  // MCL006
  bool accepts(ValueKind kind, const ast::Expr& arg) const;  // whether `arg` can be of `kind`
  bool isModelParameter(const std::string& name) const;     // of the rule being resolved
  std::string describeArgument(const ast::Expr& arg, FileId file) const;  // "'x' (a rule)", in messages
  // An alignment argument: MCL015 for an unknown one or a second on one axis (`byAxis`).
  void resolveAlignmentArg(ast::Expr& arg, ast::Call& call, const Scope& scope, const ast::Expr* (&byAxis)[3]);
  // `done`: arguments already checked, which must not be reported twice.
  void resolveLoosely(ast::Call& call, const Scope& scope, const std::vector<bool>* done = nullptr);
  bool resolveRuleArg(ast::Expr& arg, ast::Call& call, const Scope& scope);
  void resolveOperandLoosely(ast::Expr& arg, const Scope& scope);  // unknown stands for anything
  // --- parameters (analysis_params.cpp, 1.2)
  void checkParameterDeclarations(FileId file, const ast::RuleDecl& rule);  // MCL023, MCL114
  void reportUnusedParameters(FileId file, const ast::RuleDecl& rule);      // MCL113
  // Unknown lower-case names reported in the rule body being resolved: any may have meant a
  // parameter, so no parameter is reported unused then (docs/diagnostics.md).
  std::size_t unknownNamesInBody_ = 0;
  // The parameter of the rule in scope that `name` names, or null.
  const ast::Parameter* parameterNamed(const Scope& scope, const std::string& name, std::uint32_t& index) const;
  Value checkParameter(ast::Expr& expr, const Scope& scope, const ast::Parameter& param, std::uint32_t index);
  // A model parameter as the model of render() or the model of an anchor: binds it.
  bool bindModelParameter(ast::Expr& arg, ast::Call& call, const Scope& scope);
  // The arguments of a rule named by a call's rule argument (MCL021, MCL022).
  void checkRuleArguments(ast::Expr& arg, SymbolId rule, const Scope& scope);
  void checkArgumentFor(ast::Expr& arg, const ast::Parameter& param, std::size_t index, const Symbol& rule,
                        const Scope& scope);
  void checkModelArgument(ast::Expr& arg, const ast::Parameter& param, std::size_t index, const Symbol& rule,
                          const Scope& scope);
  // --- parameter values (analysis_param_values.cpp, 1.2): before the bodies are resolved, what
  // every call passes to each number and bool parameter, to a fixpoint over the calls.
  void computeParameterValues();
  // One round over every body: joins what its calls pass into `next`; false when a call may run
  // any rule with any arguments (an unknown rule or function).
  bool collectArguments(FileId file, const ast::RuleDecl& rule, SymbolId ruleSymbol,
                        std::vector<std::vector<ParameterValue>>& next);
  void collectRuleCall(const ast::Expr& arg, const Scope& scope, std::vector<std::vector<ParameterValue>>& next);
  // The value of `expr` as check() finds it, without a trace: no finding, use, count or
  // resolution is left behind.
  Value probe(const ast::Expr& expr, const Scope& scope);
  // What the calls pass to parameter `index` of the rule in scope, or null when nothing is known.
  const ParameterValue* parameterValueOf(const Scope& scope, std::uint32_t index) const;
  // "size is in [1, 2] (what the calls of 'Wheel' pass)" for the parameters `expr` reads, or "".
  std::string parameterRanges(const ast::Expr& expr, const Scope& scope) const;
  // The attributes' and parameters' ranges that explain a finding about `expr`, or "".
  std::string rangesOf(const ast::Expr& expr, const Scope& scope) const;
  std::vector<std::vector<ParameterValue>> parameterValues_;  // by rule SymbolId, per parameter
  bool anyValueParameter_ = false;  // a rule has a number or bool parameter (computeParameterValues)
  std::vector<ParameterValue> parameterValuesOf(SymbolId rule) const {
    return rule < parameterValues_.size() ? parameterValues_[rule] : std::vector<ParameterValue>{};
  }
  bool probing_ = false;                                      // inside probe(): leave no trace
  // --- enums (analysis_enums.cpp, 1.2)
  void validateEnum(FileId file, const ast::AttrDecl& decl, Symbol& symbol);
  // `e == value` / `e != value`: the value named in the context of the enum operand. Returns
  // false when neither operand is an enum attribute beside a bare name (the usual comparison).
  bool checkEnumComparison(ast::Expr& expr, const Scope& scope, Value& result);
  // The enum attribute that `operand` names (a variable neither a parameter nor index/count), or kNoSymbol.
  SymbolId enumAttributeOf(const ast::Expr& operand, const Scope& scope) const;
  Value enumValueOf(ast::Expr& value, SymbolId enumAttribute, const Scope& scope);
  bool checkUnknownEnumComparison(ast::Expr& left, ast::Expr& right, const Scope& scope, Value& result);
  std::string enumHint(const Value& v, const ast::Expr& expr, const Scope& scope) const;  // "; compare it with …"
  bool resolveModelArg(ast::Expr& arg, ast::Call& call, const Scope& scope);
  bool resolveAnchorArg(ast::Expr& arg, ast::Call& call, const Scope& scope);
  void resolveShapeKeyArg(ast::Expr& arg, const Scope& scope);
  // finish(Name): MCL027 for a name that is no finish; finish(r, m[, c]): MCL115 for a value
  // whose interval leaves [0, 1].
  void resolveFinishArg(const ast::Expr& arg, const Scope& scope);
  void checkFinishValue(ast::Expr& arg, const Scope& scope, const Subject& what);
  void addUse(SymbolId symbol, FileId file, TextRange range);
  // Resolves the name `name` as a symbol of `kind`: sets its symbol and records the use. Returns
  // kNoSymbol, having changed nothing, when there is none.
  SymbolId bindName(SymbolKind kind, ast::Expr& name, const Scope& scope);
  // `code` at the name with "did you mean" among the names of `kind`.
  void reportUnknownName(Code code, SymbolKind kind, const ast::Expr& name, const Scope& scope, std::string message);

 public:
  // --- expressions (analysis_expr.cpp): resolves names, checks types, computes intervals.
  Value check(ast::Expr& expr, const Scope& scope);
  Value checkNumber(ast::Expr& expr, const Scope& scope, const Subject& what);
  Value checkBool(ast::Expr& expr, const Scope& scope, const char* what);

 private:
  Value checkNode(ast::Expr& expr, const Scope& scope);
  Value checkVariable(ast::Expr& expr, const Scope& scope);
  SymbolId bindAttribute(ast::Expr& expr, const Scope& scope);  // bindName, as a variable
  Value checkName(ast::Expr& expr, const Scope& scope);
  Value checkUnary(ast::Expr& expr, const Scope& scope);
  Value checkBinary(ast::Expr& expr, const Scope& scope);
  Value checkMathCall(ast::Expr& expr, const Scope& scope);
  Interval attributeInterval(const Symbol& symbol) const;
  Value attributeValue(SymbolId attribute) const;  // of a use; unknown when its declaration is an error
  void checkCondition(ast::Expr& condition, const Scope& scope, Value& value);
  void checkQuantity(ast::Expr& quantity, const Scope& scope, Value& value);

  // --- check passes (passes/): run those of the pass table selected by `run` (by index), on the
  // facts as they are now; returns their names.
  void runPasses(const std::vector<bool>& run);
  // Whether one of the passes selected by `run` reads one of `facts` (FactKind bits).
  static bool passesRead(const std::vector<bool>& run, unsigned facts);

  // --- inputs (analysis_inputs.cpp): what a program may make the tools read
  // MCL019 when the path `written` at `range`, resolved to `resolved`, is refused by the policy.
  bool refusePath(FileId file, TextRange range, const char* kind, const std::string& written,
                  const std::string& resolved);
  // MCL020 when a file of `bytes` (reached at `range` of `file`, or the root) is over a limit.
  bool refuseText(FileId file, TextRange range, const std::string& path, std::size_t bytes);

  // --- models (analysis_models.cpp)
  void describeModels();
  void reportModelLoadErrors();
  void checkAnchor(ast::Expr& arg, const Scope& scope, SymbolId model);
  void checkShapeKeyKnown(const ast::Expr& arg, const Scope& scope);
  bool allModelsLoaded() const;

  Program& program_;
  SourceLoader& loader_;
  const AnalysisOptions& options_;
  Program* earlier_ = nullptr;     // reanalyze(): the program being taken over
  AnalysisMemo* memo_ = nullptr;   // reanalyze(): the memo being built for the next time
  bool reuseFacts_ = false;        // the earlier rule facts hold (same dependencies) …
  std::vector<bool> changedValues_;  // … except for rules that use an attribute marked here
  // … with these symbol ids (by earlier id) if a rule came or went, except for the rules that
  // name one that came (sorted).
  std::vector<SymbolId> renumbered_;
  std::vector<const ast::RuleDecl*> namingNewRules_;
  std::vector<ast::Expr*> renumberStack_;  // renumberFacts' scratch
  std::vector<std::pair<SymbolId, SourceLocation>>* recordingUses_ = nullptr;  // while recording facts
  // The last reparse of the root: the one declaration it parsed afresh when it took every other
  // over (null otherwise); the declarations it parsed afresh when they are one short run and
  // every other was taken over, unmoved before the run and moved by the edit after it.
  ast::Decl* onlyFreshDecl_ = nullptr;
  static constexpr std::size_t kNoRun = ~std::size_t{0};
  std::size_t freshRunAt_ = kNoRun;  // the index of the run's first declaration (or where deleted ones were)
  std::vector<ast::Decl*> freshRun_;
  std::vector<ast::Decl*> rootTakenOver_;  // the root's declarations the reparse took over …
  bool rootTakenOverFromRoot_ = false;     // … from the earlier root (not from another file)

  std::unordered_map<std::string, FileId> fileByPath_;
  std::unique_ptr<PathConfinement> paths_;  // made in run(), from the root file
  std::size_t programBytes_ = 0;            // bytes of every file loaded so far
  std::vector<SymbolId> ruleSymbols_;  // per rule declaration in order; kNoSymbol for a duplicate
  Facts facts_;
  std::vector<bool> unknownRange_;    // by SymbolId: a number attribute whose declaration is an error
  std::size_t checkDepth_ = 0;  // nesting of check() calls
  const ast::RuleDecl* currentRule_ = nullptr;   // the rule body being resolved (1.2: its parameters)
  SymbolId currentRuleSymbol_ = kNoSymbol;
  std::vector<std::uint32_t> parameterUses_;     // uses of each parameter of currentRule_
  std::size_t suggestionsMade_ = 0;
  // Names by kind, built on the first "did you mean"; shared with the memo, since a patch keeps
  // the symbol table and so the lists (copying 20 000 names costs a millisecond).
  std::shared_ptr<const std::vector<std::string>> namesByKind_[3];
};

// Interval arithmetic of the expression checker.
Interval add(Interval a, Interval b);
Interval subtract(Interval a, Interval b);
Interval multiply(Interval a, Interval b);
Interval divide(Interval a, Interval b);  // `b` must not contain 0
Interval modulo(Interval a, Interval b);  // `b` must not contain 0
Interval negate(Interval a);
std::string describeInterval(const Interval& interval);  // "[0, 1]", "any number"
std::string formatNumber(double value);                  // shortest exact-enough form: 0.5, 1e-06

}  // namespace mcl::detail

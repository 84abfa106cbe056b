// The analysis as passes. The resolver (analysis*.cpp) loads the files, declares the symbols and
// resolves every rule body; what it finds is the program's facts (the Program and detail::Facts).
// Each check pass reads facts and reports findings; it declares the codes it may report and the
// kinds of fact it reads, so that a reanalysis runs again only the passes whose facts an edit
// changed (analysis_reuse.cpp). docs/architecture.md, "Adding a check", says how to add one.
#pragma once
#include <map>
#include <utility>
#include <vector>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "mcl/lang/analysis.h"
#include "mcl/lang/codes.h"

namespace mcl::detail {

struct Facts;

// The kinds of fact a pass reads, as bits.
enum FactKind : unsigned {
  kCallGraph = 1u << 0,    // calls between rules (Facts::edges, Program::callsOf)
  kRenders = 1u << 1,      // render sites and how often each model is rendered
  kSnaps = 1u << 2,        // snap sites
  kUsePresence = 1u << 3,  // whether each symbol is used at all; whether any variable is unknown
  kUses = 1u << 4,         // where each symbol is used
  kSyntax = 1u << 5,       // syntax errors and the text of the declarations they break
  kSymbols = 1u << 6,      // the symbol table and the start rule
  kModels = 1u << 7,       // part metadata (anchors, shape keys)
};

// A set of codes of the table, as bits by CodeId.
class CodeSet {
 public:
  constexpr CodeSet(std::initializer_list<Code> codes) {
    for (Code code : codes) bits_ |= std::uint64_t{1} << code.index();
  }
  constexpr bool has(Code code) const { return (bits_ >> code.index()) & 1u; }
  std::vector<Code> codes() const;

 private:
  static_assert(kCodeCount <= 64, "CodeSet holds at most 64 codes");
  std::uint64_t bits_ = 0;
};

class PassContext;

struct Pass {
  const char* name;
  CodeSet codes;   // every code it may report
  unsigned reads;  // FactKind bits: it runs again when one of these changed
  void (*run)(PassContext&);
};

// The check passes, in the order they run after the resolver.
const std::vector<Pass>& checkPasses();
// The resolver's own declaration: the codes it reports while loading, declaring and resolving.
const Pass& resolverPass();
// The check pass that owns `code` ("MCL101"), or null (the resolver's and other owners' codes).
const Pass* checkPassOf(const std::string& code);
// Counts a report of `code` that `pass` did not declare (undeclaredReports(), mcl/lang/passes.h).
void countUndeclared(const Pass& pass, Code code);

// What a pass sees: the facts, read-only, and a report function held to its declaration.
class PassContext {
 public:
  PassContext(Program& of, const Facts& known, const AnalysisOptions& with, const Pass& pass)
      : program(of), facts(known), options(with), pass_(pass) {}
  Diagnostic& report(Code code, FileId file, TextRange range, std::string message);
  static void note(Diagnostic& d, FileId file, TextRange range, std::string message) {
    d.notes.push_back({{file, range}, std::move(message)});
  }

  Program& program;  // the passes write only their findings and Program::reachable (graph)
  const Facts& facts;
  const AnalysisOptions& options;

 private:
  const Pass& pass_;
};

// The passes, one file each (passes/<name>.cpp).
void runGraphPass(PassContext& cx);    // reachability, cycles, empty subtrees, snap order
void runUnusedPass(PassContext& cx);   // models never rendered, attributes never used
void runModelsPass(PassContext& cx);   // shape-key gaps at snaps (part metadata)
void runNamingPass(PassContext& cx);   // the initial case of names
void runParametersPass(PassContext& cx);  // anchors of models passed to model parameters (1.2)

// A model passed by name that can reach a model parameter (1.2): at the call `argument` in rule
// `caller`, directly or through the rules `via` that pass the parameter on (passes/parameters.cpp).
struct ModelArrival {
  SymbolId model = kNoSymbol;
  SymbolId caller = kNoSymbol;
  SourceLocation argument;
  std::vector<SymbolId> via;
};
// Every model that can reach each model parameter, by (rule, parameter index), through every
// chain of calls (recursion included); each passing argument once.
std::map<std::pair<SymbolId, std::uint32_t>, std::vector<ModelArrival>> modelsReachingParameters(const Program& program);

// The range of the argument of `call` that names `rule`, or the call's callee.
TextRange ruleArgRange(const ast::Call& call, SymbolId rule);

}  // namespace mcl::detail

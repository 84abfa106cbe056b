// The call graph: reachability from start (MCL101), cycles nothing can stop (MCL017), subtrees
// that render nothing (MCL110), unused models and attributes (MCL102, MCL103) and snapping to a
// model that is not rendered above (MCL108). Every pass is linear in rules + calls.
#include <algorithm>
#include <deque>

#include "analysis_internal.h"

namespace mcl::detail {

namespace {

// The range of the argument of `call` that names `rule`, or the call's callee.
TextRange ruleArgRange(const ast::Call& call, SymbolId rule) {
  for (const auto& arg : call.args)
    if (arg && arg->symbol == rule && (arg->kind == ast::ExprKind::Name || arg->kind == ast::ExprKind::Variable))
      return arg->nameRange;
  return call.calleeRange;
}

}  // namespace

void Analyzer::analyseGraph() {
  const std::size_t n = program_.symbols.size();
  outEdges_.build(n, edges_.size(), [&](std::size_t e) { return edges_[e].from; });
  rendersOfRule_.build(n, renders_.size(), [&](std::size_t r) { return renders_[r].rule; });
  checkReachability();
  checkCycles();
  checkEmptySubtrees();
  checkUnused();
  checkSnapOrder();
}

void Analyzer::checkReachability() {
  program_.reachable.assign(program_.symbols.size(), false);
  if (!startIsValid_) return;  // without a start every rule would be "unreachable": MCL009 says it
  std::vector<SymbolId> queue{program_.start};
  program_.reachable[program_.start] = true;
  bool reachesUnknown = false;  // a reachable call of an unknown rule may reach any rule
  for (std::size_t head = 0; head < queue.size(); ++head)
    for (std::size_t e : outEdges_[queue[head]]) {
      const SymbolId to = edges_[e].to;
      if (to == kNoSymbol) {
        reachesUnknown = true;
      } else if (!program_.reachable[to]) {
        program_.reachable[to] = true;
        queue.push_back(to);
      }
    }
  if (reachesUnknown) return;
  const std::string& startName = program_.symbols[program_.start].name;
  for (SymbolId id = 0; id < program_.symbols.size(); ++id) {
    const Symbol& s = program_.symbols[id];
    if (s.kind != SymbolKind::Rule || program_.reachable[id] || mentionedInBrokenText(s.name)) continue;
    report(codes::UnreachableRule, s.definition.file, s.definition.range,
           "rule '" + s.name + "' is not reachable from start rule '" + startName + "'");
  }
}

// Tarjan's strongly connected components over the calls that nothing can prevent, iteratively so
// that a 10 000-rule chain cannot overflow the stack. A component with a cycle recurses forever.
void Analyzer::checkCycles() {
  const std::size_t n = program_.symbols.size();
  auto forcedEdge = [](const CallEdge& e) { return !e.mayBeSkipped && e.to != kNoSymbol; };
  if (std::none_of(edges_.begin(), edges_.end(), forcedEdge)) return;
  Groups forced;  // unstoppable edges of known rules per rule
  forced.build(n, edges_.size(), [&](std::size_t e) { return forcedEdge(edges_[e]) ? edges_[e].from : n; });

  constexpr std::uint32_t kUnvisited = ~std::uint32_t{0};
  std::vector<std::uint32_t> index(n, kUnvisited), low(n, 0), component(n, kUnvisited);
  std::vector<bool> onStack(n, false);
  std::vector<SymbolId> stack;
  struct Frame {
    SymbolId node;
    std::size_t next;
  };
  std::vector<Frame> frames;
  std::uint32_t counter = 0, components = 0;
  std::vector<std::uint32_t> componentSize;
  for (SymbolId root = 0; root < n; ++root) {
    if (forced[root].begin() == forced[root].end() || index[root] != kUnvisited) continue;
    frames.push_back({root, 0});
    index[root] = low[root] = counter++;
    stack.push_back(root);
    onStack[root] = true;
    while (!frames.empty()) {
      Frame& frame = frames.back();
      const SymbolId v = frame.node;
      const auto out = forced[v];
      if (frame.next < static_cast<std::size_t>(out.end() - out.begin())) {
        const SymbolId w = edges_[out.begin()[frame.next++]].to;
        if (index[w] == kUnvisited) {
          index[w] = low[w] = counter++;
          stack.push_back(w);
          onStack[w] = true;
          frames.push_back({w, 0});
        } else if (onStack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      if (low[v] == index[v]) {
        componentSize.push_back(0);
        SymbolId w;
        do {
          w = stack.back();
          stack.pop_back();
          onStack[w] = false;
          component[w] = components;
          ++componentSize.back();
        } while (w != v);
        ++components;
      }
      frames.pop_back();
      if (!frames.empty()) low[frames.back().node] = std::min(low[frames.back().node], low[v]);
    }
  }

  std::vector<bool> reported(components, false);
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    const CallEdge& edge = edges_[e];
    if (!forcedEdge(edge)) continue;
    const std::uint32_t c = component[edge.from];
    if (c == kUnvisited || c != component[edge.to] || reported[c]) continue;
    if (componentSize[c] == 1 && edge.from != edge.to) continue;
    reported[c] = true;
    // The shortest way back from the callee to the caller closes the cycle shown in the notes.
    std::vector<std::size_t> via(n, SIZE_MAX);
    std::vector<std::size_t> path;
    if (edge.from != edge.to) {
      std::deque<SymbolId> queue{edge.to};
      std::vector<bool> seen(n, false);
      seen[edge.to] = true;
      while (!queue.empty() && !seen[edge.from]) {
        const SymbolId v = queue.front();
        queue.pop_front();
        for (std::size_t f : forced[v]) {
          const SymbolId w = edges_[f].to;
          if (seen[w] || component[w] != c) continue;
          seen[w] = true;
          via[w] = f;
          queue.push_back(w);
        }
      }
      for (SymbolId v = edge.from; v != edge.to && via[v] != SIZE_MAX; v = edges_[via[v]].from) path.push_back(via[v]);
      std::reverse(path.begin(), path.end());
    }
    std::string chain = program_.symbols[edge.from].name + " -> " + program_.symbols[edge.to].name;
    for (std::size_t f : path) chain += " -> " + program_.symbols[edges_[f].to].name;
    auto& d = report(codes::UnstoppableRecursion, edge.file, ruleArgRange(*edge.call, edge.to),
                     "rule '" + program_.symbols[edge.from].name + "' recurses without end (" + chain +
                         "): no condition or quantifier on this cycle can stop it");
    for (std::size_t f : path)
      note(d, edges_[f].file, ruleArgRange(*edges_[f].call, edges_[f].to),
           "'" + program_.symbols[edges_[f].from].name + "' calls '" + program_.symbols[edges_[f].to].name + "' here");
  }
}

void Analyzer::checkEmptySubtrees() {
  const std::size_t n = program_.symbols.size();
  std::vector<bool> mayRender(n, false);
  std::vector<SymbolId> queue;
  auto mark = [&](SymbolId rule) {
    if (rule != kNoSymbol && !mayRender[rule]) {
      mayRender[rule] = true;
      queue.push_back(rule);
    }
  };
  for (const auto& render : renders_) mark(render.rule);
  // A rule with a syntax error may have lost its render call.
  for (SymbolId id = 0; id < n; ++id)
    if (program_.symbols[id].kind == SymbolKind::Rule && program_.symbols[id].decl &&
        overlapsSyntaxError(program_.symbols[id].definition.file, program_.symbols[id].decl->range))
      mark(id);
  // A call of an unknown rule (already an error) may render anything.
  for (const auto& edge : edges_)
    if (edge.to == kNoSymbol) mark(edge.from);
  Groups callers;  // per rule: the edges into it (an unknown callee is left out: kNoSymbol >= n)
  callers.build(n, edges_.size(), [&](std::size_t e) { return edges_[e].to; });
  for (std::size_t head = 0; head < queue.size(); ++head)
    for (std::size_t e : callers[queue[head]]) mark(edges_[e].from);
  for (const auto& edge : edges_) {
    if (edge.to == kNoSymbol || mayRender[edge.to]) continue;
    const std::string& name = program_.symbols[edge.to].name;
    report(codes::EmptyContainerSubtree, edge.file, ruleArgRange(*edge.call, edge.to),
           "the container made for rule '" + name + "' renders nothing: neither '" + name +
               "' nor any rule it calls renders a model");
  }
}

void Analyzer::checkUnused() {
  // A render of an unknown model may render any model, an unknown variable use any attribute.
  const bool unknownRender =
      std::any_of(renders_.begin(), renders_.end(), [](const RenderSite& r) { return r.model == kNoSymbol; });
  for (SymbolId id = 0; id < program_.symbols.size(); ++id) {
    const Symbol& s = program_.symbols[id];
    if ((s.kind == SymbolKind::Model || s.kind == SymbolKind::Attribute) && mentionedInBrokenText(s.name)) continue;
    if (s.kind == SymbolKind::Model && renderCountOfModel_[id] == 0) {
      if (unknownRender) continue;
      report(codes::UnusedModel, s.definition.file, s.definition.range,
             "model '" + s.name + "' is never rendered" +
                 (s.uses.empty() ? std::string() : std::string(" (no render(") + s.name + ") anywhere)"));
    } else if (s.kind == SymbolKind::Attribute && s.origin == AttrOrigin::Declared && s.uses.empty() &&
               unknownVariables_ == 0 && s.name != "width" && s.name != "height" && s.name != "length" && !knownShapeKeys_.count(s.name)) {
      // The sizes are read by the root container, and an attribute named like a shape key weights
      // that key in every part, even when no rule names them.
      report(codes::UnusedAttribute, s.definition.file, s.definition.range,
             "attribute '" + s.name + "' is never used");
    }
  }
}

// Rule-level approximation of "rendered in this container or an ancestor": a model counts as
// rendered above a rule when every path from start to the rule passes a rule that renders it
// (conditional renders count). `available[r]` is that set, as a bitset over the models.
void Analyzer::checkSnapOrder() {
  if (snaps_.empty() || !startIsValid_) return;
  const std::size_t n = program_.symbols.size();
  std::vector<std::uint32_t> bitOfModel(n, ~0u);
  std::uint32_t models = 0;
  for (SymbolId id = 0; id < n; ++id)
    if (program_.symbols[id].kind == SymbolKind::Model) bitOfModel[id] = models++;
  const std::size_t words = (models + 63) / 64;
  if (words == 0) return;
  auto bits = [&](std::vector<std::uint64_t>& set, SymbolId rule) { return set.data() + rule * words; };
  std::vector<std::uint64_t> renderedIn(n * words, 0), available(n * words, ~std::uint64_t{0});
  for (const auto& render : renders_) {
    if (render.rule == kNoSymbol) continue;
    if (render.model == kNoSymbol)  // an unknown model may be any of them
      std::fill_n(bits(renderedIn, render.rule), words, ~std::uint64_t{0});
    else
      bits(renderedIn, render.rule)[bitOfModel[render.model] / 64] |= std::uint64_t{1} << (bitOfModel[render.model] % 64);
  }
  std::fill_n(bits(available, program_.start), words, 0);

  // Sets only shrink, so the work list terminates; each rule is revisited only when a caller's set changed.
  std::vector<SymbolId> work{program_.start};
  std::vector<bool> queued(n, false), visited(n, false);
  queued[program_.start] = visited[program_.start] = true;
  std::vector<std::uint64_t> flowing(words);
  for (std::size_t head = 0; head < work.size(); ++head) {
    const SymbolId from = work[head];
    queued[from] = false;
    for (std::size_t w = 0; w < words; ++w) flowing[w] = bits(available, from)[w] | bits(renderedIn, from)[w];
    for (std::size_t e : outEdges_[from]) {
      const SymbolId to = edges_[e].to;
      // The start's own top level has nothing above it; an unknown callee has no snaps to check.
      if (to == program_.start || to == kNoSymbol) continue;
      bool changed = false;
      std::uint64_t* target = bits(available, to);
      for (std::size_t w = 0; w < words; ++w) {
        const std::uint64_t next = target[w] & flowing[w];
        changed = changed || next != target[w];
        target[w] = next;
      }
      if ((changed || !visited[to]) && !queued[to]) {
        queued[to] = visited[to] = true;
        work.push_back(to);
      }
    }
    if (work.size() > 64 * n + 64) break;  // cannot happen (sets shrink); a guard against a bug hanging a tool
  }

  for (const auto& snap : snaps_) {
    if (snap.rule == kNoSymbol || !program_.reachable[snap.rule] || !snap.anchorArg) continue;
    const SymbolId model = snap.call->model;
    const std::uint32_t bit = bitOfModel[model];
    const std::uint64_t mask = std::uint64_t{1} << (bit % 64);
    if ((bits(renderedIn, snap.rule)[bit / 64] | bits(available, snap.rule)[bit / 64]) & mask) continue;
    const std::string& name = program_.symbols[model].name;
    auto& d = report(codes::SnapToUnrenderedModel, snap.file, snap.anchorArg->range,
                     "snap to '" + name + "." + snap.anchorArg->member + "', but model '" + name +
                         "' is not rendered in this container or an ancestor on every path from start; render(" + name +
                         ") in rule '" + program_.symbols[snap.rule].name + "' or in every rule that leads to it");
    for (const auto& render : renders_)
      if (render.model == model && render.rule != kNoSymbol) {
        note(d, render.file, render.call->range,
             "'" + name + "' is rendered here, in rule '" + program_.symbols[render.rule].name + "'");
        break;
      }
  }
}

}  // namespace mcl::detail

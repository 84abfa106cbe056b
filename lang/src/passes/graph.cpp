// The graph pass: reachability from start (MCL101, which also fills Program::reachable), cycles
// nothing can stop (MCL017), subtrees that render nothing (MCL110) and snapping to a model that is
// not rendered above (MCL108). Each check is linear in rules + calls.
#include <algorithm>
#include <deque>
#include <map>

#include "analysis_internal.h"
#include "passes/pass.h"

namespace mcl::detail {

namespace {

void checkReachability(PassContext& cx) {
  Program& program = cx.program;
  const Facts& facts = cx.facts;
  program.reachable.assign(program.symbols.size(), false);
  if (!facts.startIsValid) return;  // without a start every rule would be "unreachable": MCL009 says it
  std::vector<SymbolId> queue{program.start};
  program.reachable[program.start] = true;
  // A reachable call of an unknown rule may reach any rule; so may a reachable rule whose text a
  // syntax error cost (the call lost, or the header broken, may have named any rule).
  bool reachesUnknown = false;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Symbol& rule = program.symbols[queue[head]];
    if (rule.decl && facts.overlapsSyntaxError(rule.definition.file, rule.decl->range)) reachesUnknown = true;
    for (std::size_t e : facts.outEdges[queue[head]]) {
      const SymbolId to = facts.edges[e].to;
      if (to == kNoSymbol) {
        reachesUnknown = true;
      } else if (!program.reachable[to]) {
        program.reachable[to] = true;
        queue.push_back(to);
      }
    }
  }
  if (reachesUnknown) return;
  const std::string& startName = program.symbols[program.start].name;
  for (SymbolId id = 0; id < program.symbols.size(); ++id) {
    const Symbol& s = program.symbols[id];
    if (s.kind != SymbolKind::Rule || program.reachable[id] || facts.mentionedInBrokenText(s.name)) continue;
    cx.report(codes::UnreachableRule, s.definition.file, s.definition.range,
              "rule '" + s.name + "' is not reachable from start rule '" + startName + "'");
  }
}

// Tarjan's strongly connected components over the calls that nothing can prevent, iteratively so
// that a 10 000-rule chain cannot overflow the stack. A component with a cycle recurses forever.
void checkCycles(PassContext& cx) {
  Program& program = cx.program;
  const Facts& facts = cx.facts;
  const std::size_t n = program.symbols.size();
  auto forcedEdge = [](const CallEdge& e) { return !e.mayBeSkipped && e.to != kNoSymbol; };
  if (std::none_of(facts.edges.begin(), facts.edges.end(), forcedEdge)) return;
  Groups forced;  // unstoppable edges of known rules per rule
  forced.build(n, facts.edges.size(), [&](std::size_t e) { return forcedEdge(facts.edges[e]) ? facts.edges[e].from : n; });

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
        const SymbolId w = facts.edges[out.begin()[frame.next++]].to;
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
  for (std::size_t e = 0; e < facts.edges.size(); ++e) {
    const CallEdge& edge = facts.edges[e];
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
          const SymbolId w = facts.edges[f].to;
          if (seen[w] || component[w] != c) continue;
          seen[w] = true;
          via[w] = f;
          queue.push_back(w);
        }
      }
      for (SymbolId v = edge.from; v != edge.to && via[v] != SIZE_MAX; v = facts.edges[via[v]].from) path.push_back(via[v]);
      std::reverse(path.begin(), path.end());
    }
    std::string chain = program.symbols[edge.from].name + " -> " + program.symbols[edge.to].name;
    for (std::size_t f : path) chain += " -> " + program.symbols[facts.edges[f].to].name;
    auto& d = cx.report(codes::UnstoppableRecursion, edge.file, ruleArgRange(*edge.call, edge.to),
                        "rule '" + program.symbols[edge.from].name + "' recurses without end (" + chain +
                            "): no condition or quantifier on this cycle can stop it");
    for (std::size_t f : path)
      cx.note(d, facts.edges[f].file, ruleArgRange(*facts.edges[f].call, facts.edges[f].to),
              "'" + program.symbols[facts.edges[f].from].name + "' calls '" + program.symbols[facts.edges[f].to].name + "' here");
  }
}

void checkEmptySubtrees(PassContext& cx) {
  Program& program = cx.program;
  const Facts& facts = cx.facts;
  const std::size_t n = program.symbols.size();
  std::vector<bool> mayRender(n, false);
  std::vector<SymbolId> queue;
  auto mark = [&](SymbolId rule) {
    if (rule != kNoSymbol && !mayRender[rule]) {
      mayRender[rule] = true;
      queue.push_back(rule);
    }
  };
  for (const auto& render : facts.renders)
    if (!render.argument) mark(render.rule);
  // A rule with a syntax error may have lost its render call.
  for (SymbolId id = 0; id < n; ++id)
    if (program.symbols[id].kind == SymbolKind::Rule && program.symbols[id].decl &&
        facts.overlapsSyntaxError(program.symbols[id].definition.file, program.symbols[id].decl->range))
      mark(id);
  // A call of an unknown rule (already an error) may render anything.
  for (const auto& edge : facts.edges)
    if (edge.to == kNoSymbol) mark(edge.from);
  Groups callers;  // per rule: the edges into it (an unknown callee is left out: kNoSymbol >= n)
  callers.build(n, facts.edges.size(), [&](std::size_t e) { return facts.edges[e].to; });
  for (std::size_t head = 0; head < queue.size(); ++head)
    for (std::size_t e : callers[queue[head]]) mark(facts.edges[e].from);
  for (const auto& edge : facts.edges) {
    if (edge.to == kNoSymbol || mayRender[edge.to]) continue;
    const std::string& name = program.symbols[edge.to].name;
    cx.report(codes::EmptyContainerSubtree, edge.file, ruleArgRange(*edge.call, edge.to),
              "the container made for rule '" + name + "' renders nothing: neither '" + name +
                  "' nor any rule it calls renders a model");
  }
}

// Rule-level approximation of "rendered in this container or an ancestor": a model counts as
// rendered above a rule when every path from start to the rule passes a rule that renders it
// (conditional renders count). `available[r]` is that set, as a bitset over the models.
void checkSnapOrder(PassContext& cx) {
  Program& program = cx.program;
  const Facts& facts = cx.facts;
  if (facts.snaps.empty() || !facts.startIsValid) return;
  const std::size_t n = program.symbols.size();
  std::vector<std::uint32_t> bitOfModel(n, ~0u);
  std::uint32_t models = 0;
  for (SymbolId id = 0; id < n; ++id)
    if (program.symbols[id].kind == SymbolKind::Model) bitOfModel[id] = models++;
  const std::size_t words = (models + 63) / 64;
  if (words == 0) return;
  auto bits = [&](std::vector<std::uint64_t>& set, SymbolId rule) { return set.data() + rule * words; };
  std::vector<std::uint64_t> renderedIn(n * words, 0), available(n * words, ~std::uint64_t{0});
  for (const auto& render : facts.renders) {
    if (render.rule == kNoSymbol || render.argument) continue;
    if (render.model == kNoSymbol)  // an unknown model may be any of them
      std::fill_n(bits(renderedIn, render.rule), words, ~std::uint64_t{0});
    else
      bits(renderedIn, render.rule)[bitOfModel[render.model] / 64] |= std::uint64_t{1} << (bitOfModel[render.model] % 64);
  }
  std::fill_n(bits(available, program.start), words, 0);

  // Sets only shrink, so the work list terminates; each rule is revisited only when a caller's set changed.
  std::vector<SymbolId> work{program.start};
  std::vector<bool> queued(n, false), visited(n, false);
  queued[program.start] = visited[program.start] = true;
  std::vector<std::uint64_t> flowing(words);
  for (std::size_t head = 0; head < work.size(); ++head) {
    const SymbolId from = work[head];
    queued[from] = false;
    for (std::size_t w = 0; w < words; ++w) flowing[w] = bits(available, from)[w] | bits(renderedIn, from)[w];
    for (std::size_t e : facts.outEdges[from]) {
      const SymbolId to = facts.edges[e].to;
      // The start's own top level has nothing above it; an unknown callee has no snaps to check.
      if (to == program.start || to == kNoSymbol) continue;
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

  auto hasModel = [&](std::vector<std::uint64_t>& set, SymbolId rule, SymbolId model) {
    const std::uint32_t bit = bitOfModel[model];
    return (bits(set, rule)[bit / 64] >> (bit % 64)) & 1u;
  };
  std::map<std::pair<SymbolId, std::uint32_t>, std::vector<ModelArrival>> arrivals;
  bool arrivalsMade = false;
  for (const auto& snap : facts.snaps) {
    if (snap.rule == kNoSymbol || !program.reachable[snap.rule] || !snap.anchorArg) continue;
    const SymbolId model = snap.call->model;
    if (model == kNoSymbol) {  // `cabin.front`: every model that can reach the parameter
      if (!arrivalsMade) arrivals = modelsReachingParameters(program);
      arrivalsMade = true;
      const auto reaching = arrivals.find({snap.rule, snap.call->modelParameter});
      if (reaching == arrivals.end()) continue;
      for (const ModelArrival& a : reaching->second) {
        if (!program.reachable[a.caller]) continue;
        // Rendered above the snap: in its rule or above it, in the caller's container or above
        // it, or in a rule between that passes the model on.
        bool above = hasModel(renderedIn, snap.rule, a.model) || hasModel(available, snap.rule, a.model) ||
                     hasModel(renderedIn, a.caller, a.model) || hasModel(available, a.caller, a.model);
        for (SymbolId via : a.via) above = above || hasModel(renderedIn, via, a.model);
        if (above) continue;
        const std::string& name = program.symbols[a.model].name;
        const std::string& caller = program.symbols[a.caller].name;
        auto& d = cx.report(codes::SnapToUnrenderedModel, a.argument.file, a.argument.range,
                            "model '" + name + "', passed here, is snapped to as '" + snap.anchorArg->name + "." +
                                snap.anchorArg->member + "' in rule '" + program.symbols[snap.rule].name +
                                "', but is not rendered in that container or an ancestor; render(" + name +
                                ") in rule '" + caller + "' or in the rule that snaps");
        cx.note(d, snap.file, snap.anchorArg->range(), "the snap is here, as " + snap.anchorArg->name + "." + snap.anchorArg->member);
      }
      continue;
    }
    const std::uint32_t bit = bitOfModel[model];
    const std::uint64_t mask = std::uint64_t{1} << (bit % 64);
    if ((bits(renderedIn, snap.rule)[bit / 64] | bits(available, snap.rule)[bit / 64]) & mask) continue;
    const std::string& name = program.symbols[model].name;
    auto& d = cx.report(codes::SnapToUnrenderedModel, snap.file, snap.anchorArg->range(),
                        "snap to '" + name + "." + snap.anchorArg->member + "', but model '" + name +
                            "' is not rendered in this container or an ancestor on every path from start; render(" + name +
                            ") in rule '" + program.symbols[snap.rule].name + "' or in every rule that leads to it");
    for (const auto& render : facts.renders)
      if (render.model == model && render.rule != kNoSymbol && !render.argument) {
        cx.note(d, render.file, render.call->range,
                "'" + name + "' is rendered here, in rule '" + program.symbols[render.rule].name + "'");
        break;
      }
  }
}

}  // namespace

void runGraphPass(PassContext& cx) {
  checkReachability(cx);
  checkCycles(cx);
  checkEmptySubtrees(cx);
  checkSnapOrder(cx);  // reads Program::reachable
}

}  // namespace mcl::detail

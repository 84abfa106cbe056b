// The models pass: what needs part metadata after resolution, the shape-key gap check (MCL106).
// Without a ModelProvider it reports nothing.
#include <algorithm>
#include <map>
#include <unordered_set>

#include "analysis_internal.h"
#include "passes/pass.h"

namespace mcl::detail {

namespace {

constexpr std::size_t kMaxLevels = 4, kMaxRules = 256;

// The renders at the first level of `rule`'s subtree that renders anything (the rule itself, else
// the rules it calls, ...), bounded so that the check stays linear.
std::vector<std::size_t> firstRenderingLevel(const Facts& facts, SymbolId rule) {
  std::vector<SymbolId> level{rule}, seen{rule};
  std::vector<std::size_t> rendered;
  // A call of an unknown rule may render at the next level, which is then the last one looked at.
  bool lastLevel = false;
  for (std::size_t depth = 0; depth < kMaxLevels && !level.empty() && rendered.empty(); ++depth) {
    std::vector<SymbolId> next;
    bool unknownCallee = false;
    for (SymbolId r : level) {
      for (std::size_t k : facts.rendersOfRule[r]) rendered.push_back(k);
      for (std::size_t e : facts.outEdges[r]) {
        const SymbolId to = facts.edges[e].to;
        if (to == kNoSymbol) {
          unknownCallee = true;
        } else if (seen.size() < kMaxRules && std::find(seen.begin(), seen.end(), to) == seen.end()) {
          seen.push_back(to);
          next.push_back(to);
        }
      }
    }
    if (lastLevel) break;
    lastLevel = unknownCallee;
    level = std::move(next);
  }
  return rendered;
}

// MCL106 for one snap to `anchored`.anchor: reported at `at` (the anchor argument, or for a model
// parameter the argument that passes the model, with a note at the anchor argument).
void checkGap(PassContext& cx, const SnapSite& snap, SymbolId anchored, SourceLocation at) {
  const Program& program = cx.program;
  const Facts& facts = cx.facts;
  const ast::Call& call = *snap.call;
  const Symbol& model = program.symbols[anchored];
  if (!model.info || model.info->status != ModelInfo::Status::Ok) return;
  const AnchorInfo* anchor = model.info->findAnchor(call.anchor);
  if (!anchor || anchor->keysMovingRegion.empty()) return;
  std::unordered_set<SymbolId> done;
  for (std::size_t r : firstRenderingLevel(facts, call.rule)) {
    const RenderSite& render = facts.renders[r];
    if (render.model == kNoSymbol || render.model == anchored || !done.insert(render.model).second) continue;
    const Symbol& part = program.symbols[render.model];
    if (!part.info || part.info->status != ModelInfo::Status::Ok) continue;
    std::vector<std::string> missing;
    for (const auto& key : anchor->keysMovingRegion)
      if (!part.info->hasShapeKey(key)) missing.push_back(key);
    if (missing.empty()) continue;
    const bool one = missing.size() == 1;
    auto& d = cx.report(codes::ShapeKeyGap, at.file, at.range,
                        std::string(one ? "shape key " : "shape keys ") + joinQuoted(missing) + (one ? " moves" : " move") +
                            " anchor '" + call.anchor + "' of model '" + model.name + "', but model '" + part.name +
                            "', snapped there, has no key of that name: a gap opens when " +
                            (one ? "it changes" : "they change"));
    if (at.range != snap.anchorArg->range() || at.file != snap.file)
      cx.note(d, snap.file, snap.anchorArg->range(), "the snap is here, as " + snap.anchorArg->name + "." + snap.anchorArg->member);
    cx.note(d, render.file, render.call->range, "'" + part.name + "' is rendered here");
  }
}

}  // namespace

// For each snap_container(..., A.anchor, R): the models rendered at the first level of R's subtree
// that renders anything must have every shape key that moves the anchor's region. A snap to
// `m.anchor` of a model parameter is checked for every model that can reach `m`.
void runModelsPass(PassContext& cx) {
  const Program& program = cx.program;
  if (!cx.options.models) return;
  std::map<std::pair<SymbolId, std::uint32_t>, std::vector<ModelArrival>> arrivals;
  bool arrivalsMade = false;
  for (const auto& snap : cx.facts.snaps) {
    if (snap.call->rule == kNoSymbol || !snap.anchorArg) continue;
    if (snap.call->model != kNoSymbol) {
      checkGap(cx, snap, snap.call->model, {snap.file, snap.anchorArg->range()});
      continue;
    }
    if (!arrivalsMade) arrivals = modelsReachingParameters(program);
    arrivalsMade = true;
    const auto reaching = arrivals.find({snap.rule, snap.call->modelParameter});
    if (reaching == arrivals.end()) continue;
    std::unordered_set<SymbolId> checked;  // one finding per model, at the first call passing it
    for (const ModelArrival& a : reaching->second)
      if (checked.insert(a.model).second) checkGap(cx, snap, a.model, a.argument);
  }
}

}  // namespace mcl::detail

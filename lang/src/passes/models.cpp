// The models pass: what needs part metadata after resolution, the shape-key gap check (MCL106).
// Without a ModelProvider it reports nothing.
#include <algorithm>
#include <unordered_set>

#include "analysis_internal.h"
#include "passes/pass.h"

namespace mcl::detail {

// For each snap_container(..., A.anchor, R): the models rendered at the first level of R's subtree
// that renders anything (R itself, else the rules it calls, ...), bounded so that the check stays
// linear, must have every shape key that moves the anchor's region.
void runModelsPass(PassContext& cx) {
  const Program& program = cx.program;
  const Facts& facts = cx.facts;
  if (!cx.options.models) return;
  constexpr std::size_t kMaxLevels = 4, kMaxRules = 256;
  for (const auto& snap : facts.snaps) {
    const ast::Call& call = *snap.call;
    if (call.rule == kNoSymbol || !snap.anchorArg) continue;
    const Symbol& anchored = program.symbols[call.model];
    if (!anchored.info || anchored.info->status != ModelInfo::Status::Ok) continue;
    const AnchorInfo* anchor = anchored.info->findAnchor(call.anchor);
    if (!anchor || anchor->keysMovingRegion.empty()) continue;

    std::vector<SymbolId> level{call.rule}, seen{call.rule};
    std::vector<std::size_t> rendered;
    // A call of an unknown rule may render at the next level, which is then the last one looked at.
    bool lastLevel = false;
    for (std::size_t depth = 0; depth < kMaxLevels && !level.empty() && rendered.empty(); ++depth) {
      std::vector<SymbolId> next;
      bool unknownCallee = false;
      for (SymbolId rule : level) {
        for (std::size_t r : facts.rendersOfRule[rule]) rendered.push_back(r);
        for (std::size_t e : facts.outEdges[rule]) {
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

    std::unordered_set<SymbolId> done;
    for (std::size_t r : rendered) {
      const RenderSite& render = facts.renders[r];
      if (render.model == kNoSymbol || render.model == call.model || !done.insert(render.model).second) continue;
      const Symbol& part = program.symbols[render.model];
      if (!part.info || part.info->status != ModelInfo::Status::Ok) continue;
      std::vector<std::string> missing;
      for (const auto& key : anchor->keysMovingRegion)
        if (!part.info->hasShapeKey(key)) missing.push_back(key);
      if (missing.empty()) continue;
      const bool one = missing.size() == 1;
      auto& d = cx.report(codes::ShapeKeyGap, snap.file, snap.anchorArg->range,
                          std::string(one ? "shape key " : "shape keys ") + joinQuoted(missing) + (one ? " moves" : " move") +
                              " anchor '" + call.anchor + "' of model '" + anchored.name + "', but model '" + part.name +
                              "', snapped there, has no key of that name: a gap opens when " +
                              (one ? "it changes" : "they change"));
      cx.note(d, render.file, render.call->range, "'" + part.name + "' is rendered here");
    }
  }
}

}  // namespace mcl::detail

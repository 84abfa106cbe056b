// The unused pass: models never rendered (MCL102) and attributes never used (MCL103). What an
// error left unknown counts as a use of anything (analysis_internal.h, "unknown is not absent").
#include <algorithm>

#include "analysis_internal.h"
#include "passes/pass.h"

namespace mcl::detail {

void runUnusedPass(PassContext& cx) {
  Program& program = cx.program;
  const Facts& facts = cx.facts;
  // A render of an unknown model may render any model, an unknown variable use any attribute.
  const bool unknownRender =
      std::any_of(facts.renders.begin(), facts.renders.end(), [](const RenderSite& r) { return r.model == kNoSymbol && !r.parameter; });
  for (SymbolId id = 0; id < program.symbols.size(); ++id) {
    const Symbol& s = program.symbols[id];
    if ((s.kind == SymbolKind::Model || s.kind == SymbolKind::Attribute) && facts.mentionedInBrokenText(s.name)) continue;
    if (s.kind == SymbolKind::Model && facts.renderCountOfModel[id] == 0) {
      if (unknownRender) continue;
      cx.report(codes::UnusedModel, s.definition.file, s.definition.range,
                "model '" + s.name + "' is never rendered" +
                    (s.uses.empty() ? std::string() : std::string(" (no render(") + s.name + ") anywhere)"));
    } else if (s.kind == SymbolKind::Attribute && s.origin == AttrOrigin::Declared && s.uses.empty() &&
               facts.unknownVariables == 0 && s.name != "width" && s.name != "height" && s.name != "length" && s.name != "wear" && !facts.knownShapeKeys.count(s.name)) {
      // The sizes are read by the root container, and an attribute named like a shape key weights
      // that key in every part, even when no rule names them.
      cx.report(codes::UnusedAttribute, s.definition.file, s.definition.range,
                "attribute '" + s.name + "' is never used");
    }
  }
}

}  // namespace mcl::detail

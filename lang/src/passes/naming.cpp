// The naming pass: rules and models are Names, attributes are variables (MCL018), with a fix that
// renames the declaration and every use.
#include <cctype>

#include "analysis_internal.h"
#include "passes/pass.h"

namespace mcl::detail {

void runNamingPass(PassContext& cx) {
  const Program& program = cx.program;
  for (SymbolId id = 0; id < program.symbols.size(); ++id) {
    const Symbol& s = program.symbols[id];
    if (!s.decl || s.name.empty()) continue;
    const unsigned char first = static_cast<unsigned char>(s.name[0]);
    const bool upper = std::isupper(first) != 0;
    const bool wantUpper = s.kind != SymbolKind::Attribute;
    if (upper == wantUpper) continue;
    auto& d = cx.report(codes::WrongNameCase, s.definition.file, s.definition.range,
                        std::string(kindNoun(s.kind)) + " name '" + s.name + "' must start with " +
                            (wantUpper ? "an upper-case letter" : "a lower-case letter") +
                            (wantUpper ? " (names of rules and models are Names)" : " (attributes are variables)"));
    if (!std::isalpha(first)) continue;  // `_part` as a rule name: no letter whose case could change
    std::string fixed = s.name;
    fixed[0] = static_cast<char>(wantUpper ? std::toupper(first) : std::tolower(first));
    Fix fix{"rename to '" + fixed + "'", Applicability::Safe, {{s.definition, fixed}}};
    for (const auto& use : s.uses) fix.edits.push_back({use, fixed});
    // Renaming onto a name that is already taken would change what other references mean.
    if (program.lookup(s.kind, fixed) != kNoSymbol || findAlignment(fixed)) fix.applicability = Applicability::Unsafe;
    d.fixes.push_back(std::move(fix));
  }
}

}  // namespace mcl::detail

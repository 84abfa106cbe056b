// The naming pass: rules and models are Names, attributes are variables (MCL018), with a fix that
// renames the declaration and every use.
#include <cctype>

#include "analysis_internal.h"
#include "passes/pass.h"

namespace mcl::detail {

namespace {

void reportUpperCaseParameters(PassContext& cx, FileId file, const ast::RuleDecl& rule) {
  for (const auto& p : rule.params) {
    if (p.name.empty() || !std::isupper(static_cast<unsigned char>(p.name[0]))) continue;
    std::string fixed = p.name;
    fixed[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(fixed[0])));
    auto& d = cx.report(codes::WrongNameCase, file, p.nameRange,
                        "parameter name '" + p.name + "' must start with a lower-case letter (parameters are variables)");
    Fix fix{"rename to '" + fixed + "'", Applicability::Safe, {{{file, p.nameRange}, fixed}}};
    for (const auto& item : rule.items)
      for (const ast::Branch* b : {&item.then, item.otherwise ? &*item.otherwise : nullptr}) {
        if (!b) continue;
        for (const auto& arg : b->call.args)
          if (arg)
            ast::forEachExpr(*arg, [&](const ast::Expr& e) {
              if (e.name == p.name && (e.kind == ast::ExprKind::Name || e.kind == ast::ExprKind::Anchor))
                fix.edits.push_back({{file, e.nameRange()}, fixed});
            });
      }
    // The body may mean a model or rule of that name: renaming its uses is then a guess.
    if (cx.program.lookup(SymbolKind::Model, p.name) != kNoSymbol || cx.program.lookup(SymbolKind::Rule, p.name) != kNoSymbol)
      fix.applicability = Applicability::Unsafe;
    d.fixes.push_back(std::move(fix));
  }
}

}  // namespace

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
  // 1.2: parameters are variables. An upper-case one would be read as a model or rule name in
  // its body, so the rename changes its declaration and the body's names that spell it.
  for (const auto& tree : program.trees)
    for (const auto& decl : tree.decls)
      if (const auto* rule = ast::as<ast::RuleDecl>(*decl)) reportUpperCaseParameters(cx, tree.file, *rule);
}

}  // namespace mcl::detail

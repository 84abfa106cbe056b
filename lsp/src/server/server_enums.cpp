#include "server_enums.h"

#include "mcl/lang/codes.h"

#include <utility>

namespace mcl::lsp {

namespace {

template <class Enum, std::size_t N>
int numberOf(const std::pair<Enum, int> (&table)[N], Enum value, int fallback) {
  for (const auto& [e, number] : table)
    if (e == value) return number;
  return fallback;
}

}  // namespace

int severityNumber(Severity s) {
  static constexpr std::pair<Severity, int> table[] = {
      {Severity::Error, 1}, {Severity::Warning, 2}, {Severity::Info, 3}, {Severity::Hint, 4}};
  return numberOf(table, s, 1);
}

int completionKindNumber(CompletionKind k) {
  using K = CompletionKind;
  // LSP: 3 Function, 5 Field, 6 Variable, 7 Class, 10 Property, 14 Keyword, 15 Snippet,
  // 20 EnumMember, 25 TypeParameter.
  static constexpr std::pair<K, int> table[] = {
      {K::Rule, 3},       {K::Model, 7},    {K::Attribute, 6}, {K::ShapeKey, 6}, {K::Anchor, 10}, {K::Field, 5},
      {K::Alignment, 20}, {K::Function, 3}, {K::Keyword, 14},  {K::Snippet, 15}, {K::Type, 25},
      {K::Parameter, 6},  {K::EnumValue, 20}};
  return numberOf(table, k, 1);
}

int symbolKindNumber(SymbolCategory c) {
  using C = SymbolCategory;
  // LSP: 1 File, 5 Class, 12 Function, 13 Variable, 24 Event.
  static constexpr std::pair<C, int> table[] = {
      {C::Attribute, 13}, {C::Model, 5}, {C::Include, 1}, {C::Start, 24}, {C::Rule, 12}};
  return numberOf(table, c, 12);
}

bool isUnnecessaryCode(const std::string& code) {
  return code == codes::UnreachableRule.code() || code == codes::UnusedModel.code() || code == codes::UnusedAttribute.code();
}

std::vector<std::string> semanticTokenTypeNames() {
  // Indexed by TokenType: Rule, Model, Attribute, ShapeKey, Anchor, Field, Alignment, Builtin,
  // Function, Number, Variable, Comment, Parameter, EnumValue, EnumAttribute, Keyword.
  return {"function", "class",  "variable", "property",  "enumMember", "property", "enumMember", "macro",
          "function", "number", "variable", "comment",   "parameter",  "enumMember", "enum",     "keyword"};
}

std::vector<std::string> semanticTokenModifierNames() { return {"declaration", "defaultLibrary"}; }

}  // namespace mcl::lsp

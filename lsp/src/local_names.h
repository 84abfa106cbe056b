// MCL 1.2's names that are no symbols of the program: a rule's parameters (visible in that rule
// only) and the values of an enum attribute (declared in the attribute, used in comparisons).
// Hover, navigation, rename and highlighting find them here, from what the analysis resolved.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mcl/lang/analysis.h"

namespace mcl::lsp::local {

struct Occurrence {
  FileId file = kNoFile;
  TextRange range;
  bool isDefinition = false;
};

struct LocalName {
  enum class Kind { Parameter, EnumValue } kind = Kind::Parameter;
  std::string name;
  Occurrence where;  // the name under the cursor
  // Parameter: its rule, the file that declares the rule, and its position in the list.
  const ast::RuleDecl* rule = nullptr;
  FileId ruleFile = kNoFile;
  std::uint32_t parameter = ast::kNoIndex;
  // EnumValue: the enum attribute and the value's index among its values.
  SymbolId attribute = kNoSymbol;
  std::uint32_t value = ast::kNoIndex;
};

// The parameter or enum value whose declaration or use covers `offset` (a cursor right after a
// name counts), or nothing.
std::optional<LocalName> localNameAt(const Program& program, FileId file, std::uint32_t offset);

// The declaration first, then every use in source order: a parameter's within its rule, an enum
// value's in every file of the program (the enum's default counts as a use).
std::vector<Occurrence> occurrencesOf(const Program& program, const LocalName& name);

// `(model cabin, int doors)`: a rule's parameter list as written in signatures.
std::string parameterList(const ast::RuleDecl& rule);
// The rule declaration a rule symbol names, or null.
const ast::RuleDecl* ruleDeclOf(const Symbol* rule);

// Comments between the previous parameter (or the list's '(') and this one: the parameter's
// documentation in a parameter list written over several lines.
std::string parameterDoc(const Program& program, const LocalName& parameter);

}  // namespace mcl::lsp::local

namespace mcl::lsp::local {

// Hover text (markdown) of a parameter or an enum value.
std::string hoverText(const Program& program, const LocalName& name);
// Why `newName` cannot replace the name, or empty when it can.
std::string renameRefusal(const Program& program, const LocalName& name, const std::string& newName);
// `sedan | coupe | wagon`: an enum attribute's values.
std::string enumValueList(const Symbol& attribute);

}  // namespace mcl::lsp::local

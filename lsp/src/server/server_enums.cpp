#include "server_enums.h"

namespace mcl::lsp {

int severityNumber(Severity s) {
  switch (s) {
    case Severity::Error: return 1;
    case Severity::Warning: return 2;
    case Severity::Info: return 3;
    case Severity::Hint: return 4;
  }
  return 1;
}

int completionKindNumber(CompletionKind k) {
  switch (k) {
    case CompletionKind::Rule: return 3;        // Function
    case CompletionKind::Model: return 7;       // Class
    case CompletionKind::Attribute: return 6;   // Variable
    case CompletionKind::ShapeKey: return 6;
    case CompletionKind::Anchor: return 10;     // Property
    case CompletionKind::Field: return 5;       // Field
    case CompletionKind::Alignment: return 20;  // EnumMember
    case CompletionKind::Function: return 3;
    case CompletionKind::Keyword: return 14;
    case CompletionKind::Snippet: return 15;
    case CompletionKind::Type: return 25;       // TypeParameter
  }
  return 1;
}

int symbolKindNumber(SymbolCategory c) {
  switch (c) {
    case SymbolCategory::Attribute: return 13;  // Variable
    case SymbolCategory::Model: return 5;       // Class
    case SymbolCategory::Include: return 1;     // File
    case SymbolCategory::Start: return 24;      // Event
    case SymbolCategory::Rule: return 12;       // Function
  }
  return 12;
}

bool isUnnecessaryCode(const std::string& code) { return code == "MCL101" || code == "MCL102" || code == "MCL103"; }

std::vector<std::string> semanticTokenTypeNames() {
  // Indexed by TokenType: Rule, Model, Attribute, ShapeKey, Anchor, Field, Alignment, Builtin,
  // Function, Number, Variable, Comment.
  return {"function", "class", "variable", "property", "enumMember", "property",
          "enumMember", "macro", "function", "number", "variable", "comment"};
}

std::vector<std::string> semanticTokenModifierNames() { return {"declaration", "defaultLibrary"}; }

}  // namespace mcl::lsp

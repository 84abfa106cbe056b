// The LSP numbers and names for the Workspace's enums: what each kind of ours is called on the wire.
#pragma once
#include <string>
#include <vector>

#include "mcl/lsp/workspace.h"

namespace mcl::lsp {

int severityNumber(Severity s);                 // DiagnosticSeverity
int completionKindNumber(CompletionKind k);     // CompletionItemKind
int symbolKindNumber(SymbolCategory c);         // SymbolKind
// The findings an editor greys out (DiagnosticTag.Unnecessary): unused declarations.
bool isUnnecessaryCode(const std::string& code);
inline constexpr int kTagUnnecessary = 1;
inline constexpr int kHighlightRead = 2, kHighlightWrite = 3;  // DocumentHighlightKind
// The semantic-token legend, in the order of TokenType and of the TokenModifier bits.
std::vector<std::string> semanticTokenTypeNames();
std::vector<std::string> semanticTokenModifierNames();

}  // namespace mcl::lsp

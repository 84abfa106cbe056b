// A recursive-descent parser for declarations that are well-formed. It reads the hand lexer's
// tokens straight into the AST, which is what makes parsing fast; anything it does not accept
// exactly as grammar/MCL.g4 defines it goes to the ANTLR parser, which reports and recovers.
// The grammar stays the definition of the language: a differential test holds both paths to
// the same tree on every rule file of the repository, the fuzz corpus and generated programs.
#pragma once
#include <memory>
#include <string_view>
#include <vector>

#include "lexer.h"
#include "mcl/lang/ast.h"

namespace mcl::detail {

// `tokens` (no comments, offsets into `text`) must form exactly one declaration. Returns null
// when they do not, or when building the AST would need a diagnostic (a missing comma between
// arguments, an item without '?'); the caller then parses the chunk with ANTLR.
std::unique_ptr<ast::Decl> parseWellFormedDeclaration(std::string_view text, const std::vector<lexer::Token>& tokens);

}  // namespace mcl::detail

// Internal to the parser: the ANTLR side of it — plain-words syntax errors (syntax_errors.cpp)
// and the parse tree → AST builder (parse_tree_builder.cpp), used by parseChunk for a chunk the
// direct parser does not accept.
#pragma once
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "MCLLexer.h"
#include "MCLParser.h"
#include "antlr4-runtime.h"
#include "lexer.h"
#include "parser_internal.h"

namespace mcl::parser_detail {

struct SyntaxSink {
  FileId file = kNoFile;
  std::vector<Diagnostic>* out = nullptr;
  std::uint32_t chunkEnd = 0;

  TextRange rangeOf(antlr4::Token* token) const {
    if (!token || token->getType() == antlr4::Token::EOF) return {chunkEnd, chunkEnd};
    // A token conjured by error recovery has no text; callers that know a better place say so
    // (see AstBuilder::tokenAfter), this keeps any other use inside the file.
    if (token->getStartIndex() == INVALID_INDEX) return {chunkEnd, chunkEnd};
    // Token indices are byte offsets (see parseChunk).
    std::uint32_t b = static_cast<std::uint32_t>(token->getStartIndex());
    std::uint32_t e = static_cast<std::uint32_t>(token->getStopIndex() + 1);
    return {b, std::max(b, e)};
  }
  void report(TextRange range, std::string message, std::vector<Fix> fixes = {}) {
    out->push_back(syntaxError(file, range, std::move(message), std::move(fixes)));
  }
};

// How a token is shown in a message: quoted and shortened, or "the end of the declaration".
std::string tokenDisplay(antlr4::Token* token);

// The error strategy of the second, reporting parse: every error in plain words into `sink`.
std::shared_ptr<antlr4::ANTLRErrorStrategy> plainErrorStrategy(SyntaxSink& sink);

// Reports what the lexer could not read and decides what the parser sees instead: an
// unterminated string parses as a string, a stray character is dropped (0).
std::uint32_t reportLexicalError(const lexer::Token& token, std::string_view text, SyntaxSink& sink);

// The AST of a declaration the ANTLR parser read; syntax errors that only the tree shows
// (a missing comma, an item without '?') are appended to `extra`.
std::unique_ptr<ast::Decl> buildDeclaration(const SyntaxSink& sink, std::string_view text,
                                            grammar::MCLParser::DeclarationContext* declaration,
                                            std::vector<Diagnostic>& extra);

}  // namespace mcl::parser_detail

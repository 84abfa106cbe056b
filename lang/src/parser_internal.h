// Internal to the parser: what its parts share. parser.cpp lexes and parses each declaration
// chunk (direct parser first, then ANTLR) and assembles the file; parser_chunks.cpp cuts the text
// into chunks and re-cuts it after an edit; reparse.cpp takes the unchanged chunks of an earlier
// parse over; the ANTLR side (antlr_support.h) reports syntax errors in plain words
// (syntax_errors.cpp) and turns a parse tree into the AST (parse_tree_builder.cpp).
#pragma once
#include <cstdint>
#include <string_view>
#include <vector>

#include "mcl/lang/ast.h"
#include "mcl/lang/diagnostic.h"
#include "mcl/lang/parser.h"

namespace mcl::parser_detail {

struct ChunkResult {
  std::vector<std::unique_ptr<ast::Decl>> decls;
  std::vector<ast::Comment> comments;
  std::vector<Diagnostic> diagnostics;
};

// Lexes and parses the chunk `text.substr(chunk)`; every range is a byte offset into `text`.
ChunkResult parseChunk(FileId file, std::string_view text, TextRange chunk, bool directParser);

// Doc comments (of the declarations [firstDoc, endDoc): reparse() keeps the others'), and the
// cap on syntax errors per file with its note.
void assemble(ParseResult& result, std::string_view text, const ParseOptions& options, std::size_t firstDoc = 0,
              std::size_t endDoc = ~std::size_t{0});

// The chunks of `text`, given those of `earlierText`: the chunks before the first changed byte
// are kept, the text is split again from there until a boundary meets an earlier one in the
// unchanged end, and the chunks after it are the earlier ones, moved.
std::vector<TextRange> resplit(std::string_view text, std::string_view earlierText, const std::vector<ParsedChunk>& earlier);

// A syntax error (MCL001) at `range`.
Diagnostic syntaxError(FileId file, TextRange range, std::string message, std::vector<Fix> fixes = {});

}  // namespace mcl::parser_detail

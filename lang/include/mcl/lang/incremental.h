// Re-parsing for editors. A file is a sequence of declaration chunks (see splitDeclarations); an
// edit changes a run of them, and only that run is lexed and parsed again (reparse). The result
// equals mcl::parse() on the same text.
#pragma once
#include <string_view>
#include <vector>

#include "mcl/lang/parser.h"

namespace mcl {

// Byte ranges covering `text` without gaps: each ends after a ';' or just before a token that
// can only start a new declaration (`attr`, `model`, `include`, `start`, `Name ->`).
std::vector<TextRange> splitDeclarations(std::string_view text);

// The parse of a file's earlier text, handed back to parse its next text. Declarations whose
// chunk is unchanged (and had no syntax error) are moved out of `tree` into the new parse, their
// ranges shifted to the new text, instead of being parsed again; `tree` keeps the rest. Moved
// declarations keep what analysis filled in; the caller decides whether that still holds.
struct EarlierParse {
  std::string_view text;
  ast::File* tree = nullptr;
  const std::vector<ParsedChunk>* chunks = nullptr;  // its ParseResult::chunks
};

// Equals parse(file, text, options) in tree, comments, findings and chunks; lists in `reused`
// what it took over. Without an earlier tree it is parse().
ParseResult reparse(FileId file, std::string_view text, EarlierParse earlier, const ParseOptions& options = {});

}  // namespace mcl

// The canonical layout of MCL source, used by `mcl-fmt` and the language server's formatting.
// It only changes whitespace between tokens: every token and every comment is kept, so the AST
// of the result equals the AST of the input, and formatting a formatted file changes nothing.
#pragma once
#include <optional>
#include <string>
#include <string_view>

#include "mcl/lang/source.h"

namespace mcl {

struct FormatOptions {
  unsigned maxLineLength = 100;  // a rule longer than this puts each item on its own line
  unsigned indent = 4;           // indentation of items of a broken rule
};

// The formatted text, or nullopt when `text` has syntax errors (nothing is guessed).
std::optional<std::string> formatSource(std::string_view text, const FormatOptions& options = {});

// Formats only the declarations that overlap `range`; the rest of the text stays byte for byte.
// Returns the replacement for the returned range (covering whole declarations).
struct RangeFormat {
  TextRange range;
  std::string newText;
};
std::optional<RangeFormat> formatRange(std::string_view text, TextRange range, const FormatOptions& options = {});

}  // namespace mcl

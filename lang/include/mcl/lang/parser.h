// Text → syntax tree. Never fails: a broken file yields a tree of what could be read and MCL001s.
#pragma once
#include <string_view>
#include <vector>

#include "mcl/lang/ast.h"
#include "mcl/lang/diagnostic.h"

namespace mcl {

struct ParseOptions {
  std::size_t maxSyntaxErrors = 50;  // per file; one note says how many more were dropped
};

struct ParseResult {
  ast::File tree;
  std::vector<Diagnostic> diagnostics;  // MCL001 only
};

ParseResult parse(FileId file, std::string_view text, const ParseOptions& options = {});

// Lexing alone, for benchmarks: the number of tokens in `text`.
std::size_t countTokens(std::string_view text);

}  // namespace mcl

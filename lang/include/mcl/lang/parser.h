// Text → syntax tree. Never fails: a broken file yields a tree of what could be read and MCL001s.
#pragma once
#include <string_view>
#include <vector>

#include "mcl/lang/ast.h"
#include "mcl/lang/diagnostic.h"

namespace mcl {

struct ParseOptions {
  std::size_t maxSyntaxErrors = 50;  // per file; one note says how many more were dropped
  // Well-formed declarations are read by a direct recursive-descent parser; the ANTLR parser
  // reads the rest (and reports their errors). false sends every declaration through ANTLR:
  // the differential tests and the benchmark's baseline use it. The tree is the same either way.
  bool directParser = true;
};

// A declaration chunk (see splitDeclarations in incremental.h) as it was parsed.
struct ParsedChunk {
  TextRange range;
  bool clean = true;  // no syntax error in it
  // How many of the tree's declarations and comments it holds (in order): reparse() takes the
  // unchanged chunks' over by count, without reading each declaration.
  std::uint32_t decls = 0;
  std::uint32_t comments = 0;
};

struct ParseResult {
  ast::File tree;
  std::vector<Diagnostic> diagnostics;  // MCL001 only
  std::vector<ParsedChunk> chunks;      // covering the text, in order
  // reparse(): the declarations taken from the earlier parse, and how far each one moved.
  struct Reused {
    ast::Decl* decl = nullptr;  // owned by the tree
    std::int64_t shift = 0;
  };
  std::vector<Reused> reused;
};

ParseResult parse(FileId file, std::string_view text, const ParseOptions& options = {});

// Lexing alone, for benchmarks: the number of tokens in `text`.
std::size_t countTokens(std::string_view text);

}  // namespace mcl

// Re-parsing for editors. A file is a sequence of declaration chunks (see splitDeclarations);
// IncrementalParser caches each chunk's syntax tree by its text, so after an edit only the chunks
// whose text changed are lexed and parsed again. The result equals mcl::parse() on the same text.
#pragma once
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "mcl/lang/parser.h"

namespace mcl {

// Byte ranges covering `text` without gaps: each ends after a ';' or just before a token that
// can only start a new declaration (`attr`, `model`, `include`, `start`, `Name ->`).
std::vector<TextRange> splitDeclarations(std::string_view text);

class IncrementalParser {
 public:
  IncrementalParser();
  ~IncrementalParser();
  IncrementalParser(const IncrementalParser&) = delete;
  IncrementalParser& operator=(const IncrementalParser&) = delete;

  ParseResult parse(FileId file, std::string_view text, const ParseOptions& options = {});
  // Chunks taken from the cache and chunks parsed anew by the last parse().
  std::size_t reusedChunks() const { return reused_; }
  std::size_t parsedChunks() const { return parsed_; }

 private:
  struct Entry;
  std::unordered_map<std::string, std::unique_ptr<Entry>> cache_;
  std::uint64_t generation_ = 0;
  std::size_t reused_ = 0, parsed_ = 0;
};

// One IncrementalParser per file path, for analyze() (AnalysisOptions::parseCache): an editor
// keeps one cache for its whole session so that re-analysing after an edit re-parses only the
// declarations the edit touched, in whichever file it was. Thread-safe.
class ParseCache {
 public:
  ParseResult parse(const std::string& path, FileId file, std::string_view text, const ParseOptions& options);
  void forget(const std::string& path);

 private:
  std::mutex mutex_;
  std::unordered_map<std::string, std::unique_ptr<IncrementalParser>> parsers_;
};

}  // namespace mcl

// Text → AST. The file is first split into declaration chunks (each ends at a ';' or where the
// next declaration evidently starts), and each chunk is lexed and parsed on its own. This bounds
// error recovery to one declaration, so a broken rule never swallows the next one, and it lets an
// editor re-parse only the chunks an edit touched (reparse). This file parses a chunk and
// assembles the file; the other parts of the parser are listed in parser_internal.h.
#include "mcl/lang/parser.h"

#include <cstring>
#include <thread>

#include "antlr_support.h"
#include "direct_parser.h"
#include "lexer.h"
#include "mcl/lang/incremental.h"

namespace mcl {
namespace parser_detail {
namespace {

using grammar::MCLLexer;
using grammar::MCLParser;

// Offsets of bytes that are not valid UTF-8 (MCL files are UTF-8; such bytes are reported and
// otherwise read as unknown characters).
std::vector<std::uint32_t> invalidUtf8(std::string_view text) {
  std::vector<std::uint32_t> bad;
  for (std::uint32_t i = 0; i < text.size();) {
    // Eight ASCII bytes at a time: MCL text is nearly all ASCII.
    if (i + 8 <= text.size()) {
      std::uint64_t word;
      std::memcpy(&word, text.data() + i, 8);
      if ((word & 0x8080808080808080ull) == 0) {
        i += 8;
        continue;
      }
    }
    unsigned char lead = static_cast<unsigned char>(text[i]);
    if (lead < 0x80) {
      ++i;
      continue;
    }
    std::uint32_t len = (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xE ? 3 : (lead >> 3) == 0x1E ? 4 : 0;
    bool ok = len > 0 && i + len <= text.size() && !(len == 2 && lead < 0xC2);
    for (std::uint32_t k = 1; ok && k < len; ++k) ok = (static_cast<unsigned char>(text[i + k]) >> 6) == 0x2;
    if (ok) {
      i += len;
    } else {
      bad.push_back(i);
      ++i;
    }
  }
  return bad;
}

// Feeds the hand lexer's tokens to the ANTLR parser. Tokens name this source so that ANTLR's
// error recovery can conjure missing tokens through its factory.
class ChunkTokenSource final : public antlr4::TokenSource {
 public:
  void add(std::size_t type, std::uint32_t begin, std::uint32_t end, std::string text) {
    auto token = std::make_unique<antlr4::CommonToken>(std::pair<antlr4::TokenSource*, antlr4::CharStream*>{this, nullptr},
                                                       type, antlr4::Token::DEFAULT_CHANNEL, begin, end - 1);
    token->setText(std::move(text));
    tokens_.push_back(std::move(token));
  }
  bool empty() const { return tokens_.empty(); }
  std::unique_ptr<antlr4::Token> nextToken() override {
    if (next_ < tokens_.size()) return std::move(tokens_[next_++]);
    // The parser may ask again after EOF; answer with more EOFs at the same place.
    auto eof = std::make_unique<antlr4::CommonToken>(std::pair<antlr4::TokenSource*, antlr4::CharStream*>{this, nullptr},
                                                     antlr4::Token::EOF, antlr4::Token::DEFAULT_CHANNEL, eofAt_, eofAt_ - 1);
    eof->setText("<EOF>");
    return eof;
  }
  void setEnd(std::uint32_t at) { eofAt_ = at; }
  std::size_t getLine() const override { return 0; }
  std::size_t getCharPositionInLine() override { return 0; }
  antlr4::CharStream* getInputStream() override { return nullptr; }
  std::string getSourceName() override { return "mcl"; }
  antlr4::TokenFactory<antlr4::CommonToken>* getTokenFactory() override { return antlr4::CommonTokenFactory::DEFAULT.get(); }

 private:
  std::vector<std::unique_ptr<antlr4::CommonToken>> tokens_;
  std::size_t next_ = 0;
  std::uint32_t eofAt_ = 0;
};

constexpr int kMaxNesting = 256;

}  // namespace

namespace {
ChunkResult parseChunkUnanchored(FileId file, std::string_view text, TextRange chunk, bool directParser) {
  ChunkResult result;
  std::string_view chunkText = text.substr(chunk.begin, chunk.size());
  SyntaxSink sink{file, &result.diagnostics, chunk.end};
  for (auto at : invalidUtf8(chunkText))
    sink.report({chunk.begin + at, chunk.begin + at + 1}, "invalid UTF-8 byte: MCL files are UTF-8 text");

  std::vector<lexer::Token> tokens;  // what the parser reads: comments and stray characters removed
  // The generated parser recurses once per nesting level; past a sane depth the declaration is
  // reported and skipped instead of risking the stack.
  int depth = 0, deepest = 0, prefixRun = 0;
  std::uint32_t deepAt = chunk.begin;
  for (const lexer::Token& lexed : lexer::lex(chunkText, chunk.begin == 0)) {
    lexer::Token t{lexed.type, lexed.begin + chunk.begin, lexed.end + chunk.begin};
    if (t.type == MCLLexer::LPAREN && ++depth > deepest) {
      deepest = depth;
      if (depth == kMaxNesting + 1) deepAt = t.begin;
    }
    if (t.type == MCLLexer::RPAREN && depth > 0) --depth;
    // A run of prefix operators (`- - - x`, `not not x`) nests as deeply as parentheses do.
    if (t.type == MCLLexer::MINUS || t.type == MCLLexer::NOT) {
      if (++prefixRun > kMaxNesting && deepest <= kMaxNesting) {
        deepest = prefixRun;
        deepAt = t.begin;
      }
    } else {
      prefixRun = 0;
    }
    if (lexer::isComment(t.type)) {
      result.comments.push_back({{t.begin, t.end}, t.type != MCLLexer::LINE_COMMENT});
      if (t.type == MCLLexer::UNTERMINATED_COMMENT) reportLexicalError(t, text, sink);
      continue;
    }
    // Only the error tokens and the reserved `texture` need a look (their types are few and known).
    const bool special = t.type >= MCLLexer::UNTERMINATED_STRING || t.type == MCLLexer::TEXTURE;
    std::uint32_t type = special ? reportLexicalError(t, text, sink) : t.type;
    if (type == 0) continue;
    tokens.push_back({type, t.begin, t.end});
  }
  if (tokens.empty()) return result;
  if (deepest > kMaxNesting) {
    sink.report({deepAt, deepAt + 1}, "expression nested more than " + std::to_string(kMaxNesting) +
                                          " deep (parentheses or prefix operators); this declaration is not read");
    return result;
  }
  if (directParser) {
    if (auto decl = detail::parseWellFormedDeclaration(text, tokens)) {
      result.decls.push_back(std::move(decl));
      return result;
    }
  }
  // Tokens carry byte offsets into `text` as their start/stop indices, so AST ranges need no
  // conversion; their text is set explicitly because there is no ANTLR char stream behind them.
  ChunkTokenSource source;
  source.setEnd(chunk.end);
  for (const auto& t : tokens) source.add(t.type, t.begin, t.end, std::string(text.substr(t.begin, t.end - t.begin)));
  antlr4::CommonTokenStream stream(&source);
  MCLParser parser(&stream);
  parser.removeErrorListeners();
  // Two-stage parsing: fast SLL prediction first; only a chunk that fails it is re-parsed with
  // full LL and error reporting, so a correct file never pays for LL.
  parser.getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(antlr4::atn::PredictionMode::SLL);
  parser.setErrorHandler(std::make_shared<antlr4::BailErrorStrategy>());
  MCLParser::ChunkContext* tree = nullptr;
  try {
    tree = parser.chunk();
  } catch (const antlr4::ParseCancellationException&) {
    tree = nullptr;
  }
  if (!tree) {
    stream.seek(0);
    parser.reset();
    parser.getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(antlr4::atn::PredictionMode::LL);
    parser.setErrorHandler(plainErrorStrategy(sink));
    tree = parser.chunk();
  }
  std::vector<Diagnostic> extra;  // syntax errors the builder finds (missing commas)
  if (auto* declaration = tree->declaration()) {
    if (auto decl = buildDeclaration(sink, text, declaration, extra)) result.decls.push_back(std::move(decl));
  }
  for (auto& d : extra) result.diagnostics.push_back(std::move(d));
  return result;
}
}  // namespace

ChunkResult parseChunk(FileId file, std::string_view text, TextRange chunk, bool directParser) {
  ChunkResult result = parseChunkUnanchored(file, text, chunk, directParser);
  // Anchored now, while the nodes are in cache, rather than on the first edit that moves them.
  for (auto& decl : result.decls) ast::anchorNodes(*decl);
  return result;
}

namespace {

// The `//` lines or `/* */` block ending on the line directly above `declStart`, markers removed.
std::string docCommentFor(std::string_view text, const std::vector<ast::Comment>& comments, std::size_t& cursor,
                          std::uint32_t declStart) {
  while (cursor < comments.size() && comments[cursor].range.end <= declStart) ++cursor;
  std::vector<const ast::Comment*> block;
  std::uint32_t expectBefore = declStart;
  for (std::size_t k = cursor; k-- > 0;) {
    const auto& c = comments[k];
    // Only whitespace with at most one line break between the comment and what follows it.
    std::string_view gap = text.substr(c.range.end, expectBefore - c.range.end);
    if (gap.find_first_not_of(" \t\r\n") != std::string_view::npos) break;
    if (std::count(gap.begin(), gap.end(), '\n') > 1) break;
    // The comment must start its line (a trailing comment belongs to the code before it).
    std::uint32_t lineBegin = c.range.begin;
    while (lineBegin > 0 && text[lineBegin - 1] != '\n') --lineBegin;
    if (text.substr(lineBegin, c.range.begin - lineBegin).find_first_not_of(" \t") != std::string_view::npos) break;
    block.insert(block.begin(), &c);
    expectBefore = lineBegin;
    if (c.block) break;
  }
  std::string doc;
  for (const auto* c : block) {
    std::string_view body = text.substr(c->range.begin, c->range.size());
    if (c->block) {
      body.remove_prefix(2);
      if (body.size() >= 2 && body.substr(body.size() - 2) == "*/") body.remove_suffix(2);
      // Drop leading '*' decorations on each line.
      std::string out;
      std::size_t pos = 0;
      while (pos <= body.size()) {
        std::size_t nl = body.find('\n', pos);
        std::string_view line = body.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
        auto first = line.find_first_not_of(" \t*");
        if (first != std::string_view::npos) {
          std::string_view trimmed = line.substr(first);
          while (!trimmed.empty() && (trimmed.back() == ' ' || trimmed.back() == '\r')) trimmed.remove_suffix(1);
          if (!out.empty()) out += "\n";
          out += trimmed;
        }
        if (nl == std::string_view::npos) break;
        pos = nl + 1;
      }
      if (!doc.empty()) doc += "\n";
      doc += out;
    } else {
      body.remove_prefix(2);
      if (!body.empty() && body[0] == ' ') body.remove_prefix(1);
      while (!body.empty() && (body.back() == ' ' || body.back() == '\r')) body.remove_suffix(1);
      if (!doc.empty()) doc += "\n";
      doc += body;
    }
  }
  return doc;
}

}  // namespace

void assemble(ParseResult& result, std::string_view text, const ParseOptions& options, std::size_t firstDoc,
              std::size_t endDoc) {
  endDoc = std::min(endDoc, result.tree.decls.size());
  const auto& comments = result.tree.comments;
  if (firstDoc < endDoc) {
    // The comments before the first declaration whose doc comment is read, found by bisection.
    const std::uint32_t begin = result.tree.decls[firstDoc]->range.begin;
    std::size_t cursor = static_cast<std::size_t>(
        std::lower_bound(comments.begin(), comments.end(), begin,
                         [](const ast::Comment& c, std::uint32_t at) { return c.range.end <= at; }) -
        comments.begin());
    for (std::size_t d = firstDoc; d < endDoc; ++d) {
      auto& decl = result.tree.decls[d];
      decl->doc = docCommentFor(text, comments, cursor, decl->range.begin);
    }
  }
  if (result.diagnostics.size() > options.maxSyntaxErrors) {
    std::size_t dropped = result.diagnostics.size() - options.maxSyntaxErrors;
    result.diagnostics.resize(options.maxSyntaxErrors);
    result.diagnostics.back().notes.push_back(
        {result.diagnostics.back().where, std::to_string(dropped) + " more syntax errors in this file are not shown"});
  }
}

}  // namespace parser_detail

ParseResult parse(FileId file, std::string_view text, const ParseOptions& options) {
  ParseResult result;
  result.tree.file = file;
  std::vector<TextRange> chunks = splitDeclarations(text);
  std::vector<parser_detail::ChunkResult> parts(chunks.size());
  // Chunks are independent, so a large file is parsed on several threads (ANTLR's shared
  // prediction caches are thread-safe); small files stay on the calling thread.
  constexpr std::size_t kChunksPerThread = 1024;
  std::size_t threads = std::min<std::size_t>(std::max(1u, std::thread::hardware_concurrency()),
                                              chunks.size() / kChunksPerThread + 1);
  auto work = [&](std::size_t first, std::size_t last) {
    for (std::size_t k = first; k < last; ++k) parts[k] = parser_detail::parseChunk(file, text, chunks[k], options.directParser);
  };
  if (threads <= 1) {
    work(0, chunks.size());
  } else {
    std::vector<std::thread> pool;
    std::size_t per = (chunks.size() + threads - 1) / threads;
    for (std::size_t t = 1; t < threads; ++t)
      pool.emplace_back(work, std::min(chunks.size(), t * per), std::min(chunks.size(), (t + 1) * per));
    work(0, std::min(chunks.size(), per));
    for (auto& thread : pool) thread.join();
  }
  result.chunks.reserve(chunks.size());
  for (std::size_t k = 0; k < parts.size(); ++k) {
    auto& part = parts[k];
    result.chunks.push_back({chunks[k], part.diagnostics.empty(), static_cast<std::uint32_t>(part.decls.size()),
                             static_cast<std::uint32_t>(part.comments.size())});
    for (auto& d : part.decls) result.tree.decls.push_back(std::move(d));
    for (auto& c : part.comments) result.tree.comments.push_back(c);
    for (auto& d : part.diagnostics) result.diagnostics.push_back(std::move(d));
  }
  parser_detail::assemble(result, text, options);
  return result;
}

std::size_t countTokens(std::string_view text) { return lexer::lex(text).size(); }

}  // namespace mcl

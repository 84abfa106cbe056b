// reparse: an edit changes a run of chunks; the chunks before and after it are taken over from
// the earlier parse, their declarations and comments moved by the edit's length.
#include <algorithm>

#include "mcl/lang/incremental.h"
#include "parser_internal.h"

namespace mcl {
namespace {

using parser_detail::ChunkResult;

// Moves every range of a declaration by `delta` (a reused declaration in its new place). Every
// declaration after an edit moves, so this runs over most of the file on every keystroke: the
// delta is added modulo 2^32 (a negative one as its two's complement), without branches.
void shiftRange(TextRange& r, std::uint32_t delta) {
  const std::uint32_t by = (r.begin | r.end) != 0 ? delta : 0u;  // {0, 0}: a range the node does not have
  r.begin += by;
  r.end += by;
}

void shiftBranch(ast::Branch& b, std::uint32_t delta) {
  shiftRange(b.range, delta);
  shiftRange(b.call.range, delta);
  shiftRange(b.call.calleeRange, delta);
  shiftRange(b.call.argsRange, delta);
}
void shiftDecl(ast::Decl& decl, std::int64_t signedDelta) {
  if (signedDelta == 0) return;
  const auto delta = static_cast<std::uint32_t>(signedDelta);
  // Its expressions move with nodeBase, not one by one (see ast::Expr). The parser anchored
  // them; a tree built otherwise is anchored here, before its first move.
  ast::anchorNodes(decl);
  decl.nodeBase += delta;
  shiftRange(decl.range, delta);
  shiftRange(decl.nameRange, delta);
  switch (decl.kind) {
    case ast::DeclKind::Attr: {
      auto& a = static_cast<ast::AttrDecl&>(decl);
      shiftRange(a.typeRange, delta);
      shiftRange(a.argsRange, delta);
      shiftRange(a.assignRange, delta);
      break;
    }
    case ast::DeclKind::Model: shiftRange(static_cast<ast::ModelDecl&>(decl).pathRange, delta); break;
    case ast::DeclKind::Include: shiftRange(static_cast<ast::IncludeDecl&>(decl).pathRange, delta); break;
    case ast::DeclKind::Start: break;
    case ast::DeclKind::Rule: {
      auto& r = static_cast<ast::RuleDecl&>(decl);
      shiftRange(r.arrowRange, delta);
      shiftRange(r.paramsRange, delta);
      for (auto& p : r.params) {
        shiftRange(p.range, delta);
        shiftRange(p.typeRange, delta);
        shiftRange(p.nameRange, delta);
      }
      for (auto& item : r.items) {
        shiftRange(item.range, delta);
        shiftBranch(item.then, delta);
        if (item.otherwise) shiftBranch(*item.otherwise, delta);
      }
      break;
    }
  }
}

}  // namespace

ParseResult reparse(FileId file, std::string_view text, EarlierParse earlier, const ParseOptions& options) {
  if (!earlier.tree || !earlier.chunks) return parse(file, text, options);
  const std::vector<ParsedChunk>& before = *earlier.chunks;
  // The chunks must account for the tree (they do when both come from one parse).
  std::size_t declsInChunks = 0, commentsInChunks = 0;
  for (const ParsedChunk& chunk : before) {
    declsInChunks += chunk.decls;
    commentsInChunks += chunk.comments;
  }
  if (declsInChunks != earlier.tree->decls.size() || commentsInChunks != earlier.tree->comments.size())
    return parse(file, text, options);
  std::vector<TextRange> chunks = parser_detail::resplit(text, earlier.text, before);
  auto same = [&](const ParsedChunk& old, TextRange now) {
    return old.clean && old.range.size() == now.size() && old.range.end <= earlier.text.size() &&
           earlier.text.compare(old.range.begin, old.range.size(), text.substr(now.begin, now.size())) == 0;
  };
  // The common prefix and suffix of the two chunk lists; what lies between is parsed.
  const std::size_t n = before.size(), m = chunks.size();
  std::size_t prefix = 0, suffix = 0;
  while (prefix < n && prefix < m && same(before[prefix], chunks[prefix])) ++prefix;
  while (suffix < n - prefix && suffix < m - prefix && same(before[n - 1 - suffix], chunks[m - 1 - suffix])) ++suffix;

  ParseResult result;
  result.tree.file = file;
  result.chunks.reserve(m);
  result.tree.decls.reserve(earlier.tree->decls.size() + 1);
  result.reused.reserve(earlier.tree->decls.size());
  result.tree.comments.reserve(earlier.tree->comments.size() + 1);
  // The earlier declarations and comments of each earlier chunk taken over, by the counts each
  // chunk keeps: cursors that pass once over both lists (in order, as the chunks are), reading no
  // declaration that does not move.
  std::size_t nextDecl = 0, nextComment = 0;
  auto take = [&](std::size_t old, TextRange now) {
    const ParsedChunk& was = before[old];
    const std::int64_t delta = static_cast<std::int64_t>(now.begin) - was.range.begin;
    auto& decls = earlier.tree->decls;
    for (const std::size_t end = nextDecl + was.decls; nextDecl < end; ++nextDecl) {
      auto& decl = decls[nextDecl];
      shiftDecl(*decl, delta);
      result.reused.push_back({decl.get(), delta});
      result.tree.decls.push_back(std::move(decl));
    }
    const auto& comments = earlier.tree->comments;
    for (const std::size_t end = nextComment + was.comments; nextComment < end; ++nextComment) {
      ast::Comment comment = comments[nextComment];
      shiftRange(comment.range, static_cast<std::uint32_t>(delta));
      result.tree.comments.push_back(comment);
    }
    result.chunks.push_back({now, true, was.decls, was.comments});
  };
  for (std::size_t k = 0; k < prefix; ++k) take(k, chunks[k]);
  // The earlier chunks parsed again: their declarations stay behind.
  for (std::size_t k = prefix; k < n - suffix; ++k) {
    nextDecl += before[k].decls;
    nextComment += before[k].comments;
  }
  const std::size_t firstFresh = result.tree.decls.size();
  for (std::size_t k = prefix; k < m - suffix; ++k) {
    ChunkResult part = parser_detail::parseChunk(file, text, chunks[k], options.directParser);
    result.chunks.push_back({chunks[k], part.diagnostics.empty(), static_cast<std::uint32_t>(part.decls.size()),
                             static_cast<std::uint32_t>(part.comments.size())});
    for (auto& d : part.decls) result.tree.decls.push_back(std::move(d));
    for (auto& c : part.comments) result.tree.comments.push_back(c);
    for (auto& d : part.diagnostics) result.diagnostics.push_back(std::move(d));
  }
  const std::size_t endFresh = result.tree.decls.size();
  for (std::size_t k = m - suffix; k < m; ++k) take(n - (m - k), chunks[k]);
  // What was not taken stays behind, in order, without the holes the moves left.
  auto& rest = earlier.tree->decls;
  rest.erase(std::remove(rest.begin(), rest.end(), nullptr), rest.end());
  // A declaration taken over keeps its doc comment: it lies in its own chunk, unchanged, but for
  // the first one after those parsed again (a comment before it may lie in the last of them).
  parser_detail::assemble(result, text, options, firstFresh, endFresh + 1);
  return result;
}

}  // namespace mcl

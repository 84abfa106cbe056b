// Declaration splitting: the file is cut into chunks, each ending after a ';' or right before a
// token that can only start a declaration, and after an edit it is cut again only from the
// first changed chunk until a boundary meets an earlier one.
#include <algorithm>
#include <array>
#include <cctype>
#include <cstring>

#include "mcl/lang/incremental.h"
#include "parser_internal.h"

namespace mcl {
namespace parser_detail {
namespace {

// Splits `text` from `from` (a chunk boundary) on, calling `onChunk(range)` for each chunk until
// it returns false. The split at a boundary depends only on the text after it.
template <class OnChunk>
void splitFrom(std::string_view text, std::uint32_t from, OnChunk&& onChunk) {
  // Byte classes, so that the loop over the text costs a table lookup per byte.
  enum : unsigned char { kOther, kSpace, kWordStart, kDigit, kSlash, kQuote, kSemicolon };
  static const auto classes = [] {
    std::array<unsigned char, 256> table{};
    for (unsigned c : {' ', '\t', '\r', '\n', '\f'}) table[c] = kSpace;
    for (unsigned c = 'a'; c <= 'z'; ++c) table[c] = kWordStart;
    for (unsigned c = 'A'; c <= 'Z'; ++c) table[c] = kWordStart;
    table['_'] = kWordStart;
    for (unsigned c = '0'; c <= '9'; ++c) table[c] = kDigit;
    table['/'] = kSlash;
    table['"'] = kQuote;
    table[';'] = kSemicolon;
    return table;
  }();
  auto classOf = [&](std::uint32_t at) { return classes[static_cast<unsigned char>(text[at])]; };

  const std::uint32_t n = static_cast<std::uint32_t>(text.size());
  auto skipSpace = [&](std::uint32_t at) {
    while (at < n && classOf(at) == kSpace) ++at;
    return at;
  };
  // After the ')' of a parameter list opened at `open`, or `open` when what follows is none:
  // a parameter list holds only words, commas and spaces (no comments, which keeps it cheap).
  auto afterParameterList = [&](std::uint32_t open) {
    for (std::uint32_t at = open + 1; at < n; ++at) {
      const unsigned char k = classOf(at);
      if (text[at] == ')') return at + 1;
      if (k != kSpace && k != kWordStart && k != kDigit && text[at] != ',') return open;
    }
    return open;
  };
  // `model` ending at `end` is a parameter's type (`(model cabin,` or `model cabin)`), not a
  // model declaration, which a name and a path follow.
  auto isParameterType = [&](std::uint32_t end) {
    std::uint32_t at = skipSpace(end);
    if (at == end || at >= n || classOf(at) != kWordStart) return false;
    while (at < n && (classOf(at) == kWordStart || classOf(at) == kDigit)) ++at;
    at = skipSpace(at);
    return at < n && (text[at] == ',' || text[at] == ')');
  };
  std::uint32_t chunkStart = from;
  bool sawContent = false, going = true;
  std::uint32_t i = from;
  auto cut = [&](std::uint32_t at) {
    if (at > chunkStart && going) going = onChunk(TextRange{chunkStart, at});
    chunkStart = at;
    sawContent = false;
  };
  while (i < n && going) {
    switch (classOf(i)) {
      case kSpace:
        ++i;
        break;
      case kSlash:
        if (i + 1 < n && text[i + 1] == '/') {
          const auto newline = text.find('\n', i);
          i = newline == std::string_view::npos ? n : static_cast<std::uint32_t>(newline);
        } else if (i + 1 < n && text[i + 1] == '*') {
          const auto close = text.find("*/", i + 2);
          i = close == std::string_view::npos ? n : static_cast<std::uint32_t>(close) + 2;
        } else {
          sawContent = true;
          ++i;
        }
        break;
      case kQuote:
        sawContent = true;
        ++i;
        while (i < n && text[i] != '"' && text[i] != '\n') i += (text[i] == '\\' && i + 1 < n && text[i + 1] != '\n') ? 2 : 1;
        if (i < n && text[i] == '"') ++i;
        break;
      case kWordStart: {
        const std::uint32_t start = i;
        while (i < n && (classOf(i) == kWordStart || classOf(i) == kDigit)) ++i;
        const std::uint32_t length = i - start;
        // Keywords that start a declaration are 4 to 7 lower-case letters.
        bool startsDeclaration = false;
        if (length >= 4 && length <= 7) {
          const std::string_view word = text.substr(start, length);
          startsDeclaration = word == "attr" || word == "include" || word == "start" ||
                              (word == "model" && !isParameterType(i));
        }
        if (!startsDeclaration) {
          std::uint32_t j = skipSpace(i);
          if (j < n && text[j] == '(') j = skipSpace(afterParameterList(j));  // 1.2: `Name(int n) ->`
          startsDeclaration = j + 1 < n && text[j] == '-' && text[j + 1] == '>';
        }
        if (startsDeclaration && sawContent) cut(start);
        sawContent = true;
        break;
      }
      case kSemicolon:
        ++i;
        cut(i);
        break;
      default:  // digits, operators, punctuation and any other byte
        sawContent = true;
        ++i;
        break;
    }
  }
  if (going) cut(n);
}

}  // namespace
}  // namespace parser_detail

std::vector<TextRange> splitDeclarations(std::string_view text) {
  std::vector<TextRange> chunks;
  chunks.reserve(text.size() / 64 + 1);
  parser_detail::splitFrom(text, 0, [&](TextRange chunk) {
    chunks.push_back(chunk);
    return true;
  });
  return chunks;
}

namespace parser_detail {

std::vector<TextRange> resplit(std::string_view text, std::string_view earlierText, const std::vector<ParsedChunk>& earlier) {
  const std::size_t common = std::min(text.size(), earlierText.size());
  // Whole blocks first (memcmp compares many bytes at a time), then the bytes of the last one.
  constexpr std::size_t kBlock = 256;
  std::size_t firstChange = 0;
  while (firstChange + kBlock <= common && std::memcmp(text.data() + firstChange, earlierText.data() + firstChange, kBlock) == 0)
    firstChange += kBlock;
  while (firstChange < common && text[firstChange] == earlierText[firstChange]) ++firstChange;
  std::size_t sameEnd = 0;  // bytes equal at the ends, not overlapping the changed start
  const char* textEnd = text.data() + text.size();
  const char* earlierEnd = earlierText.data() + earlierText.size();
  while (sameEnd + kBlock <= common - firstChange &&
         std::memcmp(textEnd - sameEnd - kBlock, earlierEnd - sameEnd - kBlock, kBlock) == 0)
    sameEnd += kBlock;
  while (sameEnd < common - firstChange && textEnd[-1 - static_cast<std::ptrdiff_t>(sameEnd)] == earlierEnd[-1 - static_cast<std::ptrdiff_t>(sameEnd)])
    ++sameEnd;
  const std::int64_t delta = static_cast<std::int64_t>(text.size()) - static_cast<std::int64_t>(earlierText.size());

  std::vector<TextRange> chunks;
  chunks.reserve(earlier.size() + 1);
  // Keep the chunks that end before the change, but the last of them only if the one after it
  // started before the change too: a boundary before a rule name is decided by looking ahead
  // to its '->', which lies in the chunk it starts.
  std::size_t kept = 0;
  while (kept < earlier.size() && earlier[kept].range.end < firstChange) ++kept;
  if (kept > 0) --kept;
  // A boundary before `Name (…) ->` is decided by a look past the parameter list, which may hold
  // boundaries of its own (`model a model b` reads as a model declaration): keep none whose look
  // reached the change.
  auto decidedBy = [&](std::size_t at) {  // how far, in the earlier text, the cut at `at` read
    auto word = [&](std::size_t i) {
      return i < earlierText.size() && (std::isalnum(static_cast<unsigned char>(earlierText[i])) || earlierText[i] == '_');
    };
    auto space = [&](std::size_t i) { return i < earlierText.size() && std::isspace(static_cast<unsigned char>(earlierText[i])); };
    std::size_t i = at;
    while (word(i)) ++i;
    while (space(i)) ++i;
    std::size_t next = i;  // `model name ,`: the word after and what follows it
    while (word(next)) ++next;
    while (space(next)) ++next;
    if (i < earlierText.size() && earlierText[i] == '(') {
      ++i;
      while (word(i) || space(i) || (i < earlierText.size() && earlierText[i] == ',')) ++i;
      if (i < earlierText.size() && earlierText[i] == ')') ++i;
      while (space(i)) ++i;
    }
    return std::max(i, next) + 2;
  };
  while (kept > 0 && decidedBy(earlier[kept].range.begin) >= firstChange) --kept;
  for (std::size_t k = 0; k < kept; ++k) chunks.push_back(earlier[k].range);
  const std::uint32_t from = kept < earlier.size() ? earlier[kept].range.begin : 0;

  // Earlier boundaries in the unchanged end, by their place in the new text.
  const std::size_t unchangedFrom = text.size() - sameEnd;
  std::size_t next = earlier.size();
  while (next > 0 && static_cast<std::int64_t>(earlier[next - 1].range.begin) + delta >= static_cast<std::int64_t>(unchangedFrom)) --next;
  bool synced = false;
  splitFrom(text, from, [&](TextRange chunk) {
    chunks.push_back(chunk);
    // Past the change, a boundary that the earlier split also made means the rest is the same.
    while (next < earlier.size() && static_cast<std::int64_t>(earlier[next].range.begin) + delta < chunk.end) ++next;
    if (chunk.end >= unchangedFrom && next < earlier.size() &&
        static_cast<std::int64_t>(earlier[next].range.begin) + delta == chunk.end) {
      synced = true;
      return false;
    }
    return true;
  });
  if (synced)
    for (std::size_t k = next; k < earlier.size(); ++k)
      chunks.push_back({static_cast<std::uint32_t>(earlier[k].range.begin + delta), static_cast<std::uint32_t>(earlier[k].range.end + delta)});
  return chunks;
}

}  // namespace parser_detail
}  // namespace mcl

#include "mcl/lang/codes.h"

#include <algorithm>
#include <cctype>
#include <iterator>

namespace mcl {

namespace {

constexpr bool isDigit(char c) { return c >= '0' && c <= '9'; }
constexpr bool isUpper(char c) { return c >= 'A' && c <= 'Z'; }
constexpr bool isLetter(char c) { return isUpper(c) || (c >= 'a' && c <= 'z'); }

constexpr bool wellFormed(const CodeInfo& info) {
  const char* c = info.code;
  if (!(c[0] == 'M' && c[1] == 'C' && c[2] == 'L' && isDigit(c[3]) && isDigit(c[4]) && isDigit(c[5]) && !c[6]))
    return false;
  if (!isUpper(info.name[0])) return false;
  for (const char* n = info.name; *n; ++n)
    if (!isLetter(*n)) return false;
  std::size_t titleLength = 0;
  while (info.title[titleLength]) ++titleLength;
  return titleLength > 3;
}

constexpr bool less(const char* a, const char* b) {
  while (*a && *a == *b) ++a, ++b;
  return static_cast<unsigned char>(*a) < static_cast<unsigned char>(*b);
}

// The table is checked when it is compiled: every code is MCLnnn with a PascalCase name and a
// title, and the numbers are strictly increasing (so unique).
constexpr bool tableIsValid() {
  for (std::size_t i = 0; i < kCodeCount; ++i) {
    if (!wellFormed(detail::kCodeTable[i])) return false;
    if (i && !less(detail::kCodeTable[i - 1].code, detail::kCodeTable[i].code)) return false;
  }
  return true;
}
static_assert(tableIsValid(), "codes.h: a malformed row, or rows out of order");

}  // namespace

const std::vector<CodeInfo>& diagnosticCodes() {
  static const std::vector<CodeInfo> codes(std::begin(detail::kCodeTable), std::end(detail::kCodeTable));
  return codes;
}

Diagnostic makeDiagnostic(Code code, SourceLocation where, std::string message) {
  Diagnostic d;
  d.code = code.code();
  d.severity = code.severity();
  d.where = where;
  d.message = std::move(message);
  return d;
}

const CodeInfo* findCode(std::string_view code) {
  for (const auto& info : diagnosticCodes())
    if (selectorMatches(code, info.code) && code.size() == std::string_view(info.code).size()) return &info;
  return nullptr;
}

std::optional<Code> codeNamed(std::string_view code) {
  const CodeInfo* info = findCode(code);
  if (!info) return std::nullopt;
  return Code(static_cast<CodeId>(info - diagnosticCodes().data()));
}

bool selectorMatches(std::string_view selector, std::string_view code) {
  if (selector.empty() || selector.size() > code.size()) return false;
  for (std::size_t i = 0; i < selector.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(selector[i])) != std::toupper(static_cast<unsigned char>(code[i])))
      return false;
  return true;
}

bool isKnownSelector(std::string_view selector) {
  const auto& codes = diagnosticCodes();
  return std::any_of(codes.begin(), codes.end(),
                     [&](const CodeInfo& info) { return selectorMatches(selector, info.code); });
}

}  // namespace mcl

#include "mcl/project/glob.h"

#include <vector>

namespace mcl::project {
namespace {

std::vector<std::string_view> splitSegments(std::string_view path) {
  std::vector<std::string_view> segments;
  std::size_t start = 0;
  while (start <= path.size()) {
    std::size_t slash = path.find('/', start);
    if (slash == std::string_view::npos) slash = path.size();
    if (slash > start) segments.push_back(path.substr(start, slash - start));
    start = slash + 1;
  }
  return segments;
}

// Matches a bracket expression at pattern[p] ('[' already seen at p); advances p past ']'.
// Returns false for a malformed bracket, which then matches a literal '['.
bool matchClass(std::string_view pattern, std::size_t& p, char c, bool& matched) {
  std::size_t i = p + 1;
  bool negate = i < pattern.size() && (pattern[i] == '!' || pattern[i] == '^');
  if (negate) ++i;
  bool any = false;
  bool first = true;
  for (; i < pattern.size() && (first || pattern[i] != ']'); ++i, first = false) {
    char lo = pattern[i], hi = lo;
    if (i + 2 < pattern.size() && pattern[i + 1] == '-' && pattern[i + 2] != ']') {
      hi = pattern[i + 2];
      i += 2;
    }
    if (lo <= c && c <= hi) any = true;
  }
  if (i >= pattern.size()) return false;
  p = i + 1;
  matched = any != negate;
  return true;
}

bool matchSegment(std::string_view pattern, std::string_view text) {
  std::size_t p = 0, t = 0;
  std::size_t starP = std::string_view::npos, starT = 0;
  while (t < text.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      starP = ++p;
      starT = t;
      continue;
    }
    if (p < pattern.size()) {
      if (pattern[p] == '?') {
        ++p, ++t;
        continue;
      }
      if (pattern[p] == '[') {
        std::size_t next = p;
        bool matched = false;
        if (matchClass(pattern, next, text[t], matched)) {
          if (matched) {
            p = next, ++t;
            continue;
          }
        } else if (text[t] == '[') {
          ++p, ++t;
          continue;
        }
      } else if (pattern[p] == text[t]) {
        ++p, ++t;
        continue;
      }
    }
    if (starP == std::string_view::npos) return false;
    p = starP;
    t = ++starT;
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

bool matchSegments(const std::vector<std::string_view>& pattern, std::size_t p,
                   const std::vector<std::string_view>& path, std::size_t s) {
  if (p == pattern.size()) return s == path.size();
  if (pattern[p] == "**") {
    for (std::size_t k = s; k <= path.size(); ++k)
      if (matchSegments(pattern, p + 1, path, k)) return true;
    return false;
  }
  if (s == path.size()) return false;
  return matchSegment(pattern[p], path[s]) && matchSegments(pattern, p + 1, path, s + 1);
}

}  // namespace

bool globMatch(std::string_view pattern, std::string_view path) {
  return matchSegments(splitSegments(pattern), 0, splitSegments(path), 0);
}

bool hasGlobCharacters(std::string_view text) {
  return text.find_first_of("*?[") != std::string_view::npos;
}

}  // namespace mcl::project

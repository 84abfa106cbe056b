// "Did you mean": edit distance between a misspelt name and the names in scope. Only called when
// a name is unknown, so its cost (linear in the candidates) never lands on correct programs.
#include <algorithm>
#include <string>
#include <vector>

#include "mcl/lang/analysis.h"

namespace mcl {

namespace {

// ASCII case folding, as std::tolower in the "C" locale, without its per-call cost.
inline unsigned char foldCase(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u >= 'A' && u <= 'Z' ? static_cast<unsigned char>(u + ('a' - 'A')) : u;
}

// Optimal string alignment distance (Levenshtein plus adjacent transpositions). Letters that differ
// only in case cost nothing, so `hood` finds `Hood`; nearestNames ranks such matches first.
// Stops early once every path is above `limit`. `rows` is scratch space, reused across calls:
// a search runs it against every name of a kind, thousands of them in a large program.
std::size_t editDistance(const std::string& a, const std::string& b, std::size_t limit, std::vector<std::size_t>& rows) {
  const std::size_t n = a.size(), m = b.size();
  if ((n > m ? n - m : m - n) > limit) return limit + 1;
  rows.assign(3 * (m + 1), 0);
  std::size_t* prev2 = rows.data();
  std::size_t* prev = prev2 + (m + 1);
  std::size_t* row = prev + (m + 1);
  for (std::size_t j = 0; j <= m; ++j) prev[j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    row[0] = i;
    std::size_t best = row[0];
    const unsigned char foldedA = foldCase(a[i - 1]);
    for (std::size_t j = 1; j <= m; ++j) {
      const bool sameIgnoringCase = foldedA == foldCase(b[j - 1]);
      std::size_t substitution = prev[j - 1] + (sameIgnoringCase ? 0 : 1);
      std::size_t value = std::min({prev[j] + 1, row[j - 1] + 1, substitution});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        value = std::min(value, prev2[j - 2] + 1);
      row[j] = value;
      best = std::min(best, value);
    }
    if (best > limit) return limit + 1;
    std::size_t* oldest = prev2;
    prev2 = prev;
    prev = row;
    row = oldest;
  }
  return prev[m];
}

}  // namespace

std::vector<std::string> nearestNames(const std::string& name, const std::vector<std::string>& candidates,
                                      std::size_t limit) {
  // A suggestion must be closer than a third of the name's length (at least 1, at most 3 edits),
  // or differ only in case: further away, "did you mean" becomes noise.
  const std::size_t maxDistance = std::clamp<std::size_t>(name.size() / 3, 1, 3);
  struct Scored {
    std::size_t distance;
    bool caseOnly;
    const std::string* text;
  };
  std::vector<Scored> scored;
  std::vector<std::size_t> rows;
  for (const auto& candidate : candidates) {
    if (candidate == name) continue;
    std::size_t distance = editDistance(name, candidate, maxDistance, rows);
    bool caseOnly = distance == 0;
    if (distance <= maxDistance) scored.push_back({distance, caseOnly, &candidate});
  }
  std::sort(scored.begin(), scored.end(), [](const Scored& a, const Scored& b) {
    if (a.caseOnly != b.caseOnly) return a.caseOnly;
    if (a.distance != b.distance) return a.distance < b.distance;
    return *a.text < *b.text;
  });
  std::vector<std::string> out;
  for (const auto& s : scored) {
    if (out.size() >= limit) break;
    if (std::find(out.begin(), out.end(), *s.text) == out.end()) out.push_back(*s.text);
  }
  return out;
}

}  // namespace mcl

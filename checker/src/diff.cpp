// Unified diffs for --diff: a line-based Myers diff (O((N+M)·D)), grouped into hunks with three
// lines of context, in the format `patch` and `git apply` read.
#include <string>
#include <string_view>
#include <vector>

#include "mcl/checker/report.h"

namespace mcl::checker {
namespace {

struct Line {
  std::string_view text;  // without the line break
  bool newline = true;    // false for a last line without '\n'
};

std::vector<Line> splitLines(const std::string& text) {
  std::vector<Line> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      lines.push_back({std::string_view(text).substr(start), false});
      break;
    }
    lines.push_back({std::string_view(text).substr(start, end - start), true});
    start = end + 1;
  }
  return lines;
}

bool sameLine(const Line& a, const Line& b) { return a.text == b.text && a.newline == b.newline; }

enum class Op { Equal, Delete, Insert };
struct Step {
  Op op;
  std::size_t a, b;  // line indices in before / after
};

std::vector<Step> myers(const std::vector<Line>& a, const std::vector<Line>& b) {
  const long n = static_cast<long>(a.size()), m = static_cast<long>(b.size());
  const long max = n + m;
  std::vector<long> v(2 * max + 2, 0);
  std::vector<std::vector<long>> trace;
  long dFound = 0;
  for (long d = 0; d <= max; ++d) {
    trace.push_back(v);
    bool done = false;
    for (long k = -d; k <= d; k += 2) {
      long x = (k == -d || (k != d && v[k - 1 + max] < v[k + 1 + max])) ? v[k + 1 + max] : v[k - 1 + max] + 1;
      long y = x - k;
      while (x < n && y < m && sameLine(a[x], b[y])) ++x, ++y;
      v[k + max] = x;
      if (x >= n && y >= m) {
        done = true;
        break;
      }
    }
    if (done) {
      dFound = d;
      trace.push_back(v);
      break;
    }
  }
  // Walk back through the saved frontiers.
  std::vector<Step> steps;
  long x = n, y = m;
  for (long d = dFound; d > 0; --d) {
    const std::vector<long>& prev = trace[d];
    long k = x - y;
    long prevK = (k == -d || (k != d && prev[k - 1 + max] < prev[k + 1 + max])) ? k + 1 : k - 1;
    long prevX = prev[prevK + max];
    long prevY = prevX - prevK;
    while (x > prevX && y > prevY) steps.push_back({Op::Equal, static_cast<std::size_t>(--x), static_cast<std::size_t>(--y)});
    if (x == prevX) steps.push_back({Op::Insert, static_cast<std::size_t>(x), static_cast<std::size_t>(--y)});
    else steps.push_back({Op::Delete, static_cast<std::size_t>(--x), static_cast<std::size_t>(y)});
  }
  while (x > 0 && y > 0) steps.push_back({Op::Equal, static_cast<std::size_t>(--x), static_cast<std::size_t>(--y)});
  return {steps.rbegin(), steps.rend()};
}

void appendLine(std::string& out, char marker, const Line& line) {
  out += marker;
  out += line.text;
  out += '\n';
  if (!line.newline) out += "\\ No newline at end of file\n";
}

}  // namespace

std::string unifiedDiff(const std::string& label, const std::string& before, const std::string& after) {
  if (before == after) return {};
  std::vector<Line> a = splitLines(before), b = splitLines(after);
  std::vector<Step> steps = myers(a, b);
  constexpr std::size_t kContext = 3;
  std::string out = "--- a/" + label + "\n+++ b/" + label + "\n";
  std::size_t i = 0;
  while (i < steps.size()) {
    // Find the next change, then extend the hunk while changes are within 2·context lines.
    while (i < steps.size() && steps[i].op == Op::Equal) ++i;
    if (i == steps.size()) break;
    std::size_t start = i >= kContext ? i - kContext : 0;
    std::size_t end = i;
    while (end < steps.size()) {
      if (steps[end].op != Op::Equal) {
        ++end;
        continue;
      }
      std::size_t run = end;
      while (run < steps.size() && steps[run].op == Op::Equal) ++run;
      if (run == steps.size() || run - end > 2 * kContext) {
        end = std::min(run, end + kContext);
        break;
      }
      end = run;
    }
    std::size_t aStart = 0, aCount = 0, bStart = 0, bCount = 0;
    bool aSet = false, bSet = false;
    std::string body;
    for (std::size_t s = start; s < end; ++s) {
      const Step& step = steps[s];
      if (step.op != Op::Insert) {
        if (!aSet) aStart = step.a, aSet = true;
        ++aCount;
      }
      if (step.op != Op::Delete) {
        if (!bSet) bStart = step.b, bSet = true;
        ++bCount;
      }
      if (step.op == Op::Equal) appendLine(body, ' ', a[step.a]);
      else if (step.op == Op::Delete) appendLine(body, '-', a[step.a]);
      else appendLine(body, '+', b[step.b]);
    }
    // An empty side is numbered by the line before it, as diff -u does.
    if (!aSet) aStart = steps[start].a;
    if (!bSet) bStart = steps[start].b;
    out += "@@ -" + std::to_string(aCount ? aStart + 1 : aStart) + "," + std::to_string(aCount) + " +" +
           std::to_string(bCount ? bStart + 1 : bStart) + "," + std::to_string(bCount) + " @@\n";
    out += body;
    i = end;
  }
  return out;
}

}  // namespace mcl::checker

// Front-end speed: lexing alone (the baseline), parsing, and parse + analysis of generated
// programs of 100, 1 000 and 10 000 rules. After the runs it prints the ratios against lexing
// measured in the same run, the cost per rule, and how time scales with 10x the input.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>

#include "mcl/lang/analysis.h"
#include "mcl/lang/parser.h"

namespace {

// A program shaped like the examples: attributes, models, and rules whose items use conditions,
// quantifiers, alignments, parent sizes and maths. Rule i calls rules 2i+1 and 2i+2, so every
// rule is reachable and the call graph is a tree.
std::string generateProgram(int rules) {
  std::string text;
  text += "attr float power (0, 1, 0.5);\nattr int seats (2, 9, 4);\nattr bool has_spoiler (true);\n";
  text += "model Body \"parts/body\";\nmodel Wheel \"parts/wheel\";\nstart R0;\n";
  for (int i = 0; i < rules; ++i) {
    std::string name = "R" + std::to_string(i);
    int a = 2 * i + 1, b = 2 * i + 2;
    text += "// Rule " + std::to_string(i) + "\n";
    text += name + " ->\n    render(Body),\n";
    if (a < rules)
      text += "    power > 0.3 ? container(0.5, parent.height / 2, 1, Left, Top, R" + std::to_string(a) +
              ") : container(1, 1, 0.5, R" + std::to_string(a) + ")";
    else
      text += "    has_spoiler ? render(Wheel) * 2 : render(Body)";
    if (b < rules) text += ",\n    container(1, 1, 1 / seats, Front, R" + std::to_string(b) + ") * seats";
    text += ",\n    shape(round, clamp(power * 2, 0, 1));\n";
  }
  return text;
}

class MemoryLoader final : public mcl::SourceLoader {
 public:
  explicit MemoryLoader(std::string text) : text_(std::move(text)) {}
  std::optional<std::string> read(const std::string&) override { return text_; }
  std::string& text() { return text_; }

 private:
  std::string text_;
};

const std::string& program(int rules) {
  static std::map<int, std::string> cache;
  auto& text = cache[rules];
  if (text.empty()) text = generateProgram(rules);
  return text;
}

void setCounters(benchmark::State& state, const std::string& text, int rules) {
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
  state.counters["rules"] = rules;
  state.counters["per_rule"] = benchmark::Counter(static_cast<double>(state.iterations()) * rules,
                                                  benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Lex(benchmark::State& state) {
  const std::string& text = program(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(mcl::countTokens(text));
  setCounters(state, text, static_cast<int>(state.range(0)));
}

void BM_Parse(benchmark::State& state) {
  const std::string& text = program(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    auto result = mcl::parse(0, text);
    benchmark::DoNotOptimize(result.tree.decls.data());
  }
  setCounters(state, text, static_cast<int>(state.range(0)));
}

// Until the analysed program is there; freeing it is timed apart (BM_ParseAnalyzeFree), since a
// command-line check ends there and an editor frees the program it replaces on another thread.
void BM_ParseAnalyze(benchmark::State& state) {
  const std::string& text = program(static_cast<int>(state.range(0)));
  MemoryLoader loader(text);
  for (auto _ : state) {
    auto result = mcl::analyze("/bench/program.mcl", loader);
    benchmark::DoNotOptimize(result->symbols.data());
    state.PauseTiming();
    result.reset();
    state.ResumeTiming();
  }
  setCounters(state, text, static_cast<int>(state.range(0)));
}

// The same with freeing the result.
void BM_ParseAnalyzeFree(benchmark::State& state) {
  const std::string& text = program(static_cast<int>(state.range(0)));
  MemoryLoader loader(text);
  for (auto _ : state) {
    auto result = mcl::analyze("/bench/program.mcl", loader);
    benchmark::DoNotOptimize(result->symbols.data());
  }
  setCounters(state, text, static_cast<int>(state.range(0)));
}

// The ANTLR parser alone (every declaration through it): the baseline of the direct parser.
void BM_ParseAntlrOnly(benchmark::State& state) {
  const std::string& text = program(static_cast<int>(state.range(0)));
  mcl::ParseOptions options;
  options.directParser = false;
  for (auto _ : state) {
    auto result = mcl::parse(0, text, options);
    benchmark::DoNotOptimize(result.tree.decls.data());
  }
  setCounters(state, text, static_cast<int>(state.range(0)));
}

// An editor's analysis after typing one character in the middle of the file (and deleting it
// again the next time), through reanalyze() as the language server runs it.
void BM_Reanalyze(benchmark::State& state) {
  MemoryLoader loader(program(static_cast<int>(state.range(0))));
  std::string& text = loader.text();
  const std::size_t middle = text.find("render(Body)", text.size() / 2) + 7;
  auto analysed = mcl::reanalyze(nullptr, "/bench/program.mcl", loader);
  bool typed = false;
  for (auto _ : state) {
    if (typed) text.erase(middle, 1);
    else text.insert(middle, 1, 'C');  // Body -> CBody: an unknown model, one finding
    typed = !typed;
    analysed = mcl::reanalyze(analysed.get(), "/bench/program.mcl", loader);  // the earlier one is destroyed here
    benchmark::DoNotOptimize(analysed->symbols.data());
  }
  setCounters(state, text, static_cast<int>(state.range(0)));
}

BENCHMARK(BM_Lex)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Parse)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParseAntlrOnly)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParseAnalyze)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParseAnalyzeFree)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Reanalyze)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

// Collects each run's time so that ratios can be printed after the table.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> milliseconds;  // every benchmark here reports in ms
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& run : runs)
      // One run, or the median of repeated runs (bench/run.sh reports aggregates only).
      if (run.run_type == Run::RT_Iteration) milliseconds[run.benchmark_name()] = run.GetAdjustedRealTime();
      else if (run.aggregate_name == "median") milliseconds[run.run_name.str()] = run.GetAdjustedRealTime();
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  auto& s = reporter.milliseconds;
  auto get = [&](const std::string& name) { return s.count(name) ? s[name] : 0.0; };
  std::printf("\nratios against lexing alone (same run):\n");
  for (int n : {100, 1000, 10000}) {
    std::string arg = "/" + std::to_string(n);
    double lex = get("BM_Lex" + arg), parse = get("BM_Parse" + arg), full = get("BM_ParseAnalyze" + arg);
    if (lex <= 0) continue;
    std::printf("  %5d rules: parse %.2fx lex, parse+analyse %.2fx lex, %.1f us per rule, %.2f MB/s\n", n,
                parse / lex, full / lex, full * 1e3 / n, program(n).size() / (full * 1e3));
  }
  double a = get("BM_ParseAnalyze/1000"), b = get("BM_ParseAnalyze/10000");
  if (a > 0) std::printf("scaling: 10x the rules takes %.2fx the time (target <= 11x)\n", b / a);
  std::printf("10 000 rules parse+analyse: %.1f ms (target < 100 ms); with freeing the result %.1f ms\n", b,
              get("BM_ParseAnalyzeFree/10000"));
  double antlr = get("BM_ParseAntlrOnly/10000"), fullParse = get("BM_Parse/10000");
  if (antlr > 0 && fullParse > 0)
    std::printf("parse, 10 000 rules: %.1f ms, ANTLR alone %.1f ms: %.1fx faster\n", fullParse, antlr, antlr / fullParse);
  double again = get("BM_Reanalyze/10000");
  if (again > 0) std::printf("reanalysis after typing one character, 10 000 rules: %.2f ms, %.1fx faster than analysing\n", again,
                             b / again);
  benchmark::Shutdown();
  return 0;
}

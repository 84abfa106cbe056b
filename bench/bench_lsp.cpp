// Language server latency: didChange → publishDiagnostics, completion and hover, on generated
// 1 000- and 20 000-line rule files, through the real protocol layer (LspServer with an
// in-memory sink). Reports p50/p99 per operation and resident memory per open document.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <malloc.h>
#include <random>
#include <string>
#include <vector>

#include "mcl/engine/model_provider.h"
#include "mcl/lsp/lsp_server.h"
#include "mcl/lsp/workspace.h"
#include "mcl/project/allocator.h"

namespace {

using Json = nlohmann::json;

// A program of about `lines` lines: attributes, models, then two-line rules calling the next.
std::string generate(int lines) {
  std::string text;
  const int attrs = 40;
  for (int i = 0; i < attrs; ++i) text += "attr float a" + std::to_string(i) + " (0, 1, 0.5);\n";
  text += "model Tyre \"" MCL_SOURCE_DIR "/examples/parts/tyre\";\n";
  text += "model Cabin \"" MCL_SOURCE_DIR "/examples/parts/car_cabin_4door\";\n";
  text += "start R0;\n";
  int rules = (lines - attrs - 4) / 2;
  for (int r = 0; r < rules; ++r) {
    std::string next = r + 1 < rules ? "R" + std::to_string(r + 1) : "Leaf";
    text += "R" + std::to_string(r) + " -> a" + std::to_string(r % attrs) + " > 0.5 ? container(1, 0.5, 1, Left, " +
            next + ") : render(Tyre),\n    shape(long, a" + std::to_string((r + 7) % attrs) + "), container(" + next + ");\n";
  }
  text += "Leaf -> render(Cabin);\n";
  return text;
}

// The same shape with `rules` rules (two lines each) after the 44 lines of declarations.
int linesForRules(int rules) { return 2 * rules + 44; }

struct Harness {
  mcl::engine::PartCache parts;
  mcl::lsp::Workspace workspace;
  std::vector<Json> sent;
  mcl::lsp::LspServer server;
  std::string uri = "file:///bench/generated.mcl";
  std::string text;
  int version = 1;

  static mcl::lsp::WorkspaceOptions options(mcl::engine::PartCache& p) {
    mcl::lsp::WorkspaceOptions o;
    o.models = &p;
    return o;
  }
  explicit Harness(int lines)
      : workspace(options(parts)), server(workspace, [this](const Json& m) { sent.push_back(m); }) {
    mcl::project::keepFreedMemoryForReuse();  // as mcl-lsp does
    text = generate(lines);
    // The parts lie in the source tree: it is the workspace, so the rule file may reach them.
    handle({{"jsonrpc", "2.0"}, {"id", 1}, {"method", "initialize"},
            {"params", {{"capabilities", Json::object()}, {"rootUri", "file://" MCL_SOURCE_DIR}}}});
    handle({{"jsonrpc", "2.0"}, {"method", "textDocument/didOpen"},
            {"params", {{"textDocument", {{"uri", uri}, {"languageId", "mcl"}, {"version", 1}, {"text", text}}}}}});
    server.publishStale();
    sent.clear();
  }
  void handle(const Json& message) { server.dispatcher().handle(message); }
  // The edits below change the rule nearest the middle of the file: `removed` bytes at `offset`
  // into the first `anchor` after its start become `inserted`. The server's text must stay equal
  // to `text` (checked by the benchmarks). Building the message is the client's work, so the
  // latency benchmarks time only handling it.
  Json changeMiddleRule(const std::string& anchor, std::size_t offset, std::size_t removed, const std::string& inserted) {
    return changeLine(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) / 2, "R", anchor, offset,
                      removed, inserted);
  }
  // The same at the first line from `line` on that starts with `lineStart`.
  Json changeLine(std::size_t line, const std::string& lineStart, const std::string& anchor, std::size_t offset,
                  std::size_t removed, const std::string& inserted) {
    std::size_t start = 0;
    for (std::size_t l = 0; l < line; ++l) start = text.find('\n', start) + 1;
    while (text.compare(start, lineStart.size(), lineStart) != 0) {
      start = text.find('\n', start) + 1;
      ++line;
    }
    const std::size_t column = text.find(anchor, start) + offset - start;
    text.replace(start + column, removed, inserted);
    Json range{{"start", {{"line", line}, {"character", column}}}, {"end", {{"line", line}, {"character", column + removed}}}};
    return {{"jsonrpc", "2.0"}, {"method", "textDocument/didChange"},
            {"params", {{"textDocument", {{"uri", uri}, {"version", ++version}}},
                        {"contentChanges", {{{"range", range}, {"text", inserted}}}}}}};
  }
  // `removed` bytes at `column` of `line` become `inserted` (columns count bytes: the text is ASCII).
  Json changeAt(std::size_t line, std::size_t column, std::size_t removed, const std::string& inserted) {
    const std::size_t start = lineStart(line);
    text.replace(start + column, removed, inserted);
    Json range{{"start", {{"line", line}, {"character", column}}}, {"end", {{"line", line}, {"character", column + removed}}}};
    return {{"jsonrpc", "2.0"}, {"method", "textDocument/didChange"},
            {"params", {{"textDocument", {{"uri", uri}, {"version", ++version}}},
                        {"contentChanges", {{{"range", range}, {"text", inserted}}}}}}};
  }
  Json hoverAt(std::size_t line, std::size_t column, int id) const {
    return {{"jsonrpc", "2.0"}, {"id", id}, {"method", "textDocument/hover"},
            {"params", {{"textDocument", {{"uri", uri}}}, {"position", {{"line", line}, {"character", column}}}}}};
  }
  std::size_t lineStart(std::size_t line) const {
    std::size_t start = 0;
    for (std::size_t l = 0; l < line; ++l) start = text.find('\n', start) + 1;
    return start;
  }
  std::size_t lineLength(std::size_t line) const {
    const std::size_t start = lineStart(line);
    const std::size_t end = text.find('\n', start);
    return (end == std::string::npos ? text.size() : end) - start;
  }
  std::size_t lineCount() const { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }
  // Whether the last message sent answers request `id`.
  bool answered(int id) const { return !sent.empty() && sent.back().value("id", -1) == id && sent.back().contains("result"); }
  void edit() { handle(nextEdit()); }
  // Types a digit after the condition's 0.5, or deletes it again: the edit a user makes.
  Json nextEdit() {
    const bool typing = version % 2 == 1;
    return changeMiddleRule(" > 0.5", 6, typing ? 0 : 1, typing ? "5" : "");
  }
  // Renders the other model, or back: an edit that changes what the graph checks read.
  Json nextGraphEdit() {
    const bool toCabin = version % 2 == 1;
    return toCabin ? changeMiddleRule("render(Tyre)", 0, 12, "render(Cabin)") : changeMiddleRule("render(Cabin)", 0, 13, "render(Tyre)");
  }
  // Deletes the closing parenthesis of the first call, or types it again: a half-typed call.
  Json nextSyntaxErrorEdit() {
    const bool breaking = version % 2 == 1;
    return breaking ? changeMiddleRule(") : render", 0, 1, "") : changeMiddleRule(" : render", 0, 0, ")");
  }
  // Changes an attribute's default (0.5 to 0.55 and back): an edit outside every rule, which
  // the server answers with a full re-analysis.
  Json nextDeclarationEdit() {
    const bool typing = version % 2 == 1;
    return changeLine(20, "attr", ", 0.5", 5, typing ? 0 : 1, typing ? "5" : "");
  }
  Json positionAfter(const std::string& needle) const {
    std::size_t at = text.find(needle, text.size() / 2) + needle.size();
    std::size_t line = static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
    std::size_t lineStart = text.rfind('\n', at - 1) + 1;
    return {{"line", line}, {"character", at - lineStart}};
  }
};

double percentile(std::vector<double> samples, double p) {
  std::sort(samples.begin(), samples.end());
  return samples[std::min(samples.size() - 1, static_cast<std::size_t>(p * static_cast<double>(samples.size())))];
}

void report(benchmark::State& state, const std::vector<double>& ms) {
  state.counters["p50_ms"] = percentile(ms, 0.50);
  state.counters["p99_ms"] = percentile(ms, 0.99);
}

template <class Fn>
void timed(benchmark::State& state, std::vector<double>& ms, Fn&& fn) {
  auto t0 = std::chrono::steady_clock::now();
  fn();
  ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  (void)state;
}

void BM_DidChangeToDiagnostics(benchmark::State& state) {
  Harness h(static_cast<int>(state.range(0)));
  std::vector<double> ms;
  for (auto _ : state) {
    const Json change = h.nextEdit();
    timed(state, ms, [&] {
      h.handle(change);
      h.server.publishStale();
    });
    if (h.sent.empty() || h.sent.back().value("method", "") != "textDocument/publishDiagnostics")
      state.SkipWithError("no diagnostics were published");
    h.sent.clear();
  }
  // The benchmark is meant with the parts loaded: no finding may say they could not be read.
  for (const auto& d : h.workspace.diagnostics("/bench/generated.mcl"))
    if (d.code == "MCL010" || d.code == "MCL011" || d.code == "MCL019") state.SkipWithError(("a part was not loaded: " + d.message).c_str());
  const std::string* served = h.workspace.text("/bench/generated.mcl");
  if (!served || *served != h.text) state.SkipWithError("the server's text differs from the edited text");
  report(state, ms);
}

// The same latency for an edit that changes the call graph's input (a render): a patch that runs
// the graph checks again.
void didChangeLatency(benchmark::State& state, Json (Harness::*nextEdit)()) {
  Harness h(static_cast<int>(state.range(0)));
  std::vector<double> ms;
  for (auto _ : state) {
    const Json change = (h.*nextEdit)();
    timed(state, ms, [&] {
      h.handle(change);
      h.server.publishStale();
    });
    if (h.sent.empty() || h.sent.back().value("method", "") != "textDocument/publishDiagnostics")
      state.SkipWithError("no diagnostics were published");
    h.sent.clear();
  }
  const std::string* served = h.workspace.text("/bench/generated.mcl");
  if (!served || *served != h.text) state.SkipWithError("the server's text differs from the edited text");
  report(state, ms);
}
void BM_DidChangeGraphToDiagnostics(benchmark::State& state) { didChangeLatency(state, &Harness::nextGraphEdit); }
// And for a syntax error appearing and going again, which the parser must recover from.
void BM_DidChangeSyntaxErrorToDiagnostics(benchmark::State& state) {
  didChangeLatency(state, &Harness::nextSyntaxErrorEdit);
}

// And for an edit outside every rule: the whole program is analysed again.
void BM_DidChangeDeclarationToDiagnostics(benchmark::State& state) {
  didChangeLatency(state, &Harness::nextDeclarationEdit);
}

// What a user typing waits for: didChange, then a hover on the edited line, until its answer (the
// hover needs the analysis of the new text). `nextEdit(line, column)` makes the change and says
// where to hover; each iteration is an edit and then its undo, both timed.
template <class NextEdit>
void typingLatency(benchmark::State& state, Harness& h, NextEdit&& nextEdit) {
  std::vector<double> ms, cpuMs;
  int id = 100;
  for (auto _ : state) {
    for (int half = 0; half < 2; ++half) {
      std::size_t line = 0, column = 0;
      const Json change = nextEdit(half == 1, line, column);
      const Json hover = h.hoverAt(line, column, ++id);
      // Thread CPU time too: on a shared machine the wall clock also counts other processes.
      timespec cpu0, cpu1;
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu0);
      timed(state, ms, [&] {
        h.handle(change);
        h.handle(hover);
      });
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu1);
      cpuMs.push_back(double(cpu1.tv_sec - cpu0.tv_sec) * 1e3 + double(cpu1.tv_nsec - cpu0.tv_nsec) / 1e6);
      if (!h.answered(id)) state.SkipWithError("the hover was not answered");
      h.sent.clear();
      h.server.publishStale();  // the idle loop's publish, after the answer
      h.sent.clear();
    }
  }
  const std::string* served = h.workspace.text("/bench/generated.mcl");
  if (!served || *served != h.text) state.SkipWithError("the server's text differs from the edited text");
  report(state, ms);
  state.counters["cpu_p50_ms"] = percentile(cpuMs, 0.50);
  state.counters["cpu_p99_ms"] = percentile(cpuMs, 0.99);
}

// The headline: a keystroke (a space or a letter) at a random position of a random line of a
// file of state.range(0) rules, and its undo. Fixed seed, so every run types the same keys.
void BM_KeystrokeAnywhere(benchmark::State& state) {
  Harness h(linesForRules(static_cast<int>(state.range(0))));
  std::mt19937 random(14);
  const std::size_t lines = h.lineCount();
  std::size_t line = 0, column = 0;
  typingLatency(state, h, [&](bool undo, std::size_t& hoverLine, std::size_t& hoverColumn) {
    if (!undo) {
      line = std::uniform_int_distribution<std::size_t>(0, lines - 1)(random);
      column = std::uniform_int_distribution<std::size_t>(0, h.lineLength(line))(random);
    }
    hoverLine = line;
    hoverColumn = column;
    static const char* keys[] = {" ", "x"};
    return undo ? h.changeAt(line, column, 1, "") : h.changeAt(line, column, 0, keys[random() % 2]);
  });
}

// An edit outside every rule: an attribute's default (0.5 → 0.55 and back), hovering on its line.
void BM_AttributeDefaultEdit(benchmark::State& state) {
  Harness h(linesForRules(static_cast<int>(state.range(0))));
  const std::size_t line = 20;  // "attr float a20 (0, 1, 0.5);"
  const std::size_t column = h.text.find(", 0.5", h.lineStart(line)) + 5 - h.lineStart(line);
  typingLatency(state, h, [&](bool undo, std::size_t& hoverLine, std::size_t& hoverColumn) {
    hoverLine = line;
    hoverColumn = 12;  // on the name a20
    return undo ? h.changeAt(line, column, 1, "") : h.changeAt(line, column, 0, "5");
  });
}

void BM_Completion(benchmark::State& state) {
  Harness h(static_cast<int>(state.range(0)));
  Json position = h.positionAfter("container(1, 0.5, 1, ");
  std::vector<double> ms;
  int id = 10;
  for (auto _ : state) {
    h.edit();  // completion runs right after a keystroke, before the idle re-analysis
    timed(state, ms, [&] {
      h.handle({{"jsonrpc", "2.0"}, {"id", ++id}, {"method", "textDocument/completion"},
                {"params", {{"textDocument", {{"uri", h.uri}}}, {"position", position}}}});
    });
    if (h.sent.empty() || h.sent.back()["result"]["items"].empty()) state.SkipWithError("no completion items");
    h.sent.clear();
    h.server.publishStale();
    h.sent.clear();
  }
  report(state, ms);
}

void BM_Hover(benchmark::State& state) {
  Harness h(static_cast<int>(state.range(0)));
  Json position = h.positionAfter("shape(long, a");
  std::vector<double> ms;
  int id = 10;
  for (auto _ : state) {
    h.edit();
    h.server.publishStale();  // the editor asks for hover after the diagnostics of its last edit
    h.sent.clear();
    timed(state, ms, [&] {
      h.handle({{"jsonrpc", "2.0"}, {"id", ++id}, {"method", "textDocument/hover"},
                {"params", {{"textDocument", {{"uri", h.uri}}}, {"position", position}}}});
    });
    if (h.sent.empty() || h.sent.back()["result"].is_null()) state.SkipWithError("no hover");
    h.sent.clear();
  }
  report(state, ms);
}

// Heap bytes in use (glibc): resident size would hide what a document keeps, because the
// parser's transient memory is freed and reused.
double heapKiB() { return static_cast<double>(mallinfo2().uordblks) / 1024.0; }

// Memory: several analysed 1 000-line documents open at once; resident growth per document.
void BM_MemoryPerDocument(benchmark::State& state) {
  for (auto _ : state) {
    mcl::engine::PartCache parts;
    mcl::lsp::WorkspaceOptions options;
    options.models = &parts;
    mcl::lsp::Workspace workspace(options);
    std::string text = generate(static_cast<int>(state.range(0)));
    workspace.open("/bench/warm.mcl", text, 1);
    workspace.diagnostics("/bench/warm.mcl");  // parts loaded, allocator warmed
    const int documents = 10;
    double before = heapKiB();
    for (int i = 0; i < documents; ++i) {
      std::string path = "/bench/doc" + std::to_string(i) + ".mcl";
      workspace.open(path, text, 1);
      benchmark::DoNotOptimize(workspace.diagnostics(path));
    }
    state.counters["KiB_per_document"] = (heapKiB() - before) / documents;
  }
}

}  // namespace

// Fewer samples at 20 000 lines: each one re-analyses the whole file.
BENCHMARK(BM_KeystrokeAnywhere)->Arg(20000)->Iterations(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KeystrokeAnywhere)->Arg(2000)->Iterations(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AttributeDefaultEdit)->Arg(20000)->Iterations(30)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DidChangeToDiagnostics)->Arg(1000)->Iterations(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DidChangeToDiagnostics)->Arg(20000)->Iterations(30)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DidChangeGraphToDiagnostics)->Arg(20000)->Iterations(30)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DidChangeSyntaxErrorToDiagnostics)->Arg(20000)->Iterations(30)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DidChangeDeclarationToDiagnostics)->Arg(1000)->Iterations(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DidChangeDeclarationToDiagnostics)->Arg(20000)->Iterations(30)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Completion)->Arg(1000)->Iterations(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Completion)->Arg(20000)->Iterations(30)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Hover)->Arg(1000)->Iterations(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Hover)->Arg(20000)->Iterations(30)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MemoryPerDocument)->Arg(1000)->Iterations(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();

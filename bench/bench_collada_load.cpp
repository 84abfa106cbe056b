// COLLADA load speed: our loader against `assimp info` (Debian assimp-utils) on the same corpus
// files in the same run. Three measurements per file:
//   Load/<file>          loadColladaFile in this process (what the generator and checker pay)
//   McLPartProcess/<f>   `mcl-part FILE --json` as a fresh process (start-up + load + print)
//   AssimpInfo/<file>    `assimp info FILE` as a fresh process (start-up + import + print)
// The summary prints assimp ÷ ours for both of ours; the target is at least 5×. Times are CPU
// times (for the processes: the child's user + system time from wait4), so that other work on a
// shared machine skews the ratio less; wall times are printed alongside. Each ratio is given for
// the mean and for the best iteration (the best is the least disturbed by other load).
#include "bench_support.h"
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "mcl/engine/collada.h"

extern char** environ;

namespace {

using mcl::bench::runQuietly;
using mcl::bench::runProcess;
using mcl::bench::threadCpuSeconds;

const std::string kCorpus = std::string(MCL_SOURCE_DIR) + "/../shared/corpus/";
const std::string kMclPart = std::string(MCL_BINARY_DIR) + "/engine/mcl-part";
const char* const kAssimp = "/usr/bin/assimp";

const std::vector<std::string> kFiles = {
    "assimp-collada/duck.dae",
    "assimp-collada/COLLADA.dae",
    "assimp-collada/teapots.DAE",
    "assimp-collada/sphere.dae",
    "assimp-collada/Cinema4D.dae",
    "collada-cts/library_visual_scenes/visual_scene/node/instance_node/instance_node_of_controller/"
    "instance_node_of_controller.dae",
    "collada-cts/library_controllers/controller/morph/morph_vertices_with_position_normal_texture_color/"
    "morph_vertices_with_position_normal_texture_color.dae",
};


void loadInProcess(benchmark::State& state, const std::string& file) {
  const std::string path = kCorpus + file;
  std::size_t triangles = 0;
  double best = 1e9;
  for (auto _ : state) {
    const double start = threadCpuSeconds();
    mcl::engine::LoadError error;
    auto part = mcl::engine::loadColladaFile(path, error);
    if (!part) {
      state.SkipWithError(error.format().c_str());
      return;
    }
    triangles = part->triangleCount();
    benchmark::DoNotOptimize(part);
    best = std::min(best, threadCpuSeconds() - start);
  }
  state.counters["triangles"] = double(triangles);
  state.counters["best_ms"] = 1e3 * best;
  state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(std::filesystem::file_size(path)));
}


// Collects real times per benchmark name, for the ratios printed after the run.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> seconds;      // mean CPU seconds per iteration, by "Kind/file"
  std::map<std::string, double> bestSeconds;  // the best iteration's CPU seconds
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& run : runs)
      if (!run.error_occurred && run.iterations > 0) {
        const std::string& name = run.run_name.function_name;
        seconds[name] = (name.rfind("Load/", 0) == 0 ? run.cpu_accumulated_time : run.real_accumulated_time) /
                        double(run.iterations);
        auto best = run.counters.find("best_ms");
        if (best != run.counters.end()) bestSeconds[name] = 1e-3 * best->second.value;
      }
    ConsoleReporter::ReportRuns(runs);
  }
};

std::string shortName(const std::string& file) { return std::filesystem::path(file).filename().string(); }

}  // namespace

int main(int argc, char** argv) {
  for (const auto& file : kFiles) {
    const std::string name = shortName(file);
    benchmark::RegisterBenchmark(("Load/" + name).c_str(), loadInProcess, file)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("McLPartProcess/" + name).c_str(), runProcess,
                                 std::vector<std::string>{kMclPart, kCorpus + file, "--json"})
        ->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(20);
    benchmark::RegisterBenchmark(("AssimpInfo/" + name).c_str(), runProcess,
                                 std::vector<std::string>{kAssimp, "info", kCorpus + file})
        ->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(10);
  }
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  std::printf("\nassimp info ÷ ours, CPU time (target ≥ 5×)\n%-56s %10s %10s %10s %10s\n", "file", "in-proc", "best",
              "mcl-part", "best");
  double sums[6] = {0, 0, 0, 0, 0, 0};  // assimp, load, process; mean then best
  for (const auto& file : kFiles) {
    const std::string name = shortName(file);
    auto get = [&](const std::map<std::string, double>& from, const std::string& prefix) {
      auto it = from.find(prefix + name);
      return it == from.end() ? 0.0 : it->second;
    };
    const double values[6] = {get(reporter.seconds, "AssimpInfo/"),         get(reporter.seconds, "Load/"),
                              get(reporter.seconds, "McLPartProcess/"),     get(reporter.bestSeconds, "AssimpInfo/"),
                              get(reporter.bestSeconds, "Load/"),           get(reporter.bestSeconds, "McLPartProcess/")};
    if (values[0] <= 0 || values[1] <= 0 || values[2] <= 0) continue;
    for (int k = 0; k < 6; ++k) sums[k] += values[k];
    std::printf("%-56s %9.1fx %9.1fx %9.1fx %9.1fx\n", name.c_str(), values[0] / values[1], values[3] / values[4],
                values[0] / values[2], values[3] / values[5]);
  }
  if (sums[1] > 0)
    std::printf("%-56s %9.1fx %9.1fx %9.1fx %9.1fx\n", "all files", sums[0] / sums[1], sums[3] / sums[4],
                sums[0] / sums[2], sums[3] / sums[5]);
  benchmark::Shutdown();
  return 0;
}

// glTF part load speed: every bundled part (examples/parts/*.glb) against the same part as
// COLLADA (.dae) in this process, and `mcl-part --json` on the .glb against `assimp info` on the
// same .glb as fresh processes. Four measurements per part:
//   LoadGlb/<part>         loadGltfFile in this process (what the generator and checker pay)
//   LoadDae/<part>         loadColladaFile on the part's .dae, in this process
//   McLPartProcess/<part>  `mcl-part PART.glb --json` as a fresh process (start-up + load + print)
//   AssimpInfo/<part>      `assimp info PART.glb` as a fresh process (start-up + import + print)
// The summary prints .dae ÷ .glb in process and assimp ÷ mcl-part as processes, per part and
// over all parts. Times are CPU times (for the processes: the child's user + system time from
// wait4), so that other work on a shared machine skews the ratios less; each ratio is given for
// the mean and for the best iteration. When examples/parts/ has no .glb files they are made with
// `mcl-part --convert` into the build tree; without mcl-part the run says so and measures nothing.
#include "bench_support.h"
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "mcl/engine/collada.h"
#include "mcl/engine/gltf.h"

extern char** environ;

namespace {

using mcl::bench::runQuietly;
using mcl::bench::runProcess;
using mcl::bench::threadCpuSeconds;

namespace fs = std::filesystem;

const std::string kParts = std::string(MCL_SOURCE_DIR) + "/examples/parts";
const std::string kMclPart = std::string(MCL_BINARY_DIR) + "/engine/mcl-part";
const std::string kConverted = std::string(MCL_BINARY_DIR) + "/bench/gltf-parts";
const char* const kAssimp = "/usr/bin/assimp";

struct PartFiles {
  std::string name, glb, dae;
};


// The bundled parts that exist in both formats; .glb files made with mcl-part --convert when
// examples/parts/ has none.
std::vector<PartFiles> findParts() {
  std::vector<PartFiles> parts;
  bool anyGlb = false;
  for (const auto& entry : fs::directory_iterator(kParts)) anyGlb = anyGlb || entry.path().extension() == ".glb";
  std::string glbFolder = kParts;
  if (!anyGlb) {
    if (!fs::exists(kMclPart)) {
      std::fprintf(stderr, "bench_gltf_load: no examples/parts/*.glb and no %s to make them: nothing to measure\n",
                   kMclPart.c_str());
      return parts;
    }
    std::fprintf(stderr, "bench_gltf_load: no examples/parts/*.glb; converting the .dae parts into %s\n",
                 kConverted.c_str());
    fs::create_directories(kConverted);
    for (const auto& entry : fs::directory_iterator(kParts)) {
      if (entry.path().extension() != ".dae") continue;
      const std::string out = kConverted + "/" + entry.path().stem().string() + ".glb";
      double cpu = 0;
      if (runQuietly({kMclPart, "--convert", entry.path().string(), "-o", out}, cpu) != 0)
        std::fprintf(stderr, "bench_gltf_load: converting %s failed\n", entry.path().c_str());
    }
    glbFolder = kConverted;
  }
  for (const auto& entry : fs::directory_iterator(glbFolder)) {
    if (entry.path().extension() != ".glb") continue;
    const std::string stem = entry.path().stem().string();
    const std::string dae = kParts + "/" + stem + ".dae";
    if (fs::exists(dae)) parts.push_back({stem, entry.path().string(), dae});
  }
  std::sort(parts.begin(), parts.end(), [](const PartFiles& a, const PartFiles& b) { return a.name < b.name; });
  return parts;
}

template <typename LoadFn>
void loadInProcess(benchmark::State& state, const std::string& path, LoadFn load) {
  std::size_t triangles = 0;
  double best = 1e9;
  for (auto _ : state) {
    const double start = threadCpuSeconds();
    mcl::engine::LoadError error;
    auto part = load(path, error);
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
  state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(fs::file_size(path)));
}


// Collects times per benchmark name, for the ratios printed after the run.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> seconds;      // mean CPU seconds per iteration, by "Kind/part"
  std::map<std::string, double> bestSeconds;  // the best iteration's CPU seconds
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& run : runs)
      if (!run.error_occurred && run.iterations > 0 && run.run_type == Run::RT_Iteration) {
        const std::string& name = run.run_name.function_name;
        seconds[name] = (name.rfind("Load", 0) == 0 ? run.cpu_accumulated_time : run.real_accumulated_time) /
                        double(run.iterations);
        auto best = run.counters.find("best_ms");
        if (best != run.counters.end())
          bestSeconds[name] = bestSeconds.count(name) ? std::min(bestSeconds[name], 1e-3 * best->second.value)
                                                      : 1e-3 * best->second.value;
      }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  const auto parts = findParts();
  for (const auto& p : parts) {
    benchmark::RegisterBenchmark(("LoadGlb/" + p.name).c_str(), [p](benchmark::State& s) {
      loadInProcess(s, p.glb, [](const std::string& path, mcl::engine::LoadError& e) {
        return mcl::engine::loadGltfFile(path, e);
      });
    })->Unit(benchmark::kMicrosecond)->MinTime(0.1);
    benchmark::RegisterBenchmark(("LoadDae/" + p.name).c_str(), [p](benchmark::State& s) {
      loadInProcess(s, p.dae, [](const std::string& path, mcl::engine::LoadError& e) {
        return mcl::engine::loadColladaFile(path, e);
      });
    })->Unit(benchmark::kMicrosecond)->MinTime(0.1);
    benchmark::RegisterBenchmark(("McLPartProcess/" + p.name).c_str(), runProcess,
                                 std::vector<std::string>{kMclPart, p.glb, "--json"})
        ->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(10);
    benchmark::RegisterBenchmark(("AssimpInfo/" + p.name).c_str(), runProcess,
                                 std::vector<std::string>{kAssimp, "info", p.glb})
        ->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(5);
  }
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  std::printf("\n.dae ÷ .glb in process, assimp info ÷ mcl-part --json on the .glb, CPU time\n"
              "%-22s %10s %10s %10s %10s\n", "part", "in-proc", "best", "process", "best");
  double sums[8] = {0};  // dae, glb, assimp, mcl-part; mean then best
  std::size_t counted = 0;
  for (const auto& p : parts) {
    auto get = [&](const std::map<std::string, double>& from, const std::string& prefix) {
      auto it = from.find(prefix + p.name);
      return it == from.end() ? 0.0 : it->second;
    };
    const double v[8] = {get(reporter.seconds, "LoadDae/"),        get(reporter.seconds, "LoadGlb/"),
                         get(reporter.seconds, "AssimpInfo/"),     get(reporter.seconds, "McLPartProcess/"),
                         get(reporter.bestSeconds, "LoadDae/"),    get(reporter.bestSeconds, "LoadGlb/"),
                         get(reporter.bestSeconds, "AssimpInfo/"), get(reporter.bestSeconds, "McLPartProcess/")};
    if (v[0] <= 0 || v[1] <= 0 || v[2] <= 0 || v[3] <= 0) continue;
    ++counted;
    for (int k = 0; k < 8; ++k) sums[k] += v[k];
    std::printf("%-22s %9.1fx %9.1fx %9.1fx %9.1fx\n", p.name.c_str(), v[0] / v[1], v[4] / v[5], v[2] / v[3],
                v[6] / v[7]);
  }
  if (counted)
    std::printf("%-22s %9.1fx %9.1fx %9.1fx %9.1fx\n(%zu parts; sums: .glb %.3f ms, .dae %.3f ms in process; "
                "mcl-part %.1f ms, assimp %.1f ms as processes)\n",
                "all parts", sums[0] / sums[1], sums[4] / sums[5], sums[2] / sums[3], sums[6] / sums[7], counted,
                1e3 * sums[1], 1e3 * sums[0], 1e3 * sums[3], 1e3 * sums[2]);
  else
    std::printf("no part measured in both formats\n");
  benchmark::Shutdown();
  return 0;
}

// COLLADA load speed: our loader against `assimp info` (Debian assimp-utils) on the same corpus
// files in the same run. Three measurements per file:
//   Load/<file>          loadColladaFile in this process (what the generator and checker pay)
//   McLPartProcess/<f>   `mcl-part FILE --json` as a fresh process (start-up + load + print)
//   AssimpInfo/<file>    `assimp info FILE` as a fresh process (start-up + import + print)
// The summary prints assimp ÷ ours for both of ours; the target is at least 5×. Times are CPU
// times (for the processes: the child's user + system time from wait4), so that other work on a
// shared machine does not skew the ratio; wall times are printed alongside.
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "mcl/engine/collada.h"

extern char** environ;

namespace {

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

// Runs a program with its output discarded; returns its exit status (-1 when it could not start)
// and the CPU seconds it used.
int runQuietly(const std::vector<std::string>& argv, double& cpuSeconds) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  struct rusage usage {};
  wait4(pid, &status, 0, &usage);
  cpuSeconds = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
               1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void loadInProcess(benchmark::State& state, const std::string& file) {
  const std::string path = kCorpus + file;
  std::size_t triangles = 0;
  for (auto _ : state) {
    mcl::engine::LoadError error;
    auto part = mcl::engine::loadColladaFile(path, error);
    if (!part) {
      state.SkipWithError(error.format().c_str());
      return;
    }
    triangles = part->triangleCount();
    benchmark::DoNotOptimize(part);
  }
  state.counters["triangles"] = double(triangles);
  state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(std::filesystem::file_size(path)));
}

void runProcess(benchmark::State& state, std::vector<std::string> argv) {
  if (!std::filesystem::exists(argv[0])) {
    state.SkipWithError((argv[0] + " is not installed or not built").c_str());
    return;
  }
  double wall = 0;
  for (auto _ : state) {
    double cpu = 0;
    const auto start = std::chrono::steady_clock::now();
    if (runQuietly(argv, cpu) != 0) {
      state.SkipWithError(("failed: " + argv[0] + " " + argv[1]).c_str());
      return;
    }
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.SetIterationTime(cpu);
  }
  state.counters["wall_ms"] = 1e3 * wall / double(state.iterations());
}

// Collects real times per benchmark name, for the ratios printed after the run.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> seconds;  // CPU seconds per iteration, by "Kind/file"
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& run : runs)
      if (!run.error_occurred && run.iterations > 0)
        seconds[run.run_name.function_name] =
            (run.run_name.function_name.rfind("Load/", 0) == 0 ? run.cpu_accumulated_time : run.real_accumulated_time) /
            double(run.iterations);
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

  std::printf("\nassimp info ÷ ours, CPU time (target ≥ 5×)\n%-60s %12s %12s\n", "file", "in-process", "mcl-part");
  double totalAssimp = 0, totalLoad = 0, totalProcess = 0;
  for (const auto& file : kFiles) {
    const std::string name = shortName(file);
    auto get = [&](const std::string& prefix) {
      auto it = reporter.seconds.find(prefix + name);
      return it == reporter.seconds.end() ? 0.0 : it->second;
    };
    const double assimp = get("AssimpInfo/"), load = get("Load/"), process = get("McLPartProcess/");
    if (assimp <= 0 || load <= 0) continue;
    totalAssimp += assimp, totalLoad += load, totalProcess += process;
    std::printf("%-60s %11.1fx %11.1fx\n", name.c_str(), assimp / load, process > 0 ? assimp / process : 0.0);
  }
  if (totalLoad > 0)
    std::printf("%-60s %11.1fx %11.1fx\n", "all files", totalAssimp / totalLoad,
                totalProcess > 0 ? totalAssimp / totalProcess : 0.0);
  benchmark::Shutdown();
  return 0;
}

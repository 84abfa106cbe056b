// Shared by the benchmark programs: a child process with its output discarded, a benchmark of
// such runs, this thread's CPU time, and main() for programs that print a summary first.
#pragma once
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

extern char** environ;

namespace mcl::bench {

// Runs a program with its output discarded; returns its exit status (-1 when it could not start)
// and the CPU seconds it used.
inline int runQuietly(const std::vector<std::string>& argv, double& cpuSeconds) {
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

// main() of a benchmark program that first prints a summary it measures itself.
inline int runWithSummary(int argc, char** argv, void (*printSummary)()) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  printSummary();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

inline double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// One benchmark iteration per run of `argv`: the child's CPU time is the iteration's time;
// wall time and the best run are counters.
inline void runProcess(benchmark::State& state, std::vector<std::string> argv) {
  if (!std::filesystem::exists(argv[0])) {
    state.SkipWithError((argv[0] + " is not installed or not built").c_str());
    return;
  }
  double wall = 0, best = 1e9;
  for (auto _ : state) {
    double cpu = 0;
    const auto start = std::chrono::steady_clock::now();
    if (runQuietly(argv, cpu) != 0) {
      std::string command;
      for (const auto& a : argv) command += (command.empty() ? "" : " ") + a;
      state.SkipWithError(("failed: " + command).c_str());
      return;
    }
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.SetIterationTime(cpu);
    best = std::min(best, cpu);
  }
  state.counters["wall_ms"] = 1e3 * wall / double(state.iterations());
  state.counters["best_ms"] = 1e3 * best;
}

}  // namespace mcl::bench

// Generation speed and memory on the example car (examples/hatchback/hatchback.mcl):
// vehicles/s and output triangles/s on one core and on all cores (generate + write .glb),
// against a plain memcpy of the same output bytes measured in the same run; then peak memory
// after 100 and after 10 000 vehicles. Targets: ≥ 1 000 vehicles/s and ≥ 30 M triangles/s per
// core; peak after 10 000 within 10 % of the peak after 100. Then a LOD chain of 3 levels (LOD 0
// and two simplified levels, --lod 3) against the plain generation, interleaved in the same run:
// target at most 3× the plain generation's CPU time per vehicle.
// And the cost of procedural wear: the same vehicles with wear = 1 against wear = 0 (target: at
// most 2×).
#include <sys/resource.h>

#include <atomic>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <thread>

#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "mcl/engine/export.h"
#include "mcl/engine/generator.h"
#include "mcl/engine/lod_builder.h"
#include "mcl/engine/model_provider.h"

using namespace mcl;
using namespace mcl::engine;

namespace {

struct Loaded {
  PartCache parts;
  std::unique_ptr<Program> program;
  std::shared_ptr<const CompiledProgram> compiled;
};

Loaded& example() {
  static Loaded* loaded = [] {
    auto* l = new Loaded;
    FileSystemLoader loader;
    AnalysisOptions options;
    options.models = &l->parts;
    l->program = analyze(std::string(MCL_SOURCE_DIR) + "/examples/hatchback/hatchback.mcl", loader, options);
    std::vector<Diagnostic> errors;
    l->compiled = CompiledProgram::compile(*l->program, partSource(l->parts), errors);
    if (!l->compiled) {
      std::fprintf(stderr, "bench_generate: the example does not compile:\n");
      for (const auto& d : l->program->diagnostics) std::fprintf(stderr, "  %s %s\n", d.code.c_str(), d.message.c_str());
      for (const auto& d : errors) std::fprintf(stderr, "  %s %s\n", d.code.c_str(), d.message.c_str());
      std::exit(1);
    }
    return l;
  }();
  return *loaded;
}

// The levels of `mcl-gen --lod 3`, shared by every worker as mcl-gen's batch shares them.
const LodBuilder& lodChainOf3() {
  static const LodBuilder builder(LodSettings{{0.5f, 0.25f}}, example().compiled);
  return builder;
}

// One vehicle per seed, each drawing its own attributes, written to .glb in memory; with `lods`
// its levels of detail too.
struct Worker {
  Generator generator{example().compiled};
  Scene scene;
  LevelsOfDetail levels;
  std::string bytes;
  std::vector<Diagnostic> errors;
  std::size_t triangles = 0;
  const LodBuilder* lods = nullptr;
  double wear = -1;  // below 0: drawn with the other attributes

  void make(std::uint64_t seed) {
    GenerationRequest request;
    request.seed = seed;
    request.randomize = true;
    if (wear >= 0) request.values.push_back({"wear", wear});
    if (!generator.generate(request, scene, errors)) {
      std::fprintf(stderr, "bench_generate: generation failed: %s\n", errors.front().message.c_str());
      std::exit(1);
    }
    ExportOptions options;
    if (lods) {
      lods->build(scene, levels);
      options.levelsOfDetail = &levels;
    }
    writeGlb(scene, options, bytes);
    triangles += scene.triangleCount();
  }
};

double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

double peakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

// Rates per wall-clock second, and per CPU second of the workers (what one core does when it
// is not shared: the figure that stays meaningful on a busy machine).
struct Throughput {
  double vehiclesPerSecond = 0, trianglesPerSecond = 0, bytesPerSecond = 0;
  double vehiclesPerCpuSecond = 0, trianglesPerCpuSecond = 0;
};

Throughput measure(unsigned threads, std::size_t vehiclesPerThread, double wear = -1) {
  std::atomic<std::size_t> triangles{0}, bytes{0};
  std::atomic<long long> cpuNanoseconds{0};
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      Worker worker;
      worker.wear = wear;
      std::size_t written = 0;
      const double cpuStart = bench::threadCpuSeconds();
      for (std::size_t i = 0; i < vehiclesPerThread; ++i) {
        worker.make(t * vehiclesPerThread + i);
        written += worker.bytes.size();
      }
      cpuNanoseconds += static_cast<long long>((bench::threadCpuSeconds() - cpuStart) * 1e9);
      triangles += worker.triangles;
      bytes += written;
    });
  for (auto& thread : pool) thread.join();
  const double s = seconds(std::chrono::steady_clock::now() - start);
  const double vehicles = static_cast<double>(threads * vehiclesPerThread);
  const double cpu = cpuNanoseconds * 1e-9;
  return {vehicles / s, triangles / s, bytes / s, vehicles / cpu, triangles / cpu};
}

// The baseline: copying the bytes of one output file as often as vehicles were made.
double memcpyBytesPerSecond(std::size_t fileBytes) {
  std::string source(fileBytes, '\x5a'), target(fileBytes, '\0');
  const std::size_t repeats = std::max<std::size_t>(1, (std::size_t{2} << 30) / std::max<std::size_t>(fileBytes, 1));
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < repeats; ++i) {
    std::memcpy(target.data(), source.data(), fileBytes);
    benchmark::ClobberMemory();
    source[i % fileBytes] = static_cast<char>(i);
  }
  return repeats * static_cast<double>(fileBytes) / seconds(std::chrono::steady_clock::now() - start);
}

// CPU seconds per vehicle of `worker` over `count` vehicles from `seed`.
double cpuPerVehicle(Worker& worker, std::uint64_t seed, std::size_t count) {
  const double start = bench::threadCpuSeconds();
  for (std::size_t i = 0; i < count; ++i) worker.make(seed + i);
  return (bench::threadCpuSeconds() - start) / static_cast<double>(count);
}

// The LOD chain's cost as a ratio to the plain generation: rounds that alternate the two on the
// same seeds, so that both see the same load; the median round's ratio and its spread.
void printLodChainCost() {
  const double planStart = bench::threadCpuSeconds();
  {
    Worker first;
    first.lods = &lodChainOf3();
    first.make(0);  // plans every part the vehicle renders
  }
  const double planning = bench::threadCpuSeconds() - planStart;
  Worker plain, chain;
  chain.lods = &lodChainOf3();
  for (std::uint64_t seed = 0; seed < 100; ++seed) chain.make(seed);  // every part planned, buffers grown
  cpuPerVehicle(plain, 0, 100);
  constexpr int kRounds = 9;
  constexpr std::size_t kVehicles = 300;
  std::vector<double> ratios, plainTimes, chainTimes;
  for (int round = 0; round < kRounds; ++round) {
    const std::uint64_t seed = 1000 + round * kVehicles;
    plainTimes.push_back(cpuPerVehicle(plain, seed, kVehicles));
    chainTimes.push_back(cpuPerVehicle(chain, seed, kVehicles));
    ratios.push_back(chainTimes.back() / plainTimes.back());
  }
  const auto median = [](std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
  };
  double mean = 0, variance = 0;
  for (double r : ratios) mean += r / kRounds;
  for (double r : ratios) variance += (r - mean) * (r - mean) / (kRounds - 1);
  chain.make(0);
  std::printf("LOD chain of 3 levels (--lod 3: %zu/%zu/%zu triangles, %zu bytes): %.1f us per vehicle against %.1f us "
              "plain, CPU time; ratio %.2fx (median of %d rounds of %zu vehicles, cv %.1f %%; target <= 3x); planning "
              "the parts' levels once: %.1f ms\n",
              chain.scene.triangleCount(), chain.levels.levels[0].triangleCount(), chain.levels.levels[1].triangleCount(),
              chain.bytes.size(), median(chainTimes) * 1e6, median(plainTimes) * 1e6, median(ratios), kRounds, kVehicles,
              100 * std::sqrt(variance) / mean, planning * 1e3);
}

void printSummary() {
  Worker probe;
  probe.make(0);
  const std::size_t fileBytes = probe.bytes.size();
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  measure(1, 200);  // warm up
  const Throughput one = measure(1, 3000);
  const Throughput all = measure(cores, 3000);
  const double copy = memcpyBytesPerSecond(fileBytes);
  const Throughput plain = measure(1, 3000, 0.0);
  const Throughput worn = measure(1, 3000, 1.0);
  std::printf("== generate: examples/hatchback/hatchback.mcl, randomized attributes, generate + write .glb ==\n");
  std::printf("output per vehicle: %zu bytes, %zu triangles\n", fileBytes, probe.scene.triangleCount());
  std::printf("one core:   %8.0f vehicles/s  %6.2f M triangles/s wall clock; %8.0f vehicles/s  %6.2f M triangles/s "
              "per CPU second (target >= 1000 vehicles/s, >= 30 M triangles/s per core)\n",
              one.vehiclesPerSecond, one.trianglesPerSecond / 1e6, one.vehiclesPerCpuSecond, one.trianglesPerCpuSecond / 1e6);
  std::printf("%u cores:    %8.0f vehicles/s  %6.2f M triangles/s wall clock (%.0f vehicles/s per core); "
              "%8.0f vehicles/s per CPU second\n",
              cores, all.vehiclesPerSecond, all.trianglesPerSecond / 1e6, all.vehiclesPerSecond / cores,
              all.vehiclesPerCpuSecond);
  std::printf("baseline memcpy of the output bytes: %.0f files/s; generation takes %.1fx the time of the copy\n",
              copy / fileBytes, (copy / fileBytes) / one.vehiclesPerSecond);
  std::printf("wear: %8.0f vehicles/s per CPU second at wear 0, %8.0f at wear 1: wear costs %.2fx a plain "
              "generation (target <= 2x)\n",
              plain.vehiclesPerCpuSecond, worn.vehiclesPerCpuSecond, plain.vehiclesPerCpuSecond / worn.vehiclesPerCpuSecond);

  printLodChainCost();

  // Memory: one worker, the same as mcl-gen --count uses per thread.
  Worker worker;
  for (std::uint64_t seed = 0; seed < 100; ++seed) worker.make(seed);
  const double after100 = peakRssMb();
  for (std::uint64_t seed = 100; seed < 10000; ++seed) worker.make(seed);
  const double after10000 = peakRssMb();
  std::printf("peak RSS after 100 vehicles: %.1f MB, after 10000: %.1f MB (ratio %.3f, target <= 1.10)\n", after100,
              after10000, after10000 / after100);
  std::fflush(stdout);
}

void BM_GenerateGlb(benchmark::State& state) {
  Worker worker;
  std::uint64_t seed = static_cast<std::uint64_t>(state.thread_index()) << 32;
  for (auto _ : state) {
    worker.make(seed++);
    benchmark::DoNotOptimize(worker.bytes.data());
  }
  state.counters["vehicles/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["triangles/s"] = benchmark::Counter(static_cast<double>(worker.triangles), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GenerateGlb)->Unit(benchmark::kMicrosecond)->UseRealTime()->ThreadRange(1, 2);

void BM_GenerateGlbLodChainOf3(benchmark::State& state) {
  Worker worker;
  worker.lods = &lodChainOf3();
  std::uint64_t seed = 0;
  for (auto _ : state) {
    worker.make(seed++);
    benchmark::DoNotOptimize(worker.bytes.data());
  }
  state.counters["vehicles/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GenerateGlbLodChainOf3)->Unit(benchmark::kMicrosecond);

void BM_GenerateOnly(benchmark::State& state) {
  Worker worker;
  GenerationRequest request;
  request.randomize = true;
  for (auto _ : state) {
    request.seed++;
    worker.generator.generate(request, worker.scene, worker.errors);
    benchmark::DoNotOptimize(worker.scene.meshes.data());
  }
  state.counters["vehicles/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GenerateOnly)->Unit(benchmark::kMicrosecond);

void BM_WriteGlbOnly(benchmark::State& state) {
  Worker probe;
  probe.make(0);
  std::string bytes;
  for (auto _ : state) {
    writeGlb(probe.scene, {}, bytes);
    benchmark::DoNotOptimize(bytes.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_WriteGlbOnly)->Unit(benchmark::kMicrosecond);

void BM_MemcpyOutput(benchmark::State& state) {
  Worker probe;
  probe.make(0);
  std::string target(probe.bytes.size(), '\0');
  for (auto _ : state) {
    std::memcpy(target.data(), probe.bytes.data(), probe.bytes.size());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * probe.bytes.size()));
  state.counters["files/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MemcpyOutput)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) { return mcl::bench::runWithSummary(argc, argv, printSummary); }

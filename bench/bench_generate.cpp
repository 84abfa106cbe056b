// Generation speed and memory on the example car (examples/hatchback/hatchback.mcl):
// vehicles/s and output triangles/s on one core and on all cores (generate + write .glb),
// against a plain memcpy of the same output bytes measured in the same run; then peak memory
// after 100 and after 10 000 vehicles. Targets: ≥ 1 000 vehicles/s and ≥ 30 M triangles/s per
// core; peak after 10 000 within 10 % of the peak after 100. And the cost of procedural wear:
// the same vehicles with wear = 1 against wear = 0 (target: at most 2×).
#include <sys/resource.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "mcl/engine/export.h"
#include "mcl/engine/generator.h"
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

// One vehicle per seed, each drawing its own attributes, written to .glb in memory.
struct Worker {
  Generator generator{example().compiled};
  Scene scene;
  std::string bytes;
  std::vector<Diagnostic> errors;
  std::size_t triangles = 0;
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
    writeGlb(scene, {}, bytes);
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

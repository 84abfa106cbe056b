// Embedding cost: one vehicle (examples/hatchback/hatchback.mcl, randomized attributes, seed i,
// generate + .glb) through the C++ library against the same through the C API (libmcl.so), in
// the same run. Target: the C API costs at most 1.2x the C++ library per vehicle.
//
// Two C API paths: a result handle per vehicle (mcl_program_generate, mcl_result_glb,
// mcl_result_free: a fresh scene each time) and a caller-owned buffer (mcl_program_generate_glb,
// the program's scratch scene reused). The summary alternates short batches of the three so that
// the load of a shared machine falls on all of them alike, and prints the ratios.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "mcl/engine/export.h"
#include "mcl/engine/generator.h"
#include "mcl/engine/model_provider.h"
#include "mcl/mcl.h"

using namespace mcl;
using namespace mcl::engine;

namespace {

const std::string& examplePath() {
  static const std::string path = std::string(MCL_SOURCE_DIR) + "/examples/hatchback/hatchback.mcl";
  return path;
}

[[noreturn]] void die(const char* what, const std::string& why) {
  std::fprintf(stderr, "bench_embed: %s: %s\n", what, why.c_str());
  std::exit(1);
}

// The C++ library, as bench_generate and mcl-gen use it.
struct CppVehicles {
  PartCache parts{LoadLimits{}, PartCache::Describe::WholePart};
  std::unique_ptr<Program> program;
  std::shared_ptr<const CompiledProgram> compiled;
  std::unique_ptr<Generator> generator;
  Scene scene;
  std::string bytes;
  std::vector<Diagnostic> errors;

  CppVehicles() {
    FileSystemLoader loader;
    AnalysisOptions options;
    options.models = &parts;
    program = analyze(examplePath(), loader, options);
    compiled = CompiledProgram::compile(*program, partSource(parts), errors);
    if (!compiled) die("the example does not compile", errors.empty() ? "" : errors.front().message);
    generator = std::make_unique<Generator>(compiled);
  }
  std::size_t make(std::uint64_t seed) {
    GenerationRequest request;
    request.seed = seed;
    request.randomize = true;
    if (!generator->generate(request, scene, errors)) die("generation failed", errors.front().message);
    writeGlb(scene, {}, bytes);
    return bytes.size();
  }
};

struct CVehicles {
  mcl_program* program = nullptr;
  std::vector<unsigned char> buffer = std::vector<unsigned char>(1 << 20);

  CVehicles() {
    if (mcl_program_load_file(examplePath().c_str(), nullptr, &program) != MCL_OK) die("load", mcl_last_error());
  }
  ~CVehicles() { mcl_program_free(program); }
  std::size_t makeResult(std::uint64_t seed) {
    mcl_result* result = nullptr;
    if (mcl_program_generate(program, seed, MCL_GENERATE_RANDOMIZE, &result) != MCL_OK) die("generate", mcl_last_error());
    const uint8_t* glb = nullptr;
    std::size_t size = 0;
    mcl_result_glb(result, &glb, &size);
    benchmark::DoNotOptimize(glb);
    mcl_result_free(result);
    return size;
  }
  std::size_t makeIntoBuffer(std::uint64_t seed) {
    std::size_t size = 0;
    mcl_status status = mcl_program_generate_glb(program, seed, MCL_GENERATE_RANDOMIZE, buffer.data(), buffer.size(), &size);
    if (status == MCL_ERROR_BUFFER_TOO_SMALL) {
      buffer.resize(size);
      status = mcl_program_generate_glb(program, seed, MCL_GENERATE_RANDOMIZE, buffer.data(), buffer.size(), &size);
    }
    if (status != MCL_OK) die("generate into a buffer", mcl_last_error());
    return size;
  }
};

// CPU seconds of this thread for `vehicles` vehicles starting at `seed`.
template <class Make>
double cpuSeconds(Make&& make, std::uint64_t seed, std::size_t vehicles) {
  const double start = bench::threadCpuSeconds();
  for (std::size_t i = 0; i < vehicles; ++i) benchmark::DoNotOptimize(make(seed + i));
  return bench::threadCpuSeconds() - start;
}

void printSummary() {
  CppVehicles cpp;
  CVehicles c;
  // The same seeds give the same bytes on both sides: the comparison is of equal work.
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const std::size_t size = cpp.make(seed);
    if (c.makeIntoBuffer(seed) != size || std::memcmp(c.buffer.data(), cpp.bytes.data(), size) != 0)
      die("the C API's .glb differs from the C++ library's", "seed " + std::to_string(seed));
  }
  const std::size_t batch = 100, rounds = 20;
  double cppTime = 0, resultTime = 0, bufferTime = 0;
  for (std::size_t round = 0; round < rounds; ++round) {
    const std::uint64_t seed = round * batch;
    cppTime += cpuSeconds([&](std::uint64_t s) { return cpp.make(s); }, seed, batch);
    resultTime += cpuSeconds([&](std::uint64_t s) { return c.makeResult(s); }, seed, batch);
    bufferTime += cpuSeconds([&](std::uint64_t s) { return c.makeIntoBuffer(s); }, seed, batch);
  }
  const double vehicles = static_cast<double>(batch * rounds);
  std::printf("== embed: examples/hatchback/hatchback.mcl, randomized attributes, generate + .glb, %zu vehicles each, "
              "alternating batches of %zu, CPU time of this thread ==\n",
              batch * rounds, batch);
  std::printf("C++ library: %.1f us per vehicle; C API result handle: %.1f us; C API caller buffer: %.1f us\n",
              1e6 * cppTime / vehicles, 1e6 * resultTime / vehicles, 1e6 * bufferTime / vehicles);
  std::printf("C API / C++ per vehicle: result handle %.3fx, caller buffer %.3fx (target <= 1.2x)\n",
              resultTime / cppTime, bufferTime / cppTime);
  std::fflush(stdout);
}

// One vehicle per iteration, seeds 0, 1, 2, … through `make`.
template <class Make>
void runVehicles(benchmark::State& state, Make&& make) {
  std::uint64_t seed = 0;
  for (auto _ : state) benchmark::DoNotOptimize(make(seed++));
  state.counters["vehicles/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_CppLibrary(benchmark::State& state) {
  CppVehicles cpp;
  runVehicles(state, [&](std::uint64_t seed) { return cpp.make(seed); });
}
BENCHMARK(BM_CppLibrary)->Unit(benchmark::kMicrosecond);

void BM_CApiResult(benchmark::State& state) {
  CVehicles c;
  runVehicles(state, [&](std::uint64_t seed) { return c.makeResult(seed); });
}
BENCHMARK(BM_CApiResult)->Unit(benchmark::kMicrosecond);

void BM_CApiBuffer(benchmark::State& state) {
  CVehicles c;
  runVehicles(state, [&](std::uint64_t seed) { return c.makeIntoBuffer(seed); });
}
BENCHMARK(BM_CApiBuffer)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) { return mcl::bench::runWithSummary(argc, argv, printSummary); }

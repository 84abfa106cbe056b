// libFuzzer target: the generator on the example vehicles of examples/. The input chooses the
// example, the seed, the flags of the request, the limits, and a value for each attribute
// (in range, at the bounds, outside, NaN, infinite), so both the value checks (MCL201) and
// generation with unusual but valid values run. Every generated scene is also written as .glb.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "mcl/engine/export.h"
#include "mcl/engine/generator.h"
#include "mcl/engine/model_provider.h"

using namespace mcl;
using namespace mcl::engine;

namespace {

struct Example {
  std::unique_ptr<Program> program;
  std::shared_ptr<const CompiledProgram> compiled;
};

struct Examples {
  PartCache parts;
  std::vector<Example> list;
};

Examples& examples() {
  static Examples* all = [] {
    auto* e = new Examples;
    const char* roots[] = {"examples/hatchback/hatchback.mcl", "examples/pickup/pickup.mcl", "examples/van/van.mcl",
                           "examples/sports/sports.mcl", "examples/thesis/fig4_2.mcl",
                           "examples/spaceship/spaceship.mcl"};
    FileSystemLoader disk;
    for (const char* root : roots) {
      AnalysisOptions options;
      options.models = &e->parts;
      Example example;
      example.program = analyze(std::string(MCL_SOURCE_DIR) + "/" + root, disk, options);
      std::vector<Diagnostic> errors;
      example.compiled = CompiledProgram::compile(*example.program, partSource(e->parts), errors);
      if (!example.compiled) {
        std::fprintf(stderr, "fuzz_generator: %s does not compile, skipped\n", root);
        continue;
      }
      e->list.push_back(std::move(example));
    }
    if (e->list.empty()) {
      std::fprintf(stderr, "fuzz_generator: no example compiles\n");
      std::exit(1);
    }
    return e;
  }();
  return *all;
}

// Reads the input front to back; past its end every read gives zeros.
struct Bytes {
  const std::uint8_t* data;
  std::size_t size;
  std::uint8_t byte() { return size ? (--size, *data++) : 0; }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v = (v << 8) | byte();
    return v;
  }
  double unit() { return static_cast<double>(u64() >> 11) / static_cast<double>(1ull << 53); }
};

double pickValue(Bytes& in, const AttributeSlot& slot) {
  double lo = slot.hasRange ? slot.min : -10.0, hi = slot.hasRange ? slot.max : 10.0;
  switch (in.byte() % 8) {
    case 0: return slot.defaultValue;
    case 1: return lo;
    case 2: return hi;
    case 3: return lo - 1.0 - in.unit() * 1e6;
    case 4: return std::numeric_limits<double>::quiet_NaN();
    case 5: return (in.byte() & 1) ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    case 6: {
      double raw;
      std::uint64_t bits = in.u64();
      std::memcpy(&raw, &bits, sizeof raw);
      return raw;
    }
    default: return lo + (hi - lo) * in.unit();
  }
}

}  // namespace

// Loading and compiling the examples (all of examples/parts) takes seconds under the
// sanitizers: done once here, where libFuzzer's per-input timeout does not apply.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  examples();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Examples& all = examples();
  Bytes in{data, size};
  const Example& example = all.list[in.byte() % all.list.size()];

  GenerationRequest request;
  request.seed = in.u64();
  std::uint8_t flags = in.byte();
  request.randomize = flags & 1;
  request.keepMorphs = flags & 2;
  request.ignoreUnknownAttributes = flags & 4;
  request.colors.original = flags & 8;
  if (flags & 16) {
    // Small limits, so that the limit errors (MCL202-204) are reached as well.
    request.limits.maxDepth = in.byte() % 16;
    request.limits.maxContainers = 1 + in.byte() * 4u;
    request.limits.maxTriangles = 1 + in.u64() % 2'000'000;
  }
  for (const auto& slot : example.compiled->attributes()) {
    std::uint8_t choice = in.byte();
    if (choice < 96) continue;  // left at its default or drawn
    request.values.push_back({slot.name, pickValue(in, slot)});
  }
  if (flags & 32) request.values.push_back({"no_such_attribute", 1.0});

  Generator generator(example.compiled);
  Scene scene;
  std::vector<Diagnostic> errors;
  bool ok = generator.generate(request, scene, errors);
  if (!ok && errors.empty()) {
    std::fprintf(stderr, "invariant broken: generation failed without an error\n");
    std::abort();
  }
  if (ok) {
    std::string glb;
    writeGlb(scene, ExportOptions{}, glb);
    if (flags & 64) writeObj(scene, glb);
  }
  return 0;
}

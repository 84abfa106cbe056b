// Soak: memory must stay flat over many vehicles and over a long editor session. The resident
// set (not the peak) is compared between an early and the final checkpoint. Under
// AddressSanitizer the quarantine holds freed memory on purpose, so there only the run itself
// (and LeakSanitizer at exit) is checked, on fewer iterations.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "mcl/engine/export.h"
#include "mcl/engine/generator.h"
#include "mcl/engine/model_provider.h"
#include "mcl/lsp/workspace.h"
#include "sanitizers.h"

using namespace mcl;

namespace {

std::size_t residentBytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

std::size_t countFromEnvironment(const char* name, std::size_t normal, std::size_t underAsan) {
  if (const char* text = std::getenv(name)) return std::strtoull(text, nullptr, 10);
  return MCL_UNDER_ASAN ? underAsan : normal;
}

double mib(std::size_t bytes) { return static_cast<double>(bytes) / (1024.0 * 1024.0); }

// Flat: the final resident set is within 10 % (plus 4 MiB for allocator noise) of the early one.
void checkFlat(std::size_t early, std::size_t late) {
  std::printf("soak: resident %.1f MiB early, %.1f MiB at the end\n", mib(early), mib(late));
  if (MCL_UNDER_ASAN) return;
  CHECK(late <= early + early / 10 + (4u << 20));
}

const std::string kExample = std::string(MCL_SOURCE_DIR) + "/examples/hatchback/hatchback.mcl";

}  // namespace

TEST_CASE("soak: generating many vehicles keeps memory flat", "[soak][generator]") {
  const std::size_t vehicles = countFromEnvironment("MCL_SOAK_VEHICLES", 100000, 300);
  engine::PartCache parts;
  FileSystemLoader disk;
  AnalysisOptions options;
  options.models = &parts;
  auto program = analyze(kExample, disk, options);
  std::vector<Diagnostic> diagnostics;
  auto compiled = engine::CompiledProgram::compile(*program, engine::partSource(parts), diagnostics);
  REQUIRE(compiled);

  engine::Generator generator(compiled);
  engine::Scene scene;
  std::string glb;
  std::vector<Diagnostic> errors;
  std::size_t early = 0, triangles = 0;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < vehicles; ++i) {
    engine::GenerationRequest request;
    request.seed = i;
    request.randomize = true;
    errors.clear();
    REQUIRE(generator.generate(request, scene, errors));
    engine::writeGlb(scene, engine::ExportOptions{}, glb);
    triangles += scene.triangleCount();
    if (i + 1 == std::min<std::size_t>(vehicles, 100)) early = residentBytes();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("soak: %zu vehicles (%zu triangles) in %.1f s\n", vehicles, triangles, seconds);
  CHECK(triangles > 0);
  checkFlat(early, residentBytes());
}

TEST_CASE("soak: a long editor session keeps memory flat", "[soak][lsp]") {
  const std::size_t edits = countFromEnvironment("MCL_SOAK_EDITS", 10002, 498);
  std::ifstream file(kExample);
  std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  REQUIRE_FALSE(text.empty());

  engine::PartCache parts;
  lsp::WorkspaceOptions options;
  options.models = &parts;
  lsp::Workspace workspace(options);
  workspace.open(kExample, text, 1);
  const std::size_t baseline = workspace.diagnostics(kExample).size();

  // Typing and deleting a word at the end of the first line, diagnosing after every keystroke as
  // the server does when it is idle; every few edits a completion and a hover as well.
  const std::string word = "abc";
  std::size_t early = 0;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < edits; ++i) {
    const std::size_t step = i % (2 * word.size());
    lsp::TextChange change;
    const std::uint32_t column = 0;
    if (step < word.size()) {
      change.start = change.end = LineColumn{0, column + static_cast<std::uint32_t>(step)};
      change.text = word.substr(step, 1);
    } else {
      const std::uint32_t at = static_cast<std::uint32_t>(2 * word.size() - step - 1);
      change.start = LineColumn{0, column + at};
      change.end = LineColumn{0, column + at + 1};
    }
    REQUIRE(workspace.change(kExample, {change}, static_cast<std::int64_t>(i + 2)));
    workspace.diagnostics(kExample);
    if (i % 16 == 0) {
      workspace.complete(kExample, LineColumn{3, 4});
      workspace.hover(kExample, LineColumn{3, 4});
    }
    if (i + 1 == std::min<std::size_t>(edits, 1000)) early = residentBytes();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("soak: %zu edits in %.1f s\n", edits, seconds);
  // A whole number of type-and-delete rounds leaves the original text and its diagnostics.
  if (edits % (2 * word.size()) == 0) {
    REQUIRE(workspace.text(kExample));
    CHECK(*workspace.text(kExample) == text);
    CHECK(workspace.diagnostics(kExample).size() == baseline);
  }
  checkFlat(early, residentBytes());
}

// libFuzzer target: the MCL front end. The input is a root rule file and, after a line
// "//--include--", the text of "inc.mcl", both served from memory. Every model resolves to a
// made-up part with two shape keys and two anchors so that the model-aware checks run too.
// Besides "no crash, no hang, no leak" it checks two invariants: every diagnostic lies inside
// its file, and formatting a formatted file changes nothing.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "mcl/lang/analysis.h"
#include "mcl/lang/format.h"
#include "mcl/lang/parser.h"

namespace {

constexpr std::string_view kIncludeMarker = "\n//--include--\n";
const std::string kRoot = "/fuzz/root.mcl";
const std::string kInclude = "/fuzz/inc.mcl";

class MemoryLoader final : public mcl::SourceLoader {
 public:
  MemoryLoader(std::string root, std::string include) : root_(std::move(root)), include_(std::move(include)) {}
  std::optional<std::string> read(const std::string& path) override {
    if (path == kRoot) return root_;
    if (path == kInclude) return include_;
    return std::nullopt;
  }

 private:
  std::string root_, include_;
};

class FakeParts final : public mcl::ModelProvider {
 public:
  std::shared_ptr<const mcl::ModelInfo> describe(const std::string& path) override {
    auto info = std::make_shared<mcl::ModelInfo>();
    info->path = path;
    if (path.find("missing") != std::string::npos) {
      info->status = mcl::ModelInfo::Status::NotFound;
      return info;
    }
    info->shapeKeys = {"length", "width"};
    mcl::AnchorInfo front;
    front.name = "front";
    front.keysMovingRegion = {"length"};
    mcl::AnchorInfo top;
    top.name = "top";
    top.fromColorSet = false;
    info->anchors = {front, top};
    info->vertexCount = 8;
    info->triangleCount = 12;
    return info;
  }
};

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "invariant broken: %s\n", what);
  std::abort();
}

// Names the finding that breaks an invariant, so that a crash report says what to look at.
[[noreturn]] void fail(const char* what, const mcl::Diagnostic& d, std::size_t fileSize) {
  std::fprintf(stderr, "invariant broken: %s: %s [%zu, %zu) in file %u of %zu bytes: %s\n", what, d.code.c_str(),
               static_cast<std::size_t>(d.where.range.begin), static_cast<std::size_t>(d.where.range.end),
               static_cast<unsigned>(d.where.file), fileSize, d.message.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view input(reinterpret_cast<const char*>(data), size);
  std::string root(input), include;
  if (auto at = input.find(kIncludeMarker); at != std::string_view::npos) {
    root = std::string(input.substr(0, at));
    include = std::string(input.substr(at + kIncludeMarker.size()));
  }

  mcl::ParseResult parsed = mcl::parse(0, root);
  for (const auto& d : parsed.diagnostics)
    if (d.where.range.end > root.size() || d.where.range.begin > d.where.range.end)
      fail("parse diagnostic outside the file", d, root.size());

  MemoryLoader loader(root, include);
  FakeParts parts;
  mcl::AnalysisOptions options;
  options.models = &parts;
  auto program = mcl::analyze(kRoot, loader, options);
  if (!program) fail("analyze returned null");
  for (const auto& d : program->diagnostics) {
    if (d.where.file == mcl::kNoFile) continue;
    if (d.where.file >= program->files.size()) fail("diagnostic in an unknown file");
    const std::size_t textSize = program->file(d.where.file).text.size();
    if (d.where.range.end > textSize || d.where.range.begin > d.where.range.end) fail("diagnostic outside its file", d, textSize);
  }

  if (auto formatted = mcl::formatSource(root)) {
    auto again = mcl::formatSource(*formatted);
    if (!again) fail("formatted text has syntax errors");
    if (*again != *formatted) fail("formatting is not idempotent");
  }
  return 0;
}

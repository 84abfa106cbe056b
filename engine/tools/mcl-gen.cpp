// mcl-gen: rule file + attribute values + seed → glTF 2.0 (.glb / .gltf) or OBJ vehicles.
// Exit status: 0 success, 1 errors in the program or during generation, 2 bad command line.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "mcl/engine/export.h"
#include "mcl/engine/generator.h"
#include "mcl/engine/model_provider.h"
#include "mcl/lang/source.h"
#include "mcl/project/config.h"
#include "mcl/project/finalize.h"
#include "mcl/project/render.h"
#include "mcl/project/version.h"

using namespace mcl;
using namespace mcl::engine;

namespace {

using project::displayPath;

// Findings as mcl-check's text format prints them (the renderer every tool uses).
void printDiagnostic(const Program* program, const Diagnostic& d) {
  project::RenderOptions render;
  render.style = project::RenderStyle::Text;
  std::error_code error;
  render.baseDirectory = std::filesystem::current_path(error).string();
  render.tool = "mcl-gen";
  auto files = [program](FileId id) -> const SourceFile* {
    return program && id < program->files.size() ? &program->file(id) : nullptr;
  };
  project::renderDiagnostic(std::cerr, d, files, render);
}

const char* originName(AttrOrigin origin) {
  switch (origin) {
    case AttrOrigin::Declared: return "declared";
    case AttrOrigin::BuiltIn: return "builtin";
    case AttrOrigin::ShapeKey: return "shapeKey";
  }
  return "declared";
}

void printAttributes(const Program& program, const CompiledProgram& compiled, bool json) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const AttributeSlot& slot : compiled.attributes()) {
    nlohmann::ordered_json a = {{"name", slot.name}, {"type", ast::attrTypeName(slot.type)}};
    // Ints print as whole numbers, bools as true / false.
    const auto number = [&](double v) {
      return slot.type == ast::AttrType::Int ? nlohmann::ordered_json(static_cast<long long>(v))
                                             : nlohmann::ordered_json(v);
    };
    if (slot.hasRange && slot.type != ast::AttrType::Bool) {
      a["min"] = number(slot.min);
      a["max"] = number(slot.max);
    }
    if (slot.type == ast::AttrType::Bool) a["default"] = slot.defaultValue != 0;
    else a["default"] = number(slot.defaultValue);
    a["origin"] = originName(slot.origin);
    if (slot.definition.file != kNoFile && slot.definition.file < program.files.size()) {
      const SourceFile& file = program.file(slot.definition.file);
      const LineColumn lc = file.lines.toLineColumn(slot.definition.range.begin, ColumnUnit::Utf8Bytes);
      a["file"] = displayPath(file.path);
      a["line"] = lc.line + 1;
      a["column"] = lc.column + 1;
    }
    if (!slot.doc.empty()) a["doc"] = slot.doc;
    list.push_back(std::move(a));
  }
  if (json) {
    std::cout << nlohmann::ordered_json{{"attributes", std::move(list)}}.dump(2) << "\n";
    return;
  }
  for (const auto& a : list) {
    std::string range = a.contains("min") ? "[" + a["min"].dump() + ", " + a["max"].dump() + "]" : "-";
    std::printf("%-20s %-6s %-22s default %-8s %s\n", a["name"].get<std::string>().c_str(),
                a["type"].get<std::string>().c_str(), range.c_str(), a["default"].dump().c_str(),
                a["origin"].get<std::string>().c_str());
  }
}

void printTree(const Program& program, const Scene& scene) {
  const auto lineOf = [&](const SourceLocation& where) -> std::string {
    if (where.file == kNoFile || where.file >= program.files.size()) return "?";
    const SourceFile& file = program.file(where.file);
    return displayPath(file.path) + ":" +
           std::to_string(file.lines.toLineColumn(where.range.begin, ColumnUnit::Utf8Bytes).line + 1);
  };
  // Depth-first from the root, children in creation order.
  std::vector<std::pair<std::uint32_t, int>> stack{{0, 0}};
  while (!stack.empty() && !scene.nodes.empty()) {
    const auto [index, depth] = stack.back();
    stack.pop_back();
    const SceneNode& node = scene.nodes[index];
    const glm::vec3 size = node.boxMax - node.boxMin;
    std::printf("%*s%s  (rule %s, called at %s)  size %.3g x %.3g x %.3g at %.3g %.3g %.3g%s\n", depth * 2, "",
                node.name.c_str(), lineOf(node.ruleLocation).c_str(), lineOf(node.callLocation).c_str(), size.x,
                size.y, size.z, node.origin.x, node.origin.y, node.origin.z, node.mirrored ? "  mirrored" : "");
    for (std::uint32_t m : node.meshes)
      std::printf("%*s- %s  (%zu triangles, rendered at %s)\n", depth * 2 + 2, "", scene.meshes[m].name.c_str(),
                  scene.meshes[m].triangleCount(), lineOf(scene.meshes[m].callLocation).c_str());
    for (auto child = node.children.rbegin(); child != node.children.rend(); ++child)
      stack.push_back({*child, depth + 1});
  }
}

bool parseSetting(const std::string& text, AttributeValue& out, std::string& error) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    error = "--set expects name=value, got '" + text + "'";
    return false;
  }
  out.name = text.substr(0, eq);
  if (!parseAttributeValue(text.substr(eq + 1), out.value, error)) {
    error = "--set " + out.name + ": " + error;
    return false;
  }
  return true;
}

class ProgressBar {
 public:
  ProgressBar(std::size_t total, bool enabled) : total_(total), enabled_(enabled && ::isatty(2)) {}
  void advance() {
    const std::size_t done = ++done_;
    if (!enabled_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    const int width = 40;
    const int filled = static_cast<int>(width * done / std::max<std::size_t>(total_, 1));
    std::fprintf(stderr, "\r[%s%s] %zu/%zu", std::string(filled, '#').c_str(), std::string(width - filled, ' ').c_str(),
                 done, total_);
    if (done == total_) std::fputc('\n', stderr);
  }

 private:
  std::size_t total_;
  bool enabled_;
  std::atomic<std::size_t> done_{0};
  std::mutex mutex_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Generates vehicles from an MCL rule file as glTF 2.0 (.glb/.gltf) or OBJ"};
  std::string input, output, primary, secondary, outDir = ".";
  std::vector<std::string> settings;
  PathPolicy paths;
  std::uint64_t seed = 0;
  std::size_t count = 0;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  bool randomize = false, originalColors = false, listAttributes = false, json = false, tree = false,
       dryRun = false, keepMorphs = false;
  Limits limits;
  app.add_option("file", input, "the .mcl rule file")->required();
  app.add_option("--set", settings, "set an attribute: name=value (repeatable; bools true/false)");
  app.add_option("--seed", seed, "generation seed (rand() and --randomize draw from it)");
  app.add_flag("--randomize", randomize, "draw every attribute not --set uniformly in its range");
  app.add_option("--primary", primary, "colour of the paint layer's white, #rrggbb");
  app.add_option("--secondary", secondary, "colour of the paint layer's black, #rrggbb");
  app.add_flag("--original-colors", originalColors, "keep the colours as modelled");
  app.add_option("-o,--output", output, "output file: .glb, .gltf or .obj (default: FILE's name with .glb)");
  app.add_flag("--keep-morphs", keepMorphs, "write shape keys as glTF morph targets with the weights used");
  app.add_flag("--attrs", listAttributes, "list the program's attributes and exit");
  app.add_flag("--json", json, "with --attrs: print JSON");
  app.add_flag("--tree", tree, "print the container tree with rule names and source lines");
  app.add_option("--count", count, "generate N vehicles with seeds S, S+1, ...");
  app.add_option("--jobs", jobs, "with --count: worker threads (default: all cores)")->check(CLI::PositiveNumber);
  app.add_option("--out-dir", outDir, "with --count: folder for the files (NAME-SEED.EXT)");
  app.add_flag("--dry-run", dryRun, "generate but write nothing");
  app.add_option("--allow-root", paths.allowedRoots,
                 "let include and model paths reach files under this folder too (repeatable; MCL019)");
  app.add_option("--max-depth", limits.maxDepth, "limit of nested containers (default 64)");
  app.add_option("--max-containers", limits.maxContainers, "limit of containers per vehicle (default 100000)");
  app.add_option("--max-triangles", limits.maxTriangles, "limit of triangles per vehicle (default 5000000)");
  app.set_version_flag("--version", std::string("mcl-gen ") + project::kVersion);
  CLI11_PARSE(app, argc, argv);

  GenerationRequest request;
  request.seed = seed;
  request.randomize = randomize;
  request.keepMorphs = keepMorphs;
  request.limits = limits;
  request.colors.original = originalColors;
  for (const auto& text : settings) {
    AttributeValue value;
    std::string error;
    if (!parseSetting(text, value, error)) {
      std::fprintf(stderr, "mcl-gen: error: %s\n", error.c_str());
      return 2;
    }
    request.values.push_back(value);
  }
  if (!primary.empty() && !parseHexColor(primary, request.colors.primary)) {
    std::fprintf(stderr, "mcl-gen: error: --primary expects #rrggbb, got '%s'\n", primary.c_str());
    return 2;
  }
  if (!secondary.empty() && !parseHexColor(secondary, request.colors.secondary)) {
    std::fprintf(stderr, "mcl-gen: error: --secondary expects #rrggbb, got '%s'\n", secondary.c_str());
    return 2;
  }
  OutputFormat format = OutputFormat::Glb;
  if (!output.empty() && !formatFromPath(output, format)) {
    std::fprintf(stderr, "mcl-gen: error: -o %s: the file name must end in .glb, .gltf or .obj\n", output.c_str());
    return 2;
  }

  const std::string rootPath = normalizePath(std::filesystem::absolute(input).string());
  FileSystemLoader loader;
  PartCache parts(LoadLimits{}, PartCache::Describe::WholePart);  // every part is generated from next
  AnalysisOptions options;
  options.models = &parts;
  project::ConfigResolver configs;
  options.paths = project::pathPolicyFor(rootPath, paths, &configs);
  const auto program = analyze(rootPath, loader, options);
  // The findings mcl-check and the editor report (suppressions, the configuration), and the same
  // rule on them: an error left means nothing is generated.
  project::FinalizeOptions finalizing;
  finalizing.configs = &configs;
  project::finalize(*program, finalizing);
  for (const std::string& error : configs.errors()) {
    std::fprintf(stderr, "mcl-gen: error: %s\n", error.c_str());
    return 2;
  }
  if (!project::mayGenerate(program->diagnostics)) {
    for (const auto& d : program->diagnostics)
      if (d.severity == Severity::Error) printDiagnostic(program.get(), d);
    std::fprintf(stderr, "mcl-gen: %s has errors; nothing generated\n", displayPath(rootPath).c_str());
    return 1;
  }
  std::vector<Diagnostic> compileErrors;
  const auto compiled = CompiledProgram::compile(*program, partSource(parts), compileErrors);
  if (!compiled) {
    for (const auto& d : compileErrors) printDiagnostic(program.get(), d);
    return 1;
  }
  if (listAttributes) {
    printAttributes(*program, *compiled, json);
    return 0;
  }

  const std::string stem = std::filesystem::path(rootPath).stem().string();
  const char* extension = format == OutputFormat::Glb ? ".glb" : format == OutputFormat::Gltf ? ".gltf" : ".obj";
  ExportOptions exportOptions;

  if (count == 0) {
    Generator generator(compiled);
    Scene scene;
    std::vector<Diagnostic> errors;
    if (!generator.generate(request, scene, errors)) {
      for (const auto& d : errors) printDiagnostic(program.get(), d);
      return 1;
    }
    if (tree) printTree(*program, scene);
    if (dryRun) {
      std::fprintf(stderr, "mcl-gen: %zu containers, %zu parts, %zu triangles (dry run, nothing written)\n",
                   scene.nodes.size(), scene.meshes.size(), scene.triangleCount());
      return 0;
    }
    const std::string path = output.empty() ? stem + extension : output;
    std::string bytes, error;
    writeScene(scene, format, exportOptions, bytes);
    if (!writeFileAtomically(path, bytes, error, /*durable=*/false)) {
      std::fprintf(stderr, "mcl-gen: error: %s\n", error.c_str());
      return 1;
    }
    std::fprintf(stderr, "mcl-gen: wrote %s: %zu containers, %zu parts, %zu triangles\n", path.c_str(),
                 scene.nodes.size(), scene.meshes.size(), scene.triangleCount());
    return 0;
  }

  // Batch: workers take the next vehicle number; each vehicle i uses seed S + i.
  if (!dryRun) {
    std::error_code error;
    std::filesystem::create_directories(outDir, error);
    if (error) {
      std::fprintf(stderr, "mcl-gen: error: cannot create %s: %s\n", outDir.c_str(), error.message().c_str());
      return 1;
    }
  }
  std::atomic<std::size_t> next{0}, failed{0}, triangles{0};
  std::mutex printMutex;
  ProgressBar progress(count, true);
  const auto started = std::chrono::steady_clock::now();
  const auto work = [&] {
    Generator generator(compiled);
    Scene scene;
    std::string bytes, error;
    std::vector<Diagnostic> errors;
    for (std::size_t i; (i = next++) < count;) {
      GenerationRequest vehicle = request;
      vehicle.seed = seed + i;
      errors.clear();
      if (!generator.generate(vehicle, scene, errors)) {
        ++failed;
        std::lock_guard<std::mutex> lock(printMutex);
        std::fprintf(stderr, "mcl-gen: seed %llu:\n", static_cast<unsigned long long>(vehicle.seed));
        for (const auto& d : errors) printDiagnostic(program.get(), d);
      } else {
        triangles += scene.triangleCount();
        if (!dryRun) {
          writeScene(scene, format, exportOptions, bytes);
          const std::string path = outDir + "/" + stem + "-" + std::to_string(vehicle.seed) + extension;
          if (!writeFileAtomically(path, bytes, error, /*durable=*/false)) {
            ++failed;
            std::lock_guard<std::mutex> lock(printMutex);
            std::fprintf(stderr, "mcl-gen: error: %s\n", error.c_str());
          }
        }
      }
      progress.advance();
    }
  };
  std::vector<std::thread> workers;
  const unsigned threads = static_cast<unsigned>(std::min<std::size_t>(jobs, count));
  for (unsigned t = 0; t < threads; ++t) workers.emplace_back(work);
  for (auto& worker : workers) worker.join();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::fprintf(stderr, "mcl-gen: %zu of %zu vehicles in %.3f s (%.0f vehicles/s, %zu triangles)%s\n",
               count - failed.load(), count, seconds, count / std::max(seconds, 1e-9), triangles.load(),
               dryRun ? ", nothing written" : "");
  return failed > 0 ? 1 : 0;
}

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
#include <optional>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "mcl/engine/attribute_values.h"
#include "mcl/engine/export.h"
#include "mcl/engine/generator.h"
#include "mcl/engine/lod_builder.h"
#include "mcl/engine/meshopt_compression.h"
#include "mcl/engine/model_provider.h"
#include "mcl/lang/source.h"
#include "mcl/project/allocator.h"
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

// A value of `slot` as JSON: ints as whole numbers, bools as true / false.
nlohmann::ordered_json valueJson(const AttributeSlot& slot, double v) {
  if (slot.type == ast::AttrType::Bool) return v != 0;
  if (slot.type == ast::AttrType::Int) return static_cast<long long>(v);
  if (slot.type == ast::AttrType::Enum && v >= 0 && v < static_cast<double>(slot.enumValues.size()))
    return slot.enumValues[static_cast<std::size_t>(v)];  // an enum's value by name
  return v;
}

void printAttributes(const Program& program, const CompiledProgram& compiled, bool json) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const AttributeSlot& slot : compiled.attributes()) {
    nlohmann::ordered_json a = {{"name", slot.name}, {"type", ast::attrTypeName(slot.type)}};
    if (slot.type == ast::AttrType::Enum) {
      a["values"] = slot.enumValues;
    } else if (slot.hasRange && slot.type != ast::AttrType::Bool) {
      a["min"] = valueJson(slot, slot.min);
      a["max"] = valueJson(slot, slot.max);
    }
    a["default"] = valueJson(slot, slot.defaultValue);
    a["origin"] = attrOriginName(slot.origin);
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
    if (a.contains("values")) {  // an enum: its values, as written
      range.clear();
      for (const auto& v : a["values"]) range += (range.empty() ? "" : " | ") + v.get<std::string>();
    }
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


// --shard I/K: the I-th (0-based, like SLURM_ARRAY_TASK_ID and JOB_COMPLETION_INDEX) of K
// contiguous blocks of the batch's vehicle numbers 0 … N-1.
struct Shard {
  std::uint64_t index = 0, count = 1;
  bool given = false;
};

bool parseShard(const std::string& text, Shard& shard, std::string& error) {
  const auto slash = text.find('/');
  const auto whole = [](const std::string& digits, std::uint64_t& out) {
    if (digits.empty() || digits.size() > 18 || digits.find_first_not_of("0123456789") != std::string::npos) return false;
    out = std::stoull(digits);
    return true;
  };
  if (slash == std::string::npos || !whole(text.substr(0, slash), shard.index) ||
      !whole(text.substr(slash + 1), shard.count)) {
    error = "--shard expects I/K (two whole numbers, e.g. 0/4), got '" + text + "'";
    return false;
  }
  if (shard.count == 0 || shard.count > 0xffffffffu || shard.index >= shard.count) {
    error = "--shard " + text + ": needs 0 <= I < K <= 4294967295 (I is 0-based, as SLURM_ARRAY_TASK_ID and "
            "JOB_COMPLETION_INDEX count)";
    return false;
  }
  shard.given = true;
  return true;
}

// Vehicles [begin, end) of a batch of `total`: block I of K holds floor(I·N/K) … floor((I+1)·N/K),
// so the blocks are disjoint, cover the batch in order and differ in size by at most one.
std::pair<std::size_t, std::size_t> shardBlock(std::size_t total, const Shard& shard) {
  // floor(N·i/K) without overflow: N = q·K + r, and r·i < K² fits since K < 2^32 (parseShard).
  const std::uint64_t q = total / shard.count, r = total % shard.count;
  const auto edge = [&](std::uint64_t i) { return static_cast<std::size_t>(q * i + r * i / shard.count); };
  return {edge(shard.index), edge(shard.index + 1)};
}

// manifest.jsonl, or manifest-I-of-K.jsonl with I as wide as K so that the shards' names sort in
// batch order (cat manifest-*-of-K.jsonl is the whole batch's manifest).
std::string defaultManifestName(const Shard& shard) {
  if (!shard.given) return "manifest.jsonl";
  std::string index = std::to_string(shard.index);
  const std::string count = std::to_string(shard.count);
  index.insert(0, count.size() - index.size(), '0');
  return "manifest-" + index + "-of-" + count + ".jsonl";
}

// Triangles per level, LOD 0 first: what --json and the manifest report.
nlohmann::ordered_json levelsJson(const Scene& scene, const LevelsOfDetail* levels) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  list.push_back({{"level", 0}, {"ratio", 1.0}, {"triangles", scene.triangleCount()}});
  if (levels)
    for (std::size_t k = 0; k < levels->levels.size(); ++k)
      list.push_back({{"level", k + 1},
                      {"ratio", levels->levels[k].ratio},
                      {"triangles", levels->levels[k].triangleCount()}});
  return list;
}

// The vehicle's materials: name, class and triangles drawn with each.
nlohmann::ordered_json materialsJson(const Scene& scene) {
  std::vector<std::size_t> triangles(scene.materials.size(), 0);
  for (const SceneMesh& mesh : scene.meshes)
    for (const SceneSurface& surface : mesh.surfaces)
      if (surface.material < triangles.size()) triangles[surface.material] += surface.indexCount / 3;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (std::size_t m = 0; m < scene.materials.size(); ++m)
    list.push_back({{"name", scene.materials[m].name},
                    {"class", materialClassName(scene.materials[m].materialClass)},
                    {"triangles", triangles[m]}});
  return list;
}

// One manifest line: the file, the seed, the attribute values used, triangles and the box of the
// geometry in the vehicle's frame; a vehicle that failed has "file": null and its first error.
std::string manifestLine(const CompiledProgram& compiled, const GenerationRequest& request, const Scene* scene,
                         const LevelsOfDetail* levels, const std::string& file, const std::vector<Diagnostic>& errors) {
  nlohmann::ordered_json line;
  line["file"] = scene ? nlohmann::ordered_json(file) : nlohmann::ordered_json();
  line["seed"] = request.seed;
  std::vector<double> values;
  std::vector<Diagnostic> unused;
  nlohmann::ordered_json named = nlohmann::ordered_json::object();
  if (compiled.resolveAttributes(request, values, unused))
    for (std::size_t a = 0; a < values.size() && a < compiled.attributes().size(); ++a)
      named[compiled.attributes()[a].name] = valueJson(compiled.attributes()[a], values[a]);
  line["values"] = std::move(named);
  if (!scene) {
    const Diagnostic* first = errors.empty() ? nullptr : &errors.front();
    line["error"] = {{"code", first ? first->code : ""}, {"message", first ? first->message : "not generated"}};
    return line.dump();
  }
  line["triangles"] = scene->triangleCount();
  if (levels) line["levels"] = levelsJson(*scene, levels);
  line["materials"] = materialsJson(*scene);
  glm::vec3 lo, hi;
  if (scene->bounds(lo, hi))
    line["bounds"] = {{"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}};
  else
    line["bounds"] = nullptr;
  return line.dump();
}

struct Options {
  std::string input, output, primary, secondary, outDir = ".", shardText, manifest;
  std::string lodText, lodErrorText, lodFormText;
  std::vector<std::string> settings;
  PathPolicy paths;
  std::uint64_t seed = 0;
  std::size_t count = 0;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  bool randomize = false, originalColors = false, listAttributes = false, json = false, tree = false,
       dryRun = false, keepMorphs = false, noManifest = false, meshopt = false;
  Limits limits;
  Shard shard;
};

void addOptions(CLI::App& app, Options& o) {
  app.add_option("file", o.input, "the .mcl rule file")->required();
  app.add_option("--set", o.settings, "set an attribute: name=value (repeatable; bools true/false)");
  app.add_option("--seed", o.seed, "generation seed (rand() and --randomize draw from it)");
  app.add_flag("--randomize", o.randomize, "draw every attribute not --set uniformly in its range");
  app.add_option("--primary", o.primary, "colour of the paint layer's white, #rrggbb");
  app.add_option("--secondary", o.secondary, "colour of the paint layer's black, #rrggbb");
  app.add_flag("--original-colors", o.originalColors, "keep the colours as modelled");
  app.add_option("-o,--output", o.output, "output file: .glb, .gltf or .obj (default: FILE's name with .glb)");
  app.add_flag("--keep-morphs", o.keepMorphs, "write shape keys as glTF morph targets with the weights used");
  app.add_option("--lod", o.lodText,
                 "levels of detail: N levels counting LOD 0 (each half the triangles of the one before) "
                 "or triangle ratios R1,R2,... (e.g. 0.5,0.25)");
  app.add_option("--lod-error", o.lodErrorText, "with --lod: largest deviation relative to each part's size (default 0.05)");
  app.add_option("--lod-form", o.lodFormText, "with --lod: msft (MSFT_lod, the default) or nodes (sibling NAME_LODn nodes)");
  app.add_flag("--meshopt", o.meshopt, ".glb only: compress the buffers with EXT_meshopt_compression (required)");
  app.add_flag("--attrs", o.listAttributes, "list the program's attributes and exit");
  app.add_flag("--json", o.json,
               "print JSON: with --attrs the attributes, else what was generated (file, triangles, materials, "
               "levels)");
  app.add_flag("--tree", o.tree, "print the container tree with rule names and source lines");
  app.add_option("--count", o.count, "generate N vehicles with seeds S, S+1, ...");
  app.add_option("--shard", o.shardText,
                 "with --count: generate only block I (0-based) of K contiguous blocks of the batch, I/K");
  app.add_option("--jobs", o.jobs, "with --count: worker threads (default: all cores)")->check(CLI::PositiveNumber);
  app.add_option("--out-dir", o.outDir, "with --count: folder for the files (NAME-SEED.EXT)");
  app.add_option("--manifest", o.manifest,
                 "with --count: the JSON-lines manifest (default: OUT-DIR/manifest.jsonl, or manifest-I-of-K.jsonl)");
  app.add_flag("--no-manifest", o.noManifest, "with --count: write no manifest");
  app.add_flag("--dry-run", o.dryRun, "generate but write nothing");
  app.add_option("--allow-root", o.paths.allowedRoots,
                 "let include and model paths reach files under this folder too (repeatable; MCL019)");
  app.add_option("--max-depth", o.limits.maxDepth, "limit of nested containers (default 64)");
  app.add_option("--max-containers", o.limits.maxContainers, "limit of containers per vehicle (default 100000)");
  app.add_option("--max-triangles", o.limits.maxTriangles, "limit of triangles per vehicle (default 5000000)");
  app.set_version_flag("--version", std::string("mcl-gen ") + project::kVersion);
}

// The request the options describe; false with `error` set on a bad --set, colour or --shard.
bool buildRequest(Options& o, GenerationRequest& request, std::string& error) {
  request.seed = o.seed;
  request.randomize = o.randomize;
  request.keepMorphs = o.keepMorphs;
  request.limits = o.limits;
  request.colors.original = o.originalColors;
  for (const auto& text : o.settings) {
    AttributeValue value;
    if (!parseAttributeSetting(text, value, error)) {
      error = "--set " + error;
      return false;
    }
    request.values.push_back(value);
  }
  const auto color = [&error](const std::string& text, const char* option, glm::vec3& linear) {
    if (text.empty() || parseHexColor(text, linear)) return true;
    error = std::string(option) + " expects #rrggbb, got '" + text + "'";
    return false;
  };
  if (!color(o.primary, "--primary", request.colors.primary) ||
      !color(o.secondary, "--secondary", request.colors.secondary))
    return false;
  if (!o.shardText.empty() && !parseShard(o.shardText, o.shard, error)) return false;
  const bool batchOnly = o.shard.given || !o.manifest.empty() || o.noManifest;
  if (o.count == 0 && batchOnly) {
    error = std::string(o.shard.given ? "--shard" : o.noManifest ? "--no-manifest" : "--manifest") +
            " needs --count N (a batch)";
    return false;
  }
  return true;
}

// --lod, --lod-error, --lod-form and --meshopt for output `format`: the levels' settings (none
// without --lod); false with `error` set on a bad value or a combination that cannot be written.
bool parseOutputOptions(const Options& o, OutputFormat format, std::optional<LodSettings>& lod, std::string& error) {
  if (o.lodText.empty()) {
    if (!o.lodErrorText.empty() || !o.lodFormText.empty()) {
      error = std::string(o.lodErrorText.empty() ? "--lod-form" : "--lod-error") + " needs --lod";
      return false;
    }
  } else {
    LodSettings settings;
    if (!parseLodLevels(o.lodText, settings.ratios, error) ||
        (!o.lodErrorText.empty() && !parseLodError(o.lodErrorText, settings.maxError, error)) ||
        (!o.lodFormText.empty() && !parseLodForm(o.lodFormText, settings.form, error)))
      return false;
    if (format == OutputFormat::Obj) {
      error = "--lod writes glTF (.glb or .gltf); OBJ has no levels of detail";
      return false;
    }
    lod = std::move(settings);
  }
  if (o.meshopt && format != OutputFormat::Glb) {
    error = "--meshopt compresses .glb files only (-o NAME.glb)";
    return false;
  }
  return true;
}

// One vehicle's file: LOD 0, then the levels of detail (into `levels`) and the compression when
// asked for.
bool encodeVehicle(const Scene& scene, OutputFormat format, const LodBuilder* lods, bool meshopt,
                   LevelsOfDetail& levels, std::string& bytes, std::string& error) {
  ExportOptions options;
  if (lods) {
    lods->build(scene, levels);
    options.levelsOfDetail = &levels;
  }
  writeScene(scene, format, options, bytes);
  return !meshopt || compressGlbWithMeshopt(bytes, error);
}

// The vehicle's file and, for OBJ, its .mtl beside it (levels of detail are glTF only).
bool writeVehicle(const Scene& scene, OutputFormat format, const LodBuilder* lods, bool meshopt, LevelsOfDetail& levels,
                  const std::string& path, std::string& bytes, std::string& error) {
  if (format == OutputFormat::Obj) return writeObjFiles(scene, path, bytes, error);
  return encodeVehicle(scene, format, lods, meshopt, levels, bytes, error) &&
         writeFileAtomically(path, bytes, error, /*durable=*/false);
}

int generateOne(const Options& o, const Program& program, const std::shared_ptr<const CompiledProgram>& compiled,
                const GenerationRequest& request, OutputFormat format, const std::string& defaultPath,
                const LodBuilder* lods) {
  Generator generator(compiled);
  Scene scene;
  std::vector<Diagnostic> errors;
  if (!generator.generate(request, scene, errors)) {
    for (const auto& d : errors) printDiagnostic(&program, d);
    return 1;
  }
  if (o.tree) printTree(program, scene);
  const std::string path = o.output.empty() ? defaultPath : o.output;
  LevelsOfDetail levels;
  std::string bytes, error;
  if (o.dryRun) {
    if (lods) lods->build(scene, levels);
    std::fprintf(stderr, "mcl-gen: %zu containers, %zu parts, %zu triangles (dry run, nothing written)\n",
                 scene.nodes.size(), scene.meshes.size(), scene.triangleCount());
  } else if (!writeVehicle(scene, format, lods, o.meshopt, levels, path, bytes, error)) {
    std::fprintf(stderr, "mcl-gen: error: %s\n", error.c_str());
    return 1;
  } else {
    std::fprintf(stderr, "mcl-gen: wrote %s: %zu containers, %zu parts, %zu triangles\n", path.c_str(),
                 scene.nodes.size(), scene.meshes.size(), scene.triangleCount());
  }
  if (o.json) {
    nlohmann::ordered_json report;
    report["file"] = o.dryRun ? nlohmann::ordered_json() : nlohmann::ordered_json(path);
    report["containers"] = scene.nodes.size();
    report["parts"] = scene.meshes.size();
    report["triangles"] = scene.triangleCount();
    report["materials"] = materialsJson(scene);
    report["levels"] = levelsJson(scene, lods ? &levels : nullptr);
    std::cout << report.dump(2) << "\n";
  }
  return 0;
}

// Batch: vehicle i (of the shard's block) uses seed S + i; workers take the next number.
int generateBatch(const Options& o, const Program& program, const std::shared_ptr<const CompiledProgram>& compiled,
                  const GenerationRequest& request, OutputFormat format, const std::string& stem,
                  const std::string& extension, const LodBuilder* lods) {
  // Plain variables, not a structured binding: C++17 does not let the workers' lambda capture one.
  const std::pair<std::size_t, std::size_t> block = shardBlock(o.count, o.shard);
  const std::size_t begin = block.first, end = block.second;
  const bool writeManifest = !o.dryRun && !o.noManifest;
  const std::string manifestPath = !o.manifest.empty() ? o.manifest : o.outDir + "/" + defaultManifestName(o.shard);
  if (!o.dryRun) {
    std::error_code error;
    std::filesystem::create_directories(o.outDir, error);
    if (error) {
      std::fprintf(stderr, "mcl-gen: error: cannot create %s: %s\n", o.outDir.c_str(), error.message().c_str());
      return 1;
    }
  }
  std::vector<std::string> lines(end - begin);  // in batch order, whatever order workers finish in
  std::atomic<std::size_t> next{begin}, failed{0}, triangles{0};
  std::mutex printMutex;
  ProgressBar progress(end - begin, true);
  const auto started = std::chrono::steady_clock::now();
  const auto work = [&] {
    Generator generator(compiled);
    Scene scene;
    LevelsOfDetail levels;
    std::string bytes, error;
    std::vector<Diagnostic> errors;
    for (std::size_t i; (i = next++) < end;) {
      GenerationRequest vehicle = request;
      vehicle.seed = o.seed + i;
      errors.clear();
      const std::string file = stem + "-" + std::to_string(vehicle.seed) + extension;
      bool ok = generator.generate(vehicle, scene, errors);
      if (!ok) {
        std::lock_guard<std::mutex> lock(printMutex);
        std::fprintf(stderr, "mcl-gen: seed %llu:\n", static_cast<unsigned long long>(vehicle.seed));
        for (const auto& d : errors) printDiagnostic(&program, d);
      } else if (!o.dryRun) {
        if (!writeVehicle(scene, format, lods, o.meshopt, levels, o.outDir + "/" + file, bytes, error)) {
          ok = false;
          errors.push_back(Diagnostic{"", Severity::Error, {}, error, {}, {}});
          std::lock_guard<std::mutex> lock(printMutex);
          std::fprintf(stderr, "mcl-gen: error: %s\n", error.c_str());
        }
      }
      if (ok) triangles += scene.triangleCount();
      else ++failed;
      if (writeManifest)
        lines[i - begin] = manifestLine(*compiled, vehicle, ok ? &scene : nullptr, lods ? &levels : nullptr, file, errors);
      progress.advance();
    }
  };
  std::vector<std::thread> workers;
  const unsigned threads = static_cast<unsigned>(std::min<std::size_t>(o.jobs, end - begin));
  for (unsigned t = 0; t < threads; ++t) workers.emplace_back(work);
  for (auto& worker : workers) worker.join();
  if (writeManifest) {
    std::string text, error;
    for (const std::string& line : lines) text += line + "\n";
    if (!writeFileAtomically(manifestPath, text, error, /*durable=*/false)) {
      std::fprintf(stderr, "mcl-gen: error: %s\n", error.c_str());
      return 1;
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const std::size_t made = end - begin;
  std::string shardNote;
  if (o.shard.given)
    shardNote = " (shard " + o.shardText + ": vehicles " + std::to_string(begin) + " to " +
                std::to_string(end) + " of " + std::to_string(o.count) + ", end excluded)";
  std::fprintf(stderr, "mcl-gen: %zu of %zu vehicles%s in %.3f s (%.0f vehicles/s, %zu triangles)%s\n",
               made - failed.load(), made, shardNote.c_str(), seconds, made / std::max(seconds, 1e-9),
               triangles.load(), o.dryRun ? ", nothing written" : "");
  return failed > 0 ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  mcl::project::keepFreedMemoryForReuse();
  CLI::App app{"Generates vehicles from an MCL rule file as glTF 2.0 (.glb/.gltf) or OBJ"};
  Options o;
  addOptions(app, o);
  CLI11_PARSE(app, argc, argv);

  GenerationRequest request;
  std::string requestError;
  if (!buildRequest(o, request, requestError)) {
    std::fprintf(stderr, "mcl-gen: error: %s\n", requestError.c_str());
    return 2;
  }
  OutputFormat format = OutputFormat::Glb;
  if (!o.output.empty() && !formatFromPath(o.output, format)) {
    std::fprintf(stderr, "mcl-gen: error: -o %s: the file name must end in .glb, .gltf or .obj\n", o.output.c_str());
    return 2;
  }
  std::optional<LodSettings> lodSettings;
  if (!parseOutputOptions(o, format, lodSettings, requestError)) {
    std::fprintf(stderr, "mcl-gen: error: %s\n", requestError.c_str());
    return 2;
  }

  const std::string rootPath = normalizePath(std::filesystem::absolute(o.input).string());
  FileSystemLoader loader;
  PartCache parts(LoadLimits{}, PartCache::Describe::WholePart);  // every part is generated from next
  AnalysisOptions options;
  options.models = &parts;
  project::ConfigResolver configs;
  options.paths = project::pathPolicyFor(rootPath, o.paths, &configs);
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
  if (o.listAttributes) {
    printAttributes(*program, *compiled, o.json);
    return 0;
  }
  // A word given to an attribute that is no enum is the bad command line it was before 1.2.
  for (const AttributeValue& value : request.values) {
    if (value.valueName.empty()) continue;
    for (const AttributeSlot& slot : compiled->attributes())
      if (slot.name == value.name && slot.type != ast::AttrType::Enum) {
        std::fprintf(stderr, "mcl-gen: error: --set %s: '%s' is not a number, true or false\n", value.name.c_str(),
                     value.valueName.c_str());
        return 2;
      }
  }

  const std::string stem = std::filesystem::path(rootPath).stem().string();
  const char* extension = format == OutputFormat::Glb ? ".glb" : format == OutputFormat::Gltf ? ".gltf" : ".obj";
  // Shared by the batch's workers: each part's levels are planned once.
  const std::unique_ptr<LodBuilder> lods = lodSettings ? std::make_unique<LodBuilder>(*lodSettings, compiled) : nullptr;
  if (o.count == 0) return generateOne(o, *program, compiled, request, format, stem + extension, lods.get());
  return generateBatch(o, *program, compiled, request, format, stem, extension, lods.get());
}

// mcl-part: what a part (COLLADA or glTF) exposes to the rules and where its anchors land, at
// chosen shape-key weights. Part authors use it to see what the generator will see, and to
// convert a part to glTF (--convert).
#include <nlohmann/json.hpp>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string_view>

#include "mcl/engine/part_file.h"
#include "mcl/engine/part_writer.h"
#include "mcl/lang/codes.h"
#include "mcl/lang/source.h"
#include "mcl/project/allocator.h"
#include "mcl/project/render.h"
#include "mcl/project/version.h"

namespace {

using Json = nlohmann::ordered_json;

Json vec(const glm::vec3& v) { return Json::array({v.x, v.y, v.z}); }

void print(const std::string& text) { std::fwrite(text.data(), 1, text.size(), stdout); }
void printError(const std::string& text) { std::fwrite(text.data(), 1, text.size(), stderr); }

// A weight as the text output shows it: up to six significant digits, as printf's %g.
std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

// The part's materials as the generator reads them (docs/parts.md, "Materials"), with the
// triangles of each; an empty list for a part without materials (all paint).
Json materialsJson(const mcl::engine::Part& part) {
  std::vector<std::size_t> triangles(part.materials.size(), 0);
  for (const auto& range : part.materialRanges) triangles[range.material] += range.triangleCount;
  Json list = Json::array();
  for (std::size_t i = 0; i < part.materials.size(); ++i) {
    const auto& m = part.materials[i].material;
    Json entry;
    entry["name"] = m.name;
    entry["class"] = mcl::engine::materialClassName(m.materialClass);
    entry["base_color"] = {m.baseColor.r, m.baseColor.g, m.baseColor.b, m.baseColor.a};
    entry["metallic"] = m.metallic;
    entry["roughness"] = m.roughness;
    entry["emissive"] = vec(m.emissive);
    entry["alpha_mode"] = mcl::engine::alphaModeName(m.alphaMode);
    entry["triangles"] = triangles[i];
    if (part.materials[i].ignoredTextures) entry["note"] = "textures are ignored: parts carry no images";
    list.push_back(std::move(entry));
  }
  return list;
}

// "path:line:col: error[MCLxxx]: message", as the checker reports a part it cannot use.
int reportLoadError(const mcl::engine::LoadError& error) {
  const mcl::Code code = error.notFound  ? mcl::codes::ModelFileNotFound
                         : error.refused ? mcl::codes::PathOutsideWorkspace
                                         : mcl::codes::ModelFileUnreadable;
  printError(mcl::project::findingLine(error.location(), code.severity(), code.code(), error.message));
  return 1;
}

// The extension of `path` in lower case, empty when the file name has none.
std::string extensionOf(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return "";
  std::string extension = path.substr(dot + 1);
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

// --convert: the part at `input` written as a glTF part to `output` (.glb or .gltf).
int convert(const std::string& input, const std::string& output) {
  const std::string extension = extensionOf(output);
  if (extension != "glb" && extension != "gltf") {
    printError("mcl-part: error: cannot convert to '" + output + "': the output must be a .glb or .gltf file\n");
    return 1;
  }
  mcl::engine::LoadError loadError;
  const auto part = mcl::engine::loadPartFile(input, loadError);
  if (!part) return reportLoadError(loadError);
  for (const std::string& loss : mcl::engine::partGltfLosses(*part))
    printError(input + ": warning: " + loss + "\n");
  std::string bytes, writeError;
  if (extension == "glb") mcl::engine::writePartGlb(*part, bytes);
  else mcl::engine::writePartGltf(*part, bytes);
  if (!mcl::writeFileAtomically(output, bytes, writeError)) {
    printError("mcl-part: error: " + writeError + "\n");
    return 1;
  }
  printError("mcl-part: wrote " + output + ": " + std::to_string(part->positions.size()) + " vertices, " +
             std::to_string(part->triangleCount()) + " triangles, " + std::to_string(part->shapeKeys.size()) +
             " shape keys, " + std::to_string(part->colorAnchors.size() + part->staticAnchors.size()) + " anchors\n");
  return 0;
}

// The command line. mcl-part runs once per part in asset pipelines and editors, where start-up
// is most of its time: it parses its few options itself and writes with stdio, so that the
// program starts without the stream library's initialisation (docs/architecture.md).
struct CommandLine {
  std::string path, output;
  std::vector<std::string> weights;
  bool fileWeights = false, json = false, convert = false;
};

constexpr const char* kUsage =
    "Shows a part's shape keys, anchors and bounds (Y-up metres) at given shape-key weights, or converts the part to "
    "glTF.\n"
    "Usage:\n"
    "  mcl-part PART [--weight key=value]... [--file-weights] [--json]\n"
    "  mcl-part --convert PART -o OUT.glb|OUT.gltf\n"
    "\n"
    "Arguments:\n"
    "  PART                    the part: .dae (COLLADA), .glb or .gltf\n"
    "\n"
    "Options:\n"
    "  -w, --weight key=value  shape-key weight (any real number); repeatable\n"
    "  --file-weights          start from the weights stored in the file (default: all 0)\n"
    "  --json                  print JSON\n"
    "  --convert               write the part as a glTF part (same shape keys, anchors and paint) to -o\n"
    "  -o, --output FILE       with --convert: the file to write, .glb or .gltf\n"
    "  -h, --help              print this help and exit\n"
    "  --version               print the version and exit\n";

// A usage error: what is wrong, on stderr, and exit status 2.
int usageError(const std::string& message) {
  const std::string text = "mcl-part: error: " + message + "\nRun with --help for more information.\n";
  std::fputs(text.c_str(), stderr);
  return 2;
}

// Parses argv into `line`; returns -1 to go on, else the exit status (help, version, an error).
int parseCommandLine(int argc, char** argv, CommandLine& line) {
  bool onlyPositionals = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (onlyPositionals || arg.empty() || arg[0] != '-' || arg == "-") {
      if (!line.path.empty()) return usageError("unexpected argument '" + std::string(arg) + "': give one part");
      line.path = arg;
      continue;
    }
    // "--name=value" and "-wvalue" carry their value; otherwise it is the next argument.
    std::string_view name = arg;
    std::optional<std::string> attached;
    if (const auto equals = arg.find('='); arg.rfind("--", 0) == 0 && equals != std::string_view::npos) {
      name = arg.substr(0, equals);
      attached = std::string(arg.substr(equals + 1));
    } else if (arg.size() > 2 && arg[1] != '-' && (arg[1] == 'w' || arg[1] == 'o')) {
      name = arg.substr(0, 2);
      attached = std::string(arg.substr(2));
    }
    auto value = [&](std::string& into) {
      if (attached) into = *attached;
      else if (i + 1 < argc) into = argv[++i];
      else return false;
      return true;
    };
    auto flag = [&](bool& into) {
      if (attached) return false;
      into = true;
      return true;
    };
    if (name == "--") {
      onlyPositionals = true;
    } else if (name == "-h" || name == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (name == "--version") {
      std::printf("mcl-part %s\n", mcl::project::kVersion);
      return 0;
    } else if (name == "-w" || name == "--weight") {
      std::string weight;
      if (!value(weight)) return usageError(std::string(name) + " needs a value key=value");
      line.weights.push_back(std::move(weight));
    } else if (name == "-o" || name == "--output") {
      if (!value(line.output)) return usageError(std::string(name) + " needs a file name");
    } else if (name == "--file-weights" || name == "--json" || name == "--convert") {
      bool& option = name == "--json" ? line.json : name == "--convert" ? line.convert : line.fileWeights;
      if (!flag(option)) return usageError(std::string(name) + " takes no value");
    } else {
      return usageError("unknown option '" + std::string(arg) + "'");
    }
  }
  if (line.path.empty()) return usageError("no part given");
  if (line.convert && line.output.empty()) return usageError("--convert needs --output");
  if (!line.convert && !line.output.empty()) return usageError("--output is only for --convert");
  if (line.convert && (line.json || line.fileWeights || !line.weights.empty()))
    return usageError("--convert writes the part: it takes no --weight, --file-weights or --json");
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  mcl::project::keepFreedMemoryForReuse();
  mcl::project::startHeapOnHugePages();
  CommandLine line;
  if (const int status = parseCommandLine(argc, argv, line); status >= 0) return status;
  if (line.convert) return convert(line.path, line.output);

  mcl::engine::LoadError error;
  // The report reads positions, anchors, bounds and materials, never the normals the keys turn.
  const auto part = mcl::engine::loadPartFile(line.path, error, {}, mcl::engine::PartDetail::WithoutKeyNormals);
  if (!part) return reportLoadError(error);

  const std::string& path = line.path;
  std::vector<float> weights = line.fileWeights ? part->fileWeights() : std::vector<float>(part->shapeKeys.size(), 0.0f);
  for (const std::string& arg : line.weights) {
    const auto equals = arg.find('=');
    const std::string key = arg.substr(0, equals);
    float value = 0;
    const char* begin = equals == std::string::npos ? nullptr : arg.c_str() + equals + 1;
    const char* end = arg.c_str() + arg.size();
    const auto parsed = begin ? std::from_chars(begin, end, value) : std::from_chars_result{end, std::errc::invalid_argument};
    if (!begin || parsed.ec != std::errc() || parsed.ptr != end || !std::isfinite(value)) {
      printError("mcl-part: --weight '" + arg + "' must be key=number\n");
      return 1;
    }
    std::size_t index = 0;
    while (index < part->shapeKeys.size() && part->shapeKeys[index].name != key) ++index;
    if (index == part->shapeKeys.size()) {
      std::string message = path + ": error: the part has no shape key '" + key + "'";
      if (!part->shapeKeys.empty()) {
        message += " (shape keys:";
        for (const auto& k : part->shapeKeys) message += " " + k.name;
        message += ')';
      }
      printError(message + "\n");
      return 1;
    }
    weights[index] = value;
  }

  std::vector<glm::vec3> positions;
  part->morphedPositions(weights, positions);
  glm::vec3 lo(0.0f), hi(0.0f);
  if (!positions.empty()) {
    lo = hi = positions[0];
    for (const auto& p : positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  }
  Json out;
  out["shape_keys"] = Json::array();
  for (const auto& key : part->shapeKeys) out["shape_keys"].push_back(key.name);
  out["anchors"] = Json::object();
  for (const auto& anchor : part->colorAnchors) {
    glm::vec3 at;
    part->anchorPosition(anchor.name, weights, at);
    out["anchors"][anchor.name] = vec(at);
  }
  out["static_anchors"] = Json::object();
  for (const auto& anchor : part->staticAnchors) out["static_anchors"][anchor.name] = vec(anchor.position);
  out["bbox"] = {{"min", vec(lo)}, {"max", vec(hi)}};
  out["vertices"] = part->positions.size();
  out["triangles"] = part->triangleCount();
  out["materials"] = materialsJson(*part);

  if (line.json) {
    print(out.dump(2) + "\n");
    return 0;
  }
  auto text = [](const Json& v) { return v.dump(); };
  std::string report = path + ": " + std::to_string(part->positions.size()) + " vertices, " +
                       std::to_string(part->triangleCount()) + " triangles\nshape keys:";
  for (std::size_t k = 0; k < part->shapeKeys.size(); ++k) report += " " + part->shapeKeys[k].name + "=" + number(weights[k]);
  report += part->shapeKeys.empty() ? " none\n" : "\n";
  for (const auto& [name, at] : out["anchors"].items()) report += "anchor " + name + " " + text(at) + "\n";
  for (const auto& [name, at] : out["static_anchors"].items()) report += "static anchor " + name + " " + text(at) + "\n";
  report += "bbox " + text(out["bbox"]["min"]) + " .. " + text(out["bbox"]["max"]) + "\n";
  for (const auto& m : out["materials"])
    report += "material " + m["name"].get<std::string>() + " (" + m["class"].get<std::string>() + "): " +
              m["triangles"].dump() + " triangles" + (m.contains("note") ? "; " + m["note"].get<std::string>() : "") + "\n";
  print(report);
  return 0;
}

// mcl-part: what a part (COLLADA or glTF) exposes to the rules and where its anchors land, at
// chosen shape-key weights. Part authors use it to see what the generator will see, and to
// convert a part to glTF (--convert).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cctype>
#include <charconv>
#include <cmath>
#include <iostream>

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
  mcl::project::renderFinding(std::cerr, error.location(), code.severity(), code.code(), error.message);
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
    std::cerr << "mcl-part: error: cannot convert to '" << output << "': the output must be a .glb or .gltf file\n";
    return 1;
  }
  mcl::engine::LoadError loadError;
  const auto part = mcl::engine::loadPartFile(input, loadError);
  if (!part) return reportLoadError(loadError);
  for (const std::string& loss : mcl::engine::partGltfLosses(*part))
    std::cerr << input << ": warning: " << loss << '\n';
  std::string bytes, writeError;
  if (extension == "glb") mcl::engine::writePartGlb(*part, bytes);
  else mcl::engine::writePartGltf(*part, bytes);
  if (!mcl::writeFileAtomically(output, bytes, writeError)) {
    std::cerr << "mcl-part: error: " << writeError << '\n';
    return 1;
  }
  std::cerr << "mcl-part: wrote " << output << ": " << part->positions.size() << " vertices, " << part->triangleCount()
            << " triangles, " << part->shapeKeys.size() << " shape keys, "
            << part->colorAnchors.size() + part->staticAnchors.size() << " anchors\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  mcl::project::keepFreedMemoryForReuse();
  mcl::project::startHeapOnHugePages();
  CLI::App app{"Shows a part's shape keys, anchors and bounds (Y-up metres) at given shape-key weights, or converts "
                "the part to glTF.\n"
                "  mcl-part PART [--weight key=value]... [--file-weights] [--json]\n"
                "  mcl-part --convert PART -o OUT.glb|OUT.gltf"};
  std::string path, output;
  std::vector<std::string> weightArgs;
  bool fileWeights = false, json = false, convertPart = false;
  app.add_option("part", path, "the part: .dae (COLLADA), .glb or .gltf")->required();
  auto* weightOption =
      app.add_option("--weight,-w", weightArgs, "shape-key weight key=value (any real number); repeatable");
  auto* fileWeightsOption =
      app.add_flag("--file-weights", fileWeights, "start from the weights stored in the file (default: all 0)");
  auto* jsonOption = app.add_flag("--json", json, "print JSON");
  auto* convertOption = app.add_flag("--convert", convertPart,
                                     "write the part as a glTF part (same shape keys, anchors and paint) to -o");
  auto* outputOption = app.add_option("--output,-o", output, "with --convert: the file to write, .glb or .gltf");
  convertOption->needs(outputOption)->excludes(weightOption)->excludes(fileWeightsOption)->excludes(jsonOption);
  outputOption->needs(convertOption);
  app.set_version_flag("--version", std::string("mcl-part ") + mcl::project::kVersion);
  CLI11_PARSE(app, argc, argv);

  if (convertPart) return convert(path, output);

  mcl::engine::LoadError error;
  const auto part = mcl::engine::loadPartFile(path, error);
  if (!part) return reportLoadError(error);

  std::vector<float> weights = fileWeights ? part->fileWeights() : std::vector<float>(part->shapeKeys.size(), 0.0f);
  for (const std::string& arg : weightArgs) {
    const auto equals = arg.find('=');
    const std::string key = arg.substr(0, equals);
    float value = 0;
    const char* begin = equals == std::string::npos ? nullptr : arg.c_str() + equals + 1;
    const char* end = arg.c_str() + arg.size();
    const auto parsed = begin ? std::from_chars(begin, end, value) : std::from_chars_result{end, std::errc::invalid_argument};
    if (!begin || parsed.ec != std::errc() || parsed.ptr != end || !std::isfinite(value)) {
      std::cerr << "mcl-part: --weight '" << arg << "' must be key=number\n";
      return 1;
    }
    std::size_t index = 0;
    while (index < part->shapeKeys.size() && part->shapeKeys[index].name != key) ++index;
    if (index == part->shapeKeys.size()) {
      std::cerr << path << ": error: the part has no shape key '" << key << "'";
      if (!part->shapeKeys.empty()) {
        std::cerr << " (shape keys:";
        for (const auto& k : part->shapeKeys) std::cerr << ' ' << k.name;
        std::cerr << ')';
      }
      std::cerr << '\n';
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

  if (json) {
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  auto text = [](const Json& v) { return v.dump(); };
  std::cout << path << ": " << part->positions.size() << " vertices, " << part->triangleCount() << " triangles\n";
  std::cout << "shape keys:";
  for (std::size_t k = 0; k < part->shapeKeys.size(); ++k)
    std::cout << ' ' << part->shapeKeys[k].name << '=' << weights[k];
  std::cout << (part->shapeKeys.empty() ? " none\n" : "\n");
  for (const auto& [name, at] : out["anchors"].items()) std::cout << "anchor " << name << ' ' << text(at) << '\n';
  for (const auto& [name, at] : out["static_anchors"].items())
    std::cout << "static anchor " << name << ' ' << text(at) << '\n';
  std::cout << "bbox " << text(out["bbox"]["min"]) << " .. " << text(out["bbox"]["max"]) << '\n';
  for (const auto& m : out["materials"])
    std::cout << "material " << m["name"].get<std::string>() << " (" << m["class"].get<std::string>() << "): "
              << m["triangles"] << " triangles" << (m.contains("note") ? "; " + m["note"].get<std::string>() : "") << '\n';
  return 0;
}

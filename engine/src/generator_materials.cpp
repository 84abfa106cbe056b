#include "generator_materials.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace mcl::engine {

SurfaceInfo describeSurfaces(const Part& part) {
  SurfaceInfo info;
  const std::size_t n = part.positions.size();
  info.vertexClass.assign(n, MaterialClass::Paint);
  for (const MaterialRange& range : part.materialRanges) {
    const MaterialClass c = part.materials[range.material].material.materialClass;
    for (std::size_t i = 3 * std::size_t(range.firstTriangle); i < 3 * std::size_t(range.firstTriangle + range.triangleCount); ++i)
      info.vertexClass[part.indices[i]] = c;
  }
  // Dihedral angles on the welded mesh: each edge between two positions, with the normals of the
  // faces on it. An edge with one face (a border) is not an edge where paint chips.
  std::vector<std::uint8_t> sharpPosition;
  std::unordered_map<std::uint64_t, glm::vec3> firstFaceOfEdge;
  firstFaceOfEdge.reserve(part.indices.size());
  const float cosLimit = std::cos(glm::radians(kSharpEdgeDegrees));
  for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
    std::uint32_t p[3];
    glm::vec3 q[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = part.positionIndex.empty() ? part.indices[t + k] : part.positionIndex[part.indices[t + k]];
      q[k] = part.positions[part.indices[t + k]];
    }
    const glm::vec3 cross = glm::cross(q[1] - q[0], q[2] - q[0]);
    const float length = glm::length(cross);
    if (!(length > 1e-12f)) continue;  // a degenerate face has no normal
    const glm::vec3 normal = cross / length;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = std::min(p[k], p[(k + 1) % 3]), b = std::max(p[k], p[(k + 1) % 3]);
      const std::uint64_t edge = (std::uint64_t(a) << 32) | b;
      const auto [it, inserted] = firstFaceOfEdge.try_emplace(edge, normal);
      if (inserted || glm::dot(it->second, normal) > cosLimit) continue;
      if (sharpPosition.size() <= b) sharpPosition.resize(std::size_t(b) + 1, 0);
      sharpPosition[a] = sharpPosition[b] = 1;
    }
  }
  info.sharp.assign(n, 0);
  for (std::size_t v = 0; v < n; ++v) {
    const std::uint32_t p = part.positionIndex.empty() ? std::uint32_t(v) : part.positionIndex[v];
    info.sharp[v] = p < sharpPosition.size() ? sharpPosition[p] : 0;
  }
  return info;
}

PaintFinish paintFinish(double roughness, double metalness, double clearcoat, const char* name) {
  auto unit = [](double x) { return static_cast<float>(std::clamp(std::isfinite(x) ? x : 0.0, 0.0, 1.0)); };
  return {unit(roughness), unit(metalness), unit(clearcoat), name};
}

std::uint32_t SceneMaterials::add(Scene& scene, Material material) {
  std::size_t sameName = 0;
  for (std::size_t m = 0; m < scene.materials.size(); ++m) {
    if (baseNames_[m] != material.name) continue;
    if (scene.materials[m].sameLook(material)) return static_cast<std::uint32_t>(m);
    ++sameName;
  }
  baseNames_.push_back(material.name);
  if (sameName > 0) material.name += "." + std::to_string(sameName + 1);
  scene.materials.push_back(std::move(material));
  return static_cast<std::uint32_t>(scene.materials.size() - 1);
}

void addSurfaces(const CompiledModel& model, const PaintFinish& finish, float wear, Scene& scene,
                 SceneMaterials& materials, SceneMesh& mesh) {
  const Part& part = *model.part;
  mesh.surfaces.clear();
  if (part.materialRanges.empty()) {
    const std::uint32_t paint = materials.add(scene, classMaterial(MaterialClass::Paint, Material{}, finish, wear));
    mesh.surfaces.push_back({paint, 0, static_cast<std::uint32_t>(mesh.indices.size())});
    return;
  }
  for (const MaterialRange& range : part.materialRanges) {
    const Material& modelled = part.materials[range.material].material;
    const std::uint32_t material = materials.add(scene, classMaterial(modelled.materialClass, modelled, finish, wear));
    mesh.surfaces.push_back({material, 3 * range.firstTriangle, 3 * range.triangleCount});
  }
}

glm::vec3 fadedPaint(const glm::vec3& linear, float wear) {
  // Sun-faded paint loses saturation and lightens towards a chalky grey.
  const float luminance = 0.2126f * linear.r + 0.7152f * linear.g + 0.0722f * linear.b;
  const glm::vec3 grey(luminance);
  const glm::vec3 desaturated = linear + (grey - linear) * (0.6f * wear);
  return desaturated + (glm::vec3(0.45f) - desaturated) * (0.3f * wear);
}

namespace {

constexpr glm::vec3 kRust{0.18f, 0.05f, 0.015f};  // linear
constexpr glm::vec3 kDirt{0.10f, 0.075f, 0.05f};
constexpr double kDirtLine = 0.35;  // dirt reaches up to this fraction of the vehicle's height

bool rusts(MaterialClass c) {
  return c == MaterialClass::Paint || c == MaterialClass::Metal || c == MaterialClass::Chrome;
}
bool getsDirty(MaterialClass c) { return c != MaterialClass::Glass && c != MaterialClass::Light; }

// Uniform in [0, 1) per (seed, mesh, position): rust comes in patches, not as a uniform film.
float noise(std::uint64_t seed, std::uint64_t mesh, std::uint32_t position) {
  return static_cast<float>(unitInterval(mix64(seed ^ mix64(mesh * 0x100000001B3ull + position))));
}

}  // namespace

void applyWear(const CompiledData& data, const std::vector<std::uint32_t>& models, float wear, std::uint64_t seed,
               double vehicleHeight, Scene& scene) {
  if (!(wear > 0)) return;
  wear = std::min(wear, 1.0f);
  const double height = vehicleHeight > 0 ? vehicleHeight : 1.0;
  for (std::size_t m = 0; m < scene.meshes.size() && m < models.size(); ++m) {
    SceneMesh& mesh = scene.meshes[m];
    const CompiledModel& model = data.models[models[m]];
    const SurfaceInfo& surface = model.surface;
    const Part& part = *model.part;
    const float originY = mesh.node < scene.nodes.size() ? scene.nodes[mesh.node].origin.y : 0.0f;
    for (std::size_t v = 0; v < mesh.colors.size() && v < surface.vertexClass.size(); ++v) {
      const MaterialClass c = surface.vertexClass[v];
      glm::vec3 color(mesh.colors[v]);
      const double h = (originY + mesh.positions[v].y) / height;
      if (getsDirty(c) && h < kDirtLine) {
        const float low = static_cast<float>(1.0 - std::max(h, 0.0) / kDirtLine);
        color += (kDirt - color) * (0.75f * wear * low * low);
      }
      const std::uint32_t position = part.positionIndex.empty() ? std::uint32_t(v) : part.positionIndex[v];
      // More edges rust as the vehicle ages; each rusts fully, in patches.
      if (rusts(c) && surface.sharp[v] && noise(seed, m, position) < wear) color += (kRust - color) * (0.4f + 0.5f * wear);
      mesh.colors[v] = glm::vec4(color, mesh.colors[v].a);
    }
  }
}

}  // namespace mcl::engine

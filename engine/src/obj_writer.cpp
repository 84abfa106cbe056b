// Wavefront OBJ fallback: no hierarchy, so every mesh is placed in the vehicle's frame.
// Numbers go through std::to_chars, which ignores the locale, so output is the same everywhere.
#include <algorithm>
#include <charconv>
#include <vector>

#include "mcl/engine/export.h"
#include "mcl/lang/source.h"

namespace mcl::engine {
namespace {

void appendNumber(std::string& out, float value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.append(text, result.ptr);
}

void appendNumber(std::string& out, std::size_t value) {
  char text[24];
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.append(text, result.ptr);
}

// " x y z": the three numbers of a vertex line, each after a space.
void appendNumbers(std::string& out, const glm::vec3& v) {
  for (int k = 0; k < 3; ++k) {
    out += ' ';
    appendNumber(out, v[k]);
  }
}

// OBJ names end at white space.
std::string objName(const std::string& name) {
  std::string out = name;
  for (char& c : out)
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') c = '_';
  return out;
}

}  // namespace

void writeObj(const Scene& scene, std::string& out, const std::string& materialLibrary) {
  out.clear();
  out += "# MCL vehicle: positions in metres, +Y up, +Z front; vertex colours are linear RGB\n";
  if (!materialLibrary.empty() && !scene.materials.empty()) {
    const auto slash = materialLibrary.find_last_of('/');
    out += "mtllib ";
    out += slash == std::string::npos ? materialLibrary : materialLibrary.substr(slash + 1);
    out += '\n';
  }
  std::size_t firstVertex = 1;  // OBJ indices are 1-based and global
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const SceneMesh& mesh = scene.meshes[m];
    if (mesh.positions.empty()) continue;
    const glm::vec3 origin = mesh.node < scene.nodes.size() ? scene.nodes[mesh.node].origin : glm::vec3(0.0f);
    out += "o ";
    out += objName(mesh.name);
    out += '_';
    appendNumber(out, m);
    out += '\n';
    if (mesh.node < scene.nodes.size()) {
      out += "g ";
      out += objName(scene.nodes[mesh.node].name);
      out += '\n';
    }
    const bool hasColors = mesh.colors.size() == mesh.positions.size();
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      out += 'v';
      appendNumbers(out, origin + mesh.positions[v]);
      if (hasColors) appendNumbers(out, glm::vec3(mesh.colors[v]));  // RGB; OBJ has no alpha
      out += '\n';
    }
    const bool hasNormals = mesh.normals.size() == mesh.positions.size();
    if (hasNormals)
      for (const glm::vec3& n : mesh.normals) {
        out += "vn";
        appendNumbers(out, n);
        out += '\n';
      }
    const SceneSurface whole{0, 0, static_cast<std::uint32_t>(mesh.indices.size())};
    for (const SceneSurface& surface : mesh.surfaces.empty() ? std::vector<SceneSurface>{whole} : mesh.surfaces) {
      if (!mesh.surfaces.empty() && surface.material < scene.materials.size()) {
        out += "usemtl ";
        out += objName(scene.materials[surface.material].name);
        out += '\n';
      }
      const std::size_t end = std::min<std::size_t>(std::size_t(surface.firstIndex) + surface.indexCount, mesh.indices.size());
      for (std::size_t i = surface.firstIndex; i + 2 < end; i += 3) {
        out += 'f';
        for (int corner = 0; corner < 3; ++corner) {
          const std::size_t index = firstVertex + mesh.indices[i + corner];
          out += ' ';
          appendNumber(out, index);
          if (hasNormals) {
            out += "//";
            appendNumber(out, index);
          }
        }
        out += '\n';
      }
    }
    firstVertex += mesh.positions.size();
  }
}

void writeMtl(const Scene& scene, std::string& out) {
  out.clear();
  out += "# MCL vehicle materials: colours are linear RGB; Pr, Pm and Ke as in the PBR extension of MTL\n";
  auto line = [&](const char* key, const glm::vec3& v) {
    out += key;
    appendNumbers(out, v);
    out += '\n';
  };
  auto scalar = [&](const char* key, float v) {
    out += key;
    out += ' ';
    appendNumber(out, v);
    out += '\n';
  };
  for (const Material& m : scene.materials) {
    out += "\nnewmtl ";
    out += objName(m.name);
    out += '\n';
    line("Kd", glm::vec3(m.baseColor));
    // Specular colour: a dielectric reflects about 4 %, a metal its own colour.
    line("Ks", glm::mix(glm::vec3(0.04f), glm::vec3(m.baseColor), m.metallic));
    // The inverse of the Blinn-Phong mapping the COLLADA reader uses (docs/parts.md).
    const float alpha = std::max(m.roughness * m.roughness, 1e-3f);
    scalar("Ns", std::min(1000.0f, 2.0f / (alpha * alpha) - 2.0f));
    scalar("d", m.baseColor.a);
    if (m.emissive != glm::vec3(0.0f)) line("Ke", m.emissive * m.emissiveStrength);
    scalar("Pr", m.roughness);
    scalar("Pm", m.metallic);
    if (m.clearcoat > 0) {
      scalar("Pc", m.clearcoat);
      scalar("Pcr", m.clearcoatRoughness);
    }
    scalar("illum", m.alphaMode == AlphaMode::Blend ? 4.0f : 2.0f);
  }
}

std::string materialLibraryPath(const std::string& objPath) {
  const auto dot = objPath.find_last_of('.');
  const auto slash = objPath.find_last_of('/');
  const bool hasExtension = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (hasExtension ? objPath.substr(0, dot) : objPath) + ".mtl";
}

bool writeObjFiles(const Scene& scene, const std::string& objPath, std::string& bytes, std::string& error) {
  const std::string library = materialLibraryPath(objPath);
  writeMtl(scene, bytes);
  if (!writeFileAtomically(library, bytes, error, /*durable=*/false)) return false;
  writeObj(scene, bytes, library);
  return writeFileAtomically(objPath, bytes, error, /*durable=*/false);
}

}  // namespace mcl::engine

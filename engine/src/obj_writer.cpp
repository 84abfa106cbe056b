// Wavefront OBJ fallback: no hierarchy, so every mesh is placed in the vehicle's frame.
// Numbers go through std::to_chars, which ignores the locale, so output is the same everywhere.
#include <charconv>

#include "mcl/engine/export.h"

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

void writeObj(const Scene& scene, std::string& out) {
  out.clear();
  out += "# MCL vehicle: positions in metres, +Y up, +Z front; vertex colours are linear RGB\n";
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
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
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
    firstVertex += mesh.positions.size();
  }
}

}  // namespace mcl::engine

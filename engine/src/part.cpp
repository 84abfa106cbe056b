#include "mcl/engine/part.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

#include "part_building.h"

namespace mcl::engine {

const ShapeKey* Part::findShapeKey(const std::string& name) const {
  for (const auto& key : shapeKeys)
    if (key.name == name) return &key;
  return nullptr;
}

void Part::morphedPositions(const std::vector<float>& weights, std::vector<glm::vec3>& out) const {
  out = positions;
  const std::size_t keyCount = std::min(weights.size(), shapeKeys.size());
  for (std::size_t k = 0; k < keyCount; ++k) {
    const float w = weights[k];
    if (w == 0.0f) continue;
    const auto& deltas = shapeKeys[k].positionDeltas;
    for (std::size_t v = 0; v < out.size() && v < deltas.size(); ++v) out[v] += w * deltas[v];
  }
}

bool Part::anchorPosition(const std::string& name, const std::vector<float>& weights, glm::vec3& out) const {
  for (const auto& anchor : staticAnchors) {
    if (anchor.name != name) continue;
    out = anchor.position;
    return true;
  }
  for (const auto& anchor : colorAnchors) {
    if (anchor.name != name) continue;
    glm::dvec3 sum(0.0);
    const std::size_t keyCount = std::min(weights.size(), shapeKeys.size());
    for (std::uint32_t v : anchor.vertices) {
      glm::vec3 p = positions[v];
      for (std::size_t k = 0; k < keyCount; ++k)
        if (weights[k] != 0.0f && v < shapeKeys[k].positionDeltas.size())
          p += weights[k] * shapeKeys[k].positionDeltas[v];
      sum += glm::dvec3(p);
    }
    out = anchor.vertices.empty() ? glm::vec3(0.0f) : glm::vec3(sum / double(anchor.vertices.size()));
    return true;
  }
  return false;
}

std::vector<float> Part::fileWeights() const {
  std::vector<float> weights;
  weights.reserve(shapeKeys.size());
  for (const auto& key : shapeKeys) weights.push_back(key.fileWeight);
  return weights;
}

// Reads the file's bytes within the size limit; false with `error` filled when it cannot.
bool readPartFile(const std::string& path, LoadError& error, const LoadLimits& limits, std::string& bytes) {
  error = LoadError{};
  error.path = path;
  // Opened first and looked at only when that fails: one system call less per part than asking
  // for the file's status before opening it, with the same messages.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  struct stat info {};
  if (fd < 0) {
    if (::stat(path.c_str(), &info) != 0) {
      error.notFound = true;
      error.message = "file not found";
    } else if (S_ISDIR(info.st_mode)) {
      error.message = "this is a directory, not a part file";
    } else {
      error.message = "the file exists but cannot be opened for reading";
    }
    return false;
  }
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    const bool directory = S_ISDIR(info.st_mode);
    ::close(fd);
    error.message = directory ? "this is a directory, not a part file" : "cannot read the file (is it a directory?)";
    return false;
  }
  const auto size = std::size_t(info.st_size);
  if (size > limits.maxFileBytes) {
    ::close(fd);
    error.message = "the file is " + std::to_string(size) + " bytes, more than the limit of " +
                    std::to_string(limits.maxFileBytes);
    return false;
  }
  bytes.resize(size);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::read(fd, bytes.data() + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += std::size_t(n);
  }
  ::close(fd);
  if (done != size) {
    error.message = "cannot read the file";
    return false;
  }
  return true;
}


// How each key turns the normals: the area-weighted normal of the faces around each render
// vertex (split vertices see only their own faces, so hard edges stay hard), at weight 1 minus
// at weight 0. Added to the file's normal by the generator, like the position deltas.
void addNormalDeltas(Part& part) {
  const std::size_t n = part.positions.size();
  auto vertexNormals = [&](const std::vector<glm::vec3>& positions, std::vector<glm::vec3>& out) {
    out.assign(n, glm::vec3(0.0f));
    for (std::size_t i = 0; i + 2 < part.indices.size(); i += 3) {
      const std::uint32_t a = part.indices[i], b = part.indices[i + 1], c = part.indices[i + 2];
      const glm::vec3 face = glm::cross(positions[b] - positions[a], positions[c] - positions[a]);
      out[a] += face, out[b] += face, out[c] += face;
    }
    for (auto& normal : out) {
      const float length = glm::length(normal);
      normal = length > 1e-20f ? normal / length : glm::vec3(0.0f);
    }
  };
  std::vector<glm::vec3> base, morphed, moved;
  for (auto& key : part.shapeKeys) {
    bool moves = false;
    for (const auto& delta : key.positionDeltas) moves |= delta != glm::vec3(0.0f);
    if (!moves) continue;
    if (base.empty()) vertexNormals(part.positions, base);
    moved = part.positions;
    for (std::size_t v = 0; v < n; ++v) moved[v] += key.positionDeltas[v];
    vertexNormals(moved, morphed);
    key.normalDeltas.resize(n);
    for (std::size_t v = 0; v < n; ++v)
      key.normalDeltas[v] = base[v] == glm::vec3(0.0f) || morphed[v] == glm::vec3(0.0f) ? glm::vec3(0.0f) : morphed[v] - base[v];
  }
}

}  // namespace mcl::engine

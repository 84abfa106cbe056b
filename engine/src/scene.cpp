#include "mcl/engine/scene.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

#include <atomic>

#include "mcl/engine/export.h"

namespace mcl::engine {

std::size_t Scene::triangleCount() const {
  std::size_t total = 0;
  for (const SceneMesh& mesh : meshes) total += mesh.triangleCount();
  return total;
}

std::size_t Scene::vertexCount() const {
  std::size_t total = 0;
  for (const SceneMesh& mesh : meshes) total += mesh.positions.size();
  return total;
}

void Scene::clear() {
  nodes.clear();
  meshes.clear();
}

bool writeFileAtomically(const std::string& path, std::string_view bytes, std::string& error) {
  // Unique per process and call, so parallel writers of different files never share a temporary.
  static std::atomic<unsigned> counter{0};
  const std::string temporary = path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  // O_EXCL | O_NOFOLLOW: never write through a file or symbolic link planted under that name.
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) {
    error = "cannot create " + temporary + ": " + std::strerror(errno);
    return false;
  }
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      error = "cannot write " + temporary + ": " + std::strerror(errno);
      ::close(fd);
      ::unlink(temporary.c_str());
      return false;
    }
    written += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    error = "cannot write " + temporary + ": " + std::strerror(errno);
    ::unlink(temporary.c_str());
    return false;
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    error = "cannot rename " + temporary + " to " + path + ": " + std::strerror(errno);
    ::unlink(temporary.c_str());
    return false;
  }
  return true;
}

}  // namespace mcl::engine

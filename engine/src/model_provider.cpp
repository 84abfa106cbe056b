#include "mcl/engine/model_provider.h"

#include "describe_internal.h"
#include "mcl/engine/part_file.h"

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace mcl::engine {
namespace {

using namespace describe_detail;

struct FileStamp {
  bool exists = false;
  std::int64_t mtime = 0;
  std::uintmax_t size = 0;
};

// One stat call: the part cache asks for it on every describe.
FileStamp stampOf(const std::string& path) {
  struct stat info {};
  FileStamp stamp;
  if (::stat(path.c_str(), &info) != 0) return stamp;
  stamp.exists = true;
  if (S_ISREG(info.st_mode)) {
    stamp.size = std::uintmax_t(info.st_size);
    stamp.mtime = std::int64_t(info.st_mtim.tv_sec) * 1000000000 + info.st_mtim.tv_nsec;
  }
  return stamp;
}

}  // namespace

ModelInfo describePart(const Part& part) {
  ModelInfo info;
  info.status = ModelInfo::Status::Ok;
  info.path = part.path;
  for (const auto& key : part.shapeKeys) info.shapeKeys.push_back(key.name);
  for (const auto& anchor : part.colorAnchors) {
    AnchorInfo a;
    a.name = anchor.name;
    a.fromColorSet = true;
    glm::vec3 position(0.0f);
    part.anchorPosition(anchor.name, {}, position);
    a.position = toArray(position);
    for (const auto& key : part.shapeKeys)
      if (std::any_of(anchor.vertices.begin(), anchor.vertices.end(),
                      [&](std::uint32_t v) { return movesRegion(key.positionDeltas[v]); }))
        a.keysMovingRegion.push_back(key.name);
    info.anchors.push_back(std::move(a));
  }
  for (const auto& anchor : part.staticAnchors) {
    AnchorInfo a;
    a.name = anchor.name;
    a.fromColorSet = false;
    a.position = toArray(anchor.position);
    info.anchors.push_back(std::move(a));
  }
  // Vertices as the modelling tool counts them: the COLLADA positions the triangles use (a render
  // vertex is one per distinct normal, colour and texture coordinate at a position).
  std::vector<bool> counted;
  for (std::uint32_t position : part.positionIndex) {
    if (position >= counted.size()) counted.resize(position + 1, false);
    if (!counted[position]) {
      counted[position] = true;
      ++info.vertexCount;
    }
  }
  info.triangleCount = part.triangleCount();
  info.boundsMin = toArray(part.boundsMin);
  info.boundsMax = toArray(part.boundsMax);
  return info;
}

ModelInfo describeLoadError(const std::string& path, const LoadError& error) {
  ModelInfo info;
  info.path = path;
  info.status = error.notFound  ? ModelInfo::Status::NotFound
                : error.refused ? ModelInfo::Status::Refused
                                : ModelInfo::Status::Unreadable;
  info.error = error.message;
  info.errorLine = error.line;
  info.errorColumn = error.column;
  return info;
}

std::shared_ptr<const PartCache::Entry> PartCache::entry(const std::string& path, bool wantPart) {
  const FileStamp stamp = stampOf(path);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = entries_.find(path);
    if (it != entries_.end() && it->second->exists == stamp.exists && it->second->mtime == stamp.mtime &&
        it->second->size == stamp.size && (!wantPart || it->second->part || it->second->info->status != ModelInfo::Status::Ok))
      return it->second;
  }
  // Parse without holding the lock: other paths stay served meanwhile. Two threads asking for
  // the same new file may both parse it; the results are equal and the last one is kept.
  auto fresh = std::make_shared<Entry>();
  fresh->exists = stamp.exists;
  fresh->mtime = stamp.mtime;
  fresh->size = stamp.size;
  std::shared_ptr<ModelInfo> info;
  if (wantPart) {
    if (auto loaded = loadPartFile(path, fresh->error, limits_)) {
      info = std::make_shared<ModelInfo>(describePart(*loaded));
      fresh->part = std::move(loaded);
    }
  } else {
    // Only the metadata: the same parse and errors, a fraction of the work and memory.
    info = describePartFile(path, fresh->error, limits_);
  }
  if (!info) info = std::make_shared<ModelInfo>(describeLoadError(path, fresh->error));
  fresh->info = std::move(info);
  std::lock_guard<std::mutex> lock(mutex_);
  ++loads_;
  entries_[path] = fresh;
  return fresh;
}

std::vector<std::string> PartCache::candidates(const std::string& extensionless) const {
  return partFileCandidates(extensionless);
}

std::string PartCache::locate(const std::string& extensionless) {
  const std::vector<std::string> files = partFileCandidates(extensionless);
  std::error_code ec;
  for (const auto& file : files)
    if (std::filesystem::is_regular_file(file, ec)) return file;
  return files.front();
}

std::shared_ptr<const ModelInfo> PartCache::describe(const std::string& path) {
  try {
    return entry(path, describing_ == Describe::WholePart)->info;
  } catch (const std::exception& e) {  // out of memory or a filesystem failure: still an answer
    auto info = std::make_shared<ModelInfo>();
    info->path = path;
    info->status = ModelInfo::Status::Unreadable;
    info->error = e.what();
    return info;
  }
}

std::uint64_t PartCache::bytesToRead(const std::string& path) {
  const FileStamp stamp = stampOf(path);
  if (!stamp.exists) return 0;
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = entries_.find(path);
  const bool cached = it != entries_.end() && it->second->exists && it->second->mtime == stamp.mtime &&
                      it->second->size == stamp.size && (describing_ != Describe::WholePart || it->second->part);
  return cached ? 0 : std::uint64_t(stamp.size);
}

std::shared_ptr<const Part> PartCache::part(const std::string& path, LoadError* error) {
  auto e = entry(path, true);
  if (!e->part && error) *error = e->error;
  return e->part;
}

void PartCache::invalidate(const std::string& path) {
  std::lock_guard<std::mutex> lock(mutex_);
  entries_.erase(path);
}

void PartCache::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  entries_.clear();
}

std::size_t PartCache::loadCount() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return loads_;
}

}  // namespace mcl::engine

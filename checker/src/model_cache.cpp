#include "mcl/checker/model_cache.h"

#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "mcl/checker/check.h"
#include "mcl/project/config.h"
#include "mcl/lang/source.h"

namespace mcl::checker {
namespace {

constexpr int kFormat = 1;

struct FileStamp {
  bool exists = false;
  long long size = 0;
  long long mtimeNs = 0;
};

FileStamp stampOf(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return {};
  return {true, static_cast<long long>(st.st_size),
          static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec};
}

std::string entryName(const std::string& path) {
  std::uint64_t hash = 1469598103934665603ULL;  // FNV-1a
  for (unsigned char c : path) hash = (hash ^ c) * 1099511628211ULL;
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.json", static_cast<unsigned long long>(hash));
  return name;
}

nlohmann::json toJson(const ModelInfo& info) {
  nlohmann::json anchors = nlohmann::json::array();
  for (const auto& a : info.anchors)
    anchors.push_back({{"name", a.name}, {"fromColorSet", a.fromColorSet}, {"position", a.position},
                       {"keysMovingRegion", a.keysMovingRegion}});
  return {{"status", static_cast<int>(info.status)}, {"error", info.error}, {"errorLine", info.errorLine},
          {"errorColumn", info.errorColumn}, {"path", info.path}, {"shapeKeys", info.shapeKeys},
          {"anchors", anchors}, {"vertexCount", info.vertexCount}, {"triangleCount", info.triangleCount},
          {"boundsMin", info.boundsMin}, {"boundsMax", info.boundsMax}};
}

std::shared_ptr<const ModelInfo> fromJson(const nlohmann::json& j) {
  auto info = std::make_shared<ModelInfo>();
  int status = j.at("status").get<int>();
  if (status < 0 || status > static_cast<int>(ModelInfo::Status::Refused)) return nullptr;
  info->status = static_cast<ModelInfo::Status>(status);
  info->error = j.at("error").get<std::string>();
  info->errorLine = j.at("errorLine").get<std::uint32_t>();
  info->errorColumn = j.at("errorColumn").get<std::uint32_t>();
  info->path = j.at("path").get<std::string>();
  info->shapeKeys = j.at("shapeKeys").get<std::vector<std::string>>();
  for (const auto& a : j.at("anchors")) {
    AnchorInfo anchor;
    anchor.name = a.at("name").get<std::string>();
    anchor.fromColorSet = a.at("fromColorSet").get<bool>();
    anchor.position = a.at("position").get<std::array<float, 3>>();
    anchor.keysMovingRegion = a.at("keysMovingRegion").get<std::vector<std::string>>();
    info->anchors.push_back(std::move(anchor));
  }
  info->vertexCount = j.at("vertexCount").get<std::size_t>();
  info->triangleCount = j.at("triangleCount").get<std::size_t>();
  info->boundsMin = j.at("boundsMin").get<std::array<float, 3>>();
  info->boundsMax = j.at("boundsMax").get<std::array<float, 3>>();
  return info;
}

}  // namespace

CachedModelProvider::CachedModelProvider(ModelProvider& inner, std::string directory, std::string toolStamp)
    : inner_(inner), directory_(std::move(directory)), stamp_(std::move(toolStamp)) {}

std::shared_ptr<const ModelInfo> CachedModelProvider::describe(const std::string& path) {
  // A .gltf depends on its buffer files too, which its own stamp does not show: never cached.
  const bool dependsOnOtherFiles = path.size() > 5 && path.compare(path.size() - 5, 5, ".gltf") == 0;
  if (directory_.empty() || dependsOnOtherFiles) return inner_.describe(path);
  FileStamp file = stampOf(path);
  if (!file.exists) return inner_.describe(path);  // "not found" is cheap to see
  const std::string entry = directory_ + "/" + entryName(path);
  if (auto text = project::readFile(entry)) {
    nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
    try {
      if (j.is_object() && j.value("format", 0) == kFormat && j.value("tool", "") == stamp_ &&
          j.value("path", "") == path && j.value("size", -1LL) == file.size && j.value("mtime", -1LL) == file.mtimeNs) {
        if (auto info = fromJson(j.at("info"))) {
          std::lock_guard<std::mutex> lock(mutex_);
          ++hits_;
          return info;
        }
      }
    } catch (const nlohmann::json::exception&) {
      // A damaged entry is a miss; it is rewritten below.
    }
  }
  std::shared_ptr<const ModelInfo> info = inner_.describe(path);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++misses_;
  }
  // Only an unchanged file is cached: a part re-exported while it was read must be read again.
  FileStamp after = stampOf(path);
  if (info && info->status != ModelInfo::Status::NotFound && after.size == file.size && after.mtimeNs == file.mtimeNs) {
    nlohmann::json j = {{"format", kFormat}, {"tool", stamp_}, {"path", path}, {"size", file.size},
                        {"mtime", file.mtimeNs}, {"info", toJson(*info)}};
    std::error_code ec;
    std::filesystem::create_directories(directory_, ec);
    std::string error;
    writeFileAtomically(entry, j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), error,
                        /*durable=*/false);  // best effort: a lost entry is only a miss
  }
  return info;
}

std::size_t CachedModelProvider::hits() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return hits_;
}

std::size_t CachedModelProvider::misses() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return misses_;
}

std::string defaultCacheDirectory() {
  if (const char* dir = std::getenv("MCL_CHECK_CACHE_DIR"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg && xdg[0] == '/') return std::string(xdg) + "/mcl-check";
  if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.cache/mcl-check";
  return {};
}

std::string currentToolStamp(const std::string& version) {
  FileStamp exe = stampOf("/proc/self/exe");
  return version + ":" + std::to_string(exe.size) + ":" + std::to_string(exe.mtimeNs);
}

}  // namespace mcl::checker

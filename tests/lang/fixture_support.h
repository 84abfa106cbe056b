// Test doubles for the front end: part metadata from JSON files instead of COLLADA, and source
// text from memory instead of the disk.
#pragma once
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mcl/lang/model_info.h"
#include "mcl/lang/source.h"
#include "memory_loader.h"

namespace mcl::test {

// Every tests/lang/fixtures/**/*.mcl except `_*.mcl` (only included), sorted.
inline std::vector<std::filesystem::path> fixtureRoots() {
  namespace fs = std::filesystem;
  std::vector<fs::path> roots;
  for (const auto& entry : fs::recursive_directory_iterator(fs::path(MCL_SOURCE_DIR) / "tests/lang/fixtures"))
    if (entry.is_regular_file() && entry.path().extension() == ".mcl" && entry.path().filename().string()[0] != '_')
      roots.push_back(entry.path());
  std::sort(roots.begin(), roots.end());
  return roots;
}

// Describes `dir/Part.dae` from `dir/Part.json`:
//   {"shapeKeys": ["k"], "anchors": [{"name": "a", "keysMovingRegion": ["k"], "empty": false}],
//    "unreadable": {"error": "why", "line": 3, "column": 5}}
// No JSON file: the part is not found.
class JsonModelProvider final : public ModelProvider {
 public:
  std::shared_ptr<const ModelInfo> describe(const std::string& path) override {
    std::lock_guard<std::mutex> lock(mutex_);
    auto cached = cache_.find(path);
    if (cached != cache_.end()) return cached->second;
    auto info = std::make_shared<ModelInfo>();
    info->path = path;
    std::string jsonPath = path;
    const auto dot = jsonPath.rfind('.');
    if (dot != std::string::npos && dot > jsonPath.rfind('/')) jsonPath.erase(dot);
    jsonPath += ".json";
    std::ifstream in(jsonPath);
    if (!in) {
      info->status = ModelInfo::Status::NotFound;
    } else {
      const nlohmann::json json = nlohmann::json::parse(in);
      if (json.contains("unreadable")) {
        info->status = ModelInfo::Status::Unreadable;
        info->error = json["unreadable"].value("error", "");
        info->errorLine = json["unreadable"].value("line", 0u);
        info->errorColumn = json["unreadable"].value("column", 0u);
      }
      for (const auto& key : json.value("shapeKeys", nlohmann::json::array())) info->shapeKeys.push_back(key);
      for (const auto& a : json.value("anchors", nlohmann::json::array())) {
        AnchorInfo anchor;
        anchor.name = a.value("name", "");
        anchor.fromColorSet = !a.value("empty", false);
        for (const auto& key : a.value("keysMovingRegion", nlohmann::json::array()))
          anchor.keysMovingRegion.push_back(key);
        info->anchors.push_back(std::move(anchor));
      }
    }
    cache_.emplace(path, info);
    ++describeCalls;
    return info;
  }
  std::size_t describeCalls = 0;

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const ModelInfo>> cache_;
};


}  // namespace mcl::test

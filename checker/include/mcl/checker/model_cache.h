// A metadata cache for model parts. The checks only need a part's ModelInfo (shape-key names,
// anchors, which keys move which anchor region: a few hundred bytes), but getting it means parsing
// the whole COLLADA file (often a megabyte of XML). mcl-check keeps each part's ModelInfo in a cache
// folder, keyed by the part's path, size and modification time and by the mcl-check build, so a
// later run (a pre-commit hook, the next CI step) reads that instead of the part.
#pragma once
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "mcl/lang/model_info.h"

namespace mcl::checker {

class CachedModelProvider final : public ModelProvider {
 public:
  // `inner` loads parts on a cache miss. `directory` is created when needed; `toolStamp`
  // identifies the loader that wrote an entry (entries of another build are ignored).
  CachedModelProvider(ModelProvider& inner, std::string directory, std::string toolStamp);
  std::shared_ptr<const ModelInfo> describe(const std::string& path) override;
  std::uint64_t bytesToRead(const std::string& path) override { return inner_.bytesToRead(path); }
  std::vector<std::string> candidates(const std::string& extensionless) const override {
    return inner_.candidates(extensionless);
  }
  std::string locate(const std::string& extensionless) override { return inner_.locate(extensionless); }

  std::size_t hits() const;
  std::size_t misses() const;

 private:
  ModelProvider& inner_;
  std::string directory_;
  std::string stamp_;
  mutable std::mutex mutex_;
  std::size_t hits_ = 0, misses_ = 0;
};

// $MCL_CHECK_CACHE_DIR, else $XDG_CACHE_HOME/mcl-check, else $HOME/.cache/mcl-check; empty when
// none can be determined.
std::string defaultCacheDirectory();

// Identifies this build of the running program: its version and its executable's size and time.
std::string currentToolStamp(const std::string& version);

}  // namespace mcl::checker

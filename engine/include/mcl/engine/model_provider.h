// The engine's implementation of mcl::ModelProvider (lang/include/mcl/lang/model_info.h): a
// thread-safe cache of parsed parts keyed by path, revalidated by file size and modification
// time, so the checker, the language server and the generator share one load per file.
#pragma once
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

#include "mcl/engine/collada.h"
#include "mcl/engine/part.h"
#include "mcl/lang/model_info.h"

namespace mcl::engine {

// A shape key moves an anchor's region when some white vertex moves farther than this at weight 1.
inline constexpr float kRegionMoveThreshold = 1e-6f;

// What the front end sees of a loaded part (shape keys, anchors at weights 0, counts, bounds).
ModelInfo describePart(const Part& part);

// What the front end sees of a part that could not be loaded: NotFound, Refused (MCL019) or
// Unreadable with the error's message, line and column.
ModelInfo describeLoadError(const std::string& path, const LoadError& error);

class PartCache : public ModelProvider {
 public:
  // What describe() reads: only a part's metadata (checking, editing), or the whole part at once
  // (a generator, which asks for every described part next; reading it twice would cost more).
  enum class Describe { MetadataOnly, WholePart };
  explicit PartCache(LoadLimits limits = {}, Describe describing = Describe::MetadataOnly)
      : limits_(limits), describing_(describing) {}

  // ModelProvider: never throws; NotFound or Unreadable (with the error's line) on failure.
  // Reads only the part's metadata (describeColladaFile) unless the part is already loaded or
  // the cache was made with Describe::WholePart. Any format part_file.h reads.
  std::shared_ptr<const ModelInfo> describe(const std::string& path) override;
  // The file's size, or 0 when describe() would answer from the cache.
  std::uint64_t bytesToRead(const std::string& path) override;
  // An extensionless model path names the first of .glb, .gltf and .dae that exists (part_file.h).
  std::vector<std::string> candidates(const std::string& extensionless) const override;
  std::string locate(const std::string& extensionless) override;

  // The full part for the generator; nullptr with `error` filled (when given) on failure. Loads
  // the file again when only its metadata was read so far.
  std::shared_ptr<const Part> part(const std::string& path, LoadError* error = nullptr);

  // Forgets `path` (the language server calls this when the file changes on disk); the next
  // request reloads it. Files are also reloaded by themselves when their size or mtime changes.
  void invalidate(const std::string& path);
  void clear();

  // How many times a file was actually parsed, for its metadata or whole (for tests and statistics).
  std::size_t loadCount() const;

 private:
  struct Entry {
    std::int64_t mtime = 0;
    std::uintmax_t size = 0;
    bool exists = false;
    std::shared_ptr<const Part> part;      // null when only the metadata was read, or on failure
    std::shared_ptr<const ModelInfo> info;  // always set
    LoadError error;
  };
  std::shared_ptr<const Entry> entry(const std::string& path, bool wantPart);

  LoadLimits limits_;
  Describe describing_;
  mutable std::mutex mutex_;
  std::unordered_map<std::string, std::shared_ptr<const Entry>> entries_;
  std::size_t loads_ = 0;
};

using PartLibrary = PartCache;

}  // namespace mcl::engine

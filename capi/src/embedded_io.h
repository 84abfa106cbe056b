// Where an embedded program's files come from: the embedder's loader callback (mcl.h,
// mcl_read_fn) first, the disk for what the callback leaves to it. Rule files reach the front end
// through RulesLoader (a SourceLoader), parts through EmbeddedParts (a ModelProvider that also
// gives the generator its parts).
#pragma once
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>

#include "mcl/engine/generator.h"
#include "mcl/engine/model_provider.h"
#include "mcl/lang/source.h"
#include "mcl/mcl.h"

// The sink a callback writes one file's bytes into (opaque in mcl.h).
struct mcl_file_contents {
  std::string bytes;
};

namespace mcl::capi {

// The embedder's callback. Calls are serialised: the front end describes parts on several
// threads, and mcl.h promises the callback is never entered twice at once for one load.
class CallbackFiles {
 public:
  enum class Answer { Bytes, NotFound, Disk };
  CallbackFiles(mcl_read_fn callback, void* userData) : read_(callback), userData_(userData) {}
  // Without a callback every file is the disk's.
  Answer read(mcl_file_kind kind, const std::string& path, std::string& bytes);

 private:
  mcl_read_fn read_;
  void* userData_;
  std::mutex mutex_;
};

// The root's text (given or read once up front), then the callback, then the disk.
class RulesLoader final : public SourceLoader {
 public:
  RulesLoader(std::string rootPath, std::string rootText, CallbackFiles& files)
      : rootPath_(std::move(rootPath)), rootText_(std::move(rootText)), files_(files) {}
  std::optional<std::string> read(const std::string& path) override;

 private:
  std::string rootPath_;
  std::string rootText_;
  CallbackFiles& files_;
  FileSystemLoader disk_;
};

// Reads the root rule file through the callback or from disk; nullopt when it cannot be read.
std::optional<std::string> readRoot(CallbackFiles& files, const std::string& path);

// Parts for the front end and the generator. A part the callback supplies is loaded from its
// bytes once and kept; every other one comes from a PartCache, so that what the disk gives is
// read exactly as the tools read it.
class EmbeddedParts final : public ModelProvider {
 public:
  explicit EmbeddedParts(CallbackFiles& files) : files_(files) {}

  std::shared_ptr<const ModelInfo> describe(const std::string& path) override;
  std::vector<std::string> candidates(const std::string& extensionless) const override;
  std::string locate(const std::string& extensionless) override;

  // The generator's part source (CompiledProgram::compile); valid while this object lives.
  engine::PartSource source();

 private:
  struct Entry {
    bool fromDisk = false;
    std::shared_ptr<const engine::Part> part;  // set when the callback's bytes loaded
    std::shared_ptr<const ModelInfo> info;
    engine::LoadError error;
  };
  std::shared_ptr<const Entry> entry(const std::string& path);

  CallbackFiles& files_;
  engine::PartCache disk_{engine::LoadLimits{}, engine::PartCache::Describe::WholePart};
  std::mutex mutex_;
  std::unordered_map<std::string, std::shared_ptr<const Entry>> entries_;
};

}  // namespace mcl::capi

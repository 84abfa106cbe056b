// The source loader of every tool: texts that replace a file's disk contents (an editor's unsaved
// buffers, a fix round's edited texts) first, then the disk.
#pragma once
#include <functional>
#include <optional>
#include <string>

#include "mcl/lang/source.h"

namespace mcl::project {

class OverlayLoader final : public SourceLoader {
 public:
  // `overlay` returns the text that replaces the file at `path`, or null for the disk's. It must
  // be safe to call from the threads that share this loader.
  using Lookup = std::function<const std::string*(const std::string& path)>;
  explicit OverlayLoader(Lookup overlay = {}) : overlay_(std::move(overlay)) {}

  std::optional<std::string> read(const std::string& path) override;

 private:
  Lookup overlay_;
  FileSystemLoader disk_;
};

}  // namespace mcl::project

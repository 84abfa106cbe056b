// A SourceLoader over in-memory files by absolute path, as an editor hands over unsaved buffers;
// for tests that build their inputs in code (and edit them between analyses).
#pragma once
#include <map>
#include <optional>
#include <string>

#include "mcl/lang/source.h"

namespace mcl::test {

class MemoryLoader final : public SourceLoader {
 public:
  MemoryLoader() = default;
  explicit MemoryLoader(std::map<std::string, std::string> initial) : files(std::move(initial)) {}
  std::optional<std::string> read(const std::string& path) override {
    auto found = files.find(path);
    if (found == files.end()) return std::nullopt;
    return found->second;
  }

  std::map<std::string, std::string> files;
};

}  // namespace mcl::test

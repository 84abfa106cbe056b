// A SourceLoader over a fixed set of in-memory files, for tests that build inputs in code.
#pragma once
#include <map>
#include <optional>
#include <string>

#include "mcl/lang/source.h"

namespace mcl::test {

class MemoryLoader final : public SourceLoader {
 public:
  explicit MemoryLoader(std::map<std::string, std::string> files) : files_(std::move(files)) {}
  std::optional<std::string> read(const std::string& path) override {
    auto found = files_.find(path);
    if (found == files_.end()) return std::nullopt;
    return found->second;
  }

 private:
  std::map<std::string, std::string> files_;
};

}  // namespace mcl::test

// What the front end needs to know about a model part file, without knowing COLLADA or glTF.
// engine/ implements ModelProvider with its part loader; tests can supply a fake.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mcl {

struct AnchorInfo {
  std::string name;
  bool fromColorSet = true;               // false: a named empty node (static)
  std::array<float, 3> position{};        // Y-up metres, shape keys at 0
  // Shape keys that move at least one vertex of this anchor's region (its white vertices).
  // A part snapped here touches that region: it needs keys of the same names (MCL106).
  std::vector<std::string> keysMovingRegion;
};

struct ModelInfo {
  // Refused: the part names another file (a glTF buffer) that it may not read (MCL019).
  enum class Status { Ok, NotFound, Unreadable, Refused };
  Status status = Status::Ok;
  // For Unreadable: why, and where in the part file (1-based line, 0 when unknown).
  std::string error;
  std::uint32_t errorLine = 0;
  std::uint32_t errorColumn = 0;

  std::string path;  // the file that was read
  std::vector<std::string> shapeKeys;
  std::vector<AnchorInfo> anchors;  // colour-set anchors and empty-node anchors
  std::size_t vertexCount = 0;    // COLLADA positions the triangles use, as a modelling tool counts vertices
  std::size_t triangleCount = 0;
  std::array<float, 3> boundsMin{}, boundsMax{};

  const AnchorInfo* findAnchor(const std::string& anchorName) const {
    for (const auto& a : anchors)
      if (a.name == anchorName) return &a;
    return nullptr;
  }
  bool hasShapeKey(const std::string& key) const {
    for (const auto& k : shapeKeys)
      if (k == key) return true;
    return false;
  }
};

class ModelProvider {
 public:
  virtual ~ModelProvider() = default;
  // Describes the part at `path` (absolute, normalised, as locate() chose it when the rule file
  // left the extension off). Must not throw; a missing or broken file is reported through Status.
  // Implementations cache, and must be safe to call from several threads.
  virtual std::shared_ptr<const ModelInfo> describe(const std::string& path) = 0;

  // About how many bytes describe(path) would read now: 0 when it answers from memory,
  // kUnknownBytes when the provider cannot tell. The analysis reads parts on several threads only
  // when there is enough to read (see AnalysisOptions::modelThreads).
  static constexpr std::uint64_t kUnknownBytes = UINT64_MAX;
  virtual std::uint64_t bytesToRead(const std::string& path) { return (void)path, kUnknownBytes; }

  // The files a model path without an extension may name, in the order they are tried.
  virtual std::vector<std::string> candidates(const std::string& extensionless) const {
    return {extensionless + ".dae"};
  }
  // The first candidate that exists, else the first candidate.
  virtual std::string locate(const std::string& extensionless) { return candidates(extensionless).front(); }
};

}  // namespace mcl

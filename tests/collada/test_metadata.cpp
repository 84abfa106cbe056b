// The loader's metadata path (describeColladaFile, what mcl-check and the language server read)
// against the full loader: the same ModelInfo to the last bit for every file that loads, the same
// error at the same line and column for every file that does not.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "collada_test_support.h"
#include "mcl/engine/model_provider.h"

namespace fs = std::filesystem;
using namespace collada_test;
using mcl::ModelInfo;

namespace {

void requireSameInfo(const ModelInfo& full, const ModelInfo& metadata) {
  CHECK(metadata.status == full.status);
  CHECK(metadata.path == full.path);
  CHECK(metadata.shapeKeys == full.shapeKeys);
  CHECK(metadata.vertexCount == full.vertexCount);
  CHECK(metadata.triangleCount == full.triangleCount);
  CHECK(metadata.boundsMin == full.boundsMin);
  CHECK(metadata.boundsMax == full.boundsMax);
  REQUIRE(metadata.anchors.size() == full.anchors.size());
  for (std::size_t a = 0; a < full.anchors.size(); ++a) {
    INFO("anchor " << full.anchors[a].name);
    CHECK(metadata.anchors[a].name == full.anchors[a].name);
    CHECK(metadata.anchors[a].fromColorSet == full.anchors[a].fromColorSet);
    CHECK(metadata.anchors[a].position == full.anchors[a].position);
    CHECK(metadata.anchors[a].keysMovingRegion == full.anchors[a].keysMovingRegion);
  }
}

// Returns whether the file loaded.
bool requireAgreement(const std::string& path) {
  INFO(path);
  mcl::engine::LoadError fullError, metadataError;
  const auto part = mcl::engine::loadColladaFile(path, fullError);
  const auto info = mcl::engine::describeColladaFile(path, metadataError);
  REQUIRE(bool(part) == bool(info));
  if (!part) {
    CHECK(metadataError.message == fullError.message);
    CHECK(metadataError.line == fullError.line);
    CHECK(metadataError.column == fullError.column);
    CHECK(metadataError.notFound == fullError.notFound);
    return false;
  }
  requireSameInfo(mcl::engine::describePart(*part), *info);
  return true;
}

std::vector<std::string> colladaFilesUnder(const std::string& folder) {
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    std::string extension = entry.path().extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (entry.is_regular_file() && (extension == ".dae" || extension == ".zae")) files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("the metadata path describes every example part as the full loader does", "[collada][metadata]") {
  const auto parts = colladaFilesUnder(std::string(MCL_SOURCE_DIR) + "/examples/parts");
  REQUIRE(parts.size() >= 30);
  for (const auto& path : parts) CHECK(requireAgreement(path));
  for (const auto& path : colladaFilesUnder(std::string(MCL_SOURCE_DIR) + "/tests/collada/fixtures")) requireAgreement(path);
}

TEST_CASE("the metadata path agrees with the full loader on every corpus file, loaded or refused", "[collada][metadata]") {
  if (!corpusAvailable()) {
    WARN("shared corpus not found at " MCL_SHARED_CORPUS "; comparison skipped");
    return;
  }
  std::size_t loaded = 0, refused = 0;
  for (const auto& path : colladaFilesUnder(MCL_SHARED_CORPUS)) (requireAgreement(path) ? loaded : refused)++;
  // Both outcomes are compared: the corpus holds files of both kinds.
  CHECK(loaded > 0);
  CHECK(refused > 0);
}

TEST_CASE("the metadata path reports a missing file and a broken array like the full loader", "[collada][metadata]") {
  mcl::engine::LoadError missing;
  CHECK_FALSE(mcl::engine::describeColladaFile(fixture("no_such_part.dae"), missing));
  CHECK(missing.notFound);
  requireAgreement(fixture("no_such_part.dae"));
  const fs::path broken = fs::temp_directory_path() / "mcl_metadata_broken_target.dae";
  // A bad number in the last morph target's positions: the error names the token and its line.
  std::ifstream in(fixture("blender_morph.dae"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto lastArray = text.rfind("<float_array");
  REQUIRE(lastArray != std::string::npos);
  text.insert(text.find('>', lastArray) + 1, "12x ");
  std::ofstream(broken) << text;
  mcl::engine::LoadError error;
  CHECK_FALSE(mcl::engine::describeColladaFile(broken.string(), error));
  CHECK(error.message.find("'12x'") != std::string::npos);
  CHECK(error.line > 0);
  requireAgreement(broken.string());
}

TEST_CASE("describe reads only the metadata; part loads the whole file once", "[collada][metadata][cache]") {
  mcl::engine::PartCache cache;
  const std::string path = fixture("blender_morph.dae");
  const auto info = cache.describe(path);
  REQUIRE(info->status == ModelInfo::Status::Ok);
  CHECK(cache.describe(path) == info);
  CHECK(cache.loadCount() == 1);
  const auto part = cache.part(path);
  REQUIRE(part);
  CHECK(cache.loadCount() == 2);
  CHECK(cache.part(path) == part);
  CHECK(cache.loadCount() == 2);
  requireSameInfo(*info, *cache.describe(path));
}

TEST_CASE("a cache says how much a description would read: the file until it is described", "[collada][metadata][cache]") {
  mcl::engine::PartCache cache;
  const std::string path = fixture("blender_morph.dae");
  const auto size = std::filesystem::file_size(path);
  CHECK(cache.bytesToRead(path) == size);
  cache.describe(path);
  CHECK(cache.bytesToRead(path) == 0);
  CHECK(cache.bytesToRead(fixture("no_such_part.dae")) == 0);  // "not found" reads nothing
  mcl::engine::PartCache whole(mcl::engine::LoadLimits{}, mcl::engine::PartCache::Describe::WholePart);
  whole.describe(path);
  CHECK(whole.bytesToRead(path) == 0);
}

TEST_CASE("a cache for a generator reads each part once, whole", "[collada][metadata][cache]") {
  mcl::engine::PartCache cache(mcl::engine::LoadLimits{}, mcl::engine::PartCache::Describe::WholePart);
  const std::string path = fixture("blender_morph.dae");
  const auto info = cache.describe(path);
  REQUIRE(info->status == ModelInfo::Status::Ok);
  CHECK(cache.loadCount() == 1);
  REQUIRE(cache.part(path));
  CHECK(cache.loadCount() == 1);  // the part was read with its description
  mcl::engine::PartCache metadataOnly;
  requireSameInfo(*info, *metadataOnly.describe(path));
}

// PartCache: the engine's mcl::ModelProvider. Caches by path, reloads on change, reports load
// errors with their location, and serves many threads at once.
#include <atomic>
#include <filesystem>
#include <fstream>
#include <thread>

#include <catch2/catch.hpp>

#include "collada_test_support.h"
#include "mcl/engine/model_provider.h"

namespace fs = std::filesystem;
using namespace collada_test;
using mcl::ModelInfo;

namespace {

std::string copyToTemp(const std::string& source, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "mcl_part_cache_test";
  fs::create_directories(dir);
  const fs::path target = dir / name;
  fs::copy_file(source, target, fs::copy_options::overwrite_existing);
  return target.string();
}

}  // namespace

TEST_CASE("describe reports shape keys, anchors, the keys that move them, counts and bounds", "[collada][cache]") {
  mcl::engine::PartCache cache;
  const auto info = cache.describe(fixture("blender_morph.dae"));
  REQUIRE(info->status == ModelInfo::Status::Ok);
  CHECK(info->shapeKeys == std::vector<std::string>{"Long", "Tall"});
  CHECK(info->hasShapeKey("Tall"));
  const auto* wheel = info->findAnchor("wheel_front");
  REQUIRE(wheel);
  CHECK(wheel->fromColorSet);
  CHECK(wheel->position[2] == Approx(2.0f));
  CHECK(wheel->keysMovingRegion == std::vector<std::string>{"Long"});  // "Tall" moves only the apex
  const auto* exhaust = info->findAnchor("exhaust");
  REQUIRE(exhaust);
  CHECK_FALSE(exhaust->fromColorSet);
  CHECK(exhaust->keysMovingRegion.empty());
  CHECK(info->triangleCount == 6);
  CHECK(info->vertexCount > 0);
  CHECK(info->boundsMin[2] == Approx(-2.0f));
  CHECK(info->boundsMax[1] == Approx(1.0f));
}

TEST_CASE("missing and broken files give NotFound and Unreadable with a line", "[collada][cache]") {
  mcl::engine::PartCache cache;
  CHECK(cache.describe(fixture("no_such_part.dae"))->status == ModelInfo::Status::NotFound);
  const std::string broken = fs::temp_directory_path() / "mcl_part_cache_broken.dae";
  std::ofstream(broken) << "<?xml version=\"1.0\"?>\n<COLLADA>\n<library_geometries>\n</COLLADA>\n";
  const auto info = cache.describe(broken);
  CHECK(info->status == ModelInfo::Status::Unreadable);
  CHECK(info->error.find("malformed XML") != std::string::npos);
  CHECK(info->errorLine > 0);
  mcl::engine::LoadError error;
  CHECK_FALSE(cache.part(broken, &error));
  CHECK(error.message == info->error);
}

TEST_CASE("parts are cached, reloaded when the file changes, and on invalidate", "[collada][cache]") {
  mcl::engine::PartCache cache;
  const std::string path = copyToTemp(fixture("blender_morph.dae"), "cached.dae");
  const auto first = cache.part(path);
  REQUIRE(first);
  CHECK(cache.part(path) == first);
  CHECK(cache.describe(path) == cache.describe(path));
  CHECK(cache.loadCount() == 1);
  // A different size: reloaded without being told.
  fs::copy_file(fixture("relative_morph.dae"), path, fs::copy_options::overwrite_existing);
  const auto second = cache.part(path);
  REQUIRE(second);
  CHECK(second != first);
  CHECK(second->shapeKeys.size() == 1);
  CHECK(cache.loadCount() == 2);
  cache.invalidate(path);
  CHECK(cache.part(path) != second);
  CHECK(cache.loadCount() == 3);
  // A removed file is noticed too.
  fs::remove(path);
  CHECK(cache.describe(path)->status == ModelInfo::Status::NotFound);
}

TEST_CASE("the cache serves many threads at once", "[collada][cache]") {
  mcl::engine::PartCache cache;
  const std::vector<std::string> paths = {fixture("blender_morph.dae"), fixture("primitives.dae"),
                                          fixture("transforms.dae"), fixture("relative_morph.dae")};
  std::vector<std::thread> threads;
  std::atomic<int> failures{0};
  for (int t = 0; t < 8; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 50; ++i) {
        const auto& path = paths[std::size_t(t + i) % paths.size()];
        if (cache.describe(path)->status != ModelInfo::Status::Ok || !cache.part(path)) ++failures;
        if (i % 17 == 0) cache.invalidate(path);
      }
    });
  for (auto& thread : threads) thread.join();
  CHECK(failures == 0);
}

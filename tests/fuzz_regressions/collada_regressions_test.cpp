// Regressions of the COLLADA loader found while hardening it.
#include <catch2/catch.hpp>

#include <sys/resource.h>

#include <string>

#include "mcl/engine/collada.h"

using namespace mcl;

namespace {

long peakKilobytes() {
  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

// One base mesh of `positions` positions and a <morph> with `targets` targets that all name the
// same target geometry: each target costs one delta per base position.
std::string morphBomb(std::size_t positions, std::size_t targets) {
  std::string floats, ids, weights, indices;
  for (std::size_t i = 0; i < positions; ++i) floats += std::to_string(i % 97) + " 0 " + std::to_string(i % 89) + " ";
  for (std::size_t i = 0; i + 2 < positions; i += 3)
    indices += std::to_string(i) + " " + std::to_string(i + 1) + " " + std::to_string(i + 2) + " ";
  for (std::size_t i = 0; i < targets; ++i) {
    ids += "t ";
    weights += "0 ";
  }
  auto geometry = [&](const std::string& id) {
    return "<geometry id=\"" + id + "\" name=\"" + id + "\"><mesh><source id=\"" + id + "-p\"><float_array id=\"" + id +
           "-a\" count=\"" + std::to_string(positions * 3) + "\">" + floats +
           "</float_array><technique_common><accessor source=\"#" + id + "-a\" count=\"" + std::to_string(positions) +
           "\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/><param name=\"Z\" "
           "type=\"float\"/></accessor></technique_common></source><vertices id=\"" +
           id + "-v\"><input semantic=\"POSITION\" source=\"#" + id + "-p\"/></vertices><triangles count=\"" +
           std::to_string(positions / 3) + "\"><input semantic=\"VERTEX\" source=\"#" + id +
           "-v\" offset=\"0\"/><p>" + indices + "</p></triangles></mesh></geometry>";
  };
  const std::string n = std::to_string(targets);
  return "<?xml version=\"1.0\"?><COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">"
         "<library_geometries>" + geometry("base") + geometry("t") +
         "</library_geometries><library_controllers><controller id=\"c\"><morph source=\"#base\" method=\"NORMALIZED\">"
         "<source id=\"ids\"><IDREF_array id=\"ids-a\" count=\"" + n + "\">" + ids +
         "</IDREF_array><technique_common><accessor source=\"#ids-a\" count=\"" + n +
         "\" stride=\"1\"><param name=\"MORPH_TARGET\" type=\"IDREF\"/></accessor></technique_common></source>"
         "<source id=\"w\"><float_array id=\"w-a\" count=\"" + n + "\">" + weights +
         "</float_array><technique_common><accessor source=\"#w-a\" count=\"" + n +
         "\" stride=\"1\"><param name=\"MORPH_WEIGHT\" type=\"float\"/></accessor></technique_common></source>"
         "<targets><input semantic=\"MORPH_TARGET\" source=\"#ids\"/><input semantic=\"MORPH_WEIGHT\" source=\"#w\"/>"
         "</targets></morph></controller></library_controllers><library_visual_scenes><visual_scene id=\"s\"><node "
         "id=\"n\"><instance_controller url=\"#c\"/></node></visual_scene></library_visual_scenes><scene>"
         "<instance_visual_scene url=\"#s\"/></scene></COLLADA>";
}

}  // namespace

TEST_CASE("COLLADA: a small morph document loads", "[collada][regression]") {
  engine::LoadError error;
  auto part = engine::loadColladaText(morphBomb(30, 3), "morph.dae", error);
  INFO(error.format());
  REQUIRE(part);
  CHECK(part->shapeKeys.size() >= 1);
}

// Each morph target stores a delta per base position, so targets × positions is what a file
// makes the loader allocate (about 24 bytes per value): 1 500 targets naming one 12 000-position
// geometry are a file of 0.3 MB that would peak at about 410 MiB. The default limit (2 M values)
// refuses it before the deltas are allocated.
TEST_CASE("COLLADA: morph data over the default shape-key limit is refused before it is allocated",
          "[collada][regression][limits]") {
  const std::string doc = morphBomb(12000, 1500);
  REQUIRE(doc.size() < 400 * 1024);
  const long before = peakKilobytes();
  engine::LoadError error;
  auto part = engine::loadColladaText(doc, "bomb.dae", error);
  const long grownKilobytes = peakKilobytes() - before;
  INFO("document " << doc.size() / 1024 << " KiB, peak memory grew by " << grownKilobytes / 1024 << " MiB");
  REQUIRE_FALSE(part);
  CHECK_THAT(error.message, Catch::Contains(std::to_string(engine::LoadLimits{}.maxShapeKeyValues)));
  CHECK(grownKilobytes < 64 * 1024);
}

// The same shape just under the default limit still loads: the limit refuses only what no real
// part needs (the largest part of the examples and the shared corpus has 8 060 values).
TEST_CASE("COLLADA: morph data just under the default shape-key limit loads", "[collada][regression][limits]") {
  const std::size_t positions = 12000;
  const std::size_t targets = engine::LoadLimits{}.maxShapeKeyValues / positions;
  engine::LoadError error;
  auto part = engine::loadColladaText(morphBomb(positions, targets), "big-morph.dae", error);
  INFO(error.format());
  REQUIRE(part);
  CHECK_FALSE(part->shapeKeys.empty());
}

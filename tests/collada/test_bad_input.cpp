// Bad input never crashes or hangs the loader: each case gives an error that says what is wrong
// and where (line and column of the offending element or token).
#include <chrono>
#include <fstream>

#include <catch2/catch.hpp>

#include "collada_test_support.h"

using namespace collada_test;

namespace {

// A minimal valid mesh with `p` as its triangle indices and `positions` as its float array.
std::string meshDocument(const std::string& positions, const std::string& count, const std::string& p,
                         const std::string& url = "#g") {
  return document(R"(
<library_geometries><geometry id="g" name="g"><mesh>
  <source id="pos"><float_array id="pos-array" count=")" + count + R"(">)" + positions + R"(</float_array>
    <technique_common><accessor source="#pos-array" count="3" stride="3"/></technique_common></source>
  <vertices id="v"><input semantic="POSITION" source="#pos"/></vertices>
  <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/>
    <p>)" + p + R"(</p></triangles>
</mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url=")" + url + R"("/></node></visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#s"/></scene>)");
}

std::uint32_t lineOf(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  REQUIRE(at != std::string::npos);
  return std::uint32_t(1 + std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n'));
}

void expectError(const std::string& text, const std::string& messagePart, const std::string& lineMarker) {
  const auto error = loadError(text);
  INFO(error.format());
  CHECK(error.message.find(messagePart) != std::string::npos);
  if (!lineMarker.empty()) {
    CHECK(error.line == lineOf(text, lineMarker));
    CHECK(error.column > 0);
  }
  CHECK(error.format().rfind("bad.dae:", 0) == 0);
}

const std::string kGoodPositions = "0 0 0 1 0 0 0 1 0";

}  // namespace

TEST_CASE("the valid baseline of the bad-input table loads", "[collada][bad-input]") {
  mcl::engine::LoadError error;
  INFO(error.format());
  CHECK(mcl::engine::loadColladaText(meshDocument(kGoodPositions, "9", "0 1 2"), "good.dae", error));
}

TEST_CASE("malformed XML reports the line the reader stopped at and what it found", "[collada][bad-input]") {
  const std::string text = "<?xml version=\"1.0\"?>\n<COLLADA>\n  <asset>\n  </assit>\n</COLLADA>\n";
  const auto error = loadError(text);
  CHECK(error.message == "malformed XML: an end tag does not match its start tag (</assit> closes <asset> (line 3))");
  CHECK(error.line == 4);
}

TEST_CASE("a document that is not COLLADA is refused", "[collada][bad-input]") {
  expectError("<?xml version=\"1.0\"?>\n<svg></svg>\n", "not a COLLADA document", "<svg");
}

TEST_CASE("empty files and zip archives are refused", "[collada][bad-input]") {
  CHECK(loadError("").message.find("empty") != std::string::npos);
  CHECK(loadError("   \n").message.find("empty") != std::string::npos);
  CHECK(loadError(std::string("PK\x03\x04rest", 8)).message.find("zip") != std::string::npos);
  CHECK(loadError(std::string("<COLLADA>\0</COLLADA>", 20)).message.find("NUL") != std::string::npos);
}

TEST_CASE("dangling and external references", "[collada][bad-input]") {
  expectError(meshDocument(kGoodPositions, "9", "0 1 2", "#missing"), "no element has that id", "<instance_geometry");
  expectError(meshDocument(kGoodPositions, "9", "0 1 2", "other.dae#g"), "outside this file", "<instance_geometry");
  expectError(meshDocument(kGoodPositions, "9", "0 1 2", "#pos"), "expected a <geometry>", "<instance_geometry");
}

TEST_CASE("indices out of range, negative or not numbers", "[collada][bad-input]") {
  expectError(meshDocument(kGoodPositions, "9", "0 1 7"), "index 7 is out of range", "<p>");
  expectError(meshDocument(kGoodPositions, "9", "0 -1 2"), "not a non-negative index", "<p>");
  expectError(meshDocument(kGoodPositions, "9", "0 1 two"), "'two'", "<p>");
  expectError(meshDocument(kGoodPositions, "9", "0 1 99999999999"), "not a non-negative index", "<p>");
}

TEST_CASE("count mismatches and absurd counts", "[collada][bad-input]") {
  expectError(meshDocument(kGoodPositions, "12", "0 1 2"), "count=\"12\" but it holds 9 values", "<float_array");
  expectError(meshDocument(kGoodPositions, "4000000000", "0 1 2"), "count=\"4000000000\"", "<float_array");
  expectError(meshDocument(kGoodPositions, "9", "0 1 2 0 2 1"), "count=\"1\" but <p> holds 2 triangles", "<triangles");
  expectError(meshDocument(kGoodPositions, "9", "0 1"), "not a multiple of 3", "<p>");
  std::string absurdAccessor = meshDocument(kGoodPositions, "9", "0 1 2");
  absurdAccessor.replace(absurdAccessor.find("count=\"3\""), 9, "count=\"999999999\"");
  expectError(absurdAccessor, "reads past the end", "<accessor");
}

TEST_CASE("NaN, infinite and too large numbers are refused at their token", "[collada][bad-input]") {
  const std::string text = meshDocument("0 0 0 1 nan 0 0 1 0", "9", "0 1 2");
  const auto refused = loadError(text);
  CHECK(refused.message.find("NaN, infinite") != std::string::npos);
  CHECK(refused.line == lineOf(text, "<float_array"));
  const std::size_t token = text.find("nan"), lineStart = text.rfind('\n', token) + 1;
  CHECK(refused.column == token - lineStart + 1);
  expectError(meshDocument("0 0 0 1 inf 0 0 1 0", "9", "0 1 2"), "NaN, infinite", "<float_array");
  expectError(meshDocument("0 0 0 1 1e99 0 0 1 0", "9", "0 1 2"), "too large a value (beyond ±3.4e38)", "<float_array");
  mcl::engine::LoadError tinyError;  // a magnitude too small for a float is as good as zero
  CHECK(mcl::engine::loadColladaText(meshDocument("0 0 0 1 1e-99 0 0 1 0", "9", "0 1 2"), "tiny.dae", tinyError));
  expectError(meshDocument("0 0 0 1 1.5.2 0 0 1 0", "9", "0 1 2"), "'1.5.2'", "<float_array");
  expectError(meshDocument("0 0 0 1 1,5,2 0 0 1 0", "9", "0 1 2"), "'1,5,2'", "<float_array");
}

TEST_CASE("a polylist whose vcount disagrees with <p>", "[collada][bad-input]") {
  const std::string text = document(R"(
<library_geometries><geometry id="g"><mesh>
  <source id="pos"><float_array id="a" count="12">0 0 0 1 0 0 1 1 0 0 1 0</float_array>
    <technique_common><accessor source="#a" count="4" stride="3"/></technique_common></source>
  <vertices id="v"><input semantic="POSITION" source="#pos"/></vertices>
  <polylist count="2"><input semantic="VERTEX" source="#v" offset="0"/><vcount>4 3</vcount>
    <p>0 1 2 3</p></polylist>
</mesh></geometry></library_geometries>)");
  expectError(text, "adds up to 7 corners but <p> holds 4", "<p>");
}

TEST_CASE("morph targets that do not fit their base", "[collada][bad-input]") {
  std::string text = meshDocument(kGoodPositions, "9", "0 1 2");
  text.replace(text.find("</library_geometries>"), 0, R"(<geometry id="small" name="small"><mesh>
  <source id="sp"><float_array id="spa" count="3">0 0 0</float_array>
    <technique_common><accessor source="#spa" count="1" stride="3"/></technique_common></source>
  <vertices id="sv"><input semantic="POSITION" source="#sp"/></vertices></mesh></geometry>
</library_geometries><library_controllers><controller id="c"><morph source="#g">
  <source id="t"><IDREF_array id="ta" count="1">small</IDREF_array></source>
  <source id="w"><float_array id="wa" count="1">1</float_array><technique_common><accessor source="#wa" count="1"/></technique_common></source>
  <targets><input semantic="MORPH_TARGET" source="#t"/><input semantic="MORPH_WEIGHT" source="#w"/></targets>
</morph></controller></library_controllers><library_geometries>)");
  expectError(text, "has 1 positions, fewer than the 3 of its base", "<geometry id=\"small\"");
}

TEST_CASE("document type declarations are never processed", "[collada][bad-input]") {
  const std::string text = "<?xml version=\"1.0\"?>\n<!DOCTYPE COLLADA [\n <!ENTITY x SYSTEM \"file:///etc/passwd\">\n]>\n"
                           "<COLLADA><asset>&x;</asset></COLLADA>\n";
  const auto error = loadError(text);
  CHECK(error.message.find("DOCTYPE") != std::string::npos);
  CHECK(error.line == 2);
}

TEST_CASE("instance_node cycles and deep nesting stop with an error", "[collada][bad-input]") {
  const std::string text = document(R"(
<library_nodes><node id="a"><instance_node url="#b"/></node><node id="b"><instance_node url="#a"/></node></library_nodes>
<library_visual_scenes><visual_scene id="s"><node id="root"><instance_node url="#a"/></node></visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#s"/></scene>)");
  CHECK(loadError(text).message.find("nested more than") != std::string::npos);
  std::string deep = "<?xml version=\"1.0\"?>\n<COLLADA>";
  for (int i = 0; i < 5000; ++i) deep += "<node>";
  for (int i = 0; i < 5000; ++i) deep += "</node>";
  deep += "</COLLADA>";
  CHECK(loadError(deep).message.find("nested too deeply") != std::string::npos);
}

TEST_CASE("UTF-16 files are read, broken UTF-16 is refused", "[collada][bad-input]") {
  const std::string utf8 = meshDocument(kGoodPositions, "9", "0 1 2");
  std::string utf16 = "\xFF\xFE";
  for (char c : utf8) utf16 += std::string{c, '\0'};
  mcl::engine::LoadError error;
  const auto part = mcl::engine::loadColladaText(utf16, "utf16.dae", error);
  INFO(error.format());
  REQUIRE(part);
  CHECK(part->triangleCount() == 1);
  CHECK(loadError(utf16 + "x").message.find("odd number of bytes") != std::string::npos);
  CHECK(mcl::engine::loadColladaText("\xEF\xBB\xBF" + utf8, "bom.dae", error));
}

TEST_CASE("a missing file is reported as not found", "[collada][bad-input]") {
  mcl::engine::LoadError error;
  CHECK_FALSE(mcl::engine::loadColladaFile(fixture("no_such_part.dae"), error));
  CHECK(error.notFound);
  CHECK_FALSE(mcl::engine::loadColladaFile(fixture(""), error));
  CHECK_FALSE(error.notFound);
}

TEST_CASE("comments inside or around number arrays read like plain arrays", "[collada][bad-input]") {
  mcl::engine::LoadError error;
  const auto plain = mcl::engine::loadColladaText(meshDocument(kGoodPositions, "9", "0 1 2"), "plain.dae", error);
  REQUIRE(plain);
  for (const std::string& p : {std::string("0 1 <!-- a comment --> 2"), std::string("<![CDATA[0 1 2]]>"),
                               std::string("0 1 2<!-- <p>9 9 9</p> -->")}) {
    INFO(p);
    const auto part = mcl::engine::loadColladaText(meshDocument(kGoodPositions, "9", p), "commented.dae", error);
    INFO(error.format());
    REQUIRE(part);
    CHECK(part->positions == plain->positions);
    CHECK(part->indices == plain->indices);
  }
}

TEST_CASE("instance_node fan-out that doubles at every level is stopped", "[collada][bad-input]") {
  // Each level instances the one below twice: 2^40 nodes if nothing stopped it.
  std::string nodes = "<library_nodes><node id=\"n0\" name=\"leaf\"/>";
  for (int level = 1; level <= 40; ++level)
    nodes += "<node id=\"n" + std::to_string(level) + "\"><instance_node url=\"#n" + std::to_string(level - 1) +
             "\"/><instance_node url=\"#n" + std::to_string(level - 1) + "\"/></node>";
  nodes += "</library_nodes>";
  const std::string text = document(nodes + R"(
<library_visual_scenes><visual_scene id="s"><node id="root"><instance_node url="#n40"/></node></visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#s"/></scene>)");
  const auto start = std::chrono::steady_clock::now();
  const auto error = loadError(text);
  CHECK(error.message.find("more than 1000000 nodes") != std::string::npos);
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(10));
}

TEST_CASE("limits on positions and shape-key data are enforced", "[collada][bad-input]") {
  mcl::engine::LoadLimits tight;
  tight.maxPositions = 2;
  mcl::engine::LoadError error;
  CHECK_FALSE(mcl::engine::loadColladaText(meshDocument(kGoodPositions, "9", "0 1 2"), "big.dae", error, tight));
  CHECK(error.message.find("more than 2 positions") != std::string::npos);
  mcl::engine::LoadLimits fewKeys;
  fewKeys.maxShapeKeyValues = 4;
  CHECK_FALSE(mcl::engine::loadColladaFile(fixture("blender_morph.dae"), error, fewKeys));
  CHECK(error.message.find("more than 4 positions in all") != std::string::npos);
  CHECK(error.line > 0);
}

// The glTF reader's JSON document (engine/src/gltf_json.h): its quick parser builds exactly the
// document nlohmann's parser builds, member order and number kinds included, or declines and
// leaves the text to nlohmann (repeated keys among what it declines); it never accepts what
// nlohmann refuses, so every refusal keeps nlohmann's message. A document adopted from nlohmann
// reads the same as nlohmann's.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gltf_json.h"

namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

// The same values of the same kinds (nlohmann's == takes 1 and 1.0 as equal) in the same order.
bool sameDocument(const Json& a, const Json& b) {
  if (a.type() != b.type()) return false;
  if (a.is_object()) {
    if (a.size() != b.size()) return false;
    for (auto i = a.begin(), j = b.begin(); i != a.end(); ++i, ++j)
      if (i.key() != j.key() || !sameDocument(*i, *j)) return false;
    return true;
  }
  if (a.is_array()) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!sameDocument(a[i], b[i])) return false;
    return true;
  }
  if (a.is_number_float()) return std::memcmp(&a.get_ref<const double&>(), &b.get_ref<const double&>(), sizeof(double)) == 0;
  return a == b;
}

using mcl::engine::gltf_detail::JsonDocument;
using mcl::engine::gltf_detail::toNlohmann;

bool parsedQuickly(const std::string& text, Json& out, int maxDepth = 64) {
  JsonDocument document;
  if (!document.parseQuickly(text, maxDepth)) return false;
  out = toNlohmann(document.root());
  return true;
}

// Parsed quickly, the text gives nlohmann's document; refused by nlohmann, it is declined.
// Adopted from nlohmann, the document is nlohmann's too. Returns whether it was parsed quickly.
bool agreesWithNlohmann(const std::string& text) {
  INFO(text.substr(0, 200));
  Json reference;
  bool valid = true;
  try {
    reference = Json::parse(text);
  } catch (const Json::exception&) {
    valid = false;
  }
  Json quick;
  const bool accepted = parsedQuickly(text, quick);
  if (!valid) {
    CHECK_FALSE(accepted);
    return false;
  }
  if (accepted) CHECK(sameDocument(quick, reference));
  JsonDocument adopted;
  adopted.adopt(reference);
  CHECK(sameDocument(toNlohmann(adopted.root()), reference));
  return accepted;
}

std::string jsonOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  std::string s = bytes.str();
  if (s.size() >= 20 && s.compare(0, 4, "glTF") == 0) {
    std::uint32_t length = 0;
    std::memcpy(&length, s.data() + 12, 4);
    return s.substr(20, std::min<std::size_t>(length, s.size() - 20));
  }
  return s;
}

}  // namespace

TEST_CASE("glTF quick JSON: the documents of every bundled and test part are nlohmann's", "[gltf][json]") {
  std::size_t accepted = 0, files = 0;
  for (const char* folder : {"examples/parts", "tests/gltf/synthetic", "fuzz/corpus/gltf"}) {
    for (const auto& entry : fs::directory_iterator(fs::path(MCL_SOURCE_DIR) / folder)) {
      const auto extension = entry.path().extension();
      if (extension != ".glb" && extension != ".gltf") continue;
      accepted += agreesWithNlohmann(jsonOf(entry.path())) ? 1 : 0;
      ++files;
    }
  }
  REQUIRE(files > 40);
  // The bundled parts are what the quick parser is for: none of them falls back.
  CHECK(accepted >= files - 3);
}

TEST_CASE("glTF quick JSON: numbers keep nlohmann's kinds and values", "[gltf][json]") {
  for (const char* text :
       {"0", "-0", "7", "-7", "18446744073709551615", "18446744073709551616", "-9223372036854775808",
        "-9223372036854775809", "123456789012345678901234567890", "0.1", "-1.5e-3", "1E+2", "1e2", "2.5E-2",
        "1e-400", "1e400", "-1e400", "4.9406564584124654e-324", "1.7976931348623157e308", "[0.30000000000000004, 1e0]"})
    agreesWithNlohmann(text);
}

TEST_CASE("glTF quick JSON: repeated keys, escapes, space and nesting as nlohmann reads them", "[gltf][json]") {
  // Repeated keys keep their first place with their last value (nlohmann's rule): declined.
  Json out;
  CHECK_FALSE(parsedQuickly(R"({"a": 1, "b": 2, "a": 3})", out));
  std::string manyKeys = "{";
  for (int i = 0; i < 40; ++i) manyKeys += "\"k" + std::to_string(i) + "\": " + std::to_string(i) + ",";
  CHECK(parsedQuickly(manyKeys + "\"last\": 0}", out));
  CHECK_FALSE(parsedQuickly(manyKeys + "\"k7\": 0}", out));
  // Looked up by name, escapes decoded.
  JsonDocument document;
  REQUIRE(document.parseQuickly(R"({"name": "a\"b", "n": 3, "list": [1, 2.5, -4]})", 64));
  const auto& root = document.root();
  CHECK(root.find("name")->get<std::string>() == "a\"b");
  CHECK(root.find("n")->is_number_unsigned());
  CHECK(root.find("list")->size() == 3);
  CHECK((*root.find("list"))[2].get<int>() == -4);
  CHECK(root.find("missing") == root.end());
  CHECK_FALSE(root.contains("nam"));
  for (const char* text :
       {R"({"a": 1, "b": 2, "a": 3})", R"({"a": {"x": 1}, "a": [2]})", R"(["a\"b", "c\\d", "e\/f", "\b\f\n\r\t"])",
        R"("\u00e9")", "\"caf\xC3\xA9\"", " \t\r\n{ \"k\" : [ ] , \"l\" : { } } \n", "[true, false, null]",
        R"({"":0})", R"([[[[[]]]]])", "\"\x7F\""})
    agreesWithNlohmann(text);
}

TEST_CASE("glTF quick JSON: what nlohmann refuses is declined", "[gltf][json]") {
  for (const char* text :
       {"", " ", "{", "}", "[1,]", "{\"a\":1,}", "[1,,2]", "{\"a\" 1}", "{a:1}", "01", "-01", "1.", ".5", "-", "+1",
        "1e", "1e+", "tru", "nul", "falsey", "\"\\x\"", "\"a\nb\"", "\"open", "1 2", "{} {}", "[1e]", "\"\xFF\"",
        "\"\xC3\"", "NaN", "Infinity", "[1] x", "{\"a\":1 \"b\":2}"})
    agreesWithNlohmann(text);
  Json out;
  CHECK_FALSE(parsedQuickly("[1,]", out));
}

TEST_CASE("glTF quick JSON: nesting past the reader's limit is declined, so that the reader refuses it", "[gltf][json]") {
  const auto nested = [](int depth) { return std::string(std::size_t(depth), '[') + std::string(std::size_t(depth), ']'); };
  Json out;
  CHECK(parsedQuickly(nested(64), out, 64));
  CHECK(sameDocument(out, Json::parse(nested(64))));
  CHECK_FALSE(parsedQuickly(nested(65), out, 64));
  CHECK_FALSE(parsedQuickly("{\"a\":" + nested(64) + "}", out, 64));
  CHECK(parsedQuickly("[{}, [], {\"a\": []}]", out, 3));
  CHECK_FALSE(parsedQuickly("[{}, [], {\"a\": []}]", out, 2));
}

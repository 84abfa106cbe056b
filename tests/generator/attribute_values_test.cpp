// The text form of attribute values that mcl-gen --set, the Python module and the C API share.
#include <catch2/catch.hpp>

#include "mcl/engine/attribute_values.h"

using namespace mcl::engine;

TEST_CASE("attribute settings: name=value with numbers, true and false", "[attribute_values]") {
  AttributeValue value;
  std::string error;
  REQUIRE(parseAttributeSetting("seats=3", value, error));
  CHECK(value.name == "seats");
  CHECK(value.value == 3);
  REQUIRE(parseAttributeSetting("power=0.25", value, error));
  CHECK(value.value == 0.25);
  REQUIRE(parseAttributeSetting("length=4e0", value, error));
  CHECK(value.value == 4);
  REQUIRE(parseAttributeSetting("has_spoiler=true", value, error));
  CHECK((value.name == "has_spoiler" && value.value == 1));
  REQUIRE(parseAttributeSetting("has_spoiler=false", value, error));
  CHECK(value.value == 0);
  // '=' in the value is the value's problem, not a second setting.
  CHECK_FALSE(parseAttributeSetting("a=1=2", value, error));
  CHECK(error == "a: '1=2' is not a number, true or false");
}

TEST_CASE("attribute settings: what is refused and the message", "[attribute_values]") {
  AttributeValue value;
  std::string error;
  CHECK_FALSE(parseAttributeSetting("seats", value, error));
  CHECK(error == "expected name=value, got 'seats'");
  CHECK_FALSE(parseAttributeSetting("=3", value, error));
  CHECK(error == "expected name=value, got '=3'");
  CHECK_FALSE(parseAttributeSetting("seats=", value, error));
  CHECK(error == "seats: '' is not a number, true or false");
  CHECK_FALSE(parseAttributeSetting("seats=3x", value, error));
  CHECK(error == "seats: '3x' is not a number, true or false");
  CHECK_FALSE(parseAttributeSetting("flag=True", value, error));  // only the language's spelling
  double number = 0;
  CHECK_FALSE(parseAttributeValue("seats", "three", number, error));
  CHECK(error == "seats: 'three' is not a number, true or false");
  REQUIRE(parseAttributeValue("seats", "-2.5", number, error));
  CHECK(number == -2.5);
}

// Number arrays of COLLADA files: parseFloatList reads what exporters write exactly as a correct
// decimal conversion does (to double, then to float), including the eight-digit fast path.
#include <catch2/catch.hpp>

#include <charconv>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "collada_text.h"

namespace {

using mcl::engine::collada_detail::parseFloatList;

float reference(const std::string& token) {
  double value = 0;
  const char* begin = token.data() + (token[0] == '+' ? 1 : 0);
  std::from_chars(begin, token.data() + token.size(), value);
  return static_cast<float>(value);
}

}  // namespace

TEST_CASE("float arrays read every way exporters write numbers", "[collada][numbers]") {
  std::mt19937 random(5);
  auto digits = [&](int n, bool noLeadingZero) {
    std::string out;
    for (int i = 0; i < n; ++i) out += static_cast<char>('0' + (i == 0 && noLeadingZero ? 1 + random() % 9 : random() % 10));
    return out;
  };
  std::vector<std::string> tokens = {"0", "1", "-1", "+2.5", "0.5", "1.", ".5", "-0.000001", "0.7071068", "-0.70710677",
                                     "123456.78901234", "1e3", "1.5E-4", "0.000000012345678", "9.99999999", "0,25",
                                     "12345678.9", "0.12345678", "0.00000000", "3.40282e38", "1.17549e-38"};
  for (int i = 0; i < 20000; ++i) {
    std::string token = random() % 4 == 0 ? "-" : "";
    const int whole = static_cast<int>(random() % 4);
    token += whole ? digits(whole, random() % 2) : "0";
    const int fraction = static_cast<int>(random() % 13);
    if (fraction || random() % 2) token += "." + std::string(random() % 3 == 0 ? random() % 6 : 0, '0') + digits(fraction, false);
    if (random() % 5 == 0) token += "e" + std::string(random() % 2 ? "-" : "") + std::to_string(random() % 12);
    tokens.push_back(token);
  }
  std::string text;
  for (std::size_t i = 0; i < tokens.size(); ++i) text += tokens[i] + (i % 7 == 6 ? "\n" : (i % 3 ? " " : "  "));
  std::vector<float> values;
  std::size_t badOffset = 0;
  bool notFinite = false;
  REQUIRE(parseFloatList(text, values, badOffset, notFinite));
  REQUIRE(values.size() == tokens.size());
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    INFO(tokens[i]);
    std::string token = tokens[i];
    for (char& c : token)
      if (c == ',') c = '.';  // a locale's decimal comma reads as a point
    CHECK(values[i] == reference(token));
  }
}

TEST_CASE("magnitudes too small for a float read as zero, denormals as themselves", "[collada][numbers]") {
  std::vector<float> values;
  std::size_t badOffset = 0;
  bool notFinite = false;
  REQUIRE(parseFloatList("1e-50 -3.5e-60 1e-39 2 1e-400", values, badOffset, notFinite));
  REQUIRE(values.size() == 5);
  CHECK(values[4] == 0.0f);  // beyond a double too
  CHECK(values[0] == 0.0f);
  CHECK(values[1] == 0.0f);
  CHECK(std::signbit(values[1]));
  CHECK(values[2] == Approx(1e-39f).margin(1e-45));
  CHECK(values[3] == 2.0f);
}

TEST_CASE("float arrays point at the first token that is no number", "[collada][numbers]") {
  for (const std::string bad : {"0.12345678x", "1.5 2.25 0.1234567a 3", "0.123456789012 nan", "1 2 0.1234-5"}) {
    std::vector<float> values;
    std::size_t badOffset = 0;
    bool notFinite = false;
    INFO(bad);
    CHECK_FALSE(parseFloatList(bad, values, badOffset, notFinite));
    const std::size_t expected = bad.rfind(' ', bad.find_first_of("xan-", 1)) == std::string::npos
                                     ? 0
                                     : bad.rfind(' ', bad.find_first_of("xan-", 1)) + 1;
    CHECK(badOffset == expected);
  }
  std::vector<float> values;
  std::size_t badOffset = 0;
  bool notFinite = false;
  CHECK_FALSE(parseFloatList("1 1e39", values, badOffset, notFinite));  // beyond float: not read
  CHECK(badOffset == 2);
  CHECK(notFinite);  // reported as too large, not as "not a number"
  values.clear();
  CHECK_FALSE(parseFloatList("1 -2.5E+40 3", values, badOffset, notFinite));
  CHECK(badOffset == 2);
  CHECK(notFinite);
  // A negative exponent does not make a number small: 10^48 is still too large.
  CHECK_FALSE(parseFloatList("1 1000000000000000000000000000000000000000000000000000e-4", values, badOffset, notFinite));
  CHECK(badOffset == 2);
  CHECK(notFinite);
  values.clear();
  CHECK_FALSE(parseFloatList("0.25 0.12345678 inf", values, badOffset, notFinite));
  CHECK(badOffset == 16);
  CHECK(notFinite);
}

#include "collada_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

namespace mcl::engine::collada_detail {
namespace {

void appendUtf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out.push_back(char(cp));
  } else if (cp < 0x800) {
    out.push_back(char(0xC0 | (cp >> 6)));
    out.push_back(char(0x80 | (cp & 0x3F)));
  } else if (cp < 0x10000) {
    out.push_back(char(0xE0 | (cp >> 12)));
    out.push_back(char(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(char(0x80 | (cp & 0x3F)));
  } else {
    out.push_back(char(0xF0 | (cp >> 18)));
    out.push_back(char(0x80 | ((cp >> 12) & 0x3F)));
    out.push_back(char(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(char(0x80 | (cp & 0x3F)));
  }
}

std::string convertUtf16(std::string_view bytes, bool bigEndian, std::string& out) {
  if (bytes.size() % 2 != 0) return "the file looks like UTF-16 but has an odd number of bytes";
  out.clear();
  out.reserve(bytes.size() / 2);
  auto unit = [&](std::size_t i) {
    const auto hi = std::uint8_t(bytes[bigEndian ? i : i + 1]);
    const auto lo = std::uint8_t(bytes[bigEndian ? i + 1 : i]);
    return std::uint32_t(hi << 8 | lo);
  };
  for (std::size_t i = 0; i < bytes.size(); i += 2) {
    std::uint32_t cp = unit(i);
    if (cp >= 0xD800 && cp <= 0xDBFF) {
      if (i + 2 >= bytes.size()) return "the UTF-16 text ends inside a surrogate pair";
      const std::uint32_t low = unit(i + 2);
      if (low < 0xDC00 || low > 0xDFFF) return "the UTF-16 text has an unpaired surrogate";
      cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
      i += 2;
    } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
      return "the UTF-16 text has an unpaired surrogate";
    }
    if (cp == 0) return "the file contains a NUL character";
    appendUtf8(out, cp);
  }
  return {};
}

inline bool isSpace(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

}  // namespace

std::string normaliseEncoding(std::string_view bytes, std::string& out, std::string_view& text) {
  auto converted = [&](std::string problem) {
    text = out;
    return problem;
  };
  if (bytes.size() >= 4 && bytes.substr(0, 4) == std::string_view("PK\x03\x04", 4))
    return "this is a zip archive (.zae); unpack it and name the .dae inside";
  if (bytes.size() >= 2 && std::uint8_t(bytes[0]) == 0xFF && std::uint8_t(bytes[1]) == 0xFE)
    return converted(convertUtf16(bytes.substr(2), false, out));
  if (bytes.size() >= 2 && std::uint8_t(bytes[0]) == 0xFE && std::uint8_t(bytes[1]) == 0xFF)
    return converted(convertUtf16(bytes.substr(2), true, out));
  // UTF-16 without a mark still starts with '<' next to a zero byte.
  if (bytes.size() >= 2 && bytes[0] == '<' && bytes[1] == '\0') return converted(convertUtf16(bytes, false, out));
  if (bytes.size() >= 2 && bytes[0] == '\0' && bytes[1] == '<') return converted(convertUtf16(bytes, true, out));
  if (bytes.size() >= 3 && bytes.substr(0, 3) == "\xEF\xBB\xBF") bytes.remove_prefix(3);
  if (bytes.find('\0') != std::string_view::npos) return "the file contains a NUL byte; it is not XML text";
  text = bytes;  // already UTF-8: no copy
  return {};
}

namespace {

// Exactly representable powers of ten: one multiplication or division by them rounds correctly.
constexpr double kPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                   1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr std::uint64_t kPowersOfTenInteger[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};

// The common case of a mesh array, "-12.345e-3": digits with an optional fraction ('.' or a
// locale's ',') and exponent, up to 19 significant digits. Returns nullptr when the token is
// anything else (then std::from_chars decides), else the end of the token.
const char* parseSimpleFloat(const char* p, const char* end, float& out) {
  bool negative = false;
  if (p < end && (*p == '-' || *p == '+')) negative = *p++ == '-';
  std::uint64_t mantissa = 0;
  int digits = 0, exponent = 0;
  const char* const digitsStart = p;
  while (p < end && *p >= '0' && *p <= '9') {
    if (digits < 19) mantissa = mantissa * 10 + std::uint64_t(*p - '0'), digits += mantissa != 0;
    else ++exponent;
    ++p;
  }
  bool anyDigit = p != digitsStart;
  if (p < end && (*p == '.' || *p == ',')) {
    ++p;
    const char* const fractionStart = p;
    // Up to eight fraction digits at once (exporters write six to nine); the loop below takes the rest.
    if (end - p >= 8 && digits <= 11) {
      std::uint64_t chunk;
      std::memcpy(&chunk, p, 8);
      const std::uint64_t values = chunk - 0x3030303030303030ull;
      // Bytes that are no digit: below '0' (borrow) or above '9' (adding 0x76 carries into bit 7).
      const std::uint64_t notDigit = (values | (values + 0x7676767676767676ull)) & 0x8080808080808080ull;
      const int count = notDigit ? __builtin_ctzll(notDigit) / 8 : 8;
      if (count > 0) {
        // The digits to the high bytes, zeros before them, then pairs, quads and the eight.
        std::uint64_t v = values << (8 * (8 - count));
        v = ((v & 0x0F0F0F0F0F0F0F0Full) * 2561) >> 8;
        v = ((v & 0x00FF00FF00FF00FFull) * 6553601) >> 16;
        v = ((v & 0x0000FFFF0000FFFFull) * 42949672960001ull) >> 32;
        const bool hadSignificant = mantissa != 0;
        mantissa = mantissa * kPowersOfTenInteger[count] + v;
        // Significant digits: all of them after a non-zero one, else those from the first non-zero
        // (bytes 0..9 plus 0x7F set bit 7 exactly when they are not 0, with no carry between bytes).
        if (hadSignificant) {
          digits += count;
        } else {
          const std::uint64_t taken = count == 8 ? ~0ull : (1ull << (8 * count)) - 1;
          const std::uint64_t nonZero = ((values & taken) + 0x7F7F7F7F7F7F7F7Full) & 0x8080808080808080ull & taken;
          if (nonZero) digits += count - __builtin_ctzll(nonZero) / 8;
        }
        exponent -= count;
        p += count;
      }
    }
    while (p < end && *p >= '0' && *p <= '9') {
      if (digits < 19) mantissa = mantissa * 10 + std::uint64_t(*p - '0'), digits += mantissa != 0, --exponent;
      ++p;
    }
    anyDigit |= p != fractionStart;
  }
  if (!anyDigit) return nullptr;
  if (p < end && (*p == 'e' || *p == 'E')) {
    ++p;
    bool negativeExponent = false;
    if (p < end && (*p == '-' || *p == '+')) negativeExponent = *p++ == '-';
    const char* const exponentStart = p;
    int written = 0;
    while (p < end && *p >= '0' && *p <= '9') {
      if (written < 10000) written = written * 10 + (*p - '0');
      ++p;
    }
    if (p == exponentStart) return nullptr;
    exponent += negativeExponent ? -written : written;
  }
  if (p < end && !isSpace(*p)) return nullptr;
  if (mantissa >= (1ull << 53) || exponent < -22 || exponent > 22) return nullptr;
  double value = double(mantissa);
  value = exponent < 0 ? value / kPowersOfTen[-exponent] : value * kPowersOfTen[exponent];
  if (value > 3.4028234663852886e38) return nullptr;  // out of float range: from_chars reports it
  out = float(negative ? -value : value);
  return p;
}

}  // namespace

bool parseFloatList(std::string_view text, std::vector<float>& out, std::size_t& badOffset, bool& notFinite) {
  const char* const begin = text.data();
  const char* p = begin;
  const char* const end = begin + text.size();
  notFinite = false;
  while (true) {
    while (p < end && isSpace(*p)) ++p;
    if (p == end) return true;
    const char* start = p;
    float value;
    if (const char* next = parseSimpleFloat(p, end, value)) {
      out.push_back(value);
      p = next;
      continue;
    }
    if (*p == '+') ++p;  // from_chars rejects a leading '+', COLLADA exporters write it
    auto [next, ec] = std::from_chars(p, end, value);
    if (ec == std::errc::result_out_of_range) {
      // Beyond float: a magnitude too small for it is as good as zero; one too large is no
      // coordinate. Which of the two, a double tells (beyond a double too, the exponent's sign).
      // (Past its first character, a '-' in a number is the exponent's.)
      double wide = 0;
      const bool tiny = std::from_chars(p, end, wide).ec == std::errc()
                            ? std::fabs(wide) < 1
                            : std::string_view(p, std::size_t(next - p)).find('-', 1) != std::string_view::npos;
      if (!tiny) {
        badOffset = std::size_t(start - begin);
        notFinite = true;
        return false;
      }
      value = *p == '-' ? -0.0f : 0.0f;
      ec = std::errc();
    }
    if (ec != std::errc() || (next < end && !isSpace(*next))) {
      badOffset = std::size_t(start - begin);
      return false;
    }
    if (!std::isfinite(value)) {
      badOffset = std::size_t(start - begin);
      notFinite = true;
      return false;
    }
    out.push_back(value);
    p = next;
  }
}

bool parseIndexList(std::string_view text, std::vector<std::uint32_t>& out, std::size_t& badOffset) {
  const char* const begin = text.data();
  const char* p = begin;
  const char* const end = begin + text.size();
  while (true) {
    while (p < end && isSpace(*p)) ++p;
    if (p == end) return true;
    const char* start = p;
    std::uint64_t value = 0;
    while (p < end && *p >= '0' && *p <= '9') {
      value = value * 10 + std::uint64_t(*p - '0');
      if (value > 0xFFFFFFFFull) {
        badOffset = std::size_t(start - begin);
        return false;
      }
      ++p;
    }
    if (p == start || (p < end && !isSpace(*p))) {
      badOffset = std::size_t(start - begin);
      return false;
    }
    out.push_back(std::uint32_t(value));
  }
}

}  // namespace mcl::engine::collada_detail

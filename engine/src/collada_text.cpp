#include "collada_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>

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

std::string normaliseEncoding(std::string_view bytes, std::string& out) {
  if (bytes.size() >= 4 && bytes.substr(0, 4) == std::string_view("PK\x03\x04", 4))
    return "this is a zip archive (.zae); unpack it and name the .dae inside";
  if (bytes.size() >= 2 && std::uint8_t(bytes[0]) == 0xFF && std::uint8_t(bytes[1]) == 0xFE)
    return convertUtf16(bytes.substr(2), false, out);
  if (bytes.size() >= 2 && std::uint8_t(bytes[0]) == 0xFE && std::uint8_t(bytes[1]) == 0xFF)
    return convertUtf16(bytes.substr(2), true, out);
  // UTF-16 without a mark still starts with '<' next to a zero byte.
  if (bytes.size() >= 2 && bytes[0] == '<' && bytes[1] == '\0') return convertUtf16(bytes, false, out);
  if (bytes.size() >= 2 && bytes[0] == '\0' && bytes[1] == '<') return convertUtf16(bytes, true, out);
  if (bytes.size() >= 3 && bytes.substr(0, 3) == "\xEF\xBB\xBF") bytes.remove_prefix(3);
  if (bytes.find('\0') != std::string_view::npos) return "the file contains a NUL byte; it is not XML text";
  out.assign(bytes.data(), bytes.size());
  return {};
}

bool parseFloatList(std::string_view text, std::vector<float>& out, std::size_t& badOffset, bool& notFinite) {
  const char* const begin = text.data();
  const char* p = begin;
  const char* const end = begin + text.size();
  notFinite = false;
  while (true) {
    while (p < end && isSpace(*p)) ++p;
    if (p == end) return true;
    const char* start = p;
    if (*p == '+') ++p;  // from_chars rejects a leading '+', COLLADA exporters write it
    float value;
    auto [next, ec] = std::from_chars(p, end, value);
    if (ec == std::errc() && next < end && *next == ',') {
      // A locale's decimal comma ("0,5", written by some 3ds Max exporters): reparse a copy.
      char buffer[64];
      const char* tokenEnd = next;
      while (tokenEnd < end && !isSpace(*tokenEnd)) ++tokenEnd;
      const std::size_t length = std::size_t(tokenEnd - p);
      if (length < sizeof buffer && std::count(p, tokenEnd, ',') == 1 && std::count(p, tokenEnd, '.') == 0) {
        std::copy(p, tokenEnd, buffer);
        std::replace(buffer, buffer + length, ',', '.');
        auto reparsed = std::from_chars(buffer, buffer + length, value);
        if (reparsed.ec == std::errc() && reparsed.ptr == buffer + length) next = tokenEnd;
      }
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

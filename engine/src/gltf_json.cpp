#include "gltf_json.h"

#include <charconv>
#include <cstdint>
#include <string>
#include <utility>

namespace mcl::engine::gltf_detail {
namespace {

using Json = nlohmann::ordered_json;

class QuickParser {
 public:
  QuickParser(std::string_view text, int maxDepth)
      : p_(text.data()), end_(text.data() + text.size()), depthLeft_(maxDepth) {}

  bool document(Json& out) {
    skipSpace();
    if (!value(out)) return false;
    skipSpace();
    return p_ == end_;
  }

 private:
  const char* p_;
  const char* end_;
  int depthLeft_;  // arrays and objects that may still open inside the current one

  void skipSpace() {
    while (p_ != end_ && (*p_ == ' ' || *p_ == '\n' || *p_ == '\r' || *p_ == '\t')) ++p_;
  }

  bool literal(std::string_view word) {
    if (std::size_t(end_ - p_) < word.size() || std::string_view(p_, word.size()) != word) return false;
    p_ += word.size();
    return true;
  }

  bool value(Json& out) {
    if (p_ == end_) return false;
    switch (*p_) {
      case '{': return object(out);
      case '[': return array(out);
      case '"': {
        std::string s;
        if (!string(s)) return false;
        out = std::move(s);
        return true;
      }
      case 't': out = true; return literal("true");
      case 'f': out = false; return literal("false");
      case 'n': out = nullptr; return literal("null");
      default: return number(out);
    }
  }

  bool object(Json& out) {
    ++p_;  // '{'
    if (depthLeft_-- == 0) return false;
    out = Json::object();
    auto& members = *out.get_ptr<Json::object_t*>();
    // Room for the members of most glTF objects: growing copies every key (the key is const).
    members.reserve(8);
    skipSpace();
    if (p_ != end_ && *p_ == '}') return ++p_, ++depthLeft_, true;
    for (;;) {
      skipSpace();
      std::string key;
      if (p_ == end_ || *p_ != '"' || !string(key)) return false;
      skipSpace();
      if (p_ == end_ || *p_ != ':') return false;
      ++p_;
      skipSpace();
      // A repeated key keeps its first place and takes the last value, as nlohmann's parser does.
      Json& member = members.emplace(std::move(key), Json()).first->second;
      if (!value(member)) return false;
      skipSpace();
      if (p_ == end_) return false;
      if (*p_ == '}') return ++p_, ++depthLeft_, true;
      if (*p_++ != ',') return false;
    }
  }

  bool array(Json& out) {
    ++p_;  // '['
    if (depthLeft_-- == 0) return false;
    out = Json::array();
    auto& elements = *out.get_ptr<Json::array_t*>();
    skipSpace();
    if (p_ != end_ && *p_ == ']') return ++p_, ++depthLeft_, true;
    for (;;) {
      skipSpace();
      elements.emplace_back();
      if (!value(elements.back())) return false;
      skipSpace();
      if (p_ == end_) return false;
      if (*p_ == ']') return ++p_, ++depthLeft_, true;
      if (*p_++ != ',') return false;
    }
  }

  // ASCII text with the one-character escapes; anything else is left to nlohmann (which checks
  // UTF-8 and decodes \u escapes and surrogate pairs).
  bool string(std::string& out) {
    ++p_;  // '"'
    const char* run = p_;
    while (p_ != end_) {
      const auto c = static_cast<unsigned char>(*p_);
      if (c == '"') {
        out.append(run, p_);
        ++p_;
        return true;
      }
      if (c < 0x20 || c >= 0x80) return false;
      if (c != '\\') {
        ++p_;
        continue;
      }
      out.append(run, p_);
      if (++p_ == end_) return false;
      switch (*p_) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        default: return false;
      }
      run = ++p_;
    }
    return false;
  }

  static bool isDigit(char c) { return c >= '0' && c <= '9'; }

  // JSON's number grammar; an integer is unsigned, or signed when negative, and a float when it
  // has a fraction or exponent or does not fit 64 bits, as in nlohmann's lexer.
  bool number(Json& out) {
    const char* start = p_;
    const bool negative = *p_ == '-';
    if (negative) ++p_;
    if (p_ == end_ || !isDigit(*p_)) return false;
    if (*p_ == '0') ++p_;
    else
      while (p_ != end_ && isDigit(*p_)) ++p_;
    bool integer = true;
    if (p_ != end_ && *p_ == '.') {
      integer = false;
      if (++p_ == end_ || !isDigit(*p_)) return false;
      while (p_ != end_ && isDigit(*p_)) ++p_;
    }
    if (p_ != end_ && (*p_ == 'e' || *p_ == 'E')) {
      integer = false;
      if (++p_ != end_ && (*p_ == '+' || *p_ == '-')) ++p_;
      if (p_ == end_ || !isDigit(*p_)) return false;
      while (p_ != end_ && isDigit(*p_)) ++p_;
    }
    if (integer) {
      if (negative) {
        std::int64_t v = 0;
        if (std::from_chars(start, p_, v).ec == std::errc()) return out = v, true;
      } else {
        std::uint64_t v = 0;
        if (std::from_chars(start, p_, v).ec == std::errc()) return out = v, true;
      }
    }
    double v = 0;
    // Out of range (beyond a double, or below its smallest) is nlohmann's to decide.
    if (std::from_chars(start, p_, v).ec != std::errc()) return false;
    out = v;
    return true;
  }
};

}  // namespace

bool parseJsonQuickly(std::string_view text, Json& out, int maxDepth) { return QuickParser(text, maxDepth).document(out); }

}  // namespace mcl::engine::gltf_detail

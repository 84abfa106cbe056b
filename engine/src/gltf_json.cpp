#include "gltf_json.h"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <utility>

namespace mcl::engine::gltf_detail {

namespace {
constexpr JsonValue kEmptyArray(JsonValue::Type::Array);
}  // namespace

const JsonValue JsonDocument::kNull{};

const JsonValue& JsonValue::emptyArray() { return kEmptyArray; }

const char* JsonValue::type_name() const {
  switch (type_) {
    case Type::Null: return "null";
    case Type::Boolean: return "boolean";
    case Type::String: return "string";
    case Type::Array: return "array";
    case Type::Object: return "object";
    default: return "number";
  }
}

JsonValue::const_iterator JsonValue::find(std::string_view key) const {
  if (type_ != Type::Object) return end();
  for (const JsonValue *member = children_.first, *last = member + children_.count; member != last; ++member)
    if (member->keyLength_ == key.size() && (key.empty() || std::memcmp(member->key_, key.data(), key.size()) == 0))
      return const_iterator(member);
  return end();
}

std::string JsonValue::dump() const { return toNlohmann(*this).dump(); }

nlohmann::ordered_json toNlohmann(const JsonValue& value) {
  using Json = nlohmann::ordered_json;
  switch (value.type()) {
    case JsonValue::Type::Null: return nullptr;
    case JsonValue::Type::Boolean: return value.get<bool>();
    case JsonValue::Type::Unsigned: return value.get<std::uint64_t>();
    case JsonValue::Type::Integer: return value.get<std::int64_t>();
    case JsonValue::Type::Float: return value.get<double>();
    case JsonValue::Type::String: return std::string(value.stringView());
    case JsonValue::Type::Array: {
      Json out = Json::array();
      for (const JsonValue& element : value) out.push_back(toNlohmann(element));
      return out;
    }
    case JsonValue::Type::Object: {
      Json out = Json::object();
      for (auto it = value.begin(); it != value.end(); ++it) out[it.key()] = toNlohmann(*it);
      return out;
    }
  }
  return nullptr;
}

// Builds a JsonDocument: each value is pushed on a stack; when an array or object closes, its
// children move from the top of the stack to the document's values, side by side, and the
// container takes their place on the stack. Pointers to children are set once at the end.
class JsonBuilder {
 public:
  JsonBuilder(JsonDocument& document, std::string_view text, int maxDepth)
      : doc_(document), p_(text.data()), end_(text.data() + text.size()), depthLeft_(maxDepth) {
    doc_.values_.clear();
    doc_.decoded_.clear();
    doc_.adopted_.reset();
    doc_.values_.reserve(text.size() / 8 + 16);
    stack_.reserve(64);
  }

  bool parse() {
    skipSpace();
    if (!value()) return false;
    skipSpace();
    if (p_ != end_) return false;
    complete();
    return true;
  }

  void adopt(const nlohmann::ordered_json& document) {
    adoptValue(document, nullptr);
    complete();
  }

 private:
  using Type = JsonValue::Type;
  JsonDocument& doc_;
  const char* p_;
  const char* end_;
  int depthLeft_;  // arrays and objects that may still open inside the current one
  std::vector<JsonValue> stack_;

  void complete() {
    doc_.values_.push_back(stack_.back());
    for (JsonValue& v : doc_.values_)
      if (v.isContainer()) {
        const auto at = v.building_;
        v.children_ = {doc_.values_.data() + at.first, at.count};
      }
  }

  void close(Type type, std::size_t mark) {
    JsonValue container(type);
    container.building_ = {doc_.values_.size(), stack_.size() - mark};
    doc_.values_.insert(doc_.values_.end(), stack_.begin() + std::ptrdiff_t(mark), stack_.end());
    stack_.resize(mark);
    stack_.push_back(container);
  }

  void skipSpace() {
    while (p_ != end_ && (*p_ == ' ' || *p_ == '\n' || *p_ == '\r' || *p_ == '\t')) ++p_;
  }

  bool literal(std::string_view word) {
    if (std::size_t(end_ - p_) < word.size() || std::string_view(p_, word.size()) != word) return false;
    p_ += word.size();
    return true;
  }

  bool value() {
    if (p_ == end_) return false;
    JsonValue v;
    switch (*p_) {
      case '{': return object();
      case '[': return array();
      case '"': {
        std::string_view s;
        if (!string(s)) return false;
        v.type_ = Type::String;
        v.text_ = {s.data(), s.size()};
        break;
      }
      case 't':
        v.type_ = Type::Boolean;
        v.boolean_ = true;
        if (!literal("true")) return false;
        break;
      case 'f':
        v.type_ = Type::Boolean;
        v.boolean_ = false;
        if (!literal("false")) return false;
        break;
      case 'n':
        if (!literal("null")) return false;
        break;
      default:
        if (!number(v)) return false;
    }
    stack_.push_back(v);
    return true;
  }

  bool object() {
    ++p_;  // '{'
    if (depthLeft_-- == 0) return false;
    const std::size_t mark = stack_.size();
    skipSpace();
    if (p_ != end_ && *p_ == '}') return ++p_, ++depthLeft_, close(Type::Object, mark), true;
    for (;;) {
      skipSpace();
      std::string_view key;
      if (p_ == end_ || *p_ != '"' || !string(key)) return false;
      skipSpace();
      if (p_ == end_ || *p_ != ':') return false;
      ++p_;
      skipSpace();
      if (!value()) return false;
      stack_.back().key_ = key.data();
      stack_.back().keyLength_ = std::uint32_t(key.size());
      skipSpace();
      if (p_ == end_) return false;
      if (*p_ == '}') {
        ++p_;
        ++depthLeft_;
        // nlohmann keeps a repeated key's first place with its last value: left to nlohmann.
        if (repeatsAKey(mark)) return false;
        close(Type::Object, mark);
        return true;
      }
      if (*p_++ != ',') return false;
    }
  }

  bool repeatsAKey(std::size_t mark) const {
    const std::size_t count = stack_.size() - mark;
    auto keyOf = [&](std::size_t i) { return std::string_view(stack_[mark + i].key_, stack_[mark + i].keyLength_); };
    if (count <= 16) {
      for (std::size_t i = 1; i < count; ++i)
        for (std::size_t j = 0; j < i; ++j)
          if (keyOf(i) == keyOf(j)) return true;
      return false;
    }
    std::vector<std::string_view> keys(count);
    for (std::size_t i = 0; i < count; ++i) keys[i] = keyOf(i);
    std::sort(keys.begin(), keys.end());
    return std::adjacent_find(keys.begin(), keys.end()) != keys.end();
  }

  bool array() {
    ++p_;  // '['
    if (depthLeft_-- == 0) return false;
    const std::size_t mark = stack_.size();
    skipSpace();
    if (p_ != end_ && *p_ == ']') return ++p_, ++depthLeft_, close(Type::Array, mark), true;
    for (;;) {
      skipSpace();
      if (!value()) return false;
      skipSpace();
      if (p_ == end_) return false;
      if (*p_ == ']') return ++p_, ++depthLeft_, close(Type::Array, mark), true;
      if (*p_++ != ',') return false;
    }
  }

  // ASCII text with the one-character escapes; anything else is left to nlohmann (which checks
  // UTF-8 and decodes \u escapes and surrogate pairs). A string without escapes is a view of the
  // text; one with escapes is decoded into the document.
  bool string(std::string_view& out) {
    ++p_;  // '"'
    const char* run = p_;
    std::string* decoded = nullptr;
    while (p_ != end_) {
      const auto c = static_cast<unsigned char>(*p_);
      if (c == '"') {
        if (decoded) {
          decoded->append(run, p_);
          out = *decoded;
        } else {
          out = std::string_view(run, std::size_t(p_ - run));
        }
        ++p_;
        return out.size() <= UINT32_MAX;
      }
      if (c < 0x20 || c >= 0x80) return false;
      if (c != '\\') {
        ++p_;
        continue;
      }
      if (!decoded) decoded = &doc_.decoded_.emplace_back();
      decoded->append(run, p_);
      if (++p_ == end_) return false;
      switch (*p_) {
        case '"': *decoded += '"'; break;
        case '\\': *decoded += '\\'; break;
        case '/': *decoded += '/'; break;
        case 'b': *decoded += '\b'; break;
        case 'f': *decoded += '\f'; break;
        case 'n': *decoded += '\n'; break;
        case 'r': *decoded += '\r'; break;
        case 't': *decoded += '\t'; break;
        default: return false;
      }
      run = ++p_;
    }
    return false;
  }

  static bool isDigit(char c) { return c >= '0' && c <= '9'; }

  // JSON's number grammar; an integer is unsigned, or signed when negative, and a float when it
  // has a fraction or exponent or does not fit 64 bits, as in nlohmann's lexer.
  bool number(JsonValue& out) {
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
        if (std::from_chars(start, p_, v).ec == std::errc()) return out.type_ = Type::Integer, out.integer_ = v, true;
      } else {
        std::uint64_t v = 0;
        if (std::from_chars(start, p_, v).ec == std::errc()) return out.type_ = Type::Unsigned, out.unsigned_ = v, true;
      }
    }
    double v = 0;
    // Out of range (beyond a double, or below its smallest) is nlohmann's to decide.
    if (std::from_chars(start, p_, v).ec != std::errc()) return false;
    out.type_ = Type::Float;
    out.float_ = v;
    return true;
  }

  void adoptValue(const nlohmann::ordered_json& j, const std::string* key) {
    using T = nlohmann::ordered_json::value_t;
    JsonValue v;
    switch (j.type()) {
      case T::object: {
        const std::size_t mark = stack_.size();
        for (auto it = j.begin(); it != j.end(); ++it) adoptValue(*it, &it.key());
        close(Type::Object, mark);
        v = stack_.back();
        stack_.pop_back();
        break;
      }
      case T::array: {
        const std::size_t mark = stack_.size();
        for (const auto& element : j) adoptValue(element, nullptr);
        close(Type::Array, mark);
        v = stack_.back();
        stack_.pop_back();
        break;
      }
      case T::string: {
        const std::string& s = j.get_ref<const std::string&>();
        v.type_ = Type::String;
        v.text_ = {s.data(), s.size()};
        break;
      }
      case T::boolean:
        v.type_ = Type::Boolean;
        v.boolean_ = j.get<bool>();
        break;
      case T::number_unsigned:
        v.type_ = Type::Unsigned;
        v.unsigned_ = j.get<std::uint64_t>();
        break;
      case T::number_integer:
        v.type_ = Type::Integer;
        v.integer_ = j.get<std::int64_t>();
        break;
      case T::number_float:
        v.type_ = Type::Float;
        v.float_ = j.get<double>();
        break;
      default: break;  // null (binary and discarded values do not come from parsing text)
    }
    if (key) {
      v.key_ = key->data();
      v.keyLength_ = std::uint32_t(key->size());
    }
    stack_.push_back(v);
  }
};

bool JsonDocument::parseQuickly(std::string_view text, int maxDepth) {
  if (JsonBuilder(*this, text, maxDepth).parse()) return true;
  values_.clear();
  decoded_.clear();
  return false;
}

void JsonDocument::adopt(nlohmann::ordered_json document) {
  auto kept = std::make_unique<nlohmann::ordered_json>(std::move(document));
  JsonBuilder builder(*this, {}, 0);
  builder.adopt(*kept);
  adopted_ = std::move(kept);
}

}  // namespace mcl::engine::gltf_detail

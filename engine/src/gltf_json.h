// Internal to the engine: the JSON document of a glTF part, read-only. Building nlohmann's
// document was half of the instructions of a check over .glb parts (an allocation for every
// object, array and long string, and a linear search by std::string for every member looked up);
// this one keeps every value in one array, children next to each other, and strings as views of
// the part's text. The quick parser reads the JSON that parts are made of and declines anything
// else (non-ASCII text, \u escapes, repeated keys, anything malformed); the caller then parses
// the text with nlohmann, whose messages and document stay the reference, and adopts the result.
// The member functions are named as nlohmann's, so that the reader reads like nlohmann code.
#pragma once
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

namespace mcl::engine::gltf_detail {

class JsonValue {
 public:
  enum class Type : std::uint8_t { Null, Boolean, Unsigned, Integer, Float, String, Array, Object };

  class const_iterator {
   public:
    explicit const_iterator(const JsonValue* at = nullptr) : at_(at) {}
    const JsonValue& operator*() const { return *at_; }
    const JsonValue* operator->() const { return at_; }
    const_iterator& operator++() { return ++at_, *this; }
    bool operator==(const const_iterator& other) const { return at_ == other.at_; }
    bool operator!=(const const_iterator& other) const { return at_ != other.at_; }
    // The member's name (objects only).
    std::string key() const { return std::string(at_->key_, at_->keyLength_); }
    std::string_view keyView() const { return {at_->key_, at_->keyLength_}; }

   private:
    const JsonValue* at_;
  };

  constexpr JsonValue() {}
  constexpr explicit JsonValue(Type type) : type_(type) {}
  // An array without elements: what a document without some top-level array holds there.
  static const JsonValue& emptyArray();

  Type type() const { return type_; }
  bool is_null() const { return type_ == Type::Null; }
  bool is_boolean() const { return type_ == Type::Boolean; }
  bool is_number() const { return type_ == Type::Unsigned || type_ == Type::Integer || type_ == Type::Float; }
  bool is_number_integer() const { return type_ == Type::Unsigned || type_ == Type::Integer; }
  bool is_number_unsigned() const { return type_ == Type::Unsigned; }
  bool is_number_float() const { return type_ == Type::Float; }
  bool is_string() const { return type_ == Type::String; }
  bool is_array() const { return type_ == Type::Array; }
  bool is_object() const { return type_ == Type::Object; }
  // As nlohmann names the type in messages: "number" for every kind of number.
  const char* type_name() const;

  // The value as T: a number as any arithmetic type (converted as nlohmann does), a boolean as
  // bool, a string as std::string. Callers check the type first; a mismatch gives T's zero.
  template <class T>
  T get() const {
    if constexpr (std::is_same_v<T, std::string>) {
      return type_ == Type::String ? std::string(text_.data, text_.length) : std::string();
    } else if constexpr (std::is_same_v<T, bool>) {
      return type_ == Type::Boolean && boolean_;
    } else {
      static_assert(std::is_arithmetic_v<T>);
      switch (type_) {
        case Type::Unsigned: return static_cast<T>(unsigned_);
        case Type::Integer: return static_cast<T>(integer_);
        case Type::Float: return static_cast<T>(float_);
        case Type::Boolean: return static_cast<T>(boolean_);
        default: return T{};
      }
    }
  }
  std::string_view stringView() const { return type_ == Type::String ? std::string_view(text_.data, text_.length) : std::string_view(); }

  // Arrays and objects: their elements or members in the file's order; other values have none.
  std::size_t size() const { return isContainer() ? children_.count : 0; }
  bool empty() const { return size() == 0; }
  const JsonValue& operator[](std::size_t index) const { return children_.first[index]; }
  const_iterator begin() const { return const_iterator(isContainer() ? children_.first : nullptr); }
  const_iterator end() const { return const_iterator(isContainer() ? children_.first + children_.count : nullptr); }
  // The member `key` of an object, end() when absent (or when this is not an object).
  const_iterator find(std::string_view key) const;
  bool contains(std::string_view key) const { return find(key) != end(); }
  // The value as JSON text, as nlohmann writes it (for messages).
  std::string dump() const;

 private:
  friend class JsonDocument;
  friend class JsonBuilder;
  bool isContainer() const { return type_ == Type::Array || type_ == Type::Object; }

  Type type_ = Type::Null;
  std::uint32_t keyLength_ = 0;
  const char* key_ = nullptr;  // the member's name, when this value is a member of an object
  struct Children {
    const JsonValue* first;
    std::size_t count;
  };
  union {
    Children children_ = {nullptr, 0};
    bool boolean_;
    std::uint64_t unsigned_;
    std::int64_t integer_;
    double float_;
    struct {
      const char* data;
      std::size_t length;
    } text_;
    struct {
      std::size_t first;  // the first child's index among the document's values
      std::size_t count;
    } building_;  // a container until its document is complete (the values may still move)
  };
};

// Owns the values of one document and the text they point into that is not the part's own
// (decoded escapes, or a document adopted from nlohmann).
class JsonDocument {
 public:
  JsonDocument() = default;
  JsonDocument(JsonDocument&&) noexcept = default;
  JsonDocument& operator=(JsonDocument&&) noexcept = default;

  // The root; a null value before anything is parsed.
  const JsonValue& root() const { return values_.empty() ? kNull : values_.back(); }

  // Parses `text`, which must outlive the document: strings without escapes are views of it.
  // False when the text is not in the subset read here (see above) or nests deeper than
  // `maxDepth` arrays and objects; the document is then empty.
  bool parseQuickly(std::string_view text, int maxDepth);
  // Takes nlohmann's document over (for what the quick parser declines).
  void adopt(nlohmann::ordered_json document);

 private:
  friend class JsonBuilder;
  static const JsonValue kNull;
  std::vector<JsonValue> values_;  // children before their container; the root last
  std::deque<std::string> decoded_;  // strings with escapes, decoded
  std::unique_ptr<nlohmann::ordered_json> adopted_;  // what adopt() took over: its strings are viewed
};

// The same document as nlohmann's (for code that edits a document: meshopt compression).
nlohmann::ordered_json toNlohmann(const JsonValue& value);

}  // namespace mcl::engine::gltf_detail

// A small, bounded XML reader for COLLADA parts: elements, attributes, text and CDATA, with the
// line of every element. It replaces a general XML library for two reasons, both measured (see
// docs/architecture.md, "The XML reader"): the tools link statically without it, which halves
// the start-up of a short-lived `mcl-check` or `mcl-part`, and what a part may contain is narrow
// enough to read in a few hundred lines that the fuzzer covers whole.
//
// What it accepts is XML 1.0's well-formed documents without a DTD: the XML declaration,
// processing instructions and comments are skipped, the five predefined entities and character
// references are decoded, anything else is an error with its line. Whitespace-only text between
// elements is dropped; other text is kept as written (CR LF read as LF).
#pragma once
#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

namespace mcl::engine::xml {

class Element;

// An element or a run of text (character data and CDATA sections are both text).
class Node {
 public:
  const Node* firstChild() const { return firstChild_; }
  const Node* nextSibling() const { return nextSibling_; }
  const Element* parent() const { return parent_; }
  bool isText() const { return !isElement_; }
  const Element* toElement() const;
  // Text: its characters, entities decoded. Element: its name.
  std::string_view value() const { return value_; }

 protected:
  friend class Document;
  bool isElement_ = false;
  std::string_view value_;
  const Node* firstChild_ = nullptr;
  const Node* nextSibling_ = nullptr;
  const Element* parent_ = nullptr;
};

class Element : public Node {
 public:
  struct Attribute {
    std::string_view name, value;
  };
  // Null-terminated names: the loader compares them with C strings.
  const char* name() const { return value_.data(); }
  int line() const { return line_; }
  // The attribute's value, or null when the element has none of that name.
  const char* attribute(std::string_view attributeName) const;
  // The first child element, or the first of that name.
  const Element* firstChildElement(const char* childName = nullptr) const;
  // The next sibling element, or the next of that name.
  const Element* nextSiblingElement(const char* siblingName = nullptr) const;

 private:
  friend class Document;
  int line_ = 0;
  std::vector<Attribute> attributes_;
};

inline const Element* Node::toElement() const { return isElement_ ? static_cast<const Element*>(this) : nullptr; }

enum class XmlError {
  None,
  EmptyDocument,       // no element at all
  MismatchedElement,   // </b> closes <a>, or an element is never closed
  MalformedElement,    // a start or end tag that is not well formed
  MalformedAttribute,  // a bad attribute, or one given twice
  MalformedText,       // markup characters where text belongs, or text outside the root
  MalformedCdata,      // an unterminated CDATA section
  MalformedComment,    // an unterminated comment
  MalformedDeclaration,  // an unterminated <? … ?>
  MalformedMarkup,       // another <! construct (a DTD, for one)
  DepthExceeded,         // elements nested deeper than kMaxDepth
};

class Document {
 public:
  static constexpr int kMaxDepth = 500;

  Document() = default;
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;

  // Parses a copy of `size` bytes at `text`; a previous document is discarded. Returns false on
  // an error, described by error(), errorLine() and errorDetail().
  bool parse(const char* text, std::size_t size);

  const Element* rootElement() const { return root_; }
  XmlError error() const { return error_; }
  int errorLine() const { return errorLine_; }
  // The specific of the error: which element or attribute, for example.
  const std::string& errorDetail() const { return errorDetail_; }

 private:
  class Parser;
  std::string buffer_;  // the copy the nodes' views point into (names are terminated in place)
  std::deque<Element> elements_;
  std::deque<Node> texts_;
  std::deque<std::string> decoded_;  // text and attribute values whose entities were expanded
  const Element* root_ = nullptr;
  XmlError error_ = XmlError::None;
  int errorLine_ = 0;
  std::string errorDetail_;
};

}  // namespace mcl::engine::xml

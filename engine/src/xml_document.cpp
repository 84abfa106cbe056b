#include "xml_document.h"

#include <cstring>

namespace mcl::engine::xml {

const char* Element::attribute(std::string_view attributeName) const {
  for (const Attribute& a : attributes_)
    if (a.name == attributeName) return a.value.data();
  return nullptr;
}

const Element* Element::firstChildElement(const char* childName) const {
  for (const Node* n = firstChild_; n; n = n->nextSibling())
    if (const Element* e = n->toElement(); e && (!childName || std::strcmp(e->name(), childName) == 0)) return e;
  return nullptr;
}

const Element* Element::nextSiblingElement(const char* siblingName) const {
  for (const Node* n = nextSibling_; n; n = n->nextSibling())
    if (const Element* e = n->toElement(); e && (!siblingName || std::strcmp(e->name(), siblingName) == 0)) return e;
  return nullptr;
}

namespace {

bool isSpace(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }
// XML names: ASCII letters, digits and ._-: , and every byte of a UTF-8 sequence. A digit, '.'
// or '-' may not start one.
bool isNameChar(char c) {
  const auto u = static_cast<unsigned char>(c);
  return (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') || (u >= '0' && u <= '9') || u == '_' || u == ':' ||
         u == '.' || u == '-' || u >= 0x80;
}
bool isNameStart(char c) { return isNameChar(c) && !(c >= '0' && c <= '9') && c != '.' && c != '-'; }

void appendUtf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += char(cp);
  } else if (cp < 0x800) {
    out += char(0xC0 | (cp >> 6));
    out += char(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += char(0xE0 | (cp >> 12));
    out += char(0x80 | ((cp >> 6) & 0x3F));
    out += char(0x80 | (cp & 0x3F));
  } else {
    out += char(0xF0 | (cp >> 18));
    out += char(0x80 | ((cp >> 12) & 0x3F));
    out += char(0x80 | ((cp >> 6) & 0x3F));
    out += char(0x80 | (cp & 0x3F));
  }
}

// The entity at `s` (just after '&'), appended to `out`; returns its length up to and
// including ';', or 0 when it is not one XML predefines or a valid character reference.
std::size_t decodeEntity(std::string_view s, std::string& out) {
  const std::size_t semicolon = s.substr(0, 12).find(';');
  if (semicolon == std::string_view::npos || semicolon == 0) return 0;
  const std::string_view name = s.substr(0, semicolon);
  static constexpr std::pair<std::string_view, char> kPredefined[] = {
      {"lt", '<'}, {"gt", '>'}, {"amp", '&'}, {"quot", '"'}, {"apos", '\''}};
  for (const auto& [entity, c] : kPredefined)
    if (name == entity) {
      out += c;
      return semicolon + 1;
    }
  if (name[0] != '#' || name.size() < 2) return 0;
  const bool hex = name[1] == 'x';
  const std::string_view digits = name.substr(hex ? 2 : 1);
  if (digits.empty()) return 0;
  std::uint32_t cp = 0;
  for (char c : digits) {
    std::uint32_t d;
    if (c >= '0' && c <= '9') d = std::uint32_t(c - '0');
    else if (hex && c >= 'a' && c <= 'f') d = std::uint32_t(c - 'a' + 10);
    else if (hex && c >= 'A' && c <= 'F') d = std::uint32_t(c - 'A' + 10);
    else return 0;
    cp = cp * (hex ? 16 : 10) + d;
    if (cp > 0x10FFFF) return 0;
  }
  if (cp == 0 || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  appendUtf8(out, cp);
  return semicolon + 1;
}

}  // namespace

// One pass over the copied text with an explicit stack of open elements (no recursion, so the
// depth limit is a number, not the size of the thread's stack).
class Document::Parser {
 public:
  explicit Parser(Document& doc) : doc_(doc), text_(doc.buffer_.data()), size_(doc.buffer_.size()) {}

  bool run() {
    if (size_ >= 3 && std::memcmp(text_, "\xEF\xBB\xBF", 3) == 0) pos_ = 3;
    while (pos_ < size_) {
      if (text_[pos_] != '<') {
        if (!text()) return false;
        continue;
      }
      if (!markup()) return false;
    }
    if (!open_.empty())
      return fail(XmlError::MismatchedElement, std::string("<") + open_.back()->name() + "> (line " +
                                                    std::to_string(open_.back()->line()) + ") is never closed");
    if (!doc_.root_) return fail(XmlError::EmptyDocument, "");
    return true;
  }

 private:
  bool fail(XmlError error, std::string detail) {
    doc_.error_ = error;
    doc_.errorLine_ = line_;
    doc_.errorDetail_ = std::move(detail);
    return false;
  }
  bool startsWith(std::string_view s) const { return size_ - pos_ >= s.size() && std::memcmp(text_ + pos_, s.data(), s.size()) == 0; }
  // Moves past `terminator`, counting lines; false when it does not occur.
  bool skipPast(std::string_view terminator) {
    const std::string_view rest(text_ + pos_, size_ - pos_);
    const std::size_t end = rest.find(terminator);
    if (end == std::string_view::npos) return false;
    countLines(pos_, pos_ + end + terminator.size());
    pos_ += end + terminator.size();
    return true;
  }
  void countLines(std::size_t from, std::size_t to) {
    for (const char* p = text_ + from; (p = static_cast<const char*>(std::memchr(p, '\n', std::size_t(text_ + to - p)))); ++p) ++line_;
  }
  void skipSpace() {
    while (pos_ < size_ && isSpace(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  std::string_view name() {
    const std::size_t start = pos_;
    if (pos_ < size_ && isNameStart(text_[pos_]))
      while (pos_ < size_ && isNameChar(text_[pos_])) ++pos_;
    return {text_ + start, pos_ - start};
  }

  void append(Node* node) {
    Element* parent = open_.empty() ? nullptr : open_.back();
    node->parent_ = parent;
    if (!parent) return;
    Node*& last = lastChild_.back();
    if (last) last->nextSibling_ = node;
    else parent->firstChild_ = node;
    last = node;
  }

  // Character data up to the next '<': dropped when it is only whitespace, an error outside the root.
  bool text() {
    const std::size_t start = pos_;
    const char* next = static_cast<const char*>(std::memchr(text_ + pos_, '<', size_ - pos_));
    const std::size_t end = next ? std::size_t(next - text_) : size_;
    bool blank = true, plain = true;
    for (std::size_t i = start; i < end; ++i) {
      const char c = text_[i];
      if (!isSpace(c)) blank = false;
      if (c == '&' || c == '\r') plain = false;
      if (c == '>' && i >= start + 2 && text_[i - 1] == ']' && text_[i - 2] == ']')
        return fail(XmlError::MalformedText, "']]>' in text");
    }
    if (blank) {
      countLines(start, end);
      pos_ = end;
      return true;
    }
    if (open_.empty()) return fail(XmlError::MalformedText, "text outside the root element");
    std::string_view value(text_ + start, end - start);
    if (!plain) {
      std::string& decoded = doc_.decoded_.emplace_back();
      if (!decode(value, decoded, "text")) return false;
      value = decoded;
    }
    countLines(start, end);
    pos_ = end;
    Node& node = doc_.texts_.emplace_back();
    node.value_ = value;
    append(&node);
    return true;
  }

  // Entities and CR LF → LF; an '&' that starts no entity is an error.
  bool decode(std::string_view raw, std::string& out, const char* where) {
    out.reserve(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
      const char c = raw[i];
      if (c == '\r') {
        out += '\n';
        if (i + 1 < raw.size() && raw[i + 1] == '\n') ++i;
      } else if (c == '&') {
        const std::size_t length = decodeEntity(raw.substr(i + 1), out);
        if (length == 0) {
          const std::size_t semicolon = raw.substr(i, 12).find(';');
          const std::string_view shown = raw.substr(i, semicolon == std::string_view::npos ? 12 : semicolon + 1);
          return fail(where[0] == 't' ? XmlError::MalformedText : XmlError::MalformedAttribute,
                      "unknown entity '" + std::string(shown) + "' in " + where);
        }
        i += length;
      } else {
        out += c;
      }
    }
    return true;
  }

  bool markup() {
    if (startsWith("<!--")) {
      if (!skipPast("-->")) return fail(XmlError::MalformedComment, "");
      return true;
    }
    if (startsWith("<![CDATA[")) return cdata();
    if (startsWith("<?")) {
      if (!skipPast("?>")) return fail(XmlError::MalformedDeclaration, "");
      return true;
    }
    if (startsWith("<!")) return fail(XmlError::MalformedMarkup, "'<!' starts neither a comment nor a CDATA section");
    if (startsWith("</")) return endTag();
    return startTag();
  }

  bool cdata() {
    if (open_.empty()) return fail(XmlError::MalformedCdata, "a CDATA section outside the root element");
    const std::size_t start = pos_ + 9;
    if (!skipPast("]]>")) return fail(XmlError::MalformedCdata, "the section is not closed by ']]>'");
    std::string_view value(text_ + start, pos_ - 3 - start);
    if (value.find('\r') != std::string_view::npos) {
      std::string& decoded = doc_.decoded_.emplace_back();
      for (std::size_t i = 0; i < value.size(); ++i)
        if (value[i] != '\r') decoded += value[i];
        else if (i + 1 >= value.size() || value[i + 1] != '\n') decoded += '\n';
      value = decoded;
    }
    Node& node = doc_.texts_.emplace_back();
    node.value_ = value;
    append(&node);
    return true;
  }

  bool endTag() {
    pos_ += 2;
    const std::string_view closing = name();
    skipSpace();
    if (closing.empty() || pos_ >= size_ || text_[pos_] != '>')
      return fail(XmlError::MalformedElement, "an end tag '</" + std::string(closing) + "' is not closed by '>'");
    ++pos_;
    if (open_.empty()) return fail(XmlError::MismatchedElement, "</" + std::string(closing) + "> closes no element");
    if (closing != open_.back()->name())
      return fail(XmlError::MismatchedElement, "</" + std::string(closing) + "> closes <" + open_.back()->name() +
                                                   "> (line " + std::to_string(open_.back()->line()) + ")");
    open_.pop_back();
    lastChild_.pop_back();
    return true;
  }

  bool startTag() {
    const int line = line_;
    ++pos_;
    const std::string_view tag = name();
    if (tag.empty()) return fail(XmlError::MalformedElement, "'<' is not followed by an element name");
    if (open_.empty() && doc_.root_) return fail(XmlError::MalformedElement, "a second root element <" + std::string(tag) + ">");
    Element& element = doc_.elements_.emplace_back();
    element.isElement_ = true;
    element.line_ = line;
    std::vector<char*> terminators{text_ + (tag.data() - text_) + tag.size()};
    bool selfClosing = false;
    for (;;) {
      const std::size_t before = pos_;
      skipSpace();
      if (pos_ >= size_) return fail(XmlError::MalformedElement, "<" + std::string(tag) + "> is not closed by '>'");
      if (text_[pos_] == '>') {
        ++pos_;
        break;
      }
      if (startsWith("/>")) {
        pos_ += 2;
        selfClosing = true;
        break;
      }
      if (before == pos_) return fail(XmlError::MalformedElement, "<" + std::string(tag) + "> has an unexpected character '" + std::string(1, text_[pos_]) + "'");
      if (!attribute(element, std::string(tag), terminators)) return false;
    }
    // Every view read above is complete: terminate the name and values in place.
    for (char* t : terminators) *t = '\0';
    element.value_ = tag;
    if (!doc_.root_) doc_.root_ = &element;
    append(&element);
    if (selfClosing) return true;
    if (int(open_.size()) >= kMaxDepth)
      return fail(XmlError::DepthExceeded, "more than " + std::to_string(kMaxDepth) + " levels");
    open_.push_back(&element);
    lastChild_.push_back(nullptr);
    return true;
  }

  bool attribute(Element& element, const std::string& tag, std::vector<char*>& terminators) {
    const std::string_view attributeName = name();
    if (attributeName.empty())
      return fail(XmlError::MalformedAttribute, "in <" + tag + ">: '" + std::string(1, text_[pos_]) + "' cannot start an attribute name");
    skipSpace();
    if (pos_ >= size_ || text_[pos_] != '=')
      return fail(XmlError::MalformedAttribute, "in <" + tag + ">: attribute '" + std::string(attributeName) + "' has no '=' and value");
    ++pos_;
    skipSpace();
    const char quote = pos_ < size_ ? text_[pos_] : '\0';
    if (quote != '"' && quote != '\'')
      return fail(XmlError::MalformedAttribute, "in <" + tag + ">: the value of '" + std::string(attributeName) + "' is not quoted");
    const std::size_t start = ++pos_;
    const char* close = static_cast<const char*>(std::memchr(text_ + start, quote, size_ - start));
    if (!close) return fail(XmlError::MalformedAttribute, "in <" + tag + ">: the value of '" + std::string(attributeName) + "' is not closed");
    const std::size_t end = std::size_t(close - text_);
    std::string_view value(text_ + start, end - start);
    countLines(start, end);
    pos_ = end + 1;
    if (value.find('<') != std::string_view::npos)
      return fail(XmlError::MalformedAttribute, "in <" + tag + ">: '<' in the value of '" + std::string(attributeName) + "'");
    for (const Element::Attribute& a : element.attributes_)
      if (a.name == attributeName)
        return fail(XmlError::MalformedAttribute, "in <" + tag + ">: attribute '" + std::string(attributeName) + "' is given twice");
    if (value.find_first_of("&\r\n\t") != std::string_view::npos) {
      // Attribute-value normalisation: entities expanded, each whitespace character one space.
      std::string& decoded = doc_.decoded_.emplace_back();
      if (!decode(value, decoded, "an attribute value")) return false;
      for (char& c : decoded)
        if (c == '\n' || c == '\t') c = ' ';
      value = decoded;
    } else {
      terminators.push_back(text_ + end);
    }
    element.attributes_.push_back({attributeName, value});
    return true;
  }

  Document& doc_;
  char* text_;
  std::size_t size_;
  std::size_t pos_ = 0;
  int line_ = 1;
  std::vector<Element*> open_;
  std::vector<Node*> lastChild_;  // per open element: its last child so far
};

bool Document::parse(const char* text, std::size_t size) {
  buffer_.assign(text, size);
  elements_.clear();
  texts_.clear();
  decoded_.clear();
  root_ = nullptr;
  error_ = XmlError::None;
  errorLine_ = 0;
  errorDetail_.clear();
  Parser parser(*this);
  if (parser.run()) return true;
  root_ = nullptr;
  return false;
}

}  // namespace mcl::engine::xml
